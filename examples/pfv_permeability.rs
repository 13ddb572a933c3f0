//! Timings of the PFV permeability of a random packing (triangulation, conductances,
//! factorisation + first solve, a later solve) beside Yade's figures of issue 19 (Yade
//! 2023.02a, one core, N ≈ 1900: 0.1–0.17 s mesh + conductances, 0.11–0.15 s assembly +
//! factorisation + first solve, 2–6 ms a later solve), and the unit check (mm vs m).
//!
//! `cargo run --release --example pfv_permeability [N] [--rounds R]` (default 1900 grains, each
//! stage's best of 5 rounds).
//! `cargo run --release --example pfv_permeability N --write DIR` writes the same packing as
//! `DIR/packing.csv` (x,y,z,r in m, 17 significant digits) and its flow scene `DIR/scene.toml`
//! (η = 1e-3 Pa·s, Δp = 1000 Pa) for `rheocal permeability` and the Yade peer
//! (`peers/yade/`), and exits.

use rheocal::sim::fluid::pfv::domain::{Axis, BoxDomain};
use rheocal::sim::fluid::pfv::permeability::{mesh_network, permeability};
use rheocal::sim::fluid::pfv::solve::PressureSolver;
use rheocal::sim::state::box_packing::box_packing;
use std::time::Instant;

/// The packing CSV and the flow scene of `rheocal permeability` in `dir`.
fn write_scene(dir: &str, x: &[[f64; 3]], r: &[f64], d: &BoxDomain) -> std::io::Result<()> {
    use std::fmt::Write;
    std::fs::create_dir_all(dir)?;
    let mut csv = String::from("x,y,z,r\n");
    for (p, r) in x.iter().zip(r) {
        let _ = writeln!(csv, "{:e},{:e},{:e},{:e}", p[0], p[1], p[2], r);
    }
    std::fs::write(format!("{dir}/packing.csv"), csv)?;
    let scene = format!(
        "# {} grains from box_packing (seed 11), written by examples/pfv_permeability.rs\n\
         [particles]\nfrom_file = \"packing.csv\"\nfixed = true\n\n\
         [cell]\nkind = \"box\"\nbounds = [[{:e}, {:e}, {:e}], [{:e}, {:e}, {:e}]]\n\n\
         [fluid]\nviscosity = 1.0e-3\ndensity = 1000.0\n\n\
         [pfv]\npressure_drop = 1000.0\n",
        x.len(),
        d.lo[0],
        d.lo[1],
        d.lo[2],
        d.hi[0],
        d.hi[1],
        d.hi[2]
    );
    std::fs::write(format!("{dir}/scene.toml"), scene)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1900);
    let write = args
        .iter()
        .position(|a| a == "--write")
        .and_then(|i| args.get(i + 1));
    // Mean diameter 1 mm, φ ≈ 0.55: a cube of side (n π/6 / 0.55)^(1/3) mm.
    let side = 1e-3 * (n as f64 * std::f64::consts::PI / 6.0 / 0.55).cbrt();
    let d = BoxDomain {
        lo: [0.0; 3],
        hi: [side; 3],
    };
    let (x, r) = box_packing(n, 0.55, 0.2, d.lo, d.hi, 11);
    if let Some(dir) = write {
        if let Err(e) = write_scene(dir, &x, &r, &d) {
            eprintln!("error: {dir}: {e}");
            std::process::exit(2);
        }
        println!("{dir}/packing.csv and {dir}/scene.toml: {n} grains, box side {side:e} m");
        return;
    }
    let rounds: usize = args
        .iter()
        .position(|a| a == "--rounds")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    // Each stage's best (minimum) over `rounds` whole runs: the machine is shared and noisy.
    let mut best = [f64::INFINITY; 6];
    let mut p = None;
    let mut factor_len = 0;
    for _ in 0..rounds.max(1) {
        let q = permeability(&x, &r, &d, Axis::X, 1e-3, 1000.0).expect("solves");
        for (b, t) in best
            .iter_mut()
            .zip([q.mesh_s, q.conductance_s, q.factor_s, q.solve_s])
        {
            *b = b.min(t);
        }
        // Later solves on the same factorisation (the step of a coupled run), and a numeric
        // refactorisation (new conductances on the same mesh).
        let m = mesh_network(&x, &r, &d, Axis::X, 1e-3).expect("meshes");
        let mut s = PressureSolver::new(&m.net).expect("factorises");
        factor_len = s.factor_len();
        let mut pr = vec![0.0; m.net.pores()];
        for _ in 0..20 {
            let t = Instant::now();
            s.solve(&m.net, 1000.0, 0.0, None, &mut pr);
            best[4] = best[4].min(t.elapsed().as_secs_f64());
        }
        for _ in 0..5 {
            let t = Instant::now();
            s.refactor(&m.net).expect("refactorises");
            best[5] = best[5].min(t.elapsed().as_secs_f64());
        }
        p = Some(q);
    }
    let p = p.expect("one round");
    println!(
        "N = {n}: {} pores, {} facets, {} throats, {factor_len} factor values; k = {:.6e} m², k/k_KC = {:.3}, in/out − 1 = {:.1e}",
        p.pores,
        p.facets,
        p.throats,
        p.k,
        p.k / p.kozeny_carman(),
        p.flux_in / p.flux_out - 1.0
    );
    let [mesh, cond, factor, first, later, refactor] = best;
    println!(
        "seconds (best of {rounds}): mesh {mesh:.4}, conductances {cond:.4}, mesh + conductances {:.4} (Yade 0.10–0.17), factorisation {factor:.4} + first solve {first:.4} = {:.4} (Yade 0.11–0.15), later solve {later:.5} (Yade 0.002–0.006), refactorisation {refactor:.5}",
        mesh + cond,
        factor + first,
    );
    let xm: Vec<[f64; 3]> = x.iter().map(|p| p.map(|v| v * 1e3)).collect();
    let rm: Vec<f64> = r.iter().map(|v| v * 1e3).collect();
    let dm = BoxDomain {
        lo: [0.0; 3],
        hi: [side * 1e3; 3],
    };
    let q = permeability(&xm, &rm, &dm, Axis::X, 1e-3, 1000.0).expect("solves");
    println!(
        "unit check: k(mm)·1e-6 / k(m) − 1 = {:.2e}",
        q.k * 1e-6 / p.k - 1.0
    );
}
