//! Property-based fuzzing of the CSV reader of `rheocal fit` (issue 8), with proptest:
//! - arbitrary bytes (as a file, through `Records::read`, and as lossy UTF-8 text) are read
//!   or refused with one line naming the source, never a panic;
//! - arbitrary numeric tables — column names of the records and others, cells that are
//!   finite or huge numbers, NaN, ±inf, 1e999, empty, blank or text, ragged rows, comment
//!   lines, a UTF-8 byte-order mark, CRLF line ends — read the same with and without the
//!   BOM and with LF or CRLF, and every column then either holds finite numbers (non-negative
//!   where the quantity cannot be negative, positive for error bars) or is refused with one
//!   line naming the row and the column;
//! - a fit of `jop` on such a table returns parameters or a one-line error, never a panic.
//!
//! `cargo test --release -p rheocal-calibrate --test calibrate fuzz_csv:: -- --nocapture` prints the
//! case counts.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use rheocal_calibrate::data::{Records, NON_NEGATIVE};
use rheocal_calibrate::lawfit::{fit_law, LawRequest, Settings};
use std::cell::Cell;

const BYTE_CASES: u32 = 4000;
const FILE_CASES: u32 = 500;
const TABLE_CASES: u32 = 4000;
const FIT_CASES: u32 = 300;
const BOM: &str = "\u{feff}";

fn one_line(m: &str, source: &str) -> Result<(), TestCaseError> {
    prop_assert!(!m.contains('\n'), "two lines: {m:?}");
    prop_assert!(m.contains(source), "{m:?} does not name {source}");
    Ok(())
}

/// Every column of `r` read as numbers and as error bars: values as documented, or a
/// one-line refusal naming the source.
fn check_columns(r: &Records, source: &str) -> Result<(), TestCaseError> {
    for name in r.names().to_vec() {
        match r.column(&name) {
            Ok(v) => {
                prop_assert_eq!(v.len(), r.len());
                prop_assert!(v.iter().all(|x| x.is_finite()), "{name}: {v:?}");
                if NON_NEGATIVE.contains(&name.as_str()) || name.ends_with("_err") {
                    prop_assert!(v.iter().all(|x| *x >= 0.0), "{name}: {v:?}");
                }
            }
            Err(e) => one_line(&e.to_string(), source)?,
        }
        match r.sigma_column(&name) {
            Ok(v) => prop_assert!(v.iter().all(|x| *x > 0.0 && x.is_finite()), "{name}: {v:?}"),
            Err(e) => one_line(&e.to_string(), source)?,
        }
    }
    match r.column("no-such-column") {
        Ok(_) => prop_assert!(false, "a missing column was read"),
        Err(e) => one_line(&e.to_string(), source)?,
    }
    Ok(())
}

/// Parse `text`; check what came out. Returns the column names, or `None` when refused.
fn parse_and_check(text: &str, source: &str) -> Result<Option<Vec<String>>, TestCaseError> {
    match Records::parse(text, source) {
        Ok(r) => {
            prop_assert!(!r.is_empty());
            check_columns(&r, source)?;
            Ok(Some(r.names().to_vec()))
        }
        Err(e) => {
            one_line(&e.to_string(), source)?;
            Ok(None)
        }
    }
}

/// A cell: a number in any spelling, a special value, empty, blank or text.
fn cell() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => (-1e3f64..1e3).prop_map(|v| format!("{v}")),
        2 => proptest::num::f64::ANY.prop_map(|v| format!("{v:e}")),
        1 => proptest::num::f64::ANY.prop_map(|v| format!("{v}")),
        2 => prop::sample::select(vec![
            "nan", "NaN", "inf", "-inf", "+inf", "infinity", "1e999", "-1e999", "1e-400", "",
            " ", "  0.1  ", "abc", "\"0.5\"", "\"1,5\"", "0x10", "1_000", "--1", "1e", ".",
            "-0", "+0.3", "5e-324", "1.7976931348623157e308",
        ])
        .prop_map(str::to_string),
    ]
}

/// A header name: a record column or not.
fn column_name() -> impl Strategy<Value = String> {
    prop::sample::select(vec![
        "I",
        "mu",
        "mu_err",
        "phi",
        "phi_err",
        "P",
        "Iv",
        "Theta",
        "eta_s",
        "shear_rate",
        "x",
        "",
        " I ",
        "mu ",
        "#mu",
        "\"I\"",
    ])
    .prop_map(str::to_string)
}

/// A table as text with LF line ends: header, rows (some ragged), comment lines.
fn table() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(column_name(), 1..6),
        0usize..12,
        0u8..4,
    )
        .prop_flat_map(|(names, rows, comments)| {
            let width = names.len();
            let row = prop::collection::vec(cell(), (width.saturating_sub(1))..=(width + 1));
            (
                Just(names),
                prop::collection::vec(row, rows),
                Just(comments),
            )
        })
        .prop_map(|(names, rows, comments)| {
            let mut text = String::new();
            for k in 0..comments {
                text.push_str(&format!("# comment {k}, with a comma\n"));
            }
            text.push_str(&names.join(","));
            text.push('\n');
            for (k, r) in rows.iter().enumerate() {
                text.push_str(&r.join(","));
                text.push('\n');
                if k == 2 && comments > 0 {
                    text.push_str("# between rows\n");
                }
            }
            text
        })
}

/// A runner of `cases` cases with a fixed seed (a failure replays; CI sees the same cases).
fn runner(cases: u32) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

#[test]
fn arbitrary_bytes_are_read_or_refused_in_one_line() {
    let read = Cell::new(0);
    runner(BYTE_CASES)
        .run(&prop::collection::vec(any::<u8>(), 0..400), |bytes| {
            let text = String::from_utf8_lossy(&bytes);
            if parse_and_check(&text, "bytes.csv")?.is_some() {
                read.set(read.get() + 1);
            }
            Ok(())
        })
        .unwrap();
    let dir = std::env::temp_dir().join(format!("fuzz_csv_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("data.csv");
    let source = file.display().to_string();
    runner(FILE_CASES)
        .run(&prop::collection::vec(any::<u8>(), 0..400), |bytes| {
            std::fs::write(&file, &bytes).unwrap();
            match Records::read(&file) {
                Ok(r) => check_columns(&r, &source)?,
                Err(e) => one_line(&e.to_string(), &source)?,
            }
            Ok(())
        })
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "csv fuzz: {BYTE_CASES} byte strings ({} read as tables), {FILE_CASES} byte files",
        read.get()
    );
}

#[test]
fn numeric_tables_read_alike_with_bom_and_crlf_and_columns_are_checked() {
    let (read, cells) = (Cell::new(0u64), Cell::new(0u64));
    runner(TABLE_CASES)
        .run(&table(), |text| {
            cells.set(cells.get() + text.matches(',').count() as u64 + 1);
            let plain = parse_and_check(&text, "table.csv")?;
            let crlf = text.replace('\n', "\r\n");
            prop_assert_eq!(&parse_and_check(&crlf, "table.csv")?, &plain, "CRLF");
            let bom = format!("{BOM}{text}");
            prop_assert_eq!(&parse_and_check(&bom, "table.csv")?, &plain, "BOM");
            let both = format!("{BOM}{crlf}");
            prop_assert_eq!(&parse_and_check(&both, "table.csv")?, &plain, "BOM + CRLF");
            read.set(read.get() + u64::from(plain.is_some()));
            Ok(())
        })
        .unwrap();
    println!(
        "csv fuzz: {TABLE_CASES} tables × 4 spellings (LF, CRLF, BOM, both), {} read, ~{} cells",
        read.get(),
        cells.get()
    );
    assert!(read.get() > 0, "no generated table was readable");
}

#[test]
fn a_fit_on_an_arbitrary_table_returns_parameters_or_one_line() {
    // Mostly plausible records (I in [1e-4, 1], μ in [0.2, 0.9]) with arbitrary cells mixed in.
    let column = |lo: f64, hi: f64| {
        prop::collection::vec(
            prop_oneof![6 => (lo..hi).prop_map(|v| format!("{v}")), 1 => cell()],
            0..12,
        )
    };
    let cols = (column(1e-4, 1.0), column(0.2, 0.9));
    let (fitted, refused) = (Cell::new(0u32), Cell::new(0u32));
    runner(FIT_CASES)
        .run(&cols, |(i, mu)| {
            let mut text = String::from("I,mu\n");
            for (a, b) in i.iter().zip(&mu) {
                text.push_str(&format!("{a},{b}\n"));
            }
            let Ok(records) = Records::parse(&text, "fit.csv") else {
                return Ok(());
            };
            let settings = Settings {
                profile: false,
                ..Settings::default()
            };
            match fit_law(&records, &LawRequest::new("jop"), settings) {
                Ok(_) => fitted.set(fitted.get() + 1),
                Err(e) => {
                    prop_assert!(!e.to_string().contains('\n'), "{e}");
                    refused.set(refused.get() + 1);
                }
            }
            Ok(())
        })
        .unwrap();
    println!(
        "csv fuzz: {FIT_CASES} fits of jop on arbitrary tables: {} fitted, {} refused",
        fitted.get(),
        refused.get()
    );
}
