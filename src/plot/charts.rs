//! The three curve chart kinds rheocal draws. Each takes plain slices and a path, and writes
//! one SVG file and a PNG beside it; axis ranges come from the data (with a margin), log axes where the data span
//! decades.

use super::figure::{err, on_axes, write_svg_and_png, Axes, Chart, Figure, OnAxes, XAxis};
use super::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Measured points, with optional symmetric error bars.
pub struct Points<'a> {
    pub label: &'a str,
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub y_err: Option<&'a [f64]>,
}

/// A smooth curve (a fitted law evaluated on a grid).
pub struct Curve<'a> {
    pub label: &'a str,
    pub x: &'a [f64],
    pub y: &'a [f64],
}

/// A shaded x interval (e.g. where the fitted μ(I) is ill-posed).
pub struct Band<'a> {
    pub label: &'a str,
    pub x0: f64,
    pub x1: f64,
}

/// Relative margin added around the data range of a linear axis.
pub(super) const AXIS_MARGIN: f64 = 0.08;
/// Factor of headroom on each side of a logarithmic axis.
pub(super) const LOG_AXIS_PAD: f64 = 1.4;

pub(super) const PALETTE: [RGBColor; 6] = [
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
];

pub(super) fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo <= hi).then_some((lo, hi))
}

pub(super) fn padded(lo: f64, hi: f64) -> (f64, f64) {
    let span = if hi > lo {
        hi - lo
    } else {
        lo.abs().max(1.0) * 0.1
    };
    (lo - AXIS_MARGIN * span, hi + AXIS_MARGIN * span)
}

/// Points with error bars, fitted curves and shaded bands, on a log x axis when `log_x`;
/// written to `path` (SVG) and to the same name with extension `png`.
#[allow(clippy::too_many_arguments)]
pub fn curve_plot(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    points: &Points,
    curves: &[Curve],
    bands: &[Band],
    log_x: bool,
) -> Result<(), PlotError> {
    let xs = points
        .x
        .iter()
        .copied()
        .chain(curves.iter().flat_map(|c| c.x.iter().copied()));
    let x_range =
        finite_range(xs.filter(|&x| !log_x || x > 0.0)).ok_or_else(|| err("no finite x values"))?;
    let errs = |i: usize| points.y_err.map_or(0.0, |e| e[i]);
    let ys = (0..points.y.len())
        .flat_map(|i| [points.y[i] - errs(i), points.y[i] + errs(i)])
        .chain(curves.iter().flat_map(|c| c.y.iter().copied()));
    let (y0, y1) = finite_range(ys).ok_or_else(|| err("no finite y values"))?;
    let x_axis = if log_x {
        (x_range.0 / LOG_AXIS_PAD, x_range.1 * LOG_AXIS_PAD)
    } else {
        padded(x_range.0, x_range.1)
    };
    let fig = CurveFigure {
        title,
        points,
        curves,
        bands,
        axes: Axes {
            x: x_axis,
            log_x,
            y: padded(y0, y1),
            labels: (x_label, y_label),
            x_ticks: X_TICKS,
        },
    };
    write_svg_and_png(path, &fig).map(|_| ())
}

/// Tick labels along the x axis of a curve chart.
const X_TICKS: usize = 10;

/// The arguments of [`curve_plot`] with the axes worked out.
struct CurveFigure<'a> {
    title: &'a str,
    points: &'a Points<'a>,
    curves: &'a [Curve<'a>],
    bands: &'a [Band<'a>],
    axes: Axes<'a>,
}

impl Figure for CurveFigure<'_> {
    fn size(&self) -> (u32, u32) {
        (900, 620)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let mut builder = ChartBuilder::on(root);
        builder
            .caption(self.title, ("sans-serif", 22))
            .margin(18)
            .x_label_area_size(48)
            .y_label_area_size(64);
        on_axes(&mut builder, &self.axes, self)
    }
}

/// Bands, curves, points and the legend on the built axes (linear or log x).
impl OnAxes for CurveFigure<'_> {
    fn draw<'a, DB: DrawingBackend + 'a, X: XAxis>(
        &self,
        chart: &mut Chart<'a, DB, X>,
    ) -> Result<(), PlotError> {
        let ((x0, x1), (y0, y1)) = (self.axes.x, self.axes.y);
        let (points, curves, bands) = (self.points, self.curves, self.bands);
        for b in bands {
            let (a, z) = (b.x0.max(x0), b.x1.min(x1));
            if a < z {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(a, y0), (z, y1)],
                        RGBColor(120, 120, 120).mix(0.18).filled(),
                    )))
                    .map_err(err)?
                    .label(b.label)
                    .legend(|(x, y)| {
                        Rectangle::new(
                            [(x, y - 5), (x + 18, y + 5)],
                            RGBColor(120, 120, 120).mix(0.3).filled(),
                        )
                    });
            }
        }
        for (k, c) in curves.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let line: Vec<(f64, f64)> =
                c.x.iter()
                    .zip(c.y)
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|(&x, &y)| (x, y))
                    .collect();
            chart
                .draw_series(LineSeries::new(line, color.stroke_width(2)))
                .map_err(err)?
                .label(c.label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                });
        }
        let blue = RGBColor(31, 119, 180);
        if let Some(e) = points.y_err {
            chart
                .draw_series(
                    (0..points.x.len())
                        .filter(|&i| points.y[i].is_finite() && e[i].is_finite())
                        .map(|i| {
                            ErrorBar::new_vertical(
                                points.x[i],
                                points.y[i] - e[i],
                                points.y[i],
                                points.y[i] + e[i],
                                blue.filled(),
                                8,
                            )
                        }),
                )
                .map_err(err)?;
        }
        if !points.x.is_empty() {
            chart
                .draw_series(
                    points
                        .x
                        .iter()
                        .zip(points.y)
                        .filter(|(_, y)| y.is_finite())
                        .map(|(&x, &y)| Circle::new((x, y), 4, blue.filled())),
                )
                .map_err(err)?
                .label(points.label)
                .legend(move |(x, y)| Circle::new((x + 9, y), 4, blue.filled()));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        Ok(())
    }
}

/// Normalised residuals (data − fit)/σ against x, one series per fitted law.
pub fn residual_plot(
    path: &Path,
    title: &str,
    x_label: &str,
    series: &[(&str, &[f64], &[f64])],
    log_x: bool,
) -> Result<(), PlotError> {
    let curves: Vec<Curve> = series
        .iter()
        .map(|(l, x, r)| Curve { label: l, x, y: r })
        .collect();
    // Residual series are drawn as markers joined by thin lines around a zero line.
    let (x0, x1) = finite_range(
        series
            .iter()
            .flat_map(|s| s.1.iter().copied())
            .filter(|&x| !log_x || x > 0.0),
    )
    .ok_or_else(|| err("no finite x values"))?;
    let zero_x = [x0, x1];
    let zero_y = [0.0, 0.0];
    let empty = Points {
        label: "zero",
        x: &zero_x,
        y: &zero_y,
        y_err: None,
    };
    curve_plot(
        path,
        title,
        x_label,
        "(data − fit) / σ",
        &empty,
        &curves,
        &[],
        log_x,
    )
}

/// The time series of a run against strain, with the steady window shaded.
pub fn timeseries_plot(
    path: &Path,
    title: &str,
    strain: &[f64],
    series: &[(&str, &[f64])],
    steady_start: f64,
) -> Result<(), PlotError> {
    let curves: Vec<Curve> = series
        .iter()
        .map(|(l, y)| Curve {
            label: l,
            x: strain,
            y,
        })
        .collect();
    let last = strain.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let band = [Band {
        label: "steady window (averaged)",
        x0: steady_start,
        x1: last,
    }];
    let none = Points {
        label: "",
        x: &[],
        y: &[],
        y_err: None,
    };
    curve_plot(
        path,
        title,
        "shear strain γ",
        "value",
        &none,
        &curves,
        &band,
        false,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_svg_with_every_series_and_band() {
        let dir = std::env::temp_dir().join(format!("rheocal-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("mu.svg");
        let x = [1e-3, 1e-2, 1e-1];
        let y = [0.38, 0.40, 0.45];
        let e = [0.01, 0.01, 0.02];
        let cx = [1e-3, 1e-1];
        let cy = [0.38, 0.45];
        curve_plot(
            &path,
            "μ(I)",
            "I",
            "μ",
            &Points {
                label: "DEM",
                x: &x,
                y: &y,
                y_err: Some(&e),
            },
            &[Curve {
                label: "jop fit",
                x: &cx,
                y: &cy,
            }],
            &[Band {
                label: "ill-posed",
                x0: 1e-4,
                x1: 2e-2,
            }],
            true,
        )
        .unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg"), "not an SVG file");
        for label in ["DEM", "jop fit", "ill-posed"] {
            assert!(svg.contains(label), "legend entry {label} missing");
        }
        // Three markers, three error bars: at least three circles in the file.
        assert!(svg.matches("<circle").count() >= 3);
        // The PNG beside it decodes at the figure's size, has the fit line in its colour
        // (2 px wide across most of the 900 px plot) and dark text in the caption strip.
        let png = image::open(dir.join("mu.png")).unwrap().to_rgb8();
        assert_eq!(png.dimensions(), (900, 620));
        let [r, g, b] = [PALETTE[0].0, PALETTE[0].1, PALETTE[0].2];
        let line_px = png.pixels().filter(|p| p.0 == [r, g, b]).count();
        assert!(line_px > 1000, "{line_px} pixels of the fit colour");
        let caption_dark = (0..900)
            .flat_map(|x| (0..40).map(move |y| (x, y)))
            .filter(|&(x, y)| png.get_pixel(x, y).0.iter().all(|&c| c < 100))
            .count();
        assert!(
            caption_dark > 20,
            "caption not rendered: {caption_dark} dark pixels"
        );
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn refuses_data_without_finite_values() {
        let p = std::env::temp_dir().join("rheocal-plot-empty.svg");
        let nan = [f64::NAN];
        let r = curve_plot(
            &p,
            "t",
            "x",
            "y",
            &Points {
                label: "d",
                x: &nan,
                y: &nan,
                y_err: None,
            },
            &[],
            &[],
            false,
        );
        assert!(r.is_err());
    }
}
