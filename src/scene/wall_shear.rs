//! Validation of the wall-shear cell's keys (`cell.kind = "wall-shear"`: `cell.gap`,
//! `cell.wall_particle_diameter`, `cell.wall_spacing`, `cell.size_xz`, `control.wall_velocity`
//! or `control.wall_force`, `control.pressure` or none for a fixed gap, `[gravity]`) and of
//! `[profiles]`, into the engine's `WallShearParams` and the profile settings of the run.

use super::checks::{check, Range};
use super::config::{CellKindName, KernelName, SceneConfig};
use super::packing::{expected_solid_volume, PHI_RANDOM_CLOSE};
use crate::measure::cg_kernel::Kernel;
use crate::sim::{
    CellKind, CellParams, ControlParams, ParticleParams, Target, WallDrive, WallLoad,
    WallShearParams,
};

/// Default wall particle diameter, in mean grain diameters (seed 002: twice the grains).
pub const DEFAULT_WALL_DIAMETER_RATIO: f64 = 2.0;
/// Default lateral edges Lx, Lz, in mean diameters (seed 002's 10d × 10d cell).
pub const DEFAULT_SIZE_XZ: [f64; 2] = [10.0, 10.0];
/// Smallest gap, in mean diameters: fewer than two grain layers is not a shear flow.
pub const MIN_GAP_DIAMETERS: f64 = 2.0;
/// Smallest lateral edge, in the larger of the wall and the largest grain diameter: the
/// minimum image must not see one particle twice across a periodic face (pair reach < L/2).
pub const MIN_SIZE_XZ_DIAMETERS: f64 = 3.0;
/// Default kernel width of `[profiles]`, in mean diameters.
pub const DEFAULT_PROFILE_WIDTH: f64 = 1.0;
/// Default bins per mean diameter of `[profiles]` (a few bins per kernel width).
pub const DEFAULT_BINS_PER_DIAMETER: f64 = 2.0;
/// Default coarse-graining snapshots per sample interval: one, taken with the sample. The
/// instantaneous stress rings with the light top wall (±40 % at ~1 kHz), but the profiles are
/// reported as averages over the steady window and over the per-time output intervals — tens
/// to hundreds of samples, whose ringing averages out as well as that of ten times as many
/// snapshots taken closer together (which are correlated); a snapshot costs tens of steps.
/// `profiles.snapshots_per_sample` asks for more.
pub const DEFAULT_SNAPSHOTS_PER_SAMPLE: u64 = 1;
/// Default number of per-time profile files.
pub const DEFAULT_PROFILE_OUTPUTS: usize = 10;

/// The coarse-graining of a run: kernel (width in m), bin width, m, and per-time outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileSettings {
    pub kernel: Kernel,
    pub bin_width: f64,
    pub outputs: usize,
    pub snapshots_per_sample: u64,
}

/// The keys that belong to the wall-shear cell, as (key path, given).
fn wall_keys(cfg: &SceneConfig) -> [(&'static str, bool); 8] {
    let (c, k) = (&cfg.cell, cfg.control());
    [
        ("cell.gap", c.gap.is_some()),
        (
            "cell.wall_particle_diameter",
            c.wall_particle_diameter.is_some(),
        ),
        ("cell.wall_spacing", c.wall_spacing.is_some()),
        ("cell.backing_diameter", c.backing_diameter.is_some()),
        ("cell.size_xz", c.size_xz.is_some()),
        ("control.wall_velocity", k.wall_velocity.is_some()),
        ("control.wall_force", k.wall_force.is_some()),
        ("[gravity]", cfg.gravity.is_some()),
    ]
}

/// A periodic-shear scene must not carry wall-shear keys (they would be ignored).
pub fn refuse_wall_keys(cfg: &SceneConfig) -> Result<(), String> {
    if let Some((k, _)) = wall_keys(cfg).iter().find(|(_, given)| *given) {
        return Err(format!(
            "{k} applies only to cell.kind = \"wall-shear\" (this scene is \"periodic-shear\")"
        ));
    }
    if cfg.profiles.is_some() {
        return Err(
            "[profiles] applies only to cell.kind = \"wall-shear\" (this scene is \"periodic-shear\")"
                .into(),
        );
    }
    Ok(())
}

/// The wall-shear cell and its control: (cell, control) of `SimParams`.
pub fn resolve(
    cfg: &SceneConfig,
    p: &ParticleParams,
) -> Result<(CellParams, ControlParams), String> {
    debug_assert_eq!(cfg.cell.kind, CellKindName::WallShear);
    let (c, k) = (&cfg.cell, cfg.control());
    let not_here = [
        ("control.shear_rate", k.shear_rate.is_some(), "drive the top wall with control.wall_velocity or control.wall_force"),
        ("control.inertial_number", k.inertial_number.is_some(), "drive the top wall with control.wall_velocity or control.wall_force"),
        ("control.viscous_number", k.viscous_number.is_some(), "drive the top wall with control.wall_velocity or control.wall_force"),
        ("control.solid_fraction", k.solid_fraction.is_some(), "the gap sets the volume: give control.pressure for a normal load, or neither for a fixed gap"),
        ("control.pressure_gain", k.pressure_gain.is_some(), "the top wall moves as a rigid body under control.pressure"),
        ("cell.aspect", c.aspect.is_some(), "give cell.size_xz and cell.gap"),
    ];
    if let Some((key, _, hint)) = not_here.iter().find(|(_, given, _)| *given) {
        return Err(format!(
            "{key} does not apply to cell.kind = \"wall-shear\" ({hint})"
        ));
    }
    let d = p.diameter;
    let drive = match (k.wall_velocity, k.wall_force) {
        (Some(_), Some(_)) => {
            return Err(
                "control: give either control.wall_velocity or control.wall_force, not both"
                    .into(),
            )
        }
        (None, None) => {
            return Err("control: give one of control.wall_velocity or control.wall_force (cell.kind = \"wall-shear\")".into())
        }
        (Some(u), None) => WallDrive::Velocity(check("control.wall_velocity", u, Range::POSITIVE)?),
        (None, Some(f)) => WallDrive::Force(check("control.wall_force", f, Range::POSITIVE)?),
    };
    let load = match k.pressure {
        Some(pr) => WallLoad::Pressure(check("control.pressure", pr, Range::POSITIVE)?),
        None => WallLoad::FixedGap,
    };
    let gap_d = check(
        "cell.gap",
        c.gap
            .ok_or("cell.gap is required for cell.kind = \"wall-shear\" (in mean diameters)")?,
        Range::POSITIVE,
    )?;
    if gap_d < MIN_GAP_DIAMETERS {
        return Err(format!(
            "cell.gap = {gap_d} mean diameters is below {MIN_GAP_DIAMETERS}: too narrow to shear"
        ));
    }
    let dw = check(
        "cell.wall_particle_diameter",
        c.wall_particle_diameter
            .unwrap_or(DEFAULT_WALL_DIAMETER_RATIO * d),
        Range::POSITIVE,
    )?;
    let s = check(
        "cell.wall_spacing",
        c.wall_spacing.unwrap_or(dw),
        Range::POSITIVE,
    )?;
    if s < dw {
        return Err(format!(
            "cell.wall_spacing = {s} m is below cell.wall_particle_diameter = {dw} m (glued wall particles must not overlap)"
        ));
    }
    let size = c.size_xz.unwrap_or(DEFAULT_SIZE_XZ);
    let smallest = MIN_SIZE_XZ_DIAMETERS * dw.max(d * (1.0 + p.polydispersity)) / d;
    for (i, v) in size.iter().enumerate() {
        let v = check(&format!("cell.size_xz[{i}]"), *v, Range::POSITIVE)?;
        if v < smallest {
            return Err(format!(
                "cell.size_xz[{i}] = {v} mean diameters is below {smallest:.2} ({MIN_SIZE_XZ_DIAMETERS} wall or largest grain diameters)"
            ));
        }
    }
    let gravity = super::gravity::resolve(cfg.gravity.as_ref())?.unwrap_or([0.0; 3]);
    let gap = gap_d * d;
    let wp = WallShearParams {
        gap,
        size_xz: [size[0] * d, size[1] * d],
        wall_diameter: dw,
        wall_spacing: s,
        drive,
        load,
        gravity,
        backing_diameter: None,
    };
    let wp = WallShearParams {
        backing_diameter: holding_backing(c.backing_diameter, &wp, p)?,
        ..wp
    };
    let (nx, nz) = crate::sim::walls::lattice_counts(&wp);
    let area = nx as f64 * s * nz as f64 * 0.5 * 3f64.sqrt() * s;
    let solid = expected_solid_volume(p);
    let phi_fill = solid / (area * gap);
    let target = match load {
        WallLoad::Pressure(pr) => Target::Pressure(pr),
        WallLoad::FixedGap => {
            if phi_fill >= PHI_RANDOM_CLOSE {
                return Err(format!(
                    "particles.count = {} fills cell.gap = {gap_d} at φ = {phi_fill:.3}, above random close packing ({PHI_RANDOM_CLOSE}): raise cell.gap or lower particles.count",
                    p.count
                ));
            }
            Target::SolidFraction(phi_fill)
        }
    };
    let shear_rate = match drive {
        WallDrive::Velocity(u) => u / gap,
        WallDrive::Force(_) => 0.0,
    };
    Ok((
        CellParams {
            kind: CellKind::WallShear(wp),
            aspect: [1.0; 3],
        },
        ControlParams {
            shear_rate,
            target,
            pressure_gain: crate::sim::barostat::DEFAULT_PRESSURE_GAIN,
        },
    ))
}

/// Smallest grain diameter of the scene, m.
fn smallest_grain(p: &ParticleParams) -> f64 {
    if p.species.is_empty() {
        p.diameter * (1.0 - p.polydispersity)
    } else {
        p.species
            .iter()
            .map(|s| s.diameter * (1.0 - s.polydispersity))
            .fold(f64::INFINITY, f64::min)
    }
}

/// `cell.backing_diameter` checked: without it the wall lattice must hold every grain; with
/// it the backing lattice must (finer than the wall particles, holes below the smallest grain).
fn holding_backing(
    backing: Option<f64>,
    wp: &WallShearParams,
    p: &ParticleParams,
) -> Result<Option<f64>, String> {
    let (s, dw) = (wp.wall_spacing, wp.wall_diameter);
    let d_min = smallest_grain(p);
    let Some(db) = backing else {
        // A triangular lattice hole admits a sphere of diameter 2 (s/√3 − D/2).
        let hole = 2.0 * (s / 3f64.sqrt() - 0.5 * dw);
        if hole >= d_min {
            return Err(format!(
                "cell.wall_spacing = {s} m leaves holes in the wall lattice that grains of diameter {d_min:.3e} m fall through (hole {hole:.3e} m); lower the spacing towards the wall particle diameter, or give cell.backing_diameter"
            ));
        }
        return Ok(None);
    };
    let db = check("cell.backing_diameter", db, Range::POSITIVE)?;
    if db >= dw {
        return Err(format!(
            "cell.backing_diameter = {db} m is not below cell.wall_particle_diameter = {dw} m (the backing is the fine layer behind the wall particles)"
        ));
    }
    let hole = crate::sim::walls::backing_hole(wp, db);
    if hole >= d_min {
        return Err(format!(
            "cell.backing_diameter = {db} m leaves holes in the backing lattice that grains of diameter {d_min:.3e} m pass (hole {hole:.3e} m); lower it below about {:.3e} m",
            d_min / (2.0 / 3f64.sqrt() - 1.0)
        ));
    }
    Ok(Some(db))
}

/// `[profiles]` into the run's settings (`None` when the scene has no `[profiles]`).
pub fn profiles(cfg: &SceneConfig, d: f64) -> Result<Option<ProfileSettings>, String> {
    let Some(pc) = &cfg.profiles else {
        return Ok(None);
    };
    let width = d * check(
        "profiles.width",
        pc.width.unwrap_or(DEFAULT_PROFILE_WIDTH),
        Range::POSITIVE,
    )?;
    let bins = check(
        "profiles.bins_per_diameter",
        pc.bins_per_diameter.unwrap_or(DEFAULT_BINS_PER_DIAMETER),
        Range::POSITIVE,
    )?;
    let outputs = pc.outputs.unwrap_or(DEFAULT_PROFILE_OUTPUTS);
    if outputs == 0 {
        return Err("profiles.outputs must be at least 1".into());
    }
    Ok(Some(ProfileSettings {
        kernel: match pc.kernel {
            KernelName::Gaussian => Kernel::Gaussian { width },
            KernelName::Lucy => Kernel::Lucy { width },
        },
        bin_width: d / bins,
        outputs,
        snapshots_per_sample: match pc.snapshots_per_sample {
            Some(0) => return Err("profiles.snapshots_per_sample must be at least 1".into()),
            Some(n) => n,
            None => DEFAULT_SNAPSHOTS_PER_SAMPLE,
        },
    }))
}
