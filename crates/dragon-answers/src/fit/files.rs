//! The files of a fit as text: `fit.toml`, the fitted route with its dragon and `[venue]`,
//! which `dragon perform --config fit.toml` performs as fitted; and `fit.csv`, every trial.

use dragon_io::csv::csv_field;

use super::{FitAnswer, Fitted};
use crate::problem::Problem;

/// `fit.toml`: the `[dragon]`, `[venue]` and `[route]` of the fitted configuration.
pub fn fit_toml(answer: &FitAnswer, fitted: &Fitted) -> Result<String, Problem> {
    let c = &fitted.config;
    let mut doc = toml::Table::new();
    let as_value = |what: &str, v: Result<toml::Value, toml::ser::Error>| {
        v.map_err(|e| Problem::failure(format!("fit.toml: {what}: {e}")))
    };
    doc.insert(
        "dragon".into(),
        as_value("dragon", toml::Value::try_from(&c.dragon))?,
    );
    if let Some(v) = &c.venue {
        doc.insert("venue".into(), as_value("venue", toml::Value::try_from(v))?);
    }
    if let Some(r) = &c.route {
        doc.insert("route".into(), as_value("route", toml::Value::try_from(r))?);
    }
    let body = toml::to_string(&doc).map_err(|e| Problem::failure(format!("fit.toml: {e}")))?;
    Ok(format!(
        "# Written by `dragon fit`: {}.\n# `dragon perform --config fit.toml` performs it as fitted.\n{body}",
        answer.sentence()
    ))
}

fn number(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| v.to_string())
}

/// `fit.csv`: one row per trial, in the order made.
pub fn fit_csv(answer: &FitAnswer) -> String {
    let mut out = String::from(
        "stage,benches,scale,fits,margin_m,margin_certified,against,rotation_deg,offset_x_m,offset_y_m,contacts,chain_jump_bench,head_speed_limit_m_s,cannot\n",
    );
    for t in &answer.trials {
        let offset = t.offset_m();
        let row = [
            t.stage.to_string(),
            t.benches.to_string(),
            t.scale.to_string(),
            t.fits.to_string(),
            number(t.margin_m),
            t.margin_certified.to_string(),
            csv_field(t.against.as_deref().unwrap_or("")).into_owned(),
            number(t.rotation_deg()),
            number(offset.map(|o| o.x)),
            number(offset.map(|o| o.y)),
            t.contacts.to_string(),
            t.chain_jump.map_or(String::new(), |b| b.to_string()),
            number(t.head_speed_limit_m_s),
            csv_field(t.cannot.as_deref().unwrap_or("")).into_owned(),
        ];
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}
