//! Keys that belong to one cell kind, refused in the others (they would be ignored): the
//! bed's in a shear cell, the shear cells' in a bed.

use super::config::{SceneConfig, SteadyStrain};

/// Keys of a bed given in a scene of another cell kind (refused: they would be ignored).
pub fn refuse_bed_keys(cfg: &SceneConfig) -> Result<(), String> {
    let keys = [
        (
            "cell.base_particle_diameter",
            cfg.cell.base_particle_diameter.is_some(),
        ),
        ("[column]", cfg.column.is_some()),
        ("run.time", cfg.run.time.is_some()),
        ("run.sample_time", cfg.run.sample_time.is_some()),
    ];
    match keys.iter().find(|(_, given)| *given) {
        Some((k, _)) => Err(format!("{k} applies only to cell.kind = \"bed\"")),
        None => Ok(()),
    }
}

/// Keys of the shear cells given in a bed scene, with what a bed takes instead.
pub fn refuse_shear_keys(cfg: &SceneConfig) -> Result<(), String> {
    let (c, r) = (&cfg.cell, &cfg.run);
    let shear = "a bed has no imposed shear: its inflow is [column], its length run.time";
    let keys = [
        ("[control]", cfg.control.is_some(), shear),
        (
            "run.strain",
            r.strain.is_some(),
            "give run.time, s of physical time",
        ),
        (
            "run.steady_strain",
            matches!(r.steady_strain, SteadyStrain::At(_)),
            shear,
        ),
        (
            "run.sample_strain",
            r.sample_strain.is_some(),
            "give run.sample_time, s",
        ),
        (
            "run.checkpoint_strain",
            r.checkpoint_strain.is_some(),
            "a bed run writes no checkpoints",
        ),
        (
            "run.save_packing",
            r.save_packing.is_some(),
            "a bed rains its grains at every run",
        ),
        (
            "run.load_packing",
            r.load_packing.is_some(),
            "a bed rains its grains at every run",
        ),
        (
            "cell.aspect",
            c.aspect.is_some(),
            "give cell.size_xz; the height is the bed's own",
        ),
        ("cell.gap", c.gap.is_some(), "a bed has a free surface"),
        (
            "cell.wall_particle_diameter",
            c.wall_particle_diameter.is_some(),
            "give cell.base_particle_diameter",
        ),
        (
            "cell.wall_spacing",
            c.wall_spacing.is_some(),
            "the base grains touch",
        ),
        (
            "cell.backing_diameter",
            c.backing_diameter.is_some(),
            "the base is one layer",
        ),
        (
            "[lubrication]",
            cfg.lubrication.is_some(),
            "not yet with a base; air needs none",
        ),
        ("[profiles]", cfg.profiles.is_some(), "not yet in a bed"),
        (
            "output.snapshot_strain",
            cfg.output
                .as_ref()
                .is_some_and(|o| o.snapshot_strain.is_some()),
            shear,
        ),
        (
            "[[species]]",
            cfg.species.is_some(),
            "a bed runs with one grain material",
        ),
        (
            "[mixture]",
            cfg.mixture.is_some(),
            "a bed runs with one grain material",
        ),
        (
            "[[pair]]",
            cfg.pair.is_some(),
            "a bed runs with one grain material",
        ),
    ];
    match keys.iter().find(|(_, given, _)| *given) {
        Some((k, _, why)) => Err(format!("{k} does not apply to cell.kind = \"bed\" ({why})")),
        None => Ok(()),
    }
}
