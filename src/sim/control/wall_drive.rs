//! The top wall of the wall-shear cell as one rigid body (the bottom wall is at rest): along x
//! at an imposed velocity, or under an imposed force f per wall particle (M dVx/dt = N f + Fx,
//! seed 002's "constant torque"); along y at a fixed gap, or under the normal load P
//! (M dVy/dt = Fy − P A, speed capped at `WALL_SPEED_CAP` √(P/ρs), or faster onto a loose
//! fill during preparation). The light wall rings on the packing (stress waves of ±40 % at
//! ~1 kHz in the instantaneous layer stress), but its force averaged over any interval of
//! many periods is P A to within M ΔV/T: the wall figures are interval means, and the
//! profiles average several snapshots per sample for the same reason. M is the wall's total
//! mass, F the contact force of the grains on it, A = Lx Lz. Also the shear phase's own
//! state (`WallRun`). (The geometry is
//! `wall_lattice`.)

use crate::sim::base::error::SimError;
use crate::sim::base::params::WallDrive;
use crate::sim::base::vec3::*;
use crate::sim::control::barostat::PREP_GAS_FRACTION;
use crate::sim::state::wall_lattice::WallLayout;
use crate::sim::state::world::{World, GRAIN, TOP_WALL};

/// Under a normal load the top wall's y speed is capped at this × √(P/ρs) (a wall falling
/// freely onto a loose fill would hit it at several √(P/ρs) and overlap the grains deeply).
pub const WALL_SPEED_CAP: f64 = 0.1;
/// The run stops with an error if the wall-to-wall span comes closer than this many wall
/// diameters to Ly/2 (the minimum image would start to pair particles across the band).
pub const MIN_HALF_CELL_MARGIN_DIAMETERS: f64 = 1.0;

/// How the top wall moves in y during a stage of the run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WallNormal {
    /// At rest in y.
    Fixed,
    /// Rigid body under the normal stress, Pa, its speed capped at `cap`, m/s, or at
    /// `gas_cap` while the grains push on it with less than `PREP_GAS_FRACTION` of the stress
    /// (a loose fill during preparation: no contact network to hit hard yet).
    Pressure { stress: f64, cap: f64, gas_cap: f64 },
    /// Moving down at `speed`, m/s, until its centre plane reaches `target_y`, m.
    Approach { target_y: f64, speed: f64 },
}

/// The top wall's drive in one stage (preparation: no x drive; shear: the scene's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallControl {
    pub drive: WallDrive,
    pub normal: WallNormal,
    pub layout: WallLayout,
}

/// Contact forces on the bottom and the top wall at the last force evaluation, N.
pub fn wall_forces(w: &World, force: &[V3]) -> [V3; 2] {
    let mut f = [[0.0; 3]; 2];
    for (i, &k) in w.kind.iter().enumerate() {
        if k != GRAIN {
            let fi = force[i];
            let slot = usize::from(k == TOP_WALL);
            f[slot] = add(f[slot], fi);
        }
    }
    f
}

/// The wall stage of a step: the top wall's velocity over the coming half step from the forces
/// at t (leapfrog, like the grains); returns the forces on the walls. Errors if the top wall
/// rose so far that the minimum image would pair grains across the empty band.
pub fn drive_top_wall(
    ctl: &WallControl,
    w: &mut World,
    force: &[V3],
    dt: f64,
) -> Result<[V3; 2], SimError> {
    let f = wall_forces(w, force);
    let ly = w.cell.l[1];
    let Some(m) = w.walls.as_mut() else {
        return Ok(f);
    };
    let lay = &ctl.layout;
    let top = f[1];
    let mut v = m.top_velocity;
    v[0] = match ctl.drive {
        WallDrive::Velocity(u) => u,
        // M dVx/dt = N f + Fx (seed 002, constant force per wall particle).
        WallDrive::Force(per) => v[0] + dt * (lay.per_wall as f64 * per + top[0]) / lay.top_mass,
    };
    v[1] = match ctl.normal {
        WallNormal::Fixed => 0.0,
        // M dVy/dt = Fy − P A, capped.
        WallNormal::Pressure {
            stress,
            cap,
            gas_cap,
        } => {
            let c = if top[1] < PREP_GAS_FRACTION * stress * lay.area {
                gas_cap
            } else {
                cap
            };
            let free = v[1] + dt * (top[1] - stress * lay.area) / lay.top_mass;
            free.clamp(-c, c)
        }
        WallNormal::Approach { target_y, speed } => -speed.min((m.top_y - target_y) / dt),
    };
    v[2] = 0.0;
    m.top_velocity = v;
    m.top_y += v[1] * dt;
    let max_span = 0.5 * ly - MIN_HALF_CELL_MARGIN_DIAMETERS * lay.diameter;
    if m.top_y - m.bottom_y > max_span {
        return Err(SimError::BlowUp {
            step: w.steps,
            particle: 0,
            what: format!(
                "the top wall rose to a span of {:.3e} m, beyond {max_span:.3e} m (half the cell height less a wall diameter): the grains dilated far more than a dense flow does (normal load too small for the drive?)",
                m.top_y - m.bottom_y
            ),
        });
    }
    Ok(f)
}

/// Wall forces and the top wall's displacement summed over the steps since the last sample
/// (the sample reports their means: far less noisy than the force of one step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WallSums {
    /// Σ F Δt on the bottom and the top wall, N·s.
    pub impulse: [V3; 2],
    /// Σ V_top Δt, m.
    pub top_displacement: V3,
    /// Σ Δt, s.
    pub time: f64,
}

impl WallSums {
    pub fn add(&mut self, f: [V3; 2], top_velocity: V3, dt: f64) {
        for k in 0..2 {
            self.impulse[k] = axpy(self.impulse[k], dt, f[k]);
        }
        self.top_displacement = axpy(self.top_displacement, dt, top_velocity);
        self.time += dt;
    }
    /// Mean forces on the bottom and the top wall, N.
    pub fn mean_forces(&self) -> [V3; 2] {
        let inv = if self.time > 0.0 {
            1.0 / self.time
        } else {
            0.0
        };
        [scale(self.impulse[0], inv), scale(self.impulse[1], inv)]
    }
}

/// The shear-phase state of a wall-shear run that is not in the world: the gap at the start
/// of shear (the strain's unit) and the planned wall speed of the next sample interval
/// (set from the last interval's wall velocity under a force drive). Checkpointed.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WallRun {
    /// Gap between the inner wall surfaces when shear started, m.
    pub gap0: f64,
    /// Planned top-wall speed of the next interval, m/s.
    pub speed: f64,
}
