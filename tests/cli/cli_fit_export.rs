//! The calibration chain through the CLI: `fit --out PARAMS.toml` (the record: values,
//! errors, the data's SHA-256), `export` of it, `--fix-from` to fit α of μ_eff(I, Pg*)
//! with μ(I) held, the joint μ(I) + Φ(I) fit, and the `--compare` ranking.

use crate::cli_fit_support;

use cli_fit_support::{fit_json, hm_csv, param, rheocal, scratch, write_law_csv, JOP};
use rheocal_calibrate::record::{sha256_hex, Record};
use rheocal_calibrate::synth::{geomspace, noisy, to_csv, Gaussian};
use rheocal_laws::registry::AnyLaw;

fn ok(args: &[&str]) -> String {
    let out = rheocal(args);
    assert!(
        out.status.success(),
        "rheocal {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn params_toml_records_the_fit_and_export_bakes_it_in() {
    let dir = scratch("record");
    let csv = write_law_csv(
        &dir,
        "jop.csv",
        "jop",
        &JOP,
        &[geomspace(1e-3, 1.0, 30)],
        &[0.004; 30],
        4,
    );
    let toml_path = dir.join("PARAMS.toml");
    let json = fit_json(&[
        csv.to_str().unwrap(),
        "--law",
        "jop",
        "--out",
        toml_path.to_str().unwrap(),
    ]);
    let rec = Record::parse(&std::fs::read_to_string(&toml_path).unwrap(), "PARAMS.toml").unwrap();
    assert_eq!(
        rec.fit.data_sha256,
        sha256_hex(&std::fs::read(&csv).unwrap())
    );
    assert_eq!(rec.fit.n_points, 30);
    assert_eq!(rec.law[0].name, "jop");
    // The fitted data's range is kept for the exported module; this CSV has no d, rho_s.
    let x = geomspace(1e-3, 1.0, 30);
    assert_eq!(
        (rec.law[0].x_min.clone(), rec.law[0].x_max.clone()),
        (vec![x[0]], vec![x[29]])
    );
    assert!(rec.fit.d.is_none() && rec.fit.rho_s.is_none());
    for p in &rec.law[0].param {
        let (v, se) = param(&json, &p.name);
        // Same numbers (serde_json's default float parser may land one ulp off).
        let same = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs();
        assert!(
            same(p.value, v) && same(p.stderr.unwrap(), se),
            "{}: {} {v}",
            p.name,
            p.value
        );
        let (lo, hi) = (p.ci95_lower.unwrap(), p.ci95_upper.unwrap());
        assert!(lo < v && v < hi, "{}: [{lo}, {hi}] around {v}", p.name);
    }
    assert_eq!(rec.fit.chi2_dof, json["chi2_dof"].as_f64().unwrap());

    let out = dir.join("c");
    ok(&[
        "export",
        toml_path.to_str().unwrap(),
        "--lang",
        "c",
        "--out",
        out.to_str().unwrap(),
    ]);
    let header = std::fs::read_to_string(out.join("jop.h")).unwrap();
    assert!(
        header.contains("double jop_eval(double i);")
            && header.contains("double jop_deriv(double i);")
    );
    let source = std::fs::read_to_string(out.join("jop.c")).unwrap();
    let mu_s = rec.law[0].param[0].value;
    assert!(
        source.contains(&format!("static const double JOP_MU_S = {mu_s:?};")),
        "{source}"
    );
    assert!(source.contains(&rec.fit.data_sha256));
    let toml_bytes = std::fs::read(&toml_path).unwrap();
    assert!(source.contains(&format!(
        "Calibration record: sha256 {}.",
        sha256_hex(&toml_bytes)
    )));
    let out = dir.join("f");
    ok(&[
        "export",
        toml_path.to_str().unwrap(),
        "--lang",
        "fortran",
        "--prefix",
        "glass",
        "--out",
        out.to_str().unwrap(),
    ]);
    let f90 = std::fs::read_to_string(out.join("glass.f90")).unwrap();
    assert!(
        f90.contains("module glass\n")
            && f90.contains("end module glass\n")
            && f90.contains("elemental function glass_eval(i)")
    );
}

/// `rheocal export INPUT --lang c --out DIR/o`, which must fail with exit code 2: its stderr.
fn export_c_refused(input: &std::path::Path, dir: &std::path::Path) -> String {
    let out = rheocal(&[
        "export",
        input.to_str().unwrap(),
        "--lang",
        "c",
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn export_given_a_csv_says_it_wants_a_params_toml() {
    let dir = scratch("export-csv");
    let csv = write_law_csv(
        &dir,
        "jop.csv",
        "jop",
        &JOP,
        &[geomspace(1e-3, 1.0, 5)],
        &[0.004; 5],
        1,
    );
    let err = export_c_refused(&csv, &dir);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("error: ") && err.contains("jop.csv is not a PARAMS.toml"),
        "{err}"
    );
}

#[test]
fn export_refuses_laws_it_cannot_write_and_bad_prefixes() {
    let dir = scratch("not-exportable");
    let phi = geomspace(0.05, 0.5, 20);
    let law = AnyLaw::build("zarraga", &[0.62]).unwrap();
    let sigma: Vec<f64> = phi.iter().map(|&p| 0.02 * law.eval(&[p])).collect();
    let csv = write_law_csv(&dir, "z.csv", "zarraga", &[0.62], &[phi], &sigma, 8);
    let toml_path = dir.join("z.toml");
    ok(&[
        "fit",
        csv.to_str().unwrap(),
        "--law",
        "zarraga",
        "--out",
        toml_path.to_str().unwrap(),
    ]);
    let err = export_c_refused(&toml_path, &dir);
    assert!(
        err.starts_with("error: law 'zarraga' cannot be exported yet (exportable: jop, hm,"),
        "{err}"
    );
    let out = rheocal(&[
        "export",
        toml_path.to_str().unwrap(),
        "--lang",
        "c",
        "--prefix",
        "9x",
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--prefix 9x: must be a letter"));
}

#[test]
fn alpha_of_mu_eff_is_fitted_with_mu_i_held_from_a_previous_calibration() {
    let dir = scratch("fix-from");
    // Dry records give μ(I); wet records (Pg* from 0 to 0.6) then give α alone.
    let i = geomspace(1e-3, 1.0, 30);
    let dry = write_law_csv(&dir, "dry.csv", "jop", &JOP, &[i.clone()], &[0.003; 30], 21);
    let mu_toml = dir.join("mu.toml");
    ok(&[
        "fit",
        dry.to_str().unwrap(),
        "--law",
        "jop",
        "--out",
        mu_toml.to_str().unwrap(),
    ]);
    let alpha = 0.86;
    let mut g = Gaussian::new(5);
    let pg: Vec<f64> = (0..30).map(|_| 0.6 * g.uniform()).collect();
    let wet = write_law_csv(
        &dir,
        "wet.csv",
        "mu-eff-pg",
        &[JOP[0], JOP[1], JOP[2], alpha],
        &[i, pg],
        &[0.003; 30],
        22,
    );
    let r = fit_json(&[
        wet.to_str().unwrap(),
        "--law",
        "mu-eff-pg",
        "--fix-from",
        mu_toml.to_str().unwrap(),
        "--free",
        "alpha",
    ]);
    assert_eq!(r["free"], serde_json::json!(["alpha"]));
    let (a, se) = param(&r, "alpha");
    assert!(
        (a - alpha).abs() < 3.0 * se && se < 0.05,
        "alpha {a} ± {se}"
    );
    assert_eq!(r["params"]["mu_s"]["status"], "fixed");
    // Jointly: all four free.
    let j = fit_json(&[
        wet.to_str().unwrap(),
        "--law",
        "mu-eff-pg",
        "--free",
        "alpha",
    ]);
    assert_eq!(j["free"].as_array().unwrap().len(), 4);
    let (aj, sej) = param(&j, "alpha");
    assert!((aj - alpha).abs() < 3.0 * sej, "joint alpha {aj} ± {sej}");
}

#[test]
fn joint_mu_and_phi_fit_shares_the_records() {
    let dir = scratch("joint");
    let i = geomspace(1e-3, 0.5, 25);
    let mu = noisy(
        &AnyLaw::build("jop", &JOP).unwrap(),
        &[i.clone()],
        &[0.003; 25],
        31,
    );
    let phi = noisy(
        &AnyLaw::build("phi-hyperbolic", &[0.583, 0.8]).unwrap(),
        &[i.clone()],
        &[0.002; 25],
        32,
    );
    let (mu_v, phi_v) = (mu.column("mu").unwrap(), phi.column("phi").unwrap());
    let mut text = String::from("I,mu,mu_err,phi,phi_err\n");
    for k in 0..25 {
        text += &format!("{:e},{:e},0.003,{:e},0.002\n", i[k], mu_v[k], phi_v[k]);
    }
    let csv = dir.join("both.csv");
    std::fs::write(&csv, text).unwrap();
    let r = fit_json(&[csv.to_str().unwrap(), "--law", "jop+phi-hyperbolic"]);
    assert_eq!(r["law"], "jop+phi-hyperbolic");
    assert_eq!(r["n_points"], 50);
    for (name, truth) in [
        ("jop.mu_s", JOP[0]),
        ("jop.I0", JOP[2]),
        ("phi-hyperbolic.phi_max", 0.583),
        ("phi-hyperbolic.a", 0.8),
    ] {
        let (v, se) = param(&r, name);
        assert!((v - truth).abs() < 3.0 * se, "{name}: {v} ± {se}");
    }
    // The two laws share no parameter: their cross-correlations vanish.
    let corr = r["correlation"].as_array().unwrap();
    assert!(corr[0][3].as_f64().unwrap().abs() < 1e-6);
    // The joint record exports one module per law.
    let toml_path = dir.join("both.toml");
    ok(&[
        "fit",
        csv.to_str().unwrap(),
        "--law",
        "jop+phi-hyperbolic",
        "--out",
        toml_path.to_str().unwrap(),
    ]);
    let out = dir.join("rs");
    ok(&[
        "export",
        toml_path.to_str().unwrap(),
        "--lang",
        "rust",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(out.join("jop.rs").exists() && out.join("phi_hyperbolic.rs").exists());
}

#[test]
fn compare_ranks_the_law_that_made_the_data_first() {
    let dir = scratch("compare");
    let csv = hm_csv(&dir, 12);
    let text = ok(&["fit", csv.to_str().unwrap(), "--compare", "jop,hm,barker"]);
    let first = text.lines().nth(1).unwrap();
    assert!(first.starts_with("hm "), "{text}");
    let out = rheocal(&[
        "fit",
        csv.to_str().unwrap(),
        "--compare",
        "jop,hm,barker",
        "--json",
    ]);
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows[0]["law"], "hm");
    assert_eq!(rows[0]["delta_aic"], 0.0);
    let weights: f64 = rows
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["weight"].as_f64().unwrap())
        .sum();
    assert!((weights - 1.0).abs() < 1e-12);
    assert!(rows[1]["delta_aic"].as_f64().unwrap() > 10.0, "{rows}");
    // The CSV helper keeps full precision: the file round-trips.
    let rec = rheocal_calibrate::data::Records::read(&csv).unwrap();
    assert_eq!(to_csv(&rec), std::fs::read_to_string(&csv).unwrap());
}

#[test]
fn mu_of_i_and_theta_needs_theta_c_held_and_then_recovers_mu_loc() {
    let dir = scratch("kim-kamrin");
    let n = 60;
    let i = geomspace(1e-3, 0.5, n);
    let mut g = Gaussian::new(17);
    let theta: Vec<f64> = (0..n).map(|_| 1e-4 * 1e4f64.powf(g.uniform())).collect();
    let truth = [JOP[0], JOP[1], JOP[2], 1.0, 1.5, 1.0 / 6.0];
    let law = AnyLaw::build("kim-kamrin", &truth).unwrap();
    let sigma: Vec<f64> = (0..n).map(|k| 0.01 * law.eval(&[i[k], theta[k]])).collect();
    let csv = write_law_csv(
        &dir,
        "kk.csv",
        "kim-kamrin",
        &truth,
        &[i, theta],
        &sigma,
        18,
    );
    // All free: θc^p and μ_loc trade off exactly, and the report says so.
    let free = fit_json(&[csv.to_str().unwrap(), "--law", "kim-kamrin", "--no-profile"]);
    assert_eq!(free["identifiable"], false);
    let w = cli_fit_support::warnings(&free);
    assert!(
        w.iter()
            .any(|s| s.starts_with("theta_c^p multiplies mu_loc(I)")),
        "{w:?}"
    );
    // θc held at its true value: μ_loc(I) and θn come back.
    let held = fit_json(&[
        csv.to_str().unwrap(),
        "--law",
        "kim-kamrin",
        "--fix",
        "theta_c=1",
    ]);
    // (μs and θn stay correlated near 0.99 on this design; the θc trade-off is gone.)
    let w = cli_fit_support::warnings(&held);
    assert!(!w.iter().any(|s| s.contains("theta_c")), "{w:?}");
    for (name, t) in [
        ("mu_s", truth[0]),
        ("mu_2", truth[1]),
        ("I0", truth[2]),
        ("theta_n", truth[4]),
    ] {
        let (v, se) = param(&held, name);
        assert!((v - t).abs() < 3.0 * se, "{name}: {v} ± {se} vs {t}");
    }
}

#[test]
fn compare_refuses_laws_of_different_quantities_and_writes_the_winner() {
    let dir = scratch("compare-out");
    let csv = hm_csv(&dir, 13);
    let c = csv.to_str().unwrap();
    let out = rheocal(&["fit", c, "--compare", "jop,phi-hyperbolic"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("error: --compare: Akaike weights rank laws of one quantity, but jop gives mu, phi-hyperbolic gives phi")
            && err.lines().count() == 1,
        "{err}"
    );
    let winner = dir.join("best.toml");
    let out = rheocal(&[
        "fit",
        c,
        "--compare",
        "jop,hm",
        "--json",
        "--no-plots",
        "--out",
        winner.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows[0]["law"], "hm");
    let (v, se) = (
        rows[0]["params"]["mu_s"]["value"].as_f64().unwrap(),
        rows[0]["params"]["mu_s"]["stderr"].as_f64().unwrap(),
    );
    assert!((v - 0.342).abs() < 3.0 * se, "{v} ± {se}");
    let rec = std::fs::read_to_string(&winner).unwrap();
    assert!(rec.contains("\"hm\""), "{rec}");
}
