//! The sheet as SVG, written directly in millimetres (`viewBox` = the paper in mm), so that
//! every ground point lands exactly where the scale puts it, with no rounding to pixels.
//!
//! Drawing order, bottom to top: grid and axes, footprint, the lead-in, the route coloured by
//! segment, station ticks and labels, the dragon at its start, joins and centres (marked last
//! so nothing covers them), scale bar, title block, legend and cue sheet.

use std::fmt::Write as _;

use dragon_core::stations::{CueEvent, StakeKind};
use dragon_core::{DVec2, SegmentCurve};
use dragon_plot::Lang;

use crate::plan::{FloorPlan, MARGIN_MM, panel_width_mm};

/// Colour of the join markers (a test looks for it in the rendering).
pub const JOIN_COLOUR: &str = "#ff00ff";
/// Colour of the centre markers (a test looks for it in the rendering).
pub const CENTRE_COLOUR: &str = "#00a0ff";
/// Radius of join and centre markers, in sheet millimetres.
pub const MARKER_RADIUS_MM: f64 = 0.9;

/// One colour per segment, cycled.
const SEGMENT_COLOURS: [&str; 6] = [
    "#1f5fbf", "#2a9d3a", "#8e44ad", "#d35400", "#008080", "#8b5a2b",
];

/// Route samples at most this far apart along the route, in metres.
const ROUTE_STEP_M: f64 = 0.2;

/// Escape text for XML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The SVG writer: a string and the font family.
struct Sheet {
    out: String,
    family: String,
}

impl Sheet {
    fn line(&mut self, a: DVec2, b: DVec2, stroke: &str, width_mm: f64, extra: &str) {
        let _ = writeln!(
            self.out,
            r#"<line x1="{:.3}" y1="{:.3}" x2="{:.3}" y2="{:.3}" stroke="{stroke}" stroke-width="{width_mm}" {extra}/>"#,
            a.x, a.y, b.x, b.y
        );
    }

    fn text(&mut self, at: DVec2, size_mm: f64, anchor: &str, text: &str, extra: &str) {
        let _ = writeln!(
            self.out,
            r#"<text x="{:.3}" y="{:.3}" font-family="{}" font-size="{size_mm}" text-anchor="{anchor}" {extra}>{}</text>"#,
            at.x,
            at.y,
            self.family,
            esc(text)
        );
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

/// The whole sheet as an SVG document, labelled in `lang` with font `family`.
pub fn sheet_svg(plan: &FloorPlan, lang: Lang, family: &str) -> String {
    let pick = |en: &'static str, zh: &'static str| lang.pick(en, zh);
    let (w_mm, h_mm) = plan.options.paper.size_mm();
    let map = &plan.map;
    let mut s = Sheet {
        out: String::with_capacity(1 << 20),
        family: esc(family),
    };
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
    let to = |p: DVec2| map.to_sheet_mm(p);

    // Grid, every metre; every fifth line darker; axes through the origin.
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
        s.text(p + DVec2::new(0.0, 4.0), 2.4, "middle", &num(x, 0), "");
        x += step;
    }
    let mut y = (gy0 / step).ceil() * step;
    while y <= gy1 + 1e-9 {
        let p = to(DVec2::new(gx0, y));
        s.line(p, p - DVec2::new(1.2, 0.0), "#000000", 0.15, "");
        s.text(p + DVec2::new(-1.8, 0.85), 2.4, "end", &num(y, 0), "");
        y += step;
    }
    let grid_right = to(DVec2::new(gx1, gy0)).x;
    s.text(
        DVec2::new(grid_right, bottom + 7.5),
        2.6,
        "end",
        pick("x (m) →", "x（米）→"),
        "",
    );
    s.text(
        DVec2::new(left - 1.5, to(DVec2::new(gx0, gy1)).y - 2.0),
        2.6,
        "end",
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
        s.text(
            to(DVec2::new(gx1, 0.0)) + DVec2::new(-1.0, -1.6),
            3.0,
            "end",
            "x",
            "font-style=\"italic\"",
        );
        s.text(
            to(DVec2::new(0.0, gy1)) + DVec2::new(1.6, 3.0),
            3.0,
            "start",
            "y",
            "font-style=\"italic\"",
        );
        s.text(o + DVec2::new(-1.0, 3.2), 2.6, "end", "O", "");
    }

    // The footprint, and the plaza with the clearance.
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
    let (fw, fh) = f.size_m();
    let (cw, ch) = c.size_m();
    let top = to(DVec2::new(c.min_x_m, c.max_y_m)) + DVec2::new(1.5, 3.5);
    s.text(
        top,
        2.6,
        "start",
        &match lang {
            Lang::Zh => format!(
                "占地 {} × {} 米；含 {} 米余量 {} × {} 米",
                num(fw, 2),
                num(fh, 2),
                num(plan.options.clearance_m, 2),
                num(cw, 2),
                num(ch, 2)
            ),
            Lang::En => format!(
                "footprint {} m × {} m; with {} m clearance {} m × {} m",
                num(fw, 2),
                num(fh, 2),
                num(plan.options.clearance_m, 2),
                num(cw, 2),
                num(ch, 2)
            ),
        },
        r##"fill="#c0392b""##,
    );

    // The lead-in the dragon stands on at the start.
    let route = &plan.route;
    let sample = |a: f64, b: f64| -> Vec<DVec2> {
        let n = ((b - a) / ROUTE_STEP_M).ceil().max(1.0) as usize;
        (0..=n)
            .filter_map(|k| route.locate(a + (b - a) * k as f64 / n as f64))
            .map(|at| to(route.point(at)))
            .collect()
    };
    let (la, lb) = plan.lead_in_m;
    if lb > la {
        s.polyline(
            &sample(la, lb),
            "#909090",
            0.3,
            r#"stroke-dasharray="1 0.8""#,
        );
    }

    // The route, each segment in its colour.
    for k in 0..route.segments().len() {
        let colour = SEGMENT_COLOURS[k % SEGMENT_COLOURS.len()];
        s.polyline(
            &sample(route.segment_start_m(k), route.segment_end_m(k)),
            colour,
            0.45,
            "",
        );
    }

    // Station ticks, labels every `label_every`.
    let every = plan.options.label_every;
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
            s.text(
                p + n * 2.6 + DVec2::new(0.0, 0.7),
                1.9,
                "middle",
                &num(
                    st.station_m,
                    if plan.options.station_m.fract() == 0.0 {
                        0
                    } else {
                        1
                    },
                ),
                "",
            );
        }
    }

    // The dragon at the start: every bench to scale, the head in red, and the way it goes.
    let d = &plan.dragon;
    for bench in (0..d.benches()).rev() {
        let outline = plan.start.outline(d, bench);
        let corners: Vec<DVec2> = outline.corners().iter().map(|&c| to(c)).collect();
        if bench == 0 {
            s.polygon(&corners, "#e02020", "#7a0000", 0.12);
        } else {
            s.polygon(&corners, "#f2d9a0", "#8a6a2a", 0.08);
        }
    }
    let head = &plan.start.handles()[0];
    let a = to(head.position);
    let dir = map.dir(head.tangent);
    let len = (3.0 * map.mm_per_m).max(8.0);
    s.arrow(a, a + dir * len, "#e02020", 0.45, 2.4);
    s.text(
        a + dir * len + dir.perp() * -3.0,
        2.4,
        "middle",
        pick("head, direction of travel", "龙头，前进方向"),
        r##"fill="#e02020""##,
    );

    // Centres (one marker per distinct centre) and joins, on top.
    let mut centres: Vec<(DVec2, Vec<usize>)> = Vec::new();
    for (k, seg) in route.segments().iter().enumerate() {
        if let Some(c) = seg.centre() {
            match centres.iter_mut().find(|(p, _)| p.distance(c) < 1e-9) {
                Some((_, ks)) => ks.push(k + 1),
                None => centres.push((c, vec![k + 1])),
            }
        }
    }
    for (i, (c, _)) in centres.iter().enumerate() {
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
        s.text(
            p + DVec2::new(-1.4, -1.4),
            2.3,
            "end",
            &format!("C{}", i + 1),
            r##"fill="#005a90" font-weight="bold""##,
        );
    }
    for st in &plan.stakes {
        if let StakeKind::Join(j) = st.kind {
            let p = to(st.position_m);
            s.disc(p, MARKER_RADIUS_MM, JOIN_COLOUR);
            s.text(
                p + DVec2::new(1.6, 3.2),
                2.1,
                "start",
                &format!(
                    "J{j} ({}, {})",
                    num(st.position_m.x, 3),
                    num(st.position_m.y, 3)
                ),
                r##"fill="#900090""##,
            );
        }
    }

    panel(&mut s, plan, lang, &centres);
    s.out.push_str("</svg>\n");
    s.out
}

/// The side panel: title block, scale bar, legend and cue sheet.
fn panel(s: &mut Sheet, plan: &FloorPlan, lang: Lang, centres: &[(DVec2, Vec<usize>)]) {
    let pick = |en: &'static str, zh: &'static str| lang.pick(en, zh);
    let (w_mm, h_mm) = plan.options.paper.size_mm();
    let pw = panel_width_mm(plan.options.paper);
    let x0 = w_mm - MARGIN_MM - pw;
    let mut y = MARGIN_MM + 4.0;
    let d = &plan.dragon;
    let map = &plan.map;
    let row = 4.0;

    s.text(
        DVec2::new(x0, y),
        4.2,
        "start",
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
    let lines = match lang {
        Lang::Zh => [
            format!("板凳龙：{benches} 节（龙头 {head} 米，龙身与龙尾 {body} 米，宽 {width} 米）"),
            format!("龙头速度 {speed} 米/秒；路线全长 {length} 米；历时 {duration} 秒"),
            format!("比例 {scale}（{paper} 纸横向，1 米 = {mm} 毫米）；网格 1 米"),
            format!("桩点每 {station} 米，每 {every} 个标注；生成于 {date}"),
        ],
        Lang::En => [
            format!(
                "Dragon: {benches} benches (head {head} m, body and tail {body} m, width {width} m)"
            ),
            format!("Head speed {speed} m/s; route length {length} m; duration {duration} s"),
            format!("Scale {scale} on {paper} landscape (1 m = {mm} mm); grid 1 m"),
            format!("Stakes every {station} m, labelled every {every}; generated {date}"),
        ],
    };
    for l in &lines {
        s.text(DVec2::new(x0, y), 2.6, "start", l, "");
        y += row;
    }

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
        s.text(
            DVec2::new(x0 + i as f64 * unit * map.mm_per_m, y + 5.5),
            2.4,
            "middle",
            &format!("{} m", num(i as f64 * unit, 0)),
            "",
        );
    }
    s.text(
        DVec2::new(x0 + count as f64 * unit * map.mm_per_m + 6.0, y + 2.0),
        3.4,
        "start",
        &plan.scale_text(),
        r#"font-weight="bold""#,
    );
    y += 10.0;

    // Legend: segments.
    s.text(
        DVec2::new(x0, y),
        2.8,
        "start",
        pick("Route segments", "路线分段"),
        r#"font-weight="bold""#,
    );
    y += row;
    for (k, seg) in plan.route.segments().iter().enumerate() {
        let colour = SEGMENT_COLOURS[k % SEGMENT_COLOURS.len()];
        s.line(
            DVec2::new(x0, y - 0.8),
            DVec2::new(x0 + 6.0, y - 0.8),
            colour,
            0.8,
            "",
        );
        let a = seg.point(seg.start_param());
        s.text(
            DVec2::new(x0 + 8.0, y),
            2.4,
            "start",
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
        y += row * 0.85;
    }
    let legend = [
        ("#ff00ff", pick("J: join (stake)", "J：分段点（立桩）")),
        (
            "#00a0ff",
            pick("centre of an arc or spiral", "圆弧或螺线的圆心"),
        ),
    ];
    for (colour, what) in legend {
        s.disc(DVec2::new(x0 + 3.0, y - 0.8), MARKER_RADIUS_MM, colour);
        s.text(DVec2::new(x0 + 8.0, y), 2.4, "start", what, "");
        y += row * 0.85;
    }
    for (i, (c, ks)) in centres.iter().enumerate() {
        let which: Vec<String> = ks.iter().map(|k| k.to_string()).collect();
        let kinds: Vec<&str> = ks
            .iter()
            .map(|&k| plan.route.segments()[k - 1].kind_name())
            .collect();
        s.text(
            DVec2::new(x0 + 8.0, y),
            2.4,
            "start",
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
        y += row * 0.85;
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
    s.text(
        DVec2::new(x0 + 8.0, y),
        2.4,
        "start",
        pick(
            "the dragon at the start, to scale (head red)",
            "起始位置的整条龙，按比例（龙头红色）",
        ),
        "",
    );
    y += row;

    // Cue sheet.
    y += 2.0;
    s.text(
        DVec2::new(x0, y),
        2.8,
        "start",
        pick(
            "Cue sheet (t = 0: clock segment starts)",
            "口令表（t = 0：计时段开始）",
        ),
        r#"font-weight="bold""#,
    );
    y += row;
    let bottom = h_mm - MARGIN_MM - 2.0;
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
        let (speed, x, y) = (
            num(p.speed_m_s, 3),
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
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    rows.push((
        plan.span_s.1,
        match lang {
            Lang::En => format!("end; duration {} s", num(plan.duration_s(), 1)),
            Lang::Zh => format!("结束；历时 {} 秒", num(plan.duration_s(), 1)),
        },
    ));
    for (t, what) in rows {
        if y > bottom {
            s.text(
                DVec2::new(x0, y),
                2.3,
                "start",
                pick("… (all in cues.csv)", "……（全部见 cues.csv）"),
                "",
            );
            break;
        }
        s.text(
            DVec2::new(x0 + 16.0, y),
            2.3,
            "end",
            &format!("{} s", num(t, 1)),
            "",
        );
        s.text(DVec2::new(x0 + 18.0, y), 2.3, "start", &what, "");
        y += row * 0.8;
    }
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
