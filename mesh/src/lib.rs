//! `rheocal-mesh`: a dependency-free, robust 3-D regular (weighted Delaunay) triangulation of
//! weighted points — sphere centres with weights r² — for the pore network of the PFV
//! (pore-scale finite volume) coupling: each tetrahedron is a pore, its power centre the pore
//! centre, each face a throat.
//!
//! Robust: orientation and power tests are filtered floating point with an exact fallback in
//! expansion arithmetic, and exact ties (cospherical, coplanar inputs such as lattices) are
//! broken by a symbolic perturbation of the weights, so every input of finite doubles gives a
//! valid triangulation — the regular triangulation of the perturbed weights (`predicates`).
//! Deterministic: the same input gives the same cells in the same order.
//!
//! ```
//! use rheocal_mesh::{regular_triangulation, NONE};
//! let c = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [2.0, 2.0, 2.0]];
//! let t = regular_triangulation(&c, &[0.01; 5]).unwrap();
//! assert_eq!(t.tets.len(), 2); // the bipyramid's two cells …
//! assert_eq!(t.neighbours.iter().flatten().filter(|&&n| n == NONE).count(), 6); // … six hull faces
//! ```

pub mod expansion;
pub mod geometry;
pub mod predicates;
pub mod spatial_sort;
mod triangulation;

pub use geometry::{power_centre, solid_angle, tet_volume};

/// "No cell": the neighbour across a convex-hull face.
pub const NONE: u32 = u32::MAX;

/// A regular triangulation of weighted points.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Triangulation {
    /// Finite tetrahedra: vertex indices into the input, positively oriented
    /// (`predicates::orient3d > 0`, i.e. `tet_volume > 0`).
    pub tets: Vec<[u32; 4]>,
    /// `neighbours[t][k]`: the cell across the face opposite vertex slot k of cell t, or `NONE`
    /// on the convex hull. Mutual: the neighbour lists t back across the same face.
    pub neighbours: Vec<[u32; 4]>,
    /// Input indices absent from the triangulation (power-redundant, or duplicates), ascending.
    pub hidden: Vec<u32>,
}

/// Why no triangulation could be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MeshError {
    /// Fewer than four points.
    TooFewPoints { n: usize },
    /// All points coplanar (or collinear, or equal): no tetrahedron exists.
    Flat,
    /// A coordinate or weight is NaN or infinite.
    NonFinite { index: usize },
    /// `weights` and `centres` differ in length.
    WeightCount { centres: usize, weights: usize },
    /// More points than 32-bit vertex indices can number.
    TooManyPoints { n: usize },
}

impl std::fmt::Display for MeshError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeshError::TooFewPoints { n } => {
                write!(f, "triangulation needs at least 4 points, got {n}")
            }
            MeshError::Flat => write!(
                f,
                "all points are coplanar: no tetrahedron (the packing is flat)"
            ),
            MeshError::NonFinite { index } => {
                write!(f, "point {index} has a non-finite coordinate or weight")
            }
            MeshError::WeightCount { centres, weights } => {
                write!(f, "{centres} centres but {weights} weights")
            }
            MeshError::TooManyPoints { n } => {
                write!(f, "{n} points exceed the 32-bit vertex index range")
            }
        }
    }
}

impl std::error::Error for MeshError {}

/// The regular triangulation of the points `centres` with weights `weights` (= r² for spheres):
/// the tetrahedra whose power sphere (orthosphere) no other point penetrates, covering the
/// convex hull of the points. Points whose power cell is empty (inside the union of the others'
/// power, such as a small sphere swallowed by a big one) and exact duplicates (all but the one
/// with the largest weight, then the smallest index) are `hidden`.
pub fn regular_triangulation(
    centres: &[[f64; 3]],
    weights: &[f64],
) -> Result<Triangulation, MeshError> {
    triangulation::build(centres, weights)
}
