//! The `cosim` binary's integration tests, one binary: the command line (`run`, `inspect`,
//! `bench`), `cosim study` end to end and the golden study results.
//!
//! They run the packaged units in `target/fmu/` and fail, telling to run `cargo fmu`, when
//! they are missing.

mod cli;
mod config_space;
mod conveniences;
mod explanations;
mod golden;
mod lift_off;
mod opposing;
#[path = "../../../tests/integration/packaged.rs"]
mod packaged;
mod plan;
mod study;
mod study_file;
mod support;
#[path = "../../../tests/integration/textual.rs"]
mod textual;
mod traffic;
mod two_lanes;
mod units_and_checks;
