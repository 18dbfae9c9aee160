// The pointer on the canvas: one pointer pans (and a tap without moving picks a bench, or
// lets the picked one go), two pinch to zoom, the wheel zooms about the pointer. The bench
// under the pointer is the page state's `hover`, the tapped one `pinned`; the tooltip
// states its name and both its handles' positions and speeds.

import { benchCorners } from "./view.js";

/** The bench (0-based) of the formation drawn that holds canvas point (px, py), or null. */
function benchAt(state, view, px, py) {
  const f = state.frame;
  if (!f || !state.info) return null;
  const [x, y] = view.screenToWorld(px, py);
  for (let b = 0; b < f.x_m.length - 1; b++) {
    const c = benchCorners(state.info.dragon, f, b);
    let inside = true;
    for (let i = 0; i < 4 && inside; i++) {
      const [x0, y0] = c[i], [x1, y1] = c[(i + 1) % 4];
      inside = (x1 - x0) * (y - y0) - (y1 - y0) * (x - x0) >= 0; // counterclockwise corners
    }
    if (inside) return b;
  }
  return null;
}

// The tooltip of bench `b` beside canvas point (px, py), inside `wrap`; hidden for null.
function showTooltip(state, tip, wrap, b, px, py) {
  const f = state.frame;
  if (b === null || !f) { tip.hidden = true; return; }
  const names = state.info.handle_names;
  const handle = (k) => `handle ${k} (${names[k]}): (${f.x_m[k].toFixed(6)}, ${f.y_m[k].toFixed(6)}) m, ${f.speed_m_s[k].toFixed(6)} m/s`;
  tip.textContent = `bench ${b + 1}: ${state.info.names[b]}\nfront ${handle(b)}\nrear  ${handle(b + 1)}`;
  tip.hidden = false;
  const box = wrap.getBoundingClientRect();
  tip.style.left = `${Math.min(px + 14, box.width - tip.offsetWidth - 4)}px`;
  tip.style.top = `${Math.min(py + 14, box.height - tip.offsetHeight - 4)}px`;
}

/**
 * The pointer's handlers on `canvas`, moving `view` (from view.js) and setting
 * `state.hover` and `state.pinned`; `tip` is the tooltip, inside `wrap`.
 */
export function attachPointer(canvas, tip, wrap, state, view) {
  let drag = null;
  const pointers = new Map();
  let pinch = null;
  function pinchState() {
    const [a, b] = [...pointers.values()];
    return { d: Math.hypot(a.x - b.x, a.y - b.y) || 1, x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
  }
  canvas.addEventListener("pointerdown", (e) => {
    pointers.set(e.pointerId, { x: e.offsetX, y: e.offsetY });
    canvas.setPointerCapture(e.pointerId);
    if (pointers.size === 2) { pinch = pinchState(); drag = null; return; }
    drag = { x: e.offsetX, y: e.offsetY, moved: false };
    canvas.classList.add("dragging");
  });
  canvas.addEventListener("pointermove", (e) => {
    if (pointers.has(e.pointerId)) pointers.set(e.pointerId, { x: e.offsetX, y: e.offsetY });
    if (pinch && pointers.size === 2) {
      const now = pinchState();
      view.zoomAt(now.x, now.y, now.d / pinch.d);
      state.view.cx -= (now.x - pinch.x) / state.view.scale;
      state.view.cy += (now.y - pinch.y) / state.view.scale;
      pinch = now;
      return;
    }
    if (drag) {
      const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
      state.view.cx -= dx / state.view.scale;
      state.view.cy += dy / state.view.scale;
      drag.x = e.offsetX; drag.y = e.offsetY;
      return;
    }
    state.hover = benchAt(state, view, e.offsetX, e.offsetY);
    if (state.pinned === null) showTooltip(state, tip, wrap, state.hover, e.offsetX, e.offsetY);
  });
  canvas.addEventListener("pointercancel", (e) => { pointers.delete(e.pointerId); pinch = null; drag = null; });
  canvas.addEventListener("pointerup", (e) => {
    pointers.delete(e.pointerId);
    if (pinch) { pinch = null; drag = null; return; }
    canvas.classList.remove("dragging");
    if (drag && !drag.moved) {
      const b = benchAt(state, view, e.offsetX, e.offsetY);
      state.pinned = b === state.pinned ? null : b;
      showTooltip(state, tip, wrap, state.pinned, e.offsetX, e.offsetY);
    }
    drag = null;
  });
  canvas.addEventListener("pointerleave", () => {
    state.hover = null;
    if (state.pinned === null) tip.hidden = true;
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    view.zoomAt(e.offsetX, e.offsetY, Math.exp(-e.deltaY * 0.0015));
  }, { passive: false });
}
