//! Plain, validated simulation parameters: what the scene parser (`crate::scene`) produces
//! and the engine consumes. No strings to interpret, no optional sections to resolve: every
//! value here is final and in SI units. The hot loop derives its constants from these once.

use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Everything one DEM run needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimParams {
    pub particles: ParticleParams,
    pub contact: ContactParams,
    pub cell: CellParams,
    pub control: ControlParams,
    pub run: RunParams,
    /// A viscous interstitial fluid: lubrication between near neighbours (issue 6) and/or the
    /// one-body drag; `None` for dry grains (no fluid code runs, and the scene hash is
    /// unchanged).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suspension: Option<SuspensionParams>,
}

/// How the normal lubrication force is advanced over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum NormalLubricationScheme {
    /// The Maxwell visco-elastic element of seed 000 (eqs. 10–11), exact update
    /// (`contact::maxwell`): stable at the contact time step whatever the gap.
    #[default]
    Maxwell,
    /// The plain explicit dashpot F = ν(h)·vn: kept only to show (tests, benchmarks) where it
    /// fails, Δt > 2 m*/ν(εa).
    Explicit,
}

/// A viscous suspension: the fluid, the lubrication between near neighbours and the
/// one-body drag, each a coupling of its own (`fluid_couplings`); at least one acts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SuspensionParams {
    /// Fluid density ρ_f, kg/m³ (reported; no buoyancy acts in a periodic cell).
    pub fluid_density: f64,
    /// The lubrication units (viscosity, tangential law, torques, roughness, cut-off);
    /// `None` without `[lubrication]` (serialised as before when present, so scene hashes
    /// of lubricated scenes are unchanged).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lubrication: Option<crate::sim::contact::lubrication::Lubrication>,
    #[serde(default)]
    pub normal_scheme: NormalLubricationScheme,
    /// One-body Stokes drag and torque relative to the affine flow (`fluid.drag = "stokes"`,
    /// `sim::stokes_drag`); `None` (the default) runs no drag code.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag: Option<crate::sim::fluid::stokes_drag::StokesDrag>,
    /// The PFV pore-pressure coupling (`[pfv]`, `fluid::pfv::coupling`); `None` runs no PFV
    /// code.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pfv: Option<PfvParams>,
}

/// The PFV coupling of a wall cell (`fluid::pfv::coupling`): the pore network of the grains
/// and wall particles in the box between the cell's x and z faces (no-flux) and below and
/// above the particles (no-flux bottom, drained top at p = 0); in the periodic cell
/// (`fluid::pfv::periodic_coupling`) the network of the grains and their images, drained
/// through one pinned pore.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PfvParams {
    /// Fluid viscosity η, Pa·s.
    pub viscosity: f64,
    /// K_f, Pa: the storage term V_f/K_f dp/dt (backward Euler); `None`: incompressible.
    pub fluid_bulk_modulus: Option<f64>,
    /// Remesh when |ΔV_fluid|/V_box since the last mesh passes this.
    pub remesh_volumetric_strain: f64,
    /// Remesh when a particle has moved this far since the last mesh, m.
    pub remesh_displacement: f64,
    /// The periodic cell is sealed (undrained): no exchange with the surroundings, the mean
    /// pore pressure follows the fluid's compression (needs `fluid_bulk_modulus`).
    pub sealed: bool,
}

/// The grains: one species, or a mixture of `species`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParticleParams {
    pub count: usize,
    /// Mean diameter d, m.
    pub diameter: f64,
    /// Diameters uniform in d·(1 ± polydispersity); 0 = monodisperse.
    pub polydispersity: f64,
    /// Intrinsic grain density ρs, kg/m³.
    pub density: f64,
    /// Species of a mixture (index = `World::species`); empty for one species of the sizes
    /// above. With species, `count` is their total and `diameter` the reference diameter d.
    #[serde(default)]
    pub species: Vec<SpeciesParams>,
}

/// One species of a mixture.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeciesParams {
    pub name: String,
    /// Mean diameter, m; diameters uniform in diameter·(1 ± polydispersity).
    pub diameter: f64,
    pub polydispersity: f64,
    /// Number of particles of this species.
    pub count: usize,
    /// Grain density of this species, kg/m³; `None` = `particles.density`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
}

/// The normal/tangential elastic model of a contact.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ElasticModel {
    /// Linear spring–dashpot: kn (N/m), kt = tangential_ratio·kn,
    /// γt = tangential_damping_ratio·γn with γn set from the restitution exactly.
    Linear {
        kn: f64,
        tangential_ratio: f64,
        tangential_damping_ratio: f64,
    },
    /// Hertz–Mindlin with Tsuji damping from the restitution; kt from G*.
    HertzMindlin {
        youngs_modulus: f64,
        poisson_ratio: f64,
    },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    pub model: ElasticModel,
    /// Normal coefficient of restitution, in (0, 1].
    pub restitution: f64,
    /// Coulomb sliding friction coefficient (≥ 0).
    pub friction: f64,
    /// Rolling friction coefficient μr (≥ 0; 0 switches rolling resistance off).
    pub rolling_friction: f64,
    /// Cohesion; `None` for dry grains (no cohesion code is compiled into their kernel).
    #[serde(default)]
    pub cohesion: Option<CohesionParams>,
    /// Contact materials per species and per pair; `None` when every pair has the values
    /// above (then the single-material law runs, with no table lookup).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub species: Option<SpeciesContacts>,
}

/// The contact materials of a mixture: one per species (index = `World::species`, the wall
/// particles' species last) and the pair entries that override the mixed friction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeciesContacts {
    pub materials: Vec<SpeciesMaterial>,
    pub pairs: Vec<PairFriction>,
}

/// The contact material of one species. Unlike pairs mix (`contact::mixture`): friction and
/// rolling friction by geometric mean, linear kn in series, Hertz E*, G* from each E, ν.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeciesMaterial {
    /// The species' elastic constants (kn, or E and ν; the linear ratios are the scene's).
    pub model: ElasticModel,
    pub friction: f64,
    pub rolling_friction: f64,
}

/// Friction of one pair of species set in the pair table (`None`: mixed from the species).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairFriction {
    pub species: [u8; 2],
    pub friction: Option<f64>,
    pub rolling_friction: Option<f64>,
}

impl ContactParams {
    /// Whether any pair has rolling resistance (decides the kernel variant and the history).
    pub fn any_rolling(&self) -> bool {
        self.rolling_friction > 0.0
            || self.species.as_ref().is_some_and(|s| {
                s.materials.iter().any(|m| m.rolling_friction > 0.0)
                    || s.pairs
                        .iter()
                        .any(|p| p.rolling_friction.is_some_and(|r| r > 0.0))
            })
    }
}

impl ParticleParams {
    /// Density of species `k` (the wall species and a one-species scene: `density`), kg/m³.
    pub fn species_density(&self, k: usize) -> f64 {
        self.species
            .get(k)
            .and_then(|s| s.density)
            .unwrap_or(self.density)
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum CellKind {
    /// Triply periodic box with Lees–Edwards shear: flow x, gradient y, vorticity z.
    PeriodicShear,
    /// Planar shear between two rough walls of glued particles normal to y (periodic in x, z).
    WallShear(WallShearParams),
    /// A bed on a rough base under gravity, periodic in x and z, optionally fluidised by a
    /// 1-D fluid column (issue 20).
    Bed(crate::sim::base::bed_params::BedParams),
}

impl SimParams {
    /// The body acceleration of the grains, m/s² (the scene's `[gravity]`; zero in the
    /// periodic cell).
    pub fn gravity(&self) -> [f64; 3] {
        match &self.cell.kind {
            CellKind::WallShear(wp) => wp.gravity,
            CellKind::Bed(b) => b.gravity,
            CellKind::PeriodicShear => [0.0; 3],
        }
    }

    /// The fluid column of a bed, if it has one.
    pub fn fluid_column(&self) -> Option<&crate::sim::base::bed_params::ColumnParams> {
        match &self.cell.kind {
            CellKind::Bed(b) => b.column.as_ref(),
            _ => None,
        }
    }
}

/// How the top wall is driven along x.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum WallDrive {
    /// Constant velocity, m/s.
    Velocity(f64),
    /// Constant force per wall particle, N (the top wall then moves as one rigid body).
    Force(f64),
}

/// What holds the top wall in y.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum WallLoad {
    /// Normal stress on the top wall, Pa (the wall moves in y as a rigid body under it).
    Pressure(f64),
    /// The top wall stays at the initial gap.
    FixedGap,
}

/// The wall-driven planar shear cell (`sim::walls`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WallShearParams {
    /// Gap between the inner surfaces of the walls (wall-particle tops), m: the initial gap
    /// under a pressure, the gap kept otherwise.
    pub gap: f64,
    /// Edges Lx, Lz of the periodic directions, m (rounded to whole wall lattices).
    pub size_xz: [f64; 2],
    /// Diameter of the glued wall particles, m.
    pub wall_diameter: f64,
    /// Centre distance of neighbouring wall particles in their triangular lattice, m.
    pub wall_spacing: f64,
    /// Diameter of the fine backing layer behind each wall (`walls::backing`), m; none when
    /// the wall lattice alone holds every grain.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backing_diameter: Option<f64>,
    pub drive: WallDrive,
    pub load: WallLoad,
    /// Body acceleration of the grains, m/s² (zero for none).
    pub gravity: [f64; 3],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellParams {
    pub kind: CellKind,
    /// Box edge ratios Lx : Ly : Lz (the volume follows from count and the target).
    pub aspect: [f64; 3],
}

/// What is held fixed while shearing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Target {
    /// Imposed normal stress σyy (Pa): the cell height follows a feedback control.
    Pressure(f64),
    /// Imposed solid fraction φ (the cell volume is fixed).
    SolidFraction(f64),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlParams {
    /// Imposed shear rate γ̇, 1/s (already resolved from an inertial number if one was given).
    pub shear_rate: f64,
    pub target: Target,
    /// Dimensionless gain of the pressure (cell-height) controller; see `sim::barostat`.
    pub pressure_gain: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunParams {
    /// Total shear strain of the shear phase.
    pub strain: f64,
    /// Strain at which averaging starts; None = detect the steady state automatically.
    pub steady_strain: Option<f64>,
    /// Δt / binary collision time of the stiffest, lightest pair.
    pub timestep_fraction: f64,
    pub seed: u64,
    /// Worker threads; 0 = all cores.
    pub threads: usize,
    /// Strain between two recorded samples.
    pub sample_strain: f64,
    /// Load a prepared packing from this file instead of preparing one.
    pub load_packing: Option<PathBuf>,
    /// Save the prepared packing to this file.
    pub save_packing: Option<PathBuf>,
}

/// The cohesion force model of cohesive pairs (laws.md §11).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum CohesionModel {
    /// LIGGGHTS simplified JKR: F = k·A while overlapping; k the energy density, J/m³.
    Sjkr { energy_density: f64 },
    /// Full JKR with hysteresis; Γ the work of adhesion, J/m² (F_po = 1.5 π Γ R*).
    /// Needs the Hertz–Mindlin elastic model (its E*).
    Jkr { work_of_adhesion: f64 },
}

/// Cohesion between particles: the model and which pairs of species it acts between.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CohesionParams {
    pub model: CohesionModel,
    /// Cohesive species pairs (indices into the species list, order free); `None` = all pairs.
    pub pairs: Option<Vec<[u8; 2]>>,
}
