//! Figures and animation.
