//! Where the chain cannot follow its route continuously: a bench's rear handle would have to
//! leap to another part of the route, or its chord root folds and its speed is unbounded.
//!
//! Only tight curvature does this. On a stretch whose radius of curvature is at least half
//! the bench's spacing everywhere, the distance from the front handle grows monotonically
//! along the way back until it first reaches the spacing, so the first root moves
//! continuously. So the scan covers only front positions within reach of a tight segment
//! (an arc, or the inner part of a spiral, with radius of curvature below the spacing), for
//! every distinct spacing of the dragon.

use crate::chain::Dragon;
use crate::roots::golden_max;
use crate::route::{Route, Segment};

/// A place where the chain model stops being continuous: the first point behind a bench's
/// front handle at the bench's spacing L leaps to another part of the route.
///
/// Walk back along the route from the front handle A: the distance d(s) to A grows from 0
/// and first reaches L at the rear handle. Two things end that continuously:
///
/// - **A nearer root appears.** Some interior local maximum of d on the stretch between the
///   handles rises to L; from then on the first root is there, a finite leap ahead. On a
///   circular arc the farthest point from A is the far end of the diameter through A, at
///   distance |A − C| + r, so the *margin* L − max(|A − C| + r), over the arcs whose far point
///   lies between the two handles, is ≥ 0 while no such root exists. (The spiral stretches
///   have radii of curvature above L/2 in every turn this crate builds, so d has no interior
///   maximum on them.) The margin is 1-Lipschitz in the front handle's route position.
/// - **The rear root folds.** The rear handle's *grip* τ_rear·e (e from rear to front) is
///   positive at a simple root, and the rear handle's speed is τ_front·e / grip times the
///   front's. Where the grip reaches zero the root merges with another and vanishes.
///
/// Either way no dragon can follow: a turn with a jump is not passable. This happens when an
/// arc is too tight for a bench, roughly when its diameter falls below the bench's spacing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jump {
    /// Route σ of the bench's front handle where the jump happens.
    pub front_sigma_m: f64,
    /// The spacing of the benches that jump (every bench with this spacing does, in turn).
    pub spacing_m: f64,
    /// The first bench (0-based) with that spacing.
    pub bench: usize,
    /// The margin there (at most [`JUMP_MARGIN_M`] when a nearer root appears).
    pub margin_m: f64,
    /// The grip there (at most [`JUMP_GRIP`] when the rear root folds).
    pub grip: f64,
}

/// Step of the front-handle scan in [`first_jump_on`], in metres of route.
pub const JUMP_SCAN_STEP_M: f64 = 5e-3;

/// Samples with a grip below this are refined by golden-section search.
const GRIP_REFINE_BELOW: f64 = 0.1;

/// A margin this small counts as a jump. The first root jumps exactly when the margin would
/// reach 0, so the margin is never seen at 0 itself: the search finds it tending to 0 at the
/// front position of the jump (to the golden-section tolerance, 1e-13 m).
pub const JUMP_MARGIN_M: f64 = 1e-9;

/// A grip this small counts as a fold: the rear handle would move a million times faster than
/// the front, and just beyond it the root vanishes (the grip there tends to 0 like the square
/// root of the distance to the fold).
pub const JUMP_GRIP: f64 = 1e-6;

/// The rear handle of a bench with spacing `spacing_m` whose front handle is at route σ
/// `front_sigma_m`: (margin, grip), see [`Jump`].
fn rear_margin_grip(route: &Route, spacing_m: f64, front_sigma_m: f64) -> Option<(f64, f64)> {
    let at = route.locate(front_sigma_m)?;
    let front = route.point(at);
    let back = route.chord_behind(at, front, spacing_m, None)?;
    let rear_sigma = route.sigma_m(back);
    let e = (front - route.point(back)) / spacing_m;
    let grip = route.tangent(back).dot(e);
    let mut margin = f64::INFINITY;
    for (index, segment) in route.segments().iter().enumerate() {
        let Some(&arc) = segment.circle() else {
            continue;
        };
        let away = arc.centre - front;
        let dist = away.length();
        if dist == 0.0 {
            continue;
        }
        let far = arc.centre + arc.radius_m * away / dist;
        let turn = arc.sweep_rad.signum();
        let angle = (far - arc.centre).to_angle();
        let circle = std::f64::consts::TAU * arc.radius_m;
        let s0 =
            (turn * (angle - arc.start_angle_rad)).rem_euclid(std::f64::consts::TAU) * arc.radius_m;
        // The far point recurs every lap; the lead-in and lead-out keep the circle.
        let last = route.segments().len() - 1;
        let lo = route.segment_start_m(index);
        let from_lo = if index == 0 { f64::NEG_INFINITY } else { lo };
        let to_hi = if index == last {
            f64::INFINITY
        } else {
            route.segment_end_m(index)
        };
        let base = if lo.is_finite() {
            lo
        } else {
            route.segment_end_m(index) - arc.length_m()
        };
        let k0 = ((rear_sigma - base - s0) / circle).floor() as i64;
        let k1 = ((front_sigma_m - base - s0) / circle).ceil() as i64;
        for k in k0..=k1 {
            let sigma = base + s0 + k as f64 * circle;
            if sigma >= from_lo && sigma <= to_hi && sigma > rear_sigma && sigma < front_sigma_m {
                margin = margin.min(spacing_m - (dist + arc.radius_m));
            }
        }
    }
    Some((margin, grip))
}

/// Whether `segment` has a radius of curvature below `spacing_m` anywhere.
fn is_tight(segment: &Segment, spacing_m: f64) -> bool {
    match segment {
        Segment::Arc(a) => a.arc.radius_m < spacing_m,
        Segment::Line(_) => false,
        Segment::Spiral(s) => {
            // The radius of curvature of r = bθ, b(1+θ²)^{3/2}/(2+θ²), grows with θ.
            let theta = s.theta_start_rad.min(s.theta_end_rad).max(0.0);
            let b = s.spiral.b();
            b * (1.0 + theta * theta).powf(1.5) / (2.0 + theta * theta) < spacing_m
        }
    }
}

/// Stretches of front-handle σ within reach of a segment tighter than `spacing_m`.
fn tight_windows(route: &Route, spacing_m: f64, from_m: f64, to_m: f64) -> Vec<(f64, f64)> {
    let n = route.segments().len();
    let mut windows: Vec<(f64, f64)> = Vec::new();
    for (index, segment) in route.segments().iter().enumerate() {
        if !is_tight(segment, spacing_m) {
            continue;
        }
        let lo = if index == 0 {
            from_m
        } else {
            route.segment_start_m(index)
        };
        let hi = if index + 1 == n {
            to_m
        } else {
            route.segment_end_m(index) + 4.0 * spacing_m
        };
        let (lo, hi) = (lo.max(from_m), hi.min(to_m));
        if lo < hi {
            match windows.last_mut() {
                Some(w) if w.1 >= lo => w.1 = w.1.max(hi),
                _ => windows.push((lo, hi)),
            }
        }
    }
    windows
}

/// How far behind its front handle a bench's rear handle can be, in spacings, where the
/// route between them is nowhere tighter than the spacing L: at most πL/3 ≈ 1.05 L.
///
/// With curvature at most 1/L, a stretch of route of length ℓ ≤ πL has a chord of at least
/// 2L·sin(ℓ/2L) (Schur's comparison with the circle of radius L), which is 1.17 L at
/// ℓ = 1.25 L. So the first point behind the front handle at distance L lies within 1.25 L
/// of route behind it, and the bench's chord L bounds that stretch to ℓ ≤ πL/3. Every point
/// between the handles is then nearer than L to the front handle, while the far point of an
/// arc at least L wide is at least L away, so no margin is counted (it stays infinite); and
/// every tangent between the handles is within ℓ/L ≤ π/3 of the rear one, so the chord is
/// too and the grip is at least 1/2. Neither comes near a jump or a refinement.
const NON_TIGHT_REACH: f64 = 1.25;

/// The route σ of each segment tighter than `spacing_m` (see [`is_tight`]), the first and
/// last open-ended, as the route continues them.
fn tight_spans(route: &Route, spacing_m: f64) -> Vec<(f64, f64)> {
    let n = route.segments().len();
    (0..n)
        .filter(|&i| is_tight(&route.segments()[i], spacing_m))
        .map(|i| {
            let lo = if i == 0 {
                f64::NEG_INFINITY
            } else {
                route.segment_start_m(i)
            };
            let hi = if i + 1 == n {
                f64::INFINITY
            } else {
                route.segment_end_m(i)
            };
            (lo, hi)
        })
        .collect()
}

/// Whether the scan's test at front σ `s` is certain to find nothing without computing it:
/// no tight segment (`tight`, from [`tight_spans`]) lies within [`NON_TIGHT_REACH`] spacings
/// behind any front position of the sample's refinement bracket, `s` ± one step, so the
/// margin is infinite and the grip at least 1/2 all through it.
fn certainly_free(tight: &[(f64, f64)], spacing_m: f64, s: f64) -> bool {
    let h = JUMP_SCAN_STEP_M;
    let behind = s - h - NON_TIGHT_REACH * spacing_m;
    !tight.iter().any(|&(lo, hi)| lo <= s + h && hi >= behind)
}

/// The first jump of the chain on `route` with the dragon's front handles between route σ
/// `from_m` and `to_m`, if any.
///
/// Where a bench's rear handle sits depends only on where its front handle is and on the
/// bench's spacing, so it is enough to move one front handle through each tight stretch for
/// each distinct spacing of the dragon. It is sampled every [`JUMP_SCAN_STEP_M`]; because the
/// margin is 1-Lipschitz, a sample with margin above half a step certifies its
/// neighbourhood, and every other sample, and every sample with a small grip, is refined by
/// golden-section search for a zero (see [`JUMP_MARGIN_M`] and [`JUMP_GRIP`] for what counts
/// as one).
pub fn first_jump_on(route: &Route, dragon: &Dragon, from_m: f64, to_m: f64) -> Option<Jump> {
    let mut first: Option<Jump> = None;
    for (bench, spacing) in distinct_spacings(dragon) {
        if let Some(j) = scan_spacing(route, spacing, bench, from_m, to_m, false)
            && first.is_none_or(|f| j.front_sigma_m < f.front_sigma_m)
        {
            first = Some(j);
        }
    }
    first
}

/// Whether the chain jumps anywhere on `route` with the dragon's front handles between route
/// σ `from_m` and `to_m`: exactly when [`first_jump_on`] finds a jump, but without looking for
/// the first one. The scan stops at the first sample that shows a jump, and the longest
/// spacing, which needs the widest curve, is scanned first; a search that only asks whether a
/// turn is passable saves the rest.
pub fn jumps_on(route: &Route, dragon: &Dragon, from_m: f64, to_m: f64) -> bool {
    jump_seen_on(route, dragon, from_m, to_m, None).is_some()
}

/// [`jumps_on`], saying where it saw a jump: the spacing and the front handle's route σ of
/// one jump, or `None` exactly when [`jumps_on`] is false.
///
/// `near`, a (spacing, front σ) where a similar route jumped, such as the last one of a
/// search over the radius, is tried first: the two scan samples on either side of it, each
/// tested exactly as the scan tests it. Whether a turn jumps is the same whichever sample
/// shows it, so the answer does not depend on `near`; a good guess only saves the scan up to
/// the jump. In the bisection of a shortest-turn search, about half the guesses hit.
pub fn jump_seen_on(
    route: &Route,
    dragon: &Dragon,
    from_m: f64,
    to_m: f64,
    near: Option<(f64, f64)>,
) -> Option<(f64, f64)> {
    let mut spacings = distinct_spacings(dragon);
    spacings.sort_by(|a, b| b.1.total_cmp(&a.1));
    if let Some((near_spacing_m, near_sigma_m)) = near
        && let Some(&(bench, spacing)) = spacings.iter().find(|s| s.1 == near_spacing_m)
    {
        let h = JUMP_SCAN_STEP_M;
        for (lo, hi) in tight_windows(route, spacing, from_m, to_m) {
            if near_sigma_m < lo - h || near_sigma_m > hi + h {
                continue;
            }
            let steps = ((hi - lo) / h).ceil() as usize;
            let k0 = ((near_sigma_m - lo) / h).floor().max(0.0) as usize;
            for k in [k0, k0 + 1] {
                if k <= steps
                    && let (Some(j), _) = sample_jump(route, spacing, bench, lo, hi, k, None, true)
                {
                    return Some((spacing, j.front_sigma_m));
                }
            }
        }
    }
    spacings.into_iter().find_map(|(bench, spacing)| {
        scan_spacing(route, spacing, bench, from_m, to_m, true).map(|j| (spacing, j.front_sigma_m))
    })
}

/// Each distinct spacing of the dragon with the first bench (0-based) that has it.
fn distinct_spacings(dragon: &Dragon) -> Vec<(usize, f64)> {
    let mut seen: Vec<(usize, f64)> = Vec::new();
    for bench in 0..dragon.benches() {
        let spacing = dragon.spacing_m(bench);
        if !seen.iter().any(|&(_, s)| s == spacing) {
            seen.push((bench, spacing));
        }
    }
    seen
}

/// The scan of [`first_jump_on`] for one spacing: the first jump of a bench with `spacing`,
/// or with `any`, the first sample's jump that the scan meets, in an order of its own (a jump
/// exists exactly when the full scan finds one, since a found jump is only ever replaced by an
/// earlier one, and whichever sample shows one).
fn scan_spacing(
    route: &Route,
    spacing: f64,
    bench: usize,
    from_m: f64,
    to_m: f64,
    any: bool,
) -> Option<Jump> {
    let h = JUMP_SCAN_STEP_M;
    let tight = tight_spans(route, spacing);
    let mut found: Option<Jump> = None;
    for (lo, hi) in tight_windows(route, spacing, from_m, to_m) {
        let steps = ((hi - lo) / h).ceil() as usize;
        // With `any` the order of the samples does not matter. A bench too long for a curve
        // shows it first where its front handle has just left the curve, so that scan starts
        // at the end of the window's last tight segment and wraps round to the window's start.
        let last_end = tight
            .iter()
            .filter(|&&(a, b)| b.is_finite() && a <= hi && b >= lo && b <= hi)
            .map(|&(_, b)| b)
            .fold(f64::NEG_INFINITY, f64::max);
        let first = if any && last_end.is_finite() {
            (((last_end - lo) / h).floor() as usize).min(steps)
        } else {
            0
        };
        for k in (first..=steps).chain(0..first) {
            let s = (lo + k as f64 * h).min(hi);
            if found.is_some_and(|j| any || j.front_sigma_m < s - h) {
                return found;
            }
            // The window reaches four spacings past a tight segment; most of that is past
            // the rear handle's reach, where the test is known to find nothing.
            if certainly_free(&tight, spacing, s) {
                continue;
            }
            let (jump, at_sample) = sample_jump(route, spacing, bench, lo, hi, k, found, any);
            if jump.is_some() {
                found = jump;
                // A jump at the sample itself ends the scan of this spacing.
                if any || at_sample {
                    return found;
                }
            }
        }
    }
    found
}

/// The test of sample `k` of the window `lo..hi` of the scan, given `found`, the earliest
/// jump so far: (the earliest jump now, if it changed, whether the sample itself showed it).
/// A sample showing a jump keeps `found` if there is one. Otherwise a golden-section search
/// for the smallest margin, then for the smallest grip, within a step of the sample may find
/// an earlier one; with `any`, the second search is left out once the first found one.
#[allow(clippy::too_many_arguments)]
fn sample_jump(
    route: &Route,
    spacing: f64,
    bench: usize,
    lo: f64,
    hi: f64,
    k: usize,
    found: Option<Jump>,
    any: bool,
) -> (Option<Jump>, bool) {
    let h = JUMP_SCAN_STEP_M;
    let state = |s: f64| rear_margin_grip(route, spacing, s);
    let jump_at = |s: f64, (margin_m, grip): (f64, f64)| Jump {
        front_sigma_m: s,
        spacing_m: spacing,
        bench,
        margin_m,
        grip,
    };
    let s = (lo + k as f64 * h).min(hi);
    let Some(st) = state(s) else {
        return (None, false);
    };
    if st.0 <= JUMP_MARGIN_M || st.1 <= JUMP_GRIP {
        return (Some(found.unwrap_or(jump_at(s, st))), true);
    }
    // Golden-section search for the smallest margin or grip around this sample.
    let refine = |pick: fn((f64, f64)) -> f64| {
        let (x, neg) = golden_max(
            |x| state(x).map_or(f64::NEG_INFINITY, |v| -pick(v)),
            (s - h).max(lo),
            s + h,
            1e-13,
        );
        (x, -neg)
    };
    let mut earliest: Option<Jump> = None;
    // The margin is 1-Lipschitz, so a jump within a step of this sample leaves it below one
    // step here.
    for (needs, pick, threshold) in [
        (
            st.0 < h,
            (|v: (f64, f64)| v.0) as fn((f64, f64)) -> f64,
            JUMP_MARGIN_M,
        ),
        (st.1 < GRIP_REFINE_BELOW, |v: (f64, f64)| v.1, JUMP_GRIP),
    ] {
        let before = earliest.or(found);
        if !needs || (any && before.is_some()) {
            continue;
        }
        let (x, low) = refine(pick);
        if low <= threshold
            && before.is_none_or(|j| x < j.front_sigma_m)
            && let Some(v) = state(x)
        {
            earliest = Some(jump_at(x, v));
        }
    }
    (earliest, false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::TurnGeometry;

    #[test]
    fn where_the_scan_skips_a_sample_its_test_would_find_nothing() {
        // Every front position the scan leaves out as beyond the rear handle's reach of a
        // tight segment: the margin is infinite and the grip at least 1/2, so neither a jump
        // nor a refinement would have followed. Turns wide and tight, equal and unequal
        // arcs, spacings from half a metre to wider than either arc.
        let mut skipped = 0;
        for (radius_m, ratio) in [(4.5, 2.0), (4.27, 2.0), (3.0, 1.0), (2.9, 1.0), (6.0, 3.0)] {
            let geometry = TurnGeometry::new(1.7, radius_m, ratio).unwrap();
            let route = geometry.route();
            for spacing_m in [0.5, 1.65, 2.86, 3.5] {
                let tight = tight_spans(&route, spacing_m);
                let to = geometry.length_m() + 4.0 * spacing_m;
                for (lo, hi) in tight_windows(&route, spacing_m, -2.0, to) {
                    let steps = ((hi - lo) / 0.002).ceil() as usize;
                    for k in 0..=steps {
                        let s = (lo + k as f64 * 0.002).min(hi);
                        if !certainly_free(&tight, spacing_m, s) {
                            continue;
                        }
                        skipped += 1;
                        if let Some((margin, grip)) = rear_margin_grip(&route, spacing_m, s) {
                            assert_eq!(margin, f64::INFINITY, "r {radius_m} L {spacing_m} s {s}");
                            assert!(grip >= 0.5, "r {radius_m} L {spacing_m} s {s}: {grip}");
                        }
                    }
                }
            }
        }
        assert!(skipped > 10_000, "{skipped}");
    }
}
