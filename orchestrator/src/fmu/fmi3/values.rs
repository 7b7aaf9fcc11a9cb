//! FMI 3.0's typed get and set of the types this master imports: `Float64` is `f64`,
//! `Int32` `i32`, `Boolean` `bool` (a byte in C). Another type (`Float32`, `Int8` …,
//! `String`, `Binary`) is one more implementation here and one more field of the table.

use std::ffi::c_int;

use fmi3_sys::{fmi3Boolean, fmi3False};

use super::Fmi3;
use crate::fmu::Status;
use crate::fmu::version::{Call, Value};

/// `Value` for a type C passes as it is; scalars, so `nValues` is the number of references.
macro_rules! plain {
    ($t:ty, $set:ident, $get:ident, $set_name:literal, $get_name:literal) => {
        impl Value<Fmi3> for $t {
            const SET: &'static str = $set_name;
            const GET: &'static str = $get_name;
            unsafe fn set(c: Call<'_, Fmi3>, vrs: &[u32], values: &[Self]) -> c_int {
                let (n, m) = (vrs.len(), values.len());
                // SAFETY: a live instance (the caller's contract); the arrays hold n and m.
                unsafe { (c.functions.$set)(c.handle, vrs.as_ptr(), n, values.as_ptr(), m) }
            }
            unsafe fn get(c: Call<'_, Fmi3>, vrs: &[u32], values: &mut [Self]) -> c_int {
                let (n, m) = (vrs.len(), values.len());
                // SAFETY: as for set; the values are writable.
                unsafe { (c.functions.$get)(c.handle, vrs.as_ptr(), n, values.as_mut_ptr(), m) }
            }
        }
    };
}

plain!(
    f64,
    set_float64,
    get_float64,
    "fmi3SetFloat64",
    "fmi3GetFloat64"
);
plain!(i32, set_int32, get_int32, "fmi3SetInt32", "fmi3GetInt32");

impl Value<Fmi3> for bool {
    const SET: &'static str = "fmi3SetBoolean";
    const GET: &'static str = "fmi3GetBoolean";
    unsafe fn set(c: Call<'_, Fmi3>, vrs: &[u32], values: &[Self]) -> c_int {
        c.booleans.clear();
        c.booleans
            .extend(values.iter().map(|&b| fmi3Boolean::from(b)));
        let (raw, n, m) = (c.booleans.as_ptr(), vrs.len(), values.len());
        // SAFETY: a live instance (the caller's contract); the arrays hold n and m.
        unsafe { (c.functions.set_boolean)(c.handle, vrs.as_ptr(), n, raw, m) }
    }
    unsafe fn get(c: Call<'_, Fmi3>, vrs: &[u32], values: &mut [Self]) -> c_int {
        c.booleans.clear();
        c.booleans.resize(values.len(), fmi3False);
        let (raw, n, m) = (c.booleans.as_mut_ptr(), vrs.len(), values.len());
        // SAFETY: as for set; the scratch is writable.
        let status = unsafe { (c.functions.get_boolean)(c.handle, vrs.as_ptr(), n, raw, m) };
        if Status::from_raw(status).is_success() {
            for (value, &raw) in values.iter_mut().zip(c.booleans.iter()) {
                *value = raw != fmi3False;
            }
        }
        status
    }
}
