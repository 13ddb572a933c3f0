//! Law names typed by a user: matched exactly, then ignoring case ("JOP" is jop), and an
//! unknown name gets a one-line error naming the flag it came from, the nearest known name
//! ("did you mean jop?", by the same edit distance as scene keys) and the full list.

use super::CliError;
use rheocal::scene::suggest::nearest;
use rheocal_laws::registry::{laws, LawSpec};

/// The registry law `name` stands for; `flag` ("--law", "--compare", or "" for a
/// positional argument) starts the error message.
pub fn resolve(name: &str, flag: &str) -> Result<&'static LawSpec, CliError> {
    let name = name.trim();
    if let Some(spec) = laws().iter().find(|s| s.name == name) {
        return Ok(spec);
    }
    if let Some(spec) = laws().iter().find(|s| s.name.eq_ignore_ascii_case(name)) {
        return Ok(spec);
    }
    let names: Vec<&str> = laws().iter().map(|l| l.name).collect();
    let hint = nearest(name, &names).map_or(String::new(), |s| format!("; did you mean {s}?"));
    let at = if flag.is_empty() {
        String::new()
    } else {
        format!("{flag}: ")
    };
    Err(CliError::bad(format!(
        "{at}unknown law '{name}'{hint} (known: {})",
        names.join(", ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn case_is_ignored_and_typos_get_the_nearest_name() {
        assert_eq!(resolve("JOP", "--law").unwrap().name, "jop");
        assert_eq!(
            resolve("Phi-Hyperbolic", "--law").unwrap().name,
            "phi-hyperbolic"
        );
        let e = resolve("jopp", "--compare").unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(
            e.to_string()
                .starts_with("--compare: unknown law 'jopp'; did you mean jop? (known: jop, "),
            "{e}"
        );
        let e = resolve("zzzzzzzz", "").unwrap_err().to_string();
        assert!(e.starts_with("unknown law 'zzzzzzzz' (known: jop, "), "{e}");
    }
}
