//! The time series of a run as CSV: one row per `Sample`, the raw cell state and the
//! instantaneous rheology (the last column the pore-pressure part of σyy), after a `#` provenance line (seed, scene hash, version).

use super::observables::{derive, primitives, Grains};
use crate::sim::Sample;

/// Column names, in order.
pub const COLUMNS: [&str; 23] = [
    "strain",
    "time",
    "mu",
    "mu_p",
    "mu_dev",
    "P",
    "p",
    "tau",
    "N1",
    "N2",
    "I",
    "Theta",
    "phi",
    "coordination",
    "T",
    "shear_rate",
    "Lx",
    "Ly",
    "Lz",
    "mean_overlap",
    "coordination_nonrattler",
    "rattler_fraction",
    "P_fluid",
];

/// The CSV text of `samples`, header first (the run writes its provenance beside it, in
/// `timeseries.csv.meta.json`, so that CSV readers take the first line as the header).
pub fn to_csv(samples: &[Sample], g: Grains) -> String {
    let mut out = String::new();
    out.push_str(&COLUMNS.join(","));
    out.push('\n');
    for s in samples {
        let d = derive(&primitives(s), g);
        let row = [
            s.strain,
            s.time,
            d.mu,
            d.mu_p,
            d.mu_dev,
            d.pressure,
            d.mean_pressure,
            d.shear_stress,
            d.n1,
            d.n2,
            d.inertial_number,
            d.theta,
            d.solid_fraction,
            d.coordination,
            d.temperature,
            d.shear_rate,
            s.cell[0],
            s.cell[1],
            s.cell[2],
            s.mean_overlap,
            d.coordination_nonrattler,
            d.rattler_fraction,
            // The pore pressures' part of σyy (PFV; 0 without): a start-up's transient.
            s.stress_fluid[1][1],
        ];
        let cells: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_row_per_sample_with_every_column() {
        let s = Sample {
            strain: 0.5,
            stress_contact: [[2.0, -1.0, 0.0], [-1.0, 2.0, 0.0], [0.0, 0.0, 2.0]],
            cell: [1.0, 2.0, 3.0],
            ..Default::default()
        };
        let csv = to_csv(
            &[s.clone(), s],
            Grains {
                diameter: 1.0,
                density: 1.0,
            },
        );
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        assert_eq!(lines[0], COLUMNS.join(","));
        let cells: Vec<f64> = lines[1].split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cells.len(), COLUMNS.len());
        assert_eq!(cells[2], 0.5); // μ = 1/2
        assert_eq!(cells[18], 3.0); // Lz
    }
}
