//! `rheocal export`: a fitted law as a standalone module with its parameters baked in —
//! one Rust file, a C99 header and source needing only libm, or a Fortran 2008 module —
//! each headed by a comment with the parameters, their uncertainties and the calibration
//! they came from. The formulas live in [`formulas`], the printers in [`rust`], [`c`] and
//! [`fortran`].

pub mod c;
pub mod expr;
pub mod formulas;
pub mod fortran;
pub mod rust;

use crate::record::{LawSection, Record};
use crate::verdict::short;
use rheocal_laws::registry::{self, AnyLaw};
use rheocal_laws::well_posedness::ill_posed_ranges;
use rheocal_laws::Law1;
use std::path::{Path, PathBuf};
use std::str::FromStr;

/// Target language.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lang {
    Rust,
    C,
    Fortran,
}

impl FromStr for Lang {
    type Err = String;
    fn from_str(s: &str) -> Result<Lang, String> {
        match s {
            "rust" => Ok(Lang::Rust),
            "c" => Ok(Lang::C),
            "fortran" => Ok(Lang::Fortran),
            _ => Err(format!("--lang {s}: expected rust, c or fortran")),
        }
    }
}

/// The default prefix: the law's name with '-' as '_'.
pub fn default_prefix(law: &str) -> String {
    law.replace('-', "_")
}

/// True for a valid identifier in all three languages: a letter, then letters, digits, '_'.
fn valid_prefix(p: &str) -> bool {
    let mut ch = p.chars();
    ch.next().is_some_and(|c| c.is_ascii_alphabetic())
        && ch.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && p.len() <= 40
}

/// Where the Barker et al. (2015) criterion is scanned for a μ(I) law's well-posed range.
pub const WELL_POSED_SCAN: (f64, f64) = (1e-9, 1e3);

/// A one-argument law of the registry as a `Law1` (for the well-posedness scan).
pub struct OneArg<'a>(pub &'a AnyLaw);

impl Law1 for OneArg<'_> {
    fn eval(&self, x: f64) -> f64 {
        self.0.eval(&[x])
    }
    fn deriv(&self, x: f64) -> f64 {
        self.0.deriv(&[x])
    }
}

/// The well-posed intervals of I inside `WELL_POSED_SCAN` (the complement of the ill-posed
/// ranges), for the incompressible μ(I) laws; None for other laws.
pub fn well_posed_ranges(law: &AnyLaw) -> Option<Vec<(f64, f64)>> {
    let spec = law.spec();
    if spec.family != "mu_i" || spec.args.len() != 1 {
        return None;
    }
    let (lo, hi) = WELL_POSED_SCAN;
    let mut well = Vec::new();
    let mut start = lo;
    for (a, b) in ill_posed_ranges(&OneArg(law), lo, hi) {
        if a > start {
            well.push((start, a));
        }
        start = b;
    }
    if start < hi {
        well.push((start, hi));
    }
    Some(well)
}

/// The constants and comment lines an embedder needs: the fitted data's range (and what
/// the module does outside it), the d and ρs behind I, the well-posed range, the record's
/// hash.
fn embedding(
    rec: &Record,
    law: &LawSection,
    built: &AnyLaw,
    f: &mut formulas::LawFormula,
) -> Vec<String> {
    let mut c = vec![String::new()];
    if law.x_min.len() == f.args.len() && law.x_max.len() == f.args.len() {
        for (k, a) in f.args.iter().enumerate() {
            let (lo, hi) = (law.x_min[k], law.x_max[k]);
            c.push(format!(
                "Fitted on {a} in [{lo:?}, {hi:?}] (constants {0}_FIT_MIN, {0}_FIT_MAX).",
                a.to_uppercase()
            ));
            f.public.push((
                format!("{a}_fit_min"),
                lo,
                format!("Smallest {a} of the fitted data."),
            ));
            f.public.push((
                format!("{a}_fit_max"),
                hi,
                format!("Largest {a} of the fitted data."),
            ));
        }
        c.push(
            "Outside that range the law is evaluated as written (extrapolated, not clamped):"
                .into(),
        );
        c.push("clamp the arguments to it in the host if extrapolation is not wanted.".into());
    } else {
        c.push(
            "The range of the fitted data is not in this record (written before it was kept)."
                .into(),
        );
    }
    match (rec.fit.d, rec.fit.rho_s) {
        (Some(d), Some(r)) => c.push(format!("I = gamma_dot d / sqrt(P/rho_s) with d = {d:?} m, rho_s = {r:?} kg/m^3 (from the data).")),
        _ => c.push("d and rho_s behind I = gamma_dot d / sqrt(P/rho_s): not in the source records (no d, rho_s columns).".into()),
    }
    match well_posed_ranges(built) {
        Some(w) if w.is_empty() => c.push(format!("Ill-posed (Barker et al. 2015 criterion) for all I in [{:?}, {:?}].", WELL_POSED_SCAN.0, WELL_POSED_SCAN.1)),
        Some(w) => {
            let list: Vec<String> = w.iter().map(|(a, b)| format!("[{}, {}]", short(*a), short(*b))).collect();
            c.push(format!("Well-posed (Barker et al. 2015 criterion) for I in {} (scanned over [{:?}, {:?}]).", list.join(" and "), WELL_POSED_SCAN.0, WELL_POSED_SCAN.1));
            if let [(a, b)] = w[..] {
                c.push("  (constants WELL_POSED_I_MIN, WELL_POSED_I_MAX)".into());
                f.public.push(("well_posed_i_min".into(), a, "Lower end of the well-posed range of I (Barker et al. 2015).".into()));
                f.public.push(("well_posed_i_max".into(), b, "Upper end of the well-posed range of I (Barker et al. 2015).".into()));
            }
        }
        None => c.push("Well-posedness: the Barker et al. 2015 criterion is for incompressible mu(I) laws; none here.".into()),
    }
    match &rec.sha256 {
        Some(h) => c.push(format!("Calibration record: sha256 {h}.")),
        None => c.push("Calibration record: built in memory, no file hash.".into()),
    }
    c
}

/// The comment block of a module: law, parameters ± errors, provenance.
fn comment(rec: &Record, law: &LawSection, spec: &registry::LawSpec, lang: Lang) -> Vec<String> {
    let mut c = vec![
        format!(
            "{} — generated by `rheocal export --lang {}` (rheocal {}).",
            law.name,
            match lang {
                Lang::Rust => "rust",
                Lang::C => "c",
                Lang::Fortran => "fortran",
            },
            env!("CARGO_PKG_VERSION")
        ),
        spec.summary.to_string(),
        format!(
            "Arguments: {}; value: {}.",
            spec.args.join(", "),
            spec.output
        ),
        String::new(),
        "Parameters (value ± standard error [95 % profile interval], status):".into(),
    ];
    for p in &law.param {
        let se = p
            .stderr
            .map_or(String::new(), |s| format!(" ± {}", short(s)));
        let ci = match (p.ci95_lower, p.ci95_upper) {
            (None, None) if p.status != "free" => String::new(),
            (lo, hi) => format!(
                " [{}, {}]",
                lo.map_or("open".into(), short),
                hi.map_or("open".into(), short)
            ),
        };
        c.push(format!(
            "  {} = {:?}{se}{ci} ({})",
            p.name, p.value, p.status
        ));
    }
    let f = &rec.fit;
    c.push(String::new());
    c.push(format!("Fitted to {}", f.data));
    c.push(format!(
        "  (sha256 {}), {} points,",
        f.data_sha256, f.n_points
    ));
    c.push(format!(
        "  sigma {}, loss {}, chi2/dof {}, AIC {}, BIC {}, R2 {}, identifiable: {}.",
        f.sigma,
        f.loss,
        short(f.chi2_dof),
        short(f.aic),
        short(f.bic),
        short(f.r2),
        f.identifiable
    ));
    for w in &f.warnings {
        c.push(format!("  warning: {w}"));
    }
    c
}

/// The files (name, text) of one law of a record.
pub fn files(
    rec: &Record,
    law: &LawSection,
    lang: Lang,
    prefix: &str,
) -> Result<Vec<(String, String)>, String> {
    if !valid_prefix(prefix) {
        return Err(format!(
            "--prefix {prefix}: must be a letter followed by letters, digits or '_' (at most 40)"
        ));
    }
    let spec = registry::find(&law.name)
        .ok_or_else(|| format!("law '{}' is not in this rheocal's registry", law.name))?;
    let values = law.values_in_spec_order(spec)?;
    let built = AnyLaw::build(&law.name, &values).map_err(|e| format!("law {}: {e}", law.name))?;
    let mut f = formulas::formula(&built)?;
    let mut used = vec![false; f.consts.len()];
    for (c, e) in f.eval.0.iter().chain(&f.deriv.0) {
        if let Some(c) = c {
            c.mark_consts(&mut used);
        }
        e.mark_consts(&mut used);
    }
    let mut text = comment(rec, law, spec, lang);
    text.extend(embedding(rec, law, &built, &mut f));
    Ok(match lang {
        Lang::Rust => vec![(format!("{prefix}.rs"), rust::module(&f, &text, &used))],
        Lang::C => {
            let (h, c) = c::module(&f, prefix, &text, &used);
            vec![(format!("{prefix}.h"), h), (format!("{prefix}.c"), c)]
        }
        Lang::Fortran => vec![(
            format!("{prefix}.f90"),
            fortran::module(&f, prefix, &text, &used),
        )],
    })
}

/// Writes the module(s) of every law of the record into `dir` and returns the paths.
/// With several laws (a joint fit) the prefix, when given, is followed by `_<law>`.
pub fn export(
    rec: &Record,
    lang: Lang,
    prefix: Option<&str>,
    dir: &Path,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let several = rec.law.len() > 1;
    let mut written = Vec::new();
    for law in &rec.law {
        let p = match prefix {
            Some(p) if several => format!("{p}_{}", default_prefix(&law.name)),
            Some(p) => p.to_string(),
            None => default_prefix(&law.name),
        };
        for (name, text) in files(rec, law, lang, &p)? {
            let path = dir.join(name);
            std::fs::write(&path, text)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            written.push(path);
        }
    }
    Ok(written)
}
