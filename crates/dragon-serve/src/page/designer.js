// The route designer: the route as a list of segment cards, one per segment of the route
// description (line, arc, spiral_in, s_turn, spiral_out), each with its fields, their
// units and a slider beside each number, and the route-level fields (head speed, start
// point, heading, clock segment, handle-speed limit). Cards are added, removed, duplicated
// and moved with buttons, all reachable from the keyboard (Alt+↑/↓ moves the card holding
// the focus). The designer holds the route as the `[route]` table's JSON and tells its
// owner of every change; it never talks to the server itself. An empty field, text that is
// no number or a value out of its field's range is refused on the page: marked on its card
// with the server's words, and the owner told that nothing is to be asked for.

// Each kind's numeric fields: key, label, unit, slider range and step, the value a new card
// starts with. `turn` is a left/right choice where the kind has one.
export const KINDS = {
  line: { title: "line", fields: [["length_m", "length", "m", 0.5, 100, 0.1, 20]] },
  arc: {
    title: "arc",
    fields: [["radius_m", "radius", "m", 0.5, 50, 0.1, 6], ["angle_deg", "angle", "°", 1, 360, 1, 180]],
    turn: "left",
  },
  spiral_in: {
    title: "spiral in",
    fields: [["pitch_m", "pitch", "m", 0.3, 5, 0.01, 1.7], ["from_r_m", "from radius", "m", 0.5, 60, 0.1, 17],
      ["to_r_m", "to radius", "m", 0, 50, 0.1, 4.5]],
    turn: "right",
    // Only the first segment of a route places a spiral's centre; later ones follow on.
    first: [["centre_x", "centre x", "m", -100, 100, 0.1, 0], ["centre_y", "centre y", "m", -100, 100, 0.1, 0],
      ["start_deg", "start angle", "°", -180, 180, 1, 0]],
  },
  s_turn: { title: "S-turn", fields: [["ratio", "arc radius ratio r₁/r₂", "", 0.2, 5, 0.05, 2]] },
  spiral_out: { title: "spiral out", fields: [["to_r_m", "to radius", "m", 0.5, 60, 0.1, 17]] },
};

// The route-level fields: key, label, unit, slider range and step, default.
const ROUTE_FIELDS = [
  ["head_speed_m_s", "head speed", "m/s", 0.1, 3, 0.01, 1],
  ["start_x", "start x", "m", -100, 100, 0.1, 0],
  ["start_y", "start y", "m", -100, 100, 0.1, 0],
  ["heading_deg", "heading", "°", -180, 180, 1, 0],
  ["clock_segment", "clock segment (t = 0 at its start)", "", 1, 20, 1, 1],
  ["max_handle_speed_m_s", "handle speed limit", "m/s", 0.1, 5, 0.01, 2],
];

// A number field's text as the table holds it: a number when it reads as one, else the
// text itself, so that the server names the key and says what is wrong with it.
function parsed(text) {
  const t = String(text).trim();
  if (t === "") return undefined;
  const v = Number(t);
  return Number.isFinite(v) ? v : t;
}

// What the page refuses itself, before asking the server, in the server's own words: an
// empty field (but a spiral's optional centre and start angle), text that is no number, and
// a value outside its field's range. Each field's rule: "positive" (finite, above 0),
// "radius" (finite, 0 or more) or "finite", and its upper limit with the server's message.
// What depends on two fields or on the segments around (a spiral's end radius below its
// start, an S-turn after a spiral) is left to the server.
const MAX_LENGTH_M = 1000;
const RATIO_RANGE = [1e-3, 1e3];
const RULES = {
  line: { length_m: "positive" },
  arc: { radius_m: "positive", angle_deg: "positive" },
  spiral_in: { pitch_m: "positive", from_r_m: "positive", to_r_m: "radius", centre_x: "finite", centre_y: "finite", start_deg: "finite" },
  s_turn: { ratio: "positive" },
  spiral_out: { to_r_m: "positive" },
};
// The lengths the server holds to MAX_LENGTH_M.
const LENGTHS = { line: ["length_m"], arc: ["radius_m"], spiral_in: ["pitch_m", "from_r_m", "to_r_m"], spiral_out: ["to_r_m"] };

/** Why the text of field `key` of a `kind` segment is refused, or null when it is not. */
function fieldProblem(kind, key, text, input, optional) {
  if (input && input.validity && input.validity.badInput) return "must be a number";
  const t = String(text ?? "").trim();
  if (t === "") return optional ? null : "empty; type a number";
  const v = Number(t);
  if (!Number.isFinite(v)) return `must be a number, got ${JSON.stringify(t)}`;
  if ((LENGTHS[kind] || []).includes(key) && v > MAX_LENGTH_M) return `must be at most ${MAX_LENGTH_M} m, got ${v}`;
  const rule = (RULES[kind] || {})[key];
  if (rule === "positive" && !(v > 0)) return `must be a finite positive number, got ${v}`;
  if (rule === "radius" && !(v >= 0)) return `must be a finite radius ≥ 0, got ${v}`;
  if (kind === "arc" && key === "angle_deg" && v > 3600) return `at most 3600 (ten full circles), got ${v}`;
  if (kind === "s_turn" && key === "ratio" && (v < RATIO_RANGE[0] || v > RATIO_RANGE[1])) {
    return `must be between ${RATIO_RANGE[0]} and ${RATIO_RANGE[1]}, as turn.ratio, got ${v}`;
  }
  return null;
}

function fieldHtml(id, key, label, unit, lo, hi, step, value) {
  const shown = value === undefined ? "" : String(value);
  const u = unit ? ` (${unit})` : "";
  return `<div class="field slider-field"><label for="${id}">${label}${u}</label>` +
    `<input id="${id}" type="number" step="any" inputmode="decimal" data-field="${key}" value="${shown}">` +
    `<input type="range" tabindex="-1" aria-hidden="true" data-slider="${key}" min="${lo}" max="${Math.max(hi, Number(value) || 0)}" step="${step}" value="${Number(value) || 0}"></div>`;
}

export class Designer {
  /**
   * The designer in `root`, calling `onChange()` after every edit that leaves each field
   * readable, and `onRefused(problems)` instead after one that does not: then the fields at
   * fault are marked on their cards, and nothing is for the server to check.
   */
  constructor(root, onChange, onRefused = () => {}) {
    this.root = root;
    this.onChange = onChange;
    this.onRefused = onRefused;
    this.refused = false;  // the cards show the page's own marks
    this.route = { segment: [] };
    this.texts = [];      // per segment, the text of each field as typed
    this.routeTexts = {};
    root.innerHTML = `<div class="fields" id="route-fields"></div><div class="msg" data-msg="route"></div>` +
      `<ol id="seg-list" aria-label="segments"></ol>` +
      `<div class="row wrap" id="seg-add">add: ${Object.entries(KINDS).map(([k, d]) =>
        `<button type="button" data-add="${k}">+ ${d.title}</button>`).join("")}</div>`;
    const fields = root.querySelector("#route-fields");
    fields.innerHTML = ROUTE_FIELDS.map(([k, l, u, lo, hi, st, v]) => fieldHtml(`route-${k}`, k, l, u, lo, hi, st, v)).join("") +
      `<div class="msg" data-msg="route.level"></div>`;
    fields.addEventListener("input", (e) => this.routeInput(e));
    root.querySelector("#seg-add").addEventListener("click", (e) => {
      const kind = e.target.dataset && e.target.dataset.add;
      if (kind) this.add(kind);
    });
    const list = root.querySelector("#seg-list");
    list.addEventListener("input", (e) => this.segmentInput(e));
    list.addEventListener("change", (e) => this.segmentInput(e));
    list.addEventListener("click", (e) => this.segmentButton(e));
    list.addEventListener("keydown", (e) => {
      const card = e.target.closest(".seg-card");
      if (!card || !e.altKey || (e.key !== "ArrowUp" && e.key !== "ArrowDown")) return;
      e.preventDefault();
      this.move(Number(card.dataset.index), e.key === "ArrowUp" ? -1 : 1, true);
    });
  }

  /** The `[route]` table the cards describe. */
  table() {
    const r = {};
    for (const [k, v] of Object.entries(this.route)) if (k !== "segment") r[k] = v;
    const t = this.routeTexts;
    const put = (key, text) => { const v = parsed(text); if (v === undefined) delete r[key]; else r[key] = v; };
    for (const key of ["head_speed_m_s", "heading_deg", "clock_segment", "max_handle_speed_m_s"]) if (key in t) put(key, t[key]);
    if ("start_x" in t || "start_y" in t) {
      const x = parsed(t.start_x ?? 0), y = parsed(t.start_y ?? 0);
      r.start = [x === undefined ? 0 : x, y === undefined ? 0 : y];
    }
    r.segment = this.texts.map((texts, k) => this.segmentTable(texts, k));
    return r;
  }

  segmentTable(texts, k) {
    const s = { kind: texts.kind };
    const d = KINDS[texts.kind];
    for (const [key] of d.fields) { const v = parsed(texts[key] ?? ""); if (v !== undefined) s[key] = v; }
    if (d.turn) s.turn = texts.turn || d.turn;
    if (d.first && k === 0) {
      if (texts.centre_x !== undefined || texts.centre_y !== undefined) {
        const x = parsed(texts.centre_x ?? ""), y = parsed(texts.centre_y ?? "");
        if (x !== undefined || y !== undefined) s.centre = [x ?? 0, y ?? 0];
      }
      const a = parsed(texts.start_deg ?? "");
      if (a !== undefined) s.start_deg = a;
    }
    return s;
  }

  /** Fill the cards from a `[route]` table. */
  load(route) {
    this.route = { ...(route || {}) };
    this.refused = false;
    const t = {};
    for (const key of ["head_speed_m_s", "heading_deg", "clock_segment", "max_handle_speed_m_s"]) {
      if (this.route[key] !== undefined) t[key] = String(this.route[key]);
    }
    if (Array.isArray(this.route.start)) { t.start_x = String(this.route.start[0]); t.start_y = String(this.route.start[1]); }
    this.routeTexts = t;
    for (const [k, , , , , , v] of ROUTE_FIELDS) {
      const input = this.root.querySelector(`#route-${k}`);
      input.value = t[k] !== undefined ? t[k] : String(v);
      this.syncSlider(input);
    }
    this.texts = (this.route.segment || []).map((s) => {
      const texts = { kind: KINDS[s.kind] ? s.kind : "line" };
      for (const [k, v] of Object.entries(s)) if (k !== "kind" && k !== "centre") texts[k] = String(v);
      if (Array.isArray(s.centre)) { texts.centre_x = String(s.centre[0]); texts.centre_y = String(s.centre[1]); }
      return texts;
    });
    this.render();
  }

  render(focus) {
    const list = this.root.querySelector("#seg-list");
    const n = this.texts.length;
    list.innerHTML = this.texts.map((texts, k) => {
      const d = KINDS[texts.kind];
      const id = (key) => `seg-${k + 1}-${key}`;
      const fields = d.fields.concat(d.first && k === 0 ? d.first : []);
      const kinds = Object.entries(KINDS).map(([kk, dd]) => `<option value="${kk}"${kk === texts.kind ? " selected" : ""}>${dd.title}</option>`).join("");
      const turn = d.turn
        ? `<div class="field"><label for="${id("turn")}">turn</label><select id="${id("turn")}" data-field="turn">` +
          ["left", "right"].map((t) => `<option value="${t}"${(texts.turn || d.turn) === t ? " selected" : ""}>${t}</option>`).join("") +
          `</select></div>`
        : "";
      return `<li class="seg-card" data-index="${k}" data-key="route.segment[${k + 1}]" aria-label="segment ${k + 1}: ${d.title}">` +
        `<div class="seg-head"><span class="seg-no">${k + 1}</span>` +
        `<select class="seg-kind" data-field="kind" aria-label="segment ${k + 1} kind">${kinds}</select>` +
        `<span class="seg-tools">` +
        `<button type="button" data-act="up" aria-label="move segment ${k + 1} up"${k === 0 ? " disabled" : ""}>↑</button>` +
        `<button type="button" data-act="down" aria-label="move segment ${k + 1} down"${k === n - 1 ? " disabled" : ""}>↓</button>` +
        `<button type="button" data-act="duplicate" aria-label="duplicate segment ${k + 1}">dup</button>` +
        `<button type="button" data-act="remove" aria-label="remove segment ${k + 1}">×</button></span></div>` +
        fields.map(([key, l, u, lo, hi, st, v]) => fieldHtml(id(key), key, l, u, lo, hi, st, texts[key] !== undefined ? texts[key] : (d.first && d.first.some((f) => f[0] === key) ? undefined : v))).join("") +
        turn + `<div class="seg-len" data-seg-length></div><div class="msg" data-msg="route.segment[${k + 1}]"></div></li>`;
    }).join("");
    // A card added with defaults holds them as typed text too.
    this.texts.forEach((texts, k) => {
      for (const [key, , , , , , v] of KINDS[texts.kind].fields) if (texts[key] === undefined) texts[key] = String(v);
      void k;
    });
    if (focus) {
      const el = list.querySelector(focus);
      if (el) el.focus();
    }
  }

  /**
   * The fields the page refuses itself (see `fieldProblem`): `{ key, message }` for each
   * unreadable route-level field and the first one of each card, `key` as the server names
   * it (`route.segment[N].field`, `route.heading_deg`).
   */
  problems() {
    const found = [];
    // A route-level field left empty takes its default; one holding half-typed text ("-"
    // on the way to -45) is refused rather than read as empty.
    for (const [key] of ROUTE_FIELDS) {
      const input = this.root.querySelector(`#route-${key}`);
      if (input && input.validity && input.validity.badInput) {
        const name = key.startsWith("start_") ? "route.start" : `route.${key}`;
        found.push({ key: `route.${key}`, message: `${name}: must be a number` });
      }
    }
    this.texts.forEach((texts, k) => {
      const d = KINDS[texts.kind];
      const fields = d.fields.map(([key]) => [key, false]).concat(d.first && k === 0 ? d.first.map(([key]) => [key, true]) : []);
      for (const [key, optional] of fields) {
        const input = this.root.querySelector(`#seg-${k + 1}-${key}`);
        const reason = fieldProblem(texts.kind, key, texts[key], input, optional);
        if (reason) {
          const name = `route.segment[${k + 1}].${key.startsWith("centre_") ? "centre" : key}`;
          found.push({ key: `route.segment[${k + 1}].${key}`, message: `${name}: ${reason}` });
          break;
        }
      }
    });
    return found;
  }

  // After every edit: the owner is told, or, while a field is refused, the fields are marked
  // and the owner told that instead (no request is worth sending).
  changed() {
    const found = this.problems();
    if (found.length) {
      this.clearErrors();
      for (const p of found) this.markError(p.key, p.message);
      this.refused = true;
      this.onRefused(found);
      return;
    }
    if (this.refused) { this.clearErrors(); this.refused = false; }
    this.onChange();
  }

  syncSlider(input) {
    const slider = input.parentElement.querySelector(`input[data-slider="${input.dataset.field}"]`);
    if (!slider) return;
    const v = Number(input.value);
    if (!Number.isFinite(v)) return;
    if (v > Number(slider.max)) slider.max = String(v);
    if (v < Number(slider.min)) slider.min = String(v);
    slider.value = String(v);
  }

  routeInput(e) {
    const el = e.target;
    if (el.dataset.slider) {
      const input = el.parentElement.querySelector(`input[data-field="${el.dataset.slider}"]`);
      input.value = el.value;
      this.routeTexts[el.dataset.slider] = el.value;
    } else if (el.dataset.field) {
      this.routeTexts[el.dataset.field] = el.value;
      this.syncSlider(el);
    } else return;
    this.changed();
  }

  segmentInput(e) {
    const el = e.target;
    const card = el.closest(".seg-card");
    if (!card) return;
    const k = Number(card.dataset.index);
    const texts = this.texts[k];
    if (el.dataset.slider) {
      if (e.type !== "input") return;
      const input = card.querySelector(`input[data-field="${el.dataset.slider}"]`);
      input.value = el.value;
      texts[el.dataset.slider] = el.value;
    } else if (el.dataset.field === "kind") {
      if (e.type !== "change") return;
      this.texts[k] = { kind: el.value };
      this.render(`.seg-card[data-index="${k}"] .seg-kind`);
    } else if (el.dataset.field === "turn") {
      if (e.type !== "change") return;
      texts.turn = el.value;
    } else if (el.dataset.field) {
      if (e.type !== "input") return;
      texts[el.dataset.field] = el.value;
      this.syncSlider(el);
    } else return;
    this.changed();
  }

  segmentButton(e) {
    const button = e.target.closest("button[data-act]");
    if (!button) return;
    const k = Number(button.closest(".seg-card").dataset.index);
    const act = button.dataset.act;
    if (act === "up") this.move(k, -1);
    else if (act === "down") this.move(k, 1);
    else if (act === "duplicate") {
      this.texts.splice(k + 1, 0, { ...this.texts[k] });
      this.render(`.seg-card[data-index="${k + 1}"] button[data-act="duplicate"]`);
      this.changed();
    } else if (act === "remove") {
      this.texts.splice(k, 1);
      const next = Math.min(k, this.texts.length - 1);
      this.render(next >= 0 ? `.seg-card[data-index="${next}"] button[data-act="remove"]` : "#seg-add button");
      this.changed();
    }
  }

  move(k, by, keepFocus) {
    const j = k + by;
    if (j < 0 || j >= this.texts.length) return;
    [this.texts[k], this.texts[j]] = [this.texts[j], this.texts[k]];
    const act = by < 0 ? "up" : "down";
    this.render(keepFocus ? `.seg-card[data-index="${j}"] .seg-kind` : `.seg-card[data-index="${j}"] button[data-act="${act}"]:not([disabled])`);
    this.changed();
  }

  /** Append a card of `kind` with its starting values, and focus its first field. */
  add(kind) {
    this.texts.push({ kind });
    const k = this.texts.length - 1;
    this.render(`#seg-${k + 1}-${KINDS[kind].fields[0][0]}`);
    this.changed();
  }

  /** Clear every mark of a bad field. */
  clearErrors() {
    this.root.querySelectorAll(".seg-card.invalid").forEach((c) => c.classList.remove("invalid"));
    this.root.querySelectorAll("input.invalid, select.invalid").forEach((i) => i.classList.remove("invalid"));
    this.root.querySelectorAll("[data-msg]").forEach((m) => (m.textContent = ""));
  }

  /**
   * Mark the field a route key names (`route.segment[N].field`, `route.head_speed_m_s`)
   * with the server's message; false when the key is none of the designer's.
   */
  markError(key, message) {
    const m = /^(?:config\.)?route\.segment\[(\d+)\](?:\.(\w+))?/.exec(key || "");
    if (m) {
      const card = this.root.querySelector(`.seg-card[data-index="${Number(m[1]) - 1}"]`);
      if (!card) return false;
      card.classList.add("invalid");
      let field = m[2];
      if (field === "centre") field = "centre_x";
      const input = field && card.querySelector(`[data-field="${field}"]`);
      if (input) input.classList.add("invalid");
      card.querySelector(`[data-msg="route.segment[${m[1]}]"]`).textContent = message;
      return true;
    }
    const r = /^(?:config\.)?route(?:\.(\w+))?/.exec(key || "");
    if (!r) return false;
    let field = r[1];
    if (field === "start") field = "start_x";
    const input = field && this.root.querySelector(`#route-fields [data-field="${field}"]`);
    if (input) {
      input.classList.add("invalid");
      this.root.querySelector('[data-msg="route.level"]').textContent = message;
    } else {
      this.root.querySelector('[data-msg="route"]').textContent = message;
    }
    return true;
  }

  /** Write each card's length (from the route preview) on it. */
  showLengths(segments) {
    this.root.querySelectorAll("[data-seg-length]").forEach((el, k) => {
      const s = segments[k];
      el.textContent = s ? `${s.length_m.toFixed(3)} m, from ${s.start_sigma_m.toFixed(2)} m along` : "";
    });
  }
}
