//! Question 2: keep coiling in and find the termination time, the first moment two
//! non-neighbouring benches touch, or the moment the head reaches the centre untouched.

use dragon_core::ContactOptions;
use dragon_core::solve::terminate::{Outcome, termination};
use std::fmt::Write as _;

use dragon_core::solve::terminate::Termination;
use dragon_core::{CoilIn, Dragon, StateTable};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::point::PointM;
use crate::problem::Problem;
use crate::question::{Progress, Question};
use crate::report::{Form, Report};
use crate::summary::summary_table;

/// Question 2.
#[derive(Clone, Copy, Debug, Default)]
pub struct Collide;

/// Question 2's answer: how the coil of the configuration ends.
#[derive(Clone, Debug)]
pub struct Collision {
    /// The coil-in that was followed.
    pub setup: CoilIn,
    /// The first contact, or the time the head reaches the centre.
    pub outcome: Outcome,
    /// Every handle at the termination time (one row), if the coil terminates.
    pub at_contact: Option<StateTable>,
}

impl Question for Collide {
    type Answer = Collision;
    const NAME: &'static str = "collide";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<Collision, Problem> {
        let setup = config.coil_in()?;
        config.check_search_work(&[setup.pitch_m], "coil.pitch_m")?;
        let outcome = termination(&setup, &ContactOptions::default())?;
        let at_contact = match &outcome {
            Outcome::Contact(t) => Some(
                StateTable::compute(&setup.motion(), &[t.contact.time_s])
                    .map_err(|e| Problem::failure(e.to_string()))?,
            ),
            Outcome::ReachesCentre { .. } => None,
        };
        Ok(Collision {
            setup,
            outcome,
            at_contact,
        })
    }
}

impl Collision {
    /// The dragon that coils.
    pub fn dragon(&self) -> &Dragon {
        &self.setup.dragon
    }

    /// The official workbook `result2.xlsx`: every handle at the termination time, if the
    /// coil terminates.
    pub fn workbook(&self) -> Option<Result<Vec<u8>, Problem>> {
        self.at_contact.as_ref().map(|row| {
            dragon_io::xlsx::snapshot_workbook(self.dragon(), &row.positions, &row.speeds_m_s)
                .map_err(|e| Problem::failure(e.to_string()))
        })
    }

    /// The termination time, if two benches touch.
    pub fn time_s(&self) -> Option<f64> {
        match &self.outcome {
            Outcome::Contact(t) => Some(t.contact.time_s),
            Outcome::ReachesCentre { .. } => None,
        }
    }
}

#[derive(Serialize)]
struct BenchCorner {
    bench: usize,
    corner: &'static str,
}

#[derive(Serialize)]
struct BenchSide {
    bench: usize,
    side: &'static str,
}

#[derive(Serialize)]
struct HeadState {
    #[serde(flatten)]
    at: PointM,
    theta_rad: f64,
    r_m: f64,
}

/// The document: the contact, or when the head reaches the centre.
#[derive(Serialize)]
#[serde(untagged)]
enum CollideDocument {
    Contact {
        question: u8,
        terminates: bool,
        time_s: f64,
        benches: [usize; 2],
        names: [String; 2],
        corner: BenchCorner,
        side: BenchSide,
        separation_m: f64,
        steps: usize,
        head: HeadState,
    },
    Centre {
        question: u8,
        terminates: bool,
        time_s: (),
        benches: (),
        reaches_centre_s: f64,
    },
}

impl Serialize for Collision {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let dragon = self.dragon();
        let doc = match &self.outcome {
            Outcome::Contact(t) => {
                let (a, b) = t.contact.benches;
                let f = t.contact.feature;
                let (corner_of, side_of) = if f.side_of_first { (b, a) } else { (a, b) };
                CollideDocument::Contact {
                    question: 2,
                    terminates: true,
                    time_s: t.contact.time_s,
                    benches: [a + 1, b + 1],
                    names: [dragon.bench_name(a), dragon.bench_name(b)],
                    corner: BenchCorner {
                        bench: corner_of + 1,
                        corner: f.corner.name(),
                    },
                    side: BenchSide {
                        bench: side_of + 1,
                        side: f.side.name(),
                    },
                    separation_m: t.contact.separation_m,
                    steps: t.contact.steps,
                    head: HeadState {
                        at: t.formation.handles()[0].position.into(),
                        theta_rad: t.head_theta_rad,
                        r_m: t.head_radius_m,
                    },
                }
            }
            Outcome::ReachesCentre { time_s, .. } => CollideDocument::Centre {
                question: 2,
                terminates: false,
                time_s: (),
                benches: (),
                reaches_centre_s: *time_s,
            },
        };
        doc.serialize(s)
    }
}

/// Name of bench `b` (0-based) for people: number (1-based) and official name.
fn bench_label(dragon: &Dragon, b: usize) -> String {
    format!("bench {} ({})", b + 1, dragon.bench_name(b))
}

/// How the contact looks: whose corner against whose side.
fn feature_text(dragon: &Dragon, t: &Termination) -> String {
    let (a, b) = t.contact.benches;
    let f = t.contact.feature;
    let (corner_of, side_of) = if f.side_of_first { (b, a) } else { (a, b) };
    format!(
        "the {} corner of {} against the {} side of {}",
        f.corner.name(),
        bench_label(dragon, corner_of),
        f.side.name(),
        bench_label(dragon, side_of)
    )
}

impl Report for Collision {
    fn title(&self) -> String {
        "Question 2: termination".into()
    }

    fn headline(&self) -> String {
        match &self.outcome {
            Outcome::Contact(t) => format!(
                "T = {:.6} s, benches {} and {}",
                t.contact.time_s,
                t.contact.benches.0 + 1,
                t.contact.benches.1 + 1
            ),
            Outcome::ReachesCentre { time_s, .. } => {
                format!("no contact; the head reaches the centre at {time_s:.6} s")
            }
        }
    }

    fn report(&self, form: Form) -> String {
        let dragon = self.dragon();
        let mut out = String::new();
        match &self.outcome {
            Outcome::Contact(t) => {
                let (a, b) = t.contact.benches;
                let h = t.formation.handles()[0].position;
                // Markdown joins consecutive lines into one paragraph: keep the sentences apart.
                let end = if form == Form::Markdown { "\n\n" } else { "\n" };
                let _ = write!(out, "Termination time T = {:.6} s{end}", t.contact.time_s);
                let _ = write!(
                    out,
                    "First contact: {} and {}: {}.{end}",
                    bench_label(dragon, a),
                    bench_label(dragon, b),
                    feature_text(dragon, t)
                );
                let _ = writeln!(
                    out,
                    "Head at ({:.6}, {:.6}) m, θ = {:.6} rad, r = {:.6} m ({} conservative-advancement steps).\n",
                    h.x, h.y, t.head_theta_rad, t.head_radius_m, t.contact.steps
                );
                if let Some(table) = &self.at_contact {
                    out.push_str(&summary_table(
                        table,
                        dragon,
                        &[0],
                        &dragon.summary_handles(),
                        form,
                    ));
                }
            }
            Outcome::ReachesCentre {
                time_s,
                certified_to_s,
            } => {
                if certified_to_s < time_s {
                    let _ = writeln!(
                        out,
                        "No contact up to t = {certified_to_s:.6} s; from there until the head reaches the spiral centre at t = {time_s:.6} s a bench spans a turn tighter than half its spacing, where the contact search cannot prove the motion."
                    );
                } else {
                    let _ = writeln!(
                        out,
                        "No contact: the head reaches the spiral centre at t = {time_s:.6} s with no two non-neighbouring benches touching."
                    );
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::{Quiet, document};

    #[test]
    fn the_contest_coil_terminates_with_the_published_answer() {
        let answer = Collide.solve(&Config::default(), &Quiet).unwrap();
        let doc = document(&answer).unwrap();
        assert_eq!(doc["benches"], serde_json::json!([1, 9]));
        let t = doc["time_s"].as_f64().unwrap();
        assert_eq!(format!("{t:.6}"), "412.473838");
        assert_eq!(
            doc["head"]["x_m"]
                .as_f64()
                .map(|x| format!("{x:.6}"))
                .unwrap(),
            "1.209931"
        );
    }
}
