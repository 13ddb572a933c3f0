//! Fuzzing the scene and sweep parsers with mutated scene files (truncations, swapped or
//! deleted lines, hostile values, stray bytes; a fixed-seed generator, so failures replay):
//! no input may panic; every refusal is one line naming the file; every acceptance holds
//! only finite values inside the documented ranges.

use rheocal::scene::{self, sweep};
use rheocal::sim::{ElasticModel, Target};
use std::path::Path;

/// Mutated inputs per seed file (×4 files ≈ 24 000 parses).
const CASES_PER_FILE: usize = 6000;

/// SplitMix64: small and seedable.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const HOSTILE: [&str; 20] = [
    "-1",
    "0",
    "1e308",
    "-1e308",
    "nan",
    "inf",
    "-inf",
    "\"x\"",
    "[1, 2]",
    "{ a = 1 }",
    "true",
    "1.5",
    "0.2",
    "99999999999999999999",
    "\"auto\"",
    "[]",
    "1e-300",
    "\"hertz-mindlin\"",
    "\"linear\"",
    "2000",
];
const STRAY: &[u8] = b"[]=\"#.\n ,{}a1-";

fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    if lines.is_empty() {
        return String::from(STRAY[rng.below(STRAY.len())] as char);
    }
    let i = rng.below(lines.len());
    match rng.below(6) {
        0 => {
            let cut = rng.below(text.len());
            let cut = (0..=cut)
                .rev()
                .find(|c| text.is_char_boundary(*c))
                .unwrap_or(0);
            return text[..cut].to_string();
        }
        1 => {
            if let Some((k, _)) = lines[i].clone().split_once('=') {
                lines[i] = format!("{k}= {}", HOSTILE[rng.below(HOSTILE.len())]);
            }
        }
        2 => {
            lines.remove(i);
        }
        3 => {
            let l = lines[i].clone();
            lines.insert(rng.below(lines.len()), l);
        }
        4 => {
            let j = rng.below(lines.len());
            lines.swap(i, j);
        }
        _ => {
            let mut bytes = lines[i].clone().into_bytes();
            let at = rng.below(bytes.len() + 1);
            bytes.insert(at, STRAY[rng.below(STRAY.len())]);
            lines[i] = String::from_utf8(bytes).unwrap_or_default();
        }
    }
    lines.join("\n")
}

fn check_accepted(s: &scene::Scene, input: &str) {
    let ok = std::panic::catch_unwind(|| accepted_is_valid(s));
    assert!(ok.is_ok(), "accepted an invalid scene:\n{input}");
}

fn accepted_is_valid(s: &scene::Scene) {
    let p = s.params();
    let finite = [
        p.particles.diameter,
        p.particles.density,
        p.control.shear_rate,
        p.run.strain,
        p.run.sample_strain,
    ];
    assert!(finite.iter().all(|v| v.is_finite() && *v > 0.0), "{p:?}");
    assert!(p.particles.count > 0 && (0.0..1.0).contains(&p.particles.polydispersity));
    assert!(p.contact.restitution > 0.0 && p.contact.restitution <= 1.0);
    assert!(p.contact.friction >= 0.0 && p.contact.friction.is_finite());
    assert!(p.run.timestep_fraction > 0.0 && p.run.timestep_fraction <= 0.2);
    match p.contact.model {
        ElasticModel::Linear { kn, .. } => assert!(kn.is_finite() && kn > 0.0),
        ElasticModel::HertzMindlin {
            youngs_modulus,
            poisson_ratio,
        } => {
            assert!(
                youngs_modulus.is_finite()
                    && youngs_modulus > 0.0
                    && poisson_ratio > -1.0
                    && poisson_ratio <= 0.5
            )
        }
    }
    match p.control.target {
        Target::Pressure(x) => assert!(x.is_finite() && x > 0.0),
        Target::SolidFraction(x) => assert!(x > 0.0 && x < 0.75),
    }
}

#[test]
fn mutated_scenes_never_panic_and_refusals_are_one_line() {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenes"));
    let (mut cases, mut accepted) = (0usize, 0usize);
    for (f, name) in ["shear_linear.toml", "shear_hertz.toml", "shear_volume.toml"]
        .iter()
        .enumerate()
    {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        let mut rng = Rng(f as u64 + 1);
        for _ in 0..CASES_PER_FILE {
            let mut t = mutate(&text, &mut rng);
            if rng.below(3) == 0 {
                t = mutate(&t, &mut rng);
            }
            let r = std::panic::catch_unwind(|| scene::parse(&t, "fuzz.toml", dir));
            let r = r.unwrap_or_else(|_| panic!("panic on input:\n{t}"));
            match r {
                Ok(s) => {
                    check_accepted(&s, &t);
                    accepted += 1;
                }
                Err(e) => {
                    let msg = e.to_string();
                    assert!(
                        msg.starts_with("fuzz.toml") && !msg.contains('\n') && msg.len() > 15,
                        "{msg:?} for\n{t}"
                    );
                }
            }
            cases += 1;
        }
    }
    // The sweep parser on mutated sweep files.
    let text = std::fs::read_to_string(dir.join("sweep_mu_i.toml")).unwrap();
    let mut rng = Rng(99);
    for _ in 0..CASES_PER_FILE / 4 {
        let t = mutate(&text, &mut rng);
        let r = std::panic::catch_unwind(|| sweep::parse_sweep(&t, "fuzz-sweep.toml", dir));
        if let Err(e) = r.unwrap_or_else(|_| panic!("panic on sweep input:\n{t}")) {
            assert!(!e.to_string().contains('\n'));
        }
        cases += 1;
    }
    eprintln!("scene fuzz: {cases} cases, {accepted} scenes accepted");
    // Mutations must exercise both sides: most inputs refused, some still valid.
    assert!(
        accepted > 100 && accepted < cases / 2,
        "{accepted} of {cases} accepted"
    );
}
