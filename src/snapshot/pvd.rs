//! The ParaView collection (`.pvd`) of a snapshot series: one `DataSet` per file with its
//! shear strain as the `timestep` (ParaView's animation time), in increasing order.

/// The collections ParaView opens.
pub const PARTICLES_PVD: &str = "particles.pvd";
pub const CELL_PVD: &str = "cell.pvd";

/// One file of a collection and the shear strain it was written at.
#[derive(Clone, Debug, PartialEq)]
pub struct PvdEntry {
    pub strain: f64,
    /// File name relative to the collection.
    pub file: String,
}

/// The text of a collection listing `entries` (in the order given).
pub fn collection(entries: &[PvdEntry], provenance: &str) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n");
    s.push_str(&format!(
        "<!-- {} ; timestep = shear strain -->\n",
        super::vtu::comment_safe(provenance)
    ));
    s.push_str("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    s.push_str("  <Collection>\n");
    for e in entries {
        s.push_str(&format!(
            "    <DataSet timestep=\"{:e}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
            e.strain, e.file
        ));
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    s
}
