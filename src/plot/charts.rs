//! The three curve chart kinds rheocal draws. Each takes plain slices and a path, and writes
//! one SVG file and a PNG beside it; axis ranges come from the data (with a margin), log
//! axes where the data span decades. The legend sits in a strip beside the plot, never
//! on the data; a fitted curve is solid over the measured range and dashed beyond it
//! (extrapolation); a curve may carry its uncertainty band. The time series puts each
//! quantity on its own axes, with an imposed level (the imposed pressure) drawn in.

use super::error::PlotError;
use super::figure::{err, on_axes, write_svg_and_png, Axes, Chart, Figure, OnAxes, XAxis};
use super::legend::{draw_legend, Mark, LEGEND_WIDTH};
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

/// A smooth curve (a fitted law evaluated on a grid), with an optional band (lower and
/// upper values on the same grid, e.g. the 95 % confidence band of a fit).
pub struct Curve<'a> {
    pub label: &'a str,
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub band: Option<(&'a [f64], &'a [f64])>,
}

/// Opacity of a curve's uncertainty band.
const CURVE_BAND_ALPHA: f64 = 0.2;
/// Opacity of a shaded x interval, and of its legend sample.
const X_BAND_ALPHA: f64 = 0.18;
const GREY: RGBColor = RGBColor(120, 120, 120);
/// Colour of the measured points.
const DATA_BLUE: RGBColor = RGBColor(31, 119, 180);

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
    let labels = (x_label, y_label);
    let fig = curve_figure(title, labels, points, curves, bands, log_x)?;
    write_svg_and_png(path, &fig).map(|_| ())
}

/// The figure of [`curve_plot`], its axes worked out from the data.
fn curve_figure<'a>(
    title: &'a str,
    labels: (&'a str, &'a str),
    points: &'a Points<'a>,
    curves: &'a [Curve<'a>],
    bands: &'a [Band<'a>],
    log_x: bool,
) -> Result<CurveFigure<'a>, PlotError> {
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
        .chain(curves.iter().flat_map(|c| c.y.iter().copied()))
        .chain(
            curves
                .iter()
                .filter_map(|c| c.band)
                .flat_map(|(lo, hi)| lo.iter().chain(hi).copied()),
        );
    let (y0, y1) = finite_range(ys).ok_or_else(|| err("no finite y values"))?;
    let x_axis = if log_x {
        (x_range.0 / LOG_AXIS_PAD, x_range.1 * LOG_AXIS_PAD)
    } else {
        padded(x_range.0, x_range.1)
    };
    Ok(CurveFigure {
        title,
        points,
        curves,
        bands,
        axes: Axes {
            x: x_axis,
            log_x,
            y: padded(y0, y1),
            labels,
            x_ticks: X_TICKS,
        },
    })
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

/// Pixel size of a curve chart (the legend strip included).
const CURVE_FIGURE_SIZE: (u32, u32) = (1100, 620);

impl CurveFigure<'_> {
    /// The x range of the measured points: curves are solid inside it, dashed outside.
    fn measured(&self) -> Option<(f64, f64)> {
        finite_range(
            self.points
                .x
                .iter()
                .zip(self.points.y)
                .filter(|(_, y)| y.is_finite())
                .map(|(&x, _)| x),
        )
    }

    /// The legend entries, in drawing order.
    fn legend(&self) -> Vec<(String, Mark)> {
        let mut out = Vec::new();
        let (x0, x1) = self.axes.x;
        for b in self.bands {
            if b.x0.max(x0) < b.x1.min(x1) {
                out.push((b.label.to_string(), Mark::Area(GREY, 0.3)));
            }
        }
        let measured = self.measured();
        for (k, c) in self.curves.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            out.push((c.label.to_string(), Mark::Line(color)));
            if c.band.is_some() {
                out.push((
                    format!("{}: 95 % band", c.label),
                    Mark::Area(color, CURVE_BAND_ALPHA),
                ));
            }
            if let Some((a, z)) = measured {
                if c.x.iter().any(|&x| x < a || x > z) && k == 0 {
                    out.push(("beyond the data (extrapolated)".into(), Mark::Dashed(color)));
                }
            }
        }
        if !self.points.x.is_empty() {
            out.push((self.points.label.to_string(), Mark::Dot(DATA_BLUE)));
        }
        out
    }
}

impl Figure for CurveFigure<'_> {
    fn size(&self) -> (u32, u32) {
        CURVE_FIGURE_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let width = root.dim_in_pixel().0;
        let (plot, strip) = root.split_horizontally(width.saturating_sub(LEGEND_WIDTH));
        let mut builder = ChartBuilder::on(&plot);
        builder
            .caption(self.title, ("sans-serif", 22))
            .margin(18)
            .x_label_area_size(48)
            .y_label_area_size(64);
        on_axes(&mut builder, &self.axes, self)?;
        draw_legend(&strip, &self.legend())
    }
}

/// Split a curve's finite points into runs inside `[a, z]` (solid) and outside (dashed):
/// (is_inside, points) in x order of the grid.
fn runs(x: &[f64], y: &[f64], measured: Option<(f64, f64)>) -> Vec<(bool, Vec<(f64, f64)>)> {
    let mut out: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for (&x, &y) in x.iter().zip(y) {
        if !(x.is_finite() && y.is_finite()) {
            out.push((true, vec![]));
            continue;
        }
        let inside = measured.is_none_or(|(a, z)| x >= a && x <= z);
        match out.last_mut() {
            Some((i, run)) if *i == inside => run.push((x, y)),
            Some((_, run)) => {
                // Runs share their end point so the curve has no gap.
                let joint = run.last().copied();
                let mut next: Vec<(f64, f64)> = joint.into_iter().collect();
                next.push((x, y));
                out.push((inside, next));
            }
            None => out.push((inside, vec![(x, y)])),
        }
    }
    out.retain(|(_, r)| r.len() > 1);
    out
}

/// Bands, curves and points on the built axes (linear or log x).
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
                        GREY.mix(X_BAND_ALPHA).filled(),
                    )))
                    .map_err(err)?;
            }
        }
        let measured = self.measured();
        for (k, c) in curves.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            if let Some((lo, hi)) = c.band {
                let ok =
                    |i: &usize| c.x[*i].is_finite() && lo[*i].is_finite() && hi[*i].is_finite();
                let idx: Vec<usize> = (0..c.x.len()).filter(ok).collect();
                let outline: Vec<(f64, f64)> = idx
                    .iter()
                    .map(|&i| (c.x[i], hi[i]))
                    .chain(idx.iter().rev().map(|&i| (c.x[i], lo[i])))
                    .collect();
                if outline.len() > 2 {
                    chart
                        .draw_series(std::iter::once(Polygon::new(
                            outline,
                            color.mix(CURVE_BAND_ALPHA).filled(),
                        )))
                        .map_err(err)?;
                }
            }
            for (inside, run) in runs(c.x, c.y, measured) {
                if inside {
                    chart
                        .draw_series(LineSeries::new(run, color.stroke_width(2)))
                        .map_err(err)?;
                } else {
                    chart
                        .draw_series(DashedLineSeries::new(run, 6, 5, color.stroke_width(2)))
                        .map_err(err)?;
                }
            }
        }
        let blue = DATA_BLUE;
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
                .map_err(err)?;
        }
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
        .map(|(l, x, r)| Curve {
            label: l,
            x,
            y: r,
            band: None,
        })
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

/// One quantity of a time series, on its own axes; `level` is a value imposed on the run
/// (the imposed pressure), drawn as a line across the panel with its label.
pub struct Series<'a> {
    pub label: &'a str,
    pub y: &'a [f64],
    pub level: Option<(&'a str, f64)>,
}

/// The time series of a run against strain, one panel per quantity (μ and φ do not share
/// an axis), the steady window shaded in each.
pub fn timeseries_plot(
    path: &Path,
    title: &str,
    strain: &[f64],
    series: &[Series],
    steady_start: f64,
) -> Result<(), PlotError> {
    if series.is_empty() {
        return Err(err("a time series needs at least one quantity"));
    }
    let (s0, s1) = finite_range(strain.iter().copied()).ok_or_else(|| err("no finite strain"))?;
    let band = [Band {
        label: "steady window (averaged)",
        x0: steady_start,
        x1: s1,
    }];
    let ends = [s0, s1];
    let levels: Vec<Option<[f64; 2]>> = series.iter().map(|s| s.level.map(|l| [l.1; 2])).collect();
    let curves: Vec<Vec<Curve>> = series
        .iter()
        .zip(&levels)
        .map(|(s, l)| {
            let mut c = vec![Curve {
                label: s.label,
                x: strain,
                y: s.y,
                band: None,
            }];
            if let (Some((label, _)), Some(y)) = (s.level, l) {
                c.push(Curve {
                    label,
                    x: &ends,
                    y,
                    band: None,
                });
            }
            c
        })
        .collect();
    let none = Points {
        label: "",
        x: &[],
        y: &[],
        y_err: None,
    };
    let panels: Vec<CurveFigure> = series
        .iter()
        .zip(&curves)
        .enumerate()
        .map(|(k, (s, c))| {
            let caption = if k == 0 { title } else { "" };
            curve_figure(caption, ("shear strain γ", s.label), &none, c, &band, false)
        })
        .collect::<Result<_, _>>()?;
    write_svg_and_png(path, &Stacked { panels }).map(|_| ())
}

/// Pixel height of one time-series panel.
const PANEL_HEIGHT: u32 = 380;

/// Curve figures stacked one above the other.
struct Stacked<'a> {
    panels: Vec<CurveFigure<'a>>,
}

impl Figure for Stacked<'_> {
    fn size(&self) -> (u32, u32) {
        (CURVE_FIGURE_SIZE.0, PANEL_HEIGHT * self.panels.len() as u32)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let areas = root.split_evenly((self.panels.len(), 1));
        for (panel, area) in self.panels.iter().zip(&areas) {
            Figure::draw(panel, area)?;
        }
        Ok(())
    }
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
                band: None,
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
        assert_eq!(png.dimensions(), CURVE_FIGURE_SIZE);
        let [r, g, b] = [PALETTE[0].0, PALETTE[0].1, PALETTE[0].2];
        let line_px = png.pixels().filter(|p| p.0 == [r, g, b]).count();
        assert!(line_px > 1000, "{line_px} pixels of the fit colour");
        let caption_dark = (0..CURVE_FIGURE_SIZE.0)
            .flat_map(|x| (0..40).map(move |y| (x, y)))
            .filter(|&(x, y)| png.get_pixel(x, y).0.iter().all(|&c| c < 100))
            .count();
        assert!(
            caption_dark > 20,
            "caption not rendered: {caption_dark} dark pixels"
        );
        std::fs::remove_dir_all(&dir).ok();
    }

    /// (x, content) of every `<text>` element of an SVG file.
    fn svg_texts(svg: &str) -> Vec<(f64, String)> {
        svg.split("<text ")
            .skip(1)
            .map(|t| {
                let x = t
                    .split("x=\"")
                    .nth(1)
                    .and_then(|r| r.split('"').next())
                    .and_then(|v| v.parse().ok())
                    .unwrap_or(f64::NAN);
                let body = t.split_once('>').map_or("", |b| b.1);
                let content = body.split("</text>").next().unwrap_or("").trim();
                (x, content.to_string())
            })
            .collect()
    }

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("rheocal-plot-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// A fit curve over `cx` against three points in 0.01..0.1; the SVG text.
    fn fit_svg(dir: &Path, cx: &[f64]) -> String {
        let path = dir.join("fit.svg");
        let cy: Vec<f64> = cx.iter().map(|x| 0.4 + 0.1 * x).collect();
        curve_plot(
            &path,
            "t",
            "I",
            "μ",
            &Points {
                label: "DEM",
                x: &[0.01, 0.03, 0.1],
                y: &[0.401, 0.403, 0.41],
                y_err: None,
            },
            &[Curve {
                label: "jop fit",
                x: cx,
                y: &cy,
                band: None,
            }],
            &[],
            true,
        )
        .unwrap();
        std::fs::read_to_string(&path).unwrap()
    }

    #[test]
    fn the_legend_sits_beside_the_plot_and_curves_are_dashed_beyond_the_data() {
        let dir = scratch("legend");
        let red = format!(
            "stroke=\"#{:02X}{:02X}{:02X}\"",
            PALETTE[0].0, PALETTE[0].1, PALETTE[0].2
        );
        let inside = fit_svg(&dir, &[0.01, 0.02, 0.05, 0.1]);
        assert_eq!(
            inside.matches(&red).count(),
            2,
            "one solid line (and its legend sample)"
        );
        let beyond = fit_svg(&dir, &[0.001, 0.003, 0.01, 0.05, 0.1, 0.3, 1.0]);
        // The solid run, the two dashed runs (several dashes each), the legend samples.
        assert!(
            beyond.matches(&red).count() > 6,
            "no dashes beyond the data"
        );
        let strip = (CURVE_FIGURE_SIZE.0 - LEGEND_WIDTH) as f64;
        for label in ["jop fit", "DEM", "beyond the data (extrapolated)"] {
            let at: Vec<f64> = svg_texts(&beyond)
                .into_iter()
                .filter(|(_, t)| t == label)
                .map(|(x, _)| x)
                .collect();
            assert!(
                !at.is_empty() && at.iter().all(|&x| x > strip),
                "{label} at {at:?}"
            );
        }
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn time_series_put_each_quantity_on_its_own_axes_with_the_imposed_level() {
        let dir = scratch("series");
        let path = dir.join("ts.svg");
        let strain = [0.0, 1.0, 2.0, 3.0];
        timeseries_plot(
            &path,
            "run",
            &strain,
            &[
                Series {
                    label: "μ",
                    y: &[0.3, 0.4, 0.41, 0.4],
                    level: None,
                },
                Series {
                    label: "σyy (Pa)",
                    y: &[900.0, 1010.0, 995.0, 1002.0],
                    level: Some(("imposed σyy = 1000 Pa", 1000.0)),
                },
            ],
            1.0,
        )
        .unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        let texts: Vec<String> = svg_texts(&svg).into_iter().map(|t| t.1).collect();
        for t in ["μ", "σyy (Pa)", "imposed σyy = 1000 Pa"] {
            assert!(texts.iter().any(|x| x == t), "{t} missing: {texts:?}");
        }
        // Two panels, each with its own x axis title.
        assert_eq!(texts.iter().filter(|t| *t == "shear strain γ").count(), 2);
        let png = image::open(dir.join("ts.png")).unwrap();
        assert_eq!(png.height(), 2 * PANEL_HEIGHT);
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
