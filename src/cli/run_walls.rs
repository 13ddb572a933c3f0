//! The wall-shear part of `rheocal run`: the profile recorder hung on the engine's sample
//! hook, and the outputs it adds — `DIR/profile.csv` (the coarse-grained profile averaged over
//! the steady window, rows between the inner wall surfaces), `DIR/profiles/profile_KKK.csv`
//! (one per output interval of strain, listed in `DIR/profiles/index.csv`), the figure
//! `DIR/profile.svg` and `.png` (vx, φ, μ, I of the steady profile against y/d), and the summary
//! keys `granular_flux`, `wall_velocity`, `wall_shear_stress`, `wall_normal_stress`,
//! `bottom_normal_stress` and `gap` (each with its `_err`), and the cell's `wall_area`,
//! `size_xz`, `grain_mass`, `wall_particles` (per wall) and `profile_bin_width`; for a
//! two-species mixture `DIR/small_neighbours.csv` and `small_neighbours_mean`. The record
//! these come from (`WallRecord`) goes into every checkpoint of the run, so that a resumed
//! run averages the same snapshots as an uninterrupted one.

use super::csv_meta::write_csv_with_provenance;
use super::run_files::{provenance, put, write_atomic};
use super::CliError;
use rheocal::measure::cg_kernel::Kernel;
use rheocal::measure::mixture::{add_histogram, histogram_mean, small_neighbour_histogram};
use rheocal::measure::profile::ProfileRow;
use rheocal::measure::wall_profiles::{wall_figures, ProfileRecorder};
use rheocal::measure::Rheology;
use rheocal::plot::{profile_plot, Panel};
use rheocal::scene::wall_shear::{
    DEFAULT_BINS_PER_DIAMETER, DEFAULT_PROFILE_WIDTH, DEFAULT_SNAPSHOTS_PER_SAMPLE,
};
use rheocal::scene::Scene;
use rheocal::sim::neighbour::PairList;
use rheocal::sim::wall_shear::BULK_EXCLUSION_DIAMETERS;
use rheocal::sim::walls::WallLayout;
use rheocal::sim::world::World;
use rheocal::sim::{CellKind, Sample, ShearObserver, SimError, Simulation, WallLoad};
use serde::{Deserialize, Serialize};
use serde_json::{json, Map, Value};
use std::path::Path;

/// What a wall-shear run gathers besides the samples (and checkpoints with them): the profile
/// snapshots, and for a two-species mixture the small-neighbour histogram of each sample.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct WallRecord {
    pub profiles: ProfileRecorder,
    /// (strain, histogram) per sample.
    pub neighbours: Vec<(f64, Vec<u64>)>,
}

/// What a wall-shear run's observer hands on to the run's recorder (`run::Recorder`):
/// each sample with the world it was taken from, and each checkpoint with the wall record.
/// A trait, so that this file needs nothing of `run` (which imports this one).
pub trait WallSink {
    /// Record the sample `s` (and the particle snapshot due with it, if any).
    fn wall_sample(&mut self, s: &Sample, w: &World, list: &PairList);
    /// Write the checkpoint of `sim` with the wall record `walls`.
    fn save_walls(&self, sim: &Simulation, walls: &WallRecord) -> Result<(), SimError>;
}

/// The observer of a wall-shear run: the run's recorder (samples, progress, checkpoints) and
/// the wall record.
pub struct WallObserver<'a> {
    rec: &'a mut dyn WallSink,
    pub record: WallRecord,
    lay: WallLayout,
    /// (large, small) species of a two-species mixture.
    pair: Option<[u8; 2]>,
}

impl ShearObserver for WallObserver<'_> {
    fn snapshot(&mut self, w: &World, list: &PairList) {
        self.record.profiles.snapshot(w, list, &self.lay);
    }
    fn sample(&mut self, s: &Sample, sim: &Simulation) -> Result<(), SimError> {
        let w = sim.world();
        self.rec.wall_sample(s, w, sim.pair_list());
        self.record.profiles.close_sample(s.strain);
        if let Some([large, small]) = self.pair {
            let h = small_neighbour_histogram(w, large, small);
            self.record.neighbours.push((s.strain, h));
        }
        Ok(())
    }
    fn checkpoint(&mut self, sim: &Simulation) -> Result<(), SimError> {
        self.rec.save_walls(sim, &self.record)
    }
}

/// The observer of a wall-shear run going on from `resumed` (a checkpoint's record) or
/// starting afresh, and the profile snapshots per sample.
pub fn observer<'a>(
    scene: &Scene,
    lay: &WallLayout,
    w: &World,
    resumed: Option<WallRecord>,
    rec: &'a mut dyn WallSink,
) -> (WallObserver<'a>, u64) {
    let (fresh, snapshots) = recorder(scene, lay, w);
    let record = resumed.unwrap_or(WallRecord {
        profiles: fresh,
        neighbours: Vec::new(),
    });
    let obs = WallObserver {
        rec,
        record,
        lay: *lay,
        pair: large_and_small(scene.params()),
    };
    (obs, snapshots)
}

/// The recorder of a wall-shear run: the scene's `[profiles]`, or a Gaussian of one mean
/// diameter on bins of half a diameter (the flux and wall figures need a profile either way).
fn recorder(scene: &Scene, lay: &WallLayout, w: &World) -> (ProfileRecorder, u64) {
    let d = scene.params().particles.diameter;
    let (kernel, bin, snapshots) = match &scene.resolved.profiles {
        Some(s) => (s.kernel, s.bin_width, s.snapshots_per_sample),
        None => (
            Kernel::Gaussian {
                width: DEFAULT_PROFILE_WIDTH * d,
            },
            d / DEFAULT_BINS_PER_DIAMETER,
            DEFAULT_SNAPSHOTS_PER_SAMPLE,
        ),
    };
    (ProfileRecorder::new(kernel, bin, lay, w), snapshots)
}

/// CSV text of profile rows, header first (the provenance goes to the side file).
fn profile_csv(rows: &[ProfileRow]) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r)
            .map_err(|e| CliError::failed(format!("cannot write a profile row: {e}")))?;
    }
    let body = w
        .into_inner()
        .map_err(|e| CliError::failed(format!("cannot write a profile: {e}")))?;
    Ok(String::from_utf8_lossy(&body).into_owned())
}

/// `DIR/profile.svg` and `.png`: vx, φ, μ and I of the steady profile against y/d.
fn profile_figure(out: &Path, scene: &Scene, rows: &[ProfileRow], d: f64) -> Result<(), CliError> {
    let col = |f: fn(&ProfileRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let y: Vec<f64> = rows.iter().map(|r| r.y / d).collect();
    let (vx, phi) = (col(|r| r.vx), col(|r| r.phi));
    let (mu, i) = (col(|r| r.mu), col(|r| r.inertial_number));
    let panels = [
        Panel {
            label: "vx (m/s)",
            x: &vx,
        },
        Panel {
            label: "solid fraction φ",
            x: &phi,
        },
        Panel {
            label: "μ = −σxy/σyy",
            x: &mu,
        },
        Panel {
            label: "inertial number I",
            x: &i,
        },
    ];
    let path = out.join("profile.svg");
    let title = format!("{} steady profile (scene {})", scene.file, scene.hash);
    profile_plot(&path, &title, "height y/d", &y, &panels)
        .map_err(|e| CliError::failed(format!("{}: {e}", path.display())))
}

/// Write the profiles and add the wall figures to the summary map `m`.
pub fn write_outputs(
    out: &Path,
    scene: &Scene,
    samples: &[Sample],
    rec: &ProfileRecorder,
    lay: &WallLayout,
    r: &Rheology,
    m: &mut Map<String, Value>,
) -> Result<(), CliError> {
    let p = scene.params();
    let (d, rho) = (p.particles.diameter, p.particles.density);
    let provenance = provenance(scene);
    let steady = r.steady_strain;
    let Some(avg) = rec.average(steady, f64::INFINITY) else {
        return Err(CliError::failed(format!(
            "{}: no profile snapshot after the steady strain {steady}",
            scene.file
        )));
    };
    let rows = rec.gap_rows(&avg, d, rho);
    write_csv_with_provenance(
        &out.join("profile.csv"),
        &profile_csv(&rows)?,
        &format!("{provenance} strain [{steady}, end)"),
        write_atomic,
    )?;
    profile_figure(out, scene, &rows, d)?;
    let dir = out.join("profiles");
    std::fs::create_dir_all(&dir)
        .map_err(|e| CliError::failed(format!("cannot create {}: {e}", dir.display())))?;
    let outputs = scene
        .resolved
        .profiles
        .map_or(rheocal::scene::wall_shear::DEFAULT_PROFILE_OUTPUTS, |s| {
            s.outputs
        });
    let total = samples.last().map_or(0.0, |s| s.strain);
    let mut index = "file,strain_from,strain_to,snapshots\n".to_string();
    for k in 0..outputs {
        let (a, b) = (
            total * k as f64 / outputs as f64,
            total * (k + 1) as f64 / outputs as f64,
        );
        let b = if k + 1 == outputs { f64::INFINITY } else { b };
        if let Some(pk) = rec.average(a, b) {
            let name = format!("profile_{k:03}.csv");
            write_csv_with_provenance(
                &dir.join(&name),
                &profile_csv(&rec.gap_rows(&pk, d, rho))?,
                &format!("{provenance} strain [{a}, {b})"),
                write_atomic,
            )?;
            index.push_str(&format!("{name},{a},{},{}\n", b.min(total), pk.samples));
        }
    }
    write_csv_with_provenance(&dir.join("index.csv"), &index, &provenance, write_atomic)?;
    let flux: Vec<f64> = rec
        .snapshots
        .iter()
        .map(|(_, s)| rec.granular_flux(s))
        .collect();
    if let Some(f) = wall_figures(samples, &flux, steady, lay.area) {
        put(m, "granular_flux", f.granular_flux);
        put(m, "wall_velocity", f.wall_velocity);
        put(m, "wall_shear_stress", f.wall_shear_stress);
        put(m, "wall_normal_stress", f.wall_normal_stress);
        put(m, "bottom_normal_stress", f.bottom_normal_stress);
        put(m, "gap", f.gap);
        put(m, "nominal_shear_rate", f.nominal_shear_rate);
        put(m, "phi_bulk", f.phi_bulk);
    }
    m.insert(
        "phi_definition".into(),
        json!(format!(
            "phi of a wall cell is the solid volume of all grains over the gap between the inner wall surfaces (grains sitting in the walls' crevices included); phi_bulk is that of the bulk band of shear_rate (more than {BULK_EXCLUSION_DIAMETERS} mean diameters from both surfaces, exact sphere-slab volumes), the phi that goes with shear_rate and I; profile.csv's phi is a kernel density whose rows stop at the inner surfaces, so it reads low within about a kernel width of a wall, where part of the grains' volume lies past the surface, and agrees with phi_bulk in the interior"
        )),
    );
    m.insert(
        "shear_rate_definition".into(),
        json!(format!(
            "shear_rate and I of a wall cell are the bulk's: per sample the least-squares slope dv_x/dy of the grains' velocities against their heights, over the grains more than {BULK_EXCLUSION_DIAMETERS} mean diameters (at most a quarter of the gap) from both inner wall surfaces; nominal_shear_rate = U_wall/gap includes the slip at the walls"
        )),
    );
    m.insert("wall_area".into(), json!(lay.area));
    m.insert("size_xz".into(), json!(lay.size_xz));
    m.insert("grain_mass".into(), json!(lay.grain_mass));
    m.insert("wall_particles".into(), json!(lay.per_wall));
    m.insert("profile_bin_width".into(), json!(rec.bin_width()));
    Ok(())
}

/// The (large, small) species of a two-species mixture, by diameter.
fn large_and_small(p: &rheocal::sim::SimParams) -> Option<[u8; 2]> {
    match p.particles.species.as_slice() {
        [a, b] if a.diameter >= b.diameter => Some([0, 1]),
        [_, _] => Some([1, 0]),
        _ => None,
    }
}

/// Write `DIR/small_neighbours.csv` (k, large particles with k small neighbours summed over the
/// steady samples, fraction) and the summary's `small_neighbours_mean` (seed 002 fig. 4.5).
pub fn write_neighbours(
    out: &Path,
    scene: &Scene,
    per_sample: &[(f64, Vec<u64>)],
    steady: f64,
    m: &mut Map<String, Value>,
) -> Result<(), CliError> {
    if per_sample.is_empty() {
        return Ok(());
    }
    let mut hist = Vec::new();
    for (_, h) in per_sample.iter().filter(|(s, _)| *s >= steady) {
        add_histogram(&mut hist, h);
    }
    let total: u64 = hist.iter().sum();
    let mut text = "k,count,fraction\n".to_string();
    for (k, c) in hist.iter().enumerate() {
        text.push_str(&format!("{k},{c},{}\n", *c as f64 / total.max(1) as f64));
    }
    write_csv_with_provenance(
        &out.join("small_neighbours.csv"),
        &text,
        &format!("{} strain [{steady}, end)", provenance(scene)),
        write_atomic,
    )?;
    m.insert("small_neighbours_mean".into(), json!(histogram_mean(&hist)));
    Ok(())
}

/// A loaded wall cell whose grains settle to less than this fraction of the requested
/// `cell.gap` gets a warning: the run measured a thinner layer than the scene asked for.
pub const GAP_FILL_FRACTION: f64 = 0.8;

/// The warning for a loaded wall cell whose grains cannot fill the requested gap (the mean
/// gap of the steady samples below `GAP_FILL_FRACTION` of `cell.gap`), with the grain count
/// that would fill it.
pub fn gap_fill_warning(scene: &Scene, samples: &[Sample], steady_strain: f64) -> Option<String> {
    let p = scene.params();
    let CellKind::WallShear(wp) = &p.cell.kind else {
        return None;
    };
    if wp.load == WallLoad::FixedGap {
        return None;
    }
    let gaps: Vec<f64> = samples
        .iter()
        .filter(|s| s.strain >= steady_strain)
        .map(|s| s.gap)
        .collect();
    if gaps.is_empty() {
        return None;
    }
    let gap = gaps.iter().sum::<f64>() / gaps.len() as f64;
    if gap >= GAP_FILL_FRACTION * wp.gap {
        return None;
    }
    let d = p.particles.diameter;
    let needed = (p.particles.count as f64 * wp.gap / gap).ceil();
    Some(format!(
        "the {} grains fill a gap of only {:.1} mean diameters under the load, not the requested cell.gap = {:.1}: about {needed} grains would fill it (particles.count), or set cell.gap to what they fill",
        p.particles.count,
        gap / d,
        wp.gap / d
    ))
}
