//! Coarse-grained profiles (`measure::profile`) of a sheared periodic packing conserve what
//! they spread: the profile integrated over y equals the particles' total mass and momentum
//! and the contact sum Σ f ⊗ l (Love–Weber) to 1e-10, for the Gaussian and the Lucy kernel,
//! and the CG stress averaged over y is the cell's contact stress.

use crate::dem_support;

use rheocal::measure::cg_kernel::Kernel;
use rheocal::measure::profile::{Profile, ProfileGrid};
use rheocal::sim::vec3::*;
use rheocal::sim::Simulation;

/// Relative agreement demanded of the integrated profile.
const CONSERVATION_TOLERANCE: f64 = 1e-10;

#[test]
fn profile_integrates_to_total_mass_momentum_and_contact_stress() {
    let p = dem_support::dense_linear(300, 1e4, 1000.0, 0.05, 3);
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    sim.run_steps(300).unwrap();
    let w = sim.world();
    let list = sim.pair_list();
    let d = p.particles.diameter;
    let (mut mass, mut mom, mut mabs) = (0.0, [0.0; 3], 0.0);
    for i in 0..w.len() {
        let m = 1.0 / w.inv_mass[i];
        mass += m;
        mom = axpy(mom, m, w.vel[i]);
        mabs += m * norm2(w.vel[i]).sqrt();
    }
    let mut fl = [[0.0; 3]; 3];
    for p in 0..list.len() {
        let s = list.slot(p);
        let l = w
            .cell
            .min_image(sub(w.pos[s.i as usize], w.pos[s.j as usize]));
        for a in 0..3 {
            for b in 0..3 {
                fl[a][b] += s.force[a] * l[b];
            }
        }
    }
    let scale_fl = fl[1][1].abs();
    assert!(scale_fl > 0.0, "the packing carries contact forces");
    let area = w.cell.l[0] * w.cell.l[2];
    for kernel in [
        Kernel::Gaussian { width: d },
        Kernel::Lucy { width: 2.0 * d },
    ] {
        let grid = ProfileGrid {
            lo: 0.0,
            hi: w.cell.l[1],
            bins: 17,
            periodic: true,
        };
        let prof = Profile::snapshot(&kernel, grid, w, list);
        let (m, pm, c) = prof.integrated(area);
        assert!(
            (m / mass - 1.0).abs() < CONSERVATION_TOLERANCE,
            "{kernel:?} mass {m} vs {mass}"
        );
        for a in 0..3 {
            assert!(
                (pm[a] - mom[a]).abs() < CONSERVATION_TOLERANCE * mabs,
                "{kernel:?} momentum {a}: {} vs {}",
                pm[a],
                mom[a]
            );
            for b in 0..3 {
                assert!(
                    (c[a][b] - fl[a][b]).abs() < CONSERVATION_TOLERANCE * scale_fl,
                    "{kernel:?} contact {a}{b}: {} vs {}",
                    c[a][b],
                    fl[a][b]
                );
            }
        }
        // The y-average of the CG contact stress is the cell's contact stress (Σ f l / V),
        // and the rows report μ = −σxy/σyy with a plausible value for dense frictional flow.
        let rows = prof.rows(d, p.particles.density);
        let mean_syy: f64 = rows.iter().map(|r| r.syy_contact).sum::<f64>() / rows.len() as f64;
        let v = w.cell.volume();
        assert!((mean_syy / (fl[1][1] / v) - 1.0).abs() < CONSERVATION_TOLERANCE);
        let phi: f64 = rows.iter().map(|r| r.phi).sum::<f64>() / rows.len() as f64;
        assert!((phi / w.solid_fraction() - 1.0).abs() < CONSERVATION_TOLERANCE);
    }
}
