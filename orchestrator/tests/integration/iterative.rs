//! The iterative coupling (`--algorithm iterative`) against the in-process mock: it converges
//! to one fixed point whatever the sweep or accelerator, Aitken needs fewer sweeps than a
//! constant factor, it stays stable where explicit Jacobi grows, it counts its sweeps in the
//! run's summary, refuses a slave without FMU-state support by name, names the input that
//! did not converge, and covers a discarded step in halves down to the floor.

use orchestrator::master::{
    Acceleration, AlgorithmSettings, IterationStats, IterativeOptions, MasterError, MemoryRecorder,
    Options, Sweep,
};
use orchestrator::ssp::System;

use crate::master::{algorithm, feedthrough_loop, oscillator, run};
use crate::mock;
use crate::support::assert_first_order;

fn iterative(step: f64, iterative: IterativeOptions) -> Options {
    Options {
        step,
        algorithm: algorithm("iterative"),
        settings: AlgorithmSettings {
            iterative,
            ..AlgorithmSettings::default()
        },
        ..Options::default()
    }
}

/// The last p.y and the iteration counts of a run.
fn run_counted(system: &System, options: &Options) -> (f64, IterationStats) {
    let mut recorder = MemoryRecorder::default();
    let summary = mock::run(system, options, &mut recorder).unwrap();
    let last = *recorder.column("p.y").unwrap().last().unwrap();
    (
        last,
        summary.iteration.expect("the iterative coupling counts"),
    )
}

#[test]
fn sweeps_and_accelerators_reach_the_same_fixed_point() {
    let system = oscillator();
    let tight = IterativeOptions {
        tolerance: 1e-12,
        ..IterativeOptions::DEFAULT
    };
    let (jacobi, stats) = run_counted(&system, &iterative(0.01, tight));
    assert_eq!(stats.steps, 100);
    assert_eq!(stats.rejected, 0);
    assert_eq!(stats.smallest_step, 0.01);
    assert!(stats.iterations > 200, "{stats:?}");
    for (sweep, acceleration) in [
        (Sweep::Jacobi, Acceleration::Aitken),
        (Sweep::Jacobi, Acceleration::Constant),
        (Sweep::GaussSeidel, Acceleration::Constant),
    ] {
        let options = IterativeOptions {
            sweep,
            acceleration,
            ..tight
        };
        let (other, _) = run_counted(&system, &iterative(0.01, options));
        assert!(
            (other - jacobi).abs() < 1e-10,
            "{sweep:?}/{acceleration:?}: {other} vs {jacobi}"
        );
    }
    // The fixed point holds each input at its end-of-step value: an implicit first-order
    // scheme, as close to cos 1 as explicit Jacobi is but on the other side, not Jacobi's answer.
    let exact = 1.0f64.cos();
    let explicit = crate::master::final_p(&system, algorithm("jacobi"), 0.01);
    assert!((jacobi - exact).abs() < 0.01, "{jacobi}");
    assert!(
        (jacobi - exact).signum() != (explicit - exact).signum(),
        "{jacobi} {explicit} {exact}"
    );
}

#[test]
fn the_iterative_coupling_converges_at_first_order() {
    let system = oscillator();
    let exact = 1.0f64.cos();
    let errors: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h| (run_counted(&system, &iterative(h, IterativeOptions::DEFAULT)).0 - exact).abs())
        .collect();
    assert_first_order(&errors, "iterative");
}

#[test]
fn aitken_needs_fewer_sweeps_than_a_constant_factor() {
    // Feedthrough 0.8 on both sides: each plain Gauss–Seidel sweep shrinks the residual
    // only by 0.64.
    let system = feedthrough_loop("0.8");
    let constant = IterativeOptions {
        acceleration: Acceleration::Constant,
        ..IterativeOptions::DEFAULT
    };
    let options = |iterative_options| Options {
        max_init_iterations: 1000,
        ..iterative(0.1, iterative_options)
    };
    let (aitken_p, aitken) = run_counted(&system, &options(IterativeOptions::DEFAULT));
    let (plain_p, plain) = run_counted(&system, &options(constant));
    assert!(
        aitken.iterations * 4 < plain.iterations,
        "Aitken {aitken:?}, constant 1 {plain:?}"
    );
    assert!((aitken_p - plain_p).abs() < 1e-5, "{aitken_p} vs {plain_p}");
}

#[test]
fn the_iterative_coupling_stays_stable_where_explicit_jacobi_grows() {
    // The undamped oscillator at h = 0.1 over 20 s: explicit Jacobi multiplies the amplitude
    // by √(1 + h²) per step, the converged (implicit) coupling divides it.
    let system = oscillator();
    let amplitude = |options: &Options| {
        let results = run(&system, options).unwrap();
        let p = *results.column("p.y").unwrap().last().unwrap();
        let q = *results.column("q.y").unwrap().last().unwrap();
        p.hypot(q)
    };
    let explicit = Options {
        stop: 20.0,
        step: 0.1,
        ..Options::default()
    };
    let implicit = Options {
        stop: 20.0,
        ..iterative(0.1, IterativeOptions::DEFAULT)
    };
    assert!(amplitude(&explicit) > 2.0, "{}", amplitude(&explicit));
    assert!(amplitude(&implicit) < 0.5, "{}", amplitude(&implicit));
}

#[test]
fn a_slave_without_fmu_state_support_is_refused_by_name() {
    let mut system = oscillator();
    let q = system.component("q").unwrap();
    let cs = system.components[q].description.co_simulation.as_mut();
    cs.unwrap().can_get_and_set_fmu_state = None;
    let error = run(&system, &iterative(0.1, IterativeOptions::DEFAULT)).unwrap_err();
    let text = error.to_string();
    assert!(
        matches!(error, MasterError::Unsupported(_))
            && text.contains("component q")
            && text.contains("canGetAndSetFMUstate"),
        "{text}"
    );
}

#[test]
fn bad_options_are_refused_with_their_name() {
    for (options, name) in [
        (
            IterativeOptions {
                tolerance: 0.0,
                ..IterativeOptions::DEFAULT
            },
            "--tolerance = 0",
        ),
        (
            IterativeOptions {
                max_iterations: 0,
                ..IterativeOptions::DEFAULT
            },
            "--max-iterations = 0",
        ),
        (
            IterativeOptions {
                min_step: f64::NAN,
                ..IterativeOptions::DEFAULT
            },
            "--min-step = NaN",
        ),
    ] {
        let error = run(&oscillator(), &iterative(0.1, options))
            .unwrap_err()
            .to_string();
        assert!(error.contains(name), "{error}");
    }
}

#[test]
fn an_unconverged_step_at_the_floor_names_the_worst_input() {
    // Two sweeps cannot reach 1e-14, and the floor forbids halving.
    let options = IterativeOptions {
        tolerance: 1e-14,
        max_iterations: 2,
        min_step: 0.1,
        ..IterativeOptions::DEFAULT
    };
    let error = run(&oscillator(), &iterative(0.1, options)).unwrap_err();
    let MasterError::Failed { time, .. } = &error else {
        panic!("{error}");
    };
    assert_eq!(*time, 0.0);
    let text = error.to_string();
    assert!(
        text.contains("no convergence in 2 sweeps")
            && (text.contains("p.u") || text.contains("q.u")),
        "{text}"
    );
}

#[test]
fn a_discarded_step_is_covered_in_halves_down_to_the_floor() {
    let mut system = oscillator();
    system.set("q.max_step", "0.03", "test").unwrap();
    // Each step of 0.1 is rejected, then both of its halves: four quarters of 0.025.
    let (halved, stats) = run_counted(&system, &iterative(0.1, IterativeOptions::DEFAULT));
    assert_eq!(stats.rejected, 10 * 3, "{stats:?}");
    assert_eq!(stats.steps, 10 * 4, "{stats:?}");
    assert_eq!(stats.smallest_step, 0.025);
    // The same as stepping at 0.025 throughout (to the tolerance of the iteration).
    let (quarter, _) = run_counted(&oscillator(), &iterative(0.025, IterativeOptions::DEFAULT));
    assert!((halved - quarter).abs() < 1e-9, "{halved} vs {quarter}");
    // With the floor above the slave's limit the discard ends the run, and says so.
    let floor = IterativeOptions {
        min_step: 0.04,
        ..IterativeOptions::DEFAULT
    };
    let error = run(&system, &iterative(0.1, floor))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("discarded at --min-step 0.04") && error.contains("max_step = 0.03"),
        "{error}"
    );
}

/// The standard two-way crossing of the packaged units (road, truck_hs20, bridge_plate),
/// as the fmpy benchmark composes it.
fn two_way_crossing() -> System {
    use crate::support::{packaged_fmu, two_way};
    let mut system = two_way(
        &packaged_fmu("road"),
        &packaged_fmu("truck_hs20"),
        &packaged_fmu("bridge_plate"),
    );
    for (name, value) in [
        ("truck.speed", "20"),
        ("truck.x0", "0"),
        ("road.x_start", "-20"),
        ("road.length", "512"),
        ("road.samples", "4096"),
        ("bridge.zeta", "0.02"),
    ] {
        system.set(name, value, "test").unwrap();
    }
    system
}

/// Peak midspan deflection and iteration counts of the crossing over 2 s.
fn crossing_peak(options: &Options) -> (f64, Option<IterationStats>) {
    crossing_peak_of(two_way_crossing(), options)
}

fn crossing_peak_of(system: System, options: &Options) -> (f64, Option<IterationStats>) {
    let options = Options {
        stop: 2.0,
        record: orchestrator::master::Record::Variables(vec!["bridge.w_mon".into()]),
        ..options.clone()
    };
    let mut recorder = MemoryRecorder::default();
    let summary =
        orchestrator::master::run(&system, &options, &mut recorder, &mut |_, _| {}).unwrap();
    let peak = recorder
        .column("bridge.w_mon")
        .unwrap()
        .into_iter()
        .fold(0.0, f64::max);
    (peak, summary.iteration)
}

#[test]
fn the_real_two_way_crossing_converges_with_rollback_to_one_fixed_point() {
    let h = 0.005;
    let (converged, stats) = crossing_peak(&iterative(h, IterativeOptions::DEFAULT));
    let stats = stats.unwrap();
    assert_eq!((stats.steps, stats.rejected), (400, 0), "{stats:?}");
    assert!(stats.mean_iterations() > 2.0, "{stats:?}");
    // Both sweeps converge to the same point only if every unit's state restores exactly.
    let jacobi = IterativeOptions {
        sweep: Sweep::Jacobi,
        ..IterativeOptions::DEFAULT
    };
    let (jacobi_sweep, _) = crossing_peak(&iterative(h, jacobi));
    assert!(
        (jacobi_sweep - converged).abs() < 1e-5 * converged,
        "{jacobi_sweep} vs {converged}"
    );
    // Explicit and converged coupling err on opposite sides of the fine explicit answer.
    let explicit = |step| {
        crossing_peak(&Options {
            step,
            ..Options::default()
        })
        .0
    };
    let (coarse, fine) = (explicit(h), explicit(0.0005));
    assert!(
        coarse > fine && converged < fine,
        "explicit {coarse}, converged {converged}, fine {fine}"
    );
}

#[test]
fn on_a_light_deck_explicit_jacobi_diverges_and_the_iterative_coupling_does_not() {
    // A foot-bridge-light deck: 100 kg/m³ instead of concrete's 2400.
    let light = || {
        let mut system = two_way_crossing();
        system.set("bridge.rho", "100", "test").unwrap();
        system
    };
    let explicit = |step| {
        let options = Options {
            step,
            ..Options::default()
        };
        crossing_peak_of(light(), &options).0
    };
    let converged = |step| crossing_peak_of(light(), &iterative(step, IterativeOptions::DEFAULT)).0;
    let (fine, coarse) = (converged(0.001), converged(0.005));
    assert!((coarse - fine).abs() < 0.01 * fine, "{coarse} vs {fine}");
    let (explicit_fine, explicit_coarse) = (explicit(0.001), explicit(0.005));
    assert!(
        (explicit_fine - fine).abs() < 0.05 * fine,
        "{explicit_fine} vs {fine}"
    );
    assert!(explicit_coarse > 5.0 * fine, "{explicit_coarse} vs {fine}");
}
