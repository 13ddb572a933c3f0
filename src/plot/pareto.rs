//! The speed-against-accuracy chart (`rheocal chart`): wall time (x, log) against the
//! relative error of each quantity from the reference run (y, log), with error bars, each
//! quantity's Pareto front drawn as a line and each point labelled by its knob values.
//! An error smaller than its own error bar is drawn at the bar as an upper bound (an open
//! circle with an arrow down), never as a value: a log axis would otherwise show noise as
//! precision. The reference's wall time is a dashed vertical line.

use super::charts::{LOG_AXIS_PAD, PALETTE};
use super::error::PlotError;
use super::figure::{err, write_svg_and_png, Figure};
use super::legend::{draw_legend, Mark, LEGEND_WIDTH};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;

/// One quantity's errors: per point its cost, relative error and error bar (NaN where the
/// point has no value), and the indices of its Pareto front, cheapest first.
pub struct ParetoSeries<'a> {
    pub label: &'a str,
    pub cost: &'a [f64],
    pub rel: &'a [f64],
    pub rel_err: &'a [f64],
    pub front: &'a [usize],
}

/// The chart's points and what labels them.
pub struct ParetoChart<'a> {
    pub title: &'a str,
    pub series: &'a [ParetoSeries<'a>],
    /// One label per point (the knob values).
    pub labels: &'a [String],
    /// The reference's wall time, s, and its label.
    pub reference: (f64, &'a str),
}

/// Pixel size of the chart (legend strip included).
const PARETO_SIZE: (u32, u32) = (1150, 680);
/// Font size of the point labels.
const LABEL_FONT: u32 = 13;
/// The y range drawn when no point has a positive error (all at the reference).
const EMPTY_Y: (f64, f64) = (1e-4, 1.0);
const GREY: RGBColor = RGBColor(120, 120, 120);

/// Write `chart` to `path` (SVG) and the PNG beside it.
pub fn pareto_plot(path: &Path, chart: &ParetoChart) -> Result<(), PlotError> {
    write_svg_and_png(path, chart).map(|_| ())
}

/// The y at which a point is drawn: its error, or its error bar when the error is smaller
/// (an upper bound); None when it has neither.
fn drawn_y(rel: f64, bar: f64) -> Option<(f64, bool)> {
    if !(rel.is_finite() && bar.is_finite()) {
        return None;
    }
    if rel >= bar {
        (rel > 0.0).then_some((rel, false))
    } else {
        (bar > 0.0).then_some((bar, true))
    }
}

/// The range widened to whole decades: plotters labels a log axis at powers of ten, so
/// a range inside one decade would carry no tick label.
fn decades(lo: f64, hi: f64) -> (f64, f64) {
    (
        10f64.powf(lo.log10().floor()),
        10f64.powf(hi.log10().ceil()),
    )
}

impl ParetoChart<'_> {
    fn ranges(&self) -> Result<((f64, f64), (f64, f64)), PlotError> {
        let (mut x0, mut x1) = (self.reference.0, self.reference.0);
        let (mut y0, mut y1) = (f64::INFINITY, 0.0f64);
        for s in self.series {
            for i in 0..s.cost.len() {
                if s.cost[i].is_finite() && s.cost[i] > 0.0 {
                    x0 = x0.min(s.cost[i]);
                    x1 = x1.max(s.cost[i]);
                }
                if let Some((y, upper)) = drawn_y(s.rel[i], s.rel_err[i]) {
                    let lo = if upper {
                        y
                    } else {
                        (y - s.rel_err[i]).max(y * 0.1)
                    };
                    y0 = y0.min(lo);
                    y1 = y1.max(y + if upper { 0.0 } else { s.rel_err[i] });
                }
            }
        }
        if !(x0.is_finite() && x0 > 0.0) {
            return Err(err("no positive wall time to chart"));
        }
        let y = if y1 > 0.0 {
            (y0 / LOG_AXIS_PAD, y1 * LOG_AXIS_PAD)
        } else {
            EMPTY_Y
        };
        Ok((
            decades(x0 / LOG_AXIS_PAD, x1 * LOG_AXIS_PAD),
            decades(y.0, y.1),
        ))
    }

    fn legend(&self) -> Vec<(String, Mark)> {
        let mut out = Vec::new();
        for (k, s) in self.series.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            out.push((format!("{}: error ± bar", s.label), Mark::Dot(c)));
            out.push((format!("{}: Pareto front", s.label), Mark::Line(c)));
        }
        out.push(("open: error within its bar".into(), Mark::Dot(GREY)));
        out.push((
            format!("reference: {}", self.reference.1),
            Mark::Dashed(GREY),
        ));
        out
    }
}

impl Figure for ParetoChart<'_> {
    fn size(&self) -> (u32, u32) {
        PARETO_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let ((x0, x1), (y0, y1)) = self.ranges()?;
        let width = root.dim_in_pixel().0;
        let (plot, strip) = root.split_horizontally(width.saturating_sub(LEGEND_WIDTH));
        let mut chart = ChartBuilder::on(&plot)
            .caption(self.title, ("sans-serif", 22))
            .margin(18)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("wall time, s")
            .y_desc("relative error from the reference")
            .draw()
            .map_err(err)?;
        let r = self.reference.0;
        chart
            .draw_series(std::iter::once(DashedPathElement::new(
                vec![(r, y0), (r, y1)],
                6,
                5,
                GREY.stroke_width(1),
            )))
            .map_err(err)?;
        for (k, s) in self.series.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            let at = |i: usize| drawn_y(s.rel[i], s.rel_err[i]).map(|(y, u)| (s.cost[i], y, u));
            let front: Vec<(f64, f64)> = s
                .front
                .iter()
                .filter_map(|&i| at(i).map(|(x, y, _)| (x, y)))
                .collect();
            chart
                .draw_series(LineSeries::new(front, c.stroke_width(2)))
                .map_err(err)?;
            for i in 0..s.cost.len() {
                let Some((x, y, upper)) = at(i) else { continue };
                if upper {
                    let arrow = EmptyElement::at((x, y))
                        + Circle::new((0, 0), 5, c.stroke_width(2))
                        + PathElement::new(vec![(0, 5), (0, 18)], c.stroke_width(2))
                        + PathElement::new(vec![(-4, 13), (0, 18), (4, 13)], c.stroke_width(2));
                    chart.draw_series(std::iter::once(arrow)).map_err(err)?;
                } else {
                    let lo = (y - s.rel_err[i]).max(y0);
                    chart
                        .draw_series(std::iter::once(ErrorBar::new_vertical(
                            x,
                            lo,
                            y,
                            y + s.rel_err[i],
                            c.filled(),
                            8,
                        )))
                        .map_err(err)?;
                    chart
                        .draw_series(std::iter::once(Circle::new((x, y), 5, c.filled())))
                        .map_err(err)?;
                }
                if k == 0 {
                    let label = EmptyElement::at((x, y))
                        + Text::new(
                            self.labels[i].clone(),
                            (8, -16),
                            ("sans-serif", LABEL_FONT).into_font(),
                        );
                    chart.draw_series(std::iter::once(label)).map_err(err)?;
                }
            }
        }
        draw_legend(&strip, &self.legend())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_error_inside_its_bar_is_drawn_at_the_bar_as_a_bound() {
        assert_eq!(drawn_y(0.05, 0.01), Some((0.05, false)));
        assert_eq!(drawn_y(0.001, 0.01), Some((0.01, true)));
        assert_eq!(drawn_y(0.0, 0.0), None);
        assert_eq!(drawn_y(f64::NAN, 0.01), None);
    }

    #[test]
    fn log_ranges_reach_whole_decades() {
        assert_eq!(decades(1.5, 3.9), (1.0, 10.0));
        assert_eq!(decades(0.02, 0.3), (0.01, 1.0));
    }
}
