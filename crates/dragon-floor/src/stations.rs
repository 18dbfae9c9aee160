//! Setting a route out on the ground: stakes at regular stations and at every join, and the
//! cues a leader calls during the performance.
//!
//! A *station* is a distance along the route, measured from its start (σ − σ_start), where a
//! stake goes: every `station_m` metres, plus one at every join (the route's start, each
//! segment's end). Each stake carries what a team needs to set it with a tape: its
//! coordinates, the heading of the route there, and, on arcs and spirals, its distance and
//! bearing from the segment's centre. Stations are placed by the route's own arc-length
//! inverse, so consecutive ones are exactly `station_m` apart along the route.
//!
//! *Cues* are moments of the performance. The head's front handle moves at constant speed,
//! so the head reaches station s at t = (σ_start + s − σ_clock) / v exactly. The tail bench
//! reaches a join when its front handle does and has left it when its rear handle does; both
//! moments come from [`head_sigma_with_handle_at`]. The fastest handles are the local peaks
//! of the core's speed-ratio profile F(σ) (the largest |handle speed| / head speed of the
//! formation with its head at σ, [`RatioScan::local_peaks`]), sampled every [`SCAN_STEP_M`].

use dragon_core::solve::max_speed::SCAN_STEP_M;
use dragon_core::solve::perform::head_sigma_with_handle_at;
use dragon_core::{
    DVec2, Formation, Motion, PlaceError, RatioScan, Route, RoutePoint, Segment, SegmentCurve,
};

/// Most stations a plan may have.
pub const MAX_STATIONS: f64 = 1e6;

/// Why a route's stakes cannot be set out.
#[derive(Clone, Debug, PartialEq)]
pub enum StakeError {
    /// The station spacing is not a finite positive number.
    Spacing(f64),
    /// The spacing gives more than [`MAX_STATIONS`] stations.
    TooMany {
        /// The spacing.
        station_m: f64,
        /// The stations it would give.
        count: f64,
    },
    /// The route has no finite start or end.
    Unbounded,
    /// A station the route does not reach.
    OffRoute(f64),
}

impl std::fmt::Display for StakeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Spacing(v) => write!(
                f,
                "the station spacing must be a finite positive number, got {v}"
            ),
            Self::TooMany { station_m, count } => write!(
                f,
                "a station every {station_m} m gives {count} stations; at most {MAX_STATIONS}"
            ),
            Self::Unbounded => {
                f.write_str("a floor plan needs a route with a finite start and end")
            }
            Self::OffRoute(s) => write!(f, "station {s} m is not on the route"),
        }
    }
}

impl std::error::Error for StakeError {}

/// What a stake marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StakeKind {
    /// A regular station, every `station_m` metres from the route's start.
    Station,
    /// A join: the route's start (join 1), the end of segment k (join k + 1).
    Join(usize),
}

/// Where a stake lies from the centre of its arc or spiral.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FromCentre {
    /// The centre.
    pub centre_m: DVec2,
    /// Distance from the centre.
    pub distance_m: f64,
    /// Bearing from the centre, degrees counterclockwise from +x, in [0, 360).
    pub bearing_deg: f64,
}

/// One stake on the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stake {
    /// Distance along the route from its start.
    pub station_m: f64,
    /// What it marks.
    pub kind: StakeKind,
    /// The route position (segment and natural parameter).
    pub at: RoutePoint,
    /// Coordinates.
    pub position_m: DVec2,
    /// Direction of travel, degrees counterclockwise from +x, in [0, 360).
    pub heading_deg: f64,
    /// Distance and bearing from the segment's centre (arcs and spirals).
    pub from_centre: Option<FromCentre>,
}

/// Angle of `v` in degrees, in [0, 360).
pub fn bearing_deg(v: DVec2) -> f64 {
    let d = v.y.atan2(v.x).to_degrees();
    if d < 0.0 { d + 360.0 } else { d }
}

fn stake(route: &Route, station_m: f64, kind: StakeKind, at: RoutePoint) -> Stake {
    let frame = route.frame(at);
    let segment: &Segment = &route.segments()[at.segment];
    let from_centre = segment.centre().map(|c| FromCentre {
        centre_m: c,
        distance_m: (frame.position - c).length(),
        bearing_deg: bearing_deg(frame.position - c),
    });
    Stake {
        station_m,
        kind,
        at,
        position_m: frame.position,
        heading_deg: bearing_deg(frame.tangent),
        from_centre,
    }
}

/// Every stake of `route`: stations every `station_m` metres from its start to its end, and
/// every join, in order along the route (a join that falls on a station comes after it).
///
/// Fails unless `station_m` is finite and positive and gives at most [`MAX_STATIONS`]
/// stations on a route with finite ends.
pub fn stakes(route: &Route, station_m: f64) -> Result<Vec<Stake>, StakeError> {
    if !(station_m.is_finite() && station_m > 0.0) {
        return Err(StakeError::Spacing(station_m));
    }
    let (start, length) = (route.sigma_start_m(), route.length_m());
    if !(start.is_finite() && length.is_finite()) {
        return Err(StakeError::Unbounded);
    }
    let count = (length / station_m * (1.0 + 1e-12)).floor();
    if count > MAX_STATIONS {
        return Err(StakeError::TooMany { station_m, count });
    }
    let segments = route.segments();
    let mut out = Vec::with_capacity(count as usize + segments.len() + 2);
    let mut join = 0;
    let join_at = |k: usize| -> (f64, RoutePoint) {
        if k < segments.len() {
            let at = RoutePoint {
                segment: k,
                param: segments[k].start_param(),
            };
            (route.segment_start_m(k) - start, at)
        } else {
            let last = segments.len() - 1;
            let at = RoutePoint {
                segment: last,
                param: segments[last].end_param(),
            };
            (length, at)
        }
    };
    for i in 0..=count as usize {
        let s = (i as f64 * station_m).min(length);
        while join <= segments.len() && join_at(join).0 < s {
            let (sj, at) = join_at(join);
            out.push(stake(route, sj, StakeKind::Join(join + 1), at));
            join += 1;
        }
        let at = route.locate(start + s).ok_or(StakeError::OffRoute(s))?;
        out.push(stake(route, s, StakeKind::Station, at));
    }
    while join <= segments.len() {
        let (sj, at) = join_at(join);
        out.push(stake(route, sj, StakeKind::Join(join + 1), at));
        join += 1;
    }
    Ok(out)
}

/// What happens at a cue.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CueEvent {
    /// The head's front handle reaches a join (1-based, as in [`StakeKind::Join`]).
    HeadReachesJoin(usize),
    /// The head's front handle reaches a labelled station.
    HeadReachesStation,
    /// The tail's front handle reaches a join: the tail bench starts across it.
    TailReachesJoin(usize),
    /// The tail's rear handle reaches a join: the whole dragon has passed it.
    TailLeavesJoin(usize),
}

/// One cue of the performance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cue {
    /// When, on the performance's clock.
    pub time_s: f64,
    /// What happens.
    pub event: CueEvent,
    /// The handle (0-based) that arrives.
    pub handle: usize,
    /// Where: distance along the route from its start.
    pub station_m: f64,
    /// Where: coordinates.
    pub position_m: DVec2,
    /// The head's route σ at that moment.
    pub head_sigma_m: f64,
}

/// The cues of `motion` for `stakes`: the head at every join and at every station whose
/// number is a multiple of `label_every`, the tail reaching and leaving every join; in time
/// order. A tail cue the route cannot hold (past a coil-in's centre) is left out.
pub fn cues(motion: &Motion, stakes: &[Stake], station_m: f64, label_every: usize) -> Vec<Cue> {
    let route = &motion.route;
    let start = route.sigma_start_m();
    let rear = motion.dragon.handles() - 1;
    let mut out = Vec::new();
    let every = label_every.max(1) as f64 * station_m;
    for s in stakes {
        let sigma = start + s.station_m;
        let head_cue = |event| Cue {
            time_s: motion.time_at_sigma_s(sigma),
            event,
            handle: 0,
            station_m: s.station_m,
            position_m: s.position_m,
            head_sigma_m: sigma,
        };
        match s.kind {
            StakeKind::Station => {
                let k = s.station_m / every;
                if (k - k.round()).abs() < 1e-9 {
                    out.push(head_cue(CueEvent::HeadReachesStation));
                }
            }
            StakeKind::Join(j) => {
                out.push(head_cue(CueEvent::HeadReachesJoin(j)));
                for (handle, event) in [
                    (rear - 1, CueEvent::TailReachesJoin(j)),
                    (rear, CueEvent::TailLeavesJoin(j)),
                ] {
                    if let Some(head) =
                        head_sigma_with_handle_at(route, &motion.dragon, handle, sigma)
                    {
                        out.push(Cue {
                            time_s: motion.time_at_sigma_s(head),
                            event,
                            handle,
                            station_m: s.station_m,
                            position_m: s.position_m,
                            head_sigma_m: head,
                        });
                    }
                }
            }
        }
    }
    out.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    out
}

/// A moment when some handle moves fastest, a local maximum of the speed-ratio profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedCue {
    /// When.
    pub time_s: f64,
    /// The head's route σ then.
    pub head_sigma_m: f64,
    /// The fastest handle (0-based; the frontmost of several that share the speed).
    pub handle: usize,
    /// Its speed over the head's.
    pub ratio: f64,
    /// Its speed.
    pub speed_m_s: f64,
    /// Where it is.
    pub position_m: DVec2,
    /// Its distance along the route from the route's start.
    pub station_m: f64,
}

/// The `count` highest peaks of the speed-ratio profile with the head between route σ
/// `from_m` and `to_m`, fastest first; peaks closer than one scan step are one peak, and a
/// profile that never rises above the head's own speed has none.
pub fn fastest_handles(
    motion: &Motion,
    from_m: f64,
    to_m: f64,
    count: usize,
) -> Result<Vec<SpeedCue>, PlaceError> {
    let (route, dragon) = (&motion.route, &motion.dragon);
    let peaks = RatioScan::new(route, dragon).local_peaks(from_m, to_m, SCAN_STEP_M, count)?;
    let mut formation = Formation::new(dragon);
    peaks
        .into_iter()
        .map(|p| {
            formation.place(route, dragon, p.head_sigma_m)?;
            let h = &formation.handles()[p.handle];
            Ok(SpeedCue {
                time_s: motion.time_at_sigma_s(p.head_sigma_m),
                head_sigma_m: p.head_sigma_m,
                handle: p.handle,
                ratio: p.ratio,
                speed_m_s: p.ratio * motion.head_speed_m_s,
                position_m: h.position,
                station_m: route.sigma_m(h.at) - route.sigma_start_m(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use dragon_core::{Dragon, RouteDescription};

    /// The contest route of question 4 on its clock (t = 0 as the head starts the turn).
    fn contest() -> Motion {
        let route = RouteDescription::contest().build().unwrap();
        Motion {
            head_sigma_at_zero_m: route.segment_start_m(1),
            route,
            dragon: Dragon::CONTEST,
            head_speed_m_s: 1.0,
        }
    }

    #[test]
    fn stations_are_station_m_apart_along_the_route() {
        let m = contest();
        let stakes = stakes(&m.route, 0.7).unwrap();
        let st: Vec<_> = stakes
            .iter()
            .filter(|s| s.kind == StakeKind::Station)
            .collect();
        for w in st.windows(2) {
            let a = m.route.sigma_m(w[0].at);
            let b = m.route.sigma_m(w[1].at);
            assert!((b - a - 0.7).abs() < 1e-9, "{a} {b}");
        }
        let joins = stakes
            .iter()
            .filter(|s| matches!(s.kind, StakeKind::Join(_)))
            .count();
        assert_eq!(joins, m.route.segments().len() + 1);
    }

    #[test]
    fn zero_station_spacing_is_refused() {
        let e = stakes(&contest().route, 0.0).unwrap_err();
        assert_eq!(e, StakeError::Spacing(0.0));
    }

    #[test]
    fn head_cues_are_arc_length_over_speed() {
        let m = contest();
        let s = stakes(&m.route, 1.0).unwrap();
        for c in cues(&m, &s, 1.0, 5) {
            if c.handle == 0 {
                let t = (m.route.sigma_start_m() + c.station_m - m.head_sigma_at_zero_m)
                    / m.head_speed_m_s;
                assert!((c.time_s - t).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn the_fastest_peak_is_question_fives() {
        let m = contest();
        let peaks = fastest_handles(
            &m,
            m.head_sigma_at_zero_m - 10.0,
            m.head_sigma_at_zero_m + 40.0,
            5,
        )
        .unwrap();
        assert!(!peaks.is_empty());
        assert!(
            (peaks[0].ratio - 1.604793379).abs() < 1e-8,
            "{}",
            peaks[0].ratio
        );
        assert_eq!(peaks[0].handle, 3);
    }
}
