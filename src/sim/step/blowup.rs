//! The energy bound of the shear phase (issue 8): an explicit integrator that is unstable
//! (time step too large for the stiffness) or a force law that creates energy makes the
//! kinetic energy grow exponentially, long before positions turn NaN. After every shear step
//! the kinetic energy of the fluctuations (peculiar translation + rotation, from the sums of
//! the fused integration pass, so it costs nothing) is compared with
//!
//! ```text
//!     E_max = F · ½ M v_ref²,     v_ref² = (γ̇ L_y)² + p/ρs,
//! ```
//!
//! M the total mass (of the grains, in a wall cell), γ̇ L_y the velocity difference across
//! the cell imposed by the Lees–Edwards faces (in a wall cell the top wall's imposed speed,
//! or under a force drive the speed of an inertial number 1 across the gap), p the larger of the imposed pressure and the contact pressure when
//! the shear phase started, ρs the grain density. √(p/ρs) is the inertial velocity scale: a
//! grain released from a contact network at pressure p gains at most about that much speed,
//! and shear heating of a dissipative flow keeps the fluctuations below the imposed
//! velocity difference (in dense flow δv ~ γ̇ d ≪ γ̇ L_y). An rms fluctuation of √F v_ref is
//! not a flow but a blow-up; an exponential instability crosses any such bound within a few
//! steps, so F can be generous.

use crate::sim::base::error::SimError;
use crate::sim::base::params::{SimParams, Target};
use crate::sim::base::vec3::norm2;
use crate::sim::state::world::World;
use crate::sim::step::forces::ContactSums;

/// F: the kinetic energy of the fluctuations may reach this many times ½ M v_ref² (an rms
/// fluctuation of 10 v_ref; dense flows sit near 1e-2 of the bound, a granular gas at
/// I = 0.5 near 1e-1 — see the module doc).
pub const ENERGY_BOUND_FACTOR: f64 = 100.0;

/// The energy bound armed for one shear phase.
#[derive(Clone, Copy, Debug)]
pub struct EnergyGuard {
    /// E_max, J.
    pub limit: f64,
    /// v_ref², m²/s² (for the message).
    pub v_ref2: f64,
}

impl EnergyGuard {
    /// The bound for shearing the periodic cell `w` now (`contact` the contact sums of the
    /// last step): v_ref² = (γ̇ L_y)² + p/ρs.
    pub fn for_shear(w: &World, contact: &ContactSums, p: &SimParams) -> EnergyGuard {
        let mass: f64 = w.inv_mass.iter().map(|im| 1.0 / im).sum();
        let volume = w.cell.volume();
        let fl = contact.fl;
        let contact_pressure = (fl[0][0] + fl[1][1] + fl[2][2]) / (3.0 * volume);
        let target = match p.control.target {
            Target::Pressure(t) => t,
            Target::SolidFraction(_) => 0.0,
        };
        let pressure = target.max(contact_pressure).max(0.0);
        let v_ref2 = (w.shear_rate * w.cell.l[1]).powi(2) + pressure / p.particles.density;
        EnergyGuard::new(mass, v_ref2)
    }

    /// The bound F · ½ M v_ref² for grains of total mass M, kg, and the velocity scale
    /// v_ref² of the cell's drive and stress, m²/s² (the wall cell: the imposed wall speed
    /// squared plus p/ρs).
    pub fn new(mass: f64, v_ref2: f64) -> EnergyGuard {
        EnergyGuard {
            limit: ENERGY_BOUND_FACTOR * 0.5 * mass * v_ref2,
            v_ref2,
        }
    }

    /// Refuse a kinetic energy (of the sums of the last step) above the bound, naming the
    /// step, the most energetic particle and the likely cause.
    pub fn check(
        &self,
        kin: &crate::sim::step::integrate::KineticSums,
        w: &World,
    ) -> Result<(), SimError> {
        let energy = kin.trans_energy() + kin.rot_energy;
        if energy <= self.limit {
            return Ok(());
        }
        let (particle, own) = most_energetic(w);
        Err(SimError::BlowUp {
            step: w.steps,
            particle: w.id[particle] as usize,
            what: format!(
                "kinetic energy of the fluctuations {energy:.3e} J exceeds {ENERGY_BOUND_FACTOR} × ½ M v_ref² = {:.3e} J (v_ref = {:.3e} m/s from the imposed velocity difference and √(p/ρs)); this particle holds {own:.3e} J: energy is being created — run.timestep_fraction too large for the contact stiffness, a stiffness too high for the time step, or a lubrication gap cutoff too small",
                self.limit,
                self.v_ref2.sqrt()
            ),
        })
    }
}

/// The particle (local index) with the largest kinetic energy, and that energy, J (a
/// non-finite energy counts as the largest).
fn most_energetic(w: &World) -> (usize, f64) {
    let mut best = (0, f64::NEG_INFINITY);
    for k in 0..w.len() {
        let e = 0.5 * norm2(w.vel[k]) / w.inv_mass[k] + 0.5 * norm2(w.omega[k]) / w.inv_inertia[k];
        let e = if e.is_finite() { e } else { f64::INFINITY };
        if e > best.1 {
            best = (k, e);
        }
    }
    best
}
