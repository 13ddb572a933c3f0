//! Stress control of the cell: the feedback law that moves the cell edges so that a measured
//! normal stress reaches its target.
//!
//! **Law.** The controlled axes deform at the true strain rate
//!
//! ```text
//!     ε̇ = g · (σ − σ*) / (L · √(φ ρs K)),      |ε̇| ≤ ε̇_max,
//! ```
//!
//! with σ the measured compression-positive normal stress (contact + kinetic), σ* the target,
//! K = ∂σ/∂ε the affine stiffness of the contact network along the controlled direction
//! (Σ kn n_y² l_y² / V for σyy; Σ kn |l|² / 3V for the mean pressure), L the cell edge and
//! φ ρs the bulk density. √(φ ρs/K)·L is the time a compression wave takes to cross the cell,
//! so the stress error relaxes at rate g per wave-crossing time, whatever the stiffness κ or
//! the cell size: g is a true dimensionless gain. The affine K overestimates the real
//! stiffness (non-affine relaxation softens it), which only makes the loop slower, never
//! unstable. With no contacts K = 0 and the rate saturates at ±ε̇_max (free compression of a
//! gas during preparation). Positions are remapped affinely along the controlled axes;
//! peculiar velocities are left unchanged (as LAMMPS `fix deform remap x`).
//!
//! K is smoothed by an exponential moving average of time constant `stiffness_smoothing`
//! (half a unit of strain in shear): with the instantaneous K the time average of ε̇ = 0 would
//! hold (σ − σ*)/√K at zero, and since K and σ fluctuate together the plain mean of σ would sit
//! a few per cent below σ*. A coupling's held stiffness (a sealed fluid's bulk modulus,
//! `CouplingStress::held_stiffness_yy`) does not fluctuate with the packing and is added to
//! the smoothed K as it is (`pipeline::control_rates`).
//!
//! During shear the controlled axis is y (σyy = P, the stress on the shear plane); during
//! preparation all three axes follow the mean pressure p = tr σ / 3.

/// Below this fraction of the target pressure the isotropic controller compresses at its cap
/// (a gas, no contact network yet); the wall drive likewise lets a loaded top wall descend
/// at its loose-fill speed.
pub const PREP_GAS_FRACTION: f64 = 0.1;

/// Moving-average time of the stiffness during shear, in units of strain (τ = this / γ̇).
pub const STIFFNESS_SMOOTHING_STRAIN: f64 = 0.5;

/// Default dimensionless gain g. The error of an *elastic* response relaxes in half a
/// wave-crossing time, still below the oscillatory regime (g ≳ 5). In a flowing packing the
/// stress answers a volume change through dilatancy, far more softly than the affine K says,
/// so the loop is slower than g suggests: at g = 0.5 a run at I = 0.4 (N = 250, κ = 1e4)
/// still held σyy at 2.6 P after 4 strain units, while g = 2 and g = 4 reached P within 5 %
/// and gave the same μ within error bars at I = 0.02 and 0.4 (`rheocal run` on
/// examples/scenes/shear_linear.toml, count 250, control.pressure_gain set). At N = 500,
/// I = 0.1, κ = 1e4, strain 8 (test `measured_rheology_does_not_depend_on_the_barostat_gain`)
/// g = 0.1 and g = 2 give μ = 0.432 ± 0.004 and 0.430 ± 0.004, and the time-mean σyy is
/// held more tightly at g = 2 (1018 ± 47 Pa for 1000 imposed) than at g = 0.1 (1153 ± 194 Pa).
pub const DEFAULT_PRESSURE_GAIN: f64 = 2.0;

/// The cell-height (or isotropic) stress controller.
#[derive(Clone, Copy, Debug)]
pub struct Barostat {
    /// Dimensionless gain g.
    pub gain: f64,
    /// Target compression-positive normal stress σ*, Pa.
    pub target: f64,
    /// Cap on |ε̇|, 1/s.
    pub rate_cap: f64,
    /// Grain density ρs, kg/m³.
    pub density: f64,
    /// Time constant of the moving average of K, s (0 = instantaneous).
    pub stiffness_smoothing: f64,
}

impl Barostat {
    /// Fold a new stiffness measurement into the moving average `smoothed` over a step Δt.
    pub fn smooth(&self, smoothed: f64, measured: f64, dt: f64) -> f64 {
        if smoothed <= 0.0 || self.stiffness_smoothing <= 0.0 {
            return measured;
        }
        smoothed + (measured - smoothed) * (dt / self.stiffness_smoothing).min(1.0)
    }

    /// The strain rate ε̇ (positive = expansion) for a measured stress `sigma` (Pa), affine
    /// stiffness `stiffness` (Pa), cell edge `length` (m) and solid fraction `phi`.
    pub fn strain_rate(&self, sigma: f64, stiffness: f64, length: f64, phi: f64) -> f64 {
        let error = sigma - self.target;
        if error == 0.0 {
            return 0.0;
        }
        let wave = length * (phi * self.density * stiffness).sqrt();
        let rate = if wave > 0.0 {
            self.gain * error / wave
        } else {
            error.signum() * f64::INFINITY
        };
        rate.clamp(-self.rate_cap, self.rate_cap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn rate_relaxes_the_error_in_g_per_wave_time_and_saturates_without_contacts() {
        let b = Barostat {
            gain: 0.5,
            target: 1000.0,
            rate_cap: 10.0,
            density: 2500.0,
            stiffness_smoothing: 0.0,
        };
        let (k, l, phi): (f64, f64, f64) = (1e6, 0.01, 0.6);
        let wave_time = l * (phi * 2500.0 / k).sqrt();
        // Linearised: d(σ − σ*)/dt = K ε̇ = −(g / t_wave)(σ − σ*) → here expand at K ε̇ = g·err/t_wave.
        let r = b.strain_rate(1100.0, k, l, phi);
        assert!((k * r * wave_time / (0.5 * 100.0) - 1.0).abs() < 1e-12);
        assert_eq!(b.strain_rate(0.0, 0.0, l, phi), -10.0);
        assert_eq!(b.strain_rate(1000.0, 0.0, l, phi), 0.0);
    }
}
