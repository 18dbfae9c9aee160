//! The cue sheet on a tempo plan: every cue at the plan's time instead of the constant
//! speed's, the fastest moments at the plan's speed, a cue at each change of tempo ("head
//! slows to 1.10 m/s at station 120 m"), and, for a sectioned plan, a drum cue where each
//! section begins ("drum to 96 BPM at stake 14"). Every cue carries its bar and the drum's
//! tempo in force. One clock: t = 0 at the head's first step (the span's start).

use dragon_core::Motion;
use dragon_core::solve::tempo::{Section, TempoPlan};
use dragon_io::beats::Drum;

use crate::stations::Stake;
use crate::tables::CueRow;

/// A change of tempo is cued when the head's speed has moved this much since the last cue.
pub const TEMPO_CUE_STEP_M_S: f64 = 0.05;

/// How the tempo plan's clock is named, on the sheet and in the printed cues.
pub const TEMPO_CLOCK_EN: &str = "t from the head's first step";
/// The same in Chinese, on the sheet.
pub const TEMPO_CLOCK_ZH: &str = "t 自龙头迈出第一步起";

/// A section's start, cued: the drum changes tempo.
#[derive(Clone, Debug, PartialEq)]
pub struct DrumCue {
    /// When, s on the tempo clock.
    pub time_s: f64,
    /// The head's station, m from the route's start.
    pub station_m: f64,
    /// The stake nearest it, counted from 1 in `stakes.csv` order.
    pub stake: usize,
    /// The section's tempo.
    pub bpm: f64,
    /// The section's head speed, m/s.
    pub head_speed_m_s: f64,
    /// The bar it falls in.
    pub bar: u64,
}

/// The tempo plan's clock, and what it says at each moment of the constant-speed clock the
/// plan was measured on.
#[derive(Clone, Debug)]
pub struct TempoClock {
    /// The plan followed.
    pub plan: TempoPlan,
    /// Its sections, when asked (empty otherwise).
    pub sections: Vec<Section>,
    /// The drum: the carrier's step and the beats in a bar.
    pub drum: Drum,
    /// The drum's cues, one where each section begins.
    pub drums: Vec<DrumCue>,
    head_sigma_at_zero_m: f64,
    head_speed_m_s: f64,
}

impl TempoClock {
    /// The clock of `plan` (with `sections`, possibly none) for `motion`, whose stakes are
    /// `stakes`.
    pub fn new(
        motion: &Motion,
        plan: TempoPlan,
        sections: Vec<Section>,
        drum: Drum,
        stakes: &[Stake],
    ) -> Self {
        let mut clock = Self {
            plan,
            sections,
            drum,
            drums: Vec::new(),
            head_sigma_at_zero_m: motion.head_sigma_m(0.0),
            head_speed_m_s: motion.head_speed_m_s,
        };
        let start = motion.route.sigma_start_m();
        clock.drums = clock
            .sections
            .iter()
            .map(|s| {
                let station_m = s.from_station_m - start;
                DrumCue {
                    time_s: s.from_s,
                    station_m,
                    stake: nearest_stake(stakes, station_m),
                    bpm: drum.bpm(s.head_speed_m_s),
                    head_speed_m_s: s.head_speed_m_s,
                    bar: clock.bar_at_station(s.from_station_m),
                }
            })
            .collect();
        clock
    }

    /// The head's station (route σ) at `time_s` on the constant-speed clock.
    fn station(&self, time_s: f64) -> f64 {
        self.head_sigma_at_zero_m + self.head_speed_m_s * time_s
    }

    /// `time_s` of the constant-speed clock on the tempo clock, and the head's planned speed
    /// then.
    pub fn at(&self, time_s: f64) -> (f64, f64) {
        self.plan.at_station(self.station(time_s))
    }

    /// The bar (from 1) the head is in at route station `sigma_m`: the beats so far are its
    /// distance from the span's start over the stride.
    pub fn bar_at_station(&self, sigma_m: f64) -> u64 {
        let beats = ((sigma_m - self.plan.span_m.0).max(0.0) / self.drum.stride_m).floor();
        (beats / f64::from(self.drum.beats_per_bar)).floor() as u64 + 1
    }

    /// The bar at `time_s` on the constant-speed clock.
    pub fn bar(&self, time_s: f64) -> u64 {
        self.bar_at_station(self.station(time_s))
    }

    /// The drum's tempo at `plan_time_s` on the tempo clock: the section's in force, or
    /// without sections the head's speed then as beats per minute.
    pub fn bpm(&self, plan_time_s: f64) -> f64 {
        if self.sections.is_empty() {
            return self.drum.bpm(self.plan.at_time(plan_time_s).1);
        }
        let k = self
            .sections
            .partition_point(|s| s.from_s <= plan_time_s + 1e-9)
            .max(1);
        self.drum.bpm(self.sections[k - 1].head_speed_m_s)
    }

    /// The bar at the end of the plan.
    pub fn last_bar(&self) -> u64 {
        self.bar_at_station(self.plan.span_m.1)
    }
}

/// The stake (from 1) nearest station `station_m` (m from the route's start).
fn nearest_stake(stakes: &[Stake], station_m: f64) -> usize {
    let k = stakes.partition_point(|s| s.station_m < station_m);
    let best = [k.saturating_sub(1), k.min(stakes.len().saturating_sub(1))]
        .into_iter()
        .min_by(|&a, &b| {
            (stakes[a].station_m - station_m)
                .abs()
                .total_cmp(&(stakes[b].station_m - station_m).abs())
        })
        .unwrap_or(0);
    best + 1
}

/// `rows` (on `motion`'s constant-speed clock) moved onto the tempo clock, t = 0 at the
/// span's start, with the tempo changes (or with sections the drum's cues) added, each with
/// its bar and tempo, in time order.
pub fn on_tempo(rows: Vec<CueRow>, motion: &Motion, clock: &TempoClock) -> Vec<CueRow> {
    let plan = &clock.plan;
    let start = motion.route.sigma_start_m();
    let mut out: Vec<CueRow> = rows
        .into_iter()
        .map(|mut r| {
            let (time_s, v) = clock.at(r.time_s);
            r.bar = Some(clock.bar(r.time_s));
            if r.event.starts_with("end of the performance") {
                r.event = format!(
                    "end of the performance, duration {:.6} s at the planned tempo",
                    plan.time_s
                );
                r.bar = Some(clock.last_bar());
            }
            // A handle's speed scales with the head's.
            r.speed_m_s = r.speed_m_s.map(|s| s * v / motion.head_speed_m_s);
            r.time_s = time_s;
            r
        })
        .collect();
    let place = |station: f64| {
        motion.route.point_and_tangent(
            motion
                .route
                .locate(station)
                .unwrap_or_else(|| motion.route.locate(start).expect("the route's start")),
        )
    };
    if clock.sections.is_empty() {
        out.extend(
            tempo_changes(plan)
                .into_iter()
                .map(|(time_s, station, v, faster)| {
                    let (position, _) = place(station);
                    CueRow {
                        time_s,
                        event: format!(
                            "head {} to {v:.2} m/s at station {:.1} m",
                            if faster { "speeds up" } else { "slows" },
                            station - start
                        ),
                        handle: Some(0),
                        handle_name: String::new(),
                        station_m: Some(station - start),
                        x_m: Some(position.x),
                        y_m: Some(position.y),
                        speed_m_s: Some(v),
                        bar: Some(clock.bar_at_station(station)),
                        bpm: None,
                    }
                }),
        );
    } else {
        out.extend(clock.drums.iter().map(|d| {
            let (position, _) = place(d.station_m + start);
            CueRow {
                time_s: d.time_s,
                event: format!("drum to {:.0} BPM at stake {}", d.bpm, d.stake),
                handle: Some(0),
                handle_name: String::new(),
                station_m: Some(d.station_m),
                x_m: Some(position.x),
                y_m: Some(position.y),
                speed_m_s: Some(d.head_speed_m_s),
                bar: Some(d.bar),
                bpm: None,
            }
        }));
    }
    // A drum cue comes first among cues at its moment: the drum leads.
    out.sort_by(|a, b| {
        a.time_s.total_cmp(&b.time_s).then_with(|| {
            b.event
                .starts_with("drum to ")
                .cmp(&a.event.starts_with("drum to "))
        })
    });
    // The end stays last.
    if let Some(k) = out
        .iter()
        .position(|r| r.event.starts_with("end of the performance"))
    {
        let end = out.remove(k);
        out.push(end);
    }
    for r in &mut out {
        r.bpm = Some(clock.bpm(r.time_s));
    }
    out
}

/// The plan's turning points (each local extreme of the head's speed) that differ from the
/// last one cued by at least [`TEMPO_CUE_STEP_M_S`]: (time, station, speed, speeding up).
fn tempo_changes(plan: &TempoPlan) -> Vec<(f64, f64, f64, bool)> {
    let s = &plan.stations;
    let mut out = Vec::new();
    let mut last = s.first().map_or(0.0, |p| p.head_speed_m_s);
    for w in s.windows(3) {
        let (a, b, c) = (&w[0], &w[1], &w[2]);
        let peak = b.head_speed_m_s >= a.head_speed_m_s && b.head_speed_m_s > c.head_speed_m_s;
        let dip = b.head_speed_m_s <= a.head_speed_m_s && b.head_speed_m_s < c.head_speed_m_s;
        if (peak || dip) && (b.head_speed_m_s - last).abs() >= TEMPO_CUE_STEP_M_S {
            out.push((
                b.time_s,
                b.station_m,
                b.head_speed_m_s,
                b.head_speed_m_s > last,
            ));
            last = b.head_speed_m_s;
        }
    }
    out
}
