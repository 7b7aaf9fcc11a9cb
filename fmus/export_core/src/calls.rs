//! The life cycle both versions share: instantiation, freeing, debug logging,
//! initialization, stepping, termination, reset and the refusal of unsupported calls.
//!
//! Functions taking a handle are whole calls (registry, state machine and panic boundary
//! included, through [`with_instance`]); the `Instance` methods are bodies an ABI layer
//! composes with its own out-arguments (FMI 3.0's `fmi3DoStep`, say).

use std::borrow::Cow;
use std::ffi::{c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use unit_api::{CoSimModel, StepOutcome, VarTable};

use crate::boundary::{c_slice, panic_reason, with_instance};
use crate::rows::log_categories;
use crate::{
    ANY_BUT_FATAL, Abi, Allowed, CallResult, INITIALIZING, Instance, Log, MachineState, STEPPING,
    Status, registry,
};

const OK: CallResult = Ok(Status::Ok);

/// Log why an instantiation is refused (in the error or fatal category) and return null.
pub fn refuse<A: Abi>(logger: &A::Logger, status: Status, message: &str) -> *mut c_void {
    let category = if status == Status::Fatal {
        A::LOG_FATAL
    } else {
        A::LOG_ERROR
    };
    A::send(logger, status, category.name, message);
    std::ptr::null_mut()
}

/// The version-neutral part of instantiation, after the ABI layer checked its own
/// arguments: build the table (`info` gives it and the fingerprint), check the given
/// fingerprint, build and register the instance. Null (after logging why) for a wrong
/// fingerprint or a unit whose table or `Default` panics: both run under `catch_unwind`,
/// so a panic there is logged as fatal and the host survives.
pub fn instantiate<M: CoSimModel, A: Abi>(
    call: &str,
    name: &str,
    logger: A::Logger,
    given: Option<Cow<'_, str>>,
    info: impl FnOnce() -> (&'static VarTable<M>, &'static str),
    logging_on: bool,
) -> *mut c_void {
    // The table and the unit's Default are the unit's code: either may panic.
    let (table, fingerprint) = match catch_unwind(AssertUnwindSafe(info)) {
        Ok(info) => info,
        Err(payload) => {
            let reason = panic_reason(payload.as_ref());
            let message = format!(
                "{call}: building the variable table of {} panicked ({reason})",
                M::NAME
            );
            return refuse::<A>(&logger, Status::Fatal, &message);
        }
    };
    let given = given.unwrap_or("(null)".into());
    if given != fingerprint {
        let message = format!(
            "{call}: {name}: {} {given} does not match this binary's {fingerprint}: the \
             modelDescription.xml belongs to another build of {}",
            A::FINGERPRINT,
            M::NAME
        );
        return refuse::<A>(&logger, Status::Error, &message);
    }
    let created = catch_unwind(AssertUnwindSafe(|| {
        let log = Log::new::<M>(logger.clone(), logging_on);
        registry::register(Box::new(Instance::<M, A>::new(table, fingerprint, log)))
    }));
    created.unwrap_or_else(|payload| {
        let message = format!(
            "{call}: the Default of {} panicked ({})",
            M::NAME,
            panic_reason(payload.as_ref())
        );
        refuse::<A>(&logger, Status::Fatal, &message)
    })
}

/// Free an instance: accepted in every state, including after a fatal error. A null,
/// already freed or foreign handle is ignored (the registry does not know it).
///
/// # Safety
/// A live `handle` must not be in use by another thread; it is invalid afterwards.
pub unsafe fn free_instance<M: CoSimModel, A: Abi>(handle: *mut c_void) {
    let Some(instance) = registry::remove::<M, A>(handle) else {
        return;
    };
    // A model whose Drop panics must not unwind into C.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(instance)));
}

/// Switch log categories (none named: all of them); an unknown name is an error listing
/// the categories the FMU declares.
///
/// # Safety
/// `handle` as for every call; `categories` must hold `n` null or NUL-terminated strings.
pub unsafe fn set_debug_logging<M: CoSimModel, A: Abi>(
    handle: *mut c_void,
    call: &'static str,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, ANY_BUT_FATAL, |inst| {
            let names = c_slice(categories, n, "categories")?;
            if names.is_empty() {
                inst.log.set_all(on);
                return OK;
            }
            for &name in names {
                // SAFETY: null or NUL-terminated by contract.
                let Some(name) = A::read_str(name) else {
                    return Err("a category name is a null pointer".into());
                };
                if let Some(i) = M::LOG_CATEGORIES.iter().position(|c| c.name == name) {
                    inst.log.unit[i] = on;
                    continue;
                }
                match name.as_ref() {
                    n if n == A::LOG_EVENTS.name => inst.log.events = on,
                    n if n == A::LOG_DISCARD.name && M::CAN_DISCARD => inst.log.discards = on,
                    n if n == A::LOG_ERROR.name || n == A::LOG_FATAL.name => {}
                    other => {
                        let declared: Vec<&str> =
                            log_categories::<M, A>().iter().map(|c| c.name).collect();
                        return Err(format!(
                            "unknown log category {other:?} (this FMU declares {})",
                            declared.join(", ")
                        ));
                    }
                }
            }
            OK
        })
    }
}

impl<M: CoSimModel, A: Abi> Instance<M, A> {
    /// Record the experiment's start time. The tolerance and the stop time are not used
    /// (the units choose their own internal steps), but a defined stop time must be a
    /// number not before the start (FMI 2.0 and 3.0 both require `stopTime >= startTime`).
    pub fn set_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), String> {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time
            && (stop.is_nan() || stop < start_time)
        {
            return Err(format!(
                "stopTime = {stop} is before startTime = {start_time} (or not a number)"
            ));
        }
        self.start_time = start_time;
        self.time = start_time;
        Ok(())
    }

    /// Enter initialization mode at the start time.
    pub fn enter_initialization(&mut self) {
        self.state = MachineState::InitializationMode;
        self.time = self.start_time;
        self.initialized = false;
        self.outputs_stale = true;
    }

    /// One step from `current` (which must be the instance's time, to rounding) by `step`:
    /// `Ok(Status::Discard)` when the unit rejected it (time and state unchanged).
    pub fn step(&mut self, call: &str, current: f64, step: f64) -> CallResult {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!("communicationStepSize = {step} must be positive"));
        }
        let tolerance = (1e-9 * self.time.abs()).max(1e-6 * step);
        if !current.is_finite() || (current - self.time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {current} does not match the instance time {}",
                self.time
            ));
        }
        // Inputs may have been set since the last read; the model steps from them.
        let outcome = self.call_unit(|model, ctx| model.do_step(ctx, current, step));
        match outcome.map_err(|e| format!("at t = {current}: {e}"))? {
            StepOutcome::Complete => {
                self.time = current + step;
                self.outputs_stale = true;
                OK
            }
            StepOutcome::Discard { reason } if M::CAN_DISCARD => {
                // The unit left its state as it was: time stays, a retry may follow.
                self.log(
                    Status::Discard,
                    &format!("{call}: step from t = {current} by {step} discarded: {reason}"),
                );
                Ok(Status::Discard)
            }
            StepOutcome::Discard { reason } => Err(format!(
                "at t = {current}: {} discarded the step ({reason}) but declares \
                 CAN_DISCARD = false",
                M::NAME
            )),
        }
    }
}

/// Exit initialization mode into step mode: bad parameters are refused here at the latest.
///
/// # Safety
/// `handle` as for every call.
pub unsafe fn exit_initialization<M: CoSimModel, A: Abi>(
    handle: *mut c_void,
    call: &'static str,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, INITIALIZING, |inst| {
            inst.refresh_outputs().map_err(|e| e.to_string())?;
            inst.state = MachineState::StepMode;
            inst.log(Status::Ok, "initialization done");
            OK
        })
    }
}

/// Terminate, leaving outputs current so an importer can still read the final values.
///
/// # Safety
/// `handle` as for every call.
pub unsafe fn terminate<M: CoSimModel, A: Abi>(handle: *mut c_void, call: &'static str) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, STEPPING, |inst| {
            inst.refresh_outputs().map_err(|e| e.to_string())?;
            inst.state = MachineState::Terminated;
            OK
        })
    }
}

/// Back to the instantiated state with default parameters.
///
/// # Safety
/// `handle` as for every call.
pub unsafe fn reset<M: CoSimModel, A: Abi>(handle: *mut c_void, call: &'static str) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, ANY_BUT_FATAL, |inst| {
            inst.reset();
            OK
        })
    }
}

/// Refuse `call` because `reason` (a capability flag or interface the modelDescription
/// declares false or absent), if it is allowed in the instance's state at all.
///
/// # Safety
/// `handle` as for every call.
pub unsafe fn unsupported<M: CoSimModel, A: Abi>(
    handle: *mut c_void,
    call: &'static str,
    allowed: Allowed,
    reason: &'static str,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, allowed, |_| {
            Err(format!("not supported: {reason}"))
        })
    }
}
