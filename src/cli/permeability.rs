//! `rheocal permeability SCENE.toml [--axis x|y|z] [--json]`: the steady Darcy flux through a
//! fixed packing (`[particles] from_file`, `[cell] kind = "box"`, `[pfv] pressure_drop`) by the
//! PFV pore network, k = Q η L/(A Δp), the pore and facet counts and the seconds spent in
//! triangulation, conductances, factorisation and solve.

use super::CliError;
use rheocal::scene::pfv;
use rheocal::sim::fluid::pfv::domain::Axis;
use rheocal::sim::fluid::pfv::permeability::permeability;
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `rheocal permeability`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The flow scene (TOML) with its packing file.
    pub scene: PathBuf,
    /// The flow axis (overrides pfv.axis).
    #[arg(long, value_parser = ["x", "y", "z"])]
    pub axis: Option<String>,
    /// Print the result as JSON (keys k, flux, pores, facets, mesh_s, conductance_s,
    /// factor_s, solve_s).
    #[arg(long)]
    pub json: bool,
}

pub fn main(args: &Args) -> Result<(), CliError> {
    let s = pfv::load(&args.scene).map_err(|e| CliError::bad(e.to_string()))?;
    let axis = match &args.axis {
        Some(a) => Axis::parse(a)
            .ok_or_else(|| CliError::bad(format!("--axis must be x, y or z, got {a}")))?,
        None => s.axis.ok_or_else(|| {
            CliError::bad(format!(
                "{}: no flow axis: set pfv.axis or pass --axis x|y|z",
                s.file
            ))
        })?,
    };
    let dp = s.pressure_drop.ok_or_else(|| {
        CliError::bad(format!(
            "{}: pfv.pressure_drop is missing: the flow needs a pressure drop (Pa)",
            s.file
        ))
    })?;
    let res = permeability(&s.x, &s.r, &s.domain, axis, s.viscosity, dp).map_err(|m| {
        if m.starts_with("the packing is too thin") {
            CliError::bad(format!("{}: {m}", s.file))
        } else {
            CliError::failed(format!("{}: {m}", s.file))
        }
    })?;
    if args.json {
        let v = json!({
            "k": res.k,
            "flux": res.flux,
            "pores": res.pores,
            "facets": res.facets,
            "mesh_s": res.mesh_s,
            "conductance_s": res.conductance_s,
            "factor_s": res.factor_s,
            "solve_s": res.solve_s,
        });
        println!("{v:#}");
        return Ok(());
    }
    let kc = res.kozeny_carman();
    println!(
        "permeability of {} along {} (Δp = {dp} Pa, η = {} Pa·s)",
        s.file,
        axis.name(),
        s.viscosity
    );
    println!(
        "  k            {:.6e} m²   (Kozeny–Carman {:.6e} m², k/k_KC = {:.3})",
        res.k,
        kc,
        res.k / kc
    );
    println!(
        "  flux         {:.6e} m³/s (in {:.6e}, out {:.6e})",
        res.flux, res.flux_in, res.flux_out
    );
    println!(
        "  packing      {} grains, solid fraction {:.4}, Sauter diameter {:.4e} m, {} hidden",
        s.x.len(),
        res.solid_fraction,
        res.sauter_diameter,
        res.hidden
    );
    println!(
        "  network      {} pores, {} facets, {} open throats, {} isolated pores",
        res.pores, res.facets, res.throats, res.isolated
    );
    println!(
        "  seconds      mesh {:.4}, conductances {:.4}, factorisation {:.4}, solve {:.4}",
        res.mesh_s, res.conductance_s, res.factor_s, res.solve_s
    );
    Ok(())
}
