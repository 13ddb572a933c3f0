//! `SceneConfig` (the file as written) → `SimParams` (plain, final numbers): range checks,
//! defaults, the either/or keys resolved (`inertial_number` → `shear_rate`,
//! `stiffness_ratio` → `kn`), and physically inconsistent scenes refused before any step.

use super::checks::POISSON_RANGE;
use super::checks::{check, Range};
use super::config::{CellKindName, ContactModelName, SceneConfig, SteadyStrain};
pub use super::packing::{expected_solid_volume, mean_cube_factor, PHI_RANDOM_CLOSE};
use super::suspension::{self, FluidParams};
use super::wall_shear::{self, ProfileSettings};
use crate::measure::FrictionDefinition;
use crate::sim::{
    CellKind, CellParams, ContactParams, ControlParams, ElasticModel, NormalLubricationScheme,
    ParticleParams, RunParams, SimParams, SuspensionParams, Target,
};
use std::path::Path;

/// Largest Δt / t_c accepted: the engine's limit (`sim::simulation`), checked here too so a
/// scene is refused with its key path before anything is built.
pub const MAX_TIMESTEP_FRACTION: f64 = crate::sim::validate::MAX_TIMESTEP_FRACTION;
/// Above this Δt / t_c a warning: the restitution and the overlaps are resolved only coarsely.
pub const WARN_TIMESTEP_FRACTION: f64 = 0.1;
/// Default Δt / t_c (the example; restitution resolved to well under 1 %).
pub const DEFAULT_TIMESTEP_FRACTION: f64 = 0.05;
/// Default kt/kn of the linear model (the example value).
pub const DEFAULT_TANGENTIAL_RATIO: f64 = 0.5;
/// Default γt/γn of the linear model (the example value).
pub const DEFAULT_TANGENTIAL_DAMPING_RATIO: f64 = 0.5;
/// Default gain of the cell-height (σyy) controller, dimensionless: the engine's own
/// default (see `sim::barostat` for the control law and how the value was chosen).
pub use crate::sim::barostat::DEFAULT_PRESSURE_GAIN;
/// Default strain between two samples: 100 samples per unit strain, so that a decorrelation
/// strain of ~0.1 (dense flow) still spans ~10 samples.
pub const DEFAULT_SAMPLE_STRAIN: f64 = 0.01;
/// Fewest samples a run must record for steady-state detection and block averages.
pub const MIN_SAMPLES: f64 = 50.0;
/// Checkpoints per run when `run.checkpoint_strain` is not given.
pub const DEFAULT_CHECKPOINTS_PER_RUN: f64 = 10.0;
/// Smallest cell edge, in largest diameters: a periodic image closer than that would touch
/// the same particle twice (minimum-image convention).
pub const MIN_CELL_DIAMETERS: f64 = 2.0;
/// No sphere packing is denser than FCC, π/(3√2) ≈ 0.7405: an imposed φ must stay below it.
pub const PHI_FCC: f64 = 0.740_480_489_693_061;
/// Most particles a scene may ask for: the state of 1e8 spheres alone takes ~20 GB; beyond,
/// the run would die of memory exhaustion instead of a clear message.
pub const MAX_PARTICLES: usize = 100_000_000;
/// Above this inertial number the flow is a dilute granular gas, outside μ(I): warn.
pub const WARN_INERTIAL_NUMBER: f64 = 0.5;

/// A validated scene: the engine's parameters plus what the scene adds around them.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    pub params: SimParams,
    /// Strain between checkpoints (issue 8).
    pub checkpoint_strain: f64,
    /// Strain between particle snapshots (`output.snapshot_strain`); `None`: no snapshots.
    pub snapshot_strain: Option<f64>,
    /// The stress ratio reported as `mu`.
    pub friction: FrictionDefinition,
    /// κ = kn/(P d) when the scene gave it.
    pub stiffness_ratio: Option<f64>,
    /// The inertial number when the scene imposed one (γ̇ was derived from it).
    pub inertial_number: Option<f64>,
    /// The viscous number Iv = η_f γ̇/P when the scene imposed one (γ̇ was derived from it).
    pub viscous_number: Option<f64>,
    /// The interstitial fluid, when the scene has `[fluid]`.
    pub fluid: Option<FluidParams>,
    /// Coarse-grained profiles to write (wall-shear scenes with `[profiles]`).
    pub profiles: Option<ProfileSettings>,
    /// Legal but doubtful choices, one line each (printed on stderr by the CLI).
    pub warnings: Vec<String>,
}

/// Edge lengths of the cell holding `p` at solid fraction `phi` with edge ratios `aspect`.
pub fn cell_edges(p: &ParticleParams, phi: f64, aspect: [f64; 3]) -> [f64; 3] {
    let solid = expected_solid_volume(p);
    let scale = (solid / phi / (aspect[0] * aspect[1] * aspect[2])).cbrt();
    aspect.map(|a| a * scale)
}

/// A value derived from `key` must stay a finite positive number (no overflow, no underflow to 0).
fn finite_result(key: &str, what: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!(
            "{key} gives {what} = {v}, not a finite positive number"
        ))
    }
}

/// Which of two mutually exclusive keys a scene gave.
enum OneOf {
    First(f64),
    Second(f64),
}

/// Exactly one of two keys must be present; the message names both.
fn one_of(a: (&str, Option<f64>), b: (&str, Option<f64>)) -> Result<OneOf, String> {
    match (a.1, b.1) {
        (Some(_), Some(_)) => Err(format!("give either {} or {}, not both", a.0, b.0)),
        (None, None) => Err(format!("give one of {} or {}", a.0, b.0)),
        (Some(x), None) => Ok(OneOf::First(x)),
        (None, Some(y)) => Ok(OneOf::Second(y)),
    }
}

pub(super) fn particles(cfg: &SceneConfig) -> Result<ParticleParams, String> {
    let p = &cfg.particles;
    if p.count == 0 || p.count > MAX_PARTICLES {
        return Err(format!(
            "particles.count must be in [1, {MAX_PARTICLES}], got {}",
            p.count
        ));
    }
    Ok(ParticleParams {
        count: p.count,
        diameter: check("particles.diameter", p.diameter, Range::POSITIVE)?,
        polydispersity: check(
            "particles.polydispersity",
            p.polydispersity,
            Range::closed_open(0.0, 1.0),
        )?,
        density: check("particles.density", p.density, Range::POSITIVE)?,
        species: Vec::new(),
    })
}

pub(super) fn contact(
    cfg: &SceneConfig,
    pressure: Option<f64>,
    d: f64,
) -> Result<(ContactParams, Option<f64>), String> {
    let c = &cfg.contact;
    let linear_keys = [
        ("normal_stiffness", c.normal_stiffness),
        ("stiffness_ratio", c.stiffness_ratio),
        ("tangential_ratio", c.tangential_ratio),
        ("tangential_damping_ratio", c.tangential_damping_ratio),
    ];
    let hertz_keys = [
        ("youngs_modulus", c.youngs_modulus),
        ("poisson_ratio", c.poisson_ratio),
    ];
    let (foreign, own_model, other_model) = match c.model {
        ContactModelName::Linear => (&hertz_keys[..], "linear", "hertz-mindlin"),
        ContactModelName::HertzMindlin => (&linear_keys[..], "hertz-mindlin", "linear"),
    };
    if let Some((k, _)) = foreign.iter().find(|(_, v)| v.is_some()) {
        return Err(format!(
            "contact.{k} belongs to model = \"{other_model}\", but contact.model = \"{own_model}\""
        ));
    }
    let mut kappa = None;
    let model = match c.model {
        ContactModelName::Linear => {
            let given = one_of(
                ("contact.normal_stiffness", c.normal_stiffness),
                ("contact.stiffness_ratio", c.stiffness_ratio),
            )
            .map_err(|e| format!("contact: {e} (model = \"linear\")"))?;
            let kn = match given {
                OneOf::First(kn) => check("contact.normal_stiffness", kn, Range::POSITIVE)?,
                OneOf::Second(k) => {
                    let k = check("contact.stiffness_ratio", k, Range::POSITIVE)?;
                    let p = pressure.ok_or(
                        "contact.stiffness_ratio (κ = kn/(P d)) needs control.pressure; at imposed solid_fraction give contact.normal_stiffness",
                    )?;
                    kappa = Some(k);
                    finite_result("contact.stiffness_ratio", "kn = κ P d", k * p * d)?
                }
            };
            ElasticModel::Linear {
                kn,
                tangential_ratio: check(
                    "contact.tangential_ratio",
                    c.tangential_ratio.unwrap_or(DEFAULT_TANGENTIAL_RATIO),
                    Range::open_closed(0.0, 1.0),
                )?,
                tangential_damping_ratio: check(
                    "contact.tangential_damping_ratio",
                    c.tangential_damping_ratio
                        .unwrap_or(DEFAULT_TANGENTIAL_DAMPING_RATIO),
                    Range::closed(0.0, 1.0),
                )?,
            }
        }
        ContactModelName::HertzMindlin => ElasticModel::HertzMindlin {
            youngs_modulus: check(
                "contact.youngs_modulus",
                c.youngs_modulus
                    .ok_or("contact.youngs_modulus is required for model = \"hertz-mindlin\"")?,
                Range::POSITIVE,
            )?,
            poisson_ratio: check(
                "contact.poisson_ratio",
                c.poisson_ratio
                    .ok_or("contact.poisson_ratio is required for model = \"hertz-mindlin\"")?,
                POISSON_RANGE,
            )?,
        },
    };
    Ok((
        ContactParams {
            restitution: check(
                "contact.restitution",
                c.restitution,
                Range::open_closed(0.0, 1.0),
            )?,
            friction: check("contact.friction", c.friction, Range::NON_NEGATIVE)?,
            rolling_friction: check(
                "contact.rolling_friction",
                c.rolling_friction,
                Range::NON_NEGATIVE,
            )?,
            cohesion: cfg
                .cohesion
                .as_ref()
                .map(|co| super::cohesion::resolve(co, &model))
                .transpose()?,
            model,
            species: None,
        },
        kappa,
    ))
}

fn control(
    cfg: &SceneConfig,
    p: &ParticleParams,
    fluid: Option<&FluidParams>,
    warnings: &mut Vec<String>,
) -> Result<(ControlParams, Option<f64>), String> {
    let c = cfg.control();
    if c.viscous_number.is_some() && (c.shear_rate.is_some() || c.inertial_number.is_some()) {
        return Err("control: give one of control.shear_rate, control.inertial_number or control.viscous_number, not several".into());
    }
    let target = one_of(
        ("control.pressure", c.pressure),
        ("control.solid_fraction", c.solid_fraction),
    )
    .map_err(|e| format!("control: {e}"))?;
    // Err(Iv): the rate comes from control.viscous_number (checked exclusive above).
    let rate = match c.viscous_number {
        Some(iv) => Err(iv),
        None => Ok(one_of(
            ("control.shear_rate", c.shear_rate),
            ("control.inertial_number", c.inertial_number),
        )
        .map_err(|e| format!("control: {e}"))?),
    };
    let target = match target {
        OneOf::First(pr) => Target::Pressure(check("control.pressure", pr, Range::POSITIVE)?),
        OneOf::Second(phi) => {
            let phi = check("control.solid_fraction", phi, Range::open(0.0, PHI_FCC))?;
            if phi > PHI_RANDOM_CLOSE {
                warnings.push(format!(
                    "control.solid_fraction = {phi} is above random close packing (≈ {PHI_RANDOM_CLOSE}): the packing will be strongly overlapped and the stress set by the stiffness"
                ));
            }
            if c.pressure_gain.is_some() {
                return Err("control.pressure_gain applies only with control.pressure (the volume is fixed)".into());
            }
            Target::SolidFraction(phi)
        }
    };
    let mut inertial = None;
    let shear_rate = match rate {
        Err(iv) => suspension::shear_rate_from_viscous_number(iv, target, fluid)?,
        Ok(OneOf::First(g)) => check("control.shear_rate", g, Range::POSITIVE)?,
        Ok(OneOf::Second(i)) => {
            let i = check("control.inertial_number", i, Range::POSITIVE)?;
            let Target::Pressure(pr) = target else {
                return Err("control.inertial_number needs control.pressure (I = γ̇ d / sqrt(P/ρs)); at imposed solid_fraction give control.shear_rate".into());
            };
            if i > WARN_INERTIAL_NUMBER {
                warnings.push(format!(
                    "control.inertial_number = {i} is above {WARN_INERTIAL_NUMBER}: a dilute, collisional flow, outside the dense μ(I) regime"
                ));
            }
            inertial = Some(i);
            // I = γ̇ d / sqrt(P/ρs)  (DESIGN.md conventions) solved for γ̇
            finite_result(
                "control.inertial_number",
                "γ̇ = I sqrt(P/ρs)/d",
                i * (pr / p.density).sqrt() / p.diameter,
            )?
        }
    };
    let pressure_gain = check(
        "control.pressure_gain",
        c.pressure_gain.unwrap_or(DEFAULT_PRESSURE_GAIN),
        Range::POSITIVE,
    )?;
    Ok((
        ControlParams {
            shear_rate,
            target,
            pressure_gain,
        },
        inertial,
    ))
}

fn cell(cfg: &SceneConfig, p: &ParticleParams, target: Target) -> Result<CellParams, String> {
    let aspect = cfg.cell.aspect.unwrap_or([1.0; 3]);
    for (i, a) in aspect.iter().enumerate() {
        check(&format!("cell.aspect[{i}]"), *a, Range::POSITIVE)?;
    }
    let phi = match target {
        Target::SolidFraction(phi) => phi,
        Target::Pressure(_) => PHI_RANDOM_CLOSE,
    };
    let edges = cell_edges(p, phi, aspect);
    if edges.iter().any(|e| !e.is_finite() || *e <= 0.0) {
        return Err(format!(
            "cell: the cell size is not a finite number (particles.diameter = {} m, particles.count = {}, cell.aspect = {aspect:?})",
            p.diameter, p.count
        ));
    }
    let smallest = edges.iter().copied().fold(f64::INFINITY, f64::min);
    let d_max = p.diameter * (1.0 + p.polydispersity);
    if smallest < MIN_CELL_DIAMETERS * d_max {
        return Err(format!(
            "cell: the smallest edge would be {:.2} largest diameters (< {MIN_CELL_DIAMETERS}) with particles.count = {} at φ = {phi}; raise particles.count or make cell.aspect less elongated",
            smallest / d_max,
            p.count
        ));
    }
    Ok(CellParams {
        kind: CellKind::PeriodicShear,
        aspect,
    })
}

/// `run.timestep_fraction` (default `DEFAULT_TIMESTEP_FRACTION`), a warning above
/// `WARN_TIMESTEP_FRACTION`.
pub(super) fn timestep_fraction(
    r: &super::config::RunConfig,
    warnings: &mut Vec<String>,
) -> Result<f64, String> {
    let dt = r.timestep_fraction.unwrap_or(DEFAULT_TIMESTEP_FRACTION);
    let dt = check("run.timestep_fraction", dt, Range::open_closed(0.0, MAX_TIMESTEP_FRACTION))
        .map_err(|e| format!("{e} (explicit integration does not resolve a collision beyond {MAX_TIMESTEP_FRACTION} t_c)"))?;
    if dt > WARN_TIMESTEP_FRACTION {
        warnings.push(format!(
            "run.timestep_fraction = {dt} is above {WARN_TIMESTEP_FRACTION}: collisions are resolved coarsely (restitution and overlaps off by a few %)"
        ));
    }
    Ok(dt)
}

fn run(
    cfg: &SceneConfig,
    base_dir: &Path,
    warnings: &mut Vec<String>,
) -> Result<(RunParams, f64), String> {
    let r = &cfg.run;
    let strain = check(
        "run.strain",
        r.strain
            .ok_or("run.strain is required (the total shear strain)")?,
        Range::POSITIVE,
    )?;
    let steady_strain = match r.steady_strain {
        SteadyStrain::Auto => None,
        SteadyStrain::At(s) => Some(check(
            "run.steady_strain",
            s,
            Range::closed_open(0.0, strain),
        )?),
    };
    let dt = timestep_fraction(r, warnings)?;
    let sample_strain = check(
        "run.sample_strain",
        r.sample_strain.unwrap_or(DEFAULT_SAMPLE_STRAIN),
        Range::POSITIVE,
    )?;
    if strain / sample_strain < MIN_SAMPLES {
        return Err(format!(
            "run.sample_strain = {sample_strain} gives only {:.0} samples over run.strain = {strain}; need at least {MIN_SAMPLES}",
            strain / sample_strain
        ));
    }
    let checkpoint_strain = check(
        "run.checkpoint_strain",
        r.checkpoint_strain
            .unwrap_or(strain / DEFAULT_CHECKPOINTS_PER_RUN),
        Range::POSITIVE,
    )?;
    let resolve = |p: &Option<String>| p.as_ref().map(|s| base_dir.join(s));
    let load_packing = resolve(&r.load_packing);
    if let Some(path) = &load_packing {
        if !path.is_file() {
            return Err(format!("run.load_packing: no such file {}", path.display()));
        }
    }
    Ok((
        RunParams {
            strain,
            steady_strain,
            timestep_fraction: dt,
            seed: r.seed.unwrap_or(1),
            threads: r.threads.unwrap_or(0),
            sample_strain,
            load_packing,
            save_packing: resolve(&r.save_packing),
        },
        checkpoint_strain,
    ))
}

/// `output.snapshot_strain`: positive, and no finer than the samples (snapshots are taken
/// at samples, see `snapshot::series`).
fn snapshot_strain(cfg: &SceneConfig, run: &RunParams) -> Result<Option<f64>, String> {
    let Some(s) = cfg.output.as_ref().and_then(|o| o.snapshot_strain) else {
        return Ok(None);
    };
    let s = check("output.snapshot_strain", s, Range::POSITIVE)?;
    if s < run.sample_strain {
        return Err(format!(
            "output.snapshot_strain = {s} is below run.sample_strain = {}: snapshots are taken at samples",
            run.sample_strain
        ));
    }
    Ok(Some(s))
}

/// Validate a parsed scene; relative paths are taken from `base_dir` (the scene's folder).
pub fn validate(cfg: &SceneConfig, base_dir: &Path) -> Result<Resolved, String> {
    let mut warnings = Vec::new();
    if let Some(p) = &cfg.pfv {
        super::pfv::check_pfv(p)?;
    }
    // A bed is validated by `bed::validate` (the caller dispatches on the cell kind).
    if cfg.control.is_none() {
        return Err("missing section [control]".into());
    }
    super::cell_keys::refuse_bed_keys(cfg)?;
    let mut particles = particles(cfg)?;
    let (species, cohesive_pairs) = super::species::resolve(
        cfg.species.as_deref(),
        cfg.mixture.as_ref(),
        cfg.pair.as_deref(),
        particles.count,
        cfg.cohesion.is_some(),
    )?;
    particles.species = species;
    let fluid = suspension::fluid(cfg.fluid.as_ref())?;
    let lubrication = suspension::lubrication(cfg.lubrication.as_ref(), fluid.as_ref())?;
    let walled = cfg.cell.kind == CellKindName::WallShear;
    if walled && lubrication.is_some() {
        // The lubrication stage has been validated in the Lees–Edwards cell only: the wall
        // particles' imposed motion and the wall stress do not see the lubrication forces.
        return Err(
            "lubrication: runs only in cell.kind = \"periodic-shear\" (not yet with walls)".into(),
        );
    }
    let (cell, control, inertial_number) = if walled {
        let (cell, control) = wall_shear::resolve(cfg, &particles)?;
        (cell, control, None)
    } else {
        wall_shear::refuse_wall_keys(cfg)?;
        let (control, inertial) = control(cfg, &particles, fluid.as_ref(), &mut warnings)?;
        (cell(cfg, &particles, control.target)?, control, inertial)
    };
    let pressure = match control.target {
        Target::Pressure(p) => Some(p),
        Target::SolidFraction(_) => None,
    };
    let (mut contact, stiffness_ratio) = contact(cfg, pressure, particles.diameter)?;
    if let (Some(c), Some(pairs)) = (contact.cohesion.as_mut(), cohesive_pairs) {
        c.pairs = Some(pairs);
    }
    contact.species =
        super::materials::resolve(cfg.species.as_deref(), cfg.pair.as_deref(), &contact)?;
    let own_density = particles.species.iter().any(|s| s.density.is_some());
    let drag = suspension::drag(fluid.as_ref())?;
    if walled && drag.is_some() {
        // The drag acts relative to the imposed affine flow of the Lees–Edwards cell.
        return Err(
            "fluid.drag: runs only in cell.kind = \"periodic-shear\" (the drag is relative to the imposed affine flow)".into(),
        );
    }
    let periodic = cfg.cell.kind == CellKindName::PeriodicShear;
    let pfv = super::pfv::moving_pfv(
        cfg.pfv.as_ref(),
        walled,
        periodic,
        fluid.as_ref(),
        &particles,
    )?;
    let fluid_forces = match (lubrication.is_some(), drag.is_some(), pfv.is_some()) {
        (true, _, _) => Some("lubrication"),
        (false, true, _) => Some("fluid.drag"),
        (false, false, true) => Some("pfv"),
        (false, false, false) => None,
    };
    if let Some(what) = fluid_forces.filter(|_| contact.species.is_some() || own_density) {
        // The fluid couplings and their time-step bounds take one material and one density.
        return Err(format!("{what}: runs with one grain material only (no species.density, species.friction, species stiffness or pair.friction)"));
    }
    let profiles = wall_shear::profiles(cfg, particles.diameter)?;
    let (run, checkpoint_strain) = run(cfg, base_dir, &mut warnings)?;
    let snapshot_strain = snapshot_strain(cfg, &run)?;
    let suspension = match fluid.as_ref() {
        Some(f) if fluid_forces.is_some() => Some(SuspensionParams {
            fluid_density: f.density,
            lubrication,
            normal_scheme: match cfg.lubrication.as_ref().map(|l| l.update) {
                Some(crate::scene::config::LubricationUpdateName::Explicit) => {
                    NormalLubricationScheme::Explicit
                }
                _ => NormalLubricationScheme::Maxwell,
            },
            drag,
            pfv,
        }),
        _ => None,
    };
    if fluid.is_some() && suspension.is_none() {
        warnings.push("fluid: no fluid force acts on the grains (no [lubrication], no fluid.drag); the fluid only sets γ̇ through control.viscous_number".into());
    }
    Ok(Resolved {
        params: SimParams {
            particles,
            contact,
            cell,
            control,
            run,
            suspension,
        },
        checkpoint_strain,
        snapshot_strain,
        friction: cfg.measure.friction,
        stiffness_ratio,
        inertial_number,
        viscous_number: cfg.control().viscous_number,
        fluid,
        profiles,
        warnings,
    })
}
