//! Touching pairs in batches of `LANES`, laid out lane by lane (structure of arrays), so that
//! the contact law runs on several contacts at once: the compiler turns the lane loop into
//! vector instructions, and even where it cannot, the contacts' long dependency chains
//! (square roots and divisions in the normal and in the rotation and cap of the tangential
//! spring) are independent and overlap. Each lane computes exactly what the law computes for
//! one pair, so the results are the same bits as one pair at a time.

use super::contact::{ContactLaw, EffectiveMass, PairKinematics};
use super::vec3::V3;

/// Contacts per batch.
pub const LANES: usize = 8;

/// Lane-major storage of one f64 per lane.
type L1 = [f64; LANES];
/// Lane-major storage of a vector per lane (component, lane).
type L3 = [[f64; LANES]; 3];

#[inline(always)]
fn get3(a: &L3, k: usize) -> V3 {
    [a[0][k], a[1][k], a[2][k]]
}
#[inline(always)]
fn set3(a: &mut L3, k: usize, v: V3) {
    a[0][k] = v[0];
    a[1][k] = v[1];
    a[2][k] = v[2];
}

/// The inputs of a batch: each lane's kinematics and its tangential and rolling histories.
#[derive(Clone, Copy)]
pub struct KinematicsLanes {
    n: L3,
    overlap: L1,
    vn: L1,
    v_rel: L3,
    w_rel: L3,
    m: L1,
    sqrt_m: L1,
    r_eff: L1,
    ri: L1,
    rj: L1,
    species: [[u8; 2]; LANES],
    xi: L3,
    roll: L3,
}

/// The outputs of a batch: each lane's force, torque terms and updated histories.
#[derive(Clone, Copy)]
pub struct ResponseLanes {
    pub force: L3,
    pub lever: L3,
    pub rolling: L3,
    pub normal_stiffness: L1,
    pub elastic_energy: L1,
    pub xi: L3,
    pub roll: L3,
}

impl Default for KinematicsLanes {
    fn default() -> Self {
        let z1 = [0.0; LANES];
        let z3 = [z1; 3];
        KinematicsLanes {
            n: z3,
            overlap: z1,
            vn: z1,
            v_rel: z3,
            w_rel: z3,
            m: z1,
            sqrt_m: z1,
            r_eff: z1,
            ri: z1,
            rj: z1,
            species: [[0; 2]; LANES],
            xi: z3,
            roll: z3,
        }
    }
}

impl Default for ResponseLanes {
    fn default() -> Self {
        let z1 = [0.0; LANES];
        let z3 = [z1; 3];
        ResponseLanes {
            force: z3,
            lever: z3,
            rolling: z3,
            normal_stiffness: z1,
            elastic_energy: z1,
            xi: z3,
            roll: z3,
        }
    }
}

impl KinematicsLanes {
    /// Put one pair into lane k.
    #[inline(always)]
    pub fn set(&mut self, k: usize, p: &PairKinematics, xi: V3, roll: V3) {
        set3(&mut self.n, k, p.n);
        self.overlap[k] = p.overlap;
        self.vn[k] = p.vn;
        set3(&mut self.v_rel, k, p.v_rel);
        set3(&mut self.w_rel, k, p.w_rel);
        self.m[k] = p.m_eff.m;
        self.sqrt_m[k] = p.m_eff.sqrt_m;
        self.r_eff[k] = p.r_eff;
        self.ri[k] = p.radii[0];
        self.rj[k] = p.radii[1];
        self.species[k] = p.species;
        set3(&mut self.xi, k, xi);
        set3(&mut self.roll, k, roll);
    }

    /// Fill lanes `from..LANES` with copies of lane 0 (a partial batch computes whole lanes;
    /// the copies are discarded).
    #[inline(always)]
    pub fn pad(&mut self, from: usize) {
        for k in from..LANES {
            let (p, xi, roll) = (self.get(0), get3(&self.xi, 0), get3(&self.roll, 0));
            self.set(k, &p, xi, roll);
        }
    }

    /// Lane k's unit normal.
    #[inline(always)]
    pub fn normal(&self, k: usize) -> V3 {
        get3(&self.n, k)
    }

    #[inline(always)]
    fn get(&self, k: usize) -> PairKinematics {
        PairKinematics {
            n: get3(&self.n, k),
            overlap: self.overlap[k],
            vn: self.vn[k],
            v_rel: get3(&self.v_rel, k),
            w_rel: get3(&self.w_rel, k),
            m_eff: EffectiveMass {
                m: self.m[k],
                sqrt_m: self.sqrt_m[k],
            },
            r_eff: self.r_eff[k],
            radii: [self.ri[k], self.rj[k]],
            species: self.species[k],
        }
    }
}

/// Run the law on every lane: `out` lane k is `law.respond` of input lane k.
#[inline(always)]
pub fn respond_lanes<L: ContactLaw>(
    law: &L,
    kin: &KinematicsLanes,
    dt: f64,
    out: &mut ResponseLanes,
) {
    for k in 0..LANES {
        let p = kin.get(k);
        let mut xi = get3(&kin.xi, k);
        let mut roll = get3(&kin.roll, k);
        let r = law.respond(&p, dt, &mut xi, &mut roll);
        set3(&mut out.force, k, r.force);
        set3(&mut out.lever, k, r.lever);
        set3(&mut out.rolling, k, r.rolling);
        out.normal_stiffness[k] = r.normal_stiffness;
        out.elastic_energy[k] = r.elastic_energy;
        set3(&mut out.xi, k, xi);
        set3(&mut out.roll, k, roll);
    }
}
