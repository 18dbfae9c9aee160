//! Every figure is written and valid, and the pixels show what the library computed: the
//! head where the chain solver put it, the contact pair in its highlight colours.

mod common;

use common::{Image, coil_motion, out_dir, svg_to_png, turn_motion};
use dragon_core::collide::{Collider, PairFilter};
use dragon_core::{CoilIn, Dragon, Formation, StateTable, TurnGeometry, coil_table, time_grid};
use dragon_plot::colour;
use dragon_plot::figures::contact::{MAIN_PANEL, ZOOM_PANEL};
use dragon_plot::figures::formation::panel_name;
use dragon_plot::{
    ContactFigure, DEFAULT_PNG_SCALE, ExactProfile, Figure, FormationFigure, Lang, PitchScan,
    PitchScanFigure, RatioFigure, RatioProfile, SeparationFigure, SeparationTrace, SpeedFigure,
    TempoFigure, TempoProfile, Theme, TurnFigure, TurnShape, Written, snapshots, write_figure,
};
use glam::DVec2;

/// A moment of first contact for the contest dragon, as question 2 finds it.
const T_CONTACT_S: f64 = 412.473838;

fn check_files(w: &Written) -> Image {
    let svg = std::fs::read_to_string(&w.svg).expect("SVG written");
    roxmltree::Document::parse(&svg).expect("SVG is well-formed XML");
    resvg::usvg::Tree::from_str(&svg, &resvg::usvg::Options::default()).expect("SVG parses");
    let img = Image::png(&std::fs::read(&w.png).expect("PNG written"));
    assert!(img.width > 100 && img.height > 100);
    img
}

fn contact_formation() -> (Formation, (usize, usize)) {
    let m = CoilIn::CONTEST.motion();
    let f = m.formation_at(T_CONTACT_S).expect("placed at T");
    let pair = Collider::new()
        .closest_pair(&m.dragon, &f, PairFilter::All)
        .expect("a closest pair")
        .benches;
    (f, pair)
}

fn separation_trace() -> SeparationTrace {
    let m = coil_motion();
    let mut times = time_grid(0.0, 412.0, 0.5);
    times.push(T_CONTACT_S);
    let trace = dragon_core::separation_trace(&m, &times, PairFilter::All).unwrap();
    SeparationTrace::from_points(&trace, T_CONTACT_S)
}

fn ratio_profile() -> RatioProfile {
    let m = turn_motion();
    let times = time_grid(-100.0, 100.0, 0.25);
    let mut f = Formation::new(&m.dragon);
    let mut ratios = Vec::new();
    let mut peak = (f64::NEG_INFINITY, 0.0, 0);
    for &t in &times {
        m.place(&mut f, t).unwrap();
        let (r, h) = f.max_speed_ratio();
        if r > peak.0 {
            peak = (r, t, h);
        }
        ratios.push(r);
    }
    let length = TurnGeometry::contest().length_m();
    RatioProfile {
        times_s: times,
        max_ratio: ratios,
        peak_time_s: peak.1,
        peak_ratio: peak.0,
        peak_handle: peak.2,
        turn_s: Some((0.0, length)),
        limit: Some((2.0, 2.0 / peak.0)),
    }
}

/// An illustrative scan: the limiting separation rises with the pitch through zero at
/// `p_min` and dips below zero again in a window above it.
fn pitch_scan() -> PitchScan {
    let p_min = 0.4503;
    let pitches: Vec<f64> = (0..=300).map(|k| 0.40 + 0.0005 * k as f64).collect();
    let sep = pitches
        .iter()
        .map(|&p| 0.8 * (p - p_min) - 0.01 * (-((p - 0.47) / 0.004).powi(2)).exp())
        .collect();
    PitchScan {
        pitches_m: pitches,
        limiting_sep_m: sep,
        feasible_m: vec![(p_min, 0.4655), (0.4745, 0.55)],
        min_pitch_m: p_min,
        samples_per_pitch: 300,
        circle_radius_m: 4.5,
    }
}

fn turn_figure() -> TurnFigure {
    let g = TurnGeometry::contest();
    let shorter = TurnGeometry::new(1.7, 4.2, 2.0).unwrap();
    TurnFigure {
        stem: "q4-turn".into(),
        pitch_m: 1.7,
        turn: TurnShape {
            arcs: g.arcs().to_vec(),
            circle_radius_m: 4.5,
        },
        shortest: Some(TurnShape {
            arcs: shorter.arcs().to_vec(),
            circle_radius_m: 4.2,
        }),
    }
}

fn write_all(lang: Lang, dir: &std::path::Path) -> Vec<Written> {
    let theme = Theme::new(lang).expect("font");
    let dragon = Dragon::CONTEST;
    let q1 = coil_motion();
    let snaps = snapshots(&q1, &time_grid(0.0, 300.0, 60.0)).unwrap();
    let q1_table = coil_table(&CoilIn::CONTEST, 300.0, 1.0).unwrap();
    let q4 = turn_motion();
    let q4_table = StateTable::compute(&q4, &time_grid(-100.0, 100.0, 1.0)).unwrap();
    let handles = dragon.summary_handles();
    let (contact, pair) = contact_formation();
    let trace = separation_trace();
    let scan = pitch_scan();
    let profile = ratio_profile();
    let length = TurnGeometry::contest().length_m();
    let figures: Vec<Box<dyn Figure>> = vec![
        Box::new(FormationFigure {
            stem: "q1-formation".into(),
            route: &q1.route,
            dragon: &dragon,
            snapshots: &snaps,
            columns: 3,
        }),
        Box::new(SpeedFigure {
            stem: "q1-speed".into(),
            title: (
                "Question 1: handle speeds while coiling in".into(),
                "问题 1：盘入过程中各把手的速度".into(),
            ),
            table: &q1_table,
            dragon: &dragon,
            handles: &handles,
            shade: None,
            stacked: false,
        }),
        Box::new(SpeedFigure {
            stem: "q4-speed".into(),
            title: (
                "Question 4: handle speeds through the turn".into(),
                "问题 4：调头前后各把手的速度".into(),
            ),
            table: &q4_table,
            dragon: &dragon,
            handles: &handles,
            shade: Some((
                0.0,
                length,
                "head on the turn".into(),
                "龙头在调头曲线上".into(),
            )),
            stacked: true,
        }),
        Box::new(ContactFigure {
            stem: "q2-contact".into(),
            route: &q1.route,
            dragon: &dragon,
            formation: &contact,
            benches: pair,
            time_s: T_CONTACT_S,
            zoom_half_m: 1.2,
        }),
        Box::new(SeparationFigure {
            stem: "q2-separation".into(),
            trace: &trace,
        }),
        Box::new(PitchScanFigure {
            stem: "q3-pitch-scan".into(),
            scan: &scan,
        }),
        Box::new(turn_figure()),
        Box::new(RatioFigure {
            stem: "q5-ratio".into(),
            dragon: &dragon,
            profile: &profile,
        }),
    ];
    figures
        .iter()
        .map(|f| write_figure(f.as_ref(), &theme, dir, DEFAULT_PNG_SCALE).expect("figure written"))
        .collect()
}

#[test]
fn every_figure_is_written_and_valid() {
    let (dir, _keep) = out_dir("en");
    let written = write_all(Lang::En, &dir);
    assert_eq!(written.len(), 8);
    for w in &written {
        let img = check_files(w);
        // Nothing drawn off the page: the PNG is the SVG at scale.
        let svg = std::fs::read_to_string(&w.svg).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let width: f64 = doc
            .root_element()
            .attribute("width")
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(img.width as f64, (width * DEFAULT_PNG_SCALE as f64).ceil());
        assert!(svg.contains("DejaVu Sans"), "{}", w.svg.display());
    }
}

#[test]
fn pitch_scan_explains_its_axis_its_band_and_its_answer() {
    let scan = pitch_scan();
    let fig = PitchScanFigure {
        stem: "q3".into(),
        scan: &scan,
    };
    let langs: &[Lang] = if dragon_plot::Font::default_path(Lang::Zh).exists() {
        &[Lang::En, Lang::Zh]
    } else {
        eprintln!("SKIPPED the Chinese half: fonts-wqy-microhei is not installed");
        &[Lang::En]
    };
    for &lang in langs {
        let theme = Theme::new(lang).unwrap();
        let svg = dragon_plot::render(&fig, &theme, 1.0).unwrap().svg;
        // Plotters escapes text for XML; read it back as the SVG's text.
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let text: String = doc
            .descendants()
            .filter_map(|n| n.text())
            .collect::<Vec<_>>()
            .join(" ");
        let needles: &[&str] = match lang {
            Lang::En => &[
                "smallest sampled separation on the way in (m)",
                "non-neighbouring benches",
                "over 300 moments",
                "(r = 4.5 m)",
                "upper bound",
                "The answer is the exact",
                "p* = 0.4503000 m",
                "exact minimum pitch p* = 0.4503000 m: the answer",
                "no sampled overlap",
            ],
            Lang::Zh => &[
                "盘入过程中采样所得最小间距 (m)",
                "不相邻",
                "r = 4.5 m",
                "上界",
                "答案",
                "p* = 0.4503000 m",
            ],
        };
        for needle in needles {
            assert!(text.contains(needle), "{lang}: no \"{needle}\" in {text}");
        }
        // The zoom says where the samples cross zero (here within a scan step of p*).
        let q = scan.sampled_threshold_m().unwrap();
        assert!((q - scan.min_pitch_m).abs() < 5e-4, "{q}");
        assert!(text.contains(&format!("{q:.6} m")), "{lang}: no crossing");
    }
}

#[test]
fn chinese_labels_use_the_chinese_font() {
    if !dragon_plot::Font::default_path(Lang::Zh).exists() {
        eprintln!("SKIPPED: fonts-wqy-microhei is not installed");
        return;
    }
    let (dir, _keep) = out_dir("zh");
    for w in write_all(Lang::Zh, &dir) {
        check_files(&w);
        let svg = std::fs::read_to_string(&w.svg).unwrap();
        assert!(svg.contains("WenQuanYi Micro Hei"), "{}", w.svg.display());
    }
    let svg = std::fs::read_to_string(dir.join("q1-formation.svg")).unwrap();
    assert!(svg.contains("龙头"));
}

#[test]
fn formation_figure_puts_the_head_where_the_chain_solver_does() {
    let (dir, _keep) = out_dir("head");
    let theme = Theme::new(Lang::En).unwrap();
    let dragon = Dragon::CONTEST;
    let m = coil_motion();
    let times = time_grid(0.0, 300.0, 60.0);
    let snaps = snapshots(&m, &times).unwrap();
    let fig = FormationFigure {
        stem: "head".into(),
        route: &m.route,
        dragon: &dragon,
        snapshots: &snaps,
        columns: 3,
    };
    let w = write_figure(&fig, &theme, &dir, DEFAULT_PNG_SCALE).unwrap();
    let img = check_files(&w);
    for snap in &snaps {
        let panel = w
            .layout
            .panel(&panel_name(snap.time_s))
            .expect("panel per time");
        let px = |p: DVec2| svg_to_png(panel.to_svg(p), w.png_scale);
        let head = snap.formation.outline(&dragon, 0);
        // The head bench is red along its axis, between its front dot and its rear.
        for along in [-0.6, 0.0, 0.6] {
            let p = head.centre + along * head.half_length_m * head.axis;
            assert!(
                img.has_near(px(p), 1, colour::HEAD_FILL, 40),
                "head not red at t = {} s, {p}",
                snap.time_s
            );
        }
        // Body benches are blue at their centres (no other bench covers them).
        for b in [20, 100, 200] {
            let c = snap.formation.outline(&dragon, b).centre;
            assert!(
                img.has_near(px(c), 1, colour::BODY_FILL, 40),
                "bench {b} not blue at t = {} s",
                snap.time_s
            );
            assert!(!img.has_near(px(c), 1, colour::HEAD_FILL, 40));
        }
    }
    // The head moved: t = 0 and t = 300 s put it in different places of their panels.
    let p0 = w.layout.panels[0].to_svg(snaps[0].formation.handles()[0].position);
    let p5 = w.layout.panels[5].to_svg(snaps[5].formation.handles()[0].position);
    assert!(((p0 - w.layout.panels[0].origin) - (p5 - w.layout.panels[5].origin)).length() > 20.0);
}

#[test]
fn contact_figure_highlights_the_touching_pair() {
    let (dir, _keep) = out_dir("contact");
    let theme = Theme::new(Lang::En).unwrap();
    let dragon = Dragon::CONTEST;
    let m = coil_motion();
    let (formation, pair) = contact_formation();
    let fig = ContactFigure {
        stem: "contact".into(),
        route: &m.route,
        dragon: &dragon,
        formation: &formation,
        benches: pair,
        time_s: T_CONTACT_S,
        zoom_half_m: 1.2,
    };
    let w = write_figure(&fig, &theme, &dir, DEFAULT_PNG_SCALE).unwrap();
    let img = check_files(&w);
    let main = w.layout.panel(MAIN_PANEL).unwrap();
    let zoom = w.layout.panel(ZOOM_PANEL).unwrap();
    let (a, b) = pair;
    let (ra, rb) = (formation.outline(&dragon, a), formation.outline(&dragon, b));
    let on = |panel: &dragon_plot::PanelMap, p: DVec2| svg_to_png(panel.to_svg(p), w.png_scale);
    assert!(img.has_near(on(main, ra.centre), 1, colour::CONTACT_A, 30));
    assert!(img.has_near(on(main, rb.centre), 1, colour::CONTACT_B, 30));
    // In the zoom, both colours lie right beside the contact point, and the zoom is larger.
    let c = fig.contact_point();
    let radius = (0.25 * zoom.scale.x * w.png_scale as f64) as i64;
    assert!(img.has_near(on(zoom, c), radius, colour::CONTACT_A, 30));
    assert!(img.has_near(on(zoom, c), radius, colour::CONTACT_B, 30));
    assert!(zoom.scale.x > 4.0 * main.scale.x);
    // Only the pair is highlighted: no other bench centre shows either colour.
    for other in (0..dragon.benches())
        .filter(|&k| k != a && k != b)
        .step_by(17)
    {
        let p = on(main, formation.outline(&dragon, other).centre);
        assert!(!img.has_near(p, 0, colour::CONTACT_A, 30));
        assert!(!img.has_near(p, 0, colour::CONTACT_B, 30));
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let theme = Theme::new(Lang::En).unwrap();
    let trace = SeparationTrace {
        times_s: vec![0.0, 1.0],
        min_sep_m: vec![0.1],
        contact_windows_s: vec![],
        contact_time_s: 1.0,
    };
    let fig = SeparationFigure {
        stem: "bad".into(),
        trace: &trace,
    };
    let err = dragon_plot::render(&fig, &theme, 1.0).unwrap_err();
    assert!(
        err.to_string().contains("2 abscissae but 1 values"),
        "{err}"
    );
    let motion = turn_motion();
    let table = StateTable::compute(&motion, &[0.0, 1.0]).unwrap();
    let fig = SpeedFigure {
        stem: "bad".into(),
        title: (String::new(), String::new()),
        table: &table,
        dragon: &motion.dragon,
        handles: &[999],
        shade: None,
        stacked: false,
    };
    assert!(dragon_plot::render(&fig, &theme, 1.0).is_err());
}

/// A sectioned plan over 400 m: a crawl over the first 5 m (so that its seconds crowd the
/// time axis), then two sections, the acceleration limit binding where the speed changes.
fn tempo_profile(contest_route: bool) -> TempoProfile {
    let station_m: Vec<f64> = (0..=400).map(f64::from).collect();
    let envelope_m_s: Vec<f64> = station_m
        .iter()
        .map(|&s| {
            if (150.0..250.0).contains(&s) {
                1.2
            } else {
                2.0
            }
        })
        .collect();
    let head_speed_m_s: Vec<f64> = station_m
        .iter()
        .map(|&s| match s {
            s if s <= 5.0 => 0.05,
            s if (140.0..260.0).contains(&s) => 1.2,
            _ => 1.9,
        })
        .collect();
    let mut time_s = vec![0.0];
    for k in 1..station_m.len() {
        let dt = (station_m[k] - station_m[k - 1]) / head_speed_m_s[k - 1];
        time_s.push(time_s[k - 1] + dt);
    }
    let planned = *time_s.last().unwrap();
    TempoProfile {
        station_m: station_m.clone(),
        head_speed_m_s: head_speed_m_s.clone(),
        envelope_m_s,
        time_s,
        constant_m_s: 1.2,
        joins_m: vec![150.0, 250.0],
        segment_names: vec![
            "segment 1 · line 150 m".into(),
            "segment 2 · arc r 2.5 m, 90°".into(),
            "segment 3 · line 150 m".into(),
        ],
        accel_bands_m: vec![(140.0, 150.0), (250.0, 260.0)],
        contest_route,
        times: (planned, 400.0 / 1.2, planned - 5.0),
        max_handle_accel_m_s2: 0.5,
        exact: Some(ExactProfile {
            station_m,
            head_speed_m_s: head_speed_m_s.iter().map(|v| v + 0.02).collect(),
            time_s: planned - 3.0,
            sections: 3,
            steps: vec![(0.0, 140.0, 1.9), (140.0, 260.0, 1.2), (260.0, 400.0, 1.9)],
        }),
    }
}

/// The texts of an SVG with their anchor points and font sizes.
fn svg_texts(svg: &str) -> Vec<(String, f64, f64, f64)> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            let num = |k: &str| n.attribute(k).and_then(|v| v.parse().ok()).unwrap_or(0.0);
            (
                n.text().unwrap_or("").trim().to_string(),
                num("x"),
                num("y"),
                num("font-size"),
            )
        })
        .collect()
}

#[test]
fn tempo_figure_explains_its_sections_bands_segments_and_time_axis() {
    let theme = Theme::new(Lang::En).unwrap();
    for contest in [true, false] {
        let (dir, _keep) = out_dir(if contest { "tempo-contest" } else { "tempo" });
        let profile = tempo_profile(contest);
        let figure = TempoFigure {
            stem: "tempo".into(),
            profile: &profile,
        };
        let w = write_figure(&figure, &theme, &dir, DEFAULT_PNG_SCALE).unwrap();
        check_files(&w);
        let svg = std::fs::read_to_string(&w.svg).unwrap();
        let texts = svg_texts(&svg);
        let has = |t: &str| texts.iter().any(|x| x.0 == t);
        // The three plans, the band and the segments, in the legend and on the chart.
        for entry in [
            "section speeds",
            "exact plan's head speed",
            "speed envelope V / max ratio (unlimited acceleration)",
            "handle acceleration limit binds (below the envelope)",
            "acceleration limit binds",
            "segment 1 · line 150 m",
            "segment 2 · arc r 2.5 m, 90°",
            "segment 3 · line 150 m",
        ] {
            assert!(has(entry), "{entry} missing");
        }
        assert_eq!(has("best constant speed (question 5)"), contest);
        assert_eq!(has("best constant speed"), !contest);
        // The segment names sit at their joins.
        let chart_x = |name: &str| texts.iter().find(|x| x.0 == name).unwrap().1;
        let (a, b) = (
            chart_x("segment 2 · arc r 2.5 m, 90°"),
            chart_x("segment 3 · line 150 m"),
        );
        let first = chart_x("segment 1 · line 150 m");
        let per_m = (b - a) / 100.0;
        assert!(per_m > 0.0);
        assert!((a - first - 150.0 * per_m).abs() < 2.0, "{first} {a} {b}");
        // The time labels stand above the chart's top, clear of its tick marks, and do not
        // run into each other although the crawl crowds the first seconds.
        let top = svg
            .lines()
            .filter(|l| l.contains("stroke=\"#E1E1E1\""))
            .filter_map(|l| {
                let y1: f64 = l.split("y1=\"").nth(1)?.split('"').next()?.parse().ok()?;
                let y2: f64 = l.split("y2=\"").nth(1)?.split('"').next()?.parse().ok()?;
                Some(y1.min(y2))
            })
            .fold(f64::INFINITY, f64::min);
        let mut times: Vec<_> = texts
            .iter()
            .filter(|x| {
                x.0.strip_suffix(" s")
                    .is_some_and(|n| n.parse::<u32>().is_ok())
            })
            .collect();
        assert!(times.len() >= 4, "{times:?}");
        times.sort_by(|p, q| p.1.total_cmp(&q.1));
        for t in &times {
            assert!(t.2 <= top - 6.0, "{t:?} against the top at {top}");
        }
        for pair in times.windows(2) {
            let width = |t: &(String, f64, f64, f64)| t.0.chars().count() as f64 * 0.62 * t.3;
            let gap = pair[1].1 - pair[0].1;
            assert!(
                gap >= 0.5 * (width(pair[0]) + width(pair[1])),
                "{pair:?} overlap"
            );
        }
    }
}
