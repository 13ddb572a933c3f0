//! Shared scene builders for the DEM engine tests (plain `SimParams`, SI units).
#![allow(dead_code)]

use rheocal::sim::*;

/// Dense frictional spheres, linear springs: d = 1 mm, ρs = 2500, κ = kn/(P d), e = 0.5, μ = 0.5.
pub fn dense_linear(
    count: usize,
    kappa: f64,
    pressure: f64,
    inertial: f64,
    seed: u64,
) -> SimParams {
    use rheocal::sim::presets::*;
    dense_shear(
        count,
        linear_springs(kappa, pressure),
        pressure,
        inertial,
        seed,
    )
}

/// Average of μ, φ, σyy and I over the samples past `from_strain`.
pub struct ShearMeans {
    pub mu: f64,
    pub mu_err: f64,
    pub phi: f64,
    pub syy: f64,
    pub syy_err: f64,
    pub inertial: f64,
    pub coordination: f64,
    pub samples: usize,
}

/// Mean and a standard error from `blocks` consecutive block means.
pub fn block_mean(x: &[f64], blocks: usize) -> (f64, f64) {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    let per = x.len() / blocks;
    let bm: Vec<f64> = (0..blocks)
        .map(|b| x[b * per..(b + 1) * per].iter().sum::<f64>() / per as f64)
        .collect();
    let bmean = bm.iter().sum::<f64>() / blocks as f64;
    let var = bm.iter().map(|v| (v - bmean).powi(2)).sum::<f64>() / (blocks as f64 - 1.0);
    (m, (var / blocks as f64).sqrt())
}

pub fn shear_means(samples: &[Sample], from_strain: f64, d: f64, rho: f64) -> ShearMeans {
    let s: Vec<&Sample> = samples.iter().filter(|s| s.strain > from_strain).collect();
    let mu: Vec<f64> = s.iter().map(|x| x.friction()).collect();
    let (mu_m, mu_err) = block_mean(&mu, 5);
    let n = s.len() as f64;
    let syy_series: Vec<f64> = s.iter().map(|x| x.stress()[1][1]).collect();
    let (syy, syy_err) = block_mean(&syy_series, 5);
    ShearMeans {
        mu: mu_m,
        mu_err,
        phi: s.iter().map(|x| x.solid_fraction).sum::<f64>() / n,
        syy,
        syy_err,
        inertial: s[0].shear_rate * d / (syy / rho).sqrt(),
        coordination: s.iter().map(|x| x.coordination).sum::<f64>() / n,
        samples: s.len(),
    }
}

/// A two-sphere world in a large periodic box (no shear), spheres of diameter d at rest.
pub fn pair_world(
    d: f64,
    box_diameters: f64,
    density: f64,
    pos: [[f64; 3]; 2],
) -> rheocal::sim::world::World {
    let l = box_diameters * d;
    let cell = rheocal::sim::cell::LeesEdwardsCell {
        l: [l, l, l],
        offset: 0.0,
    };
    rheocal::sim::world::World::new(cell, pos.to_vec(), vec![0.5 * d, 0.5 * d], density)
}

/// Parameters for a binary collision test with a linear law.
pub fn binary_linear(
    kn: f64,
    e: f64,
    mu: f64,
    kt_ratio: f64,
    gt_ratio: f64,
    fraction: f64,
) -> SimParams {
    let mut p = dense_linear(2, 1e4, 1000.0, 0.0, 1);
    p.contact.model = ElasticModel::Linear {
        kn,
        tangential_ratio: kt_ratio,
        tangential_damping_ratio: gt_ratio,
    };
    p.contact.restitution = e;
    p.contact.friction = mu;
    p.control.shear_rate = 0.0;
    p.control.target = Target::SolidFraction(0.01);
    p.run.timestep_fraction = fraction;
    p
}

/// Step until the pair has touched and separated again; returns the steps spent in contact.
pub fn collide(sim: &mut Simulation, max_steps: u64) -> u64 {
    let mut touching = 0;
    let mut seen = false;
    for _ in 0..max_steps {
        sim.run_steps(1).unwrap();
        let w = sim.world();
        let dd = w.cell.min_image([
            w.pos[0][0] - w.pos[1][0],
            w.pos[0][1] - w.pos[1][1],
            w.pos[0][2] - w.pos[1][2],
        ]);
        let r = (dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]).sqrt();
        if r < w.radius[0] + w.radius[1] {
            touching += 1;
            seen = true;
        } else if seen {
            return touching;
        }
    }
    panic!("no complete collision within {max_steps} steps");
}
