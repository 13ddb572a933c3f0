//! The flow domain of a PFV network: an axis-aligned box, its flow axis, and the six virtual
//! boundary spheres that close the triangulation (Chareyre et al. 2012, §2.2): for each wall a
//! sphere so large that its surface is the wall plane over the whole box, centred outside.
//! Their power centres with the grains fall on the wall planes, so the boundary pores' centres
//! sit on the walls; geometrically each is treated as its half-space (`clip`), never as a sphere.

/// The flow axis (the imposed pressure drop is between the two faces normal to it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The coordinate index (0, 1, 2).
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
    /// "x", "y" or "z".
    pub fn name(self) -> &'static str {
        ["x", "y", "z"][self.index()]
    }
    /// The axis named `s` ("x", "y", "z"), or None.
    pub fn parse(s: &str) -> Option<Axis> {
        match s {
            "x" => Some(Axis::X),
            "y" => Some(Axis::Y),
            "z" => Some(Axis::Z),
            _ => None,
        }
    }
}

/// Radius of the boundary spheres in units of the box's largest edge. Their surface departs
/// from the wall plane by the sagitta s²/(2R) over a span s: with 1e4 that is at most 5e-5 of
/// the edge — far below a grain — while the power tests stay well inside double precision
/// (coordinates ~1e4 edges, lifted weights ~1e8 edges²; the mesh's predicates are exact).
/// Dimensionless, so the same packing in mm or in m gets the same mesh.
pub const BOUNDARY_RADIUS_FACTOR: f64 = 1.0e4;

/// An axis-aligned box `lo`..`hi` (m) and its six walls, numbered 2·axis + side (side 0 at
/// `lo`, side 1 at `hi`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxDomain {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
}

impl BoxDomain {
    /// Edge lengths.
    pub fn size(&self) -> [f64; 3] {
        [0, 1, 2].map(|a| self.hi[a] - self.lo[a])
    }
    pub fn volume(&self) -> f64 {
        let s = self.size();
        s[0] * s[1] * s[2]
    }
    /// The area of the faces normal to `axis`.
    pub fn cross_section(&self, axis: Axis) -> f64 {
        let s = self.size();
        let a = axis.index();
        s[(a + 1) % 3] * s[(a + 2) % 3]
    }
    /// Wall `w` (0..6): its axis, its coordinate, and the outward normal sign (−1 at lo).
    pub fn wall(&self, w: usize) -> (usize, f64, f64) {
        let (a, side) = (w / 2, w % 2);
        if side == 0 {
            (a, self.lo[a], -1.0)
        } else {
            (a, self.hi[a], 1.0)
        }
    }
    /// The wall number of the face at `lo` (side 0) or `hi` (side 1) of `axis`.
    pub fn wall_of(axis: Axis, side: usize) -> usize {
        2 * axis.index() + side
    }
    /// The six boundary spheres (centre, weight r²), in wall order.
    pub fn boundary_spheres(&self) -> [([f64; 3], f64); 6] {
        let s = self.size();
        let big = BOUNDARY_RADIUS_FACTOR * s[0].max(s[1]).max(s[2]);
        let mid = [0, 1, 2].map(|a| 0.5 * (self.lo[a] + self.hi[a]));
        std::array::from_fn(|w| {
            let (a, at, out) = self.wall(w);
            let mut c = mid;
            c[a] = at + out * big;
            (c, big * big)
        })
    }
    /// The six half-spaces inside the walls as (n, d) with n·x ≤ d inside.
    pub fn planes(&self) -> [([f64; 3], f64); 6] {
        std::array::from_fn(|w| {
            let (a, at, out) = self.wall(w);
            let mut n = [0.0; 3];
            n[a] = out;
            (n, out * at)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_spheres_touch_their_walls() {
        let b = BoxDomain {
            lo: [0.0, -1.0, 2.0],
            hi: [1.0, 3.0, 2.5],
        };
        for (w, (c, wt)) in b.boundary_spheres().iter().enumerate() {
            let (a, at, out) = b.wall(w);
            // The sphere's surface point nearest the box centre lies on the wall plane.
            let surface = c[a] - out * wt.sqrt();
            assert!((surface - at).abs() < 1e-9, "wall {w}: {surface} vs {at}");
        }
        assert_eq!(b.cross_section(Axis::Y), 0.5);
        assert_eq!(BoxDomain::wall_of(Axis::Z, 1), 5);
        assert_eq!(Axis::parse("y"), Some(Axis::Y));
        assert_eq!(Axis::parse("w"), None);
    }
}
