//! `rheocal eval` end to end: JSON output for one- and two-argument laws against the
//! formula sheet, derived parameters, and one-line errors with exit code 2.

use serde_json::Value;
use std::process::Command;

fn eval(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rheocal"))
        .arg("eval")
        .args(args)
        .output()
        .expect("run rheocal");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn json(args: &[&str]) -> Value {
    let (code, stdout, stderr) = eval(args);
    assert_eq!(code, 0, "{stderr}");
    serde_json::from_str(&stdout).expect("one JSON object")
}

#[test]
fn jop_values_and_derivatives_match_the_sheet() {
    // Glass beads at full precision (sheet §1): μs = tan 20.9°, μ2 = tan 32.76°.
    let mu_s = format!("mu_s={}", 20.9f64.to_radians().tan());
    let mu_2 = format!("mu_2={}", 32.76f64.to_radians().tan());
    let v = json(&[
        "jop",
        "--param",
        &mu_s,
        "--param",
        &mu_2,
        "--param",
        "I0=0.279",
        "--at",
        "0.1,0.279,2",
    ]);
    assert_eq!(v["law"], "jop");
    assert_eq!(v["params"]["I0"], 0.279);
    assert_eq!(v["at"], serde_json::json!([0.1, 0.279, 2.0]));
    let mu: Vec<f64> = serde_json::from_value(v["values"].clone()).unwrap();
    let dmu: Vec<f64> = serde_json::from_value(v["derivative"].clone()).unwrap();
    // sheet §1, to the 10 decimals printed.
    for (got, want) in mu.iter().zip([0.4508880699, 0.5126656261, 0.6114420841]) {
        assert!((got - want).abs() < 5e-11, "{got} vs {want}");
    }
    assert!((dmu[0] - 0.5081274801).abs() < 5e-11);
}

#[test]
fn barker_derives_i1_and_alpha_defaults() {
    let v = json(&[
        "barker-hm",
        "--param",
        "mu_s=0.342",
        "--param",
        "mu_d=0.557",
        "--param",
        "mu_inf=0.05",
        "--param",
        "I0=0.069",
        "--at",
        "1e-8",
    ]);
    let i1 = v["params"]["I1"].as_f64().unwrap();
    assert!((i1 - 3.9628130173e-3).abs() < 5e-14, "{i1}");
    assert_eq!(v["params"]["alpha"], 1.9);
    assert!((v["values"][0].as_f64().unwrap() - 0.2601305200).abs() < 5e-11);
}

#[test]
fn two_argument_points_and_out_of_domain_nulls() {
    let v = json(&[
        "gidaspow",
        "--param",
        "eta_f=1.8e-5",
        "--param",
        "rho_f=1.2",
        "--param",
        "d=1e-3",
        "--at",
        "0.4:1,0.9:1,1.5:1",
    ]);
    assert_eq!(v["at"][0], serde_json::json!([0.4, 1.0]));
    assert!((v["values"][0].as_f64().unwrap() - 3690.0).abs() < 1e-9);
    assert!((v["values"][1].as_f64().unwrap() - 149.85993).abs() < 5e-6);
    assert!(v["values"][2].is_null());
    assert_eq!(v["derivative_with_respect_to"], "eps_f");
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    let cases: [(&[&str], &str); 10] = [
        (
            &["jopp", "--at", "0.1"],
            "unknown law 'jopp'; did you mean jop? (known: jop, hm, barker",
        ),
        (
            &["jop", "--param", "mu=0.3", "--at", "0.1"],
            "unknown parameter 'mu' for law jop; valid parameters: mu_s, mu_2, I0",
        ),
        (
            &[
                "jop", "--param", "mu_s=0.4", "--param", "mu_2=0.6", "--at", "0.1",
            ],
            "law jop needs parameter I0",
        ),
        (
            &[
                "jop", "--param", "mu_s=0.4", "--param", "mu_2=0.3", "--param", "I0=0.3", "--at",
                "0.1",
            ],
            "mu_2 must be greater than mu_s (got mu_2 = 0.3, mu_s = 0.4)",
        ),
        (
            &["jop", "--param", "mu_s=abc", "--at", "0.1"],
            "--param mu_s: 'abc' is not a number",
        ),
        (
            &[
                "mu-eff-ps",
                "--param",
                "mu_s=0.3",
                "--param",
                "mu_2=0.6",
                "--param",
                "I0=0.3",
                "--at",
                "0.1",
            ],
            "needs 2 value(s) I:ps_star",
        ),
        (
            &["jop", "--param", "mu_s", "--at", "0.1"],
            "--param 'mu_s' must be NAME=VALUE",
        ),
        (
            &["jop", "--param", "mu_s=nan", "--at", "0.1"],
            "--param mu_s: 'nan' is not a finite number",
        ),
        (
            &[
                "jop", "--param", "mu_s=0.3", "--param", "mu_s=0.2", "--at", "0.1",
            ],
            "--param mu_s is given twice",
        ),
        (
            &["einstein", "--param", "phi_m=0.6", "--at", "0.1"],
            "unknown parameter 'phi_m' for law einstein; valid parameters: none",
        ),
    ];
    for (args, msg) in cases {
        let (code, stdout, stderr) = eval(args);
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(msg), "{args:?}: {stderr}");
    }
}

#[test]
fn long_help_lists_every_law_with_its_parameters() {
    let out = Command::new(env!("CARGO_BIN_EXE_rheocal"))
        .args(["eval", "--help"])
        .output()
        .expect("run rheocal");
    assert!(out.status.success());
    let help = String::from_utf8_lossy(&out.stdout);
    for s in rheocal_laws::laws() {
        assert!(
            help.contains(&format!(
                "  {:<18} {} -> {}",
                s.name,
                s.args.join(":"),
                s.output
            )),
            "{} missing:\n{help}",
            s.name
        );
    }
    assert!(
        help.contains("barker             I -> mu; mu_s, mu_2, I0, [alpha=1.9], [I1: derived]"),
        "{help}"
    );
}

#[test]
fn law_names_ignore_case() {
    let v = json(&[
        "JOP",
        "--param",
        "mu_s=0.38",
        "--param",
        "mu_2=0.64",
        "--param",
        "I0=0.279",
        "--at",
        "0.279",
    ]);
    assert_eq!(v["law"], "jop");
    // At I = I0 the law is halfway: (0.38 + 0.64) / 2.
    assert!((v["values"][0].as_f64().unwrap() - 0.51).abs() < 1e-12);
}

#[test]
fn a_closed_stdout_ends_quietly_with_exit_code_0() {
    // 20000 points print far more than a pipe buffer holds, so the writes meet the closed
    // reading end whenever it closes (`rheocal eval ... | head -c 0`).
    let at = vec!["0.1"; 20000].join(",");
    let mut child = Command::new(env!("CARGO_BIN_EXE_rheocal"))
        .args([
            "eval",
            "jop",
            "--param",
            "mu_s=0.38",
            "--param",
            "mu_2=0.64",
            "--param",
            "I0=0.3",
            "--at",
            &at,
        ])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("run rheocal");
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "",
        "a closed pipe is not an error"
    );
    assert_eq!(out.status.code(), Some(0));
}
