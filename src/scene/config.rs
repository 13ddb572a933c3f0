//! The scene file as written: serde structs mirroring the TOML sections one to one
//! (`[particles]`, `[contact]`, `[cell]`, `[control]`, `[run]`, `[measure]`, `[fluid]`,
//! `[lubrication]`, `[cohesion]`, `[gravity]`, `[profiles]`, `[[species]]`, `[[pair]]`,
//! `[mixture]`, `[output]`, `[column]`), unknown keys denied.
//! Nothing is checked or resolved here beyond the types; `validate` turns a `SceneConfig`
//! into the engine's plain `SimParams`.

use crate::measure::FrictionDefinition;
use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize};
use std::fmt;

/// A whole scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneConfig {
    pub particles: ParticlesConfig,
    pub contact: ContactConfig,
    /// Optional: the only kind today is the periodic shear cell, a cube by default.
    #[serde(default)]
    pub cell: CellConfig,
    /// Required except for a bed (which has no imposed shear): see `SceneConfig::control`.
    #[serde(default)]
    pub control: Option<ControlConfig>,
    pub run: RunConfig,
    /// Optional: how the run is measured.
    #[serde(default)]
    pub measure: MeasureConfig,
    /// Optional: the interstitial fluid (`scene::suspension`).
    pub fluid: Option<FluidConfig>,
    /// Optional: lubrication between near neighbours; needs `[fluid]`.
    pub lubrication: Option<LubricationConfig>,
    /// Optional: cohesion between grains (`scene::cohesion`).
    #[serde(default)]
    pub cohesion: Option<super::cohesion::CohesionConfig>,
    /// Optional: a body force on the grains (wall-shear cells only).
    #[serde(default)]
    pub gravity: Option<GravityConfig>,
    /// Optional: coarse-grained profiles along y (wall-shear cells only).
    #[serde(default)]
    pub profiles: Option<ProfilesConfig>,
    /// Optional: the species of a mixture (`scene::species`).
    #[serde(default)]
    pub species: Option<Vec<super::species::SpeciesConfig>>,
    /// Optional: the pair table of the species (which pairs are cohesive).
    #[serde(default)]
    pub pair: Option<Vec<super::species::PairConfig>>,
    /// Optional: number and size ratio of a two-species mixture (sweepable).
    #[serde(default)]
    pub mixture: Option<super::species::MixtureConfig>,
    /// Optional: what the run writes besides its summary (particle snapshots).
    #[serde(default)]
    pub output: Option<OutputConfig>,
    /// Optional: PFV pore-pressure coupling (`scene::pfv`: fixed packings, the wall cell, the
    /// periodic cell).
    #[serde(default)]
    pub pfv: Option<PfvConfig>,
    /// Optional: the 1-D fluid column of a bed (`scene::bed`).
    #[serde(default)]
    pub column: Option<ColumnConfig>,
}

/// The `[control]` of a scene without one: every key absent.
static NO_CONTROL: ControlConfig = ControlConfig {
    shear_rate: None,
    inertial_number: None,
    viscous_number: None,
    pressure: None,
    solid_fraction: None,
    pressure_gain: None,
    wall_velocity: None,
    wall_force: None,
};

impl SceneConfig {
    /// `[control]` as written, every key absent when the section is (a bed has none; the
    /// shear cells refuse its absence in `validate`).
    pub fn control(&self) -> &ControlConfig {
        self.control.as_ref().unwrap_or(&NO_CONTROL)
    }
}

/// `[column]`: the bed's 1-D fluid column (issue 20).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColumnConfig {
    /// Height of one column cell, in mean diameters (default 2, seed 001's grid).
    pub cell_size: Option<f64>,
    /// Superficial velocity at the base at the start of the run, m/s (default 0).
    pub superficial_velocity: Option<f64>,
    /// Ramp of the superficial velocity, m/s² (default none).
    pub superficial_velocity_rate: Option<f64>,
    /// Where the ramp stops, m/s (required with a ramp).
    pub superficial_velocity_max: Option<f64>,
    /// Most steps the grains' drag coefficients are held between two evaluations (default
    /// `bed_params::DEFAULT_COUPLING_INTERVAL`; 1 evaluates every step).
    pub coupling_interval: Option<u32>,
}

/// `[output]`: files for a person to look at; none changes the physics or the scene hash.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputConfig {
    /// Shear strain between particle snapshots (VTU for ParaView, `snapshot`); off when absent.
    pub snapshot_strain: Option<f64>,
}

/// `[gravity]`: either the vector, or a slope angle (and optionally the magnitude).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GravityConfig {
    /// Acceleration g, m/s² (e.g. [0, −9.81, 0]; a slope θ: [g sin θ, −g cos θ, 0]).
    pub vector: Option<[f64; 3]>,
    /// Slope angle θ of the base, degrees: g = |g| [sin θ, −cos θ, 0] (flow down x).
    pub slope_degrees: Option<f64>,
    /// |g| with `slope_degrees`, m/s² (default 9.81).
    pub magnitude: Option<f64>,
}

/// `profiles.kernel`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum KernelName {
    #[default]
    Gaussian,
    Lucy,
}

/// `[profiles]`: coarse-graining of the wall-shear cell (`measure::profile`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfilesConfig {
    #[serde(default)]
    pub kernel: KernelName,
    /// Kernel width in mean diameters (Gaussian: standard deviation; Lucy: cutoff).
    pub width: Option<f64>,
    /// Bins per mean diameter along y.
    pub bins_per_diameter: Option<f64>,
    /// Number of per-time profile files over the run (each averaged over its interval).
    pub outputs: Option<usize>,
    /// Coarse-graining snapshots per sample interval (averaged into the sample's profile).
    pub snapshots_per_sample: Option<u64>,
}

/// `[fluid]`: the interstitial Newtonian fluid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidConfig {
    /// η_f, Pa·s.
    pub viscosity: f64,
    /// ρ_f, kg/m³ (a bed may give a gas instead: `molar_mass`, `temperature`, `pressure`).
    pub density: Option<f64>,
    /// Bed only, an ideal gas: molar mass, kg/mol.
    pub molar_mass: Option<f64>,
    /// Bed only, an ideal gas: temperature, K.
    pub temperature: Option<f64>,
    /// Bed only, an ideal gas: pressure at the top of the column, Pa.
    pub pressure: Option<f64>,
    /// Shear cells: one-body drag on each sphere relative to the affine flow (default
    /// "none"); a bed: the column's drag law (default "gidaspow").
    pub drag: Option<FluidDragName>,
}

/// `fluid.drag`. Shear cells: "none" (default; only the pair lubrication acts) or "stokes"
/// (Stokes' force −3π η_f d (v − γ̇ y e_x) and torque −π η_f d³ (ω + γ̇/2 e_z) on every
/// sphere). A bed's column: "gidaspow", "gidaspow-blend", "di-felice", "beetstra" or "stokes".
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FluidDragName {
    #[default]
    None,
    Stokes,
    Gidaspow,
    GidaspowBlend,
    DiFelice,
    Beetstra,
}

impl FluidDragName {
    /// The spelling used in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            FluidDragName::None => "none",
            FluidDragName::Stokes => "stokes",
            FluidDragName::Gidaspow => "gidaspow",
            FluidDragName::GidaspowBlend => "gidaspow-blend",
            FluidDragName::DiFelice => "di-felice",
            FluidDragName::Beetstra => "beetstra",
        }
    }
}

/// `lubrication.tangential`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TangentialLubricationName {
    #[default]
    FrankelAcrivos,
    JeffreyOnishi,
    Off,
}

/// `lubrication.update`: how the normal lubrication force is advanced over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LubricationUpdateName {
    /// The Maxwell visco-elastic element, exact update (stable at the contact step).
    #[default]
    Maxwell,
    /// The explicit dashpot ν(h)·vn, stable only for Δt < 2 m*/ν: for stability maps and
    /// side-by-side charts (`rheocal stability`, `rheocal chart`), not for production runs.
    Explicit,
}

/// `[lubrication]`: seed 000 lubrication forces (`sim::contact::lubrication`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LubricationConfig {
    /// Tangential force model (default "frankel-acrivos").
    #[serde(default)]
    pub tangential: TangentialLubricationName,
    /// Rolling and twisting torques (default on).
    pub rolling: Option<bool>,
    pub twisting: Option<bool>,
    /// ε: the gap is bounded below by ε·a.
    pub roughness: Option<f64>,
    /// Gap cut-off in mean radii.
    pub cutoff: Option<f64>,
    /// "maxwell" (default) or "explicit" (`LubricationUpdateName`).
    #[serde(default)]
    pub update: LubricationUpdateName,
}

/// `[measure]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasureConfig {
    /// The stress ratio reported as `mu` (default "shear-plane", −σxy/σyy).
    #[serde(default)]
    pub friction: FrictionDefinition,
}

/// `[particles]`: one species of spheres.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParticlesConfig {
    pub count: usize,
    /// Mean diameter, m.
    pub diameter: f64,
    /// Diameters uniform in mean·(1 ± polydispersity); 0 (the default) = monodisperse.
    #[serde(default)]
    pub polydispersity: f64,
    /// Grain density ρs, kg/m³.
    pub density: f64,
}

/// `contact.model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactModelName {
    Linear,
    HertzMindlin,
}

impl ContactModelName {
    /// The spelling used in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            ContactModelName::Linear => "linear",
            ContactModelName::HertzMindlin => "hertz-mindlin",
        }
    }
}

/// `[contact]`: the contact law. Which keys apply depends on `model`; `validate` refuses
/// a key of the other model rather than ignoring it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactConfig {
    pub model: ContactModelName,
    /// kn, N/m (linear).
    pub normal_stiffness: Option<f64>,
    /// κ = kn/(P d) (linear, with an imposed pressure).
    pub stiffness_ratio: Option<f64>,
    /// kt/kn (linear).
    pub tangential_ratio: Option<f64>,
    /// γt/γn (linear).
    pub tangential_damping_ratio: Option<f64>,
    /// E, Pa (hertz-mindlin).
    pub youngs_modulus: Option<f64>,
    /// ν (hertz-mindlin).
    pub poisson_ratio: Option<f64>,
    pub restitution: f64,
    pub friction: f64,
    #[serde(default)]
    pub rolling_friction: f64,
}

/// `cell.kind`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CellKindName {
    #[default]
    PeriodicShear,
    WallShear,
    Bed,
}

/// `[cell]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CellConfig {
    #[serde(default)]
    pub kind: CellKindName,
    /// Edge ratios Lx : Ly : Lz; a cube when absent (periodic-shear).
    pub aspect: Option<[f64; 3]>,
    /// wall-shear: gap between the walls' inner surfaces, in mean diameters.
    pub gap: Option<f64>,
    /// wall-shear: diameter of the glued wall particles, m (default twice the mean diameter).
    pub wall_particle_diameter: Option<f64>,
    /// wall-shear: centre spacing of the wall particles, m (default their diameter).
    pub wall_spacing: Option<f64>,
    /// wall-shear: diameter of a fine backing layer of glued particles behind the wall
    /// particles, m, that grains passing the wall lattice cannot cross (default none).
    pub backing_diameter: Option<f64>,
    /// wall-shear and bed: edges Lx, Lz in mean diameters (default [10, 10]).
    pub size_xz: Option<[f64; 2]>,
    /// bed: diameter of the fixed base grains, m (default the mean diameter).
    pub base_particle_diameter: Option<f64>,
}

/// `[control]`: one of shear_rate / inertial_number / viscous_number, one of pressure /
/// solid_fraction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlConfig {
    /// γ̇, 1/s.
    pub shear_rate: Option<f64>,
    /// I = γ̇ d / sqrt(P/ρs); needs `pressure`.
    pub inertial_number: Option<f64>,
    /// Iv = η_f γ̇ / P; needs `pressure` and `[fluid]`.
    pub viscous_number: Option<f64>,
    /// Imposed σyy, Pa.
    pub pressure: Option<f64>,
    /// Imposed φ (fixed volume).
    pub solid_fraction: Option<f64>,
    /// Gain of the cell-height controller (with `pressure` only).
    pub pressure_gain: Option<f64>,
    /// wall-shear: velocity of the top wall along x, m/s.
    pub wall_velocity: Option<f64>,
    /// wall-shear: force along x on each top-wall particle, N.
    pub wall_force: Option<f64>,
}

/// `run.steady_strain`: a strain, or `"auto"` for automatic detection.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub enum SteadyStrain {
    #[default]
    Auto,
    At(f64),
}

impl<'de> Deserialize<'de> for SteadyStrain {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = SteadyStrain;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a strain (a number) or \"auto\"")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<SteadyStrain, E> {
                Ok(SteadyStrain::At(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<SteadyStrain, E> {
                Ok(SteadyStrain::At(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<SteadyStrain, E> {
                Ok(SteadyStrain::At(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<SteadyStrain, E> {
                if v == "auto" {
                    Ok(SteadyStrain::Auto)
                } else {
                    Err(E::unknown_variant(v, &["auto"]))
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// `[run]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// Total shear strain (required by the shear cells; a bed has none).
    pub strain: Option<f64>,
    /// bed: physical time of the run after raining, s.
    pub time: Option<f64>,
    /// bed: time between two samples, s (default `scene::bed::DEFAULT_SAMPLE_TIME`).
    pub sample_time: Option<f64>,
    #[serde(default)]
    pub steady_strain: SteadyStrain,
    pub timestep_fraction: Option<f64>,
    pub seed: Option<u64>,
    pub threads: Option<usize>,
    pub sample_strain: Option<f64>,
    /// Paths are relative to the scene file's folder.
    pub save_packing: Option<String>,
    pub load_packing: Option<String>,
    /// Strain between checkpoints (issue 8).
    pub checkpoint_strain: Option<f64>,
}

/// `[pfv]`: the pore-pressure coupling (Chareyre et al. 2012).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PfvConfig {
    /// Δp between the two faces normal to the flow axis, Pa (inlet at the lower face).
    pub pressure_drop: Option<f64>,
    /// The flow axis, "x", "y" or "z" (`--axis` overrides it).
    pub axis: Option<String>,
    /// Remesh when the cumulative volumetric strain since the last mesh passes this.
    pub remesh_volumetric_strain: Option<f64>,
    /// Remesh when a grain has moved this many mean diameters since the last mesh.
    pub remesh_displacement: Option<f64>,
    /// K_f, Pa: a compressible fluid (storage V_f/K_f per pore); incompressible when absent.
    pub fluid_bulk_modulus: Option<f64>,
    /// The periodic cell's drainage: "mean" (the default: drained at its mean pressure) or
    /// "none" (sealed, undrained: needs `fluid_bulk_modulus`).
    pub drainage: Option<String>,
}
