//! The two walls of a pore network periodic in x and z (the wall cell's, `coupling`): planes
//! normal to y, the bottom at `lo` (no-flux) and the top at `hi` (drained at p = 0, a porous
//! piston), each closed in the triangulation by a virtual boundary sphere as the box's walls
//! are (Chareyre et al. 2012, §2.2; `domain`) and treated geometrically as its half-space
//! (`clip`). They keep the box's wall numbers (2 the bottom, 3 the top: `BoxDomain::wall`), so
//! the box network's geometry (`geometry`, `network::fluid_volume`, `volume_rate`) reads them
//! unchanged; the x and z faces are at infinity (nothing is clipped along the periodic axes).
//!
//! Radius: one sphere spans the whole ghost-extended slab, and it is not invariant under the
//! x, z translations of the lattice — its surface departs from the wall plane by the sagitta
//! s²/(2R) at a span s from its axis, so a pore and its periodic twin one period away see the
//! wall shifted against each other by ~L²/R. A packing within that of a degenerate
//! configuration would triangulate differently at the two twins and the periodic
//! identification fail. With R = `SLAB_RADIUS_FACTOR` edges (2³⁰ ≈ 1.1e9) the shift is ~1e-9
//! edge; the predicates are exact, so the far sphere costs nothing in robustness, and the
//! rounding of its centre (ulp(R) ≈ 2e-7 edge) moves the triangulation's wall by the same
//! constant everywhere (the geometry uses the planes). Dimensionless: the same packing in mm
//! or in m gets the same mesh.
//!
//! Geometry: a wall pore's side faces run from its grains to the sphere's centre, so they lean
//! by (x − x_axis)/R; a pore and its periodic twin are then not exact translates, and the
//! classes' representatives tile one period only to ~L/R (measured 1.1e-11 of the layer's
//! volume at R = 2³⁰ edges). The geometry (`Corner::Wall`: clipped volumes, facets, volume
//! rates) therefore puts each wall's vertex straight above or below the same axis at
//! `GEOMETRY_RADIUS_FACTOR` (2⁶⁰) edges (`far_points`): the side faces are vertical to ~1e-18,
//! the tiling exact to round-off. The clip interpolates from the inside endpoint
//! (`clip::crossing`), so the far point costs no precision. The triangulation is the same but
//! where the packing is within ~L/R of a configuration that the two distances order
//! differently (a face within that angle of vertical).

use crate::sim::base::vec3::V3;

/// Radius of the two boundary spheres in units of the slab's largest extent (see the doc).
pub const SLAB_RADIUS_FACTOR: f64 = 1_073_741_824.0;

/// Distance of the geometric wall vertices in units of the slab's largest extent (see the doc).
pub const GEOMETRY_RADIUS_FACTOR: f64 = 1_152_921_504_606_846_976.0;

/// The wall numbers of the bottom and top (`BoxDomain::wall` order).
pub const BOTTOM: usize = 2;
pub const TOP: usize = 3;

/// The y walls of a cell periodic in x and z with edges `l` (l[1] unused).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SlabWalls {
    /// Bottom and top planes, m.
    pub lo: f64,
    pub hi: f64,
}

impl SlabWalls {
    /// The six half-spaces in wall order as (n, d) with n·x ≤ d inside: the x and z ones at
    /// infinity (containing every point), the bottom and top planes.
    pub fn planes(&self) -> [(V3, f64); 6] {
        let far = ([1.0, 0.0, 0.0], f64::INFINITY);
        [
            far,
            far,
            ([0.0, -1.0, 0.0], -self.lo),
            ([0.0, 1.0, 0.0], self.hi),
            far,
            far,
        ]
    }

    /// The bottom and top boundary spheres (centre, weight R²) of the cell with edges `l`,
    /// centred over the cell's middle.
    pub fn boundary_spheres(&self, l: V3) -> [(V3, f64); 2] {
        let big = SLAB_RADIUS_FACTOR * l[0].max(l[2]).max(self.hi - self.lo);
        let (mx, mz) = (0.5 * l[0], 0.5 * l[2]);
        [
            ([mx, self.lo - big, mz], big * big),
            ([mx, self.hi + big, mz], big * big),
        ]
    }

    /// The bottom and top wall vertices of the pores' geometry (`Corner::Wall`), on the same
    /// axis as the boundary spheres, `GEOMETRY_RADIUS_FACTOR` extents out.
    pub fn far_points(&self, l: V3) -> [V3; 2] {
        let far = GEOMETRY_RADIUS_FACTOR * l[0].max(l[2]).max(self.hi - self.lo);
        let (mx, mz) = (0.5 * l[0], 0.5 * l[2]);
        [[mx, self.lo - far, mz], [mx, self.hi + far, mz]]
    }

    /// The volume of one period of the slab, Lx Lz (hi − lo), m³.
    pub fn layer_volume(&self, l: V3) -> f64 {
        l[0] * l[2] * (self.hi - self.lo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spheres_touch_their_planes_and_the_side_planes_clip_nothing() {
        let w = SlabWalls { lo: 0.25, hi: 1.5 };
        let l = [2.0, 9.0, 3.0];
        let planes = w.planes();
        for (k, (c, wt)) in w.boundary_spheres(l).iter().enumerate() {
            let (n, d) = planes[[BOTTOM, TOP][k]];
            // The sphere's surface point on its axis, R in from its centre (which is out
            // along the outward normal), lies on its plane (to the rounding of its centre and
            // radius, a few ulp(R)).
            let big = wt.sqrt();
            let surface = c[1] - n[1] * big;
            let at = n[1] * d;
            assert!(
                (surface - at).abs() <= 4.0 * f64::EPSILON * big,
                "{surface} vs {at}"
            );
        }
        for a in [0, 1, 4, 5] {
            let (n, d) = planes[a];
            assert!(n[0] * 1e300 <= d);
        }
        assert_eq!(w.layer_volume(l), 2.0 * 3.0 * 1.25);
    }
}
