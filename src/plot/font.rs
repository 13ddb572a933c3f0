//! The one font of every plot: DejaVu Sans (Bitstream Vera licence, shipped inside the
//! `dejavu` crate), registered from embedded bytes with plotters' ab_glyph renderer as the
//! `sans-serif` family, so PNG text needs no fontconfig or freetype on the machine.

use super::error::PlotError;
use plotters::style::{register_font, FontStyle};
use std::sync::OnceLock;

/// Registered once per process; later calls return the first outcome.
static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();

/// Make `sans-serif` (the family every chart asks for) resolve to DejaVu Sans.
pub fn ensure_registered() -> Result<(), PlotError> {
    REGISTERED
        .get_or_init(|| {
            register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
                .map_err(|_| "the embedded DejaVu Sans font does not parse".to_string())
        })
        .clone()
        .map_err(PlotError)
}
