// Where the closest pair's separation is written: in a box beside the dragon, never on it.
// Spots on rings around the pair, nearest first, are tried until a box touches no bench,
// lies inside the canvas (a phone's too) and clears the overlays (the legend, the status
// line); a leader line joins it to the pair.

const LABEL_H = 20, LABEL_GAP = 3;

function boxesMeet(a, b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// A convex quadrilateral (screen corners) against an axis-aligned box: separating axes are
// the box's two and the quadrilateral's edge normals.
function quadMeetsBox(q, box) {
  const xs = q.map((p) => p[0]), ys = q.map((p) => p[1]);
  if (Math.max(...xs) < box.x || Math.min(...xs) > box.x + box.w) return false;
  if (Math.max(...ys) < box.y || Math.min(...ys) > box.y + box.h) return false;
  const corners = [[box.x, box.y], [box.x + box.w, box.y], [box.x + box.w, box.y + box.h], [box.x, box.y + box.h]];
  for (let i = 0; i < 2; i++) {
    const nx = q[i + 1][1] - q[i][1], ny = q[i][0] - q[i + 1][0];
    const proj = (p) => p[0] * nx + p[1] * ny;
    const qa = q.map(proj), ba = corners.map(proj);
    if (Math.max(...qa) < Math.min(...ba) || Math.max(...ba) < Math.min(...qa)) return false;
  }
  return true;
}

/**
 * A free spot for a label boxW wide near `anchor` on a w × h canvas: `quads` are the
 * benches' screen outlines, `overlays` the boxes of what lies over the canvas.
 */
export function placeLabel(w, h, quads, overlays, boxW, anchor) {
  const fits = (box) => {
    if (box.x < 4 || box.y < 4 || box.x + box.w > w - 4 || box.y + box.h > h - 4) return false;
    const grown = { x: box.x - LABEL_GAP, y: box.y - LABEL_GAP, w: box.w + 2 * LABEL_GAP, h: box.h + 2 * LABEL_GAP };
    return !overlays.some((o) => boxesMeet(o, grown)) && !quads.some((q) => quadMeetsBox(q, grown));
  };
  const reach = Math.hypot(w, h);
  for (let r = 28, ring = 0; r < reach; r += 14, ring++) {
    const n = 16;
    for (let k = 0; k < n; k++) {
      const a = (2 * Math.PI * (k + (ring % 2) / 2)) / n - Math.PI / 4;
      const box = { x: anchor[0] + r * Math.cos(a) - boxW / 2, y: anchor[1] - r * Math.sin(a) - LABEL_H / 2, w: boxW, h: LABEL_H };
      if (fits(box)) return box;
    }
  }
  // Nowhere free (the dragon fills the view): the top right corner, over the drawing.
  return { x: w - boxW - 8, y: 8, w: boxW, h: LABEL_H };
}
