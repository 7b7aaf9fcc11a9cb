//! Get and set through the variable table, for both versions.
//!
//! A value reference names a row of the table, or (FMI 3.0) the independent variable
//! `time` after the last row, read-only. Every call checks its C arrays' lengths, each
//! value reference and its type before anything is written, so a refused call changes
//! nothing; sets allocate nothing, as inputs are set at every step. Reading makes the
//! outputs current first, and a non-finite output is an error naming it.

use std::ffi::c_void;
use std::fmt::Debug;

use unit_api::{Access, Causality, CoSimModel, DataType, Var};

use crate::boundary::{c_slice, c_slice_mut, with_instance};
use crate::{Abi, CallResult, Instance, MachineState, READABLE, Status, WRITABLE};

/// What a value reference names.
pub enum Slot<M: 'static> {
    /// A row of the table.
    Var(&'static Var<M>),
    /// The independent variable (FMI 3.0's `time`).
    Time,
}

/// The slot of `vr`, checked to be of the version's type `expected`.
pub fn slot<M: CoSimModel, A: Abi>(
    inst: &Instance<M, A>,
    vr: u32,
    expected: &str,
) -> Result<Slot<M>, String> {
    let rows = inst.table.vars().len();
    match A::TIME {
        Some(time) if vr as usize == rows => {
            let float = A::type_name(DataType::Real);
            if expected == float {
                Ok(Slot::Time)
            } else {
                Err(format!(
                    "value reference {vr} is {time} ({float}), not {expected}"
                ))
            }
        }
        _ => lookup(inst, vr, expected).map(Slot::Var),
    }
}

/// The row of `vr` in the table, checked to be of the version's type `expected`.
pub fn lookup<M: CoSimModel, A: Abi>(
    inst: &Instance<M, A>,
    vr: u32,
    expected: &str,
) -> Result<&'static Var<M>, String> {
    let table = inst.table;
    let var = table.get(vr).ok_or_else(|| {
        let rows = table.vars().len();
        match A::TIME {
            Some(time) => format!(
                "unknown value reference {vr} (the FMU has {rows} variables and {time} = {rows})"
            ),
            None => format!("unknown value reference {vr} (the FMU has {rows})"),
        }
    })?;
    let actual = A::type_name(var.access.data_type());
    if actual != expected {
        return Err(format!(
            "value reference {vr} is {} ({actual}), not {expected}",
            var.name
        ));
    }
    Ok(var)
}

/// One value per value reference: every variable is a scalar (arrays are `x[1]` … names).
fn check_counts(n_vr: usize, n_values: usize) -> Result<(), String> {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(format!(
            "nValues = {n_values} for {n_vr} value references (every variable is a scalar)"
        ))
    }
}

/// Check that a variable may be written now.
fn check_writable<M: CoSimModel, A: Abi>(
    inst: &Instance<M, A>,
    var: &Var<M>,
) -> Result<(), String> {
    let allowed = match inst.state {
        MachineState::StepMode => var.is_settable_while_stepping(),
        _ => var.is_settable(),
    };
    if allowed {
        Ok(())
    } else {
        Err(format!(
            "{} ({:?}, {:?}) cannot be set in state {}",
            var.name,
            var.causality,
            var.variability,
            A::state_name(inst.state)
        ))
    }
}

/// Read values of one type into a C array. `read` gets a row of the type `expected`
/// names; `time` converts the independent variable where that type can carry it.
///
/// # Safety
/// `handle` as for every call; `vr` holds `n_vr` and `values` `n_values` elements.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get<M: CoSimModel, A: Abi, T>(
    handle: *mut c_void,
    call: &'static str,
    expected: &'static str,
    vr: *const u32,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    read: fn(&Var<M>, &M) -> T,
    time: Option<fn(f64) -> T>,
) -> Status {
    let [vr_arg, values_arg] = A::VALUE_ARGS;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, READABLE, |inst| -> CallResult {
            check_counts(n_vr, n_values)?;
            let vrs = c_slice(vr, n_vr, vr_arg)?;
            let out = c_slice_mut(values, n_values, values_arg)?;
            inst.refresh_outputs().map_err(|e| e.to_string())?;
            for (&vr, value) in vrs.iter().zip(out.iter_mut()) {
                *value = match (slot(inst, vr, expected)?, time) {
                    (Slot::Var(var), _) => read(var, &inst.model),
                    (Slot::Time, Some(time)) => time(inst.time),
                    (Slot::Time, None) => {
                        return Err(format!("value reference {vr} cannot be read as {expected}"));
                    }
                };
            }
            Ok(Status::Ok)
        })
    }
}

/// Write values of one type from a C array. Every value is checked (`validate`, naming
/// the variable) before any is written, so a refused call changes nothing; a parameter
/// written means the model is built again before outputs are next read.
///
/// # Safety
/// `handle` as for every call; `vr` holds `n_vr` and `values` `n_values` elements.
#[allow(clippy::too_many_arguments)]
pub unsafe fn set<M: CoSimModel, A: Abi, T: Number + Debug>(
    handle: *mut c_void,
    call: &'static str,
    expected: &'static str,
    vr: *const u32,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    validate: fn(T) -> Result<(), &'static str>,
    write: fn(&Var<M>, &mut M, T),
) -> Status {
    let [vr_arg, values_arg] = A::VALUE_ARGS;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, WRITABLE, |inst| -> CallResult {
            check_counts(n_vr, n_values)?;
            let vrs = c_slice(vr, n_vr, vr_arg)?;
            let vals = c_slice(values, n_values, values_arg)?;
            let mut touches_parameter = false;
            for (&vr, &value) in vrs.iter().zip(vals) {
                let Slot::Var(var) = slot(inst, vr, expected)? else {
                    let time = A::TIME.unwrap_or("time");
                    return Err(format!(
                        "{time} is the independent variable: it cannot be set"
                    ));
                };
                check_writable(inst, var)?;
                validate(value).map_err(|e| format!("{} = {value:?}: {e}", var.name))?;
                var.check_bounds(value.number())
                    .map_err(|e| format!("{} = {value:?}: {e}", var.name))?;
                touches_parameter |= var.causality == Causality::Parameter;
            }
            for (&vr, &value) in vrs.iter().zip(vals) {
                let var = lookup(inst, vr, expected)?;
                write(var, &mut inst.model, value);
            }
            if touches_parameter {
                inst.initialized = false;
            }
            inst.outputs_stale = true;
            Ok(Status::Ok)
        })
    }
}

/// A get or set of a type the unit has no variables of (Strings, FMI 3.0's `Int8`,
/// `Binary`, `Clock` …): an empty call succeeds, any value reference is refused with the
/// variable's real type. The values are never touched.
///
/// # Safety
/// `handle` as for every call; `vr` holds `n_vr` elements.
pub unsafe fn absent_type<M: CoSimModel, A: Abi>(
    handle: *mut c_void,
    call: &'static str,
    type_name: &'static str,
    reading: bool,
    vr: *const u32,
    n_vr: usize,
) -> Status {
    let allowed = if reading { READABLE } else { WRITABLE };
    let [vr_arg, _] = A::VALUE_ARGS;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M, A>(handle, call, allowed, |inst| -> CallResult {
            for &vr in c_slice(vr, n_vr, vr_arg)? {
                slot(inst, vr, type_name)?;
            }
            Ok(Status::Ok)
        })
    }
}

/// A C value as the number a declared bound compares with.
pub trait Number: Copy {
    /// The value as `f64` (exact for every `i32`; a Boolean as 0 or 1).
    fn number(self) -> f64;
}

impl Number for f64 {
    fn number(self) -> f64 {
        self
    }
}

impl Number for i32 {
    fn number(self) -> f64 {
        f64::from(self)
    }
}

impl Number for bool {
    fn number(self) -> f64 {
        f64::from(u8::from(self))
    }
}

/// FMI 3.0's `fmi3Boolean` as it crosses the C ABI.
impl Number for u8 {
    fn number(self) -> f64 {
        f64::from(self)
    }
}

/// Any value is acceptable.
pub fn any_value<T>(_: T) -> Result<(), &'static str> {
    Ok(())
}

/// Only finite numbers are acceptable (a NaN input is refused, naming the variable).
pub fn finite(value: f64) -> Result<(), &'static str> {
    if value.is_finite() {
        Ok(())
    } else {
        Err("not a finite number")
    }
}

/// A Real row's value (the type was checked by [`lookup`]).
pub fn read_real<M>(var: &Var<M>, model: &M) -> f64 {
    match var.access {
        Access::Real { get, .. } => get(model, var.element),
        _ => unreachable!("type checked by lookup"),
    }
}

/// An Integer row's value (the type was checked by [`lookup`]).
pub fn read_integer<M>(var: &Var<M>, model: &M) -> i32 {
    match var.access {
        Access::Integer { get, .. } => get(model, var.element),
        _ => unreachable!("type checked by lookup"),
    }
}

/// A Boolean row's value (the type was checked by [`lookup`]).
pub fn read_boolean<M>(var: &Var<M>, model: &M) -> bool {
    match var.access {
        Access::Boolean { get, .. } => get(model, var.element),
        _ => unreachable!("type checked by lookup"),
    }
}

/// Write a Real row (type and settability checked first).
pub fn write_real<M>(var: &Var<M>, model: &mut M, value: f64) {
    match var.access {
        Access::Real { set: Some(set), .. } => set(model, var.element, value),
        _ => unreachable!("checked by lookup and check_writable"),
    }
}

/// Write an Integer row (type and settability checked first).
pub fn write_integer<M>(var: &Var<M>, model: &mut M, value: i32) {
    match var.access {
        Access::Integer { set: Some(set), .. } => set(model, var.element, value),
        _ => unreachable!("checked by lookup and check_writable"),
    }
}

/// Write a Boolean row (type and settability checked first).
pub fn write_boolean<M>(var: &Var<M>, model: &mut M, value: bool) {
    match var.access {
        Access::Boolean { set: Some(set), .. } => set(model, var.element, value),
        _ => unreachable!("checked by lookup and check_writable"),
    }
}
