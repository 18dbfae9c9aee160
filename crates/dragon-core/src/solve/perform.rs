//! The whole performance on any route: every contact window, where the chain cannot follow,
//! the largest handle speed ratio and the head speed it allows, and the plaza the dragon
//! needs.
//!
//! Each part is the question-2, -4 or -5 method extended to a general route: contacts by
//! conservative advancement ([`contact_windows`]), chain jumps by the margin-and-grip scan
//! ([`first_jump_on`]) over the tight stretches, the speed ratio by the certified scan and
//! refinement of question 5 over the whole span (every handle placed, since on a general
//! route no stretch is known to be slower). The footprint is the box of every bench outline
//! over the span, each side found to 1e-6 m with the corner and moment that attain it
//! ([`crate::solve::footprint`]).

use crate::chain::Dragon;
use crate::chain::RatioScan;
use crate::chain::{Formation, Motion, PlaceError};
use crate::chain::{Jump, first_jump_on};
use crate::contact::{Contact, ContactError, ContactOptions};
use crate::contact::{ContactWindow, contact_windows};
use crate::roots::brent_root;
use crate::route::Route;
use crate::solve::footprint::footprint;
pub use crate::solve::footprint::{FOOTPRINT_STEP_M, Footprint, FootprintError, FootprintSide};
use crate::solve::max_speed::{SCAN_STEP_M, certified_peak};

/// A dragon performing a route.
#[derive(Clone, Debug)]
pub struct Performance {
    /// The route.
    pub route: Route,
    /// The dragon.
    pub dragon: Dragon,
    /// Constant speed of the head's front handle.
    pub head_speed_m_s: f64,
    /// t = 0 when the head reaches the start of this segment (0-based).
    pub clock_segment: usize,
    /// The limit on every handle's speed, for the head speed limit.
    pub max_handle_speed_m_s: f64,
    /// The span analysed; by default from the head at the route's start until the tail's
    /// rear handle reaches its end.
    pub span_s: Option<(f64, f64)>,
}

/// Why a performance cannot be analysed.
#[derive(Clone, Debug, PartialEq)]
pub enum PerformError {
    /// The span is unusable (bad input), with the reason.
    Span(String),
    /// The dragon cannot be placed on the route at some moment (bad input: impossible
    /// geometry).
    Place(PlaceError),
    /// The contact search gave up.
    Contact(ContactError),
    /// A later stage was stopped by its [`Cancel`](crate::Cancel) token.
    Stopped(crate::Cancelled),
}

impl std::fmt::Display for PerformError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Span(why) => f.write_str(why),
            Self::Place(e) => e.fmt(f),
            Self::Contact(e) => e.fmt(f),
            Self::Stopped(e) => write!(f, "the footprint search was stopped: {e}"),
        }
    }
}

impl std::error::Error for PerformError {}

impl From<PlaceError> for PerformError {
    fn from(e: PlaceError) -> Self {
        Self::Place(e)
    }
}

impl From<FootprintError> for PerformError {
    fn from(e: FootprintError) -> Self {
        match e {
            FootprintError::Place(p) => Self::Place(p),
            FootprintError::Stopped(c) => Self::Stopped(c),
        }
    }
}

impl From<ContactError> for PerformError {
    fn from(e: ContactError) -> Self {
        match e {
            ContactError::Place(p) => Self::Place(p),
            other => Self::Contact(other),
        }
    }
}

/// Where the chain first cannot follow the route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainJump {
    /// When.
    pub time_s: f64,
    /// The handle (0-based) that would have to leap: the rear handle of the bench.
    pub handle: usize,
    /// The scan's finding.
    pub jump: Jump,
}

/// The largest handle speed ratio over the span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedPeak {
    /// |handle speed| / head speed.
    pub ratio: f64,
    /// When.
    pub time_s: f64,
    /// Which handle (0-based).
    pub handle: usize,
}

/// Everything [`perform`] finds.
#[derive(Clone, Debug, PartialEq)]
pub struct PerformReport {
    /// The span analysed.
    pub span_s: (f64, f64),
    /// Every contact window, in time order.
    pub windows: Vec<ContactWindow>,
    /// The windows are every one from the span's start up to this time: the span's end,
    /// the chain jump, or just before it, where a bench spans a stretch too tight for the
    /// search to certify ([`ContactError::Unfollowable`]).
    pub contacts_to_s: f64,
    /// Where the chain cannot follow the route, if it cannot; contacts and speeds are then
    /// analysed up to that moment only.
    pub chain_jump: Option<ChainJump>,
    /// The largest speed ratio, unless the chain jumps (then speeds are unbounded).
    pub speed_peak: Option<SpeedPeak>,
    /// The largest head speed under the handle limit, unless the chain jumps.
    pub head_speed_limit_m_s: Option<f64>,
    /// The plaza needed.
    pub footprint: Footprint,
    /// Its sides: min x, max x, min y, max y, each with the corner and head position that
    /// attain it.
    pub footprint_sides: [FootprintSide; 4],
}

impl PerformReport {
    /// The span as the head's route σ under `motion`, the performance's.
    pub fn span_sigma_m(&self, motion: &Motion) -> (f64, f64) {
        (
            motion.head_sigma_m(self.span_s.0),
            motion.head_sigma_m(self.span_s.1),
        )
    }

    /// The footprint with its sides, as the footprint search gave them.
    pub fn footprint_found(&self) -> crate::solve::footprint::FootprintFound {
        crate::solve::footprint::FootprintFound {
            footprint: self.footprint,
            sides: self.footprint_sides,
        }
    }

    /// The first contact, if any.
    pub fn first_contact(&self) -> Option<&Contact> {
        self.windows.first().map(|w| &w.contact)
    }
}

/// The stages [`perform`] reports progress for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Finding where the chain cannot follow.
    ChainJumps,
    /// Finding every contact window.
    Contacts,
    /// The speed-ratio scan.
    Speeds,
    /// The footprint.
    Footprint,
}

impl Performance {
    /// The motion: head at route σ = σ(clock segment start) + v·t.
    pub fn motion(&self) -> Motion {
        Motion {
            route: self.route.clone(),
            dragon: self.dragon,
            head_sigma_at_zero_m: self.route.segment_start_m(self.clock_segment),
            head_speed_m_s: self.head_speed_m_s,
        }
    }

    /// The span analysed: the configured one, or from the head at the route's start until
    /// the tail's rear handle reaches its end. Where the route's lead-out cannot hold the
    /// dragon that far (a last coil-in spiral reaches its centre first), the span ends with
    /// the head at the route's end.
    pub fn span_s(&self) -> Result<(f64, f64), PerformError> {
        if let Some(span) = self.span_s {
            return Ok(span);
        }
        let motion = self.motion();
        let start = self.route.sigma_start_m();
        let end = self.route.sigma_end_m();
        let tail = self.dragon.handles() - 1;
        let head_end =
            head_sigma_with_handle_at(&self.route, &self.dragon, tail, end).unwrap_or(end);
        Ok((
            motion.time_at_sigma_s(start),
            motion.time_at_sigma_s(head_end),
        ))
    }
}

/// The head's route σ at which handle `handle` is at route σ `target_m`, or `None`.
///
/// A handle trails the head by at least the sum of the spacings in front of it (arc length
/// is at least the chord), so the search starts there and widens until it is past.
pub fn head_sigma_with_handle_at(
    route: &Route,
    dragon: &Dragon,
    handle: usize,
    target_m: f64,
) -> Option<f64> {
    if handle == 0 {
        return Some(target_m);
    }
    let mut formation = Formation::new(dragon);
    let mut lag = |head: f64| -> f64 {
        match formation.place_prefix(route, dragon, head, handle) {
            Ok(()) => route.sigma_m(formation.handles()[handle].at) - target_m,
            Err(_) => f64::NAN,
        }
    };
    let ahead: f64 = (0..handle).map(|b| dragon.spacing_m(b)).sum();
    // On a straight stretch the lag is exactly zero there; step back a hair so that the
    // bracket's low end is certainly behind.
    let lo = target_m + ahead - 1e-9 * (1.0 + ahead + target_m.abs());
    let mut hi = lo + 0.25 * ahead + 1.0;
    for _ in 0..200 {
        if lag(hi) > 0.0 {
            return brent_root(&mut lag, lo, hi, 1e-12);
        }
        hi += 0.5 * ahead + 1.0;
    }
    None
}

/// Analyse the performance. `progress(stage, fraction)` is told as each stage ends.
pub fn perform(
    p: &Performance,
    progress: &mut dyn FnMut(Stage, f64),
) -> Result<PerformReport, PerformError> {
    let (t0, t1) = p.span_s()?;
    if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
        return Err(PerformError::Span(format!(
            "the span must be two finite times, the second later, got {t0} and {t1}"
        )));
    }
    let motion = p.motion();
    let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
    // Check the whole dragon can stand at both ends before the long work.
    motion.formation_at(t0)?;
    motion.formation_at(t1)?;
    let cancel = crate::Cancel::current();
    let stopped = |time_s| PerformError::Contact(ContactError::Cancelled { time_s });
    let chain_jump = chain_jump(p, &motion, t0, t1)?;
    cancel.check().map_err(|_| stopped(t0))?;
    progress(Stage::ChainJumps, 1.0);
    let end_s = chain_jump.map_or(t1, |j| j.time_s);
    let (windows, contacts_to_s) = contacts_up_to(&motion, t0, end_s, chain_jump.is_some())?;
    cancel.check().map_err(|_| stopped(t0))?;
    progress(Stage::Contacts, 1.0);
    let speed_peak = match chain_jump {
        None => Some(speed_peak_over(&motion, s0, s1)?),
        Some(_) => None,
    };
    let head_speed_limit_m_s = speed_peak.map(|s| p.max_handle_speed_m_s / s.ratio);
    cancel.check().map_err(|_| stopped(t0))?;
    progress(Stage::Speeds, 1.0);
    let found = footprint(&motion, s0, s1)?;
    progress(Stage::Footprint, 1.0);
    Ok(PerformReport {
        span_s: (t0, t1),
        windows,
        contacts_to_s,
        chain_jump,
        speed_peak,
        head_speed_limit_m_s,
        footprint: found.footprint,
        footprint_sides: found.sides,
    })
}

/// Every contact window over `[t0, end_s]`, and the time up to which they are all of them.
/// Beside a chain jump (`jumps`) the search may be unable to certify the last moments before
/// it; the windows then run up to where it stopped.
fn contacts_up_to(
    motion: &Motion,
    t0: f64,
    end_s: f64,
    jumps: bool,
) -> Result<(Vec<ContactWindow>, f64), PerformError> {
    if end_s <= t0 {
        return Ok((Vec::new(), t0));
    }
    let opts = ContactOptions::default();
    match contact_windows(motion, t0, end_s, &opts) {
        Ok(w) => Ok((w, end_s)),
        Err(ContactError::Unfollowable { time_s, .. }) if jumps => {
            if time_s <= t0 {
                return Ok((Vec::new(), t0));
            }
            Ok((contact_windows(motion, t0, time_s, &opts)?, time_s))
        }
        Err(e) => Err(e.into()),
    }
}

/// The largest speed ratio with the head between route σ `s0` and `s1`, by the certified
/// scan of question 5 with every handle placed.
fn speed_peak_over(motion: &Motion, s0: f64, s1: f64) -> Result<SpeedPeak, PerformError> {
    let mut eval = RatioScan::new(&motion.route, &motion.dragon);
    let (best, _, _) =
        certified_peak(&mut eval, s0, s1, SCAN_STEP_M).map_err(|e| PerformError::Span(e.reason))?;
    Ok(SpeedPeak {
        ratio: best.ratio,
        time_s: motion.time_at_sigma_s(best.head_sigma_m),
        handle: best.handle,
    })
}

/// What limits the head's speed on a route: the largest speed ratio and the head speed limit,
/// or the chain jump that makes speeds unbounded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpeedLimit {
    /// The chain follows the route: the peak, and limit / peak.
    Bounded {
        /// The largest ratio.
        peak: SpeedPeak,
        /// The largest head speed under the handle limit.
        head_speed_m_s: f64,
    },
    /// The chain cannot follow: speeds grow without bound near this moment.
    Unbounded(ChainJump),
}

/// The head speed limit over the span (question 5 on any route), without the contact search.
pub fn speed_limit(p: &Performance) -> Result<SpeedLimit, PerformError> {
    let (t0, t1) = p.span_s()?;
    let motion = p.motion();
    let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
    if let Some(j) = chain_jump(p, &motion, t0, t1)? {
        return Ok(SpeedLimit::Unbounded(j));
    }
    let peak = speed_peak_over(&motion, s0, s1)?;
    Ok(SpeedLimit::Bounded {
        peak,
        head_speed_m_s: p.max_handle_speed_m_s / peak.ratio,
    })
}

/// The first chain jump with the head in the span, if any.
fn chain_jump(
    p: &Performance,
    motion: &Motion,
    t0: f64,
    t1: f64,
) -> Result<Option<ChainJump>, PerformError> {
    let s1 = motion.head_sigma_m(t1);
    // The first handle of every spacing passes every place of the route the dragon covers.
    let rear_start = {
        let f = motion.formation_at(t0)?;
        motion.route.sigma_m(f.handles()[p.dragon.handles() - 1].at)
    };
    Ok(
        first_jump_on(&motion.route, &p.dragon, rear_start, s1).and_then(|jump| {
            let head = head_sigma_with_handle_at(
                &motion.route,
                &p.dragon,
                jump.bench,
                jump.front_sigma_m,
            )?;
            let time_s = motion.time_at_sigma_s(head);
            (time_s <= t1).then_some(ChainJump {
                time_s: time_s.max(t0),
                handle: jump.bench + 1,
                jump,
            })
        }),
    )
}
