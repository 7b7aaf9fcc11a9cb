//! The `truck_hs20` unit through its own C API, as a master sees it: the generated
//! description, refusal of bad parameters at exit-initialization, static equilibrium against
//! tables 2–5 of the dissertation, the settle-on-contact initialization, direct feedthrough of
//! the tire forces, and FMU state rollback and serialization.

use std::sync::LazyLock;

use abi_harness::{Fmu, fmu};
use fmi2_export::ffi::*;
use truck_hs20::{TruckUnit, WHEELS, fmi2_functions as fmi, model_description_xml, model_info};
use truck_model::{COORDINATE_NAMES, PARAMS, TruckParams};
use us_customary::KIP;

static FMU: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi, model_description_xml()));

fn vr(name: &str) -> u32 {
    FMU.vr(name)
}

fn vrs(prefix: &str) -> Vec<u32> {
    FMU.array(prefix, WHEELS)
}

/// The model options of `TruckParams` (its enum fields) that the unit exposes as Integer
/// parameters, and the one it fixes: the unit always starts in static equilibrium on the
/// contact surface it sees (the contract), so `start` is not a unit parameter.
const OPTION_PARAMETERS: [&str; 2] = ["coupling", "friction_law"];
const FIXED_BY_THE_UNIT: [&str; 1] = ["start"];

/// The number of scalar model parameters, counted from `TruckParams` itself: every number
/// of its serde form (an array of 6 counts 6), so a field added to the struct but not to
/// `PARAMS` fails the description test. Its enum fields (serialized as their variant's
/// name) are returned apart and must be exactly the known options.
fn scalar_fields_of_truck_params() -> (usize, Vec<String>) {
    fn numbers(value: &serde_json::Value) -> usize {
        match value {
            serde_json::Value::Number(_) => 1,
            serde_json::Value::Array(items) => items.iter().map(numbers).sum(),
            other => panic!("TruckParams holds a non-numeric array element: {other}"),
        }
    }
    let value = serde_json::to_value(TruckParams::default()).expect("TruckParams serializes");
    let serde_json::Value::Object(fields) = value else {
        panic!("TruckParams serializes as a map");
    };
    let mut options = Vec::new();
    let mut count = 0;
    for (name, field) in &fields {
        match field {
            serde_json::Value::String(_) => options.push(name.clone()),
            other => count += numbers(other),
        }
    }
    options.sort();
    (count, options)
}

/// A 2 cm, 2 m half-cosine bump starting 3 m ahead of the steer axle's start.
fn bump(x: f64) -> f64 {
    if (3.0..5.0).contains(&x) {
        0.01 * (1.0 - (std::f64::consts::PI * (x - 3.0)).cos())
    } else {
        0.0
    }
}

/// `n` steps of `h` from `t0` over [`bump`] under every wheel; per step, the outputs
/// F_tire, F_susp and the coordinates.
fn run(c: fmi2Component, t0: f64, n: usize, h: f64) -> Vec<Vec<f64>> {
    let (z_road, x) = (vrs("z_road"), vrs("x"));
    let mut outputs: Vec<u32> = vrs("F_tire");
    outputs.extend(vrs("F_susp"));
    outputs.extend(COORDINATE_NAMES.iter().map(|n| vr(n)));
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * h;
            let road: Vec<f64> = FMU.real(c, &x).into_iter().map(bump).collect();
            FMU.set(c, &z_road, &road);
            FMU.step(c, t, h);
            FMU.real(c, &outputs)
        })
        .collect()
}

#[test]
fn generated_description_is_legal_and_complete() {
    let md = &model_info().description;
    FMU.assert_legal_and_read_back(md);
    // Every model parameter, 2 inputs and 4 outputs per wheel, and the 12 coordinates.
    let (parameters, options) = scalar_fields_of_truck_params();
    assert_eq!(
        PARAMS.len(),
        parameters,
        "PARAMS lists every field of TruckParams"
    );
    let mut known: Vec<&str> = OPTION_PARAMETERS
        .iter()
        .chain(&FIXED_BY_THE_UNIT)
        .copied()
        .collect();
    known.sort();
    assert_eq!(
        options, known,
        "every model option is exposed or fixed on purpose"
    );
    for option in OPTION_PARAMETERS {
        let var = md
            .variable(option)
            .unwrap_or_else(|| panic!("{option} missing"));
        assert_eq!(
            var.integer.as_ref().and_then(|i| i.start),
            Some(1),
            "{option}"
        );
    }
    assert_eq!(
        md.model_variables.variables.len(),
        parameters + OPTION_PARAMETERS.len() + 2 * WHEELS + 4 * WHEELS + COORDINATE_NAMES.len()
    );
    let defaults = TruckUnit::default();
    for field in PARAMS {
        let var = md.variable(field.name).unwrap();
        let real = var.real.as_ref().unwrap();
        assert_eq!(
            real.start,
            Some((field.get)(&defaults.kind.params)),
            "{}",
            field.name
        );
        assert_eq!(real.unit.as_deref(), Some(field.unit), "{}", field.name);
    }
    let speed = md.variable("speed").unwrap().real.as_ref().unwrap().start;
    assert_eq!(speed, Some(truck_hs20::DEFAULT_SPEED));
    for name in COORDINATE_NAMES {
        assert!(md.variable(name).is_some(), "{name}");
    }
    assert_eq!(
        md.model_structure.outputs.as_ref().unwrap().unknowns.len(),
        4 * WHEELS + COORDINATE_NAMES.len()
    );
}

#[test]
fn bad_parameters_are_refused_at_exit_initialization_naming_them() {
    // Negative masses and damping lie outside their units' envelopes: the set call refuses.
    for (name, value) in [("m_t1", -1.0), ("C_sy[2]", -5.0)] {
        let master = FMU.master();
        let c = master.instantiate();
        assert_eq!(FMU.set_real(c, &[vr(name)], &[value]), fmi2Error, "{name}");
        let message = master.last_message();
        assert!(
            message.contains(&format!("{name} = {value:?}")) && message.contains("declared range"),
            "{message}"
        );
        FMU.free(c);
    }
    for (name, value) in [("m_t1", 0.0), ("friction_beta", 0.0), ("K_ty[3]", 0.0)] {
        let master = FMU.master();
        let c = master.instantiate();
        FMU.set(c, &[vr(name)], &[value]);
        FMU.enter_initialization(c);
        assert_eq!(FMU.exit_initialization(c), fmi2Error, "{name}");
        let messages = master.messages();
        let needle = format!("`{name}`");
        assert!(
            messages
                .iter()
                .any(|m| m.contains("fmi2ExitInitializationMode")
                    && m.contains(&needle)
                    && m.contains(&format!("got {value}"))),
            "{name}: {messages:?}"
        );
        FMU.free(c);
    }
}

#[test]
fn model_options_are_refused_out_of_range_and_change_the_run_in_range() {
    // Out of range: refused by the declared bounds at the set call, naming the range.
    for (name, bad, range) in [
        ("coupling", 0, "[1, 3]"),
        ("coupling", 4, "[1, 3]"),
        ("friction_law", 3, "[1, 2]"),
    ] {
        let master = FMU.master();
        let c = master.instantiate();
        assert_eq!(FMU.set_integer(c, name, bad), fmi2Error);
        let message = master.last_message();
        assert!(
            message.contains(&format!("{name} = {bad}")) && message.contains(range),
            "{message}"
        );
        FMU.free(c);
    }
    // Each option is wired to the model: over the bump, the printed lever-ratio coupling and
    // the ±Fy friction law each give other tire forces than the defaults.
    let history = |option: Option<(&str, i32)>| {
        let master = FMU.master();
        let c = master.instantiate();
        if let Some((name, value)) = option {
            assert_eq!(FMU.set_integer(c, name, value), fmi2OK);
        }
        FMU.initialize(c);
        let outputs = run(c, 0.0, 400, 1e-3);
        FMU.free(c);
        outputs
    };
    let default = history(None);
    assert_eq!(default, history(Some(("coupling", 1))), "1 is the default");
    for option in [("coupling", 2), ("coupling", 3), ("friction_law", 2)] {
        let other = history(Some(option));
        assert_eq!(other.len(), default.len());
        assert_ne!(other, default, "{option:?} changes nothing");
    }
}

#[test]
fn static_equilibrium_reproduces_tables_2_to_5() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    let tire = FMU.real(c, &vrs("F_tire"));
    let susp = FMU.real(c, &vrs("F_susp"));
    // Tables 2–5 "Static" columns (kips). The dissertation used g = 386 in/s², we use
    // 9.80665 m/s² (386.09 in/s²): 0.02–0.05 % apart. Tolerance 0.5 %.
    let tables_tire = [3.99, 15.97, 15.99];
    let tables_susp = [2.9119, 14.178, 14.5579];
    assert_eq!((tire.len(), susp.len()), (WHEELS, WHEELS));
    for i in 0..WHEELS {
        let (ft, fs) = (tire[i] / KIP, susp[i] / KIP);
        println!("wheel {}: F_tire {ft:.4} kips, F_susp {fs:.4} kips", i + 1);
        assert!(
            (ft / tables_tire[i / 2] - 1.0).abs() < 5e-3,
            "F_tire[{}]",
            i + 1
        );
        assert!(
            (fs / tables_susp[i / 2] - 1.0).abs() < 5e-3,
            "F_susp[{}]",
            i + 1
        );
    }
    // Steer axle at x0 = 0, the others L1 and L1 + L2 behind; wheels at ±D/2.
    let p = TruckParams::default();
    let x = FMU.real(c, &vrs("x"));
    let y = FMU.real(c, &vrs("y"));
    assert_eq!(
        x,
        vec![
            0.0,
            0.0,
            -p.l[0],
            -p.l[0],
            -p.l[0] - p.l[1],
            -p.l[0] - p.l[1]
        ]
    );
    assert_eq!(y[0], 0.5 * p.d[0]);
    assert_eq!(y[5], -0.5 * p.d[2]);
    FMU.free(c);
}

/// During initialization every output request settles on the contact surface of the
/// current inputs `z_road − w_bridge`; the static forces do not depend on where the surface
/// is, only the coordinates follow it.
#[test]
fn initialization_settles_on_the_contact_surface_it_sees() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.enter_initialization(c);
    let (z_road, w_bridge) = (vrs("z_road"), vrs("w_bridge"));
    let level_tire = FMU.real(c, &vrs("F_tire"));
    let level_z = FMU.real(c, &[vr("z_t2")])[0];
    FMU.set(c, &z_road, &[0.05; 6]);
    let raised_z = FMU.real(c, &[vr("z_t2")])[0];
    assert!(
        (raised_z - level_z - 0.05).abs() < 1e-12,
        "{raised_z} vs {level_z}"
    );
    let raised_tire = FMU.real(c, &vrs("F_tire"));
    assert_eq!(raised_tire.len(), level_tire.len());
    for (raised, level) in raised_tire.iter().zip(&level_tire) {
        assert!((raised - level).abs() < 1e-9 * level);
    }
    // A deck deflected down by as much as the road rises leaves the contact level again.
    FMU.set(c, &w_bridge, &[0.05; 6]);
    let back = FMU.real(c, &[vr("z_t2")])[0];
    assert!((back - level_z).abs() < 1e-12, "{back} vs {level_z}");
    assert_eq!(FMU.exit_initialization(c), fmi2OK);
    FMU.free(c);
}

/// `F_tire` follows a newly set contact input before the next step (`K_ty·Δ` more on
/// the wheel raised), the other outputs do not: they depend on the state only.
#[test]
fn tire_forces_feed_the_contact_input_through() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    run(c, 0.0, 10, 1e-3);
    let (tire, susp) = (vrs("F_tire"), vrs("F_susp"));
    let before = (
        FMU.real(c, &tire),
        FMU.real(c, &susp),
        FMU.real(c, &[vr("z_a1")]),
    );
    FMU.set(c, &[vr("z_road[1]")], &[1e-3]);
    let after = (
        FMU.real(c, &tire),
        FMU.real(c, &susp),
        FMU.real(c, &[vr("z_a1")]),
    );
    let k_ty1 = TruckParams::default().k_tire[0];
    assert!((after.0[0] - before.0[0] - k_ty1 * 1e-3).abs() < 1e-6 * k_ty1 * 1e-3);
    assert_eq!(after.0[1..], before.0[1..]);
    assert_eq!(after.1, before.1);
    assert_eq!(after.2, before.2);
    FMU.free(c);
}

#[test]
fn wheels_move_at_speed_from_x0() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.set(c, &[vr("x0"), vr("speed"), vr("y0")], &[12.0, 15.0, 0.5]);
    FMU.initialize(c);
    run(c, 0.0, 100, 1e-3);
    let x = FMU.real(c, &vrs("x"));
    let y = FMU.real(c, &vrs("y"));
    let p = TruckParams::default();
    assert!((x[0] - (12.0 + 15.0 * 0.1)).abs() < 1e-12, "{x:?}");
    assert!((x[0] - x[4] - p.l[0] - p.l[1]).abs() < 1e-12);
    assert!((y[0] - 0.5 - 0.5 * p.d[0]).abs() < 1e-15);
    assert!((y[1] - 0.5 + 0.5 * p.d[0]).abs() < 1e-15);
    FMU.free(c);
}

#[test]
fn fmu_state_rollback_reproduces_steps_bit_identically() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    run(c, 0.0, 150, 1e-3);
    let mut saved = FMU.save(c);
    let first = run(c, 0.15, 200, 1e-3);
    assert_eq!(FMU.set_state(c, saved), fmi2OK);
    let again = run(c, 0.15, 200, 1e-3);
    assert_eq!(
        first, again,
        "replaying from the saved state is bit-identical"
    );
    // The bump was under the truck: the replay is not of a truck at rest.
    let spread = first.iter().map(|o| o[0]).fold(f64::MIN, f64::max)
        - first.iter().map(|o| o[0]).fold(f64::MAX, f64::min);
    assert!(spread > 1e3, "F_tire[1] varies by {spread} N");
    FMU.free_state(c, &mut saved);
    FMU.free(c);
}

#[test]
fn serialized_state_continues_in_another_instance() {
    let master = FMU.master();
    let a = master.instantiate();
    FMU.initialize(a);
    run(a, 0.0, 150, 1e-3);
    let mut saved = FMU.save(a);
    let bytes = FMU.serialize(a, saved);
    FMU.free_state(a, &mut saved);
    let expected = run(a, 0.15, 200, 1e-3);
    FMU.free(a);

    let b = master.instantiate();
    FMU.restore_bytes(b, &bytes);
    assert_eq!(
        run(b, 0.15, 200, 1e-3),
        expected,
        "a fresh instance continues identically"
    );
    FMU.free(b);
}

#[test]
fn huge_steps_are_refused_naming_the_limit_and_the_call_returns() {
    let master = FMU.master();
    for h in [1e6, 1e300] {
        let c = master.instantiate();
        FMU.initialize(c);
        assert_eq!(FMU.do_step(c, 0.0, h), fmi2Error, "h = {h}");
        let message = master.last_message();
        assert!(
            message.contains("MAX_SUBSTEPS = 1000000") && message.contains(&format!("{h}")),
            "{message}"
        );
        FMU.free(c);
    }
    // A tiny sub-step bound makes an ordinary step just as long: refused the same way.
    let c = master.instantiate();
    FMU.set(c, &[vr("max_substep")], &[1e-300]);
    FMU.initialize(c);
    assert_eq!(FMU.do_step(c, 0.0, 1e-3), fmi2Error);
    assert!(master.last_message().contains("MAX_SUBSTEPS"));
    FMU.free(c);
}
