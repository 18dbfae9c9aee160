//! The floor plan as plain data: everything the sheet, the stake list and the cue sheet show,
//! computed once from a performance and its analysis, and the map from the ground to the
//! sheet. The grid covers what the plan counts ([`crate::footprint`]): the marked route with
//! the benches on it, not the run-up and run-out.

use crate::stations::{Cue, SpeedCue, Stake, StakeError, cues, fastest_handles, stakes};
use dragon_core::solve::perform::{Footprint, PerformReport, Performance};
use dragon_core::solve::venue::{Against, Obstacle, Venue, VenueCheck, Wall};
use dragon_core::{DVec2, Formation, PlaceError, Rect, Route};

use crate::footprint::on_route_footprint;
use crate::hazards::{ContactMark, JumpMark, hazards};
use crate::paper::{Paper, largest_scale};

/// How many of the fastest moments the cue sheet lists.
pub const FASTEST_COUNT: usize = 5;

/// Sheet margin, in millimetres.
pub const MARGIN_MM: f64 = 10.0;

/// Room for the axis labels left of and below the grid, in millimetres.
pub const AXIS_ROOM_MM: f64 = 9.0;

/// The choices a plan is made with.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanOptions {
    /// Stations every this many metres along the route.
    pub station_m: f64,
    /// Every this many stations is labelled.
    pub label_every: usize,
    /// The margin around the footprint.
    pub clearance_m: f64,
    /// The sheet.
    pub paper: Paper,
    /// Name of the route, for the title.
    pub route_name: String,
    /// Date of generation, as printed (e.g. `2026-12-15`).
    pub generated: String,
}

impl PlanOptions {
    /// Check the choices that need no analysis: the clearance, the label spacing and a
    /// positive station spacing. [`FloorPlan::new`] checks the spacing against the route.
    pub fn check(&self) -> Result<(), PlanError> {
        if !(self.clearance_m.is_finite() && (0.0..=MAX_CLEARANCE_M).contains(&self.clearance_m)) {
            return Err(PlanError::new(
                "--clearance-m",
                format!(
                    "must be between 0 and {MAX_CLEARANCE_M} m, got {}",
                    dragon_io::limits::short(self.clearance_m)
                ),
            ));
        }
        if self.label_every == 0 {
            return Err(PlanError::new("--label-every", "must be at least 1"));
        }
        if !(self.station_m.is_finite() && self.station_m > 0.0) {
            return Err(PlanError::new(
                "--station-m",
                format!(
                    "must be a finite positive number, got {}",
                    dragon_io::limits::short(self.station_m)
                ),
            ));
        }
        Ok(())
    }
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            station_m: 1.0,
            label_every: 5,
            clearance_m: 1.0,
            paper: Paper::A3,
            route_name: "route".into(),
            generated: String::new(),
        }
    }
}

/// Where the drawing sits on the sheet: ground metres to sheet millimetres, y up on the
/// ground and down on the sheet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SheetMap {
    /// The scale's N in 1:N.
    pub scale: u32,
    /// Millimetres of paper per metre of ground (1000 / N).
    pub mm_per_m: f64,
    /// The ground point drawn at the grid's top-left corner (smallest x, largest y).
    pub top_left_m: DVec2,
    /// Where that point is on the sheet.
    pub top_left_mm: DVec2,
    /// The grid's extent on the ground: smallest x, smallest y, largest x, largest y (whole
    /// metres).
    pub grid_m: [f64; 4],
}

impl SheetMap {
    /// Sheet position (mm from the top-left corner of the page) of ground point `p`.
    pub fn to_sheet_mm(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            self.top_left_mm.x + (p.x - self.top_left_m.x) * self.mm_per_m,
            self.top_left_mm.y + (self.top_left_m.y - p.y) * self.mm_per_m,
        )
    }

    /// A ground direction as a sheet direction (y flipped).
    pub fn dir(&self, v: DVec2) -> DVec2 {
        DVec2::new(v.x, -v.y)
    }
}

/// The largest clearance around the footprint: the sheet draws a 1 m grid over the cleared
/// area, so a clearance without bound would draw without bound.
pub const MAX_CLEARANCE_M: f64 = 1000.0;

/// A plan that cannot be made, with the flag or key at fault.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanError {
    /// The flag (`--station-m`) or configuration key (`route`).
    pub key: &'static str,
    /// Why.
    pub reason: String,
}

impl PlanError {
    fn new(key: &'static str, reason: impl Into<String>) -> Self {
        Self {
            key,
            reason: reason.into(),
        }
    }
}

impl std::fmt::Display for PlanError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.key, self.reason)
    }
}

impl std::error::Error for PlanError {}

impl From<StakeError> for PlanError {
    fn from(e: StakeError) -> Self {
        let key = match e {
            StakeError::Spacing(_) | StakeError::TooMany { .. } => "--station-m",
            StakeError::Unbounded | StakeError::OffRoute(_) => "route",
        };
        Self::new(key, e.to_string())
    }
}

impl From<PlaceError> for PlanError {
    fn from(e: PlaceError) -> Self {
        Self::new(
            "route",
            format!("the dragon cannot stand on this route: {e}"),
        )
    }
}

/// Everything the floor plan shows.
#[derive(Clone, Debug)]
pub struct FloorPlan {
    /// The choices it was made with.
    pub options: PlanOptions,
    /// The route.
    pub route: Route,
    /// The dragon.
    pub dragon: dragon_core::Dragon,
    /// Head speed.
    pub head_speed_m_s: f64,
    /// The span of the performance.
    pub span_s: (f64, f64),
    /// What the plan counts and draws as the plaza: every bench outline while both its
    /// handles are on the route between its start and end, over the span
    /// ([`crate::footprint`]).
    pub footprint: Footprint,
    /// The performance's own footprint over the span, run-up and run-out included.
    pub span_footprint: Footprint,
    /// Every contact window, placed on the route.
    pub contacts: Vec<ContactMark>,
    /// Where the chain cannot follow the route, if it cannot.
    pub jumps: Vec<JumpMark>,
    /// Every stake, in order along the route.
    pub stakes: Vec<Stake>,
    /// The cues, in time order.
    pub cues: Vec<Cue>,
    /// The fastest moments, fastest first.
    pub fastest: Vec<SpeedCue>,
    /// The dragon at the start of the span.
    pub start: Formation,
    /// The run-up: the route behind its start that the dragon stands on at the start (σ
    /// from, to).
    pub lead_in_m: (f64, f64),
    /// The run-out: the route past its end that the head walks until the span ends (σ from,
    /// to; empty when the span ends with the head at the end).
    pub lead_out_m: (f64, f64),
    /// Ground to sheet.
    pub map: SheetMap,
    /// The hall of the configuration's `[venue]` and where the dragon comes nearest it, when
    /// it has one.
    pub venue: Option<VenueMark>,
}

/// The hall as the sheet draws it, and the least gap of the venue check placed on the ground.
#[derive(Clone, Debug)]
pub struct VenueMark {
    /// The hall: walls, obstacles, door, clearance.
    pub venue: Venue,
    /// Whether every outline keeps the clearance throughout.
    pub fits: bool,
    /// The least distance minus the clearance.
    pub margin_m: f64,
    /// What the least distance is to.
    pub against: Against,
    /// The bench attaining it (0-based).
    pub bench: usize,
    /// Its corner that the check names, on the ground at that moment.
    pub corner_m: DVec2,
    /// The bench's outline at that moment.
    pub outline: Rect,
    /// The least gap's two ends: on the outline and on the wall or obstacle.
    pub gap_m: (DVec2, DVec2),
    /// When it is attained (t of the performance's clock).
    pub time_s: f64,
}

/// The point of the axis-aligned box `lo`..`hi` nearest `p` (`p` itself inside it).
fn nearest_in_box(lo: DVec2, hi: DVec2, p: DVec2) -> DVec2 {
    p.clamp(lo, hi)
}

/// The point of the outline `r` (filled) nearest `p`.
fn nearest_on_outline(r: &Rect, p: DVec2) -> DVec2 {
    let (u, v) = (r.axis, r.axis.perp());
    let l = p - r.centre;
    let a = l.dot(u).clamp(-r.half_length_m, r.half_length_m);
    let b = l.dot(v).clamp(-r.half_width_m, r.half_width_m);
    r.centre + u * a + v * b
}

/// The least gap between the outline `r` and what the check measured against, as its two
/// ends (outline first). For a wall, `corner` (the attaining corner) and its foot on the
/// wall; for an obstacle apart from the outline, the nearest pair of points (a convex pair's
/// nearest points include a vertex of one of them); overlapping, `corner` and the
/// obstacle's point nearest it.
fn gap_ends(venue: &Venue, against: Against, r: &Rect, corner: DVec2) -> (DVec2, DVec2) {
    match against {
        Against::Wall(Wall::West) => (corner, DVec2::new(0.0, corner.y)),
        Against::Wall(Wall::East) => (corner, DVec2::new(venue.width_m, corner.y)),
        Against::Wall(Wall::South) => (corner, DVec2::new(corner.x, 0.0)),
        Against::Wall(Wall::North) => (corner, DVec2::new(corner.x, venue.depth_m)),
        Against::Obstacle(k) => {
            let mut pairs: Vec<(DVec2, DVec2)> = Vec::new();
            match venue.obstacles[k] {
                Obstacle::Circle { centre_m, radius_m } => {
                    let near = nearest_on_outline(r, centre_m);
                    let d = near - centre_m;
                    if d.length() > radius_m {
                        pairs.push((near, centre_m + d.normalize() * radius_m));
                    }
                }
                Obstacle::Rect {
                    corner_m,
                    width_m,
                    depth_m,
                } => {
                    let hi = corner_m + DVec2::new(width_m, depth_m);
                    for c in r.corners() {
                        pairs.push((c, nearest_in_box(corner_m, hi, c)));
                    }
                    for c in [
                        corner_m,
                        DVec2::new(hi.x, corner_m.y),
                        hi,
                        DVec2::new(corner_m.x, hi.y),
                    ] {
                        pairs.push((nearest_on_outline(r, c), c));
                    }
                }
            }
            let apart = pairs
                .into_iter()
                .filter(|(a, b)| a.distance(*b) > 0.0)
                .min_by(|x, y| x.0.distance(x.1).total_cmp(&y.0.distance(y.1)));
            apart.unwrap_or_else(|| {
                let on = match venue.obstacles[k] {
                    Obstacle::Circle { centre_m, radius_m } => {
                        let d = corner - centre_m;
                        centre_m + d.normalize_or(DVec2::X) * radius_m
                    }
                    Obstacle::Rect {
                        corner_m,
                        width_m,
                        depth_m,
                    } => {
                        // The nearest point of the rectangle's boundary.
                        let hi = corner_m + DVec2::new(width_m, depth_m);
                        let sides = [
                            (corner.x - corner_m.x, DVec2::new(corner_m.x, corner.y)),
                            (hi.x - corner.x, DVec2::new(hi.x, corner.y)),
                            (corner.y - corner_m.y, DVec2::new(corner.x, corner_m.y)),
                            (hi.y - corner.y, DVec2::new(corner.x, hi.y)),
                        ];
                        sides
                            .into_iter()
                            .min_by(|a, b| a.0.total_cmp(&b.0))
                            .map_or(corner, |(_, p)| p)
                    }
                };
                (corner, on)
            })
        }
    }
}

impl VenueMark {
    /// The check `check` of the performance `motion` against `venue`, placed on the ground.
    pub fn new(
        motion: &dragon_core::Motion,
        venue: &Venue,
        check: &VenueCheck,
    ) -> Result<Self, PlaceError> {
        let w = &check.worst;
        let mut f = Formation::new(&motion.dragon);
        f.place(&motion.route, &motion.dragon, w.head_sigma_m)?;
        let outline = f.outline(&motion.dragon, w.bench);
        let corner_m = outline.corners()[w.corner.min(3)];
        Ok(Self {
            venue: venue.clone(),
            fits: check.fits(),
            margin_m: check.margin_m,
            against: w.against,
            bench: w.bench,
            corner_m,
            gap_m: gap_ends(venue, w.against, &outline, corner_m),
            outline,
            time_s: motion.time_at_sigma_s(w.head_sigma_m),
        })
    }
}

impl FloorPlan {
    /// Compute the plan of `p`, whose analysis is `report`.
    ///
    /// Fails, naming the flag, on a station spacing or clearance that cannot be used, or a
    /// route without finite ends.
    pub fn new(
        p: &Performance,
        report: &PerformReport,
        options: PlanOptions,
    ) -> Result<Self, PlanError> {
        Self::in_venue(p, report, options, None)
    }

    /// [`FloorPlan::new`] in the hall `venue`, checked as `check` (the answers layer's venue
    /// check of this performance): the sheet draws the hall and its least gap, and its grid
    /// holds the whole hall. With `None` it is [`FloorPlan::new`].
    pub fn in_venue(
        p: &Performance,
        report: &PerformReport,
        options: PlanOptions,
        venue: Option<(&Venue, &VenueCheck)>,
    ) -> Result<Self, PlanError> {
        options.check()?;
        let stakes = stakes(&p.route, options.station_m)?;
        let motion = p.motion();
        let cues = cues(&motion, &stakes, options.station_m, options.label_every);
        let (t0, t1) = report.span_s;
        let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
        let end_s = report
            .chain_jump
            .map_or(s1, |j| motion.head_sigma_m(j.time_s));
        let fastest = fastest_handles(&motion, s0, end_s, FASTEST_COUNT)?;
        let start = motion.formation_at(t0)?;
        let rear = start.handles()[p.dragon.handles() - 1].at;
        let lead_in_m = (p.route.sigma_m(rear), p.route.sigma_start_m());
        let lead_out_m = (p.route.sigma_end_m(), s1.max(p.route.sigma_end_m()));
        // Both boxes hold every counted outline, so their overlap does too, and is the
        // tighter. A route shorter than a bench has no bench wholly on it; the span's box
        // stands in.
        let whole = report.footprint;
        let footprint = on_route_footprint(&motion, s0, s1)?.map_or(whole, |f| Footprint {
            min_x_m: f.min_x_m.max(whole.min_x_m),
            max_x_m: f.max_x_m.min(whole.max_x_m),
            min_y_m: f.min_y_m.max(whole.min_y_m),
            max_y_m: f.max_y_m.min(whole.max_y_m),
        });
        let (contacts, jumps) = hazards(&motion, report)?;
        let venue = venue
            .map(|(v, check)| VenueMark::new(&motion, v, check))
            .transpose()?;
        let hall = venue
            .as_ref()
            .map(|v| (DVec2::ZERO, DVec2::new(v.venue.width_m, v.venue.depth_m)));
        let map = layout(&p.route, &footprint, &stakes, hall, &options);
        Ok(Self {
            options,
            route: p.route.clone(),
            dragon: p.dragon,
            head_speed_m_s: p.head_speed_m_s,
            span_s: report.span_s,
            footprint,
            span_footprint: report.footprint,
            contacts,
            jumps,
            stakes,
            cues,
            fastest,
            start,
            lead_in_m,
            lead_out_m,
            map,
            venue,
        })
    }

    /// The footprint widened by the clearance on every side.
    pub fn cleared(&self) -> Footprint {
        let c = self.options.clearance_m;
        let f = self.footprint;
        Footprint {
            min_x_m: f.min_x_m - c,
            max_x_m: f.max_x_m + c,
            min_y_m: f.min_y_m - c,
            max_y_m: f.max_y_m + c,
        }
    }

    /// How long the performance lasts.
    pub fn duration_s(&self) -> f64 {
        self.span_s.1 - self.span_s.0
    }

    /// Whether the plan shows a contact window or a chain jump: the figure cannot be
    /// performed as drawn.
    pub fn has_hazards(&self) -> bool {
        !(self.contacts.is_empty() && self.jumps.is_empty())
    }

    /// Length of the run-up and of the run-out along the route, in metres.
    pub fn lead_lengths_m(&self) -> (f64, f64) {
        (
            self.lead_in_m.1 - self.lead_in_m.0,
            self.lead_out_m.1 - self.lead_out_m.0,
        )
    }

    /// The scale as printed, `1:200`.
    pub fn scale_text(&self) -> String {
        format!("1:{}", self.map.scale)
    }
}

/// Width of the side panel (title block, legend, cue sheet) on `paper`, in millimetres.
pub fn panel_width_mm(paper: Paper) -> f64 {
    match paper {
        Paper::A4 => 92.0,
        _ => 110.0,
    }
}

/// The drawing area left of the panel: left, top, right, bottom in sheet millimetres.
pub fn drawing_area_mm(paper: Paper) -> [f64; 4] {
    let (w, h) = paper.size_mm();
    [
        MARGIN_MM + AXIS_ROOM_MM,
        MARGIN_MM + 2.0,
        w - MARGIN_MM - panel_width_mm(paper) - 4.0,
        h - MARGIN_MM - AXIS_ROOM_MM,
    ]
}

/// Choose the scale and place the grid: the grid covers the cleared footprint, every stake,
/// every centre and the hall (its two opposite corners) when there is one, rounded out to
/// whole metres, and is centred in the drawing area.
fn layout(
    route: &Route,
    footprint: &Footprint,
    stakes: &[Stake],
    hall: Option<(DVec2, DVec2)>,
    options: &PlanOptions,
) -> SheetMap {
    let c = options.clearance_m;
    let mut lo = DVec2::new(footprint.min_x_m - c, footprint.min_y_m - c);
    let mut hi = DVec2::new(footprint.max_x_m + c, footprint.max_y_m + c);
    let extra = stakes
        .iter()
        .map(|s| s.position_m)
        .chain(route.segments().iter().filter_map(|s| s.centre()))
        .chain(hall.into_iter().flat_map(|(a, b)| [a, b]));
    for p in extra {
        lo = lo.min(p);
        hi = hi.max(p);
    }
    let (lo, hi) = (lo.floor(), hi.ceil());
    let size = hi - lo;
    let area = drawing_area_mm(options.paper);
    let (aw, ah) = (area[2] - area[0], area[3] - area[1]);
    let scale = largest_scale(size.x, size.y, aw, ah);
    let mm_per_m = 1000.0 / scale as f64;
    let top_left_mm = DVec2::new(
        area[0] + 0.5 * (aw - size.x * mm_per_m),
        area[1] + 0.5 * (ah - size.y * mm_per_m),
    );
    SheetMap {
        scale,
        mm_per_m,
        top_left_m: DVec2::new(lo.x, hi.y),
        top_left_mm,
        grid_m: [lo.x, lo.y, hi.x, hi.y],
    }
}
