//! The legend of a chart, drawn in a strip of its own to the right of the plotting area,
//! so that no entry ever covers a data point or a curve.

use super::error::PlotError;
use super::figure::err;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// Pixel width of the legend strip beside a chart.
pub(crate) const LEGEND_WIDTH: u32 = 250;
/// Vertical distance between two legend entries, and the entries' font size.
const ENTRY_HEIGHT: i32 = 22;
const ENTRY_FONT: u32 = 15;
/// Offset of the first entry from the top of the strip (below the caption).
const FIRST_ENTRY_Y: i32 = 60;

/// How an entry's sample is drawn.
#[derive(Clone, Copy)]
pub(crate) enum Mark {
    Line(RGBColor),
    /// A dashed line: the curve beyond the data's range.
    Dashed(RGBColor),
    Dot(RGBColor),
    /// A shaded area (a band), colour and opacity.
    Area(RGBColor, f64),
}

/// Draw `entries` from the top of `area` (the legend strip).
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, Mark)],
) -> Result<(), PlotError> {
    for (k, (label, mark)) in entries.iter().enumerate() {
        let y = FIRST_ENTRY_Y + ENTRY_HEIGHT * k as i32;
        let (x0, x1) = (8, 34);
        match *mark {
            Mark::Line(c) => area
                .draw(&PathElement::new(vec![(x0, y), (x1, y)], c.stroke_width(2)))
                .map_err(err)?,
            Mark::Dashed(c) => area
                .draw(&DashedPathElement::new(
                    vec![(x0, y), (x1, y)],
                    5,
                    4,
                    c.stroke_width(2),
                ))
                .map_err(err)?,
            Mark::Dot(c) => area
                .draw(&Circle::new(((x0 + x1) / 2, y), 4, c.filled()))
                .map_err(err)?,
            Mark::Area(c, alpha) => area
                .draw(&Rectangle::new(
                    [(x0, y - 6), (x1, y + 6)],
                    c.mix(alpha).filled(),
                ))
                .map_err(err)?,
        }
        area.draw(&Text::new(
            label.clone(),
            (x1 + 8, y - ENTRY_FONT as i32 / 2),
            ("sans-serif", ENTRY_FONT).into_font(),
        ))
        .map_err(err)?;
    }
    Ok(())
}
