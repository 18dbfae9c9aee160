// bench-dragon explorer and route designer: draws the formation the server computes for
// the current time, plays it, and keeps the configuration form, the route designer, the
// answers, the performance checks and the downloads in step. Everything comes from this
// page's own server (no network beyond it). This module holds the page state, builds the
// page's parts around it (each handed the state and the parts it uses), applies a
// configuration, wires the controls and runs the animation loop. The parts: `form.js` (the
// configuration form), `view.js` (the view: canvas size, pan and zoom), `pointer.js`
// (panning, pinching, hovering and tapping), `scene.js` (the canvas drawing), `frames.js`
// (the formations drawn), `clock.js` (the time, play and the scrubber's marks), `tempo.js`
// (playing at the tempo plan's tempo), `perform.js` (the designer's preview and
// performance), `venue.js` (the hall's fit), `hall_fit.js` (the route fitted to the
// hall, /api/fit), `answers.js` (the contest's answers),
// `downloads.js` (the files), `share.js` (the state in the URL). Beneath them: `api.js`
// (requests, the latest of a stream), `draw.js` (the canvas drawing, shared with `dragon
// animate`'s page), `colours.js` (speed colours), `label.js` (the closest pair's label),
// `designer.js` (the segment cards), `examples.js` (built-in figures), `toml.js` (the
// downloads' TOML), `ahead.js` (the formations fetched ahead of the clock while playing),
// `drum.js` (the tempo plan's click on every beat).

import { post } from "./api.js";
import { drawLegend } from "./colours.js";
import { Designer } from "./designer.js";
import { BUILT_IN } from "./examples.js";
import { buildForm, formConfig, setForm, keepExtra, clearMessages, showError } from "./form.js";
import { createView } from "./view.js";
import { attachPointer } from "./pointer.js";
import { createScene } from "./scene.js";
import { createFrames } from "./frames.js";
import { createTempo } from "./tempo.js";
import { createClock } from "./clock.js";
import { createPerformance, currentPerformance } from "./perform.js";
import { venue, showVenue } from "./venue.js";
import { createHallFit } from "./hall_fit.js";
import { computeAnswers } from "./answers.js";
import { attachDownloads, configToml, routeToml } from "./downloads.js";
import { createShare, decodeState } from "./share.js";

const $ = (id) => document.getElementById(id);
const canvas = $("view");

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

// ---- the page's parts, each handed the state and the parts it uses -----------------------
buildForm();
const designer = new Designer($("designer"), () => perform.designChanged(), (problems) => perform.designRefused(problems));
const view = createView(canvas, $("legend"), state);
const frames = createFrames(state);
const { ahead } = frames;
const tempo = createTempo(state, ahead);
const { drum } = tempo;
const clock = createClock(state, frames, tempo);
const perform = createPerformance(state, designer, clock, () => scheduleApply(250));
const scene = createScene(canvas, state, view);
attachPointer(canvas, $("tooltip"), $("canvas-wrap"), state, view);
const downloads = attachDownloads(state, designer);
const share = createShare(state, designer);
// A fitted route is loaded as a route file is (see loadExample).
const hallFit = createHallFit(state, designer, (tables) => {
  examples.fitted = { tables, route: tables.route };
  return loadExample("fitted");
});

// The route in view, and the first contact's mark placed again.
function fit() {
  view.fit();
  clock.placeContactMark();
}

// ---- applying a configuration -------------------------------------------------------------
let debounce = null;
let answersTimer = null;
function scheduleApply(ms = 120) {
  clearTimeout(debounce);
  debounce = setTimeout(() => applyConfig(formConfig(state, designer), true), ms);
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
    showError(designer, e.message, e.key);
    return false;
  }
  if (seq !== state.applySeq) return false; // a newer configuration was sent meanwhile
  clearMessages();
  const first = state.info === null;
  const sameMotion = state.info && state.info.motion === info.motion;
  const answersChanged = withoutRoute(config) !== withoutRoute(state.config) || first;
  const configChanged = JSON.stringify(config) !== JSON.stringify(state.config);
  state.config = config;
  hallFit.show();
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
  clock.updateTimeUi();
  if (restore && restore.view) Object.assign(state.view, restore.view);
  else if (first || !sameMotion) fit();
  drawLegend();
  frames.requestFrame(state.time_s);
  // On a route the performance check finds the first contact too.
  if (state.motion === "route") $("contact-mark").hidden = true;
  else findFirstContact();
  clock.placeTimeline();
  if (state.motion === "route") perform.checkPerformance(config);
  // The tempo plan is of the configuration in force: a new one is planned.
  if (configChanged && $("tempo-play").checked) tempo.setTempo(true);
  if ($("auto-answers").checked && answersChanged) {
    // Answers take up to a few seconds: wait until the typing stops.
    clearTimeout(answersTimer);
    answersTimer = setTimeout(() => computeAnswers(state), first ? 0 : 400);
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
    clock.placeContactMark();
  } catch (e) {
    if (generation === state.generation) $("global-msg").textContent = e.message;
  }
}

// ---- examples -----------------------------------------------------------------------------
const examples = {};
function loadExample(id) {
  const e = examples[id];
  if (!e) return;
  if (e.tables) {
    setForm(e.tables);
    keepExtra(state.extra, e.tables);
  }
  designer.load(e.route);
  state.preview = null;
  return perform.designChanged().then(() => fit());
}

// ---- controls -----------------------------------------------------------------------------
const { setTime, setPlaying, tableStep } = clock;
document.querySelectorAll("input[data-key]").forEach((input) => input.addEventListener("input", () => scheduleApply()));
$("motion").addEventListener("change", () => {
  state.motion = $("motion").value;
  // The drum plays the route's tempo plan only.
  if (!tempo.active()) drum.stop();
  else if (state.playing) drum.start(state.planTime_s, state.rate);
  tempo.showBeat();
  applyConfig(formConfig(state, designer));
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
["venue-width", "venue-depth", "venue-clearance"].forEach((id) => $(id).addEventListener("input", () => showVenue(currentPerformance(state))));
$("tempo-play").addEventListener("change", () => tempo.setTempo($("tempo-play").checked));
$("tempo-sections").addEventListener("change", () => { if ($("tempo-play").checked) tempo.setTempo(true); });
$("tempo-mute").addEventListener("change", () => drum.setMuted($("tempo-mute").checked));
$("play").addEventListener("click", () => setPlaying(!state.playing));
$("step-back").addEventListener("click", () => { setPlaying(false); setTime(state.time_s - tableStep()); });
$("step-forward").addEventListener("click", () => { setPlaying(false); setTime(state.time_s + tableStep()); });
$("rate").addEventListener("change", () => {
  state.rate = Number($("rate").value);
  ahead.clear();
  if (state.playing && tempo.active()) drum.start(state.planTime_s, state.rate);
});
$("scrubber").addEventListener("input", () => setTime(Number($("scrubber").value)));
$("contact-mark").addEventListener("click", () => {
  if (state.firstContact) { setPlaying(false); setTime(state.firstContact.time_s); }
});
$("fit").addEventListener("click", fit);
$("zoom-in").addEventListener("click", () => { const { w, h } = view.size(); view.zoomAt(w / 2, h / 2, 1.5); });
$("zoom-out").addEventListener("click", () => { const { w, h } = view.size(); view.zoomAt(w / 2, h / 2, 1 / 1.5); });
$("compute").addEventListener("click", () => computeAnswers(state));
window.addEventListener("keydown", (e) => {
  if (e.target.tagName === "INPUT" || e.target.tagName === "TEXTAREA" || e.target.tagName === "SELECT" || e.target.tagName === "BUTTON") return;
  if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
  if (e.key === "ArrowRight") { setPlaying(false); setTime(state.time_s + tableStep()); }
  if (e.key === "ArrowLeft") { setPlaying(false); setTime(state.time_s - tableStep()); }
});
window.addEventListener("resize", () => { clock.placeContactMark(); clock.placeTimeline(); });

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
    if (state.tempo && state.motion === "route") tempo.advance(dt, end);
    else state.time_s = Math.min(state.time_s + dt * state.rate, end);
    clock.updateTimeUi();
    const frame = ahead.frameAt(state.time_s, frames.nextTimes);
    if (frame && frame !== state.frame) frames.showFrame(frame);
    if (state.time_s >= end) setPlaying(false);
  }
  last = now;
  view.followDpr();
  const key = sceneKey();
  if (key !== drawnKey || state.frame !== drawnFrame) {
    scene.render();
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
  const { w, h } = view.size();
  return `${state.generation} ${state.frame ? state.frame.time_s : ""} ${state.view.cx} ${state.view.cy} ${state.view.scale} ${state.hover} ${state.pinned} ${w}x${h} ${state.previewVersion} ${state.performVersion} ${state.motion} ${JSON.stringify(venue())} ${state.jumpPoint}`;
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
  worldToScreen: view.worldToScreen,
  view: () => ({ ...state.view, ...view.size() }),
  closestLabel: scene.closestLabel,
  segmentLabels: scene.segmentLabels,
  hall: scene.hall,
  measureFps,
  configToml: () => configToml(state),
  routeToml: () => routeToml(state, designer),
  downloads,
  hallFit: () => hallFit.last(),
  scrubberX: clock.scrubberX,
  setTime,
  setPlaying,
  setPlanTime: clock.setPlanTime,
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
  keepExtra(state.extra, tables);
  const route = restored ? restored.r : initial.route;
  designer.load(route || BUILT_IN[0].route);
  if (route) state.designed = true;
  if (restored && restored.m) state.motion = restored.m;
  if (restored && restored.k && [...$("tempo-sections").options].some((o) => o.value === String(restored.k))) $("tempo-sections").value = String(restored.k);
  else if (route) state.motion = "route";
  $("motion").value = state.motion;
  if (state.designed) await perform.designChanged();
  clearTimeout(debounce);
  await applyConfig(formConfig(state, designer), false, restored ? { time_s: restored.t, view: restored.v } : null);
  requestAnimationFrame(tick);
})();
