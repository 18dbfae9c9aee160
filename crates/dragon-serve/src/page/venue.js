// The hall asked of the venue fields (width, depth, clearance, m) and whether the
// performance's footprint, with the clearance on every side, fits it: as it stands, or
// turned by 90°. The footprint is the performance's own answer; nothing is measured here.

const $ = (id) => document.getElementById(id);

/** The hall of the venue fields, { w, d, c } in metres, or null while none is given. */
export function venue() {
  const w = Number($("venue-width").value), d = Number($("venue-depth").value);
  const c = Number($("venue-clearance").value) || 0;
  if (!(w > 0 && d > 0)) return null;
  return { w, d, c };
}

/** The venue line: whether performance `p`'s footprint fits the hall (null: none in yet). */
export function showVenue(p) {
  const msg = $("venue-msg");
  const v = venue();
  if (!v) { msg.textContent = ""; return; }
  if (!p) { msg.textContent = `hall ${v.w} × ${v.d} m: waiting for the footprint`; msg.className = "msg note"; return; }
  const f = p.footprint;
  const fw = f.max_x_m - f.min_x_m + 2 * v.c, fd = f.max_y_m - f.min_y_m + 2 * v.c;
  const fits = fw <= v.w && fd <= v.d;
  const turned = fd <= v.w && fw <= v.d;
  msg.className = fits ? "msg ok" : "msg";
  msg.textContent = fits
    ? `fits: the footprint with ${v.c} m clearance is ${fw.toFixed(2)} × ${fd.toFixed(2)} m in the ${v.w} × ${v.d} m hall`
    : `does not fit: the footprint with ${v.c} m clearance is ${fw.toFixed(2)} × ${fd.toFixed(2)} m, the hall ${v.w} × ${v.d} m` +
      (turned ? " (it would fit turned by 90°)" : "");
}
