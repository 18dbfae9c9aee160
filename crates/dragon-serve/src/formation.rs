//! The computations behind the explorer's live view: the motion a request names, its
//! formations at the requested times with their closest pair and contacts, the route to draw
//! and the span to play, the first contact to mark, and the result workbooks.
//!
//! `motion = "coil"` is the coil-in of questions 1–3 (`[coil]`, t = 0 with the head on the
//! start turn); `motion = "route"` is the route in force, as `dragon perform` runs it: the
//! `[route]` table, or without one the question-4 turnaround (t = 0 when the head starts the
//! turn).

use dragon_answers::formation::{FormationQuestion, MotionKind};
use dragon_answers::{
    CoilQuestion, Collide, FirstContactQuestion, MotionInfoQuestion, Question, Quiet, TurnQuestion,
    answer_document,
};
use dragon_io::Config;
use serde::Serialize;
use serde_json::Value;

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

/// `POST /api/motion`: what the page needs to draw and play a motion (the answers layer's
/// [`MotionInfoQuestion`]): the span of time, the route as a polyline from the tail's start
/// to the head's end, the dragon's dimensions and the benches' names.
pub fn motion_info(config: &Config, request: &Value) -> Result<Value, ApiError> {
    let motion = motion_kind(request)?;
    Ok(answer_document(&MotionInfoQuestion { motion }, config)?)
}

/// `POST /api/first-contact`: the first contact in the span played, or `null`: question 2's
/// on the coil, the performance's first contact window on the route ([`FirstContactQuestion`]).
pub fn first_contact(config: &Config, request: &Value) -> Result<Value, ApiError> {
    let motion = motion_kind(request)?;
    Ok(answer_document(&FirstContactQuestion { motion }, config)?)
}

/// `POST /api/workbook` with `name` = `result1`, `result2` or `result4`: the official
/// workbook for the configuration, built in memory from the answer of its question, as
/// `dragon coil`, `collide` and `turn` write it.
pub fn workbook(config: &Config, request: &Value) -> Result<Vec<u8>, ApiError> {
    let name = request.get("name").and_then(Value::as_str).unwrap_or("");
    match name {
        "result1" => Ok(CoilQuestion.solve(config, &Quiet)?.workbook()?),
        "result2" => match Collide.solve(config, &Quiet)?.workbook() {
            Some(bytes) => Ok(bytes?),
            None => Err(ApiError::input(
                "coil.pitch_m: the head reaches the centre with no contact, so there is no result2",
            )),
        },
        "result4" => Ok(TurnQuestion::default().solve(config, &Quiet)?.workbook()?),
        other => Err(ApiError::input(format!(
            "name: must be \"result1\", \"result2\" or \"result4\", got \"{other}\""
        ))),
    }
}

/// The project's example routes (`routes/*.toml`), compiled in.
pub const EXAMPLE_ROUTES: [(&str, &str); 7] = [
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
    ("hall.toml", include_str!("../../../routes/hall.toml")),
    ("gym.toml", include_str!("../../../routes/gym.toml")),
];

/// One example route: its file name, its title and its text.
#[derive(Serialize)]
struct Example {
    file: &'static str,
    title: String,
    toml: &'static str,
}

/// `POST /api/examples`: the example routes, each with its file name, its title (the `name`
/// of its `[route]`) and its text.
pub fn examples() -> Result<Value, ApiError> {
    #[derive(Serialize)]
    struct Examples {
        examples: Vec<Example>,
    }
    let examples = EXAMPLE_ROUTES
        .iter()
        .map(|&(file, text)| {
            let title = toml::from_str::<toml::Table>(text)
                .ok()
                .and_then(|t| {
                    t.get("route")?
                        .get("name")
                        .and_then(|n| n.as_str())
                        .map(str::to_string)
                })
                .unwrap_or_else(|| file.to_string());
            Example {
                file,
                title,
                toml: text,
            }
        })
        .collect();
    serde_json::to_value(Examples { examples }).map_err(|e| ApiError::failure(e.to_string()))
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
