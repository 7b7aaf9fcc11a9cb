//! Input derivatives (`Options::input_derivatives`) on the in-process mock: with every unit
//! interpolating, explicit Jacobi and the iterative coupling of the oscillator become second
//! order; with the option off nothing changes bit for bit and no derivative call is made; a
//! unit without the capabilities (a third-party-like FMU) is held, named once, never called.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use orchestrator::master::{MemoryRecorder, Options, Summary};
use orchestrator::slave::Derivatives;
use orchestrator::ssp::System;

use crate::master::algorithm;
use crate::mock;
use crate::packaged::oscillator_of;

fn options(name: &str, step: f64, derivatives: bool) -> Options {
    Options {
        stop: 1.0,
        step,
        algorithm: algorithm(name),
        input_derivatives: derivatives,
        ..Options::default()
    }
}

/// p at t = 1, the summary and the number of derivative calls.
fn run(system: &System, options: &Options) -> (f64, Summary, usize) {
    let calls = Arc::new(AtomicUsize::new(0));
    let mut recorder = MemoryRecorder::default();
    let summary = mock::run_counting(system, options, &mut recorder, &calls).unwrap();
    let p = *recorder.column("p.y").unwrap().last().unwrap();
    (p, summary, calls.load(Ordering::Relaxed))
}

fn order(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect()
}

#[test]
fn interpolated_inputs_make_explicit_and_iterative_coupling_second_order() {
    let system = oscillator_of(&mock::add_interpolating);
    let exact = 1.0f64.cos();
    for name in ["jacobi", "gauss-seidel", "iterative"] {
        let errors: Vec<f64> = [0.04, 0.02, 0.01]
            .iter()
            .map(|&h| (run(&system, &options(name, h, true)).0 - exact).abs())
            .collect();
        let held = (run(&system, &options(name, 0.01, false)).0 - exact).abs();
        let orders = order(&errors);
        println!("{name}: errors {errors:?} (held at 0.01: {held:e}), orders {orders:?}");
        assert!(
            orders.iter().all(|o| (1.8..2.3).contains(o)),
            "{name}: {errors:?} {orders:?}"
        );
        assert!(errors[2] * 10.0 < held, "{name}: {} vs {held}", errors[2]);
    }
}

#[test]
fn without_the_option_nothing_changes_and_no_derivative_is_asked_for() {
    let capable = oscillator_of(&mock::add_interpolating);
    let plain = oscillator_of(&mock::add);
    for name in ["jacobi", "gauss-seidel", "iterative"] {
        let (a, summary, calls) = run(&capable, &options(name, 0.01, false));
        let (b, _, _) = run(&plain, &options(name, 0.01, false));
        assert_eq!(a.to_bits(), b.to_bits(), "{name}");
        assert_eq!(calls, 0, "{name}");
        assert_eq!(summary.derivatives, None);
    }
}

#[test]
fn units_without_the_capability_are_held_and_named_once() {
    // q is third-party-like: no canInterpolateInputs, no output derivatives.
    let mut system = System::new("mixed");
    mock::add_interpolating(&mut system, "p");
    mock::add(&mut system, "q");
    system.connect("p.y", "q.u").unwrap();
    system.connect("q.y", "p.u").unwrap();
    for (name, value) in [("p.a", "0"), ("q.a", "0"), ("q.b", "-1"), ("p.x0", "1")] {
        system.set(name, value, "test").unwrap();
    }
    for name in ["jacobi", "gauss-seidel"] {
        let (with, summary, _) = run(&system, &options(name, 0.01, true));
        let (without, _, _) = run(&system, &options(name, 0.01, false));
        // p's only input comes from q, which has no derivatives: everything is held.
        assert_eq!(with.to_bits(), without.to_bits(), "{name}");
        let used = summary.derivatives.expect("asked for");
        assert_eq!((used.interpolated, used.held), (0, 2), "{used:?}");
        assert_eq!(used.notes.len(), 2, "{used:?}");
        assert!(
            used.notes[0].starts_with("q (mock.fmu) does not declare maxOutputDerivativeOrder")
                || used.notes[1]
                    .starts_with("q (mock.fmu) does not declare maxOutputDerivativeOrder"),
            "{used:?}"
        );
        assert!(
            used.notes
                .iter()
                .any(|n| n.starts_with("q (mock.fmu) does not declare canInterpolateInputs")),
            "{used:?}"
        );
    }
    // The iterative coupling forms its own (secant) derivatives: p interpolates, q is held;
    // it still converges to the oscillator, and no call reaches q (it would refuse it).
    let (p, summary, _) = run(&system, &options("iterative", 0.01, true));
    assert!((p - 1.0f64.cos()).abs() < 1e-2, "{p}");
    let used = summary.derivatives.unwrap();
    assert_eq!((used.interpolated, used.held), (1, 1), "{used:?}");
    assert_eq!(used.notes.len(), 1, "{used:?}");
}

/// The packaged units' derivative calls through the importer: the truck gives dx/dt = speed,
/// an input derivative moves its input to the end value over a step, the road's dz/dt is the
/// profile's slope times the wheel's speed; a wrong order, a non-input and a non-finite value
/// are refused by name; a unit without the capability (`faulty`) refuses the call, naming it.
#[test]
fn packaged_units_answer_derivative_calls_and_refuse_bad_ones() {
    use crate::support::packaged_fmu;
    use orchestrator::fmu::{CheckOptions, Fmu, LogOptions};
    use orchestrator::slave::Slave;
    let open = |name: &str| Fmu::open(&packaged_fmu(name), CheckOptions::default()).unwrap();
    let started = |fmu: &Fmu| {
        let mut instance = fmu.instantiate("unit", LogOptions::default()).unwrap();
        instance.setup_experiment(None, 0.0, Some(1.0)).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.exit_initialization_mode().unwrap();
        instance
    };
    let truck = open("truck_hs20");
    let vr = |fmu: &Fmu, name: &str| fmu.description().variable(name).unwrap().value_reference;
    let (x1, z1) = (vr(&truck, "x[1]"), vr(&truck, "z_road[1]"));
    let mut t = started(&truck);
    let mut d = Derivatives::first(&[x1]);
    t.get_real_output_derivatives(&mut d).unwrap();
    assert_eq!(d.values[0], 20.0, "the wheels travel at the truck's speed");
    t.set_real_input_derivatives(&derivative(z1, 1, 0.01))
        .unwrap();
    t.do_step(0.0, 0.002).unwrap();
    let mut z = [0.0];
    t.get_real(&[z1], &mut z).unwrap();
    assert!(
        (z[0] - 2e-5).abs() < 1e-15,
        "the input stands at its end value: {}",
        z[0]
    );
    for (vrs, orders, values, says) in [
        (z1, 2, 0.0, "order 2"),
        (x1, 1, 0.0, "not a Real Input"),
        (z1, 1, f64::NAN, "not finite"),
    ] {
        let mut t = started(&truck);
        let error = t
            .set_real_input_derivatives(&derivative(vrs, orders, values))
            .unwrap_err()
            .to_string();
        assert!(error.contains(says), "{error}");
    }
    // The road: dz/dt of wheel 1 at x = 5 m moving at 20 m/s is 20 × the segment's slope.
    let road = open("road");
    let (rx, rz) = (vr(&road, "x[1]"), vr(&road, "z[1]"));
    let mut r = started(&road);
    r.set_real(&[rx], &[5.0]).unwrap();
    r.set_real_input_derivatives(&derivative(rx, 1, 20.0))
        .unwrap();
    let mut dz = Derivatives::first(&[rz]);
    r.get_real_output_derivatives(&mut dz).unwrap();
    let dz = dz.values;
    let (mut za, mut zb) = ([0.0], [0.0]);
    r.get_real(&[rz], &mut za).unwrap();
    r.do_step(0.0, 1e-4).unwrap();
    r.get_real(&[rz], &mut zb).unwrap();
    let numeric = (zb[0] - za[0]) / 1e-4;
    assert!(
        dz[0] != 0.0 && (dz[0] - numeric).abs() < 1e-6 * dz[0].abs(),
        "{} vs {numeric}",
        dz[0]
    );
    // A unit without the capability refuses, saying which flag it lacks.
    let faulty = open("faulty");
    let u = vr(&faulty, "u");
    let mut f = started(&faulty);
    let error = f
        .set_real_input_derivatives(&derivative(u, 1, 1.0))
        .unwrap_err()
        .to_string();
    assert!(error.contains("canInterpolateInputs"), "{error}");
}

/// One derivative: `value` as the `order`-th of `vr`.
fn derivative(vr: u32, order: i32, value: f64) -> Derivatives {
    Derivatives {
        vrs: vec![vr],
        orders: vec![order],
        values: vec![value],
    }
}
