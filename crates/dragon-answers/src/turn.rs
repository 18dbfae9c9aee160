//! Question 4: the S-shaped turnaround between the coil-in and the coil-out, its state table
//! from `turn.from_s` to `turn.to_s`, the study of its length over the arcs' radius ratio,
//! and on request the shortest turn the dragon can pass.

use dragon_core::solve::turnaround::{
    Obstacle, RATIO_TABLE, RatioStudy, ShortestOptions, ShortestTurn, Turnaround, first_jump,
    shortest_turn,
};
use dragon_core::{Jump, StateTable, TurnGeometry};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::point::PointM;
use crate::problem::Problem;
use crate::question::{Progress, Question};
use crate::report::{Form, Report};
use crate::state_tables::turn_state_table;
use crate::summary::{SummaryHandle, spread_columns, summary, summary_table};
use crate::tables::{prose_markdown, render_rows};

/// Question 4. With `shortest`, also the shortest passable turn, and the shortest with equal
/// arcs when the configured arcs differ.
#[derive(Clone, Copy, Debug, Default)]
pub struct TurnQuestion {
    /// Also search the shortest passable turn.
    pub shortest: bool,
}

/// Question 4's answer.
#[derive(Clone, Debug)]
pub struct TurnAnswer {
    /// The setting.
    pub setup: Turnaround,
    /// The turn.
    pub geometry: TurnGeometry,
    /// Every handle from `turn.from_s` to `turn.to_s`.
    pub table: StateTable,
    /// Columns of the summary: five spread over the table, ends included.
    pub columns: Vec<usize>,
    /// Lengths over the radius ratio.
    pub study: RatioStudy,
    /// The shortest passable turn, if asked for.
    pub shortest: Option<ShortestTurn>,
    /// The shortest passable turn with equal arcs (k = 1), if asked for and k ≠ 1: the head
    /// bench is stopped by the tighter arc, whose radius k = 1 makes as large as it can be.
    pub shortest_equal_arcs: Option<ShortestTurn>,
    /// Where the chain first fails to follow the turn continuously, described; speeds in the
    /// table are unbounded around that moment.
    pub jump: Option<String>,
    /// The same place, with the segment it comes from.
    pub jump_place: Option<TurnJump>,
}

/// Where the chain first fails to follow the turnaround: the bench that cannot follow, and
/// the segment of the turnaround's route to blame (1 coiling in, 2 the first arc, 3 the
/// second, 4 coiling out), with its radius when it is an arc.
#[derive(Clone, Debug, Serialize)]
pub struct TurnJump {
    /// The first bench (1-based) whose rear handle cannot follow.
    pub bench: usize,
    /// Its spacing, m.
    pub spacing_m: f64,
    /// The route station of its front handle there, m (0 at the turn's entry).
    pub front_station_m: f64,
    /// The segment to blame, 1-based.
    pub segment: usize,
    /// That segment's name.
    pub segment_name: &'static str,
    /// Its radius, m, when it is an arc.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// The whole place in words.
    pub description: String,
}

impl TurnJump {
    fn new(geometry: &TurnGeometry, j: Jump) -> Self {
        let route = geometry.route();
        let k = crate::perform::jump_segment(&route, &j);
        const NAMES: [&str; 4] = ["coiling in", "first arc", "second arc", "coiling out"];
        Self {
            bench: j.bench + 1,
            spacing_m: j.spacing_m,
            front_station_m: j.front_sigma_m,
            segment: k + 1,
            segment_name: NAMES.get(k).copied().unwrap_or("route"),
            radius_m: route.segments()[k].circle().map(|a| a.radius_m),
            description: Obstacle::Jump(j).to_string(),
        }
    }
}

impl Question for TurnQuestion {
    type Answer = TurnAnswer;
    const NAME: &'static str = "turn";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<TurnAnswer, Problem> {
        let (setup, geometry) = turn_geometry(config)?;
        if self.shortest {
            config.check_shortest_work()?;
        }
        let table = turn_state_table(config)?;
        let study = RatioStudy::compute(&setup, &RATIO_TABLE)?;
        // The two searches are independent, so they run side by side.
        let search = |s: &Turnaround| shortest_turn(s, &ShortestOptions::default());
        let (shortest, shortest_equal_arcs) = rayon::join(
            || self.shortest.then(|| search(&setup)).transpose(),
            || {
                (self.shortest && setup.ratio != 1.0)
                    .then(|| search(&setup.with_ratio(1.0)))
                    .transpose()
            },
        );
        let (shortest, shortest_equal_arcs) = (shortest?, shortest_equal_arcs?);
        let columns = spread_columns(table.times_s.len(), 5);
        let jump_place = first_jump(&setup)?.map(|j| TurnJump::new(&geometry, j));
        let jump = jump_place.as_ref().map(|j| match j.radius_m {
            Some(r) => format!(
                "{} (route segment {}, the {} of radius {r:.3} m)",
                j.description, j.segment, j.segment_name
            ),
            None => format!(
                "{} (route segment {}, {})",
                j.description, j.segment, j.segment_name
            ),
        });
        Ok(TurnAnswer {
            setup,
            geometry,
            table,
            columns,
            study,
            shortest,
            shortest_equal_arcs,
            jump,
            jump_place,
        })
    }
}

impl TurnAnswer {
    /// The official workbook `result4.xlsx`.
    pub fn workbook(&self) -> Result<Vec<u8>, Problem> {
        dragon_io::xlsx::state_table_workbook(&self.table, &self.setup.dragon)
            .map_err(|e| Problem::failure(e.to_string()))
    }
}

/// The configured turnaround and its S-turn, without the table or the studies.
pub fn turn_geometry(config: &Config) -> Result<(Turnaround, TurnGeometry), Problem> {
    let setup = config.turnaround()?;
    let geometry = setup.geometry()?;
    Ok((setup, geometry))
}

/// The shortest passable turn of the configured turnaround.
pub fn shortest_turn_of(config: &Config) -> Result<ShortestTurn, Problem> {
    let setup = config.turnaround()?;
    Ok(shortest_turn(&setup, &ShortestOptions::default())?)
}

#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum ObstacleDocument {
    Contact {
        time_s: f64,
        head_sigma_m: f64,
        benches: [usize; 2],
        description: String,
    },
    Jump {
        bench: usize,
        spacing_m: f64,
        front_sigma_m: f64,
        margin_m: f64,
        grip: f64,
        description: String,
    },
    Uncertified {
        time_s: f64,
        bench: usize,
        description: String,
    },
}

impl From<&Obstacle> for ObstacleDocument {
    fn from(o: &Obstacle) -> Self {
        match o {
            Obstacle::Contact {
                contact,
                head_sigma_m,
            } => Self::Contact {
                time_s: contact.time_s,
                head_sigma_m: *head_sigma_m,
                benches: [contact.benches.0 + 1, contact.benches.1 + 1],
                description: o.to_string(),
            },
            Obstacle::Jump(j) => Self::Jump {
                bench: j.bench + 1,
                spacing_m: j.spacing_m,
                front_sigma_m: j.front_sigma_m,
                margin_m: j.margin_m,
                grip: j.grip,
                description: o.to_string(),
            },
            Obstacle::Uncertified { time_s, bench } => Self::Uncertified {
                time_s: *time_s,
                bench: bench + 1,
                description: o.to_string(),
            },
        }
    }
}

/// The `shortest` object of the turn and max-speed documents.
#[derive(Serialize)]
pub struct ShortestDocument {
    radius_m: f64,
    length_m: f64,
    saving_m: f64,
    radii_m: [f64; 2],
    blocked_radius_m: f64,
    obstacle: ObstacleDocument,
    contact_checks: usize,
}

impl From<&ShortestTurn> for ShortestDocument {
    fn from(s: &ShortestTurn) -> Self {
        Self {
            radius_m: s.radius_m,
            length_m: s.geometry.length_m(),
            saving_m: s.saving_m,
            radii_m: s.geometry.radii_m,
            blocked_radius_m: s.blocked_radius_m,
            obstacle: (&s.obstacle).into(),
            contact_checks: s.contact_checks,
        }
    }
}

#[derive(Serialize)]
struct RatioRow {
    ratio: f64,
    radii_m: [f64; 2],
    angle_rad: f64,
    length_m: f64,
}

#[derive(Serialize)]
struct TurnDocument<'a> {
    question: u8,
    length_m: f64,
    radii_m: [f64; 2],
    angle_rad: f64,
    angles_rad: [f64; 2],
    entry: PointM,
    exit: PointM,
    centres: [PointM; 2],
    junction: PointM,
    theta_entry_rad: f64,
    ratio_table: Vec<RatioRow>,
    length_independent_of_ratio: bool,
    conclusion: String,
    shortest: Option<ShortestDocument>,
    chain_jump: Option<&'a TurnJump>,
    shortest_equal_arcs: Option<ShortestDocument>,
    summary: Vec<SummaryHandle>,
}

impl Serialize for TurnAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let g = &self.geometry;
        TurnDocument {
            question: 4,
            length_m: g.length_m(),
            radii_m: g.radii_m,
            angle_rad: g.angles_rad[0],
            angles_rad: g.angles_rad,
            entry: g.entry.into(),
            exit: g.exit.into(),
            centres: [g.centres[0].into(), g.centres[1].into()],
            junction: g.junction.into(),
            theta_entry_rad: g.theta_entry_rad,
            ratio_table: self
                .study
                .rows
                .iter()
                .map(|row| RatioRow {
                    ratio: row.ratio,
                    radii_m: row.geometry.radii_m,
                    angle_rad: row.geometry.angles_rad[0],
                    length_m: row.geometry.length_m(),
                })
                .collect(),
            length_independent_of_ratio: self.study.length_is_independent_of_ratio(),
            conclusion: self.study.conclusion().to_string(),
            shortest: self.shortest.as_ref().map(Into::into),
            chain_jump: self.jump_place.as_ref(),
            shortest_equal_arcs: self.shortest_equal_arcs.as_ref().map(Into::into),
            summary: summary(&self.table, &self.setup.dragon, &self.columns),
        }
        .serialize(s)
    }
}

fn geometry_rows(g: &TurnGeometry) -> Vec<Vec<String>> {
    let f = |v: f64| format!("{v:.6}");
    let p = |v: dragon_core::DVec2| format!("({:.6}, {:.6})", v.x, v.y);
    vec![
        vec!["quantity".into(), "value".into()],
        vec!["tangent-point circle radius (m)".into(), f(g.radius_m)],
        vec!["entry point (m)".into(), p(g.entry)],
        vec!["exit point (m)".into(), p(g.exit)],
        vec!["arc 1 centre (m)".into(), p(g.centres[0])],
        vec!["arc 2 centre (m)".into(), p(g.centres[1])],
        vec![
            "arc radii (m)".into(),
            format!("{} / {}", f(g.radii_m[0]), f(g.radii_m[1])),
        ],
        vec![
            "turning angle of each arc (rad)".into(),
            format!("{} / {}", f(g.angles_rad[0]), f(g.angles_rad[1])),
        ],
        vec!["junction (m)".into(), p(g.junction)],
        vec!["length of the turn (m)".into(), f(g.length_m())],
    ]
}

fn ratio_rows(study: &RatioStudy) -> Vec<Vec<String>> {
    let mut rows = vec![vec![
        "k = r1/r2".to_string(),
        "r1 (m)".into(),
        "r2 (m)".into(),
        "angle (rad)".into(),
        "length (m)".into(),
    ]];
    for r in &study.rows {
        let g = &r.geometry;
        rows.push(vec![
            format!("{}", r.ratio),
            format!("{:.6}", g.radii_m[0]),
            format!("{:.6}", g.radii_m[1]),
            format!("{:.6}", g.angles_rad[0]),
            format!("{:.6}", g.length_m()),
        ]);
    }
    rows
}

fn shortest_text(s: &ShortestTurn, base: &TurnGeometry) -> String {
    format!(
        "Shortest passable turn (same tangencies, ratio {}): tangent points on r = {:.7} m\n  \
         length {:.6} m, {:.6} m ({:.2}%) shorter than the {:.6} m turn; radii {:.6} / {:.6} m\n  \
         at r = {:.7} m: {}\n",
        s.geometry.ratio,
        s.radius_m,
        s.geometry.length_m(),
        s.saving_m,
        100.0 * s.saving_m / base.length_m(),
        base.length_m(),
        s.geometry.radii_m[0],
        s.geometry.radii_m[1],
        s.blocked_radius_m,
        s.obstacle
    )
}

impl Report for TurnAnswer {
    fn title(&self) -> String {
        "Question 4: turnaround".into()
    }

    fn headline(&self) -> String {
        let g = &self.geometry;
        format!(
            "turn length {:.6} m, radii {:.6} / {:.6} m{}",
            g.length_m(),
            g.radii_m[0],
            g.radii_m[1],
            self.shortest.as_ref().map_or(String::new(), |s| format!(
                "; shortest passable r = {:.7} m",
                s.radius_m
            ))
        )
    }

    fn report(&self, form: Form) -> String {
        let g = &self.geometry;
        let dragon = &self.setup.dragon;
        let summary = summary_table(
            &self.table,
            dragon,
            &self.columns,
            &dragon.summary_handles(),
            form,
        );
        let mut out = String::new();
        match form {
            Form::Text => {
                out.push_str(&format!(
                    "Question 4: turnaround on r = {} m, pitch {} m, ratio {}, head speed {} m/s (t = 0 at the start of the turn)\n\n",
                    g.radius_m, g.spiral.pitch_m, g.ratio, self.setup.head_speed_m_s
                ));
                out.push_str(&render_rows(&geometry_rows(g), form));
                out.push_str("\nCan the arcs be changed to shorten the turn?\n\n");
                out.push_str(&render_rows(&ratio_rows(&self.study), form));
                out.push_str(&format!("{}\n\n", self.study.conclusion()));
                if let Some(s) = &self.shortest {
                    out.push_str(&(shortest_text(s, g) + "\n"));
                }
                if let Some(s) = &self.shortest_equal_arcs {
                    out.push_str(&format!(
                        "With equal arcs (k = 1) instead:\n{}\n",
                        shortest_text(s, g)
                    ));
                }
            }
            Form::Markdown => {
                out.push_str(&render_rows(&geometry_rows(g), form));
                out.push('\n');
                out.push_str(&render_rows(&ratio_rows(&self.study), form));
                out.push_str(&format!("\n{}\n\n", self.study.conclusion()));
                if let Some(s) = &self.shortest {
                    out.push_str(&prose_markdown(&shortest_text(s, g)));
                    out.push('\n');
                }
                if let Some(s) = &self.shortest_equal_arcs {
                    out.push_str("With equal arcs (k = 1) instead:\n\n");
                    out.push_str(&prose_markdown(&shortest_text(s, g)));
                    out.push('\n');
                }
            }
        }
        out.push_str(&summary);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_input_names_its_key() {
        let mut c = Config::default();
        c.turn.ratio = -1.0;
        let e = TurnQuestion::default()
            .solve(&c, &crate::question::Quiet)
            .unwrap_err();
        assert!(e.is_bad_input());
        assert_eq!(e.key.as_deref(), Some("turn.ratio"), "{e}");
    }
}
