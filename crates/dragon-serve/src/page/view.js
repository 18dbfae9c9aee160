// The view of the canvas: which part of the plane it shows (the page state's `view`, a
// centre in metres and a scale in CSS pixels per metre), the canvas's size, the two ways
// between the plane and the canvas's pixels, fitting the route in view and zooming about a
// point. A bench's outline on the plane is here too, for the drawing and the pointer alike.

import * as draw from "./draw.js";

/** Bench `b`'s four corners (counterclockwise, m) in formation `f` of dragon `dragon`. */
export function benchCorners(dragon, f, b) {
  return draw.benchOutline(f.x_m[b], f.y_m[b], f.x_m[b + 1], f.y_m[b + 1], dragon.hole_offset_m, dragon.width_m / 2);
}

/**
 * The view of `canvas` kept in `state.view`; `legend` is the overlay over the canvas that
 * labels must clear.
 */
export function createView(canvas, legend, state) {
  // The canvas size in CSS pixels, measured again only when the canvas is resized: reading
  // the layout in every animation frame would force a layout of the whole page each time.
  let measured = null;
  let overlays = null;
  const resized = new ResizeObserver(() => { measured = null; overlays = null; });
  for (const el of [canvas, legend]) resized.observe(el);

  function size() {
    if (measured) return measured;
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    measured = { w, h, dpr };
    return measured;
  }

  // A new device pixel ratio (the page zoomed, the window moved to another screen): the
  // canvas is measured again.
  function followDpr() {
    if (measured && measured.dpr !== (window.devicePixelRatio || 1)) measured = null;
  }

  function screenView() {
    const { w, h } = size();
    return draw.centredView(w, h, state.view.cx, state.view.cy, state.view.scale);
  }

  function worldToScreen(x, y) {
    const { w, h } = size();
    const v = state.view;
    return [w / 2 + (x - v.cx) * v.scale, h / 2 - (y - v.cy) * v.scale];
  }

  function screenToWorld(px, py) {
    const { w, h } = size();
    const v = state.view;
    return [v.cx + (px - w / 2) / v.scale, v.cy - (py - h / 2) / v.scale];
  }

  // The route in view (the designer's preview while designing, else the motion's route),
  // with its hall when it has one.
  function fit() {
    if (!state.info) return;
    const { x_m, y_m } = state.motion === "route" && state.preview ? state.preview.path : state.info.route;
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let i = 0; i < x_m.length; i++) {
      x0 = Math.min(x0, x_m[i]); x1 = Math.max(x1, x_m[i]);
      y0 = Math.min(y0, y_m[i]); y1 = Math.max(y1, y_m[i]);
    }
    if (!Number.isFinite(x0)) { x0 = -10; x1 = 10; y0 = -10; y1 = 10; }
    // On a route with a hall (a `[venue]` of the configuration), the hall's walls too.
    const hall = state.motion === "route" ? state.extra.venue : null;
    if (hall && hall.width_m > 0 && hall.depth_m > 0) {
      x0 = Math.min(x0, 0); x1 = Math.max(x1, hall.width_m);
      y0 = Math.min(y0, 0); y1 = Math.max(y1, hall.depth_m);
    }
    const pad = 2;
    const { w, h } = size();
    state.view.cx = (x0 + x1) / 2;
    state.view.cy = (y0 + y1) / 2;
    state.view.scale = Math.min(w / (x1 - x0 + 2 * pad), h / (y1 - y0 + 2 * pad));
  }

  // Zoomed by `factor` about the canvas point (px, py), which stays where it is.
  function zoomAt(px, py, factor) {
    const [wx, wy] = screenToWorld(px, py);
    const v = state.view;
    v.scale = Math.min(Math.max(v.scale * factor, 0.2), 5000);
    const [nx, ny] = screenToWorld(px, py);
    v.cx += wx - nx;
    v.cy += wy - ny;
  }

  // The box of the legend over the canvas (the status line is under it), measured again
  // only when it or the canvas is resized (measuring forces a layout).
  function overlayBoxes() {
    if (overlays) return overlays;
    const c = canvas.getBoundingClientRect();
    overlays = [legend].map((el) => {
      const r = el.getBoundingClientRect();
      return { x: r.left - c.left, y: r.top - c.top, w: r.width, h: r.height };
    });
    return overlays;
  }

  return { size, followDpr, screenView, worldToScreen, screenToWorld, fit, zoomAt, overlayBoxes };
}
