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

pub mod atan;
pub mod expansion;
pub mod geometry;
mod output;
pub mod predicates;
pub mod spatial_sort;
mod triangulation;

pub use output::{MeshError, Triangulation, NONE};
pub use triangulation::{MAX_COORDINATE, MAX_WEIGHT};

pub use geometry::{power_centre, solid_angle, tet_volume};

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
