//! Jacobi coupling: every slave steps from `t_k` on the outputs all slaves had at `t_k`.
//!
//! The slaves are independent within a step, so they may run on parallel threads (rayon,
//! `AlgorithmSettings::parallel`); the connections are copied afterwards in one sequential pass.
//! Parallel stepping costs a few microseconds of thread hand-off per step, so it pays only
//! when slaves' steps are expensive; it is off by default.

use crate::ssp::System;

use super::MasterError;
use super::algorithm::{Algorithm, AlgorithmEntry, AlgorithmSettings, Coupling, StepError};

/// The registry entry.
pub(crate) const ENTRY: AlgorithmEntry = AlgorithmEntry {
    name: "jacobi",
    help: "every slave steps on the previous communication point's outputs (--parallel)",
    build,
    secant_inputs: false,
};

struct Jacobi {
    parallel: bool,
}

fn build(_system: &System, options: &AlgorithmSettings) -> Result<Box<dyn Algorithm>, MasterError> {
    Ok(Box::new(Jacobi {
        parallel: options.parallel,
    }))
}

impl Algorithm for Jacobi {
    fn step(&mut self, coupling: &mut Coupling<'_>, time: f64, step: f64) -> Result<(), StepError> {
        coupling.step_all(time, step, self.parallel)?;
        coupling.exchange_all();
        Ok(())
    }
}
