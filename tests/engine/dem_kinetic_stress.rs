//! The kinetic part of the stress, −ρ⟨v'x v'y⟩, where its value is known (issue 18).
//!
//! A dilute gas of smooth inelastic spheres in Lees–Edwards simple shear at imposed volume
//! (uniform shear flow) is compared with the Enskog kinetic theory of Garzó & Dufty 1999
//! (Phys. Rev. E 59, 5895: GD99): the kinetic shear stress resists the shear (τ_kin > 0),
//! carries the share η_k/η of the total set by the collisional-transfer factors, and has the
//! magnitude η_k γ̇ with η_k from the measured temperature.
//!
//! The `#[ignore]`d diagnostic probes the dense frictional scene of the issue, where τ_kin < 0
//! at I = 0.05: it recomputes ⟨v'x v'y⟩ from the world state with the alternative time and
//! profile conventions an artefact would hide in, and asserts that they agree with `Sample`.
//! Measured (`cargo test --release --test engine dem_kinetic_stress:: -- --ignored --nocapture`):
//! −0.0542 ± 0.0098 Pa under all four conventions (−1.4e-4 of τ): the negative sign is the
//! dense flow's, not the bookkeeping's.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::rng::Rng;
use rheocal::sim::*;
use std::f64::consts::PI;

/// Kinetic theory of smooth inelastic hard spheres at restitution α and solid fraction φ
/// (GD99 eqs. 4.x, first Sonine approximation, Carnahan–Starling χ). Viscosities are in
/// units of η0 = (5/(16 d²)) √(m T/π), T the granular temperature in energy units.
struct Enskog {
    /// Kinetic and total shear viscosity η_k*, η*.
    eta_k: f64,
    eta: f64,
    /// Cooling rate ζ* and shear-stress collision frequency ν_η* (units of ν0 = nT/η0).
    zeta: f64,
    nu_eta: f64,
    /// p/(nT) = 1 + 2(1 + α)φχ.
    compressibility: f64,
}

impl Enskog {
    fn new(alpha: f64, phi: f64) -> Enskog {
        let chi = (1.0 - 0.5 * phi) / (1.0 - phi).powi(3);
        // Sonine coefficient a2 of the homogeneous cooling state.
        let c = 32.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha)
            / (81.0 - 17.0 * alpha + 30.0 * alpha * alpha * (1.0 - alpha));
        let nu_eta = chi * (1.0 - 0.25 * (1.0 - alpha).powi(2)) * (1.0 - c / 64.0);
        let zeta = 5.0 / 12.0 * chi * (1.0 - alpha * alpha) * (1.0 + 3.0 * c / 16.0);
        let eta_k =
            (1.0 - 0.4 * (1.0 + alpha) * (1.0 - 3.0 * alpha) * phi * chi) / (nu_eta - 0.5 * zeta);
        let gamma = 128.0 / (5.0 * PI) * phi * phi * chi * (1.0 + alpha) * (1.0 - c / 32.0);
        Enskog {
            eta_k,
            eta: eta_k * (1.0 + 0.8 * phi * chi * (1.0 + alpha)) + 0.6 * gamma,
            zeta,
            nu_eta,
            compressibility: 1.0 + 2.0 * (1.0 + alpha) * phi * chi,
        }
    }
    /// Steady uniform shear flow, heating = cooling: a* = γ̇ η0/(nT) = √(3ζ*/(2η*)).
    fn reduced_shear_rate(&self) -> f64 {
        (1.5 * self.zeta / self.eta).sqrt()
    }
    /// The kinetic viscosity of steady uniform shear flow in Grad's closure (derived here):
    /// with the collision moment −ν(P − p1) − ζ p1 of the kinetic pressure tensor, steady
    /// shear gives P_yy = p(1 − ζ/ν) and P_xy = −a P_yy/ν, so η_k carries (ν − ζ)/ν² where
    /// Navier–Stokes has 1/(ν − ζ/2): the flow is shear-thinning, by 12 % at α = 0.9.
    fn eta_k_uniform_shear(&self) -> f64 {
        let nu = self.nu_eta;
        self.eta_k * (nu - self.zeta) * (nu - 0.5 * self.zeta) / (nu * nu)
    }
}

/// η0 = (5/(16 d²)) √(m T/π) for grains of mass m, T = m t with t the temperature in m²/s².
fn eta0(d: f64, m: f64, t: f64) -> f64 {
    5.0 / (16.0 * d * d) * (m * m * t / PI).sqrt()
}

/// Smooth spheres of restitution `e` at solid fraction `phi`, monodisperse d = 1 mm, linear
/// springs with binary contact time `t_c` (undamped π√(m*/kn)), sheared at `rate`.
fn gas(count: usize, phi: f64, e: f64, rate: f64, t_c: f64) -> SimParams {
    let mut p = dense_linear(count, 1e4, 1000.0, 0.0, 7);
    let (d, rho) = (presets::DIAMETER, presets::DENSITY);
    let m_eff = 0.5 * rho * PI / 6.0 * d.powi(3);
    p.particles.polydispersity = 0.0;
    p.contact.model = ElasticModel::Linear {
        kn: m_eff * (PI / t_c).powi(2),
        tangential_ratio: 0.5,
        tangential_damping_ratio: 0.5,
    };
    p.contact.restitution = e;
    p.contact.friction = 0.0;
    p.control.shear_rate = rate;
    p.control.target = Target::SolidFraction(phi);
    p.run.timestep_fraction = 0.1;
    p
}

/// Give every particle a Maxwellian peculiar velocity of temperature `t` (m²/s²), zero mean.
fn thermalise(sim: &mut Simulation, t: f64, seed: u64) {
    let mut rng = Rng::new(seed);
    let w = sim.world_mut();
    let n = w.vel.len();
    let mut gauss = || {
        // Box–Muller.
        let (u1, u2) = (1.0 - rng.uniform(), rng.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
    };
    for v in w.vel.iter_mut() {
        *v = [gauss() * t.sqrt(), gauss() * t.sqrt(), gauss() * t.sqrt()];
    }
    let mean: Vec<f64> = (0..3)
        .map(|a| w.vel.iter().map(|v| v[a]).sum::<f64>() / n as f64)
        .collect();
    for v in w.vel.iter_mut() {
        for a in 0..3 {
            v[a] -= mean[a];
        }
    }
}

/// The sheared gas's means past `from` strain: τ_kin, τ_coll (Pa, with block errors),
/// σyy, T (m²/s²).
struct GasMeans {
    tau_kin: (f64, f64),
    tau_coll: (f64, f64),
    ratio: (f64, f64),
    syy: f64,
    temperature: f64,
}

fn shear_gas(p: &SimParams, warm: f64, strain: f64) -> GasMeans {
    let mut sim = Simulation::new(p).unwrap();
    sim.prepare().unwrap();
    let (alpha, phi) = match p.control.target {
        Target::SolidFraction(phi) => (p.contact.restitution, phi),
        _ => unreachable!(),
    };
    // Start at the predicted steady temperature (the transient is then the anisotropy's,
    // a few collision times): √t = γ̇ d · 5√π/(96 φ a*), from a* = γ̇ η0/(nT).
    let kt = Enskog::new(alpha, phi);
    let d = p.particles.diameter;
    let t0 = (p.control.shear_rate * d * 5.0 * PI.sqrt() / (96.0 * phi * kt.reduced_shear_rate()))
        .powi(2);
    thermalise(&mut sim, t0, 3);
    let mut samples = Vec::new();
    sim.run_shear(warm + strain, 0.05, &mut |s| samples.push(s.clone()))
        .unwrap();
    let s: Vec<&Sample> = samples.iter().filter(|s| s.strain > warm).collect();
    let part = |f: &dyn Fn(&Sample) -> f64| s.iter().map(|x| f(x)).collect::<Vec<f64>>();
    let kin = part(&|x| -0.5 * (x.stress_kinetic[0][1] + x.stress_kinetic[1][0]));
    let coll = part(&|x| -0.5 * (x.stress_contact[0][1] + x.stress_contact[1][0]));
    let blocks = 10;
    let (tau_kin, tau_coll) = (block_mean(&kin, blocks), block_mean(&coll, blocks));
    // The share τ_kin/τ per block (ratio of block means), its mean and standard error.
    let per = kin.len() / blocks;
    let shares: Vec<f64> = (0..blocks)
        .map(|b| {
            let k: f64 = kin[b * per..(b + 1) * per].iter().sum();
            let c: f64 = coll[b * per..(b + 1) * per].iter().sum();
            k / (k + c)
        })
        .collect();
    let ratio = block_mean(&shares, blocks);
    GasMeans {
        tau_kin,
        tau_coll,
        ratio,
        syy: part(&|x| x.stress()[1][1]).iter().sum::<f64>() / s.len() as f64,
        temperature: part(&|x| x.granular_temperature).iter().sum::<f64>() / s.len() as f64,
    }
}

/// A unit test of the theory's numbers: the elastic limit is Enskog's (η_k* = (1 + 1.6φχ)/χ,
/// collisional transfer 1.6φχ η_k*), and the dilute elastic gas has η* = 1, p = nT.
#[test]
fn enskog_viscosities_reduce_to_the_elastic_and_dilute_limits() {
    let dilute = Enskog::new(1.0, 0.0);
    assert!((dilute.eta - 1.0).abs() < 1e-15 && dilute.zeta == 0.0);
    assert!((dilute.compressibility - 1.0).abs() < 1e-15);
    let phi = 0.3;
    let chi = (1.0 - 0.5 * phi) / (1.0f64 - phi).powi(3);
    let e = Enskog::new(1.0, phi);
    assert!((e.eta_k - (1.0 + 1.6 * phi * chi) / chi).abs() < 1e-14);
    assert!((e.compressibility - (1.0 + 4.0 * phi * chi)).abs() < 1e-14);
    // GD99 at α = 0.9, φ = 0.05 (χ = 1.0704, c = −0.0291): η_k* = 0.9847, share 0.8983.
    let g = Enskog::new(0.9, 0.05);
    assert!((g.eta_k - 0.9847).abs() < 1e-4 && (g.eta_k / g.eta - 0.8983).abs() < 1e-4);
}

/// Smooth spheres, φ = 0.05, e = 0.9, N = 1000, imposed volume: 2 strains to settle from the
/// predicted temperature, 10 measured (about 10 s in release).
#[test]
fn dilute_inelastic_gas_kinetic_shear_stress_matches_enskog_theory() {
    let (phi, alpha, rate) = (0.05, 0.9, 10.0);
    let p = gas(1000, phi, alpha, rate, 2e-4);
    let m = shear_gas(&p, 2.0, 10.0);
    let kt = Enskog::new(alpha, phi);
    let (d, rho) = (p.particles.diameter, p.particles.density);
    let mass = rho * PI / 6.0 * d.powi(3);
    let eta_k = m.tau_kin.0 / rate / eta0(d, mass, m.temperature);
    let n_t = phi / (PI / 6.0 * d.powi(3)) * mass * m.temperature;
    eprintln!(
        "tau_kin {:.4e} ± {:.1e} Pa, tau_coll {:.4e} ± {:.1e} Pa, share {:.4} ± {:.4} \
         (GD99 {:.4}); eta_k/eta0 {:.4} (uniform shear {:.4}, GD99 Navier-Stokes {:.4}); \
         a* {:.4} (GD99 {:.4}); syy/(nT) {:.4} (GD99 p/(nT) {:.4}); mu {:.4}",
        m.tau_kin.0,
        m.tau_kin.1,
        m.tau_coll.0,
        m.tau_coll.1,
        m.ratio.0,
        m.ratio.1,
        kt.eta_k / kt.eta,
        eta_k,
        kt.eta_k_uniform_shear(),
        kt.eta_k,
        rate * eta0(d, mass, m.temperature) / n_t,
        kt.reduced_shear_rate(),
        m.syy / n_t,
        kt.compressibility,
        (m.tau_kin.0 + m.tau_coll.0) / m.syy,
    );
    // Sign: grains moving up carry less x-momentum, τ_kin = −ρ⟨v'x v'y⟩ > 0 (measured
    // 0.094 ± 0.0013 Pa: a sign error or a lost factor could not hide behind 10 σ).
    assert!(m.tau_kin.0 > 10.0 * m.tau_kin.1, "τ_kin {:?}", m.tau_kin);
    // Share of the kinetic part, GD99 η_k/η = 1/(1 + 0.8φχ(1+α) + 0.6γ*/η_k*): three block
    // errors (±0.06) plus 0.01 for the theory (the USF shear thinning moves it by 0.003).
    let share = kt.eta_k / kt.eta;
    assert!(
        (m.ratio.0 - share).abs() < 3.0 * m.ratio.1 + 0.01,
        "share {:?} vs {share}",
        m.ratio
    );
    // Magnitude: η_k = τ_kin/γ̇ in units of η0(T) of the measured T, against uniform shear
    // flow in Grad's closure (0.871; Navier–Stokes 0.985 is 12 % off through the shear
    // thinning): three relative block errors (4 %) plus 5 % for the closure and the first
    // Sonine approximation, which are good to a few % at α = 0.9.
    let want = kt.eta_k_uniform_shear();
    let tol = 3.0 * m.tau_kin.1 / m.tau_kin.0 + 0.05;
    assert!(
        (eta_k / want - 1.0).abs() < tol,
        "η_k/η0 {eta_k} vs {want} ± {tol}"
    );
}

/// −Σ m v'x v'y / V of velocities `vel` (m/s) after subtracting the mean of each of `bins`
/// slabs in y (`bins` = 1: the cell's mean velocity, the drift of the centre of mass).
fn shear_flux(w: &world::World, vel: &[[f64; 3]], bins: usize) -> f64 {
    let ly = w.cell.l[1];
    let slab = |k: usize| ((w.pos[k][1] / ly * bins as f64) as usize).min(bins - 1);
    let mut mean = vec![[0.0f64; 3]; bins];
    for (k, v) in vel.iter().enumerate() {
        let (m, b) = (1.0 / w.inv_mass[k], slab(k));
        mean[b] = [mean[b][0] + m * v[0], mean[b][1] + m * v[1], mean[b][2] + m];
    }
    let mut sum = 0.0;
    for (k, v) in vel.iter().enumerate() {
        let b = &mean[slab(k)];
        let (ux, uy) = (b[0] / b[2], b[1] / b[2]);
        sum += (v[0] - ux) * (v[1] - uy) / w.inv_mass[k];
    }
    -sum / w.cell.volume()
}

/// The dense frictional scene of issue 18 (N = 2000, I = 0.05, imposed σyy): the kinetic
/// shear stress of `Sample` (full-step velocities, kinetic_now) against the same sum over the
/// stored half-step velocities, with v'x re-referred to the full-step height
/// (v'x − γ̇ v'y Δt/2), with the centre-of-mass drift removed and with the local mean of 8
/// slabs in y removed. An artefact of the half-step bookkeeping, of the image velocities or
/// of a mean flow would separate them; physics leaves them equal within a fraction of the
/// sample error. Prints the figures; 4 strains, about a minute in release.
#[test]
#[ignore]
fn dense_negative_kinetic_shear_stress_is_no_bookkeeping_artefact() {
    let p = dense_linear(2000, 1e4, 1000.0, 0.05, 1);
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    sim.run_shear(1.0, 1.0, &mut |_| {}).unwrap();
    let (rate, dt) = (p.control.shear_rate, sim.timestep());
    let mut rows: Vec<[f64; 6]> = Vec::new();
    for _ in 0..60 {
        sim.run_shear(0.05, 1.0, &mut |_| {}).unwrap();
        let s = sim.sample_now().unwrap();
        let w = sim.world();
        let full = -0.5 * (s.stress_kinetic[0][1] + s.stress_kinetic[1][0]);
        let half = w.vel.clone();
        let shifted: Vec<[f64; 3]> = half
            .iter()
            .map(|v| [v[0] - rate * v[1] * 0.5 * dt, v[1], v[2]])
            .collect();
        let raw: f64 = half
            .iter()
            .zip(&w.inv_mass)
            .map(|(v, im)| v[0] * v[1] / im)
            .sum::<f64>();
        rows.push([
            full,
            -raw / w.cell.volume(),
            shear_flux(w, &shifted, 1),
            shear_flux(w, &half, 8),
            s.stress()[1][1],
            -0.5 * (s.stress_contact[0][1] + s.stress_contact[1][0]),
        ]);
    }
    let col = |c: usize| rows.iter().map(|r| r[c]).collect::<Vec<f64>>();
    let (full, half, drift_free, local) = (
        block_mean(&col(0), 6),
        block_mean(&col(1), 6),
        block_mean(&col(2), 6),
        block_mean(&col(3), 6),
    );
    let (syy, contact) = (block_mean(&col(4), 6), block_mean(&col(5), 6));
    eprintln!(
        "tau_kin full-step {:.4} ± {:.4} Pa; half-step {:.4}; half-step re-referred, drift \
         removed {:.4}; local mean of 8 slabs removed {:.4} ± {:.4}; tau_contact {:.2}; syy {:.1}",
        full.0, full.1, half.0, drift_free.0, local.0, local.1, contact.0, syy.0
    );
    for (name, x) in [("half-step", half.0), ("drift-free", drift_free.0)] {
        assert!(
            (x - full.0).abs() < 0.2 * full.1,
            "{name} {x} vs full-step {} ± {}",
            full.0,
            full.1
        );
    }
    assert!(full.0 < 0.0 && local.0 < 0.0);
}
