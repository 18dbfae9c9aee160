// The route designer's answers: every edit previewed at once (/api/route, the path and the
// segment lengths), then the performance of the route in force checked (/api/perform: the
// span, the contact windows, a chain jump, the head-speed limit, the footprint) and stated
// under the designer. A performance is shown only for the route it is of; anything older
// is never shown. The handle that cannot follow at a chain jump is found where it stood a
// moment before, for the drawing to mark.

import { post, Latest } from "./api.js";
import { baseConfig } from "./form.js";
import { showVenue } from "./venue.js";

const $ = (id) => document.getElementById(id);

/**
 * The performance answer that may be shown: the one of the route in force, which is also
 * the designer's last valid route when the designer is in use.
 */
export function currentPerformance(state) {
  if (state.motion !== "route" || !state.perform) return null;
  const route = state.perform.route;
  if (route !== JSON.stringify(state.config.route || null)) return null;
  if (state.designed && route !== state.previewRoute) return null;
  return state.perform.value;
}

/**
 * The designer's answers kept in `state`: `designer` is the segment cards, `clock` the
 * scrubber's marks (from clock.js), `onPreviewed()` is called after each valid preview, for
 * the formation to follow once the typing pauses.
 */
export function createPerformance(state, designer, clock, onPreviewed) {
  const previews = new Latest();
  const performs = new Latest();

  function useRoute() {
    if (!state.designed) state.designed = true;
    if (state.motion !== "route") { state.motion = "route"; $("motion").value = "route"; }
  }

  // Every edit: the route previewed at once (the answer is drawn on the next animation
  // frame), the formation and the performance after the typing pauses.
  async function designChanged() {
    useRoute();
    state.timings.changedAt = performance.now();
    const route = designer.table();
    const text = JSON.stringify(route);
    const r = await previews.run("route", { config: baseConfig(state.extra), route });
    if (!r) return; // a newer edit has taken over
    designer.clearErrors();
    if (r.error) {
      state.previewError = { route: text, message: r.error.message, key: r.error.key };
      if (!designer.markError(r.error.key, r.error.message)) $("global-msg").textContent = r.error.message;
      $("route-length").textContent = state.preview ? `${$("route-length").dataset.valid} (last valid route)` : "";
      return;
    }
    state.previewError = null;
    state.preview = r.value;
    state.previewRoute = text;
    state.previewVersion += 1;
    state.timings.previewArrivedAt = performance.now();
    designer.showLengths(r.value.segments);
    const label = `length ${r.value.length_m.toFixed(9)} m, ${r.value.segments.length} segments`;
    $("route-length").textContent = label;
    $("route-length").dataset.valid = label;
    showPerformance();
    clock.placeTimeline();
    onPreviewed();
  }

  // An edit the designer refuses (an emptied card, half-typed text): nothing is asked of
  // the server, a preview still on its way is dropped, and the last valid path stays drawn.
  function designRefused(problems) {
    useRoute();
    previews.cancel();
    state.previewError = { route: JSON.stringify(designer.table()), message: problems[0].message, key: problems[0].key };
    $("route-length").textContent = state.preview ? `${$("route-length").dataset.valid} (last valid route)` : "";
  }

  async function checkPerformance(config) {
    const route = JSON.stringify(config.route || null);
    $("perform-summary").classList.add("busy");
    let r = null;
    // A busy server (503) is asked again a moment later, as long as the route is still this one.
    for (let attempt = 0; attempt < 6; attempt++) {
      r = await performs.run("perform", { config }, { timeoutMs: 90000 });
      if (!r || !r.error || r.error.status !== 503 || attempt === 5) break;
      const seq = r.seq;
      await new Promise((resolve) => setTimeout(resolve, 500 * (attempt + 1)));
      if (!performs.current(seq)) return;
    }
    if (!r) return;
    $("perform-summary").classList.remove("busy");
    if (r.error) {
      state.perform = null;
      state.performError = { route, message: r.error.message };
    } else {
      state.perform = { route, value: r.value };
      state.performError = null;
      state.performVersion += 1;
      // The perform document has the first contact: no second search for the mark.
      state.firstContact = r.value.first_contact;
      clock.placeContactMark();
      findJumpPoint();
    }
    showPerformance();
    clock.placeTimeline();
    state.timings.performShownAt = performance.now();
  }

  // The performance as the page states it, only for the route now in force.
  function showPerformance() {
    const box = $("perform-summary");
    const current = JSON.stringify(state.config.route || null);
    const p = currentPerformance(state);
    box.dataset.route = p ? state.perform.route : "";
    if (!p && state.performError && state.performError.route === current && (!state.designed || current === state.previewRoute)) {
      box.textContent = state.performError.message;
      box.classList.add("error");
      return;
    }
    box.classList.remove("error");
    if (!p) { box.textContent = state.motion === "route" ? "checking the performance…" : ""; showVenue(p); return; }
    const lines = [];
    lines.push(`performance: ${p.benches} benches at ${p.head_speed_m_s} m/s, t = ${p.time_s[0].toFixed(2)} … ${p.time_s[1].toFixed(2)} s, route ${p.length_m.toFixed(3)} m`);
    lines.push(p.contacts.length
      ? `${p.contacts.length} contact window${p.contacts.length > 1 ? "s" : ""}: ${p.contacts.slice(0, 4).map((c) => `${c.from_s.toFixed(2)}–${c.to_s.toFixed(2)} s (benches ${c.benches[0]} & ${c.benches[1]})`).join(", ")}${p.contacts.length > 4 ? ", …" : ""}`
      : "no contact");
    if (p.chain_jump) lines.push(`the chain cannot follow at t = ${p.chain_jump.time_s.toFixed(3)} s (handle ${p.chain_jump.handle})`);
    const limit = p.head_speed_limit_m_s;
    if (limit !== null && limit !== undefined) {
      const over = p.head_speed_m_s > limit;
      lines.push(`head-speed limit ${limit.toFixed(4)} m/s (handles ≤ ${p.max_handle_speed_m_s} m/s)${over ? ": the head speed is over it" : ""}`);
      $("speed-limit").textContent = `head-speed limit ${limit.toFixed(4)} m/s`;
      $("speed-limit").classList.toggle("over", over);
    }
    const f = p.footprint;
    lines.push(`footprint ${(f.max_x_m - f.min_x_m).toFixed(2)} × ${(f.max_y_m - f.min_y_m).toFixed(2)} m`);
    box.textContent = lines.join("\n");
    showVenue(p);
  }

  // The handle that cannot follow, where it stood a moment before the jump.
  async function findJumpPoint() {
    state.jumpPoint = null;
    const p = state.perform && state.perform.value;
    if (!p || !p.chain_jump) return;
    const generation = state.generation;
    const t = Math.max(p.chain_jump.time_s - 0.05, p.time_s[0]);
    try {
      const r = await post("formation", { config: state.config, motion: "route", times_s: [t] });
      if (generation !== state.generation) return;
      const f = r.frames[0], h = p.chain_jump.handle;
      state.jumpPoint = [f.x_m[h], f.y_m[h]];
      state.performVersion += 1;
    } catch (e) { /* the mark on the scrubber stays */ }
  }

  return { designChanged, designRefused, checkPerformance, showPerformance };
}
