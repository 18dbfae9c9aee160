//! The S-turn: the geometry of question 4's turnaround S-curve, two tangent circular arcs
//! that lead from the coil-in spiral to its point reflection, the coil-out spiral
//! ([`TurnGeometry`]). The question asked of it (its state table, the shortest passable turn)
//! is [`solve::turnaround`](crate::solve::turnaround); the `[turn]` section of the
//! configuration sets both.
//!
//! # Construction
//!
//! Let the coil-in spiral r = bθ (b = p / 2π) meet the turnaround circle r = R at θ₁ = R / b,
//! the entry point P₁. The exit point is its mirror P₂ = −P₁. The coil-in tangent at P₁
//! (inward, θ falling) is t = −P′(θ₁)/|P′(θ₁)|. The coil-out spiral is −P(θ) run with θ
//! growing, whose tangent at P₂ is −P′(θ₁)/|P′(θ₁)| = t again: **the route leaves the turn in
//! the direction it entered it.**
//!
//! Arc 1 (radius r₁) turns towards the side n (the unit normal of t with D·n < 0, where
//! D = P₁ − P₂ = 2P₁), so its centre is C₁ = P₁ + r₁n. Arc 2 (radius r₂) turns the other way
//! and ends at P₂ with tangent t, so C₂ = P₂ − r₂n. The arcs touch externally:
//! |C₁ − C₂| = r₁ + r₂ =: S.
//!
//! # Why the length does not depend on k = r₁ / r₂
//!
//! C₁ − C₂ = D + S n, so |D + S n|² = S² gives |D|² + 2S (D·n) = 0, i.e.
//! **S = −|D|² / (2 D·n)**: the sum of the radii is fixed by the tangent points alone.
//! Because the exit tangent equals the entry tangent, the two arcs turn through the same
//! angle φ in opposite senses. φ is the angle at C₁ between P₁ − C₁ = −r₁n and the direction
//! u = (C₂ − C₁)/S = −D/S − n of the junction, so **cos φ = 1 + (D·n)/S**, again fixed by the
//! tangent points. The length is r₁φ + r₂φ = **S φ**, whatever the split of S into r₁ and r₂.
//! Changing k only moves the junction along the turn; it cannot shorten it.
//!
//! On the spiral the angle ψ between the tangent and the circle r = R obeys tan ψ = 1/θ₁, and
//! D·n = −2R cos ψ, so S = R / cos ψ = R√(1+θ₁²)/θ₁ and φ = π − 2ψ. The length
//! L(R) = (R/cos ψ)(π − 2ψ) grows with R (both factors grow: ψ = atan(b/R) falls as R grows),
//! so the only way to shorten the turn is to move the tangent points inwards.

use glam::DVec2;

use crate::error::{InputError, Quantity, Role, Subject, positive};
use crate::geometry::{Arc, Spiral};
use crate::route::Route;

/// The S-curve turnaround between a coil-in spiral and its point reflection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnGeometry {
    /// The coil-in spiral (the coil-out spiral is its point reflection).
    pub spiral: Spiral,
    /// Radius of the circle that holds both tangent points.
    pub radius_m: f64,
    /// Ratio of the first arc's radius to the second's.
    pub ratio: f64,
    /// Polar angle θ₁ of the entry point on the coil-in spiral.
    pub theta_entry_rad: f64,
    /// Where the turn starts: the coil-in spiral meets the circle r = R.
    pub entry: DVec2,
    /// Where the turn ends: the mirror point of `entry`, on the coil-out spiral.
    pub exit: DVec2,
    /// Unit tangent at entry and at exit (they are equal), in the direction of motion.
    pub tangent: DVec2,
    /// Centres of the first and the second arc.
    pub centres: [DVec2; 2],
    /// Radii of the first and the second arc, in metres.
    pub radii_m: [f64; 2],
    /// Angle each arc turns through (unsigned), in radians.
    pub angles_rad: [f64; 2],
    /// +1 if the first arc turns left (counterclockwise), −1 if it turns right.
    pub first_turn_sign: f64,
    /// The point where the two arcs touch.
    pub junction: DVec2,
}

impl TurnGeometry {
    /// The turn for a spiral of pitch `pitch_m`, tangent points on the circle r = `radius_m`,
    /// and first-to-second arc radius ratio `ratio`.
    ///
    /// Errors name the S-turn's pitch, radius or ratio ([`Subject::STurn`]); the turnaround
    /// and a route's `s_turn` segment each name them in their own terms.
    pub fn new(pitch_m: f64, radius_m: f64, ratio: f64) -> Result<Self, InputError> {
        positive(Quantity::new(Subject::STurn, Role::Pitch), pitch_m)?;
        positive(Quantity::new(Subject::STurn, Role::Radius), radius_m)?;
        positive(Quantity::new(Subject::STurn, Role::Ratio), ratio)?;
        let spiral = Spiral::new(pitch_m);
        let theta = spiral.theta_at_radius(radius_m);
        if !theta.is_finite() {
            return Err(InputError::new(
                Quantity::new(Subject::STurn, Role::Radius),
                format!("the circle of radius {radius_m} m is out of reach of a {pitch_m} m pitch"),
            ));
        }
        let entry = spiral.point(theta);
        let exit = -entry;
        let tangent = -spiral.derivative(theta).normalize();
        let d = entry - exit;
        let left = tangent.perp();
        let (sign, n) = if left.dot(d) < 0.0 {
            (1.0, left)
        } else {
            (-1.0, -left)
        };
        let dn = d.dot(n);
        // D·n vanishes only if the spiral ran radially at the entry, which it never does for
        // θ > 0; guard the ratio anyway so tiny circles give an error, not infinities.
        if dn.is_nan() || dn >= -1e-12 * d.length_squared() {
            return Err(InputError::new(
                Quantity::new(Subject::STurn, Role::Radius),
                format!("no S-curve joins the tangent points on the circle of radius {radius_m} m"),
            ));
        }
        let sum = -d.length_squared() / (2.0 * dn);
        let r1 = sum * ratio / (1.0 + ratio);
        let r2 = sum / (1.0 + ratio);
        if !(r1.is_finite() && r2.is_finite() && r1 > 0.0 && r2 > 0.0) {
            return Err(InputError::new(
                Quantity::new(Subject::STurn, Role::Ratio),
                format!("the ratio {ratio} leaves an arc of zero or infinite radius"),
            ));
        }
        let c1 = entry + r1 * n;
        let c2 = exit - r2 * n;
        let junction = c1 + r1 * (c2 - c1).normalize();
        let a1 = sweep_angle(entry - c1, junction - c1, sign);
        let a2 = sweep_angle(junction - c2, exit - c2, -sign);
        Ok(Self {
            spiral,
            radius_m,
            ratio,
            theta_entry_rad: theta,
            entry,
            exit,
            tangent,
            centres: [c1, c2],
            radii_m: [r1, r2],
            angles_rad: [a1, a2],
            first_turn_sign: sign,
            junction,
        })
    }

    /// The question-4 turn: pitch 1.7 m, circle of radius 4.5 m, ratio 2.
    pub fn contest() -> Self {
        Self::new(1.7, 4.5, 2.0).expect("the contest turn is valid")
    }

    /// The two arcs, in route order.
    pub fn arcs(&self) -> [Arc; 2] {
        let [c1, c2] = self.centres;
        let [r1, r2] = self.radii_m;
        let [a1, a2] = self.angles_rad;
        let angle = |v: DVec2| v.y.atan2(v.x);
        [
            Arc {
                centre: c1,
                radius_m: r1,
                start_angle_rad: angle(self.entry - c1),
                sweep_rad: self.first_turn_sign * a1,
            },
            Arc {
                centre: c2,
                radius_m: r2,
                start_angle_rad: angle(self.junction - c2),
                sweep_rad: -self.first_turn_sign * a2,
            },
        ]
    }

    /// Sum of the two radii, fixed by the tangent points.
    pub fn radius_sum_m(&self) -> f64 {
        self.radii_m[0] + self.radii_m[1]
    }

    /// Length of each arc, in route order.
    pub fn arc_lengths_m(&self) -> [f64; 2] {
        [
            self.radii_m[0] * self.angles_rad[0],
            self.radii_m[1] * self.angles_rad[1],
        ]
    }

    /// Total length of the S-curve.
    pub fn length_m(&self) -> f64 {
        let [l1, l2] = self.arc_lengths_m();
        l1 + l2
    }

    /// The full route: coil in to the entry (σ = 0 there), arc 1, arc 2, coil out.
    /// The turn occupies σ ∈ [0, `length_m`].
    pub fn route(&self) -> Route {
        Route::with_turn(self.spiral, self.theta_entry_rad, &self.arcs())
    }

    /// The same construction with the tangent points moved to the circle r = `radius_m`.
    pub fn with_radius(&self, radius_m: f64) -> Result<Self, InputError> {
        Self::new(self.spiral.pitch_m, radius_m, self.ratio)
    }

    /// The same construction with another radius ratio.
    pub fn with_ratio(&self, ratio: f64) -> Result<Self, InputError> {
        Self::new(self.spiral.pitch_m, self.radius_m, ratio)
    }
}

/// Angle turned from direction `from` to direction `to` around a centre, in the sense `sign`
/// (+1 counterclockwise), in [0, 2π).
fn sweep_angle(from: DVec2, to: DVec2, sign: f64) -> f64 {
    let cross = from.perp_dot(to);
    let dot = from.dot(to);
    (sign * cross.atan2(dot)).rem_euclid(std::f64::consts::TAU)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::SegmentCurve;
    use crate::testutil::assert_close;

    #[test]
    fn published_contest_geometry() {
        let g = TurnGeometry::contest();
        assert_close((g.length_m() * 1e6).round() / 1e6, 13.621245, 1e-9);
        assert_close((g.radii_m[0] * 1e6).round() / 1e6, 3.005418, 1e-9);
        assert_close((g.radii_m[1] * 1e6).round() / 1e6, 1.502709, 1e-9);
        assert_close((g.entry.x * 1e6).round() / 1e6, -2.711856, 1e-9);
        assert_close((g.entry.y * 1e6).round() / 1e6, -3.591078, 1e-9);
    }

    #[test]
    fn closed_forms_agree_with_the_construction() {
        for (p, r) in [(1.7, 4.5), (0.55, 4.5), (1.0, 2.0), (2.5, 1.0), (0.3, 9.0)] {
            let g = TurnGeometry::new(p, r, 2.0).unwrap();
            let theta = g.theta_entry_rad;
            let psi = (1.0 / theta).atan();
            assert_close(g.radius_sum_m(), r / psi.cos(), 1e-12 * r);
            assert_close(g.angles_rad[0], std::f64::consts::PI - 2.0 * psi, 1e-12);
            assert_close(g.angles_rad[1], g.angles_rad[0], 1e-12);
            assert_close(g.entry.length(), r, 1e-12 * r);
        }
    }

    #[test]
    fn arcs_touch_each_other_and_the_tangent_points() {
        for k in [0.3, 1.0, 2.0, 5.0] {
            let g = TurnGeometry::new(1.7, 4.5, k).unwrap();
            let [a1, a2] = g.arcs();
            assert_close((a1.point(0.0) - g.entry).length(), 0.0, 1e-12);
            assert_close((a1.point(a1.length_m()) - g.junction).length(), 0.0, 1e-12);
            assert_close((a2.point(0.0) - g.junction).length(), 0.0, 1e-12);
            assert_close((a2.point(a2.length_m()) - g.exit).length(), 0.0, 1e-12);
            assert_close((a1.tangent(0.0) - g.tangent).length(), 0.0, 1e-12);
            let t1 = a1.tangent(a1.length_m());
            let t2 = a2.tangent(0.0);
            assert_close((t1 - t2).length(), 0.0, 1e-12);
            assert_close((a2.tangent(a2.length_m()) - g.tangent).length(), 0.0, 1e-12);
            assert_close(
                (g.centres[0] - g.centres[1]).length(),
                g.radius_sum_m(),
                1e-12,
            );
        }
    }

    #[test]
    fn route_is_continuous_in_position_and_tangent_at_every_join() {
        for (p, r, k) in [
            (1.7, 4.5, 2.0),
            (1.7, 3.0, 1.0),
            (0.8, 6.0, 3.0),
            (2.2, 2.0, 0.5),
        ] {
            let route = TurnGeometry::new(p, r, k).unwrap().route();
            let segs = route.segments();
            assert_eq!(segs.len(), 4);
            for i in 0..segs.len() - 1 {
                let end = crate::route::RoutePoint {
                    segment: i,
                    param: segs[i].end_param(),
                };
                let start = crate::route::RoutePoint {
                    segment: i + 1,
                    param: segs[i + 1].start_param(),
                };
                assert_close(route.sigma_m(end), route.sigma_m(start), 1e-12);
                let dp = (route.point(end) - route.point(start)).length();
                let dt = (route.tangent(end) - route.tangent(start)).length();
                assert!(dp <= 1e-12, "position jump {dp} at join {i}");
                assert!(dt <= 1e-12, "tangent jump {dt} at join {i}");
            }
        }
    }

    #[test]
    fn length_does_not_depend_on_the_ratio() {
        let base = TurnGeometry::contest().length_m();
        for k in [0.2, 1.0, 1.5, 3.0, 5.0, 40.0] {
            let g = TurnGeometry::contest().with_ratio(k).unwrap();
            assert_close(g.length_m(), base, 1e-12 * base);
            assert_close(g.radii_m[0] / g.radii_m[1], k, 1e-12 * k);
        }
    }

    #[test]
    fn length_grows_with_the_radius() {
        let mut last = 0.0;
        for i in 1..=90 {
            let g = TurnGeometry::new(1.7, 0.1 * i as f64, 2.0).unwrap();
            assert!(g.length_m() > last);
            last = g.length_m();
        }
    }

    #[test]
    fn first_arc_turns_the_same_way_as_the_coil_in_spiral() {
        // Coil-in motion runs clockwise, so the first arc turns right and the second left.
        let g = TurnGeometry::contest();
        assert_eq!(g.first_turn_sign, -1.0);
        assert!(g.centres[0].length() < g.radius_m);
        assert!(g.centres[1].length() < g.radius_m);
    }

    #[test]
    fn impossible_inputs_name_their_key() {
        assert_eq!(
            TurnGeometry::new(0.0, 4.5, 2.0).unwrap_err().quantity,
            Quantity::new(Subject::STurn, Role::Pitch)
        );
        assert_eq!(
            TurnGeometry::new(1.7, -1.0, 2.0).unwrap_err().quantity,
            Quantity::new(Subject::STurn, Role::Radius)
        );
        assert_eq!(
            TurnGeometry::new(1.7, f64::NAN, 2.0).unwrap_err().quantity,
            Quantity::new(Subject::STurn, Role::Radius)
        );
        assert_eq!(
            TurnGeometry::new(1.7, 4.5, 0.0).unwrap_err().quantity,
            Quantity::new(Subject::STurn, Role::Ratio)
        );
        assert_eq!(
            TurnGeometry::new(1.7, 4.5, f64::INFINITY)
                .unwrap_err()
                .quantity,
            Quantity::new(Subject::STurn, Role::Ratio)
        );
        assert_eq!(
            TurnGeometry::new(1.7, 1e-300, 2.0).unwrap_err().quantity,
            Quantity::new(Subject::STurn, Role::Radius)
        );
    }
}
