//! `rheocal stability SCENE.toml [SCENE2.toml ...] --knob run.timestep_fraction [--out DIR]
//! [--json]`: the largest Δt/t_c at which each integration scheme of the scene still holds,
//! by bisection (`measure::stability`).
//!
//! **Stable** means: the probe sheared the scene's prepared packing over `--strain` at
//! Δt = value × t_c without a blow-up — no NaN, and the shear phase's energy bound held
//! after every step (`step::blowup`: the kinetic energy of the fluctuations stays below
//! `ENERGY_BOUND_FACTOR` × ½ M v_ref², v_ref² = (γ̇ L_y)² + p/ρs, the same guard as a run).
//! The probe sets Δt exactly (`Simulation::probe_timestep`), past the scene's cap and the
//! couplings' own bounds: it looks for where a scheme fails.
//!
//! **Schemes**: the contact step of each scene's contact law (linear or Hertz; give a linear
//! and a Hertz scene to map both); for a lubricated scene the Maxwell and the explicit normal
//! lubrication update side by side (same packing, same contacts). Prints a table (or JSON);
//! with `--out`, writes `stability.csv` (every probe) and `stability.svg`/`.png`.

use super::progress::Progress;
use super::run_files::write_atomic;
use super::CliError;
use rheocal::measure::stability::{largest_stable, Bisection};
use rheocal::plot::{curve_plot, Curve, Points};
use rheocal::scene;
use rheocal::sim::checkpoint::SimState;
use rheocal::sim::{ElasticModel, NormalLubricationScheme, SimError, SimParams, Simulation};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Arguments of `rheocal stability`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scene file(s) (TOML); each scene's schemes are mapped in turn.
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
    /// The knob bisected: run.timestep_fraction (Δt/t_c).
    #[arg(long, default_value = TIMESTEP_KNOB)]
    pub knob: String,
    /// Output folder for stability.csv and the plot (created if missing).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Shear strain each probe must survive.
    #[arg(long, default_value_t = 0.5)]
    pub strain: f64,
    /// The bracket of Δt/t_c searched, LO,HI (LO is lowered by decades when it fails).
    #[arg(long, default_value = "0.02,2.0")]
    pub range: String,
    /// Relative width of the final bracket.
    #[arg(long, default_value_t = 0.02)]
    pub tolerance: f64,
    /// Print the result as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// No progress lines on stderr.
    #[arg(long)]
    pub quiet: bool,
}

/// The only knob bisected so far.
const TIMESTEP_KNOB: &str = "run.timestep_fraction";
/// Samples per probe (the energy bound is checked every step; samples only pace the run).
const PROBE_SAMPLES: f64 = 5.0;
/// When the bottom of `--range` already blows up (an explicit lubrication update at small
/// gaps fails far below the contact step), the bottom is lowered tenfold at most this many
/// times before the scheme is reported as unstable everywhere searched.
const MAX_DECADES_DOWN: u32 = 4;

/// One mapped scheme: its name, the engine's own Δt/t_c for it, the bisection.
struct Row {
    scene: String,
    scheme: String,
    engine: f64,
    bisection: Bisection,
}

/// The schemes of one scene that can fail: its contact step, or for a lubricated scene the
/// Maxwell and the explicit lubrication update (each on the scene's contact law).
fn schemes(p: &SimParams) -> Vec<(String, SimParams)> {
    let law = match p.contact.model {
        ElasticModel::Linear { .. } => "linear",
        ElasticModel::HertzMindlin { .. } => "Hertz",
    };
    let lubricated = p.suspension.is_some_and(|s| s.lubrication.is_some());
    if !lubricated {
        return vec![(format!("contact step ({law})"), p.clone())];
    }
    [
        ("Maxwell", NormalLubricationScheme::Maxwell),
        ("explicit", NormalLubricationScheme::Explicit),
    ]
    .into_iter()
    .map(|(name, scheme)| {
        let mut q = p.clone();
        if let Some(s) = q.suspension.as_mut() {
            s.normal_scheme = scheme;
        }
        (format!("{name} lubrication ({law} contacts)"), q)
    })
    .collect()
}

/// Whether the scheme holds for `strain` at Δt = `fraction` t_c from the prepared state.
fn probe(
    sim: &mut Simulation,
    prepared: &SimState,
    fraction: f64,
    strain: f64,
) -> Result<bool, CliError> {
    sim.restore(prepared.clone()).map_err(CliError::failed)?;
    let dt = fraction * sim.collision_time();
    sim.probe_timestep(dt).map_err(super::error::sim_error)?;
    match sim.run_shear(strain, strain / PROBE_SAMPLES, &mut |_| {}) {
        Ok(_) => Ok(true),
        Err(SimError::BlowUp { .. }) => Ok(false),
        Err(e) => Err(super::error::sim_error(e)),
    }
}

/// The bracket `LO,HI`.
fn parse_range(s: &str) -> Result<(f64, f64), CliError> {
    let bad = || CliError::bad(format!("--range must be LO,HI with 0 < LO < HI, got {s}"));
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    let (a, b): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if !(a > 0.0 && b > a && b.is_finite()) {
        return Err(bad());
    }
    Ok((a, b))
}

/// The flags' own checks (one line each, exit 2).
fn check_args(args: &Args) -> Result<(f64, f64), CliError> {
    if args.knob != TIMESTEP_KNOB {
        return Err(CliError::bad(format!(
            "--knob {}: only {TIMESTEP_KNOB} is bisected (Δt/t_c)",
            args.knob
        )));
    }
    if !(args.strain > 0.0 && args.strain.is_finite()) {
        return Err(CliError::bad(format!(
            "--strain must be a positive number, got {}",
            args.strain
        )));
    }
    if !(args.tolerance > 0.0 && args.tolerance < 1.0) {
        return Err(CliError::bad(format!(
            "--tolerance must be in (0, 1), got {}",
            args.tolerance
        )));
    }
    parse_range(&args.range)
}

/// Bisect one scheme: prepare its packing once, then probe copies of that state.
fn map_scheme(
    name: &str,
    params: &SimParams,
    (lo, hi): (f64, f64),
    args: &Args,
    progress: &Progress,
) -> Result<(f64, Bisection), CliError> {
    progress.line(&format!("{name}: preparing the packing"));
    let mut sim = Simulation::new(params).map_err(super::error::sim_error)?;
    sim.prepare().map_err(super::error::sim_error)?;
    // The engine's own Δt for this scene, as a fraction of t_c (its safety margin).
    let own = sim.timestep() / sim.collision_time();
    let prepared = sim.state();
    let mut bottom = lo;
    for decade in 0..=MAX_DECADES_DOWN {
        let found = largest_stable(
            bottom,
            hi,
            args.tolerance,
            |f| {
                let s = probe(&mut sim, &prepared, f, args.strain).map_err(Some)?;
                let what = if s { "stable" } else { "blew up" };
                progress.line(&format!("{name}: Δt/t_c = {f:.4}: {what}"));
                Ok(s)
            },
            |_| None,
        );
        match found {
            Ok(b) => return Ok((own, b)),
            Err(Some(e)) => return Err(e),
            Err(None) if decade < MAX_DECADES_DOWN => bottom /= 10.0,
            Err(None) => break,
        }
    }
    Err(CliError::failed(format!(
        "{name}: blows up already at Δt/t_c = {bottom} (--range lowered by {MAX_DECADES_DOWN} decades)"
    )))
}

pub fn main(args: &Args) -> Result<(), CliError> {
    let range = check_args(args)?;
    let mut loaded = Vec::new();
    for path in &args.scenes {
        let scene = scene::load(path).map_err(|e| CliError::bad(e.to_string()))?;
        loaded.push((path.display().to_string(), scene));
    }
    let progress = Progress::new(args.quiet);
    let mut rows = Vec::new();
    for (file, scene) in &loaded {
        for (scheme, params) in schemes(scene.params()) {
            let (engine, bisection) = map_scheme(&scheme, &params, range, args, &progress)?;
            rows.push(Row {
                scene: file.clone(),
                scheme,
                engine,
                bisection,
            });
        }
    }
    if args.json {
        print_json(&rows, args)?;
    } else {
        print_table(&rows, args.strain, range.1);
    }
    if let Some(out) = &args.out {
        std::fs::create_dir_all(out)
            .map_err(|e| CliError::failed(format!("cannot create {}: {e}", out.display())))?;
        write_atomic(&out.join("stability.csv"), &csv(&rows))?;
        plot(out, &rows)?;
        if !args.json {
            println!("wrote {}", out.join("stability.csv").display());
        }
    }
    Ok(())
}

/// The table and one sentence per scheme.
fn print_table(rows: &[Row], strain: f64, hi: f64) {
    println!(
        "{:<40} {:>14} {:>16} {:>14}",
        "scheme", "stable Δt/t_c", "unstable Δt/t_c", "engine's Δt/t_c"
    );
    for r in rows {
        let b = &r.bisection;
        let unstable = b.unstable.map_or(format!("> {hi}"), |u| format!("{u:.4}"));
        println!(
            "{:<40} {:>14.4} {unstable:>16} {:>14.4}",
            r.scheme, b.stable, r.engine
        );
    }
    for r in rows {
        let b = &r.bisection;
        match b.unstable {
            Some(_) => println!(
                "{} ({}): holds up to Δt/t_c = {:.3} over a strain of {strain}; the engine runs it at {:.3}, {:.1}× below",
                r.scheme,
                r.scene,
                b.limit(),
                r.engine,
                b.limit() / r.engine
            ),
            None => println!(
                "{} ({}): held over the whole range, up to Δt/t_c = {hi}",
                r.scheme, r.scene
            ),
        }
    }
}

/// The result as one JSON object: each scheme's bracket, limit, engine Δt/t_c and probes.
fn print_json(rows: &[Row], args: &Args) -> Result<(), CliError> {
    let schemes: Vec<_> = rows
        .iter()
        .map(|r| {
            let b = &r.bisection;
            json!({
                "scene": r.scene,
                "scheme": r.scheme,
                "stable": b.stable,
                "unstable": b.unstable,
                "limit": b.limit(),
                "engine_timestep_fraction": r.engine,
                "probes": b.probes.iter().map(|(f, s)| json!([f, s])).collect::<Vec<_>>(),
            })
        })
        .collect();
    let v = json!({ "knob": args.knob, "strain": args.strain, "schemes": schemes });
    let text =
        serde_json::to_string_pretty(&v).map_err(|e| CliError::failed(format!("JSON: {e}")))?;
    println!("{text}");
    Ok(())
}

/// stability.csv: every probe of every scheme.
fn csv(rows: &[Row]) -> String {
    let mut text =
        String::from("scene,scheme,timestep_fraction,stable,limit,engine_timestep_fraction\n");
    for r in rows {
        for (f, s) in &r.bisection.probes {
            text.push_str(&format!(
                "\"{}\",\"{}\",{f},{s},{},{}\n",
                r.scene,
                r.scheme,
                r.bisection.limit(),
                r.engine
            ));
        }
    }
    text
}

/// Vertical offset between schemes' steps in the plot, so that they do not hide one another.
const PLOT_STAGGER: f64 = 0.04;

/// stability.svg/png: each scheme's probes sorted by Δt/t_c, 1 stable and 0 blown up (each
/// scheme a little above the last), and the limits as points at ½.
fn plot(out: &Path, rows: &[Row]) -> Result<(), CliError> {
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for (k, r) in rows.iter().enumerate() {
        let mut p = r.bisection.probes.clone();
        p.sort_by(|a, b| a.0.total_cmp(&b.0));
        xs.push(p.iter().map(|q| q.0).collect::<Vec<f64>>());
        ys.push(
            p.iter()
                .map(|q| f64::from(u8::from(q.1)) + PLOT_STAGGER * k as f64)
                .collect::<Vec<f64>>(),
        );
    }
    let curves: Vec<Curve> = rows
        .iter()
        .enumerate()
        .map(|(k, r)| Curve {
            label: &r.scheme,
            x: &xs[k],
            y: &ys[k],
            band: None,
        })
        .collect();
    let lx: Vec<f64> = rows.iter().map(|r| r.bisection.limit()).collect();
    let ly: Vec<f64> = (0..rows.len())
        .map(|k| 0.5 + PLOT_STAGGER * k as f64)
        .collect();
    let points = Points {
        label: "largest stable Δt/t_c",
        x: &lx,
        y: &ly,
        y_err: None,
    };
    curve_plot(
        &out.join("stability.svg"),
        "stability map: stable (1) or blown up (0) against the time step",
        "Δt / t_c",
        "stable",
        &points,
        &curves,
        &[],
        true,
    )
    .map_err(|e| CliError::failed(format!("stability.svg: {e}")))
}
