//! The pore-scale geometry of one throat (Chareyre et al. 2012, §2.3): the facet triangle of
//! three sphere centres between two pores with power centres P_i, P_j. Fluid area A_f =
//! triangle (clipped to the box) − Σ_k ½ r_k² θ_k + the lens double-counted where two spheres
//! overlap; hydraulic radius R_h = V_p/S_s of the region between P_i, P_j and the triangle;
//! conductance K = A_f R_h²/(2 η L), L = |P_i − P_j|. Boundary vertices are walls: their
//! solid part is the region beyond the wall plane (`clip`), their solid surface the wall's
//! wetted area. Meshing time only.

use super::clip::{clip_polygon, polygon_area, Polyhedron};
use crate::sim::base::vec3::{cross, dot, norm2, scale, sub, V3};
use rheocal_mesh::atan::atan2;
/// Van Oosterom–Strackee solid angle (the mesh crate's).
pub use rheocal_mesh::{solid_angle, tet_volume};

/// Floor on the throat length L as a fraction of the throat's hydraulic diameter 2R_h: two
/// pores of one cospherical group share a power centre (L = 0, K = ∞). The floor is Yade's
/// `minPermLength` (1e-6), dimensionless, so it never depends on the unit of length; it acts
/// only on such degenerate throats (a real throat has L ≳ R_h).
pub const THROAT_LENGTH_FLOOR: f64 = 1.0e-6;

/// One vertex of a facet or tetrahedron: a grain (centre, radius) or wall `w` (a half-space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Corner {
    Grain { x: V3, r: f64 },
    Wall { x: V3, w: usize },
}

impl Corner {
    pub fn x(&self) -> V3 {
        match *self {
            Corner::Grain { x, .. } | Corner::Wall { x, .. } => x,
        }
    }
}

/// The facet normal `normal` turned to point out of the pore whose vertex opposite the facet
/// lies `away` from the facet (`away`: that vertex minus a facet vertex).
pub fn out_of_pore(normal: V3, away: V3) -> V3 {
    if dot(normal, away) > 0.0 {
        scale(normal, -1.0)
    } else {
        normal
    }
}

/// Half the solid angle at `apex` of the triangle a, b, c as the point (x, y) of the plane
/// whose polar angle it is, scaled to order one (Van Oosterom–Strackee: tan(Ω/2) =
/// |r₁·(r₂×r₃)| / (l₁l₂l₃ + (r₁·r₂)l₃ + (r₁·r₃)l₂ + (r₂·r₃)l₁)); (1, 0) when a corner is on
/// the apex.
fn half_solid_angle(apex: V3, a: V3, b: V3, c: V3) -> (f64, f64) {
    let (r1, r2, r3) = (sub(a, apex), sub(b, apex), sub(c, apex));
    let (l1, l2, l3) = (norm2(r1).sqrt(), norm2(r2).sqrt(), norm2(r3).sqrt());
    let lll = l1 * l2 * l3;
    if lll == 0.0 {
        return (1.0, 0.0);
    }
    let num = dot(r1, cross(r2, r3)).abs();
    let den = lll + dot(r1, r2) * l3 + dot(r1, r3) * l2 + dot(r2, r3) * l1;
    (den / lll, num / lll)
}

/// The sum of two solid angles given as `half_solid_angle` points, sr: twice the polar angle
/// of their complex product, in [0, 4π) (each half angle is in [0, π]).
fn solid_angle_sum(a: (f64, f64), b: (f64, f64)) -> f64 {
    let (re, im) = (a.0 * b.0 - a.1 * b.1, a.1 * b.0 + a.0 * b.1);
    let t = atan2(im, re);
    2.0 * if t < 0.0 {
        t + 2.0 * std::f64::consts::PI
    } else {
        t
    }
}

/// The angle at `a` of triangle a, b, c.
pub fn angle_at(a: V3, b: V3, c: V3) -> f64 {
    let (u, v) = (sub(b, a), sub(c, a));
    atan2(norm2(cross(u, v)).sqrt(), dot(u, v))
}

/// Area of the lens where two discs of radii r1, r2 at centre distance d overlap (0 when apart,
/// the smaller disc when one holds the other).
pub fn lens_area(r1: f64, r2: f64, d: f64) -> f64 {
    if d >= r1 + r2 {
        return 0.0;
    }
    let rmin = r1.min(r2);
    if d <= (r1 - r2).abs() {
        return std::f64::consts::PI * rmin * rmin;
    }
    // Sum of the two circular segments cut by the radical line.
    let seg = |r: f64, a: f64| {
        r * r * (a / r).clamp(-1.0, 1.0).acos() - a * (r * r - a * a).max(0.0).sqrt()
    };
    let a1 = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
    seg(r1, a1) + seg(r2, d - a1)
}

fn inside_box(p: V3, planes: &[(V3, f64); 6]) -> bool {
    planes.iter().all(|(n, d)| dot(*n, p) <= *d)
}

/// What one facet contributes: fluid area, conductance, and each vertex's share of the facet's
/// area for the force split (§3.5 of the research notes): grain k gets A_f S_k/ΣS + A_k (its
/// cross-section), wall w gets A_f S_w/ΣS + the triangle's part beyond w. The shares add up to
/// the whole triangle's area, so Σ forces = Σ (p_i − p_j) A m exactly.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FacetGeometry {
    pub fluid_area: f64,
    pub hydraulic_radius: f64,
    pub length: f64,
    /// Unit normal of the triangle (orientation: (x1−x0)×(x2−x0)).
    pub normal: V3,
    /// Full triangle area.
    pub area: f64,
    /// Shares of the three vertices (grains or the wall they stand for), m².
    pub vertex_share: [f64; 3],
    /// Shares of walls that cut the facet without being one of its vertices, m².
    pub wall_share: [f64; 6],
}

impl FacetGeometry {
    /// K = A_f R_h² / (2 η L) (Chareyre et al. 2012, eq. 12), m³/(Pa·s).
    pub fn conductance(&self, viscosity: f64) -> f64 {
        if self.fluid_area <= 0.0 || self.hydraulic_radius <= 0.0 {
            return 0.0;
        }
        let l = self
            .length
            .max(THROAT_LENGTH_FLOOR * 2.0 * self.hydraulic_radius);
        self.fluid_area * self.hydraulic_radius * self.hydraulic_radius / (2.0 * viscosity * l)
    }
}

/// The geometry of the facet `v` between pores with power centres `pi`, `pj` (`pj` None on the
/// hull of the mesh: the region is the one pyramid on `pi`), in the box `planes`.
pub fn facet_geometry(
    v: [Corner; 3],
    pi: V3,
    pj: Option<V3>,
    planes: &[(V3, f64); 6],
) -> FacetGeometry {
    let x = v.map(|c| c.x());
    let n = cross(sub(x[1], x[0]), sub(x[2], x[0]));
    let area = 0.5 * norm2(n).sqrt();
    let normal = if area > 0.0 {
        scale(n, 0.5 / area)
    } else {
        [0.0; 3]
    };
    let mut g = FacetGeometry {
        normal,
        area,
        ..FacetGeometry::default()
    };
    // The triangle inside the box; each wall takes the part it cuts away.
    let mut box_area = area;
    let all_in = x.iter().all(|p| inside_box(*p, planes));
    if !all_in {
        let mut tri = x.to_vec();
        for (w, (nw, dw)) in planes.iter().enumerate() {
            if tri.iter().all(|q| dot(*nw, *q) < *dw) {
                continue; // strictly inside this wall: no cut, no share
            }
            let mut cut = Vec::new();
            tri = clip_polygon(&tri, *nw, *dw, &mut cut);
            let a = polygon_area(&tri);
            g.wall_share[w] += box_area - a;
            box_area = a;
        }
    }
    // Grain cross-sections ½ r² θ, minus half of each pairwise lens (which lies on the
    // triangle's side of the edge and was counted by both sectors).
    let mut cross_sec = [0.0; 3];
    let grains = v.map(|c| matches!(c, Corner::Grain { .. }));
    let all_grains = grains == [true; 3];
    let mut angles = [0.0; 3];
    for k in 0..3 {
        if grains[k] && !(all_grains && k == 2) {
            angles[k] = angle_at(x[k], x[(k + 1) % 3], x[(k + 2) % 3]);
        }
    }
    if all_grains {
        // The angles of a triangle add up to π: one arctangent fewer.
        angles[2] = (std::f64::consts::PI - angles[0] - angles[1]).max(0.0);
    }
    for k in 0..3 {
        if let Corner::Grain { r, .. } = v[k] {
            cross_sec[k] = 0.5 * r * r * angles[k];
        }
    }
    for k in 0..3 {
        let l = (k + 1) % 3;
        if let (Corner::Grain { r: rk, .. }, Corner::Grain { r: rl, .. }) = (v[k], v[l]) {
            let lens = lens_area(rk, rl, norm2(sub(x[k], x[l])).sqrt());
            cross_sec[k] -= 0.25 * lens;
            cross_sec[l] -= 0.25 * lens;
        }
    }
    // Where the cross-sections cover the whole (clipped) triangle, the throat is closed: they
    // are scaled to fill it exactly, so the shares still add up to the triangle's area.
    let covered: f64 = cross_sec.iter().sum();
    if covered > box_area {
        let f = if covered > 0.0 {
            box_area / covered
        } else {
            0.0
        };
        cross_sec.iter_mut().for_each(|c| *c *= f);
    }
    g.fluid_area = (box_area - cross_sec.iter().sum::<f64>()).max(0.0);
    // The throat region: the pyramids on pi and pj, each clipped to the box.
    let mut volume = 0.0;
    let mut surf = [0.0; 3];
    let mut wall_surf = [0.0; 6];
    let apexes = [Some(pi), pj];
    for p in apexes.iter().flatten() {
        // A pyramid wholly inside the box is not clipped: its volume directly (this runs
        // twice per facet, and building the polyhedron allocated five vectors).
        if all_in && inside_box(*p, planes) {
            volume += tet_volume(*p, x[0], x[1], x[2]).abs();
        } else {
            let mut poly = Polyhedron::tet(*p, x[0], x[1], x[2]);
            poly.clip_all(planes);
            for (w, s) in wall_surf.iter_mut().enumerate() {
                *s += poly.wall_area(w);
            }
            volume += poly.volume();
        }
    }
    // Each grain's solid angle in the region, the two pyramids' added in one arctangent.
    for k in 0..3 {
        if let Corner::Grain { r, .. } = v[k] {
            let (a, b) = (x[(k + 1) % 3], x[(k + 2) % 3]);
            let half = |p: V3| half_solid_angle(x[k], a, b, p);
            let om = match pj {
                Some(pj) => solid_angle_sum(half(pi), half(pj)),
                None => solid_angle_sum(half(pi), (1.0, 0.0)),
            };
            volume -= om * r * r * r / 3.0;
            surf[k] += om * r * r;
        }
    }
    let s_total = surf.iter().sum::<f64>() + wall_surf.iter().sum::<f64>();
    g.hydraulic_radius = if s_total > 0.0 {
        (volume / s_total).max(0.0)
    } else {
        0.0
    };
    g.length = pj.map(|pj| norm2(sub(pi, pj)).sqrt()).unwrap_or(0.0);
    // Shares: the viscous part A_f S/ΣS plus the cross-sections.
    let visc = if s_total > 0.0 {
        g.fluid_area / s_total
    } else {
        0.0
    };
    for k in 0..3 {
        g.vertex_share[k] = visc * surf[k] + cross_sec[k];
    }
    for w in 0..6 {
        g.wall_share[w] += visc * wall_surf[w];
    }
    // A facet with no grain and no wetted wall (wholly outside): its area goes to the walls
    // that cut it, already in wall_share; a fluid area with no solid to act on cannot occur
    // (s_total = 0 ⇒ the region is outside the box ⇒ box_area = 0).
    g
}

/// The pore centre of a tetrahedron with at least one grain and one wall: its power centre in
/// the limit of boundary spheres of infinite radius — on each wall's plane, at equal power
/// |P − x_k|² − r_k² from each grain. The finite spheres of the mesh put it within the sagitta
/// (≲ d²/(2R), R = `BOUNDARY_RADIUS_FACTOR` edges) of this point; computed this way, relative
/// to a grain and with no weight of order R², it keeps full precision, where the power centre of
/// the far-away sphere loses digits that then matter in the short throats between
/// nearly-coincident centres. Cramer's rule on the three equations
/// 2 (x_k − x_0)·y = |x_k − x_0|² − r_k² + r_0² (grains k ≥ 1) and n_w·y = d_w − n_w·x_0 (walls),
/// y = P − x_0; None when the four corners are all walls or all grains.
pub fn wall_pore_centre(c: [Corner; 4], planes: &[(V3, f64); 6]) -> Option<V3> {
    // On the stack: this runs once per tetrahedron.
    let mut g = [([0.0; 3], 0.0); 4];
    let mut ng = 0;
    for c in &c {
        if let Corner::Grain { x, r } = *c {
            g[ng] = (x, r);
            ng += 1;
        }
    }
    if ng == 0 || ng == 4 {
        return None;
    }
    let (x0, r0) = g[0];
    let mut rows = [([0.0; 3], 0.0); 3];
    let mut nr = 0;
    for &(x, r) in &g[1..ng] {
        let e = sub(x, x0);
        rows[nr] = (scale(e, 2.0), dot(e, e) - r * r + r0 * r0);
        nr += 1;
    }
    for c in &c {
        if let Corner::Wall { w, .. } = *c {
            let (n, d) = planes[w];
            rows[nr] = (n, d - dot(n, x0));
            nr += 1;
        }
    }
    let (a, b, cc) = (rows[0].0, rows[1].0, rows[2].0);
    let det = dot(a, cross(b, cc));
    if det == 0.0 {
        return None;
    }
    let (bc, ca, ab) = (cross(b, cc), cross(cc, a), cross(a, b));
    let y = [0, 1, 2].map(|k| (rows[0].1 * bc[k] + rows[1].1 * ca[k] + rows[2].1 * ab[k]) / det);
    Some([x0[0] + y[0], x0[1] + y[1], x0[2] + y[2]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn big_box() -> [(V3, f64); 6] {
        crate::sim::fluid::pfv::domain::BoxDomain {
            lo: [-100.0; 3],
            hi: [100.0; 3],
        }
        .planes()
    }

    #[test]
    fn a_wall_pore_centre_lies_on_its_wall_at_equal_power_from_its_grains() {
        let planes = big_box();
        let g = |x: V3, r: f64| Corner::Grain { x, r };
        // Wall 1 is x = 100; three grains near it.
        let c = [
            g([99.0, 0.0, 0.0], 0.5),
            Corner::Wall {
                x: [1e6, 0.0, 0.0],
                w: 1,
            },
            g([98.5, 1.0, 0.2], 0.3),
            g([98.8, -0.4, 1.1], 0.4),
        ];
        let p = wall_pore_centre(c, &planes).unwrap();
        assert!((p[0] - 100.0).abs() < 1e-12);
        let pow = |x: V3, r: f64| norm2(sub(p, x)) - r * r;
        let p0 = pow([99.0, 0.0, 0.0], 0.5);
        assert!((pow([98.5, 1.0, 0.2], 0.3) - p0).abs() < 1e-10 * p0.abs().max(1.0));
        assert!((pow([98.8, -0.4, 1.1], 0.4) - p0).abs() < 1e-10 * p0.abs().max(1.0));
        // A corner tet (three walls, one grain) has its centre at the box corner.
        let w = |w: usize| Corner::Wall { x: [0.0; 3], w };
        let p = wall_pore_centre([g([99.0, 99.0, 99.0], 0.5), w(1), w(3), w(5)], &planes).unwrap();
        assert_eq!(p, [100.0, 100.0, 100.0]);
    }

    #[test]
    fn lens_area_limits() {
        assert_eq!(lens_area(1.0, 1.0, 2.5), 0.0);
        assert!((lens_area(1.0, 0.5, 0.2) - PI * 0.25).abs() < 1e-15);
        // Two unit discs at distance 1: 2π/3 − √3/2.
        let exact = 2.0 * PI / 3.0 - 3f64.sqrt() / 2.0;
        assert!((lens_area(1.0, 1.0, 1.0) - exact).abs() < 1e-14);
    }

    /// Two solid angles added through their half-angle points equal the sum of the
    /// arctangent formula's, also past π and past 2π (apexes on both sides, a wide cone).
    #[test]
    fn solid_angles_add_through_their_half_angle_points() {
        let mut rng = crate::sim::base::rng::Rng::new(5);
        let mut u = || 2.0 * rng.uniform() - 1.0;
        for _ in 0..2000 {
            let apex = [u(), u(), u()];
            let (a, b) = ([u(), u(), u()], [u(), u(), u()]);
            let (p, q) = ([u(), u(), u()], [u(), u(), u()]);
            let sum = solid_angle(apex, a, b, p) + solid_angle(apex, a, b, q);
            let got = solid_angle_sum(
                half_solid_angle(apex, a, b, p),
                half_solid_angle(apex, a, b, q),
            );
            assert!(
                (got - sum).abs() < 1e-12 * (1.0 + sum),
                "{got} against {sum}"
            );
        }
        // Two nearly flat cones (apex nearly on the triangles' planes): each near 2π.
        let (a, b) = ([1.0, -1.0, 0.0], [-1.0, -1.0, 0.0]);
        let (p, q) = ([0.0, 1.0, 1e-3], [0.0, 1.0, -2e-3]);
        let sum = solid_angle([0.0; 3], a, b, p) + solid_angle([0.0; 3], a, b, q);
        assert!(sum > 3.0 * PI);
        let got = solid_angle_sum(
            half_solid_angle([0.0; 3], a, b, p),
            half_solid_angle([0.0; 3], a, b, q),
        );
        assert!((got - sum).abs() < 1e-12 * sum);
    }

    #[test]
    fn solid_angle_of_an_octant_is_half_pi() {
        let o = solid_angle([0.0; 3], [1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]);
        assert!((o - PI / 2.0).abs() < 1e-14);
    }

    #[test]
    fn equilateral_facet_area_and_shares_add_up() {
        // Equilateral triangle of edge 2 with three touching unit spheres: the cross-sections
        // are three 60° sectors, A_f = √3 − π/2, and the shares add up to the whole area √3.
        let s3 = 3f64.sqrt();
        let x = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, s3, 0.0]];
        let v = x.map(|x| Corner::Grain { x, r: 1.0 });
        let c = [1.0, s3 / 3.0, 0.0];
        let g = facet_geometry(v, [c[0], c[1], 1.5], Some([c[0], c[1], -1.5]), &big_box());
        assert!((g.area - s3).abs() < 1e-14);
        assert!((g.fluid_area - (s3 - PI / 2.0)).abs() < 1e-14);
        let total: f64 = g.vertex_share.iter().sum::<f64>() + g.wall_share.iter().sum::<f64>();
        assert!((total - s3).abs() < 1e-13, "{total}");
        assert!((g.length - 3.0).abs() < 1e-14);
        assert!(g.hydraulic_radius > 0.0);
        // Scaling every length by 1e-3 scales K by 1e-9 (A R²/L ~ length³) exactly.
        let v2 = x.map(|x| Corner::Grain {
            x: scale(x, 1e-3),
            r: 1e-3,
        });
        let g2 = facet_geometry(
            v2,
            scale([c[0], c[1], 1.5], 1e-3),
            Some(scale([c[0], c[1], -1.5], 1e-3)),
            &big_box(),
        );
        let ratio = g2.conductance(1e-3) / g.conductance(1e-3);
        assert!((ratio / 1e-9 - 1.0).abs() < 1e-12, "{ratio}");
    }

    #[test]
    fn the_throat_length_floor_acts_only_on_coincident_power_centres() {
        let g = FacetGeometry {
            fluid_area: 2.0,
            hydraulic_radius: 0.5,
            length: 0.0,
            ..FacetGeometry::default()
        };
        // L floored at 1e-6 · 2R_h = 1e-6: K = 2 · 0.25 / (2 · 1 · 1e-6).
        assert!((g.conductance(1.0) - 2.5e5).abs() < 1e-6);
        let g = FacetGeometry { length: 0.3, ..g };
        assert!((g.conductance(1.0) - 0.5 / 0.6).abs() < 1e-15);
    }
}
