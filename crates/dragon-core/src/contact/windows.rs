//! Every contact window of a motion over a time span: the maximal intervals in which some
//! pair of non-neighbouring benches overlaps.
//!
//! A window opens at a first contact, found by conservative advancement
//! ([`ContactSearch::first_contact`]), so none is ever stepped over. It closes when every pair
//! is apart again. While the deepest pair overlaps by d, the window cannot close in a step over
//! which that pair's two benches together move by less than d (the displacement bounds of the
//! `certify` module, from the formations at the step's two ends): so the closing walk takes
//! only such certified steps, proposed from the pair's closing rate at the step's start and
//! halved until certified, and cannot pass the closing. Once the deepest overlap is below
//! 1e-10 m, its crossing is bracketed by probes at doubling offsets from a picosecond and
//! pinned by Brent's method; the window closes there if no other pair overlaps, and the walk
//! goes on otherwise. The next
//! window is then searched from just after the closing.

use crate::chain::{Formation, Motion, PlaceError};
use crate::collide::{Collider, PairFilter, PairSeparation, separation};
use crate::contact::certify::{Certifier, HandleStates, Verdict};
use crate::contact::{
    BenchMotion, Contact, ContactError, ContactOptions, ContactSearch, closing_rate_bound,
};
use crate::geometry::Rect;
use crate::roots::brent_root;

/// Overlaps shallower than this are closed by root finding rather than by stepping.
const CLOSE_BY_ROOT_M: f64 = 1e-10;

/// Windows that close and reopen within this time are reported as one.
pub const MERGE_GAP_S: f64 = 1e-6;

/// Most windows reported; a motion that opens more is reported up to here.
pub const MAX_WINDOWS: usize = 10_000;

/// One contact window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactWindow {
    /// When it opens: the first contact.
    pub contact: Contact,
    /// When every pair is apart again (the span's end if it is still open there).
    pub to_s: f64,
    /// Whether it was still open at the span's end.
    pub open_at_end: bool,
}

/// Every contact window of `motion` in `[t0_s, t1_s]`, in time order.
pub fn contact_windows(
    motion: &Motion,
    t0_s: f64,
    t1_s: f64,
    opts: &ContactOptions,
) -> Result<Vec<ContactWindow>, ContactError> {
    let mut search = ContactSearch::new(&motion.dragon);
    let mut closer = Closer::new(motion);
    let mut windows: Vec<ContactWindow> = Vec::new();
    let mut from = t0_s;
    while from < t1_s && windows.len() < MAX_WINDOWS {
        let Some(contact) = search.first_contact(motion, from, t1_s, opts)? else {
            break;
        };
        let (to_s, open_at_end) = closer.close(contact.time_s, t1_s, opts)?;
        match windows.last_mut() {
            // Reopened within the probe after the last closing: one window.
            Some(last) if contact.time_s <= last.to_s + MERGE_GAP_S => {
                last.to_s = to_s;
                last.open_at_end = open_at_end;
            }
            _ => windows.push(ContactWindow {
                contact,
                to_s,
                open_at_end,
            }),
        }
        if open_at_end {
            break;
        }
        from = closer.clear_after(to_s, t1_s)?;
    }
    Ok(windows)
}

/// Follows an open window to its closing.
struct Closer<'a> {
    motion: &'a Motion,
    formation: Formation,
    /// The benches placed at the far end of a proposed step.
    ahead: Formation,
    collider: Collider,
    certifier: Certifier,
    /// The near end of a step, as the certificate reads it.
    handles: [HandleStates; 2],
    rects: [Vec<Rect>; 2],
}

impl<'a> Closer<'a> {
    fn new(motion: &'a Motion) -> Self {
        Self {
            motion,
            formation: Formation::new(&motion.dragon),
            ahead: Formation::new(&motion.dragon),
            collider: Collider::new(),
            certifier: Certifier::default(),
            handles: Default::default(),
            rects: Default::default(),
        }
    }

    fn deepest(&mut self, time_s: f64) -> Result<Option<PairSeparation>, PlaceError> {
        self.motion.place(&mut self.formation, time_s)?;
        Ok(self
            .collider
            .closest_pair(&self.motion.dragon, &self.formation, PairFilter::All))
    }

    fn pair_distance(&mut self, (i, j): (usize, usize), time_s: f64) -> Result<f64, PlaceError> {
        let benches = j + 1;
        self.formation.place_prefix(
            &self.motion.route,
            &self.motion.dragon,
            self.motion.head_sigma_m(time_s),
            benches,
        )?;
        let d = &self.motion.dragon;
        Ok(separation(&self.formation.outline(d, i), &self.formation.outline(d, j)).distance_m)
    }

    fn rate(&self, (i, j): (usize, usize)) -> f64 {
        let d = &self.motion.dragon;
        let h = self.formation.handles();
        let v = self.motion.head_speed_m_s;
        let m = |b: usize| BenchMotion::of(&h[b], &h[b + 1], &self.formation.outline(d, b), v);
        closing_rate_bound(&m(i), &m(j))
    }

    /// Record the first `benches` benches of `formation` as end `slot` of a step.
    fn record(&mut self, slot: usize, ahead: bool, benches: usize) {
        let f = if ahead { &self.ahead } else { &self.formation };
        let (d, route) = (&self.motion.dragon, &self.motion.route);
        let h = &f.handles()[..=benches];
        self.handles[slot].record(route, d, h);
        self.rects[slot].clear();
        self.rects[slot].extend((0..benches).map(|k| f.outline(d, k)));
    }

    /// Whether pair `pair`, overlapping by `depth_m` at `time_s` (where `formation` stands),
    /// is certified to overlap throughout `[time_s, time_s + h]`: its signed distance cannot
    /// rise by the pair's displacement bound over the step (see the `certify` module), measured
    /// from either end.
    fn overlaps_throughout(
        &mut self,
        pair: (usize, usize),
        depth_m: f64,
        time_s: f64,
        h: f64,
    ) -> Result<bool, ContactError> {
        let benches = pair.1 + 1;
        self.record(0, false, benches);
        self.ahead.place_prefix(
            &self.motion.route,
            &self.motion.dragon,
            self.motion.head_sigma_m(time_s + h),
            benches,
        )?;
        self.record(1, true, benches);
        let d = &self.motion.dragon;
        let depth_then = -separation(
            &self.ahead.outline(d, pair.0),
            &self.ahead.outline(d, pair.1),
        )
        .distance_m;
        let end = |k: usize| {
            self.handles[k].step_end(time_s + if k == 0 { 0.0 } else { h }, &self.rects[k], None)
        };
        let (start, finish) = (end(0), end(1));
        match self
            .certifier
            .pair_displacement_m(self.motion, start, finish, pair)
        {
            Ok((from_start, from_end)) => Ok(from_start < depth_m || from_end < depth_then),
            Err(Verdict::Unfollowable { bench }) => {
                Err(ContactError::Unfollowable { time_s, bench })
            }
            Err(_) => Ok(false),
        }
    }

    /// The closing time of the window open at `open_s`, and whether it is still open at `t1_s`.
    fn close(
        &mut self,
        open_s: f64,
        t1_s: f64,
        opts: &ContactOptions,
    ) -> Result<(f64, bool), ContactError> {
        // Just inside the window: at the contact itself the pair only touches.
        let mut t = open_s + opts.time_tol_s;
        let mut steps = 0usize;
        loop {
            if t >= t1_s {
                return Ok((t1_s, true));
            }
            steps += 1;
            if steps > opts.max_steps {
                return Err(ContactError::StepLimit { time_s: t });
            }
            if steps.is_multiple_of(64) && opts.cancel.is_cancelled() {
                return Err(ContactError::Cancelled { time_s: t });
            }
            let Some(p) = self.deepest(t)? else {
                return Ok((t, false));
            };
            let depth = -p.separation.distance_m;
            if depth <= 0.0 {
                return Ok((t, false));
            }
            if depth > CLOSE_BY_ROOT_M {
                // A certified step: the deepest pair overlaps all through it, so the window
                // cannot close inside. Proposed from the rate at its start, halved until the
                // certificate holds.
                let rate = self.rate(p.benches).max(1e-12);
                let mut h = (depth / (opts.safety * rate))
                    .min(opts.max_step_s)
                    .min(t1_s - t);
                let mut taken = false;
                while h > opts.time_tol_s * 1e-3 {
                    if self.overlaps_throughout(p.benches, depth, t, h)? {
                        taken = true;
                        break;
                    }
                    h *= 0.5;
                }
                if taken {
                    t = (t + h).min(t1_s);
                    continue;
                }
            }
            // Bracket this pair's crossing by doubling probes, then pin it.
            let mut lo = t;
            let mut h = 1e-3 * opts.time_tol_s;
            let mut hi = None;
            while lo < t1_s && h < 1.0 {
                let tau = (t + h).min(t1_s);
                if self.pair_distance(p.benches, tau)? >= 0.0 {
                    hi = Some(tau);
                    break;
                }
                lo = tau;
                h *= 2.0;
            }
            let Some(hi) = hi else {
                t = lo;
                continue;
            };
            let mut failed = None;
            let root = brent_root(
                |tau| match self.pair_distance(p.benches, tau) {
                    Ok(d) => d,
                    Err(e) => {
                        failed = Some(e);
                        f64::NAN
                    }
                },
                lo,
                hi,
                0.1 * opts.time_tol_s,
            )
            .unwrap_or(hi);
            if let Some(e) = failed {
                return Err(e.into());
            }
            // Just past the root this pair is apart; the window closes if every pair is.
            let after = (root + opts.time_tol_s).min(hi.max(root));
            match self.deepest(after)? {
                Some(q) if q.separation.distance_m < 0.0 => t = after,
                _ => return Ok((root, false)),
            }
        }
    }

    /// A time shortly after the closing `to_s` at which the closing pair is measurably apart,
    /// to search the next window from (windows nearer than that are merged).
    fn clear_after(&mut self, to_s: f64, t1_s: f64) -> Result<f64, ContactError> {
        let mut h = 1e-7;
        while h < 1e-3 {
            let t = to_s + h;
            if t >= t1_s {
                return Ok(t1_s);
            }
            match self.deepest(t)? {
                // Overlapping again already: the next window opens here.
                Some(p) if p.separation.distance_m < 0.0 => return Ok(t),
                Some(p) if p.separation.distance_m < 1e-9 => h *= 2.0,
                _ => return Ok(t),
            }
        }
        Ok(to_s + h)
    }
}
