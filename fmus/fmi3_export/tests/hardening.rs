//! The FMI 3.0 build has every defence of the FMI 2.0 one (both run on `export-core`),
//! checked through the C ABI with the exporters' dummy unit: a registry of live instances
//! (double `fmi3FreeInstance`, calls after free, foreign handles and FMI 2.0 handles of the
//! same library are errors, nothing is written through them), impossible array lengths
//! refused before any access, a state of the FMI 2.0 build refused by its fingerprint, and
//! a non-finite output returned as `fmi3Error` with a message naming it. The snapshot
//! format and its corruption sweeps are the core's, tested once in
//! `export_core/tests/snapshots.rs`.

use std::ffi::c_void;
use std::ptr::null_mut;
use std::sync::LazyLock;

use abi_harness::dummy::Dummy;
use abi_harness::fmi3::Fmu3;
use abi_harness::{Fmu, fmu, fmu3};
use fmi2_export::ffi::{fmi2Error, fmi2OK};
use fmi3_export::ffi::*;

fmi3_export::export_fmi3!(Dummy);
fmi2_export::export_fmi2!(Dummy);

use fmi2_functions as fmi2;
use fmi3_functions as fmi;

const VR_GAIN: u32 = 0;
const VR_U: [u32; 2] = [5, 6];
const VR_Y: [u32; 2] = [7, 8];

static FMU: LazyLock<Fmu3> = LazyLock::new(|| fmu3!(fmi, fmi3_model_description_xml()));
static FMU2: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi2, model_description_xml()));

/// Run n steps of h from t0 with u = (1, 2).
fn run(c: fmi3Instance, t0: f64, n: usize, h: f64) {
    for k in 0..n {
        assert_eq!(FMU.set_float64(c, &VR_U, &[1.0, 2.0]), fmi3OK);
        FMU.step(c, t0 + k as f64 * h, h);
    }
}

#[test]
fn freed_and_foreign_instances_are_errors_not_crashes() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    FMU.free(c);
    // A second free and calls after the free are refused without touching memory.
    FMU.free(c);
    assert_eq!(FMU.do_step(c, 0.0, 0.1).status, fmi3Error);
    assert_eq!(FMU.get_float64(c, &VR_Y).0, fmi3Error);
    assert_eq!(FMU.set_float64(c, &VR_U, &[1.0, 2.0]), fmi3Error);
    assert_eq!(FMU.call(FMU.f.reset, c), fmi3Error);
    assert_eq!(FMU.call(FMU.f.terminate, c), fmi3Error);
    let mut state = null_mut();
    // SAFETY: a writable slot; the handle is stale on purpose.
    assert_eq!(unsafe { (FMU.f.get_fmu_state)(c, &mut state) }, fmi3Error);
    assert!(state.is_null());
    // A handle this library never made, and a pointer to something else.
    let mut not_an_instance = [0u64; 16];
    for foreign in [
        std::ptr::without_provenance_mut::<c_void>(0xdead_beef),
        not_an_instance.as_mut_ptr().cast::<c_void>(),
    ] {
        assert_eq!(FMU.do_step(foreign, 0.0, 0.1).status, fmi3Error);
        assert_eq!(FMU.call(FMU.f.reset, foreign), fmi3Error);
        FMU.free(foreign);
    }
    assert_eq!(not_an_instance, [0; 16], "nothing was written through it");
    // A new instance never gets a freed handle back.
    let d = master.instantiate();
    assert_ne!(c, d);
    FMU.initialize(d);
    run(d, 0.0, 2, 0.1);
    FMU.free(d);
}

#[test]
fn an_fmi2_handle_of_the_same_library_is_foreign_to_the_fmi3_functions() {
    let master2 = FMU2.master();
    let c2 = master2.instantiate();
    FMU2.initialize(c2);
    let master = FMU.master();
    // The same unit, the other ABI: refused both ways, and freeing it here does nothing.
    assert_eq!(FMU.do_step(c2, 0.0, 0.1).status, fmi3Error);
    FMU.free(c2);
    assert_eq!(
        FMU2.do_step(c2, 0.0, 0.1),
        fmi2OK,
        "the FMI 2.0 instance lives"
    );
    let c3 = master.instantiate();
    assert_eq!(FMU2.do_step(c3, 0.0, 0.1), fmi2Error);
    FMU2.free(c3);
    FMU.initialize(c3);
    FMU.step(c3, 0.0, 0.1);
    FMU.free(c3);
    FMU2.free(c2);
}

#[test]
fn impossible_array_lengths_are_refused() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    let (vr, mut value) = ([VR_Y[0]], [0.0]);
    // SAFETY: a live instance; the lengths are lies the glue must refuse before any access.
    unsafe {
        let n = 1 << 62;
        assert_eq!(
            fmi::get_float64(c, vr.as_ptr(), n, value.as_mut_ptr(), n),
            fmi3Error
        );
        assert!(
            master
                .last_message()
                .contains("argument valueReferences claims 4611686018427387904 values"),
            "{}",
            master.last_message()
        );
        assert_eq!(FMU.call(FMU.f.reset, c), fmi3OK);
        FMU.initialize(c);
        assert_eq!(
            fmi::set_float64(c, vr.as_ptr(), usize::MAX, value.as_ptr(), usize::MAX),
            fmi3Error
        );
        assert!(master.last_message().contains("claims"));
        assert_eq!(FMU.call(FMU.f.reset, c), fmi3OK);
        let mut slot = 0i8;
        assert_eq!(fmi::get_int8(c, vr.as_ptr(), n, &mut slot, n), fmi3Error);
        assert_eq!(FMU.call(FMU.f.reset, c), fmi3OK);
        assert_eq!(
            fmi::set_debug_logging(c, fmi3True, n, [c"logEvents".as_ptr()].as_ptr()),
            fmi3Error
        );
        assert_eq!(FMU.call(FMU.f.reset, c), fmi3OK);
        let mut state = null_mut();
        assert_eq!(
            fmi::deserialize_fmu_state(c, [0u8].as_ptr(), 1 << 40, &mut state),
            fmi3Error
        );
        assert!(state.is_null());
    }
    assert_eq!(value, [0.0], "nothing was written");
    FMU.free(c);
}

#[test]
fn a_non_finite_output_is_an_error_naming_the_output() {
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_float64(c, &[VR_GAIN], &[1e308]), fmi3OK);
    FMU.initialize(c);
    assert_eq!(FMU.set_float64(c, &VR_U, &[10.0, 0.0]), fmi3OK);
    FMU.step(c, 0.0, 1.0);
    // y[1] = 1e308 · 10 + 10 overflows: reading it is refused, not handed on as inf.
    let (status, _) = FMU.get_float64(c, &VR_Y);
    assert_eq!(status, fmi3Error);
    let record = master.records().pop().expect("a message");
    assert_eq!(
        (record.status, record.category.as_str()),
        (fmi3Error, "logStatusError")
    );
    assert!(
        record
            .message
            .contains("fmi3GetFloat64: dummy: output y[1] = inf at t = 1 is not a finite number"),
        "{}",
        record.message
    );
    FMU.free(c);
}

#[test]
fn a_state_of_the_fmi2_build_is_refused_by_its_token() {
    let master2 = FMU2.master();
    let c2 = master2.instantiate();
    FMU2.initialize(c2);
    let mut saved = FMU2.save(c2);
    let bytes: Vec<u8> = FMU2.serialize(c2, saved).iter().map(|&b| b as u8).collect();
    FMU2.free_state(c2, &mut saved);
    FMU2.free(c2);
    let master = FMU.master();
    let c = master.instantiate();
    let mut state: fmi3FMUState = null_mut();
    assert_eq!(FMU.deserialize(c, &bytes, &mut state), fmi3Error);
    assert!(state.is_null());
    let message = master.last_message();
    assert!(
        message.contains("the state belongs to instantiationToken {"),
        "{message}"
    );
    FMU.free(c);
}
