//! The master's view of one co-simulation participant: the [`Slave`] trait.
//!
//! The master never calls an FMU directly; it calls a `Slave`. An FMU [`Instance`] of
//! either FMI version is one (one implementation over the version trait, `fmu/slave.rs`),
//! an in-process mock in the tests another; a slave of yet another kind (a remote process,
//! say) would be added without touching the coupling algorithms.
//!
//! [`Instance`]: crate::fmu::Instance

use std::any::Any;

use crate::fmu::FmuError;

/// Time derivatives of Real variables as FMI passes them, three arrays of one length:
/// `values[i]` is the `orders[i]`-th time derivative of the variable `vrs[i]`. A set call
/// reads `values`, a get call writes them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Derivatives {
    /// Value references.
    pub vrs: Vec<u32>,
    /// The order of each derivative (1: the first).
    pub orders: Vec<i32>,
    /// The derivatives.
    pub values: Vec<f64>,
}

impl Derivatives {
    /// The first derivatives of `vrs`, zero until set or read.
    pub fn first(vrs: &[u32]) -> Self {
        Derivatives {
            vrs: vrs.to_vec(),
            orders: vec![1; vrs.len()],
            values: vec![0.0; vrs.len()],
        }
    }

    /// The index of `vr`'s first derivative, added (zero) when it is not here yet.
    pub fn first_of(&mut self, vr: u32) -> usize {
        match self.vrs.iter().position(|&v| v == vr) {
            Some(j) => j,
            None => {
                self.vrs.push(vr);
                self.orders.push(1);
                self.values.push(0.0);
                self.vrs.len() - 1
            }
        }
    }

    /// No derivative.
    pub fn is_empty(&self) -> bool {
        self.vrs.is_empty()
    }
}

/// A saved state of a slave, opaque to the master; valid only for the slave that made it
/// (a slave refuses a state that is not its own kind).
pub struct SlaveState(Box<dyn Any + Send>);

impl SlaveState {
    /// Wrap a slave's own state type.
    pub fn new<T: Any + Send>(state: T) -> Self {
        Self(Box::new(state))
    }

    /// The state as the slave's own type, if it is one.
    pub fn downcast_ref<T: Any>(&self) -> Option<&T> {
        self.0.downcast_ref()
    }

    /// Unwrap into the slave's own type, or give the state back.
    pub fn downcast<T: Any>(self) -> Result<T, Self> {
        self.0.downcast().map(|b| *b).map_err(Self)
    }
}

impl std::fmt::Debug for SlaveState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SlaveState(..)")
    }
}

/// One co-simulation participant, in the life cycle FMI 2.0 and 3.0 share: set up,
/// initialize, step, terminate. Get and set take every value of one base type in one batch
/// (the master makes one call per slave, type and communication step). A step the slave
/// rejects (`fmi2Discard`, `fmi3Discard`) is an error whose [`FmuError::is_discard`] is true; the slave can then
/// be put back with [`Slave::set_state`] and stepped again (with a smaller step).
pub trait Slave: Send {
    /// The instance name.
    fn name(&self) -> &str;
    /// Start time and, if known, stop time of the experiment.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError>;
    /// Enter initialization mode (after parameters and start values are set).
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError>;
    /// Leave initialization mode: stepping may begin.
    fn exit_initialization_mode(&mut self) -> Result<(), FmuError>;
    /// Set Real variables by value reference.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError>;
    /// Read Real variables by value reference.
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmuError>;
    /// Set Integer variables.
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError>;
    /// Read Integer variables.
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), FmuError>;
    /// Set Boolean variables.
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError>;
    /// Read Boolean variables.
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), FmuError>;
    /// Advance from `time` over `step`.
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), FmuError>;
    /// Save the whole state (for rollback).
    fn get_state(&mut self) -> Result<SlaveState, FmuError>;
    /// Restore a state this slave saved, the life-cycle state included.
    fn set_state(&mut self, state: &SlaveState) -> Result<(), FmuError>;
    /// Release a saved state.
    fn free_state(&mut self, state: SlaveState) -> Result<(), FmuError>;
    /// End the simulation; results may still be read.
    fn terminate(&mut self) -> Result<(), FmuError>;

    /// Set String variables. A slave without String variables need not implement it: the
    /// master calls it only for String variables of the slave's description.
    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<(), FmuError> {
        let _ = (vrs, values);
        Err(FmuError::NotImplemented {
            instance: self.name().to_owned(),
            function: "fmi2SetString",
        })
    }
    /// Read String variables (see [`Slave::set_string`]).
    fn get_string(&mut self, vrs: &[u32], values: &mut [String]) -> Result<(), FmuError> {
        let _ = (vrs, values);
        Err(FmuError::NotImplemented {
            instance: self.name().to_owned(),
            function: "fmi2GetString",
        })
    }
    /// Set time derivatives of Real inputs for the next steps (FMI 2.0:
    /// `fmi2SetRealInputDerivatives`, for a slave that declares `canInterpolateInputs`). A
    /// slave without input interpolation need not implement it: the master calls it only
    /// for slaves whose description declares the capability.
    fn set_real_input_derivatives(&mut self, inputs: &Derivatives) -> Result<(), FmuError> {
        let _ = inputs;
        Err(FmuError::NotImplemented {
            instance: self.name().to_owned(),
            function: "fmi2SetRealInputDerivatives",
        })
    }
    /// Read time derivatives of Real outputs now into `outputs.values` (FMI 2.0:
    /// `fmi2GetRealOutputDerivatives`, FMI 3.0: `fmi3GetOutputDerivatives`; for a slave that
    /// declares `maxOutputDerivativeOrder` ≥ the order). See
    /// [`Slave::set_real_input_derivatives`].
    fn get_real_output_derivatives(&mut self, outputs: &mut Derivatives) -> Result<(), FmuError> {
        let _ = outputs;
        Err(FmuError::NotImplemented {
            instance: self.name().to_owned(),
            function: "fmi2GetRealOutputDerivatives",
        })
    }
    /// After a step the slave rejected: did it ask to end the whole simulation (FMI 2.0:
    /// `fmi2GetBooleanStatus(fmi2Terminated)` true; FMI 3.0: `terminateSimulation`)? The
    /// master then ends the run cleanly at the last completed communication point.
    fn stop_requested(&mut self) -> bool {
        false
    }
    /// After a stop request: the time the asking slave reached within the refused step
    /// (FMI's `lastSuccessfulTime`), if it tells; the master records a last row there.
    fn last_successful_time(&mut self) -> Option<f64> {
        None
    }
}
