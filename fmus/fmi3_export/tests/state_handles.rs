//! FMU-state handles are numbers of the core's registry in both versions, checked through
//! the C ABI with the exporters' dummy unit: a state freed twice, used after its free, a
//! junk pointer, an instance handle passed as a state and a state of the other FMI version
//! are errors that touch no memory; live states keep working. Also FMI 3.0's
//! `fmi3EnterInitializationMode` (and FMI 2.0's `fmi2SetupExperiment`) refuse a stop time
//! before the start, and a declared bound is enforced before the unit sees a value.

use std::ffi::c_void;
use std::sync::LazyLock;

use abi_harness::dummy::Dummy;
use abi_harness::fmi3::Fmu3;
use abi_harness::{Fmu, fmu, fmu3};
use fmi2_export::ffi::{fmi2Error, fmi2False, fmi2OK, fmi2True};
use fmi3_export::ffi::*;

fmi3_export::export_fmi3!(Dummy);
fmi2_export::export_fmi2!(Dummy);

use fmi2_functions as fmi2;
use fmi3_functions as fmi;

static FMU: LazyLock<Fmu3> = LazyLock::new(|| fmu3!(fmi, fmi3_model_description_xml()));
static FMU2: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi2, model_description_xml()));

/// Pointers no live state has: junk numbers and the address of a local array.
fn junk(local: &mut [u64; 16]) -> [*mut c_void; 3] {
    [
        std::ptr::without_provenance_mut(0xdead_beef),
        std::ptr::without_provenance_mut(usize::MAX - 7),
        local.as_mut_ptr().cast(),
    ]
}

#[test]
fn fmi3_freed_and_junk_states_are_errors_not_crashes() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    let mut state = FMU.save(c);
    let stale = state;
    FMU.free_state(c, &mut state);
    // A second free, a restore, a serialization and an overwrite of the freed state.
    let mut again = stale;
    // SAFETY: a writable slot; the state in it is stale on purpose.
    assert_eq!(unsafe { (FMU.f.free_fmu_state)(c, &mut again) }, fmi3Error);
    assert!(
        master.last_message().contains("no live state"),
        "{}",
        master.last_message()
    );
    let c = master.instantiate();
    FMU.initialize(c);
    assert_eq!(FMU.restore(c, stale), fmi3Error);
    let c = master.instantiate();
    FMU.initialize(c);
    let mut size = 0usize;
    // SAFETY: a writable size; the state is stale on purpose.
    let status = unsafe { (FMU.f.serialized_fmu_state_size)(c, stale, &mut size) };
    assert_eq!(status, fmi3Error);
    let c = master.instantiate();
    FMU.initialize(c);
    let mut slot = stale;
    // SAFETY: a writable slot; the state in it is stale on purpose.
    assert_eq!(unsafe { (FMU.f.get_fmu_state)(c, &mut slot) }, fmi3Error);
    // Junk pointers and the instance handle itself are no states either.
    let mut local = [0u64; 16];
    for bad in junk(&mut local).into_iter().chain([c]) {
        let c = master.instantiate();
        FMU.initialize(c);
        assert_eq!(FMU.restore(c, bad), fmi3Error, "{bad:p}");
        let mut slot = bad;
        // SAFETY: a writable slot holding a junk state on purpose.
        assert_eq!(unsafe { (FMU.f.free_fmu_state)(c, &mut slot) }, fmi3Error);
        assert_eq!(slot, bad, "a refused free leaves the slot");
    }
    assert_eq!(local, [0; 16], "nothing was written through a junk state");
    // Live states still work after all of it.
    let c = master.instantiate();
    FMU.initialize(c);
    let mut state = FMU.save(c);
    assert_eq!(FMU.restore(c, state), fmi3OK);
    FMU.free_state(c, &mut state);
}

#[test]
fn fmi2_freed_and_junk_states_are_errors_not_crashes() {
    let master = FMU2.master();
    let c = master.instantiate();
    FMU2.initialize(c);
    let mut state = FMU2.save(c);
    let stale = state;
    FMU2.free_state(c, &mut state);
    let mut again = stale;
    // SAFETY: a writable slot; the state in it is stale on purpose.
    assert_eq!(unsafe { (FMU2.f.free_fmu_state)(c, &mut again) }, fmi2Error);
    let c = master.instantiate();
    FMU2.initialize(c);
    assert_eq!(FMU2.set_state(c, stale), fmi2Error);
    let mut local = [0u64; 16];
    for bad in junk(&mut local) {
        let c = master.instantiate();
        FMU2.initialize(c);
        assert_eq!(FMU2.set_state(c, bad), fmi2Error, "{bad:p}");
        let mut slot = bad;
        // SAFETY: a writable slot holding a junk state on purpose.
        assert_eq!(unsafe { (FMU2.f.get_fmu_state)(c, &mut slot) }, fmi2Error);
    }
    assert_eq!(local, [0; 16], "nothing was written through a junk state");
    let c = master.instantiate();
    FMU2.initialize(c);
    let mut state = FMU2.save(c);
    assert_eq!(FMU2.set_state(c, state), fmi2OK);
    FMU2.free_state(c, &mut state);
}

#[test]
fn a_state_of_the_other_version_is_refused() {
    let master2 = FMU2.master();
    let c2 = master2.instantiate();
    FMU2.initialize(c2);
    let state2 = FMU2.save(c2);
    let master3 = FMU.master();
    let c3 = master3.instantiate();
    FMU.initialize(c3);
    assert_eq!(FMU.restore(c3, state2), fmi3Error);
    let c3 = master3.instantiate();
    FMU.initialize(c3);
    let state3 = FMU.save(c3);
    let c2 = master2.instantiate();
    FMU2.initialize(c2);
    assert_eq!(FMU2.set_state(c2, state3), fmi2Error);
}

#[test]
fn a_stop_time_before_the_start_is_refused() {
    let master = FMU.master();
    let c = master.instantiate();
    // SAFETY: a live instance.
    let status =
        unsafe { (FMU.f.enter_initialization_mode)(c, fmi3False, 0.0, 2.0, fmi3True, 1.0) };
    assert_eq!(status, fmi3Error);
    assert!(
        master
            .last_message()
            .contains("stopTime = 1 is before startTime = 2")
    );
    let c = master.instantiate();
    // SAFETY: a live instance.
    let status =
        unsafe { (FMU.f.enter_initialization_mode)(c, fmi3False, 0.0, 1.0, fmi3True, 1.0) };
    assert_eq!(status, fmi3OK, "stop = start is allowed");
    let master2 = FMU2.master();
    let c = master2.instantiate();
    // SAFETY: a live instance.
    let status = unsafe { (FMU2.f.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2True, f64::NAN) };
    assert_eq!(status, fmi2Error);
}

#[test]
fn a_value_outside_the_declared_bounds_never_reaches_the_unit() {
    let master = FMU.master();
    let c = master.instantiate();
    let count = FMU.vr("count");
    for bad in [1001, -1001, i32::MAX, i32::MIN] {
        assert_eq!(FMU.set_int32(c, count, bad), fmi3Error, "{bad}");
        let c2 = master.instantiate();
        assert_eq!(FMU.set_int32(c2, count, bad), fmi3Error);
        assert!(
            master
                .last_message()
                .contains("outside its declared range [-1000, 1000]"),
            "{}",
            master.last_message()
        );
    }
    let c = master.instantiate();
    assert_eq!(FMU.set_int32(c, count, 1000), fmi3OK);
    let master2 = FMU2.master();
    let c = master2.instantiate();
    assert_eq!(FMU2.set_integer(c, "count", i32::MAX), fmi2Error);
    assert!(master2.last_message().contains("count = 2147483647"));
    let c = master2.instantiate();
    assert_eq!(
        FMU2.set_real(c, &[FMU2.vr("offset_a")], &[1e300]),
        fmi2Error
    );
    assert!(
        master2
            .last_message()
            .contains("outside its declared range [-1000000, 1000000]")
    );
    // The bounds are in both descriptions.
    assert!(model_description_xml().contains(r#"min="-1000" max="1000""#));
    assert!(fmi3_model_description_xml().contains(r#"min="-1000" max="1000""#));
}
