//! The data the answers' figures draw, each from its question's answer: the separation of the
//! closest pair on the way to the first contact (question 2), the smallest sampled separation
//! at each pitch around the exact minimum pitch (question 3), and the largest handle-to-head
//! speed ratio along the turn (question 5). Each is computed from the configuration and the
//! answer alone, so a front end can start it as soon as that answer is found.

use dragon_core::collide::PairFilter;
use dragon_core::solve::max_speed::{ProfilePoint, ratio_profile};
use dragon_core::solve::min_pitch::{PitchProblem, SearchOptions, pitch_grid};
use dragon_core::{Motion, TracePoint, TurnGeometry, time_grid};
use dragon_core::{min_sampled_separation, separation_trace};
use dragon_io::Config;
use rayon::prelude::*;

use crate::Problem;

/// Sampling step of the speed curves along the turn, in seconds: fine enough that the speed
/// jumps of the turn (a bench crossing a join, every 1.65 s) are resolved rather than aliased.
pub const SPEED_STEP_S: f64 = 0.05;
/// Number of samples of the separation trace up to the contact.
pub const TRACE_SAMPLES: usize = 4000;
/// The pitch scan reaches this far on each side of the minimum pitch.
pub const SCAN_HALF_WIDTH_M: f64 = 0.1;
/// Spacing of the scanned pitches.
pub const SCAN_STEP_M: f64 = 0.004;
/// Samples of the separation along one pitch's way in to the circle, each a full
/// closest-pair query.
pub const SCAN_SAMPLES: usize = 200;

/// The question-4 motion on its clock (the head enters the turn at t = 0), with its turn.
pub fn turn_motion(config: &Config) -> Result<(Motion, TurnGeometry), Problem> {
    let setup = config.turnaround()?;
    Ok((setup.motion()?, setup.geometry()?))
}

/// The closest pair's separation on the coil-in motion from the start to `t_end_s` (the
/// first contact), at [`TRACE_SAMPLES`] even steps and at `t_end_s` itself.
pub fn contact_trace(config: &Config, t_end_s: f64) -> Result<Vec<TracePoint>, Problem> {
    let motion = config.coil_in()?.motion();
    let mut times = time_grid(0.0, t_end_s, t_end_s / TRACE_SAMPLES as f64);
    if times.last().is_none_or(|&t| t < t_end_s) {
        times.push(t_end_s);
    }
    // In chunks side by side; each chunk carries its own formation and broad phase.
    let chunks: Vec<Vec<_>> = times
        .par_chunks(TRACE_SAMPLES / 8)
        .map(|chunk| separation_trace(&motion, chunk, PairFilter::All))
        .collect::<Result<_, _>>()
        .map_err(|e| Problem::bad_input("coil.start_turn", format!("{e}")))?;
    Ok(chunks.into_iter().flatten().collect())
}

/// The scan around the exact minimum pitch, as its figure draws it.
#[derive(Clone, Debug, PartialEq)]
pub struct PitchScan {
    /// Pitches scanned, increasing, in metres.
    pub pitches_m: Vec<f64>,
    /// At each pitch, the smallest separation among the sampled moments of the way in, in
    /// metres: an upper bound of the true minimum.
    pub limiting_sep_m: Vec<f64>,
    /// Runs of scanned pitches with no sampled overlap, none below the exact minimum; the
    /// first run starts at the minimum itself when it begins within one step of it.
    pub feasible_m: Vec<(f64, f64)>,
    /// The exact minimum pitch, the core solver's answer.
    pub min_pitch_m: f64,
    /// Moments sampled on each pitch's way in, both ends included.
    pub samples_per_pitch: usize,
    /// The radius of the turnaround circle the head coils in to, in metres.
    pub circle_radius_m: f64,
}

impl PitchScan {
    /// Where the sampled curve rises through zero nearest the minimum pitch, by linear
    /// interpolation between scanned pitches: the threshold the samples alone would give.
    /// `None` if the curve never rises through zero.
    pub fn sampled_threshold_m(&self) -> Option<f64> {
        let (p, s) = (&self.pitches_m, &self.limiting_sep_m);
        (1..p.len().min(s.len()))
            .filter(|&i| s[i - 1] <= 0.0 && s[i] > 0.0)
            .map(|i| p[i - 1] + (p[i] - p[i - 1]) * (-s[i - 1] / (s[i] - s[i - 1])))
            .min_by(|a, b| {
                (a - self.min_pitch_m)
                    .abs()
                    .total_cmp(&(b - self.min_pitch_m).abs())
            })
    }
}

/// The question-3 scan around the exact minimum pitch `min_pitch_m`: at each pitch the
/// smallest separation on the way in, sampled in time (an upper bound of the true minimum; an
/// exact verdict costs up to a second a pitch), with the runs where no sample overlaps.
pub fn pitch_scan(config: &Config, min_pitch_m: f64) -> Result<PitchScan, Problem> {
    let problem = PitchProblem {
        coil: config.coil_in()?,
        radius_m: config.turn.radius_m,
    };
    let opts = SearchOptions::default_for(&problem);
    let from = (min_pitch_m - SCAN_HALF_WIDTH_M).max(opts.from_m);
    let to = min_pitch_m + SCAN_HALF_WIDTH_M;
    let pitches = pitch_grid(from, to, SCAN_STEP_M);
    let curve: Vec<f64> = pitches
        .par_iter()
        .map(|&p| {
            let t_end = problem.arrival_time_s(p);
            let times = time_grid(0.0, t_end, t_end / SCAN_SAMPLES as f64);
            min_sampled_separation(&problem.at(p).motion(), &times, PairFilter::All)
                .map_err(|e| Problem::bad_input("coil.pitch_m", format!("{e}")))
        })
        .collect::<Result<_, _>>()?;
    let mut feasible: Vec<(f64, f64)> = Vec::new();
    let mut run: Option<(f64, f64)> = None;
    for (&p, &sep) in pitches.iter().zip(&curve) {
        // Below the exact minimum nothing is feasible, whatever the samples say.
        let free = sep > 0.0 && p >= min_pitch_m;
        run = match (free, run) {
            (true, None) => Some((p, p)),
            (true, Some((a, _))) => Some((a, p)),
            (false, Some(r)) => {
                feasible.push(r);
                None
            }
            (false, None) => None,
        };
    }
    feasible.extend(run);
    if let Some(first) = feasible.first_mut()
        && first.0 - min_pitch_m < SCAN_STEP_M
    {
        first.0 = min_pitch_m;
    }
    Ok(PitchScan {
        pitches_m: pitches,
        limiting_sep_m: curve,
        feasible_m: feasible,
        min_pitch_m,
        // The grid runs from the start to the arrival, both included.
        samples_per_pitch: SCAN_SAMPLES + 1,
        circle_radius_m: problem.radius_m,
    })
}

/// The largest handle-to-head speed ratio along the configured turn, every [`SPEED_STEP_S`],
/// on the 1 m/s clock where time equals the head's route position.
pub fn speed_ratio_profile(config: &Config) -> Result<Vec<ProfilePoint>, Problem> {
    Ok(ratio_profile(&config.turnaround()?, SPEED_STEP_S)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pitch_scan_brackets_the_minimum_and_shades_nothing_below_it() {
        let config = Config::default();
        let min_pitch_m = 0.45;
        let scan = pitch_scan(&config, min_pitch_m).unwrap();
        assert_eq!(scan.pitches_m.len(), scan.limiting_sep_m.len());
        assert!(scan.pitches_m[0] < min_pitch_m && *scan.pitches_m.last().unwrap() > min_pitch_m);
        assert!(
            scan.feasible_m
                .iter()
                .all(|&(a, b)| a >= min_pitch_m && a <= b)
        );
        // Well below the minimum the dragon overlaps on the way in; well above it, it does not.
        assert!(scan.limiting_sep_m[0] < 0.0);
        assert!(*scan.limiting_sep_m.last().unwrap() > 0.0);
        assert_eq!(scan.samples_per_pitch, SCAN_SAMPLES + 1);
    }

    #[test]
    fn contact_trace_ends_at_the_contact_time() {
        let config = Config::default();
        let trace = contact_trace(&config, 412.473838).unwrap();
        assert_eq!(trace.len(), TRACE_SAMPLES + 1);
        let last = trace.last().unwrap();
        assert_eq!(last.time_s, 412.473838);
        // At the first contact the closest pair touches.
        assert!(last.separation_m.abs() < 1e-5, "{}", last.separation_m);
        assert!(trace.iter().all(|p| p.separation_m > -1e-5));
    }
}
