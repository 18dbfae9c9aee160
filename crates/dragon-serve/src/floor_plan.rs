//! `POST /api/floor-plan`: the floor plan of the route in force as the one-page PDF that
//! `dragon floor-plan` writes (`floor-plan.pdf`), built in memory from the same performance,
//! analysis and sheet, with the sheet's defaults (a stake every metre, 1 m of clearance, A3,
//! English labels). The request may choose `paper` and `clearance_m`.

use dragon_answers::{Question, Quiet};
use dragon_floor::{FloorPlanQuestion, Paper};
use dragon_io::Config;
use dragon_plot::Lang;
use serde_json::Value;

use crate::error::ApiError;

/// The `Content-Type` of a PDF.
pub const PDF: &str = "application/pdf";

/// The plan asked by the request: `paper` (`a4` … `a1`, default `a3`) and `clearance_m`
/// (default 1), checked before any work.
fn question(request: &Value) -> Result<FloorPlanQuestion, ApiError> {
    let paper = match request.get("paper") {
        None | Some(Value::Null) => Paper::parse("a3").expect("a3 is a paper"),
        Some(Value::String(name)) => Paper::parse(name).ok_or_else(|| {
            ApiError::input(format!(
                "paper: must be \"a4\", \"a3\", \"a2\" or \"a1\", got \"{name}\""
            ))
            .with_key("paper")
        })?,
        Some(other) => {
            return Err(ApiError::input(format!(
                "paper: must be \"a4\", \"a3\", \"a2\" or \"a1\", got {other}"
            ))
            .with_key("paper"));
        }
    };
    let clearance_m = match request.get("clearance_m") {
        None | Some(Value::Null) => 1.0,
        Some(v) => match v.as_f64() {
            Some(c) if c.is_finite() && (0.0..=dragon_floor::MAX_CLEARANCE_M).contains(&c) => c,
            _ => {
                return Err(ApiError::input(format!(
                    "clearance_m: must be a finite number from 0 to {} m, got {v}",
                    dragon_floor::MAX_CLEARANCE_M
                ))
                .with_key("clearance_m"));
            }
        },
    };
    if let Some(format) = request.get("format")
        && format != "pdf"
    {
        return Err(ApiError::input(format!(
            "format: the floor plan is answered as \"pdf\", got {format}"
        ))
        .with_key("format"));
    }
    Ok(FloorPlanQuestion {
        clearance_m,
        paper,
        ..FloorPlanQuestion::default()
    })
}

/// The floor plan's PDF for `config`.
pub fn floor_plan_pdf(config: &Config, request: &Value) -> Result<Vec<u8>, ApiError> {
    let answer = question(request)?.solve(config, &Quiet)?;
    Ok(answer.sheet(Lang::En)?.pdf)
}
