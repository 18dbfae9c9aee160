//! What a solver's work grows with, estimated before it starts: the way the head travels
//! over the analysed span times the handles placed along it, in handle-metres. Every walk of
//! the solvers (the footprint's, the speed scan's, the contact search's advancement) steps
//! along the head's way and places the handles at each step, so its time is proportional to
//! this product, with a constant of its own. A front end compares the estimate with its
//! limit and refuses, naming the key, instead of running for hours; below the limit the run
//! shows its progress.

use crate::error::InputError;
use crate::solve::coil::CoilIn;
use crate::solve::perform::{PerformError, Performance};
use crate::solve::turnaround::Turnaround;

/// A solver's estimated work.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Work {
    /// How far the head travels over the span analysed, in metres.
    pub head_travel_m: f64,
    /// Handles placed at each step.
    pub handles: usize,
}

impl Work {
    /// Head travel times handles: the walks' work, in handle-metres.
    pub fn handle_m(&self) -> f64 {
        self.head_travel_m * self.handles as f64
    }
}

impl Performance {
    /// The work of [`perform`](crate::solve::perform::perform) on this performance.
    pub fn work_estimate(&self) -> Result<Work, PerformError> {
        let (t0, t1) = self.span_s()?;
        Ok(Work {
            head_travel_m: ((t1 - t0) * self.head_speed_m_s).abs(),
            handles: self.dragon.handles(),
        })
    }
}

impl CoilIn {
    /// The work of one contact search along the whole coil-in, from the head's start to the
    /// centre (questions 2 and 3 walk at most this far at one pitch).
    pub fn work_estimate(&self) -> Work {
        Work {
            head_travel_m: self.spiral().arc_length_m(self.start_theta_rad()),
            handles: self.dragon.handles(),
        }
    }
}

impl Turnaround {
    /// The work of one contact search over the passage through the turn: the head travels
    /// the S-turn and the dragon's length after it, until the tail's rear handle has left.
    /// The shortest-turn search runs a few dozen such passages.
    pub fn passage_work_estimate(&self) -> Result<Work, InputError> {
        let dragon_m: f64 = (0..self.dragon.benches())
            .map(|b| self.dragon.spacing_m(b))
            .sum();
        Ok(Work {
            head_travel_m: self.geometry()?.length_m() + dragon_m,
            handles: self.dragon.handles(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn work_grows_with_the_way_and_the_handles() {
        let contest = CoilIn::CONTEST.work_estimate();
        // The head's way from the 16th turn to the centre: π·p·N² ≈ 442 m.
        assert!((contest.head_travel_m - 442.3).abs() < 0.5, "{contest:?}");
        assert_eq!(contest.handles, 224);
        let longer = CoilIn {
            start_turn: 32.0,
            ..CoilIn::CONTEST
        }
        .work_estimate();
        assert!((longer.handle_m() / contest.handle_m() - 4.0).abs() < 0.01);
        // The contest passage: the 13.621 m S-turn and the dragon's 369.16 m between its
        // first and last handles (2.86 m + 222 × 1.65 m).
        let passage = Turnaround::CONTEST.passage_work_estimate().unwrap();
        assert!(
            (passage.head_travel_m - (13.621 + 369.16)).abs() < 0.01,
            "{passage:?}"
        );
    }
}
