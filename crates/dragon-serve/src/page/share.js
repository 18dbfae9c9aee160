// Sharing: the whole state in the URL fragment, `#s=` and the base64url of a JSON object:
// the form's tables (c), the motion (m), the view (v), the time (t), the designer's route
// once it is in force (r) and the tempo plan asked for (k). The fragment is rewritten as
// the state changes (never while playing), and read back when the page opens.

import { baseConfig } from "./form.js";

const $ = (id) => document.getElementById(id);

function encodeState(state, designer) {
  const s = { c: baseConfig(state.extra), m: state.motion, v: { ...state.view }, t: state.time_s };
  if (state.designed) s.r = designer.table();
  if ($("tempo-sections").value) s.k = $("tempo-sections").value;
  const bytes = new TextEncoder().encode(JSON.stringify(s));
  let bin = "";
  for (const b of bytes) bin += String.fromCharCode(b);
  return "#s=" + btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

/** The state a fragment holds, or null when it holds none (or none readable). */
export function decodeState(hash) {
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

/** A function that writes the state of `state` and `designer` into the page's URL. */
export function createShare(state, designer) {
  let shared = "";
  return function share() {
    if (!state.info) return;
    const hash = encodeState(state, designer);
    if (hash !== shared) {
      shared = hash;
      history.replaceState(null, "", hash);
    }
  };
}
