//! `rheocal run` on a short wall-shear scene writes the profile figure next to profile.csv:
//! `profile.svg` with its four panels and `profile.png` beside it, a well-formed PNG (the
//! signature, an IHDR of the figure's size, decodable) with each panel's line drawn; every
//! time-series chart has its PNG too.

use crate::common;
use common::{example_scene, run_text, tmp};

/// The eight bytes every PNG file starts with (PNG spec §5.2).
const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
/// Four panels of 330 px by 620 px (`src/plot/profile.rs`).
const PROFILE_SIZE: (u32, u32) = (4 * 330, 620);
/// Line colours of the first four panels (the chart palette, `src/plot/charts.rs`).
const PANEL_COLOURS: [[u8; 3]; 4] = [
    [214, 39, 40],
    [44, 160, 44],
    [148, 103, 189],
    [255, 127, 14],
];

/// Width and height from the IHDR chunk that must follow the signature (PNG spec §11.2.2).
fn ihdr_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(bytes[..8], PNG_SIGNATURE, "not a PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk is not IHDR");
    let be = |k: usize| u32::from_be_bytes(bytes[k..k + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn run_writes_the_profile_figure_as_svg_and_png() {
    let scene = example_scene("wall_shear.toml")
        .replace("strain = 6.0", "strain = 1.5")
        .replace("steady_strain = 2.0", "steady_strain = 0.5")
        .replace("sample_strain = 0.05", "sample_strain = 0.02");
    assert!(
        scene.contains("strain = 1.5"),
        "example scene changed shape"
    );
    let out = run_text(&tmp("plot_profile"), &scene, &[]);
    assert!(out.join("profile.csv").is_file());
    let svg = std::fs::read_to_string(out.join("profile.svg")).unwrap();
    for label in [
        "vx (m/s)",
        "solid fraction φ",
        "μ = −σxy/σyy",
        "inertial number I",
        "height y/d",
    ] {
        assert!(svg.contains(label), "profile.svg lacks {label}");
    }
    let bytes = std::fs::read(out.join("profile.png")).unwrap();
    assert_eq!(ihdr_size(&bytes), PROFILE_SIZE);
    let png = image::load_from_memory(&bytes).unwrap().to_rgb8();
    assert_eq!(png.dimensions(), PROFILE_SIZE);
    for (k, c) in PANEL_COLOURS.iter().enumerate() {
        let n = png.pixels().filter(|p| p.0 == *c).count();
        assert!(n > 100, "panel {k}: {n} pixels of its line colour");
    }
    // μ and φ on their own panels (380 px each, legend strip beside them); σyy alone.
    for (name, size) in [("timeseries", (1100, 760)), ("pressure", (1100, 380))] {
        let bytes = std::fs::read(out.join(format!("{name}.png"))).unwrap();
        assert_eq!(ihdr_size(&bytes), size, "{name}.png");
    }
}
