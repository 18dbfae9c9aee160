//! Moments of a motion, for a live view or a notebook: at each requested time every handle
//! placed with its speed, the closest pair of non-neighbouring benches, and every pair that
//! overlaps. The motion is the coil-in of questions 1–3 or the route in force.

use dragon_core::collide::{BroadPhase, PairSeparation, sat_gap_m, signed_distance_m};
use dragon_core::{Collider, Formation, Motion, PairFilter, PlaceError};
use dragon_io::Config;
use serde::ser::{SerializeSeq, SerializeStruct};
use serde::{Serialize, Serializer};

use crate::problem::Problem;
use crate::question::{Progress, Question};

/// Which motion a moment is taken from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MotionKind {
    /// The coil-in spiral of questions 1–3 (`[coil]`, t = 0 with the head on the start turn).
    #[default]
    Coil,
    /// The route in force, as `dragon perform` runs it: the `[route]` table, or without one
    /// the question-4 turnaround (t = 0 when the head starts the turn).
    Route,
}

impl MotionKind {
    /// The name used in requests and by Python.
    pub fn name(self) -> &'static str {
        match self {
            Self::Coil => "coil",
            Self::Route => "route",
        }
    }

    /// The kind of a name, or bad input naming `motion`.
    pub fn from_name(name: &str) -> Result<Self, Problem> {
        match name {
            "coil" => Ok(Self::Coil),
            "route" => Ok(Self::Route),
            other => Err(Problem::bad_input(
                "motion",
                format!("must be \"coil\" or \"route\", got {other:?}"),
            )),
        }
    }

    /// The motion of this kind for `config`.
    pub fn motion(self, config: &Config) -> Result<Motion, Problem> {
        Ok(match self {
            Self::Coil => config.coil_in()?.motion(),
            Self::Route => config.performance()?.motion(),
        })
    }

    /// The motion of this kind for `config`, built once, with the span of time it is played
    /// over: the coil from t = 0 to the last moment the chain can be placed before the head
    /// reaches the centre (to the millisecond below); the route over the span `dragon perform`
    /// analyses (`route.from_s`/`to_s`, by default from the head at the route's start until
    /// the tail's rear handle reaches its end).
    pub fn played(self, config: &Config) -> Result<Played, Problem> {
        match self {
            Self::Route => {
                let performance = config.performance()?;
                let span_s = performance
                    .span_s()
                    .map_err(|e| Problem::bad_input("route", e.to_string()))?;
                Ok(Played {
                    motion: performance.motion(),
                    span_s,
                })
            }
            Self::Coil => {
                let setup = config.coil_in()?;
                let motion = setup.motion();
                let span_s = placeable_span_s(&motion, setup.time_to_centre_s())?;
                Ok(Played { motion, span_s })
            }
        }
    }
}

/// A motion with the span of time it is played over.
#[derive(Clone, Debug)]
pub struct Played {
    /// The motion, with its dragon and head speed.
    pub motion: Motion,
    /// From when to when, in seconds on the motion's clock.
    pub span_s: (f64, f64),
}

/// From t = 0 to the last time before `centre_s` at which the coil can be placed, floored
/// to the millisecond. Placement fails only close to the centre, so the last placeable time
/// is found by bisection.
fn placeable_span_s(motion: &Motion, centre_s: f64) -> Result<(f64, f64), Problem> {
    let mut f = Formation::new(&motion.dragon);
    if motion.place(&mut f, 0.0).is_err() {
        return Err(Problem::bad_input(
            "coil.start_turn",
            "the dragon does not fit on the spiral at t = 0",
        ));
    }
    let (mut lo, mut hi) = (0.0, centre_s);
    if motion.place(&mut f, hi).is_ok() {
        return Ok((0.0, hi));
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if motion.place(&mut f, mid).is_ok() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok((0.0, (lo * 1e3).floor() / 1e3))
}

/// One moment: the formation, its closest pair and its overlapping pairs.
#[derive(Clone, Debug)]
pub struct Moment {
    /// When.
    pub time_s: f64,
    /// Every handle placed.
    pub formation: Formation,
    /// The closest pair of non-neighbouring benches, if the dragon has one.
    pub closest: Option<PairSeparation>,
    /// Every overlapping pair (0-based benches) with its signed distance, deepest first.
    pub contacts: Vec<((usize, usize), f64)>,
}

/// Reusable storage to place moment after moment of one motion without allocating.
#[derive(Debug, Default)]
pub struct MomentPlacer {
    collider: Collider,
    broad: BroadPhase,
    /// The overlapping pairs of the moment being placed, with their gap.
    overlapping: Vec<(usize, usize, f64)>,
}

impl MomentPlacer {
    /// Place `motion` at `time_s`.
    pub fn place(&mut self, motion: &Motion, time_s: f64) -> Result<Moment, PlaceError> {
        let mut formation = Formation::new(&motion.dragon);
        motion.place(&mut formation, time_s)?;
        let closest = self
            .collider
            .closest_pair(&motion.dragon, &formation, PairFilter::All);
        let rects = self.collider.rects();
        let overlapping = &mut self.overlapping;
        overlapping.clear();
        self.broad
            .for_each_pair(rects, 0.0, PairFilter::All, |a, b| {
                let gap = sat_gap_m(&rects[a], &rects[b]);
                if gap < 0.0 {
                    overlapping.push((a, b, gap));
                }
            });
        overlapping.sort_by(|p, q| p.2.total_cmp(&q.2));
        let contacts = overlapping
            .iter()
            .map(|&(a, b, _)| ((a, b), signed_distance_m(&rects[a], &rects[b])))
            .collect();
        Ok(Moment {
            time_s,
            formation,
            closest,
            contacts,
        })
    }
}

/// The moments of a motion at the given times.
#[derive(Clone, Debug, Default)]
pub struct FormationQuestion {
    /// Which motion.
    pub motion: MotionKind,
    /// The times, in seconds on the motion's clock.
    pub times_s: Vec<f64>,
}

/// The moments, with what it takes to read them.
#[derive(Clone, Debug)]
pub struct Frames {
    /// Which motion.
    pub kind: MotionKind,
    /// The motion, with its dragon and head speed.
    pub motion: Motion,
    /// One moment per requested time, in order.
    pub moments: Vec<Moment>,
}

impl Question for FormationQuestion {
    type Answer = Frames;
    const NAME: &'static str = "formation";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<Frames, Problem> {
        for (i, &t) in self.times_s.iter().enumerate() {
            if !t.is_finite() {
                return Err(Problem::bad_input(
                    format!("times_s[{i}]"),
                    format!("must be a finite number of seconds, got {t}"),
                ));
            }
        }
        let motion = self.motion.motion(config)?;
        let mut placer = MomentPlacer::default();
        let moments = self
            .times_s
            .iter()
            .enumerate()
            .map(|(i, &t)| {
                placer.place(&motion, t).map_err(|e| {
                    Problem::bad_input(
                        format!("times_s[{i}]"),
                        format!("the dragon cannot be placed at t = {t} s: {e}"),
                    )
                })
            })
            .collect::<Result<_, _>>()?;
        Ok(Frames {
            kind: self.motion,
            motion,
            moments,
        })
    }
}

/// A pair for people and the page: benches 1-based.
#[derive(Serialize)]
struct PairDocument {
    benches: [usize; 2],
    separation_m: f64,
}

impl PairDocument {
    fn new((a, b): (usize, usize), separation_m: f64) -> Self {
        Self {
            benches: [a + 1, b + 1],
            separation_m,
        }
    }
}

/// A list of numbers serialised as it is iterated, with no vector built for it.
struct Numbers<I>(I);

impl<I: Iterator<Item = f64> + Clone> Serialize for Numbers<I> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(None)?;
        for v in self.0.clone() {
            seq.serialize_element(&v)?;
        }
        seq.end()
    }
}

/// One moment at the motion's head speed.
struct FrameDocument<'a> {
    moment: &'a Moment,
    head_speed_m_s: f64,
}

impl Serialize for FrameDocument<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let m = self.moment;
        let handles = m.formation.handles();
        let v = self.head_speed_m_s;
        let mut f = s.serialize_struct("Frame", 6)?;
        f.serialize_field("time_s", &m.time_s)?;
        f.serialize_field("x_m", &Numbers(handles.iter().map(|h| h.position.x)))?;
        f.serialize_field("y_m", &Numbers(handles.iter().map(|h| h.position.y)))?;
        f.serialize_field(
            "speed_m_s",
            &Numbers(handles.iter().map(move |h| (h.speed_ratio * v).abs())),
        )?;
        f.serialize_field(
            "closest",
            &m.closest
                .map(|p| PairDocument::new(p.benches, p.separation.distance_m)),
        )?;
        let contacts: Vec<_> = m
            .contacts
            .iter()
            .map(|&(pair, d)| PairDocument::new(pair, d))
            .collect();
        f.serialize_field("contacts", &contacts)?;
        f.end()
    }
}

impl Serialize for Frames {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let v = self.motion.head_speed_m_s;
        let frames: Vec<_> = self
            .moments
            .iter()
            .map(|moment| FrameDocument {
                moment,
                head_speed_m_s: v,
            })
            .collect();
        let mut doc = s.serialize_struct("Frames", 4)?;
        doc.serialize_field("motion", self.kind.name())?;
        doc.serialize_field("handles", &self.motion.dragon.handles())?;
        doc.serialize_field("head_speed_m_s", &v)?;
        doc.serialize_field("frames", &frames)?;
        doc.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::Quiet;

    #[test]
    fn frames_place_the_contest_coil_and_name_a_bad_time() {
        let q = FormationQuestion {
            motion: MotionKind::Coil,
            times_s: vec![0.0, 100.0],
        };
        let frames = q.solve(&Config::default(), &Quiet).unwrap();
        let doc = serde_json::to_value(&frames).unwrap();
        assert_eq!(doc["handles"], 224);
        assert_eq!(doc["frames"].as_array().unwrap().len(), 2);
        assert_eq!(doc["frames"][1]["x_m"].as_array().unwrap().len(), 224);
        assert_eq!(doc["frames"][0]["contacts"], serde_json::json!([]));
        let bad = FormationQuestion {
            motion: MotionKind::Coil,
            times_s: vec![0.0, f64::NAN],
        };
        let e = bad.solve(&Config::default(), &Quiet).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("times_s[1]"), "{e}");
    }

    #[test]
    fn a_motion_is_named_or_refused() {
        assert_eq!(MotionKind::from_name("route").unwrap(), MotionKind::Route);
        let e = MotionKind::from_name("spiral").unwrap_err();
        assert_eq!(e.key.as_deref(), Some("motion"));
    }
}
