//! The import-graph code on small hand-made crates: a loop is found and named, a chain is
//! not, `use super::{a, b}` groups with nested braces, globs, `pub use` re-exports and inline
//! `crate::` paths are edges, while `mod` declarations, a file's own `mod tests { use
//! super::*; }`, comments, strings and other crates are not.

use crate::import_graph::{build, cycle, describe, loops, Graph};
use std::collections::BTreeMap;

fn graph(files: &[(&str, &str)], roots: &[&str]) -> Graph {
    let set: BTreeMap<String, String> = files
        .iter()
        .map(|(p, s)| (p.to_string(), s.to_string()))
        .collect();
    build(&set, roots)
}

/// The edges as "from → to" lines.
fn edges(g: &Graph) -> Vec<String> {
    g.edges
        .iter()
        .flat_map(|(a, bs)| bs.keys().map(move |b| format!("{a} → {b}")))
        .collect()
}

#[test]
fn a_three_file_loop_is_found_with_one_cycle_through_it() {
    let g = graph(
        &[
            (
                "src/lib.rs",
                "pub mod a;\npub mod b;\npub mod c;\npub mod d;\n",
            ),
            ("src/a.rs", "use crate::b::B;\npub fn f() {}\n"),
            (
                "src/b.rs",
                "//! b\nuse crate::c::{self, C};\npub struct B;\n",
            ),
            (
                "src/c.rs",
                "pub struct C;\npub fn g() {\n    crate::a::f();\n}\n",
            ),
            ("src/d.rs", "use crate::a::f;\n"),
        ],
        &["src/lib.rs"],
    );
    let l = loops(&g);
    assert_eq!(l, vec![vec!["src/a.rs", "src/b.rs", "src/c.rs"]]);
    assert_eq!(
        cycle(&g, &l[0]),
        vec!["src/a.rs", "src/b.rs", "src/c.rs", "src/a.rs"]
    );
    assert_eq!(
        describe(&g, &l),
        "loop of 3 files: src/a.rs, src/b.rs, src/c.rs\n  \
         cycle: src/a.rs:1 → src/b.rs:2 → src/c.rs:3 → src/a.rs\n"
    );
}

#[test]
fn a_chain_and_a_parent_declaring_its_children_are_no_loop() {
    let g = graph(
        &[
            ("src/lib.rs", "pub mod a;\nmod b;\npub struct Root;\n"),
            ("src/a.rs", "use crate::b::x::X;\nuse crate::Root;\n"),
            ("src/b/mod.rs", "pub mod x;\n"),
            ("src/b/x.rs", "use super::super::Root;\npub struct X;\n"),
        ],
        &["src/lib.rs"],
    );
    assert_eq!(
        edges(&g),
        vec![
            "src/a.rs → src/b/x.rs",
            "src/a.rs → src/lib.rs",
            "src/b/x.rs → src/lib.rs"
        ]
    );
    assert!(loops(&g).is_empty(), "{:?}", loops(&g));
    assert!(g.unreached.is_empty() && g.missing.is_empty());
}

#[test]
fn groups_nested_braces_globs_and_re_exports_are_parsed() {
    let g = graph(
        &[
            ("src/lib.rs", "pub mod m;\n"),
            (
                "src/m/mod.rs",
                "mod a;\nmod b;\nmod c;\nmod d;\npub use self::d::D;\n",
            ),
            ("src/m/a.rs", "pub struct X;\npub struct Y;\n"),
            ("src/m/b.rs", "pub struct W;\n"),
            (
                "src/m/c.rs",
                "use super::{\n    a::{X, Y as Z},\n    b::{self, W},\n};\nuse super::d::*;\n",
            ),
            ("src/m/d.rs", "pub struct D;\n"),
        ],
        &["src/lib.rs"],
    );
    assert_eq!(
        edges(&g),
        vec![
            "src/m/c.rs → src/m/a.rs",
            "src/m/c.rs → src/m/b.rs",
            "src/m/c.rs → src/m/d.rs",
            "src/m/mod.rs → src/m/d.rs",
        ]
    );
    // A re-export in mod.rs and a child importing through its parent close a loop.
    let g = graph(
        &[
            ("src/lib.rs", "pub mod m;\n"),
            ("src/m/mod.rs", "mod d;\nmod e;\npub use d::D;\n"),
            ("src/m/d.rs", "pub struct D;\n"),
            ("src/m/e.rs", "pub fn f(_: super::D) {}\n"),
        ],
        &["src/lib.rs"],
    );
    assert_eq!(
        edges(&g),
        vec!["src/m/e.rs → src/m/mod.rs", "src/m/mod.rs → src/m/d.rs"]
    );
    assert!(loops(&g).is_empty());
    let g = graph(
        &[
            ("src/lib.rs", "pub mod m;\n"),
            (
                "src/m/mod.rs",
                "mod d;\npub use self::d::D;\npub struct P;\n",
            ),
            ("src/m/d.rs", "use super::P;\npub struct D;\n"),
        ],
        &["src/lib.rs"],
    );
    assert_eq!(loops(&g), vec![vec!["src/m/d.rs", "src/m/mod.rs"]]);
}

#[test]
fn own_test_modules_comments_strings_and_other_crates_make_no_edge() {
    let g = graph(
        &[
            ("src/lib.rs", "pub mod a;\npub mod b;\n"),
            (
                "src/a.rs",
                "// use crate::b::X;\n/* crate::b::f() /* nested */ crate::b::g() */\n\
                 pub fn f() -> &'static str { \"use crate::b;\" }\n\
                 const R: &str = r#\"crate::b::h()\"#;\nconst C: char = '\"';\nconst Q: [u8; 2] = [b'\\'', b'x'];\nconst E: char = '\\'';\n\
                 use ::b::Y;\nuse std::fmt;\nuse other_crate::b;\n\
                 #[cfg(test)]\nmod tests {\n    use super::*;\n    use super::super::a;\n}\n",
            ),
            ("src/b.rs", "use crate::a::f;\n"),
        ],
        &["src/lib.rs"],
    );
    assert_eq!(edges(&g), vec!["src/b.rs → src/a.rs"]);
    assert!(loops(&g).is_empty());
}

#[test]
fn a_binary_crate_has_its_own_module_tree() {
    // main.rs's `crate::` is the binary; its `mylib::` paths go to another crate.
    let g = graph(
        &[
            ("src/lib.rs", "pub mod a;\n"),
            ("src/a.rs", "pub fn f() {}\n"),
            (
                "src/main.rs",
                "mod cli;\nfn main() { cli::go(); mylib::a::f(); }\n",
            ),
            (
                "src/cli/mod.rs",
                "mod run;\npub use run::go;\npub struct Opt;\n",
            ),
            ("src/cli/run.rs", "use crate::cli::Opt;\npub fn go() {}\n"),
            ("src/orphan.rs", "use crate::a::f;\n"),
        ],
        &["src/lib.rs", "src/main.rs"],
    );
    assert_eq!(
        edges(&g),
        vec![
            "src/cli/mod.rs → src/cli/run.rs",
            "src/cli/run.rs → src/cli/mod.rs",
            "src/main.rs → src/cli/mod.rs",
        ]
    );
    assert_eq!(loops(&g), vec![vec!["src/cli/mod.rs", "src/cli/run.rs"]]);
    assert_eq!(g.unreached, vec!["src/orphan.rs"]);
}
