//! One time step and nothing else (rapier-like): the pipeline of timed stages (`pipeline`),
//! the contact pass (`forces`, its lane batches `pair_batch`, its load store `loads`, the
//! row chunks it shares with the lubrication films `row_chunks`), the
//! couplings' plug (`coupling`), body forces (`body_force`), integration (`integrate`), the
//! contact time step (`timestep`) and the blow-up guard (`blowup`). The step never imports
//! a coupling or a cell kind: couplings plug in through `coupling::Coupling`.
//!
//! May import: `base`, `state`, `neighbour`, `contact`, `control`.

pub mod blowup;
pub mod body_force;
pub mod coupling;
pub mod forces;
pub mod integrate;
pub mod loads;
pub mod pair_batch;
pub mod paired_chunks;
pub mod pipeline;
pub mod row_chunks;
pub mod timestep;
