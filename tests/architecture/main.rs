//! Architecture tests: properties of the source tree itself rather than of the simulator.
//! `import_graph` builds the file-level import graph of Rust source and finds its loops,
//! `import_graph_cases` checks it on small hand-made crates, and `import_cycles` runs it on
//! the workspace's `src/`, `laws/src/` and `calibrate/src/`.

mod build_stamp;
mod import_cycles;
mod import_graph;
mod import_graph_cases;
