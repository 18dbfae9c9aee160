//! The contact search against a brute-force reference written apart from it (tests/reference:
//! the motion sampled densely, every non-neighbouring pair tested for overlap by its own
//! separating-axis test, and each change of "some pair overlaps" refined by bisection). Held
//! on the routes that once fooled the search and on thousands of generated ones (fixed seeds,
//! bounded time).

mod reference;

use dragon_core::{SegmentShape, TurnSense};
use reference::{Case, arc, compare, from, line, search};

// ---------------------------------------------------------------------------------------
// The routes that once fooled the search

/// The tolerance the regression routes are held to: the reference's bisection and the
/// search's own tolerance, 1e-9 s.
const EXACT_S: f64 = 2e-9;

#[test]
fn a_full_circle_after_a_run_up_runs_the_head_through_bench_18() {
    let desc = from(
        (0.0, -5.0),
        90.0,
        vec![line(5.0), arc(5.0, 360.0, TurnSense::Left), line(40.0)],
    );
    let case = Case::new("circle", desc, 30, 1.0, None).unwrap();
    let windows = compare(&case, EXACT_S);
    assert!(!windows.is_empty(), "the reference sees the overlap");
    let (found, _) = search(&case);
    assert!(
        found
            .iter()
            .any(|w| w.contact.time_s < 40.0 && 40.0 < w.to_s),
        "t = 40 s overlaps"
    );
}

#[test]
fn a_figure_eight_of_tangent_circles() {
    let eight = || {
        from(
            (0.0, 0.0),
            90.0,
            vec![
                line(5.0),
                arc(5.0, 360.0, TurnSense::Left),
                arc(5.0, 360.0, TurnSense::Right),
                line(20.0),
            ],
        )
    };
    let case = Case::new("eight", eight(), 30, 1.0, None).unwrap();
    assert!(!compare(&case, EXACT_S).is_empty());
    // Started inside the route, the windows close where the reference says, not late.
    let late = Case::new("eight from 20 s", eight(), 30, 1.0, Some(20.0)).unwrap();
    assert!(!compare(&late, EXACT_S).is_empty());
    // 18 benches are enough to collide from the default start.
    let short = Case::new("eight, 18 benches", eight(), 18, 1.0, None).unwrap();
    assert!(!compare(&short, EXACT_S).is_empty());
}

#[test]
fn two_laps_of_a_small_circle() {
    let desc = from(
        (0.0, 0.0),
        0.0,
        vec![line(3.0), arc(3.0, 720.0, TurnSense::Left), line(10.0)],
    );
    let case = Case::new("two laps", desc, 12, 1.0, None).unwrap();
    assert!(!compare(&case, EXACT_S).is_empty());
}

#[test]
fn a_lasso_whose_exit_crosses_its_entry() {
    let desc = from(
        (0.0, 0.0),
        0.0,
        vec![line(12.0), arc(4.0, 300.0, TurnSense::Left), line(25.0)],
    );
    let case = Case::new("lasso", desc, 30, 1.0, None).unwrap();
    assert!(!compare(&case, EXACT_S).is_empty());
}

// ---------------------------------------------------------------------------------------
// Generated routes

/// A small deterministic generator (xorshift64*), so that every run draws the same cases.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn within(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn pick(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn turn(&mut self) -> TurnSense {
        if self.pick(2) == 0 {
            TurnSense::Left
        } else {
            TurnSense::Right
        }
    }
}

/// One generated case: lines, arcs up to 720°, spirals in and out with S-turns, tangent
/// circles, lines across earlier segments; 2 to 300 benches; any start; 0.3 to 3 m/s.
fn generated(draw: &mut Draw, index: usize) -> Option<Case> {
    let mut segments = Vec::new();
    if draw.pick(6) == 0 {
        let pitch_m = draw.within(1.2, 2.6);
        let to_r_m = draw.within(3.0, 5.0);
        segments.push(SegmentShape::SpiralIn {
            pitch_m,
            from_r_m: to_r_m + draw.within(2.0, 9.0),
            to_r_m,
            turn: draw.turn(),
            centre_m: None,
            start_deg: None,
        });
        if draw.pick(3) > 0 {
            segments.push(SegmentShape::STurn {
                ratio: draw.within(1.2, 3.0),
            });
            segments.push(SegmentShape::SpiralOut {
                to_r_m: draw.within(to_r_m + 1.0, to_r_m + 9.0),
            });
        }
    }
    for _ in 0..1 + draw.pick(4) {
        match draw.pick(5) {
            0 | 1 => segments.push(line(draw.within(0.5, 20.0))),
            2 | 3 => segments.push(arc(
                draw.within(0.8, 9.0),
                draw.within(15.0, 720.0),
                draw.turn(),
            )),
            _ => {
                // Tangent circles: a full turn each way.
                let r = draw.within(2.0, 7.0);
                segments.push(arc(r, 360.0, TurnSense::Left));
                segments.push(arc(r, 360.0, TurnSense::Right));
            }
        }
    }
    let benches = match draw.pick(10) {
        0 => 61 + draw.pick(240),
        1..=3 => 2 + draw.pick(8),
        _ => 10 + draw.pick(51),
    };
    let speed = draw.within(0.3, 3.0);
    let from_s = match draw.pick(4) {
        0 => None,
        1 => Some(-draw.within(0.0, 30.0)),
        2 => Some(0.0),
        _ => Some(draw.within(0.0, 30.0)),
    };
    let desc = from(
        (draw.within(-5.0, 5.0), draw.within(-5.0, 5.0)),
        draw.within(0.0, 360.0),
        segments,
    );
    let name = format!(
        "generated #{index}: {benches} benches at {speed:.3} m/s from {from_s:?}, {desc:?}"
    );
    Case::new(&name, desc, benches, speed, from_s)
}

/// Cases `from..to` of the generated sequence, each against the reference.
fn generated_cases(from: usize, to: usize) {
    let mut draw = Draw(0x5eed_0b5e_55ed_c0de);
    let mut compared = 0;
    for index in 0..to {
        let case = generated(&mut draw, index);
        if index < from {
            continue;
        }
        if let Some(case) = case {
            compare(&case, 1e-7);
            compared += 1;
        }
    }
    assert!(
        compared * 10 >= (to - from) * 8,
        "only {compared} cases could be built"
    );
}

// 2,000 generated cases in eight tests, which the test harness runs side by side.
#[test]
fn generated_routes_0() {
    generated_cases(0, 250);
}

#[test]
fn generated_routes_1() {
    generated_cases(250, 500);
}

#[test]
fn generated_routes_2() {
    generated_cases(500, 750);
}

#[test]
fn generated_routes_3() {
    generated_cases(750, 1000);
}

#[test]
fn generated_routes_4() {
    generated_cases(1000, 1250);
}

#[test]
fn generated_routes_5() {
    generated_cases(1250, 1500);
}

#[test]
fn generated_routes_6() {
    generated_cases(1500, 1750);
}

#[test]
fn generated_routes_7() {
    generated_cases(1750, 2000);
}
