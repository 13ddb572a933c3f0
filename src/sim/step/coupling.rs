//! The plug for couplings: whatever acts on the grains besides their contacts — the
//! lubrication films of a suspension, the one-body Stokes drag, and next the PFV pore
//! pressure and the fluid column of a bed — is one `Coupling`, registered once when the
//! simulation is built (`fluid_couplings::couplings_for`). The step calls each hook at its
//! documented place and knows nothing else of them; a dry scene registers none and runs
//! exactly the dry code.
//!
//! Where the step calls each hook (`pipeline::Pipeline::step`):
//! 1. time step, once at setup: Δt ≤ `COUPLING_DT_SAFETY` · 2/Σ `explicit_rate` (the
//!    damping rates of explicit terms add up: the damping matrices of the couplings add) and
//!    Δt ≤ each `timestep_limit`;
//! 2. neighbours: `before_resort` before the particles are re-sorted (save histories by
//!    global ids), `after_rebuild` after every contact-list build, `needs_rebuild` each step
//!    (a coupling's own list may run out of margin before the contact list does);
//! 3. loads: `add_loads` after the contact forces of the step, into the step's coupling load
//!    store (each particle's coupling loads are summed in registration order, then added to
//!    its contact loads once: a fixed order whatever the threads);
//! 4. stress: `stress` after the forces — its Σ f ⊗ l parts enter the measured stress and the
//!    barostat, its stiffness the barostat's gain (off the measured steps, those `add_loads`
//!    was told are not followed by a sample, only the diagonal parts need be current, as for
//!    the contact sums);
//! 5. checkpoints: `save` and `restore` of the coupling's own state, by name (the core of the
//!    checkpoint format stores the bytes and never looks inside).

use crate::sim::base::vec3::V3;
use crate::sim::state::world::World;

/// Fraction of an explicit scheme's stability bound 2/rate that Δt takes (also applied to
/// the lubrication's Maxwell-spring bound). The explicit terms' bound is exact for one
/// damped degree of freedom; 0.8 leaves room for the network estimate's looseness.
pub const COUPLING_DT_SAFETY: f64 = 0.8;

/// Σ f ⊗ l parts of a coupling's forces at the last evaluation, N·m (compression positive,
/// divided by the volume into the stress parts of a `Sample`), and the stiffness its forces
/// add to the barostat's loop.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CouplingStress {
    /// From the normal lubrication forces (seed 000 eq. 13).
    pub lub_normal: [[f64; 3]; 3],
    /// From the tangential lubrication forces.
    pub lub_shear: [[f64; 3]; 3],
    /// From the fluid pressure on the grains (PFV, the fluid column).
    pub fluid: [[f64; 3]; 3],
    /// Σ k n_y² l_y² and Σ k |l|² of the coupling's one-step stiffness, N·m.
    pub stiffness_yy: f64,
    pub stiffness_iso: f64,
    /// The same sums of a stiffness that does not fluctuate with the packing (a sealed
    /// fluid's bulk modulus): the barostat adds it unsmoothed, so that it holds from the
    /// first step (smoothed over half a strain, it would lag by orders of magnitude).
    pub held_stiffness_yy: f64,
    pub held_stiffness_iso: f64,
}

impl CouplingStress {
    pub fn add(&mut self, o: &CouplingStress) {
        for a in 0..3 {
            for b in 0..3 {
                self.lub_normal[a][b] += o.lub_normal[a][b];
                self.lub_shear[a][b] += o.lub_shear[a][b];
                self.fluid[a][b] += o.fluid[a][b];
            }
        }
        self.stiffness_yy += o.stiffness_yy;
        self.stiffness_iso += o.stiffness_iso;
        self.held_stiffness_yy += o.held_stiffness_yy;
        self.held_stiffness_iso += o.held_stiffness_iso;
    }

    /// Σ f ⊗ l of every part, N·m.
    pub fn fl(&self) -> [[f64; 3]; 3] {
        let mut s = self.lub_normal;
        for a in 0..3 {
            for b in 0..3 {
                s[a][b] += self.lub_shear[a][b] + self.fluid[a][b];
            }
        }
        s
    }
}

/// The per-particle force and torque a coupling adds to, one entry per particle.
pub struct LoadsMut<'a> {
    pub force: &'a mut [V3],
    pub torque: &'a mut [V3],
}

/// One coupling of the step (see the module doc for where each hook is called). Every hook
/// but `add_loads` has a default that does nothing.
pub trait Coupling: Send + Sync {
    /// Its name in checkpoints and messages (e.g. `"lubrication"`).
    fn name(&self) -> &'static str;
    /// The largest damping rate its explicit terms add to one particle, 1/s.
    fn explicit_rate(&self, _w: &World) -> f64 {
        0.0
    }
    /// What those explicit terms are, for messages ("lubrication resistances …").
    fn explicit_terms(&self) -> &'static str {
        self.name()
    }
    /// Any other bound on Δt it has, s.
    fn timestep_limit(&self, _w: &World) -> f64 {
        f64::INFINITY
    }
    /// What sets that bound, for messages.
    fn timestep_limit_reason(&self) -> &'static str {
        self.name()
    }
    /// The particles are about to be re-sorted: keep what is indexed by local order.
    fn before_resort(&mut self, _w: &World) {}
    /// The contact list was just rebuilt for the current positions.
    fn after_rebuild(&mut self, _w: &World) {}
    /// Whether its own lists need a rebuild now (`max_disp` the largest peculiar displacement
    /// since the last build, `affine` the accumulated |γ̇|Δt + |ε̇|Δt), m and 1.
    fn needs_rebuild(&self, _w: &World, _max_disp: f64, _affine: f64) -> bool {
        false
    }
    /// Evaluate its forces at the current state and add them to `loads`; `measure`: a sample
    /// may follow this step, so `stress` must hold every part (otherwise the diagonal of its
    /// Σ f ⊗ l parts and the stiffnesses, what the stress controllers read, are enough).
    fn add_loads(&mut self, w: &World, dt: f64, measure: bool, loads: LoadsMut<'_>);
    /// Why it could not act at the last `add_loads` (a mesh it could not build, …): the step
    /// then stops with this as its error, rather than running on without its forces.
    fn failure(&self) -> Option<String> {
        None
    }
    /// Δt is being probed past the bounds (`Simulation::probe_timestep`, stability maps): a
    /// coupling that refuses a Δt over its own stability limit at run time must run it.
    fn probe_timesteps(&mut self) {}
    /// Its stress parts and stiffness at the last evaluation.
    fn stress(&self) -> CouplingStress {
        CouplingStress::default()
    }
    /// Pairs it acts between at the last evaluation (diagnostics; 0 for one-body terms).
    fn pairs(&self) -> usize {
        0
    }
    /// Its state between two steps, as bytes the checkpoint stores under `name`.
    fn save(&self, _w: &World) -> Vec<u8> {
        Vec::new()
    }
    /// Restore a saved state (`local` the local index of each global id).
    fn restore(&mut self, _bytes: &[u8], _local: &[u32], _inv_mass: &[f64]) -> Result<(), String> {
        Ok(())
    }
    /// The coupling itself, for a run that reads its state (the bed's records read the fluid
    /// column's pressures); `None` by default.
    fn as_any(&self) -> Option<&dyn std::any::Any> {
        None
    }
}

/// The smallest radius of `w`, m, and the mass of a sphere of that radius and density ρs, kg
/// (the lightest sphere of a one-material scene: the stiffest explicit rates are its own).
pub fn lightest_sphere(w: &World, density: f64) -> (f64, f64) {
    let r = w.radius.iter().cloned().fold(f64::INFINITY, f64::min);
    (r, density * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
}

/// The bound the couplings put on Δt, and what sets it.
#[derive(Clone, Debug, PartialEq)]
pub struct CouplingStep {
    /// s.
    pub dt: f64,
    pub by: String,
}

/// The couplings' bound on Δt for world `w` (see the module doc), `None` when they set none:
/// `COUPLING_DT_SAFETY` · 2/Σ explicit rates, or a coupling's own bound if that is smaller.
pub fn coupling_timestep(couplings: &[Box<dyn Coupling>], w: &World) -> Option<CouplingStep> {
    let rate: f64 = couplings
        .iter()
        .fold(0.0, |sum, c| sum + c.explicit_rate(w));
    let mut bound = (rate > 0.0).then(|| {
        let terms: Vec<&str> = couplings
            .iter()
            .filter(|c| c.explicit_rate(w) > 0.0)
            .map(|c| c.explicit_terms())
            .collect();
        CouplingStep {
            dt: COUPLING_DT_SAFETY * (2.0 / rate),
            by: format!("the explicit {}", terms.join(" with the ")),
        }
    });
    for c in couplings {
        let dt = c.timestep_limit(w);
        if bound.as_ref().is_none_or(|b| dt < b.dt) && dt.is_finite() {
            bound = Some(CouplingStep {
                dt,
                by: c.timestep_limit_reason().to_string(),
            });
        }
    }
    bound
}
