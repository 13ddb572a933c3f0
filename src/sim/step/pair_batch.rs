//! Touching pairs in batches of `LANES`, laid out lane by lane (structure of arrays), so that
//! the contact law runs on several contacts at once: the compiler turns the lane loop into
//! vector instructions, and even where it cannot, the contacts' long dependency chains
//! (square roots and divisions in the normal and in the rotation and cap of the tangential
//! spring) are independent and overlap. Each lane computes exactly what the law computes for
//! one pair, so the results are the same bits as one pair at a time.

use crate::sim::base::vec3::*;
use crate::sim::contact::{ContactLaw, EffectiveMass, PairKinematics};

use crate::sim::base::lanes::set3;
pub use crate::sim::base::lanes::{get3, L1, L3, LANES};

/// Lanes a law's batches use: `LANES`, or one for the laws that look up a per-species table
/// for each pair (cohesion, mixtures of materials): their lane loop does not vectorise, and
/// batching them would only add the staging.
#[inline(always)]
pub const fn lanes_of<L: ContactLaw>() -> usize {
    if L::COHESIVE || L::SPECIES {
        1
    } else {
        LANES
    }
}

/// The inputs of a batch: each lane's geometry, the relative velocities of its centres, the
/// spins and effective mass, and its tangential and rolling histories. The contact-point
/// kinematics (`PairKinematics`) are derived lane by lane inside the batch.
#[derive(Clone, Copy, Default)]
pub struct KinematicsLanes {
    /// Branch vector l = r_i − r_j (minimum image) and |l|².
    l: L3,
    r2: L1,
    ri: L1,
    rj: L1,
    /// v_i − v_j at the half step and from the predicted full-step velocities (peculiar).
    dv: L3,
    dv_pred: L3,
    wi: L3,
    wj: L3,
    m: L1,
    sqrt_m: L1,
    species: [[u8; 2]; LANES],
    xi: L3,
    roll: L3,
}

/// One touching pair as the kernel hands it to a batch.
#[derive(Clone, Copy)]
pub struct PairInput {
    pub l: V3,
    pub r2: f64,
    pub ri: f64,
    pub rj: f64,
    pub dv: V3,
    pub dv_pred: V3,
    pub wi: V3,
    pub wj: V3,
    pub m_eff: EffectiveMass,
    pub species: [u8; 2],
    pub xi: V3,
    pub roll: V3,
}

/// The outputs of a batch: each lane's force, torque terms and updated histories.
#[derive(Clone, Copy, Default)]
pub struct ResponseLanes {
    /// The lane's unit normal's y component and overlap (for the contact sums).
    pub n_y: L1,
    pub overlap: L1,
    pub force: L3,
    pub lever: L3,
    pub normal_stiffness: L1,
    pub elastic_energy: L1,
    pub xi: L3,
    pub roll: L3,
}

impl KinematicsLanes {
    /// Put one pair into lane k.
    #[inline(always)]
    pub fn set(&mut self, k: usize, p: &PairInput) {
        set3(&mut self.l, k, p.l);
        self.r2[k] = p.r2;
        self.ri[k] = p.ri;
        self.rj[k] = p.rj;
        set3(&mut self.dv, k, p.dv);
        set3(&mut self.dv_pred, k, p.dv_pred);
        set3(&mut self.wi, k, p.wi);
        set3(&mut self.wj, k, p.wj);
        self.m[k] = p.m_eff.m;
        self.sqrt_m[k] = p.m_eff.sqrt_m;
        self.species[k] = p.species;
        set3(&mut self.xi, k, p.xi);
        set3(&mut self.roll, k, p.roll);
    }

    /// Fill lanes `from..LANES` with copies of lane 0 (a partial batch computes whole lanes;
    /// the copies are discarded).
    #[inline(always)]
    pub fn pad(&mut self, from: usize) {
        let p = self.input(0);
        for k in from..LANES {
            self.set(k, &p);
        }
    }

    #[inline(always)]
    fn input(&self, k: usize) -> PairInput {
        PairInput {
            l: get3(&self.l, k),
            r2: self.r2[k],
            ri: self.ri[k],
            rj: self.rj[k],
            dv: get3(&self.dv, k),
            dv_pred: get3(&self.dv_pred, k),
            wi: get3(&self.wi, k),
            wj: get3(&self.wj, k),
            m_eff: EffectiveMass {
                m: self.m[k],
                sqrt_m: self.sqrt_m[k],
            },
            species: self.species[k],
            xi: get3(&self.xi, k),
            roll: get3(&self.roll, k),
        }
    }
}

/// The contact kinematics of one touching pair at shear rate γ̇: unit normal n = l/|l|,
/// overlap Ri + Rj − |l|; contact-point relative velocity at the half step, the peculiar
/// difference + streaming γ̇ l_y ex − (Ri ωi + Rj ωj) × n; the normal velocity from the
/// predicted full-step velocities.
#[inline(always)]
pub fn kinematics(p: &PairInput, shear: f64) -> PairKinematics {
    let (l, ri, rj) = (p.l, p.ri, p.rj);
    let rs = ri + rj;
    let r = p.r2.sqrt();
    let n = scale(l, 1.0 / r);
    let mut v_rel = p.dv;
    v_rel[0] += shear * l[1];
    let v_rel = sub(v_rel, cross(axpy(scale(p.wi, ri), rj, p.wj), n));
    let mut v_pred = p.dv_pred;
    v_pred[0] += shear * l[1];
    PairKinematics {
        n,
        overlap: rs - r,
        vn: dot(v_pred, n),
        v_rel,
        w_rel: sub(p.wi, p.wj),
        m_eff: p.m_eff,
        r_eff: ri * rj / rs,
        radii: [ri, rj],
        species: p.species,
    }
}

/// Run the law on the law's lanes (`lanes_of`): `out` lane k is `law.respond` of the kinematics of input lane k.
#[inline(always)]
pub fn respond_lanes<L: ContactLaw>(
    law: &L,
    kin: &KinematicsLanes,
    shear: f64,
    dt: f64,
    out: &mut ResponseLanes,
) {
    for k in 0..lanes_of::<L>() {
        let input = kin.input(k);
        let p = kinematics(&input, shear);
        let (mut xi, mut roll) = (input.xi, input.roll);
        let r = law.respond(&p, dt, &mut xi, &mut roll);
        out.n_y[k] = p.n[1];
        out.overlap[k] = p.overlap;
        set3(&mut out.force, k, r.force);
        set3(&mut out.lever, k, r.lever);
        out.normal_stiffness[k] = r.normal_stiffness;
        out.elastic_energy[k] = r.elastic_energy;
        set3(&mut out.xi, k, xi);
        set3(&mut out.roll, k, roll);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::base::rng::Rng;
    use crate::sim::contact::{Composed, ContactResponse, CoulombSpring, HertzMindlin};
    use crate::sim::contact::{LinearSpringDashpot, RollingResistance};

    /// A touching pair with random geometry, motion and histories (some sliding, some
    /// sticking, some fresh with zero history).
    fn random_pair(rng: &mut Rng) -> PairInput {
        let mut u = |s: f64| s * (2.0 * rng.uniform() - 1.0);
        let (ri, rj) = (5e-4 * (1.0 + 0.1 * u(1.0)), 5e-4 * (1.0 + 0.1 * u(1.0)));
        let dir = [u(1.0), u(1.0), u(1.0)];
        let r = (ri + rj) * (1.0 - 1e-3 * (1.0 + u(0.9)));
        let l = scale(dir, r / norm2(dir).sqrt());
        let v = |u: &mut dyn FnMut(f64) -> f64, s: f64| [u(s), u(s), u(s)];
        let fresh = u(1.0) > 0.5;
        let xi = if fresh { [0.0; 3] } else { v(&mut u, 2e-6) };
        PairInput {
            l,
            r2: norm2(l),
            ri,
            rj,
            dv: v(&mut u, 0.05),
            dv_pred: v(&mut u, 0.05),
            wi: v(&mut u, 100.0),
            wj: v(&mut u, 100.0),
            m_eff: EffectiveMass::new(3e-7 * (1.0 + 0.2 * u(1.0))),
            species: [0, 0],
            xi,
            roll: if fresh { [0.0; 3] } else { v(&mut u, 1e-9) },
        }
    }

    fn same(a: V3, b: V3) -> bool {
        a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    /// Every lane of a full and of a partial batch gives the bits of the law applied to that
    /// pair alone (forces, torque terms, stiffness, energy and both updated histories).
    fn lanes_match_pairs<L: ContactLaw>(law: &L, seed: u64) {
        let (shear, dt) = (10.0, 2e-6);
        let mut rng = Rng::new(seed);
        for filled in [LANES, 3, 1] {
            let pairs: Vec<PairInput> = (0..filled).map(|_| random_pair(&mut rng)).collect();
            let mut kin = KinematicsLanes::default();
            for (k, p) in pairs.iter().enumerate() {
                kin.set(k, p);
            }
            kin.pad(filled);
            let mut out = ResponseLanes::default();
            respond_lanes(law, &kin, shear, dt, &mut out);
            for (k, p) in pairs.iter().enumerate() {
                let (mut xi, mut roll) = (p.xi, p.roll);
                let one = kinematics(p, shear);
                let r: ContactResponse = law.respond(&one, dt, &mut xi, &mut roll);
                assert!(
                    same(get3(&out.force, k), r.force),
                    "force, lane {k} of {filled}"
                );
                assert!(same(get3(&out.lever, k), r.lever), "lever, lane {k}");
                assert!(same(get3(&out.xi, k), xi) && same(get3(&out.roll, k), roll));
                assert_eq!(
                    out.normal_stiffness[k].to_bits(),
                    r.normal_stiffness.to_bits()
                );
                assert_eq!(out.elastic_energy[k].to_bits(), r.elastic_energy.to_bits());
                assert_eq!(out.n_y[k].to_bits(), one.n[1].to_bits());
                assert_eq!(out.overlap[k].to_bits(), one.overlap.to_bits());
                assert!(one.overlap > 0.0 && r.force != [0.0; 3]);
            }
        }
    }

    #[test]
    fn a_batch_gives_the_bits_of_the_law_pair_by_pair() {
        let (tangential, rolling) = (
            CoulombSpring { friction: 0.5 },
            RollingResistance { friction: 0.1 },
        );
        let linear = LinearSpringDashpot::new(1e4, 0.5, 0.5, 0.5);
        let hertz = HertzMindlin::new(5e7, 0.24, 0.5);
        lanes_match_pairs(
            &Composed::<_, true> {
                normal: linear,
                tangential,
                rolling,
            },
            1,
        );
        lanes_match_pairs(
            &Composed::<_, false> {
                normal: hertz,
                tangential,
                rolling,
            },
            2,
        );
    }
}
