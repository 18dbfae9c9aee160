//! A bench's rates over a step from its own geometry: within one segment of the route, a
//! bench's shape against the route (the angles between its chord and the tangents at its two
//! handles) is a function of its front handle's station alone, with derivatives bounded by
//! the route's curvature and curvature rate. Bounding those angles in station, where the step
//! gives exact values at both ends of a known station range, keeps the rear handle's speed
//! ratio as tight as the route is smooth, so bounds carried bench after bench down a long
//! chain grow by the true speed ratios, not by a compounding slack.
//!
//! # The bench as a function of its front station
//!
//! Let s be the front handle's station and g(s) the rear's, with the chord e of length L,
//! of direction θ, making signed angles α (to the front tangent) and β (to the rear
//! tangent). Differentiating x(s) − x(g(s)) = L e along e and e⊥:
//!
//! - g′ = cos α / cos β, the rear's speed over the front's;
//! - θ′ = sin(α − β) / (L cos β);
//! - α′ = κ(s) − θ′, β′ = κ(g) g′ − θ′, so α′ − β′ = κ(s) − κ(g) g′;
//! - g″ = (−sin α α′ cos β + cos α sin β β′) / cos²β;
//! - θ″ = (cos(α − β)(α′ − β′) cos β + sin(α − β) sin β β′) / (L cos²β);
//! - α″ = κ′(s) − θ″, β″ = κ′(g) g′² + κ(g) g″ − θ″.
//!
//! On a circle α′ = β′ = 0 and g′ = 1; on a slowly tightening coil they stay close.
//!
//! # Bounds over the step
//!
//! Over the step the front station covers [a, b], known exactly from the two ends (every
//! handle moves forwards, which the first-order certificate has shown), and the stretch from
//! the rear's first station to the front's last lies on one segment with |κ| ≤ κ̂ and
//! |κ′| ≤ κ̂′. Start from the cone of the stretch's tangents (|α|, |β| ≤ ψ) and crude rate
//! bounds. Each pass bounds |α″| and |β″| from the current bounds, then:
//!
//! - α lies within sup|α″| (b − a)²/8 of the chord through its exact end values;
//! - α′ lies within sup|α″| (b − a)/2 of the interval between its exact end values (each
//!   end's value, less the largest change over the distance from that end);
//!
//! the same for β and for α′ − β′, and each pass keeps the tighter of the old and the new.
//! Every bound is valid, so none of this is circular.
//!
//! # From station to time
//!
//! With ṡ the front's speed and s̈ its acceleration along the route, the rear has speed g′ṡ
//! and acceleration g″ṡ² + g′s̈; the bench spins at ω = θ′ṡ with ω̇ = θ″ṡ² + θ′s̈. A
//! handle's acceleration is s̈ along the tangent and κṡ² across it. So sup-bounds of the
//! front's speed and acceleration give the rear's and the bench's, one bench after the other
//! from the head, which keeps its speed.
//!
//! Every bound is checked to be finite where it is formed; one that is not bounds nothing.

use glam::DVec2;

use crate::route::Bend;

use super::certify::StepEnd;
use super::curvature_bound::{BenchRates, HandleRates, MIN_COS, curved_within};

/// How many times the angles and their rates are bounded from each other.
const PASSES: usize = 3;

/// A bench's shape against the route at one moment: the signed angles from its chord to the
/// tangents at its front and rear handles, and their rates per metre of the front's station.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct EndShape {
    alpha: f64,
    beta: f64,
    alpha_rate: f64,
    beta_rate: f64,
}

impl EndShape {
    /// The shape of a bench of spacing `spacing_m` and unit direction `e` (rear to front),
    /// with unit tangents `tf`, `tr` and signed curvatures `kf`, `kr` at its handles.
    pub(super) fn of(
        e: DVec2,
        (tf, tr): (DVec2, DVec2),
        (kf, kr): (f64, f64),
        spacing_m: f64,
    ) -> Self {
        let (cos_a, sin_a) = (e.dot(tf), e.perp_dot(tf));
        let (cos_b, sin_b) = (e.dot(tr), e.perp_dot(tr));
        let (alpha, beta) = (sin_a.atan2(cos_a), sin_b.atan2(cos_b));
        // θ′ = sin(α − β) / (L cos β) and g′ = cos α / cos β, from the products.
        let theta_rate = (sin_a * cos_b - cos_a * sin_b) / (spacing_m * cos_b);
        let ratio = cos_a / cos_b;
        Self {
            alpha,
            beta,
            alpha_rate: kf - theta_rate,
            beta_rate: kr * ratio - theta_rate,
        }
    }
}

/// Bench `k`'s rates over the step from `start` to `end` (`h_s` seconds), given its front
/// handle's, when the stretch `bend` it covers lies on one segment: the rear handle's rates
/// and the bench's. `None` where the bench's shape is not bounded (a rear angle near a right
/// angle, or a bound that is not finite). The bench's `turned_rad` is left for the caller.
#[allow(clippy::too_many_arguments)]
pub(super) fn bench_by_station(
    front: HandleRates,
    start: StepEnd<'_>,
    end: StepEnd<'_>,
    k: usize,
    spacing_m: f64,
    bend: &Bend,
    head_m_s: f64,
    h_s: f64,
) -> Option<(HandleRates, BenchRates)> {
    let kappa = bend.max_curvature_per_m;
    let kappa_rate = bend.max_curvature_rate_per_m2;
    let x = 0.5 * kappa * spacing_m;
    if !(bend.one_segment && kappa.is_finite() && kappa_rate.is_finite() && x < 1.0) {
        return None;
    }
    // The cone of the stretch's tangents and the stretch's arc length (Schur).
    let psi = 2.0 * x.asin();
    let arc_m = if kappa > 0.0 { psi / kappa } else { spacing_m };
    let span_m = (end.stations_m[k] - start.stations_m[k]).max(0.0);
    let (e0, e1) = (start.shapes[k], end.shapes[k]);
    // |α|, |β| as (least, largest); |α′|, |β′|, |α′ − β′| as largest.
    let (mut alpha, mut beta): ((f64, f64), (f64, f64)) = ((0.0, psi), (0.0, psi));
    let mut alpha_rate = f64::INFINITY;
    let mut beta_rate = f64::INFINITY;
    let mut rate_gap = f64::INFINITY;
    let mut shape = None;
    for _ in 0..PASSES {
        let cos_b = beta.1.cos();
        if beta.1 >= std::f64::consts::FRAC_PI_2 || cos_b <= MIN_COS {
            return None;
        }
        let ratio_hi = alpha.0.cos() / cos_b;
        let ratio_lo = alpha.1.cos() / beta.0.cos();
        let sin_gap = (alpha.1 + beta.1).min(1.0);
        let theta_rate = (sin_gap / (spacing_m * cos_b)).min(kappa + alpha_rate);
        // Crude rate bounds from the geometry alone, before the ends have tightened them.
        alpha_rate = alpha_rate.min(kappa + theta_rate);
        beta_rate = beta_rate.min(kappa * ratio_hi + theta_rate);
        rate_gap = rate_gap
            .min(alpha_rate + beta_rate)
            .min(kappa_rate * arc_m + kappa * (ratio_hi - 1.0).max(1.0 - ratio_lo));
        let ratio_rate = (alpha.1.sin() * alpha_rate + beta.1.sin() * beta_rate) / (cos_b * cos_b);
        let theta_accel =
            (rate_gap + sin_gap * beta.1.sin() * beta_rate) / (spacing_m * cos_b * cos_b);
        let alpha_accel = kappa_rate + theta_accel;
        let beta_accel = kappa_rate * ratio_hi * ratio_hi + kappa * ratio_rate + theta_accel;
        if !(alpha_accel.is_finite() && beta_accel.is_finite()) {
            return None;
        }
        shape = Some((ratio_hi, ratio_rate, theta_rate, theta_accel));
        let sag = span_m * span_m / 8.0;
        let a = curved_within(e0.alpha, e1.alpha, alpha_accel * sag);
        let b = curved_within(e0.beta, e1.beta, beta_accel * sag);
        alpha = (alpha.0.max(a.0), alpha.1.min(a.1));
        beta = (beta.0.max(b.0), beta.1.min(b.1));
        let half = 0.5 * span_m;
        let rate = |r0: f64, r1: f64, accel: f64| curved_within(r0, r1, accel * half).1;
        alpha_rate = alpha_rate.min(rate(e0.alpha_rate, e1.alpha_rate, alpha_accel));
        beta_rate = beta_rate.min(rate(e0.beta_rate, e1.beta_rate, beta_accel));
        rate_gap = rate_gap.min(rate(
            e0.alpha_rate - e0.beta_rate,
            e1.alpha_rate - e1.beta_rate,
            alpha_accel + beta_accel,
        ));
    }
    let (ratio_hi, ratio_rate, theta_rate, theta_accel) = shape?;
    // From station to time (see the module doc).
    let (v_f, a_f) = (front.speed_m_s, front.tangential_m_s2);
    let tangential = ratio_rate * v_f * v_f + ratio_hi * a_f;
    // A speed differs from its mean over the step, and from the mean of its end values, by
    // at most sup |v̇| h/2.
    let slack = 0.5 * h_s * tangential;
    let ends = 0.5 * head_m_s * (start.speed_ratios[k + 1] + end.speed_ratios[k + 1]);
    let mean = (end.stations_m[k + 1] - start.stations_m[k + 1]).max(0.0) / h_s;
    let mut v_r = ratio_hi * v_f;
    for by_ends in [ends + slack, mean + slack] {
        if by_ends.is_finite() {
            v_r = v_r.min(by_ends);
        }
    }
    let accel = |v: f64, tangential: f64| tangential + kappa * v * v;
    let bench = BenchRates {
        spin_rad_s: theta_rate * v_f,
        spin_accel_rad_s2: theta_accel * v_f * v_f + theta_rate * a_f,
        centre_speed_m_s: 0.5 * (v_f + v_r),
        centre_accel_m_s2: 0.5 * (accel(v_f, a_f) + accel(v_r, tangential)),
        turned_rad: 0.0,
    };
    let rear = HandleRates {
        speed_m_s: v_r,
        tangential_m_s2: tangential,
    };
    let finite = [
        v_r,
        tangential,
        bench.spin_rad_s,
        bench.spin_accel_rad_s2,
        bench.centre_speed_m_s,
        bench.centre_accel_m_s2,
    ]
    .iter()
    .all(|v| v.is_finite());
    finite.then_some((rear, bench))
}
