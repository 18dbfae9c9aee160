//! `fit`: which figure the team can perform in its hall, how large, and where it stands. Given
//! a route (a built-in [`Family`] or the configuration's own) and the `[venue]`, it finds the
//! largest uniform scale of the route that keeps the clearance from every wall and obstacle
//! with no contact and no chain jump, placed by a shift and a quarter turn (or, with `rotate`,
//! a turn by any angle); or, with
//! `benches = max`, the most benches that fit the route as given. The search and why it does
//! not stop at a false largest are in [`search`]; the answer is checked once more, in full, as
//! the route that is written out.

pub mod door;
pub mod family;
pub mod files;
pub mod search;

use dragon_core::solve::hall_placement::HallPlacement;
use dragon_core::solve::venue::Venue;
use dragon_io::Config;
use serde::Serialize;

pub use door::Door;
pub use family::{FAMILY_NAMES, Family};
pub use search::{Fitting, Trial};

use crate::perform::{PerformAnswer, PerformQuestion};
use crate::problem::Problem;
use crate::question::{Progress, Question, Quiet};
use crate::report::{Form, Report};

/// What is searched.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitFor {
    /// The largest scale for the configured number of benches.
    Scale,
    /// The most benches for the route as given.
    MostBenches,
}

/// The question: fit `figure` (or the configuration's route) to the configuration's hall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FitQuestion {
    /// A built-in figure, or `None` for the route in force.
    pub figure: Option<Family>,
    /// What is searched.
    pub wanted: FitFor,
    /// Whether the rotation is searched continuously, not in quarter turns only.
    pub rotate: bool,
    /// Whether a built-in figure comes in through the venue's entrance
    /// ([`door`]), not placed freely.
    pub through_door: bool,
}

/// The fitted performance.
#[derive(Clone, Debug)]
pub struct Fitted {
    /// The route's scale (for a figure, its sizing length in metres).
    pub scale: f64,
    /// Where it stands.
    pub placement: HallPlacement,
    /// Through the door: the lead-in's length, metres.
    pub lead_in_m: Option<f64>,
    /// Through the door: whether the figure is its mirror image.
    pub mirrored: bool,
    /// Benches.
    pub benches: usize,
    /// The configuration of the fitted route, with its `[venue]`: `fit.toml`.
    pub config: Config,
    /// The whole performance of it, checked against the hall.
    pub performance: PerformAnswer,
}

impl Fitted {
    /// Its margin, from the full check of the fitted route.
    pub fn margin_m(&self) -> f64 {
        self.performance
            .venue
            .as_ref()
            .map_or(f64::NAN, |v| v.check.margin_m)
    }
}

/// Another figure that fits the same dragon, named when the one asked does not.
#[derive(Clone, Debug, Serialize)]
pub struct Alternative {
    /// Its name.
    pub figure: String,
    /// What sizes it.
    pub sized_by: &'static str,
    /// The largest size that fits, metres.
    pub size_m: f64,
    /// Its margin.
    pub margin_m: Option<f64>,
}

/// The answer of [`FitQuestion`].
#[derive(Clone, Debug)]
pub struct FitAnswer {
    /// The figure's name ("figure-eight", or the route's name).
    pub figure: String,
    /// What its scale is: a length of the figure, or a factor of the route as written.
    pub sized_by: Option<&'static str>,
    /// The hall.
    pub venue: Venue,
    /// The benches asked for (for [`FitFor::Scale`]).
    pub benches_asked: usize,
    /// What was searched.
    pub wanted: FitFor,
    /// The fit found, if any.
    pub fitted: Option<Fitted>,
    /// When nothing fits: the most benches that fit at the largest scale the hall allows.
    pub most_benches: Option<Trial>,
    /// When nothing fits: other figures that fit these benches.
    pub alternatives: Vec<Alternative>,
    /// Every trial, in the order made.
    pub trials: Vec<Trial>,
    /// Whether the route lines the dragon up behind its start or beyond its end, outside the
    /// figure, which a hall seldom holds.
    pub lined_up: bool,
}

impl FitAnswer {
    /// The figure's size at `scale`, in words ("loop radius 3.120 m", "scale 0.850").
    fn size(&self, scale: f64) -> String {
        match self.sized_by {
            Some(by) => format!("{by} {scale:.3} m"),
            None => format!("scale {scale:.4}"),
        }
    }

    /// The hall in words.
    fn hall(&self) -> String {
        format!(
            "{} × {} m with {} m clearance",
            self.venue.width_m, self.venue.depth_m, self.venue.clearance_m
        )
    }

    /// The one-line answer.
    pub fn sentence(&self) -> String {
        if let Some(f) = &self.fitted
            && let Some(lead_in_m) = f.lead_in_m
        {
            return format!(
                "a {} of {} benches fits {} at {}, in through the door at ({:.3}, {:.3}) m with a {:.3} m lead-in, turned {}°{}: margin {:.6} m",
                self.figure,
                f.benches,
                self.hall(),
                self.size(f.scale),
                f.placement.offset_m.x,
                f.placement.offset_m.y,
                lead_in_m,
                turn_words(&f.placement),
                if f.mirrored { ", mirrored" } else { "" },
                f.margin_m()
            );
        }
        if let Some(f) = &self.fitted {
            return format!(
                "a {} of {} benches fits {} at {}, turned {}° and shifted by ({:.3}, {:.3}) m: margin {:.6} m",
                self.figure,
                f.benches,
                self.hall(),
                self.size(f.scale),
                turn_words(&f.placement),
                f.placement.offset_m.x,
                f.placement.offset_m.y,
                f.margin_m()
            );
        }
        let mut s = match self.wanted {
            FitFor::Scale => format!(
                "no {} of {} benches fits {}",
                self.figure,
                self.benches_asked,
                self.hall()
            ),
            FitFor::MostBenches => format!(
                "no dragon fits the {} as given in {}",
                self.figure,
                self.hall()
            ),
        };
        match &self.most_benches {
            Some(t) => s.push_str(&format!(
                "; the most that fits is {} benches, at {}",
                t.benches,
                self.size(t.scale)
            )),
            None if self.wanted == FitFor::Scale => {
                s.push_str("; no smaller dragon fits it either");
            }
            None => {}
        }
        for a in &self.alternatives {
            s.push_str(&format!(
                "; a {} fits at {} {:.3} m",
                a.figure, a.sized_by, a.size_m
            ));
        }
        if self.lined_up {
            s.push_str(
                " (the route lines the dragon up on a straight outside the figure: route.start_at and route.end_at = \"on-route\" keep it on the route)",
            );
        }
        s
    }
}

impl Question for FitQuestion {
    type Answer = FitAnswer;
    const NAME: &'static str = "fit";

    fn steps(&self) -> Option<(u64, &'static str)> {
        // How many trials a fit makes is known only as it goes.
        Some((0, "trials"))
    }

    fn solve(&self, config: &Config, progress: &dyn Progress) -> Result<FitAnswer, Problem> {
        if self.figure.is_some() && self.wanted == FitFor::MostBenches {
            return Err(Problem::bad_input(
                "benches",
                "`max` finds the most benches for a route as given; a figure has no given size, so give it a number of benches",
            ));
        }
        let route = match self.figure {
            Some(f) => f.unit_route(),
            None => config.route_config(),
        };
        for (key, at) in [
            ("route.start_at", route.start_at),
            ("route.end_at", route.end_at),
        ] {
            if at == dragon_io::route::Placement::Entrance {
                return Err(Problem::bad_input(
                    key,
                    "fit moves and resizes the route, so it cannot keep it in the door: use \"on-route\" or \"line-up\"",
                ));
            }
        }
        // The hall, read with the route fitted in force.
        let mut with_route = config.clone();
        with_route.route = Some(route.clone());
        let venue = with_route.venue()?.ok_or_else(|| {
            Problem::bad_input(
                "venue",
                "fit needs the hall: a [venue] table with width_m and depth_m",
            )
        })?;
        let door = Door::of(&venue);
        if self.through_door {
            if self.figure.is_none() {
                return Err(Problem::bad_input(
                    "--entrance",
                    "a route file keeps its own start: set route.start_at = \"entrance\" and perform it, or fit a built-in figure through the door",
                ));
            }
            if door.is_none() {
                return Err(Problem::bad_input(
                    "venue.entrance",
                    "a figure comes in through the door only when the venue has one: give venue.entrance",
                ));
            }
            if self.rotate {
                return Err(Problem::bad_input(
                    "--rotate",
                    "the door fixes the figure's turn: its start heading is the door wall's inward normal",
                ));
            }
        }
        let fitting = Fitting {
            config,
            route: &route,
            venue: &venue,
            rotate: self.rotate,
            door: door.filter(|_| self.through_door),
        };
        let benches = config.dragon()?.benches();
        let (figure, sized_by) = match self.figure {
            Some(f) => (f.title(), Some(f.sized_by())),
            None => (route.name.clone().unwrap_or_else(|| "route".into()), None),
        };
        let (best, mut trials) = match self.wanted {
            FitFor::Scale => fitting.largest_scale(benches, progress)?,
            FitFor::MostBenches => {
                fitting.most_benches(1.0, search::MAX_BENCHES_TRIED, progress)?
            }
        };
        let mut answer = FitAnswer {
            figure,
            sized_by,
            venue: venue.clone(),
            benches_asked: benches,
            wanted: self.wanted,
            fitted: None,
            most_benches: None,
            alternatives: Vec::new(),
            trials: Vec::new(),
            lined_up: route.start_at.is_line_up() || route.end_at.is_line_up(),
        };
        match best {
            Some(t) => {
                let placement = t.placement.expect("a fitting trial was placed");
                let fitted_config = fitting.config_of(&t)?;
                let performance = PerformQuestion.solve(&fitted_config, &Quiet)?;
                trials.push(final_trial(&t, &performance));
                answer.fitted = Some(Fitted {
                    scale: t.scale,
                    placement,
                    lead_in_m: t.lead_in_m,
                    mirrored: t.mirrored,
                    benches: t.benches,
                    config: fitted_config,
                    performance,
                });
            }
            None if self.wanted == FitFor::Scale => {
                let (most, tried) = fitting.most_benches_at_any_scale(benches, progress)?;
                trials.extend(tried);
                answer.most_benches = most;
                if self.figure.is_some() {
                    answer.alternatives = alternatives(
                        self.figure,
                        config,
                        &venue,
                        benches,
                        self.rotate,
                        door.filter(|_| self.through_door),
                        progress,
                    )?;
                }
            }
            None => {}
        }
        answer.trials = trials;
        Ok(answer)
    }
}

/// Other figures that fit `benches` benches when `asked` does not: the serpentine of fewest
/// lanes (3 to 6) that fits, and the circle.
fn alternatives(
    asked: Option<Family>,
    config: &Config,
    venue: &Venue,
    benches: usize,
    rotate: bool,
    door: Option<Door>,
    progress: &dyn Progress,
) -> Result<Vec<Alternative>, Problem> {
    let mut out = Vec::new();
    let serpentines = (3..=6).map(|lanes| Family::Serpentine { lanes });
    let mut serpentine_found = false;
    for other in serpentines.chain(std::iter::once(Family::Circle)) {
        let is_serpentine = matches!(other, Family::Serpentine { .. });
        if Some(other) == asked || (is_serpentine && serpentine_found) {
            continue;
        }
        let r = other.unit_route();
        let f = Fitting {
            config,
            route: &r,
            venue,
            rotate,
            door,
        };
        if let (Some(t), _) = f.largest_scale(benches, progress)? {
            serpentine_found |= is_serpentine;
            out.push(Alternative {
                figure: other.title(),
                sized_by: other.sized_by(),
                size_m: t.scale,
                margin_m: t.margin_m,
            });
        }
    }
    Ok(out)
}

/// The turn of `p` in degrees for the sentence: a quarter turn as it is (`90`), any other
/// angle to a thousandth of a degree.
fn turn_words(p: &HallPlacement) -> String {
    if p.tilt_rad == 0.0 {
        p.rotation_deg().to_string()
    } else {
        format!("{:.3}", p.rotation_deg())
    }
}

/// The fitted route's own check, as a trial.
fn final_trial(t: &Trial, p: &PerformAnswer) -> Trial {
    Trial {
        stage: "final",
        ..t.clone()
    }
    .performed(p)
}

#[derive(Serialize)]
struct FitDocument<'a> {
    figure: &'a str,
    sized_by: Option<&'static str>,
    fits: bool,
    scale: Option<f64>,
    rotation_deg: Option<f64>,
    offset: Option<[f64; 2]>,
    lead_in_m: Option<f64>,
    mirrored: Option<bool>,
    margin_m: Option<f64>,
    benches: Option<usize>,
    length_m: Option<f64>,
    head_speed_limit_m_s: Option<f64>,
    venue: Option<&'a crate::venue::VenueAnswer>,
    most_benches: Option<usize>,
    alternatives: &'a [Alternative],
    message: String,
    trials: usize,
}

impl Serialize for FitAnswer {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let f = self.fitted.as_ref();
        FitDocument {
            figure: &self.figure,
            sized_by: self.sized_by,
            fits: f.is_some(),
            scale: f.map(|f| f.scale),
            rotation_deg: f.map(|f| f.placement.rotation_deg()),
            offset: f.map(|f| f.placement.offset_m.into()),
            lead_in_m: f.and_then(|f| f.lead_in_m),
            mirrored: f.and_then(|f| f.lead_in_m.map(|_| f.mirrored)),
            margin_m: f.map(Fitted::margin_m),
            benches: f.map(|f| f.benches),
            length_m: f.map(|f| f.performance.performance.route.length_m()),
            head_speed_limit_m_s: f.and_then(|f| f.performance.report.head_speed_limit_m_s),
            venue: f.and_then(|f| f.performance.venue.as_ref()),
            most_benches: self.most_benches.as_ref().map(|t| t.benches),
            alternatives: &self.alternatives,
            message: self.sentence(),
            trials: self.trials.len(),
        }
        .serialize(s)
    }
}

impl Report for FitAnswer {
    fn title(&self) -> String {
        format!("Fit of the {} to the hall", self.figure)
    }

    fn headline(&self) -> String {
        self.sentence()
    }

    fn report(&self, _form: Form) -> String {
        let mut out = format!("Fit: {}\n", self.sentence());
        if let Some(f) = &self.fitted {
            let p = &f.performance;
            out.push_str(&format!(
                "Route length {:.6} m, {} trials; head speed limit {}\n",
                p.performance.route.length_m(),
                self.trials.len(),
                p.report
                    .head_speed_limit_m_s
                    .map_or("none".into(), |v| format!("{v:.6} m/s"))
            ));
            if let Some(v) = &p.venue {
                out.push_str(&v.lines());
            }
        }
        out
    }
}
