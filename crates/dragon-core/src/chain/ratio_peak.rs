//! The speed ratio as a function of the head's station: F(σ), the largest |handle speed| /
//! head speed of the formation whose head is at route σ, and the handle that has it.
//!
//! [`RatioScan`] is the one evaluator of F: question 5's certified maximum, the performance's
//! speed peak and the floor plan's fastest-handle cues all place their formations through it.
//! [`RatioScan::local_peaks`] samples F on a grid and refines each local maximum by golden
//! section; the certified global maximum (with its Lipschitz bound) is question 5's
//! [`max_speed`](crate::solve::max_speed) module.

use crate::chain::{Dragon, Formation, PlaceError};
use crate::roots::golden_max;
use crate::route::Route;

/// The largest handle-speed ratio of one formation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RatioPeak {
    /// Head route σ.
    pub head_sigma_m: f64,
    /// The largest |handle speed| / head speed.
    pub ratio: f64,
    /// The handle (0-based) that has it; the frontmost of several that share it to 1e-12.
    pub handle: usize,
}

/// Places formations (or their fronts) on a route and reports their largest speed ratio,
/// reusing one [`Formation`]'s storage.
pub struct RatioScan<'a> {
    route: &'a Route,
    dragon: &'a Dragon,
    formation: Formation,
    /// Stop placing once a handle and its predecessor both ride segment 0 (the coil-in
    /// spiral of the turnaround, where every follower is slower than the one before).
    cut_on_first_segment: bool,
    evaluations: usize,
}

impl<'a> RatioScan<'a> {
    /// A scan of every handle of `dragon` on `route`.
    pub fn new(route: &'a Route, dragon: &'a Dragon) -> Self {
        Self::with_cut(route, dragon, false)
    }

    /// A scan that stops placing a formation once a handle and its predecessor both ride the
    /// route's first segment, when `cut_on_first_segment`: on the coil-in spiral of the
    /// turnaround every follower is slower than the one before, so the handles behind cannot
    /// raise the peak.
    pub(crate) fn with_cut(
        route: &'a Route,
        dragon: &'a Dragon,
        cut_on_first_segment: bool,
    ) -> Self {
        Self {
            route,
            dragon,
            formation: Formation::new(dragon),
            cut_on_first_segment,
            evaluations: 0,
        }
    }

    /// How many formations (or prefixes) have been placed.
    pub fn evaluations(&self) -> usize {
        self.evaluations
    }

    /// The largest |ratio| of the formation whose head is at `head_sigma_m`, or why it cannot
    /// be placed.
    pub fn try_peak(&mut self, head_sigma_m: f64) -> Result<RatioPeak, PlaceError> {
        self.evaluations += 1;
        let cut = self.cut_on_first_segment;
        let placed = self.formation.place_until(
            self.route,
            self.dragon,
            head_sigma_m,
            |_, front, rear| cut && front.at.segment == 0 && rear.at.segment == 0,
        )?;
        let mut best = RatioPeak {
            head_sigma_m,
            ratio: 1.0,
            handle: 0,
        };
        for (i, h) in self.formation.handles()[..placed]
            .iter()
            .enumerate()
            .skip(1)
        {
            let ratio = h.speed_ratio.abs();
            // Handles on one arc share a ratio (equal chords of a circle): report the
            // frontmost of them, and so ignore gains at the rounding level.
            if ratio > best.ratio * (1.0 + 1e-12) {
                best.ratio = ratio;
                best.handle = i;
            } else if ratio > best.ratio {
                best.ratio = ratio;
            }
        }
        Ok(best)
    }

    /// [`RatioScan::try_peak`], `None` where the formation cannot be placed.
    pub fn peak(&mut self, head_sigma_m: f64) -> Option<RatioPeak> {
        self.try_peak(head_sigma_m).ok()
    }

    /// The local maxima of F with the head between route σ `from_m` and `to_m`, highest
    /// first, at most `count`: F is sampled every `step_m` (rounded so that the samples
    /// divide the span evenly), each sample above the head's own ratio 1 that is not below
    /// its neighbours is refined by golden section to 1e-10 m between them, and peaks of one
    /// handle closer than one sample step are one peak.
    ///
    /// Here F is the ratio of the frontmost fastest handle itself (a handle behind counts only
    /// if it is faster by more than 1e-12 relative), which differs from [`RatioScan::peak`]'s
    /// largest ratio only where handles tie to 1e-12: a cue names a handle, and reports that
    /// handle's speed.
    pub fn local_peaks(
        &mut self,
        from_m: f64,
        to_m: f64,
        step_m: f64,
        count: usize,
    ) -> Result<Vec<RatioPeak>, PlaceError> {
        let n = ((to_m - from_m) / step_m).ceil().max(1.0) as usize;
        let step = (to_m - from_m) / n as f64;
        let mut samples = Vec::with_capacity(n + 1);
        for k in 0..=n {
            samples.push(self.fastest(from_m + step * k as f64)?.ratio);
        }
        // Local maxima of the samples above the head's own speed, highest first.
        let mut candidates: Vec<usize> = (0..=n)
            .filter(|&k| {
                let left = if k > 0 {
                    samples[k - 1]
                } else {
                    f64::NEG_INFINITY
                };
                let right = if k < n {
                    samples[k + 1]
                } else {
                    f64::NEG_INFINITY
                };
                samples[k] > 1.0 + 1e-9 && samples[k] >= left && samples[k] > right
            })
            .collect();
        candidates.sort_by(|&a, &b| samples[b].total_cmp(&samples[a]));
        candidates.truncate(4 * count + 4);
        let mut peaks: Vec<RatioPeak> = Vec::new();
        for k in candidates {
            let lo = from_m + step * k.saturating_sub(1) as f64;
            let hi = (from_m + step * (k + 1) as f64).min(to_m);
            let (s, _) = golden_max(
                |s| self.fastest(s).map_or(f64::NEG_INFINITY, |p| p.ratio),
                lo,
                hi,
                1e-10,
            );
            let p = self.fastest(s)?;
            if peaks
                .iter()
                .any(|q| (q.head_sigma_m - s).abs() < step && q.handle == p.handle)
            {
                continue;
            }
            peaks.push(p);
        }
        peaks.sort_by(|a, b| b.ratio.total_cmp(&a.ratio));
        peaks.truncate(count);
        Ok(peaks)
    }

    /// Place every handle with the head at `head_sigma_m` and report [`frontmost_fastest`].
    fn fastest(&mut self, head_sigma_m: f64) -> Result<RatioPeak, PlaceError> {
        self.evaluations += 1;
        self.formation
            .place(self.route, self.dragon, head_sigma_m)?;
        let (ratio, handle) = frontmost_fastest(&self.formation);
        Ok(RatioPeak {
            head_sigma_m,
            ratio,
            handle,
        })
    }
}

/// The frontmost of the fastest handles of a placed formation and its own |speed ratio|: a
/// handle behind counts only if it is faster by more than 1e-12 relative, so handles on one
/// arc (which share their ratio) report the first of them.
fn frontmost_fastest(formation: &Formation) -> (f64, usize) {
    let mut best = (1.0, 0);
    for (i, h) in formation.handles().iter().enumerate().skip(1) {
        let r = h.speed_ratio.abs();
        if r > best.0 * (1.0 + 1e-12) {
            best = (r, i);
        }
    }
    best
}
