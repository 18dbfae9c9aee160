//! The sheet's layout, as the renderer lays it out: on every example route, the contest
//! route and a route whose dragon touches itself, on the smallest and the default paper, no
//! text crosses the sheet's border or another text. The boxes are usvg's, from the glyphs'
//! outlines in the sheet's own font, not the estimates the sheet was laid out with.

use std::path::Path;

use dragon_core::solve::perform::perform;
use dragon_floor::svg::{MIN_DRAGON_MM, WARNING_COLOUR};
use dragon_floor::{FloorPlan, Paper, PlanOptions, plan::MARGIN_MM, sheet_svg};
use dragon_io::Config;
use dragon_plot::{Lang, Theme};
use svg2pdf::usvg;

/// A box: left, top, right, bottom in sheet millimetres, and its text.
type Found = ([f64; 4], String);

fn collect(group: &usvg::Group, per_mm: f64, out: &mut Vec<Found>) {
    for node in group.children() {
        match node {
            usvg::Node::Group(g) => collect(g, per_mm, out),
            usvg::Node::Text(t) => {
                let b = t.abs_bounding_box();
                let text: String = t.chunks().iter().map(|c| c.text()).collect();
                out.push((
                    [
                        f64::from(b.left()) / per_mm,
                        f64::from(b.top()) / per_mm,
                        f64::from(b.right()) / per_mm,
                        f64::from(b.bottom()) / per_mm,
                    ],
                    text,
                ));
            }
            _ => {}
        }
    }
}

/// Every text's box as usvg lays the sheet out in `theme`'s font.
fn text_boxes(svg: &str, theme: &Theme, width_mm: f64) -> Vec<Found> {
    let mut options = usvg::Options::default();
    options
        .fontdb_mut()
        .load_font_data(theme.font.data.to_vec());
    options.font_family = theme.font.family.clone();
    let tree = usvg::Tree::from_str(svg, &options).unwrap();
    let per_mm = f64::from(tree.size().width()) / width_mm;
    let mut out = Vec::new();
    collect(tree.root(), per_mm, &mut out);
    out
}

/// What is wrong with the layout: texts across the border or across each other.
fn layout_faults(plan: &FloorPlan, lang: Lang) -> Vec<String> {
    let theme = Theme::new(lang).unwrap();
    let svg = sheet_svg(plan, lang, theme.font);
    let (w, h) = plan.options.paper.size_mm();
    let boxes = text_boxes(&svg, &theme, w);
    assert!(boxes.len() > 20, "only {} texts found", boxes.len());
    faults_of(&boxes, w, h)
}

/// The faults among `boxes` on a `w` × `h` mm sheet.
fn faults_of(boxes: &[Found], w: f64, h: f64) -> Vec<String> {
    let border = MARGIN_MM * 0.5;
    let mut faults = Vec::new();
    for (b, text) in boxes {
        if b[0] < border || b[1] < border || b[2] > w - border || b[3] > h - border {
            faults.push(format!("`{text}` {b:?} crosses the border"));
        }
    }
    for (i, (a, ta)) in boxes.iter().enumerate() {
        for (b, tb) in &boxes[i + 1..] {
            let overlap = a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
            if overlap {
                faults.push(format!("`{ta}` {a:?} overlaps `{tb}` {b:?}"));
            }
        }
    }
    faults
}

fn plan_of(config: &Config, paper: Paper) -> FloorPlan {
    let p = config.performance().unwrap();
    let report = perform(&p, &mut |_, _| {}).unwrap();
    let options = PlanOptions {
        paper,
        route_name: config.route_config().name.unwrap_or_else(|| "route".into()),
        generated: "2026-01-01".into(),
        ..PlanOptions::default()
    };
    // A route file's hall is drawn too, from the answers layer's venue check.
    let venue = config
        .venue()
        .unwrap()
        .map(|v| dragon_answers::VenueAnswer::new(&p, &report, v).unwrap());
    FloorPlan::in_venue(
        &p,
        &report,
        options,
        venue.as_ref().map(|v| (&v.venue, &v.check)),
    )
    .unwrap()
}

fn routes() -> Vec<(String, Config)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes");
    let mut found: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    found.sort();
    found
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, Config::load(&p).unwrap())
        })
        .collect()
}

#[test]
fn the_check_finds_a_text_across_another_and_one_across_the_border() {
    let theme = Theme::new(Lang::En).unwrap();
    let f = &theme.font.family;
    let svg = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="50mm" viewBox="0 0 100 50">
<text x="20" y="20" font-family="{f}" font-size="3">first label</text>
<text x="30" y="21" font-family="{f}" font-size="3">second</text>
<text x="60" y="40" font-family="{f}" font-size="3">apart</text>
<text x="90" y="30" font-family="{f}" font-size="3">past the border</text>
</svg>"#
    );
    let boxes = text_boxes(&svg, &theme, 100.0);
    assert_eq!(boxes.len(), 4);
    let faults = faults_of(&boxes, 100.0, 50.0);
    assert_eq!(faults.len(), 2, "{faults:?}");
    assert!(faults[0].starts_with("`past the border`"), "{faults:?}");
    assert!(faults[1].contains("`first label`") && faults[1].contains("`second`"));
}

#[test]
fn no_text_crosses_the_border_or_another_text_on_any_example_route() {
    let mut faults = Vec::new();
    for (name, config) in routes() {
        for paper in [Paper::A4, Paper::A3] {
            let plan = plan_of(&config, paper);
            for f in layout_faults(&plan, Lang::En) {
                faults.push(format!("{name} on {}: {f}", paper.name()));
            }
        }
    }
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

#[test]
fn a_dragon_that_touches_itself_is_bannered_and_ringed_and_the_layout_holds() {
    // The parade's streets are too tight for the 223-bench contest dragon.
    let mut config =
        Config::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes/parade.toml"))
            .unwrap();
    config.dragon.benches = 223;
    let plan = plan_of(&config, Paper::A3);
    assert!(
        !plan.contacts.is_empty(),
        "the parade's 223-bench dragon touches itself"
    );
    let theme = Theme::new(Lang::En).unwrap();
    let svg = sheet_svg(&plan, Lang::En, theme.font);
    assert!(svg.contains("NOT PERFORMABLE AS DRAWN"));
    let first = plan.contacts[0];
    let line = format!("X1: t = {:.1} s to {:.1} s", first.from_s, first.to_s);
    assert!(svg.contains(&line), "{line} is not on the sheet");
    let rings = svg
        .matches(&format!(r#"fill="none" stroke="{WARNING_COLOUR}""#))
        .count();
    assert!(rings >= 2, "{rings} rings at the contact's stakes");
    let faults = layout_faults(&plan, Lang::En);
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

#[test]
fn a_dragon_too_narrow_to_see_at_the_scale_is_drawn_at_the_minimum_stroke_with_a_note() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes/parade.toml");
    let theme = Theme::new(Lang::En).unwrap();
    // 0.1 m boards at 1:200 are 0.5 mm on the sheet: widened, and the note says so.
    let mut config = Config::load(&path).unwrap();
    config.dragon.width_m = 0.1;
    let plan = plan_of(&config, Paper::A3);
    assert_eq!(plan.map.scale, 200);
    let svg = sheet_svg(&plan, Lang::En, theme.font);
    assert!(svg.contains(&format!(r#"stroke-width="{MIN_DRAGON_MM}""#)));
    assert!(svg.contains("drawn 0.6 mm wide (to scale 0.50 mm)"));
    // The 0.3 m boards of the example are 1.5 mm: drawn to scale.
    let plan = plan_of(&Config::load(&path).unwrap(), Paper::A3);
    let svg = sheet_svg(&plan, Lang::En, theme.font);
    assert!(svg.contains("the dragon at the start, to scale (head red)"));
    assert!(!svg.contains(&format!(r#"stroke-width="{MIN_DRAGON_MM}""#)));
}

#[test]
fn the_hall_is_drawn_inside_the_grid_and_a_plan_without_one_is_unchanged() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes/hall.toml");
    let config = Config::load(&path).unwrap();
    let plan = plan_of(&config, Paper::A3);
    let mark = plan.venue.as_ref().expect("the hall's plan has its venue");
    let [x0, y0, x1, y1] = plan.map.grid_m;
    assert!(
        x0 <= 0.0 && y0 <= 0.0 && x1 >= 24.0 && y1 >= 18.0,
        "{:?}",
        plan.map.grid_m
    );
    assert!(mark.fits);
    assert_eq!(mark.bench, 3);
    // The least gap is the stage's edge (y = 16) from the corner it names, 1.242 m away.
    assert!((mark.gap_m.1.y - 16.0).abs() < 1e-9, "{:?}", mark.gap_m);
    assert!((mark.gap_m.0.distance(mark.gap_m.1) - 1.242_025).abs() < 1e-5);
    let theme = Theme::new(Lang::En).unwrap();
    let svg = sheet_svg(&plan, Lang::En, theme.font);
    assert!(svg.contains("margin 0.242 m, bench 4 against obstacle[2]"));
    // The same performance without its venue draws no hall.
    let p = config.performance().unwrap();
    let report = perform(&p, &mut |_, _| {}).unwrap();
    let bare = FloorPlan::new(&p, &report, plan.options.clone()).unwrap();
    assert!(bare.venue.is_none());
    let svg = sheet_svg(&bare, Lang::En, theme.font);
    assert!(!svg.contains("venue") && !svg.contains("wall-") && !svg.contains("obstacle"));
}

#[test]
fn a_hall_the_dragon_does_not_fit_is_bannered_and_the_layout_holds() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes/hall.toml");
    let text = std::fs::read_to_string(path)
        .unwrap()
        .replace("start_at = \"on-route\"", "")
        .replace("end_at = \"on-route\"", "");
    let config = Config::from_toml(&text, "hall.toml").unwrap();
    for paper in [Paper::A4, Paper::A3] {
        let plan = plan_of(&config, paper);
        assert!(!plan.venue.as_ref().unwrap().fits);
        let theme = Theme::new(Lang::En).unwrap();
        let svg = sheet_svg(&plan, Lang::En, theme.font);
        assert!(svg.contains(r#"id="venue-warning""#));
        for lang in [Lang::En, Lang::Zh] {
            let faults = layout_faults(&plan, lang);
            assert!(faults.is_empty(), "{}", faults.join("\n"));
        }
    }
}
