//! The FMI 3.0 layer over the export core, through its C functions with the exporters' dummy
//! unit: what this layer adds to the core (whose behaviour is tested once, in
//! `export_core/tests/core`): the FMI 3.0 modelDescription.xml beside the FMI 2.0 one (same
//! names, references, units and starts, then `time`), the C arguments of every call family
//! reaching the core (`fmi3Boolean` as a byte, `nValues`, the start and stop time of
//! `fmi3EnterInitializationMode`, the FMU-state functions, debug logging by name), the
//! out-values of `fmi3DoStep`, and FMI 3.0's refusals: other interfaces, event mode, and
//! its unsupported functions with their reasons. The same dummy is exported as FMI 2.0 in
//! this binary too (the `fmi2*` and `fmi3*` names do not clash), so the two builds are
//! compared variable by variable and step by step. Seeded random call sequences through the
//! same functions are `api_fuzz`.

use std::ptr::null_mut;
use std::sync::LazyLock;

use abi_harness::dummy::Dummy;
use abi_harness::fmi3::Fmu3;
use abi_harness::{Fmu, fmu, fmu3};
use fmi2_export::fmi2_schema::{DataType, StartValue};
use fmi3_export::ffi::*;
use fmi3_export::fmi3_schema::{Causality, LogCategories, StructureEntry, Variable};

mod api_fuzz;

fmi3_export::export_fmi3!(Dummy);
fmi2_export::export_fmi2!(Dummy);

use fmi2_functions as fmi2;
use fmi3_functions as fmi;

const VR_GAIN: u32 = 0;
const VR_COUNT: u32 = 1;
const VR_ENABLED: u32 = 4;
const VR_U: [u32; 2] = [5, 6];
const VR_Y: [u32; 2] = [7, 8];
const VR_TWICE: u32 = 9;
const VR_TIME: u32 = 16;

static FMU: LazyLock<Fmu3> = LazyLock::new(|| fmu3!(fmi, fmi3_model_description_xml()));
static FMU2: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi2, model_description_xml()));

/// Run n steps of h from t0 with u = (1, 2) and return y after each.
fn run(c: fmi3Instance, t0: f64, n: usize, h: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            assert_eq!(FMU.set_float64(c, &VR_U, &[1.0, 2.0]), fmi3OK);
            FMU.step(c, t0 + k as f64 * h, h);
            let y = FMU.float64(c, &VR_Y);
            [y[0], y[1]]
        })
        .collect()
}

/// The FMI 3.0 type name and start of an FMI 2.0 variable.
fn fmi3_type_and_start(v2: &fmi2_export::fmi2_schema::ScalarVariable) -> (&str, Option<String>) {
    match v2.start() {
        Some(StartValue::Real(x)) => ("Float64", Some(x.to_string())),
        Some(StartValue::Integer(i)) => ("Int32", Some(i.to_string())),
        Some(StartValue::Boolean(b)) => ("Boolean", Some(b.to_string())),
        Some(StartValue::String(s)) => ("String", Some(s)),
        None => match v2.data_type() {
            Some(DataType::Real) => ("Float64", None),
            Some(DataType::Integer) => ("Int32", None),
            Some(DataType::Boolean) => ("Boolean", None),
            other => panic!("{other:?}"),
        },
    }
}

#[test]
fn the_description_is_fmi3_with_the_fmi2_names_references_units_and_starts() {
    let md = &FMU.description;
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.instantiation_token, fmi3_model_info().fingerprint());
    assert_ne!(md.instantiation_token, FMU2.description.guid);
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.has_event_mode, Some(false));
    assert_eq!(cs.might_return_early_from_do_step, Some(false));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    // The FMI 2.0 rows, then the independent variable FMI 3.0 requires.
    let (time, rows) = md.variables().split_last().unwrap();
    assert_eq!(rows.len(), FMU2.description.variables().len());
    let time = time.attributes();
    assert_eq!(
        (time.name.as_str(), time.value_reference),
        ("time", VR_TIME)
    );
    assert_eq!(time.causality, Some(Causality::Independent));
    assert_eq!(time.start, None);
    for (v3, v2) in rows.iter().zip(FMU2.description.variables()) {
        let a = v3.attributes();
        assert_eq!(a.name, v2.name);
        assert_eq!(a.value_reference, v2.value_reference);
        assert_eq!(a.unit.as_deref(), v2.unit());
        let (expected_type, start) = fmi3_type_and_start(v2);
        assert_eq!(v3.type_name(), expected_type, "{}", a.name);
        assert_eq!(a.start, start, "start of {}", a.name);
    }
    let outputs: Vec<u32> = md
        .model_structure
        .entries
        .iter()
        .filter_map(|e| match e {
            StructureEntry::Output(u) => Some(u.value_reference),
            _ => None,
        })
        .collect();
    let declared: Vec<u32> = md
        .variables()
        .iter()
        .map(Variable::attributes)
        .filter(|a| a.causality == Some(Causality::Output))
        .map(|a| a.value_reference)
        .collect();
    assert_eq!(outputs, declared);
    let twice_is_initial_unknown =
        md.model_structure.entries.iter().any(
            |e| matches!(e, StructureEntry::InitialUnknown(u) if u.value_reference == VR_TWICE),
        );
    assert!(twice_is_initial_unknown);
    // The XML reads back to the same description, with the glue's and the unit's
    // categories and the declared bounds.
    let xml = fmi3_model_description_xml();
    let back = fmi3_export::fmi3_schema::ModelDescription::from_xml(&xml).unwrap();
    assert_eq!(&back, md);
    assert!(
        xml.contains("<Float64 name=\"gain\" valueReference=\"0\""),
        "{xml}"
    );
    assert!(xml.contains(r#"min="-1000" max="1000""#), "{xml}");
    let names: Vec<&str> = LogCategories::names(&md.log_categories).collect();
    let fmi2_names = abi_harness::log_category_names(&FMU2.description);
    assert_eq!(names, fmi2_names);
}

#[test]
fn every_call_family_reaches_the_core_and_matches_the_fmi2_build() {
    // SAFETY: returns a static string.
    let version = unsafe { std::ffi::CStr::from_ptr(fmi::get_version()) };
    assert_eq!(version, c"3.0");

    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_float64(c, &[VR_GAIN], &[3.0]), fmi3OK);
    assert_eq!(FMU.set_int32(c, VR_COUNT, 4), fmi3OK);
    assert_eq!(FMU.set_boolean(c, VR_ENABLED, true), fmi3OK);
    assert_eq!(FMU.set_debug_logging(c, true, &[c"logEvents"]), fmi3OK);
    FMU.initialize(c);
    assert_eq!(master.last_message(), "initialization done");
    assert_eq!(FMU.get_int32(c, VR_COUNT), (fmi3OK, 4));
    assert_eq!(FMU.get_boolean(c, VR_ENABLED), (fmi3OK, true));
    assert_eq!(FMU.float64(c, &[VR_TWICE]), vec![6.0]);
    // nValues is checked against the value references.
    // SAFETY: two value references, one value: refused before the values are read.
    let status = unsafe { (FMU.f.set_float64)(c, VR_U.as_ptr(), 2, [1.0].as_ptr(), 1) };
    assert_eq!(status, fmi3Error);
    master.said("nValues = 1 for 2 value references");
    assert_eq!(FMU.call(FMU.f.reset, c), fmi3OK);
    assert_eq!(FMU.set_float64(c, &[VR_GAIN], &[3.0]), fmi3OK);
    FMU.initialize(c);
    let ys3 = run(c, 0.0, 3, 0.1);
    // A state saved, serialized, deserialized and restored replays the same steps.
    let mut saved = FMU.save(c);
    let bytes = FMU.serialize(c, saved);
    FMU.free_state(c, &mut saved);
    let ahead = run(c, 0.3, 2, 0.1);
    FMU.restore_bytes(c, &bytes);
    assert_eq!(run(c, 0.3, 2, 0.1), ahead);
    assert_eq!(FMU.call(FMU.f.terminate, c), fmi3OK);
    assert_eq!(FMU.float64(c, &VR_Y), ahead[1].to_vec());
    FMU.free(c);

    let master2 = FMU2.master();
    let c2 = master2.instantiate();
    FMU2.set(c2, &[VR_GAIN], &[3.0]);
    FMU2.initialize(c2);
    let ys2: Vec<[f64; 2]> = (0..5)
        .map(|k| {
            FMU2.set(c2, &VR_U, &[1.0, 2.0]);
            FMU2.step(c2, k as f64 * 0.1, 0.1);
            let y = FMU2.real(c2, &VR_Y);
            [y[0], y[1]]
        })
        .collect();
    FMU2.free(c2);
    assert_eq!([&ys3[..], &ahead[..]].concat(), ys2);
    // y = gain·∫u + u after 0.5 s: 3·0.5·1 + 1, 3·0.5·2 + 2 (to rounding of the sum).
    assert!((ys2[4][0] - 2.5).abs() < 1e-12 && (ys2[4][1] - 5.0).abs() < 1e-12);
}

#[test]
fn do_step_reports_no_event_no_early_return_and_the_reached_time() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    let result = FMU.do_step(c, 0.0, 0.25);
    assert_eq!(result.status, fmi3OK);
    assert!(!result.event_handling_needed && !result.terminate_simulation);
    assert!(!result.early_return);
    assert_eq!(result.last_successful_time, 0.25);
    assert_eq!(FMU.float64(c, &[VR_TIME]), vec![0.25]);
    FMU.free(c);
    // A discarded step reports the time it kept.
    let c = master.instantiate();
    assert_eq!(FMU.set_float64(c, &[FMU.vr("max_step")], &[0.05]), fmi3OK);
    FMU.initialize(c);
    let result = FMU.do_step(c, 0.0, 0.1);
    assert_eq!(
        (result.status, result.last_successful_time),
        (fmi3Discard, 0.0)
    );
    FMU.free(c);
}

#[test]
fn the_start_and_stop_time_of_initialization_are_checked() {
    let master = FMU.master();
    let c = master.instantiate();
    // SAFETY: a live instance.
    let status =
        unsafe { (FMU.f.enter_initialization_mode)(c, fmi3False, 0.0, 2.0, fmi3True, 1.0) };
    assert_eq!(status, fmi3Error);
    let message = master.last_message();
    assert!(
        message.contains("stopTime = 1 is before startTime = 2"),
        "{message}"
    );
    FMU.free(c);
    let c = master.instantiate();
    // SAFETY: a live instance; an undefined stop time is not read.
    let status =
        unsafe { (FMU.f.enter_initialization_mode)(c, fmi3False, 0.0, 1.0, fmi3False, 0.0) };
    assert_eq!(status, fmi3OK);
    assert_eq!(FMU.exit_initialization(c), fmi3OK);
    assert_eq!(
        FMU.do_step(c, 1.0, 0.1).status,
        fmi3OK,
        "the start time was taken"
    );
    FMU.free(c);
}

#[test]
fn other_interfaces_event_mode_and_wrong_tokens_are_refused_with_a_message() {
    let master = FMU.master();
    assert!(master.instantiate_model_exchange().is_null());
    master.said("supports only Co-Simulation");
    assert!(master.instantiate_with("{wrong}", false, false).is_null());
    let message = master.last_message();
    assert!(
        message.contains("instantiationToken {wrong} does not match"),
        "{message}"
    );
    let token = FMU.description.instantiation_token.clone();
    assert!(master.instantiate_with(&token, false, true).is_null());
    master.said("hasEventMode = false");
    // SAFETY: valid strings and no callback; the token is right but the interface is not.
    let se = unsafe {
        fmi::instantiate_scheduled_execution(
            c"se".as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            fmi3False,
            fmi3False,
            null_mut(),
            None,
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
}

#[test]
fn unsupported_functions_and_absent_types_return_error_and_say_why() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    assert_eq!(FMU.call(FMU.f.enter_event_mode, c), fmi3Error);
    master.said("not supported: hasEventMode = false");
    assert_eq!(FMU.call(FMU.f.reset, c), fmi3OK);
    // SAFETY: a live instance; the refused call reads none of its pointers.
    let status = unsafe { fmi::set_time(c, 1.0) };
    assert_eq!(status, fmi3Error);
    master.said("Model Exchange is not supported");
    assert_eq!(FMU.call(FMU.f.reset, c), fmi3OK);
    FMU.initialize(c);
    // No Int8 variables: an empty call succeeds, a value reference is refused by type.
    let mut slot = 0i8;
    // SAFETY: zero and one value references with matching slots.
    unsafe {
        assert_eq!((FMU.f.get_int8)(c, [].as_ptr(), 0, &mut slot, 0), fmi3OK);
        assert_eq!((FMU.f.get_int8)(c, &VR_GAIN, 1, &mut slot, 1), fmi3Error);
    }
    assert!(
        master.last_message().contains("gain (Float64), not Int8"),
        "{}",
        master.last_message()
    );
    FMU.free(c);
}
