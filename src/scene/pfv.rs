//! Flow through a fixed packing (`rheocal permeability`): the scene sections `[particles]
//! from_file = "packing.csv"` with `fixed = true`, `[cell] kind = "box"` with `bounds`,
//! `[fluid]` (the suspension scenes' section: `viscosity` and `density`; the gas keys and
//! `fluid.drag` are refused) and `[pfv]`,
//! unknown keys denied; and the packing file (CSV, header `x,y,z,r` in any order, SI units,
//! one sphere a line). Every error names the file and the key or line.

use super::config::{FluidConfig, PfvConfig};
use super::error::SceneError;
use crate::sim::fluid::pfv::domain::{Axis, BoxDomain};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// `[particles]` of a flow scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FixedParticlesConfig {
    /// CSV packing, relative to the scene file's folder.
    pub from_file: String,
    /// Must be true: the grains do not move.
    pub fixed: bool,
}

/// `[cell]` of a flow scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxCellConfig {
    /// Must be "box".
    pub kind: String,
    /// [[x0, y0, z0], [x1, y1, z1]], m.
    pub bounds: [[f64; 3]; 2],
}

/// A flow scene as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlowSceneConfig {
    pub particles: FixedParticlesConfig,
    pub cell: BoxCellConfig,
    pub fluid: FluidConfig,
    pub pfv: PfvConfig,
}

/// A validated flow scene with its packing.
#[derive(Clone, Debug, PartialEq)]
pub struct FlowScene {
    pub file: String,
    pub domain: BoxDomain,
    pub viscosity: f64,
    /// ρ_f, kg/m³.
    pub fluid_density: f64,
    /// K_f, Pa (None: incompressible).
    pub fluid_bulk_modulus: Option<f64>,
    pub pressure_drop: Option<f64>,
    pub axis: Option<Axis>,
    pub x: Vec<[f64; 3]>,
    pub r: Vec<f64>,
}

/// Smallest thickness of the centres' cloud, as a fraction of its largest extent, below which
/// the packing is flat (all centres on one plane: no tetrahedron). Dimensionless.
pub const FLAT_PACKING_TOLERANCE: f64 = 1.0e-9;

/// `rheocal run` on a flow scene.
pub const FIXED_NOT_RUN: &str =
    "a fixed packing (particles.from_file) has no run; use `rheocal permeability SCENE --axis x|y|z`";

/// `[pfv]` in a scene of moving grains outside the wall cell.
pub const MOVING_PFV: &str =
    "pfv: moving grains take the coupling in cell.kind = \"wall-shear\" or \"periodic-shear\" only";

/// Default `pfv.remesh_volumetric_strain`: Yade's `defTolerance`.
pub const DEFAULT_REMESH_VOLUMETRIC_STRAIN: f64 = 0.05;
/// Default `pfv.remesh_displacement`, mean diameters: a tenth of a grain keeps every pore's
/// shape (and so its conductance and force vectors, frozen between meshes) close to the mesh's.
pub const DEFAULT_REMESH_DISPLACEMENT: f64 = 0.1;

/// The PFV coupling of a scene of moving grains: `[pfv]` with `[fluid]` in a wall cell (the
/// drained top and no-flux sides are the cell's own) or in the periodic cell (drained at its
/// mean or sealed, `pfv.drainage`; `fluid::pfv::periodic_coupling`); `pressure_drop` and `axis` (a fixed packing's
/// flow) are refused in both; any other cell kind (a bed) is refused.
pub fn moving_pfv(
    p: Option<&PfvConfig>,
    walled: bool,
    periodic: bool,
    fluid: Option<&super::suspension::FluidParams>,
    particles: &crate::sim::base::params::ParticleParams,
) -> Result<Option<crate::sim::base::params::PfvParams>, String> {
    let Some(p) = p else { return Ok(None) };
    if !walled && !periodic {
        return Err(MOVING_PFV.into());
    }
    if p.pressure_drop.is_some() || p.axis.is_some() {
        return Err(if walled {
            "pfv.pressure_drop and pfv.axis are for fixed packings; a wall cell's fluid drains at its top (p = 0) through no-flux sides".into()
        } else {
            "pfv.pressure_drop and pfv.axis are for fixed packings; the periodic cell's fluid is drained at its mean pore pressure (pfv.drainage = \"mean\") or sealed (\"none\")".into()
        });
    }
    let Some(f) = fluid else {
        return Err("pfv needs [fluid] with its viscosity".into());
    };
    let sealed = match (p.drainage.as_deref(), walled) {
        (None, _) => false,
        (Some(_), true) => {
            return Err("pfv.drainage is the periodic cell's; a wall cell drains at its top (p = 0)".into())
        }
        (Some("mean"), false) => false,
        (Some("none"), false) => {
            if p.fluid_bulk_modulus.is_none() {
                return Err("pfv.drainage = \"none\" (a sealed cell) needs pfv.fluid_bulk_modulus: an incompressible fluid in a sealed cell locks its volume".into());
            }
            true
        }
        (Some(other), false) => {
            return Err(format!("pfv.drainage = \"{other}\": expected \"mean\" (drained at the mean pore pressure) or \"none\" (sealed)"))
        }
    };
    Ok(Some(crate::sim::base::params::PfvParams {
        viscosity: f.viscosity,
        fluid_bulk_modulus: p.fluid_bulk_modulus,
        remesh_volumetric_strain: p
            .remesh_volumetric_strain
            .unwrap_or(DEFAULT_REMESH_VOLUMETRIC_STRAIN),
        remesh_displacement: p.remesh_displacement.unwrap_or(DEFAULT_REMESH_DISPLACEMENT)
            * particles.diameter,
        sealed,
    }))
}

/// Whether `text` (a TOML document) is a flow scene: `[particles]` has `from_file`.
pub fn is_flow_scene(text: &str) -> bool {
    text.parse::<toml::Table>().ok().is_some_and(|t| {
        t.get("particles")
            .and_then(|p| p.as_table())
            .is_some_and(|p| p.contains_key("from_file"))
    })
}

fn positive(v: f64, key: &str) -> Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{key} must be > 0, got {v}"))
    }
}

/// Validate `[pfv]` (shared with moving scenes).
pub fn check_pfv(p: &PfvConfig) -> Result<Option<Axis>, String> {
    if let Some(v) = p.pressure_drop {
        positive(v, "pfv.pressure_drop")?;
    }
    if let Some(v) = p.remesh_volumetric_strain {
        positive(v, "pfv.remesh_volumetric_strain")?;
    }
    if let Some(v) = p.remesh_displacement {
        positive(v, "pfv.remesh_displacement")?;
    }
    if let Some(v) = p.fluid_bulk_modulus {
        positive(v, "pfv.fluid_bulk_modulus")?;
    }
    let axis = match &p.axis {
        None => None,
        Some(s) => Some(
            Axis::parse(s)
                .ok_or_else(|| format!("pfv.axis must be \"x\", \"y\" or \"z\", got {s:?}"))?,
        ),
    };
    if axis.is_some() && p.pressure_drop.is_none() {
        return Err(
            "pfv.axis is set but pfv.pressure_drop is missing: the flow needs a pressure drop (Pa)"
                .into(),
        );
    }
    Ok(axis)
}

/// Load the flow scene at `path` and its packing.
pub fn load(path: &Path) -> Result<FlowScene, SceneError> {
    let file = path.display().to_string();
    let text = super::text_file::read_text(path)?;
    let cfg: FlowSceneConfig =
        toml::from_str(&text).map_err(|e| super::diagnose::from_toml_error(&e, &text, &file))?;
    let err = |m: String| SceneError::new(&file, None, m);
    if !cfg.particles.fixed {
        return Err(err(
            "particles.fixed must be true: a packing read from a file does not move (yet)".into(),
        ));
    }
    if cfg.cell.kind != "box" {
        return Err(err(format!(
            "cell.kind must be \"box\" with particles.from_file, got {:?}",
            cfg.cell.kind
        )));
    }
    let [lo, hi] = cfg.cell.bounds;
    for a in 0..3 {
        if !(lo[a].is_finite() && hi[a].is_finite() && hi[a] > lo[a]) {
            return Err(err(format!(
                "cell.bounds: the upper corner must exceed the lower one along {}, got {} and {}",
                ["x", "y", "z"][a],
                lo[a],
                hi[a]
            )));
        }
    }
    // A flow scene's fluid is a liquid of viscosity and density; the PFV network makes its
    // forces, so a gas or a drag law (a bed's or a shear cell's keys) would be ignored.
    super::suspension::refuse_gas_keys(&cfg.fluid).map_err(err)?;
    if let Some(d) = cfg.fluid.drag {
        return Err(err(format!(
            "fluid.drag = \"{}\" does not apply to a flow scene (the pore network makes the fluid forces)",
            d.as_str()
        )));
    }
    positive(cfg.fluid.viscosity, "fluid.viscosity").map_err(err)?;
    let fluid_density = cfg
        .fluid
        .density
        .ok_or_else(|| err("fluid.density is required".into()))?;
    positive(fluid_density, "fluid.density").map_err(err)?;
    let axis = check_pfv(&cfg.pfv).map_err(err)?;
    if cfg.pfv.drainage.is_some() {
        return Err(err("pfv.drainage is the periodic cell's; a flow scene's fluid enters and leaves at its two faces".into()));
    }
    let domain = BoxDomain { lo, hi };
    let base = path.parent().unwrap_or_else(|| Path::new("."));
    let csv_path = base.join(&cfg.particles.from_file);
    let (x, r) =
        read_packing(&csv_path, &domain).map_err(|m| err(format!("particles.from_file: {m}")))?;
    Ok(FlowScene {
        file,
        domain,
        viscosity: cfg.fluid.viscosity,
        fluid_density,
        fluid_bulk_modulus: cfg.pfv.fluid_bulk_modulus,
        pressure_drop: cfg.pfv.pressure_drop,
        axis,
        x,
        r,
    })
}

/// Read a packing CSV (header with x, y, z, r), each sphere wholly inside `domain`.
pub fn read_packing(path: &Path, domain: &BoxDomain) -> Result<(Vec<[f64; 3]>, Vec<f64>), String> {
    let name = path.display().to_string();
    let mut rd = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(|e| format!("cannot read {name}: {e}"))?;
    let header = rd.headers().map_err(|e| format!("{name}:1: {e}"))?.clone();
    let col = |c: &str| -> Result<usize, String> {
        header.iter().position(|h| h == c).ok_or_else(|| {
            format!(
                "{name}:1: missing column {c} (the header must name x, y, z, r; got {:?})",
                header.iter().collect::<Vec<_>>().join(",")
            )
        })
    };
    let cols = [col("x")?, col("y")?, col("z")?, col("r")?];
    let (mut x, mut r) = (Vec::new(), Vec::new());
    for rec in rd.records() {
        let rec = rec.map_err(|e| format!("{name}: {e}"))?;
        let line = rec.position().map(|p| p.line()).unwrap_or(0);
        let mut v = [0.0; 4];
        for (k, c) in cols.iter().enumerate() {
            let s = rec.get(*c).unwrap_or("");
            v[k] = s
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{name}:{line}: {} must be a finite number, got {s:?}",
                        ["x", "y", "z", "r"][k]
                    )
                })?;
        }
        if v[3] <= 0.0 {
            return Err(format!(
                "{name}:{line}: the radius must be > 0, got {}",
                v[3]
            ));
        }
        for a in 0..3 {
            if v[a] - v[3] < domain.lo[a] || v[a] + v[3] > domain.hi[a] {
                return Err(format!(
                    "{name}:{line}: the sphere at ({}, {}, {}) of radius {} is outside cell.bounds along {}",
                    v[0], v[1], v[2], v[3], ["x", "y", "z"][a]
                ));
            }
        }
        x.push([v[0], v[1], v[2]]);
        r.push(v[3]);
    }
    if x.len() < 4 {
        return Err(format!(
            "{name}: {} spheres; a pore network needs at least 4",
            x.len()
        ));
    }
    if let Some(t) = flatness(&x) {
        return Err(format!(
            "{name}: the packing is flat (its centres lie on one plane to {t:.1e} of its size); a pore network needs a 3-D packing"
        ));
    }
    Ok((x, r))
}

/// The thickness of the centres' cloud relative to its size, when below
/// `FLAT_PACKING_TOLERANCE`: the farthest point from the plane through three far-apart points.
fn flatness(x: &[[f64; 3]]) -> Option<f64> {
    use crate::sim::base::vec3::{cross, dot, norm2, sub};
    let far = |from: &dyn Fn(&[f64; 3]) -> f64| -> usize {
        (0..x.len())
            .max_by(|&i, &j| from(&x[i]).total_cmp(&from(&x[j])))
            .unwrap_or(0)
    };
    let a = x[0];
    let b = x[far(&|p| norm2(sub(*p, a)))];
    let size = norm2(sub(b, a)).sqrt();
    let ab = sub(b, a);
    let c = x[far(&|p| norm2(cross(ab, sub(*p, a))))];
    let n = cross(ab, sub(c, a));
    let nn = norm2(n).sqrt();
    let thick = if nn > 0.0 {
        x.iter()
            .map(|p| (dot(n, sub(*p, a)) / nn).abs())
            .fold(0.0, f64::max)
    } else {
        0.0
    };
    (thick <= FLAT_PACKING_TOLERANCE * size).then_some(thick / size.max(f64::MIN_POSITIVE))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_packings_are_found_whatever_the_unit() {
        let flat: Vec<[f64; 3]> = (0..20)
            .map(|i| [i as f64 * 0.37 % 1.0, (i * i) as f64 % 3.0, 2.0])
            .collect();
        assert!(flatness(&flat).is_some());
        let flat_mm: Vec<[f64; 3]> = flat.iter().map(|p| p.map(|v| v * 1e-3)).collect();
        assert!(flatness(&flat_mm).is_some());
        let mut solid = flat.clone();
        solid[7][2] = 2.0 + 1e-6; // 1e-6 of a size ~3: above the tolerance
        assert!(flatness(&solid).is_none());
    }

    #[test]
    fn axis_without_a_pressure_drop_is_refused() {
        let p = PfvConfig {
            axis: Some("y".into()),
            ..PfvConfig::default()
        };
        assert!(check_pfv(&p)
            .unwrap_err()
            .contains("pfv.pressure_drop is missing"));
        let p = PfvConfig {
            axis: Some("q".into()),
            pressure_drop: Some(1.0),
            ..PfvConfig::default()
        };
        assert!(check_pfv(&p).unwrap_err().contains("pfv.axis"));
    }
}
