//! One figure body, two files: a chart is drawn once per back-end through the [`Figure`]
//! trait, to `NAME.svg` (plotters' SVG backend) and to `NAME.png` beside it (the bitmap
//! backend, text by the embedded font); [`on_axes`] builds a chart's linear or log x axes
//! and its mesh once for every chart kind.

use super::error::PlotError;
use super::font::ensure_registered;
use super::glyphs::GlyphFix;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// A chart that can draw itself on any plotters drawing area.
pub trait Figure {
    /// Size in pixels (SVG user units and PNG pixels alike).
    fn size(&self) -> (u32, u32);
    /// Draw the whole figure on `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError>;
}

pub(crate) fn err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError(e.to_string())
}

fn render<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    fig: &impl Figure,
) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(err)?;
    fig.draw(&root)?;
    root.present().map_err(err)
}

/// Write `fig` to `svg_path` and to the same path with extension `png`; return the PNG path.
pub fn write_svg_and_png(svg_path: &Path, fig: &impl Figure) -> Result<PathBuf, PlotError> {
    ensure_registered()?;
    let size = fig.size();
    render(SVGBackend::new(svg_path, size).into_drawing_area(), fig)?;
    let png_path = svg_path.with_extension("png");
    let png = GlyphFix(BitMapBackend::new(&png_path, size));
    render(png.into_drawing_area(), fig)?;
    Ok(png_path)
}

/// The x coordinate of a chart: linear or logarithmic over f64, with tick labels.
pub(crate) trait XAxis: Ranged<ValueType = f64> + ValueFormatter<f64> {}
impl<T: Ranged<ValueType = f64> + ValueFormatter<f64>> XAxis for T {}

/// A built chart with an f64 y axis.
pub(crate) type Chart<'a, DB, X> = ChartContext<'a, DB, Cartesian2d<X, RangedCoordf64>>;

/// What a chart draws once its axes exist, on a linear or a logarithmic x axis alike.
pub(crate) trait OnAxes {
    fn draw<'a, DB: DrawingBackend + 'a, X: XAxis>(
        &self,
        chart: &mut Chart<'a, DB, X>,
    ) -> Result<(), PlotError>;
}

/// The axes of one chart: x and y ranges as drawn, log x, axis labels, x tick count.
pub(crate) struct Axes<'a> {
    pub x: (f64, f64),
    pub log_x: bool,
    pub y: (f64, f64),
    pub labels: (&'a str, &'a str),
    pub x_ticks: usize,
}

/// Build `axes` on `builder`, draw the mesh with its labels, then `body` on it.
pub(crate) fn on_axes<DB: DrawingBackend>(
    builder: &mut ChartBuilder<DB>,
    axes: &Axes,
    body: &impl OnAxes,
) -> Result<(), PlotError> {
    let ((x0, x1), (y0, y1)) = (axes.x, axes.y);
    if axes.log_x {
        let mut chart = builder
            .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
            .map_err(err)?;
        mesh(&mut chart, axes)?;
        body.draw(&mut chart)
    } else {
        let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
        mesh(&mut chart, axes)?;
        body.draw(&mut chart)
    }
}

fn mesh<'a, DB: DrawingBackend + 'a, X: XAxis>(
    chart: &mut Chart<'a, DB, X>,
    axes: &Axes,
) -> Result<(), PlotError> {
    chart
        .configure_mesh()
        .x_desc(axes.labels.0)
        .y_desc(axes.labels.1)
        .x_labels(axes.x_ticks)
        .draw()
        .map_err(err)
}
