//! What a scene will be, before running it: its dimensionless numbers (I, κ, Δt/t_c),
//! the expected cost, and which physics matter in it. Used by `rheocal plan`.

use super::config::SceneConfig;
use super::plan_timestep::{StepLimit, Timestep};
use super::suspension::stokes_number;
use super::validate::Resolved;
use crate::measure::blocks::{BLOCKS_PER_DECORRELATION, MIN_BLOCKS};
use crate::sim::{ElasticModel, SimParams, Target};
use serde::Serialize;

/// Particle-steps per second assumed for the run-time estimate when no measurement is at
/// hand: the one-core target for dense linear shear (8e6) halved, which is also what
/// `rheocal run` measured for 300 linear grains at I = 0.05 on the shared 2-core build
/// machine (4.2e6 with 1 thread, 4.6e6 with 2, under load). A pilot run reports the real figure.
pub const NOMINAL_PARTICLE_STEPS_PER_S: f64 = 4.0e6;
/// Decorrelation strain assumed before any run: dense sheared grains lose the memory of their
/// stress over a strain of order 0.1 (τ_int of a few percent of a strain unit, doubled).
/// `rheocal run` measures it (`decorrelation_strain` in summary.json).
pub const DECORRELATION_STRAIN_GUESS: f64 = 0.1;
/// Strain to reach steady shear from an isotropic packing, assumed when `steady_strain = "auto"`:
/// the shear stress peaks and the dilation saturates within a strain of order 1; 2 is a margin.
pub const STEADY_STRAIN_GUESS: f64 = 2.0;
/// Inertial-number bounds of the flow regimes (GDR MiDi 2004; da Cruz et al. 2005;
/// Forterre & Pouliquen 2008): below 1e-3 quasi-static, up to ~0.1 dense inertial (μ(I)),
/// beyond ~0.5 a dilute collisional gas.
pub const I_QUASI_STATIC: f64 = 1e-3;
pub const I_DENSE_INERTIAL: f64 = 0.1;
pub const I_COLLISIONAL: f64 = 0.5;
/// Stiffness-number bounds (da Cruz et al. 2005; Roux & Chevoir 2005): κ ≳ 1e4 is the
/// rigid-grain limit where μ(I), φ(I) no longer depend on κ; below 1e3 softness shows.
pub const KAPPA_RIGID: f64 = 1e4;
pub const KAPPA_SOFT: f64 = 1e3;
/// Below this many particles the box is small enough for finite-size effects on μ and φ
/// (a few percent), and shear bands can span it.
pub const FEW_PARTICLES: usize = 500;

/// Weight α of the viscous term in the mixed number Im² = I² + α Iv (Trulsson, Andreotti &
/// Claudin 2012, PRL 109, 118305: α ≈ 2): the viscous term dominates when α Iv > I², that is
/// below the Stokes number St = I²/Iv = α. Below it a suspension is in the viscous regime
/// (μ(Iv), Boyer et al. 2011), above it grain inertia dominates (μ(I)).
pub const MIXED_NUMBER_VISCOUS_WEIGHT: f64 = 2.0;

/// A length of the scene: the key, its value as written with its unit, and in metres.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Length {
    pub key: &'static str,
    /// The value as the scene gives it (or its default), in `unit`.
    pub value: f64,
    /// "m" or "mean diameters".
    pub unit: &'static str,
    pub metres: f64,
}

/// The plan of one scene.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plan {
    /// Grains (free particles).
    pub particles: usize,
    /// Glued wall particles of a wall-shear cell (both walls, backing layers included).
    pub wall_particles: usize,
    /// Every length of the scene with its unit.
    pub lengths: Vec<Length>,
    pub model: &'static str,
    /// Imposed σyy, Pa (None at imposed volume).
    pub pressure: Option<f64>,
    pub solid_fraction: Option<f64>,
    pub shear_rate: f64,
    /// I = γ̇ d / sqrt(P/ρs) (None at imposed volume: P is measured; None for a force-driven
    /// wall: γ̇ is not imposed, see `wall_force_estimate`).
    pub inertial_number: Option<f64>,
    /// The flow a force-driven wall cell is expected to reach (`plan_walls`), an estimate.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall_force_estimate: Option<super::plan_walls::WallForceEstimate>,
    /// κ = kn/(P d); for Hertz the effective κ (see `hertz_kappa`).
    pub stiffness_number: Option<f64>,
    /// Bond number F_c/(P d²) of a cohesive scene (`scene::bond`); None when dry or at imposed φ.
    pub bond_number: Option<f64>,
    pub timestep_fraction: f64,
    /// Binary collision time (the engine's, `plan_timestep`), s.
    pub collision_time: f64,
    pub timestep: f64,
    /// What sets Δt when it is not `timestep_fraction` × t_c (lubrication, drag), or None.
    pub timestep_limit: Option<StepLimit>,
    /// Iv = η_f γ̇/P and Im = √(I² + 2 Iv) of a suspension at imposed pressure.
    pub viscous_number: Option<f64>,
    pub mixed_number: Option<f64>,
    pub strain: f64,
    pub steady_strain: f64,
    pub block_strain: f64,
    pub expected_blocks: f64,
    /// Steps of the shear phase: strain / (γ̇ Δt), γ̇ the imposed rate or, for a force-driven
    /// wall, the estimated one (NaN, null in JSON, when no steady rate is expected).
    pub shear_steps: f64,
    /// Estimated wall time of the shear phase at `NOMINAL_PARTICLE_STEPS_PER_S`, s.
    pub estimated_wall_s: f64,
    pub nominal_particle_steps_per_s: f64,
    /// One line per physical ingredient and regime.
    pub physics: Vec<String>,
    pub warnings: Vec<String>,
    /// The pair table of a mixture (`plan_pairs`); absent for one species.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pairs: Option<Vec<super::plan_pairs::PairRow>>,
}

/// Effective stiffness number of a Hertz contact: the tangent stiffness kn = 2 E* sqrt(R* δ)
/// (Hertz, Johnson 1985 eq. 4.23) at the overlap where the force P d² is carried,
/// δ/d = (3P/(2E*))^{2/3} for equal spheres (R* = d/4), divided by P d:
/// κ = (3/2)^{1/3} (E*/P)^{2/3}, with E* = E / (2(1 − ν²)). Same scaling as Agnolin &
/// Roux (2007) κ = (E/((1 − ν²)P))^{2/3}, with the prefactor that matches kn/(P d).
pub fn hertz_kappa(youngs_modulus: f64, poisson_ratio: f64, pressure: f64) -> f64 {
    let e_star = youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
    1.5f64.cbrt() * (e_star / pressure).powf(2.0 / 3.0)
}

fn regime_of_i(i: f64) -> &'static str {
    if i < I_QUASI_STATIC {
        "quasi-static (I < 1e-3): rate-independent friction, long correlations; needs long runs"
    } else if i < I_DENSE_INERTIAL {
        "dense inertial (1e-3 ≤ I < 0.1): the μ(I) regime"
    } else if i < I_COLLISIONAL {
        "dense-to-collisional (0.1 ≤ I < 0.5): μ near its plateau μ2, φ falling fast"
    } else {
        "collisional gas (I ≥ 0.5): kinetic stress dominates, outside μ(I)"
    }
}

fn regime_of_kappa(k: f64) -> &'static str {
    if k >= KAPPA_RIGID {
        "rigid-grain limit (κ ≥ 1e4): results independent of the stiffness"
    } else if k >= KAPPA_SOFT {
        "moderately stiff (1e3 ≤ κ < 1e4): φ and Z shift slightly with κ"
    } else {
        "soft grains (κ < 1e3): overlaps of > 0.1 % d, φ and Z depend on κ"
    }
}

/// The flow regime of a suspension at inertial number `i` and viscous number `iv`: viscous
/// or inertial by St = I²/Iv against `MIXED_NUMBER_VISCOUS_WEIGHT`, and how dense by the
/// mixed number Im = √(I² + 2 Iv) on the bounds of I.
fn regime_of_suspension(i: f64, iv: f64) -> String {
    let im = (i * i + MIXED_NUMBER_VISCOUS_WEIGHT * iv).sqrt();
    let st = i * i / iv;
    let density = if im < I_QUASI_STATIC {
        "quasi-static"
    } else if im < I_DENSE_INERTIAL {
        "dense"
    } else if im < I_COLLISIONAL {
        "dense-to-dilute"
    } else {
        "dilute"
    };
    if st < MIXED_NUMBER_VISCOUS_WEIGHT {
        format!("{density} viscous (St = I²/Iv = {st:.3e} < 2, Im = √(I² + 2 Iv) = {im:.3e}; Trulsson et al. 2012): the μ(Iv) regime of Boyer et al. 2011, the fluid's viscosity sets the stresses")
    } else {
        format!("{density} inertial suspension (St = I²/Iv = {st:.3e} ≥ 2, Im = √(I² + 2 Iv) = {im:.3e}; Trulsson et al. 2012): grain inertia sets the stresses, μ(I) with I ≈ Im")
    }
}

/// Glued wall particles of a wall-shear cell (`sim::walls`: a triangular lattice per wall,
/// plus its backing lattice), both walls.
fn wall_particles(p: &SimParams) -> usize {
    let crate::sim::CellKind::WallShear(wp) = &p.cell.kind else {
        return 0;
    };
    let (nx, nz) = crate::sim::walls::lattice_counts(wp);
    let backing = wp.backing_diameter.map_or(0, |db| {
        let (bx, bz, _, _) = crate::sim::walls::backing_lattice(wp, db);
        bx * bz
    });
    2 * (nx * nz + backing)
}

/// Every length of the scene, as written (mean diameters or metres) and in metres.
fn lengths(r: &Resolved) -> Vec<Length> {
    let p = &r.params;
    let d = p.particles.diameter;
    let m = |key, v: f64| Length {
        key,
        value: v,
        unit: "m",
        metres: v,
    };
    let md = |key, v: f64| Length {
        key,
        value: v / d,
        unit: "mean diameters",
        metres: v,
    };
    let mut out = vec![m("particles.diameter", d)];
    if let crate::sim::CellKind::WallShear(wp) = &p.cell.kind {
        out.push(md("cell.gap", wp.gap));
        out.push(md("cell.size_xz[0]", wp.size_xz[0]));
        out.push(md("cell.size_xz[1]", wp.size_xz[1]));
        out.push(m("cell.wall_particle_diameter", wp.wall_diameter));
        out.push(m("cell.wall_spacing", wp.wall_spacing));
        if let Some(db) = wp.backing_diameter {
            out.push(m("cell.backing_diameter", db));
        }
    }
    if let Some(pr) = &r.profiles {
        // Written as profiles.bins_per_diameter: the bin width is its inverse.
        out.push(md(
            "profiles bin width (1/profiles.bins_per_diameter)",
            pr.bin_width,
        ));
    }
    out
}

/// Bond-number bounds (laws.md §11; Rognon et al. 2008): below ~1 cohesion barely changes
/// μ(I); beyond ~10 μ rises strongly, φ drops, the flow localises and aggregates form.
pub const BOND_WEAK: f64 = 1.0;
pub const BOND_STRONG: f64 = 10.0;

fn regime_of_bond(bo: f64) -> &'static str {
    if bo < BOND_WEAK {
        "weak cohesion (Bo < 1): μ(I) and φ(I) close to the dry ones"
    } else if bo < BOND_STRONG {
        "moderate cohesion (1 ≤ Bo < 10): μ raised, φ lowered"
    } else {
        "strong cohesion (Bo ≥ 10): μ rises strongly, flow localises, aggregates form"
    }
}

/// The plan of a validated scene, with its collision time and time step (`plan_timestep`).
pub fn plan(cfg: &SceneConfig, r: &Resolved, ts: &Timestep) -> Plan {
    let p: &SimParams = &r.params;
    let timestep = ts.timestep;
    let (pressure, solid_fraction) = match p.control.target {
        Target::Pressure(x) => (Some(x), None),
        Target::SolidFraction(x) => (None, Some(x)),
    };
    let d = p.particles.diameter;
    let wall_force_estimate = match &p.cell.kind {
        crate::sim::CellKind::WallShear(wp) => {
            super::plan_walls::estimate(wp, d, p.particles.density)
        }
        crate::sim::CellKind::PeriodicShear | crate::sim::CellKind::Bed(_) => None,
    };
    let force_driven = matches!(
        &p.cell.kind,
        crate::sim::CellKind::WallShear(wp) if matches!(wp.drive, crate::sim::WallDrive::Force(_))
    );
    let inertial_number = pressure
        .filter(|_| !force_driven)
        .map(|pr| p.control.shear_rate * d / (pr / p.particles.density).sqrt());
    // The shear rate the step count is planned at: the imposed one, or the estimate of a
    // force-driven wall (none below μs or above μ2: the count is then not known).
    let planned_rate = if force_driven {
        wall_force_estimate
            .as_ref()
            .and_then(|e| e.shear_rate)
            .filter(|g| *g > 0.0)
            .unwrap_or(f64::NAN)
    } else {
        p.control.shear_rate
    };
    let stiffness_number = pressure.map(|pr| match p.contact.model {
        ElasticModel::Linear { kn, .. } => kn / (pr * d),
        ElasticModel::HertzMindlin {
            youngs_modulus,
            poisson_ratio,
        } => hertz_kappa(youngs_modulus, poisson_ratio, pr),
    });
    let steady = p
        .run
        .steady_strain
        .unwrap_or(STEADY_STRAIN_GUESS.min(0.5 * p.run.strain));
    let block_strain = BLOCKS_PER_DECORRELATION * DECORRELATION_STRAIN_GUESS;
    let expected_blocks = (p.run.strain - steady) / block_strain;
    let shear_steps = p.run.strain / (planned_rate * timestep);
    let medium = match &r.fluid {
        None => format!(
            "dry grains: no interstitial fluid (no drag, lubrication or pore pressure){}",
            if p.contact.cohesion.is_some() {
                ""
            } else {
                ", no cohesion"
            }
        ),
        Some(f) => {
            let st = stokes_number(p.particles.density, p.control.shear_rate, d, f.viscosity);
            let iv = pressure.map(|pr| f.viscosity * p.control.shear_rate / pr);
            format!(
                "interstitial fluid: η_f = {:e} Pa s, ρ_f = {:e} kg/m³; Stokes number St = ρs γ̇ d²/η_f = I²/Iv = {st:.3e} ({}){}; {}",
                f.viscosity,
                f.density,
                if st < MIXED_NUMBER_VISCOUS_WEIGHT { "viscous regime, St < 2" } else { "grain inertia dominates, St ≥ 2" },
                iv.map(|x| format!(", Iv = η_f γ̇/P = {x:.3e}")).unwrap_or_default(),
                match (cfg.lubrication.is_some(), cfg.pfv.is_some()) {
                    (true, true) => "lubrication forces and the pore pressure (PFV) on",
                    (true, false) => "lubrication forces on",
                    (false, true) => "the pore pressure (PFV) on the grains, no lubrication",
                    (false, false) => "no fluid force on the grains (no [lubrication])",
                }
            )
        }
    };
    let bond_number = pressure.and_then(|pr| super::bond::bond_number(p, pr));
    let mut physics = vec![medium];
    if let (Some(pfv), crate::sim::CellKind::WallShear(wp)) = (
        p.suspension.as_ref().and_then(|s| s.pfv.as_ref()),
        &p.cell.kind,
    ) {
        physics.push(super::pfv_plan::moving_pfv_physics(
            pfv.viscosity,
            planned_rate,
            pressure,
            wp.gap,
            d,
        ));
    }
    match (&p.contact.cohesion, bond_number) {
        (None, _) => {}
        (Some(_), Some(bo)) => physics.push(format!(
            "cohesive grains, Bond number F_c/(P d²) = {bo:.3e}: {}",
            regime_of_bond(bo)
        )),
        (Some(_), None) => physics.push(
            "cohesive grains: the Bond number F_c/(P d²) follows from the measured P at this imposed φ".to_string(),
        ),
    }
    physics.push(format!(
        "contact: {} elasticity, restitution {}, sliding friction {}{}",
        cfg.contact.model.as_str(),
        p.contact.restitution,
        p.contact.friction,
        if p.contact.rolling_friction > 0.0 {
            format!(", rolling friction {}", p.contact.rolling_friction)
        } else {
            ", no rolling resistance".into()
        }
    ));
    if p.contact.species.is_some() {
        physics.push(
            "mixture of materials: friction and stiffness per pair of species (the pair table; unlike species mix by geometric mean, springs in series / E*, G*)".into(),
        );
    }
    let viscous_number = match (&r.fluid, pressure) {
        (Some(f), Some(pr)) if !force_driven => Some(f.viscosity * p.control.shear_rate / pr),
        _ => None,
    };
    let mixed_number = inertial_number
        .zip(viscous_number)
        .map(|(i, iv)| (i * i + MIXED_NUMBER_VISCOUS_WEIGHT * iv).sqrt());
    match (inertial_number, &wall_force_estimate) {
        (Some(i), _) => physics.push(format!(
            "flow regime: {}",
            match viscous_number {
                Some(iv) => regime_of_suspension(i, iv),
                None => regime_of_i(i).to_string(),
            }
        )),
        (None, Some(e)) => physics.push(match e.inertial_number {
            Some(i) if i > 0.0 => format!(
                "flow regime (estimate, τ/P = {:.3} → I ≈ {i:.2e}): {}",
                e.stress_ratio,
                regime_of_i(i)
            ),
            Some(_) => format!(
                "flow regime (estimate): τ/P = {:.3} is below μs ≈ {}: the cell creeps or stops (quasi-static); raise control.wall_force to flow",
                e.stress_ratio,
                super::plan_walls::ESTIMATE_MU_I[0]
            ),
            None => format!(
                "flow regime (estimate): τ/P = {:.3} is at or above μ2 ≈ {}: no steady μ(I) flow, the top wall keeps accelerating",
                e.stress_ratio,
                super::plan_walls::ESTIMATE_MU_I[1]
            ),
        }),
        (None, None) if force_driven => physics.push(
            "flow regime: set by the measured normal stress at this fixed gap (the wall force imposes τ, I follows)".into(),
        ),
        (None, None) => physics.push(
            "flow regime: set by the measured P at this imposed φ (I follows from it)".into(),
        ),
    }
    match stiffness_number {
        Some(k) => physics.push(format!("stiffness: {}", regime_of_kappa(k))),
        None => physics
            .push("stiffness: κ = kn/(P d) follows from the measured P at this imposed φ".into()),
    }
    if let Some(l) = &ts.limit {
        physics.push(format!(
            "time step: Δt = {timestep:.4e} s is set by {}, {:.3}× shorter than run.timestep_fraction × t_c = {:.4e} s",
            l.by, l.factor, l.contact_timestep
        ));
    }
    let mut warnings = r.warnings.clone();
    if p.particles.count < FEW_PARTICLES {
        warnings.push(format!(
            "{} particles: expect finite-size effects of a few % on μ and φ (use ≥ {FEW_PARTICLES} for production)",
            p.particles.count
        ));
    }
    if expected_blocks < MIN_BLOCKS as f64 {
        warnings.push(format!(
            "the steady window (strain {:.2}) holds about {:.1} blocks of {block_strain} strain; at least {MIN_BLOCKS} are needed for error bars: raise run.strain",
            p.run.strain - steady,
            expected_blocks
        ));
    }
    if p.contact.friction == 0.0 {
        physics.push(
            "frictionless grains: μ(I) is low (μs ≈ 0.1) and φ near random close packing".into(),
        );
    }
    let wall_particles = wall_particles(p);
    Plan {
        particles: p.particles.count,
        wall_particles,
        lengths: lengths(r),
        model: cfg.contact.model.as_str(),
        pressure,
        solid_fraction,
        shear_rate: p.control.shear_rate,
        inertial_number,
        wall_force_estimate,
        stiffness_number,
        bond_number,
        timestep_fraction: p.run.timestep_fraction,
        collision_time: ts.collision_time,
        timestep,
        timestep_limit: ts.limit.clone(),
        viscous_number,
        mixed_number,
        strain: p.run.strain,
        steady_strain: steady,
        block_strain,
        expected_blocks,
        shear_steps,
        // The engine steps the wall particles too.
        estimated_wall_s: (p.particles.count + wall_particles) as f64 * shear_steps
            / NOMINAL_PARTICLE_STEPS_PER_S,
        nominal_particle_steps_per_s: NOMINAL_PARTICLE_STEPS_PER_S,
        physics,
        warnings,
        pairs: super::plan_pairs::pair_table(
            p,
            matches!(p.cell.kind, crate::sim::CellKind::WallShear(_)),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_kappa_matches_its_definition_as_kn_over_pd() {
        // E = 5e7 Pa, ν = 0.24, P = 1000 Pa, d = 1 mm: E* = 5e7/(2·0.9424) = 2.652801e7 Pa.
        let (e, nu, p, d) = (5e7, 0.24, 1000.0, 1e-3);
        let e_star = e / (2.0 * (1.0 - nu * nu));
        // overlap carrying F = P d²: F = (4/3) E* sqrt(d/4) δ^{3/2}
        let delta = (p * d * d / (4.0 / 3.0 * e_star * (d / 4.0f64).sqrt())).powf(2.0 / 3.0);
        let kn = 2.0 * e_star * (d / 4.0 * delta).sqrt();
        let k = hertz_kappa(e, nu, p);
        assert!(
            (k / (kn / (p * d)) - 1.0).abs() < 1e-12,
            "{k} vs {}",
            kn / (p * d)
        );
        // (3/2)^{1/3} (2.652801e4)^{2/3} ≈ 1.1447 · 889.5 ≈ 1018
        assert!((k - 1018.3).abs() < 1.0, "{k}");
    }
}
