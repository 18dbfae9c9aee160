//! The animation: the GIF decodes frame by frame with the head where the chain solver put
//! it and contacts in red; the HTML page is self-contained and carries every frame.

mod common;

use common::{close, coil_motion, contacts_of, out_dir, turn_motion};
use dragon_core::time_grid;
use dragon_plot::animate::{Animation, GifFrames, GifOptions, HtmlOptions, gif_pixel, html_page};
use dragon_plot::colour::{self, Rgb};
use dragon_plot::{Lang, write_gif};
use glam::DVec2;

struct Frames {
    width: u16,
    height: u16,
    delays: Vec<u16>,
    rgb: Vec<Vec<Rgb>>,
}

fn decode_gif(bytes: &[u8]) -> Frames {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut d = options.read_info(bytes).expect("GIF header");
    let (width, height) = (d.width(), d.height());
    let mut delays = Vec::new();
    let mut rgb: Vec<Vec<Rgb>> = Vec::new();
    // Frames after the first are patches drawn over the frame before, as a viewer shows them.
    let mut shown = vec![Rgb(0, 0, 0); width as usize * height as usize];
    while let Some(frame) = d.read_next_frame().expect("GIF frame") {
        if rgb.is_empty() {
            assert_eq!((frame.width, frame.height), (width, height));
        } else {
            assert_eq!(frame.dispose, gif::DisposalMethod::Keep);
        }
        assert!(frame.left + frame.width <= width && frame.top + frame.height <= height);
        for (i, p) in frame.buffer.chunks_exact(4).enumerate() {
            if p[3] != 0 {
                let (x, y) = (i % frame.width as usize, i / frame.width as usize);
                let at = (frame.top as usize + y) * width as usize + frame.left as usize + x;
                shown[at] = Rgb(p[0], p[1], p[2]);
            }
        }
        delays.push(frame.delay);
        rgb.push(shown.clone());
    }
    Frames {
        width,
        height,
        delays,
        rgb,
    }
}

impl Frames {
    fn has_near(&self, frame: usize, p: DVec2, r: i64, c: Rgb, tol: i32) -> bool {
        let (cx, cy) = (p.x.round() as i64, p.y.round() as i64);
        (-r..=r).any(|dy| {
            (-r..=r).any(|dx| {
                let (x, y) = (cx + dx, cy + dy);
                x >= 0
                    && y >= 0
                    && x < self.width as i64
                    && y < self.height as i64
                    && close(
                        self.rgb[frame][(y * self.width as i64 + x) as usize],
                        c,
                        tol,
                    )
            })
        })
    }
}

#[test]
fn gif_decodes_with_the_head_where_the_solver_puts_it() {
    let m = coil_motion();
    let times = time_grid(0.0, 300.0, 10.0);
    let perf = Animation::sample(&m, &times, contacts_of(&m)).unwrap();
    let options = GifOptions {
        width_px: 400,
        height_px: 420,
        fps: 30.0,
        lang: Lang::En,
    };
    let (dir, _keep) = out_dir("gif");
    let path = dir.join("coil.gif");
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let progress = |done: usize, total: usize| {
        assert!(done <= total);
        calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    };
    write_gif(&perf, &options, &path, &progress).unwrap();
    assert_eq!(calls.into_inner(), times.len());
    let frames = decode_gif(&std::fs::read(&path).unwrap());
    assert_eq!((frames.width, frames.height), (400, 420));
    assert_eq!(frames.rgb.len(), times.len());
    // 30 frames per second in whole centiseconds: 3 or 4 each, 100 per 30 frames.
    assert_eq!(
        frames.delays[..30].iter().map(|&d| d as u32).sum::<u32>(),
        100
    );
    for (k, &t) in times.iter().enumerate() {
        let f = m.formation_at(t).unwrap();
        // The head's front handle carries a black dot.
        let head = gif_pixel(&perf, &options, f.handles()[0].position).unwrap();
        assert!(
            frames.has_near(k, head, 1, colour::INK, 40),
            "no head dot at t = {t}"
        );
        // A body bench centre shows a speed colour, not the background.
        let c = f.outline(&m.dragon, 150).centre;
        let p = gif_pixel(&perf, &options, c).unwrap();
        assert!(
            !frames.has_near(k, p, 0, colour::BACKGROUND, 30),
            "bench 151 missing at t = {t}"
        );
    }
    // Something changes from frame to frame: the dragon moves.
    assert_ne!(frames.rgb[0], frames.rgb[1]);
}

#[test]
fn gif_frames_stored_as_differences_show_every_rendered_frame_exactly() {
    let m = turn_motion();
    // Batches of 48 are diffed separately, so cross a batch boundary.
    let times = time_grid(-30.0, 30.0, 1.0);
    let perf = Animation::sample(&m, &times, contacts_of(&m)).unwrap();
    let options = GifOptions {
        width_px: 240,
        height_px: 260,
        ..GifOptions::default()
    };
    let bytes = dragon_plot::animate::gif_bytes(&perf, &options, &|_, _| {}).unwrap();
    let frames = GifFrames::new(&perf, &options).unwrap();
    let mut decoder = gif::DecodeOptions::new();
    decoder.set_color_output(gif::ColorOutput::Indexed);
    let mut d = decoder.read_info(&bytes[..]).unwrap();
    let (w, h) = (d.width() as usize, d.height() as usize);
    let mut shown = vec![0u8; w * h];
    let (mut k, mut patched_px) = (0, 0);
    while let Some(frame) = d.read_next_frame().unwrap() {
        for (i, &p) in frame.buffer.iter().enumerate() {
            if Some(p) != frame.transparent {
                let (x, y) = (i % frame.width as usize, i / frame.width as usize);
                shown[(frame.top as usize + y) * w + frame.left as usize + x] = p;
            }
        }
        if k > 0 {
            patched_px += frame.width as usize * frame.height as usize;
        }
        assert!(
            shown == frames.indexed(k),
            "frame {k} differs from its rendering"
        );
        k += 1;
    }
    assert_eq!(k, times.len());
    // The patches are smaller than whole frames.
    assert!(patched_px < (k - 1) * w * h, "{patched_px} px in patches");
}

#[test]
fn contacts_are_red_in_the_gif() {
    let m = coil_motion();
    // Just past the termination moment two benches overlap.
    let times = vec![380.0, 413.0];
    let perf = Animation::sample(&m, &times, contacts_of(&m)).unwrap();
    assert!(perf.contacts[0].is_empty());
    let &(a, b) = perf.contacts[1].first().expect("overlap past T");
    let options = GifOptions {
        width_px: 500,
        height_px: 500,
        ..GifOptions::default()
    };
    let frames = decode_gif(&dragon_plot::animate::gif_bytes(&perf, &options, &|_, _| {}).unwrap());
    let f = m.formation_at(413.0).unwrap();
    for bench in [a, b] {
        let c = gif_pixel(&perf, &options, f.outline(&m.dragon, bench).centre).unwrap();
        assert!(
            frames.has_near(1, c, 1, colour::MARK, 20),
            "bench {bench} not red"
        );
    }
    let other = f.outline(&m.dragon, 100).centre;
    let p = gif_pixel(&perf, &options, other).unwrap();
    assert!(!frames.has_near(1, p, 0, colour::MARK, 20));
}

#[test]
fn html_is_self_contained_and_carries_every_frame() {
    let m = turn_motion();
    let times = time_grid(-20.0, 20.0, 0.5);
    let mut perf = Animation::sample(&m, &times, contacts_of(&m)).unwrap();
    perf.circle_radius_m = Some(4.5);
    let options = HtmlOptions::default();
    let page = html_page(&perf, &options).unwrap();
    for needle in ["<canvas", "id=\"slider\"", "id=\"play\"", "type=\"range\""] {
        assert!(page.contains(needle), "{needle}");
    }
    // No network: nothing is fetched from anywhere.
    for forbidden in ["http://", "https://", "<link", " src="] {
        assert!(!page.contains(forbidden), "{forbidden}");
    }
    let start = page
        .find("<script id=\"data\" type=\"application/json\">")
        .unwrap();
    let json = &page[start..];
    let json = &json[json.find('>').unwrap() + 1..json.find("</script>").unwrap()];
    let data: serde_json::Value = serde_json::from_str(json).expect("embedded JSON");
    assert_eq!(data["frames"], times.len());
    assert_eq!(data["handles"], 224);
    let pos = data["pos"].as_str().unwrap();
    // 4 bytes per coordinate, 2 per handle, base64 takes 4 characters per 3 bytes.
    assert_eq!(pos.len(), (times.len() * 224 * 8).div_ceil(3) * 4);
    let view = options.canvas_view(&perf);
    assert!((data["view"]["s"].as_f64().unwrap() - view.scale).abs() < 1e-5);
    let (dir, _keep) = out_dir("html");
    dragon_plot::write_html(&perf, &options, &dir.join("turn.html")).unwrap();
}

#[test]
fn html_legend_states_the_speed_scale_and_the_page_fills_the_window() {
    let m = turn_motion();
    let times = time_grid(-30.0, 30.0, 0.5);
    let perf = Animation::sample(&m, &times, contacts_of(&m)).unwrap();
    let scale = perf.speed_scale();
    // The head rides at 1 m/s; the turn makes some benches much faster than the head and the
    // coil leaves others a little slower.
    assert!((scale.head_speed_m_s - 1.0).abs() < 1e-9);
    assert!(scale.slowest_m_s < 1.0 && scale.fastest_m_s > 1.2);
    let page = html_page(&perf, &HtmlOptions::default()).unwrap();
    for number in [
        format!("{:.4} m/s", scale.head_speed_m_s),
        format!("{:.4} m/s", scale.slowest_m_s),
        format!("{:.4} m/s", scale.fastest_m_s),
        dragon_plot::animate::percent(scale.rel(scale.fastest_m_s)),
    ] {
        assert!(page.contains(&number), "legend lacks {number}");
    }
    // Ticks at the head speed and at decades of difference, each where the scale puts it.
    for tick in scale.ticks(0.09) {
        assert!(
            page.contains(&format!("left:{:.2}%", 100.0 * tick.at)),
            "no tick at {}",
            tick.rel
        );
    }
    assert!(page.contains(">head</span>"));
    // The benches' colour levels come from the same scale.
    let data = embedded_json(&page);
    assert!((data["headSpeed"].as_f64().unwrap() - scale.head_speed_m_s).abs() < 1e-6);
    let levels = base64_decode(data["level"].as_str().unwrap());
    let benches = perf.dragon.benches();
    for (f, b) in [(0, 0), (30, 5), (60, 200), (100, 222)] {
        let want = scale.level(perf.bench_speed_m_s(f, b));
        assert_eq!(
            levels[f * benches + b] as usize,
            want,
            "frame {f} bench {b}"
        );
    }
    // The title comes before the controls, and the controls before the canvas.
    let at = |needle: &str| page.find(needle).unwrap_or_else(|| panic!("{needle}"));
    assert!(at("<h1>") < at("id=\"play\""));
    assert!(at("id=\"play\"") < at("<canvas"));
    // The canvas takes the window's width: no fixed pixel width in the style, a resize
    // handler, and the world box for the script to refit.
    assert!(page.contains("#canvas { display: block; width: 100%;"));
    assert!(!page.contains("width: 800px"));
    assert!(page.contains("addEventListener(\"resize\""));
    let world = perf.bounds();
    let w = data["world"].as_array().unwrap();
    assert!((w[0].as_f64().unwrap() - world.min.x).abs() < 1e-5);
    assert!((w[3].as_f64().unwrap() - world.max.y).abs() < 1e-5);
}

fn embedded_json(page: &str) -> serde_json::Value {
    let start = page
        .find("<script id=\"data\" type=\"application/json\">")
        .unwrap();
    let json = &page[start..];
    let json = &json[json.find('>').unwrap() + 1..json.find("</script>").unwrap()];
    serde_json::from_str(json).expect("embedded JSON")
}

fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        _ => 63,
    };
    let mut out = Vec::new();
    for chunk in text.as_bytes().chunks(4) {
        let n = chunk
            .iter()
            .take_while(|&&c| c != b'=')
            .fold((0u32, 0usize), |(n, k), &c| {
                (n | (value(c) as u32) << (18 - 6 * k), k + 1)
            });
        let bytes = [(n.0 >> 16) as u8, (n.0 >> 8) as u8, n.0 as u8];
        out.extend_from_slice(&bytes[..n.1.saturating_sub(1)]);
    }
    out
}

#[test]
fn chinese_gif_needs_its_font() {
    if !dragon_plot::Font::default_path(Lang::Zh).exists() {
        eprintln!("SKIPPED: fonts-wqy-microhei is not installed");
        return;
    }
    let m = coil_motion();
    let perf = Animation::sample(&m, &[0.0, 1.0], contacts_of(&m)).unwrap();
    let options = GifOptions {
        lang: Lang::Zh,
        width_px: 300,
        height_px: 300,
        ..GifOptions::default()
    };
    let frames = decode_gif(&dragon_plot::animate::gif_bytes(&perf, &options, &|_, _| {}).unwrap());
    assert_eq!(frames.rgb.len(), 2);
}
