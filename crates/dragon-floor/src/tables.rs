//! The stake list and the cue sheet as CSV (numbers in full precision, in their shortest exact
//! form, so a stake read back lies on the route to rounding) and the cue sheet as an aligned
//! text table for the terminal.

use std::fmt::Write as _;

use dragon_io::csv::csv_field;
use dragon_io::limits::round_trip;

use crate::stations::{CueEvent, StakeKind};

use crate::plan::FloorPlan;

/// `stakes.csv`: one row per stake, in order along the route.
pub fn stakes_csv(plan: &FloorPlan) -> String {
    let mut out = String::from(
        "station_m,stake,x_m,y_m,segment,kind,heading_deg,centre_x_m,centre_y_m,centre_distance_m,centre_bearing_deg\n",
    );
    for s in &plan.stakes {
        let stake = match s.kind {
            StakeKind::Station => "station".to_string(),
            StakeKind::Join(j) => format!("join J{j}"),
        };
        let kind = plan.route.segments()[s.at.segment].kind_name();
        let _ = write!(
            out,
            "{},{stake},{},{},{},{kind},{}",
            round_trip(s.station_m),
            round_trip(s.position_m.x),
            round_trip(s.position_m.y),
            s.at.segment + 1,
            round_trip(s.heading_deg)
        );
        match s.from_centre {
            Some(c) => {
                let _ = writeln!(
                    out,
                    ",{},{},{},{}",
                    round_trip(c.centre_m.x),
                    round_trip(c.centre_m.y),
                    round_trip(c.distance_m),
                    round_trip(c.bearing_deg)
                );
            }
            None => out.push_str(",,,,\n"),
        }
    }
    out
}

/// One row of the cue sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct CueRow {
    /// When.
    pub time_s: f64,
    /// What happens, in words.
    pub event: String,
    /// The handle (0-based), if one.
    pub handle: Option<usize>,
    /// Its name, English and official.
    pub handle_name: String,
    /// Where along the route, from its start.
    pub station_m: Option<f64>,
    /// Where: x.
    pub x_m: Option<f64>,
    /// Where: y.
    pub y_m: Option<f64>,
    /// The handle's speed, for the fastest moments.
    pub speed_m_s: Option<f64>,
    /// On a tempo plan, the bar (from 1) the head is in: its distance so far over the
    /// stride is the beats, `beats_per_bar` of them a bar.
    pub bar: Option<u64>,
    /// On a tempo plan, the drum's beats per minute then: the section's in force, or
    /// without sections the head's speed as beats.
    pub bpm: Option<f64>,
}

/// Every cue, the fastest moments, every contact window's opening and closing, the chain
/// jump, and the end, in time order.
pub fn cue_rows(plan: &FloorPlan) -> Vec<CueRow> {
    let d = &plan.dragon;
    let name = |h: usize| format!("{} ({})", d.handle_name_en(h), d.handle_name(h));
    let mut rows = Vec::new();
    for c in &plan.cues {
        let event = match c.event {
            CueEvent::HeadReachesJoin(j) => format!("head reaches join J{j}"),
            CueEvent::HeadReachesStation => format!("head reaches station {} m", c.station_m),
            CueEvent::TailReachesJoin(j) => format!("tail reaches join J{j}"),
            CueEvent::TailLeavesJoin(j) => format!("tail leaves join J{j}"),
        };
        rows.push(CueRow {
            time_s: c.time_s,
            event,
            handle: Some(c.handle),
            handle_name: name(c.handle),
            station_m: Some(c.station_m),
            x_m: Some(c.position_m.x),
            y_m: Some(c.position_m.y),
            speed_m_s: None,
            bar: None,
            bpm: None,
        });
    }
    for (i, p) in plan.fastest.iter().enumerate() {
        rows.push(CueRow {
            time_s: p.time_s,
            event: format!("fastest handle speed, rank {}", i + 1),
            handle: Some(p.handle),
            handle_name: name(p.handle),
            station_m: Some(p.station_m),
            x_m: Some(p.position_m.x),
            y_m: Some(p.position_m.y),
            speed_m_s: Some(p.speed_m_s),
            bar: None,
            bpm: None,
        });
    }
    // A contact or a jump is a cue too: the moment the figure fails.
    for (k, m) in plan.contacts.iter().enumerate() {
        let (a, b) = (m.benches.0 + 1, m.benches.1 + 1);
        for (time_s, what) in [(m.from_s, "opens"), (m.to_s, "closes")] {
            if what == "closes" && m.open_at_end {
                continue;
            }
            rows.push(CueRow {
                time_s,
                event: format!("contact X{} {what}: bench {a} touches bench {b}", k + 1),
                handle: None,
                handle_name: String::new(),
                station_m: Some(m.stations_m.0),
                x_m: Some(m.position_m.x),
                y_m: Some(m.position_m.y),
                speed_m_s: None,
                bar: None,
                bpm: None,
            });
        }
    }
    for m in &plan.jumps {
        rows.push(CueRow {
            time_s: m.time_s,
            event: "chain jump: a handle cannot follow the route".into(),
            handle: Some(m.handle),
            handle_name: name(m.handle),
            station_m: Some(m.station_m),
            x_m: Some(m.position_m.x),
            y_m: Some(m.position_m.y),
            speed_m_s: None,
            bar: None,
            bpm: None,
        });
    }
    rows.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    rows.push(CueRow {
        time_s: plan.span_s.1,
        event: format!(
            "end of the performance, duration {:.6} s",
            plan.duration_s()
        ),
        handle: None,
        handle_name: String::new(),
        station_m: None,
        x_m: None,
        y_m: None,
        speed_m_s: None,
        bar: None,
        bpm: None,
    });
    rows
}

/// `v`, with values that print as zero at three decimals made +0 (no "−0.000").
fn unsigned_zero(v: f64) -> f64 {
    if v.abs() < 5e-4 { 0.0 } else { v }
}

fn opt(v: Option<f64>) -> String {
    v.map(round_trip).unwrap_or_default()
}

/// `cues.csv`.
pub fn cues_csv(plan: &FloorPlan) -> String {
    cues_csv_of(&cue_rows(plan))
}

/// `cues.csv` of these rows.
pub fn cues_csv_of(rows: &[CueRow]) -> String {
    let mut out =
        String::from("time_s,event,handle,handle_name,station_m,x_m,y_m,speed_m_s,bar,bpm\n");
    for r in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{}",
            round_trip(r.time_s),
            csv_field(&r.event),
            r.handle.map(|h| h.to_string()).unwrap_or_default(),
            csv_field(&r.handle_name),
            opt(r.station_m),
            opt(r.x_m),
            opt(r.y_m),
            opt(r.speed_m_s),
            r.bar.map(|b| b.to_string()).unwrap_or_default(),
            opt(r.bpm)
        );
    }
    out
}

/// The cue sheet for the terminal: the joins, the fastest moments and the end (the labelled
/// stations are in `cues.csv`).
pub fn cue_table(plan: &FloorPlan) -> String {
    cue_table_of(plan, &cue_rows(plan))
}

/// The cue sheet of these rows for the terminal.
pub fn cue_table_of(plan: &FloorPlan, rows: &[CueRow]) -> String {
    let mut out = String::new();
    // On a tempo plan every row has its bar and tempo: two more columns.
    let beats = rows.iter().any(|r| r.bar.is_some());
    let _ = write!(
        out,
        "{:>12}  {:<44}  {:<24}  {:>20}  {:>9}",
        "t (s)", "cue", "handle", "at (m)", "speed"
    );
    if beats {
        let _ = write!(out, "  {:>5}  {:>5}", "bar", "BPM");
    }
    out.push('\n');
    for r in rows {
        if r.event.starts_with("head reaches station") {
            continue;
        }
        let at = match (r.x_m, r.y_m) {
            (Some(x), Some(y)) => format!("({:.3}, {:.3})", unsigned_zero(x), unsigned_zero(y)),
            _ => String::new(),
        };
        let speed = r
            .speed_m_s
            .map(|v| format!("{v:.3} m/s"))
            .unwrap_or_default();
        let handle = match r.handle {
            Some(h) => format!("{h} {}", plan.dragon.handle_name_en(h)),
            None => String::new(),
        };
        let _ = write!(
            out,
            "{:>12.3}  {:<44}  {:<24}  {:>20}  {:>9}",
            r.time_s, r.event, handle, at, speed
        );
        if beats {
            let _ = write!(
                out,
                "  {:>5}  {:>5}",
                r.bar.map(|b| b.to_string()).unwrap_or_default(),
                r.bpm.map(|b| format!("{b:.1}")).unwrap_or_default()
            );
        }
        out.push('\n');
    }
    out
}
