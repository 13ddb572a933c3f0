//! Velocity fluctuations of the grains of a wall-driven cell about the local mean flow: the
//! layer between the wall centre planes is cut into bins of one mean diameter along y, each
//! bin's mean velocity v̄(y) (over its grains, at this instant) is the mean flow there, and
//! T = ⟨|v − v̄(y)|²⟩/3 over the grains and σ_kin = Σ m (v − v̄)⊗(v − v̄)/V (compression
//! positive) over the layer volume V. The wall particles (glued, moving with the wall) are left
//! out. Without this the lab-frame velocities of the wall cell — the shear flow itself, up to
//! the wall speed — would count as temperature (the periodic cell needs none of it: its
//! velocities are already peculiar about the imposed profile γ̇ y).

use crate::sim::base::vec3::*;
use crate::sim::state::world::World;

/// Granular temperature, m²/s², and kinetic stress × layer volume, J, of the grains between
/// `bottom` and `top` (y of the wall centre planes), in bins of width `bin` along y.
pub fn fluctuations(w: &World, bottom: f64, top: f64, bin: f64) -> (f64, [[f64; 3]; 3]) {
    let bins = (((top - bottom) / bin).ceil() as usize).max(1);
    let at = |y: f64| (((y - bottom) / bin).floor().max(0.0) as usize).min(bins - 1);
    let mut sum = vec![[0.0; 3]; bins];
    let mut count = vec![0usize; bins];
    let grains = || (0..w.len()).filter(|&i| w.is_grain(i));
    for i in grains() {
        let b = at(w.pos[i][1]);
        sum[b] = add(sum[b], w.lab_velocity(i));
        count[b] += 1;
    }
    let mean: Vec<V3> = sum
        .iter()
        .zip(&count)
        .map(|(s, &c)| {
            if c > 0 {
                scale(*s, 1.0 / c as f64)
            } else {
                [0.0; 3]
            }
        })
        .collect();
    let (mut v2, mut n) = (0.0, 0usize);
    let mut mvv = [[0.0; 3]; 3];
    for i in grains() {
        let dv = sub(w.lab_velocity(i), mean[at(w.pos[i][1])]);
        let m = 1.0 / w.inv_mass[i];
        v2 += norm2(dv);
        n += 1;
        for a in 0..3 {
            for c in 0..3 {
                mvv[a][c] += m * dv[a] * dv[c];
            }
        }
    }
    (if n > 0 { v2 / (3.0 * n as f64) } else { 0.0 }, mvv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::state::cell::LeesEdwardsCell;

    #[test]
    fn a_pure_shear_flow_has_no_temperature_and_a_kick_has_its_own() {
        // Grains in two layers moving with the local flow v_x = 10 y: T = 0 however fast.
        let cell = LeesEdwardsCell {
            l: [1.0, 10.0, 1.0],
            offset: 0.0,
        };
        let pos = vec![
            [0.1, 1.2, 0.5],
            [0.6, 1.4, 0.5],
            [0.1, 2.2, 0.5],
            [0.6, 2.4, 0.5],
        ];
        let mut w = World::new(cell, pos, vec![0.05; 4], 1000.0);
        for i in 0..4 {
            let y = w.pos[i][1];
            // The same velocity within a bin of width 1: v̄ of the bin.
            w.vel[i] = [10.0 * y.floor(), 0.0, 0.0];
        }
        let (t, mvv) = fluctuations(&w, 0.0, 4.0, 1.0);
        assert_eq!(t, 0.0);
        assert_eq!(mvv[0][0], 0.0);
        // ±u along y on the pair of one bin: T = (2u²)/(3·4), mvv_yy = 2 m u².
        let u = 0.3;
        w.vel[0][1] = u;
        w.vel[1][1] = -u;
        let (t, mvv) = fluctuations(&w, 0.0, 4.0, 1.0);
        assert!((t - 2.0 * u * u / 12.0).abs() < 1e-15, "{t}");
        let m = 1.0 / w.inv_mass[0];
        assert!((mvv[1][1] - 2.0 * m * u * u).abs() < 1e-15 * m);
        assert_eq!(mvv[0][0], 0.0);
    }
}
