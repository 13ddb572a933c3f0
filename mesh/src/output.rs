//! What a triangulation returns: its cells and their neighbours (`Triangulation`, with its
//! faces, throats and power centres), the `NONE` neighbour of a hull face, and `MeshError`.

use crate::geometry::{self, power_centre};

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
