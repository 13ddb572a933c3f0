//! The serialisable world state (what a checkpoint or a saved packing holds): the cell,
//! per-particle arrays in structure-of-arrays layout, and the clock. Velocities are peculiar
//! (about the streaming profile γ̇ y ex, see `cell`) and sit half a step behind positions
//! (leapfrog form of velocity Verlet, see `integrate`).

use crate::sim::base::vec3::V3;
use crate::sim::state::cell::LeesEdwardsCell;
use serde::{Deserialize, Serialize};

/// `World::kind` of a free grain, of a particle glued to the fixed bottom wall and of one
/// glued to the driven top wall.
pub const GRAIN: u8 = 0;
pub const BOTTOM_WALL: u8 = 1;
pub const TOP_WALL: u8 = 2;

/// The rigid motion of the walls.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WallMotion {
    /// Velocity of the top wall over the current half step, m/s (the bottom wall is at rest).
    pub top_velocity: V3,
    /// Centre planes of the bottom and the top wall, m.
    pub bottom_y: f64,
    pub top_y: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct World {
    pub cell: LeesEdwardsCell,
    /// Imposed shear rate γ̇ of the streaming profile, 1/s (0 during preparation).
    pub shear_rate: f64,
    pub pos: Vec<V3>,
    /// Peculiar velocity v − γ̇ y ex at the last half step, m/s.
    pub vel: Vec<V3>,
    /// Angular velocity at the last half step, 1/s.
    pub omega: Vec<V3>,
    /// Predicted full-step peculiar velocity v(t) ≈ v(t − Δt/2) + a(t − Δt) Δt/2, which the
    /// normal damping uses (second order in Δt; see `integrate`). Derived, not saved.
    #[serde(skip)]
    pub vel_pred: Vec<V3>,
    pub radius: Vec<f64>,
    pub inv_mass: Vec<f64>,
    /// 1/I with I = (2/5) m R² (solid spheres).
    pub inv_inertia: Vec<f64>,
    /// Global particle id (the order of creation); local order changes on re-sorts.
    pub id: Vec<u32>,
    /// Species index of each particle (into the scene's species list; all 0 for one species).
    #[serde(default)]
    pub species: Vec<u8>,
    /// What each particle is (`GRAIN`, `BOTTOM_WALL`, `TOP_WALL`); empty in a cell without
    /// walls (every particle a grain, the integrator's plain path).
    #[serde(default)]
    pub kind: Vec<u8>,
    /// Motion of the walls and the body force, when the cell has walls.
    #[serde(default)]
    pub walls: Option<WallMotion>,
    /// Simulated time, s, and steps taken.
    pub time: f64,
    pub steps: u64,
}

impl World {
    /// A world of spheres of the given radii and density at the given positions, at rest.
    pub fn new(cell: LeesEdwardsCell, pos: Vec<V3>, radius: Vec<f64>, density: f64) -> World {
        let n = pos.len();
        let mass: Vec<f64> = radius
            .iter()
            .map(|r| density * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
            .collect();
        World {
            cell,
            shear_rate: 0.0,
            vel: vec![[0.0; 3]; n],
            omega: vec![[0.0; 3]; n],
            vel_pred: vec![[0.0; 3]; n],
            inv_mass: mass.iter().map(|m| 1.0 / m).collect(),
            inv_inertia: mass
                .iter()
                .zip(&radius)
                .map(|(m, r)| 1.0 / (0.4 * m * r * r))
                .collect(),
            radius,
            id: (0..n as u32).collect(),
            species: vec![0; n],
            kind: Vec::new(),
            walls: None,
            pos,
            time: 0.0,
            steps: 0,
        }
    }
    /// Set each particle's mass and moment of inertia from the density of its species
    /// (`density(species)`, kg/m³), by the same formulas as `new`.
    pub fn set_species_densities(&mut self, density: impl Fn(usize) -> f64) {
        for k in 0..self.len() {
            let rho = density(self.species.get(k).map_or(0, |&s| s as usize));
            let r = self.radius[k];
            let m = rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
            self.inv_mass[k] = 1.0 / m;
            self.inv_inertia[k] = 1.0 / (0.4 * m * r * r);
        }
    }
    pub fn len(&self) -> usize {
        self.pos.len()
    }
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
    /// Lab-frame velocity of particle i (peculiar + streaming γ̇ y ex).
    pub fn lab_velocity(&self, i: usize) -> V3 {
        let v = self.vel[i];
        [v[0] + self.shear_rate * self.pos[i][1], v[1], v[2]]
    }
    /// Set the lab-frame velocity of particle i.
    pub fn set_lab_velocity(&mut self, i: usize, v: V3) {
        self.vel[i] = [v[0] - self.shear_rate * self.pos[i][1], v[1], v[2]];
    }
    /// Reset the predicted velocities to the stored ones (after an outside change).
    pub fn reset_predictions(&mut self) {
        self.vel_pred.clone_from(&self.vel);
    }
    /// Whether particle i is a free grain (not glued to a wall).
    #[inline(always)]
    pub fn is_grain(&self, i: usize) -> bool {
        self.kind.get(i).is_none_or(|&k| k == GRAIN)
    }
    /// Solid volume of the grains (wall particles excluded), m³.
    pub fn solid_volume(&self) -> f64 {
        self.radius
            .iter()
            .enumerate()
            .filter(|(i, _)| self.is_grain(*i))
            .map(|(_, r)| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
            .sum()
    }
    pub fn solid_fraction(&self) -> f64 {
        self.solid_volume() / self.cell.volume()
    }
    /// Reorder every per-particle array so that new index k holds old particle `order[k]`.
    pub fn permute(&mut self, order: &[u32]) {
        fn apply<T: Copy>(v: &mut Vec<T>, order: &[u32]) {
            let p: Vec<T> = order.iter().map(|&o| v[o as usize]).collect();
            *v = p;
        }
        apply(&mut self.pos, order);
        apply(&mut self.vel, order);
        apply(&mut self.omega, order);
        apply(&mut self.vel_pred, order);
        apply(&mut self.radius, order);
        apply(&mut self.inv_mass, order);
        apply(&mut self.inv_inertia, order);
        apply(&mut self.id, order);
        if self.species.len() == order.len() {
            apply(&mut self.species, order);
        }
        if self.kind.len() == order.len() {
            apply(&mut self.kind, order);
        }
    }
}
