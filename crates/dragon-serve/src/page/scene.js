// The canvas drawing: the route's hall (a `[venue]`: walls, obstacles, clearance, door), the
// route, the designer's preview with its start, joins, end and segment numbers, the
// footprint, the venue fields' hall and the chain jump's handle, drawn once into a
// layer while the view and the answers stay the same; over it, every frame, the benches in
// their speed colours, the pairs in contact in red, the closest pair in orange with its
// separation in a box beside it, and the bench under the pointer.

import * as draw from "./draw.js";
import { speedColour } from "./colours.js";
import { placeLabel, labelFits, placeSegmentLabels } from "./label.js";
import { benchCorners } from "./view.js";
import { frameContacts } from "./frames.js";
import { currentPerformance } from "./perform.js";
import { venue } from "./venue.js";

const SEGMENT_LABEL_H = 13;

// The hall's colours: the floor, the walls, the obstacles, the clearance kept from both,
// and the door.
const FLOOR = "#f7f5ef", WALL = "#1a202c", OBSTACLE = "#a0aec0", CLEARANCE = "#a0aec0", DOOR = "#d69e2e";

// Where the door of `hall` lies: its two ends on the wall that holds its middle, or null.
function doorEnds(hall) {
  const e = hall.entrance;
  if (!e) return null;
  const half = e.width_m / 2, eps = 1e-9;
  if (Math.abs(e.y_m) < eps || Math.abs(e.y_m - hall.depth_m) < eps) return [[e.x_m - half, e.y_m], [e.x_m + half, e.y_m]];
  if (Math.abs(e.x_m) < eps || Math.abs(e.x_m - hall.width_m) < eps) return [[e.x_m, e.y_m - half], [e.x_m, e.y_m + half]];
  return null;
}

/**
 * The hall of a `[venue]` table drawn on `g` through `toScreen` at `scale` px per metre:
 * its floor inside the walls, the walls, each obstacle (a circle { x_m, y_m, radius_m } or a
 * rectangle { x_m, y_m, width_m, depth_m } from its corner of least x and y), the clearance
 * kept from walls and obstacles dashed, and the door on its wall. Returns what was drawn,
 * in the canvas's CSS pixels.
 */
function drawHall(g, toScreen, scale, hall) {
  const c = hall.clearance_m === undefined ? 1 : hall.clearance_m;
  const [x0, y0] = toScreen(0, hall.depth_m);
  const walls = { x: x0, y: y0, w: hall.width_m * scale, h: hall.depth_m * scale };
  g.fillStyle = FLOOR;
  g.fillRect(walls.x, walls.y, walls.w, walls.h);
  // The clearance is floor the dragon keeps off: only what lies inside the walls is drawn.
  g.save();
  g.beginPath();
  g.rect(walls.x, walls.y, walls.w, walls.h);
  g.clip();
  g.setLineDash([5, 4]);
  g.strokeStyle = CLEARANCE;
  g.lineWidth = 1;
  if (2 * c < Math.min(hall.width_m, hall.depth_m)) {
    g.strokeRect(walls.x + c * scale, walls.y + c * scale, walls.w - 2 * c * scale, walls.h - 2 * c * scale);
  }
  const obstacles = [];
  for (const o of hall.obstacles || []) {
    g.beginPath();
    if (o.radius_m !== undefined) {
      const [x, y] = toScreen(o.x_m, o.y_m);
      g.arc(x, y, (o.radius_m + c) * scale, 0, 2 * Math.PI);
      obstacles.push({ kind: "circle", x, y, r: o.radius_m * scale });
    } else {
      const [x, y] = toScreen(o.x_m, o.y_m + o.depth_m);
      g.roundRect(x - c * scale, y - c * scale, (o.width_m + 2 * c) * scale, (o.depth_m + 2 * c) * scale, c * scale);
      obstacles.push({ kind: "rect", x, y, w: o.width_m * scale, h: o.depth_m * scale });
    }
    g.stroke();
  }
  g.restore();
  g.fillStyle = OBSTACLE;
  g.strokeStyle = WALL;
  g.lineWidth = 1;
  for (const o of obstacles) {
    g.beginPath();
    if (o.kind === "circle") g.arc(o.x, o.y, o.r, 0, 2 * Math.PI);
    else g.rect(o.x, o.y, o.w, o.h);
    g.fill();
    g.stroke();
  }
  g.lineWidth = 3;
  g.strokeRect(walls.x, walls.y, walls.w, walls.h);
  let entrance = null;
  const door = doorEnds(hall);
  if (door) {
    const [a, b] = door.map(([x, y]) => toScreen(x, y));
    g.strokeStyle = DOOR;
    g.lineWidth = 5;
    g.beginPath(); g.moveTo(...a); g.lineTo(...b); g.stroke();
    entrance = { x0: a[0], y0: a[1], x1: b[0], y1: b[1] };
  }
  return { walls, obstacles, entrance };
}

function interleaved(path) {
  const xy = new Float64Array(2 * path.x_m.length);
  for (let i = 0; i < path.x_m.length; i++) { xy[2 * i] = path.x_m[i]; xy[2 * i + 1] = path.y_m[i]; }
  return xy;
}

/** The drawing of `state` on `canvas`, through `view` (from view.js). */
export function createScene(canvas, state, view) {
  const ctx = canvas.getContext("2d");
  const { size, screenView, worldToScreen, overlayBoxes } = view;
  const corners = (f, b) => benchCorners(state.info.dragon, f, b);

  // The route, the preview, the footprint and the venue change only with the view and the
  // answers: drawn once into a layer.
  const layer = document.createElement("canvas");
  let layerKey = "";
  // The segment numbers' boxes as last drawn, { text, x, y, w, h } in the canvas's CSS
  // pixels (one per number drawn; a segment off the canvas has none): what the browser
  // tests read, through explorer.segmentLabels(), to see that no two overlap.
  let segmentLabels = [];
  let routeXy = null, routeXyOf = null, previewXy = null, previewXyOf = null;
  // The hall of the configuration's `[venue]` as last drawn (see drawHall), or null: what
  // the browser tests read, through explorer.hall(), with the pixels there.
  let hallDrawn = null;
  function background(w, h, dpr) {
    const v = state.view;
    const p = currentPerformance(state);
    const key = `${w}x${h}@${dpr} ${v.cx} ${v.cy} ${v.scale} ${state.generation} ${state.previewVersion} ${state.performVersion} ${state.motion} ${JSON.stringify(venue())} ${state.jumpPoint}`;
    if (key === layerKey) return layer;
    layerKey = key;
    layer.width = canvas.width;
    layer.height = canvas.height;
    const g = layer.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = "#ffffff";
    g.fillRect(0, 0, w, h);
    const sv = screenView();
    // The route's hall, under everything else.
    const hall = state.motion === "route" ? state.config.venue : null;
    hallDrawn = hall ? drawHall(g, worldToScreen, v.scale, hall) : null;
    const designing = state.motion === "route" && state.designed && state.preview;
    if (!designing) draw.strokeCircle(g, sv, 0, 0, state.info.turn_radius_m, "#b8c0cc", 1, [6, 5]);
    if (routeXyOf !== state.info) { routeXy = interleaved(state.info.route); routeXyOf = state.info; }
    draw.strokePolyline(g, sv, routeXy, designing ? "#d3d8e0" : "#9aa3b2", 1);
    if (designing) {
      if (previewXyOf !== state.preview) { previewXy = interleaved(state.preview.path); previewXyOf = state.preview; }
      draw.strokePolyline(g, sv, previewXy, "#4a5568", 1.6);
      const pv = state.preview;
      if (pv.segments.length) draw.markPoint(g, sv, pv.segments[0].start.x_m, pv.segments[0].start.y_m, 5, "#00c040", "#006020");
      for (const j of pv.joins) draw.markPoint(g, sv, j.position.x_m, j.position.y_m, 3, "#ffffff", "#4a5568");
      if (pv.segments.length) { const e = pv.segments[pv.segments.length - 1].end; draw.markPoint(g, sv, e.x_m, e.y_m, 4, "#4a5568"); }
      // Each segment's number beside it, none over another (see label.js).
      g.fillStyle = "#4a5568";
      g.font = "11px DejaVu Sans, sans-serif";
      g.textBaseline = "middle";
      g.textAlign = "center";
      const texts = pv.segments.map((s, k) => String(k + 1));
      const boxes = placeSegmentLabels(w, h, pv.path, pv.segments, texts.map((t) => g.measureText(t).width),
        SEGMENT_LABEL_H, worldToScreen, overlayBoxes());
      segmentLabels = [];
      boxes.forEach((box, k) => {
        if (!box) return;
        g.fillText(texts[k], box.x + box.w / 2, box.y + box.h / 2 + 0.5);
        segmentLabels.push({ text: texts[k], x: box.x, y: box.y, w: box.w, h: box.h });
      });
      g.textBaseline = "alphabetic";
      g.textAlign = "start";
    } else {
      segmentLabels = [];
    }
    if (p) {
      const f = p.footprint;
      const box = [f.min_x_m, f.min_y_m, f.max_x_m, f.max_y_m];
      draw.strokeBox(g, sv, box, "#2b6cb0", 1.2, [4, 3]);
      const [x0, y0] = worldToScreen(f.min_x_m, f.max_y_m);
      g.fillStyle = "#2b6cb0";
      g.font = "12px DejaVu Sans, sans-serif";
      g.fillText(`footprint ${(f.max_x_m - f.min_x_m).toFixed(2)} × ${(f.max_y_m - f.min_y_m).toFixed(2)} m`, x0 + 2, y0 - 4);
      const hall = venue();
      if (hall) {
        const cx = (f.min_x_m + f.max_x_m) / 2, cy = (f.min_y_m + f.max_y_m) / 2;
        const fits = f.max_x_m - f.min_x_m + 2 * hall.c <= hall.w && f.max_y_m - f.min_y_m + 2 * hall.c <= hall.d;
        draw.strokeBox(g, sv, [cx - hall.w / 2, cy - hall.d / 2, cx + hall.w / 2, cy + hall.d / 2], fits ? "#2f855a" : "#c53030", 2);
        const [hx, hy] = worldToScreen(cx - hall.w / 2, cy - hall.d / 2);
        g.fillStyle = fits ? "#2f855a" : "#c53030";
        g.fillText(`hall ${hall.w} × ${hall.d} m`, hx + 2, hy + 14);
      }
      if (state.jumpPoint) {
        const [jx, jy] = worldToScreen(...state.jumpPoint);
        g.strokeStyle = "#d97706";
        g.lineWidth = 3;
        g.beginPath(); g.moveTo(jx - 7, jy - 7); g.lineTo(jx + 7, jy + 7); g.moveTo(jx + 7, jy - 7); g.lineTo(jx - 7, jy + 7); g.stroke();
      }
    }
    return layer;
  }

  function render() {
    const { w, h, dpr } = size();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (!state.info) {
      ctx.fillStyle = "#ffffff";
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      return;
    }
    ctx.drawImage(background(w, h, dpr), 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    state.drawnPreview = state.motion === "route" && state.designed ? state.preview : null;
    const f = state.frame;
    if (!f) return;
    const sv = screenView();
    const benches = f.x_m.length - 1;
    const lineW = Math.max(0.5, Math.min(1.5, state.view.scale * 0.02));
    const outline = (b) => corners(f, b);
    draw.drawBenches(ctx, sv, benches, outline,
      (b) => (b === 0 ? "#00c040" : speedColour(0.5 * (f.speed_m_s[b] + f.speed_m_s[b + 1]))),
      (b) => (b === 0 ? "#006020" : "#3c4454"), lineW);
    // Contacts in red.
    const touching = [];
    for (const c of frameContacts(state, f)) for (const b of c.benches) touching.push(b - 1);
    draw.outlineBenches(ctx, sv, touching, outline, "#e00000", Math.max(2, lineW * 2));
    // The closest pair: both outlines in orange, a link between their nearest corners, and
    // the separation.
    if (f.closest) {
      const [a, b] = f.closest.benches.map((k) => k - 1);
      const colour = f.closest.separation_m < 0 ? "#e00000" : "#ff8c00";
      const ca = corners(f, a), cb = corners(f, b);
      draw.outlineBenches(ctx, sv, [a, b], outline, colour, 2.5);
      let best = null;
      for (const p of ca) for (const q of cb) {
        const d = Math.hypot(p[0] - q[0], p[1] - q[1]);
        if (best === null || d < best[0]) best = [d, p, q];
      }
      const [pa, pb] = [worldToScreen(...best[1]), worldToScreen(...best[2])];
      ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(...pa); ctx.lineTo(...pb); ctx.stroke();
      drawClosestLabel(f, `${(f.closest.separation_m * 100).toFixed(1)} cm`, colour,
        [(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2]);
    } else {
      closestLabel = null;
    }
    // The bench under the pointer.
    const sel = state.pinned !== null ? state.pinned : state.hover;
    if (sel !== null && sel < benches) draw.outlineBenches(ctx, sv, [sel], outline, "#111", 2.5);
  }

  // The closest pair's label, kept while the frame and the view stay the same.
  let closestLabel = null;
  let closestKey = "";

  function drawClosestLabel(f, text, colour, anchor) {
    ctx.font = "bold 13px DejaVu Sans, sans-serif";
    const boxW = Math.ceil(ctx.measureText(text).width) + 12;
    const v = state.view;
    const key = `${f.time_s} ${v.cx} ${v.cy} ${v.scale} ${state.generation} ${size().w}x${size().h} ${text}`;
    if (key !== closestKey || !closestLabel) {
      closestKey = key;
      const quads = [];
      for (let b = 0; b < f.x_m.length - 1; b++) quads.push(corners(f, b).map(([x, y]) => worldToScreen(x, y)));
      // The label keeps its place beside the pair from frame to frame while that stays
      // free, so that it does not jump about while playing (and no new place is searched for).
      const { w, h } = size(), overlays = overlayBoxes();
      const kept = closestLabel && closestLabel.anchor && closestLabel.w === boxW && {
        x: closestLabel.x + anchor[0] - closestLabel.anchor[0], y: closestLabel.y + anchor[1] - closestLabel.anchor[1], w: boxW, h: closestLabel.h,
      };
      closestLabel = kept && labelFits(w, h, quads, overlays, kept) ? kept : placeLabel(w, h, quads, overlays, boxW, anchor);
      closestLabel.anchor = anchor;
    }
    const box = closestLabel;
    const bx = Math.min(Math.max(anchor[0], box.x), box.x + box.w);
    const by = Math.min(Math.max(anchor[1], box.y), box.y + box.h);
    ctx.strokeStyle = colour;
    ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(anchor[0], anchor[1]); ctx.lineTo(bx, by); ctx.stroke();
    ctx.fillStyle = "rgba(255, 255, 255, 0.95)";
    ctx.fillRect(box.x, box.y, box.w, box.h);
    ctx.strokeRect(box.x, box.y, box.w, box.h);
    ctx.fillStyle = colour;
    ctx.textBaseline = "middle";
    ctx.fillText(text, box.x + 6, box.y + box.h / 2 + 1);
    ctx.textBaseline = "alphabetic";
  }

  return {
    render,
    closestLabel: () => closestLabel && { ...closestLabel },
    segmentLabels: () => segmentLabels.map((b) => ({ ...b })),
    hall: () => hallDrawn && JSON.parse(JSON.stringify(hallDrawn)),
  };
}
