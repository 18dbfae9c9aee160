//! The body of the contact search's fuzz target, shared by the libFuzzer target
//! (fuzz/fuzz_targets/contact_truth.rs, nightly) and the property test that CI runs on stable
//! (crates/dragon-core/tests/contact_truth_fuzz.rs).
//!
//! Any bytes are read as a small route (1 to 4 lines and arcs of 0.8 to 10 m radius and 10°
//! to 720°, optionally after a spiral in, an S-turn and a spiral out), a dragon of 2 to 60
//! benches, a head speed of 0.3 to 3 m/s and a start time (the performance's own, negative,
//! 0 or positive), followed over at most 100 m of the head's travel; a route or dragon that
//! cannot be built or placed is skipped. The contact search must agree with the brute-force
//! reference of crates/dragon-core/tests/reference to 1e-7 s: every overlap the reference
//! samples lies in a reported window, every reported window overlaps, and every window the
//! reference resolves opens and closes where the search says.

#[path = "../../crates/dragon-core/tests/reference/mod.rs"]
mod reference;

use dragon_core::{SegmentShape, TurnSense};
use reference::{Case, arc, compare, from, line};

/// The tolerance of the comparison, as for the generated routes of contact_truth.rs.
const TOL_S: f64 = 1e-7;

/// How far the head travels in one case at most (Case::new allows up to 90 s at the speed,
/// times the speed where it is over 1 m/s).
const HEAD_TRAVEL_M: f64 = 100.0;

/// Reads the input a byte at a time; past its end every byte is 0, so that every input,
/// the empty one too, is a description.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }
    /// A value in `[lo, hi]` from two bytes.
    fn within(&mut self, lo: f64, hi: f64) -> f64 {
        let v = u16::from_le_bytes([self.byte(), self.byte()]);
        lo + (hi - lo) * f64::from(v) / f64::from(u16::MAX)
    }
    /// An integer in `lo..=hi` from one byte.
    fn count(&mut self, lo: usize, hi: usize) -> usize {
        lo + usize::from(self.byte()) % (hi - lo + 1)
    }
    fn turn(&mut self) -> TurnSense {
        if self.byte() & 1 == 0 {
            TurnSense::Left
        } else {
            TurnSense::Right
        }
    }
}

/// The case the bytes describe, or `None` where it cannot be built.
pub fn case(data: &[u8]) -> Option<Case> {
    let mut b = Bytes(data);
    let mut segments = Vec::new();
    let spiral = b.byte();
    if spiral & 1 == 1 {
        let pitch_m = b.within(1.2, 2.6);
        let to_r_m = b.within(3.0, 5.0);
        segments.push(SegmentShape::SpiralIn {
            pitch_m,
            from_r_m: to_r_m + b.within(2.0, 9.0),
            to_r_m,
            turn: b.turn(),
            centre_m: None,
            start_deg: None,
        });
        if spiral & 2 == 2 {
            segments.push(SegmentShape::STurn {
                ratio: b.within(1.2, 3.0),
            });
            segments.push(SegmentShape::SpiralOut {
                to_r_m: to_r_m + b.within(1.0, 9.0),
            });
        }
    }
    for _ in 0..b.count(1, 4) {
        if b.byte() & 1 == 0 {
            segments.push(line(b.within(0.5, 20.0)));
        } else {
            segments.push(arc(b.within(0.8, 10.0), b.within(10.0, 720.0), b.turn()));
        }
    }
    let benches = b.count(2, 60);
    let speed = b.within(0.3, 3.0);
    let from_s = match b.byte() % 4 {
        0 => None,
        1 => Some(-b.within(0.0, 30.0)),
        2 => Some(0.0),
        _ => Some(b.within(0.0, 30.0)),
    };
    let desc = from(
        (b.within(-5.0, 5.0), b.within(-5.0, 5.0)),
        b.within(0.0, 360.0),
        segments,
    );
    let name = format!("fuzz: {benches} benches at {speed} m/s from {from_s:?}, {desc:?}");
    let mut case = Case::new(&name, desc, benches, speed, from_s)?;
    // At most HEAD_TRAVEL_M of the head's travel: the cost of both the search and the
    // reference grows with it, and a fuzzer wants many short runs.
    case.t1 = case.t1.min(case.t0 + HEAD_TRAVEL_M / speed);
    Some(case)
}

/// Check one input; panics where the search and the reference disagree.
pub fn check(data: &[u8]) {
    compared(data);
}

/// As `check`; says whether the input described a case that could be built.
pub fn compared(data: &[u8]) -> bool {
    let Some(case) = case(data) else {
        return false;
    };
    compare(&case, TOL_S);
    true
}
