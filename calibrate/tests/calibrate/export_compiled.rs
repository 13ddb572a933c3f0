//! The exported modules compiled and run: C with `cc -std=c99 -Wall -Wextra -Werror` and
//! `feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW)`, Fortran with `gfortran
//! -ffpe-trap=invalid,zero,overflow`, Rust with `rustc` reading the SSE exception flags
//! afterwards; each evaluates every law of `EXPORTABLE` and its derivative at 1000 interior
//! points and at the edges of its domain (0, subnormal, `LARGE_ARG` and beyond, f64::MAX,
//! +∞, φ at φm), matched bit for bit to `rheocal-laws`.

use rheocal_calibrate::export::{
    default_prefix, files, formulas::EXPORTABLE, well_posed_ranges, Lang, WELL_POSED_SCAN,
};
use rheocal_calibrate::record::{FitSection, LawSection, ParamSection, Record};
use rheocal_laws::edges::LARGE_ARG;
use rheocal_laws::registry::{self, AnyLaw};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Interior points per law.
const N_POINTS: usize = 1000;

fn record(law: &str) -> (Record, AnyLaw) {
    let spec = registry::find(law).unwrap();
    let param: Vec<ParamSection> = spec
        .params
        .iter()
        .filter(|p| p.typical.is_finite())
        .map(|p| ParamSection {
            name: p.name.into(),
            value: p.typical,
            status: "free".into(),
            stderr: Some(0.01 * p.typical),
            ci95_lower: None,
            ci95_upper: None,
            unit: p.unit.into(),
        })
        .collect();
    let values: Vec<f64> = spec.params.iter().map(|p| p.typical).collect();
    let built = AnyLaw::build(law, &values).unwrap();
    let fit = FitSection {
        law: law.into(),
        data: "synthetic (typical values of the registry)".into(),
        data_sha256: "0".repeat(64),
        n_points: 0,
        sigma: "absolute".into(),
        loss: "l2".into(),
        loss_scale: 1.0,
        chi2: 0.0,
        dof: 0,
        chi2_dof: 0.0,
        aic: 0.0,
        bic: 0.0,
        r2: 1.0,
        identifiable: true,
        warnings: vec![],
        solver: "none".into(),
        rheocal_version: "test".into(),
        d: Some(1e-3),
        rho_s: Some(2500.0),
    };
    let sec = LawSection {
        name: law.into(),
        x: spec.args.iter().map(|s| s.to_string()).collect(),
        y: spec.output.into(),
        sigma: None,
        x_min: spec.args.iter().map(|_| 1e-3).collect(),
        x_max: spec.args.iter().map(|_| 0.5).collect(),
        param,
    };
    (
        Record {
            fit,
            law: vec![sec],
            sha256: Some("ab".repeat(32)),
        },
        built,
    )
}

/// The edges of an argument's domain that a host solver meets: 0 (static zones), the
/// smallest subnormal and normal numbers, the switch `LARGE_ARG` and just above it, huge
/// values and +∞; for φ, 0 and the approach to φm (`pm`).
fn edges(name: &str, pm: f64) -> Vec<f64> {
    let big = [
        LARGE_ARG,
        LARGE_ARG * (1.0 + f64::EPSILON),
        1e200,
        1e300,
        f64::MAX,
    ];
    match name {
        "phi" => vec![
            0.0,
            5e-324,
            f64::MIN_POSITIVE,
            0.5 * pm,
            pm * (1.0 - f64::EPSILON),
            pm,
        ],
        "pg_star" | "ps_star" => vec![0.0, 5e-324, 1.0, 1e300],
        "Theta" => [5e-324, f64::MIN_POSITIVE, 1e-300, 1e-151, 1.0]
            .into_iter()
            .chain(big)
            .collect(),
        _ => [0.0, 5e-324, f64::MIN_POSITIVE, 1e-300, 0.5]
            .into_iter()
            .chain(big)
            .chain([f64::INFINITY])
            .collect(),
    }
}

/// 1000 argument vectors spread over each argument's physical range (log-spaced for the
/// dimensionless numbers that span decades, linear below jamming for φ), then every
/// combination of the arguments' edges.
fn points(law: &AnyLaw) -> Vec<Vec<f64>> {
    let spec = law.spec();
    let p = law.params();
    let pm = spec
        .params
        .iter()
        .position(|q| q.name == "phi_m")
        .map_or(0.6, |j| p[j]);
    let mut pts: Vec<Vec<f64>> = (0..N_POINTS)
        .map(|k| {
            let t = k as f64 / (N_POINTS - 1) as f64;
            spec.args
                .iter()
                .enumerate()
                .map(|(a, name)| {
                    // Shift the second argument's phase so 2-D laws are not sampled on a diagonal.
                    let t = if a == 0 { t } else { (t * 7.31).fract() };
                    match *name {
                        "phi" => 0.98 * pm * t,
                        "pg_star" | "ps_star" => t,
                        _ => 1e-7 * 1e8f64.powf(t),
                    }
                })
                .collect()
        })
        .collect();
    let mut combos: Vec<Vec<f64>> = vec![vec![]];
    for name in spec.args {
        combos = combos
            .iter()
            .flat_map(|c| {
                edges(name, pm).into_iter().map(move |v| {
                    let mut c = c.clone();
                    c.push(v);
                    c
                })
            })
            .collect();
    }
    pts.extend(combos);
    pts
}

fn write_points(dir: &Path, pts: &[Vec<f64>]) -> PathBuf {
    let path = dir.join("points.txt");
    let text: String = pts
        .iter()
        .map(|p| {
            p.iter()
                .map(|v| format!("{v:e}"))
                .collect::<Vec<_>>()
                .join(" ")
                + "\n"
        })
        .collect();
    std::fs::write(&path, text).unwrap();
    path
}

/// The same number (NaN matches NaN): the exported forms compute in the crate's order.
fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || a == b
}

/// Compares "eval deriv" lines printed by a compiled driver with the laws crate.
fn compare(lang: &str, law: &AnyLaw, pts: &[Vec<f64>], stdout: &str) {
    let lines: Vec<&str> = stdout.lines().filter(|l| !l.starts_with("flags")).collect();
    assert_eq!(
        lines.len(),
        pts.len(),
        "{lang} {}: line count",
        law.spec().name
    );
    for (line, x) in lines.iter().zip(pts) {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|s| s.parse::<f64>().unwrap_or(f64::NAN))
            .collect();
        let (e, d) = (law.eval(x), law.deriv(x));
        assert!(
            same(v[0], e),
            "{lang} {} eval at {x:?}: {} vs {e}",
            law.spec().name,
            v[0]
        );
        assert!(
            same(v[1], d),
            "{lang} {} deriv at {x:?}: {} vs {d}",
            law.spec().name,
            v[1]
        );
    }
}

fn run(cmd: &mut Command) -> String {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn workdir(lang: &str, law: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("export-{lang}-{law}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write_files(dir: &Path, rec: &Record, lang: Lang, prefix: &str) {
    for (name, text) in files(rec, &rec.law[0], lang, prefix).unwrap() {
        std::fs::write(dir.join(name), text).unwrap();
    }
}

#[test]
fn exported_c_compiles_warning_free_and_matches_the_laws() {
    for &name in EXPORTABLE {
        let (rec, law) = record(name);
        let prefix = default_prefix(name);
        let dir = workdir("c", name);
        write_files(&dir, &rec, Lang::C, &prefix);
        let pts = points(&law);
        let input = write_points(&dir, &pts);
        let n = law.spec().args.len();
        let decl: Vec<String> = (0..n).map(|k| format!("x{k}")).collect();
        let main = format!(
            "#define _GNU_SOURCE\n#include <fenv.h>\n#include <stdio.h>\n#include \"{prefix}.h\"\nint main(int argc, char **argv) {{\n    double {d};\n    FILE *f;\n    if (argc < 2) return 2;\n    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);\n    f = fopen(argv[1], \"r\");\n    if (!f) return 2;\n    while (fscanf(f, \"{fmt}\", {refs}) == {n}) {{\n        printf(\"%.17g %.17g\\n\", {prefix}_eval({args}), {prefix}_deriv({args}));\n    }}\n    fclose(f);\n    return 0;\n}}\n",
            d = decl.join(", "),
            fmt = vec!["%lf"; n].join(" "),
            refs = decl.iter().map(|v| format!("&{v}")).collect::<Vec<_>>().join(", "),
            args = decl.join(", "),
        );
        std::fs::write(dir.join("main.c"), main).unwrap();
        let exe = dir.join("prog");
        run(Command::new("cc")
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", "-o"])
            .arg(&exe)
            .arg(dir.join("main.c"))
            .arg(dir.join(format!("{prefix}.c")))
            .arg("-lm"));
        compare("C", &law, &pts, &run(Command::new(&exe).arg(&input)));
    }
}

#[test]
fn exported_fortran_compiles_and_matches_the_laws() {
    if Command::new("gfortran").arg("--version").output().is_err() {
        eprintln!("SKIPPED: gfortran is not installed, the exported Fortran modules were not compiled (.ci/run installs it)");
        return;
    }
    for &name in EXPORTABLE {
        let (rec, law) = record(name);
        let prefix = default_prefix(name);
        let dir = workdir("fortran", name);
        write_files(&dir, &rec, Lang::Fortran, &prefix);
        let pts = points(&law);
        write_points(&dir, &pts);
        let n = law.spec().args.len();
        let vars: Vec<String> = (0..n).map(|k| format!("x{k}")).collect();
        let main = format!(
            "program driver\n  use iso_fortran_env, only: real64\n  use {prefix}\n  implicit none\n  real(real64) :: {v}\n  integer :: u, ios\n  open(newunit=u, file='points.txt', status='old', action='read')\n  do\n    read(u, *, iostat=ios) {v}\n    if (ios /= 0) exit\n    write(*, '(2es26.17e3)') {prefix}_eval({v}), {prefix}_deriv({v})\n  end do\n  close(u)\nend program driver\n",
            v = vars.join(", ")
        );
        std::fs::write(dir.join("main.f90"), main).unwrap();
        run(Command::new("gfortran")
            .current_dir(&dir)
            .args(["-std=f2008", "-Wall", "-Werror", "-O2"])
            .arg("-ffpe-trap=invalid,zero,overflow")
            .args(["-o", "prog"])
            .arg(format!("{prefix}.f90"))
            .arg("main.f90"));
        compare(
            "Fortran",
            &law,
            &pts,
            &run(Command::new(dir.join("prog")).current_dir(&dir)),
        );
    }
}

#[test]
fn exported_rust_compiles_and_matches_the_laws() {
    for &name in EXPORTABLE {
        let (rec, law) = record(name);
        let prefix = default_prefix(name);
        let dir = workdir("rust", name);
        write_files(&dir, &rec, Lang::Rust, &prefix);
        let pts = points(&law);
        let input = write_points(&dir, &pts);
        let n = law.spec().args.len();
        let args: Vec<String> = (0..n).map(|k| format!("x[{k}]")).collect();
        let main = format!(
            "#[allow(dead_code)]\nmod {prefix};\n#[allow(deprecated)]\nfn main() {{\n    use std::arch::x86_64::{{_mm_getcsr, _mm_setcsr}};\n    let path = std::env::args().nth(1).unwrap();\n    let mut flags = 0;\n    for line in std::fs::read_to_string(path).unwrap().lines() {{\n        let x: Vec<f64> = line.split_whitespace().map(|s| s.parse().unwrap()).collect();\n        unsafe {{ _mm_setcsr(_mm_getcsr() & !0x3f) }};\n        let (e, d) = ({prefix}::eval({a}), {prefix}::deriv({a}));\n        if !e.is_nan() {{ flags |= unsafe {{ _mm_getcsr() }} & 0x0d; }}\n        println!(\"{{:e}} {{:e}}\", e, d);\n    }}\n    println!(\"flags {{flags}}\");\n}}\n",
            a = args.join(", ")
        );
        std::fs::write(dir.join("main.rs"), main).unwrap();
        let exe = dir.join("prog");
        run(Command::new("rustc")
            .args(["--edition", "2021", "-O", "-D", "warnings", "-o"])
            .arg(&exe)
            .arg(dir.join("main.rs")));
        let out = run(Command::new(&exe).arg(&input));
        // Invalid (0x1), division by zero (0x4) and overflow (0x8) must stay clear inside the
        // domain (outside it LLVM may evaluate a discarded branch early: Rust assumes
        // exceptions are never trapped).
        assert!(
            out.ends_with("flags 0\n"),
            "Rust {name}: exception flags raised: {}",
            out.lines().last().unwrap_or("")
        );
        compare("Rust", &law, &pts, &out);
    }
}

#[test]
fn modules_carry_the_data_range_d_rho_s_well_posed_range_and_record_hash() {
    let (rec, law) = record("jop");
    let files = files(&rec, &rec.law[0], Lang::C, "jop").unwrap();
    let (header, source) = (&files[0].1, &files[1].1);
    assert!(
        header.contains("#define JOP_I_FIT_MIN 0.001\n")
            && header.contains("#define JOP_I_FIT_MAX 0.5\n"),
        "{header}"
    );
    assert!(header.contains("with d = 0.001 m, rho_s = 2500.0 kg/m^3"));
    assert!(source.contains(&format!("sha256 {}", "ab".repeat(32))));
    // The well-posed window is the gap between the two ill-posed ranges of the crate's scan.
    let ill = rheocal_laws::well_posedness::ill_posed_ranges(
        &rheocal_laws::mu_i::Jop::new(law.params()[0], law.params()[1], law.params()[2]).unwrap(),
        WELL_POSED_SCAN.0,
        WELL_POSED_SCAN.1,
    );
    let w = well_posed_ranges(&law).unwrap();
    assert_eq!(w, vec![(ill[0].1, ill[1].0)]);
    assert!(header.contains(&format!("#define JOP_WELL_POSED_I_MIN {:?}\n", w[0].0)));
    // Laws the criterion is not for say so; a record without the range says that too.
    let (mut rec, _) = record("boyer-phi");
    rec.law[0].x_min.clear();
    rec.fit.d = None;
    let text = &files_of(&rec, Lang::Fortran)[0].1;
    assert!(text.contains("! The range of the fitted data is not in this record"));
    assert!(text.contains(
        "! d and rho_s behind I = gamma_dot d / sqrt(P/rho_s): not in the source records"
    ));
    assert!(text.contains("criterion is for incompressible mu(I) laws; none here."));
}

fn files_of(rec: &Record, lang: Lang) -> Vec<(String, String)> {
    files(rec, &rec.law[0], lang, &default_prefix(&rec.law[0].name)).unwrap()
}
