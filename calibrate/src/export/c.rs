//! The C99 printer: `<prefix>.h` declaring `double <prefix>_eval(...)` and
//! `double <prefix>_deriv(...)`, and `<prefix>.c` defining them with the parameters as
//! `static const double`s; needs only `<math.h>` (link with -lm).

use super::expr::{Cases, Syntax};
use super::formulas::LawFormula;

struct C<'a>(&'a LawFormula, &'a str);

impl Syntax for C<'_> {
    fn lit(&self, v: f64) -> String {
        format!("{v:?}")
    }
    fn constant(&self, k: usize) -> String {
        format!(
            "{}_{}",
            self.1.to_uppercase(),
            self.0.consts[k].0.to_uppercase()
        )
    }
    fn arg(&self, k: usize) -> String {
        self.0.args[k].clone()
    }
    fn inf(&self) -> String {
        "INFINITY".into()
    }
    fn nan(&self) -> String {
        "NAN".into()
    }
    fn call(&self, f: &str, a: &str) -> String {
        let f = if f == "ln" { "log" } else { f };
        format!("{f}({a})")
    }
    fn powf(&self, a: &str, b: &str) -> String {
        format!("pow({a}, {b})")
    }
    fn finite(&self, a: &str) -> String {
        format!("isfinite({a})")
    }
    fn and(&self) -> &'static str {
        "&&"
    }
    fn eq(&self) -> &'static str {
        "=="
    }
}

fn body(s: &C, cases: &Cases) -> String {
    let mut out = String::new();
    for (cond, e) in &cases.0 {
        match cond {
            Some(c) => {
                out += &format!(
                    "    if ({}) {{\n        return {};\n    }}\n",
                    s.cond(c),
                    s.expr(e)
                )
            }
            None => out += &format!("    return {};\n", s.expr(e)),
        }
    }
    if cases.0.last().is_some_and(|(c, _)| c.is_some()) {
        out += "    return NAN;\n";
    }
    out
}

fn signature(f: &LawFormula, prefix: &str, what: &str) -> String {
    let args: Vec<String> = f.args.iter().map(|a| format!("double {a}")).collect();
    format!("double {prefix}_{what}({})", args.join(", "))
}

/// (header, source) texts.
pub fn module(f: &LawFormula, prefix: &str, comment: &[String], used: &[bool]) -> (String, String) {
    let s = C(f, prefix);
    let mut doc = String::from("/*\n");
    for line in comment {
        doc += &format!(" * {line}\n").replace(" * \n", " *\n");
    }
    doc += " */\n";
    let mut defs = String::new();
    for (name, v, doc) in &f.public {
        defs += &format!(
            "/* {doc} */\n#define {}_{} {v:?}\n",
            prefix.to_uppercase(),
            name.to_uppercase()
        );
    }
    if !defs.is_empty() {
        defs.push('\n');
    }
    let guard = format!("{}_H", prefix.to_uppercase());
    let header = format!(
        "{doc}#ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n/* The law at ({args}); NaN outside its domain. */\n{};\n/* Derivative with respect to {first}; NaN outside the domain. */\n{};\n\n{defs}#ifdef __cplusplus\n}}\n#endif\n\n#endif\n",
        signature(f, prefix, "eval"),
        signature(f, prefix, "deriv"),
        args = f.args.join(", "),
        first = f.args[0],
    );
    let mut source = format!("{doc}#include \"{prefix}.h\"\n\n#include <math.h>\n\n");
    for (k, (_, v)) in f.consts.iter().enumerate() {
        if used[k] {
            source += &format!("static const double {} = {v:?};\n", s.constant(k));
        }
    }
    source += &format!(
        "\n{} {{\n{}}}\n",
        signature(f, prefix, "eval"),
        body(&s, &f.eval)
    );
    source += &format!(
        "\n{} {{\n{}}}\n",
        signature(f, prefix, "deriv"),
        body(&s, &f.deriv)
    );
    (header, source)
}
