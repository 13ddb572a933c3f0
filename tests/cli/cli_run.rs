//! `rheocal run` end to end on a CI-sized scene (a few hundred frictional spheres at
//! I = 0.05, a few strain units): the summary must hold the imposed pressure and inertial
//! number, a friction coefficient in the published range, positive error bars smaller than
//! the values, and describe itself; the time series must hold one row per sample.
//!
//! Published range: for dense 3-D frictional spheres (interparticle friction 0.5, rigid
//! limit κ ≥ 1e4), μ(I) = μs + (μ2 − μs)/(1 + I0/I) with μs = tan 20.9° = 0.382,
//! μ2 = tan 32.76° = 0.643, I0 = 0.279 (Jop, Forterre & Pouliquen 2006, Nature 441; sheet
//! `research/laws.md`) gives μ(0.05) = 0.422; 3-D DEM of frictional spheres lies within
//! ±0.05 of that curve at I ≈ 0.05 (GDR MiDi 2004, Eur. Phys. J. E 14; da Cruz et al.
//! 2005 for the 2-D analogue), so with a few hundred grains we accept μ in [0.36, 0.50].
//! φ of such flows at I = 0.05 is 0.56–0.60 (GDR MiDi 2004, Φ(I) ≈ Φmax − ΔΦ·I with
//! Φmax ≈ 0.6): we accept [0.53, 0.62].

use crate::common;
use common::{grains, num, read_json, run, summary, tmp};

const I_IMPOSED: f64 = 0.05;
const P_IMPOSED: f64 = 1000.0;

fn scene_text() -> String {
    grains(300)
        + &format!(
            r#"[control]
inertial_number = {I_IMPOSED}
pressure = {P_IMPOSED}
[run]
strain = 6.0
steady_strain = "auto"
timestep_fraction = 0.05
sample_strain = 0.01
seed = 3
"#
        )
}

#[test]
fn ci_sized_dense_shear_gives_published_rheology() {
    let dir = tmp("cli_run_ci");
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, scene_text()).unwrap();
    let out = dir.join("out");
    let o = run(&scene, &out, &["--quiet"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "stdout {}\nstderr {}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let s = summary(&out);
    let f = |k: &str| num(&s, k);
    eprintln!(
        "mu = {} ± {}, I = {} ± {}, P = {} ± {}, phi = {} ± {}, Theta = {}, Z = {}, blocks {} of {} strain, {} particle-steps/s",
        f("mu"), f("mu_err"), f("I"), f("I_err"), f("P"), f("P_err"), f("phi"), f("phi_err"), f("Theta"),
        f("coordination"), f("n_blocks"), f("block_strain"), f("particle_steps_per_s")
    );
    // Every value positive with an error bar smaller than itself.
    for k in ["mu", "I", "phi", "P", "Theta", "coordination"] {
        let (v, e) = (f(k), f(&format!("{k}_err")));
        assert!(v > 0.0 && e > 0.0 && e < v, "{k} = {v} ± {e}");
    }
    // The barostat holds σyy at the imposed pressure within a few %: its feedback pins the
    // long-time mean far better than the block error bar (which sees the 60 % instantaneous
    // fluctuations of 300 grains) suggests.
    assert!(
        (f("P") / P_IMPOSED - 1.0).abs() < 0.05,
        "P = {} ± {}",
        f("P"),
        f("P_err")
    );
    assert!(f("P_err") < 0.15 * P_IMPOSED, "P_err = {}", f("P_err"));
    // The measured I = γ̇ d/√(P/ρs) matches the imposed one within its error (plus 2 % for P).
    assert!(
        (f("I") - I_IMPOSED).abs() < 3.0 * f("I_err") + 0.02 * I_IMPOSED,
        "I = {} ± {}",
        f("I"),
        f("I_err")
    );
    assert!((0.36..=0.50).contains(&f("mu")), "mu = {}", f("mu"));
    assert!((0.53..=0.62).contains(&f("phi")), "phi = {}", f("phi"));
    // Dense flow: a connected contact network, coordination between 2 and 6.
    assert!((2.0..6.0).contains(&f("coordination")));
    // Without rattlers every kept grain has ≥ 2 contacts, so Z* ≥ 2; peeling grains of 0 or
    // 1 contacts off a network with Z ≥ 2 cannot lower its mean, so Z* ≥ Z; and a dense flow
    // keeps a backbone (rattler fraction below one half; ~10–30 % in sheared frictional
    // spheres).
    let (z, z_star, rattlers) = (
        f("coordination"),
        f("coordination_nonrattler"),
        f("rattler_fraction"),
    );
    assert!(
        z_star >= 2.0 && z_star >= z && z_star < 6.0,
        "Z = {z}, Z* = {z_star}"
    );
    assert!(rattlers > 0.0 && rattlers < 0.5, "rattlers {rattlers}");
    assert!(f("coordination_nonrattler_err") > 0.0);
    // Shear steps: strain / (γ̇ Δt) to within one step per sample.
    let steps = 6.0 / (f("shear_rate") * f("timestep"));
    assert!(
        (f("steps") / steps - 1.0).abs() < 0.01,
        "steps {} vs {steps}",
        f("steps")
    );
    assert!(f("particle_steps_per_s") > 0.0 && f("wall_s") > 0.0 && f("prep_wall_s") >= 0.0);
    assert_eq!(f("particles"), 300.0);
    // Provenance.
    assert_eq!(s["seed"].as_u64(), Some(3));
    assert_eq!(s["version"].as_str(), Some(env!("CARGO_PKG_VERSION")));
    let hash = s["scene_hash"].as_str().unwrap();
    assert_eq!(hash.len(), 16);
    let ts = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    // Header first (pandas.read_csv takes line 1 as the header); provenance beside it.
    assert!(ts.starts_with("strain,"), "{}", ts.lines().next().unwrap());
    let meta = std::fs::read_to_string(out.join("timeseries.csv.meta.json")).unwrap();
    assert!(meta.contains(hash), "{meta}");
    let rows = ts.lines().count() - 1;
    assert!(
        (595..=602).contains(&rows),
        "{rows} samples for strain 6 at 0.01"
    );
    for svg in ["timeseries.svg", "pressure.svg"] {
        let text = std::fs::read_to_string(out.join(svg)).unwrap();
        assert!(
            text.starts_with("<svg") && text.contains("steady window"),
            "{svg}"
        );
    }
    let resolved = read_json(&out.join("scene.resolved.json"));
    assert_eq!(resolved["scene_hash"].as_str(), Some(hash));
}

#[test]
fn a_refused_scene_exits_2_before_running() {
    let dir = tmp("cli_run_bad");
    let scene = dir.join("scene.toml");
    std::fs::write(
        &scene,
        scene_text().replace("restitution = 0.5", "restitution = 1.3"),
    )
    .unwrap();
    let o = run(&scene, &dir.join("out"), &["--quiet"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr.contains("contact.restitution must be in (0, 1], got 1.3"),
        "{stderr}"
    );
    assert!(
        !dir.join("out").exists(),
        "nothing may be written for a refused scene"
    );
}

/// The run of issue 18 in small: I = 5 requested at P = 1000 Pa, far beyond what the
/// barostat can hold (a dilute gas). It exits 0, so only its record can say it failed.
#[test]
fn a_failed_run_says_so_in_its_quality_with_the_numbers_behind_it() {
    let dir = tmp("cli_run_failed");
    let scene = dir.join("scene.toml");
    let text = scene_text()
        .replace("inertial_number = 0.05", "inertial_number = 5.0")
        .replace("strain = 6.0", "strain = 3.0");
    std::fs::write(&scene, text).unwrap();
    let out = dir.join("out");
    let o = run(&scene, &out, &["--quiet"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{stderr}");
    let s = summary(&out);
    let label = s["quality"].as_str().unwrap();
    eprintln!(
        "quality {label}, I = {}, P = {}",
        num(&s, "I"),
        num(&s, "P")
    );
    let reasons = s["quality_reasons"].as_array().unwrap();
    let codes: Vec<&str> = reasons
        .iter()
        .map(|r| r["code"].as_str().unwrap())
        .collect();
    assert_eq!(label, codes.join(";"));
    // The measured I is far from 5: the record is not at the requested point.
    assert!(num(&s, "I") < 2.5, "I = {}", num(&s, "I"));
    let i = reasons
        .iter()
        .find(|r| r["code"] == "inertial_number_off_target")
        .unwrap_or_else(|| panic!("{label}"));
    let miss = (num(&s, "I") - 5.0).abs() / 5.0;
    assert!((num(&i["figures"], "relative_miss") / miss - 1.0).abs() < 1e-12);
    assert_eq!(num(&i["figures"], "tolerance"), 0.1);
    // σyy ends two orders of magnitude above the target (13 000 % with seed 3).
    let pr = reasons
        .iter()
        .find(|r| r["code"] == "pressure_off_target")
        .unwrap_or_else(|| panic!("{label}"));
    let miss = (num(&s, "P") - P_IMPOSED).abs() / P_IMPOSED;
    assert!(miss > 10.0, "P = {}", num(&s, "P"));
    assert!((num(&pr["figures"], "relative_miss") / miss - 1.0).abs() < 1e-12);
    assert!(stderr.contains(&format!("quality {label}")), "{stderr}");
    // The sign convention of N1 and N2 is stated beside the numbers.
    let n = s["normal_stress_definitions"].as_str().unwrap();
    assert!(
        n.contains("N1 = sigma_xx - sigma_yy") && n.contains("compression positive"),
        "{n}"
    );
    // Every autocorrelation warning names its observable and quotes the window-check numbers.
    for u in s["window_checks"]["unresolved"].as_array().unwrap() {
        let w = format!(
            "the autocorrelation time of {} is not resolved: Sokal's window 6 τ_int = {:.3} strain",
            u["observable"].as_str().unwrap(),
            num(u, "needed_window_strain")
        );
        assert!(s["warnings"].to_string().contains(&w), "{w}");
        assert!(num(u, "needed_window_strain") > num(u, "max_window_strain"));
    }
}
