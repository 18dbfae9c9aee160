// Playing at the tempo plan's tempo: the plan (/api/tempo) gives the head's station at each
// of its times; the formation API places the dragon on the constant-speed clock, on which
// the head is at station σ at t = from_s + (σ − σ_from) / v. Between the plan's stations
// (2 cm apart by default) the station is interpolated linearly in time. The plan's clock
// runs while playing, read from the drum's audio clock once that runs; the beat line states
// the section's tempo and the bar and beat the head has come to.

import { post } from "./api.js";
import { Drum } from "./drum.js";

const $ = (id) => document.getElementById(id);

/** `ys` at `x` along increasing `xs`, linear between samples, held at the ends. */
export function interpolate(xs, ys, x) {
  if (x <= xs[0]) return ys[0];
  const n = xs.length;
  if (x >= xs[n - 1]) return ys[n - 1];
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (xs[mid] <= x) lo = mid; else hi = mid; }
  const f = (x - xs[lo]) / (xs[hi] - xs[lo] || 1);
  return ys[lo] + f * (ys[hi] - ys[lo]);
}

/** The motion's time (the constant-speed clock) at plan time `tau` of `state.tempo`. */
export function motionTimeAtPlan(state, tau) {
  const p = state.tempo;
  const station = interpolate(p.time_s, p.station_m, tau);
  return state.info.span_s[0] + (station - p.span_m[0]) / state.info.head_speed_m_s;
}

/** The plan time of `state.tempo` at the motion's time `t`. */
export function planTimeAt(state, t) {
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

// The section holding plan time `tau`: the last one begun by then.
function sectionAt(sections, tau) {
  let k = 0;
  while (k + 1 < sections.length && sections[k + 1].from_s <= tau) k += 1;
  return k;
}

// Plan `p`'s tempo at plan time `tau`, BPM: the current section's, or on the exact plan the
// head's speed then, 60·v / stride.
function bpmAt(p, tau) {
  if (p.sections) return p.sections[sectionAt(p.sections, tau)].beats_per_minute;
  return (60 * interpolate(p.time_s, p.speed, tau)) / p.stride_m;
}

// The plan asked for: the exact plan (null), "auto" or a number of sections.
function sectionsAsked() {
  const v = $("tempo-sections").value;
  return v === "" ? null : v === "auto" ? "auto" : Number(v);
}

/**
 * The tempo plan kept in `state.tempo` and its clock in `state.planTime_s`; `ahead` (the
 * FramesAhead of the formations) is cleared whenever the plan or its clock changes. The
 * drum, a click on every beat of the plan played through the Web Audio API, is `drum`.
 */
export function createTempo(state, ahead) {
  const drum = new Drum();
  drum.onRestart = () => state.planTime_s;
  let tempoSeq = 0;

  // Whether the page plays at the tempo plan's tempo now (a route, a plan in).
  function active() {
    return !!state.tempo && state.motion === "route";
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
    label.textContent = `${where}${bpmAt(p, tau).toFixed(1)} BPM · bar ${bar}, beat ${inBar}`;
  }

  // A new plan asked of the server for the configuration in force (`on`), or none.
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
      drum.setPlan(beats, beats_per_bar, (tau) => bpmAt(state.tempo, tau));
      state.planTime_s = planTimeAt(state, state.time_s);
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
      if (state.playing && active()) drum.start(state.planTime_s, state.rate);
    } catch (e) {
      if (seq !== tempoSeq) return;
      msg.className = "msg";
      msg.textContent = e.message;
      $("tempo-play").checked = false;
    }
  }

  // The plan's clock moved on by `dt` s of the page's frames while playing, the motion's
  // time set from it (at most `end_s`). The audio clock, once it runs, keeps the time (so
  // that the click and the drawing agree); until then the page's frames do.
  function advance(dt, end_s) {
    const heard = drum.planTime();
    state.planTime_s = Math.min(heard !== null ? heard : state.planTime_s + dt * state.rate, state.tempo.duration_s);
    state.time_s = Math.min(motionTimeAtPlan(state, state.planTime_s), end_s);
    const speed = interpolate(state.tempo.time_s, state.tempo.speed, state.planTime_s);
    $("tempo-label").textContent = `plan t = ${state.planTime_s.toFixed(2)} s, head ${speed.toFixed(3)} m/s`;
    showBeat();
    if (state.planTime_s >= state.tempo.duration_s) state.time_s = end_s;
  }

  return { drum, active, showBeat, setTempo, advance };
}
