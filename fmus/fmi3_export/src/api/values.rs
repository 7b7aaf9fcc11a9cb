//! `fmi3Get*`/`fmi3Set*` through the variable table (`export_core::values`), plus the
//! independent variable `time` that FMI 3.0 requires (read-only, value reference after the
//! table's last row).
//!
//! The table's types map to `Float64`, `Int32` and `Boolean`. Every variable is a scalar
//! (arrays are the FMI 2.0-compatible `x[1]` … names), so `nValues` must equal
//! `nValueReferences`. The other FMI 3.0 types (`Float32`, the other integers, `String`,
//! `Binary`, `Clock`) have no variables in these units: their functions are exported, accept
//! an empty call and refuse any value reference, naming the variable's real type.

use export_core::values::{
    self, any_value, finite, get, read_boolean, read_integer, read_real, set, write_boolean,
    write_integer, write_real,
};
use unit_api::{CoSimModel, Var};

use crate::abi::Fmi3;
use crate::ffi::*;

/// `fmi3Get<Type>` and `fmi3Set<Type>` of each table type: the C types, how a row reads and
/// writes them, which values a set refuses (`finite`: no NaN or infinite Float64) and how the
/// independent variable `time` reads (Float64 only).
macro_rules! value_calls {
    ($($get:ident $set:ident $ty:literal $c:ty, $read:expr, $write:expr, $validate:expr,
        $time:expr;)*) => {$(
        #[doc = concat!("`fmi3Get", $ty, "`.\n\n# Safety\n`c` as for every call; `vr` holds ",
            "`n_vr` and `values` `n_values` elements.")]
        pub unsafe fn $get<M: CoSimModel>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize,
            values: *mut $c,
            n_values: usize,
        ) -> fmi3Status {
            let read: fn(&Var<M>, &M) -> $c = $read;
            let time: Option<fn(f64) -> $c> = $time;
            let call = concat!("fmi3Get", $ty);
            // SAFETY: forwarded contract.
            unsafe { get::<M, Fmi3, _>(c, call, $ty, vr, n_vr, values, n_values, read, time) }
                .code()
        }

        #[doc = concat!("`fmi3Set", $ty, "`.\n\n# Safety\n`c` as for every call; `vr` holds ",
            "`n_vr` and `values` `n_values` elements.")]
        pub unsafe fn $set<M: CoSimModel>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize,
            values: *const $c,
            n_values: usize,
        ) -> fmi3Status {
            let write: fn(&Var<M>, &mut M, $c) = $write;
            let (call, check) = (concat!("fmi3Set", $ty), $validate);
            // SAFETY: forwarded contract.
            unsafe { set::<M, Fmi3, _>(c, call, $ty, vr, n_vr, values, n_values, check, write) }
                .code()
        }
    )*};
}

value_calls! {
    get_float64 set_float64 "Float64" fmi3Float64, read_real, write_real, finite, Some(|t| t);
    get_int32 set_int32 "Int32" fmi3Int32, read_integer, write_integer, any_value, None;
    get_boolean set_boolean "Boolean" fmi3Boolean,
        |var, m| fmi3Boolean::from(read_boolean(var, m)),
        |var, m, v| write_boolean(var, m, v != fmi3False), any_value, None;
}

/// A get or set of a type the unit has no variables of (`fmi3GetInt8`, `fmi3SetString`,
/// `fmi3GetBinary`, `fmi3GetClock` …): an empty call succeeds, any value reference is
/// refused with the variable's real type. The values are never touched.
///
/// # Safety
/// `c` as for every call; `vr` holds `n_vr` elements.
pub unsafe fn absent_type<M: CoSimModel>(
    c: fmi3Instance,
    call: &'static str,
    type_name: &'static str,
    reading: bool,
    vr: *const fmi3ValueReference,
    n_vr: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { values::absent_type::<M, Fmi3>(c, call, type_name, reading, vr, n_vr) }.code()
}
