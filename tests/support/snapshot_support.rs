//! Reads the VTU and PVD snapshot files back for the tests, through a strict XML parser
//! (roxmltree): a file that is not well-formed XML, or not laid out as VTK expects (one
//! `UnstructuredGrid` `Piece`, arrays of the declared lengths), fails here.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::Path;

/// One data array: components per tuple and the values (integers read as f64).
#[derive(Debug, Clone)]
pub struct Array {
    pub comps: usize,
    pub values: Vec<f64>,
}

/// A parsed `.vtu`.
#[derive(Debug)]
pub struct Vtu {
    pub points: usize,
    pub cells: usize,
    pub field: HashMap<String, Vec<f64>>,
    pub point_data: HashMap<String, Array>,
    pub positions: Vec<f64>,
    pub cell_types: Vec<f64>,
}

impl Vtu {
    /// Tuple `i` of point array `name`.
    pub fn tuple(&self, name: &str, i: usize) -> &[f64] {
        let a = &self.point_data[name];
        &a.values[i * a.comps..(i + 1) * a.comps]
    }
}

fn array(node: roxmltree::Node) -> Array {
    let comps = node
        .attribute("NumberOfComponents")
        .map_or(1, |c| c.parse().unwrap());
    assert_eq!(node.attribute("format"), Some("ascii"));
    let values = node
        .text()
        .unwrap_or("")
        .split_whitespace()
        .map(|t| {
            t.parse::<f64>()
                .unwrap_or_else(|_| panic!("not a number: {t}"))
        })
        .collect();
    Array { comps, values }
}

fn child<'a>(n: roxmltree::Node<'a, 'a>, tag: &str) -> Option<roxmltree::Node<'a, 'a>> {
    n.children().find(|c| c.has_tag_name(tag))
}

pub fn read_vtu(path: &Path) -> Vtu {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{}: not XML: {e}", path.display()));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "VTKFile");
    assert_eq!(root.attribute("type"), Some("UnstructuredGrid"));
    let grid = child(root, "UnstructuredGrid").expect("UnstructuredGrid");
    let mut field = HashMap::new();
    if let Some(f) = child(grid, "FieldData") {
        for a in f.children().filter(|c| c.has_tag_name("DataArray")) {
            field.insert(a.attribute("Name").unwrap().to_string(), array(a).values);
        }
    }
    let pieces: Vec<_> = grid
        .children()
        .filter(|c| c.has_tag_name("Piece"))
        .collect();
    assert_eq!(pieces.len(), 1, "one Piece");
    let piece = pieces[0];
    let points: usize = piece.attribute("NumberOfPoints").unwrap().parse().unwrap();
    let cells: usize = piece.attribute("NumberOfCells").unwrap().parse().unwrap();
    let mut point_data = HashMap::new();
    if let Some(pd) = child(piece, "PointData") {
        for a in pd.children().filter(|c| c.has_tag_name("DataArray")) {
            let arr = array(a);
            assert_eq!(
                arr.values.len(),
                points * arr.comps,
                "{:?}",
                a.attribute("Name")
            );
            point_data.insert(a.attribute("Name").unwrap().to_string(), arr);
        }
    }
    let pos =
        array(child(child(piece, "Points").expect("Points"), "DataArray").expect("Points array"));
    assert_eq!((pos.comps, pos.values.len()), (3, 3 * points));
    let cell_arrays: HashMap<String, Array> = child(piece, "Cells")
        .expect("Cells")
        .children()
        .filter(|c| c.has_tag_name("DataArray"))
        .map(|a| (a.attribute("Name").unwrap().to_string(), array(a)))
        .collect();
    let types = cell_arrays["types"].values.clone();
    assert_eq!(types.len(), cells);
    assert_eq!(cell_arrays["offsets"].values.len(), cells);
    let conn = &cell_arrays["connectivity"].values;
    assert_eq!(
        conn.len() as f64,
        *cell_arrays["offsets"].values.last().unwrap_or(&0.0)
    );
    assert!(conn.iter().all(|&c| c >= 0.0 && (c as usize) < points));
    Vtu {
        points,
        cells,
        field,
        point_data,
        positions: pos.values,
        cell_types: types,
    }
}

/// The (timestep, file) entries of a `.pvd`, in file order.
pub fn read_pvd(path: &Path) -> Vec<(f64, String)> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{}: not XML: {e}", path.display()));
    let root = doc.root_element();
    assert_eq!(root.attribute("type"), Some("Collection"));
    child(root, "Collection")
        .expect("Collection")
        .children()
        .filter(|c| c.has_tag_name("DataSet"))
        .map(|d| {
            (
                d.attribute("timestep").unwrap().parse().unwrap(),
                d.attribute("file").unwrap().to_string(),
            )
        })
        .collect()
}
