// Where the closest pair's separation is written: in a box beside the dragon, never on it.
// Spots on rings around the pair, nearest first, are tried until a box touches no bench,
// lies inside the canvas (a phone's too) and clears the overlays (the legend, the status
// line); a leader line joins it to the pair.

const LABEL_H = 20, LABEL_GAP = 3;

function boxesMeet(a, b) {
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
