//! The contest plan end to end: the PDF is one page of the asked paper with the scale in its
//! text; the rendered sheet shows the route's start, a join and the spiral centre where the
//! scale puts them; stakes lie on the route; cue times are arc length over head speed.

use dragon_core::RouteDescription;
use dragon_core::solve::perform::{Performance, perform};
use dragon_core::{DVec2, Dragon};
use dragon_floor::svg::{CENTRE_COLOUR, JOIN_COLOUR};
use dragon_floor::{FloorPlan, Paper, PlanOptions, sheet_svg};
use dragon_plot::{Lang, Theme};

fn contest() -> Performance {
    let route = RouteDescription::contest().build().unwrap();
    Performance {
        route,
        dragon: Dragon::CONTEST,
        head_speed_m_s: 1.0,
        clock_segment: 1,
        max_handle_speed_m_s: 2.0,
        span_s: None,
    }
}

fn plan(paper: Paper, station_m: f64) -> FloorPlan {
    let p = contest();
    let report = perform(&p, &mut |_, _| {}).unwrap();
    let options = PlanOptions {
        paper,
        station_m,
        route_name: "contest".into(),
        generated: "2026-01-01".into(),
        ..PlanOptions::default()
    };
    FloorPlan::new(&p, &report, options).unwrap()
}

/// The text of page `number`. svg2pdf places every glyph on its own, so the extracted text
/// has a line break after each; they are joined back.
fn page_text(doc: &lopdf::Document, number: u32) -> String {
    doc.extract_text(&[number])
        .unwrap()
        .chars()
        .filter(|&c| c != '\n')
        .collect()
}

#[test]
fn the_pdf_is_one_page_of_the_paper_with_the_scale_in_its_text() {
    for paper in [Paper::A3, Paper::A4] {
        let plan = plan(paper, 1.0);
        let theme = Theme::new(Lang::En).unwrap();
        let svg = sheet_svg(&plan, Lang::En, theme.font);
        let pdf = dragon_floor::svg_to_pdf(&svg, &theme.font.family, theme.font.data).unwrap();
        let doc = lopdf::Document::load_mem(&pdf).unwrap();
        let pages = doc.get_pages();
        assert_eq!(pages.len(), 1);
        let (&number, &id) = pages.iter().next().unwrap();
        let page = doc.get_dictionary(id).unwrap();
        let media: Vec<f64> = page
            .get(b"MediaBox")
            .unwrap()
            .as_array()
            .unwrap()
            .iter()
            .map(|o| {
                o.as_float()
                    .map(f64::from)
                    .or_else(|_| o.as_i64().map(|v| v as f64))
                    .unwrap()
            })
            .collect();
        let (w_mm, h_mm) = paper.size_mm();
        let pt = 72.0 / 25.4;
        assert!((media[2] - media[0] - w_mm * pt).abs() < 0.5, "{media:?}");
        assert!((media[3] - media[1] - h_mm * pt).abs() < 0.5, "{media:?}");
        let text = page_text(&doc, number);
        assert!(
            text.contains(&plan.scale_text()),
            "{} not in the PDF's text: {:?}",
            plan.scale_text(),
            &text[..text.len().min(600)]
        );
    }
}

/// The centroid, in pixels, of the pixels close to `colour` within `radius_px` of `near`.
fn centroid(png: &[u8], colour: &str, near: DVec2, radius_px: f64) -> Option<DVec2> {
    let decoder = png::Decoder::new(std::io::Cursor::new(png));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let ch = info.color_type.samples();
    let target = u32::from_str_radix(&colour[1..], 16).unwrap();
    let (tr, tg, tb) = (
        (target >> 16) as i32,
        ((target >> 8) & 255) as i32,
        (target & 255) as i32,
    );
    let (mut sum, mut n) = (DVec2::ZERO, 0.0);
    let r = radius_px.ceil() as i64;
    for y in (near.y as i64 - r)..=(near.y as i64 + r) {
        for x in (near.x as i64 - r)..=(near.x as i64 + r) {
            if x < 0 || y < 0 || x >= info.width as i64 || y >= info.height as i64 {
                continue;
            }
            let i = (y as usize * info.width as usize + x as usize) * ch;
            let d = (buf[i] as i32 - tr).abs()
                + (buf[i + 1] as i32 - tg).abs()
                + (buf[i + 2] as i32 - tb).abs();
            if d < 40 {
                sum += DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                n += 1.0;
            }
        }
    }
    (n > 0.0).then(|| sum / n)
}

#[test]
fn the_start_a_join_and_the_spiral_centre_are_where_the_scale_puts_them() {
    let plan = plan(Paper::A3, 1.0);
    let theme = Theme::new(Lang::En).unwrap();
    let svg = sheet_svg(&plan, Lang::En, theme.font);
    let px_per_mm = 4.0;
    let png =
        dragon_plot::render::rasterise(&svg, &theme, (px_per_mm * 25.4 / 96.0) as f32).unwrap();
    let route = &plan.route;
    let start = route.point(route.locate(route.sigma_start_m()).unwrap());
    let join = route.point(route.locate(route.segment_start_m(1)).unwrap());
    let centre = route.segments()[0].centre().unwrap();
    // The scale, independently: 1:N is 1000/N mm per metre from the grid's top-left corner.
    let mm_per_m = 1000.0 / plan.map.scale as f64;
    for (what, p, colour) in [
        ("route start", start, JOIN_COLOUR),
        ("join J2", join, JOIN_COLOUR),
        ("spiral centre", centre, CENTRE_COLOUR),
    ] {
        let mm = plan.map.top_left_mm
            + DVec2::new(p.x - plan.map.top_left_m.x, plan.map.top_left_m.y - p.y) * mm_per_m;
        let expected = mm * px_per_mm;
        let found = centroid(&png, colour, expected, 6.0)
            .unwrap_or_else(|| panic!("no {what} marker near {expected}"));
        assert!(
            found.distance(expected) <= 1.0,
            "{what}: marker at {found}, the scale says {expected}"
        );
    }
}

#[test]
fn stakes_lie_on_the_route_and_stations_are_station_m_apart() {
    for station_m in [1.0, 0.7] {
        let plan = plan(Paper::A3, station_m);
        let csv = dragon_floor::stakes_csv(&plan);
        let route = &plan.route;
        let mut last: Option<f64> = None;
        for line in csv.lines().skip(1) {
            let f: Vec<&str> = line.split(',').collect();
            let s: f64 = f[0].parse().unwrap();
            let p = DVec2::new(f[2].parse().unwrap(), f[3].parse().unwrap());
            let at = route.locate(route.sigma_start_m() + s).unwrap();
            assert!(route.point(at).distance(p) <= 1e-9, "{line}");
            if f[1] == "station" {
                if let Some(prev) = last {
                    let pa = route.locate(route.sigma_start_m() + prev).unwrap();
                    let along = route.sigma_m(at) - route.sigma_m(pa);
                    assert!((along - station_m).abs() <= 1e-9, "{line}: {along}");
                }
                last = Some(s);
            }
        }
    }
}

#[test]
fn cue_times_are_arc_length_over_head_speed() {
    let plan = plan(Paper::A3, 1.0);
    let p = contest();
    let motion = p.motion();
    let csv = dragon_floor::cues_csv(&plan);
    let mut heads = 0;
    for line in csv.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f[2] != "0" || !f[1].starts_with("head") {
            continue;
        }
        heads += 1;
        let t: f64 = f[0].parse().unwrap();
        let s: f64 = f[4].parse().unwrap();
        let expected =
            (p.route.sigma_start_m() + s - motion.head_sigma_at_zero_m) / p.head_speed_m_s;
        assert!((t - expected).abs() <= 1e-9, "{line}");
    }
    assert!(heads > 200);
    // The tail cues: with the head where the cue says, the tail's handles are at the join.
    for c in &plan.cues {
        if c.handle > 0 {
            let f = motion.formation_at(c.time_s).unwrap();
            let at = p.route.sigma_m(f.handles()[c.handle].at);
            assert!((at - (p.route.sigma_start_m() + c.station_m)).abs() <= 1e-9);
        }
    }
}

#[test]
fn a_chinese_sheet_embeds_its_font_and_prints_its_labels() {
    let Ok(theme) = Theme::new(Lang::Zh) else {
        eprintln!("skipped: fonts-wqy-microhei is not installed");
        return;
    };
    let plan = plan(Paper::A3, 1.0);
    let svg = sheet_svg(&plan, Lang::Zh, theme.font);
    let pdf = dragon_floor::svg_to_pdf(&svg, &theme.font.family, theme.font.data).unwrap();
    let doc = lopdf::Document::load_mem(&pdf).unwrap();
    let (&number, _) = doc.get_pages().iter().next().unwrap();
    let text = page_text(&doc, number);
    assert!(
        text.contains("比例 1:200"),
        "{}",
        &text[..text.len().min(400)]
    );
}
