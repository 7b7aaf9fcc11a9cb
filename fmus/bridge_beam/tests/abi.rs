//! The `bridge_beam` unit through its own C API: a legal description, the calculated
//! frequencies, refusal of bad parameters by name, the static deflection PL³/48EI under a
//! load held at midspan (the quasi-static limit with damping), unused loads at 0, and FMU
//! state rollback.

use std::sync::LazyLock;

use abi_harness::{Fmu, fmu};
use bridge_beam::{fmi2_functions as fmi, model_description_xml, model_info};
use fmi2_export::ffi::*;

static FMU: LazyLock<Fmu> = LazyLock::new(|| fmu!(fmi, model_description_xml()));

#[test]
fn generated_description_is_legal() {
    FMU.assert_legal_and_read_back(&model_info().description);
}

#[test]
fn frequencies_are_calculated() {
    let (_master, c) = FMU.instance();
    FMU.set_integer(c, "modes", 3);
    FMU.initialize(c);
    let f = FMU.real(c, &FMU.array("f", 10));
    let f1 = (std::f64::consts::PI / 25.0).powi(2) * (2.943e10 * 2.9 / 2303.0f64).sqrt()
        / (2.0 * std::f64::consts::PI);
    assert!((f[0] - f1).abs() < 1e-12 * f1 && (f[2] - 9.0 * f1).abs() < 1e-11 * f1);
    assert_eq!(&f[3..], &[0.0; 7]);
    FMU.free(c);
}

#[test]
fn bad_parameters_are_refused_naming_them() {
    // Outside the declared bounds: refused by the set call itself (EI's unit envelope
    // starts at 0; modes lies in [1, 1000]).
    let (master, c) = FMU.instance();
    assert_eq!(FMU.set_real(c, &[FMU.vr("EI")], &[-1.0]), fmi2Error);
    assert!(
        master.last_message().contains("EI = -1"),
        "{}",
        master.last_message()
    );
    FMU.free(c);
    for modes in [0, 2_147_483_647] {
        let (master, c) = FMU.instance();
        assert_eq!(FMU.set_integer(c, "modes", modes), fmi2Error);
        let m = master.last_message();
        assert!(
            m.contains(&format!("modes = {modes}")) && m.contains("[1, 1000]"),
            "{m}"
        );
        FMU.free(c);
    }
    // Inside the bounds but wrong for this beam: refused at initialization by the model.
    let (master, c) = FMU.instance();
    FMU.set_by_name(c, &["x_mon"], &[30.0]);
    FMU.enter_initialization(c);
    assert_eq!(FMU.exit_initialization(c), fmi2Error);
    assert!(master.messages().join("\n").contains("x_mon = 30"));
    FMU.free(c);
}

#[test]
fn a_held_load_settles_to_pl3_over_48ei_and_unused_loads_read_zero() {
    let (_master, c) = FMU.instance();
    FMU.set_by_name(c, &["zeta"], &[0.5]);
    FMU.set_integer(c, "modes", 40);
    FMU.initialize(c);
    let p = 1e5;
    FMU.set_by_name(c, &["F[3]", "x[3]", "y[3]"], &[p, 12.5, 7.0]);
    for k in 0..2000 {
        FMU.step(c, k as f64 * 1e-3, 1e-3);
    }
    let exact = p * 25f64.powi(3) / (48.0 * 2.943e10 * 2.9);
    let w = FMU.real(c, &FMU.array("w", 40));
    let w_mon = FMU.real_by_name(c, &["w_mon"])[0];
    assert!(
        (w[2] / exact - 1.0).abs() < 1e-5 && (w_mon / exact - 1.0).abs() < 1e-5,
        "{w:?} {w_mon} vs {exact}"
    );
    assert!(w.iter().enumerate().all(|(i, &w)| i == 2 || w == 0.0));
    // Rollback: replaying from a saved state gives the same numbers.
    let mut saved = FMU.save(c);
    FMU.set_by_name(c, &["x[3]"], &[6.0]);
    FMU.step(c, 2.0, 1e-3);
    let first = FMU.real_by_name(c, &["w_mon"]);
    assert_eq!(FMU.set_state(c, saved), fmi2OK);
    // The saved state holds the inputs of its time too.
    FMU.set_by_name(c, &["x[3]"], &[6.0]);
    FMU.step(c, 2.0, 1e-3);
    assert_eq!(FMU.real_by_name(c, &["w_mon"]), first);
    FMU.free_state(c, &mut saved);
    FMU.free(c);
}

#[test]
fn two_spans_report_the_support_moment_and_the_sections_through_fmi() {
    // Two equal spans of 25 m, P held at mid-span 1 (heavily damped): M at the interior
    // support (section 2) −3PL/32, under the load (the monitor point, by default midspan of
    // span 1) 13PL/64, the end shear 13P/32 just right of x = 0 (section 1), unused sections 0.
    let (_master, c) = FMU.instance();
    FMU.set_by_name(c, &["zeta", "x_sec[1]", "x_sec[2]"], &[0.5, 1e-9, 25.0]);
    FMU.set_integer(c, "spans", 2);
    FMU.initialize(c);
    let (p, l) = (1e5, 25.0);
    FMU.set_by_name(c, &["F[40]", "x[40]"], &[p, 12.5]);
    for k in 0..3000 {
        FMU.step(c, k as f64 * 1e-3, 1e-3);
    }
    let out = FMU.real_by_name(
        c,
        &[
            "M_mon", "M_sec[2]", "V_sec[1]", "a_mon", "M_sec[3]", "w_sec[5]",
        ],
    );
    let rel = |got: f64, want: f64| (got / want - 1.0).abs();
    assert!(rel(out[0], 13.0 * p * l / 64.0) < 1e-9, "{out:?}");
    assert!(rel(out[1], -3.0 * p * l / 32.0) < 1e-9, "{out:?}");
    assert!(rel(out[2], 13.0 * p / 32.0) < 1e-6, "{out:?}");
    assert!(
        out[3].abs() < 1e-6 && out[4] == 0.0 && out[5] == 0.0,
        "{out:?}"
    );
    FMU.free(c);
}

#[test]
fn a_section_off_the_beam_is_refused_naming_it() {
    let (master, c) = FMU.instance();
    FMU.set_by_name(c, &["x_sec[4]"], &[30.0]);
    FMU.enter_initialization(c);
    assert_eq!(FMU.exit_initialization(c), fmi2Error);
    let m = master.messages().join("\n");
    assert!(m.contains("x_sec[4] = 30"), "{m}");
    FMU.free(c);
}
