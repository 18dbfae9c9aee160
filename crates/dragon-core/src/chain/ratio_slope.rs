//! How fast each handle's speed ratio changes as the head moves on: r′ᵢ = drᵢ/dσ, with σ
//! the head's station.
//!
//! Handle i moves at rᵢ·v when the head moves at v, so its rate of change of speed is
//! r′ᵢ·v² + rᵢ·dv/dt. The ratios obey the rigid-bench identity
//! rᵢ₊₁ = rᵢ·(τᵢ·d)/(τᵢ₊₁·d), with d = Pᵢ − Pᵢ₊₁ the bench's handle vector. Differentiating
//! it along σ, with dPᵢ/dσ = rᵢτᵢ and dτᵢ/dσ = κᵢrᵢnᵢ (κ the signed curvature, n the left
//! normal), gives r′ᵢ₊₁ from r′ᵢ exactly:
//!
//! ```text
//! d′ = rᵢτᵢ − rᵢ₊₁τᵢ₊₁
//! N = τᵢ·d,  N′ = κᵢrᵢ(nᵢ·d) + τᵢ·d′
//! D = τᵢ₊₁·d, D′ = κᵢ₊₁rᵢ₊₁(nᵢ₊₁·d) + τᵢ₊₁·d′
//! r′ᵢ₊₁ = (r′ᵢN + rᵢN′ − rᵢ₊₁D′) / D
//! ```
//!
//! with r₀ = 1 and r′₀ = 0 (the head is the reference). There are no finite differences.
//! Where a handle sits exactly on a join the curvature has two values, and so does every r′
//! behind it: the caller names which side with a curvature override.

use crate::chain::Handle;
use crate::route::Route;

/// The curvature to use for one handle instead of the route's own at its place: for a handle
/// exactly on a join, the curvature of the segment on the side wanted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvatureOverride {
    /// The handle (0-based).
    pub handle: usize,
    /// Its curvature, 1/m, positive turning left.
    pub curvature_per_m: f64,
}

/// Fill `slopes[i]` with dr_i/dσ (per metre of head travel) for every placed handle of
/// `handles`, the formation's handles in order with their exact speed ratios.
pub fn ratio_slopes(
    route: &Route,
    handles: &[Handle],
    side: Option<CurvatureOverride>,
    slopes: &mut [f64],
) {
    let curvature = |i: usize, h: &Handle| match side {
        Some(o) if o.handle == i => o.curvature_per_m,
        _ => route.curvature_per_m(h.at),
    };
    if handles.is_empty() {
        return;
    }
    slopes[0] = 0.0;
    let mut kappa_front = curvature(0, &handles[0]);
    for i in 0..handles.len() - 1 {
        let (f, b) = (&handles[i], &handles[i + 1]);
        let kappa_rear = curvature(i + 1, b);
        let d = f.position - b.position;
        let d_prime = f.tangent * f.speed_ratio - b.tangent * b.speed_ratio;
        let n = f.tangent.dot(d);
        let n_prime =
            kappa_front * f.speed_ratio * f.tangent.perp().dot(d) + f.tangent.dot(d_prime);
        let den = b.tangent.dot(d);
        let den_prime =
            kappa_rear * b.speed_ratio * b.tangent.perp().dot(d) + b.tangent.dot(d_prime);
        slopes[i + 1] = (slopes[i] * n + f.speed_ratio * n_prime - b.speed_ratio * den_prime) / den;
        kappa_front = kappa_rear;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::Dragon;
    use crate::chain::Formation;
    use crate::route::TurnGeometry;

    /// Central differences of the ratios agree with the exact slopes on the contest route,
    /// in the S-turn where the ratios change fastest.
    #[test]
    fn slopes_match_central_differences_in_the_turn() {
        let dragon = Dragon::default();
        let route = TurnGeometry::contest().route();
        let mut f = Formation::new(&dragon);
        let h = 1e-5;
        for sigma in [3.0, 7.5, 12.0, 20.0, 40.0] {
            f.place(&route, &dragon, sigma).unwrap();
            let mut slopes = vec![0.0; dragon.handles()];
            ratio_slopes(&route, f.handles(), None, &mut slopes);
            let ratios = |s: f64, f: &mut Formation| -> Vec<f64> {
                f.place(&route, &dragon, s).unwrap();
                f.handles().iter().map(|h| h.speed_ratio).collect()
            };
            let up = ratios(sigma + h, &mut f);
            let down = ratios(sigma - h, &mut f);
            for i in 0..dragon.handles() {
                let fd = (up[i] - down[i]) / (2.0 * h);
                assert!(
                    (fd - slopes[i]).abs() < 1e-5 * (1.0 + slopes[i].abs()),
                    "σ {sigma}, handle {i}: exact {} against difference {fd}",
                    slopes[i]
                );
            }
        }
    }
}
