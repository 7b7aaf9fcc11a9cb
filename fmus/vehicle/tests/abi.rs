//! The `vehicle` unit through its own C API: a legal description, refusal of bad parameters
//! by name, static equilibrium of a preset set through FMI, unused wheels at 0, the
//! settle-on-contact initialization, and FMU state rollback and serialization.

use std::sync::LazyLock;

use abi_harness::{Fmu, fmu};
use fmi2_export::ffi::*;
use vehicle::{fmi2_functions as fmi, model_description_xml, model_info};
use vehicle_model::{G, Preset, VehicleParams, WHEELS};

static FMU: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi, model_description_xml()));

fn vrs(prefix: &str) -> Vec<u32> {
    FMU.array(prefix, WHEELS)
}

/// Sets every parameter of `p` through FMI.
fn set_params(c: fmi2Component, p: &VehicleParams) {
    for (name, v) in p.fmi_values() {
        if VehicleParams::is_integer(&name) {
            assert_eq!(FMU.set_integer(c, &name, v as i32), fmi2OK);
        } else {
            FMU.set_by_name(c, &[name.as_str()], &[v]);
        }
    }
}

/// A 2 cm bump from x = 3 m to 5 m.
fn bump(x: f64) -> f64 {
    if (3.0..5.0).contains(&x) {
        0.01 * (1.0 - (std::f64::consts::PI * (x - 3.0)).cos())
    } else {
        0.0
    }
}

fn run(c: fmi2Component, t0: f64, n: usize, h: f64) -> Vec<Vec<f64>> {
    let (z_road, x) = (vrs("z_road"), vrs("x"));
    let mut outputs = vrs("F_tire");
    outputs.extend(vrs("z_wheel"));
    outputs.extend(FMU.vrs(&["z_body", "pitch", "roll", "a_body"]));
    (0..n)
        .map(|k| {
            let road: Vec<f64> = FMU.real(c, &x).into_iter().map(bump).collect();
            FMU.set(c, &z_road, &road);
            FMU.step(c, t0 + k as f64 * h, h);
            FMU.real(c, &outputs)
        })
        .collect()
}

#[test]
fn generated_description_is_legal() {
    FMU.assert_legal_and_read_back(&model_info().description);
}

#[test]
fn bad_parameters_are_refused_naming_them() {
    // A negative stiffness lies outside the N/m envelope: the set call refuses it.
    let master = FMU.master();
    let c = master.instantiate();
    assert_eq!(FMU.set_real(c, &[FMU.vr("k_susp[1]")], &[-5.0]), fmi2Error);
    let message = master.messages().join("\n");
    assert!(
        message.contains("k_susp[1] = -5") && message.contains("declared range"),
        "{message}"
    );
    FMU.free(c);
    // Axles beyond five, too; a body without mass at initialization, by the model.
    let c = master.instantiate();
    assert_eq!(FMU.set_integer(c, "axles", 6), fmi2Error);
    let c = master.instantiate();
    FMU.set_by_name(c, &["m_body"], &[0.0]);
    FMU.enter_initialization(c);
    assert_eq!(FMU.exit_initialization(c), fmi2Error);
    assert!(
        master.last_message().contains("m_body"),
        "{}",
        master.last_message()
    );
    FMU.free(c);
}

#[test]
fn class9_set_through_fmi_stands_on_ten_wheels() {
    let p = Preset::Class9.params();
    let master = FMU.master();
    let c = master.instantiate();
    set_params(c, &p);
    FMU.initialize(c);
    let f = FMU.real(c, &vrs("F_tire"));
    let total: f64 = f.iter().sum();
    let weight = (p.m_body + p.m_axle.iter().sum::<f64>()) * G;
    assert!(
        (total - weight).abs() < 1e-9 * weight,
        "{total} vs {weight}"
    );
    assert!(f.iter().all(|&f| f > 0.0));
    let x = FMU.real(c, &vrs("x"));
    assert_eq!(x[0], p.x0);
    assert!((x[9] - (p.x0 - (p.axle_x[4] - p.axle_x[0]))).abs() < 1e-12);
    FMU.free(c);
}

#[test]
fn unused_wheels_are_zero_and_the_default_is_the_quarter_car() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.initialize(c);
    assert_eq!(FMU.integer(c, "axles"), 1);
    run(c, 0.0, 300, 1e-3);
    let outs = ["x", "y", "F_tire", "F_susp", "z_wheel"];
    for name in outs {
        let v = FMU.real(c, &vrs(name));
        assert!(v[2..].iter().all(|&v| v == 0.0), "{name}: {v:?}");
    }
    FMU.free(c);
}

#[test]
fn initialization_settles_on_the_contact_surface_it_sees() {
    let master = FMU.master();
    let c = master.instantiate();
    FMU.enter_initialization(c);
    FMU.set(c, &vrs("z_road"), &[0.05; WHEELS]);
    FMU.set(c, &vrs("w_bridge"), &[0.02; WHEELS]);
    let z = FMU.real_by_name(c, &["z_body"])[0];
    assert!((z - 0.03).abs() < 1e-12, "raised by the contact: {z}");
    assert_eq!(FMU.exit_initialization(c), fmi2OK);
    FMU.free(c);
}

#[test]
fn fmu_state_rollback_and_serialization_continue_bit_identically() {
    let master = FMU.master();
    let a = master.instantiate();
    FMU.initialize(a);
    run(a, 0.0, 150, 1e-3);
    let mut saved = FMU.save(a);
    let first = run(a, 0.15, 200, 1e-3);
    assert_eq!(FMU.set_state(a, saved), fmi2OK);
    assert_eq!(run(a, 0.15, 200, 1e-3), first);
    let bytes = FMU.serialize(a, saved);
    FMU.free_state(a, &mut saved);
    FMU.free(a);
    let b = master.instantiate();
    FMU.restore_bytes(b, &bytes);
    assert_eq!(run(b, 0.15, 200, 1e-3), first);
    let spread = first.iter().map(|o| o[0]).fold(f64::MIN, f64::max)
        - first.iter().map(|o| o[0]).fold(f64::MAX, f64::min);
    assert!(spread > 10.0, "F_tire[1] varies by {spread} N");
    FMU.free(b);
}

#[test]
fn huge_steps_are_refused_naming_the_limit_and_the_call_returns() {
    let master = FMU.master();
    for h in [1e6, 1e300] {
        let c = master.instantiate();
        set_params(c, &Preset::Class9.params());
        FMU.initialize(c);
        assert_eq!(FMU.do_step(c, 0.0, h), fmi2Error, "h = {h}");
        let message = master.last_message();
        assert!(
            message.contains("MAX_SUBSTEPS = 1000000") && message.contains(&format!("{h}")),
            "{message}"
        );
        FMU.free(c);
    }
}
