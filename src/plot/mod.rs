//! Plots a person would rather look at than read: measured rheology with error bars and
//! fitted curves (ill-posed ranges of μ(I) shaded), fit residuals, the time series of a run
//! with its steady window marked, and the coarse-grained profiles of a walled cell. Every
//! chart is written twice from one body: `NAME.svg` and `NAME.png` beside it (plotters' SVG
//! and bitmap backends; the PNG text uses an embedded font, no system libraries, each glyph placed by
//! `glyphs`).

mod charts;
mod error;
mod figure;
mod font;
mod glyphs;
mod legend;
mod pareto;
mod profile;

pub use charts::{curve_plot, residual_plot, timeseries_plot, Band, Curve, Points, Series};
pub use error::PlotError;
pub use figure::{write_svg_and_png, Figure};
pub use pareto::{pareto_plot, ParetoChart, ParetoSeries};
pub use profile::{profile_plot, Panel};
