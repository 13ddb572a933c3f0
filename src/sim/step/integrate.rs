//! Time integration: velocity Verlet in its leapfrog form, one fused kick–drift pass.
//!
//! Stored velocities are v(t − Δt/2). One pass per particle (parallel, fixed chunks):
//! read F(t), T(t) from the kernel's per-particle totals (`loads`); v(t) = v(t − Δt/2) + a Δt/2 (used for
//! the kinetic sums); v(t + Δt/2) = v(t) + a Δt/2; r(t + Δt) = r(t) + (v + γ̇ y ex) Δt; wrap.
//! The normal damping at t + Δt uses the prediction v(t + Δt) ≈ v(t + Δt/2) + a(t) Δt/2,
//! written in the same pass: second order in Δt, where the half-step velocity of LAMMPS
//! `fix nve/sphere` is first order (restitution error ~ζπΔt/t_c, here ~(Δt/t_c)²). The
//! tangential spring grows by the half-step slip v_t(t + Δt/2) Δt — the same velocity that
//! moved the positions, so the tangential oscillator is integrated symplectically too.
//!
//! Shear: velocities are peculiar, v' = v − γ̇ y ex, so Newton's law in the lab frame becomes
//! dv'/dt = F/m − γ̇ v'_y ex (the SLLOD equation, which is exact Newton for simple shear at
//! constant γ̇); positions stream with v' + γ̇ y ex and wrap through the LE faces.
//! Rotation of spheres: dω/dt = T/I, I = (2/5) m R² = m d²/10.
//!
//! Walled cells (`walls`): particles glued to a wall take the wall's rigid velocity (the top
//! wall's is set by the pipeline's wall stage each step), do not spin and do not enter the
//! kinetic sums. Body forces (gravity) are loads like any other (`body_force`): the
//! integrator reads one force per particle and knows no source of it.

use crate::sim::base::vec3::*;
use crate::sim::neighbour::PairList;
use crate::sim::state::world::{WallMotion, World, GRAIN, TOP_WALL};
use crate::sim::step::loads::ParticleLoads;
use rayon::prelude::*;

/// Particles per reduction chunk (fixed for thread-count-independent sums). Small enough
/// that an idle thread can steal work from one that the shared machine preempted.
pub const PARTICLE_CHUNK: usize = 256;
/// A particle moving more than this fraction of its radius in one step means the run has
/// blown up (timestep too large for the stiffness, or an energy blow-up).
pub const BLOWUP_STEP_FRACTION: f64 = 0.5;

/// Kinetic sums over a chunk of particles at the full step t.
#[derive(Clone, Copy, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct KineticSums {
    /// Σ m v' ⊗ v' (compression positive kinetic stress × V), J.
    pub mvv: [[f64; 3]; 3],
    /// Σ |v'|², m²/s² (for T = ⟨|v'|²⟩/3). The fused pass `advance` fills only the diagonal
    /// of `mvv` and `rot_energy`; `kinetic_now` fills everything.
    pub v2: f64,
    /// Σ ½ I ω², J.
    pub rot_energy: f64,
    /// Largest |Σ (v' Δt − affine step)|² since the last list build, m²: the displacement
    /// beyond the streaming profile (periodic cells) or beyond the walls' linear profile
    /// (`wall_affine_rate`), which is what can bring an unlisted pair into range.
    pub max_disp2: f64,
    /// First particle (local index) with a non-finite or runaway state, or usize::MAX.
    pub bad: usize,
}

impl KineticSums {
    fn empty() -> KineticSums {
        KineticSums {
            bad: usize::MAX,
            ..Default::default()
        }
    }
    pub fn add(&mut self, o: &KineticSums) {
        for a in 0..3 {
            for b in 0..3 {
                self.mvv[a][b] += o.mvv[a][b];
            }
        }
        self.v2 += o.v2;
        self.rot_energy += o.rot_energy;
        self.max_disp2 = self.max_disp2.max(o.max_disp2);
        self.bad = self.bad.min(o.bad);
    }
    pub fn trans_energy(&self) -> f64 {
        0.5 * (self.mvv[0][0] + self.mvv[1][1] + self.mvv[2][2])
    }
}

/// Force and torque on particle i, summed from the pair outputs (rows, then the transposed
/// index). The integrator reads the kernel's totals (`loads`) instead; this is the
/// independent reference tests compare them with, and the lubrication films' gather.
pub fn gather(list: &PairList, radius: f64, i: usize) -> (V3, V3) {
    let mut f = [0.0; 3];
    let mut lever = [0.0; 3];
    let mut roll = [0.0; 3];
    for p in list.row_start[i] as usize..list.row_start[i + 1] as usize {
        f = add(f, list.force[p]);
        lever = add(lever, list.lever[p]);
        if list.rolling {
            roll = add(roll, list.roll[p]);
        }
    }
    for &p in &list.col_pair[list.col_start[i] as usize..list.col_start[i + 1] as usize] {
        let p = p as usize;
        f = sub(f, list.force[p]);
        lever = add(lever, list.lever[p]);
        if list.rolling {
            roll = sub(roll, list.roll[p]);
        }
    }
    (f, axpy(roll, radius, lever))
}

#[inline(always)]
fn accumulate(s: &mut KineticSums, m: f64, v: V3, inertia: f64, w: V3) {
    // m v ⊗ v is symmetric: six products, mirrored.
    for a in 0..3 {
        for b in a..3 {
            s.mvv[a][b] += m * v[a] * v[b];
        }
    }
    s.v2 += norm2(v);
    s.rot_energy += 0.5 * inertia * norm2(w);
}

/// Mirror the upper triangle of the symmetric kinetic sums into the lower one.
fn symmetrise(s: &mut KineticSums) {
    for a in 0..3 {
        for b in 0..a {
            s.mvv[a][b] = s.mvv[b][a];
        }
    }
}

/// Horizontal shear rate of the linear profile between the walls, (U_x, 0, U_z)/gap, 1/s.
///
/// The top wall moves rigidly at U while the bottom wall is at rest, so the raw displacement of
/// the top wall's particles reaches the Verlet skin within a few tens of steps although no
/// pair near either wall changes. The skin check therefore measures every particle's
/// displacement beyond the affine field a(y) = (y − y_bottom) · rate · Δt — zero for the wall
/// particles on their planes, the fluctuation for the grains — and the pipeline adds the
/// relative affine motion of two particles within reach, |rate| Δt · reach, as it does for
/// the periodic cell's streaming (only x and z: the y parts of the displacements are the
/// particles' own).
#[inline]
pub fn wall_affine_rate(m: &WallMotion) -> V3 {
    let gap = m.top_y - m.bottom_y;
    if gap > 0.0 {
        [m.top_velocity[0] / gap, 0.0, m.top_velocity[2] / gap]
    } else {
        [0.0; 3]
    }
}

/// Acceleration of the peculiar velocity: F/m − γ̇ v'_y ex.
#[inline(always)]
fn accel(f: V3, inv_m: f64, v: V3, shear: f64) -> V3 {
    let mut a = scale(f, inv_m);
    a[0] -= shear * v[1];
    a
}

/// The fused gather–kick–drift pass from the step's loads; returns the kinetic sums at the
/// full step t. A cell with walls takes its own compiled variant (wall particles moved
/// rigidly); the periodic cells keep the plain loop.
pub fn advance(
    w: &mut World,
    loads: &ParticleLoads,
    disp: &mut [V3],
    partial: &mut Vec<KineticSums>,
    dt: f64,
) -> KineticSums {
    match w.walls {
        None => advance_with::<false>(w, loads, disp, partial, dt),
        Some(_) => advance_with::<true>(w, loads, disp, partial, dt),
    }
}

fn advance_with<const WALLS: bool>(
    w: &mut World,
    loads: &ParticleLoads,
    disp: &mut [V3],
    partial: &mut Vec<KineticSums>,
    dt: f64,
) -> KineticSums {
    let n = w.len();
    let motion = w.walls.unwrap_or_default();
    let kind = &w.kind[..];
    assert!(
        !WALLS || kind.len() == n,
        "a walled world has a kind per particle"
    );
    let chunks = n.div_ceil(PARTICLE_CHUNK);
    partial.resize(chunks, KineticSums::empty());
    let shear = w.shear_rate;
    let (wall_rate, y_ref) = if WALLS {
        (wall_affine_rate(&motion), motion.bottom_y)
    } else {
        ([0.0; 3], 0.0)
    };
    let cell = w.cell.clone();
    let (radius, inv_mass, inv_inertia) = (&w.radius[..], &w.inv_mass[..], &w.inv_inertia[..]);
    let (force, torque) = (&loads.force[..], &loads.torque[..]);
    assert!(
        force.len() == n && torque.len() == n,
        "loads of another world"
    );
    let h = 0.5 * dt;
    w.pos
        .par_chunks_mut(PARTICLE_CHUNK)
        .zip(w.vel.par_chunks_mut(PARTICLE_CHUNK))
        .zip(w.omega.par_chunks_mut(PARTICLE_CHUNK))
        .zip(w.vel_pred.par_chunks_mut(PARTICLE_CHUNK))
        .zip(disp.par_chunks_mut(PARTICLE_CHUNK))
        .zip(partial.par_iter_mut())
        .enumerate()
        .for_each(|(c, (((((pos, vel), omega), vel_pred), disp), out))| {
            // Local copies of the step's constants (kept in registers, not re-read through the
            // closure's captures after every store).
            let (cell, shear, h, dt, motion) = (cell.clone(), shear, h, dt, motion);
            let (wall_rate, y_ref) = (wall_rate, y_ref);
            // The chunk's rows of every per-particle array, all of one length: the loop below
            // then indexes without bounds checks.
            let first = c * PARTICLE_CHUNK;
            let rows = first..first + pos.len();
            let (force, torque) = (&force[rows.clone()], &torque[rows.clone()]);
            let (radius, inv_mass) = (&radius[rows.clone()], &inv_mass[rows.clone()]);
            let inv_inertia = &inv_inertia[rows.clone()];
            let kind = if WALLS { &kind[rows] } else { &[][..] };
            let len = pos.len();
            assert!(
                vel.len() == len
                    && omega.len() == len
                    && vel_pred.len() == len
                    && disp.len() == len
                    && (!WALLS || kind.len() == len)
            );
            let mut s = KineticSums::empty();
            for k in 0..len {
                if WALLS && kind[k] != GRAIN {
                    // Glued wall particle: the rigid wall velocity, no spin (`walls`).
                    let v = if kind[k] == TOP_WALL {
                        motion.top_velocity
                    } else {
                        [0.0; 3]
                    };
                    vel[k] = v;
                    vel_pred[k] = v;
                    omega[k] = [0.0; 3];
                    let step = scale(v, dt);
                    let y_mid = pos[k][1] + 0.5 * step[1];
                    let mut p = add(pos[k], step);
                    cell.wrap(&mut p);
                    pos[k] = p;
                    let affine = scale(wall_rate, (y_mid - y_ref) * dt);
                    disp[k] = add(disp[k], sub(step, affine));
                    s.max_disp2 = s.max_disp2.max(norm2(disp[k]));
                    continue;
                }
                let (f, t) = (force[k], torque[k]);
                let (im, ii) = (inv_mass[k], inv_inertia[k]);
                let v_half = vel[k];
                // v(t) from v(t − Δt/2); the SLLOD term uses the latest v'_y.
                let v_full = axpy(v_half, h, accel(f, im, v_half, shear));
                let w_full = axpy(omega[k], h * ii, t);
                // Only the normal kinetic stresses and the energy are needed each step (barostat,
                // relaxation checks); the full tensor comes from `kinetic_now` at samples.
                let m = 1.0 / im;
                for a in 0..3 {
                    s.mvv[a][a] += m * v_full[a] * v_full[a];
                }
                s.rot_energy += 0.5 / ii * norm2(w_full);
                let v_new = axpy(v_full, h, accel(f, im, v_full, shear));
                vel[k] = v_new;
                omega[k] = axpy(w_full, h * ii, t);
                vel_pred[k] = axpy(v_new, h, accel(f, im, v_new, shear));
                let p0 = pos[k];
                let step = scale(v_new, dt);
                let mut p = add(p0, step);
                // Streaming at the mid-step height: a free particle then moves at exactly its
                // constant lab velocity (v'(t+Δt/2) = v_x − γ̇ y(t+Δt/2) is kept by the kick).
                p[0] += shear * (p0[1] + 0.5 * step[1]) * dt;
                cell.wrap(&mut p);
                pos[k] = p;
                let beyond = if WALLS {
                    sub(step, scale(wall_rate, (p0[1] + 0.5 * step[1] - y_ref) * dt))
                } else {
                    step
                };
                let moved = add(disp[k], beyond);
                disp[k] = moved;
                s.max_disp2 = s.max_disp2.max(norm2(moved));
                // A runaway step, or a non-finite one (NaN fails every comparison, ∞ this
                // one): the position r(t) + step stays finite while the step is, so one test
                // covers both the velocity and the position.
                let sane = norm2(step) <= (BLOWUP_STEP_FRACTION * radius[k]).powi(2);
                if !sane && s.bad == usize::MAX {
                    s.bad = first + k;
                }
            }
            *out = s;
        });
    let mut total = KineticSums::empty();
    for p in partial.iter() {
        total.add(p);
    }
    symmetrise(&mut total);
    total
}

/// The kinetic sums at the current full step, without advancing (for a sample on demand).
pub fn kinetic_now(w: &World, loads: &ParticleLoads, dt: f64) -> KineticSums {
    let h = 0.5 * dt;
    let shear = w.shear_rate;
    let chunks: Vec<KineticSums> = (0..w.len().div_ceil(PARTICLE_CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut s = KineticSums::empty();
            for i in c * PARTICLE_CHUNK..((c + 1) * PARTICLE_CHUNK).min(w.len()) {
                if !w.is_grain(i) {
                    continue;
                }
                let (f, t) = (loads.force[i], loads.torque[i]);
                let a = accel(f, w.inv_mass[i], w.vel[i], shear);
                let v_full = axpy(w.vel[i], h, a);
                let w_full = axpy(w.omega[i], h * w.inv_inertia[i], t);
                accumulate(
                    &mut s,
                    1.0 / w.inv_mass[i],
                    v_full,
                    1.0 / w.inv_inertia[i],
                    w_full,
                );
            }
            s
        })
        .collect();
    let mut total = KineticSums::empty();
    for p in &chunks {
        total.add(p);
    }
    symmetrise(&mut total);
    total
}
