// The dragon on a canvas: the drawing shared by the explorer of `dragon serve` and the
// self-contained animation page of `dragon animate`, written once. An ES module; the
// animation page inlines it ahead of its own script in one module script, the explorer
// imports it from its server.
//
// A view maps world metres to canvas pixels: X = ox + s·x, Y = oy − s·y (y up in the world,
// down on the canvas). A bench's outline is its board: the segment between its two handles,
// prolonged by `overhang_m` beyond each (the hole's offset from the board's end) and
// `halfWidth_m` to each side, corners counterclockwise from front left.

/** The view with the world point (cx, cy) at the centre of a w × h canvas, s px per metre. */
export function centredView(w, h, cx, cy, s) {
  return { ox: w / 2 - cx * s, oy: h / 2 + cy * s, s };
}

/** The view that fits the world box [x0, y0, x1, y1] into w × h with a margin in pixels. */
export function fittedView(w, h, box, marginPx) {
  const wx = Math.max(box[2] - box[0], 1e-9), wy = Math.max(box[3] - box[1], 1e-9);
  const s = Math.min((w - 2 * marginPx) / wx, (h - 2 * marginPx) / wy);
  return centredView(w, h, (box[0] + box[2]) / 2, (box[1] + box[3]) / 2, s);
}

/** The four corners of the board between front handle (fx, fy) and rear handle (rx, ry). */
export function benchOutline(fx, fy, rx, ry, overhang_m, halfWidth_m) {
  let ax = fx - rx, ay = fy - ry;
  const len = Math.hypot(ax, ay) || 1;
  ax /= len; ay /= len;
  const nx = -ay, ny = ax;
  const Fx = fx + ax * overhang_m, Fy = fy + ay * overhang_m;
  const Rx = rx - ax * overhang_m, Ry = ry - ay * overhang_m;
  return [
    [Fx + nx * halfWidth_m, Fy + ny * halfWidth_m], [Rx + nx * halfWidth_m, Ry + ny * halfWidth_m],
    [Rx - nx * halfWidth_m, Ry - ny * halfWidth_m], [Fx - nx * halfWidth_m, Fy - ny * halfWidth_m],
  ];
}

/** Begin a path along a world outline (a list of [x, y]) and close it. */
export function traceOutline(ctx, view, corners) {
  ctx.beginPath();
  for (let i = 0; i < corners.length; i++) {
    const x = view.ox + view.s * corners[i][0], y = view.oy - view.s * corners[i][1];
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  ctx.closePath();
}

/** Stroke a polyline given as interleaved world coordinates [x0, y0, x1, y1, ...]. */
export function strokePolyline(ctx, view, xy, colour, widthPx, dash) {
  if (xy.length < 4) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = widthPx;
  if (dash) ctx.setLineDash(dash);
  ctx.beginPath();
  ctx.moveTo(view.ox + view.s * xy[0], view.oy - view.s * xy[1]);
  for (let i = 2; i < xy.length; i += 2) ctx.lineTo(view.ox + view.s * xy[i], view.oy - view.s * xy[i + 1]);
  ctx.stroke();
  if (dash) ctx.setLineDash([]);
}

/** Stroke a circle of radius r_m metres about the world point (x, y). */
export function strokeCircle(ctx, view, x, y, r_m, colour, widthPx, dash) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = widthPx;
  if (dash) ctx.setLineDash(dash);
  ctx.beginPath();
  ctx.arc(view.ox + view.s * x, view.oy - view.s * y, r_m * view.s, 0, 2 * Math.PI);
  ctx.stroke();
  if (dash) ctx.setLineDash([]);
}

/** A dot of radiusPx pixels at the world point (x, y); stroked too when `edge` is given. */
export function markPoint(ctx, view, x, y, radiusPx, fill, edge) {
  ctx.beginPath();
  ctx.arc(view.ox + view.s * x, view.oy - view.s * y, radiusPx, 0, 2 * Math.PI);
  if (fill) { ctx.fillStyle = fill; ctx.fill(); }
  if (edge) { ctx.strokeStyle = edge; ctx.stroke(); }
}

/** Add a closed world outline (a list of [x, y]) to the path being built (a context or a Path2D), as a subpath. */
export function addOutline(path, view, corners) {
  const x0 = view.ox + view.s * corners[0][0], y0 = view.oy - view.s * corners[0][1];
  path.moveTo(x0, y0);
  for (let i = 1; i < corners.length; i++) path.lineTo(view.ox + view.s * corners[i][0], view.oy - view.s * corners[i][1]);
  path.lineTo(x0, y0);
}

/**
 * Every bench: `outline(b)` gives bench b's corners, `fill(b)` and `edge(b)` its colours.
 * The benches of one colour are traced into one path and filled (tail first) in a single
 * call, and every edge of one colour is stroked in a single call after all the fills: a few
 * dozen canvas calls for a dragon of hundreds of benches instead of two per bench, which is
 * what keeps a long dragon at the display's frame rate. Two boards overlap only about their
 * shared handle, where all edges are drawn over all fills.
 */
export function drawBenches(ctx, view, benches, outline, fill, edge, widthPx) {
  const fills = new Map(), edges = new Map();
  const add = (map, colour, b) => {
    const list = map.get(colour);
    if (list) list.push(b); else map.set(colour, [b]);
  };
  const corners = new Array(benches);
  for (let b = benches - 1; b >= 0; b--) {
    corners[b] = outline(b);
    add(fills, fill(b), b);
    add(edges, edge(b), b);
  }
  for (const [colour, list] of fills) {
    ctx.beginPath();
    for (const b of list) addOutline(ctx, view, corners[b]);
    ctx.fillStyle = colour;
    ctx.fill();
  }
  ctx.lineWidth = widthPx;
  for (const [colour, list] of edges) {
    ctx.beginPath();
    for (const b of list) addOutline(ctx, view, corners[b]);
    ctx.strokeStyle = colour;
    ctx.stroke();
  }
}

/** Outline the benches listed (0-based) in one colour, in one stroke: contacts, a picked bench. */
export function outlineBenches(ctx, view, list, outline, colour, widthPx) {
  if (!list.length) return;
  ctx.beginPath();
  for (const b of list) addOutline(ctx, view, outline(b));
  ctx.strokeStyle = colour;
  ctx.lineWidth = widthPx;
  ctx.stroke();
}

/** An axis-aligned world box, stroked, with an optional dash. */
export function strokeBox(ctx, view, box, colour, widthPx, dash) {
  const x = view.ox + view.s * box[0], y = view.oy - view.s * box[3];
  ctx.strokeStyle = colour;
  ctx.lineWidth = widthPx;
  if (dash) ctx.setLineDash(dash);
  ctx.strokeRect(x, y, (box[2] - box[0]) * view.s, (box[3] - box[1]) * view.s);
  if (dash) ctx.setLineDash([]);
}
