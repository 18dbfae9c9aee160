//! Question 5: the largest head speed for which no handle on the turnaround route moves faster
//! than a limit.
//!
//! # The ratio is a function of the head's position
//!
//! Handle positions depend only on where the head is on the route, and every velocity is the
//! head speed times a rate-free ratio (the rigid-bench identity). So the largest handle speed
//! at head speed v is v·F(σ), with F(σ) the largest |ratio| of the formation whose head is at
//! route σ, and v_max = limit / max F.
//!
//! # The range, and why it suffices
//!
//! F is maximised over σ ∈ [0, σ_exit]: from the head entering the turn until the tail's rear
//! handle leaves it ([`Turnaround::passage_sigma_m`]). Before σ = 0 and after σ_exit every
//! handle rides one spiral, and the ratio there is the plain spiral's: on the coil-in spiral
//! each follower is slower than its predecessor (the rear handle is the outer one, where the
//! spiral is flatter, so the bench meets its tangent at a smaller angle: τ_rear·e > τ_front·e),
//! and F = 1, the head. After σ_exit the dragon coils out and straightens, and its ratios fall
//! towards 1 as the radii grow. Both facts are checked in the tests, beyond the range.
//!
//! The same argument cuts each evaluation short: once a handle and its predecessor both ride
//! the coil-in spiral, every handle behind is slower still, so the formation is placed only
//! up to there.
//!
//! A turn on which the chain jumps ([`first_jump`]) has no finite maximum: the speed ratio of
//! the jumping handle grows without bound as its grip vanishes. Such a turn is refused.
//!
//! # Scan, certificate and refinement
//!
//! F is continuous (positions and tangents are continuous at the joins) and piecewise smooth,
//! with kinks wherever a handle crosses a join. It is sampled every `scan_step_m`; the largest
//! slope seen between samples, doubled, serves as a Lipschitz constant Λ. Between samples
//! F ≤ (F_k + F_{k+1})/2 + Λh/2. Every interval whose bound beats the best refined value is
//! refined: sampled 16 times more finely, and golden-section search ([`golden_max`], which
//! needs unimodality, not smoothness, so kinks are fine) runs on the neighbours of the best
//! fine sample, to 1e-10 m in σ. The maximum is thereby found to ~1e-10 relative, well within
//! the 1e-8 required of v_max.

pub use crate::chain::RatioPeak;
use crate::chain::RatioScan;
use crate::error::{InputError, Quantity, Role, Subject, positive};
use crate::roots::golden_max;
use crate::solve::turnaround::{Obstacle, Turnaround, first_jump};

/// Default scan step of the head's route position, in metres.
pub const SCAN_STEP_M: f64 = 0.25;

/// Argument tolerance of the golden-section refinement, in metres of route.
pub const REFINE_TOL_M: f64 = 1e-10;

/// The answer to question 5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaxSpeed {
    /// The handle-speed limit.
    pub limit_m_s: f64,
    /// The largest head speed that keeps every handle within the limit.
    pub head_speed_m_s: f64,
    /// The largest handle-to-head speed ratio along the route.
    pub max_ratio: f64,
    /// Head route σ where it occurs.
    pub head_sigma_m: f64,
    /// When it occurs on the question-4 clock at a head speed of 1 m/s.
    pub time_s: f64,
    /// The handle (0-based) that reaches it.
    pub handle: usize,
    /// The head positions searched: the passage of the dragon through the turn.
    pub range_sigma_m: (f64, f64),
    /// The scan step.
    pub scan_step_m: f64,
    /// The Lipschitz constant used in the certificate, per metre.
    pub lipschitz_per_m: f64,
    /// Formations (prefixes) placed in all.
    pub evaluations: usize,
}

fn place_error(sigma: f64) -> InputError {
    InputError::new(
        Quantity::new(Subject::Turnaround, Role::Radius),
        format!("the dragon cannot be placed with its head at route position {sigma} m"),
    )
}

/// The largest head speed on `setup`'s route for which no handle exceeds `limit_m_s`.
pub fn max_head_speed(setup: &Turnaround, limit_m_s: f64) -> Result<MaxSpeed, InputError> {
    max_head_speed_with_step(setup, limit_m_s, SCAN_STEP_M)
}

/// [`max_head_speed`] with a chosen scan step.
pub fn max_head_speed_with_step(
    setup: &Turnaround,
    limit_m_s: f64,
    scan_step_m: f64,
) -> Result<MaxSpeed, InputError> {
    positive(
        Quantity::new(Subject::Turnaround, Role::HandleSpeedLimit),
        limit_m_s,
    )?;
    positive(Quantity::new(Subject::SpeedScan, Role::Step), scan_step_m)?;
    setup.validate()?;
    if let Some(j) = first_jump(setup)? {
        return Err(InputError::new(
            Quantity::new(Subject::Turnaround, Role::Ratio),
            format!(
                "the chain cannot follow this turn continuously, so handle speeds are unbounded: {}",
                Obstacle::Jump(j)
            ),
        ));
    }
    let route = setup.geometry()?.route();
    let (from, to) = setup.passage_sigma_m()?;
    let mut eval = RatioScan::with_cut(&route, &setup.dragon, true);
    let (best, h, lipschitz) = certified_peak(&mut eval, from, to, scan_step_m)?;
    Ok(MaxSpeed {
        limit_m_s,
        head_speed_m_s: limit_m_s / best.ratio,
        max_ratio: best.ratio,
        head_sigma_m: best.head_sigma_m,
        time_s: best.head_sigma_m,
        handle: best.handle,
        range_sigma_m: (from, to),
        scan_step_m: h,
        lipschitz_per_m: lipschitz,
        evaluations: eval.evaluations(),
    })
}

/// The largest ratio of `eval`'s formations with the head anywhere in `[from, to]` (route σ),
/// by the certified scan and refinement of the module doc. Returns the peak, the scan step
/// and the Lipschitz constant used.
pub(crate) fn certified_peak(
    eval: &mut RatioScan<'_>,
    from: f64,
    to: f64,
    scan_step_m: f64,
) -> Result<(RatioPeak, f64, f64), InputError> {
    let n = ((to - from) / scan_step_m).ceil().max(1.0) as usize;
    let h = (to - from) / n as f64;
    let sigma_at = |k: usize| from + h * k as f64;
    let mut samples = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let s = sigma_at(k);
        samples.push(eval.peak(s).ok_or_else(|| place_error(s))?.ratio);
    }
    let slope = samples
        .windows(2)
        .map(|w| (w[1] - w[0]).abs() / h)
        .fold(0.0, f64::max);
    let lipschitz = 2.0 * slope;
    let bound = |k: usize| 0.5 * (samples[k] + samples[k + 1]) + 0.5 * lipschitz * h;
    // Intervals in order of their upper bound, best first.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| bound(b).total_cmp(&bound(a)));
    let mut best = eval.peak(sigma_at(0)).ok_or_else(|| place_error(from))?;
    for (k, &sample) in samples.iter().enumerate() {
        if sample > best.ratio {
            best = eval
                .peak(sigma_at(k))
                .ok_or_else(|| place_error(sigma_at(k)))?;
        }
    }
    let mut refined = vec![false; n];
    for &k in &order {
        if bound(k) <= best.ratio {
            break; // every remaining interval is bounded below the best found
        }
        if refined[k] {
            continue;
        }
        // Take in the neighbours too, so a peak on a sample is bracketed on both sides.
        let lo_k = k.saturating_sub(1);
        let hi_k = (k + 2).min(n);
        for r in refined.iter_mut().take(hi_k).skip(lo_k) {
            *r = true;
        }
        let (a, b) = (sigma_at(lo_k), sigma_at(hi_k));
        let fine = 16 * (hi_k - lo_k);
        let step = (b - a) / fine as f64;
        let mut top = (0usize, f64::NEG_INFINITY);
        for j in 0..=fine {
            let v = eval.peak(a + step * j as f64).map_or(f64::NAN, |p| p.ratio);
            if v > top.1 {
                top = (j, v);
            }
        }
        let lo = a + step * top.0.saturating_sub(1) as f64;
        let hi = (a + step * (top.0 + 1) as f64).min(b);
        let (x, _) = golden_max(
            |s| eval.peak(s).map_or(f64::NEG_INFINITY, |p| p.ratio),
            lo,
            hi,
            REFINE_TOL_M,
        );
        let p = eval.peak(x).ok_or_else(|| place_error(x))?;
        if p.ratio > best.ratio {
            best = p;
        }
    }
    Ok((best, h, lipschitz))
}

/// Radii scanned between the shortest passable turn and the configured one by
/// [`shortest_turn_for_speed`] before its crossing is refined.
pub const FOR_SPEED_SCAN: usize = 24;

/// The shortest turn (tangent points on the smallest circle, between `from_radius_m` and the
/// setting's radius) whose maximum head speed under `limit_m_s` is at least
/// `min_head_speed_m_s`, with that maximum.
///
/// The shortest passable turn sits where the chain starts to fold, so its v_max tends to 0;
/// v_max grows as the circle widens. Radii are scanned from `from_radius_m` up in
/// [`FOR_SPEED_SCAN`] steps; the first that reaches the speed is refined by bisection with
/// its predecessor to 1e-7 m. `None` if even the setting's own radius is too slow.
pub fn shortest_turn_for_speed(
    setup: &Turnaround,
    limit_m_s: f64,
    min_head_speed_m_s: f64,
    from_radius_m: f64,
) -> Result<Option<(f64, MaxSpeed)>, InputError> {
    positive(
        Quantity::new(Subject::Turnaround, Role::HeadSpeed),
        min_head_speed_m_s,
    )?;
    let fast_enough = |radius_m: f64| -> Option<MaxSpeed> {
        max_head_speed(&setup.with_radius(radius_m), limit_m_s)
            .ok()
            .filter(|m| m.head_speed_m_s >= min_head_speed_m_s)
    };
    let (lo, hi) = (from_radius_m, setup.radius_m);
    let mut below = lo;
    for k in 0..=FOR_SPEED_SCAN {
        let r = lo + (hi - lo) * k as f64 / FOR_SPEED_SCAN as f64;
        if let Some(mut best) = fast_enough(r) {
            let (mut a, mut b) = (below, r);
            while b - a > 1e-7 {
                let mid = 0.5 * (a + b);
                match fast_enough(mid) {
                    Some(m) => {
                        b = mid;
                        best = m;
                    }
                    None => a = mid,
                }
            }
            return Ok(Some((b, best)));
        }
        below = r;
    }
    Ok(None)
}

/// One point of the ratio profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfilePoint {
    /// Time on the question-4 clock at a head speed of 1 m/s (equal to the head's route σ).
    pub time_s: f64,
    /// The largest handle-to-head speed ratio at that moment.
    pub ratio: f64,
    /// The handle (0-based) that has it.
    pub handle: usize,
}

/// The largest ratio against time over the passage, every `step_s` (at 1 m/s).
pub fn ratio_profile(setup: &Turnaround, step_s: f64) -> Result<Vec<ProfilePoint>, InputError> {
    positive(Quantity::new(Subject::SpeedScan, Role::ProfileStep), step_s)?;
    setup.validate()?;
    let route = setup.geometry()?.route();
    let (from, to) = setup.passage_sigma_m()?;
    let mut eval = RatioScan::with_cut(&route, &setup.dragon, true);
    let n = ((to - from) / step_s).floor() as usize;
    (0..=n)
        .map(|k| {
            let s = from + step_s * k as f64;
            let p = eval.peak(s).ok_or_else(|| place_error(s))?;
            Ok(ProfilePoint {
                time_s: s,
                ratio: p.ratio,
                handle: p.handle,
            })
        })
        .collect()
}

/// The largest ratio of the full formation with the head at `head_sigma_m`, from
/// [`crate::Formation::place`]: the independent check of the cut-short evaluation.
pub fn full_formation_peak(setup: &Turnaround, head_sigma_m: f64) -> Result<RatioPeak, InputError> {
    let motion = setup.motion()?;
    let f = motion
        .formation_at(head_sigma_m / setup.head_speed_m_s)
        .map_err(|e| {
            InputError::new(
                Quantity::new(Subject::Turnaround, Role::Radius),
                e.to_string(),
            )
        })?;
    let (ratio, handle) = f
        .handles()
        .iter()
        .enumerate()
        .map(|(i, h)| (h.speed_ratio.abs(), i))
        .fold((f64::NEG_INFINITY, 0), |a, b| if b.0 > a.0 { b } else { a });
    Ok(RatioPeak {
        head_sigma_m,
        ratio,
        handle,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_close;

    #[test]
    fn published_maximum_head_speed() {
        let m = max_head_speed(&Turnaround::CONTEST, 2.0).unwrap();
        assert_close((m.head_speed_m_s * 1e6).round() / 1e6, 1.246266, 1e-9);
        assert_close(m.max_ratio * m.head_speed_m_s, 2.0, 1e-12);
        assert!(m.time_s > 0.0 && m.time_s < 20.0);
    }

    #[test]
    fn cut_short_evaluation_matches_the_full_formation() {
        let setup = Turnaround::CONTEST;
        let route = setup.geometry().unwrap().route();
        let mut eval = RatioScan::with_cut(&route, &setup.dragon, true);
        for s in [-3.0, 0.0, 5.0, 9.3, 13.0, 14.48, 30.0, 150.0, 370.0, 383.0] {
            let a = eval.peak(s).unwrap();
            let b = full_formation_peak(&setup, s).unwrap();
            assert_close(a.ratio, b.ratio, 1e-13);
            // Handles on one arc share their ratio (chords of a circle), so compare the value
            // at the reported handle rather than the index.
            let f = setup.motion().unwrap().formation_at(s).unwrap();
            assert_close(f.handles()[a.handle].speed_ratio.abs(), b.ratio, 1e-13);
        }
    }

    #[test]
    fn coil_in_followers_are_slower_than_their_predecessors() {
        // The lemma behind the cut-short evaluation, over pitches and radii.
        for (p, r) in [(1.7, 4.5), (0.55, 4.5), (1.0, 2.0), (3.0, 3.0)] {
            let setup = Turnaround {
                pitch_m: p,
                radius_m: r,
                ..Turnaround::CONTEST
            };
            let motion = setup.motion().unwrap();
            for t in [-300.0, -50.0, 5.0, 12.0] {
                let f = motion.formation_at(t).unwrap();
                for w in f.handles().windows(2) {
                    if w[0].at.segment == 0 && w[1].at.segment == 0 {
                        assert!(w[1].speed_ratio < w[0].speed_ratio);
                    }
                }
            }
        }
    }

    #[test]
    fn bad_limit_names_its_key() {
        let e = max_head_speed(&Turnaround::CONTEST, 0.0).unwrap_err();
        assert_eq!(
            e.quantity,
            Quantity::new(Subject::Turnaround, Role::HandleSpeedLimit)
        );
    }
}
