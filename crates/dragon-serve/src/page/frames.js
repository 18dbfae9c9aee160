// The formations drawn: one asked of the server for a still time (a newer time asked while
// one is on its way replaces any waiting, so the page never queues them), and while playing
// the blocks fetched ahead of the clock, one per display frame at the playing rate or along
// the tempo plan's clock. A formation shown sets the speed scale and the status line: the
// closest pair and the pairs in contact, as the answers report them.

import { post } from "./api.js";
import { updateScale } from "./colours.js";
import { FramesAhead, FRAMES_PER_S } from "./ahead.js";
import { currentPerformance } from "./perform.js";
import { planTimeAt, motionTimeAtPlan } from "./tempo.js";

const $ = (id) => document.getElementById(id);

/** Bench `b` (1-based) with its name, from `state.info`. */
export function benchLabel(state, b) {
  const names = state.info ? state.info.names : [];
  return `${b} (${names[b - 1] || ""})`;
}

/**
 * The pairs in contact at frame `f`, from the one contact answer: on a route the contact
 * windows of the performance (`dragon perform`) that hold the frame's time, on the coil
 * question 2's first contact once it has happened (the coil ends there). Never a rule of
 * the page's own, so the page shows the contacts the answers report.
 */
export function frameContacts(state, f) {
  if (state.motion === "route") {
    const p = currentPerformance(state);
    return p ? p.contacts.filter((c) => c.from_s <= f.time_s && f.time_s <= c.to_s) : [];
  }
  const c = state.firstContact;
  return c && f.time_s >= c.time_s ? [c] : [];
}

/** The formations of the configuration and motion in force in `state`. */
export function createFrames(state) {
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

  // While playing, the formations come from blocks fetched ahead of the clock.
  const ahead = new FramesAhead(async (times_s) => {
    const generation = state.generation;
    const r = await post("formation", { config: state.config, motion: state.motion, times_s });
    if (generation !== state.generation) throw new Error("a newer configuration");
    return r.frames;
  });

  // The playing clock's next `n` times after `after_s`, one per display frame.
  function nextTimes(after_s, n) {
    const end = state.info.span_s[1];
    const times = [];
    if (state.tempo && state.motion === "route") {
      const tau0 = planTimeAt(state, after_s), step = state.rate / FRAMES_PER_S;
      for (let k = 1; k <= n; k++) {
        const t = Math.min(motionTimeAtPlan(state, Math.min(tau0 + k * step, state.tempo.duration_s)), end);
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

  function updateStatus() {
    const f = state.frame;
    if (!f) return;
    const contacts = frameContacts(state, f);
    const label = (b) => benchLabel(state, b);
    $("closest-label").textContent = f.closest
      ? `closest pair: benches ${label(f.closest.benches[0])} and ${label(f.closest.benches[1])}, ${f.closest.separation_m >= 0 ? "gap" : "overlap"} ${Math.abs(f.closest.separation_m).toFixed(4)} m`
      : "closest pair: none";
    $("contact-label").textContent = contacts.length
      ? `CONTACT: ${contacts.slice(0, 3).map((c) => `${label(c.benches[0])} × ${label(c.benches[1])}`).join(", ")}${contacts.length > 3 ? ` and ${contacts.length - 3} more` : ""}`
      : "";
  }

  return { ahead, requestFrame, showFrame, nextTimes };
}
