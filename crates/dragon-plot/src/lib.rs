//! Figures and animation of the bench dragon (板凳龙): plain data in, files out.
//!
//! Every figure is a struct of core types and plain numbers that implements [`Figure`];
//! [`write_figure`] lays it out with plotters as SVG and rasterises that SVG with resvg into
//! the PNG, so both files show the same picture. Benches are always drawn as their true
//! rectangles to scale. Labels are English by default, Chinese with [`Lang::Zh`] (which needs
//! the WenQuanYi Micro Hei font; a missing font is a clear [`PlotError::FontMissing`]).
//!
//! The animation ([`animate`]) samples a performance once into an [`Animation`] and writes
//! it as a GIF (frames rendered in parallel) and as one self-contained HTML page.

pub mod animate;
pub mod colour;
pub mod error;
pub mod figures;
pub mod fonts;
pub mod geometry;
pub mod lang;
pub mod render;

pub use animate::{Animation, GifOptions, HtmlOptions, write_gif, write_html};
pub use error::PlotError;
pub use figures::contact::ContactFigure;
pub use figures::fit::{FitFigure, FitMark, FitTrials};
pub use figures::formation::{FormationFigure, Snapshot, snapshots};
pub use figures::map::{MapData, MapFigure};
pub use figures::pitch_scan::{PitchScan, PitchScanFigure};
pub use figures::ratio::{RatioFigure, RatioProfile};
pub use figures::separation::{SeparationFigure, SeparationTrace};
pub use figures::speed::SpeedFigure;
pub use figures::tempo::{ExactProfile, TempoFigure, TempoProfile};
pub use figures::turn::{TurnFigure, TurnShape};
pub use fonts::Font;
pub use geometry::Bounds;
pub use lang::Lang;
pub use render::{
    DEFAULT_PNG_SCALE, Figure, Layout, PanelMap, Rendered, Theme, Written, render, write_figure,
};
