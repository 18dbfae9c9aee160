//! The cue sheet on a tempo plan: every cue at the plan's time instead of the constant
//! speed's, the fastest moments at the plan's speed, and a cue at each change of tempo
//! ("head slows to 1.10 m/s at station 120 m").

use dragon_core::Motion;
use dragon_core::solve::tempo::TempoPlan;

use crate::tables::CueRow;

/// A change of tempo is cued when the head's speed has moved this much since the last cue.
pub const TEMPO_CUE_STEP_M_S: f64 = 0.05;

/// `rows` (on `motion`'s constant-speed clock) moved onto `plan`'s clock, t = 0 at the
/// span's start, with the tempo changes added, in time order.
pub fn on_tempo(rows: Vec<CueRow>, motion: &Motion, plan: &TempoPlan) -> Vec<CueRow> {
    let start = motion.route.sigma_start_m();
    let mut out: Vec<CueRow> = rows
        .into_iter()
        .map(|mut r| {
            let head = motion.head_sigma_m(r.time_s);
            let (time_s, v) = plan.at_station(head);
            if r.event.starts_with("end of the performance") {
                r.event = format!(
                    "end of the performance, duration {:.6} s at the planned tempo",
                    plan.time_s
                );
            }
            // A handle's speed scales with the head's.
            r.speed_m_s = r.speed_m_s.map(|s| s * v / motion.head_speed_m_s);
            r.time_s = time_s;
            r
        })
        .collect();
    out.extend(
        tempo_changes(plan)
            .into_iter()
            .map(|(time_s, station, v, faster)| {
                let (position, _) = motion.route.point_and_tangent(
                    motion
                        .route
                        .locate(station)
                        .unwrap_or_else(|| motion.route.locate(start).expect("the route's start")),
                );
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
                }
            }),
    );
    out.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    // The end stays last.
    if let Some(k) = out
        .iter()
        .position(|r| r.event.starts_with("end of the performance"))
    {
        let end = out.remove(k);
        out.push(end);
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
