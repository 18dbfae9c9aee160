// The configuration form: one number field for every key of [dragon], [coil] and [turn],
// with the contest value it starts at, and the message line beside each. The form is read
// into the configuration sent to the server (an empty field is the contest value), set from
// a loaded file or a shared link, and marked where the server names a key at fault. The
// tables of a file beyond the form (animate, tempo, venue) are carried as they came, in the
// page state's `extra`; the route comes from the designer, handed in.

/** The form's fields per table: key, label, starting value, "int" for a whole number. */
export const FIELDS = {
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

/** The fields built into each `.fields[data-table]` box of the page. */
export function buildForm() {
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
}

/** The form's tables and the other tables of a loaded file (`extra`), without the route. */
export function baseConfig(extra) {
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
  for (const [k, v] of Object.entries(extra)) if (k !== "route") config[k] = v;
  return config;
}

/**
 * The whole configuration: with the designer's route once it is in force (while a card
 * holds a field the page refuses, the last route the server accepted).
 */
export function formConfig(state, designer) {
  const config = baseConfig(state.extra);
  if (state.designed) {
    config.route = designer.problems().length && state.previewRoute ? JSON.parse(state.previewRoute) : designer.table();
  }
  return config;
}

/** The fields set from `config`'s tables (a key it lacks keeps its field as it is). */
export function setForm(config) {
  for (const table of Object.keys(FIELDS)) {
    for (const [key] of FIELDS[table]) {
      const input = document.querySelector(`input[data-key="${table}.${key}"]`);
      const v = config[table] && config[table][key];
      if (v !== undefined) input.value = String(v);
    }
  }
}

/** The tables of `tables` the form has no fields for, the route aside, kept in `extra`. */
export function keepExtra(extra, tables) {
  for (const [k, v] of Object.entries(tables)) if (!FIELDS[k] && k !== "route") extra[k] = v;
}

/** Every message next to a field, and the page's own line, cleared. */
export function clearMessages() {
  document.querySelectorAll("#config-form [data-msg]").forEach((m) => (m.textContent = ""));
  document.querySelectorAll("#config-form input.invalid").forEach((i) => i.classList.remove("invalid"));
  $("global-msg").textContent = "";
}

/**
 * `message` shown where it belongs: `apiKey` is the API's own "key" field, the
 * configuration key at fault when one is; a route key is marked on the designer's card.
 */
export function showError(designer, message, apiKey) {
  const key = (apiKey || "").replace(/^config\./, "");
  if (key.startsWith("route") && designer.markError(key, message)) return;
  const plain = key.replace(/\[\d+\]/g, "");
  const target = document.querySelector(`[data-msg="${plain}"]`);
  const input = document.querySelector(`input[data-key="${plain}"]`);
  if (input) input.classList.add("invalid");
  (target || $("global-msg")).textContent = message;
}
