// The explorer's one way to its server: POST a JSON body to /api/<endpoint>. A JSON answer
// comes back parsed, anything else (a workbook, a PDF) as a Blob; an error carries the
// API's status and `key`, the configuration key at fault.

/**
 * POST `body` to /api/<endpoint>. `options.timeoutMs` aborts after that long;
 * `options.signal` aborts when a newer request replaces this one.
 */
export async function post(endpoint, body, options = {}) {
  const abort = new AbortController();
  const timer = options.timeoutMs ? setTimeout(() => abort.abort(), options.timeoutMs) : null;
  const outer = options.signal;
  const forward = () => abort.abort();
  if (outer) {
    if (outer.aborted) abort.abort();
    else outer.addEventListener("abort", forward, { once: true });
  }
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
    if (outer) outer.removeEventListener("abort", forward);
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

/**
 * The latest of a stream of requests: each `run` aborts the one before, and its answer is
 * handed on only if no newer request was made meanwhile, so a stale answer is never shown.
 */
export class Latest {
  constructor() {
    this.seq = 0;
    this.abort = null;
  }

  /** Start a request; resolves to { seq, value } or { seq, error }, or null when superseded. */
  async run(endpoint, body, options = {}) {
    if (this.abort) this.abort.abort();
    const abort = new AbortController();
    this.abort = abort;
    const seq = ++this.seq;
    try {
      const value = await post(endpoint, body, { ...options, signal: abort.signal });
      return seq === this.seq ? { seq, value } : null;
    } catch (error) {
      // Aborted by a newer request: dropped; aborted by its own time limit: an error.
      if (seq !== this.seq) return null;
      if (error.name === "AbortError") error.message = `${endpoint}: no answer within ${(options.timeoutMs || 0) / 1000} s`;
      return { seq, error };
    }
  }

  /** Whether `seq` is still the latest request. */
  current(seq) {
    return seq === this.seq;
  }

  /** Drop whatever is in flight. */
  cancel() {
    this.seq += 1;
    if (this.abort) this.abort.abort();
    this.abort = null;
  }
}

/** Offer `blob` as a download named `name`. */
export function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}
