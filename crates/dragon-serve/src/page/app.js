// bench-dragon explorer: draws the formation the server computes for the current time,
// plays it, and keeps the configuration form, the answers and the downloads in step.
// Everything comes from this page's own server (no network beyond it).
"use strict";

(function () {
  // ---- the configuration form: every key of [dragon], [coil], [turn] ----------------------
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
    extra: {},           // tables beyond the form (route, animate) from a pasted file
    motion: "coil",
    info: null,          // /api/motion: span, route polyline, names, dimensions
    frame: null,         // the last formation drawn
    time_s: 0,
    playing: false,
    rate: 10,
    firstContact: null,
    view: { cx: 0, cy: 0, scale: 20 },
    generation: 0,       // bumps on every accepted change; late replies are dropped
    inflight: false,
    wanted: null,        // a time asked for while a request was in flight
    hover: null,         // bench index under the pointer (0-based)
    pinned: null,
    ready: false,
    rafCount: 0,
    drawn: 0,            // frames actually redrawn (something had changed)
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

  function formConfig() {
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
    for (const [k, v] of Object.entries(state.extra)) config[k] = v;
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
    document.querySelectorAll("[data-msg]").forEach((m) => (m.textContent = ""));
    document.querySelectorAll("input.invalid").forEach((i) => i.classList.remove("invalid"));
    $("global-msg").textContent = "";
  }

  // `key` is the API's own "key" field: the configuration key at fault, when one is.
  function showError(message, apiKey) {
    const key = (apiKey || "").replace(/^config\./, "").replace(/\[\d+\]/g, "");
    let target = document.querySelector(`[data-msg="${key}"]`);
    const input = document.querySelector(`input[data-key="${key}"]`);
    if (input) input.classList.add("invalid");
    if (!target && key.startsWith("route")) target = document.querySelector('[data-msg="route"]');
    (target || $("global-msg")).textContent = message;
  }

  // ---- the API ------------------------------------------------------------------------------
  async function post(endpoint, body, timeoutMs) {
    const abort = new AbortController();
    const timer = timeoutMs ? setTimeout(() => abort.abort(), timeoutMs) : null;
    let response;
    try {
      response = await fetch(`/api/${endpoint}`, {
        method: "POST",
        headers: { "Content-Type": "application/json" },
        body: JSON.stringify(body),
        signal: abort.signal,
      });
    } finally {
      if (timer) clearTimeout(timer);
    }
    const type = response.headers.get("Content-Type") || "";
    if (!type.startsWith("application/json")) {
      if (!response.ok) throw new Error(`${endpoint}: HTTP ${response.status}`);
      return response.blob();
    }
    const value = await response.json();
    if (!response.ok) {
      const e = new Error(value.error || `HTTP ${response.status}`);
      e.status = response.status;
      e.key = value.key;
      throw e;
    }
    return value;
  }

  // ---- applying a configuration -------------------------------------------------------------
  let debounce = null;
  let answersTimer = null;
  function scheduleApply() {
    clearTimeout(debounce);
    debounce = setTimeout(() => applyConfig(formConfig()), 120);
  }

  async function applyConfig(config, keepTime) {
    let info;
    try {
      info = await post("motion", { config, motion: state.motion });
    } catch (e) {
      clearMessages();
      showError(e.message, e.key);
      return false;
    }
    clearMessages();
    const first = state.info === null;
    const sameMotion = state.info && state.info.motion === info.motion;
    state.config = config;
    state.info = info;
    state.generation += 1;
    state.firstContact = null;
    state.frame = null;
    const [from, to] = info.span_s;
    const scrub = $("scrubber");
    scrub.min = from;
    scrub.max = to;
    if (!keepTime || state.time_s < from || state.time_s > to) {
      state.time_s = sameMotion ? Math.min(Math.max(state.time_s, from), to) : from;
    }
    updateTimeUi();
    if (first || !sameMotion) fit();
    drawLegend();
    requestFrame(state.time_s);
    findFirstContact();
    if ($("auto-answers").checked) {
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

  function placeContactMark() {
    const mark = $("contact-mark");
    const c = state.firstContact;
    if (!c || !state.info) { mark.hidden = true; return; }
    const [from, to] = state.info.span_s;
    const f = (c.time_s - from) / (to - from);
    // The thumb travels over the width less its own (about 16 px).
    const w = $("scrubber").clientWidth;
    mark.style.left = `${8 + f * (w - 16)}px`;
    mark.title = `first contact at t = ${c.time_s.toFixed(6)} s: benches ${c.benches[0]} and ${c.benches[1]}`;
    mark.hidden = false;
  }

  // ---- formations ---------------------------------------------------------------------------
  async function requestFrame(time_s) {
    if (state.inflight) { state.wanted = time_s; return; }
    state.inflight = true;
    const generation = state.generation;
    try {
      const r = await post("formation", { config: state.config, motion: state.motion, times_s: [time_s] });
      if (generation === state.generation) {
        state.frame = r.frames[0];
        updateScale(state.frame);
        state.ready = true;
        updateStatus();
      }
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

  function benchLabel(b) {
    const names = state.info ? state.info.names : [];
    return `${b} (${names[b - 1] || ""})`;
  }

  function updateStatus() {
    const f = state.frame;
    if (!f) return;
    $("closest-label").textContent = f.closest
      ? `closest pair: benches ${benchLabel(f.closest.benches[0])} and ${benchLabel(f.closest.benches[1])}, ${f.closest.separation_m >= 0 ? "gap" : "overlap"} ${Math.abs(f.closest.separation_m).toFixed(4)} m`
      : "closest pair: none";
    $("contact-label").textContent = f.contacts.length
      ? `CONTACT: ${f.contacts.slice(0, 3).map((c) => `${benchLabel(c.benches[0])} × ${benchLabel(c.benches[1])}`).join(", ")}${f.contacts.length > 3 ? ` and ${f.contacts.length - 3} more` : ""}`
      : "";
  }

  // ---- time ---------------------------------------------------------------------------------
  function setTime(t) {
    if (!state.info) return;
    const [from, to] = state.info.span_s;
    state.time_s = Math.min(Math.max(t, from), to);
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
    state.playing = on;
    $("play").textContent = on ? "pause" : "play";
    if (on && state.info && state.time_s >= state.info.span_s[1]) setTime(state.info.span_s[0]);
  }

  // ---- view ---------------------------------------------------------------------------------
  // The canvas size in CSS pixels, measured once per drawn frame (reading the layout for
  // every point would cost more than the drawing).
  let measured = null;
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
    const { x_m, y_m } = state.info.route;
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

  // ---- speed colours ------------------------------------------------------------------------
  // Linear on each side of the head's speed, out to the slowest and fastest handle of the
  // formation shown (rounded outwards to two figures, changed only when the speeds leave the
  // scale or shrink to under 40 % of it), so that the 0.1 % spread along a coiling chain is
  // as clear as the 60 % of a tight turn. Slower than the head: yellow → green → blue;
  // faster: purples.
  const SLOW = [[250, 250, 240], [237, 248, 177], [199, 233, 180], [127, 205, 187], [65, 182, 196], [29, 145, 192], [34, 94, 168], [12, 44, 132]];
  const FAST = [[250, 250, 240], [239, 237, 245], [218, 218, 235], [188, 189, 220], [158, 154, 200], [128, 125, 186], [106, 81, 163], [74, 20, 134]];
  const scale = { lo: 0.999, head: 1, hi: 1 };

  function niceUp(x) {
    if (!(x > 0)) return 0;
    const decade = Math.pow(10, Math.floor(Math.log10(x)));
    const m = [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10].find((k) => k * decade >= x * (1 - 1e-12));
    return m * decade;
  }

  function updateScale(frame) {
    const v = state.info.head_speed_m_s;
    let lo = v, hi = v;
    for (const s of frame.speed_m_s) if (Number.isFinite(s)) { lo = Math.min(lo, s); hi = Math.max(hi, s); }
    const below = v - lo, above = hi - v;
    const needed = Math.max(below, above);
    const current = Math.max(scale.head - scale.lo, scale.hi - scale.head);
    const outside = scale.head !== v || lo < scale.lo || hi > scale.hi;
    if (!outside && needed >= 0.4 * current) return;
    const floor = 1e-6 * v;
    scale.head = v;
    scale.lo = below > floor ? v - niceUp(below) : v;
    scale.hi = above > floor ? v + niceUp(above) : v;
    if (scale.lo === v && scale.hi === v) scale.lo = v - floor;
    drawLegend();
  }

  function ramp(stops, f) {
    const x = Math.min(Math.max(f, 0), 1) * (stops.length - 1);
    const i = Math.min(Math.floor(x), stops.length - 2);
    const t = x - i;
    const a = stops[i], b = stops[i + 1];
    return `rgb(${Math.round(a[0] + (b[0] - a[0]) * t)},${Math.round(a[1] + (b[1] - a[1]) * t)},${Math.round(a[2] + (b[2] - a[2]) * t)})`;
  }

  function speedColour(speed) {
    const v = scale.head;
    if (speed < v) return ramp(SLOW, (v - speed) / (v - scale.lo || 1));
    return ramp(FAST, (speed - v) / (scale.hi - v || 1));
  }

  function drawLegend() {
    const bar = $("legend-bar");
    const g = bar.getContext("2d");
    const { lo, head, hi } = scale;
    for (let x = 0; x < bar.width; x++) {
      g.fillStyle = speedColour(lo + ((hi - lo) * (x + 0.5)) / bar.width);
      g.fillRect(x, 0, 1, bar.height);
    }
    const ticks = $("legend-ticks");
    ticks.innerHTML = "";
    const decimals = Math.min(8, Math.max(2, Math.ceil(-Math.log10((hi - lo) / 20))));
    const values = [lo, head, hi];
    if (head - lo > 0) values.push((lo + head) / 2);
    if (hi - head > 0) values.push((head + hi) / 2);
    for (const value of [...new Set(values)]) {
      const span = document.createElement("span");
      const at = (value - lo) / (hi - lo);
      span.style.left = `${at * 100}%`;
      span.style.transform = at <= 0 ? "none" : at >= 1 ? "translateX(-100%)" : "translateX(-50%)";
      span.textContent = value.toFixed(decimals);
      ticks.appendChild(span);
    }
  }

  // ---- drawing ------------------------------------------------------------------------------
  function benchCorners(f, b) {
    const d = state.info.dragon;
    const fx = f.x_m[b], fy = f.y_m[b], rx = f.x_m[b + 1], ry = f.y_m[b + 1];
    let ax = fx - rx, ay = fy - ry;
    const len = Math.hypot(ax, ay) || 1;
    ax /= len; ay /= len;
    const nx = -ay, ny = ax;
    const o = d.hole_offset_m, hw = d.width_m / 2;
    const F = [fx + ax * o, fy + ay * o], R = [rx - ax * o, ry - ay * o];
    return [
      [F[0] + nx * hw, F[1] + ny * hw], [R[0] + nx * hw, R[1] + ny * hw],
      [R[0] - nx * hw, R[1] - ny * hw], [F[0] - nx * hw, F[1] - ny * hw],
    ];
  }

  function pathCorners(corners) {
    ctx.beginPath();
    corners.forEach(([x, y], i) => {
      const [px, py] = worldToScreen(x, y);
      if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    });
    ctx.closePath();
  }

  // The route and the turnaround circle change only with the view: drawn once into a layer.
  const layer = document.createElement("canvas");
  let layerKey = "";
  function background(w, h, dpr) {
    const v = state.view;
    const key = `${w}x${h}@${dpr} ${v.cx} ${v.cy} ${v.scale} ${state.generation}`;
    if (key === layerKey) return layer;
    layerKey = key;
    layer.width = canvas.width;
    layer.height = canvas.height;
    const g = layer.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = "#ffffff";
    g.fillRect(0, 0, w, h);
    const [ox, oy] = worldToScreen(0, 0);
    g.strokeStyle = "#b8c0cc";
    g.setLineDash([6, 5]);
    g.lineWidth = 1;
    g.beginPath();
    g.arc(ox, oy, state.info.turn_radius_m * v.scale, 0, 2 * Math.PI);
    g.stroke();
    g.setLineDash([]);
    const { x_m, y_m } = state.info.route;
    g.strokeStyle = "#9aa3b2";
    g.beginPath();
    for (let i = 0; i < x_m.length; i++) {
      const [px, py] = worldToScreen(x_m[i], y_m[i]);
      if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
    }
    g.stroke();
    return layer;
  }

  function draw() {
    const { w, h, dpr } = size();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (!state.info) {
      ctx.fillStyle = "#ffffff";
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      return;
    }
    ctx.drawImage(background(w, h, dpr), 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const f = state.frame;
    if (!f) return;
    const benches = f.x_m.length - 1;
    const lineW = Math.max(0.5, Math.min(1.5, state.view.scale * 0.02));
    // Tail first, so the head is drawn on top.
    for (let b = benches - 1; b >= 0; b--) {
      const corners = benchCorners(f, b);
      pathCorners(corners);
      ctx.fillStyle = b === 0 ? "#00c040" : speedColour(0.5 * (f.speed_m_s[b] + f.speed_m_s[b + 1]));
      ctx.fill();
      ctx.strokeStyle = b === 0 ? "#006020" : "#3c4454";
      ctx.lineWidth = lineW;
      ctx.stroke();
    }
    // Contacts in red.
    ctx.strokeStyle = "#e00000";
    ctx.lineWidth = Math.max(2, lineW * 2);
    for (const c of f.contacts) {
      for (const b of c.benches) { pathCorners(benchCorners(f, b - 1)); ctx.stroke(); }
    }
    // The closest pair: both outlines in orange, a link between their nearest corners, and
    // the separation.
    if (f.closest) {
      const [a, b] = f.closest.benches.map((k) => k - 1);
      const colour = f.closest.separation_m < 0 ? "#e00000" : "#ff8c00";
      const ca = benchCorners(f, a), cb = benchCorners(f, b);
      ctx.strokeStyle = colour;
      ctx.lineWidth = 2.5;
      pathCorners(ca); ctx.stroke();
      pathCorners(cb); ctx.stroke();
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
    if (sel !== null && sel < benches) {
      pathCorners(benchCorners(f, sel));
      ctx.strokeStyle = "#111";
      ctx.lineWidth = 2.5;
      ctx.stroke();
    }
  }

  // ---- the closest pair's label -------------------------------------------------------------
  // The separation is written in a box beside the dragon, never on it: spots on rings around
  // the pair, nearest first, are tried until a box touches no bench, lies inside the canvas
  // (a phone's too) and clears the legend and the status line; a leader line joins it to the
  // pair. The spot is kept while the frame and the view stay the same.
  let closestLabel = null;
  let closestKey = "";
  const LABEL_H = 20, LABEL_GAP = 3;

  function overlayBoxes() {
    const c = canvas.getBoundingClientRect();
    return ["legend", "status-line"].map((id) => {
      const r = $(id).getBoundingClientRect();
      return { x: r.left - c.left, y: r.top - c.top, w: r.width, h: r.height };
    });
  }

  function boxesMeet(a, b) {
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
  }

  // A convex quadrilateral (screen corners) against an axis-aligned box: separating axes are
  // the box's two and the quadrilateral's edge normals.
  function quadMeetsBox(q, box) {
    const xs = q.map((p) => p[0]), ys = q.map((p) => p[1]);
    if (Math.max(...xs) < box.x || Math.min(...xs) > box.x + box.w) return false;
    if (Math.max(...ys) < box.y || Math.min(...ys) > box.y + box.h) return false;
    const corners = [[box.x, box.y], [box.x + box.w, box.y], [box.x + box.w, box.y + box.h], [box.x, box.y + box.h]];
    for (let i = 0; i < 2; i++) {
      const nx = q[i + 1][1] - q[i][1], ny = q[i][0] - q[i + 1][0];
      const proj = (p) => p[0] * nx + p[1] * ny;
      const qa = q.map(proj), ba = corners.map(proj);
      if (Math.max(...qa) < Math.min(...ba) || Math.max(...ba) < Math.min(...qa)) return false;
    }
    return true;
  }

  function placeClosestLabel(f, boxW, anchor) {
    const { w, h } = size();
    const quads = [];
    for (let b = 0; b < f.x_m.length - 1; b++) {
      quads.push(benchCorners(f, b).map(([x, y]) => worldToScreen(x, y)));
    }
    const overlays = overlayBoxes();
    const fits = (box) => {
      if (box.x < 4 || box.y < 4 || box.x + box.w > w - 4 || box.y + box.h > h - 4) return false;
      const grown = { x: box.x - LABEL_GAP, y: box.y - LABEL_GAP, w: box.w + 2 * LABEL_GAP, h: box.h + 2 * LABEL_GAP };
      return !overlays.some((o) => boxesMeet(o, grown)) && !quads.some((q) => quadMeetsBox(q, grown));
    };
    const reach = Math.hypot(w, h);
    for (let r = 28, ring = 0; r < reach; r += 14, ring++) {
      const n = 16;
      for (let k = 0; k < n; k++) {
        const a = (2 * Math.PI * (k + (ring % 2) / 2)) / n - Math.PI / 4;
        const box = { x: anchor[0] + r * Math.cos(a) - boxW / 2, y: anchor[1] - r * Math.sin(a) - LABEL_H / 2, w: boxW, h: LABEL_H };
        if (fits(box)) return box;
      }
    }
    // Nowhere free (the dragon fills the view): the top right corner, over the drawing.
    return { x: w - boxW - 8, y: 8, w: boxW, h: LABEL_H };
  }

  function drawClosestLabel(f, text, colour, anchor) {
    ctx.font = "bold 13px DejaVu Sans, sans-serif";
    const boxW = Math.ceil(ctx.measureText(text).width) + 12;
    const v = state.view;
    const key = `${f.time_s} ${v.cx} ${v.cy} ${v.scale} ${state.generation} ${size().w}x${size().h} ${text}`;
    if (key !== closestKey || !closestLabel) {
      closestKey = key;
      closestLabel = placeClosestLabel(f, boxW, anchor);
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
  // so the page never holds more than three connections and no row stays busy for ever.
  async function computeAnswers() {
    const generation = state.generation;
    const config = state.config;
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
        const d = await post(endpoint, { config }, 60000);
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
  function tomlValue(v) {
    if (typeof v === "number") return Number.isFinite(v) ? String(v) : "nan";
    if (typeof v === "boolean") return String(v);
    if (typeof v === "string") return JSON.stringify(v);
    if (Array.isArray(v)) return `[${v.map(tomlValue).join(", ")}]`;
    return JSON.stringify(String(v));
  }

  function tomlTable(name, table, out) {
    const scalars = [], tables = [], arrays = [];
    for (const [k, v] of Object.entries(table)) {
      if (Array.isArray(v) && v.length && v.every((e) => e && typeof e === "object" && !Array.isArray(e))) arrays.push([k, v]);
      else if (v && typeof v === "object" && !Array.isArray(v)) tables.push([k, v]);
      else scalars.push([k, v]);
    }
    if (name && (scalars.length || (!tables.length && !arrays.length))) out.push(`[${name}]`);
    for (const [k, v] of scalars) out.push(`${k} = ${tomlValue(v)}`);
    if (name) out.push("");
    for (const [k, v] of tables) tomlTable(name ? `${name}.${k}` : k, v, out);
    for (const [k, list] of arrays) {
      for (const item of list) {
        out.push(`[[${name ? `${name}.${k}` : k}]]`);
        for (const [ik, iv] of Object.entries(item)) out.push(`${ik} = ${tomlValue(iv)}`);
        out.push("");
      }
    }
  }

  function configToml() {
    const out = ["# bench-dragon configuration, from the live explorer: dragon --config this-file", ""];
    tomlTable("", state.config, out);
    return out.join("\n").replace(/\n{3,}/g, "\n\n");
  }

  function download(name, blob) {
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.appendChild(a);
    a.click();
    setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  }

  $("dl-toml").addEventListener("click", () => {
    download("config.toml", new Blob([configToml()], { type: "application/toml" }));
  });
  document.querySelectorAll(".dl-xlsx").forEach((button) => {
    button.addEventListener("click", async () => {
      const name = button.dataset.name;
      button.disabled = true;
      $("dl-msg").textContent = "";
      try {
        const blob = await post("workbook", { config: state.config, name });
        download(`${name}.xlsx`, blob);
      } catch (e) {
        $("dl-msg").textContent = e.message;
      } finally {
        button.disabled = false;
      }
    });
  });

  // ---- controls -----------------------------------------------------------------------------
  document.querySelectorAll("input[data-key]").forEach((input) => input.addEventListener("input", scheduleApply));
  $("motion").addEventListener("change", () => {
    state.motion = $("motion").value;
    applyConfig(state.config);
  });
  $("route-apply").addEventListener("click", async () => {
    const text = $("route-toml").value;
    try {
      const r = await post("parse-toml", { toml: text });
      state.extra = {};
      for (const [k, v] of Object.entries(r.config)) {
        if (FIELDS[k]) continue;
        state.extra[k] = v;
      }
      setForm(r.config);
      if (!examples[$("route-choice").value]) $("route-choice").value = "pasted";
      if (state.extra.route) { state.motion = "route"; $("motion").value = "route"; }
      applyConfig(formConfig());
    } catch (e) {
      document.querySelector('[data-msg="route"]').textContent = e.message;
    }
  });
  const examples = {};
  $("route-choice").addEventListener("change", () => {
    const choice = $("route-choice").value;
    if (choice === "contest") {
      delete state.extra.route;
      state.motion = "route";
      $("motion").value = "route";
      applyConfig(formConfig());
    } else {
      if (examples[choice]) $("route-toml").value = examples[choice];
      $("route-apply").click();
    }
  });
  $("play").addEventListener("click", () => setPlaying(!state.playing));
  $("step-back").addEventListener("click", () => { setPlaying(false); setTime(state.time_s - tableStep()); });
  $("step-forward").addEventListener("click", () => { setPlaying(false); setTime(state.time_s + tableStep()); });
  $("rate").addEventListener("change", () => (state.rate = Number($("rate").value)));
  $("scrubber").addEventListener("input", () => setTime(Number($("scrubber").value)));
  $("contact-mark").addEventListener("click", () => {
    if (state.firstContact) { setPlaying(false); setTime(state.firstContact.time_s); }
  });
  $("fit").addEventListener("click", fit);
  $("zoom-in").addEventListener("click", () => { const { w, h } = size(); zoomAt(w / 2, h / 2, 1.5); });
  $("zoom-out").addEventListener("click", () => { const { w, h } = size(); zoomAt(w / 2, h / 2, 1 / 1.5); });
  $("compute").addEventListener("click", computeAnswers);
  window.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT" || e.target.tagName === "TEXTAREA" || e.target.tagName === "SELECT") return;
    if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
    if (e.key === "ArrowRight") { setPlaying(false); setTime(state.time_s + tableStep()); }
    if (e.key === "ArrowLeft") { setPlaying(false); setTime(state.time_s - tableStep()); }
  });
  window.addEventListener("resize", placeContactMark);

  // ---- the loop -----------------------------------------------------------------------------
  let last = null;
  let drawnKey = "";
  let drawnFrame = null;
  function tick(now) {
    state.rafCount += 1;
    if (last !== null && state.playing && state.info) {
      const dt = Math.min((now - last) / 1000, 0.25);
      const end = state.info.span_s[1];
      state.time_s = Math.min(state.time_s + dt * state.rate, end);
      updateTimeUi();
      requestFrame(state.time_s);
      if (state.time_s >= end) setPlaying(false);
    }
    last = now;
    measured = null;
    const key = `${state.generation} ${state.frame ? state.frame.time_s : ""} ${state.view.cx} ${state.view.cy} ${state.view.scale} ${state.hover} ${state.pinned} ${canvas.clientWidth}x${canvas.clientHeight}`;
    if (key !== drawnKey || state.frame !== drawnFrame) {
      draw();
      drawnKey = key;
      drawnFrame = state.frame;
      state.drawn += 1;
    }
    requestAnimationFrame(tick);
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
    worldToScreen,
    view: () => ({ ...state.view, ...size() }),
    closestLabel: () => closestLabel && { ...closestLabel },
    measureFps,
    configToml,
    setTime,
    setPlaying,
  };

  (async function start() {
    try {
      const list = (await post("examples", {})).examples;
      const select = $("route-choice");
      for (const e of list) {
        const option = document.createElement("option");
        option.value = `example:${e.file}`;
        option.textContent = `example: ${e.title} (routes/${e.file})`;
        select.insertBefore(option, select.lastElementChild);
        examples[option.value] = e.toml;
      }
    } catch (e) { /* no examples */ }
    let initial = {};
    try { initial = (await post("initial-config", {})).config || {}; } catch (e) { /* contest values */ }
    setForm(initial);
    for (const [k, v] of Object.entries(initial)) if (!FIELDS[k]) state.extra[k] = v;
    if (state.extra.route) { state.motion = "route"; $("motion").value = "route"; }
    await applyConfig(formConfig());
    requestAnimationFrame(tick);
  })();
})();
