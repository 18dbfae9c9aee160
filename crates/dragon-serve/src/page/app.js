// bench-dragon explorer and route designer: draws the formation the server computes for
// the current time, plays it, and keeps the configuration form, the route designer, the
// answers, the performance checks and the downloads in step. Everything comes from this
// page's own server (no network beyond it). The modules: `api.js` (requests, the latest of
// a stream), `draw.js` (the canvas drawing, shared with `dragon animate`'s page),
// `colours.js` (speed colours), `label.js` (the closest pair's label), `designer.js` (the
// segment cards), `examples.js` (built-in figures), `toml.js` (the downloads' TOML),
// `ahead.js` (the formations fetched ahead of the clock while playing), `drum.js` (the tempo
// plan's click on every beat).

import { post, Latest, download } from "./api.js";
import * as draw from "./draw.js";
import { updateScale, speedColour, drawLegend } from "./colours.js";
import { placeLabel, labelFits, placeSegmentLabels } from "./label.js";
import { Designer } from "./designer.js";
import { BUILT_IN } from "./examples.js";
import { toToml } from "./toml.js";
import { FramesAhead, FRAMES_PER_S } from "./ahead.js";
import { Drum } from "./drum.js";

// ---- the configuration form: every key of [dragon], [coil], [turn] ------------------------
const FIELDS = {
  dragon: [
    ["benches", "benches (head + body + tail)", 223, "int"],
    ["head_length_m", "head board length (m)", 3.41],
    ["body_length_m", "body board length (m)", 2.2],
    ["width_m", "board width (m)", 0.3],
    ["hole_offset_m", "hole to board end (m)", 0.275],
  ],
  coil: [
    ["pitch_m", "spiral pitch (m)", 0.55],
    ["start_turn", "start turn (θ₀ = 2π·n)", 16],
    ["head_speed_m_s", "head speed (m/s)", 1.0],
    ["duration_s", "Q1 table: last time (s)", 300],
    ["step_s", "Q1 table: step (s)", 1],
  ],
  turn: [
    ["radius_m", "turnaround circle radius (m)", 4.5],
    ["pitch_m", "spiral pitch (m)", 1.7],
    ["ratio", "arc radius ratio r₁/r₂", 2.0],
    ["head_speed_m_s", "head speed (m/s)", 1.0],
    ["from_s", "Q4 table: from (s)", -100],
    ["to_s", "Q4 table: to (s)", 100],
    ["step_s", "Q4 table: step (s)", 1],
    ["max_handle_speed_m_s", "Q5 handle speed limit (m/s)", 2.0],
  ],
};

const $ = (id) => document.getElementById(id);
const canvas = $("view");
const ctx = canvas.getContext("2d");

const state = {
  config: {},          // the configuration in force (last accepted by the server)
  extra: {},           // tables beyond the form and the route (animate, tempo) from a file
  motion: "coil",
  info: null,          // /api/motion: span, route polyline, names, dimensions
  frame: null,         // the last formation drawn
  time_s: 0,
  playing: false,
  rate: 10,
  firstContact: null,
  view: { cx: 0, cy: 0, scale: 20 },
  generation: 0,       // bumps on every accepted change; late replies are dropped
  applySeq: 0,         // the latest configuration sent to /api/motion
  inflight: false,
  wanted: null,        // a time asked for while a request was in flight
  hover: null,         // bench index under the pointer (0-based)
  pinned: null,
  ready: false,
  rafCount: 0,
  drawn: 0,            // frames actually redrawn (something had changed)
  // The route designer.
  designed: false,     // the designer's route is the one in force
  preview: null,       // the last valid /api/route answer, drawn
  previewRoute: null,  // the route (JSON text) it is of
  previewVersion: 0,
  previewError: null,
  perform: null,       // { route, value }: the last /api/perform answer, for route `route`
  performVersion: 0,
  performError: null,
  jumpPoint: null,     // where the handle stood just before the chain jump
  tempo: null,         // the tempo plan (profile, sections, beats) while playing at its tempo
  planTime_s: 0,
  timings: { changedAt: 0, previewShownAt: 0, performShownAt: 0 },
};

// ---- building the form --------------------------------------------------------------------
for (const table of Object.keys(FIELDS)) {
  const box = document.querySelector(`.fields[data-table="${table}"]`);
  for (const [key, label, value] of FIELDS[table]) {
    const full = `${table}.${key}`;
    const id = `f-${table}-${key}`;
    const div = document.createElement("div");
    div.className = "field";
    div.innerHTML = `<label for="${id}">${label}</label>` +
      `<input id="${id}" type="number" step="any" inputmode="decimal" data-key="${full}" value="${value}">` +
      `<div class="msg" data-msg="${full}"></div>`;
    box.appendChild(div);
  }
}

// The form's tables and the other tables of a loaded file, without the route.
function baseConfig() {
  const config = {};
  for (const table of Object.keys(FIELDS)) {
    config[table] = {};
    for (const [key, , , kind] of FIELDS[table]) {
      const input = document.querySelector(`input[data-key="${table}.${key}"]`);
      const text = input.value.trim();
      if (text === "") continue; // an empty field is the contest value
      const v = Number(text);
      config[table][key] = kind === "int" && Number.isInteger(v) ? v : (Number.isFinite(v) ? v : text);
    }
  }
  for (const [k, v] of Object.entries(state.extra)) if (k !== "route") config[k] = v;
  return config;
}

// The whole configuration: with the designer's route once it is in force (while a card
// holds a field the page refuses, the last route the server accepted).
function formConfig() {
  const config = baseConfig();
  if (state.designed) {
    config.route = designer.problems().length && state.previewRoute ? JSON.parse(state.previewRoute) : designer.table();
  }
  return config;
}

function setForm(config) {
  for (const table of Object.keys(FIELDS)) {
    for (const [key] of FIELDS[table]) {
      const input = document.querySelector(`input[data-key="${table}.${key}"]`);
      const v = config[table] && config[table][key];
      if (v !== undefined) input.value = String(v);
    }
  }
}

// ---- messages next to the field the server names ------------------------------------------
function clearMessages() {
  document.querySelectorAll("#config-form [data-msg]").forEach((m) => (m.textContent = ""));
  document.querySelectorAll("#config-form input.invalid").forEach((i) => i.classList.remove("invalid"));
  $("global-msg").textContent = "";
}

// `key` is the API's own "key" field: the configuration key at fault, when one is.
function showError(message, apiKey) {
  const key = (apiKey || "").replace(/^config\./, "");
  if (key.startsWith("route") && designer.markError(key, message)) return;
  const plain = key.replace(/\[\d+\]/g, "");
  const target = document.querySelector(`[data-msg="${plain}"]`);
  const input = document.querySelector(`input[data-key="${plain}"]`);
  if (input) input.classList.add("invalid");
  (target || $("global-msg")).textContent = message;
}

// ---- applying a configuration -------------------------------------------------------------
let debounce = null;
let answersTimer = null;
function scheduleApply(ms = 120) {
  clearTimeout(debounce);
  debounce = setTimeout(() => applyConfig(formConfig(), true), ms);
}

function withoutRoute(config) {
  const { route, ...rest } = config;
  void route;
  return JSON.stringify(rest);
}

async function applyConfig(config, keepTime, restore) {
  const seq = ++state.applySeq;
  let info;
  try {
    info = await post("motion", { config, motion: state.motion });
  } catch (e) {
    if (seq !== state.applySeq) return false;
    clearMessages();
    showError(e.message, e.key);
    return false;
  }
  if (seq !== state.applySeq) return false; // a newer configuration was sent meanwhile
  clearMessages();
  const first = state.info === null;
  const sameMotion = state.info && state.info.motion === info.motion;
  const answersChanged = withoutRoute(config) !== withoutRoute(state.config) || first;
  const configChanged = JSON.stringify(config) !== JSON.stringify(state.config);
  state.config = config;
  state.info = info;
  state.generation += 1;
  state.firstContact = null;
  state.frame = null;
  ahead.clear();
  const [from, to] = info.span_s;
  const scrub = $("scrubber");
  scrub.min = from;
  scrub.max = to;
  if (restore && Number.isFinite(restore.time_s)) state.time_s = Math.min(Math.max(restore.time_s, from), to);
  else if (!keepTime || state.time_s < from || state.time_s > to) {
    state.time_s = sameMotion ? Math.min(Math.max(state.time_s, from), to) : from;
  }
  updateTimeUi();
  if (restore && restore.view) Object.assign(state.view, restore.view);
  else if (first || !sameMotion) fit();
  drawLegend();
  requestFrame(state.time_s);
  // On a route the performance check finds the first contact too.
  if (state.motion === "route") $("contact-mark").hidden = true;
  else findFirstContact();
  placeTimeline();
  if (state.motion === "route") checkPerformance(config);
  // The tempo plan is of the configuration in force: a new one is planned.
  if (configChanged && $("tempo-play").checked) setTempo(true);
  if ($("auto-answers").checked && answersChanged) {
    // Answers take up to a few seconds: wait until the typing stops.
    clearTimeout(answersTimer);
    answersTimer = setTimeout(computeAnswers, first ? 0 : 400);
  }
  return true;
}

async function findFirstContact() {
  const generation = state.generation;
  const mark = $("contact-mark");
  mark.hidden = true;
  try {
    const r = await post("first-contact", { config: state.config, motion: state.motion });
    if (generation !== state.generation) return;
    state.firstContact = r.first_contact;
    placeContactMark();
  } catch (e) {
    if (generation === state.generation) $("global-msg").textContent = e.message;
  }
}

// Where time t lies on the scrubber, in pixels from its left edge: the thumb's centre
// travels over the width less the thumb's own (16 px).
function scrubberX(t) {
  const [from, to] = state.info.span_s;
  const w = $("scrubber").clientWidth;
  return 8 + ((t - from) / (to - from)) * (w - 16);
}

function placeContactMark() {
  const mark = $("contact-mark");
  const c = state.firstContact;
  if (!c || !state.info) { mark.hidden = true; return; }
  mark.style.left = `${scrubberX(c.time_s)}px`;
  mark.title = `first contact at t = ${c.time_s.toFixed(6)} s: benches ${c.benches[0]} and ${c.benches[1]}`;
  mark.hidden = false;
}

// ---- the route designer: live preview, then the performance checked -----------------------
const designer = new Designer($("designer"), designChanged, designRefused);
const previews = new Latest();
const performs = new Latest();

function useRoute() {
  if (!state.designed) state.designed = true;
  if (state.motion !== "route") { state.motion = "route"; $("motion").value = "route"; }
}

// Every edit: the route previewed at once (the answer is drawn on the next animation frame),
// the formation and the performance after the typing pauses.
async function designChanged() {
  useRoute();
  state.timings.changedAt = performance.now();
  const route = designer.table();
  const text = JSON.stringify(route);
  const r = await previews.run("route", { config: baseConfig(), route });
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
  placeTimeline();
  scheduleApply(250);
}

// An edit the designer refuses (an emptied card, half-typed text): nothing is asked of the
// server, a preview still on its way is dropped, and the last valid path stays drawn.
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
    placeContactMark();
    findJumpPoint();
  }
  showPerformance();
  placeTimeline();
  state.timings.performShownAt = performance.now();
}

// The performance as the page states it, only for the route now in force.
function showPerformance() {
  const box = $("perform-summary");
  const current = JSON.stringify(state.config.route || null);
  const p = currentPerformance();
  box.dataset.route = p ? state.perform.route : "";
  if (!p && state.performError && state.performError.route === current && (!state.designed || current === state.previewRoute)) {
    box.textContent = state.performError.message;
    box.classList.add("error");
    return;
  }
  box.classList.remove("error");
  if (!p) { box.textContent = state.motion === "route" ? "checking the performance…" : ""; showVenue(); return; }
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
  showVenue();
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

// Contact windows as red spans on the scrubber, chain jumps as marks on it.
function placeTimeline() {
  const spans = $("contact-spans");
  spans.innerHTML = "";
  const p = currentPerformance();
  if (!p || !state.info) return;
  for (const c of p.contacts) {
    const el = document.createElement("div");
    el.className = "contact-span";
    const a = scrubberX(c.from_s), b = scrubberX(c.to_s);
    el.style.left = `${a}px`;
    el.style.width = `${Math.max(b - a, 1)}px`;
    el.title = `contact ${c.from_s.toFixed(3)}–${c.to_s.toFixed(3)} s: benches ${c.benches[0]} and ${c.benches[1]}`;
    el.dataset.fromS = c.from_s;
    el.dataset.toS = c.to_s;
    el.addEventListener("click", () => { setPlaying(false); setTime(c.from_s); });
    spans.appendChild(el);
  }
  if (p.chain_jump) {
    const el = document.createElement("div");
    el.className = "jump-mark";
    el.style.left = `${scrubberX(p.chain_jump.time_s)}px`;
    el.title = `chain jump at t = ${p.chain_jump.time_s.toFixed(3)} s (handle ${p.chain_jump.handle})`;
    el.addEventListener("click", () => { setPlaying(false); setTime(p.chain_jump.time_s - 0.05); });
    spans.appendChild(el);
  }
}

// ---- the venue: does the footprint, with clearance, fit the hall? -------------------------
function venue() {
  const w = Number($("venue-width").value), d = Number($("venue-depth").value);
  const c = Number($("venue-clearance").value) || 0;
  if (!(w > 0 && d > 0)) return null;
  return { w, d, c };
}

function showVenue() {
  const msg = $("venue-msg");
  const v = venue();
  const p = currentPerformance();
  if (!v) { msg.textContent = ""; return; }
  if (!p) { msg.textContent = `hall ${v.w} × ${v.d} m: waiting for the footprint`; msg.className = "msg note"; return; }
  const f = p.footprint;
  const fw = f.max_x_m - f.min_x_m + 2 * v.c, fd = f.max_y_m - f.min_y_m + 2 * v.c;
  const fits = fw <= v.w && fd <= v.d;
  const turned = fd <= v.w && fw <= v.d;
  msg.className = fits ? "msg ok" : "msg";
  msg.textContent = fits
    ? `fits: the footprint with ${v.c} m clearance is ${fw.toFixed(2)} × ${fd.toFixed(2)} m in the ${v.w} × ${v.d} m hall`
    : `does not fit: the footprint with ${v.c} m clearance is ${fw.toFixed(2)} × ${fd.toFixed(2)} m, the hall ${v.w} × ${v.d} m` +
      (turned ? " (it would fit turned by 90°)" : "");
}

// ---- formations ---------------------------------------------------------------------------
async function requestFrame(time_s) {
  if (state.inflight) { state.wanted = time_s; return; }
  state.inflight = true;
  const generation = state.generation;
  try {
    const r = await post("formation", { config: state.config, motion: state.motion, times_s: [time_s] });
    if (generation === state.generation && !state.playing) showFrame(r.frames[0]);
  } catch (e) {
    if (generation === state.generation) $("global-msg").textContent = e.message;
  } finally {
    state.inflight = false;
    if (state.wanted !== null) {
      const t = state.wanted;
      state.wanted = null;
      requestFrame(t);
    }
  }
}

// A formation becomes the one drawn: the speed scale and the status line follow it.
function showFrame(frame) {
  state.frame = frame;
  updateScale(state.info.head_speed_m_s, frame.speed_m_s);
  state.ready = true;
  updateStatus();
}

// While playing, the formations come from blocks fetched ahead of the clock, one per
// display frame at the playing rate (or along the tempo plan's clock).
const ahead = new FramesAhead(async (times_s) => {
  const generation = state.generation;
  const r = await post("formation", { config: state.config, motion: state.motion, times_s });
  if (generation !== state.generation) throw new Error("a newer configuration");
  return r.frames;
});

function nextTimes(after_s, n) {
  const end = state.info.span_s[1];
  const times = [];
  if (state.tempo && state.motion === "route") {
    const tau0 = planTimeAt(after_s), step = state.rate / FRAMES_PER_S;
    for (let k = 1; k <= n; k++) {
      const t = Math.min(motionTimeAtPlan(Math.min(tau0 + k * step, state.tempo.duration_s)), end);
      if (t > after_s && (!times.length || t > times[times.length - 1])) times.push(t);
    }
  } else {
    for (let k = 1; k <= n; k++) {
      const t = Math.min(after_s + (k * state.rate) / FRAMES_PER_S, end);
      if (t > after_s && (!times.length || t > times[times.length - 1])) times.push(t);
    }
  }
  return times;
}

function benchLabel(b) {
  const names = state.info ? state.info.names : [];
  return `${b} (${names[b - 1] || ""})`;
}

// The pairs in contact at frame `f`, from the one contact answer: on a route the contact
// windows of the performance (`dragon perform`) that hold the frame's time, on the coil
// question 2's first contact once it has happened (the coil ends there). Never a rule of the
// page's own, so the page shows the contacts the answers report.
function frameContacts(f) {
  if (state.motion === "route") {
    const p = currentPerformance();
    return p ? p.contacts.filter((c) => c.from_s <= f.time_s && f.time_s <= c.to_s) : [];
  }
  const c = state.firstContact;
  return c && f.time_s >= c.time_s ? [c] : [];
}

function updateStatus() {
  const f = state.frame;
  if (!f) return;
  const contacts = frameContacts(f);
  $("closest-label").textContent = f.closest
    ? `closest pair: benches ${benchLabel(f.closest.benches[0])} and ${benchLabel(f.closest.benches[1])}, ${f.closest.separation_m >= 0 ? "gap" : "overlap"} ${Math.abs(f.closest.separation_m).toFixed(4)} m`
    : "closest pair: none";
  $("contact-label").textContent = contacts.length
    ? `CONTACT: ${contacts.slice(0, 3).map((c) => `${benchLabel(c.benches[0])} × ${benchLabel(c.benches[1])}`).join(", ")}${contacts.length > 3 ? ` and ${contacts.length - 3} more` : ""}`
    : "";
}

// ---- time ---------------------------------------------------------------------------------
function setTime(t) {
  if (!state.info) return;
  const [from, to] = state.info.span_s;
  state.time_s = Math.min(Math.max(t, from), to);
  ahead.clear();
  if (state.tempo) {
    state.planTime_s = planTimeAt(state.time_s);
    if (state.playing && tempoActive()) drum.start(state.planTime_s, state.rate);
    showBeat();
  }
  updateTimeUi();
  requestFrame(state.time_s);
}

// The tempo plan's clock set to plan time `tau` (s from the plan's start): the dragon is
// placed where the plan has the head then.
function setPlanTime(tau) {
  if (!state.tempo || !state.info) return;
  state.planTime_s = Math.min(Math.max(tau, 0), state.tempo.duration_s);
  state.time_s = Math.min(motionTimeAtPlan(state.planTime_s), state.info.span_s[1]);
  ahead.clear();
  if (state.playing && tempoActive()) drum.start(state.planTime_s, state.rate);
  showBeat();
  updateTimeUi();
  requestFrame(state.time_s);
}

function updateTimeUi() {
  $("scrubber").value = state.time_s;
  $("time-label").textContent = `t = ${state.time_s.toFixed(2)} s`;
}

function tableStep() {
  const table = state.motion === "coil" ? state.config.coil : state.config.turn;
  return (table && table.step_s) || 1;
}

function setPlaying(on) {
  const was = state.playing;
  state.playing = on;
  $("play").textContent = on ? "pause" : "play";
  ahead.clear();
  if (on && state.info && state.time_s >= state.info.span_s[1]) setTime(state.info.span_s[0]);
  if (on && state.tempo) state.planTime_s = planTimeAt(state.time_s);
  if (on && tempoActive()) drum.start(state.planTime_s, state.rate);
  else drum.stop();
  // Stopped: the formation at the very time the clock stopped at.
  if (was && !on && state.info) requestFrame(state.time_s);
}

// ---- playing at the tempo plan's tempo ----------------------------------------------------
// The plan gives the head's station at each of its times; the formation API places the
// dragon on the constant-speed clock, on which the head is at station σ at
// t = from_s + (σ − σ_from) / v. Between the plan's stations (2 cm apart by default) the
// station is interpolated linearly in time.
function interpolate(xs, ys, x) {
  if (x <= xs[0]) return ys[0];
  const n = xs.length;
  if (x >= xs[n - 1]) return ys[n - 1];
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (xs[mid] <= x) lo = mid; else hi = mid; }
  const f = (x - xs[lo]) / (xs[hi] - xs[lo] || 1);
  return ys[lo] + f * (ys[hi] - ys[lo]);
}

function motionTimeAtPlan(tau) {
  const p = state.tempo;
  const station = interpolate(p.time_s, p.station_m, tau);
  return state.info.span_s[0] + (station - p.span_m[0]) / state.info.head_speed_m_s;
}

function planTimeAt(t) {
  const p = state.tempo;
  const station = p.span_m[0] + (t - state.info.span_s[0]) * state.info.head_speed_m_s;
  return interpolate(p.station_m, p.time_s, station);
}

// The plan's time against the constant speed's, from its saving (1 − plan / constant):
// "4.3 % shorter", or "3.6 % longer" when starting and stopping at rest cost more than the
// plan gains.
function tempoChange(saving) {
  return `${Math.abs(100 * saving).toFixed(1)} % ${saving < 0 ? "longer" : "shorter"}`;
}

// The drum: a click on every beat of the plan played, through the Web Audio API.
const drum = new Drum();
drum.onRestart = () => state.planTime_s;
let tempoSeq = 0;

// Whether the page plays at the tempo plan's tempo now (a route, a plan in).
function tempoActive() {
  return !!state.tempo && state.motion === "route";
}

// The section holding plan time `tau`: the last one begun by then.
function sectionAt(sections, tau) {
  let k = 0;
  while (k + 1 < sections.length && sections[k + 1].from_s <= tau) k += 1;
  return k;
}

// The plan's tempo at plan time `tau`, BPM: the current section's, or on the exact plan the
// head's speed then, 60·v / stride.
function bpmAt(tau) {
  const p = state.tempo;
  if (p.sections) return p.sections[sectionAt(p.sections, tau)].beats_per_minute;
  return (60 * interpolate(p.time_s, p.speed, tau)) / p.stride_m;
}

// The current section's tempo and the bar and beat the head has come to: beat n (from 0)
// sounds when the head has come n strides from the span's start, bar 1 is beats 0 to
// beats_per_bar − 1.
function showBeat() {
  const p = state.tempo;
  const label = $("beat-label");
  if (!p || state.motion !== "route") { label.textContent = ""; return; }
  const tau = state.planTime_s;
  const station = interpolate(p.time_s, p.station_m, tau);
  const beat = Math.max(0, Math.floor((station - p.span_m[0]) / p.stride_m));
  const bar = Math.floor(beat / p.beats_per_bar) + 1, inBar = (beat % p.beats_per_bar) + 1;
  const where = p.sections ? `section ${sectionAt(p.sections, tau) + 1}/${p.sections.length}: ` : "";
  label.textContent = `${where}${bpmAt(tau).toFixed(1)} BPM · bar ${bar}, beat ${inBar}`;
}

// The plan asked for: the exact plan (null), "auto" or a number of sections.
function sectionsAsked() {
  const v = $("tempo-sections").value;
  return v === "" ? null : v === "auto" ? "auto" : Number(v);
}

async function setTempo(on) {
  const msg = $("tempo-msg");
  const seq = ++tempoSeq;
  state.tempo = null;
  drum.clearPlan();
  ahead.clear();
  $("tempo-label").textContent = "";
  $("beat-label").textContent = "";
  $("tempo-sections-info").textContent = "";
  if (!on) { msg.textContent = ""; return; }
  msg.className = "msg note";
  msg.textContent = "planning the tempo…";
  const sections = sectionsAsked();
  try {
    const body = { config: state.config };
    if (sections !== null) body.sections = sections;
    const d = await post("tempo", body, { timeoutMs: 120000 });
    if (seq !== tempoSeq) return; // a newer plan was asked for meanwhile
    const station_m = new Float64Array(d.profile.length), time_s = new Float64Array(d.profile.length), speed = new Float64Array(d.profile.length);
    d.profile.forEach((row, i) => { station_m[i] = row.station_m; time_s[i] = row.time_s; speed[i] = row.head_speed_m_s; });
    const stride_m = d.drum.stride_m, beats_per_bar = d.drum.beats_per_bar;
    // The plan's time at every beat: when the head has come a whole number of strides.
    const count = Math.floor((d.span_m[1] - d.span_m[0]) / stride_m) + 1;
    const beats = new Float64Array(count);
    for (let n = 0; n < count; n++) beats[n] = interpolate(station_m, time_s, d.span_m[0] + n * stride_m);
    state.tempo = {
      station_m, time_s, speed, span_m: d.span_m, duration_s: d.time_s, constant: d.constant,
      sections: d.sections, exact_time_s: d.exact_time_s, stride_m, beats_per_bar, beats,
    };
    drum.setPlan(beats, beats_per_bar, bpmAt);
    state.planTime_s = planTimeAt(state.time_s);
    ahead.clear();
    const constant = `instead of ${d.constant.time_s.toFixed(1)} s at a constant ${d.constant.head_speed_m_s.toFixed(4)} m/s (${tempoChange(d.saving)})`;
    if (d.sections) {
      const n = d.sections.length;
      msg.textContent = `tempo plan in ${n} section${n > 1 ? "s" : ""}${sections === "auto" ? " (auto)" : ""}: ${d.time_s.toFixed(3)} s (the exact plan ${d.exact_time_s.toFixed(3)} s) ${constant}`;
      $("tempo-sections-info").textContent = d.sections.map((c, k) =>
        `${k + 1}. ${c.from_s.toFixed(1)}–${c.to_s.toFixed(1)} s: ${c.beats_per_minute.toFixed(1)} BPM (${c.head_speed_m_s.toFixed(3)} m/s)`).join("\n");
    } else {
      msg.textContent = `tempo plan: ${d.time_s.toFixed(1)} s ${constant}`;
    }
    showBeat();
    if (state.playing && tempoActive()) drum.start(state.planTime_s, state.rate);
  } catch (e) {
    if (seq !== tempoSeq) return;
    msg.className = "msg";
    msg.textContent = e.message;
    $("tempo-play").checked = false;
  }
}

// ---- view ---------------------------------------------------------------------------------
// The canvas size in CSS pixels, measured again only when the canvas is resized: reading
// the layout in every animation frame would force a layout of the whole page each time.
let measured = null;
let overlays = null;
const resized = new ResizeObserver(() => { measured = null; overlays = null; });
for (const el of [canvas, $("legend")]) resized.observe(el);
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

function fit() {
  if (!state.info) return;
  const { x_m, y_m } = state.motion === "route" && state.preview ? state.preview.path : state.info.route;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let i = 0; i < x_m.length; i++) {
    x0 = Math.min(x0, x_m[i]); x1 = Math.max(x1, x_m[i]);
    y0 = Math.min(y0, y_m[i]); y1 = Math.max(y1, y_m[i]);
  }
  if (!Number.isFinite(x0)) { x0 = -10; x1 = 10; y0 = -10; y1 = 10; }
  const pad = 2;
  const { w, h } = size();
  state.view.cx = (x0 + x1) / 2;
  state.view.cy = (y0 + y1) / 2;
  state.view.scale = Math.min(w / (x1 - x0 + 2 * pad), h / (y1 - y0 + 2 * pad));
  placeContactMark();
}

function zoomAt(px, py, factor) {
  const [wx, wy] = screenToWorld(px, py);
  const v = state.view;
  v.scale = Math.min(Math.max(v.scale * factor, 0.2), 5000);
  const [nx, ny] = screenToWorld(px, py);
  v.cx += wx - nx;
  v.cy += wy - ny;
}

// ---- drawing ------------------------------------------------------------------------------
function benchCorners(f, b) {
  const d = state.info.dragon;
  return draw.benchOutline(f.x_m[b], f.y_m[b], f.x_m[b + 1], f.y_m[b + 1], d.hole_offset_m, d.width_m / 2);
}

function interleaved(path) {
  const xy = new Float64Array(2 * path.x_m.length);
  for (let i = 0; i < path.x_m.length; i++) { xy[2 * i] = path.x_m[i]; xy[2 * i + 1] = path.y_m[i]; }
  return xy;
}

// The route, the preview, the footprint and the venue change only with the view and the
// answers: drawn once into a layer.
const layer = document.createElement("canvas");
let layerKey = "";
// The segment numbers' boxes as last drawn, { text, x, y, w, h } in the canvas's CSS pixels
// (one per number drawn; a segment off the canvas has none): what the browser tests read,
// through explorer.segmentLabels(), to see that no two overlap.
let segmentLabels = [];
const SEGMENT_LABEL_H = 13;
let routeXy = null, routeXyOf = null, previewXy = null, previewXyOf = null;
function background(w, h, dpr) {
  const v = state.view;
  const p = currentPerformance();
  const key = `${w}x${h}@${dpr} ${v.cx} ${v.cy} ${v.scale} ${state.generation} ${state.previewVersion} ${state.performVersion} ${state.motion} ${JSON.stringify(venue())} ${state.jumpPoint}`;
  if (key === layerKey) return layer;
  layerKey = key;
  layer.width = canvas.width;
  layer.height = canvas.height;
  const g = layer.getContext("2d");
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.fillStyle = "#ffffff";
  g.fillRect(0, 0, w, h);
  const view = screenView();
  const designing = state.motion === "route" && state.designed && state.preview;
  if (!designing) draw.strokeCircle(g, view, 0, 0, state.info.turn_radius_m, "#b8c0cc", 1, [6, 5]);
  if (routeXyOf !== state.info) { routeXy = interleaved(state.info.route); routeXyOf = state.info; }
  draw.strokePolyline(g, view, routeXy, designing ? "#d3d8e0" : "#9aa3b2", 1);
  if (designing) {
    if (previewXyOf !== state.preview) { previewXy = interleaved(state.preview.path); previewXyOf = state.preview; }
    draw.strokePolyline(g, view, previewXy, "#4a5568", 1.6);
    const pv = state.preview;
    if (pv.segments.length) draw.markPoint(g, view, pv.segments[0].start.x_m, pv.segments[0].start.y_m, 5, "#00c040", "#006020");
    for (const j of pv.joins) draw.markPoint(g, view, j.position.x_m, j.position.y_m, 3, "#ffffff", "#4a5568");
    if (pv.segments.length) { const e = pv.segments[pv.segments.length - 1].end; draw.markPoint(g, view, e.x_m, e.y_m, 4, "#4a5568"); }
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
    draw.strokeBox(g, view, box, "#2b6cb0", 1.2, [4, 3]);
    const [x0, y0] = worldToScreen(f.min_x_m, f.max_y_m);
    g.fillStyle = "#2b6cb0";
    g.font = "12px DejaVu Sans, sans-serif";
    g.fillText(`footprint ${(f.max_x_m - f.min_x_m).toFixed(2)} × ${(f.max_y_m - f.min_y_m).toFixed(2)} m`, x0 + 2, y0 - 4);
    const hall = venue();
    if (hall) {
      const cx = (f.min_x_m + f.max_x_m) / 2, cy = (f.min_y_m + f.max_y_m) / 2;
      const fits = f.max_x_m - f.min_x_m + 2 * hall.c <= hall.w && f.max_y_m - f.min_y_m + 2 * hall.c <= hall.d;
      draw.strokeBox(g, view, [cx - hall.w / 2, cy - hall.d / 2, cx + hall.w / 2, cy + hall.d / 2], fits ? "#2f855a" : "#c53030", 2);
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

// The performance answer that may be shown: the one of the route in force, which is also
// the designer's last valid route when the designer is in use. Anything older is never shown.
function currentPerformance() {
  if (state.motion !== "route" || !state.perform) return null;
  const route = state.perform.route;
  if (route !== JSON.stringify(state.config.route || null)) return null;
  if (state.designed && route !== state.previewRoute) return null;
  return state.perform.value;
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
  const view = screenView();
  const benches = f.x_m.length - 1;
  const lineW = Math.max(0.5, Math.min(1.5, state.view.scale * 0.02));
  const outline = (b) => benchCorners(f, b);
  draw.drawBenches(ctx, view, benches, outline,
    (b) => (b === 0 ? "#00c040" : speedColour(0.5 * (f.speed_m_s[b] + f.speed_m_s[b + 1]))),
    (b) => (b === 0 ? "#006020" : "#3c4454"), lineW);
  // Contacts in red.
  const touching = [];
  for (const c of frameContacts(f)) for (const b of c.benches) touching.push(b - 1);
  draw.outlineBenches(ctx, view, touching, outline, "#e00000", Math.max(2, lineW * 2));
  // The closest pair: both outlines in orange, a link between their nearest corners, and
  // the separation.
  if (f.closest) {
    const [a, b] = f.closest.benches.map((k) => k - 1);
    const colour = f.closest.separation_m < 0 ? "#e00000" : "#ff8c00";
    const ca = benchCorners(f, a), cb = benchCorners(f, b);
    draw.outlineBenches(ctx, view, [a, b], outline, colour, 2.5);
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
  if (sel !== null && sel < benches) draw.outlineBenches(ctx, view, [sel], outline, "#111", 2.5);
}

// ---- the closest pair's label, kept while the frame and the view stay the same -------------
let closestLabel = null;
let closestKey = "";

// The box of the legend over the canvas (the status line is under it), measured again only
// when it or the canvas is resized (measuring forces a layout).
function overlayBoxes() {
  if (overlays) return overlays;
  const c = canvas.getBoundingClientRect();
  overlays = ["legend"].map((id) => {
    const r = $(id).getBoundingClientRect();
    return { x: r.left - c.left, y: r.top - c.top, w: r.width, h: r.height };
  });
  return overlays;
}

function drawClosestLabel(f, text, colour, anchor) {
  ctx.font = "bold 13px DejaVu Sans, sans-serif";
  const boxW = Math.ceil(ctx.measureText(text).width) + 12;
  const v = state.view;
  const key = `${f.time_s} ${v.cx} ${v.cy} ${v.scale} ${state.generation} ${size().w}x${size().h} ${text}`;
  if (key !== closestKey || !closestLabel) {
    closestKey = key;
    const quads = [];
    for (let b = 0; b < f.x_m.length - 1; b++) quads.push(benchCorners(f, b).map(([x, y]) => worldToScreen(x, y)));
    // The label keeps its place beside the pair from frame to frame while that stays free,
    // so that it does not jump about while playing (and no new place is searched for).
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

// ---- hover / tap --------------------------------------------------------------------------
function benchAt(px, py) {
  const f = state.frame;
  if (!f || !state.info) return null;
  const [x, y] = screenToWorld(px, py);
  for (let b = 0; b < f.x_m.length - 1; b++) {
    const c = benchCorners(f, b);
    let inside = true;
    for (let i = 0; i < 4 && inside; i++) {
      const [x0, y0] = c[i], [x1, y1] = c[(i + 1) % 4];
      inside = (x1 - x0) * (y - y0) - (y1 - y0) * (x - x0) >= 0; // counterclockwise corners
    }
    if (inside) return b;
  }
  return null;
}

function showTooltip(b, px, py) {
  const tip = $("tooltip");
  const f = state.frame;
  if (b === null || !f) { tip.hidden = true; return; }
  const names = state.info.handle_names;
  const handle = (k) => `handle ${k} (${names[k]}): (${f.x_m[k].toFixed(6)}, ${f.y_m[k].toFixed(6)}) m, ${f.speed_m_s[k].toFixed(6)} m/s`;
  tip.textContent = `bench ${b + 1}: ${state.info.names[b]}\nfront ${handle(b)}\nrear  ${handle(b + 1)}`;
  tip.hidden = false;
  const wrap = $("canvas-wrap").getBoundingClientRect();
  tip.style.left = `${Math.min(px + 14, wrap.width - tip.offsetWidth - 4)}px`;
  tip.style.top = `${Math.min(py + 14, wrap.height - tip.offsetHeight - 4)}px`;
}

// One pointer pans (and a tap without moving picks a bench); two pinch to zoom.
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
    zoomAt(now.x, now.y, now.d / pinch.d);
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
  state.hover = benchAt(e.offsetX, e.offsetY);
  if (state.pinned === null) showTooltip(state.hover, e.offsetX, e.offsetY);
});
canvas.addEventListener("pointercancel", (e) => { pointers.delete(e.pointerId); pinch = null; drag = null; });
canvas.addEventListener("pointerup", (e) => {
  pointers.delete(e.pointerId);
  if (pinch) { pinch = null; drag = null; return; }
  canvas.classList.remove("dragging");
  if (drag && !drag.moved) {
    const b = benchAt(e.offsetX, e.offsetY);
    state.pinned = b === state.pinned ? null : b;
    showTooltip(state.pinned, e.offsetX, e.offsetY);
  }
  drag = null;
});
canvas.addEventListener("pointerleave", () => {
  state.hover = null;
  if (state.pinned === null) $("tooltip").hidden = true;
});
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  zoomAt(e.offsetX, e.offsetY, Math.exp(-e.deltaY * 0.0015));
}, { passive: false });

// ---- answers ------------------------------------------------------------------------------
const ANSWERS = {
  "collide": (d) => d.terminates === false
    ? `no contact: the head reaches the centre at ${d.reaches_centre_s.toFixed(3)} s`
    : `T = ${d.time_s.toFixed(6)} s, benches ${benchLabel(d.benches[0])} and ${benchLabel(d.benches[1])}`,
  "min-pitch": (d) => `p = ${d.pitch_m.toFixed(10)} m, benches ${d.benches[0]} and ${d.benches[1]}, head at r = ${d.head_r_m.toFixed(6)} m`,
  "turn": (d) => `L = ${d.length_m.toFixed(6)} m, radii ${d.radii_m[0].toFixed(6)} / ${d.radii_m[1].toFixed(6)} m`,
  "max-speed": (d) => `v = ${d.head_speed_m_s.toFixed(6)} m/s (ratio ${d.max_ratio.toFixed(6)} at handle ${d.handle}, t = ${d.time_s.toFixed(3)} s)`,
};

// One answer at a time (the server computes two at once anyway), each with a time limit,
// so the page never holds more than three connections and no row stays busy for ever. The
// questions are those of [coil] and [turn], so a change of the route alone asks none.
async function computeAnswers() {
  const generation = state.generation;
  const { route, ...config } = state.config;
  void route;
  const rows = Object.keys(ANSWERS).map((endpoint) => {
    const row = document.querySelector(`.answer[data-answer="${endpoint}"]`);
    row.classList.add("busy");
    row.classList.remove("error");
    $(`ans-${endpoint}`).textContent = "computing…";
    return [endpoint, row];
  });
  for (const [endpoint, row] of rows) {
    if (generation !== state.generation) return;
    const value = $(`ans-${endpoint}`);
    try {
      const d = await post(endpoint, { config }, { timeoutMs: 60000 });
      if (generation !== state.generation) return;
      value.textContent = ANSWERS[endpoint](d);
    } catch (e) {
      if (generation !== state.generation) return;
      row.classList.add("error");
      value.textContent = e.name === "AbortError" ? `${endpoint}: no answer within 60 s` : e.message;
    }
    row.classList.remove("busy");
  }
}

// ---- downloads, made in memory ------------------------------------------------------------
function configToml() {
  return toToml(state.config, "bench-dragon configuration, from the live explorer: dragon --config this-file");
}

// The route file: the designer's [route] and the dragon that performs it, which
// `dragon perform --route route.toml` lays over its configuration as it is.
function routeToml() {
  const tables = { dragon: state.config.dragon || {}, route: state.config.route || designer.table() };
  return toToml(tables, "bench-dragon route, from the route designer: dragon perform --route route.toml");
}

// What was offered, for a check of the files (a PDF or workbook as its Blob).
const downloads = [];
function offer(name, blob, text) {
  downloads.push({ name, text, size: blob.size, blob });
  download(name, blob);
}

$("dl-toml").addEventListener("click", () => {
  const text = configToml();
  offer("config.toml", new Blob([text], { type: "application/toml" }), text);
});
$("dl-route").addEventListener("click", () => {
  const text = routeToml();
  offer("route.toml", new Blob([text], { type: "application/toml" }), text);
});
$("dl-perform").addEventListener("click", () => {
  const p = currentPerformance();
  if (!p) { $("dl-msg").textContent = "perform.json: the performance of this route is not in yet"; return; }
  const text = JSON.stringify(p, null, 2);
  offer("perform.json", new Blob([text], { type: "application/json" }), text);
});
$("dl-floor-plan").addEventListener("click", async () => {
  const button = $("dl-floor-plan");
  button.disabled = true;
  $("dl-msg").textContent = "";
  try {
    const blob = await post("floor-plan", { config: state.config }, { timeoutMs: 60000 });
    offer("floor-plan.pdf", blob, null);
  } catch (e) {
    $("dl-msg").textContent = e.message;
  } finally {
    button.disabled = false;
  }
});
document.querySelectorAll(".dl-xlsx").forEach((button) => {
  button.addEventListener("click", async () => {
    const name = button.dataset.name;
    button.disabled = true;
    $("dl-msg").textContent = "";
    try {
      const blob = await post("workbook", { config: state.config, name });
      offer(`${name}.xlsx`, blob, null);
    } catch (e) {
      $("dl-msg").textContent = e.message;
    } finally {
      button.disabled = false;
    }
  });
});

// ---- sharing: the whole state in the URL fragment -----------------------------------------
function encodeState() {
  const s = { c: baseConfig(), m: state.motion, v: { ...state.view }, t: state.time_s };
  if (state.designed) s.r = designer.table();
  if ($("tempo-sections").value) s.k = $("tempo-sections").value;
  const bytes = new TextEncoder().encode(JSON.stringify(s));
  let bin = "";
  for (const b of bytes) bin += String.fromCharCode(b);
  return "#s=" + btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function decodeState(hash) {
  const m = /^#s=([A-Za-z0-9_-]+)$/.exec(hash || "");
  if (!m) return null;
  try {
    const b64 = m[1].replace(/-/g, "+").replace(/_/g, "/");
    const bin = atob(b64 + "===".slice((b64.length + 3) % 4));
    const bytes = Uint8Array.from(bin, (c) => c.charCodeAt(0));
    return JSON.parse(new TextDecoder().decode(bytes));
  } catch (e) {
    return null;
  }
}

let shared = "";
function share() {
  if (!state.info) return;
  const hash = encodeState();
  if (hash !== shared) {
    shared = hash;
    history.replaceState(null, "", hash);
  }
}

// ---- examples -----------------------------------------------------------------------------
const examples = {};
function loadExample(id) {
  const e = examples[id];
  if (!e) return;
  if (e.tables) {
    setForm(e.tables);
    for (const [k, v] of Object.entries(e.tables)) if (!FIELDS[k] && k !== "route") state.extra[k] = v;
  }
  designer.load(e.route);
  state.preview = null;
  designChanged().then(() => fit());
}

// ---- controls -----------------------------------------------------------------------------
document.querySelectorAll("input[data-key]").forEach((input) => input.addEventListener("input", () => scheduleApply()));
$("motion").addEventListener("change", () => {
  state.motion = $("motion").value;
  // The drum plays the route's tempo plan only.
  if (!tempoActive()) drum.stop();
  else if (state.playing) drum.start(state.planTime_s, state.rate);
  showBeat();
  applyConfig(formConfig());
});
$("example").addEventListener("change", () => {
  loadExample($("example").value);
});
$("route-apply").addEventListener("click", async () => {
  const text = $("route-toml").value;
  try {
    const r = await post("parse-toml", { toml: text });
    if (!r.config.route) throw new Error("route: the text has no [route] table");
    examples.pasted = { tables: r.config, route: r.config.route };
    loadExample("pasted");
  } catch (e) {
    document.querySelector('[data-msg="route-toml"]').textContent = e.message;
  }
});
["venue-width", "venue-depth", "venue-clearance"].forEach((id) => $(id).addEventListener("input", showVenue));
$("tempo-play").addEventListener("change", () => setTempo($("tempo-play").checked));
$("tempo-sections").addEventListener("change", () => { if ($("tempo-play").checked) setTempo(true); });
$("tempo-mute").addEventListener("change", () => drum.setMuted($("tempo-mute").checked));
$("play").addEventListener("click", () => setPlaying(!state.playing));
$("step-back").addEventListener("click", () => { setPlaying(false); setTime(state.time_s - tableStep()); });
$("step-forward").addEventListener("click", () => { setPlaying(false); setTime(state.time_s + tableStep()); });
$("rate").addEventListener("change", () => {
  state.rate = Number($("rate").value);
  ahead.clear();
  if (state.playing && tempoActive()) drum.start(state.planTime_s, state.rate);
});
$("scrubber").addEventListener("input", () => setTime(Number($("scrubber").value)));
$("contact-mark").addEventListener("click", () => {
  if (state.firstContact) { setPlaying(false); setTime(state.firstContact.time_s); }
});
$("fit").addEventListener("click", fit);
$("zoom-in").addEventListener("click", () => { const { w, h } = size(); zoomAt(w / 2, h / 2, 1.5); });
$("zoom-out").addEventListener("click", () => { const { w, h } = size(); zoomAt(w / 2, h / 2, 1 / 1.5); });
$("compute").addEventListener("click", computeAnswers);
window.addEventListener("keydown", (e) => {
  if (e.target.tagName === "INPUT" || e.target.tagName === "TEXTAREA" || e.target.tagName === "SELECT" || e.target.tagName === "BUTTON") return;
  if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
  if (e.key === "ArrowRight") { setPlaying(false); setTime(state.time_s + tableStep()); }
  if (e.key === "ArrowLeft") { setPlaying(false); setTime(state.time_s - tableStep()); }
});
window.addEventListener("resize", () => { placeContactMark(); placeTimeline(); });

// ---- the loop -----------------------------------------------------------------------------
let last = null;
let drawnKey = "";
let drawnFrame = null;
let drawnPreviewVersion = -1;
let sharedAt = 0;
function tick(now) {
  state.rafCount += 1;
  if (last !== null && state.playing && state.info) {
    const dt = Math.min((now - last) / 1000, 0.25);
    const end = state.info.span_s[1];
    if (state.tempo && state.motion === "route") {
      // The audio clock, once it runs, keeps the time (so that the click and the drawing
      // agree); until then the page's frames do.
      const heard = drum.planTime();
      state.planTime_s = Math.min(heard !== null ? heard : state.planTime_s + dt * state.rate, state.tempo.duration_s);
      state.time_s = Math.min(motionTimeAtPlan(state.planTime_s), end);
      const speed = interpolate(state.tempo.time_s, state.tempo.speed, state.planTime_s);
      $("tempo-label").textContent = `plan t = ${state.planTime_s.toFixed(2)} s, head ${speed.toFixed(3)} m/s`;
      showBeat();
      if (state.planTime_s >= state.tempo.duration_s) state.time_s = end;
    } else {
      state.time_s = Math.min(state.time_s + dt * state.rate, end);
    }
    updateTimeUi();
    const frame = ahead.frameAt(state.time_s, nextTimes);
    if (frame && frame !== state.frame) showFrame(frame);
    if (state.time_s >= end) setPlaying(false);
  }
  last = now;
  if (measured && measured.dpr !== (window.devicePixelRatio || 1)) measured = null;
  const key = sceneKey();
  if (key !== drawnKey || state.frame !== drawnFrame) {
    render();
    drawnKey = key;
    drawnFrame = state.frame;
    if (state.previewVersion !== drawnPreviewVersion && state.timings.previewArrivedAt) state.timings.previewShownAt = performance.now();
    drawnPreviewVersion = state.previewVersion;
    state.drawn += 1;
  }
  // The link follows the state; while playing, only when playing stops.
  if (!state.playing && now - sharedAt > 300) { sharedAt = now; share(); }
  requestAnimationFrame(tick);
}

// What the drawing depends on: when it is unchanged, nothing is redrawn.
function sceneKey() {
  return `${state.generation} ${state.frame ? state.frame.time_s : ""} ${state.view.cx} ${state.view.cy} ${state.view.scale} ${state.hover} ${state.pinned} ${size().w}x${size().h} ${state.previewVersion} ${state.performVersion} ${state.motion} ${JSON.stringify(venue())} ${state.jumpPoint}`;
}

// Frames per second over `ms` milliseconds, counted by requestAnimationFrame.
function measureFps(ms) {
  return new Promise((resolve) => {
    const start = performance.now();
    const count0 = state.rafCount;
    const drawn0 = state.drawn;
    const poll = () => {
      if (performance.now() - start < ms) requestAnimationFrame(poll);
      else {
        const seconds = (performance.now() - start) / 1000;
        resolve({
          seconds,
          fps: (state.rafCount - count0) / seconds,
          new_formations_drawn_per_s: (state.drawn - drawn0) / seconds,
        });
      }
    };
    requestAnimationFrame(poll);
  });
}

window.explorer = {
  state,
  designer,
  worldToScreen,
  view: () => ({ ...state.view, ...size() }),
  closestLabel: () => closestLabel && { ...closestLabel },
  segmentLabels: () => segmentLabels.map((b) => ({ ...b })),
  measureFps,
  configToml,
  routeToml,
  downloads,
  scrubberX,
  setTime,
  setPlaying,
  setPlanTime,
  loadExample,
  // The clicks scheduled so far (the latest 4,000): audio_s (when it sounds, on the
  // AudioContext's clock), late_s (after its beat: 0 unless the page fell behind), plan_s,
  // beat (from 0), bar (from 1), accent, rate, bpm, muted.
  clickLog: () => drum.log.map((c) => ({ ...c })),
  audioState: () => (drum.ctx ? drum.ctx.state : "none"),
  audioTime: () => (drum.ctx ? drum.ctx.currentTime : 0),
};

(async function start() {
  for (const e of BUILT_IN) examples[`built-in:${e.id}`] = { route: e.route, title: e.title };
  try {
    const list = (await post("examples", {})).examples;
    for (const e of list) {
      const r = await post("parse-toml", { toml: e.toml });
      examples[`file:${e.file}`] = { tables: r.config, route: r.config.route, title: `${e.title} (routes/${e.file})` };
    }
  } catch (e) { /* the built-in figures only */ }
  const select = $("example");
  for (const [id, e] of Object.entries(examples)) {
    const option = document.createElement("option");
    option.value = id;
    option.textContent = e.title;
    select.appendChild(option);
  }
  let initial = {};
  try { initial = (await post("initial-config", {})).config || {}; } catch (e) { /* contest values */ }
  const restored = decodeState(location.hash);
  const tables = restored ? restored.c : initial;
  setForm(tables);
  for (const [k, v] of Object.entries(tables)) if (!FIELDS[k] && k !== "route") state.extra[k] = v;
  const route = restored ? restored.r : initial.route;
  designer.load(route || BUILT_IN[0].route);
  if (route) state.designed = true;
  if (restored && restored.m) state.motion = restored.m;
  if (restored && restored.k && [...$("tempo-sections").options].some((o) => o.value === String(restored.k))) $("tempo-sections").value = String(restored.k);
  else if (route) state.motion = "route";
  $("motion").value = state.motion;
  if (state.designed) await designChanged();
  clearTimeout(debounce);
  await applyConfig(formConfig(), false, restored ? { time_s: restored.t, view: restored.v } : null);
  requestAnimationFrame(tick);
})();
