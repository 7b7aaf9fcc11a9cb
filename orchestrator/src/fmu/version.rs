//! The seam between the import core and an FMI version: the [`Fmi`] trait.
//!
//! The core ([`Instance`], [`Library`]) is written once: the state guard, the argument and
//! length checks, the status check that names the file, function, status and last message,
//! saved states and their ownership, freeing on drop. A version says how its binary is
//! resolved and checked, how an instance is made, and writes the calls whose arguments or
//! outcome differ (setting up the experiment, stepping) on the core's door
//! ([`Instance::call`]). Get and set are typed: one [`Value`] implementation per FMI type
//! and version, so a new type (FMI 3.0's `Float32`, `String`, `Binary`, arrays) is one more
//! implementation, not another instance.

use std::ffi::{c_char, c_int, c_void};
use std::path::Path;
use std::sync::Arc;

use super::{FmiVersion, Fmu, FmuError, Instance, Library, Log};
use crate::slave::Derivatives;

/// An instance handle as both versions define it (`fmi2Component`, `fmi3Instance`).
pub type Handle = *mut c_void;

/// A call that takes only the instance (`fmi2Terminate`, `fmi3ExitInitializationMode` …).
pub type HandleCall = unsafe extern "C" fn(Handle) -> c_int;

/// The calls the core makes on an instance, of the same C shape in both versions (their
/// names are [`Names`]); the state functions `None` where the binary does not export them
/// (FMI 2.0 makes them optional).
#[derive(Debug, Clone, Copy)]
pub struct CoreCalls {
    /// `fmi2FreeInstance`, `fmi3FreeInstance`.
    pub(crate) free_instance: unsafe extern "C" fn(Handle),
    /// Leaving initialization mode and terminating.
    pub(crate) handle_calls: [HandleCall; 2],
    /// `fmi2GetFMUstate`, `fmi3GetFMUState`.
    pub(crate) get_state: Option<unsafe extern "C" fn(Handle, *mut Handle) -> c_int>,
    /// `fmi2SetFMUstate`, `fmi3SetFMUState`.
    pub(crate) set_state: Option<unsafe extern "C" fn(Handle, Handle) -> c_int>,
    /// `fmi2FreeFMUstate`, `fmi3FreeFMUState`.
    pub(crate) free_state: Option<unsafe extern "C" fn(Handle, *mut Handle) -> c_int>,
}

/// The C names of the calls the core makes for every version.
#[derive(Debug, Clone, Copy)]
pub struct Names {
    /// The instantiation function.
    pub instantiate: &'static str,
    /// Switching on debug logging.
    pub set_debug_logging: &'static str,
    /// Leaving initialization mode.
    pub exit_initialization_mode: &'static str,
    /// Ending the simulation.
    pub terminate: &'static str,
    /// Saving, restoring and freeing a state.
    pub states: [&'static str; 3],
}

/// What [`Fmi::instantiate`] returns: the instance handle (null when refused) and what the
/// instance keeps.
pub(super) type Made<K> = Result<(Handle, K), FmuError>;

/// What differs between FMI 2.0 and FMI 3.0 for the import core; implemented by [`Fmi2`]
/// and [`Fmi3`](super::Fmi3).
///
/// [`Fmi2`]: super::Fmi2
pub trait Fmi: Sized + Send + Sync + 'static {
    /// The version.
    const VERSION: FmiVersion;
    /// The C names of the shared calls.
    const NAMES: Names;
    /// The resolved function table.
    type Functions: Send + Sync;
    /// The C Boolean (`fmi2Boolean` is an `int`, `fmi3Boolean` a byte).
    type Boolean: Copy + Default + Send;
    /// What the FMU may point into until it is freed (callbacks, strings) and the
    /// version's own per-instance data.
    type Keep;

    /// Resolve the function table of a loaded binary and check its version.
    fn resolve(library: &libloading::Library, path: &Path) -> Result<Self::Functions, FmuError>;
    /// The FMU's library if it is of this version.
    fn library(fmu: &Fmu) -> Option<&Arc<Library<Self>>>;
    /// Make an instance of `fmu`, whose library is `library`, named and logging as `log`
    /// says (its name, debug logging on or off), its messages going there.
    fn instantiate(fmu: &Fmu, library: &Library<Self>, log: &Arc<Log>) -> Made<Self::Keep>;
    /// Switch on all debug log categories.
    ///
    /// # Safety
    /// `handle` must be a live instance of a binary whose table is `functions`.
    unsafe fn set_debug_logging(functions: &Self::Functions, handle: Handle) -> c_int;
    /// Freeing, leaving initialization mode, terminating and the FMU-state functions.
    fn core_calls(functions: &Self::Functions) -> CoreCalls;

    /// Record the experiment's start and stop time (before initialization).
    fn setup_experiment(
        instance: &mut Instance<Self>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError>;
    /// Enter initialization mode.
    fn enter_initialization_mode(instance: &mut Instance<Self>) -> Result<(), FmuError>;
    /// One communication step from `time` over `step`.
    fn do_step(instance: &mut Instance<Self>, time: f64, step: f64) -> Result<(), FmuError>;
    /// After a refused step: did the FMU ask to end the simulation?
    fn stop_requested(instance: &mut Instance<Self>) -> bool {
        let _ = instance;
        false
    }
    /// The last successful time after a stop request, if the version reports one
    /// (`fmi2GetRealStatus(fmi2LastSuccessfulTime)`, `fmi3DoStep`'s `lastSuccessfulTime`).
    fn last_successful_time(instance: &mut Instance<Self>) -> Option<f64> {
        let _ = instance;
        None
    }
    /// Time derivatives of Real inputs (only versions and FMUs that have them).
    fn set_real_input_derivatives(
        instance: &mut Instance<Self>,
        inputs: &Derivatives,
    ) -> Result<(), FmuError> {
        let _ = inputs;
        Err(instance.not_implemented("fmi2SetRealInputDerivatives"))
    }
    /// Time derivatives of Real outputs (only versions and FMUs that have them).
    fn get_real_output_derivatives(
        instance: &mut Instance<Self>,
        outputs: &mut Derivatives,
    ) -> Result<(), FmuError> {
        let _ = outputs;
        Err(instance.not_implemented("fmi2GetRealOutputDerivatives"))
    }
}

/// C strings of `values` and their pointers, for a set call of either version (interior
/// NULs, which C cannot carry, become spaces); keep both alive over the call.
pub(crate) fn c_strings(values: &[String]) -> (Vec<std::ffi::CString>, Vec<*const c_char>) {
    let owned: Vec<std::ffi::CString> = values.iter().map(|v| fmi2_sys::c_string(v)).collect();
    let pointers = owned.iter().map(|c| c.as_ptr()).collect();
    (owned, pointers)
}

/// Copy the strings a get call of either version returned into `values` (null reads as
/// empty).
///
/// # Safety
/// Each pointer is null or a NUL-terminated string the FMU keeps valid until its next call.
pub(crate) unsafe fn copy_strings(values: &mut [String], pointers: &[*const c_char]) {
    for (value, &pointer) in values.iter_mut().zip(pointers) {
        value.clear();
        // SAFETY: the caller's contract.
        if let Some(text) = unsafe { fmi2_sys::str_from_ptr(pointer) } {
            value.push_str(&text);
        }
    }
}

/// What a typed call receives: the function table, the live handle and the scratch buffer
/// for C Booleans.
pub struct Call<'a, V: Fmi> {
    /// The function table.
    pub(crate) functions: &'a V::Functions,
    /// The live instance.
    pub(crate) handle: Handle,
    /// Reused between calls, so a Boolean batch allocates once.
    pub(crate) booleans: &'a mut Vec<V::Boolean>,
}

/// A Rust value type that version `V` gets and sets by value reference (`f64` is
/// `fmi2Real` and `fmi3Float64` …). The core checks the state and the lengths; an
/// implementation makes the one C call and converts.
pub trait Value<V: Fmi>: Sized {
    /// The C name of the set function.
    const SET: &'static str;
    /// The C name of the get function.
    const GET: &'static str;
    /// Set `values` of `vrs`.
    ///
    /// # Safety
    /// `call.handle` must be a live instance in a state that allows the call; `vrs` and
    /// `values` have the lengths the core checked.
    unsafe fn set(call: Call<'_, V>, vrs: &[u32], values: &[Self]) -> c_int;
    /// Read `vrs` into `values`; converts only on success.
    ///
    /// # Safety
    /// As for [`Value::set`].
    unsafe fn get(call: Call<'_, V>, vrs: &[u32], values: &mut [Self]) -> c_int;

    /// Set by the value references of the version's FMI 2.0 view, which the master and
    /// the SSP reader use: [`Instance::set`] unless the view has references of its own
    /// (FMI 3.0 array elements, enumerations, binaries).
    fn set_view(instance: &mut Instance<V>, vrs: &[u32], values: &[Self]) -> Result<(), FmuError> {
        instance.set(vrs, values)
    }

    /// Read by the value references of the view (see [`Value::set_view`]).
    fn get_view(
        instance: &mut Instance<V>,
        vrs: &[u32],
        values: &mut [Self],
    ) -> Result<(), FmuError> {
        instance.get(vrs, values)
    }
}
