// The drum of the tempo plan: a click on every beat, the bar's first beat accented, played
// through the Web Audio API. The head carrier steps once a beat, so beat n falls when the
// head has come n strides from the span's start (as in `dragon tempo`'s tempo.mid and
// tempo.wav). The clicks are scheduled a little ahead on the AudioContext's own clock, which
// runs steadily whatever the page's frames do; the playing clock is read from it too, so the
// dragon drawn and the click heard keep together.

// How far ahead clicks are scheduled, s of audio time, and how often the schedule is topped
// up: a page busy for most of a second still has every click on time (a pause, a jump or a
// new rate drops those not yet heard, and the mute acts at once, so nothing waits on it).
const AHEAD_S = 1.0;
// A click found later than this (the page was away) is not played at all.
const LATE_S = 0.1;
const TOP_UP_MS = 25;
// The click: a short sine burst falling in pitch, higher and louder on the bar's first beat.
const CLICK_S = 0.045;
const ACCENT_HZ = 1760, BEAT_HZ = 1175;
const ACCENT_GAIN = 0.9, BEAT_GAIN = 0.5;
// The log kept for checks, at most this many clicks (the latest).
const LOG_MAX = 4000;

export class Drum {
  constructor() {
    this.ctx = null;
    this.master = null;
    this.muted = false;
    this.beats = null;       // the plan's time at every beat, s
    this.beatsPerBar = 4;
    this.bpmAt = null;       // (plan time) -> BPM, for the log
    this.anchor = null;      // { plan, audio, rate }: plan time `plan` sounds at audio time `audio`
    this.next = 0;           // the next beat to schedule
    this.timer = null;
    this.pending = [];       // oscillators scheduled and not yet over
    this.log = [];
  }

  // The beats of a new plan (`times`, s from the plan's start), `beatsPerBar` to a bar.
  setPlan(times, beatsPerBar, bpmAt) {
    this.stop();
    this.beats = times;
    this.beatsPerBar = beatsPerBar;
    this.bpmAt = bpmAt;
  }

  clearPlan() {
    this.stop();
    this.beats = null;
  }

  // The AudioContext, made on the first play (a click on the page lets it start).
  context() {
    if (this.ctx) return this.ctx;
    const Ctx = window.AudioContext || window.webkitAudioContext;
    if (!Ctx) return null;
    this.ctx = new Ctx();
    this.master = this.ctx.createGain();
    this.master.gain.value = this.muted ? 0 : 1;
    this.master.connect(this.ctx.destination);
    // A drum started while the context was suspended starts again once its clock runs.
    this.ctx.addEventListener("statechange", () => {
      if (this.anchor && !this.anchor.running && this.running()) {
        this.restart(this.onRestart ? this.onRestart() : this.anchor.plan, this.anchor.rate);
      }
    });
    return this.ctx;
  }

  // Whether the audio clock runs (a suspended context's clock stands still).
  running() {
    return !!this.ctx && this.ctx.state === "running";
  }

  // Start (or move) the drum at plan time `plan`, playing `rate` times as fast.
  start(plan, rate) {
    const ctx = this.context();
    if (!ctx || !this.beats) return;
    if (ctx.state !== "running") ctx.resume().catch(() => {});
    this.restart(plan, rate);
  }

  restart(plan, rate) {
    this.silencePending();
    const ctx = this.ctx;
    // A few milliseconds' margin, so that a beat right at the start is not already late.
    this.anchor = { plan, audio: ctx.currentTime + 0.02, rate, running: this.running() };
    this.next = firstAtOrAfter(this.beats, plan);
    if (this.timer === null) this.timer = setInterval(() => this.topUp(), TOP_UP_MS);
    this.topUp();
  }

  // The plan's time now by the audio clock, or null when the drum does not keep the time:
  // the time of the sound being heard, the output's latency after it was played.
  planTime() {
    if (!this.anchor || !this.running()) return null;
    const a = this.anchor;
    const heard = this.ctx.currentTime - (this.ctx.outputLatency || 0);
    return a.plan + Math.max(0, heard - a.audio) * a.rate;
  }

  stop() {
    if (this.timer !== null) clearInterval(this.timer);
    this.timer = null;
    this.anchor = null;
    this.silencePending();
  }

  setMuted(muted) {
    this.muted = muted;
    if (this.master) this.master.gain.setValueAtTime(muted ? 0 : 1, this.ctx.currentTime);
  }

  // Schedule every beat that falls before the horizon.
  topUp() {
    if (!this.anchor || !this.running()) return;
    const ctx = this.ctx, a = this.anchor;
    const now = ctx.currentTime, horizon = now + AHEAD_S;
    this.pending = this.pending.filter((p) => p.end > now);
    while (this.next < this.beats.length) {
      const n = this.next;
      const at = a.audio + (this.beats[n] - a.plan) / a.rate;
      if (at > horizon) break;
      this.next += 1;
      if (at < now - LATE_S) continue; // long past: not played late
      const spacing = n + 1 < this.beats.length ? (this.beats[n + 1] - this.beats[n]) / a.rate : CLICK_S * 2;
      const accent = n % this.beatsPerBar === 0;
      const when = Math.max(at, now);
      const entry = {
        audio_s: when, late_s: when - at, plan_s: this.beats[n], beat: n, bar: Math.floor(n / this.beatsPerBar) + 1,
        accent, rate: a.rate, bpm: this.bpmAt ? this.bpmAt(this.beats[n]) : null, muted: this.muted,
      };
      this.click(when, accent, Math.min(CLICK_S, 0.6 * spacing), entry);
      this.log.push(entry);
      if (this.log.length > LOG_MAX) this.log.splice(0, this.log.length - LOG_MAX);
    }
  }

  click(at, accent, length, entry) {
    const ctx = this.ctx;
    const osc = ctx.createOscillator();
    const gain = ctx.createGain();
    const hz = accent ? ACCENT_HZ : BEAT_HZ;
    osc.type = "sine";
    osc.frequency.setValueAtTime(hz, at);
    osc.frequency.exponentialRampToValueAtTime(hz * 0.5, at + length);
    gain.gain.setValueAtTime(0.0001, at);
    gain.gain.exponentialRampToValueAtTime(accent ? ACCENT_GAIN : BEAT_GAIN, at + 0.002);
    gain.gain.exponentialRampToValueAtTime(0.0001, at + length);
    osc.connect(gain);
    gain.connect(this.master);
    osc.start(at);
    osc.stop(at + length + 0.005);
    this.pending.push({ osc, gain, at, end: at + length + 0.005, entry });
  }

  // Clicks scheduled but not yet heard are dropped (a pause, a new rate, a jump), and taken
  // off the log.
  silencePending() {
    const now = this.ctx ? this.ctx.currentTime : 0;
    const dropped = new Set();
    for (const p of this.pending) {
      try { p.osc.stop(); } catch (e) { /* already over */ }
      p.gain.disconnect();
      if (p.at > now) dropped.add(p.entry);
    }
    if (dropped.size) this.log = this.log.filter((e) => !dropped.has(e));
    this.pending = [];
  }
}

// The first index whose value is at least `x` in the increasing `xs`.
function firstAtOrAfter(xs, x) {
  let lo = 0, hi = xs.length;
  while (lo < hi) { const mid = (lo + hi) >> 1; if (xs[mid] < x) lo = mid + 1; else hi = mid; }
  return lo;
}
