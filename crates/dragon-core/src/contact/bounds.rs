//! How fast benches can close on each other. A bench's rigid motion at one moment
//! ([`BenchMotion`]) bounds the speed of every point of its outline; from two of them come the
//! bound on how fast their distance can shrink ([`closing_rate_bound`]), one bound per
//! separating axis, and, for the pairs the broad phase leaves out, point-speed bounds in one
//! common rigid frame. These are rates at one moment: the walk proposes its steps from them,
//! and the `certify` module proves each step safe over its whole length before it is taken.
//!
//! # The bound
//!
//! Bench k is rigid. From its two handles (positions p_f, p_r, velocities v_f, v_r, from
//! [`Handle::velocity`]) come its centre c_k = (p_f + p_r)/2, the centre's velocity
//! u_k = (v_f + v_r)/2 and its angular velocity ω_k = (p_f − p_r) × (v_f − v_r) / |p_f − p_r|².
//! Every point x of its outline moves at u_k + ω_k (x − c_k)⊥, and |x − c_k| ≤ R_k, the
//! outline's circumradius.
//!
//! The distance between two outlines A and B does not change when one rigid motion is applied
//! to both, so measure it in the frame that moves with A. There A is still, and a point x of B
//! moves at
//!
//! ```text
//! (u_B − u_A) − ω_A (c_B − c_A)⊥ + (ω_B − ω_A)(x − c_B)⊥,
//! ```
//!
//! whose length is at most ρ_AB = |Δu − ω_A Δc⊥| + |Δω| R_B. A set that stays still and a set
//! whose points move no faster than ρ cannot change their distance faster than ρ: the signed
//! distance (gap, or minus the penetration depth) is 1-Lipschitz in the Hausdorff distance of
//! the two sets. The same holds in B's frame; the smaller of the two bounds is used. Benches on
//! neighbouring turns of a spiral turn at almost the same rate, so the rotation nearly
//! cancels and the bound is far tighter than the sum of the two benches' speeds.
//!
//! A sharper bound per separating axis: the SAT gap is the largest of four gaps, one per face
//! normal. For a normal n of A, fixed in A's frame, the gap |Δc·n| − r_A(n) − r_B(n) falls no
//! faster than ρ_n = |V·n| + |Δω| R_B, where V = Δu − ω_A Δc⊥ is B's centre velocity in A's
//! frame (B's half-extent along n changes by at most |Δω| R_B as it turns, by Cauchy–Schwarz).
//! Likewise for B's normals in B's frame. While any one axis gap stays above the level, so does
//! the SAT gap, so a pair may use the longest of its budgets (g_n − L)/ρ_n and the distance
//! budget. Benches on neighbouring turns slide along each other; their normal gaps barely move.
//!
//! Pairs the broad phase leaves out share one bound instead. Let P_k bound the speed of every
//! point of bench k in one common rigid frame, fitted by least squares to the benches' motion
//! (any rigid frame preserves distances; this one follows the dragon's swirl, so the bounds are
//! several times smaller than world-frame speeds). With P_ref the 80th percentile of the P_k
//! and the far horizon H = m / (2κ P_ref), bench k's bounds are grown by κ H max(P_k, P_ref)
//! (plus half the level when it is positive). A pair left out is further apart than the two
//! growths, m + κH(P_i + P_j − 2P_ref)⁺ ≥ κ H (P_i + P_j), so it cannot reach the level
//! within H. The few fast benches (the head deep in the coil) get wide bounds rather than
//! shortening every step. A pair whose boxes overlap but whose separating-axis gap (a lower
//! bound of its distance) already exceeds the two growths is just as safe, so it joins the far
//! pairs; a single cross-axis gap, tried first, usually shows this at a third of the cost.

use glam::DVec2;

use crate::chain::Handle;
use crate::geometry::Rect;

/// The rigid motion of one bench at one moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchMotion {
    /// Centre of the outline.
    pub centre: DVec2,
    /// Velocity of the centre.
    pub velocity: DVec2,
    /// Angular velocity, counterclockwise positive.
    pub omega_rad_s: f64,
    /// Circumradius of the outline about its centre.
    pub reach_m: f64,
}

impl BenchMotion {
    /// The motion of the bench spanning handles `front` and `rear` at `head_speed_m_s`.
    #[inline]
    pub fn of(front: &Handle, rear: &Handle, outline: &Rect, head_speed_m_s: f64) -> Self {
        let (vf, vr) = (
            front.velocity(head_speed_m_s),
            rear.velocity(head_speed_m_s),
        );
        let d = front.position - rear.position;
        Self {
            centre: outline.centre,
            velocity: 0.5 * (vf + vr),
            omega_rad_s: d.perp_dot(vf - vr) / d.length_squared(),
            reach_m: outline.circumradius_m(),
        }
    }

    /// No point of the outline moves faster than this.
    #[inline]
    pub fn point_speed_bound(&self) -> f64 {
        self.velocity.length() + self.omega_rad_s.abs() * self.reach_m
    }
}

/// How fast the distance between two benches can shrink: the smaller of the bounds in the
/// frames moving with either bench (see the module doc).
#[inline]
pub fn closing_rate_bound(a: &BenchMotion, b: &BenchMotion) -> f64 {
    let dc = b.centre - a.centre;
    let du = b.velocity - a.velocity;
    let dw = (b.omega_rad_s - a.omega_rad_s).abs();
    let in_a = (du - a.omega_rad_s * dc.perp()).length() + dw * b.reach_m;
    let in_b = (du - b.omega_rad_s * dc.perp()).length() + dw * a.reach_m;
    in_a.min(in_b)
}

/// Bounds on how fast each separating-axis gap of a pair can fall, in the order of
/// [`sat_axis_gaps_m`](crate::collide::sat_axis_gaps_m): A's axes measured in A's frame, B's axes in B's frame (see the
/// module doc). Sliding past each other along their length costs nothing here.
#[inline]
pub(super) fn axis_rate_bounds(a: &BenchMotion, ra: &Rect, b: &BenchMotion, rb: &Rect) -> [f64; 4] {
    let dc = b.centre - a.centre;
    let du = b.velocity - a.velocity;
    let dw = (b.omega_rad_s - a.omega_rad_s).abs();
    // B's centre velocity in A's frame, and (up to sign) A's in B's frame.
    let va = du - a.omega_rad_s * dc.perp();
    let vb = du - b.omega_rad_s * dc.perp();
    [
        va.dot(ra.axis).abs() + dw * b.reach_m,
        va.dot(ra.axis.perp()).abs() + dw * b.reach_m,
        vb.dot(rb.axis).abs() + dw * a.reach_m,
        vb.dot(rb.axis.perp()).abs() + dw * a.reach_m,
    ]
}

/// The exact rates of change of the four separating-axis gaps of a pair at this moment, in
/// the order of [`sat_axis_gaps_m`](crate::collide::sat_axis_gaps_m). For a normal n fixed to
/// A, ṅ = ω_A n⊥, so d(Δc·n)/dt = V·n with V as in [`axis_rate_bounds`], and B's half-extent
/// ℓ|n·e_B| + w|n·e_B⊥| changes at Δω(ℓ σ₁ n·e_B⊥ − w σ₂ n·e_B), σ the signs of the two
/// projections. These predict how soon a gap closes; they bound nothing, so only step
/// proposals use them.
#[inline]
pub(super) fn axis_gap_rates(a: &BenchMotion, ra: &Rect, b: &BenchMotion, rb: &Rect) -> [f64; 4] {
    let dc = b.centre - a.centre;
    let du = b.velocity - a.velocity;
    // One rectangle's axis n, fixed to it, against the other's outline `o` turning at `dw`
    // relative to it; `v` is the other's centre velocity in the frame, `d` its offset.
    let rate = |n: DVec2, d: DVec2, v: DVec2, o: &Rect, dw: f64| {
        let (pa, pn) = (n.dot(o.axis), n.dot(o.axis.perp()));
        d.dot(n).signum() * v.dot(n)
            - dw * (o.half_length_m * pa.signum() * pn - o.half_width_m * pn.signum() * pa)
    };
    let dw = b.omega_rad_s - a.omega_rad_s;
    let va = du - a.omega_rad_s * dc.perp();
    let vb = -(du - b.omega_rad_s * dc.perp());
    [
        rate(ra.axis, dc, va, rb, dw),
        rate(ra.axis.perp(), dc, va, rb, dw),
        rate(rb.axis, -dc, vb, ra, -dw),
        rate(rb.axis.perp(), -dc, vb, ra, -dw),
    ]
}

/// Point-speed bounds of every bench in one common rigid frame, fitted by least squares to the
/// benches' motion, and the sum of the two largest.
///
/// Distances do not change under a rigid motion of the whole plane, so any frame gives valid
/// bounds; the frame that follows the dragon's overall swirl makes them several times smaller
/// than world-frame speeds, which lets the walk take longer steps.
pub(super) fn common_frame_bounds(motions: &[BenchMotion], out: &mut Vec<f64>) -> f64 {
    out.clear();
    let n = motions.len().max(1) as f64;
    let (mut c_bar, mut u_bar) = (DVec2::ZERO, DVec2::ZERO);
    for m in motions {
        c_bar += m.centre;
        u_bar += m.velocity;
    }
    c_bar /= n;
    u_bar /= n;
    let (mut num, mut den) = (0.0, 0.0);
    for m in motions {
        let dc = m.centre - c_bar;
        num += (m.velocity - u_bar).dot(dc.perp());
        den += dc.length_squared();
    }
    let w = if den > 0.0 { num / den } else { 0.0 };
    let (mut top1, mut top2) = (0.0_f64, 0.0_f64);
    for m in motions {
        let p = (m.velocity - u_bar - w * (m.centre - c_bar).perp()).length()
            + (m.omega_rad_s - w).abs() * m.reach_m;
        if p > top1 {
            top2 = top1;
            top1 = p;
        } else if p > top2 {
            top2 = p;
        }
        out.push(p);
    }
    (top1 + top2).max(1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collide::{sat_axis_gaps_m, signed_distance_m};
    use crate::solve::coil::CoilIn;
    use crate::testutil::assert_close;

    #[test]
    fn rate_bound_is_zero_for_a_common_rigid_motion() {
        // Two benches carried by one rotation about the origin: their distance is constant.
        let w = 0.7;
        let mk = |c: DVec2| BenchMotion {
            centre: c,
            velocity: w * c.perp(),
            omega_rad_s: w,
            reach_m: 1.0,
        };
        let (a, b) = (mk(DVec2::new(3.0, 1.0)), mk(DVec2::new(-2.0, 4.0)));
        assert_close(closing_rate_bound(&a, &b), 0.0, 1e-12);
    }

    /// A pair of benches of the contest coil within 1 m of each other: outlines and motions
    /// at one time, outlines a moment `h` later.
    struct NearBenches {
        ra: Rect,
        rb: Rect,
        ma: BenchMotion,
        mb: BenchMotion,
        ra_later: Rect,
        rb_later: Rect,
    }

    /// Every pair (i, j), `i < first`, `j ≥ i + 2`, of the contest coil within 1 m at `t`.
    fn near_benches(t: f64, h: f64, first: usize) -> Vec<(usize, usize, NearBenches)> {
        let m = CoilIn::CONTEST.motion();
        let (a, b) = (m.formation_at(t).unwrap(), m.formation_at(t + h).unwrap());
        let d = &m.dragon;
        let mut out = Vec::new();
        for i in 0..first {
            for j in i + 2..d.benches() {
                let (ra, rb) = (a.outline(d, i), a.outline(d, j));
                if signed_distance_m(&ra, &rb) > 1.0 {
                    continue;
                }
                let ma = BenchMotion::of(&a.handles()[i], &a.handles()[i + 1], &ra, 1.0);
                let mb = BenchMotion::of(&a.handles()[j], &a.handles()[j + 1], &rb, 1.0);
                let (ra_later, rb_later) = (b.outline(d, i), b.outline(d, j));
                out.push((
                    i,
                    j,
                    NearBenches {
                        ra,
                        rb,
                        ma,
                        mb,
                        ra_later,
                        rb_later,
                    },
                ));
            }
        }
        out
    }

    #[test]
    fn rate_bound_holds_along_the_coil() {
        // The separation of every near pair changes no faster than its bound.
        let h = 1e-4;
        for (_, _, n) in near_benches(300.0, h, 40) {
            let s0 = signed_distance_m(&n.ra, &n.rb);
            let s1 = signed_distance_m(&n.ra_later, &n.rb_later);
            assert!((s1 - s0).abs() / h <= closing_rate_bound(&n.ma, &n.mb) * 1.001 + 1e-9);
        }
    }

    #[test]
    fn axis_gap_rates_match_finite_differences() {
        let h = 1e-6;
        for t in [100.0, 380.0, 410.0] {
            for (i, j, n) in near_benches(t, h, 30) {
                let rates = axis_gap_rates(&n.ma, &n.ra, &n.mb, &n.rb);
                let g0 = sat_axis_gaps_m(&n.ra, &n.rb);
                let g1 = sat_axis_gaps_m(&n.ra_later, &n.rb_later);
                for k in 0..4 {
                    let fd = (g1[k] - g0[k]) / h;
                    assert!(
                        (fd - rates[k]).abs() < 1e-4,
                        "t {t} pair {i} {j} axis {k}: {fd} vs {}",
                        rates[k]
                    );
                }
            }
        }
    }

    #[test]
    fn axis_rate_bounds_hold_along_the_coil() {
        // Each separating-axis gap changes no faster than its own bound.
        let h = 1e-5;
        for t in [100.0, 380.0, 410.0] {
            for (i, j, n) in near_benches(t, h, 30) {
                let bounds = axis_rate_bounds(&n.ma, &n.ra, &n.mb, &n.rb);
                let g0 = sat_axis_gaps_m(&n.ra, &n.rb);
                let g1 = sat_axis_gaps_m(&n.ra_later, &n.rb_later);
                for k in 0..4 {
                    let rate = (g0[k] - g1[k]) / h;
                    assert!(
                        rate <= bounds[k] * 1.001 + 1e-7,
                        "t {t} pair {i} {j} axis {k}"
                    );
                }
            }
        }
    }
}
