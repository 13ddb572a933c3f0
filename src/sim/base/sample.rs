//! What the engine reports: an instantaneous measurement of the whole cell (`Sample`, with
//! the stress split into its parts) and what a preparation and a shear phase did. Plain data:
//! every part of the engine may import it; it imports only `vec3`.

use crate::sim::base::vec3::V3;

/// An instantaneous measurement of the whole cell. Stresses are compression-positive:
/// σyy = P > 0 under load, and in shear with v_x = γ̇ y, σxy < 0, so μ = −σxy/σyy.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    /// Accumulated shear strain of the shear phase.
    pub strain: f64,
    /// Time since the start of the shear phase, s.
    pub time: f64,
    /// Contact (Love–Weber) part of the stress tensor, Pa, row-major [[xx,xy,xz],[yx,yy,yz],[zx,zy,zz]].
    pub stress_contact: [[f64; 3]; 3],
    /// Kinetic part from velocity fluctuations about the streaming profile, Pa.
    pub stress_kinetic: [[f64; 3]; 3],
    /// Lubrication parts (seed 000 eq. 13): from the normal and from the tangential
    /// lubrication forces, Pa (zero for dry grains).
    pub stress_lub_normal: [[f64; 3]; 3],
    pub stress_lub_shear: [[f64; 3]; 3],
    /// Fluid-pressure part (pore-pressure couplings; zero without one), Pa.
    #[serde(default)]
    pub stress_fluid: [[f64; 3]; 3],
    /// Solid volume fraction φ (a walled cell: of the whole gap between the inner wall
    /// surfaces).
    pub solid_fraction: f64,
    /// Solid fraction of the bulk: in a walled cell the band the bulk shear rate is fitted over
    /// (`cells::wall_shear::bulk_solid_fraction`); φ itself in the periodic cell.
    #[serde(default)]
    pub bulk_solid_fraction: f64,
    /// Mean number of contacts per particle (touching pairs ×2 / N).
    pub coordination: f64,
    /// Coordination of the force-bearing backbone, rattlers (fewer than 2 contacts, removed
    /// recursively) excluded: Z* = 2 C*/N* (see `rattlers`).
    pub coordination_nonrattler: f64,
    /// Fraction of the particles that are rattlers.
    pub rattler_fraction: f64,
    /// Granular temperature T = ⟨|δv|²⟩/3 (unweighted mean over particles), m²/s².
    pub granular_temperature: f64,
    /// Shear rate of this sample, 1/s: the imposed one in the periodic cell; in a walled cell
    /// the measured bulk rate (`cells::wall_shear::bulk_shear_rate`: wall slip excluded).
    pub shear_rate: f64,
    /// The nominal rate U_wall/gap of a walled cell (wall slip included), 1/s; the imposed
    /// rate in the periodic cell.
    #[serde(default)]
    pub nominal_shear_rate: f64,
    /// Cell edge lengths, m.
    pub cell: [f64; 3],
    /// Mean overlap / mean diameter over the contacts (δ/(Ri+Rj) averaged).
    pub mean_overlap: f64,
    /// Total kinetic energy (translational fluctuating part + rotational), J.
    pub kinetic_energy: f64,
    /// Elastic energy stored in the normal springs, J.
    pub elastic_energy: f64,
    /// Walled cells: mean contact force of the grains on the bottom and the top wall over the
    /// interval since the previous sample, N (zero in periodic cells).
    pub wall_force: [V3; 2],
    /// Walled cells: mean x velocity of the top wall over that interval, m/s.
    pub wall_velocity: f64,
    /// Walled cells: the gap between the inner wall surfaces, m.
    pub gap: f64,
}

impl Sample {
    /// Total compression-positive stress (contact + lubrication + fluid + kinetic), Pa.
    pub fn stress(&self) -> [[f64; 3]; 3] {
        let mut s = self.stress_contact;
        for a in 0..3 {
            for b in 0..3 {
                s[a][b] += self.stress_kinetic[a][b]
                    + self.stress_lub_normal[a][b]
                    + self.stress_lub_shear[a][b]
                    + self.stress_fluid[a][b];
            }
        }
        s
    }
    /// μ = −σxy/σyy of the total stress (the shear-plane definition).
    pub fn friction(&self) -> f64 {
        let s = self.stress();
        -0.5 * (s[0][1] + s[1][0]) / s[1][1]
    }
}

/// What preparation did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PrepReport {
    pub steps: u64,
    pub wall_s: f64,
    pub solid_fraction: f64,
    /// Mean pressure tr σ/3 at the end, Pa.
    pub pressure: f64,
}

/// What a shear phase did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShearReport {
    pub steps: u64,
    pub wall_s: f64,
}
