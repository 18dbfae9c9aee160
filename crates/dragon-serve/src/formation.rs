//! The computations behind the explorer's live view: the motion a request names, its
//! formations at the requested times with their closest pair and contacts, the route to draw
//! and the span to play, the first contact to mark, and the result workbooks.
//!
//! `motion = "coil"` is the coil-in of questions 1–3 (`[coil]`, t = 0 with the head on the
//! start turn); `motion = "route"` is the route in force, as `dragon perform` runs it: the
//! `[route]` table, or without one the question-4 turnaround (t = 0 when the head starts the
//! turn).

use dragon_answers::formation::{FormationQuestion, MotionKind, Played};
use dragon_answers::{Question, Quiet};
use dragon_core::ContactOptions;
use dragon_core::solve::terminate::{Outcome, termination};
use dragon_core::solve::turnaround::turn_table;
use dragon_core::{Flatness, Formation, StateTable, coil_table};
use dragon_io::Config;
use serde_json::{Value, json};

use crate::api::{ApiError, Limits};

/// The request's `motion` (default `"coil"`).
pub fn motion_kind(request: &Value) -> Result<MotionKind, ApiError> {
    match request.get("motion") {
        None | Some(Value::Null) => Ok(MotionKind::Coil),
        Some(Value::String(s)) => Ok(MotionKind::from_name(s)?),
        Some(other) => Err(ApiError::input(format!(
            "motion: must be \"coil\" or \"route\", got {other}"
        ))
        .with_key("motion")),
    }
}

/// `POST /api/formation`: `{ "frames": [...] }`, one frame per entry of `times_s`, the
/// answers layer's moments written straight into JSON text (a frame of 224 handles is about
/// 12 kB).
pub fn frames(config: &Config, request: &Value, limits: &Limits) -> Result<String, ApiError> {
    let kind = motion_kind(request)?;
    let times = request
        .get("times_s")
        .and_then(Value::as_array)
        .ok_or_else(|| ApiError::input("times_s: must be an array of times in seconds"))?;
    if times.len() > limits.max_frames {
        return Err(ApiError::too_much(format!(
            "times_s: at most {} frames per request, got {}",
            limits.max_frames,
            times.len()
        )));
    }
    // Counted from the dragon alone: the question builds the motion once, after the limits.
    let handles = config.dragon()?.handles();
    if times.len().saturating_mul(handles) > limits.max_handle_states {
        return Err(ApiError::too_much(format!(
            "times_s: {} frames of {handles} handles is more than the {} handle states one request may ask for; ask for fewer frames at a time",
            times.len(),
            limits.max_handle_states
        )));
    }
    let mut times_s = Vec::with_capacity(times.len());
    for (i, t) in times.iter().enumerate() {
        match t.as_f64() {
            Some(t) if t.is_finite() => times_s.push(t),
            _ => {
                return Err(ApiError::input(format!(
                    "times_s[{i}]: must be a finite number of seconds, got {t}"
                ))
                .with_key(format!("times_s[{i}]")));
            }
        }
    }
    let question = FormationQuestion {
        motion: kind,
        times_s,
    };
    let frames = question.solve(config, &Quiet)?;
    serde_json::to_string(&frames).map_err(|e| ApiError::failure(e.to_string()))
}

/// `POST /api/motion`: what the page needs to draw and play a motion: the span of time,
/// the route as a polyline from the tail's start to the head's end, the dragon's dimensions
/// and the benches' names.
pub fn motion_info(config: &Config, request: &Value) -> Result<Value, ApiError> {
    let kind = motion_kind(request)?;
    let Played {
        motion,
        span_s: (from_s, to_s),
    } = kind.played(config)?;
    let dragon = motion.dragon;
    let mut f = Formation::new(&dragon);
    motion.place(&mut f, from_s).map_err(|e| {
        ApiError::input(format!(
            "the dragon cannot be placed at t = {from_s} s: {e}"
        ))
    })?;
    let tail = dragon.benches();
    let sigma_from = motion.route.sigma_m(f.handles()[tail].at) - 2.0;
    let sigma_to = motion.head_sigma_m(to_s).min(motion.route.sigma_end_m());
    let path = motion
        .route
        .polyline(sigma_from, sigma_to, &Flatness::DEFAULT);
    let (mut xs, mut ys) = (
        Vec::with_capacity(path.len()),
        Vec::with_capacity(path.len()),
    );
    for p in path {
        xs.push((p.x * 1e4).round() / 1e4);
        ys.push((p.y * 1e4).round() / 1e4);
    }
    let d = &config.dragon;
    let names: Vec<String> = (0..dragon.benches())
        .map(|b| dragon.bench_name(b))
        .collect();
    let handle_names: Vec<String> = (0..dragon.handles())
        .map(|h| dragon.handle_name(h))
        .collect();
    Ok(json!({
        "motion": kind.name(),
        "span_s": [from_s, to_s],
        "head_speed_m_s": motion.head_speed_m_s,
        "benches": dragon.benches(),
        "handles": dragon.handles(),
        "dragon": {
            "head_length_m": d.head_length_m,
            "body_length_m": d.body_length_m,
            "width_m": d.width_m,
            "hole_offset_m": d.hole_offset_m,
        },
        "names": names,
        "handle_names": handle_names,
        "turn_radius_m": config.turn.radius_m,
        "route": { "x_m": xs, "y_m": ys },
    }))
}

/// `POST /api/first-contact`: the first contact in the span played, or `null`.
pub fn first_contact(config: &Config, request: &Value) -> Result<Value, ApiError> {
    let kind = motion_kind(request)?;
    let Played {
        motion,
        span_s: (from_s, to_s),
    } = kind.played(config)?;
    let found = dragon_core::first_contact(&motion, from_s, to_s, &ContactOptions::default())
        .map_err(|e| ApiError::input(format!("the contact search failed: {e}")))?;
    Ok(json!({
        "motion": kind.name(),
        "span_s": [from_s, to_s],
        "first_contact": found.map(|c| json!({
            "time_s": c.time_s,
            "benches": [c.benches.0 + 1, c.benches.1 + 1],
        })),
    }))
}

/// `POST /api/workbook` with `name` = `result1`, `result2` or `result4`: the official
/// workbook for the configuration, built in memory.
pub fn workbook(config: &Config, request: &Value) -> Result<Vec<u8>, ApiError> {
    let name = request.get("name").and_then(Value::as_str).unwrap_or("");
    match name {
        "result1" => {
            let setup = config.coil_in()?;
            let table = coil_table(&setup, config.coil.duration_s, config.coil.step_s)?;
            dragon_io::xlsx::state_table_workbook(&table, &setup.dragon).map_err(failed)
        }
        "result2" => {
            let setup = config.coil_in()?;
            match termination(&setup, &ContactOptions::default())? {
                Outcome::Contact(t) => {
                    let row = StateTable::compute(&setup.motion(), &[t.contact.time_s])
                        .map_err(|e| ApiError::failure(e.to_string()))?;
                    dragon_io::xlsx::snapshot_workbook(
                        &setup.dragon,
                        &row.positions,
                        &row.speeds_m_s,
                    )
                    .map_err(failed)
                }
                Outcome::ReachesCentre { .. } => Err(ApiError::input(
                    "coil.pitch_m: the head reaches the centre with no contact, so there is no result2",
                )),
            }
        }
        "result4" => {
            let setup = config.turnaround()?;
            let t = &config.turn;
            let table = turn_table(&setup, t.from_s, t.to_s, t.step_s)?;
            dragon_io::xlsx::state_table_workbook(&table, &setup.dragon).map_err(failed)
        }
        other => Err(ApiError::input(format!(
            "name: must be \"result1\", \"result2\" or \"result4\", got \"{other}\""
        ))),
    }
}

fn failed(e: impl std::fmt::Display) -> ApiError {
    ApiError::failure(e.to_string())
}

/// The project's example routes (`routes/*.toml`), compiled in.
pub const EXAMPLE_ROUTES: [(&str, &str); 5] = [
    ("contest.toml", include_str!("../../../routes/contest.toml")),
    (
        "figure-eight.toml",
        include_str!("../../../routes/figure-eight.toml"),
    ),
    ("parade.toml", include_str!("../../../routes/parade.toml")),
    (
        "double-spiral.toml",
        include_str!("../../../routes/double-spiral.toml"),
    ),
    ("u-turn.toml", include_str!("../../../routes/u-turn.toml")),
];

/// `POST /api/examples`: the example routes, each with its file name, its title (the `name`
/// of its `[route]`) and its text.
pub fn examples() -> Value {
    let list: Vec<Value> = EXAMPLE_ROUTES
        .iter()
        .map(|(file, text)| {
            let title = toml::from_str::<toml::Table>(text)
                .ok()
                .and_then(|t| {
                    t.get("route")?
                        .get("name")
                        .and_then(|n| n.as_str())
                        .map(str::to_string)
                })
                .unwrap_or_else(|| file.to_string());
            json!({ "file": file, "title": title, "toml": text })
        })
        .collect();
    json!({ "examples": list })
}

#[cfg(test)]
mod tests {
    use super::EXAMPLE_ROUTES;

    /// The page offers every file in `routes/`, each with its text as it is on disk.
    #[test]
    fn the_examples_are_the_route_files() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes");
        let mut on_disk: Vec<(String, String)> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .map(|p| {
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                (name, std::fs::read_to_string(&p).unwrap())
            })
            .collect();
        on_disk.sort();
        let mut compiled: Vec<(String, String)> = EXAMPLE_ROUTES
            .iter()
            .map(|(f, t)| (f.to_string(), t.to_string()))
            .collect();
        compiled.sort();
        assert_eq!(compiled, on_disk);
    }
}
