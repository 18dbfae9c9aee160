// The designer's "fit to the hall": shown while the configuration has a [venue], it asks
// /api/fit for the largest size of the route in force (the designed route when the designer
// is in use) that keeps the hall's clearance with no contact and no chain jump, and where it
// stands. A route that fits is loaded into the designer as if its TOML (the answer's `toml`,
// fit.toml) had been loaded, and the status line says its size and margin; when nothing
// fits, the line is the fit's own one-line message. The fit is the answers layer's, as
// `dragon fit` gives it: nothing is searched here.

import { post } from "./api.js";
import { formConfig } from "./form.js";

const $ = (id) => document.getElementById(id);

/** The fitted figure's size in words ("scale 1.0370", "radius 6.813 m"). */
function size(doc) {
  return doc.sized_by ? `${doc.sized_by} ${doc.scale.toFixed(3)} m` : `scale ${doc.scale.toFixed(4)}`;
}

/**
 * The button and its line, for `state` and the `designer`; `load(tables, text)` loads a
 * configuration's tables (from TOML `text`) into the designer, as the route file box does.
 */
export function createHallFit(state, designer, load) {
  const button = $("fit-hall");
  const msg = $("fit-hall-msg");
  let seq = 0;
  let last = null;

  function say(text, kind) {
    msg.textContent = text;
    msg.className = `msg${kind ? ` ${kind}` : ""}`;
  }

  /** The button shown only while the configuration in force has a hall. */
  function show() {
    const hall = state.config && state.config.venue;
    $("fit-hall-row").hidden = !hall;
    if (!hall) say("");
  }

  async function fitToHall() {
    const mine = ++seq;
    const config = formConfig(state, designer);
    if (!config.venue) { say("fit: the configuration has no [venue], the hall to fit"); return; }
    if (!config.route) config.route = designer.table();
    button.disabled = true;
    say("fitting the route to the hall…", "note");
    try {
      const doc = await post("fit", { config }, { timeoutMs: 120000 });
      if (mine !== seq) return;
      last = doc;
      if (!doc.fits || !doc.toml) { say(doc.message); return; }
      const tables = (await post("parse-toml", { toml: doc.toml })).config;
      if (mine !== seq) return;
      $("route-toml").value = doc.toml;
      await load(tables, doc.toml);
      say(`fitted to the ${state.config.venue.width_m} × ${state.config.venue.depth_m} m hall: ${size(doc)}, ` +
        `${doc.benches} benches, turned ${doc.rotation_deg}° and shifted by (${doc.offset[0].toFixed(3)}, ${doc.offset[1].toFixed(3)}) m, ` +
        `margin ${doc.margin_m.toFixed(3)} m`, "ok");
    } catch (e) {
      if (mine === seq) say(e.message);
    } finally {
      if (mine === seq) button.disabled = false;
    }
  }

  button.addEventListener("click", fitToHall);
  return { show, fitToHall, last: () => last };
}
