//! Question 2: keep coiling in and find the termination time, the first moment two
//! non-neighbouring benches touch, or the moment the head reaches the centre untouched.

use dragon_core::ContactOptions;
use dragon_core::solve::terminate::{Outcome, termination};
use dragon_core::{CoilIn, Dragon};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::point::PointM;
use crate::problem::Problem;
use crate::question::{Progress, Question};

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
}

impl Question for Collide {
    type Answer = Collision;
    const NAME: &'static str = "collide";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<Collision, Problem> {
        let setup = config.coil_in()?;
        config.check_search_work(&[setup.pitch_m], "coil.pitch_m")?;
        let outcome = termination(&setup, &ContactOptions::default())?;
        Ok(Collision { setup, outcome })
    }
}

impl Collision {
    /// The dragon that coils.
    pub fn dragon(&self) -> &Dragon {
        &self.setup.dragon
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
            Outcome::ReachesCentre { time_s } => CollideDocument::Centre {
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
