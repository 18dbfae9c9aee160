// Where the closest pair's separation is written: in a box beside the dragon, never on it.
// Spots on rings around the pair, nearest first, are tried until a box touches no bench,
// lies inside the canvas (a phone's too) and clears the overlays (the legend); a leader line
// joins it to the pair. The segment numbers of the designer's route are placed here too:
// beside their segment, clear of each other, of the legend and, where there is room, of the
// route itself.

const LABEL_H = 20, LABEL_GAP = 3;

export function boxesMeet(a, b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// A convex quadrilateral (screen corners) against an axis-aligned box: separating axes are
// the box's two (the quadrilateral's bounding box, `bb`) and the quadrilateral's edge normals.
function quadMeetsBox(q, bb, box) {
  if (bb[2] < box.x || bb[0] > box.x + box.w || bb[3] < box.y || bb[1] > box.y + box.h) return false;
  for (let i = 0; i < 2; i++) {
    const nx = q[i + 1][1] - q[i][1], ny = q[i][0] - q[i + 1][0];
    let qlo = Infinity, qhi = -Infinity;
    for (const p of q) { const d = p[0] * nx + p[1] * ny; qlo = Math.min(qlo, d); qhi = Math.max(qhi, d); }
    const bx = [box.x * nx, (box.x + box.w) * nx], by = [box.y * ny, (box.y + box.h) * ny];
    const blo = Math.min(bx[0], bx[1]) + Math.min(by[0], by[1]), bhi = Math.max(bx[0], bx[1]) + Math.max(by[0], by[1]);
    if (qhi < blo || bhi < qlo) return false;
  }
  return true;
}

/** The screen bounding box [x0, y0, x1, y1] of each quadrilateral, worked out once per frame. */
function boundsOf(quads) {
  return quads.map((q) => {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const p of q) { x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]); }
    return [x0, y0, x1, y1];
  });
}

/**
 * Whether a label box lies inside the w × h canvas, clear of the overlays and of every
 * bench: `quads` are the benches' screen outlines, `overlays` the boxes over the canvas.
 */
export function labelFits(w, h, quads, overlays, box, bounds = boundsOf(quads)) {
  if (box.x < 4 || box.y < 4 || box.x + box.w > w - 4 || box.y + box.h > h - 4) return false;
  const grown = { x: box.x - LABEL_GAP, y: box.y - LABEL_GAP, w: box.w + 2 * LABEL_GAP, h: box.h + 2 * LABEL_GAP };
  if (overlays.some((o) => boxesMeet(o, grown))) return false;
  for (let i = 0; i < quads.length; i++) if (quadMeetsBox(quads[i], bounds[i], grown)) return false;
  return true;
}

/**
 * A free spot for a label boxW wide near `anchor` on a w × h canvas: `quads` are the
 * benches' screen outlines, `overlays` the boxes of what lies over the canvas.
 */
export function placeLabel(w, h, quads, overlays, boxW, anchor) {
  const bounds = boundsOf(quads);
  const reach = Math.hypot(w, h);
  for (let r = 28, ring = 0; r < reach; r += 14, ring++) {
    const n = 16;
    for (let k = 0; k < n; k++) {
      const a = (2 * Math.PI * (k + (ring % 2) / 2)) / n - Math.PI / 4;
      const box = { x: anchor[0] + r * Math.cos(a) - boxW / 2, y: anchor[1] - r * Math.sin(a) - LABEL_H / 2, w: boxW, h: LABEL_H };
      if (labelFits(w, h, quads, overlays, box, bounds)) return box;
    }
  }
  // Nowhere free (the dragon fills the view): the top right corner, over the drawing.
  return { x: w - boxW - 8, y: 8, w: boxW, h: LABEL_H };
}

// Where along a segment its number is tried (fractions of its length, middle first) and how
// far out from it, beyond the label's own half diagonal (CSS pixels).
const ALONG = [0.5, 0.35, 0.65, 0.2, 0.8, 0.08, 0.92];
const OUT = [3, 12, 24, 40, 64, 96, 140];

/** A route polyline's cumulative length at each of its points. */
function cumulative(xs, ys) {
  const s = new Float64Array(xs.length);
  for (let i = 1; i < xs.length; i++) s[i] = s[i - 1] + Math.hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1]);
  return s;
}

// The screen pieces of a polyline that may meet a box, kept once a piece is 1 px long, and
// only the pieces near the canvas.
function screenPieces(xs, ys, toScreen, w, h) {
  const pieces = [];
  let prev = null;
  for (let i = 0; i < xs.length; i++) {
    const p = toScreen(xs[i], ys[i]);
    if (prev && Math.abs(p[0] - prev[0]) + Math.abs(p[1] - prev[1]) < 1 && i < xs.length - 1) continue;
    if (prev) {
      const x0 = Math.min(prev[0], p[0]), x1 = Math.max(prev[0], p[0]), y0 = Math.min(prev[1], p[1]), y1 = Math.max(prev[1], p[1]);
      if (x1 >= -50 && y1 >= -50 && x0 <= w + 50 && y0 <= h + 50) pieces.push([prev[0], prev[1], p[0], p[1], x0, y0, x1, y1]);
    }
    prev = p;
  }
  return pieces;
}

// Whether the piece from (ax, ay) to (bx, by) crosses the box (Liang–Barsky clipping).
function pieceMeetsBox(q, box) {
  if (q[6] < box.x || q[4] > box.x + box.w || q[7] < box.y || q[5] > box.y + box.h) return false;
  const [ax, ay, bx, by] = q;
  const dx = bx - ax, dy = by - ay;
  let t0 = 0, t1 = 1;
  for (const [p, r] of [[-dx, ax - box.x], [dx, box.x + box.w - ax], [-dy, ay - box.y], [dy, box.y + box.h - ay]]) {
    if (p === 0) { if (r < 0) return false; continue; }
    const t = r / p;
    if (p < 0) { if (t > t1) return false; if (t > t0) t0 = t; } else { if (t < t0) return false; if (t < t1) t1 = t; }
  }
  return true;
}

/**
 * Boxes for the route's segment numbers on a w × h canvas, none meeting another: each is
 * tried at points along its segment (`ALONG`) on either side, offset normal to the route
 * by steps (`OUT`), and takes the first spot inside the canvas clear of the boxes already
 * placed and of `overlays`; of those, one also clear of the route's line when there is one.
 * `path` is the route polyline (x_m, y_m), `segments` the preview's segments (their
 * start_sigma_m, end_sigma_m), `widths` each number's text width, `toScreen` world to
 * screen. A number with no free spot at all (its segment off the canvas) gets no box:
 * `null` in its place.
 */
export function placeSegmentLabels(w, h, path, segments, widths, height, toScreen, overlays) {
  const xs = path.x_m, ys = path.y_m;
  if (!xs.length) return segments.map(() => null);
  const sigma = cumulative(xs, ys);
  const pieces = screenPieces(xs, ys, toScreen, w, h);
  // The point at distance s along the polyline, and the screen unit normal there.
  const at = (s) => {
    let lo = 0, hi = xs.length - 1;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (sigma[mid] <= s) lo = mid; else hi = mid; }
    const f = Math.min(Math.max((s - sigma[lo]) / (sigma[hi] - sigma[lo] || 1), 0), 1);
    const p = toScreen(xs[lo] + f * (xs[hi] - xs[lo]), ys[lo] + f * (ys[hi] - ys[lo]));
    const a = toScreen(xs[lo], ys[lo]), b = toScreen(xs[hi], ys[hi]);
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    return len > 0 ? [p[0], p[1], -(b[1] - a[1]) / len, (b[0] - a[0]) / len] : [p[0], p[1], 0, -1];
  };
  const placed = [];
  const clear = (box) => {
    const grown = { x: box.x - 2, y: box.y - 2, w: box.w + 4, h: box.h + 4 };
    return !placed.some((b) => b && boxesMeet(b, grown)) && !overlays.some((o) => boxesMeet(o, grown));
  };
  segments.forEach((seg, k) => {
    const bw = widths[k] + 4, bh = height;
    const reach = Math.hypot(bw, bh) / 2;
    const from = seg.start_sigma_m, to = seg.end_sigma_m;
    let fallback = null, chosen = null;
    search: for (const out of OUT) {
      for (const f of ALONG) {
        const [px, py, nx, ny] = at(from + f * (to - from));
        for (const side of [1, -1]) {
          const r = reach + out;
          const box = { x: px + side * nx * r - bw / 2, y: py + side * ny * r - bh / 2, w: bw, h: bh };
          if (box.x < 2 || box.y < 2 || box.x + box.w > w - 2 || box.y + box.h > h - 2 || !clear(box)) continue;
          if (!pieces.some((q) => pieceMeetsBox(q, box))) { chosen = box; break search; }
          if (!fallback) fallback = box;
        }
      }
      // Close to the segment and merely over the line beats far from it and clear.
      if (fallback && out >= 24) break;
    }
    placed.push(chosen || fallback);
  });
  return placed;
}
