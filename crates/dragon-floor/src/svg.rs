//! The sheet as SVG, written directly in millimetres (`viewBox` = the paper in mm), so that
//! every ground point lands exactly where the scale puts it, with no rounding to pixels.
//!
//! Drawing order, bottom to top: grid and axes, the hall of a `[venue]` (obstacles, walls,
//! door), footprint, the lead-in, the route coloured by segment, station ticks and labels, the
//! dragon at its start, the venue's least gap, joins and centres (marked last so nothing covers
//! them), scale bar, title block, legend and cue sheet.
//!
//! The hall's parts carry ids and classes for whoever reads the SVG: `wall-west`, `wall-east`,
//! `wall-south`, `wall-north` (class `venue-wall`), `entrance` (class `venue-entrance`),
//! `obstacle-N` (N from 1, class `venue-obstacle`), `venue-margin` (the least gap) and, when
//! the dragon does not fit, `venue-warning` (the banner's lines). Without a venue none is
//! written and the sheet is as before.

use std::fmt::Write as _;

use crate::stations::{CueEvent, StakeKind};
use crate::tempo_cues::{TEMPO_CLOCK_EN, TEMPO_CLOCK_ZH, TempoClock};
use dragon_core::{DVec2, Flatness, SegmentCurve};
use dragon_plot::{Font, Lang};

use crate::labels::{Anchor, Metrics, Placer, TextBox};
use crate::plan::{FloorPlan, MARGIN_MM, VenueMark, panel_width_mm};
use dragon_core::solve::venue::{Obstacle, Wall};

/// Colour of the join markers (a test looks for it in the rendering).
pub const JOIN_COLOUR: &str = "#ff00ff";
/// Colour of the centre markers (a test looks for it in the rendering).
pub const CENTRE_COLOUR: &str = "#00a0ff";
/// Radius of join and centre markers, in sheet millimetres.
pub const MARKER_RADIUS_MM: f64 = 0.9;
/// Colour of what warns: the banner, and the rings at the stakes of a contact or a jump.
pub const WARNING_COLOUR: &str = "#d00000";
/// The narrowest the dragon at its start is drawn, in sheet millimetres: a 0.3 m board at
/// 1:500 is 0.6 mm; narrower than that it would print as a hairline.
pub const MIN_DRAGON_MM: f64 = 0.6;
/// Colour of the run-up and the run-out.
const LEAD_COLOUR: &str = "#909090";
/// Colour of the hall's walls and the obstacles' edges.
pub const WALL_COLOUR: &str = "#303030";
/// Fill of the obstacles.
const OBSTACLE_FILL: &str = "#b0b0b0";
/// Colour of the door.
pub const DOOR_COLOUR: &str = "#2a9d3a";
/// Colour of the least gap of a dragon that fits (one that does not is in [`WARNING_COLOUR`]).
const MARGIN_COLOUR: &str = "#00796b";

/// One colour per segment, cycled.
const SEGMENT_COLOURS: [&str; 6] = [
    "#1f5fbf", "#2a9d3a", "#8e44ad", "#d35400", "#008080", "#8b5a2b",
];

/// Largest distance of a drawn route line from the true route, in millimetres of sheet: below
/// what a 600 dpi printer resolves (0.042 mm).
const ROUTE_TOLERANCE_MM: f64 = 0.04;

/// Escape text for XML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The SVG writer: a string, the font family, its metrics, and the labels placed so far.
struct Pen {
    out: String,
    family: String,
    metrics: Metrics,
    placer: Placer,
}

impl Pen {
    fn line(&mut self, a: DVec2, b: DVec2, stroke: &str, width_mm: f64, extra: &str) {
        let _ = writeln!(
            self.out,
            r#"<line x1="{:.3}" y1="{:.3}" x2="{:.3}" y2="{:.3}" stroke="{stroke}" stroke-width="{width_mm}" {extra}/>"#,
            a.x, a.y, b.x, b.y
        );
    }

    /// Write `text` at `at` and take its box, wherever it falls.
    fn put(&mut self, at: DVec2, size_mm: f64, anchor: Anchor, text: &str, extra: &str) {
        let b = self.metrics.text_box(at, size_mm, anchor, text);
        self.placer.take(b);
        let _ = writeln!(
            self.out,
            r#"<text x="{:.3}" y="{:.3}" font-family="{}" font-size="{size_mm:.3}" text-anchor="{}" {extra}>{}</text>"#,
            at.x,
            at.y,
            self.family,
            anchor.svg(),
            esc(text)
        );
    }

    /// Write `text` at the first of `candidates` where it lies inside `region` and clear of
    /// every label placed; `false` (and nothing written) when none is.
    fn place(
        &mut self,
        region: &TextBox,
        candidates: &[(DVec2, Anchor)],
        size_mm: f64,
        text: &str,
        extra: &str,
    ) -> bool {
        for &(at, anchor) in candidates {
            let b = self.metrics.text_box(at, size_mm, anchor, text);
            if self.placer.fits(region, &b) {
                self.put(at, size_mm, anchor, text, extra);
                return true;
            }
        }
        false
    }

    /// Write `text` from `at` so that it ends before `right_mm`: at `size_mm` if it fits,
    /// else smaller down to 70 %, else cut with an ellipsis.
    fn fit(&mut self, at: DVec2, size_mm: f64, right_mm: f64, text: &str, extra: &str) {
        let room = right_mm - at.x;
        let w = self.metrics.width_mm(text, size_mm);
        if w <= room {
            return self.put(at, size_mm, Anchor::Start, text, extra);
        }
        let smaller = size_mm * room / w;
        if smaller >= 0.7 * size_mm {
            return self.put(at, smaller, Anchor::Start, text, extra);
        }
        let size = 0.7 * size_mm;
        let mut cut: Vec<char> = text.chars().collect();
        while !cut.is_empty() {
            cut.pop();
            let shown: String = cut.iter().collect::<String>() + "…";
            if self.metrics.width_mm(&shown, size) <= room {
                return self.put(at, size, Anchor::Start, &shown, extra);
            }
        }
    }

    fn polyline(&mut self, pts: &[DVec2], stroke: &str, width_mm: f64, extra: &str) {
        let _ = write!(
            self.out,
            r#"<polyline fill="none" stroke="{stroke}" stroke-width="{width_mm}" stroke-linejoin="round" {extra} points=""#
        );
        for p in pts {
            let _ = write!(self.out, "{:.3},{:.3} ", p.x, p.y);
        }
        self.out.push_str("\"/>\n");
    }

    fn polygon(&mut self, pts: &[DVec2], fill: &str, stroke: &str, width_mm: f64) {
        let _ = write!(
            self.out,
            r#"<polygon fill="{fill}" stroke="{stroke}" stroke-width="{width_mm}" points=""#
        );
        for p in pts {
            let _ = write!(self.out, "{:.3},{:.3} ", p.x, p.y);
        }
        self.out.push_str("\"/>\n");
    }

    fn rect(&mut self, lo: DVec2, hi: DVec2, fill: &str, stroke: &str, width_mm: f64, extra: &str) {
        let _ = writeln!(
            self.out,
            r#"<rect x="{:.3}" y="{:.3}" width="{:.3}" height="{:.3}" fill="{fill}" stroke="{stroke}" stroke-width="{width_mm}" {extra}/>"#,
            lo.x,
            lo.y,
            hi.x - lo.x,
            hi.y - lo.y
        );
    }

    fn disc(&mut self, c: DVec2, r: f64, fill: &str) {
        let _ = writeln!(
            self.out,
            r#"<circle cx="{:.3}" cy="{:.3}" r="{r}" fill="{fill}"/>"#,
            c.x, c.y
        );
    }

    fn ring(&mut self, c: DVec2, r: f64, stroke: &str, width_mm: f64) {
        let _ = writeln!(
            self.out,
            r#"<circle cx="{:.3}" cy="{:.3}" r="{r}" fill="none" stroke="{stroke}" stroke-width="{width_mm}"/>"#,
            c.x, c.y
        );
    }

    fn arrow(&mut self, from: DVec2, to: DVec2, colour: &str, width_mm: f64, head_mm: f64) {
        self.line(from, to, colour, width_mm, "");
        let d = (to - from).normalize_or_zero();
        let n = d.perp();
        let back = to - d * head_mm;
        self.polygon(
            &[to, back + n * 0.4 * head_mm, back - n * 0.4 * head_mm],
            colour,
            colour,
            0.05,
        );
    }
}

/// Positions around a point `p` at `r_mm`, right first, for a label that may go to any side.
fn around(p: DVec2, r_mm: f64, size_mm: f64) -> Vec<(DVec2, Anchor)> {
    let up = 0.3 * size_mm;
    let mut out = Vec::new();
    for k in [1.0, 2.0, 3.5] {
        let r = r_mm * k;
        out.extend([
            (p + DVec2::new(r, 0.8 * r + up), Anchor::Start),
            (p + DVec2::new(r, -0.5 * r), Anchor::Start),
            (p + DVec2::new(-r, 0.8 * r + up), Anchor::End),
            (p + DVec2::new(-r, -0.5 * r), Anchor::End),
            (p + DVec2::new(0.0, r + size_mm), Anchor::Middle),
            (p + DVec2::new(0.0, -r), Anchor::Middle),
            (p + DVec2::new(r, up), Anchor::Start),
            (p + DVec2::new(-r, up), Anchor::End),
        ]);
    }
    out
}

/// A grid label step (1, 2, 5, 10, … m) whose labels are at least `min_mm` apart.
fn label_step_m(mm_per_m: f64, min_mm: f64) -> f64 {
    let mut decade = 1.0;
    loop {
        for m in [1.0, 2.0, 5.0] {
            if m * decade * mm_per_m >= min_mm {
                return m * decade;
            }
        }
        decade *= 10.0;
    }
}

/// A number for the sheet: "−3.591" with a true minus sign.
fn num(v: f64, decimals: usize) -> String {
    let v = if v.abs() < 0.5 * 10f64.powi(-(decimals as i32)) {
        0.0
    } else {
        v
    };
    format!("{v:.decimals$}").replace('-', "−")
}

/// The whole sheet as an SVG document, labelled in `lang` with `font`.
pub fn sheet_svg(plan: &FloorPlan, lang: Lang, font: &Font) -> String {
    sheet_svg_on(plan, None, lang, font)
}

/// The whole sheet as an SVG document, its duration and cue times on `clock` when given (a
/// tempo plan: t from the head's first step, with each cue's bar and a drum cue where each
/// section begins), else at the constant head speed.
pub fn sheet_svg_on(
    plan: &FloorPlan,
    clock: Option<&TempoClock>,
    lang: Lang,
    font: &Font,
) -> String {
    let mut s = Sheet::new(plan, lang, font);
    s.clock = clock;
    s.frame();
    s.grid();
    s.hall();
    s.footprint();
    s.leads();
    s.route();
    let station_labels = s.station_ticks();
    let head = s.dragon();
    let hazard_labels = s.hazards();
    s.venue_gap();
    let (centres, joins) = s.centres_and_joins();
    s.labels(&joins, &centres, &hazard_labels, head, station_labels);
    let mut y = s.title_block();
    y = s.banner(y);
    y = s.scale_bar(y);
    y = s.legend(y, &centres);
    s.cue_sheet(y);
    s.pen.out.push_str("</svg>\n");
    s.pen.out
}

/// The panel's line spacing, in sheet millimetres.
const PANEL_ROW_MM: f64 = 4.0;

/// A station tick that is labelled: where (sheet mm), the tick's normal, and its station.
type StationLabel = (DVec2, DVec2, f64);

/// The head's arrow at the start: where it ends (sheet mm) and the way it points.
#[derive(Clone, Copy)]
struct HeadArrow {
    tip: DVec2,
    dir: DVec2,
}

/// A distinct centre of the route (ground m) and the segments (from 1) that turn about it.
type Centre = (DVec2, Vec<usize>);

/// One sheet being drawn, a method for each of its parts in drawing order: the writer, the
/// plan it draws, the labels' language, the regions labels go in, and how the dragon at its
/// start is drawn (the drawing and the legend both say).
struct Sheet<'a> {
    pen: Pen,
    plan: &'a FloorPlan,
    lang: Lang,
    regions: Regions,
    drawn: DragonDrawing,
    clock: Option<&'a TempoClock>,
    /// The hall's labels, for [`Self::labels`]: where they may go, their size, text and
    /// attributes.
    venue_labels: Vec<VenueLabel>,
}

/// A label of the hall waiting for its place: candidate spots, size, text, attributes.
type VenueLabel = (Vec<(DVec2, Anchor)>, f64, String, String);

impl<'a> Sheet<'a> {
    fn new(plan: &'a FloorPlan, lang: Lang, font: &Font) -> Self {
        Self {
            pen: Pen {
                out: String::with_capacity(1 << 20),
                family: esc(&font.family),
                metrics: Metrics::new(font.data),
                placer: Placer::default(),
            },
            plan,
            lang,
            regions: Regions::of(plan),
            drawn: dragon_drawing(plan),
            clock: None,
            venue_labels: Vec::new(),
        }
    }

    /// What a part of the drawing draws with: the plan, its map from ground metres to sheet
    /// millimetres, and the writer.
    fn tools(&mut self) -> (&'a FloorPlan, impl Fn(DVec2) -> DVec2 + use<'a>, &mut Pen) {
        let plan = self.plan;
        (plan, move |p| plan.map.to_sheet_mm(p), &mut self.pen)
    }

    /// Of an English and a Chinese label, the one in the sheet's language.
    fn picker(&self) -> impl Fn(&'static str, &'static str) -> &'static str + use<> {
        let lang = self.lang;
        move |en, zh| lang.pick(en, zh)
    }

    /// The route from `a` to `b` (m along it) as sheet points, within [`ROUTE_TOLERANCE_MM`].
    fn sample(&self, a: f64, b: f64) -> Vec<DVec2> {
        let map = &self.plan.map;
        let flatness = Flatness::for_scale(map.mm_per_m, ROUTE_TOLERANCE_MM, 0.0);
        self.plan
            .route
            .polyline(a, b, &flatness)
            .into_iter()
            .map(|p| map.to_sheet_mm(p))
            .collect()
    }

    /// The document's head, the paper, its border and the drawing's clip.
    fn frame(&mut self) {
        let (w_mm, h_mm) = self.plan.options.paper.size_mm();
        let drawing = self.regions.drawing;
        let s = &mut self.pen;

        let _ = writeln!(
            s.out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w_mm}mm" height="{h_mm}mm" viewBox="0 0 {w_mm} {h_mm}">"#
        );
        s.rect(
            DVec2::ZERO,
            DVec2::new(w_mm, h_mm),
            "#ffffff",
            "none",
            0.0,
            "",
        );
        s.rect(
            DVec2::splat(MARGIN_MM * 0.5),
            DVec2::new(w_mm - MARGIN_MM * 0.5, h_mm - MARGIN_MM * 0.5),
            "none",
            "#000000",
            0.35,
            "",
        );
        let _ = writeln!(
            s.out,
            r#"<clipPath id="drawing"><rect x="{:.3}" y="{:.3}" width="{:.3}" height="{:.3}"/></clipPath>"#,
            drawing.lo.x,
            drawing.lo.y,
            drawing.hi.x - drawing.lo.x,
            drawing.hi.y - drawing.lo.y
        );
    }

    /// Grid, every metre; every fifth line darker; axes through the origin.
    fn grid(&mut self) {
        let pick = self.picker();
        let (plan, to, s) = self.tools();
        let map = &plan.map;
        let [gx0, gy0, gx1, gy1] = map.grid_m;
        let (ix0, ix1, iy0, iy1) = (gx0 as i64, gx1 as i64, gy0 as i64, gy1 as i64);
        for x in ix0..=ix1 {
            let (a, b) = (to(DVec2::new(x as f64, gy0)), to(DVec2::new(x as f64, gy1)));
            let (c, wd) = if x % 5 == 0 {
                ("#b0b0b0", 0.15)
            } else {
                ("#dcdcdc", 0.08)
            };
            s.line(a, b, c, wd, "");
        }
        for y in iy0..=iy1 {
            let (a, b) = (to(DVec2::new(gx0, y as f64)), to(DVec2::new(gx1, y as f64)));
            let (c, wd) = if y % 5 == 0 {
                ("#b0b0b0", 0.15)
            } else {
                ("#dcdcdc", 0.08)
            };
            s.line(a, b, c, wd, "");
        }
        let step = label_step_m(map.mm_per_m, 8.0);
        let bottom = to(DVec2::new(gx0, gy0)).y;
        let left = to(DVec2::new(gx0, gy0)).x;
        let mut x = (gx0 / step).ceil() * step;
        while x <= gx1 + 1e-9 {
            let p = to(DVec2::new(x, gy0));
            s.line(p, p + DVec2::new(0.0, 1.2), "#000000", 0.15, "");
            s.put(
                p + DVec2::new(0.0, 4.0),
                2.4,
                Anchor::Middle,
                &num(x, 0),
                "",
            );
            x += step;
        }
        let mut y = (gy0 / step).ceil() * step;
        while y <= gy1 + 1e-9 {
            let p = to(DVec2::new(gx0, y));
            s.line(p, p - DVec2::new(1.2, 0.0), "#000000", 0.15, "");
            s.put(p + DVec2::new(-1.8, 0.85), 2.4, Anchor::End, &num(y, 0), "");
            y += step;
        }
        let grid_right = to(DVec2::new(gx1, gy0)).x;
        s.put(
            DVec2::new(grid_right, bottom + 7.5),
            2.6,
            Anchor::End,
            pick("x (m) →", "x（米）→"),
            "",
        );
        s.put(
            DVec2::new(left - 1.5, to(DVec2::new(gx0, gy1)).y - 2.8),
            2.6,
            Anchor::End,
            pick("y (m) ↑", "y（米）↑"),
            "",
        );
        s.rect(
            to(DVec2::new(gx0, gy1)),
            to(DVec2::new(gx1, gy0)),
            "none",
            "#606060",
            0.2,
            "",
        );
        if gx0 <= 0.0 && 0.0 <= gx1 && gy0 <= 0.0 && 0.0 <= gy1 {
            let o = to(DVec2::ZERO);
            s.arrow(
                to(DVec2::new(gx0, 0.0)),
                to(DVec2::new(gx1, 0.0)),
                "#404040",
                0.25,
                2.5,
            );
            s.arrow(
                to(DVec2::new(0.0, gy0)),
                to(DVec2::new(0.0, gy1)),
                "#404040",
                0.25,
                2.5,
            );
            s.put(
                to(DVec2::new(gx1, 0.0)) + DVec2::new(-1.0, -1.6),
                3.0,
                Anchor::End,
                "x",
                "font-style=\"italic\"",
            );
            s.put(
                to(DVec2::new(0.0, gy1)) + DVec2::new(1.6, 3.0),
                3.0,
                Anchor::Start,
                "y",
                "font-style=\"italic\"",
            );
            // At the grid's corner (a hall's origin) the axes' own "0" labels mark it.
            if !(gx0 == 0.0 && gy0 == 0.0) {
                s.put(o + DVec2::new(-1.0, 3.2), 2.6, Anchor::End, "O", "");
            }
        }
    }

    /// The hall of a `[venue]`: the obstacles, the four walls (broken by the door where it
    /// is) and the door; nothing without a venue.
    fn hall(&mut self) {
        let pick = self.picker();
        let (plan, to, s) = self.tools();
        let Some(mark) = &plan.venue else {
            return;
        };
        let v = &mark.venue;
        let mut labels: Vec<VenueLabel> = Vec::new();
        let grey = r##"fill="#404040""##.to_string();
        for (k, o) in v.obstacles.iter().enumerate() {
            let n = k + 1;
            let (centre, r_mm) = match *o {
                Obstacle::Circle { centre_m, radius_m } => {
                    let c = to(centre_m);
                    let r = radius_m * plan.map.mm_per_m;
                    let _ = writeln!(
                        s.out,
                        r#"<circle id="obstacle-{n}" class="venue-obstacle" cx="{:.3}" cy="{:.3}" r="{r:.3}" fill="{OBSTACLE_FILL}" fill-opacity="0.6" stroke="{WALL_COLOUR}" stroke-width="0.25"/>"#,
                        c.x, c.y
                    );
                    (c, r)
                }
                Obstacle::Rect {
                    corner_m,
                    width_m,
                    depth_m,
                } => {
                    let (a, b) = (
                        to(corner_m + DVec2::new(0.0, depth_m)),
                        to(corner_m + DVec2::new(width_m, 0.0)),
                    );
                    s.rect(
                        a,
                        b,
                        OBSTACLE_FILL,
                        WALL_COLOUR,
                        0.25,
                        &format!(r#"id="obstacle-{n}" class="venue-obstacle" fill-opacity="0.6""#),
                    );
                    (0.5 * (a + b), 0.5 * (b.x - a.x).min(b.y - a.y))
                }
            };
            let mut spots = vec![(centre + DVec2::new(0.0, 0.8), Anchor::Middle)];
            spots.extend(around(centre, r_mm.max(1.0) + 0.8, 2.2));
            labels.push((spots, 2.2, format!("obstacle[{n}]"), grey.clone()));
        }
        let (w, d) = (v.width_m, v.depth_m);
        let door = v
            .entrance
            .and_then(|e| Wall::at(e.centre_m, w, d).map(|wall| (wall, e.centre_m, e.width_m)));
        for wall in Wall::ALL {
            let (a, b) = match wall {
                Wall::West => (DVec2::ZERO, DVec2::new(0.0, d)),
                Wall::East => (DVec2::new(w, 0.0), DVec2::new(w, d)),
                Wall::South => (DVec2::ZERO, DVec2::new(w, 0.0)),
                Wall::North => (DVec2::new(0.0, d), DVec2::new(w, d)),
            };
            let _ = writeln!(s.out, r#"<g id="wall-{}" class="venue-wall">"#, wall.name());
            match door.filter(|(on, _, _)| *on == wall) {
                Some((_, c, width)) => {
                    let along = (b - a).normalize();
                    let half = along * (0.5 * width);
                    s.line(to(a), to(c - half), WALL_COLOUR, 0.7, "");
                    s.line(to(c + half), to(b), WALL_COLOUR, 0.7, "");
                }
                None => s.line(to(a), to(b), WALL_COLOUR, 0.7, ""),
            }
            s.out.push_str("</g>\n");
        }
        if let Some((wall, c, width)) = door {
            let along = match wall {
                Wall::South | Wall::North => DVec2::X,
                Wall::West | Wall::East => DVec2::Y,
            };
            let half = along * (0.5 * width);
            s.line(
                to(c - half),
                to(c + half),
                DOOR_COLOUR,
                0.7,
                r#"id="entrance" class="venue-entrance" stroke-dasharray="1.2 0.6""#,
            );
            let p = to(c);
            // Outside the hall first, then along the wall.
            let out = match wall {
                Wall::South => DVec2::new(0.0, 3.2),
                Wall::North => DVec2::new(0.0, -1.6),
                Wall::West => DVec2::new(-1.6, 0.8),
                Wall::East => DVec2::new(1.6, 0.8),
            };
            let anchor = match wall {
                Wall::West => Anchor::End,
                Wall::East => Anchor::Start,
                _ => Anchor::Middle,
            };
            let mut spots = vec![(p + out, anchor), (p - out, anchor)];
            spots.extend(around(p, 2.0, 2.2));
            labels.push((
                spots,
                2.2,
                pick("entrance", "入口").to_string(),
                format!(r#"fill="{DOOR_COLOUR}""#),
            ));
        }
        self.venue_labels.extend(labels);
    }

    /// The venue check's least gap: the bench that comes nearest at that moment (dashed),
    /// its corner ringed, and the gap to the wall or obstacle, with its label for
    /// [`Self::labels`]; where that corner lies beyond the grid (on the run-up or the
    /// run-out), an arrow at the grid's edge points to it and the label says so.
    fn venue_gap(&mut self) {
        let lang = self.lang;
        let (plan, to, s) = self.tools();
        let Some(mark) = &plan.venue else {
            return;
        };
        let colour = if mark.fits {
            MARGIN_COLOUR
        } else {
            WARNING_COLOUR
        };
        s.out.push_str(
            "<g id=\"venue-margin\" class=\"venue-margin\" clip-path=\"url(#drawing)\">\n",
        );
        let corners: Vec<DVec2> = mark.outline.corners().iter().map(|&c| to(c)).collect();
        let _ = write!(
            s.out,
            r#"<polygon fill="none" stroke="{colour}" stroke-width="0.2" stroke-dasharray="0.8 0.4" points=""#
        );
        for p in &corners {
            let _ = write!(s.out, "{:.3},{:.3} ", p.x, p.y);
        }
        s.out.push_str("\"/>\n");
        let (a, b) = (to(mark.gap_m.0), to(mark.gap_m.1));
        s.line(a, b, colour, 0.35, "");
        s.ring(to(mark.corner_m), 1.2, colour, 0.35);
        s.disc(b, 0.5, colour);
        s.out.push_str("</g>\n");
        let mut text = venue_margin_text(mark, lang);
        let corner = to(mark.corner_m);
        // The grid's box on the sheet; a worst point beyond it (on a run-up or run-out the
        // plan does not draw) gets an arrow at the grid's edge pointing to it.
        let [gx0, gy0, gx1, gy1] = plan.map.grid_m;
        let (lo, hi) = (to(DVec2::new(gx0, gy1)), to(DVec2::new(gx1, gy0)));
        let inside = corner.clamp(lo + DVec2::splat(3.0), hi - DVec2::splat(3.0));
        let mut spots = Vec::new();
        if corner.distance(inside) > 3.0 {
            let d = (corner - inside).normalize();
            let tail = inside - d * 8.0;
            s.arrow(tail, inside, colour, 0.45, 2.4);
            text.push_str(lang.pick(" (beyond the plan)", "（在图外）"));
            spots.extend(around(tail, 2.0, 2.4));
        }
        let mid = 0.5 * (a + b);
        spots.extend(around(mid, 2.0, 2.4));
        spots.extend(around(corner, 3.0, 2.4));
        self.venue_labels.push((
            spots,
            2.4,
            text,
            format!(r#"fill="{colour}" font-weight="bold""#),
        ));
    }

    /// The footprint the plan counts, and the plaza with the clearance.
    fn footprint(&mut self) {
        let (plan, to, s) = self.tools();
        let f = plan.footprint;
        let c = plan.cleared();
        s.rect(
            to(DVec2::new(c.min_x_m, c.max_y_m)),
            to(DVec2::new(c.max_x_m, c.min_y_m)),
            "none",
            "#c0392b",
            0.35,
            r#"stroke-dasharray="3 1.5""#,
        );
        s.rect(
            to(DVec2::new(f.min_x_m, f.max_y_m)),
            to(DVec2::new(f.max_x_m, f.min_y_m)),
            "#f39c12",
            "#e67e22",
            0.25,
            r#"fill-opacity="0.06" stroke-dasharray="1.5 1""#,
        );
    }

    /// The run-up the dragon lines up on and the run-out it walks off on, clipped to the
    /// drawing: neither is staked nor counted.
    fn leads(&mut self) {
        let plan = self.plan;
        let leads: Vec<_> = [plan.lead_in_m, plan.lead_out_m]
            .into_iter()
            .filter(|(la, lb)| lb > la)
            .map(|(la, lb)| self.sample(la, lb))
            .collect();
        let s = &mut self.pen;
        s.out.push_str("<g clip-path=\"url(#drawing)\">\n");
        for lines in &leads {
            s.polyline(lines, LEAD_COLOUR, 0.3, r#"stroke-dasharray="1 0.8""#);
        }
        s.out.push_str("</g>\n");
    }

    /// The route, each segment in its colour.
    fn route(&mut self) {
        let route = &self.plan.route;
        for k in 0..route.segments().len() {
            let colour = SEGMENT_COLOURS[k % SEGMENT_COLOURS.len()];
            let points = self.sample(route.segment_start_m(k), route.segment_end_m(k));
            self.pen.polyline(&points, colour, 0.45, "");
        }
    }

    /// Station ticks; their labels come last, where they fit ([`Self::labels`]).
    fn station_ticks(&mut self) -> Vec<StationLabel> {
        let (plan, to, s) = self.tools();
        let map = &plan.map;
        let every = plan.options.label_every;
        let mut station_labels = Vec::new();
        let stations = plan.stakes.iter().filter(|s| s.kind == StakeKind::Station);
        for (index, st) in stations.enumerate() {
            let labelled = index.is_multiple_of(every);
            let p = to(st.position_m);
            let h = st.heading_deg.to_radians();
            let n = map.dir(DVec2::new(-h.sin(), h.cos()));
            let half = if labelled { 1.3 } else { 0.7 };
            let colour = SEGMENT_COLOURS[st.at.segment % SEGMENT_COLOURS.len()];
            s.line(p - n * half, p + n * half, colour, 0.2, "");
            if labelled {
                station_labels.push((p, n, st.station_m));
            }
        }
        station_labels
    }

    /// The dragon at the start: every bench to scale, or, where that would be a hairline,
    /// the chain of its handles at a visible width; the head in red, and the way it goes.
    fn dragon(&mut self) -> HeadArrow {
        let drawn = self.drawn;
        let (plan, to, s) = self.tools();
        let map = &plan.map;
        let d = &plan.dragon;
        s.out.push_str("<g clip-path=\"url(#drawing)\">\n");
        match drawn {
            DragonDrawing::ToScale => {
                for bench in (0..d.benches()).rev() {
                    let outline = plan.start.outline(d, bench);
                    let corners: Vec<DVec2> = outline.corners().iter().map(|&c| to(c)).collect();
                    if bench == 0 {
                        s.polygon(&corners, "#e02020", "#7a0000", 0.12);
                    } else {
                        s.polygon(&corners, "#f2d9a0", "#8a6a2a", 0.08);
                    }
                }
            }
            DragonDrawing::Widened { width_mm, .. } => {
                let handles: Vec<DVec2> = plan
                    .start
                    .handles()
                    .iter()
                    .map(|h| to(h.position))
                    .collect();
                let round = r#"stroke-linecap="round""#;
                s.polyline(&handles[1..], "#b08a3a", width_mm, round);
                s.polyline(&handles[..2], "#e02020", width_mm, round);
            }
        }
        s.out.push_str("</g>\n");
        let head = &plan.start.handles()[0];
        let a = to(head.position);
        let dir = map.dir(head.tangent);
        let len = (3.0 * map.mm_per_m).max(8.0);
        s.arrow(a, a + dir * len, "#e02020", 0.45, 2.4);
        HeadArrow {
            tip: a + dir * len,
            dir,
        }
    }

    /// Where the dragon touches itself or its chain cannot follow: the stakes ringed, and
    /// their labels (sheet mm) for [`Self::labels`].
    fn hazards(&mut self) -> Vec<(DVec2, String)> {
        let pick = self.picker();
        let (plan, to, s) = self.tools();
        let ring_at = |station_m: f64| -> DVec2 {
            let near = plan.stakes.iter().min_by(|a, b| {
                (a.station_m - station_m)
                    .abs()
                    .total_cmp(&(b.station_m - station_m).abs())
            });
            near.map_or(DVec2::ZERO, |st| to(st.position_m))
        };
        let mut hazard_labels = Vec::new();
        for (k, m) in plan.contacts.iter().enumerate() {
            let (pa, pb) = (ring_at(m.stations_m.0), ring_at(m.stations_m.1));
            s.line(pa, pb, WARNING_COLOUR, 0.3, r#"stroke-dasharray="0.8 0.5""#);
            for p in [pa, pb] {
                s.ring(p, 1.8, WARNING_COLOUR, 0.45);
            }
            hazard_labels.push((pa, format!("X{}", k + 1)));
            hazard_labels.push((pb, format!("X{}", k + 1)));
        }
        for m in &plan.jumps {
            let p = ring_at(m.station_m);
            s.ring(p, 1.8, WARNING_COLOUR, 0.45);
            s.ring(p, 2.6, WARNING_COLOUR, 0.3);
            hazard_labels.push((p, pick("jump", "跳跃").to_string()));
        }
        hazard_labels
    }

    /// Centres (one marker per distinct centre) and joins (ground m, and their numbers), on
    /// top.
    fn centres_and_joins(&mut self) -> (Vec<Centre>, Vec<(DVec2, usize)>) {
        let (plan, to, s) = self.tools();
        let route = &plan.route;
        let mut centres: Vec<Centre> = Vec::new();
        for (k, seg) in route.segments().iter().enumerate() {
            if let Some(c) = seg.centre() {
                match centres.iter_mut().find(|(p, _)| p.distance(c) < 1e-9) {
                    Some((_, ks)) => ks.push(k + 1),
                    None => centres.push((c, vec![k + 1])),
                }
            }
        }
        for (c, _) in &centres {
            let p = to(*c);
            s.line(
                p - DVec2::new(2.0, 0.0),
                p + DVec2::new(2.0, 0.0),
                "#000000",
                0.12,
                "",
            );
            s.line(
                p - DVec2::new(0.0, 2.0),
                p + DVec2::new(0.0, 2.0),
                "#000000",
                0.12,
                "",
            );
            s.disc(p, MARKER_RADIUS_MM, CENTRE_COLOUR);
        }
        let joins: Vec<(DVec2, usize)> = plan
            .stakes
            .iter()
            .filter_map(|st| match st.kind {
                StakeKind::Join(j) => Some((st.position_m, j)),
                StakeKind::Station => None,
            })
            .collect();
        for &(p, _) in &joins {
            s.disc(to(p), MARKER_RADIUS_MM, JOIN_COLOUR);
        }
        (centres, joins)
    }

    /// Labels, most important first, each where it fits.
    fn labels(
        &mut self,
        joins: &[(DVec2, usize)],
        centres: &[Centre],
        hazard_labels: &[(DVec2, String)],
        head: HeadArrow,
        station_labels: Vec<StationLabel>,
    ) {
        let (lang, pick) = (self.lang, self.picker());
        let drawing = self.regions.drawing;
        let venue_labels = std::mem::take(&mut self.venue_labels);
        let (plan, to, s) = self.tools();
        let (f, c) = (plan.footprint, plan.cleared());
        for &(p, j) in joins {
            let text = format!("J{j} ({}, {})", num(p.x, 3), num(p.y, 3));
            s.place(
                &drawing,
                &around(to(p), 1.6, 2.1),
                2.1,
                &text,
                r##"fill="#900090""##,
            );
        }
        for (i, (c, _)) in centres.iter().enumerate() {
            s.place(
                &drawing,
                &around(to(*c), 1.4, 2.3),
                2.3,
                &format!("C{}", i + 1),
                r##"fill="#005a90" font-weight="bold""##,
            );
        }
        for (p, text) in hazard_labels {
            s.place(
                &drawing,
                &around(*p, 2.2, 2.6),
                2.6,
                text,
                &format!(r#"fill="{WARNING_COLOUR}" font-weight="bold""#),
            );
        }
        // The least gap's label first: it is the venue's answer.
        for (spots, size, text, extra) in venue_labels.iter().rev() {
            s.place(&drawing, spots, *size, text, extra);
        }
        let (tip, dir) = (head.tip, head.dir);
        let mut head_spots = vec![(tip + dir.perp() * -3.0, Anchor::Middle)];
        head_spots.extend(around(tip, 2.0, 2.4));
        s.place(
            &drawing,
            &head_spots,
            2.4,
            pick("head, direction of travel", "龙头，前进方向"),
            r##"fill="#e02020""##,
        );
        let (fw, fh) = f.size_m();
        let (cw, ch) = c.size_m();
        let corner = |x: f64, y: f64| to(DVec2::new(x, y));
        let spots = [
            (
                corner(c.min_x_m, c.max_y_m) + DVec2::new(1.5, 3.5),
                Anchor::Start,
            ),
            (
                corner(c.max_x_m, c.max_y_m) + DVec2::new(-1.5, 3.5),
                Anchor::End,
            ),
            (
                corner(c.min_x_m, c.min_y_m) + DVec2::new(1.5, -1.5),
                Anchor::Start,
            ),
            (
                corner(c.max_x_m, c.min_y_m) + DVec2::new(-1.5, -1.5),
                Anchor::End,
            ),
            (
                corner(c.min_x_m, c.max_y_m) + DVec2::new(0.0, -1.2),
                Anchor::Start,
            ),
        ];
        let long = match lang {
            Lang::Zh => format!(
                "路线占地 {} × {} 米；含 {} 米余量 {} × {} 米",
                num(fw, 2),
                num(fh, 2),
                num(plan.options.clearance_m, 2),
                num(cw, 2),
                num(ch, 2)
            ),
            Lang::En => format!(
                "footprint on the route {} m × {} m; with {} m clearance {} m × {} m",
                num(fw, 2),
                num(fh, 2),
                num(plan.options.clearance_m, 2),
                num(cw, 2),
                num(ch, 2)
            ),
        };
        let short = match lang {
            Lang::Zh => format!("占地 {} × {} 米", num(fw, 2), num(fh, 2)),
            Lang::En => format!("footprint {} m × {} m", num(fw, 2), num(fh, 2)),
        };
        let footprint_colour = r##"fill="#c0392b""##;
        if !s.place(&drawing, &spots, 2.6, &long, footprint_colour) {
            s.place(&drawing, &spots, 2.2, &short, footprint_colour);
        }
        let decimals = if plan.options.station_m.fract() == 0.0 {
            0
        } else {
            1
        };
        for (p, n, station_m) in station_labels {
            let text = num(station_m, decimals);
            let spots: Vec<(DVec2, Anchor)> = [2.6, -2.6, 3.8, -3.8]
                .iter()
                .map(|&k| (p + n * k + DVec2::new(0.0, 0.7), Anchor::Middle))
                .collect();
            s.place(&drawing, &spots, 1.9, &text, "");
        }
    }

    /// The panel's left and right edges and its foot, in sheet mm.
    fn panel_edges(&self) -> (f64, f64, f64) {
        let panel = self.regions.panel;
        (panel.lo.x, panel.hi.x, panel.hi.y - 1.0)
    }

    /// The title block at the panel's top: the route's name, the dragon, the speed and the
    /// scale; where the next part starts.
    fn title_block(&mut self) -> f64 {
        let (x0, right, _) = self.panel_edges();
        let mut y = MARGIN_MM + 4.0;
        let row = PANEL_ROW_MM;
        let plan = self.plan;
        let d = &plan.dragon;
        let map = &plan.map;
        let (lang, pick) = (self.lang, self.picker());
        let s = &mut self.pen;
        s.fit(
            DVec2::new(x0, y),
            4.2,
            right,
            &format!(
                "{}{}",
                pick("Floor plan: ", "场地图："),
                plan.options.route_name
            ),
            r#"font-weight="bold""#,
        );
        y += 6.5;
        let benches = d.benches();
        let (head, body, width) = (
            num(d.head_length_m(), 2),
            num(d.body_length_m(), 2),
            num(d.width_m(), 2),
        );
        let (speed, length, duration) = (
            num(plan.head_speed_m_s, 3),
            num(plan.route.length_m(), 3),
            num(plan.duration_s(), 1),
        );
        let (scale, paper, mm) = (
            plan.scale_text(),
            plan.options.paper.name(),
            num(map.mm_per_m, 2),
        );
        let (station, every, date) = (
            num(plan.options.station_m, 2),
            plan.options.label_every,
            &plan.options.generated,
        );
        let tempo = self.clock.map(|c| {
            let duration = num(c.plan.time_s, 1);
            let bpms: Vec<f64> = c.drums.iter().map(|d| d.bpm).collect();
            let (lo, hi) = bpms
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                });
            let n = c.sections.len();
            match (lang, n) {
                (Lang::En, 0) => format!(
                    "Duration {duration} s at the tempo plan; route length {length} m"
                ),
                (Lang::En, _) => format!(
                    "Duration {duration} s at the tempo plan ({n} sections, {}–{} BPM); route length {length} m",
                    num(lo, 0),
                    num(hi, 0)
                ),
                (Lang::Zh, 0) => format!("按节奏计划历时 {duration} 秒；路线全长 {length} 米"),
                (Lang::Zh, _) => format!(
                    "按节奏计划历时 {duration} 秒（{n} 段，每分钟 {}–{} 拍）；路线全长 {length} 米",
                    num(lo, 0),
                    num(hi, 0)
                ),
            }
        });
        let lines = match lang {
            Lang::Zh => [
                format!(
                    "板凳龙：{benches} 节（龙头 {head} 米，龙身与龙尾 {body} 米，宽 {width} 米）"
                ),
                tempo.clone().unwrap_or_else(|| {
                    format!("龙头速度 {speed} 米/秒；路线全长 {length} 米；历时 {duration} 秒")
                }),
                format!("比例 {scale}（{paper} 纸横向，1 米 = {mm} 毫米）；网格 1 米"),
                format!("桩点每 {station} 米，每 {every} 个标注；生成于 {date}"),
            ],
            Lang::En => [
                format!(
                    "Dragon: {benches} benches (head {head} m, body and tail {body} m, width {width} m)"
                ),
                tempo.clone().unwrap_or_else(|| {
                    format!(
                        "Head speed {speed} m/s; route length {length} m; duration {duration} s"
                    )
                }),
                format!("Scale {scale} on {paper} landscape (1 m = {mm} mm); grid 1 m"),
                format!("Stakes every {station} m, labelled every {every}; generated {date}"),
            ],
        };
        for l in &lines {
            s.fit(DVec2::new(x0, y), 2.6, right, l, "");
            y += row;
        }
        y
    }

    /// The banner: a contact, a chain jump or a hall the dragon does not fit is never left
    /// out of the sheet.
    fn banner(&mut self, mut y: f64) -> f64 {
        let (x0, right, _) = self.panel_edges();
        let plan = self.plan;
        let s = &mut self.pen;
        let mut lines = if plan.has_hazards() {
            banner_lines(plan, self.clock, self.lang)
        } else {
            Vec::new()
        };
        // The venue's lines, marked by the id prefix they are written with.
        let first_venue_line = lines.len();
        if let Some(mark) = plan.venue.as_ref().filter(|m| !m.fits) {
            lines.extend(venue_banner_lines(mark, self.clock, self.lang));
        }
        if !lines.is_empty() {
            let (size, step) = (2.4, 3.3);
            let top = y - 1.0;
            let height = 1.4 + step * lines.len() as f64;
            s.rect(
                DVec2::new(x0 - 1.0, top),
                DVec2::new(right, top + height),
                WARNING_COLOUR,
                "none",
                0.0,
                "",
            );
            y = top + 1.0 + 0.8 * size;
            for (i, l) in lines.iter().enumerate() {
                let bold = i == 0 || i == first_venue_line;
                let weight = if bold { r#" font-weight="bold""# } else { "" };
                let id = match i.checked_sub(first_venue_line) {
                    Some(0) => r#" id="venue-warning""#.to_string(),
                    Some(k) => format!(r#" id="venue-warning-{}""#, k + 1),
                    None => String::new(),
                };
                s.fit(
                    DVec2::new(x0, y),
                    size,
                    right - 1.0,
                    l,
                    &format!(r##"fill="#ffffff"{weight}{id}"##),
                );
                y += step;
            }
            y = top + height + 4.0;
        }
        y
    }

    /// Scale bar: whole metres, alternately filled, as long as fits in 70 mm.
    fn scale_bar(&mut self, mut y: f64) -> f64 {
        let (x0, _, _) = self.panel_edges();
        let plan = self.plan;
        let map = &plan.map;
        let s = &mut self.pen;
        // Scale bar: whole metres, alternately filled, as long as fits in 70 mm.
        y += 2.0;
        let unit = label_step_m(map.mm_per_m, 4.0);
        let count = ((70.0 / (unit * map.mm_per_m)).floor() as usize).clamp(1, 10);
        for i in 0..count {
            let a = DVec2::new(x0 + i as f64 * unit * map.mm_per_m, y);
            let b = a + DVec2::new(unit * map.mm_per_m, 2.0);
            let fill = if i % 2 == 0 { "#000000" } else { "#ffffff" };
            s.rect(a, b, fill, "#000000", 0.15, "");
        }
        for i in [0, count] {
            s.put(
                DVec2::new(x0 + i as f64 * unit * map.mm_per_m, y + 5.5),
                2.4,
                if i == 0 {
                    Anchor::Start
                } else {
                    Anchor::Middle
                },
                &format!("{} m", num(i as f64 * unit, 0)),
                "",
            );
        }
        s.put(
            DVec2::new(x0 + count as f64 * unit * map.mm_per_m + 6.0, y + 2.0),
            3.4,
            Anchor::Start,
            &plan.scale_text(),
            r#"font-weight="bold""#,
        );
        y += 10.0;
        y
    }

    /// Legend: segments, markers, the dragon at its start, and the notes on the run-up, the
    /// run-out and the footprint.
    fn legend(&mut self, mut y: f64, centres: &[Centre]) -> f64 {
        let (x0, right, bottom) = self.panel_edges();
        let plan = self.plan;
        let drawn = self.drawn;
        let row = PANEL_ROW_MM;
        let (lang, pick) = (self.lang, self.picker());
        let s = &mut self.pen;
        // Legend: segments.
        let legend_row = row * 0.85;
        s.fit(
            DVec2::new(x0, y),
            2.8,
            right,
            pick("Route segments", "路线分段"),
            r#"font-weight="bold""#,
        );
        y += row;
        let segments = plan.route.segments();
        for (k, seg) in segments.iter().enumerate() {
            if y > bottom {
                break;
            }
            let colour = SEGMENT_COLOURS[k % SEGMENT_COLOURS.len()];
            s.line(
                DVec2::new(x0, y - 0.8),
                DVec2::new(x0 + 6.0, y - 0.8),
                colour,
                0.8,
                "",
            );
            let a = seg.point(seg.start_param());
            s.fit(
                DVec2::new(x0 + 8.0, y),
                2.4,
                right,
                &format!(
                    "{} {}: {} m, J{} ({}, {}) → J{}",
                    k + 1,
                    seg.kind_name(),
                    num(seg.length_m(), 3),
                    k + 1,
                    num(a.x, 2),
                    num(a.y, 2),
                    k + 2
                ),
                "",
            );
            y += legend_row;
        }
        let legend = [
            (JOIN_COLOUR, pick("J: join (stake)", "J：分段点（立桩）")),
            (
                CENTRE_COLOUR,
                pick("centre of an arc or spiral", "圆弧或螺线的圆心"),
            ),
        ];
        for (colour, what) in legend {
            s.disc(DVec2::new(x0 + 3.0, y - 0.8), MARKER_RADIUS_MM, colour);
            s.fit(DVec2::new(x0 + 8.0, y), 2.4, right, what, "");
            y += legend_row;
        }
        for (i, (c, ks)) in centres.iter().enumerate() {
            if y > bottom {
                break;
            }
            let which: Vec<String> = ks.iter().map(|k| k.to_string()).collect();
            let kinds: Vec<&str> = ks.iter().map(|&k| segments[k - 1].kind_name()).collect();
            s.fit(
                DVec2::new(x0 + 8.0, y),
                2.4,
                right,
                &format!(
                    "C{}: {} {} ({}) at ({}, {})",
                    i + 1,
                    pick("centre of segment", "圆心，段"),
                    which.join(", "),
                    kinds.join(", "),
                    num(c.x, 3),
                    num(c.y, 3)
                ),
                "",
            );
            y += legend_row;
        }
        s.polygon(
            &[
                DVec2::new(x0 + 1.0, y - 1.6),
                DVec2::new(x0 + 5.0, y - 1.6),
                DVec2::new(x0 + 5.0, y),
                DVec2::new(x0 + 1.0, y),
            ],
            "#e02020",
            "#7a0000",
            0.12,
        );
        let dragon_note = match (drawn, lang) {
            (DragonDrawing::ToScale, Lang::En) => {
                "the dragon at the start, to scale (head red)".to_string()
            }
            (DragonDrawing::ToScale, Lang::Zh) => {
                "起始位置的整条龙，按比例（龙头红色）".to_string()
            }
            (
                DragonDrawing::Widened {
                    width_mm,
                    to_scale_mm,
                },
                Lang::En,
            ) => format!(
                "the dragon at the start, its handles joined, drawn {} mm wide (to scale {} mm)",
                num(width_mm, 1),
                num(to_scale_mm, 2)
            ),
            (
                DragonDrawing::Widened {
                    width_mm,
                    to_scale_mm,
                },
                Lang::Zh,
            ) => format!(
                "起始位置的整条龙，把手连线，画宽 {} 毫米（按比例应为 {} 毫米）",
                num(width_mm, 1),
                num(to_scale_mm, 2)
            ),
        };
        s.fit(DVec2::new(x0 + 8.0, y), 2.4, right, &dragon_note, "");
        y += legend_row;
        if let Some(mark) = &plan.venue {
            let v = &mark.venue;
            s.line(
                DVec2::new(x0, y - 0.8),
                DVec2::new(x0 + 6.0, y - 0.8),
                WALL_COLOUR,
                0.7,
                "",
            );
            let (w, d, c) = (num(v.width_m, 2), num(v.depth_m, 2), num(v.clearance_m, 2));
            let hall = match lang {
                Lang::En => format!(
                    "hall {w} m × {d} m, walls and obstacles (grey); door dashed green; clearance {c} m"
                ),
                Lang::Zh => {
                    format!("场地 {w} × {d} 米，墙与障碍物（灰）；入口绿色虚线；余量要求 {c} 米")
                }
            };
            s.fit(DVec2::new(x0 + 8.0, y), 2.4, right, &hall, "");
            y += legend_row;
            let colour = if mark.fits {
                MARGIN_COLOUR
            } else {
                WARNING_COLOUR
            };
            s.line(
                DVec2::new(x0, y - 0.8),
                DVec2::new(x0 + 6.0, y - 0.8),
                colour,
                0.35,
                "",
            );
            let t = num(self.clock.map_or(mark.time_s, |k| k.at(mark.time_s).0), 1);
            let text = match lang {
                Lang::En => format!(
                    "least gap: {} at t = {t} s (that bench dashed)",
                    venue_margin_text(mark, lang)
                ),
                Lang::Zh => format!(
                    "最小间距：{}，t = {t} 秒（该节虚线）",
                    venue_margin_text(mark, lang)
                ),
            };
            s.fit(DVec2::new(x0 + 8.0, y), 2.4, right, &text, "");
            y += legend_row;
        }
        s.line(
            DVec2::new(x0, y - 0.8),
            DVec2::new(x0 + 6.0, y - 0.8),
            LEAD_COLOUR,
            0.3,
            r#"stroke-dasharray="1 0.8""#,
        );
        let (run_up, run_out) = plan.lead_lengths_m();
        let (run_up, run_out) = (num(run_up, 1), num(run_out, 1));
        let last = segments.len() + 1;
        let notes = match lang {
            Lang::En => [
                format!("run-up: the dragon lines up {run_up} m behind J1;"),
                format!("run-out: the head walks {run_out} m past J{last}; neither is staked"),
                "The footprint counts each bench while it is on the marked route".to_string(),
            ],
            Lang::Zh => [
                format!("起步段：龙在 J1 之后排开 {run_up} 米；"),
                format!("收尾段：龙头走过 J{last} 之后 {run_out} 米；两段均不立桩"),
                "占地只计算每节板凳位于所标路线上的时刻".to_string(),
            ],
        };
        for (i, note) in notes.iter().enumerate() {
            let at = if i == 2 { x0 } else { x0 + 8.0 };
            s.fit(DVec2::new(at, y), 2.4, right, note, "");
            y += legend_row;
        }
        y += row - legend_row;
        y
    }

    /// Cue sheet: the joins' cues, the fastest handles and the contacts, in time order, down
    /// to the panel's foot.
    fn cue_sheet(&mut self, mut y: f64) {
        let (x0, right, bottom) = self.panel_edges();
        let plan = self.plan;
        let d = &plan.dragon;
        let row = PANEL_ROW_MM;
        let (lang, pick) = (self.lang, self.picker());
        let clock = self.clock;
        let s = &mut self.pen;
        // Cue sheet.
        y += 2.0;
        let title = match (clock, lang) {
            (None, _) => pick(
                "Cue sheet (t = 0: clock segment starts)",
                "口令表（t = 0：计时段开始）",
            )
            .to_string(),
            (Some(c), Lang::En) => format!(
                "Cue sheet at the planned tempo ({TEMPO_CLOCK_EN}; bar of {} beats, {} m a beat)",
                c.drum.beats_per_bar, c.drum.stride_m
            ),
            (Some(c), Lang::Zh) => format!(
                "口令表，按节奏计划（{TEMPO_CLOCK_ZH}；每小节 {} 拍，每拍 {} 米）",
                c.drum.beats_per_bar, c.drum.stride_m
            ),
        };
        s.fit(
            DVec2::new(x0, y),
            2.8,
            right,
            &title,
            r#"font-weight="bold""#,
        );
        y += row;
        let mut rows: Vec<(f64, String)> = Vec::new();
        for c in &plan.cues {
            let what = match (c.event, lang) {
                (CueEvent::HeadReachesJoin(j), Lang::En) => format!("head reaches J{j}"),
                (CueEvent::TailReachesJoin(j), Lang::En) => format!("tail reaches J{j}"),
                (CueEvent::TailLeavesJoin(j), Lang::En) => format!("tail leaves J{j}"),
                (CueEvent::HeadReachesJoin(j), Lang::Zh) => format!("龙头到达 J{j}"),
                (CueEvent::TailReachesJoin(j), Lang::Zh) => format!("龙尾到达 J{j}"),
                (CueEvent::TailLeavesJoin(j), Lang::Zh) => format!("龙尾离开 J{j}"),
                (CueEvent::HeadReachesStation, _) => continue,
            };
            rows.push((c.time_s, what));
        }
        for (i, p) in plan.fastest.iter().enumerate() {
            let (rank, h) = (i + 1, p.handle);
            // On a tempo plan a handle's speed scales with the head's.
            let scaled = clock.map_or(p.speed_m_s, |c| {
                p.speed_m_s * c.at(p.time_s).1 / plan.head_speed_m_s
            });
            let (speed, x, y) = (
                num(scaled, 3),
                num(p.position_m.x, 2),
                num(p.position_m.y, 2),
            );
            let what = match lang {
                Lang::En => {
                    let name = d.handle_name_en(h);
                    format!("fastest {rank}: handle {h} ({name}) {speed} m/s at ({x}, {y})")
                }
                Lang::Zh => {
                    let name = d.handle_name(h);
                    format!("最快 {rank}：把手 {h}（{name}）{speed} 米/秒，位于 ({x}, {y})")
                }
            };
            rows.push((p.time_s, what));
        }
        for (k, m) in plan.contacts.iter().enumerate() {
            let (a, b) = (m.benches.0 + 1, m.benches.1 + 1);
            rows.push((
                m.from_s,
                match lang {
                    Lang::En => format!("X{}: bench {a} touches bench {b}", k + 1),
                    Lang::Zh => format!("X{}：第 {a} 节碰到第 {b} 节", k + 1),
                },
            ));
        }
        // On a tempo plan: each time on its clock, with its bar, and the drum's cues.
        let mut rows: Vec<(f64, Option<u64>, String)> = match clock {
            None => rows.into_iter().map(|(t, w)| (t, None, w)).collect(),
            Some(c) => {
                // The drum's cues first, so that one leads the cues at its moment.
                let mut on: Vec<(f64, Option<u64>, String)> = c
                    .drums
                    .iter()
                    .map(|d| {
                        let (bpm, stake) = (num(d.bpm, 0), d.stake);
                        (
                            d.time_s,
                            Some(d.bar),
                            match lang {
                                Lang::En => format!("drum to {bpm} BPM at stake {stake}"),
                                Lang::Zh => format!("鼓点改为每分钟 {bpm} 拍，于第 {stake} 号桩"),
                            },
                        )
                    })
                    .collect();
                on.extend(
                    rows.into_iter()
                        .map(|(t, w)| (c.at(t).0, Some(c.bar(t)), w)),
                );
                on
            }
        };
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (end_s, duration) = match clock {
            None => (plan.span_s.1, plan.duration_s()),
            Some(c) => (c.plan.time_s, c.plan.time_s),
        };
        rows.push((
            end_s,
            clock.map(TempoClock::last_bar),
            match lang {
                Lang::En => format!("end; duration {} s", num(duration, 1)),
                Lang::Zh => format!("结束；历时 {} 秒", num(duration, 1)),
            },
        ));
        let cue_row = row * 0.8;
        let count = rows.len();
        for (i, (t, bar, what)) in rows.into_iter().enumerate() {
            let what = match (bar, lang) {
                (None, _) => what,
                (Some(b), Lang::En) => format!("bar {b}: {what}"),
                (Some(b), Lang::Zh) => format!("第 {b} 小节：{what}"),
            };
            // The last line that fits says where the rest is, unless it is the last row.
            if y + cue_row > bottom && i + 1 < count {
                s.fit(
                    DVec2::new(x0, y),
                    2.3,
                    right,
                    pick("… (all in cues.csv)", "……（全部见 cues.csv）"),
                    "",
                );
                break;
            }
            s.put(
                DVec2::new(x0 + 16.0, y),
                2.3,
                Anchor::End,
                &format!("{} s", num(t, 1)),
                "",
            );
            s.fit(DVec2::new(x0 + 18.0, y), 2.3, right, &what, "");
            y += cue_row;
        }
    }
}

/// The parts of the sheet labels go in, inside the border.
struct Regions {
    /// Left of the panel: the drawing, its axes and its labels.
    drawing: TextBox,
    /// The side panel.
    panel: TextBox,
}

impl Regions {
    fn of(plan: &FloorPlan) -> Self {
        let (w_mm, h_mm) = plan.options.paper.size_mm();
        let inset = MARGIN_MM * 0.5 + 0.8;
        let x0 = w_mm - MARGIN_MM - panel_width_mm(plan.options.paper);
        Self {
            drawing: TextBox {
                lo: DVec2::splat(inset),
                hi: DVec2::new(x0 - 2.0, h_mm - inset),
            },
            panel: TextBox {
                lo: DVec2::new(x0, inset),
                hi: DVec2::new(w_mm - inset, h_mm - inset),
            },
        }
    }
}

/// How the dragon at its start is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
enum DragonDrawing {
    /// Every bench's outline, to scale.
    ToScale,
    /// Its handles joined by a line `width_mm` wide, wider than the boards to scale
    /// (`to_scale_mm`).
    Widened { width_mm: f64, to_scale_mm: f64 },
}

/// To scale where the boards are at least [`MIN_DRAGON_MM`] wide on the sheet.
fn dragon_drawing(plan: &FloorPlan) -> DragonDrawing {
    let to_scale_mm = plan.dragon.width_m() * plan.map.mm_per_m;
    if to_scale_mm >= MIN_DRAGON_MM {
        DragonDrawing::ToScale
    } else {
        DragonDrawing::Widened {
            width_mm: MIN_DRAGON_MM,
            to_scale_mm,
        }
    }
}

/// The least gap's label: "margin 0.242 m, bench 4 against obstacle[2]".
fn venue_margin_text(mark: &VenueMark, lang: Lang) -> String {
    let (m, b, a) = (num(mark.margin_m, 3), mark.bench + 1, mark.against);
    match lang {
        Lang::En => format!("margin {m} m, bench {b} against {a}"),
        Lang::Zh => format!("余量 {m} 米，第 {b} 节，对 {a}"),
    }
}

/// The banner's lines of a dragon that does not keep its clearance in the hall.
fn venue_banner_lines(mark: &VenueMark, clock: Option<&TempoClock>, lang: Lang) -> Vec<String> {
    let v = &mark.venue;
    let (w, d, c) = (num(v.width_m, 2), num(v.depth_m, 2), num(v.clearance_m, 2));
    let t = num(clock.map_or(mark.time_s, |k| k.at(mark.time_s).0), 1);
    let gap = venue_margin_text(mark, lang);
    match lang {
        Lang::En => vec![
            format!("DOES NOT FIT THE HALL ({w} m × {d} m, {c} m clearance)"),
            format!("{gap}, at t = {t} s"),
        ],
        Lang::Zh => vec![
            format!("场地放不下（{w} × {d} 米，余量要求 {c} 米）"),
            format!("{gap}，t = {t} 秒"),
        ],
    }
}

/// The banner's lines: what cannot be performed as drawn, each window and jump.
fn banner_lines(plan: &FloorPlan, clock: Option<&TempoClock>, lang: Lang) -> Vec<String> {
    // On a tempo plan the times are on its clock, as in the cue sheet.
    let time = |t: f64| clock.map_or(t, |c| c.at(t).0);
    let d = &plan.dragon;
    let mut lines = vec![match lang {
        Lang::En => "NOT PERFORMABLE AS DRAWN: fix the route or the dragon first".to_string(),
        Lang::Zh => "按此图无法表演：请先修改路线或龙".to_string(),
    }];
    const SHOWN: usize = 6;
    for (k, m) in plan.contacts.iter().take(SHOWN).enumerate() {
        let (a, b) = m.benches;
        let (from, to) = (num(time(m.from_s), 1), num(time(m.to_s), 1));
        let (sa, sb) = (num(m.stations_m.0, 1), num(m.stations_m.1, 1));
        let open = if m.open_at_end {
            lang.pick(" (still open at the end)", "（至结束仍接触）")
        } else {
            ""
        };
        lines.push(match lang {
            Lang::En => format!(
                "X{}: t = {from} s to {to} s{open}: bench {} ({}) touches bench {} ({}), at stations {sa} m and {sb} m",
                k + 1,
                a + 1,
                d.bench_name_en(a),
                b + 1,
                d.bench_name_en(b)
            ),
            Lang::Zh => format!(
                "X{}：t = {from} 秒至 {to} 秒{open}：第 {} 节（{}）碰到第 {} 节（{}），桩号 {sa} 米与 {sb} 米",
                k + 1,
                a + 1,
                d.bench_name(a),
                b + 1,
                d.bench_name(b)
            ),
        });
    }
    if plan.contacts.len() > SHOWN {
        let more = plan.contacts.len() - SHOWN;
        lines.push(match lang {
            Lang::En => format!(
                "… and {more} more contact windows (dragon floor-plan --json lists every one)"
            ),
            Lang::Zh => format!("……另有 {more} 个接触时段（dragon floor-plan --json 全部列出）"),
        });
    }
    for m in &plan.jumps {
        let (t, st) = (num(time(m.time_s), 1), num(m.station_m, 1));
        lines.push(match lang {
            Lang::En => format!(
                "jump: t = {t} s: handle {} ({}) cannot follow the route, at station {st} m",
                m.handle,
                d.handle_name_en(m.handle)
            ),
            Lang::Zh => format!(
                "跳跃：t = {t} 秒：把手 {}（{}）无法沿路线连续前进，桩号 {st} 米",
                m.handle,
                d.handle_name(m.handle)
            ),
        });
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn label_steps_follow_one_two_five() {
        assert_eq!(label_step_m(5.0, 8.0), 2.0);
        assert_eq!(label_step_m(2.0, 8.0), 5.0);
        assert_eq!(label_step_m(50.0, 8.0), 1.0);
        assert_eq!(label_step_m(0.5, 8.0), 20.0);
    }

    #[test]
    fn negative_numbers_print_with_a_minus_sign() {
        assert_eq!(num(-3.5912, 3), "−3.591");
        assert_eq!(num(-0.0001, 3), "0.000");
    }
}
