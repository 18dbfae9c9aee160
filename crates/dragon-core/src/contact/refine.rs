//! From where the walk stops to an exact answer, on one pair's exact signed distance: the time
//! a contact begins, or the bottom of a valley of the separation.
//!
//! # Refinement
//!
//! Near a contact the gap shrinks geometrically with each step. Once the limiting pair's gap
//! is below [`ContactOptions::touch_m`], probes at growing offsets find a time where that pair
//! overlaps, and [`brent_root`] on its exact signed distance pins the crossing to
//! [`ContactOptions::time_tol_s`]. A graze that comes within `touch_m` and never crosses counts
//! as a touch at the walk's time.
//!
//! # Valleys
//!
//! [`ContactSearch::min_separation`] stops its walk where a pair comes within
//! [`VALLEY_TRIGGER_M`] of the best separation so far, and golden-section search on that
//! pair's exact signed distance over the next [`VALLEY_SPAN_S`] finds the bottom of its valley.

use crate::chain::{Motion, PlaceError};
use crate::roots::{brent_root, golden_max};

use super::snapshot::NearPair;
use super::{Contact, ContactOptions, ContactSearch, Extreme};

/// The span over which [`ContactSearch::min_separation`] follows one pair's valley directly.
pub const VALLEY_SPAN_S: f64 = 0.5;

/// How close to the best separation so far a pair must come for
/// [`ContactSearch::min_separation`] to search its valley directly rather than walk through it.
pub const VALLEY_TRIGGER_M: f64 = 1e-3;

impl ContactSearch {
    /// The walk stands within `touch_m` of the level with pair `p`: probe at growing offsets,
    /// never beyond what the other pairs' budgets allow, for a time where `p` has crossed.
    pub(super) fn probe_crossing(
        &mut self,
        motion: &Motion,
        p: NearPair,
        opts: &ContactOptions,
    ) -> Result<Option<(f64, f64)>, PlaceError> {
        let t = self.walk.now().time_s;
        let (i, j) = (p.i as usize, p.j as usize);
        let level = opts.level_m;
        let other = self.walk.others_safe_s(&p, level, opts.safety);
        let mut lo = t;
        let mut h = opts.time_tol_s;
        while h <= other.min(1e-3) {
            let tau = t + h;
            if self.sampler.pair_separation(motion, i, j, tau)?.distance_m - level < 0.0 {
                return Ok(Some((lo, tau)));
            }
            lo = tau;
            h *= 2.0;
        }
        Ok(None)
    }

    /// When pair `p`, above the level at `lo_s` and below it at `hi_s`, reaches it: Brent's
    /// method on its exact signed distance, to a tenth of the time tolerance.
    pub(super) fn crossing_time(
        &mut self,
        motion: &Motion,
        p: NearPair,
        lo_s: f64,
        hi_s: f64,
        opts: &ContactOptions,
    ) -> f64 {
        let (i, j) = (p.i as usize, p.j as usize);
        let level = opts.level_m;
        brent_root(
            |tau| {
                self.sampler
                    .pair_separation(motion, i, j, tau)
                    .map_or(f64::NAN, |s| s.distance_m - level)
            },
            lo_s,
            hi_s,
            0.1 * opts.time_tol_s,
        )
        .unwrap_or(hi_s)
    }

    /// A contact of pair `p` at `time_s`.
    pub(super) fn contact_at(
        &mut self,
        motion: &Motion,
        p: NearPair,
        time_s: f64,
    ) -> Result<Contact, PlaceError> {
        let (i, j) = (p.i as usize, p.j as usize);
        let s = self.sampler.pair_separation(motion, i, j, time_s)?;
        Ok(Contact {
            time_s,
            benches: (i, j),
            feature: s.feature,
            separation_m: s.distance_m,
            steps: self.walk.steps(),
            placements: self.sampler.placements,
        })
    }

    /// Search the valley of pair `p` over `[at, at + VALLEY_SPAN_S]` (clipped to `t1_s`) and
    /// leave the pair out of the walk over that span.
    pub(super) fn valley(
        &mut self,
        motion: &Motion,
        p: NearPair,
        at: f64,
        t1_s: f64,
        tol_s: f64,
    ) -> Result<Extreme, PlaceError> {
        let (i, j) = (p.i as usize, p.j as usize);
        let hi = (at + VALLEY_SPAN_S).min(t1_s);
        let (tau, _) = self.pair_minimum(motion, (i, j), at, hi, tol_s)?;
        let separation = self.sampler.pair_separation(motion, i, j, tau)?;
        self.walk.skip(&p, at, hi);
        Ok(Extreme {
            time_s: tau,
            benches: (i, j),
            separation,
            lower_bound_m: f64::NEG_INFINITY,
            steps: 0,
            placements: 0,
        })
    }

    /// The smallest separation of the pair `benches` (0-based, i < j) over `[lo, hi]`, by
    /// golden-section search on its exact signed distance: the bottom of one valley, assuming
    /// the pair's distance is unimodal on the window. Only the benches up to `j` are placed.
    pub fn pair_valley(
        &mut self,
        motion: &Motion,
        benches: (usize, usize),
        lo_s: f64,
        hi_s: f64,
        tol_s: f64,
    ) -> Result<Extreme, PlaceError> {
        self.sampler.placements = 0;
        let (tau, _) = self.pair_minimum(motion, benches, lo_s, hi_s, tol_s)?;
        let separation = self
            .sampler
            .pair_separation(motion, benches.0, benches.1, tau)?;
        Ok(Extreme {
            time_s: tau,
            benches,
            separation,
            lower_bound_m: f64::NEG_INFINITY,
            steps: 0,
            placements: self.sampler.placements,
        })
    }

    /// Golden-section minimum of the exact signed distance of `pair` over `[lo, hi]`.
    fn pair_minimum(
        &mut self,
        motion: &Motion,
        (i, j): (usize, usize),
        lo: f64,
        hi: f64,
        tol_s: f64,
    ) -> Result<(f64, f64), PlaceError> {
        let sampler = &mut self.sampler;
        if hi <= lo {
            return Ok((lo, sampler.pair_separation(motion, i, j, lo)?.distance_m));
        }
        let mut failed = None;
        let (tau, neg) = golden_max(
            |x| match sampler.pair_separation(motion, i, j, x) {
                Ok(s) => -s.distance_m,
                Err(e) => {
                    failed = Some(e);
                    f64::NEG_INFINITY
                }
            },
            lo,
            hi,
            tol_s,
        );
        match failed {
            Some(e) => Err(e),
            None => Ok((tau, -neg)),
        }
    }
}
