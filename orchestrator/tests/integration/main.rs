//! The orchestrator's integration tests, one binary (as ripgrep and nalgebra do).
//!
//! Tests of bad input build their broken archives in the test with the zip crate; tests that
//! run real FMUs use the packaged units in `target/fmu/` and fail, telling to run
//! `cargo fmu`, when they are missing.

mod archives;
mod bounds;
mod derivatives;
mod fmi3;
mod fmu_import;
mod fuzz;
mod importer;
mod iterative;
mod master;
mod mock;
mod packaged;
mod ssp;
mod support;
mod textual;
