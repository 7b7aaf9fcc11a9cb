//! The FMI 2.0 layer over the export core, through its C functions with the exporters' dummy
//! unit: what this layer adds to the core (whose behaviour is tested once, in
//! `export_core/tests/core`): the modelDescription.xml, the C arguments of every call family
//! reaching the core (Real/Integer/Boolean get/set, `fmi2Boolean`, setup with its stop
//! time, the FMU-state functions, debug logging by name), the `fmi2Get*Status` functions,
//! FMI 2.0's refusals at instantiation (`fmuType` read as a C `int`, null arguments) and
//! its unsupported functions, each with its reason.

use std::ptr::{null, null_mut};
use std::sync::LazyLock;

use abi_harness::dummy::{Dummy, OFFSET_NAMES, SHIFTED_NAMES};
use abi_harness::{Fmu, fmu};
use fmi2_export::ffi::*;

fmi2_export::export_fmi2!(Dummy);

use fmi2_functions as fmi;

const VR_GAIN: u32 = 0;
const VR_U: [u32; 2] = [5, 6];
const VR_Y: [u32; 2] = [7, 8];
const VR_TWICE: u32 = 9;

static FMU: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi, model_description_xml()));

#[test]
fn the_description_is_legal_and_reads_back() {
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
    let start = gain.real.as_ref().unwrap().start;
    assert_eq!(start, Some(2.0), "start comes from Default");
    assert_eq!(md.variable("u[2]").unwrap().value_reference, VR_U[1]);
    let y1 = md.variable("y[1]").unwrap();
    assert!(y1.real.as_ref().unwrap().start.is_none());
    // Rows of a table: their own names, value references and start elements.
    for (row, name) in OFFSET_NAMES.iter().enumerate() {
        let var = md.variable(name).unwrap();
        assert_eq!(var.value_reference, 10 + row as u32);
        let start = var.real.as_ref().unwrap().start;
        assert_eq!(start, Some(Dummy::default().offsets[row]), "{name}");
    }
    assert!(SHIFTED_NAMES.iter().all(|n| md.variable(n).is_some()));
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    let outputs = &md.model_structure.outputs.as_ref().unwrap().unknowns;
    let indices: Vec<_> = outputs.iter().map(|u| u.index).collect();
    assert_eq!(indices, [8, 9, 13, 14]);
    let initial = &md.model_structure.initial_unknowns.as_ref();
    let indices: Vec<_> = initial.unwrap().unknowns.iter().map(|u| u.index).collect();
    assert_eq!(indices, [8, 9, 10, 13, 14]);
    // The glue's categories, then the unit's; the declared bounds.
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
    assert!(xml.contains(r#"min="-1000" max="1000""#), "{xml}");
}

#[test]
fn platform_and_version() {
    // SAFETY: static strings.
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr(fmi::get_version()), c"2.0");
        let platform = std::ffi::CStr::from_ptr(fmi::get_types_platform());
        assert_eq!(platform, c"default");
    }
}

#[test]
fn every_call_family_reaches_the_core() {
    let (master, c) = FMU.instance();
    FMU.set(c, &[VR_GAIN], &[3.0]);
    assert_eq!(FMU.set_integer(c, "count", 4), fmi2OK);
    assert_eq!(FMU.set_boolean(c, "enabled", true), fmi2OK);
    assert_eq!(FMU.set_debug_logging(c, true, &[c"logEvents"]), fmi2OK);
    // SAFETY: a live instance; a stop time not before the start.
    unsafe {
        assert_eq!(fmi::setup_experiment(c, 0, 0.0, 0.0, 1, 1.0), fmi2OK);
        assert_eq!(fmi::enter_initialization_mode(c), fmi2OK);
    }
    FMU.set(c, &VR_U, &[1.0, 2.0]);
    assert_eq!(FMU.real(c, &[VR_Y[0], VR_Y[1], VR_TWICE]), [1.0, 2.0, 6.0]);
    assert_eq!(FMU.exit_initialization(c), fmi2OK);
    assert_eq!(master.last_message(), "initialization done");
    assert_eq!(FMU.integer(c, "count"), 4);
    let mut enabled = fmi2False;
    // SAFETY: one value reference, one slot.
    let status = unsafe { fmi::get_boolean(c, &FMU.vr("enabled"), 1, &mut enabled) };
    assert_eq!((status, enabled), (fmi2OK, fmi2True));
    let run = |t0: f64| -> Vec<f64> {
        (0..5)
            .flat_map(|k| {
                FMU.set(c, &VR_U, &[1.0, 2.0]);
                FMU.step(c, t0 + k as f64 * 0.1, 0.1);
                FMU.real(c, &VR_Y)
            })
            .collect()
    };
    run(0.0);
    // A state saved, serialized, deserialized and restored replays the same steps.
    let mut saved = FMU.save(c);
    let bytes = FMU.serialize(c, saved);
    FMU.free_state(c, &mut saved);
    let ahead = run(0.5);
    FMU.restore_bytes(c, &bytes);
    assert_eq!(run(0.5), ahead);
    // s = u·t = (1, 2) after 1 s, y = 3·s + u.
    assert!((ahead[9] - 8.0).abs() < 1e-12, "{ahead:?}");
    let mut t = 0.0;
    let mut terminated = fmi2True;
    // SAFETY: a live instance and writable out-parameters.
    unsafe {
        let status = fmi::get_real_status(c, fmi2LastSuccessfulTime, &mut t);
        assert_eq!(status, fmi2OK);
        assert!((t - 1.0).abs() < 1e-12, "{t}");
        let status = fmi::get_boolean_status(c, fmi2Terminated, &mut terminated);
        assert_eq!((status, terminated), (fmi2OK, fmi2False));
        assert_eq!(fmi::terminate(c), fmi2OK);
    }
    FMU.free(c);
    // The stop time arrives as a flag and a number: a defined NaN is refused.
    let c = master.instantiate();
    // SAFETY: a live instance.
    let status = unsafe { fmi::setup_experiment(c, 0, 0.0, 0.0, fmi2True, f64::NAN) };
    assert_eq!(status, fmi2Error);
    FMU.free(c);
}

#[test]
fn unsupported_functions_return_error_and_say_why() {
    let (master, c) = FMU.instance();
    FMU.initialize(c);
    let again = || {
        assert_eq!(FMU.reset(c), fmi2OK);
        FMU.initialize(c);
    };
    // SAFETY: a live instance; unsupported calls do not touch their array arguments.
    unsafe {
        let status = fmi::get_directional_derivative(c, null(), 0, null(), 0, null(), null_mut());
        assert_eq!(status, fmi2Error);
        let message = master.last_message();
        assert!(
            message.contains("providesDirectionalDerivative"),
            "{message}"
        );
        again();
        let status = fmi::set_real_input_derivatives(c, null(), 0, null(), null());
        assert_eq!(status, fmi2Error);
        assert!(master.last_message().contains("canInterpolateInputs"));
        again();
        let status = fmi::get_real_output_derivatives(c, null(), 0, null(), null_mut());
        assert_eq!(status, fmi2Error);
        assert!(master.last_message().contains("maxOutputDerivativeOrder"));
        again();
        assert_eq!(fmi::cancel_step(c), fmi2Error);
        assert!(master.last_message().contains("asynchronously"));
        again();
        let mut status = fmi2OK;
        assert_eq!(fmi::get_status(c, fmi2DoStepStatus, &mut status), fmi2Error);
        again();
        let status = fmi::get_integer_status(c, fmi2DoStepStatus, null_mut());
        assert_eq!(status, fmi2Error);
        again();
        let status = fmi::get_string_status(c, fmi2PendingStatus, null_mut());
        assert_eq!(status, fmi2Error);
        again();
        // Strings: none exist.
        let mut s: fmi2String = null();
        assert_eq!(fmi::get_string(c, [0].as_ptr(), 1, &mut s), fmi2Error);
    }
    FMU.free(c);
}

/// `fmuType` arrives as a C `int`: every value but `fmi2CoSimulation` (1) is refused with a
/// message, including values no `fmi2Type` enumerator has; so are a wrong GUID and null
/// arguments.
#[test]
fn instantiation_refuses_other_types_guids_and_null_arguments() {
    let master = FMU.master();
    let guid = &FMU.description.guid;
    for fmu_type in [fmi2ModelExchange, 2, 7, -3, i32::MIN] {
        let c = master.instantiate_with(guid, fmu_type);
        assert!(c.is_null(), "fmuType = {fmu_type} was accepted");
        let message = master.last_message();
        assert!(
            message.contains(&format!(
                "supports only fmi2CoSimulation (1), got fmuType = {fmu_type}"
            )),
            "{message}"
        );
    }
    let wrong = "{00000000-0000-0000-0000-000000000000}";
    assert!(master.instantiate_with(wrong, fmi2CoSimulation).is_null());
    assert!(master.last_message().contains("GUID {00000000"));
    // SAFETY: null arguments are checked, not dereferenced.
    unsafe {
        let callbacks = master.callbacks();
        let c = fmi::instantiate(null(), fmi2CoSimulation, null(), null(), &callbacks, 0, 0);
        assert!(c.is_null());
        assert!(
            master
                .last_message()
                .contains("instanceName is a null pointer")
        );
        let name = c"x".as_ptr();
        let c = fmi::instantiate(name, fmi2CoSimulation, null(), null(), null(), 0, 0);
        assert!(c.is_null());
    }
    let c = master.instantiate_with(guid, fmi2CoSimulation);
    assert!(!c.is_null(), "{:?}", master.messages());
    FMU.free(c);
}
