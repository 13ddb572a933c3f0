//! `rheocal chart SCENE.toml --knob NAME=v1,v2,... [--knob ...] [--reference NAME=v]
//! [--figure NAME] --out DIR [--shard K/N]`: speed against accuracy. Every point of the
//! knobs' product is the scene with those values (`scene::knobs`); each runs once into
//! `DIR/runs/<scene_hash>/` (a point whose summary.json is already there is reused — a
//! second chart, or a sweep into the same folder, costs nothing; an interrupted run resumes
//! from its checkpoint). With every run done it writes `DIR/chart.csv`, `DIR/chart.svg` and
//! `DIR/chart.png` — wall time against the relative error of μ, φ and each `--figure` from
//! the reference (the highest-fidelity point, or `--reference`), error bars from both runs'
//! standard errors, the Pareto fronts — and prints its conclusions in words
//! (`chart_words`, also in `DIR/conclusions.txt`). `--shard K/N` runs points K−1, K−1+N, …
//! only; the run that finds every point done draws the chart.

use super::chart_words::{conclusions, Judged};
use super::progress::Progress;
use super::run::{print_warnings, run_scene, CHECKPOINT_FILE};
use super::run_files::write_atomic;
use super::sweep::parse_shard;
use super::CliError;
use rheocal::measure::fidelity::{deviation, pareto_front, Deviation, Measured};
use rheocal::plot::{pareto_plot, ParetoChart, ParetoSeries};
use rheocal::scene::knobs::{load_ladder, Ladder};
use rheocal::scene::sweep::value_text;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Arguments of `rheocal chart`.
#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The scene file (TOML) whose fidelity is charted.
    pub scene: PathBuf,
    /// A scene key and the values to try, e.g. contact.stiffness_ratio=1e3,1e4,1e5 (repeat for more knobs: every combination runs).
    #[arg(long = "knob", required = true)]
    pub knobs: Vec<String>,
    /// The reference value of a knob, e.g. run.timestep_fraction=0.01 (default: its most faithful value, known for particles.count, contact.stiffness_ratio, run.strain, run.timestep_fraction, lubrication.cutoff, lubrication.roughness).
    #[arg(long = "reference")]
    pub references: Vec<String>,
    /// Another measured quantity of summary.json to chart beside mu and phi (one with NAME_err, e.g. eta_s, P, coordination).
    #[arg(long = "figure")]
    pub figures: Vec<String>,
    /// Output folder (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Run only the K-th of N slices of the points (K from 1), e.g. --shard 2/4.
    #[arg(long)]
    pub shard: Option<String>,
    /// Worker threads per run, overriding run.threads (0 = all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// No progress bars or progress lines on stderr (warnings and errors still).
    #[arg(long)]
    pub quiet: bool,
}

/// The quantities every chart shows, with the symbols its words use.
const BASE_QUANTITIES: [(&str, &str); 2] = [("mu", "μ"), ("phi", "φ")];

/// The summary.json of `dir` if it belongs to the scene `hash` (a finished run).
fn cached(dir: &Path, hash: &str) -> Option<Value> {
    let text = std::fs::read_to_string(dir.join("summary.json")).ok()?;
    let v: Value = serde_json::from_str(&text).ok()?;
    (v.get("scene_hash").and_then(Value::as_str) == Some(hash)).then_some(v)
}

/// Run this shard's points that have no summary yet; return how many ran.
fn run_missing(ladder: &Ladder, args: &Args, progress: &Progress) -> Result<usize, CliError> {
    let (k, n) = match &args.shard {
        Some(s) => parse_shard(s)?,
        None => (1, 1),
    };
    let runs_dir = args.out.join("runs");
    let todo: Vec<usize> = (0..ladder.points.len())
        .filter(|i| i % n == k - 1)
        .filter(|&i| {
            cached(
                &runs_dir.join(&ladder.points[i].scene.hash),
                &ladder.points[i].scene.hash,
            )
            .is_none()
        })
        .collect();
    let bar = progress.runs(todo.len() as u64);
    for &i in &todo {
        let mut scene = ladder.points[i].scene.clone();
        if let Some(t) = args.threads {
            scene.resolved.params.run.threads = t;
        }
        let label = ladder.label(i);
        progress.line(&format!(
            "point {} of {} ({label}), scene {}",
            i + 1,
            ladder.points.len(),
            scene.hash
        ));
        bar.set_message(label.clone());
        print_warnings(&scene, progress);
        let dir = runs_dir.join(&scene.hash);
        let resume = dir.join(CHECKPOINT_FILE).is_file();
        run_scene(&scene, &dir, progress, resume)
            .map_err(|e| CliError::failed(format!("knob point {} ({label}): {e}", i + 1)))?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    progress.remove(&bar);
    Ok(todo.len())
}

/// A summary's value and error bar of `name`.
fn measured(summary: &Value, name: &str) -> Option<Measured> {
    let value = summary.get(name)?.as_f64()?;
    let err = summary.get(format!("{name}_err"))?.as_f64()?;
    Some(Measured { value, err })
}

/// A summary's figure `name` as a number (NaN when absent).
fn number(summary: &Value, name: &str) -> f64 {
    summary
        .get(name)
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN)
}

/// What a run cost: its shear and its preparation, wall seconds.
fn cost(summary: &Value) -> f64 {
    number(summary, "wall_s") + number(summary, "prep_wall_s")
}

/// The charted quantities: (summary key, symbol in the words), mu and phi first.
fn quantities(args: &Args, first: &Value) -> Result<Vec<(String, String)>, CliError> {
    let mut out: Vec<(String, String)> = BASE_QUANTITIES
        .iter()
        .map(|(k, s)| (k.to_string(), s.to_string()))
        .collect();
    for f in &args.figures {
        if out.iter().any(|(k, _)| k == f) {
            continue;
        }
        if measured(first, f).is_none() {
            let have: Vec<&str> = first
                .as_object()
                .map(|o| {
                    o.keys()
                        .filter_map(|k| k.strip_suffix("_err"))
                        .filter(|k| first.get(*k).is_some_and(Value::is_number))
                        .collect()
                })
                .unwrap_or_default();
            return Err(CliError::bad(format!(
                "--figure {f}: not a measured quantity with an error bar in summary.json (these are: {})",
                have.join(", ")
            )));
        }
        out.push((f.clone(), f.clone()));
    }
    Ok(out)
}

/// One CSV cell of a number ("" for NaN).
fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        String::new()
    }
}

/// chart.csv: one row per point, its knobs, cost, and per quantity the value, the
/// deviation from the reference with its error bar, and whether it is on the Pareto front.
fn csv_text(
    ladder: &Ladder,
    summaries: &[Value],
    q: &[(String, String)],
    judged: &[Judged],
    fronts: &[Vec<usize>],
) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = vec!["point".into(), "label".into(), "reference".into()];
    header.extend(ladder.knobs.iter().map(|k| k.key.clone()));
    header.extend(
        [
            "scene_hash",
            "quality",
            "I",
            "cost_s",
            "wall_s",
            "prep_wall_s",
        ]
        .map(String::from),
    );
    for (k, _) in q {
        for s in [
            "",
            "_err",
            "_rel_error",
            "_rel_error_bar",
            "_error_bars",
            "_within_error_bar",
            "_pareto",
        ] {
            header.push(format!("{k}{s}"));
        }
    }
    let bad = |e: csv::Error| CliError::failed(format!("chart.csv: {e}"));
    w.write_record(&header).map_err(bad)?;
    for (i, s) in summaries.iter().enumerate() {
        let mut row = vec![
            (i + 1).to_string(),
            ladder.label(i),
            (i == ladder.reference).to_string(),
        ];
        row.extend(ladder.points[i].values.iter().map(|(_, v)| value_text(v)));
        row.push(ladder.points[i].scene.hash.clone());
        row.push(
            s.get("quality")
                .and_then(Value::as_str)
                .unwrap_or("")
                .into(),
        );
        row.extend(
            [
                number(s, "I"),
                judged[i].cost,
                number(s, "wall_s"),
                number(s, "prep_wall_s"),
            ]
            .map(num),
        );
        for (j, (k, _)) in q.iter().enumerate() {
            let m = measured(s, k);
            let d = judged[i].devs[j].or((i == ladder.reference).then_some(Deviation {
                rel: 0.0,
                rel_err: 0.0,
            }));
            row.push(m.map_or(String::new(), |m| num(m.value)));
            row.push(m.map_or(String::new(), |m| num(m.err)));
            row.push(d.map_or(String::new(), |d| num(d.rel)));
            row.push(d.map_or(String::new(), |d| num(d.rel_err)));
            row.push(d.map_or(String::new(), |d| num(d.sigmas())));
            row.push(d.map_or(String::new(), |d| d.within_noise().to_string()));
            row.push(fronts[j].contains(&i).to_string());
        }
        w.write_record(&row).map_err(bad)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::failed(format!("chart.csv: {e}")))?;
    String::from_utf8(bytes).map_err(|e| CliError::failed(format!("chart.csv: {e}")))
}

pub fn main(args: &Args) -> Result<(), CliError> {
    chart(args, &Progress::new(args.quiet)).map(|_| ())
}

/// `rheocal chart` with its progress going to `progress`; returns the conclusions (empty
/// when other shards' runs are still missing).
pub fn chart(args: &Args, progress: &Progress) -> Result<Vec<String>, CliError> {
    let ladder = load_ladder(&args.scene, &args.knobs, &args.references)
        .map_err(|e| CliError::bad(e.to_string()))?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::failed(format!("cannot create {}: {e}", args.out.display())))?;
    let ran = run_missing(&ladder, args, progress)?;
    let runs_dir = args.out.join("runs");
    let summaries: Vec<Option<Value>> = ladder
        .points
        .iter()
        .map(|p| cached(&runs_dir.join(&p.scene.hash), &p.scene.hash))
        .collect();
    let missing = summaries.iter().filter(|s| s.is_none()).count();
    if missing > 0 {
        println!(
            "ran {ran}; {missing} of {} points are not run yet (other shards); the same command without --shard draws the chart once they are",
            ladder.points.len()
        );
        return Ok(Vec::new());
    }
    let summaries: Vec<Value> = summaries.into_iter().flatten().collect();
    let q = quantities(args, &summaries[0])?;
    let r = ladder.reference;
    let judged: Vec<Judged> = summaries
        .iter()
        .enumerate()
        .map(|(i, s)| Judged {
            cost: cost(s),
            devs: q
                .iter()
                .map(|(k, _)| {
                    let d = measured(s, k).zip(measured(&summaries[r], k));
                    d.filter(|_| i != r).and_then(|(a, b)| deviation(a, b))
                })
                .collect(),
        })
        .collect();
    // The fronts over (cost, error as drawn): the reference is on each at error 0.
    let fronts: Vec<Vec<usize>> = (0..q.len())
        .map(|j| {
            let pts: Vec<(f64, f64)> = judged
                .iter()
                .enumerate()
                .map(|(i, p)| match p.devs[j] {
                    _ if i == r => (p.cost, 0.0),
                    Some(d) => (p.cost, d.rel.max(d.rel_err)),
                    None => (f64::NAN, f64::NAN),
                })
                .collect();
            pareto_front(&pts)
        })
        .collect();
    let csv_path = args.out.join("chart.csv");
    write_atomic(
        &csv_path,
        &csv_text(&ladder, &summaries, &q, &judged, &fronts)?,
    )?;
    super::csv_meta::write_meta(
        &csv_path,
        "rheocal chart",
        serde_json::json!({"scene_file": ladder.file, "knobs": args.knobs, "reference": ladder.label(r),
            "rows": "one per knob point; X_rel_error = |X/X_ref - 1|, X_rel_error_bar = sqrt(X_err^2 + X_ref_err^2)/|X_ref|; each run's summary.json is in runs/<scene_hash>/"}),
    )?;
    let names: Vec<String> = q.iter().map(|(_, s)| s.clone()).collect();
    let at = match number(&summaries[r], "I") {
        i if i.is_finite() => format!("at I = {i:.3}"),
        _ => "here".into(),
    };
    let words = conclusions(&ladder, &judged, &names, &at);
    plot(&args.out, &ladder, &judged, &q, &fronts, &at)?;
    write_atomic(
        &args.out.join("conclusions.txt"),
        &(words.join("\n") + "\n"),
    )?;
    for w in &words {
        println!("{w}");
    }
    println!(
        "wrote {}, chart.svg, chart.png (ran {ran} of {} points)",
        csv_path.display(),
        ladder.points.len()
    );
    Ok(words)
}

/// chart.svg and chart.png.
fn plot(
    out: &Path,
    ladder: &Ladder,
    judged: &[Judged],
    q: &[(String, String)],
    fronts: &[Vec<usize>],
    at: &str,
) -> Result<(), CliError> {
    let cost: Vec<f64> = judged.iter().map(|p| p.cost).collect();
    let column = |j: usize, f: fn(&Deviation) -> f64| -> Vec<f64> {
        judged
            .iter()
            .map(|p| p.devs[j].as_ref().map_or(f64::NAN, f))
            .collect()
    };
    let rel: Vec<Vec<f64>> = (0..q.len()).map(|j| column(j, |d| d.rel)).collect();
    let bar: Vec<Vec<f64>> = (0..q.len()).map(|j| column(j, |d| d.rel_err)).collect();
    let series: Vec<ParetoSeries> = (0..q.len())
        .map(|j| ParetoSeries {
            label: &q[j].1,
            cost: &cost,
            rel: &rel[j],
            rel_err: &bar[j],
            front: &fronts[j],
        })
        .collect();
    let labels: Vec<String> = (0..ladder.points.len()).map(|i| ladder.label(i)).collect();
    let ref_label = ladder.label(ladder.reference);
    let title = format!("speed against accuracy {at}");
    let chart = ParetoChart {
        title: &title,
        series: &series,
        labels: &labels,
        reference: (cost[ladder.reference], &ref_label),
    };
    pareto_plot(&out.join("chart.svg"), &chart)
        .map_err(|e| CliError::failed(format!("chart.svg: {e}")))
}
