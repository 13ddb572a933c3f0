//! The file-level import graph of Rust crates, read from their source text, and its loops.
//!
//! A file imports another when it names a path into it: `use crate::…`, `use super::…`,
//! `use self::…` (groups `{a, b::{c, self}}`, globs and `pub use` re-exports included), a
//! `use` or an inline path whose first segment is a child module of the current one, and
//! inline paths such as `crate::x::y::f()` or `super::g()`. A path goes to the file of the
//! longest module prefix it names (`crate::sim::World` → `sim/mod.rs`, where the re-export
//! lives). A `mod x;` declaration is not an edge: a parent declaring its children does not
//! make it depend on them. Inline modules (`mod tests { use super::*; }`) are followed, so a
//! file's own test module importing the file is no edge. Paths into other crates are ignored:
//! a crate cannot import back from a crate that depends on it.
//!
//! Loops are the strongly connected components of the graph with two files or more (Tarjan).

use std::collections::{BTreeMap, BTreeSet, HashMap, VecDeque};

/// One lexical token: only what path resolution needs.
#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Str(String),
    /// `::`
    PathSep,
    Punct(char),
}

#[derive(Debug, Clone)]
struct Token {
    tok: Tok,
    line: usize,
}

impl Token {
    fn new(tok: Tok, line: usize) -> Self {
        Token { tok, line }
    }
}

/// Splits Rust source into identifiers, string literals, `::` and single punctuation;
/// comments, numbers, char literals and lifetimes are dropped.
fn tokenize(src: &str) -> Vec<Token> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    let at = |k: usize| c.get(k).copied().unwrap_or('\0');
    // A string body from the opening quote at `i`, `hashes` `#`s closing it (raw when
    // `raw`); returns the index past it and its text.
    let string = |mut i: usize, raw: bool, hashes: usize, line: &mut usize| {
        let start = i + 1;
        i += 1;
        loop {
            if i >= c.len() {
                return (i, c[start..].iter().collect::<String>());
            }
            match c[i] {
                '\\' if !raw => i += 2,
                '"' if (0..hashes).all(|h| at(i + 1 + h) == '#') => {
                    return (i + 1 + hashes, c[start..i].iter().collect());
                }
                ch => {
                    if ch == '\n' {
                        *line += 1;
                    }
                    i += 1;
                }
            }
        }
    };
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && at(i + 1) == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            loop {
                if i >= c.len() {
                    break;
                } else if c[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            }
        } else if ch == '"' {
            let l = line;
            let (j, s) = string(i, false, 0, &mut line);
            out.push(Token::new(Tok::Str(s), l));
            i = j;
        } else if ch == '\'' {
            // A char literal ('x', '\n', '\u{..}') or a lifetime / label ('a).
            if at(i + 1) == '\\' {
                // Past the quote, the backslash and the escaped char, then to the close.
                i += 3;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if at(i + 2) == '\'' {
                i += 3;
            } else {
                i += 1;
                while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                    i += 1;
                }
            }
        } else if ch.is_ascii_digit() {
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_' || c[i] == '.') {
                if c[i] == '.' && at(i + 1) == '.' {
                    break;
                }
                i += 1;
            }
        } else if ch.is_alphabetic() || ch == '_' {
            let start = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            let word: String = c[start..i].iter().collect();
            let raw_prefix = word == "r" || word == "br" || word == "cr";
            if raw_prefix && (at(i) == '"' || at(i) == '#') {
                let mut hashes = 0;
                while at(i + hashes) == '#' {
                    hashes += 1;
                }
                if at(i + hashes) == '"' {
                    let l = line;
                    let (j, s) = string(i + hashes, true, hashes, &mut line);
                    out.push(Token::new(Tok::Str(s), l));
                    i = j;
                    continue;
                }
                if word == "r" && hashes == 1 {
                    // A raw identifier r#name.
                    let start = i + 1;
                    i = start;
                    while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                        i += 1;
                    }
                    let name = c[start..i].iter().collect();
                    out.push(Token::new(Tok::Ident(name), line));
                    continue;
                }
            }
            if (word == "b" || word == "c") && at(i) == '"' {
                let l = line;
                let (j, s) = string(i, false, 0, &mut line);
                out.push(Token::new(Tok::Str(s), l));
                i = j;
                continue;
            }
            if word == "b" && at(i) == '\'' {
                // A byte literal b'x' / b'\n'.
                i += if at(i + 1) == '\\' { 3 } else { 1 };
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
                continue;
            }
            out.push(Token::new(Tok::Ident(word), line));
        } else if ch == ':' && at(i + 1) == ':' {
            out.push(Token::new(Tok::PathSep, line));
            i += 2;
        } else if ch == '$' && c[i + 1..].starts_with(&['c', 'r', 'a', 't', 'e']) {
            // `$crate` in a macro is the crate that defines it.
            out.push(Token {
                tok: Tok::Ident("crate".into()),
                line,
            });
            i += 6;
        } else {
            out.push(Token::new(Tok::Punct(ch), line));
            i += 1;
        }
    }
    out
}

/// A `mod name;` declaration (no body) and where it sits.
#[derive(Debug)]
struct ModDecl {
    name: String,
    /// Its `#[path = "…"]`, if any.
    path_attr: Option<String>,
    /// The inline modules around it (`mod outer { mod name; }`).
    inline: Vec<String>,
}

/// A path the file names, not yet resolved.
#[derive(Debug)]
struct NamedPath {
    /// The inline modules around it, inside the file's own module.
    inline: Vec<String>,
    /// Segments as written: `crate`/`super`/`self`/a bare name first.
    segs: Vec<String>,
    line: usize,
}

#[derive(Debug, Default)]
struct Scan {
    mods: Vec<ModDecl>,
    paths: Vec<NamedPath>,
}

/// Keywords that start no module path.
const KEYWORDS: [&str; 12] = [
    "as", "dyn", "fn", "for", "impl", "in", "let", "mut", "pub", "ref", "where", "Self",
];

fn ident(t: Option<&Token>) -> Option<&str> {
    match t {
        Some(Token {
            tok: Tok::Ident(s), ..
        }) => Some(s.as_str()),
        _ => None,
    }
}

fn is(t: Option<&Token>, want: &Tok) -> bool {
    t.map_or(false, |t| &t.tok == want)
}

/// Reads the use tree at `tokens[*i..]` under `prefix`, pushing every leaf path (a group's
/// `self` and a glob's module are leaves too) into `out`.
fn use_tree(tokens: &[Token], i: &mut usize, prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    let mut cur = prefix;
    if is(tokens.get(*i), &Tok::PathSep) {
        // `use ::name` — an extern crate.
        cur.push("::".into());
        *i += 1;
    }
    loop {
        match tokens.get(*i).map(|t| &t.tok) {
            Some(Tok::Ident(name)) => {
                *i += 1;
                let group_self = name == "self" && !cur.is_empty();
                if !group_self {
                    cur.push(name.clone());
                }
                if !group_self && is(tokens.get(*i), &Tok::PathSep) {
                    *i += 1;
                    continue;
                }
                if ident(tokens.get(*i)) == Some("as") {
                    *i += 2;
                }
                out.push(cur);
                return;
            }
            Some(Tok::Punct('*')) => {
                *i += 1;
                out.push(cur);
                return;
            }
            Some(Tok::Punct('{')) => {
                *i += 1;
                loop {
                    match tokens.get(*i).map(|t| &t.tok) {
                        None => return,
                        Some(Tok::Punct('}')) => {
                            *i += 1;
                            return;
                        }
                        Some(Tok::Punct(',')) => *i += 1,
                        _ => use_tree(tokens, i, cur.clone(), out),
                    }
                }
            }
            _ => return,
        }
    }
}

/// The module declarations and named paths of one file.
fn scan(src: &str) -> Scan {
    let t = tokenize(src);
    let mut s = Scan::default();
    let mut depth = 0usize;
    // Inline modules open around the cursor: (name, brace depth inside it).
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut pending_path: Option<String> = None;
    let names = |inline: &[(String, usize)]| inline.iter().map(|m| m.0.clone()).collect();
    let mut i = 0;
    while i < t.len() {
        let prev_sep = i > 0 && t[i - 1].tok == Tok::PathSep;
        match &t[i].tok {
            Tok::Punct('#') if is(t.get(i + 1), &Tok::Punct('[')) => {
                // #[path = "…"] before a `mod`.
                if ident(t.get(i + 2)) == Some("path") && is(t.get(i + 3), &Tok::Punct('=')) {
                    if let Some(Token {
                        tok: Tok::Str(p), ..
                    }) = t.get(i + 4)
                    {
                        pending_path = Some(p.clone());
                    }
                }
                i += 2;
                depth += 1;
                continue;
            }
            Tok::Ident(w) if w == "mod" && !prev_sep => {
                if let Some(name) = ident(t.get(i + 1)) {
                    let name = name.to_string();
                    if is(t.get(i + 2), &Tok::Punct(';')) {
                        s.mods.push(ModDecl {
                            name,
                            path_attr: pending_path.take(),
                            inline: names(&inline),
                        });
                        i += 3;
                        continue;
                    }
                    if is(t.get(i + 2), &Tok::Punct('{')) {
                        pending_path = None;
                        depth += 1;
                        inline.push((name, depth));
                        i += 3;
                        continue;
                    }
                }
            }
            Tok::Ident(w) if w == "use" && !prev_sep => {
                let line = t[i].line;
                i += 1;
                let mut leaves = Vec::new();
                use_tree(&t, &mut i, Vec::new(), &mut leaves);
                for segs in leaves {
                    s.paths.push(NamedPath {
                        inline: names(&inline),
                        segs,
                        line,
                    });
                }
                continue;
            }
            Tok::Ident(w)
                if !prev_sep
                    && !KEYWORDS.contains(&w.as_str())
                    && is(t.get(i + 1), &Tok::PathSep) =>
            {
                // `pub(in crate::x)` restricts visibility: it imports nothing.
                let visibility = i >= 2
                    && ident(t.get(i - 1)) == Some("in")
                    && is(t.get(i - 2), &Tok::Punct('('));
                let line = t[i].line;
                let mut segs = vec![w.clone()];
                i += 1;
                while is(t.get(i), &Tok::PathSep) {
                    match ident(t.get(i + 1)) {
                        Some(n) => {
                            segs.push(n.to_string());
                            i += 2;
                        }
                        None => break,
                    }
                }
                if !visibility {
                    s.paths.push(NamedPath {
                        inline: names(&inline),
                        segs,
                        line,
                    });
                }
                continue;
            }
            Tok::Punct('{') | Tok::Punct('[') | Tok::Punct('(') => depth += 1,
            Tok::Punct('}') | Tok::Punct(']') | Tok::Punct(')') => {
                if inline.last().map_or(false, |m| m.1 == depth) {
                    inline.pop();
                }
                depth = depth.saturating_sub(1);
            }
            Tok::Punct(';') => pending_path = None,
            _ => {}
        }
        i += 1;
    }
    s
}

/// `a/b/../c` → `a/c`.
fn normalize(path: &str) -> String {
    let mut parts: Vec<&str> = Vec::new();
    for p in path.split('/') {
        match p {
            "" | "." => {}
            ".." if parts.last().map_or(false, |l| *l != "..") => {
                parts.pop();
            }
            _ => parts.push(p),
        }
    }
    parts.join("/")
}

fn parent_dir(file: &str) -> &str {
    file.rsplit_once('/').map_or("", |(d, _)| d)
}

/// The folder a file's `mod x;` children live in: its own for `lib.rs`, `main.rs`, `mod.rs`
/// (and crate roots), `dir/stem` for `dir/stem.rs`.
fn children_dir(file: &str, is_root: bool) -> String {
    let dir = parent_dir(file);
    if is_root || file.ends_with("/mod.rs") || file == "mod.rs" {
        dir.to_string()
    } else {
        let stem = file.rsplit('/').next().unwrap().trim_end_matches(".rs");
        if dir.is_empty() {
            stem.to_string()
        } else {
            format!("{dir}/{stem}")
        }
    }
}

/// The import graph of a set of files. Nodes are file paths as given.
#[derive(Debug, Default)]
pub struct Graph {
    /// file → file it imports → the first line naming it.
    pub edges: BTreeMap<String, BTreeMap<String, usize>>,
    /// Files of the set that no crate root reaches through `mod` declarations.
    pub unreached: Vec<String>,
    /// `mod` declarations whose file is not in the set: "file: mod name".
    pub missing: Vec<String>,
}

/// The graph of `files` (path → source text) for the crates rooted at `roots`.
pub fn build(files: &BTreeMap<String, String>, roots: &[&str]) -> Graph {
    let scans: HashMap<&str, Scan> = files.iter().map(|(p, s)| (p.as_str(), scan(s))).collect();
    let mut g = Graph::default();
    let mut reached = BTreeSet::new();
    for root in roots {
        // Module tree of this crate: module path → file, and file → its module path.
        let mut module_file: HashMap<Vec<String>, String> = HashMap::new();
        let mut file_module: Vec<(String, Vec<String>)> = Vec::new();
        let mut queue = VecDeque::from([(root.to_string(), Vec::<String>::new(), true)]);
        while let Some((file, module, is_root)) = queue.pop_front() {
            let Some(sc) = scans.get(file.as_str()) else {
                continue;
            };
            if module_file.contains_key(&module) {
                continue;
            }
            module_file.insert(module.clone(), file.clone());
            file_module.push((file.clone(), module.clone()));
            reached.insert(file.clone());
            let kids = children_dir(&file, is_root);
            for m in &sc.mods {
                let mut base = kids.clone();
                for n in &m.inline {
                    base = format!("{base}/{n}");
                }
                let candidates = match &m.path_attr {
                    Some(p) if m.inline.is_empty() => vec![format!("{}/{p}", parent_dir(&file))],
                    Some(p) => vec![format!("{base}/{p}")],
                    None => vec![
                        format!("{base}/{}.rs", m.name),
                        format!("{base}/{}/mod.rs", m.name),
                    ],
                };
                let found = candidates
                    .iter()
                    .map(|c| normalize(c))
                    .find(|c| files.contains_key(c));
                let mut child = module.clone();
                child.extend(m.inline.iter().cloned());
                child.push(m.name.clone());
                match found {
                    Some(f) => queue.push_back((f, child, false)),
                    None => g.missing.push(format!("{file}: mod {}", m.name)),
                }
            }
        }
        for (file, module) in &file_module {
            for p in &scans[file.as_str()].paths {
                let mut here = module.clone();
                here.extend(p.inline.iter().cloned());
                let Some(target) = resolve(&here, &p.segs, &module_file) else {
                    continue;
                };
                if target != *file {
                    g.edges
                        .entry(file.clone())
                        .or_default()
                        .entry(target.clone())
                        .or_insert(p.line);
                }
            }
        }
    }
    g.unreached = files
        .keys()
        .filter(|f| !reached.contains(*f))
        .cloned()
        .collect();
    g
}

/// The file a path names from module `here`, if it is in this crate.
fn resolve(
    here: &[String],
    segs: &[String],
    module_file: &HashMap<Vec<String>, String>,
) -> Option<String> {
    let first = segs.first()?.as_str();
    let mut abs: Vec<String> = match first {
        "crate" => Vec::new(),
        "self" | "super" => here.to_vec(),
        "::" => return None,
        _ => {
            // A bare name: a child module of the current one, or not ours.
            let mut child = here.to_vec();
            child.push(first.to_string());
            if !module_file.contains_key(&child) {
                return None;
            }
            here.to_vec()
        }
    };
    let mut rest = segs;
    if first == "crate" {
        rest = &segs[1..];
    }
    for s in rest {
        match s.as_str() {
            "self" => {}
            "super" => {
                abs.pop()?;
            }
            _ => abs.push(s.clone()),
        }
    }
    (0..=abs.len())
        .rev()
        .find_map(|n| module_file.get(&abs[..n]).cloned())
}

/// The strongly connected components of `g` with two files or more (Tarjan), each sorted,
/// in order of their first file.
pub fn loops(g: &Graph) -> Vec<Vec<String>> {
    struct T<'a> {
        g: &'a Graph,
        index: HashMap<&'a str, usize>,
        low: HashMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        next: usize,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(t: &mut T<'a>, v: &'a str) {
        t.index.insert(v, t.next);
        t.low.insert(v, t.next);
        t.next += 1;
        t.stack.push(v);
        t.on.insert(v);
        if let Some(ws) = t.g.edges.get(v) {
            for w in ws.keys() {
                let w = w.as_str();
                if !t.index.contains_key(w) {
                    visit(t, w);
                    let lw = t.low[w];
                    let lv = t.low.get_mut(v).unwrap();
                    *lv = (*lv).min(lw);
                } else if t.on.contains(w) {
                    let iw = t.index[w];
                    let lv = t.low.get_mut(v).unwrap();
                    *lv = (*lv).min(iw);
                }
            }
        }
        if t.low[v] == t.index[v] {
            let mut comp = Vec::new();
            loop {
                let w = t.stack.pop().unwrap();
                t.on.remove(w);
                comp.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                t.out.push(comp);
            }
        }
    }
    let mut t = T {
        g,
        index: HashMap::new(),
        low: HashMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        next: 0,
        out: Vec::new(),
    };
    let nodes: BTreeSet<&str> = g
        .edges
        .iter()
        .flat_map(|(a, bs)| std::iter::once(a.as_str()).chain(bs.keys().map(|b| b.as_str())))
        .collect();
    for v in nodes {
        if !t.index.contains_key(v) {
            visit(&mut t, v);
        }
    }
    t.out.sort();
    t.out
}

/// A shortest cycle through the first file of `comp` inside it: the files in order, the
/// first repeated at the end.
pub fn cycle(g: &Graph, comp: &[String]) -> Vec<String> {
    let inside: BTreeSet<&str> = comp.iter().map(|s| s.as_str()).collect();
    let start = comp[0].as_str();
    let mut from: HashMap<&str, &str> = HashMap::new();
    let mut queue = VecDeque::from([start]);
    while let Some(v) = queue.pop_front() {
        for w in g.edges.get(v).into_iter().flat_map(|m| m.keys()) {
            let w = w.as_str();
            if w == start {
                // Walk back from v to start, then read it forwards.
                let mut path = vec![v.to_string()];
                let mut u = v;
                while u != start {
                    u = from[u];
                    path.push(u.to_string());
                }
                path.reverse();
                path.push(start.to_string());
                return path;
            }
            if inside.contains(w) && w != start && !from.contains_key(w) {
                from.insert(w, v);
                queue.push_back(w);
            }
        }
    }
    Vec::new()
}

/// One line per loop: its files, then one cycle through them with the line of each import.
pub fn describe(g: &Graph, loops: &[Vec<String>]) -> String {
    let mut s = String::new();
    for comp in loops {
        s.push_str(&format!(
            "loop of {} files: {}\n",
            comp.len(),
            comp.join(", ")
        ));
        let c = cycle(g, comp);
        let steps: Vec<String> = c
            .windows(2)
            .map(|w| format!("{}:{}", w[0], g.edges[&w[0]][&w[1]]))
            .collect();
        s.push_str(&format!("  cycle: {} → {}\n", steps.join(" → "), c[0]));
    }
    s
}
