//! The floor plan of a bench-dragon route: the route marked out on the ground for a team
//! that rehearses it.
//!
//! [`FloorPlan::new`] gathers what the plan shows from a performance and its analysis: the
//! stakes (every station and join, [`stations`]), the cues, the fastest
//! handles, the footprint the plan counts ([`footprint`]), every contact window and chain
//! jump placed on the route ([`hazards`]) and the dragon at its start, and it picks the
//! largest standard scale at which the plaza fits the sheet ([`paper`]). [`sheet_svg`] draws the sheet in
//! millimetres; [`svg_to_pdf`] turns the same drawing into a one-page PDF with its fonts
//! embedded; [`stakes_csv`] and [`cues_csv`] are the lists a team takes to the field.
//!
//! This is a crate of its own, not a module of dragon-plot, because of its PDF library: no
//! release of svg2pdf or krilla-svg uses the usvg 0.50 of dragon-plot's pinned resvg, so the
//! PDF brings a second usvg, and keeping it here keeps it out of every other figure's build.

pub mod footprint;
pub mod hazards;
pub mod labels;
pub mod paper;
pub mod pdf;
pub mod plan;
pub mod question;
pub mod stations;
pub mod svg;
pub mod tables;
pub mod tempo_cues;

pub use footprint::on_route_footprint;
pub use hazards::{ContactMark, JumpMark};
pub use paper::{Paper, STANDARD_SCALES, largest_scale};
pub use pdf::{PdfError, svg_to_pdf};
pub use plan::{FloorPlan, MAX_CLEARANCE_M, PlanError, PlanOptions, SheetMap, VenueMark};
pub use question::{FloorPlanAnswer, FloorPlanQuestion, Sheet};
pub use svg::{sheet_svg, sheet_svg_on};
pub use tables::{cue_rows, cue_table, cue_table_of, cues_csv, cues_csv_of, stakes_csv};
pub use tempo_cues::{DrumCue, TEMPO_CLOCK_EN, TempoClock, on_tempo};

/// Today's date (UTC) as `YYYY-MM-DD`, for the title block.
pub fn today_utc() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    date_of_day(secs / 86_400)
}

/// The civil date of day `days` since 1970-01-01 (proleptic Gregorian).
fn date_of_day(days: u64) -> String {
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

#[cfg(test)]
mod tests {
    #[test]
    fn days_map_to_civil_dates() {
        assert_eq!(super::date_of_day(0), "1970-01-01");
        assert_eq!(super::date_of_day(19_782), "2024-02-29");
    }
}
