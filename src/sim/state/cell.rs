//! The Lees–Edwards periodic cell (flow x, gradient y, vorticity z): edge lengths, the image
//! offset δ of the cell above, the minimum-image branch vector and the wrap of positions.
//!
//! Convention: positions live in [0, L). The image of a point (x, y) one cell up is
//! (x + δ, y + Ly) and moves with the streaming velocity γ̇·Ly faster in x. Velocities are
//! stored *peculiar* (about the streaming profile u = γ̇ y ex), so crossing a y face changes
//! the stored velocity by nothing and the lab velocity by ∓γ̇ Ly, exactly the LE jump.

use crate::sim::base::vec3::V3;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LeesEdwardsCell {
    /// Edge lengths Lx, Ly, Lz, m.
    pub l: V3,
    /// Image offset δ ∈ [0, Lx) of the cell above, m.
    pub offset: f64,
}

impl LeesEdwardsCell {
    pub fn volume(&self) -> f64 {
        self.l[0] * self.l[1] * self.l[2]
    }

    /// Branch vector r_i − r_j to the nearest image of j, given d = r_i − r_j of the stored
    /// positions (both in the cell). LE first (a y wrap shifts x by δ), then x and z.
    #[inline(always)]
    pub fn min_image(&self, d: V3) -> V3 {
        self.images().apply(d)
    }

    /// The minimum-image rule with the half edges computed once (for pair loops).
    #[inline(always)]
    pub fn images(&self) -> MinImage {
        let [lx, ly, lz] = self.l;
        MinImage {
            l: self.l,
            half: [0.5 * lx, 0.5 * ly, 0.5 * lz],
            offset: self.offset,
        }
    }

    /// Bring a position that moved by less than one cell back into [0, L) (LE-aware).
    #[inline(always)]
    pub fn wrap(&self, p: &mut V3) {
        let [lx, ly, lz] = self.l;
        if p[1] >= ly {
            p[1] -= ly;
            p[0] -= self.offset;
        } else if p[1] < 0.0 {
            p[1] += ly;
            p[0] += self.offset;
        }
        // |shift| < one cell here (offset < Lx, a step < a radius): selects, no fmod.
        p[0] += if p[0] < 0.0 { lx } else { 0.0 };
        p[0] -= if p[0] >= lx { lx } else { 0.0 };
        p[0] += if p[0] < 0.0 { lx } else { 0.0 };
        p[2] += if p[2] < 0.0 { lz } else { 0.0 };
        p[2] -= if p[2] >= lz { lz } else { 0.0 };
        if !(p[0] >= 0.0 && p[0] < lx && p[1] >= 0.0 && p[1] < ly && p[2] >= 0.0 && p[2] < lz) {
            // Only reached by far-out or non-finite positions (the blow-up check reports those).
            p[0] = wrap_coord(p[0], lx);
            p[1] = wrap_coord(p[1], ly);
            p[2] = wrap_coord(p[2], lz);
        }
    }

    /// Advance the image offset by the shear displacement of one step.
    pub fn advance_offset(&mut self, shear_rate: f64, dt: f64) {
        self.offset = wrap_coord(self.offset + shear_rate * self.l[1] * dt, self.l[0]);
    }
}

/// The minimum-image rule of a cell (`LeesEdwardsCell::images`): its edges, half edges and
/// LE offset as plain numbers, so that a pair loop keeps them in registers.
#[derive(Clone, Copy, Debug)]
pub struct MinImage {
    l: V3,
    half: V3,
    offset: f64,
}

impl MinImage {
    /// Branch vector to the nearest image (see `LeesEdwardsCell::min_image`). Most pairs are
    /// interior, |d| within the half edge on every axis, where the rule is the identity: the
    /// three compares are combined without short-circuit into one rarely taken branch (dry steps
    /// 3–6 % and film passes 2–5 % faster than with a branch per axis, measured).
    #[inline(always)]
    pub fn apply(&self, d: V3) -> V3 {
        let h = self.half;
        if (d[0].abs() > h[0]) | (d[1].abs() > h[1]) | (d[2].abs() > h[2]) {
            self.wrap_branch(d)
        } else {
            d
        }
    }

    /// `apply` for a branch vector past a half edge: LE first (a y wrap shifts x by δ), then
    /// x and z.
    #[inline(always)]
    fn wrap_branch(&self, mut d: V3) -> V3 {
        let ([lx, ly, lz], [hx, hy, hz]) = (self.l, self.half);
        if d[1].abs() > hy {
            if d[1] > 0.0 {
                d[1] -= ly;
                d[0] -= self.offset;
            } else {
                d[1] += ly;
                d[0] += self.offset;
            }
        }
        // |d[0]| < 2 Lx here.
        if d[0].abs() > hx {
            while d[0] > hx {
                d[0] -= lx;
            }
            while d[0] < -hx {
                d[0] += lx;
            }
        }
        if d[2].abs() > hz {
            if d[2] > 0.0 {
                d[2] -= lz;
            } else {
                d[2] += lz;
            }
        }
        d
    }
}

/// x mod L in [0, L), robust to the rounding of rem_euclid at −0 and L.
#[inline(always)]
pub fn wrap_coord(x: f64, l: f64) -> f64 {
    let mut y = x.rem_euclid(l);
    if y >= l {
        y -= l;
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_image_across_the_sheared_face_uses_the_offset() {
        let c = LeesEdwardsCell {
            l: [10.0, 8.0, 6.0],
            offset: 3.0,
        };
        // i near the top, j near the bottom: the image of j above is at (xj + 3, yj + 8).
        let ri = [5.0, 7.5, 1.0];
        let rj = [2.2, 0.3, 1.0];
        let d = c.min_image([ri[0] - rj[0], ri[1] - rj[1], ri[2] - rj[2]]);
        assert!((d[0] - (5.0 - 5.2)).abs() < 1e-12);
        assert!((d[1] - (7.5 - 8.3)).abs() < 1e-12);
        assert_eq!(d[2], 0.0);
    }

    #[test]
    fn wrap_through_the_top_face_shifts_x_back_by_the_offset() {
        let c = LeesEdwardsCell {
            l: [10.0, 8.0, 6.0],
            offset: 3.0,
        };
        let mut p = [1.0, 8.2, -0.5];
        c.wrap(&mut p);
        assert!(
            (p[0] - 8.0).abs() < 1e-12 && (p[1] - 0.2).abs() < 1e-12 && (p[2] - 5.5).abs() < 1e-12
        );
    }
}
