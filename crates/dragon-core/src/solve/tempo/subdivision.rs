//! Where and how the plan cuts its intervals finer. A plain coarse interval is cut to the
//! fine step where the plan changes what binds it inside, and graded geometrically towards a
//! start or a stop at rest; the speed check cuts where a sharp excess would cost the whole
//! interval (see `speed_check`).
//!
//! Where the acceleration limit binds, the exact schedule (r′ᵢx + rᵢx′/2 = A) is curved to
//! every order, and a quadratic x under it loses O(Δ²) whatever it does inside an interval:
//! it must stay under the limit everywhere, and can meet it only at isolated points. Every
//! interval near that limit, with its neighbours, is therefore cut into [`ACCEL_PIECES`]
//! pieces, which cuts that loss n²-fold. The pieces' stations need no formations of their
//! own: their ratios and slopes come from the quintic model of the exact ones at the
//! interval's start, middle and end, which the acceleration check places anyway. The planned
//! time is then within 1e-6 of the next finer grid's.

use std::sync::Arc;

use super::accel_check::{AccelCheck, accel_candidates, screen_rates};
use super::constraints::{EndLimits, Interval, IntervalChain, cap};
use super::grid::{COARSE_FACTOR, StationState};
use super::hermite::ModelSpan;
use super::passes::{IntervalPlan, Passes};
use super::{Binding, Planner, TempoLimits};
use crate::chain::PlaceError;

/// How many pieces [`Planner::subdivide_accels`] cuts each interval near the acceleration
/// limit into.
const ACCEL_PIECES: usize = 4;

/// A handle is modelled at the pieces' stations if its ratio comes within this share of the
/// fastest handle's at the interval's start, middle or end.
const FAST_BAND: f64 = 1e-2;

/// The plain coarse intervals to cut to the fine step under `plan`, with their cuts: the
/// first and last of a plan from rest (graded towards the resting end), and every one whose
/// ends differ in what binds them or in whether the plan is on the speed cap.
pub(super) fn transitions(
    intervals: &[Interval],
    plan: &Passes,
    limits: &TempoLimits,
) -> Vec<(usize, Vec<f64>)> {
    let n = intervals.len();
    let fine: Vec<f64> = (1..COARSE_FACTOR)
        .map(|j| j as f64 / COARSE_FACTOR as f64)
        .collect();
    let graded = |towards_start: bool| -> Vec<f64> {
        let mut cuts: Vec<f64> = (1..40).map(|j| 0.5f64.powi(j)).collect();
        cuts.extend(fine.iter().copied());
        if !towards_start {
            cuts = cuts.iter().map(|c| 1.0 - c).collect();
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        cuts.retain(|&c| c > 0.0 && c < 1.0);
        cuts
    };
    let on_cap = |x: f64, cap: f64, shrink: f64| x >= cap * shrink * (1.0 - 1e-9);
    (0..n)
        .filter(|&k| intervals[k].refinable)
        .filter_map(|k| {
            let iv = &intervals[k];
            let [a, b] = &iv.ends;
            let name = |b: Binding| b.limit_name();
            if limits.from_rest && k == 0 {
                Some((k, graded(true)))
            } else if limits.from_rest && k == n - 1 {
                Some((k, graded(false)))
            } else if name(plan.binding[k]) != name(plan.binding[k + 1])
                || on_cap(plan.x[k], a.cap, iv.shrink) != on_cap(plan.x[k + 1], b.cap, iv.shrink)
            {
                Some((k, fine.clone()))
            } else {
                None
            }
        })
        .collect()
}

/// The intervals to cut near the acceleration limit under `plan`: those with a handle near
/// it at either end, with their neighbours (between a braking arc and an accelerating one
/// the plan switches inside an interval that may be clear of the limit at both ends), but
/// for pieces and intervals already checked.
pub(super) fn to_subdivide(
    intervals: &[Interval],
    plan: &Passes,
    checks: &[Option<AccelCheck>],
    limits: &TempoLimits,
) -> Vec<usize> {
    let accel = limits.max_handle_accel_m_s2;
    if !accel.is_finite() {
        return Vec::new();
    }
    let last = intervals.len() - 1;
    let mut near: Vec<usize> = accel_candidates(intervals, plan, accel)
        .iter()
        .flat_map(|&k| [k.saturating_sub(1), k, (k + 1).min(last)])
        .collect();
    near.sort_unstable();
    near.dedup();
    near.into_iter()
        .filter(|&k| !intervals[k].piece && checks[k].is_none())
        .collect()
}

/// The intervals and checks with each interval listed in `parts` (by index, in order)
/// replaced by its parts and theirs.
fn splice(
    intervals: Vec<Interval>,
    checks: Vec<Option<AccelCheck>>,
    parts: impl IntoIterator<Item = (usize, Vec<(Interval, Option<AccelCheck>)>)>,
) -> (Vec<Interval>, Vec<Option<AccelCheck>>) {
    let mut parts = parts.into_iter().peekable();
    let mut out = (
        Vec::with_capacity(intervals.len()),
        Vec::with_capacity(intervals.len()),
    );
    for (k, kept) in intervals.into_iter().zip(checks).enumerate() {
        match parts.next_if(|(j, _)| *j == k) {
            Some((_, parts)) => out.extend(parts),
            None => out.extend([kept]),
        }
    }
    out
}

impl Planner<'_> {
    /// Cut the intervals listed in `which` (in order) at their fractions (in (0, 1),
    /// increasing), re-evaluating their end stations on their own sides of any kink. The
    /// pieces have no acceleration checks yet; every other interval keeps its own.
    pub(super) fn split_intervals(
        &self,
        intervals: Vec<Interval>,
        checks: Vec<Option<AccelCheck>>,
        which: &[(usize, Vec<f64>)],
    ) -> Result<(Vec<Interval>, Vec<Option<AccelCheck>>), PlaceError> {
        let ivs = &intervals;
        let pieces: Vec<Vec<Interval>> = self.in_parallel(which.len(), |eval, range| {
            let mut out = Vec::new();
            for (k, cuts) in &which[range] {
                let iv = &ivs[*k];
                let ([a, b], d) = (&iv.ends, iv.delta());
                let mut left = eval.state(a.sigma, a.side)?;
                let mut parts = Vec::with_capacity(cuts.len() + 1);
                let mut chain = IntervalChain::new(self.limits, None);
                for t in cuts.iter().copied().chain(std::iter::once(1.0)) {
                    let right = if t >= 1.0 {
                        eval.state(b.sigma, b.side)?
                    } else {
                        eval.state(a.sigma + d * t, None)?
                    };
                    parts.push(chain.interval(&left, &right));
                    left = right;
                }
                out.push(parts);
            }
            Ok(out)
        })?;
        let parts = which
            .iter()
            .zip(pieces)
            .map(|((k, _), parts)| (*k, parts.into_iter().map(|p| (p, None)).collect()));
        Ok(splice(intervals, checks, parts))
    }

    /// Cut each interval listed in `fresh` (in order; each near the acceleration limit under
    /// `plan`) into [`ACCEL_PIECES`] equal pieces, and give each piece the acceleration check
    /// it will be searched with (see [`pieces_near_accel`]).
    pub(super) fn subdivide_accels(
        &self,
        intervals: Vec<Interval>,
        checks: Vec<Option<AccelCheck>>,
        fresh: &[usize],
        plan: &Passes,
    ) -> Result<(Vec<Interval>, Vec<Option<AccelCheck>>), PlaceError> {
        let ivs = &intervals;
        let pieces: Vec<Vec<(Interval, Option<AccelCheck>)>> =
            self.in_parallel(fresh.len(), |eval, range| {
                let mut out = Vec::with_capacity(range.len());
                let mut carried: Option<StationState> = None;
                for &k in &fresh[range] {
                    let iv = &ivs[k];
                    let [left, mid, right] = eval.exact_states(iv, carried.take())?;
                    let exact = [&left, &mid, &right];
                    out.push(pieces_near_accel(iv, exact, plan.on(k), self.limits));
                    carried = Some(right);
                }
                Ok(out)
            })?;
        Ok(splice(intervals, checks, fresh.iter().copied().zip(pieces)))
    }
}

/// The [`ACCEL_PIECES`] pieces of `iv`, near the acceleration limit under its plan
/// `on_interval`, from the exact states at its start, middle and end, each with its check.
///
/// The quintic through a piece's own three modelled points is the interval's quintic, so
/// each piece's check is the check the whole interval would have had: its handles near the
/// limit are screened once, at the three exact states, and the pieces share their models.
/// Only those handles, the ones on the exact stations' envelopes and the nearly fastest are
/// modelled at the pieces' stations; no other can set a limit there. The pieces are searched
/// when the check next asks, under the plan the cut leads to.
fn pieces_near_accel(
    iv: &Interval,
    exact: [&StationState; 3],
    on_interval: IntervalPlan,
    limits: &TempoLimits,
) -> Vec<(Interval, Option<AccelCheck>)> {
    let [left, mid, right] = exact;
    let d = iv.delta();
    let accel = limits.max_handle_accel_m_s2;
    // Which handles come near the limit is screened once for the whole interval; the pieces'
    // checks share it (and search the near ones when next asked).
    let screened = screen_rates(exact, d, on_interval, accel);
    // The modelled stations' limits come from the handles on the exact ones' envelopes; the
    // pieces' checks, over every handle, certify the rest.
    let (cap_m, _, _) = cap(&mid.ratios, &mid.slopes_after, limits, mid.head_cap[1]);
    let at_mid = EndLimits::of(&mid.ratios, &mid.slopes_after, accel, cap_m, None);
    let mut among: Vec<u32> = [&iv.ends[0].accel, &iv.ends[1].accel, &at_mid]
        .iter()
        .flat_map(|e| e.upper.iter().chain(&e.lower).map(|l| l.handle))
        .collect();
    among.sort_unstable();
    among.dedup();
    // The modelled stations need only the handles that can set a limit there: those on the
    // envelopes, those near the acceleration limit, and those within a percent of the
    // fastest (the speed caps and the speed check's).
    let fastest = (0..left.ratios.len())
        .map(|i| peak_ratio(exact, i))
        .fold(0.0_f64, f64::max);
    let mut modelled = vec![false; left.ratios.len()];
    for &i in among.iter().chain(&screened.near) {
        modelled[i as usize] = true;
    }
    for (i, m) in modelled.iter_mut().enumerate() {
        *m |= peak_ratio(exact, i) >= fastest * (1.0 - FAST_BAND);
    }
    let (between, models) = modelled_states(exact, d, 2 * ACCEL_PIECES, &modelled);
    let state = |j: usize| match j {
        0 => left,
        ACCEL_PIECES => mid,
        j if j == 2 * ACCEL_PIECES => right,
        j if j < ACCEL_PIECES => &between[j - 1],
        j => &between[j - 2],
    };
    let shared: Arc<[[f64; 6]]> = screened.near.iter().map(|&i| models[i as usize]).collect();
    let mut parts = Vec::with_capacity(ACCEL_PIECES);
    let mut chain = IntervalChain::new(limits, Some(&among));
    for j in 0..ACCEL_PIECES {
        let mut piece = chain.interval(state(2 * j), state(2 * j + 2));
        piece.piece = true;
        if j + 1 == ACCEL_PIECES {
            piece.ends_at_kink = iv.ends_at_kink;
        }
        // The interval's plan on the piece, which the check is built for.
        let (l0, l1) = (
            j as f64 / ACCEL_PIECES as f64,
            (j + 1) as f64 / ACCEL_PIECES as f64,
        );
        let on_piece = IntervalPlan {
            x_a: on_interval.x_at(d, l0),
            alpha_a: on_interval.alpha_at(l0),
            alpha_b: on_interval.alpha_at(l1),
            x_b: on_interval.x_at(d, l1),
        };
        let model = ModelSpan {
            span_m: d,
            from: l0,
            width: 1.0 / ACCEL_PIECES as f64,
        };
        let check = screened.check.for_part(on_piece, model, shared.clone());
        parts.push((piece, Some(check)));
    }
    parts
}

/// The largest |rᵢ| of handle `i` at the three states.
fn peak_ratio(states: [&StationState; 3], i: usize) -> f64 {
    states.iter().map(|s| s.ratios[i].abs()).fold(0.0, f64::max)
}

/// The states at fractions j / `count` of an interval of length `d` (j = 1 ..= `count` − 1,
/// but for its middle, with `count` even), with the ratio and slope of every handle marked in
/// `modelled` from the quintic Hermite model of its exact ones at the interval's start,
/// middle and end, and zero for the others; and the models (zero for the others).
fn modelled_states(
    exact: [&StationState; 3],
    d: f64,
    count: usize,
    modelled: &[bool],
) -> (Vec<StationState>, Vec<[f64; 6]>) {
    let model = ModelSpan::whole(d);
    let models: Vec<[f64; 6]> = modelled
        .iter()
        .enumerate()
        .map(|(i, &m)| {
            if m {
                model.quintic_of(exact, i)
            } else {
                [0.0; 6]
            }
        })
        .collect();
    let half = count / 2;
    let states: Vec<StationState> = (1..count)
        .filter(|&j| j != half)
        .map(|j| {
            let l = j as f64 / count as f64;
            let (ratios, slopes): (Vec<f64>, Vec<f64>) = models
                .iter()
                .zip(modelled)
                .map(|(q, &m)| if m { model.at(q, l) } else { (0.0, 0.0) })
                .unzip();
            StationState {
                sigma: exact[0].sigma + d * l,
                ratios,
                slopes_before: slopes.clone(),
                slopes_after: slopes,
                segments: Vec::new(),
                kink: None,
                // Inside an interval, which no step's bound cuts: the middle's cap.
                head_cap: [exact[1].head_cap[1]; 2],
            }
        })
        .collect();
    (states, models)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The claim the pieces' checks rest on: a piece's quintic, rebuilt from the modelled
    /// ratios and slopes at its own start, middle and end, is the interval's quintic over that
    /// piece, so the shared model and a piece's own agree.
    #[test]
    fn a_piece_of_a_quintic_model_is_the_same_quintic() {
        let d = 0.02;
        let r = |s: f64| 1.2 + 3.0 * s - 40.0 * s * s + 900.0 * s.powi(3) - 2e4 * s.powi(5);
        let dr = |s: f64| 3.0 - 80.0 * s + 2700.0 * s * s - 1e5 * s.powi(4);
        // A second handle, not modelled, is left at zero.
        let state = |s: f64| StationState {
            sigma: s,
            ratios: vec![r(s), 0.9],
            slopes_before: vec![dr(s), 0.1],
            slopes_after: vec![dr(s), 0.1],
            ..StationState::default()
        };
        let (a, m, b) = (state(0.0), state(0.5 * d), state(d));
        let count = 2 * ACCEL_PIECES;
        let (between, models) = modelled_states([&a, &m, &b], d, count, &[true, false]);
        assert_eq!(between.len(), count - 2);
        let mut states: Vec<&StationState> = between.iter().collect();
        states.insert(count / 2 - 1, &m);
        states.insert(0, &a);
        states.push(&b);
        for (j, st) in states.iter().enumerate() {
            let s = d * j as f64 / count as f64;
            assert!((st.sigma - s).abs() < 1e-15, "station {j}");
            assert!((st.ratios[0] - r(s)).abs() < 1e-13, "ratio at {s}");
            assert!((st.slopes_after[0] - dr(s)).abs() < 1e-10, "slope at {s}");
            if ![0, count / 2, count].contains(&j) {
                assert_eq!((st.ratios[1], st.slopes_after[1]), (0.0, 0.0));
            }
        }
        for j in 0..ACCEL_PIECES {
            let [pa, pm, pb] = [states[2 * j], states[2 * j + 1], states[2 * j + 2]];
            let piece_d = d / ACCEL_PIECES as f64;
            let own = ModelSpan::whole(piece_d).quintic(
                [pa.ratios[0], pm.ratios[0], pb.ratios[0]],
                [pa.slopes_after[0], pm.slopes_after[0], pb.slopes_before[0]],
            );
            let shared = ModelSpan {
                span_m: d,
                from: j as f64 / ACCEL_PIECES as f64,
                width: 1.0 / ACCEL_PIECES as f64,
            };
            for l in [0.0, 0.13, 0.5, 0.77, 1.0] {
                let (r1, s1) = ModelSpan::whole(piece_d).at(&own, l);
                let (r2, s2) = shared.at(&models[0], l);
                assert!(
                    (r1 - r2).abs() < 1e-13 && (s1 - s2).abs() < 1e-9,
                    "piece {j} at {l}"
                );
            }
        }
    }
}
