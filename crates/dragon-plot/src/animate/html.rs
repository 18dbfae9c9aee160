//! The self-contained HTML page: one file with a canvas, the sampled performance embedded
//! (positions as base64 float32, speed levels as bytes), play/pause, a time slider, benches
//! coloured by speed and contacts highlighted. It needs no network and no other file. The
//! drawing itself is [`DRAW_JS`], the module the explorer of `dragon serve` draws with too,
//! inlined here.
//!
//! The title comes first, then the controls, the colour legend and the canvas. The canvas
//! takes the window's width (and no more height than the window has below the controls),
//! and the script refits the dragon to it whenever the window is resized; the options' size
//! only sets the shape it prefers. The colour legend states the [`SpeedScale`]'s numbers: the
//! head speed, the slowest and fastest bench, and ticks in percent of the head speed.
//!
//! The page opens playing. A URL fragment `#paused` opens it paused, `#frame=K` at frame K.

use std::fmt::Write as _;
use std::path::Path;

use glam::DVec2;

use super::Animation;
use super::speed_scale::{SpeedScale, percent};
use super::view::View;
use crate::colour::{self, SPEED_LEVELS};
use crate::error::{PlotError, Result};
use crate::lang::Lang;
use crate::render::write_atomic;

/// How the page looks and plays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HtmlOptions {
    /// Canvas width in CSS pixels before the page stretches it to the window's width; with
    /// the height it sets the canvas's preferred shape.
    pub width_px: u32,
    /// Canvas height in CSS pixels at `width_px`.
    pub height_px: u32,
    /// Frames per second of playback.
    pub fps: f64,
    /// Label language.
    pub lang: Lang,
}

impl Default for HtmlOptions {
    fn default() -> Self {
        Self {
            width_px: 800,
            height_px: 800,
            fps: 20.0,
            lang: Lang::En,
        }
    }
}

impl HtmlOptions {
    /// Where world point `p` appears on the canvas (CSS pixels from its top-left corner).
    pub fn canvas_view(&self, perf: &Animation) -> View {
        let m = 8.0;
        View::fit(
            &perf.bounds(),
            DVec2::splat(m),
            DVec2::new(self.width_px as f64 - m, self.height_px as f64 - m),
        )
    }
}

/// Standard base64 with padding.
fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for k in 0..4 {
            if k <= chunk.len() {
                s.push(ABC[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

fn f32_base64(values: impl Iterator<Item = f64>) -> String {
    let bytes: Vec<u8> = values.flat_map(|v| (v as f32).to_le_bytes()).collect();
    base64(&bytes)
}

/// A JSON string literal, safe inside a `<script>` element.
fn json_str(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '<' => out.push_str("\\u003c"),
            '>' => out.push_str("\\u003e"),
            '&' => out.push_str("\\u0026"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Text escaped for HTML element content.
fn html_text(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.6}")
    } else {
        "null".into()
    }
}

/// The embedded data as one JSON document.
fn data_json(perf: &Animation, options: &HtmlOptions) -> String {
    let lang = options.lang;
    let view = options.canvas_view(perf);
    let world = perf.bounds();
    let scale = perf.speed_scale();
    let d = &perf.dragon;
    let frames = perf.frames();
    let benches = d.benches();
    let levels: Vec<u8> = (0..frames)
        .flat_map(|f| (0..benches).map(move |b| scale.level(perf.bench_speed_m_s(f, b)) as u8))
        .collect();
    let vmax: Vec<String> = (0..frames)
        .map(|f| {
            let row = &perf.table.speeds_m_s[f * d.handles()..(f + 1) * d.handles()];
            format!(
                "{:.4}",
                row.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            )
        })
        .collect();
    let times: Vec<String> = perf
        .table
        .times_s
        .iter()
        .map(|t| format!("{t:.4}"))
        .collect();
    let mut contacts = Vec::new();
    for (f, pairs) in perf.contacts.iter().enumerate() {
        for &(a, b) in pairs {
            let p = perf.contact_point(f, a, b);
            contacts.push(format!("[{f},{a},{b},{},{}]", num(p.x), num(p.y)));
        }
    }
    let level_colours: Vec<String> = colour::speed_levels()
        .iter()
        .map(|c| json_str(&c.hex()))
        .collect();
    let edge_colours: Vec<String> = colour::speed_levels()
        .iter()
        .map(|c| json_str(&c.mix(colour::INK, 0.5).hex()))
        .collect();
    let labels = [
        ("play", lang.pick("Play", "播放")),
        ("pause", lang.pick("Pause", "暂停")),
        ("fastest", lang.pick("fastest handle", "最快把手")),
        ("contact", lang.pick("benches in contact", "碰撞板凳")),
        ("bench", lang.pick("bench", "板凳")),
    ];
    let labels: Vec<String> = labels
        .iter()
        .map(|(k, v)| format!("{}:{}", json_str(k), json_str(v)))
        .collect();
    let mut s = String::new();
    let _ = write!(
        s,
        "{{\"fps\":{},\"frames\":{frames},\"handles\":{},\"benches\":{benches},\
         \"board\":[{},{}],\"spacing\":[{},{}],\"width\":{},\
         \"view\":{{\"ox\":{},\"oy\":{},\"s\":{}}},\"canvas\":[{},{}],\"world\":[{},{},{},{}],\
         \"levels\":[{}],\"edges\":[{}],\"markEdge\":{},\"speedRange\":[{},{}],\"headSpeed\":{},\
         \"mark\":{},\"ink\":{},\"pathColour\":{},\
         \"circle\":{},\"labels\":{{{}}},\"times\":[{}],\"vmax\":[{}],\"contacts\":[{}],\
         \"path\":\"{}\",\"pos\":\"{}\",\"level\":\"{}\"}}",
        num(options.fps),
        d.handles(),
        num(d.head_length_m()),
        num(d.body_length_m()),
        num(d.spacing_m(0)),
        num(d.spacing_m(1.min(benches - 1))),
        num(d.width_m()),
        num(view.origin.x),
        num(view.origin.y),
        num(view.scale),
        options.width_px,
        options.height_px,
        num(world.min.x),
        num(world.min.y),
        num(world.max.x),
        num(world.max.y),
        level_colours.join(","),
        edge_colours.join(","),
        json_str(&colour::MARK.mix(colour::INK, 0.5).hex()),
        num(scale.slowest_m_s),
        num(scale.fastest_m_s),
        num(scale.head_speed_m_s),
        json_str(&colour::MARK.hex()),
        json_str(&colour::INK.hex()),
        json_str(&colour::PATH.hex()),
        perf.circle_radius_m.map_or("null".to_string(), num),
        labels.join(","),
        times.join(","),
        vmax.join(","),
        contacts.join(","),
        f32_base64(perf.path.iter().flat_map(|p| [p.x, p.y])),
        f32_base64(perf.table.positions.iter().flat_map(|p| [p.x, p.y])),
        base64(&levels),
    );
    s
}

/// The drawing module the page shares with the explorer of `dragon serve`: bench outlines,
/// the route, marks and boxes on a canvas. The page inlines it ahead of its own script in one
/// module script, so the file still needs no other.
pub const DRAW_JS: &str = include_str!("draw.js");

/// The page's own script: the embedded frames decoded, laid out and played.
const SCRIPT: &str = r##"
(function () {
  "use strict";
  const D = JSON.parse(document.getElementById("data").textContent);
  function bytes(b64) {
    const s = atob(b64), u = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
    return u;
  }
  function floats(b64) {
    const u = bytes(b64), dv = new DataView(u.buffer), out = new Float32Array(u.length / 4);
    for (let i = 0; i < out.length; i++) out[i] = dv.getFloat32(4 * i, true);
    return out;
  }
  const pos = floats(D.pos), path = floats(D.path), level = bytes(D.level);
  const H = D.handles, B = D.benches, N = D.frames;
  const contacts = new Map();
  for (const c of D.contacts) {
    if (!contacts.has(c[0])) contacts.set(c[0], []);
    contacts.get(c[0]).push(c);
  }
  const cv = document.getElementById("canvas");
  const ctx = cv.getContext("2d");
  // The canvas spans the window's width, at the preferred shape but no taller than the
  // window below the controls; the world box is refitted to it, centred, as View::fit does.
  let V = D.view, W = D.canvas[0], HT = D.canvas[1];
    function layout() {
    const w = Math.max(200, document.documentElement.clientWidth);
    const room = window.innerHeight - cv.getBoundingClientRect().top - 4;
    const h = Math.max(200, Math.min(w * D.canvas[1] / D.canvas[0], room));
    const dpr = window.devicePixelRatio || 1;
    cv.style.width = w + "px";
    cv.style.height = h + "px";
    cv.width = Math.round(w * dpr);
    cv.height = Math.round(h * dpr);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const m = 8, wx = Math.max(D.world[2] - D.world[0], 1e-9), wy = Math.max(D.world[3] - D.world[1], 1e-9);
    const s = Math.min((w - 2 * m) / wx, (h - 2 * m) / wy);
    const cx = (D.world[0] + D.world[2]) / 2, cy = (D.world[1] + D.world[3]) / 2;
    V = { ox: w / 2 - s * cx, oy: h / 2 + s * cy, s: s };
    W = w;
    HT = h;
    // Where the canvas and the world landed on the page, for tools that check a screenshot.
    const r = cv.getBoundingClientRect();
    cv.dataset.view = JSON.stringify({ left: r.left + window.scrollX, top: r.top + window.scrollY, w: w, h: h, ox: V.ox, oy: V.oy, s: V.s });
  }
  // Bench b's board at the frame being drawn, for the shared drawing module.
  const overhang = [(D.board[0] - D.spacing[0]) / 2, (D.board[1] - D.spacing[1]) / 2];
  let shown = 0;
  function outline(b) {
    const i = 2 * (shown * H + b);
    return benchOutline(pos[i], pos[i + 1], pos[i + 2], pos[i + 3], overhang[b === 0 ? 0 : 1], D.width / 2);
  }
  const slider = document.getElementById("slider");
  const button = document.getElementById("play");
  const timeEl = document.getElementById("time");
  const infoEl = document.getElementById("info");
  slider.max = String(N - 1);
  function draw(f) {
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, W, HT);
    strokePolyline(ctx, V, path, D.pathColour, 1.2);
    if (D.circle !== null) strokeCircle(ctx, V, 0, 0, D.circle, D.ink, 1.2, [6, 5]);
    const cs = contacts.get(f) || [];
    const hit = new Set();
    for (const c of cs) { hit.add(c[1]); hit.add(c[2]); }
    shown = f;
    drawBenches(ctx, V, B, outline,
      (b) => (hit.has(b) ? D.mark : D.levels[level[f * B + b]]),
      (b) => (hit.has(b) ? D.markEdge : D.edges[level[f * B + b]]), 0.8);
    outlineBenches(ctx, V, [0], outline, D.ink, 2);
    markPoint(ctx, V, pos[2 * f * H], pos[2 * f * H + 1], 3.5, D.ink);
    for (const c of cs) {
      outlineBenches(ctx, V, [c[1], c[2]], outline, D.ink, 2);
      markPoint(ctx, V, c[3], c[4], 9, null, D.mark);
    }
    timeEl.textContent = "t = " + D.times[f].toFixed(1) + " s";
    let info = D.labels.fastest + ": " + D.vmax[f].toFixed(3) + " m/s";
    if (cs.length > 0) {
      info += " \u2014 " + D.labels.contact + ": " +
        cs.map((c) => c[1] + 1 + " & " + (c[2] + 1)).join(", ");
    }
    infoEl.textContent = info;
    slider.value = String(f);
  }
  let frame = 0, playing = true, last = null, acc = 0;
  const m = /frame=(\d+)/.exec(location.hash);
  if (m) frame = Math.min(N - 1, parseInt(m[1], 10));
  if (/paused/.test(location.hash)) playing = false;
  function label() { button.textContent = playing ? D.labels.pause : D.labels.play; }
  button.addEventListener("click", () => { playing = !playing; last = null; acc = 0; label(); });
  slider.addEventListener("input", () => { frame = parseInt(slider.value, 10); draw(frame); });
  document.addEventListener("keydown", (e) => {
    if (e.code === "Space") { e.preventDefault(); button.click(); }
  });
  function tick(ts) {
    if (playing) {
      if (last !== null) {
        acc += (ts - last) / 1000;
        const step = Math.floor(acc * D.fps);
        if (step > 0) { acc -= step / D.fps; frame = (frame + step) % N; draw(frame); }
      }
      last = ts;
    }
    requestAnimationFrame(tick);
  }
  window.addEventListener("resize", () => { layout(); draw(frame); });
  // The title, the controls and the legend can change height after the first layout (the
  // time and info texts fill in, and wrap on a narrow window), which would push the canvas
  // past the window's bottom: refit it whenever anything above it changes size.
  if (window.ResizeObserver) {
    const above = new ResizeObserver(() => { layout(); draw(frame); });
    for (const el of document.body.children) {
      if (el === cv) break;
      above.observe(el);
    }
  }
  label();
  layout();
  draw(frame);
  requestAnimationFrame(tick);
})();
"##;

/// The page as one HTML document.
pub fn html_page(perf: &Animation, options: &HtmlOptions) -> Result<String> {
    perf.validate()?;
    if !(options.fps.is_finite() && options.fps > 0.0) {
        return Err(PlotError::BadInput(format!(
            "{} frames per second: must be positive",
            options.fps
        )));
    }
    if !(100..=8192).contains(&options.width_px) || !(100..=8192).contains(&options.height_px) {
        return Err(PlotError::BadInput(format!(
            "a {}×{} canvas: each side must be 100 to 8192 pixels",
            options.width_px, options.height_px
        )));
    }
    let lang = options.lang;
    let title = html_text(perf.title(lang));
    let stops: Vec<String> = colour::speed_levels()
        .iter()
        .enumerate()
        .map(|(k, c)| {
            format!(
                "{} {:.2}%",
                c.hex(),
                100.0 * k as f64 / (SPEED_LEVELS - 1) as f64
            )
        })
        .collect();
    let mut page = String::new();
    let _ = write!(
        page,
        r##"<!DOCTYPE html>
<html lang="{code}">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
html, body {{ margin: 0; background: #ffffff; color: #000000; font-family: "DejaVu Sans", "WenQuanYi Micro Hei", sans-serif; }}
h1 {{ font-size: 18px; font-weight: bold; margin: 0; padding: 8px 10px 2px; }}
.bar {{ display: flex; flex-wrap: wrap; align-items: center; gap: 6px 12px; box-sizing: border-box; width: 100%; padding: 4px 10px; font-size: 14px; }}
#slider {{ flex: 1 1 200px; min-width: 120px; }}
#time {{ min-width: 7em; font-variant-numeric: tabular-nums; }}
#scale {{ position: relative; flex: 1 1 260px; min-width: 200px; max-width: 640px; height: 32px; }}
#ramp {{ height: 12px; background: linear-gradient(to right, {stops}); }}
.tick {{ position: absolute; top: 16px; transform: translateX(-50%); font-size: 12px; white-space: nowrap; }}
.tick::before {{ content: ""; position: absolute; left: 50%; top: -7px; height: 7px; border-left: 1px solid #000000; }}
.head {{ font-weight: bold; }}
.swatch {{ display: inline-block; width: 12px; height: 12px; background: {mark}; }}
.note {{ color: #333333; font-size: 13px; }}
#canvas {{ display: block; width: 100%; height: auto; aspect-ratio: {w} / {h}; }}
</style>
</head>
<body>
<h1>{title}</h1>
<div class="bar"><button id="play" type="button">{pause}</button><input id="slider" type="range" min="0" max="0" value="0" step="1" aria-label="{time_label}"><span id="time"></span><span id="info"></span></div>
{legend}
<canvas id="canvas" width="{w}" height="{h}"></canvas>
<script id="data" type="application/json">{data}</script>
<script type="module">{DRAW_JS}
{SCRIPT}</script>
</body>
</html>
"##,
        code = lang.code(),
        w = options.width_px,
        h = options.height_px,
        stops = stops.join(", "),
        mark = colour::MARK.hex(),
        pause = lang.pick("Pause", "暂停"),
        time_label = lang.pick("time", "时间"),
        legend = legend_html(&perf.speed_scale(), lang),
        data = data_json(perf, options),
    );
    Ok(page)
}

/// Smallest gap between two labelled ticks, as a share of the ramp.
const TICK_GAP: f64 = 0.09;

/// The colour legend: the ramp between the slowest and fastest speed, ticked in percent of
/// the head speed, and a line that says what the scale is with its numbers.
fn legend_html(scale: &SpeedScale, lang: Lang) -> String {
    let ticks: String = scale
        .ticks(TICK_GAP)
        .iter()
        .map(|t| {
            let (class, text) = if t.rel == 0.0 {
                (" head", lang.pick("head", "龙头").to_string())
            } else {
                ("", percent(t.rel))
            };
            format!(
                r#"<span class="tick{class}" style="left:{:.2}%">{}</span>"#,
                100.0 * t.at,
                html_text(&text)
            )
        })
        .collect();
    let (v, lo, hi) = (scale.head_speed_m_s, scale.slowest_m_s, scale.fastest_m_s);
    let (rel_lo, rel_hi) = (percent(scale.rel(lo)), percent(scale.rel(hi)));
    let knee = percent(scale.knee_rel);
    let knee = knee.trim_start_matches('+');
    let note = match lang {
        Lang::En => format!(
            "Colour: bench speed against the head's {v:.4} m/s, on a scale logarithmic in the \
             difference (linear within ±{knee}), so the coil's fractions of a percent and the \
             turn's tens of percent both show; ticks in % of the head speed. Slowest bench \
             {lo:.4} m/s ({rel_lo}), fastest {hi:.4} m/s ({rel_hi})."
        ),
        Lang::Zh => format!(
            "颜色：板凳速度相对龙头速度 {v:.4} m/s 的差，按对数刻度（±{knee} 以内为线性），\
             盘龙时千分之几与调头时百分之几十的差别都能看出；刻度为龙头速度的百分比。\
             最慢板凳 {lo:.4} m/s（{rel_lo}），最快 {hi:.4} m/s（{rel_hi}）。"
        ),
    };
    format!(
        r#"<div class="bar"><span>{speed}</span><span>{lo:.4}</span><div id="scale"><div id="ramp"></div>{ticks}</div><span>{hi:.4}</span><span class="swatch"></span><span>{contact}</span></div>
<div class="bar note">{note}</div>"#,
        speed = lang.pick("speed (m/s)", "速度 (m/s)"),
        contact = lang.pick("contact", "碰撞"),
        note = html_text(&note),
    )
}

/// Write the page to `path` (atomically).
pub fn write_html(perf: &Animation, options: &HtmlOptions, path: &Path) -> Result<()> {
    let page = html_page(perf, options)?;
    write_atomic(path, page.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_standard() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }

    #[test]
    fn json_strings_cannot_close_the_script() {
        assert_eq!(json_str("a</script>\"b"), "\"a\\u003c/script\\u003e\\\"b\"");
    }
}
