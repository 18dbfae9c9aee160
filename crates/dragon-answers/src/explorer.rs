//! What the live explorer asks beside the frames: the motion to draw and play (its span, its
//! route as a polyline, the dragon's dimensions and names), and the first contact to mark on
//! the time line. The first contact is no search of its own: on the coil it is question 2's
//! answer ([`Collide`]), on the route the performance's first contact window
//! ([`PerformQuestion`]), so the page marks what `dragon collide` and `dragon perform` report.

use dragon_core::{Contact, Flatness, Formation};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::formation::{MotionKind, Played};
use crate::problem::Problem;
use crate::question::{Progress, Question};
use crate::{Collide, PerformQuestion};

/// The motion of a kind, for the page to draw and play.
#[derive(Clone, Copy, Debug, Default)]
pub struct MotionInfoQuestion {
    /// Which motion.
    pub motion: MotionKind,
}

/// The dragon's dimensions as the configuration gives them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DragonDimensions {
    /// Length of the head bench, metres.
    pub head_length_m: f64,
    /// Length of every other bench, metres.
    pub body_length_m: f64,
    /// Width of a bench, metres.
    pub width_m: f64,
    /// Distance of a handle's hole from its bench's end, metres.
    pub hole_offset_m: f64,
}

/// A polyline as two lists of coordinates, in metres.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Polyline {
    /// The x coordinates.
    pub x_m: Vec<f64>,
    /// The y coordinates.
    pub y_m: Vec<f64>,
}

/// What the page needs to draw and play a motion.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MotionInfo {
    /// `coil` or `route`.
    pub motion: &'static str,
    /// From when to when it is played, seconds.
    pub span_s: (f64, f64),
    /// The head's speed, m/s.
    pub head_speed_m_s: f64,
    /// How many benches.
    pub benches: usize,
    /// How many handles.
    pub handles: usize,
    /// The benches' dimensions.
    pub dragon: DragonDimensions,
    /// Each bench's name, head first.
    pub names: Vec<String>,
    /// Each handle's name, the head's front handle first.
    pub handle_names: Vec<String>,
    /// The turnaround circle's radius (`turn.radius_m`).
    pub turn_radius_m: f64,
    /// The route from 2 m behind the tail's start to the head's end, to 0.1 mm.
    pub route: Polyline,
}

impl Question for MotionInfoQuestion {
    type Answer = MotionInfo;
    const NAME: &'static str = "motion";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<MotionInfo, Problem> {
        let kind = self.motion;
        let Played {
            motion,
            span_s: (from_s, to_s),
        } = kind.played(config)?;
        let dragon = motion.dragon;
        let mut f = Formation::new(&dragon);
        motion.place(&mut f, from_s).map_err(|e| {
            Problem::bad_input_unkeyed(format!(
                "the dragon cannot be placed at t = {from_s} s: {e}"
            ))
        })?;
        let tail = dragon.benches();
        let sigma_from = motion.route.sigma_m(f.handles()[tail].at) - 2.0;
        let sigma_to = motion.head_sigma_m(to_s).min(motion.route.sigma_end_m());
        let path = motion
            .route
            .polyline(sigma_from, sigma_to, &Flatness::DEFAULT);
        let mut route = Polyline {
            x_m: Vec::with_capacity(path.len()),
            y_m: Vec::with_capacity(path.len()),
        };
        for p in path {
            route.x_m.push((p.x * 1e4).round() / 1e4);
            route.y_m.push((p.y * 1e4).round() / 1e4);
        }
        let d = &config.dragon;
        Ok(MotionInfo {
            motion: kind.name(),
            span_s: (from_s, to_s),
            head_speed_m_s: motion.head_speed_m_s,
            benches: dragon.benches(),
            handles: dragon.handles(),
            dragon: DragonDimensions {
                head_length_m: d.head_length_m,
                body_length_m: d.body_length_m,
                width_m: d.width_m,
                hole_offset_m: d.hole_offset_m,
            },
            names: (0..dragon.benches())
                .map(|b| dragon.bench_name(b))
                .collect(),
            handle_names: (0..dragon.handles())
                .map(|h| dragon.handle_name(h))
                .collect(),
            turn_radius_m: config.turn.radius_m,
            route,
        })
    }
}

/// The first contact of a motion in the span it is played over: on the coil question 2's
/// termination, on the route the performance's first contact window.
#[derive(Clone, Copy, Debug, Default)]
pub struct FirstContactQuestion {
    /// Which motion.
    pub motion: MotionKind,
}

/// The first contact, if any, in the span played.
#[derive(Clone, Debug)]
pub struct FirstContact {
    /// Which motion.
    pub kind: MotionKind,
    /// The span played, seconds.
    pub span_s: (f64, f64),
    /// The first contact.
    pub contact: Option<Contact>,
}

impl Question for FirstContactQuestion {
    type Answer = FirstContact;
    const NAME: &'static str = "first-contact";

    fn solve(&self, config: &Config, progress: &dyn Progress) -> Result<FirstContact, Problem> {
        let kind = self.motion;
        let span_s = kind.played(config)?.span_s;
        let contact = match kind {
            MotionKind::Coil => {
                let c = Collide.solve(config, progress)?;
                match c.outcome {
                    dragon_core::solve::terminate::Outcome::Contact(t) => Some(t.contact),
                    dragon_core::solve::terminate::Outcome::ReachesCentre { .. } => None,
                }
            }
            MotionKind::Route => PerformQuestion
                .solve(config, progress)?
                .report
                .first_contact()
                .copied(),
        };
        Ok(FirstContact {
            kind,
            span_s,
            contact,
        })
    }
}

#[derive(Serialize)]
struct ContactDocument {
    time_s: f64,
    benches: [usize; 2],
}

#[derive(Serialize)]
struct FirstContactDocument {
    motion: &'static str,
    span_s: (f64, f64),
    first_contact: Option<ContactDocument>,
}

/// `{ "motion", "span_s", "first_contact": null | { "time_s", "benches" } }`, benches 1-based.
impl Serialize for FirstContact {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        FirstContactDocument {
            motion: self.kind.name(),
            span_s: self.span_s,
            first_contact: self.contact.map(|c| ContactDocument {
                time_s: c.time_s,
                benches: [c.benches.0 + 1, c.benches.1 + 1],
            }),
        }
        .serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::{Quiet, document};

    #[test]
    fn the_coil_first_contact_is_question_2s() {
        let config = Config::default();
        let doc = document(
            &FirstContactQuestion {
                motion: MotionKind::Coil,
            }
            .solve(&config, &Quiet)
            .unwrap(),
        )
        .unwrap();
        let q2 = document(&Collide.solve(&config, &Quiet).unwrap()).unwrap();
        assert_eq!(doc["first_contact"]["time_s"], q2["time_s"]);
        assert_eq!(doc["first_contact"]["benches"], q2["benches"]);
        assert_eq!(doc["motion"], "coil");
    }

    #[test]
    fn the_motion_has_its_route_and_names() {
        let info = MotionInfoQuestion {
            motion: MotionKind::Route,
        }
        .solve(&Config::default(), &Quiet)
        .unwrap();
        assert_eq!(info.names.len(), 223);
        assert_eq!(info.handle_names.len(), 224);
        assert_eq!(info.route.x_m.len(), info.route.y_m.len());
        assert!(info.span_s.0 < info.span_s.1);
    }
}
