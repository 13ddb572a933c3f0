//! The profile figure of a walled cell: one panel per quantity (vx, φ, μ, I, …) side by
//! side, each drawn against the height across the gap on a shared vertical axis, the way
//! velocity profiles are read. A panel whose values are all positive and span a decade or
//! more gets a log axis (I under gravity spans decades).

use super::charts::{finite_range, padded, LOG_AXIS_PAD, PALETTE};
use super::error::PlotError;
use super::figure::{err, on_axes, write_svg_and_png, Axes, Chart, Figure, OnAxes, XAxis};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Ratio max/min of a positive panel from which its axis is logarithmic.
const LOG_PANEL_SPAN: f64 = 10.0;
/// Pixel width of one panel, and the figure's height.
const PANEL_WIDTH: u32 = 330;
const FIGURE_HEIGHT: u32 = 620;
/// Tick labels along a panel's narrow x axis.
const PANEL_X_TICKS: usize = 4;

/// One quantity of the profile, one value per height.
pub struct Panel<'a> {
    pub label: &'a str,
    pub x: &'a [f64],
}

/// Draw `panels` against the heights `y` (label `y_label`) into `path` (SVG) and the PNG
/// beside it. Every panel needs at least one finite value at a finite height.
pub fn profile_plot(
    path: &Path,
    title: &str,
    y_label: &str,
    y: &[f64],
    panels: &[Panel],
) -> Result<(), PlotError> {
    if panels.is_empty() {
        return Err(err("a profile figure needs at least one panel"));
    }
    let (y0, y1) = finite_range(y.iter().copied()).ok_or_else(|| err("no finite heights"))?;
    let mut ranges = Vec::with_capacity(panels.len());
    for p in panels {
        if p.x.len() != y.len() {
            return Err(err(format!(
                "panel {}: {} values for {} heights",
                p.label,
                p.x.len(),
                y.len()
            )));
        }
        let finite = y
            .iter()
            .zip(p.x)
            .filter(|(h, _)| h.is_finite())
            .map(|(_, &v)| v);
        let (a, b) = finite_range(finite)
            .ok_or_else(|| err(format!("panel {}: no finite values", p.label)))?;
        let log = a > 0.0 && b / a >= LOG_PANEL_SPAN;
        ranges.push(if log {
            (a / LOG_AXIS_PAD, b * LOG_AXIS_PAD, true)
        } else {
            let (a, b) = padded(a, b);
            (a, b, false)
        });
    }
    let fig = ProfileFigure {
        title,
        y_label,
        y,
        panels,
        ranges,
        y_range: padded(y0, y1),
    };
    write_svg_and_png(path, &fig).map(|_| ())
}

struct ProfileFigure<'a> {
    title: &'a str,
    y_label: &'a str,
    y: &'a [f64],
    panels: &'a [Panel<'a>],
    /// Per panel: x axis from, to, logarithmic.
    ranges: Vec<(f64, f64, bool)>,
    y_range: (f64, f64),
}

impl Figure for ProfileFigure<'_> {
    fn size(&self) -> (u32, u32) {
        (PANEL_WIDTH * self.panels.len() as u32, FIGURE_HEIGHT)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let root = root.titled(self.title, ("sans-serif", 22)).map_err(err)?;
        let areas = root.split_evenly((1, self.panels.len()));
        let (y0, y1) = self.y_range;
        for (k, (area, p)) in areas.iter().zip(self.panels).enumerate() {
            let (x0, x1, log_x) = self.ranges[k];
            let mut builder = ChartBuilder::on(area);
            builder
                .margin(12)
                .x_label_area_size(44)
                .y_label_area_size(56);
            let axes = Axes {
                x: (x0, x1),
                log_x,
                y: (y0, y1),
                labels: (p.label, self.y_label),
                x_ticks: PANEL_X_TICKS,
            };
            on_axes(
                &mut builder,
                &axes,
                &self.line(p, PALETTE[k % PALETTE.len()]),
            )?;
        }
        Ok(())
    }
}

impl ProfileFigure<'_> {
    /// The (value, height) points of a panel that can be drawn, with the panel's colour.
    fn line(&self, p: &Panel, color: RGBColor) -> PanelLine {
        let points =
            p.x.iter()
                .zip(self.y)
                .filter(|(v, h)| v.is_finite() && h.is_finite())
                .map(|(&v, &h)| (v, h))
                .collect();
        PanelLine { points, color }
    }
}

/// One panel's line with markers.
struct PanelLine {
    points: Vec<(f64, f64)>,
    color: RGBColor,
}

impl OnAxes for PanelLine {
    fn draw<'a, DB: DrawingBackend + 'a, X: XAxis>(
        &self,
        chart: &mut Chart<'a, DB, X>,
    ) -> Result<(), PlotError> {
        let (line, color) = (&self.points, self.color);
        chart
            .draw_series(LineSeries::new(line.iter().copied(), color.stroke_width(2)))
            .map_err(err)?;
        chart
            .draw_series(line.iter().map(|&p| Circle::new(p, 3, color.filled())))
            .map_err(err)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_one_panel_per_quantity_in_svg_and_png() {
        let dir = std::env::temp_dir().join(format!("rheocal-profile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("profile.svg");
        let y: Vec<f64> = (0..11).map(f64::from).collect();
        let vx: Vec<f64> = y.iter().map(|h| 0.01 * h).collect();
        let phi = vec![0.58; 11];
        // Spans four decades: drawn on a log axis.
        let i: Vec<f64> = y.iter().map(|h| 1e-4 * 10f64.powf(0.4 * h)).collect();
        let panels = [
            Panel {
                label: "vx (m/s)",
                x: &vx,
            },
            Panel {
                label: "φ",
                x: &phi,
            },
            Panel {
                label: "inertial number I",
                x: &i,
            },
        ];
        profile_plot(&path, "profile", "y/d", &y, &panels).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        for label in ["vx (m/s)", "φ", "inertial number I", "y/d"] {
            assert!(svg.contains(label), "axis label {label} missing");
        }
        // 11 markers per panel.
        assert!(svg.matches("<circle").count() >= 33);
        let png = image::open(dir.join("profile.png")).unwrap().to_rgb8();
        assert_eq!(png.dimensions(), (3 * PANEL_WIDTH, FIGURE_HEIGHT));
        for (k, c) in PALETTE.iter().take(3).enumerate() {
            let n = png.pixels().filter(|p| p.0 == [c.0, c.1, c.2]).count();
            assert!(n > 100, "panel {k}: {n} pixels of its colour");
        }
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn refuses_a_panel_of_the_wrong_length() {
        let p = std::env::temp_dir().join("rheocal-profile-bad.svg");
        let r = profile_plot(
            &p,
            "t",
            "y",
            &[0.0, 1.0],
            &[Panel {
                label: "vx",
                x: &[1.0],
            }],
        );
        assert!(r.unwrap_err().0.contains("1 values for 2 heights"));
    }
}
