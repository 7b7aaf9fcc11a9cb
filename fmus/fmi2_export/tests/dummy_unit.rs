//! The glue exercised through its C API with a small dummy unit: every state transition,
//! illegal call orders, out-of-range `fmuType` ints, a panicking model, warnings, discarded
//! steps and the unit's own log category, bad value references and arguments, FMU state
//! get/set and serialization round trips, and independent instances in parallel threads.
//! The snapshot format and its corruption sweeps are the core's, tested once in
//! `export_core/tests/snapshots.rs`.

use std::ffi::c_void;
use std::ptr::{null, null_mut};
use std::sync::{Arc, LazyLock};

use abi_harness::dummy::{Dummy, OFFSET_NAMES, SHIFTED_NAMES};
use abi_harness::{Fmu, fmu};
use fmi2_export::ffi::*;

fmi2_export::export_fmi2!(Dummy);

use fmi2_functions as fmi;

const VR_GAIN: u32 = 0;
const VR_COUNT: u32 = 1;
const VR_PANIC_AT: u32 = 2;
const VR_FAIL_AT: u32 = 3;
const VR_U: [u32; 2] = [5, 6];
const VR_Y: [u32; 2] = [7, 8];
const VR_TWICE: u32 = 9;
const VR_OFFSETS: [u32; 2] = [10, 11];
const VR_SHIFTED: [u32; 2] = [12, 13];

const VR_WARN_AT: u32 = 14;
const VR_MAX_STEP: u32 = 15;

static FMU: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi, model_description_xml()));

/// Run n steps of h with u = (1, 2) and return y after each.
fn run(c: fmi2Component, t0: f64, n: usize, h: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            assert_eq!(FMU.set_real(c, &VR_U, &[1.0, 2.0]), fmi2OK);
            assert_eq!(FMU.do_step(c, t0 + k as f64 * h, h), fmi2OK);
            let (status, y) = FMU.get_real(c, &VR_Y);
            assert_eq!(status, fmi2OK);
            [y[0], y[1]]
        })
        .collect()
}

#[test]
fn generated_description_is_legal() {
    let md = &model_info().description;
    assert_eq!(md.problems(), vec![]);
    let xml = model_description_xml();
    let back = fmi2_export::fmi2_schema::ModelDescription::from_xml(&xml).unwrap();
    assert_eq!(&back, md, "the XML reads back to the same description");
    assert!(
        md.guid.starts_with('{') && md.guid.len() == 38,
        "{}",
        md.guid
    );
    let gain = md.variable("gain").unwrap();
    assert_eq!(gain.value_reference, VR_GAIN);
    assert_eq!(
        gain.real.as_ref().unwrap().start,
        Some(2.0),
        "start comes from Default"
    );
    assert_eq!(md.variable("u[2]").unwrap().value_reference, VR_U[1]);
    assert!(
        md.variable("y[1]")
            .unwrap()
            .real
            .as_ref()
            .unwrap()
            .start
            .is_none()
    );
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    let outputs = &md.model_structure.outputs.as_ref().unwrap().unknowns;
    assert_eq!(
        outputs.iter().map(|u| u.index).collect::<Vec<_>>(),
        vec![8, 9, 13, 14]
    );
    let initial = &md
        .model_structure
        .initial_unknowns
        .as_ref()
        .unwrap()
        .unknowns;
    assert_eq!(
        initial.iter().map(|u| u.index).collect::<Vec<_>>(),
        vec![8, 9, 10, 13, 14]
    );
}

#[test]
fn indexed_parameters_reach_their_own_element() {
    let md = &model_info().description;
    for (row, name) in OFFSET_NAMES.iter().enumerate() {
        let var = md.variable(name).unwrap();
        assert_eq!(var.value_reference, VR_OFFSETS[row]);
        let start = var.real.as_ref().unwrap().start;
        assert_eq!(start, Some(Dummy::default().offsets[row]), "{name}");
    }
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_real(c, &[VR_OFFSETS[1]], &[7.0]), fmi2OK);
    FMU.initialize(c);
    assert_eq!(
        FMU.get_real(c, &VR_OFFSETS),
        (fmi2OK, vec![0.5, 7.0]),
        "row 1 wrote element 1 only"
    );
    // y = u at t = 0, so the shifted outputs show which element each getter read.
    assert_eq!(FMU.set_real(c, &VR_U, &[1.0, 2.0]), fmi2OK);
    assert_eq!(FMU.get_real(c, &VR_SHIFTED), (fmi2OK, vec![1.5, 9.0]));
    assert!(
        SHIFTED_NAMES
            .iter()
            .all(|n| model_info().description.variable(n).is_some())
    );
    FMU.free(c);
}

#[test]
fn platform_and_version() {
    // SAFETY: static strings.
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr(fmi::get_version()), c"2.0");
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi::get_types_platform()),
            c"default"
        );
    }
}

#[test]
fn full_life_cycle_computes_the_model() {
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_real(c, &[VR_GAIN], &[3.0]), fmi2OK);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi::setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi::enter_initialization_mode(c), fmi2OK);
    }
    assert_eq!(FMU.set_real(c, &VR_U, &[1.0, 2.0]), fmi2OK);
    // Outputs and calculated parameters are available during initialization.
    assert_eq!(
        FMU.get_real(c, &[VR_Y[0], VR_Y[1], VR_TWICE]),
        (fmi2OK, vec![1.0, 2.0, 6.0])
    );
    // SAFETY: a live instance.
    let status = unsafe { fmi::exit_initialization_mode(c) };
    assert_eq!(status, fmi2OK);
    let ys = run(c, 0.0, 10, 0.1);
    // s = u·t = (1, 2) after 1 s, y = 3·s + u.
    assert!(
        (ys[9][0] - 4.0).abs() < 1e-12 && (ys[9][1] - 8.0).abs() < 1e-12,
        "{:?}",
        ys[9]
    );
    let mut t = 0.0;
    // SAFETY: a live instance and a writable out-parameter.
    unsafe {
        assert_eq!(
            fmi::get_real_status(c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert!((t - 1.0).abs() < 1e-12);
        let mut terminated = fmi2True;
        assert_eq!(
            fmi::get_boolean_status(c, fmi2Terminated, &mut terminated),
            fmi2OK
        );
        assert_eq!(terminated, fmi2False);
        assert_eq!(fmi::terminate(c), fmi2OK);
    }
    // Results stay readable after termination.
    assert_eq!(FMU.get_real(c, &[VR_Y[0]]).0, fmi2OK);
    FMU.free(c);
}

#[test]
fn illegal_call_orders_are_refused_and_logged() {
    let master = FMU.master();
    let c = master.instantiate();
    // Stepping before initialization.
    assert_eq!(FMU.do_step(c, 0.0, 0.1), fmi2Error);
    let message = master.last_message();
    assert!(
        message.contains("fmi2DoStep: not allowed in state Instantiated"),
        "{message}"
    );
    // An error leaves the instance in the error state until reset.
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi::enter_initialization_mode(c), fmi2Error);
        assert!(
            master.last_message().contains("state Error"),
            "{}",
            master.last_message()
        );
        assert_eq!(fmi::reset(c), fmi2OK);
        // Exit without enter.
        assert_eq!(fmi::exit_initialization_mode(c), fmi2Error);
        assert!(
            master
                .last_message()
                .contains("fmi2ExitInitializationMode: not allowed in state Instantiated")
        );
        assert_eq!(fmi::reset(c), fmi2OK);
    }
    // Reading before initialization.
    assert_eq!(FMU.get_real(c, &[VR_Y[0]]).0, fmi2Error);
    // SAFETY: a live instance.
    unsafe { assert_eq!(fmi::reset(c), fmi2OK) };
    FMU.initialize(c);
    // A fixed parameter cannot change once initialized; an input can.
    assert_eq!(FMU.set_real(c, &[VR_GAIN], &[5.0]), fmi2Error);
    assert!(
        master.last_message().contains("gain"),
        "{}",
        master.last_message()
    );
    // SAFETY: a live instance.
    unsafe { assert_eq!(fmi::reset(c), fmi2OK) };
    FMU.initialize(c);
    assert_eq!(FMU.set_real(c, &[VR_U[0]], &[5.0]), fmi2OK);
    // Setting an output is never allowed; time must match.
    assert_eq!(FMU.set_real(c, &[VR_Y[0]], &[5.0]), fmi2Error);
    // SAFETY: a live instance.
    unsafe { assert_eq!(fmi::reset(c), fmi2OK) };
    FMU.initialize(c);
    assert_eq!(FMU.do_step(c, 0.5, 0.1), fmi2Error);
    assert!(
        master
            .last_message()
            .contains("does not match the instance time 0"),
        "{}",
        master.last_message()
    );
    // SAFETY: a live instance.
    unsafe { assert_eq!(fmi::reset(c), fmi2OK) };
    FMU.initialize(c);
    assert_eq!(FMU.do_step(c, 0.0, -0.1), fmi2Error);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi::reset(c), fmi2OK);
        // Terminated instances do not step.
        FMU.initialize(c);
        assert_eq!(fmi::terminate(c), fmi2OK);
        assert_eq!(FMU.do_step(c, 0.0, 0.1), fmi2Error);
    }
    FMU.free(c);
}

#[test]
fn unsupported_functions_return_error_and_say_why() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    // SAFETY: a live instance; unsupported calls do not touch their array arguments.
    unsafe {
        assert_eq!(
            fmi::get_directional_derivative(c, null(), 0, null(), 0, null(), null_mut()),
            fmi2Error
        );
        assert!(
            master
                .last_message()
                .contains("providesDirectionalDerivative")
        );
        fmi::reset(c);
        FMU.initialize(c);
        assert_eq!(
            fmi::set_real_input_derivatives(c, null(), 0, null(), null()),
            fmi2Error
        );
        assert!(master.last_message().contains("canInterpolateInputs"));
        fmi::reset(c);
        FMU.initialize(c);
        assert_eq!(
            fmi::get_real_output_derivatives(c, null(), 0, null(), null_mut()),
            fmi2Error
        );
        assert!(master.last_message().contains("maxOutputDerivativeOrder"));
        fmi::reset(c);
        FMU.initialize(c);
        assert_eq!(fmi::cancel_step(c), fmi2Error);
        assert!(master.last_message().contains("asynchronously"));
        fmi::reset(c);
        FMU.initialize(c);
        let mut status = fmi2OK;
        assert_eq!(fmi::get_status(c, fmi2DoStepStatus, &mut status), fmi2Error);
        fmi::reset(c);
        FMU.initialize(c);
        assert_eq!(
            fmi::get_integer_status(c, fmi2DoStepStatus, null_mut()),
            fmi2Error
        );
        fmi::reset(c);
        FMU.initialize(c);
        assert_eq!(
            fmi::get_string_status(c, fmi2PendingStatus, null_mut()),
            fmi2Error
        );
    }
    FMU.free(c);
}

#[test]
fn wrong_guid_or_type_is_refused_with_a_message() {
    let master = FMU.master();
    assert!(
        master
            .instantiate_with("{00000000-0000-0000-0000-000000000000}", fmi2CoSimulation)
            .is_null()
    );
    assert!(
        master.last_message().contains("does not match this binary"),
        "{}",
        master.last_message()
    );
    assert!(
        master
            .instantiate_with(model_info().guid(), fmi2ModelExchange)
            .is_null()
    );
    assert!(
        master.last_message().contains("only fmi2CoSimulation"),
        "{}",
        master.last_message()
    );
    // SAFETY: null arguments are checked, not dereferenced.
    unsafe {
        let callbacks = master.callbacks();
        assert!(
            fmi::instantiate(null(), fmi2CoSimulation, null(), null(), &callbacks, 0, 0).is_null()
        );
        assert!(
            fmi::instantiate(
                c"x".as_ptr(),
                fmi2CoSimulation,
                null(),
                null(),
                null(),
                0,
                0
            )
            .is_null()
        );
    }
}

#[test]
fn a_panicking_model_is_fatal_and_poisons_the_instance() {
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_real(c, &[VR_PANIC_AT], &[0.2]), fmi2OK);
    FMU.initialize(c);
    assert_eq!(FMU.do_step(c, 0.0, 0.1), fmi2OK);
    assert_eq!(FMU.do_step(c, 0.1, 0.1), fmi2OK);
    assert_eq!(FMU.do_step(c, 0.2, 0.1), fmi2Fatal);
    let message = master.last_message();
    assert!(
        message.contains("panicked (dummy panics at t = 0.2)"),
        "{message}"
    );
    assert_eq!(master.book.records().last().unwrap().status, fmi2Fatal);
    // Poisoned: every call but fmi2FreeInstance is refused, reset included.
    assert_eq!(FMU.get_real(c, &[VR_Y[0]]).0, fmi2Error);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi::reset(c) }, fmi2Error);
    assert!(master.last_message().contains("unusable"));
    FMU.free(c);
}

#[test]
fn model_errors_are_reported_with_the_reason() {
    let master = FMU.master();
    let c = master.instantiate();
    let vr = [VR_COUNT];
    // SAFETY: arrays of matching length; a live instance.
    unsafe {
        assert_eq!(fmi::set_integer(c, vr.as_ptr(), 1, [-3].as_ptr()), fmi2OK);
        fmi::setup_experiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi::enter_initialization_mode(c);
        assert_eq!(fmi::exit_initialization_mode(c), fmi2Error);
    }
    assert!(
        master.last_message().contains("count = -3 must be >= 0"),
        "{}",
        master.last_message()
    );
    // SAFETY: a live instance.
    unsafe { fmi::reset(c) };
    assert_eq!(FMU.set_real(c, &[VR_FAIL_AT], &[0.0]), fmi2OK);
    FMU.initialize(c);
    assert_eq!(FMU.do_step(c, 0.0, 0.1), fmi2Error);
    assert!(
        master
            .last_message()
            .contains("at t = 0: dummy fails on request"),
        "{}",
        master.last_message()
    );
    FMU.free(c);
}

#[test]
fn bad_references_values_and_pointers_are_errors_not_crashes() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    assert_eq!(FMU.get_real(c, &[99]).0, fmi2Error);
    assert!(
        master
            .last_message()
            .contains("unknown value reference 99 (the FMU has 16)"),
        "{}",
        master.last_message()
    );
    // SAFETY: a live instance; arrays of matching length or null.
    unsafe {
        fmi::reset(c);
        FMU.initialize(c);
        let mut i = 0;
        assert_eq!(
            fmi::get_integer(c, [VR_GAIN].as_ptr(), 1, &mut i),
            fmi2Error
        );
        assert!(
            master
                .last_message()
                .contains("value reference 0 is gain (Real), not Integer")
        );
        fmi::reset(c);
        FMU.initialize(c);
        assert_eq!(fmi::get_real(c, null(), 2, null_mut()), fmi2Error);
        assert!(master.last_message().contains("null pointer"));
        fmi::reset(c);
        FMU.initialize(c);
        // Zero-length requests with null arrays are fine.
        assert_eq!(fmi::get_real(c, null(), 0, null_mut()), fmi2OK);
        // Strings: none exist.
        let mut s: fmi2String = null();
        assert_eq!(fmi::get_string(c, [0].as_ptr(), 1, &mut s), fmi2Error);
        // A null component cannot even be logged about, but must not crash.
        assert_eq!(fmi::do_step(null_mut(), 0.0, 0.1, 0), fmi2Error);
        assert_eq!(fmi::get_real(null_mut(), null(), 0, null_mut()), fmi2Error);
        fmi::free_instance(null_mut());
        fmi::reset(c);
        FMU.initialize(c);
    }
    // A refused set changes nothing, not even the values before the bad one.
    assert_eq!(FMU.set_real(c, &VR_U, &[4.0, f64::NAN]), fmi2Error);
    assert!(
        master
            .last_message()
            .contains("u[2] = NaN: not a finite number"),
        "{}",
        master.last_message()
    );
    // SAFETY: a live instance.
    unsafe { fmi::reset(c) };
    FMU.initialize(c);
    assert_eq!(FMU.get_real(c, &VR_U).1, vec![0.0, 0.0]);
    FMU.free(c);
}

#[test]
fn reset_restores_defaults() {
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_real(c, &[VR_GAIN], &[7.0]), fmi2OK);
    FMU.initialize(c);
    run(c, 0.0, 3, 0.1);
    // SAFETY: a live instance.
    unsafe { assert_eq!(fmi::reset(c), fmi2OK) };
    FMU.initialize(c);
    assert_eq!(
        FMU.get_real(c, &[VR_GAIN, VR_Y[0], VR_TWICE]).1,
        vec![2.0, 0.0, 4.0]
    );
    FMU.free(c);
}

#[test]
fn debug_logging_categories() {
    let master = FMU.master();
    let c = master.instantiate();
    // SAFETY: arrays of matching length; a live instance.
    unsafe {
        let cats = [c"logEvents".as_ptr()];
        assert_eq!(fmi::set_debug_logging(c, 1, 1, cats.as_ptr()), fmi2OK);
        FMU.initialize(c);
        assert_eq!(master.last_message(), "initialization done");
        fmi::reset(c);
        let cats = [c"logNothing".as_ptr()];
        assert_eq!(fmi::set_debug_logging(c, 1, 1, cats.as_ptr()), fmi2Error);
        assert!(
            master
                .last_message()
                .contains("unknown log category \"logNothing\"")
        );
    }
    FMU.free(c);
}

#[test]
fn fmu_state_rolls_back_a_step() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    run(c, 0.0, 3, 0.1);
    let mut saved: fmi2FMUstate = null_mut();
    // SAFETY: a live instance and a state slot initialised to null.
    unsafe { assert_eq!(fmi::get_fmu_state(c, &mut saved), fmi2OK) };
    let first = run(c, 0.3, 4, 0.1);
    // SAFETY: `saved` was made by this unit.
    unsafe { assert_eq!(fmi::set_fmu_state(c, saved), fmi2OK) };
    let again = run(c, 0.3, 4, 0.1);
    assert_eq!(
        first, again,
        "replaying from the saved state is bit-identical"
    );
    // Overwrite in place, then free.
    // SAFETY: as above.
    unsafe {
        assert_eq!(fmi::get_fmu_state(c, &mut saved), fmi2OK);
        assert_eq!(fmi::free_fmu_state(c, &mut saved), fmi2OK);
        assert!(saved.is_null());
        assert_eq!(fmi::set_fmu_state(c, null_mut()), fmi2Error);
    }
    FMU.free(c);
}

#[test]
fn serialized_state_moves_to_another_instance() {
    let master = FMU.master();
    let a = master.instantiate();
    FMU.initialize(a);
    run(a, 0.0, 3, 0.1);
    let mut saved = FMU.save(a);
    let bytes = FMU.serialize(a, saved);
    FMU.free_state(a, &mut saved);
    let expected = run(a, 0.3, 4, 0.1);
    FMU.free(a);

    let b = master.instantiate();
    let mut restored: fmi2FMUstate = null_mut();
    assert_eq!(FMU.deserialize(b, &bytes, &mut restored), fmi2OK);
    assert_eq!(FMU.set_state(b, restored), fmi2OK);
    FMU.free_state(b, &mut restored);
    assert_eq!(
        run(b, 0.3, 4, 0.1),
        expected,
        "a fresh instance continues identically"
    );

    // Corrupt bytes are refused with a message.
    let mut broken = bytes.clone();
    broken.truncate(bytes.len() / 2);
    assert_eq!(FMU.deserialize(b, &broken, &mut restored), fmi2Error);
    assert!(
        master.last_message().contains("are not a state of dummy"),
        "{}",
        master.last_message()
    );
    assert!(restored.is_null());
    FMU.free(b);
}

#[test]
fn parallel_instances_are_independent() {
    let alone = {
        let master = FMU.master();
        let c = master.instantiate();
        FMU.initialize(c);
        let ys = run(c, 0.0, 200, 0.01);
        FMU.free(c);
        ys
    };
    let master = Arc::new(FMU.master());
    let handles: Vec<_> = (0..4)
        .map(|k| {
            let master = Arc::clone(&master);
            std::thread::spawn(move || {
                let c = SendPtr(master.instantiate());
                // Different parameters in the other instances must not leak into instance 0.
                if k > 0 {
                    assert_eq!(FMU.set_real(c.0, &[VR_GAIN], &[k as f64 * 10.0]), fmi2OK);
                }
                FMU.initialize(c.0);
                let ys = run(c.0, 0.0, 200, 0.01);
                FMU.free(c.0);
                (k, ys)
            })
        })
        .collect();
    for handle in handles {
        let (k, ys) = handle.join().unwrap();
        if k == 0 {
            assert_eq!(ys, alone);
        } else {
            assert_ne!(ys, alone);
        }
    }
}

struct SendPtr(*mut c_void);
// SAFETY: each instance is used by exactly one thread.
unsafe impl Send for SendPtr {}

/// `fmuType` arrives as a C `int`: every value but `fmi2CoSimulation` (1) is refused with a
/// message, including values no `fmi2Type` enumerator has.
#[test]
fn out_of_range_fmu_types_are_refused_through_the_c_abi() {
    let master = FMU.master();
    let guid = &FMU.description.guid;
    for fmu_type in [fmi2ModelExchange, 2, 7, -3, i32::MIN] {
        assert!(
            master.instantiate_with(guid, fmu_type).is_null(),
            "fmuType = {fmu_type} was accepted"
        );
        let message = master.last_message();
        assert!(
            message.contains(&format!("got fmuType = {fmu_type}")),
            "{message}"
        );
    }
    let c = master.instantiate_with(guid, fmi2CoSimulation);
    assert!(!c.is_null(), "{:?}", master.messages());
    FMU.free(c);
}

#[test]
fn the_description_declares_the_glue_and_unit_categories_it_emits() {
    assert_eq!(
        abi_harness::log_category_names(&FMU.description),
        [
            "logEvents",
            "logStatusError",
            "logStatusFatal",
            "logStatusDiscard",
            "logDummy"
        ]
    );
}

#[test]
fn a_unit_warning_returns_fmi2_warning_and_logs_in_its_category() {
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_real(c, &[VR_WARN_AT], &[0.2]), fmi2OK);
    assert_eq!(FMU.set_debug_logging(c, true, &[c"logDummy"]), fmi2OK);
    FMU.initialize(c);
    let initialized = master.book.records().last().unwrap().clone();
    assert_eq!(
        (initialized.category.as_str(), initialized.message.as_str()),
        ("logDummy", "gain = 2")
    );
    assert_eq!(FMU.do_step(c, 0.0, 0.1), fmi2OK);
    assert_eq!(FMU.do_step(c, 0.1, 0.1), fmi2OK);
    assert_eq!(FMU.do_step(c, 0.2, 0.1), fmi2Warning);
    let warning = master.book.records().last().unwrap().clone();
    assert_eq!(warning.status, fmi2Warning);
    assert_eq!(warning.category, "logDummy");
    assert_eq!(warning.message, "warn_at = 0.2 reached");
    // The warning is a status, not a failure: the step was taken.
    assert_eq!(FMU.do_step(c, 0.3, 0.1), fmi2Warning);
    // With the category off the call still warns, silently.
    let logged = master.book.records().len();
    assert_eq!(FMU.set_debug_logging(c, false, &[c"logDummy"]), fmi2OK);
    assert_eq!(FMU.do_step(c, 0.4, 0.1), fmi2Warning);
    assert_eq!(master.book.records().len(), logged);
    FMU.free(c);
}

#[test]
fn a_discarded_step_keeps_the_time_and_a_smaller_retry_continues_exactly() {
    let reference = {
        let master = FMU.master();
        let c = master.instantiate();
        FMU.initialize(c);
        let ys = run(c, 0.0, 4, 0.05);
        FMU.free(c);
        ys
    };
    let master = FMU.master();
    let c = master.instantiate_raw(c"dummy1", fmi2CoSimulation, &FMU.description.guid, true);
    assert!(!c.is_null());
    assert_eq!(FMU.set_real(c, &[VR_MAX_STEP], &[0.05]), fmi2OK);
    FMU.initialize(c);
    assert_eq!(FMU.set_real(c, &VR_U, &[1.0, 2.0]), fmi2OK);
    assert_eq!(FMU.do_step(c, 0.0, 0.1), fmi2Discard);
    let record = master.book.records().last().unwrap().clone();
    assert_eq!(record.status, fmi2Discard);
    assert_eq!(record.category, "logStatusDiscard");
    assert!(
        record.message.contains("step 0.1 > max_step = 0.05"),
        "{}",
        record.message
    );
    let mut t = f64::NAN;
    // SAFETY: a live instance and a writable value.
    let status = unsafe { fmi::get_real_status(c, fmi2LastSuccessfulTime, &mut t) };
    assert_eq!((status, t), (fmi2OK, 0.0));
    // The retry from the same time with the smaller step matches a run that never discarded.
    assert_eq!(run(c, 0.0, 4, 0.05), reference);
    FMU.free(c);
}

#[test]
fn a_non_finite_output_is_an_error_naming_the_output() {
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_real(c, &[VR_GAIN], &[1e308]), fmi2OK);
    FMU.initialize(c);
    assert_eq!(FMU.set_real(c, &VR_U, &[10.0, 0.0]), fmi2OK);
    assert_eq!(FMU.do_step(c, 0.0, 1.0), fmi2OK);
    // y[1] = 1e308 · 10 + 10 overflows: reading it is refused, not handed on as inf.
    let (status, _) = FMU.get_real(c, &VR_Y);
    assert_eq!(status, fmi2Error);
    let message = master.last_message();
    assert!(
        message.contains("dummy: output y[1] = inf at t = 1 is not a finite number"),
        "{message}"
    );
    FMU.free(c);
}

#[test]
fn impossible_array_lengths_are_refused() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    let (vr, mut value) = ([VR_Y[0]], [0.0]);
    // SAFETY: a live instance; the lengths are lies the glue must refuse before any access.
    unsafe {
        assert_eq!(
            fmi::get_real(c, vr.as_ptr(), 1 << 62, value.as_mut_ptr()),
            fmi2Error
        );
        assert!(
            master
                .last_message()
                .contains("claims 4611686018427387904 values"),
            "{}",
            master.last_message()
        );
        fmi::reset(c);
        FMU.initialize(c);
        assert_eq!(
            fmi::set_real(c, vr.as_ptr(), usize::MAX, value.as_ptr()),
            fmi2Error
        );
        fmi::reset(c);
        FMU.initialize(c);
        let mut state = null_mut();
        assert_eq!(
            fmi::deserialize_fmu_state(c, [0 as fmi2Byte].as_ptr(), 1 << 40, &mut state),
            fmi2Error
        );
        assert!(state.is_null());
    }
    FMU.free(c);
}

#[test]
fn freed_and_foreign_handles_are_errors_not_crashes() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    FMU.free(c);
    // A second free and calls after the free are refused without touching memory.
    FMU.free(c);
    assert_eq!(FMU.do_step(c, 0.0, 0.1), fmi2Error);
    assert_eq!(FMU.get_real(c, &VR_Y).0, fmi2Error);
    assert_eq!(FMU.reset(c), fmi2Error);
    // A handle this library never made, and a pointer to something else.
    let mut not_an_instance = [0u64; 16];
    for foreign in [
        std::ptr::without_provenance_mut::<c_void>(0xdead_beef),
        not_an_instance.as_mut_ptr().cast::<c_void>(),
    ] {
        assert_eq!(FMU.do_step(foreign, 0.0, 0.1), fmi2Error);
        FMU.free(foreign);
    }
    assert_eq!(not_an_instance, [0; 16], "nothing was written through it");
    // A new instance never gets a freed handle back.
    let d = master.instantiate();
    assert_ne!(c, d);
    FMU.initialize(d);
    FMU.free(d);
}
