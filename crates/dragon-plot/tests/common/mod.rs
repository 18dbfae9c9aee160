//! Shared inputs and image readers for the dragon-plot tests.
#![allow(dead_code)]

use dragon_core::collide::{Collider, PairFilter};
use dragon_core::{CoilIn, Dragon, Formation, Motion, TurnGeometry};
use dragon_plot::colour::Rgb;
use glam::DVec2;

/// The question-1 motion.
pub fn coil_motion() -> Motion {
    CoilIn::CONTEST.motion()
}

/// The question-4 motion (coil in, turn, coil out).
pub fn turn_motion() -> Motion {
    Motion {
        route: TurnGeometry::contest().route(),
        dragon: Dragon::CONTEST,
        head_sigma_at_zero_m: 0.0,
        head_speed_m_s: 1.0,
    }
}

/// Pairs of benches whose outlines overlap or touch, from the core's collision engine.
pub fn contacts_of(motion: &Motion) -> impl FnMut(&Formation) -> Vec<(usize, usize)> + '_ {
    let mut collider = Collider::new();
    move |f: &Formation| match collider.closest_pair(&motion.dragon, f, PairFilter::All) {
        Some(p) if p.separation.distance_m <= 0.0 => vec![p.benches],
        _ => Vec::new(),
    }
}

/// A decoded RGB(A) image.
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub channels: usize,
    pub data: Vec<u8>,
}

impl Image {
    /// Decode PNG bytes.
    pub fn png(bytes: &[u8]) -> Image {
        let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().expect("PNG header");
        let mut data = vec![0; reader.output_buffer_size().expect("size")];
        let info = reader.next_frame(&mut data).expect("PNG frame");
        data.truncate(info.buffer_size());
        let channels = info.color_type.samples();
        assert!(
            channels >= 3,
            "colour PNG expected, got {:?}",
            info.color_type
        );
        Image {
            width: info.width,
            height: info.height,
            channels,
            data,
        }
    }

    /// The pixel at (x, y).
    pub fn at(&self, x: i64, y: i64) -> Option<Rgb> {
        if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 {
            return None;
        }
        let i = (y as usize * self.width as usize + x as usize) * self.channels;
        Some(Rgb(self.data[i], self.data[i + 1], self.data[i + 2]))
    }

    /// Whether a pixel within `radius` of `p` is within `tol` of `colour` (per channel).
    pub fn has_near(&self, p: DVec2, radius: i64, colour: Rgb, tol: i32) -> bool {
        let (cx, cy) = (p.x.round() as i64, p.y.round() as i64);
        (-radius..=radius).any(|dy| {
            (-radius..=radius).any(|dx| {
                self.at(cx + dx, cy + dy)
                    .is_some_and(|c| close(c, colour, tol))
            })
        })
    }

    /// How many pixels are within `tol` of `colour`.
    pub fn count(&self, colour: Rgb, tol: i32) -> usize {
        (0..self.height as i64)
            .flat_map(|y| (0..self.width as i64).map(move |x| (x, y)))
            .filter(|&(x, y)| self.at(x, y).is_some_and(|c| close(c, colour, tol)))
            .count()
    }
}

/// Per-channel closeness.
pub fn close(a: Rgb, b: Rgb, tol: i32) -> bool {
    (a.0 as i32 - b.0 as i32).abs() <= tol
        && (a.1 as i32 - b.1 as i32).abs() <= tol
        && (a.2 as i32 - b.2 as i32).abs() <= tol
}

/// A directory for outputs: `DRAGON_PLOT_KEEP` if set (to look at them), else a fresh temp.
pub fn out_dir(name: &str) -> (std::path::PathBuf, Option<tempfile::TempDir>) {
    match std::env::var_os("DRAGON_PLOT_KEEP") {
        Some(dir) => {
            let d = std::path::PathBuf::from(dir).join(name);
            std::fs::create_dir_all(&d).expect("keep dir");
            (d, None)
        }
        None => {
            let t = tempfile::tempdir().expect("tempdir");
            (t.path().to_path_buf(), Some(t))
        }
    }
}

/// SVG-unit point to PNG pixel.
pub fn svg_to_png(p: DVec2, scale: f32) -> DVec2 {
    p * scale as f64
}
