//! rheocal: the DEM micro-simulator (scene → run → measured steady rheology).
//!
//! The simulator modules live under `sim/`; the command line lives in `src/cli/`
//! (binary only). `laws` and `calibrate` are separate crates.
pub mod files;
pub mod measure;
pub mod plot;
pub mod scene;
pub mod sim;
pub mod snapshot;
