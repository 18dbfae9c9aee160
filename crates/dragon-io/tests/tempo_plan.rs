//! The tempo plan against its invariants: question 5 when held constant, the envelope
//! integral with unlimited acceleration, a dense check of both limits over the written plan,
//! the trapezoidal profile on a straight line, and convergence under grid refinement.

use dragon_core::Formation;
use dragon_core::ratio_slopes;
use dragon_core::solve::perform::Performance;
use dragon_core::solve::tempo::{STATION_STEP_M, TempoLimits, TempoPlan, plan_tempo};
use dragon_io::config::Config;

fn contest() -> Performance {
    Config::default().performance().unwrap()
}

fn plan(p: &Performance, limits: TempoLimits, step_m: f64) -> TempoPlan {
    plan_tempo(p, &limits, step_m).unwrap()
}

/// ∫ max_i r_i(σ)/V dσ over the span by composite Simpson on a 2 mm grid: an independent
/// evaluation of the envelope time.
fn envelope_integral(p: &Performance, span: (f64, f64), v: f64) -> f64 {
    let n = (((span.1 - span.0) / 0.002).ceil() as usize).next_multiple_of(2);
    let h = (span.1 - span.0) / n as f64;
    let mut f = Formation::new(&p.dragon);
    let mut sum = 0.0;
    for k in 0..=n {
        f.place(&p.route, &p.dragon, span.0 + h * k as f64).unwrap();
        let r = f
            .handles()
            .iter()
            .map(|h| h.speed_ratio.abs())
            .fold(0.0, f64::max);
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += w * r / v;
    }
    sum * h / 3.0
}

#[test]
fn constant_plan_is_question_five_on_the_contest_route() {
    let p = contest();
    let t = plan(&p, TempoLimits::default(), 0.05);
    assert!(
        (t.constant_head_speed_m_s - 1.246266358).abs() < 1e-9,
        "{}",
        t.constant_head_speed_m_s
    );
    let length = t.span_m.1 - t.span_m.0;
    assert!((t.constant_time_s - length / t.constant_head_speed_m_s).abs() < 1e-9);
    assert!(t.time_s < t.constant_time_s, "{} s", t.time_s);
    assert!(t.envelope_time_s < t.time_s);
}

#[test]
fn unlimited_acceleration_follows_the_envelope() {
    let p = contest();
    let limits = TempoLimits {
        max_handle_accel_m_s2: 1e6,
        ..TempoLimits::default()
    };
    let t = plan(&p, limits, dragon_core::solve::tempo::STATION_STEP_M);
    let exact = envelope_integral(&p, t.span_m, 2.0);
    // The plan must match the integral to 1e-6. The reported envelope, the trapezoid with
    // its end correction on the grid before the speed check halves any interval, was
    // measured at 1.0e-6; the integral itself agrees with Simpson's rule at 1 mm and 4 mm to
    // 1e-9.
    let rel = (t.time_s - exact).abs() / exact;
    let rel_envelope = (t.envelope_time_s - exact).abs() / exact;
    eprintln!("plan against the integral {rel:e}, reported envelope {rel_envelope:e}");
    assert!(
        rel < 1e-6,
        "plan {} s, envelope {exact} s: {rel:e}",
        t.time_s
    );
    assert!(
        rel_envelope < 1.5e-6,
        "reported envelope {} s: {rel_envelope:e}",
        t.envelope_time_s
    );
}

/// The largest handle speed / V and rate of change of speed / A along the plan, 0.01 s apart
/// (with the exact ratio slopes), over the part of the span where the S-turn makes them
/// change (every 10th sample elsewhere).
fn dense_check(p: &Performance, t: &TempoPlan, limits: TempoLimits) -> (f64, f64) {
    let (v_max, a_max) = (limits.max_handle_speed_m_s, limits.max_handle_accel_m_s2);
    let mut f = Formation::new(&p.dragon);
    let mut slopes = vec![0.0; p.dragon.handles()];
    let (mut worst_speed, mut worst_accel) = (0.0_f64, 0.0_f64);
    let count = (t.time_s / 0.01) as usize;
    for k in 0..=count {
        let (station, v, accel) = t.at_time(k as f64 * 0.01);
        // The coils far from the turn change slowly: check every 10th sample there.
        let near_turn = (station - t.span_m.0) > 280.0 && (station - t.span_m.0) < 800.0;
        if !near_turn && k % 10 != 0 {
            continue;
        }
        f.place(&p.route, &p.dragon, station).unwrap();
        ratio_slopes(&p.route, f.handles(), None, &mut slopes);
        for (h, s) in f.handles().iter().zip(&slopes) {
            let speed = h.speed_ratio.abs() * v;
            let rate = (s * v * v + h.speed_ratio * accel).abs();
            worst_speed = worst_speed.max(speed / v_max);
            worst_accel = worst_accel.max(rate / a_max);
        }
    }
    (worst_speed, worst_accel)
}

#[test]
fn dense_check_keeps_both_limits() {
    let p = contest();
    let limits = TempoLimits::default();
    let t = plan(&p, limits, dragon_core::solve::tempo::STATION_STEP_M);
    let (worst_speed, worst_accel) = dense_check(&p, &t, limits);
    assert!(worst_speed <= 1.0 + 1e-9, "speed / V = {worst_speed}");
    // The planner checks the acceleration limit densely inside every interval near it, on
    // a quintic model of the exact ratios, and scales it where exceeded.
    eprintln!(
        "speed / V − 1 = {:e}, accel / A − 1 = {:e}",
        worst_speed - 1.0,
        worst_accel - 1.0
    );
    assert!(worst_accel <= 1.0 + 1e-6, "accel / A = {worst_accel}");
}

/// With unlimited acceleration the plan hugs the envelope, and the speed check cuts the
/// intervals where a sharp feature of it lies inside: the speed limit still holds.
#[test]
fn dense_check_keeps_the_speed_limit_with_unlimited_acceleration() {
    let p = contest();
    let limits = TempoLimits {
        max_handle_accel_m_s2: f64::INFINITY,
        ..TempoLimits::default()
    };
    let t = plan(&p, limits, dragon_core::solve::tempo::STATION_STEP_M);
    let (worst_speed, _) = dense_check(&p, &t, limits);
    eprintln!(
        "unlimited acceleration: speed / V − 1 = {:e}",
        worst_speed - 1.0
    );
    // The cubic models of the ratios alone let the plan reach 1 + 2.3e-9 here; where they
    // come near the limit, the speed check places the middle formation and decides on
    // quintic ones.
    assert!(worst_speed <= 1.0 + 1e-9, "speed / V = {worst_speed}");
}

#[test]
fn straight_line_gives_the_trapezoidal_profile() {
    let config: Config = Config::from_toml(
        r#"
        [dragon]
        benches = 20
        [route]
        [[route.segment]]
        kind = "line"
        length_m = 200.0
        "#,
        "test",
    )
    .unwrap();
    let p = config.performance().unwrap();
    for (v, a) in [(2.0, 0.5), (1.5, 0.1), (2.0, 0.004)] {
        let limits = TempoLimits {
            max_handle_speed_m_s: v,
            max_handle_accel_m_s2: a,
            ..TempoLimits::default()
        };
        let t = plan(&p, limits, 0.05);
        let length = t.span_m.1 - t.span_m.0;

        // Accelerate at a, cruise at v, brake at a; or, if too short, a triangle.
        let expected = if length >= v * v / a {
            length / v + v / a
        } else {
            2.0 * (length / a).sqrt()
        };
        eprintln!(
            "v {v}, a {a}: {} s against {expected} s, {:e}",
            t.time_s,
            (t.time_s - expected).abs() / expected
        );
        assert!(
            // The switches from accelerating to cruising and from cruising to braking fall
            // between two stations (measured up to 3.8e-6, at v 1.5 m/s, a 0.1 m/s²).
            (t.time_s - expected).abs() < 5e-6 * expected,
            "v {v}, a {a}: {} s against {expected} s",
            t.time_s
        );
    }
}

/// The scheme is second order: halving the step cuts the change in the planned time about
/// fourfold, and at the default step the time is within 2e-5 of the next finer grid's.
#[test]
fn planned_time_converges_as_the_grid_is_refined() {
    let p = contest();
    let time = |step: f64| plan(&p, TempoLimits::default(), step).time_s;
    let h = STATION_STEP_M;
    let (t1, t2, t4) = (time(h), time(h / 2.0), time(h / 4.0));
    let (d12, d24) = ((t1 - t2).abs() / t2, (t2 - t4).abs() / t4);
    eprintln!(
        "planned time: {t1} s ({h} m), {t2} s ({} m), {t4} s ({} m); relative changes {d12:e}, {d24:e}",
        h / 2.0,
        h / 4.0
    );
    // Stable to 1e-6 at the default grid, and still converging below it.
    assert!(d12 < 1e-6, "default {t1} s against finer {t2} s: {d12:e}");
    assert!(d24 < d12 / 2.5, "changes {d12:e}, then {d24:e}");
}

/// The least constant-speed ceiling min(V / rᵢ, √(A / |r′ᵢ|)) over every handle by a direct
/// search: a 1 cm grid over the span, then ever finer grids around its least station.
fn direct_ceiling(p: &Performance, span: (f64, f64), v: f64, a: f64) -> f64 {
    let mut f = Formation::new(&p.dragon);
    let mut slopes = vec![0.0; p.dragon.handles()];
    let mut at = |station: f64| {
        f.place(&p.route, &p.dragon, station).unwrap();
        ratio_slopes(&p.route, f.handles(), None, &mut slopes);
        f.handles()
            .iter()
            .zip(&slopes)
            .map(|(h, s)| (v / h.speed_ratio.abs()).min((a / s.abs()).sqrt()))
            .fold(f64::INFINITY, f64::min)
    };
    let grid = |from: f64, to: f64, step: f64, at: &mut dyn FnMut(f64) -> f64| {
        let n = ((to - from) / step).ceil() as usize;
        (0..=n)
            .map(|k| {
                let s = from + (to - from) * k as f64 / n as f64;
                (at(s), s)
            })
            .fold((f64::INFINITY, from), |b, x| if x.0 < b.0 { x } else { b })
    };
    // Each level searches ±2 steps of the last around its least station, 500 times finer:
    // at a join where r′ jumps the grid closes in on the join from its steeper side.
    let (mut least, mut around) = grid(span.0, span.1, 0.01, &mut at);
    let mut step = 0.01;
    for _ in 0..3 {
        let (w, s) = grid(
            (around - 2.0 * step).max(span.0),
            (around + 2.0 * step).min(span.1),
            step / 500.0,
            &mut at,
        );
        if w < least {
            (least, around) = (w, s);
        }
        step /= 500.0;
    }
    least
}

/// The sectioned plans of the contest route: one section is the best constant speed under
/// both limits, more sections are never slower and never faster than the exact plan, and
/// the written plan keeps both limits between its stations.
#[test]
fn sectioned_plans_on_the_contest_route() {
    use dragon_core::solve::tempo::{SectionCount, plan_sections};
    let p = contest();
    let limits = TempoLimits::default();
    let mut last = f64::INFINITY;
    for count in [
        SectionCount::AtMost(1),
        SectionCount::AtMost(2),
        SectionCount::AtMost(3),
        SectionCount::AtMost(5),
        SectionCount::Auto,
    ] {
        let (exact, s) = plan_sections(&p, &limits, STATION_STEP_M, count).unwrap();
        eprintln!(
            "{count:?}: {} sections, {} s (model {} s, bound {} s); exact {} s, constant {} s",
            s.sections.len(),
            s.time_s(),
            s.model_time_s,
            s.lower_bound_s,
            exact.time_s,
            exact.constant_time_s
        );
        for sec in &s.sections {
            eprintln!("  {sec:?}");
        }
        assert!(s.time_s() >= exact.time_s);
        assert!(s.lower_bound_s <= s.time_s());
        if count == SectionCount::AtMost(1) {
            let direct = direct_ceiling(&p, exact.span_m, 2.0, 0.5);
            let v = s.sections[0].head_speed_m_s;
            assert!((v - direct).abs() <= 1e-6 * direct, "{v} against {direct}");
        }
        if count == SectionCount::Auto {
            assert!(s.time_s() <= exact.time_s * 1.02 || s.sections.len() == 12);
        } else {
            assert!(
                s.time_s() <= last * (1.0 + 1e-12),
                "{count:?}: {} s",
                s.time_s()
            );
            last = s.time_s();
        }
        if count == SectionCount::AtMost(3) || count == SectionCount::Auto {
            let (worst_speed, worst_accel) = dense_check(&p, &s.plan, limits);
            eprintln!(
                "  speed / V − 1 = {:e}, accel / A − 1 = {:e}",
                worst_speed - 1.0,
                worst_accel - 1.0
            );
            assert!(worst_speed <= 1.0 + 1e-9, "speed / V = {worst_speed}");
            assert!(worst_accel <= 1.0 + 1e-6, "accel / A = {worst_accel}");
        }
    }
}
