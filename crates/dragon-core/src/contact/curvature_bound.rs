//! The second-order certificate of a step: how sharply each handle and bench can accelerate
//! inside it, and from that a bound on a pair's gap measured in a frame that turns with one of
//! the two benches. The first-order certificate (the `certify` module) loses the whole travel
//! of both benches across a fixed axis; two benches that swing round a coil together lose
//! nothing in a frame that swings with them, only what the frame's own acceleration costs.
//!
//! # Speeds and accelerations over a step
//!
//! The route is tangent-continuous, so every handle's velocity v T is continuous and its
//! acceleration ẍ = v̇ T + v² κ N is bounded. The head moves at the constant speed v₀, so
//! |ẍ₀| ≤ v₀² κ̂ over its travel. For bench k, let κ̂ bound the curvature of the stretch
//! S_k from its rear handle's station at the step's start to its front handle's at the end
//! (every station is nondecreasing, which the first-order certificate has shown, so every
//! stretch between the bench's handles inside the step lies in S_k). That stretch has arc
//! length ℓ ≤ 2 asin(κ̂L/2)/κ̂ (Schur), so its tangent turns by at most κ̂ℓ, and the chord e
//! lies in the cone of its tangents: the angles α between e and the front tangent and β
//! between e and the rear tangent are at most ψ = κ̂ℓ. Inside the step they also move by at
//! most the bench's spin Ω plus κ̂ times the handle's speed per second, so from their exact
//! values at the two ends α lies in [(α₀ + α₁ − rh)/2, (α₀ + α₁ + rh)/2] (the same for β).
//! Differentiating |x_k − x_{k+1}| = L once and twice gives
//!
//! - v_{k+1} = v_k cos α / cos β,
//! - ω = (v_k sin α ± v_{k+1} sin β)/L, and ω̇ = e⊥·(ẍ_k − ẍ_{k+1})/L,
//! - v̇_{k+1} cos β = e·ẍ_k + ω²L − v_{k+1}² κ (e·N_{k+1}),
//!
//! so bounds of the front handle's speed and acceleration give those of the rear handle, and
//! of the bench's spin and its rate, one bench after the other from the head. Where β may reach
//! a right angle (cos β ≤ [`MIN_COS`]) nothing is bounded and the certificate is not used.
//!
//! Bounded term by term, the sum X = v_f²κ_f e·N_f + ω²L − v_r²κ_r e·N_r in the third line
//! grows bench after bench, although on a steady coil it vanishes. Where the bench's stretch
//! lies on one segment, its curvature is continuous (with |dκ/ds| bounded, see
//! [`crate::route::Bend`]), so X is Lipschitz: it stays within half the step times its rate
//! bound of the mean of its exact end values, which the formations at the two ends give.
//!
//! Within one segment three more quantities that nearly cancel on a coil are bounded the same
//! way, from exact end values rather than term by term:
//!
//! - the angles' rates α̇ = κ_f v_f − ω and β̇ = κ_r v_r − ω (a bench turns with the route's
//!   tangent), which enter the rate of X as v²κ α̇ cos α;
//! - the angles themselves, to second order: |α̈| ≤ |ω̇| + |dκ/ds| v_f² + κ |v̇_f|, so α stays
//!   within sup|α̈| h²/8 of the chord through its end values (the same for β), which keeps
//!   the speed ratio cos α / cos β from compounding a first-order swing along the chain;
//! - the curvature part of the spin's rate, ω̇L = v̇_f e⊥·T_f − v̇_r e⊥·T_r + Y with
//!   Y = v_f²κ_f cos α − v_r²κ_r cos β, whose rate is 2vv̇κ cos α + v³κ' cos α − v²κ sin α α̇
//!   at each handle.
//!
//! Each pass uses the previous pass's bounds, all valid, so none of this is circular.
//!
//! These bounds, carried from the head, still compound: each bench's angles swing by its
//! spin over the step, and the rear speed ratio cos α / cos β takes the worst of both, so
//! by the chain's tail they can be tens of times the truth. Within one segment the bench's
//! shape is therefore bounded in its own station instead (the `station_rates` module), where
//! it changes only as fast as the route's curvature does; the term-by-term bounds above
//! serve the benches that span a join.
//!
//! # A pair in a turning frame
//!
//! Take a unit axis u fixed to bench X (its length or its width direction), pointing at the
//! start from X towards the other bench Y, and q = u·(c_Y − c_X), with c the handles'
//! midpoint, the outline's centre. Then q̈ = ü·d + 2u̇·ḋ + u·d̈ with |u̇| = |ω_X| and
//! |ü| ≤ |ω̇_X| + ω_X², so |q̈| ≤ M bounded from the above. A function with |q̈| ≤ M lies
//! within M t(h − t)/2 of the chord through its two end values, so the smallest q over the
//! step is at least the minimum of that convex quadratic, which has a closed form. X's
//! half-extent along u is its half-length or half-width, constant; Y's depends only on the
//! angle γ between e_Y and u, whose second derivative is at most |ω̇_X| + |ω̇_Y|, so γ stays
//! within M_γ h²/8 of the interval between its end values, and Y's half-extent (Lipschitz in
//! γ with constant ρ_Y, Y's circumradius) stays below the mean of its values at the interval's
//! ends plus ρ_Y times half its width. The gap along u at any moment bounds the pair's signed
//! distance from below; so q less both half-extents does too, throughout the step.
//!
//! That bound loses the first-order change of Y's extent as the pair turns, which matters
//! when the gap closes by turning (a corner swinging onto a side). So the gap G = q − X's
//! half-extent − Y's is also bounded as one function: Y's extent ℓ|cos γ| + w|sin γ| has only
//! convex kinks, which bend G up, and on its smooth pieces its second derivative is at least
//! −ρ_Y(γ̇² + |γ̈|), with |γ̇| at most its mean over the step plus |γ̈| h/2. So G̈ ≤ M + ρ_Y(γ̇² +
//! |γ̈|) wherever G is smooth, and G stays above the chord through its exact end values less
//! that parabola. The better of the two bounds is used.
//!
//! Every bound is checked to be finite where it is formed; one that is not certifies nothing.

use glam::DVec2;

use crate::chain::Motion;
use crate::collide::sat_axis_gaps_m;
use crate::geometry::{Rect, signed_angle_rad};

use super::certify::StepEnd;
use super::station_rates::bench_by_station;

/// A rear angle whose cosine may fall below this leaves the bench's rates unbounded: the
/// certificate is not used there.
pub(super) const MIN_COS: f64 = 0.05;

/// How many times a bench's angles and rates are bounded from each other.
const PASSES: usize = 3;

/// Bounds over a step of one handle's motion.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct HandleRates {
    /// sup of the speed along the route.
    pub(super) speed_m_s: f64,
    /// sup of |v̇|, the acceleration along the route.
    pub(super) tangential_m_s2: f64,
}

/// Bounds over a step of one bench's motion.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct BenchRates {
    /// sup |ω|.
    pub(super) spin_rad_s: f64,
    /// sup |ω̇|.
    pub(super) spin_accel_rad_s2: f64,
    /// sup |ċ| of the outline's centre.
    pub(super) centre_speed_m_s: f64,
    /// sup |c̈| of the outline's centre.
    pub(super) centre_accel_m_s2: f64,
    /// The signed angle from the bench's direction at the step's start to that at its end.
    pub(super) turned_rad: f64,
}

/// The rates of the first benches over one step, extended bench by bench as pairs need them.
#[derive(Clone, Debug, Default)]
pub(super) struct StepRates {
    handles: Vec<HandleRates>,
    benches: Vec<BenchRates>,
    /// The first bench whose rates could not be bounded, if any: it and every bench behind it
    /// stay unbounded over this step.
    stuck: Option<usize>,
}

impl StepRates {
    /// Forget the last step's rates.
    pub(super) fn clear(&mut self) {
        self.handles.clear();
        self.benches.clear();
        self.stuck = None;
    }

    /// Whether bench `k`'s rates over this step are already bounded.
    pub(super) fn has(&self, k: usize) -> bool {
        k < self.benches.len()
    }

    /// The rates of bench `k` over the step from `start` to `end` (of `h_s` seconds), if
    /// they can be bounded.
    pub(super) fn bench(
        &mut self,
        motion: &Motion,
        start: StepEnd<'_>,
        end: StepEnd<'_>,
        h_s: f64,
        k: usize,
    ) -> Option<BenchRates> {
        while self.benches.len() <= k {
            if self.stuck.is_some() {
                return None;
            }
            let next = self.benches.len();
            if !self.extend(motion, start, end, h_s) {
                self.stuck = Some(next);
                return None;
            }
        }
        Some(self.benches[k])
    }

    /// Bound the next bench from its front handle's rates; false if it cannot be bounded.
    fn extend(&mut self, motion: &Motion, start: StepEnd<'_>, end: StepEnd<'_>, h_s: f64) -> bool {
        let k = self.benches.len();
        let route = &motion.route;
        if self.handles.is_empty() {
            // The head keeps its speed.
            self.handles.push(HandleRates {
                speed_m_s: motion.head_speed_m_s.abs(),
                tangential_m_s2: 0.0,
            });
        }
        let front = self.handles[k];
        let spacing = motion.dragon.spacing_m(k);
        let bend = route.bend_between(start.points[k + 1], end.points[k]);
        let kappa = bend.max_curvature_per_m;
        let x = 0.5 * kappa * spacing;
        if !(kappa.is_finite() && x < 1.0) {
            return false;
        }
        // The cone of the stretch's tangents: ψ = κ̂ℓ with ℓ ≤ 2 asin(κ̂L/2)/κ̂.
        let psi = 2.0 * x.asin();
        if psi.cos() <= MIN_COS {
            return false;
        }
        let turned_rad = signed_angle_rad(start.rects[k].axis, end.rects[k].axis);
        // Within one segment, the bench's shape bounded in its own station (the
        // `station_rates` module) keeps the bounds from compounding down the chain.
        if let Some((rear, bench)) = bench_by_station(
            front,
            start,
            end,
            k,
            spacing,
            &bend,
            motion.head_speed_m_s.abs(),
            h_s,
        ) {
            self.handles.push(rear);
            self.benches.push(BenchRates {
                turned_rad,
                ..bench
            });
            return true;
        }
        let signed_at =
            |at: &StepEnd<'_>, h: usize| signed_angle_rad(at.rects[k].axis, at.tangents[h]);
        let (a0s, a1s) = (signed_at(&start, k), signed_at(&end, k));
        let (b0s, b1s) = (signed_at(&start, k + 1), signed_at(&end, k + 1));
        let (a0, a1, b0, b1) = (a0s.abs(), a1s.abs(), b0s.abs(), b1s.abs());
        // Second derivatives of the two signed angles, once a pass has bounded them: within
        // one segment α̇ = κ_f v_f − ω, so |α̈| ≤ |ω̇| + |κ'| v_f² + κ |v̇_f| (the same for β).
        let mut angle_accels: Option<(f64, f64)> = None;
        let v_front = front.speed_m_s;
        let head = motion.head_speed_m_s.abs();
        let rear_ends = (
            head * start.speed_ratios[k + 1],
            head * end.speed_ratios[k + 1],
        );
        let rear_mean = (end.stations_m[k + 1] - start.stations_m[k + 1]).max(0.0) / h_s;
        // The rates that move the angles, first from the cone alone. Each pass bounds the
        // angles from their end values and those rates, then the rates from the angles; every
        // bound is valid, so each pass keeps the tighter of the old and the new.
        let mut v_rear = v_front / psi.cos();
        let mut spin = (v_front + v_rear) * psi.sin() / spacing;
        let mut bound = None;
        // Within one segment, where the curvature is continuous, the sums X and Y and the
        // angles' rates are bounded from their exact end values and their rates (see the
        // module doc); elsewhere term by term.
        let exact = bend.one_segment.then(|| {
            let (a, b) = (
                EndTerms::at(&start, k, head, spacing),
                EndTerms::at(&end, k, head, spacing),
            );
            EndTerms {
                x: a.x.abs() + b.x.abs(),
                y: a.y.abs() + b.y.abs(),
                turns: [
                    a.turns[0].abs() + b.turns[0].abs(),
                    a.turns[1].abs() + b.turns[1].abs(),
                ],
            }
        });
        let sum_ends = exact.map(|e| e.x);
        let y_ends = exact.map(|e| e.y);
        let turn_ends = exact.map_or([f64::INFINITY; 2], |e| e.turns);
        // Bounds of |α̇| and |β̇|: |ω| + κv, or within one segment, from their exact end
        // values and |α̈|, |β̈| once a pass has bounded those.
        let turn_bounds = |spin: f64, v_rear: f64, accels: Option<(f64, f64)>| {
            let crude = (spin + kappa * v_front, spin + kappa * v_rear);
            match accels {
                Some((a, b)) => (
                    crude.0.min(0.5 * (turn_ends[0] + a * h_s)),
                    crude.1.min(0.5 * (turn_ends[1] + b * h_s)),
                ),
                None => crude,
            }
        };
        // d(v²κ e·N)/dt, term by term, with the angle's rate bound `turn`.
        let rate = |v: f64, tangential: f64, sin: f64, turn: f64| {
            2.0 * v * tangential * kappa * sin
                + v * v * v * bend.max_curvature_rate_per_m2 * sin
                + v * v * kappa * turn
        };
        // ω̇ L = e⊥·(ẍ_f − ẍ_r) = v̇_f e⊥·T_f − v̇_r e⊥·T_r + Y, Y = v_f²κ_f cos α −
        // v_r²κ_r cos β, which nearly cancels on a coil: within one segment Y is bounded
        // by its exact end values and its rate (d(v²κ cos α)/dt = 2vv̇κ cos α + v³κ' cos α −
        // v²κ sin α α̇), else term by term.
        let spin_accel_l =
            |tangential: f64, v_rear: f64, sin_a: f64, sin_b: f64, turns: (f64, f64)| {
                let crude = v_front * v_front * kappa + v_rear * v_rear * kappa;
                let y = match y_ends {
                    Some(ends) => {
                        let rate = |v: f64, t: f64, sin: f64, turn: f64| {
                            2.0 * v * t * kappa
                                + v * v * v * bend.max_curvature_rate_per_m2
                                + v * v * kappa * sin * turn
                        };
                        let lip = rate(v_front, front.tangential_m_s2, sin_a, turns.0)
                            + rate(v_rear, tangential, sin_b, turns.1);
                        let refined = 0.5 * (ends + lip * h_s);
                        if refined.is_finite() {
                            crude.min(refined)
                        } else {
                            crude
                        }
                    }
                    None => crude,
                };
                front.tangential_m_s2 * sin_a + tangential * sin_b + y
            };
        for _ in 0..PASSES {
            let (mut a_lo, mut a_hi) = within(a0, a1, h_s * (spin + kappa * v_front), psi);
            let (_, mut b_hi) = within(b0, b1, h_s * (spin + kappa * v_rear), psi);
            if let Some((accel_a, accel_b)) = angle_accels {
                let (lo, hi) = curved_within(a0s, a1s, accel_a * h_s * h_s / 8.0);
                (a_lo, a_hi) = (a_lo.max(lo), a_hi.min(hi));
                b_hi = b_hi.min(curved_within(b0s, b1s, accel_b * h_s * h_s / 8.0).1);
            }
            let (sin_a, sin_b, cos_b) = (a_hi.sin(), b_hi.sin(), b_hi.cos());
            if cos_b <= MIN_COS {
                return false;
            }
            // v_r = v_f cos α / cos β.
            let ratio = a_lo.cos() / cos_b;
            let v_ratio = (v_front * ratio).min(v_rear);
            let spin_ratio = ((v_front * sin_a + v_ratio * sin_b) / spacing).min(spin);
            // v̇_r cos β = v̇_f cos α + v_f² κ_f e·N_f + ω²L − v_r² κ_r e·N_r, |e·N| = sin of
            // the angle.
            let mut tangential = front.tangential_m_s2 * ratio
                + (v_front * v_front * kappa * sin_a
                    + spin_ratio * spin_ratio * spacing
                    + v_ratio * v_ratio * kappa * sin_b)
                    / cos_b;
            let turns = turn_bounds(spin_ratio, v_ratio, angle_accels);
            let pass_spin_accel_l = spin_accel_l(tangential, v_ratio, sin_a, sin_b, turns);
            if let Some(sum_ends) = sum_ends {
                // d(v²κ e·N)/dt = 2v v̇ κ e·N + v³ κ' e·N + v²κ (ω e⊥·N − κ v e·T), and
                // ω e⊥·N − κ v e·T = −α̇ cos α; d(ω²L)/dt = 2ωω̇L.
                let lip = rate(v_front, front.tangential_m_s2, sin_a, turns.0)
                    + rate(v_ratio, tangential, sin_b, turns.1)
                    + 2.0 * spin_ratio * pass_spin_accel_l;
                let signed = front.tangential_m_s2 * ratio + 0.5 * (sum_ends + lip * h_s) / cos_b;
                if signed.is_finite() {
                    tangential = tangential.min(signed);
                }
            }
            // A speed differs from its mean over the step, and from the mean of its end
            // values, by at most sup |v̇| h/2.
            let slack = 0.5 * h_s * tangential;
            let by_ends = (0.5 * (rear_ends.0 + rear_ends.1) + slack).min(rear_mean + slack);
            v_rear = if by_ends.is_finite() {
                v_ratio.min(by_ends)
            } else {
                v_ratio
            };
            spin = ((v_front * sin_a + v_rear * sin_b) / spacing).min(spin);
            let turns = turn_bounds(spin, v_rear, angle_accels);
            let spin_accel = spin_accel_l(tangential, v_rear, sin_a, sin_b, turns) / spacing;
            bound = Some((tangential, spin_accel));
            if bend.one_segment {
                let rate = bend.max_curvature_rate_per_m2;
                let accel_a = spin_accel + rate * v_front * v_front + kappa * front.tangential_m_s2;
                let accel_b = spin_accel + rate * v_rear * v_rear + kappa * tangential;
                if accel_a.is_finite() && accel_b.is_finite() {
                    angle_accels = Some((accel_a, accel_b));
                }
            }
        }
        let Some((rear_tangential, spin_accel)) = bound else {
            return false;
        };
        let accel = |speed: f64, tangential: f64| tangential + speed * speed * kappa;
        let (accel_front, accel_rear) = (
            accel(v_front, front.tangential_m_s2),
            accel(v_rear, rear_tangential),
        );
        let bench = BenchRates {
            spin_rad_s: spin,
            spin_accel_rad_s2: spin_accel,
            centre_speed_m_s: 0.5 * (v_front + v_rear),
            centre_accel_m_s2: 0.5 * (accel_front + accel_rear),
            turned_rad,
        };
        let finite = [
            v_rear,
            rear_tangential,
            bench.spin_rad_s,
            bench.spin_accel_rad_s2,
            bench.centre_accel_m_s2,
        ]
        .iter()
        .all(|v| v.is_finite());
        if !finite {
            return false;
        }
        self.handles.push(HandleRates {
            speed_m_s: v_rear,
            tangential_m_s2: rear_tangential,
        });
        self.benches.push(bench);
        true
    }
}

/// Exact values at one end of a step, for bench `k`, of the terms that nearly cancel on a
/// coil: X = v_f²κ_f e·N_f + ω²L − v_r²κ_r e·N_r, Y = v_f²κ_f cos α − v_r²κ_r cos β and the
/// angles' rates α̇ = κ_f v_f − ω, β̇ = κ_r v_r − ω (signed; a sum of two ends' magnitudes when
/// built from two of them).
#[derive(Clone, Copy, Debug)]
struct EndTerms {
    x: f64,
    y: f64,
    turns: [f64; 2],
}

impl EndTerms {
    fn at(at: &StepEnd<'_>, k: usize, head_m_s: f64, spacing_m: f64) -> Self {
        let e = at.rects[k].axis;
        let (tf, tr) = (at.tangents[k], at.tangents[k + 1]);
        let (vf, vr) = (
            head_m_s * at.speed_ratios[k],
            head_m_s * at.speed_ratios[k + 1],
        );
        let (kf, kr) = (at.curvatures_per_m[k], at.curvatures_per_m[k + 1]);
        let omega = e.perp().dot(tf * vf - tr * vr) / spacing_m;
        Self {
            x: vf * vf * kf * e.dot(tf.perp()) + omega * omega * spacing_m
                - vr * vr * kr * e.dot(tr.perp()),
            y: vf * vf * kf * e.dot(tf) - vr * vr * kr * e.dot(tr),
            turns: [kf * vf - omega, kr * vr - omega],
        }
    }
}

/// Bounds of a nonnegative angle over a step from its end values and the most it can move in
/// the step, capped at `cap`.
#[inline]
fn within(at_start: f64, at_end: f64, swing: f64, cap: f64) -> (f64, f64) {
    let lo = (0.5 * (at_start + at_end - swing))
        .max(0.0)
        .min(at_start.min(at_end));
    let hi = (0.5 * (at_start + at_end + swing))
        .min(cap)
        .max(at_start.max(at_end));
    (lo, hi)
}

/// Bounds (least, largest) of |θ| over a step, from the exact signed values `at_start` and
/// `at_end` of θ and `sag`, the most θ strays outside the interval between them (sup|θ̈| h²/8
/// for a chord in time or station; sup|θ̇| h/2 for a value from its rate).
#[inline]
pub(super) fn curved_within(at_start: f64, at_end: f64, sag: f64) -> (f64, f64) {
    let (lo, hi) = (at_start.min(at_end) - sag, at_start.max(at_end) + sag);
    let abs_lo = if lo <= 0.0 && hi >= 0.0 {
        0.0
    } else {
        lo.abs().min(hi.abs())
    };
    (abs_lo, lo.abs().max(hi.abs()))
}

/// One bench of a pair as the turning-frame bound reads it: its outline at the two ends, its
/// rates over the step and how far any of its points can move (the first-order bound).
#[derive(Clone, Copy, Debug)]
pub(super) struct PairSide<'a> {
    pub(super) start: &'a Rect,
    pub(super) end: &'a Rect,
    pub(super) rates: BenchRates,
    pub(super) displacement_m: f64,
}

/// A lower bound of the signed distance of `x` and `y` throughout a step of `h_s` seconds,
/// from the gaps along the four axes fixed to either bench (see the module doc): the best
/// of the four, or the first found above `level_m`.
pub(super) fn turning_frame_lower_bound_m(
    x: PairSide<'_>,
    y: PairSide<'_>,
    h_s: f64,
    level_m: f64,
) -> f64 {
    // Below π/2 of turn each, the end directions unwrap to the true turns (their mean spins),
    // and the relative turn of the two is the difference of their own.
    if (x.rates.spin_rad_s + y.rates.spin_rad_s) * h_s >= std::f64::consts::FRAC_PI_2 || h_s <= 0.0
    {
        return f64::NEG_INFINITY;
    }
    let spin_accel = x.rates.spin_accel_rad_s2 + y.rates.spin_accel_rad_s2;
    // The other bench's direction, measured from the frame's axis, strays from the interval
    // between its end values by at most this (its second derivative is below `spin_accel`).
    let wobble_rad = spin_accel * h_s * h_s / 8.0;
    let (d0, d1) = (y.start.centre - x.start.centre, y.end.centre - x.end.centre);
    // What the four axes share: how far the centres can be apart and how fast they part.
    let reach = d0.length() + x.displacement_m + y.displacement_m;
    // A rate differs from its mean over the step by at most its derivative's bound times h/2.
    let rel_accel = x.rates.centre_accel_m_s2 + y.rates.centre_accel_m_s2;
    let rel_speed = ((d1 - d0).length() / h_s + 0.5 * h_s * rel_accel)
        .min(x.rates.centre_speed_m_s + y.rates.centre_speed_m_s);
    let rel_turn_rad = y.rates.turned_rad - x.rates.turned_rad;
    let turn_rate = (rel_turn_rad.abs() / h_s + 0.5 * h_s * spin_accel)
        .min(x.rates.spin_rad_s + y.rates.spin_rad_s);
    let shared = Shared {
        wobble_rad,
        wobble: DVec2::from_angle(wobble_rad),
        turn_rate_rad_s: turn_rate,
        spin_accel,
        h_s,
    };
    let seen = [
        (x, y, (d0, d1), rel_turn_rad),
        (y, x, (-d0, -d1), -rel_turn_rad),
    ]
    .map(|(frame, other, (d0, d1), turn_rad)| {
        let f = frame.rates;
        let spin = (f.turned_rad.abs() / h_s + 0.5 * h_s * f.spin_accel_rad_s2).min(f.spin_rad_s);
        Seen {
            frame,
            other,
            d0,
            d1,
            turn_rad,
            m_q: (f.spin_accel_rad_s2 + spin * spin) * reach + 2.0 * spin * rel_speed + rel_accel,
        }
    });
    // The axes in the order of their gaps at the start (x's length and width, then y's):
    // the widest usually bounds best, and once one clears the level the rest need no look.
    let gaps = sat_axis_gaps_m(x.start, y.start);
    let mut order = [0usize, 1, 2, 3];
    order.sort_unstable_by(|&a, &b| gaps[b].total_cmp(&gaps[a]));
    let mut best = f64::NEG_INFINITY;
    for axis in order {
        best = best.max(axis_bound(&seen[axis / 2], axis % 2 == 1, &shared));
        if best > level_m {
            break;
        }
    }
    best
}

/// What the four axis bounds of one pair and step share.
#[derive(Clone, Copy)]
struct Shared {
    /// sup|γ̈| h²/8, and the unit vector at that angle.
    wobble_rad: f64,
    wobble: DVec2,
    /// Bound of |γ̇|, the pair's relative turning rate.
    turn_rate_rad_s: f64,
    /// Bound of |γ̈|, the sum of the two benches' spin accelerations.
    spin_accel: f64,
    h_s: f64,
}

/// The pair seen from one of its benches, `frame`: the other's centre relative to the frame's
/// at the two ends, the other's turn relative to the frame and the bound of q̈.
#[derive(Clone, Copy)]
struct Seen<'a> {
    frame: PairSide<'a>,
    other: PairSide<'a>,
    d0: DVec2,
    d1: DVec2,
    turn_rad: f64,
    m_q: f64,
}

/// The bound along one axis fixed to `seen.frame`: its width direction if `across`, else its
/// length.
fn axis_bound(seen: &Seen<'_>, across: bool, shared: &Shared) -> f64 {
    let Seen {
        frame,
        other,
        d0,
        d1,
        turn_rad,
        m_q,
    } = *seen;
    let h_s = shared.h_s;
    let axis = |r: &Rect| if across { r.axis.perp() } else { r.axis };
    let (u0, u1) = (axis(frame.start), axis(frame.end));
    // The axis keeps, fixed to the bench, the orientation it had at the start.
    let sign = if u0.dot(d0) >= 0.0 { 1.0 } else { -1.0 };
    let (q0, q1) = (sign * u0.dot(d0), sign * u1.dot(d1));
    let q_min = chord_less_parabola_min(q0, q1, 0.5 * m_q * h_s * h_s);
    let own = if across {
        frame.start.half_width_m
    } else {
        frame.start.half_length_m
    };
    // The other's direction measured from the axis, as (cos γ, sin γ), at the start and at
    // the end; γ turns by `turn_rad` in between.
    let at = |u: DVec2, e: DVec2| DVec2::new(u.dot(e), u.perp_dot(e));
    let (r0, r1) = (at(u0, other.start.axis), at(u1, other.end.axis));
    // The ends of the interval γ keeps to, widened by the wobble on either side.
    let (lo, hi) = if turn_rad >= 0.0 { (r0, r1) } else { (r1, r0) };
    let wobble = shared.wobble;
    let (lo, hi) = (
        DVec2::new(wobble.x, -wobble.y).rotate(lo),
        wobble.rotate(hi),
    );
    let extent =
        |r: DVec2| other.start.half_length_m * r.x.abs() + other.start.half_width_m * r.y.abs();
    let rho = other.start.circumradius_m();
    let other_extent =
        0.5 * (extent(lo) + extent(hi) + rho * (turn_rad.abs() + 2.0 * shared.wobble_rad));
    // The same gap as one function (see the module doc): it keeps a gap that closes as the
    // benches turn from losing the turn's first-order change of the extent.
    let turn_rate = shared.turn_rate_rad_s;
    let m_gap = m_q + rho * (turn_rate * turn_rate + shared.spin_accel);
    let whole = chord_less_parabola_min(
        q0 - own - extent(r0),
        q1 - own - extent(r1),
        0.5 * m_gap * h_s * h_s,
    );
    let bound = (q_min - own - other_extent).max(whole);
    if bound.is_finite() {
        bound
    } else {
        f64::NEG_INFINITY
    }
}

/// The smallest value over τ ∈ [0, 1] of the chord from `q0` to `q1` less `m` τ(1 − τ), with
/// `m` = M h²/2 ≥ 0: the least a function with |q̈| ≤ M can reach between those end values.
#[inline]
fn chord_less_parabola_min(q0: f64, q1: f64, m: f64) -> f64 {
    let rise = q1 - q0;
    let at = |tau: f64| q0 + rise * tau - m * tau * (1.0 - tau);
    let mut best = q0.min(q1);
    if m > 0.0 {
        let tau = ((m - rise) / (2.0 * m)).clamp(0.0, 1.0);
        best = best.min(at(tau));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::Formation;
    use crate::collide::separation;
    use crate::contact::station_rates::EndShape;
    use crate::solve::perform::Performance;
    use crate::{CoilIn, RouteDescription};
    use glam::DVec2;

    /// One moment of a motion, as the certificate reads it, with the handles' positions and
    /// speeds the checks below compare against.
    struct Moment {
        points: Vec<crate::route::RoutePoint>,
        stations_m: Vec<f64>,
        tangents: Vec<DVec2>,
        speed_ratios: Vec<f64>,
        curvatures_per_m: Vec<f64>,
        rects: Vec<Rect>,
        shapes: Vec<EndShape>,
        speeds_m_s: Vec<f64>,
        time_s: f64,
    }

    impl Moment {
        fn at(motion: &Motion, time_s: f64) -> Self {
            let mut f = Formation::new(&motion.dragon);
            motion.place(&mut f, time_s).expect("placeable");
            let hs = f.handles();
            let curvatures_per_m: Vec<f64> = hs
                .iter()
                .map(|h| motion.route.curvature_per_m(h.at))
                .collect();
            let rects: Vec<Rect> = (0..motion.dragon.benches())
                .map(|b| f.outline(&motion.dragon, b))
                .collect();
            let shapes = (0..motion.dragon.benches())
                .map(|b| {
                    EndShape::of(
                        rects[b].axis,
                        (hs[b].tangent, hs[b + 1].tangent),
                        (curvatures_per_m[b], curvatures_per_m[b + 1]),
                        motion.dragon.spacing_m(b),
                    )
                })
                .collect();
            Self {
                points: hs.iter().map(|h| h.at).collect(),
                stations_m: hs.iter().map(|h| motion.route.sigma_m(h.at)).collect(),
                tangents: hs.iter().map(|h| h.tangent).collect(),
                speed_ratios: hs.iter().map(|h| h.speed_ratio).collect(),
                curvatures_per_m,
                rects,
                shapes,
                speeds_m_s: hs
                    .iter()
                    .map(|h| h.speed_ratio * motion.head_speed_m_s)
                    .collect(),
                time_s,
            }
        }

        fn end(&self) -> StepEnd<'_> {
            StepEnd {
                time_s: self.time_s,
                points: &self.points,
                stations_m: &self.stations_m,
                tangents: &self.tangents,
                speed_ratios: &self.speed_ratios,
                curvatures_per_m: &self.curvatures_per_m,
                shapes: &self.shapes,
                near: None,
                rects: &self.rects,
            }
        }
    }

    /// The contest coil, and the whole contest route with its S-turn, with moments to step
    /// from on each.
    fn motions() -> Vec<(Motion, Vec<f64>)> {
        let (route, firsts) = RouteDescription::contest().build_indexed().expect("route");
        let whole = Performance {
            route,
            dragon: CoilIn::CONTEST.dragon,
            head_speed_m_s: 1.0,
            clock_segment: firsts[1],
            max_handle_speed_m_s: 2.0,
            span_s: None,
        };
        let (t0, t1) = whole.span_s().expect("a span");
        let along = |f: f64| t0 + f * (t1 - t0 - 2.0);
        vec![
            (CoilIn::CONTEST.motion(), vec![0.0, 150.0, 300.0, 405.0]),
            (
                whole.motion(),
                vec![
                    along(0.0),
                    along(0.3),
                    along(0.49),
                    along(0.5),
                    along(0.52),
                    along(0.7),
                ],
            ),
        ]
    }

    /// Over dense samples of steps on the contest coil and through its S-turn: every handle's
    /// speed and acceleration, every bench's spin and centre acceleration stay within the
    /// bounds, down the whole chain, and the turning-frame bound of every near pair stays
    /// below its true distance.
    #[test]
    fn the_bounds_hold_inside_sampled_steps() {
        let mut checked_pairs = 0usize;
        let mut bounded = 0usize;
        let mut tail_bounded = 0usize;
        for (motion, times) in motions() {
            let n = motion.dragon.benches();
            for &t0 in &times {
                for &h in &[0.01, 0.1, 0.4, 1.5] {
                    let (start, end) = (Moment::at(&motion, t0), Moment::at(&motion, t0 + h));
                    let mut rates = StepRates::default();
                    let benches: Vec<Option<BenchRates>> = (0..n)
                        .map(|k| rates.bench(&motion, start.end(), end.end(), h, k))
                        .collect();
                    // Each sample with a moment either side, for rates by central differences.
                    let dt = 1e-4;
                    let samples: Vec<[Moment; 3]> = (0..=100)
                        .map(|i| {
                            let t = t0 + h * f64::from(i) / 100.0;
                            [-dt, 0.0, dt].map(|d| Moment::at(&motion, t + d))
                        })
                        .collect();
                    for (k, b) in benches.iter().enumerate() {
                        let Some(b) = b else { continue };
                        bounded += 1;
                        if k >= 100 {
                            tail_bounded += 1;
                        }
                        let handle = rates.handles[k + 1];
                        for [before, m, after] in &samples {
                            let speed = m.speeds_m_s[k + 1];
                            assert!(
                                speed <= handle.speed_m_s * (1.0 + 1e-9) + 1e-12,
                                "speed {speed} > {handle:?}"
                            );
                            let tangential = (after.speeds_m_s[k + 1] - before.speeds_m_s[k + 1])
                                .abs()
                                / (2.0 * dt);
                            assert!(
                                tangential <= handle.tangential_m_s2 * 1.01 + 1e-6,
                                "handle {}: v̇ {tangential} > {handle:?}",
                                k + 1
                            );
                            // Accelerations from the exact velocities a moment either side:
                            // second differences of positions drown in the placement's
                            // rounding once the bounds are tight.
                            let velocity = |x: &Moment, h: usize| x.tangents[h] * x.speeds_m_s[h];
                            let centre_v = |x: &Moment| 0.5 * (velocity(x, k) + velocity(x, k + 1));
                            let c_acc = (centre_v(after) - centre_v(before)).length() / (2.0 * dt);
                            assert!(
                                c_acc <= b.centre_accel_m_s2 * 1.01 + 1e-6,
                                "bench {k} at {}: centre acceleration {c_acc} > {b:?}",
                                m.time_s
                            );
                            let c_speed = centre_v(m).length();
                            assert!(
                                c_speed <= b.centre_speed_m_s * (1.0 + 1e-9) + 1e-12,
                                "bench {k}: centre speed {c_speed} > {b:?}"
                            );
                            let spin = signed_angle_rad(before.rects[k].axis, after.rects[k].axis)
                                .abs()
                                / (2.0 * dt);
                            assert!(
                                spin <= b.spin_rad_s * (1.0 + 1e-6) + 1e-9,
                                "bench {k}: spin {spin} > {b:?}"
                            );
                            let omega = |x: &Moment| {
                                x.rects[k]
                                    .axis
                                    .perp()
                                    .dot(velocity(x, k) - velocity(x, k + 1))
                                    / motion.dragon.spacing_m(k)
                            };
                            let spin_acc = (omega(after) - omega(before)).abs() / (2.0 * dt);
                            assert!(
                                spin_acc <= b.spin_accel_rad_s2 * 1.01 + 1e-6,
                                "bench {k}: spin acceleration {spin_acc} > {b:?}"
                            );
                        }
                    }
                    for i in 0..n {
                        for j in i + 2..n {
                            let (Some(a), Some(b)) = (benches[i], benches[j]) else {
                                continue;
                            };
                            if separation(&start.rects[i], &start.rects[j]).distance_m > 3.0 {
                                continue;
                            }
                            let truth = samples
                                .iter()
                                .map(|[_, m, _]| separation(&m.rects[i], &m.rects[j]).distance_m)
                                .fold(f64::INFINITY, f64::min);
                            if truth > 1.0 {
                                continue;
                            }
                            let moved = |k: usize| {
                                samples
                                    .iter()
                                    .flat_map(|[_, m, _]| {
                                        let (c0, c1) =
                                            (start.rects[k].corners(), m.rects[k].corners());
                                        (0..4).map(move |c| (c1[c] - c0[c]).length())
                                    })
                                    .fold(0.0, f64::max)
                                    * 1.5
                                    + 0.01
                            };
                            let side = |k: usize, rates| PairSide {
                                start: &start.rects[k],
                                end: &end.rects[k],
                                rates,
                                displacement_m: moved(k),
                            };
                            let bound = turning_frame_lower_bound_m(
                                side(i, a),
                                side(j, b),
                                h,
                                f64::INFINITY,
                            );
                            assert!(
                                bound <= truth + 1e-9,
                                "pair ({i}, {j}) from {t0} s over {h} s: bound {bound} > {truth}"
                            );
                            checked_pairs += 1;
                        }
                    }
                }
            }
        }
        assert!(
            bounded > 5_000 && tail_bounded > 2_000 && checked_pairs > 2_000,
            "{bounded} benches ({tail_bounded} from the 100th on), {checked_pairs} pairs checked"
        );
    }

    /// Every bench's swept box holds its outline at dense samples inside steps on the contest
    /// coil and through its S-turn, down the whole chain.
    #[test]
    fn swept_boxes_hold_the_benches_inside_sampled_steps() {
        let mut held = 0usize;
        for (motion, times) in motions() {
            let n = motion.dragon.benches();
            for &t0 in &times {
                for &h in &[0.01, 0.1, 0.4, 1.5, 4.0] {
                    let (start, end) = (Moment::at(&motion, t0), Moment::at(&motion, t0 + h));
                    let mut rates = StepRates::default();
                    let mut boxes = Vec::new();
                    let unbounded = vec![f64::INFINITY; n];
                    crate::contact::certify::swept_boxes(
                        &mut boxes,
                        &motion,
                        (start.end(), end.end()),
                        n,
                        Some(&mut rates),
                        &unbounded,
                        0.0,
                    );
                    let finite: Vec<usize> = (0..n).filter(|&k| boxes[k].1.is_finite()).collect();
                    held += finite.len();
                    for i in 0..=50 {
                        let m = Moment::at(&motion, t0 + h * f64::from(i) / 50.0);
                        for &k in &finite {
                            let (lo, hi) = boxes[k];
                            for c in m.rects[k].corners() {
                                assert!(
                                    c.x >= lo.x - 1e-12
                                        && c.y >= lo.y - 1e-12
                                        && c.x <= hi.x + 1e-12
                                        && c.y <= hi.y + 1e-12,
                                    "bench {k} from {t0} s over {h} s: corner {c} outside {lo} to {hi}"
                                );
                            }
                        }
                    }
                }
            }
        }
        assert!(held > 5_000, "{held} boxes checked");
    }

    #[test]
    fn the_parabola_minimum_is_the_least_of_dense_samples() {
        for &(q0, q1, m) in &[
            (1.0, 0.5, 0.3),
            (0.2, 0.9, 2.0),
            (0.0, 0.0, 1.0),
            (1.0, 1.0, 0.0),
        ] {
            let exact = chord_less_parabola_min(q0, q1, m);
            let dense = (0..=10_000)
                .map(|i| {
                    let t = f64::from(i) / 10_000.0;
                    q0 + (q1 - q0) * t - m * t * (1.0 - t)
                })
                .fold(f64::INFINITY, f64::min);
            assert!(
                exact <= dense + 1e-12 && dense - exact < 1e-7,
                "{exact} vs {dense}"
            );
        }
    }

    #[test]
    fn angle_bounds_hold_the_end_values() {
        let (lo, hi) = within(0.2, 0.3, 0.15, 1.0);
        assert!(lo <= 0.2 && hi >= 0.3 && (lo - 0.175).abs() < 1e-12);
        let (lo, hi) = within(0.2, 0.24, 0.1, 0.25);
        assert!(lo <= 0.2 && hi == 0.25);
    }
}
