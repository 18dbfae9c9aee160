//! Why a figure or an animation could not be made.

use std::path::PathBuf;

use crate::lang::Lang;

/// A failure while drawing or writing a figure or an animation.
#[derive(Debug)]
pub enum PlotError {
    /// The font needed for the labels of `lang` is not installed.
    FontMissing {
        /// The label language.
        lang: Lang,
        /// Where the font was looked for.
        path: PathBuf,
        /// The Debian package that provides it.
        package: &'static str,
    },
    /// The font file exists but cannot be used.
    FontInvalid {
        /// The font file.
        path: PathBuf,
    },
    /// The input cannot be drawn (empty, mismatched lengths, not finite); says which.
    BadInput(String),
    /// The drawing library failed.
    Draw(String),
    /// Writing a file failed.
    Io {
        /// The file being written.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

impl std::fmt::Display for PlotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::FontMissing {
                lang,
                path,
                package,
            } => write!(
                f,
                "labels in {} need the font {}, which is missing: install it with \
                 `apt-get install {package}`",
                lang.name(),
                path.display()
            ),
            Self::FontInvalid { path } => {
                write!(f, "the font {} cannot be read as a font", path.display())
            }
            Self::BadInput(why) => write!(f, "cannot draw this: {why}"),
            Self::Draw(why) => write!(f, "drawing failed: {why}"),
            Self::Io { path, source } => write!(f, "cannot write {}: {source}", path.display()),
        }
    }
}

impl std::error::Error for PlotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// Turn any drawing-library error into [`PlotError::Draw`].
pub(crate) fn draw_err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Shorthand for results of this crate.
pub type Result<T, E = PlotError> = std::result::Result<T, E>;
