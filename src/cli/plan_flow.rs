//! `rheocal plan` of a flow scene (a fixed packing with `[pfv]`): Kozeny–Carman's estimate,
//! the Darcy velocity and pore Reynolds number, the Darcy time scale (`scene::pfv_plan`).

use super::CliError;
use rheocal::scene::pfv::{is_flow_scene, load};
use rheocal::scene::pfv_plan::flow_plan;
use std::path::Path;

/// Whether the file at `path` is a flow scene.
pub fn is_flow(path: &Path) -> bool {
    std::fs::read_to_string(path).is_ok_and(|t| is_flow_scene(&t))
}

pub fn main(path: &Path, as_json: bool) -> Result<(), CliError> {
    let s = load(path).map_err(|e| CliError::bad(e.to_string()))?;
    let p = flow_plan(&s, None);
    if as_json {
        let v = serde_json::to_value(&p).map_err(|e| CliError::failed(format!("JSON: {e}")))?;
        println!("{v:#}");
        return Ok(());
    }
    let or = |v: Option<f64>, unit: &str| {
        v.map(|v| format!("{v:.4e} {unit}"))
            .unwrap_or_else(|| "—".into())
    };
    println!("flow scene {} (fixed packing, PFV pore network)", s.file);
    println!(
        "  packing              {} grains, solid fraction {:.4}, Sauter diameter {:.4e} m",
        p.grains, p.solid_fraction, p.sauter_diameter
    );
    println!("  k (Kozeny–Carman)    {:.4e} m²", p.k_kozeny_carman);
    println!("  flow length          {}", or(p.length, "m"));
    println!("  Darcy velocity       {}", or(p.darcy_velocity, "m/s"));
    println!("  pore Reynolds (Ergun) {}", or(p.pore_reynolds, ""));
    println!("  storage ε/K_f        {:.4e} 1/Pa", p.storage);
    println!("  Darcy time η S L²/k  {}", or(p.darcy_time_s, "s"));
    println!("  verdict              {}", p.verdict);
    for w in &p.warnings {
        println!("  warning: {w}");
    }
    Ok(())
}
