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
//! assert_eq!(t.facets().filter(|f| f.2 != NONE).count(), 1); // … and one throat between them
//! let pore = t.power_centres(&c, &[0.01; 5]);
//! assert!((pore[0][0] - 0.5).abs() < 1e-12 || (pore[1][0] - 0.5).abs() < 1e-12);
//! ```

pub mod expansion;
pub mod geometry;
pub mod predicates;
pub mod spatial_sort;
mod triangulation;

pub use triangulation::{MAX_COORDINATE, MAX_WEIGHT};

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

impl Triangulation {
    /// The vertices of the face of cell `t` opposite its slot `k`, ordered so that the
    /// right-hand normal (b − a)×(c − a) points out of the cell (`geometry::FACE`).
    pub fn face(&self, t: usize, k: usize) -> [u32; 3] {
        let v = self.tets[t];
        geometry::FACE[k].map(|s| v[s])
    }

    /// Every face once: (cell, slot, neighbour) with cell < neighbour for the interior faces
    /// (the throats between two pores) and neighbour = `NONE` for the hull faces.
    pub fn facets(&self) -> impl Iterator<Item = (usize, usize, u32)> + '_ {
        self.neighbours.iter().enumerate().flat_map(|(t, nb)| {
            (0..4)
                .filter(move |&k| nb[k] == NONE || (t as u32) < nb[k])
                .map(move |k| (t, k, nb[k]))
        })
    }

    /// The power centre (pore centre) of every cell.
    pub fn power_centres(&self, centres: &[[f64; 3]], weights: &[f64]) -> Vec<[f64; 3]> {
        self.tets
            .iter()
            .map(|v| {
                let [a, b, c, d] = v.map(|i| i as usize);
                power_centre(
                    centres[a], weights[a], centres[b], weights[b], centres[c], weights[c],
                    centres[d], weights[d],
                )
            })
            .collect()
    }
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
    /// A coordinate beyond `MAX_COORDINATE` or a weight beyond `MAX_WEIGHT` (1e60, 1e120):
    /// the exact predicates' products could overflow.
    OutOfRange { index: usize },
    /// The construction met an inconsistency that exact predicates exclude (a cavity that is
    /// not a ball); reported instead of looping — a bug if it ever appears in range.
    Inconsistent,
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
            MeshError::OutOfRange { index } => write!(
                f,
                "point {index} has a coordinate beyond ±1e60 or a weight beyond ±1e120"
            ),
            MeshError::Inconsistent => write!(
                f,
                "internal inconsistency in the triangulation (a conflict region is not a ball)"
            ),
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
