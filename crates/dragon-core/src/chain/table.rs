//! A state table: every handle's position and speed at a list of times, as the result files
//! tabulate them.

use glam::DVec2;

use crate::chain::{Formation, Motion, PlaceError};

/// The times `from, from + step, …` up to and including `to` (within a rounding hair).
///
/// Each time is computed as `from + k·step`, so rounding does not accumulate.
pub fn time_grid(from_s: f64, to_s: f64, step_s: f64) -> Vec<f64> {
    let count = ((to_s - from_s) / step_s + 1e-9).floor() as usize + 1;
    (0..count).map(|k| from_s + k as f64 * step_s).collect()
}

/// Positions and speeds of every handle at each of a list of times.
#[derive(Clone, Debug, PartialEq)]
pub struct StateTable {
    /// The times, in seconds.
    pub times_s: Vec<f64>,
    /// Number of handles per row.
    pub handles: usize,
    /// Positions, time-major: `positions[t * handles + h]`.
    pub positions: Vec<DVec2>,
    /// Speeds in m/s, laid out like `positions`.
    pub speeds_m_s: Vec<f64>,
}

impl StateTable {
    /// Compute the table for `motion` at `times_s`.
    pub fn compute(motion: &Motion, times_s: &[f64]) -> Result<Self, PlaceError> {
        let handles = motion.dragon.handles();
        let mut positions = Vec::with_capacity(times_s.len() * handles);
        let mut speeds_m_s = Vec::with_capacity(times_s.len() * handles);
        let mut formation = Formation::new(&motion.dragon);
        for &t in times_s {
            motion.place(&mut formation, t)?;
            for h in formation.handles() {
                positions.push(h.position);
                // Speed is the magnitude: a handle pushed backwards along the route still moves.
                speeds_m_s.push((h.speed_ratio * motion.head_speed_m_s).abs());
            }
        }
        Ok(Self {
            times_s: times_s.to_vec(),
            handles,
            positions,
            speeds_m_s,
        })
    }

    /// Position of `handle` at the `time_index`-th time.
    #[inline]
    pub fn position(&self, time_index: usize, handle: usize) -> DVec2 {
        self.positions[time_index * self.handles + handle]
    }

    /// Speed of `handle` at the `time_index`-th time.
    #[inline]
    pub fn speed_m_s(&self, time_index: usize, handle: usize) -> f64 {
        self.speeds_m_s[time_index * self.handles + handle]
    }

    /// Index of the time closest to `time_s`, if any lies within a millisecond.
    pub fn time_index(&self, time_s: f64) -> Option<usize> {
        self.times_s.iter().position(|&t| (t - time_s).abs() < 1e-3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_includes_both_ends() {
        assert_eq!(time_grid(0.0, 300.0, 1.0).len(), 301);
        assert_eq!(time_grid(-100.0, 100.0, 1.0).len(), 201);
        let g = time_grid(0.0, 1.0, 0.1);
        assert_eq!(g.len(), 11);
        assert!((g[10] - 1.0).abs() < 1e-12);
    }
}
