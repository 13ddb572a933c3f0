//! The Fortran 2008 printer: module `<prefix>` with the parameters as `real64`
//! parameters and the elemental functions `<prefix>_eval` and `<prefix>_deriv`; lines
//! are wrapped with `&` to stay within the 132-column free-form limit.

use super::expr::{Cases, Syntax};
use super::formulas::LawFormula;

/// Longest line written (the standard allows 132 columns).
const MAX_LINE: usize = 100;

struct Fortran<'a>(&'a LawFormula);

/// A double in Fortran: the shortest round-trip digits with a `d` exponent.
fn real(v: f64) -> String {
    let s = format!("{v:e}").replace('e', "d");
    if v < 0.0 {
        format!("({s})")
    } else {
        s
    }
}

impl Syntax for Fortran<'_> {
    fn lit(&self, v: f64) -> String {
        real(v)
    }
    fn constant(&self, k: usize) -> String {
        format!("p_{}", self.0.consts[k].0.to_lowercase())
    }
    fn arg(&self, k: usize) -> String {
        self.0.args[k].clone()
    }
    fn inf(&self) -> String {
        "ieee_value(0.0d0, ieee_positive_inf)".into()
    }
    fn nan(&self) -> String {
        "ieee_value(0.0d0, ieee_quiet_nan)".into()
    }
    fn call(&self, f: &str, a: &str) -> String {
        let f = if f == "ln" { "log" } else { f };
        format!("{f}({a})")
    }
    fn powf(&self, a: &str, b: &str) -> String {
        format!("({a} ** {b})")
    }
    fn finite(&self, a: &str) -> String {
        format!("ieee_is_finite({a})")
    }
    fn and(&self) -> &'static str {
        ".and."
    }
    fn eq(&self) -> &'static str {
        "=="
    }
}

/// Wraps a statement at spaces into continued lines of at most [`MAX_LINE`] columns.
fn wrap(indent: &str, stmt: &str) -> String {
    let mut out = String::new();
    let mut line = indent.to_string();
    for word in stmt.split(' ') {
        if line.len() + word.len() + 3 > MAX_LINE && line.trim() != "" {
            out += &format!("{line} &\n");
            line = format!("{indent}    & ");
        } else if !line.trim().is_empty() {
            line.push(' ');
        }
        line += word;
    }
    out + &line + "\n"
}

fn body(s: &Fortran, cases: &Cases, res: &str) -> String {
    let mut out = String::new();
    let mut first = true;
    for (cond, e) in &cases.0 {
        match cond {
            Some(c) => {
                let kw = if first { "if" } else { "else if" };
                out += &wrap("    ", &format!("{kw} ({}) then", s.cond(c)));
                out += &wrap("      ", &format!("{res} = {}", s.expr(e)));
                first = false;
            }
            None => {
                out += "    else\n";
                out += &wrap("      ", &format!("{res} = {}", s.expr(e)));
            }
        }
    }
    if cases.0.last().is_some_and(|(c, _)| c.is_some()) {
        out += &format!("    else\n      {res} = ieee_value(0.0d0, ieee_quiet_nan)\n");
    }
    out + "    end if\n"
}

fn function(
    f: &LawFormula,
    s: &Fortran,
    prefix: &str,
    what: &str,
    doc: &str,
    cases: &Cases,
) -> String {
    let name = format!("{prefix}_{what}");
    let mut out = format!(
        "  ! {doc}\n  elemental function {name}({}) result(res)\n",
        f.args.join(", ")
    );
    for a in &f.args {
        out += &format!("    real(real64), intent(in) :: {a}\n");
    }
    out += "    real(real64) :: res\n";
    out += &body(s, cases, "res");
    out + &format!("  end function {name}\n")
}

/// The Fortran module text.
pub fn module(f: &LawFormula, prefix: &str, comment: &[String], used: &[bool]) -> String {
    let s = Fortran(f);
    let mut out = String::new();
    for line in comment {
        out += &format!("! {line}\n").replace("! \n", "!\n");
    }
    let eval = function(
        f,
        &s,
        prefix,
        "eval",
        &format!(
            "The law at ({}); NaN outside its domain.",
            f.args.join(", ")
        ),
        &f.eval,
    );
    let deriv = function(
        f,
        &s,
        prefix,
        "deriv",
        &format!(
            "Derivative with respect to {}; NaN outside the domain.",
            f.args[0]
        ),
        &f.deriv,
    );
    // Import only the IEEE names the functions use (gfortran -Wall flags unused ones).
    let ieee: Vec<&str> = [
        "ieee_value",
        "ieee_quiet_nan",
        "ieee_positive_inf",
        "ieee_is_finite",
    ]
    .into_iter()
    .filter(|n| eval.contains(n) || deriv.contains(n))
    .collect();
    out += &format!(
        "module {prefix}\n  use, intrinsic :: iso_fortran_env, only: real64\n  use, intrinsic :: ieee_arithmetic, only: {}\n  implicit none\n  private\n  public :: {prefix}_eval, {prefix}_deriv\n\n",
        ieee.join(", ")
    );
    for (k, (_, v)) in f.consts.iter().enumerate() {
        if used[k] {
            out += &format!(
                "  real(real64), parameter :: {} = {}\n",
                s.constant(k),
                real(*v)
            );
        }
    }
    for (name, v, doc) in &f.public {
        out += &format!(
            "  ! {doc}\n  real(real64), parameter, public :: {prefix}_{} = {}\n",
            name.to_lowercase(),
            real(*v)
        );
    }
    out += "\ncontains\n\n";
    out += &eval;
    out += "\n";
    out += &deriv;
    out + &format!("\nend module {prefix}\n")
}
