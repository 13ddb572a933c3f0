//! VTK XML unstructured-grid files (`.vtu`, ASCII, VTK file format 0.1) written by hand: the
//! particles of a snapshot as points with one vertex cell each, and the cell box as one
//! hexahedron. Floats are written in Rust's shortest round-trip form, so a reader gets back
//! the exact f64 of the run.
//!
//! Point data of a particle file: `radius` and `diameter` (m; a Glyph of ParaView's default
//! sphere, radius 0.5, scaled by `diameter` draws the grains to size), `velocity` (lab frame,
//! m/s: peculiar + γ̇ y ex), `peculiar_velocity` (about the streaming profile), and
//! `angular_velocity` (1/s), both half a step behind the positions (leapfrog, see
//! `sim::world`), `contact_force` (Σ|F| over the particle's contacts, N), `species` (index into
//! the scene's species), `kind` (0 grain, 1 bottom wall, 2 top wall) and `id` (creation
//! order). Field data: `strain`, `time` (s since the start of shear), `shear_rate`,
//! `cell_edges` and `lees_edwards_offset`.

use crate::sim::world::{World, GRAIN};
use std::io::{self, Write};

/// When a snapshot is taken: its number in the series, the shear strain and the time (s)
/// since the start of the shear phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SnapshotTime {
    pub index: u64,
    pub strain: f64,
    pub time: f64,
}

/// VTK cell types (VTK's `vtkCellType.h`).
const VTK_VERTEX: u8 = 1;
const VTK_HEXAHEDRON: u8 = 12;

/// `text` with every `--` broken up, so that it can stand inside an XML comment.
pub fn comment_safe(text: &str) -> String {
    let mut s = text.replace("--", "- -");
    while s.contains("--") {
        s = s.replace("--", "- -");
    }
    s.trim_end_matches('-').to_string()
}

fn header<W: Write>(out: &mut W, provenance: &str) -> io::Result<()> {
    writeln!(out, "<?xml version=\"1.0\"?>")?;
    writeln!(out, "<!-- {} -->", comment_safe(provenance))?;
    writeln!(
        out,
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">"
    )?;
    writeln!(out, "  <UnstructuredGrid>")
}

/// One `DataArray` of `comps` components per tuple, a tuple per line.
fn array<W: Write, T: std::fmt::LowerExp>(
    out: &mut W,
    name: Option<&str>,
    comps: usize,
    values: impl Iterator<Item = T>,
) -> io::Result<()> {
    write!(out, "        <DataArray type=\"Float64\"")?;
    if let Some(n) = name {
        write!(out, " Name=\"{n}\"")?;
    }
    writeln!(out, " NumberOfComponents=\"{comps}\" format=\"ascii\">")?;
    for (k, v) in values.enumerate() {
        let sep = if (k + 1) % comps == 0 { '\n' } else { ' ' };
        write!(out, "{v:e}{sep}")?;
    }
    writeln!(out, "        </DataArray>")
}

/// An integer `DataArray` (one component) of VTK type `ty`.
fn int_array<W: Write, T: std::fmt::Display>(
    out: &mut W,
    ty: &str,
    name: &str,
    values: impl Iterator<Item = T>,
) -> io::Result<()> {
    writeln!(
        out,
        "        <DataArray type=\"{ty}\" Name=\"{name}\" format=\"ascii\">"
    )?;
    for (k, v) in values.enumerate() {
        let sep = if (k + 1) % 16 == 0 { '\n' } else { ' ' };
        write!(out, "{v}{sep}")?;
    }
    writeln!(out, "\n        </DataArray>")
}

/// The field data of a snapshot: its strain and time, the shear rate and the cell.
fn field_data<W: Write>(out: &mut W, w: &World, at: SnapshotTime) -> io::Result<()> {
    writeln!(out, "    <FieldData>")?;
    let one = |out: &mut W, name: &str, v: &[f64]| -> io::Result<()> {
        write!(
            out,
            "      <DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"{}\" NumberOfTuples=\"1\" format=\"ascii\">",
            v.len()
        )?;
        let text: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
        writeln!(out, "{}</DataArray>", text.join(" "))
    };
    one(out, "strain", &[at.strain])?;
    one(out, "time", &[at.time])?;
    one(out, "shear_rate", &[w.shear_rate])?;
    one(out, "cell_edges", &w.cell.l)?;
    one(out, "lees_edwards_offset", &[w.cell.offset])?;
    writeln!(out, "    </FieldData>")
}

/// Connectivity, offsets and types of `cells` cells of `per_cell` consecutive points each.
fn cells<W: Write>(out: &mut W, cells: usize, per_cell: usize, ty: u8) -> io::Result<()> {
    writeln!(out, "      <Cells>")?;
    int_array(out, "Int64", "connectivity", 0..cells * per_cell)?;
    int_array(out, "Int64", "offsets", (1..=cells).map(|c| c * per_cell))?;
    int_array(out, "UInt8", "types", std::iter::repeat_n(ty, cells))?;
    writeln!(out, "      </Cells>")
}

fn footer<W: Write>(out: &mut W) -> io::Result<()> {
    writeln!(out, "    </Piece>")?;
    writeln!(out, "  </UnstructuredGrid>")?;
    writeln!(out, "</VTKFile>")
}

/// The particles of `w` at `at` with their contact force magnitudes (`contact_force[i]`, N).
pub fn write_particles<W: Write>(
    out: &mut W,
    w: &World,
    contact_force: &[f64],
    at: SnapshotTime,
    provenance: &str,
) -> io::Result<()> {
    let n = w.len();
    header(out, provenance)?;
    field_data(out, w, at)?;
    writeln!(
        out,
        "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">"
    )?;
    writeln!(
        out,
        "      <PointData Scalars=\"diameter\" Vectors=\"velocity\">"
    )?;
    array(out, Some("radius"), 1, w.radius.iter())?;
    array(out, Some("diameter"), 1, w.radius.iter().map(|r| 2.0 * r))?;
    array(
        out,
        Some("velocity"),
        3,
        (0..n).flat_map(|i| w.lab_velocity(i)),
    )?;
    array(out, Some("peculiar_velocity"), 3, w.vel.iter().flatten())?;
    array(out, Some("angular_velocity"), 3, w.omega.iter().flatten())?;
    array(out, Some("contact_force"), 1, contact_force.iter())?;
    int_array(
        out,
        "UInt8",
        "species",
        (0..n).map(|i| w.species.get(i).copied().unwrap_or(0)),
    )?;
    int_array(
        out,
        "UInt8",
        "kind",
        (0..n).map(|i| w.kind.get(i).copied().unwrap_or(GRAIN)),
    )?;
    int_array(out, "UInt32", "id", w.id.iter())?;
    writeln!(out, "      </PointData>")?;
    writeln!(out, "      <Points>")?;
    array(out, None, 3, w.pos.iter().flatten())?;
    writeln!(out, "      </Points>")?;
    cells(out, n, 1, VTK_VERTEX)?;
    footer(out)
}

/// The cell box of `w` as one hexahedron: the periodic cell, or for a walled cell the layer
/// between the wall centre planes.
pub fn write_cell<W: Write>(
    out: &mut W,
    w: &World,
    at: SnapshotTime,
    provenance: &str,
) -> io::Result<()> {
    let [lx, ly, lz] = w.cell.l;
    let (y0, y1) = w.walls.map_or((0.0, ly), |m| (m.bottom_y, m.top_y));
    // VTK's hexahedron order: the bottom face counter-clockwise, then the top face.
    let corners = [
        [0.0, y0, 0.0],
        [lx, y0, 0.0],
        [lx, y1, 0.0],
        [0.0, y1, 0.0],
        [0.0, y0, lz],
        [lx, y0, lz],
        [lx, y1, lz],
        [0.0, y1, lz],
    ];
    header(out, provenance)?;
    field_data(out, w, at)?;
    writeln!(out, "    <Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">")?;
    writeln!(out, "      <Points>")?;
    array(out, None, 3, corners.iter().flatten())?;
    writeln!(out, "      </Points>")?;
    cells(out, 1, 8, VTK_HEXAHEDRON)?;
    footer(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_never_hold_a_double_dash() {
        for t in ["a--b", "a---b", "--x--", "x-"] {
            let s = comment_safe(t);
            assert!(!s.contains("--") && !s.ends_with('-'), "{t} → {s}");
        }
    }
}
