//! Helpers shared by the integration tests: driving the `rheocal` binary (a fresh folder under
//! the target's temporary directory, the standard test grains as scene text, `run` and `plan`,
//! summary.json with or without the figures that measure the machine rather than the physics),
//! shearing a scene in-process to its steady rheology, and fitting a law to a table of points.

#![allow(dead_code)] // each test file uses its own subset

use rheocal::measure::{analyse, Grains, Rheology};
use rheocal::sim::contact::lubricated_pair::LubricatedNormal;
use rheocal::sim::contact::lubrication::{Lubrication, TangentialLubrication};
use rheocal::sim::contact::maxwell::MaxwellNormal;
use rheocal::sim::{SimParams, Simulation};
use rheocal_calibrate::data::Records;
use rheocal_calibrate::lawfit::{fit_law, LawRequest, Settings};
use rheocal_calibrate::report::FitReport;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Summary keys that measure the machine or name the scene file, not the physics.
pub const TIMINGS: [&str; 5] = [
    "wall_s",
    "prep_wall_s",
    "particle_steps_per_s",
    "threads",
    "scene_file",
];

/// The `rheocal` binary.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rheocal"))
}

/// An empty folder `name` (a relative path) under the target's temporary directory.
pub fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The text of `examples/scenes/NAME`.
pub fn example_scene(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenes")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

/// The parameters of `examples/scenes/NAME`, as the CLI would resolve them.
pub fn example_params(name: &str) -> SimParams {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenes")
        .join(name);
    rheocal::scene::load(&path).unwrap().params().clone()
}

/// The `[particles]` and `[contact]` sections of `count` test grains: 1 mm glass-like spheres
/// (2500 kg/m³), 10 % polydisperse, linear contacts at κ = 1e4, e = 0.5, friction 0.5.
pub fn grains(count: usize) -> String {
    format!(
        "[particles]\ncount = {count}\ndiameter = 1.0e-3\npolydispersity = 0.1\ndensity = 2500.0\n\n\
         [contact]\nmodel = \"linear\"\nstiffness_ratio = 1.0e4\nrestitution = 0.5\nfriction = 0.5\n\n"
    )
}

/// `rheocal run SCENE --out OUT EXTRA...`.
pub fn run(scene: &Path, out: &Path, extra: &[&str]) -> Output {
    bin()
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(extra)
        .output()
        .unwrap()
}

/// Panics with the command's stderr unless it exited with code 0.
/// A finished command's exit code, stdout and stderr (as text).
pub fn outcome(o: Output) -> (Option<i32>, String, String) {
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

pub fn ok(o: &Output) {
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `run`, required to succeed.
pub fn run_ok(scene: &Path, out: &Path, extra: &[&str]) -> Output {
    let o = run(scene, out, extra);
    ok(&o);
    o
}

/// The JSON file `path`.
pub fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// `OUT/summary.json`.
pub fn summary(out: &Path) -> Value {
    read_json(&out.join("summary.json"))
}

/// `OUT/summary.json` without the `TIMINGS` keys.
pub fn physics(out: &Path) -> Value {
    let mut s = summary(out);
    for k in TIMINGS {
        s.as_object_mut().unwrap().remove(k);
    }
    s
}

/// A number of a summary, panicking with the key it lacks.
pub fn num(s: &Value, k: &str) -> f64 {
    s[k].as_f64()
        .unwrap_or_else(|| panic!("summary.json lacks {k}: {s:#}"))
}

/// Write `text` as `DIR/scene.toml` (`DIR` emptied first), run it quietly into `DIR/out` with
/// `extra` arguments, require success; the output folder.
pub fn run_text(dir: &Path, text: &str, extra: &[&str]) -> PathBuf {
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).unwrap();
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let out = dir.join("out");
    let mut args = vec!["--quiet"];
    args.extend_from_slice(extra);
    run_ok(&scene, &out, &args);
    out
}

/// `rheocal plan ARGS...` from the package root (scene paths relative to it).
pub fn plan(args: &[&str]) -> Output {
    bin()
        .arg("plan")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

/// `rheocal plan SCENE --json`, required to succeed, parsed.
pub fn plan_json(scene: &str) -> Value {
    let o = plan(&[scene, "--json"]);
    ok(&o);
    serde_json::from_slice(&o.stdout).unwrap()
}

/// A scene sheared in-process: the simulation after the run, its grains and the steady
/// rheology.
pub struct Sheared {
    pub sim: Simulation,
    pub grains: Grains,
    pub rheology: Rheology,
}

/// Prepare `p`, shear it to `p.run.strain` sampling every `p.run.sample_strain`, and analyse
/// the samples past strain `steady` as `rheocal run` does (`measure::analyse`).
pub fn shear_steady(p: &SimParams, steady: f64) -> Sheared {
    let mut sim = Simulation::new(p).unwrap();
    sim.prepare().unwrap();
    let mut samples = Vec::new();
    sim.run_shear(p.run.strain, p.run.sample_strain, &mut |s| {
        samples.push(s.clone())
    })
    .unwrap();
    let grains = Grains {
        diameter: p.particles.diameter,
        density: p.particles.density,
    };
    let rheology = analyse(&samples, grains, Some(steady)).unwrap();
    Sheared {
        sim,
        grains,
        rheology,
    }
}

/// A fit of one law to a table: optional parameters freed, others held, and whether the
/// profile-likelihood pass runs.
pub struct FitSpec<'a> {
    pub law: &'a str,
    pub freed: &'a [&'a str],
    pub fixed: &'a [(&'a str, f64)],
    pub profile: bool,
}

impl<'a> FitSpec<'a> {
    /// `law` with its default parameters, no profile pass.
    pub fn new(law: &'a str) -> Self {
        FitSpec {
            law,
            freed: &[],
            fixed: &[],
            profile: false,
        }
    }
}

/// Fit `spec` to the points (x, y ± err): the argument column `x.0`, the value column `y.0`
/// and its `y.0_err`; prints the parameters, χ²/dof and the identifiability verdict.
pub fn fit_points(spec: &FitSpec, x: (&str, &[f64]), y: (&str, &[f64], &[f64])) -> FitReport {
    let err = format!("{}_err", y.0);
    let rec = Records::from_columns(&[x, (y.0, y.1), (&err, y.2)]);
    let mut req = LawRequest::new(spec.law);
    req.freed = spec.freed.iter().map(|s| s.to_string()).collect();
    req.fixed = spec
        .fixed
        .iter()
        .map(|(k, v)| (k.to_string(), *v))
        .collect();
    let settings = Settings {
        profile: spec.profile,
        ..Settings::default()
    };
    let rep = fit_law(&rec, &req, settings).unwrap();
    let params: Vec<String> = rep
        .params
        .iter()
        .map(|p| match p.stderr {
            Some(s) => format!("{} = {:.4} ± {:.4}", p.name, p.value, s),
            None => format!("{} = {:.4} (held)", p.name, p.value),
        })
        .collect();
    eprintln!(
        "{}: {}; χ²/dof {:.2} (dof {}), identifiable {}; warnings: {:?}",
        spec.law,
        params.join(", "),
        rep.chi2_dof,
        rep.dof,
        rep.identifiable,
        rep.warnings
    );
    rep
}

/// The full lubricated normal law of the one- and two-sphere tests: viscosity `viscosity`,
/// Frankel–Acrivos tangential force with rolling and twisting torques, roughness cut-off
/// `roughness` (relative to the mean radius), outer cut-off 0.5 a, Maxwell normal element of
/// stiffness `stiffness`.
pub fn full_lubrication(viscosity: f64, roughness: f64, stiffness: f64) -> LubricatedNormal {
    LubricatedNormal {
        lubrication: Lubrication::new(
            viscosity,
            TangentialLubrication::FrankelAcrivos,
            true,
            true,
            roughness,
            0.5,
        )
        .unwrap(),
        maxwell: MaxwellNormal::new(stiffness).unwrap(),
    }
}

/// The `[particles]` and `[[species]]` sections of the bidisperse wall cells of seed 002 §4:
/// `count` grains of 2500 kg/m³, species "large" (1 mm, 10 % polydisperse) and "lubricant"
/// (5 % polydisperse, its diameter from `[mixture] size_ratio`) with the extra keys
/// `lubricant` (e.g. its own friction).
pub fn large_and_lubricant(count: usize, lubricant: &str) -> String {
    format!(
        "[particles]\ncount = {count}\ndiameter = 1.0e-3\ndensity = 2500.0\n\n\
         [[species]]\nname = \"large\"\ndiameter = 1.0e-3\npolydispersity = 0.1\n\n\
         [[species]]\nname = \"lubricant\"\npolydispersity = 0.05\n{lubricant}\n"
    )
}

/// Every file under `out` (recursively) whose path relative to `out` `keep` accepts, by that
/// path, with its bytes, sorted by path.
pub fn output_files(out: &Path, keep: &dyn Fn(&str) -> bool) -> Vec<(String, Vec<u8>)> {
    fn walk(root: &Path, dir: &Path, keep: &dyn Fn(&str) -> bool, v: &mut Vec<(String, Vec<u8>)>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let name = p.strip_prefix(root).unwrap().to_string_lossy().into_owned();
            if p.is_dir() {
                walk(root, &p, keep, v);
            } else if keep(&name) {
                v.push((name, std::fs::read(&p).unwrap()));
            }
        }
    }
    let mut v = Vec::new();
    walk(out, out, keep, &mut v);
    v.sort();
    v
}
