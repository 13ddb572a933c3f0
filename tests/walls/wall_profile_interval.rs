//! A wall cell's coarse-grained profile taken once per sample (the default since the profiles
//! cost what they are worth) against ten snapshots per sample of the same run: the steady
//! averages of vx, φ, σxy and σyy agree within the error bar of their difference in the
//! interior rows. The ten snapshots are taken closer together than the flow decorrelates, so
//! they buy little: the one-snapshot error bar is less than twice the ten-snapshot one.

use rheocal::measure::cg_kernel::Kernel;
use rheocal::measure::profile::ProfileRow;
use rheocal::measure::wall_profiles::ProfileRecorder;
use rheocal::sim::neighbour::PairList;
use rheocal::sim::walls::WallLayout;
use rheocal::sim::world::World;
use rheocal::sim::{Sample, ShearObserver, ShearPlan, SimError, Simulation};
use std::path::Path;

const D: f64 = 1.0e-3;
const RHO: f64 = 2500.0;
const SNAPSHOTS: u64 = 10;
const SAMPLE_STRAIN: f64 = 0.02;
const STEADY: f64 = 1.0;

/// Two recorders on one run: every snapshot, and the one at each sample only.
struct Both {
    lay: WallLayout,
    every: ProfileRecorder,
    at_sample: ProfileRecorder,
}

impl ShearObserver for Both {
    fn snapshot(&mut self, w: &World, list: &PairList) {
        self.every.snapshot(w, list, &self.lay);
    }
    fn sample(&mut self, s: &Sample, sim: &Simulation) -> Result<(), SimError> {
        self.at_sample
            .snapshot(sim.world(), sim.pair_list(), &self.lay);
        self.every.close_sample(s.strain);
        self.at_sample.close_sample(s.strain);
        Ok(())
    }
}

fn prepared() -> Simulation {
    let scene = r#"
[particles]
count = 400
diameter = 1.0e-3
polydispersity = 0.1
density = 2500.0
[contact]
model = "linear"
stiffness_ratio = 1.0e4
restitution = 0.5
friction = 0.5
[cell]
kind = "wall-shear"
gap = 8.0
size_xz = [7.0, 7.0]
[control]
wall_velocity = 0.1
pressure = 100.0
[run]
strain = 4.0
sample_strain = 0.02
seed = 3
threads = 1
"#;
    let s = rheocal::scene::parse(scene, "walls.toml", Path::new("."))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(s.params()).unwrap();
    sim.prepare().unwrap();
    sim
}

/// The four quantities compared, per row.
fn values(r: &ProfileRow) -> [f64; 4] {
    [r.vx, r.phi, r.sxy, r.syy]
}

#[test]
fn one_profile_snapshot_per_sample_averages_to_the_ten_snapshot_profile() {
    let mut sim = prepared();
    let lay = sim.wall_layout().unwrap();
    let kernel = Kernel::Gaussian { width: D };
    let rec = || ProfileRecorder::new(kernel, 0.25 * D, &lay, sim.world());
    let mut obs = Both {
        lay,
        every: rec(),
        at_sample: rec(),
    };
    let plan = ShearPlan {
        strain: 4.0,
        sample_strain: SAMPLE_STRAIN,
        checkpoint_strain: f64::INFINITY,
        snapshots: SNAPSHOTS,
    };
    sim.shear(&plan, &mut obs).unwrap();
    let steady = |r: &ProfileRecorder| -> Vec<Vec<ProfileRow>> {
        r.snapshots
            .iter()
            .filter(|(s, _)| *s >= STEADY)
            .map(|(_, p)| r.gap_rows(p, D, RHO))
            .collect()
    };
    let (a, b) = (steady(&obs.at_sample), steady(&obs.every));
    assert!(a.len() >= 100, "{} steady samples", a.len());
    assert_eq!(a.len(), b.len());
    // The interior: rows more than two diameters from both ends of the gap rows, present in
    // every sample of both recorders.
    let rows = a.iter().chain(&b).map(|s| s.len()).min().unwrap();
    let interior = 8..rows.saturating_sub(8);
    assert!(interior.len() >= 6, "{rows} rows");
    let blocks = 10;
    let per_block = a.len() / blocks;
    let (mut compared, mut within, mut worst) = (0, 0, 0.0f64);
    let (mut se_one, mut se_ten) = (0.0, 0.0);
    for row in interior {
        for q in 0..4 {
            // Block means of the one-snapshot value, the ten-snapshot value and their
            // difference; the error bars are the block standard errors.
            let block = |f: &dyn Fn(usize) -> f64| -> Vec<f64> {
                (0..blocks)
                    .map(|k| {
                        (k * per_block..(k + 1) * per_block).map(f).sum::<f64>() / per_block as f64
                    })
                    .collect()
            };
            let se = |v: &[f64]| {
                let m = v.iter().sum::<f64>() / v.len() as f64;
                (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() * (v.len() - 1)) as f64)
                    .sqrt()
            };
            let one = block(&|k| values(&a[k][row])[q]);
            let ten = block(&|k| values(&b[k][row])[q]);
            let diff: Vec<f64> = one.iter().zip(&ten).map(|(x, y)| x - y).collect();
            let mean_diff = diff.iter().sum::<f64>() / blocks as f64;
            let z = mean_diff.abs() / se(&diff).max(1e-300);
            assert!(
                se(&diff) > 0.0,
                "row {row} quantity {q}: the two recorders are the same"
            );
            compared += 1;
            within += (z < 2.5) as usize;
            worst = worst.max(z);
            se_one += se(&one) / se(&ten).max(1e-300);
            se_ten += 1.0;
        }
    }
    assert!(
        within as f64 >= 0.9 * compared as f64 && worst < 4.5,
        "{within} of {compared} differences within 2.5 error bars, worst {worst:.2}"
    );
    let ratio = se_one / se_ten;
    println!(
        "{within} of {compared} differences within 2.5 error bars, worst {worst:.2}; one-snapshot error bar {ratio:.2} × the ten-snapshot one"
    );
    assert!(
        ratio < 2.0,
        "the one-snapshot error bar is {ratio:.2} × the ten-snapshot one"
    );
}
