//! The Rust printer: one file `<prefix>.rs` with the parameters as `pub const`s and
//! `pub fn eval`, `pub fn deriv` — no dependency, drop it into any crate as a module.

use super::expr::{Cases, Syntax};
use super::formulas::LawFormula;

struct Rust<'a>(&'a LawFormula);

impl Syntax for Rust<'_> {
    fn lit(&self, v: f64) -> String {
        // Typed, so a method call on a literal (`2.2e-308_f64.powf(..)`) is not ambiguous.
        format!("{v:?}_f64")
    }
    fn constant(&self, k: usize) -> String {
        self.0.consts[k].0.to_uppercase()
    }
    fn arg(&self, k: usize) -> String {
        self.0.args[k].clone()
    }
    fn inf(&self) -> String {
        "f64::INFINITY".into()
    }
    fn nan(&self) -> String {
        "f64::NAN".into()
    }
    fn call(&self, f: &str, a: &str) -> String {
        format!("{a}.{f}()")
    }
    fn powf(&self, a: &str, b: &str) -> String {
        format!("{a}.powf({b})")
    }
    fn finite(&self, a: &str) -> String {
        format!("{a}.is_finite()")
    }
    fn and(&self) -> &'static str {
        "&&"
    }
    fn eq(&self) -> &'static str {
        "=="
    }
}

fn body(s: &Rust, cases: &Cases) -> String {
    let mut out = String::new();
    for (k, (cond, e)) in cases.0.iter().enumerate() {
        let kw = if k == 0 { "    if" } else { " else if" };
        match cond {
            Some(c) => out += &format!("{kw} {} {{\n        {}\n    }}", s.cond(c), s.expr(e)),
            None => out += &format!(" else {{\n        {}\n    }}\n", s.expr(e)),
        }
    }
    if cases.0.last().is_some_and(|(c, _)| c.is_some()) {
        out += " else {\n        f64::NAN\n    }\n";
    }
    out
}

/// The Rust module text; `comment` lines go into the module doc.
pub fn module(f: &LawFormula, comment: &[String], used: &[bool]) -> String {
    let s = Rust(f);
    let mut out = String::new();
    for line in comment {
        out += &format!("//! {line}\n").replace("//! \n", "//!\n");
    }
    out += "\n#![allow(unused_parens)]\n\n";
    for (k, (name, v)) in f.consts.iter().enumerate() {
        if used[k] {
            out += &format!("pub const {}: f64 = {v:?};\n", name.to_uppercase());
        }
    }
    for (name, v, doc) in &f.public {
        out += &format!(
            "/// {doc}\npub const {}: f64 = {v:?};\n",
            name.to_uppercase()
        );
    }
    let args: Vec<String> = f.args.iter().map(|a| format!("{a}: f64")).collect();
    out += &format!(
        "\n/// The law at ({}); NaN outside its domain.\n#[inline]\npub fn eval({}) -> f64 {{\n{}}}\n",
        f.args.join(", "),
        args.join(", "),
        body(&s, &f.eval)
    );
    out += &format!(
        "\n/// Derivative with respect to {}; NaN outside the domain.\n#[inline]\npub fn deriv({}) -> f64 {{\n{}}}\n",
        f.args[0],
        args.join(", "),
        body(&s, &f.deriv)
    );
    out
}
