//! Rheology records read from a CSV file: a header row of named columns, one record per
//! row. Columns are parsed and checked only when a fit asks for them, so an unused column
//! may hold anything; a used one must be a finite number in every row (and non-negative
//! where the quantity cannot be negative), or the error names the row and the column.
//! The header must name each column once and every row must have a cell for every
//! column. Lines starting with `#` are skipped (older rheocal files began with a `#`
//! provenance line). A `quality` column flags rows: anything other than `ok` is flagged.

use std::fmt;
use std::path::Path;

/// Record columns that hold quantities which cannot be negative (dimensionless numbers,
/// friction coefficients, packing fractions, viscosities, pressures, error bars).
pub const NON_NEGATIVE: &[&str] = &[
    "I",
    "Iv",
    "mu",
    "phi",
    "P",
    "shear_rate",
    "Theta",
    "eta_s",
    "eta_n",
];

/// The column that flags rows, written by `rheocal sweep`; absent means every row is ok.
pub const QUALITY_COLUMN: &str = "quality";
/// The one `quality` value of an unflagged row.
pub const QUALITY_OK: &str = "ok";

/// A CSV problem, in one line that names the row and the column where it can.
#[derive(Debug, Clone, PartialEq)]
pub struct DataError(pub String);

impl fmt::Display for DataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DataError {}

/// `text` for a one-line message: control characters (a quoted cell may hold a line break)
/// escaped as in Rust source.
fn shown(text: &str) -> String {
    text.escape_debug().to_string()
}

/// One cell as read: a number (possibly NaN or infinite), empty, or text.
#[derive(Debug, Clone, PartialEq)]
enum Cell {
    Num(f64),
    Missing,
    Text(String),
}

impl Cell {
    fn of(s: &str) -> Cell {
        if s.is_empty() {
            Cell::Missing
        } else {
            s.parse()
                .map_or_else(|_| Cell::Text(s.to_string()), Cell::Num)
        }
    }
}

/// The table: the column names and the cells, parsed once when read.
#[derive(Debug, Clone)]
pub struct Records {
    names: Vec<String>,
    rows: Vec<Vec<Cell>>,
    source: String,
}

impl Records {
    /// Reads a CSV file with a header row.
    pub fn read(path: &Path) -> Result<Records, DataError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| DataError(format!("cannot read {}: {e}", path.display())))?;
        Records::parse(&text, &path.display().to_string())
    }

    /// Parses CSV text with a header row; `source` names the text in error messages.
    pub fn parse(text: &str, source: &str) -> Result<Records, DataError> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(true)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(text.as_bytes());
        let names: Vec<String> = reader
            .headers()
            .map_err(|e| DataError(format!("{source}: cannot read the header row: {e}")))?
            .iter()
            .map(str::to_string)
            .collect();
        if names.iter().all(|n| n.is_empty()) {
            return Err(DataError(format!("{source}: the header row is empty")));
        }
        let header_line = reader.position().line().saturating_sub(1).max(1);
        for (j, n) in names.iter().enumerate() {
            if let Some(k) = names[..j].iter().position(|m| m == n) {
                return Err(DataError(format!(
                    "{source}: line {header_line}, column '{}': named twice (columns {} and {})",
                    shown(n),
                    k + 1,
                    j + 1
                )));
            }
        }
        let mut rows = Vec::new();
        for (i, rec) in reader.records().enumerate() {
            let rec = rec.map_err(|e| DataError(format!("{source}: row {}: {e}", i + 1)))?;
            let line = rec.position().map_or(0, |p| p.line());
            if rec.len() < names.len() {
                return Err(DataError(format!(
                    "{source}: line {line}, column '{}': missing (the row has {} cells, the header {} columns)",
                    shown(&names[rec.len()]),
                    rec.len(),
                    names.len()
                )));
            }
            if rec.len() > names.len() {
                return Err(DataError(format!(
                    "{source}: line {line}, column {}: a cell beyond the header's {} columns",
                    names.len() + 1,
                    names.len()
                )));
            }
            rows.push(rec.iter().map(Cell::of).collect());
        }
        if rows.is_empty() {
            return Err(DataError(format!(
                "{source}: no data rows after the header"
            )));
        }
        Ok(Records {
            names,
            rows,
            source: source.to_string(),
        })
    }

    /// Builds records from named columns of numbers (for tests, examples and benches).
    pub fn from_columns(columns: &[(&str, &[f64])]) -> Records {
        let n = columns.first().map_or(0, |c| c.1.len());
        let rows = (0..n)
            .map(|i| columns.iter().map(|c| Cell::Num(c.1[i])).collect())
            .collect();
        Records {
            names: columns.iter().map(|c| c.0.to_string()).collect(),
            rows,
            source: "<memory>".into(),
        }
    }

    /// Number of data rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True if there is no data row (never, for parsed records).
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// True if the header has this column.
    pub fn has(&self, name: &str) -> bool {
        self.names.iter().any(|n| n == name)
    }

    /// The column names in file order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Rows flagged by the [`QUALITY_COLUMN`]: (row number from 1, its value) for every row
    /// whose value is not [`QUALITY_OK`] (an empty cell is flagged too). None without the column.
    pub fn flagged(&self) -> Vec<(usize, String)> {
        let Some(j) = self.names.iter().position(|n| n == QUALITY_COLUMN) else {
            return vec![];
        };
        self.rows
            .iter()
            .enumerate()
            .filter_map(|(i, row)| {
                let text = match row.get(j).unwrap_or(&Cell::Missing) {
                    Cell::Text(t) if t == QUALITY_OK => return None,
                    Cell::Text(t) => t.clone(),
                    Cell::Num(v) => v.to_string(),
                    Cell::Missing => "empty".to_string(),
                };
                Some((i + 1, text))
            })
            .collect()
    }

    /// The records without the rows numbered (from 1) in `rows`.
    pub fn without_rows(&self, rows: &[usize]) -> Records {
        Records {
            names: self.names.clone(),
            rows: self
                .rows
                .iter()
                .enumerate()
                .filter(|(i, _)| !rows.contains(&(i + 1)))
                .map(|(_, r)| r.clone())
                .collect(),
            source: self.source.clone(),
        }
    }

    /// One column as numbers: every row must hold a finite number, non-negative for the
    /// columns of [`NON_NEGATIVE`] and for error bars (`*_err`).
    pub fn column(&self, name: &str) -> Result<Vec<f64>, DataError> {
        let j = self.names.iter().position(|n| n == name).ok_or_else(|| {
            let names: Vec<String> = self.names.iter().map(|n| shown(n)).collect();
            DataError(format!(
                "{}: no column '{}' (columns: {})",
                self.source,
                shown(name),
                names.join(", ")
            ))
        })?;
        let non_negative = NON_NEGATIVE.contains(&name) || name.ends_with("_err");
        let mut out = Vec::with_capacity(self.rows.len());
        for (i, row) in self.rows.iter().enumerate() {
            // Rows are numbered from 1 after the header; the message is built only on error.
            let at = || format!("{}: row {}, column '{}'", self.source, i + 1, shown(name));
            let v = match row.get(j).unwrap_or(&Cell::Missing) {
                Cell::Missing => return Err(DataError(format!("{}: missing value", at()))),
                Cell::Text(t) => {
                    return Err(DataError(format!(
                        "{}: '{}' is not a number",
                        at(),
                        shown(t)
                    )))
                }
                Cell::Num(v) => *v,
            };
            if !v.is_finite() {
                return Err(DataError(format!("{}: {v} is not a finite number", at())));
            }
            if non_negative && v < 0.0 {
                return Err(DataError(format!(
                    "{}: {v} is negative, which '{name}' cannot be",
                    at()
                )));
            }
            out.push(v);
        }
        Ok(out)
    }

    /// An error-bar column: as [`Records::column`], and every value strictly positive
    /// (a zero error bar would give its point infinite weight).
    pub fn sigma_column(&self, name: &str) -> Result<Vec<f64>, DataError> {
        let s = self.column(name)?;
        if let Some(i) = s.iter().position(|&v| v <= 0.0) {
            return Err(DataError(format!(
                "{}: row {}, column '{name}': error bar {} must be positive",
                self.source,
                i + 1,
                s[i]
            )));
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_named_columns_in_any_order() {
        let r = Records::parse("mu,I\n0.4,0.01\n0.5,0.1\n", "t.csv").unwrap();
        assert_eq!(r.column("I").unwrap(), vec![0.01, 0.1]);
        assert_eq!(r.column("mu").unwrap(), vec![0.4, 0.5]);
    }

    #[test]
    fn bad_cells_name_row_and_column() {
        let r =
            Records::parse("I,mu,x\n0.01,0.4,a\n0.1,NaN,b\n0.2,,c\n-1,0.5,d\n", "t.csv").unwrap();
        let e = r.column("mu").unwrap_err().0;
        assert_eq!(e, "t.csv: row 2, column 'mu': NaN is not a finite number");
        let r2 = Records::parse("I,mu\n0.01,0.4\n0.2,\n", "t.csv").unwrap();
        assert_eq!(
            r2.column("mu").unwrap_err().0,
            "t.csv: row 2, column 'mu': missing value"
        );
        let r3 = Records::parse("I,mu\n-1,0.5\n", "t.csv").unwrap();
        assert_eq!(
            r3.column("I").unwrap_err().0,
            "t.csv: row 1, column 'I': -1 is negative, which 'I' cannot be"
        );
        assert!(r.column("x").unwrap_err().0.contains("'a' is not a number"));
        assert!(r.column("zz").unwrap_err().0.contains("no column 'zz'"));
    }

    #[test]
    fn duplicate_columns_and_short_rows_name_file_line_and_column() {
        let e = Records::parse("I,mu,phi,mu\n0.1,0.4,0.6,0.41\n", "t.csv").unwrap_err();
        assert_eq!(
            e.0,
            "t.csv: line 1, column 'mu': named twice (columns 2 and 4)"
        );
        // An old file's provenance line shifts the line numbers; it is still read.
        let e = Records::parse(
            "# rheocal 0.1\nI,mu,mu_err\n0.1,0.4,0.01\n0.2,0.45\n",
            "t.csv",
        )
        .unwrap_err();
        assert_eq!(
            e.0,
            "t.csv: line 4, column 'mu_err': missing (the row has 2 cells, the header 3 columns)"
        );
        let e = Records::parse("I,mu\n0.1,0.4,9\n", "t.csv").unwrap_err();
        assert_eq!(
            e.0,
            "t.csv: line 2, column 3: a cell beyond the header's 2 columns"
        );
        let old = Records::parse("# rheocal 0.1\nI,mu\n0.1,0.4\n", "t.csv").unwrap();
        assert_eq!(old.column("mu").unwrap(), vec![0.4]);
    }

    #[test]
    fn quality_flags_every_row_not_ok() {
        let r = Records::parse(
            "I,mu,quality\n0.1,0.4,ok\n0.2,0.45,not_steady\n0.3,0.5,\n0.4,0.52,ok\n",
            "t.csv",
        )
        .unwrap();
        let f = r.flagged();
        assert_eq!(
            f,
            vec![(2, "not_steady".to_string()), (3, "empty".to_string())]
        );
        let kept = r.without_rows(&[2, 3]);
        assert_eq!(kept.column("I").unwrap(), vec![0.1, 0.4]);
        let plain = Records::parse("I,mu\n0.1,0.4\n", "t.csv").unwrap();
        assert!(plain.flagged().is_empty());
    }

    #[test]
    fn zero_error_bar_is_rejected() {
        let r = Records::parse("I,mu_err\n0.1,0.01\n0.2,0\n", "t.csv").unwrap();
        assert!(r.sigma_column("mu_err").unwrap_err().0.contains("row 2"));
    }
}
