//! The master's coupling logic against the in-process mock (no FMU built): exact time grid,
//! convergence of Jacobi and Gauss–Seidel at first order, initialization through chains and
//! loops, a failing slave leaving marked partial results, the algorithm registry (the
//! iterative coupling has its own tests, `iterative.rs`). Two
//! tests run the packaged `faulty` FMU: the mock agrees with it, and a failing FMU step is
//! named in the partial results.

use orchestrator::master::{
    self, ALGORITHMS, AlgorithmEntry, AlgorithmSettings, MasterError, MemoryRecorder, Options,
    Record, step_count,
};
use orchestrator::results::CsvRecorder;
use orchestrator::ssp::System;

use crate::mock;
use crate::packaged::{faulty_oscillator, oscillator_of};

pub(crate) fn algorithm(name: &str) -> &'static AlgorithmEntry {
    master::algorithm(name).unwrap_or_else(|| panic!("{name} is registered"))
}

pub(crate) fn oscillator() -> System {
    oscillator_of(&mock::add)
}

/// The mock oscillator with `name = value`, run in steps of 0.1 s to its failure: the error
/// and what was recorded.
fn failed_run(name: &str, value: &str) -> (MasterError, MemoryRecorder) {
    let mut system = oscillator();
    system.set(name, value, "test").unwrap();
    let options = Options {
        step: 0.1,
        ..Options::default()
    };
    let mut recorder = MemoryRecorder::default();
    let error = mock::run(&system, &options, &mut recorder).unwrap_err();
    (error, recorder)
}

pub(crate) fn run(system: &System, options: &Options) -> Result<MemoryRecorder, MasterError> {
    let mut recorder = MemoryRecorder::default();
    mock::run(system, options, &mut recorder)?;
    Ok(recorder)
}

pub(crate) fn final_p(system: &System, algorithm: &'static AlgorithmEntry, step: f64) -> f64 {
    let options = Options {
        stop: 1.0,
        step,
        algorithm,
        ..Options::default()
    };
    let results = run(system, &options).unwrap();
    assert_eq!(
        results.times.last(),
        Some(&1.0),
        "lands exactly on the stop time"
    );
    assert_eq!(results.times.len() as f64, 1.0 / step + 1.0);
    *results.column("p.y").unwrap().last().unwrap()
}

#[test]
fn jacobi_and_gauss_seidel_converge_at_first_order_to_the_same_answer() {
    let system = oscillator();
    let exact = 1.0f64.cos();
    let steps = [0.01, 0.005, 0.0025];
    let mut previous_gap = f64::INFINITY;
    for name in ["jacobi", "gauss-seidel"] {
        let errors: Vec<f64> = steps
            .iter()
            .map(|&h| (final_p(&system, algorithm(name), h) - exact).abs())
            .collect();
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!(
                (0.9..1.1).contains(&order),
                "{name}: errors {errors:?}, observed order {order}"
            );
        }
    }
    for &h in &steps {
        let gap = (final_p(&system, algorithm("jacobi"), h)
            - final_p(&system, algorithm("gauss-seidel"), h))
        .abs();
        assert!(
            gap < previous_gap,
            "the two masters approach each other: {gap} at h = {h}"
        );
        previous_gap = gap;
    }
}

#[test]
fn parallel_jacobi_gives_identical_results() {
    let system = oscillator();
    let serial = Options {
        step: 0.01,
        ..Options::default()
    };
    let parallel = Options {
        settings: AlgorithmSettings {
            parallel: true,
            ..AlgorithmSettings::default()
        },
        ..serial.clone()
    };
    assert_eq!(
        run(&system, &serial).unwrap(),
        run(&system, &parallel).unwrap()
    );
}

#[test]
fn stop_time_must_be_a_whole_number_of_steps() {
    assert_eq!(step_count(0.0, 1.0, 0.1).unwrap(), 10);
    assert_eq!(step_count(0.0, 3.5, 0.001).unwrap(), 3500);
    assert!(matches!(
        step_count(0.0, 1.0, 0.3),
        Err(MasterError::StopNotOnGrid { .. })
    ));
    assert!(matches!(
        step_count(0.0, 1.0, 0.0),
        Err(MasterError::BadStep { .. })
    ));
    assert!(matches!(
        step_count(1.0, 1.0, 0.1),
        Err(MasterError::BadInterval { .. })
    ));
    let options = Options {
        stop: 1.0,
        step: 0.3,
        ..Options::default()
    };
    let error = run(&oscillator(), &options).unwrap_err().to_string();
    assert!(error.contains("not a whole number"), "{error}");
}

#[test]
fn step_counts_are_bounded() {
    assert_eq!(step_count(0.0, 1e6, 1e-3).unwrap(), 1_000_000_000);
    for (stop, step) in [(1e300, 1e-300), (1e300, 1.0), (1e7, 1e-3)] {
        let error = step_count(0.0, stop, step).unwrap_err();
        assert!(
            matches!(
                error,
                MasterError::TooManySteps {
                    limit: 1_000_000_000,
                    ..
                }
            ),
            "{error}"
        );
        assert!(
            error.to_string().contains("MAX_STEPS = 1000000000"),
            "{error}"
        );
    }
}

#[test]
fn recording_every_n_steps_keeps_the_first_and_last_rows() {
    let options = Options {
        stop: 1.0,
        step: 0.01,
        every: 30,
        record: Record::Variables(vec!["q.x".into(), "p.y".into()]),
        ..Options::default()
    };
    let results = run(&oscillator(), &options).unwrap();
    assert_eq!(results.columns, ["q.x", "p.y"]);
    assert_eq!(results.times.len(), 5, "{:?}", results.times);
    assert_eq!(results.times[0], 0.0);
    assert_eq!(results.times[4], 1.0);
    assert_eq!(
        results.rows[0],
        vec![0.0, 1.0],
        "values at t0 after initialization"
    );
}

#[test]
fn gauss_seidel_order_is_checked() {
    let system = oscillator();
    for (order, message) in [
        (vec!["p"], "\"q\" is missing"),
        (vec!["p", "p"], "named twice"),
        (vec!["p", "r"], "no component named \"r\""),
    ] {
        let options = Options {
            algorithm: algorithm("gauss-seidel"),
            settings: AlgorithmSettings {
                order: Some(order.into_iter().map(String::from).collect()),
                ..AlgorithmSettings::default()
            },
            step: 0.1,
            ..Options::default()
        };
        let error = run(&system, &options).unwrap_err().to_string();
        assert!(error.contains(message), "{error}");
    }
}

/// Two units with feedthrough d in a loop: y = x + d·u on both sides.
pub(crate) fn feedthrough_loop(d: &str) -> System {
    let mut system = oscillator();
    system.set("p.d", d, "test").unwrap();
    system.set("q.d", d, "test").unwrap();
    system
}

#[test]
fn initialization_settles_a_contracting_loop_and_refuses_a_divergent_one() {
    let options = Options {
        stop: 0.1,
        step: 0.1,
        ..Options::default()
    };
    // y_p = 1 + 0.5 y_q, y_q = 0.5 y_p  →  y_p = 4/3.
    let results = run(&feedthrough_loop("0.5"), &options).unwrap();
    let y = results.column("p.y").unwrap()[0];
    assert!((y - 4.0 / 3.0).abs() < 1e-10, "{y}");
    let error = run(&feedthrough_loop("2"), &options).unwrap_err();
    let MasterError::AlgebraicLoop { inputs, .. } = &error else {
        panic!("{error}");
    };
    assert!(inputs.contains(&"p.u".to_owned()), "{error}");
}

#[test]
fn a_failing_fmu_step_leaves_marked_partial_results() {
    let mut system = faulty_oscillator();
    system.set("q.fail_at", "0.35", "test").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    let mut csv = CsvRecorder::create(&path).unwrap();
    let options = Options {
        stop: 1.0,
        step: 0.1,
        ..Options::default()
    };
    let error = master::run(&system, &options, &mut csv, &mut |_, _| {}).unwrap_err();
    let MasterError::Failed { time, .. } = &error else {
        panic!("{error}");
    };
    assert!((time - 0.3).abs() < 1e-12, "{error}");
    let text = error.to_string();
    assert!(
        text.contains("fmi2DoStep") && text.contains("fmi2Error") && text.contains("q"),
        "{text}"
    );
    drop(csv);
    let written = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = written.lines().collect();
    assert_eq!(lines[0], "time,p.y,q.y");
    assert_eq!(lines.len(), 1 + 4 + 1, "{written}");
    assert!(
        lines[4].starts_with("0.30000000000000004,") || lines[4].starts_with("0.3,"),
        "{written}"
    );
    let last = lines.last().unwrap();
    assert!(
        last.starts_with("# INCOMPLETE: ") && last.ends_with("at t = 0.30000000000000004"),
        "{last}"
    );
}

#[test]
fn gauss_seidel_follows_the_connection_graph_not_the_document() {
    // q is first in the document but fed by p, so the graph order is p, q.
    let mut system = System::new("chain");
    mock::add(&mut system, "q");
    mock::add(&mut system, "p");
    system.connect("p.y", "q.u").unwrap();
    system.declare(0, "y", "test").unwrap();
    system.set("p.x0", "1", "test").unwrap();
    let options = |order: Option<[&str; 2]>| Options {
        stop: 0.5,
        step: 0.1,
        algorithm: algorithm("gauss-seidel"),
        settings: AlgorithmSettings {
            order: order.map(|o| o.iter().map(|s| s.to_string()).collect()),
            ..AlgorithmSettings::default()
        },
        ..Options::default()
    };
    let graph = run(&system, &options(None)).unwrap();
    assert_eq!(graph, run(&system, &options(Some(["p", "q"]))).unwrap());
    assert_ne!(graph, run(&system, &options(Some(["q", "p"]))).unwrap());
    // Against the wrong order, Jacobi agrees: q sees p's previous output either way.
    let jacobi = Options {
        algorithm: algorithm("jacobi"),
        ..options(None)
    };
    assert_eq!(
        run(&system, &jacobi).unwrap(),
        run(&system, &options(Some(["q", "p"]))).unwrap()
    );
}

#[test]
fn fmpy_initialization_feeds_zero_first() {
    let system = oscillator();
    let options = Options {
        stop: 0.1,
        step: 0.1,
        fmpy_initialization: true,
        ..Options::default()
    };
    let results = run(&system, &options).unwrap();
    // q starts at 0 with input 0 instead of p's 1: it stays at 0 over the first step.
    assert_eq!(results.column("q.y").unwrap(), vec![0.0, 0.0]);
    let normal = run(
        &system,
        &Options {
            fmpy_initialization: false,
            ..options
        },
    )
    .unwrap();
    assert!(normal.column("q.y").unwrap()[1] < -0.09);
}

#[test]
fn the_mock_steps_like_the_faulty_fmu() {
    let fmu = faulty_oscillator();
    for name in ["jacobi", "gauss-seidel"] {
        let options = Options {
            step: 0.01,
            algorithm: algorithm(name),
            ..Options::default()
        };
        let mut on_fmu = MemoryRecorder::default();
        master::run(&fmu, &options, &mut on_fmu, &mut |_, _| {}).unwrap();
        assert_eq!(run(&oscillator(), &options).unwrap(), on_fmu, "{name}");
    }
}

#[test]
fn a_failing_mock_step_stops_the_run_at_its_time() {
    let (error, recorder) = failed_run("q.fail_at", "0.35");
    let MasterError::Failed { time, .. } = &error else {
        panic!("{error}");
    };
    assert!((time - 0.3).abs() < 1e-12, "{error}");
    assert_eq!(recorder.rows.len(), 4, "t = 0 and three steps");
    let (reason, at) = recorder.incomplete.expect("marked incomplete");
    assert!(
        reason.contains("q: fmi2DoStep returned fmi2Error"),
        "{reason}"
    );
    assert_eq!(at, *time);
}

#[test]
fn the_registry_lists_each_algorithm_once_with_help() {
    let names: Vec<&str> = ALGORITHMS.iter().map(|a| a.name).collect();
    assert_eq!(names, ["jacobi", "gauss-seidel", "iterative"]);
    assert!(ALGORITHMS.iter().all(|a| !a.help.is_empty()));
    assert!(master::algorithm("newton").is_none());
    assert_eq!(Options::default().algorithm.name, "jacobi");
}
#[test]
fn a_non_finite_output_stops_the_run_naming_the_unit_that_produced_it() {
    // p grows as e^(7000 t): 1e304 after the first step of 0.1, inf after the second. q
    // receives it only through the exchange, so the producer p is the one named.
    let (error, recorder) = failed_run("p.a", "7000");
    let MasterError::Failed { time, error: cause } = &error else {
        panic!("{error}");
    };
    assert!((time - 0.1).abs() < 1e-12, "{error}");
    assert!(
        matches!(cause, orchestrator::master::StepError::NonFinite { component, variable, value }
            if component == "p" && variable == "y" && value.is_infinite()),
        "{error}"
    );
    assert_eq!(recorder.rows.len(), 2, "t = 0 and the last finite step");
    assert!(recorder.rows.iter().flatten().all(|v| v.is_finite()));
    let (reason, at) = recorder.incomplete.expect("marked incomplete");
    assert!(reason.contains("p.y = inf"), "{reason}");
    assert_eq!(at, *time);
}
