//! Question 3 end to end: the minimum pitch and its exactness, checked by recomputing
//! separations directly rather than trusting the solver's bookkeeping.

use dragon_core::ContactOptions;
use dragon_core::collide::{Collider, PairFilter, signed_distance_m};
use dragon_core::roots::golden_max;
use dragon_core::solve::min_pitch::{
    PitchProblem, SearchOptions, evaluate_pitch, feasible_intervals, min_pitch, pitch_grid,
};
use dragon_core::{Dragon, Formation};

fn solve(problem: &PitchProblem) -> dragon_core::solve::min_pitch::MinPitch {
    min_pitch(problem, &SearchOptions::default_for(problem)).expect("a minimum pitch")
}

/// The smallest separation of any pair over a dense time grid of `[from, to]`, then refined
/// by golden-section search on the closest pair around the best sample.
fn direct_min(problem: &PitchProblem, pitch: f64, from: f64, to: f64, step: f64) -> f64 {
    let motion = problem.at(pitch).motion();
    let d = motion.dragon;
    let mut f = Formation::new(&d);
    let mut c = Collider::new();
    let mut best = (f64::INFINITY, 0.0, (0, 0));
    let n = ((to - from) / step).ceil() as usize;
    for k in 0..=n {
        let t = (from + k as f64 * step).min(to);
        motion.place(&mut f, t).unwrap();
        let p = c.closest_pair(&d, &f, PairFilter::All).unwrap();
        if p.separation.distance_m < best.0 {
            best = (p.separation.distance_m, t, p.benches);
        }
    }
    let (_, t, (i, j)) = best;
    let (_, neg) = golden_max(
        |x| {
            motion.place(&mut f, x).unwrap();
            -signed_distance_m(&f.outline(&d, i), &f.outline(&d, j))
        },
        (t - step).max(from),
        (t + step).min(to),
        1e-10,
    );
    best.0.min(-neg)
}

#[test]
fn contest_minimum_pitch_is_exact() {
    let problem = PitchProblem::CONTEST;
    let r = solve(&problem);
    assert!(
        (0.450336..=0.450340).contains(&r.pitch_m),
        "pitch {}",
        r.pitch_m
    );
    assert_eq!(r.limiting.benches.0, 0, "the head limits");
    assert!(r.head_radius_m > 4.5 && r.head_radius_m < 4.65);
    assert!(r.worst_overlap_m <= 1e-9);
    assert!(r.overlap_below_m > 0.0);
    // Independently: at the answer nothing overlaps by more than 1e-9 m, sampling the whole
    // way in densely near the end and refining the closest sample ...
    let t_end = problem.arrival_time_s(r.pitch_m);
    let near = direct_min(&problem, r.pitch_m, t_end - 40.0, t_end, 0.01);
    assert!(near >= -1e-9, "overlap {near} at the answer");
    let early = direct_min(&problem, r.pitch_m, 0.0, t_end - 40.0, 0.05);
    assert!(early > 0.0, "overlap {early} early on");
    // ... and 1e-7 m below it an overlap exists, although the head still reaches the circle
    // after it has vanished again.
    let below = r.pitch_m - 1e-7;
    let t_below = problem.arrival_time_s(below);
    let overlap = direct_min(&problem, below, t_below - 40.0, t_below, 0.01);
    assert!(overlap < 0.0, "no overlap below the answer ({overlap})");
    let motion = problem.at(below).motion();
    let d = motion.dragon;
    let end = motion.formation_at(t_below).unwrap();
    let at_end = Collider::new()
        .closest_pair(&d, &end, PairFilter::All)
        .unwrap();
    assert!(
        at_end.separation.distance_m > 0.0,
        "the end state alone looks feasible"
    );
}

#[test]
fn a_smaller_turnaround_circle_needs_a_larger_pitch() {
    let base = solve(&PitchProblem::CONTEST).pitch_m;
    let tight = solve(&PitchProblem {
        radius_m: 4.0,
        ..PitchProblem::CONTEST
    })
    .pitch_m;
    assert!(tight > base + 1e-4, "{tight} vs {base}");
}

#[test]
fn wider_benches_need_a_larger_pitch() {
    let base = solve(&PitchProblem::CONTEST).pitch_m;
    let mut wide = PitchProblem::CONTEST;
    wide.coil.dragon = Dragon::new(223, 3.41, 2.2, 0.34, 0.275).unwrap();
    let w = solve(&wide).pitch_m;
    assert!(w > base + 1e-3, "{w} vs {base}");
}

#[test]
fn scan_intervals_agree_with_direct_checks() {
    let problem = PitchProblem::CONTEST;
    let opts = ContactOptions::default();
    let grid = pitch_grid(0.446, 0.454, 0.002);
    let evals: Vec<_> = grid
        .iter()
        .map(|&p| evaluate_pitch(&problem, p, None, &opts).unwrap())
        .collect();
    let intervals = feasible_intervals(&evals);
    assert!(!intervals.is_empty() && intervals[0].0 > 0.446);
    for e in &evals {
        let inside = intervals
            .iter()
            .any(|&(a, b)| e.pitch_m >= a - 1e-12 && e.pitch_m <= b + 1e-12);
        assert_eq!(inside, e.feasible());
        // A direct dense check over the stretch where contacts happen agrees with the verdict.
        let t_end = e.arrival_time_s;
        let m = direct_min(&problem, e.pitch_m, t_end - 30.0, t_end, 0.01);
        assert_eq!(m >= 0.0, e.feasible(), "pitch {} direct {m}", e.pitch_m);
    }
}

#[test]
fn no_contact_limit_is_reported_with_what_bounds_the_pitch_instead() {
    // On a wide circle the head must start far enough out: every pitch it can start at is
    // already free of contact, so the start bounds the pitch, and the error says so.
    let wide = PitchProblem {
        radius_m: 7.0,
        ..PitchProblem::CONTEST
    };
    let e = min_pitch(&wide, &SearchOptions::default_for(&wide)).unwrap_err();
    assert_eq!(
        e.quantity,
        dragon_core::Quantity::new(dragon_core::Subject::CoilIn, dragon_core::Role::StartTurn),
        "{e}"
    );
    assert!(
        e.reason.contains("starts outside the turnaround circle"),
        "{e}"
    );
    // A dragon of three benches never touches itself: the board width bounds the pitch.
    let short = PitchProblem {
        coil: dragon_core::CoilIn {
            dragon: Dragon::new(3, 3.41, 2.2, 0.3, 0.275).unwrap(),
            ..PitchProblem::CONTEST.coil
        },
        ..PitchProblem::CONTEST
    };
    let e = min_pitch(&short, &SearchOptions::default_for(&short)).unwrap_err();
    assert_eq!(
        e.quantity,
        dragon_core::Quantity::new(dragon_core::Subject::PitchSearch, dragon_core::Role::From),
        "{e}"
    );
    assert!(e.reason.contains("board width"), "{e}");
}
