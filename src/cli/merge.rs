//! `rheocal merge DIR... --out DIR`: joins the `rheology.csv` of sweep shards run into
//! separate folders (e.g. one per Slurm array task on node-local disks) into one table.
//! Rows are keyed by their scene hash (the first column): a scene present in several shards
//! is kept once, and shards with other columns are refused rather than mixed. The table
//! starts with its header; its provenance (the inputs) goes to `rheology.csv.meta.json`.

use super::CliError;
use std::collections::HashSet;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Arguments of `rheocal merge`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Sweep output folders (each with a rheology.csv), or rheology.csv files.
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// Folder of the merged rheology.csv (created if missing; an existing table is merged too).
    #[arg(long)]
    pub out: PathBuf,
}

fn table_path(p: &Path) -> PathBuf {
    if p.is_dir() {
        p.join("rheology.csv")
    } else {
        p.to_path_buf()
    }
}

/// Header and rows of one table.
fn read(path: &Path) -> Result<(Vec<String>, Vec<Vec<String>>), CliError> {
    let mut rdr = super::csv_meta::reader(false)
        .from_path(path)
        .map_err(|e| CliError::bad(format!("{}: cannot read: {e}", path.display())))?;
    let header: Vec<String> = rdr
        .headers()
        .map_err(|e| CliError::bad(format!("{}: {e}", path.display())))?
        .iter()
        .map(str::to_string)
        .collect();
    if header.first().map(String::as_str) != Some("scene_hash") {
        return Err(CliError::bad(format!(
            "{}: not a rheocal sweep table (the first column must be scene_hash)",
            path.display()
        )));
    }
    let mut rows = Vec::new();
    for (i, r) in rdr.records().enumerate() {
        let r = r.map_err(|e| CliError::bad(format!("{}: row {}: {e}", path.display(), i + 1)))?;
        rows.push(r.iter().map(str::to_string).collect());
    }
    Ok((header, rows))
}

/// The merged table: the first input's header, rows in input order, each scene once.
pub fn merge_tables(
    tables: &[(PathBuf, Vec<String>, Vec<Vec<String>>)],
) -> Result<(Vec<String>, Vec<Vec<String>>, usize), CliError> {
    let header = tables.first().map(|t| t.1.clone()).unwrap_or_default();
    let mut seen = HashSet::new();
    let (mut rows, mut duplicates) = (Vec::new(), 0);
    for (path, h, rs) in tables {
        if *h != header {
            return Err(CliError::bad(format!(
                "{} has other columns ({}) than {} ({}): these shards are not of one sweep",
                path.display(),
                h.join(","),
                tables[0].0.display(),
                header.join(",")
            )));
        }
        for r in rs {
            if seen.insert(r[0].clone()) {
                rows.push(r.clone());
            } else {
                duplicates += 1;
            }
        }
    }
    Ok((header, rows, duplicates))
}

pub fn main(args: &Args) -> Result<(), CliError> {
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::failed(format!("cannot create {}: {e}", args.out.display())))?;
    let target = args.out.join("rheology.csv");
    let mut inputs: Vec<PathBuf> = Vec::new();
    if target.exists() {
        inputs.push(target.clone());
    }
    for p in &args.inputs {
        let t = table_path(p);
        if !t.exists() {
            return Err(CliError::bad(format!(
                "{}: no such sweep table",
                t.display()
            )));
        }
        if !inputs
            .iter()
            .any(|q| q.canonicalize().ok() == t.canonicalize().ok())
        {
            inputs.push(t);
        }
    }
    let tables: Vec<(PathBuf, Vec<String>, Vec<Vec<String>>)> = inputs
        .iter()
        .map(|p| read(p).map(|(h, r)| (p.clone(), h, r)))
        .collect::<Result<_, _>>()?;
    let (header, rows, duplicates) = merge_tables(&tables)?;
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(&header)
        .map_err(|e| CliError::failed(format!("CSV: {e}")))?;
    for r in &rows {
        w.write_record(r)
            .map_err(|e| CliError::failed(format!("CSV: {e}")))?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::failed(format!("CSV: {e}")))?;
    // Write beside the target and rename: an interrupted merge leaves the old table whole.
    let tmp = args.out.join(".rheology.csv.merging");
    let mut f = std::fs::File::create(&tmp)?;
    f.write_all(&bytes)?;
    f.sync_all()?;
    std::fs::rename(&tmp, &target)?;
    let sources: Vec<String> = inputs.iter().map(|p| p.display().to_string()).collect();
    super::csv_meta::write_meta(
        &target,
        "rheocal merge",
        serde_json::json!({"merged_from": sources, "scenes": rows.len(), "duplicates_dropped": duplicates}),
    )?;
    println!(
        "merged {} table(s) into {}: {} scene(s), {} duplicate row(s) dropped",
        tables.len(),
        target.display(),
        rows.len(),
        duplicates
    );
    Ok(())
}
