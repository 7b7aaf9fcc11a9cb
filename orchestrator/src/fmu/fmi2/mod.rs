//! FMI 2.0 Co-Simulation on the import core: the 34 functions resolved from the binary
//! ([`Functions2`], the optional ones checked against the capability flags), instantiation
//! with the C-variadic logger's shim, the typed get/set, and the calls only FMI 2.0 has
//! (`fmi2SetupExperiment` with a tolerance, `fmi2Reset`, the status queries, input and
//! output derivatives).

mod ffi;
mod library;
mod values;

use std::ffi::{CString, c_int, c_void};
use std::path::Path;
use std::sync::Arc;

use fmi2_logger::FmiLogger;
use fmi2_sys::c_string;

pub use library::Functions2;

use super::instance::{GET_STATES, SET_STATES, STATE_STATES};
use super::library::check_version;
use super::version::{CoreCalls, Fmi, Handle, Made, Names};
use super::{FmiVersion, Fmu, FmuError, Instance, Library, Log, State, Status};
use crate::slave::Derivatives;

/// FMI 2.0 Co-Simulation, for the import core.
#[derive(Debug)]
pub struct Fmi2;

/// What an FMI 2.0 instance keeps alive for the FMU: its callbacks, its logger and its
/// strings, which the FMU may point into until it is freed.
pub struct Keep2 {
    _callbacks: Box<ffi::CallbackFunctions>,
    _logger: Box<FmiLogger>,
    _strings: [CString; 3],
}

// The FMU allocates through these when it uses the memory callbacks (FMI 2.0 requires them).
unsafe extern "C" {
    fn calloc(count: usize, size: usize) -> *mut c_void;
    fn free(pointer: *mut c_void);
}

impl Fmi for Fmi2 {
    const VERSION: FmiVersion = FmiVersion::V2;
    const NAMES: Names = Names {
        instantiate: "fmi2Instantiate",
        set_debug_logging: "fmi2SetDebugLogging",
        exit_initialization_mode: "fmi2ExitInitializationMode",
        terminate: "fmi2Terminate",
        states: ["fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate"],
    };
    type Functions = Functions2;
    type Boolean = ffi::Boolean;
    type Keep = Keep2;

    fn resolve(library: &libloading::Library, path: &Path) -> Result<Functions2, FmuError> {
        let f = Functions2::resolve(library, path)?;
        check_version(path, "fmi2GetVersion", f.get_version, "2.0", |v| v == "2.0")?;
        let platform = f.get_types_platform;
        check_version(path, "fmi2GetTypesPlatform", platform, "default", |v| {
            v == "default"
        })?;
        Ok(f)
    }

    fn library(fmu: &Fmu) -> Option<&Arc<Library<Self>>> {
        fmu.library2()
    }

    fn instantiate(fmu: &Fmu, library: &Library<Self>, log: &Arc<Log>) -> Made<Keep2> {
        let sink = Arc::clone(log);
        let logger = Box::new(FmiLogger::new(move |record| {
            let status = Status::from_raw(record.status);
            sink.record::<Fmi2>(&record.instance, status, &record.category, record.message);
        }));
        let callbacks = Box::new(ffi::CallbackFunctions {
            logger: Some(logger.callback()),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: logger.environment(),
        });
        let strings = [
            c_string(log.name()),
            c_string(&fmu.description().guid),
            c_string(&fmu.archive().resource_uri()),
        ];
        let f = &library.functions;
        // SAFETY: the strings and callbacks are kept by the instance and outlive the
        // component; the signature is FMI 2.0's fmi2Instantiate.
        let component = unsafe {
            (f.instantiate)(
                strings[0].as_ptr(),
                ffi::CO_SIMULATION,
                strings[1].as_ptr(),
                strings[2].as_ptr(),
                &*callbacks,
                0,
                i32::from(log.debug()),
            )
        };
        let keep = Keep2 {
            _callbacks: callbacks,
            _logger: logger,
            _strings: strings,
        };
        Ok((component, keep))
    }

    unsafe fn set_debug_logging(f: &Functions2, handle: Handle) -> c_int {
        // SAFETY: a live component (the caller's contract); no categories means all.
        unsafe { (f.set_debug_logging)(handle, 1, 0, std::ptr::null()) }
    }

    fn core_calls(f: &Functions2) -> CoreCalls {
        let (get_state, set_state, free_state) =
            (f.get_fmu_state, f.set_fmu_state, f.free_fmu_state);
        let handle_calls = [f.exit_initialization_mode, f.terminate];
        let free_instance = f.free_instance;
        CoreCalls {
            free_instance,
            handle_calls,
            get_state,
            set_state,
            free_state,
        }
    }

    fn setup_experiment(
        instance: &mut Instance<Self>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError> {
        instance.setup_experiment(None, start, stop)
    }

    fn enter_initialization_mode(instance: &mut Instance<Self>) -> Result<(), FmuError> {
        const F: &str = "fmi2EnterInitializationMode";
        instance.call(
            F,
            &[State::Instantiated],
            Some(State::Initialization),
            |c| {
                // SAFETY: a live component in a state that allows the call.
                unsafe { (c.functions.enter_initialization_mode)(c.handle) }
            },
        )
    }

    fn do_step(instance: &mut Instance<Self>, time: f64, step: f64) -> Result<(), FmuError> {
        const F: &str = "fmi2DoStep";
        let mut status = 0;
        let result = instance.call(F, &[State::StepMode], None, |c| {
            // SAFETY: a live component in a state that allows the call;
            // noSetFMUStatePriorToCurrentPoint is true.
            status = unsafe { (c.functions.do_step)(c.handle, time, step, 1) };
            status
        });
        // FMI 2.0's slaveStepFailed: the step was not done, the instance is still usable.
        if Status::from_raw(status) == Status::Discard {
            instance.set_machine(State::StepFailed);
        }
        result
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)` after a discarded step; false in any other
    /// state and when the FMU cannot tell.
    fn stop_requested(instance: &mut Instance<Self>) -> bool {
        if instance.state() != State::StepFailed {
            return false;
        }
        let c = instance.raw();
        let mut terminated: ffi::Boolean = 0;
        // SAFETY: a live component and a writable out-parameter.
        let status =
            unsafe { (c.functions.get_boolean_status)(c.handle, ffi::TERMINATED, &mut terminated) };
        Status::from_raw(status).is_success() && terminated != 0
    }

    fn last_successful_time(instance: &mut Instance<Self>) -> Option<f64> {
        instance.last_successful_time().ok()
    }

    /// `fmi2SetRealInputDerivatives`: the `orders[i]`-th time derivative of Real input
    /// `vrs[i]` for the next steps. An FMU without the function is
    /// [`FmuError::NotImplemented`].
    fn set_real_input_derivatives(
        instance: &mut Instance<Self>,
        inputs: &Derivatives,
    ) -> Result<(), FmuError> {
        let f = instance.raw().functions.set_real_input_derivatives;
        let call = ("fmi2SetRealInputDerivatives", SET_STATES, f);
        let values = inputs.values.as_ptr();
        derivatives(instance, call, inputs, values, inputs.values.len())
    }

    /// `fmi2GetRealOutputDerivatives`: the `orders[i]`-th time derivative of Real output
    /// `vrs[i]` now. An FMU without the function is [`FmuError::NotImplemented`].
    fn get_real_output_derivatives(
        instance: &mut Instance<Self>,
        outputs: &mut Derivatives,
    ) -> Result<(), FmuError> {
        let f = instance.raw().functions.get_real_output_derivatives;
        let call = ("fmi2GetRealOutputDerivatives", GET_STATES, f);
        let (n, values) = (outputs.values.len(), outputs.values.as_mut_ptr());
        derivatives(instance, call, outputs, values, n)
    }
}

/// The C shape both derivative calls share; `P` is the values' pointer (in or out).
type DerivativeCall<P> = unsafe extern "C" fn(Handle, *const u32, usize, *const i32, P) -> c_int;

/// One derivative call `(name, allowed states, function)`: the state and the three lengths
/// checked, refused when the FMU lacks the function.
fn derivatives<P: Copy>(
    instance: &mut Instance<Fmi2>,
    (function, allowed, f): (&'static str, &[State], Option<DerivativeCall<P>>),
    d: &Derivatives,
    values: P,
    n_values: usize,
) -> Result<(), FmuError> {
    let (vrs, orders) = (&d.vrs, &d.orders);
    instance.allow(function, allowed)?;
    instance.lengths(function, vrs.len(), n_values)?;
    instance.lengths(function, vrs.len(), orders.len())?;
    let Some(f) = f else {
        return Err(instance.not_implemented(function));
    };
    instance.call(function, allowed, None, |c| {
        // SAFETY: a live component in a state that allows the call; the three arrays hold
        // vrs.len() elements.
        unsafe { f(c.handle, vrs.as_ptr(), vrs.len(), orders.as_ptr(), values) }
    })
}

/// The calls only FMI 2.0 has.
impl Instance<Fmi2> {
    /// `fmi2SetupExperiment`: start time and, optionally, tolerance and stop time.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError> {
        self.call("fmi2SetupExperiment", &[State::Instantiated], None, |c| {
            // SAFETY: a live component in a state that allows the call.
            unsafe {
                (c.functions.setup_experiment)(
                    c.handle,
                    i32::from(tolerance.is_some()),
                    tolerance.unwrap_or(0.0),
                    start,
                    i32::from(stop.is_some()),
                    stop.unwrap_or(0.0),
                )
            }
        })
    }

    /// `fmi2Reset`: back to [`State::Instantiated`], also from the error state.
    pub fn reset(&mut self) -> Result<(), FmuError> {
        self.call("fmi2Reset", STATE_STATES, Some(State::Instantiated), |c| {
            // SAFETY: a live component in a state that allows the call.
            unsafe { (c.functions.reset)(c.handle) }
        })
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> Result<f64, FmuError> {
        const F: &str = "fmi2GetRealStatus";
        let allowed = &[
            State::StepMode,
            State::StepFailed,
            State::Terminated,
            State::Error,
        ];
        self.allow(F, allowed)?;
        let c = self.raw();
        let mut time = f64::NAN;
        // SAFETY: a live component and a writable out-parameter.
        let status = unsafe {
            (c.functions.get_real_status)(c.handle, ffi::LAST_SUCCESSFUL_TIME, &mut time)
        };
        // A failed status query does not break the instance.
        if Status::from_raw(status).is_success() {
            Ok(time)
        } else {
            Err(self.call_error(F, status))
        }
    }
}
