//! What every contact unit shares: the kinematics of a touching pair (`PairKinematics`), its
//! effective mass, the response a law returns, and the `ContactLaw` trait the pair kernel
//! calls. Imports only `vec3`.

use crate::sim::base::vec3::V3;

/// Force and torques of one contact, on particle i (j gets the opposite force).
#[derive(Clone, Copy, Debug, Default)]
pub struct ContactResponse {
    /// Force on i, N.
    pub force: V3,
    /// Torque lever term: torque_i = R_i·lever, torque_j = R_j·lever (from the tangential force).
    pub lever: V3,
    /// Rolling torque on i (j gets −rolling), N·m.
    pub rolling: V3,
    /// Normal stiffness dFn/dδ at this overlap, N/m (for the barostat's stiffness estimate).
    pub normal_stiffness: f64,
    /// Elastic energy of the normal spring, J.
    pub elastic_energy: f64,
}

/// Effective mass m* = mi mj/(mi + mj) of a pair and its square root (the linear dashpot's
/// γn = 2ζ√(kn m*) reads √m*, kept per listed pair so that the kernel takes no root for it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EffectiveMass {
    /// m*, kg.
    pub m: f64,
    /// √m*, kg^½.
    pub sqrt_m: f64,
}

impl EffectiveMass {
    pub fn new(m: f64) -> EffectiveMass {
        EffectiveMass {
            m,
            sqrt_m: m.sqrt(),
        }
    }
}

/// Geometry and kinematics of one touching pair, as the kernel computes them.
#[derive(Clone, Copy, Debug)]
pub struct PairKinematics {
    /// Unit normal from j to i.
    pub n: V3,
    /// Overlap δ = Ri + Rj − |r_ij| > 0, m.
    pub overlap: f64,
    /// Normal relative velocity (v_i − v_j)·n at the full step, negative while approaching, m/s.
    pub vn: f64,
    /// Relative velocity of i's contact point with respect to j's at the half step, m/s
    /// (its tangential part drives the tangential spring and dashpot).
    pub v_rel: V3,
    /// Relative angular velocity ω_i − ω_j, 1/s.
    pub w_rel: V3,
    /// Effective mass m* (with √m*) and radius R* = Ri Rj/(Ri + Rj).
    pub m_eff: EffectiveMass,
    pub r_eff: f64,
    /// Radii Ri, Rj, m.
    pub radii: [f64; 2],
    /// Species of i and j (filled only for laws that read them, `ContactLaw::SPECIES` or
    /// `COHESIVE`; `[0, 0]` otherwise).
    pub species: [u8; 2],
}

/// A whole contact law: what the kernel calls for each touching pair.
pub trait ContactLaw: Copy + Send + Sync {
    /// Whether a rolling-resistance history is kept (decides the kernel variant).
    const ROLLING: bool;
    /// Whether the law has cohesion (decides whether the kernel keeps bonds past contact).
    const COHESIVE: bool = false;
    /// Whether the law depends on the pair's species (a mixture of materials).
    const SPECIES: bool = false;
    /// How far past contact a bonded pair of these species still interacts, m.
    #[inline(always)]
    fn bond_reach(&self, _species: [u8; 2], _r_eff: f64) -> f64 {
        0.0
    }
    /// Force/torque for one touching pair, updating its tangential and rolling histories.
    fn respond(
        &self,
        k: &PairKinematics,
        dt: f64,
        hist_t: &mut V3,
        hist_r: &mut V3,
    ) -> ContactResponse;
}
