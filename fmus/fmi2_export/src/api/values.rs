//! `fmi2Get*`/`fmi2Set*` through the variable table (`export_core::values`), and the
//! unsupported directional derivative.

use export_core::READABLE;
use export_core::calls::unsupported;
use export_core::values::{
    absent_type, any_value, finite, get, read_boolean, read_integer, read_real, set, write_boolean,
    write_integer, write_real,
};
use unit_api::{CoSimModel, Var};

use crate::abi::Fmi2;
use crate::ffi::*;

/// `fmi2Get<Type>` and `fmi2Set<Type>` of each table type: the C types, how a row reads and
/// writes them, and which values a set refuses (`finite`: no NaN or infinite Real).
macro_rules! value_calls {
    ($($get:ident $set:ident $ty:literal $c:ty, $read:expr, $write:expr, $validate:expr;)*) => {$(
        #[doc = concat!("`fmi2Get", $ty, "`.\n\n# Safety\n`c` as for every call; `vr` and ",
            "`value` must hold `n` elements.")]
        pub unsafe fn $get<M: CoSimModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            value: *mut $c,
        ) -> fmi2Status {
            let read: fn(&Var<M>, &M) -> $c = $read;
            let call = concat!("fmi2Get", $ty);
            // SAFETY: forwarded contract.
            unsafe { get::<M, Fmi2, _>(c, call, $ty, vr, n, value, n, read, None) }.code()
        }

        #[doc = concat!("`fmi2Set", $ty, "`.\n\n# Safety\n`c` as for every call; `vr` and ",
            "`value` must hold `n` elements.")]
        pub unsafe fn $set<M: CoSimModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            value: *const $c,
        ) -> fmi2Status {
            let write: fn(&Var<M>, &mut M, $c) = $write;
            let call = concat!("fmi2Set", $ty);
            // SAFETY: forwarded contract.
            unsafe { set::<M, Fmi2, _>(c, call, $ty, vr, n, value, n, $validate, write) }.code()
        }
    )*};
}

value_calls! {
    get_real set_real "Real" fmi2Real, read_real, write_real, finite;
    get_integer set_integer "Integer" fmi2Integer, read_integer, write_integer, any_value;
    get_boolean set_boolean "Boolean" fmi2Boolean,
        |var, m| fmi2Boolean::from(read_boolean(var, m)),
        |var, m, v| write_boolean(var, m, v != fmi2False), any_value;
}

/// `fmi2GetString`: these units have no String variables, so only `n = 0` succeeds.
///
/// # Safety
/// `c` as for every call; `vr` must hold `n` elements.
pub unsafe fn get_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { absent_type::<M, Fmi2>(c, "fmi2GetString", "String", true, vr, n) }.code()
}

/// `fmi2SetString`: these units have no String variables, so only `n = 0` succeeds.
///
/// # Safety
/// `c` as for every call; `vr` must hold `n` elements.
pub unsafe fn set_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { absent_type::<M, Fmi2>(c, "fmi2SetString", "String", false, vr, n) }.code()
}

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative = false`).
///
/// # Safety
/// `c` as for every call.
pub unsafe fn get_directional_derivative<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    let (call, reason) = (
        "fmi2GetDirectionalDerivative",
        "providesDirectionalDerivative = false",
    );
    // SAFETY: forwarded contract.
    unsafe { unsupported::<M, Fmi2>(c, call, READABLE, reason) }.code()
}
