// The contest's answers of the configuration in force: question 2's termination, question
// 3's least pitch, question 4's turn length and question 5's largest head speed, each asked
// of the server and stated in its row of the Answers panel. The questions are those of
// [coil] and [turn], so a change of the route alone asks none.

import { post } from "./api.js";
import { benchLabel } from "./frames.js";

const $ = (id) => document.getElementById(id);

// Each endpoint's answer as its row states it.
const ANSWERS = {
  "collide": (state, d) => d.terminates === false
    ? `no contact: the head reaches the centre at ${d.reaches_centre_s.toFixed(3)} s`
    : `T = ${d.time_s.toFixed(6)} s, benches ${benchLabel(state, d.benches[0])} and ${benchLabel(state, d.benches[1])}`,
  "min-pitch": (state, d) => `p = ${d.pitch_m.toFixed(10)} m, benches ${d.benches[0]} and ${d.benches[1]}, head at r = ${d.head_r_m.toFixed(6)} m`,
  "turn": (state, d) => `L = ${d.length_m.toFixed(6)} m, radii ${d.radii_m[0].toFixed(6)} / ${d.radii_m[1].toFixed(6)} m`,
  "max-speed": (state, d) => `v = ${d.head_speed_m_s.toFixed(6)} m/s (ratio ${d.max_ratio.toFixed(6)} at handle ${d.handle}, t = ${d.time_s.toFixed(3)} s)`,
};

/**
 * The answers of `state.config`, one at a time (the server computes two at once anyway),
 * each with a time limit, so the page never holds more than three connections and no row
 * stays busy for ever. A newer configuration (`state.generation`) drops the rest.
 */
export async function computeAnswers(state) {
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
      value.textContent = ANSWERS[endpoint](state, d);
    } catch (e) {
      if (generation !== state.generation) return;
      row.classList.add("error");
      value.textContent = e.name === "AbortError" ? `${endpoint}: no answer within 60 s` : e.message;
    }
    row.classList.remove("busy");
  }
}
