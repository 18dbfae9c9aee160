//! Frame differencing for the GIF. A frame after the first is stored as the smallest
//! rectangle holding every pixel that differs from the frame before, drawn over that frame
//! (disposal "keep"), with the pixels inside it that did not change written as the palette's
//! transparent index. Those form long runs of one index, which LZW packs to almost nothing, so
//! a frame costs about what moved in it rather than its whole area.

/// The part of a frame that is written: its place and its indexed pixels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Patch {
    /// Left edge in the full frame, in pixels.
    pub left: u16,
    /// Top edge in the full frame, in pixels.
    pub top: u16,
    /// Width in pixels.
    pub width: u16,
    /// Height in pixels.
    pub height: u16,
    /// Row by row, `width × height` palette indices.
    pub pixels: Vec<u8>,
}

/// What `next` adds to `prev` (both `width × height` indexed frames): the rectangle in which
/// they differ, unchanged pixels as `transparent` when there is such an index. Identical
/// frames give one transparent pixel (or a copy of one), since every frame must be written
/// for its delay.
pub(crate) fn patch(
    prev: &[u8],
    next: &[u8],
    width: u16,
    height: u16,
    transparent: Option<u8>,
) -> Patch {
    let w = width as usize;
    debug_assert_eq!(prev.len(), w * height as usize);
    debug_assert_eq!(prev.len(), next.len());
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for (y, (a, b)) in prev.chunks_exact(w).zip(next.chunks_exact(w)).enumerate() {
        if a == b {
            continue;
        }
        let first = a.iter().zip(b).position(|(p, q)| p != q).unwrap_or(0);
        let last = w
            - 1
            - a.iter()
                .rev()
                .zip(b.iter().rev())
                .position(|(p, q)| p != q)
                .unwrap_or(0);
        x0 = x0.min(first);
        x1 = x1.max(last);
        y0 = y0.min(y);
        y1 = y;
    }
    if x0 == usize::MAX {
        return Patch {
            left: 0,
            top: 0,
            width: 1,
            height: 1,
            pixels: vec![transparent.unwrap_or(next[0])],
        };
    }
    let mut pixels = Vec::with_capacity((x1 - x0 + 1) * (y1 - y0 + 1));
    for y in y0..=y1 {
        let row = y * w;
        for x in x0..=x1 {
            let (p, q) = (prev[row + x], next[row + x]);
            pixels.push(match transparent {
                Some(t) if p == q => t,
                _ => q,
            });
        }
    }
    Patch {
        left: x0 as u16,
        top: y0 as u16,
        width: (x1 - x0 + 1) as u16,
        height: (y1 - y0 + 1) as u16,
        pixels,
    }
}

/// Draw `patch` over `frame` (`width` pixels a row) as a GIF decoder does.
#[cfg(test)]
pub(crate) fn apply(frame: &mut [u8], width: u16, patch: &Patch, transparent: Option<u8>) {
    for (r, row) in patch.pixels.chunks_exact(patch.width as usize).enumerate() {
        for (c, &p) in row.iter().enumerate() {
            if Some(p) != transparent {
                let at = (patch.top as usize + r) * width as usize + patch.left as usize + c;
                frame[at] = p;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(w: usize, h: usize, marks: &[(usize, usize, u8)]) -> Vec<u8> {
        let mut f = vec![0u8; w * h];
        for &(x, y, v) in marks {
            f[y * w + x] = v;
        }
        f
    }

    #[test]
    fn a_patch_covers_exactly_what_changed_and_rebuilds_the_next_frame() {
        let prev = frame(8, 6, &[(1, 1, 3), (6, 4, 2)]);
        let next = frame(8, 6, &[(1, 1, 3), (2, 2, 5), (5, 4, 7)]);
        for transparent in [Some(9), None] {
            let p = patch(&prev, &next, 8, 6, transparent);
            assert_eq!((p.left, p.top, p.width, p.height), (2, 2, 5, 3));
            let mut shown = prev.clone();
            apply(&mut shown, 8, &p, transparent);
            assert_eq!(shown, next);
        }
        // Unchanged pixels inside the rectangle are transparent.
        let p = patch(&prev, &next, 8, 6, Some(9));
        assert_eq!(p.pixels.iter().filter(|&&v| v == 9).count(), 15 - 3);
    }

    #[test]
    fn an_unchanged_frame_is_one_transparent_pixel() {
        let f = frame(4, 4, &[(3, 3, 1)]);
        let p = patch(&f, &f, 4, 4, Some(200));
        assert_eq!((p.width, p.height, p.pixels.clone()), (1, 1, vec![200]));
        let mut shown = f.clone();
        apply(&mut shown, 4, &p, Some(200));
        assert_eq!(shown, f);
        // Without a transparent index, a copy of the pixel it covers.
        let p = patch(&f, &f, 4, 4, None);
        apply(&mut shown, 4, &p, None);
        assert_eq!(shown, f);
    }
}
