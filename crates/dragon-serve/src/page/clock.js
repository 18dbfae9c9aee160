// The clock and the scrubber: the time shown (the page state's `time_s`, kept within the
// motion's span), set by the scrubber, the step buttons and the keys, or along the tempo
// plan's clock; play and pause; and the marks on the scrubber: the first contact, the
// performance's contact windows as red spans and its chain jump, each a click away.

import { currentPerformance } from "./perform.js";
import { planTimeAt, motionTimeAtPlan } from "./tempo.js";

const $ = (id) => document.getElementById(id);

/**
 * The clock of `state`: `frames` (from frames.js) draws the formation at a time set,
 * `tempo` (from tempo.js) keeps the plan's clock and the drum along.
 */
export function createClock(state, frames, tempo) {
  const { ahead } = frames;
  const drum = tempo.drum;

  function setTime(t) {
    if (!state.info) return;
    const [from, to] = state.info.span_s;
    state.time_s = Math.min(Math.max(t, from), to);
    ahead.clear();
    if (state.tempo) {
      state.planTime_s = planTimeAt(state, state.time_s);
      if (state.playing && tempo.active()) drum.start(state.planTime_s, state.rate);
      tempo.showBeat();
    }
    updateTimeUi();
    frames.requestFrame(state.time_s);
  }

  // The tempo plan's clock set to plan time `tau` (s from the plan's start): the dragon is
  // placed where the plan has the head then.
  function setPlanTime(tau) {
    if (!state.tempo || !state.info) return;
    state.planTime_s = Math.min(Math.max(tau, 0), state.tempo.duration_s);
    state.time_s = Math.min(motionTimeAtPlan(state, state.planTime_s), state.info.span_s[1]);
    ahead.clear();
    if (state.playing && tempo.active()) drum.start(state.planTime_s, state.rate);
    tempo.showBeat();
    updateTimeUi();
    frames.requestFrame(state.time_s);
  }

  function updateTimeUi() {
    $("scrubber").value = state.time_s;
    $("time-label").textContent = `t = ${state.time_s.toFixed(2)} s`;
  }

  // One step of the motion's table ([coil] or [turn] step_s).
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
    if (on && state.tempo) state.planTime_s = planTimeAt(state, state.time_s);
    if (on && tempo.active()) drum.start(state.planTime_s, state.rate);
    else drum.stop();
    // Stopped: the formation at the very time the clock stopped at.
    if (was && !on && state.info) frames.requestFrame(state.time_s);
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

  // Contact windows as red spans on the scrubber, chain jumps as marks on it.
  function placeTimeline() {
    const spans = $("contact-spans");
    spans.innerHTML = "";
    const p = currentPerformance(state);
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

  return { setTime, setPlanTime, updateTimeUi, tableStep, setPlaying, scrubberX, placeContactMark, placeTimeline };
}
