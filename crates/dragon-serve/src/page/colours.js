// Handle speeds as colours, and the legend that states the scale.
//
// Linear on each side of the head's speed, out to the slowest and fastest handle of the
// formation shown (rounded outwards to two figures, changed only when the speeds leave the
// scale or shrink to under 40 % of it), so that the 0.1 % spread along a coiling chain is
// as clear as the 60 % of a tight turn. Slower than the head: yellow → green → blue;
// faster: purples. Each side has 64 shades, the same for every bench of a shade, so that a
// long dragon is drawn with a few fills and no colour string is built per bench.

const SLOW = [[250, 250, 240], [237, 248, 177], [199, 233, 180], [127, 205, 187], [65, 182, 196], [29, 145, 192], [34, 94, 168], [12, 44, 132]];
const FAST = [[250, 250, 240], [239, 237, 245], [218, 218, 235], [188, 189, 220], [158, 154, 200], [128, 125, 186], [106, 81, 163], [74, 20, 134]];
const scale = { lo: 0.999, head: 1, hi: 1 };
const SHADES = 64;

function niceUp(x) {
  if (!(x > 0)) return 0;
  const decade = Math.pow(10, Math.floor(Math.log10(x)));
  const m = [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10].find((k) => k * decade >= x * (1 - 1e-12));
  return m * decade;
}

/** Refit the scale to a frame's speeds about the head speed `v`, redrawing the legend. */
export function updateScale(v, speeds) {
  let lo = v, hi = v;
  for (const s of speeds) if (Number.isFinite(s)) { lo = Math.min(lo, s); hi = Math.max(hi, s); }
  const below = v - lo, above = hi - v;
  const needed = Math.max(below, above);
  const current = Math.max(scale.head - scale.lo, scale.hi - scale.head);
  const outside = scale.head !== v || lo < scale.lo || hi > scale.hi;
  if (!outside && needed >= 0.4 * current) return;
  const floor = 1e-6 * v;
  scale.head = v;
  scale.lo = below > floor ? v - niceUp(below) : v;
  scale.hi = above > floor ? v + niceUp(above) : v;
  if (scale.lo === v && scale.hi === v) scale.lo = v - floor;
  drawLegend();
}

function ramp(stops, f) {
  const x = Math.min(Math.max(f, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const t = x - i;
  const a = stops[i], b = stops[i + 1];
  return `rgb(${Math.round(a[0] + (b[0] - a[0]) * t)},${Math.round(a[1] + (b[1] - a[1]) * t)},${Math.round(a[2] + (b[2] - a[2]) * t)})`;
}

const shades = (stops) => Array.from({ length: SHADES + 1 }, (_, k) => ramp(stops, k / SHADES));
const SLOW_SHADES = shades(SLOW), FAST_SHADES = shades(FAST);

function shade(list, f) {
  return list[Math.round(Math.min(Math.max(f, 0), 1) * SHADES) || 0];
}

/** The colour of a speed on the current scale, one of 64 shades on each side of the head. */
export function speedColour(speed) {
  const v = scale.head;
  if (speed < v) return shade(SLOW_SHADES, (v - speed) / (v - scale.lo || 1));
  return shade(FAST_SHADES, (speed - v) / (scale.hi - v || 1));
}

// The least room between two tick labels, in CSS pixels.
const TICK_GAP = 6;

/**
 * Draw the legend's colour bar and its ticks. The labels give the scale to a twentieth of
 * its span (2 to 8 decimals); the two ends are always written, rounded outwards so that they
 * bound the scale, then the head's speed and the midpoints on each side, each only where its
 * label, as measured on the page, leaves room from those already placed. Each tick stands at
 * the value its label states, and no label leaves the bar's width.
 */
export function drawLegend() {
  const bar = document.getElementById("legend-bar");
  const g = bar.getContext("2d");
  const { lo, head, hi } = scale;
  for (let x = 0; x < bar.width; x++) {
    g.fillStyle = speedColour(lo + ((hi - lo) * (x + 0.5)) / bar.width);
    g.fillRect(x, 0, 1, bar.height);
  }
  const ticks = document.getElementById("legend-ticks");
  ticks.innerHTML = "";
  const decimals = Math.min(8, Math.max(2, Math.ceil(-Math.log10((hi - lo) / 20))));
  const p = Math.pow(10, decimals);
  const down = (x) => (Math.floor(x * p + 1e-6) / p).toFixed(decimals);
  const up = (x) => (Math.ceil(x * p - 1e-6) / p).toFixed(decimals);
  const near = (x) => x.toFixed(decimals);
  const wanted = [down(lo), up(hi), near(head)];
  if (head - lo > 0) wanted.push(near((lo + head) / 2));
  if (hi - head > 0) wanted.push(near((head + hi) / 2));
  const texts = [...new Set(wanted)];
  const spans = texts.map((text) => {
    const span = document.createElement("span");
    span.textContent = text;
    ticks.appendChild(span);
    return span;
  });
  // Widths as laid out, in the ticks box's own pixels (the legend may be scaled down).
  const width = ticks.clientWidth || bar.width;
  const shown = ticks.getBoundingClientRect().width;
  const k = shown > 0 ? shown / width : 1;
  const placed = [];
  texts.forEach((text, i) => {
    const w = spans[i].getBoundingClientRect().width / k;
    const at = Math.min(Math.max((Number(text) - lo) / (hi - lo), 0), 1);
    const left = Math.min(Math.max(at * width - w / 2, 0), width - w);
    if (placed.every((q) => left + w + TICK_GAP <= q.left || q.left + q.w + TICK_GAP <= left)) {
      placed.push({ left, w });
      spans[i].style.left = `${left}px`;
    } else {
      spans[i].remove();
    }
  });
}
