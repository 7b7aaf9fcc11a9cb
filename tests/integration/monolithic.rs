//! The monolithic reference of the standard two-way crossing (`cross_checks::monolithic`):
//! its own integration error, and that explicit Jacobi of the packaged units converges to it.

use cross_checks::monolithic::{self, Crossing};
use orchestrator::master::Options;

/// Halving RK4's step changes the peak midspan deflection by less than 1e-5 relative and the
/// tire forces by less than 1e-5 of the largest: the reference's own error is far below the
/// 0.01 % the coupling errors are quoted to.
#[test]
fn monolithic_reference_converges() {
    let c = Crossing::STANDARD;
    let coarse = monolithic::run(&c, 0.1e-3, 0.5e-3).unwrap();
    let fine = monolithic::run(&c, 0.05e-3, 0.5e-3).unwrap();
    let (a, b) = (coarse.peak_on_grid(0.5e-3), fine.peak_on_grid(0.5e-3));
    println!("peak w_mon {a:.9e} (dt 0.1 ms), {b:.9e} (dt 0.05 ms)");
    assert!((a - b).abs() < 1e-5 * b, "{a} vs {b}");
    // A truck on a deck: 8–9 mm at midspan (the crossing of docs/coupling.md).
    assert!((8e-3..10e-3).contains(&b), "{b}");
    let scale = fine.f_tire.iter().flatten().fold(0.0f64, |m, &f| m.max(f));
    let worst = coarse
        .f_tire
        .iter()
        .flatten()
        .zip(fine.f_tire.iter().flatten())
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst < 1e-5 * scale, "{worst} of {scale}");
}

/// Explicit Jacobi of the packaged units converges to the monolithic answer at first order:
/// its peak error halves with the step (order 0.8–1.2), and the Richardson extrapolation of
/// 0.5 and 0.25 ms is within 0.005 % of the reference (measured 0.0005 %: the
/// second-order remainder at 0.25 ms).
#[test]
fn explicit_jacobi_converges_to_the_monolithic_reference() {
    let c = Crossing::STANDARD;
    let reference = monolithic::run(&c, 0.05e-3, 0.25e-3).unwrap();
    let dir = cross_checks::fmu_dir();
    cross_checks::packaged_fmu("truck_hs20");
    let peak = |step: f64| {
        let run = monolithic::cosimulate(
            &dir,
            &c,
            &Options {
                step,
                ..Options::default()
            },
        )
        .unwrap();
        ((), run.peak_error(&reference, step))
    };
    let (_, e1) = peak(1e-3);
    let (_, e2) = peak(0.5e-3);
    let (_, e4) = peak(0.25e-3);
    println!("Jacobi peak errors {e1:+.3e} {e2:+.3e} {e4:+.3e}");
    for (a, b) in [(e1, e2), (e2, e4)] {
        let order = (a / b).log2();
        assert!((0.8..1.2).contains(&order), "order {order}: {e1} {e2} {e4}");
    }
    // Richardson on the errors (each against the reference on its own grid).
    let extrapolated = 2.0 * e4 - e2;
    assert!(
        extrapolated.abs() < 2e-4,
        "Richardson error {extrapolated:e}"
    );
}

/// What the coupling benchmark (`examples/coupling_benchmark.rs`, the tables of docs/coupling.md) found,
/// pinned with margins: input derivatives make the iterative coupling and Gauss–Seidel second
/// order in the tire-force history (measured 2.4 and 1.7 between 2 and 5 ms; the road's kinks
/// every 6.25 ms keep them from a clean 2), the iterative coupling with input derivatives
/// meets the target at 5 ms (peak within 0.2 %: measured −0.16 %), and without them
/// the iterative coupling is first order (1.04).
#[test]
fn input_derivatives_make_the_coupling_second_order_against_the_reference() {
    let c = Crossing::STANDARD;
    let reference = monolithic::run(&c, 0.05e-3, 0.5e-3).unwrap();
    let dir = cross_checks::fmu_dir();
    cross_checks::packaged_fmu("truck_hs20");
    let errors = |name: &str, derivatives: bool, step: f64| {
        let options = Options {
            step,
            algorithm: orchestrator::master::algorithm(name).unwrap(),
            input_derivatives: derivatives,
            ..Options::default()
        };
        let run = monolithic::cosimulate(&dir, &c, &options).unwrap();
        (
            run.peak_error(&reference, step),
            run.tire_force_error(&reference, step),
        )
    };
    let order = |coarse: f64, fine: f64| (coarse / fine).ln() / 2.5f64.ln();
    for (name, derivatives, peak_limit, force_limit, orders) in [
        ("iterative", true, 2e-3, 6e-3, 1.8..3.0),
        ("gauss-seidel", true, 2e-3, 8e-3, 1.5..2.5),
        ("iterative", false, 2e-2, 4e-2, 0.8..1.2),
    ] {
        let (peak, force) = errors(name, derivatives, 5e-3);
        let (_, force_2) = errors(name, derivatives, 2e-3);
        let p = order(force, force_2);
        println!(
            "{name} (derivatives {derivatives}) at 5 ms: peak {:+.3} %, tire forces {:.3} %, \
             order {p:.2}",
            100.0 * peak,
            100.0 * force
        );
        assert!(
            peak.abs() < peak_limit,
            "{name} {derivatives}: peak error {peak}"
        );
        assert!(
            force < force_limit,
            "{name} {derivatives}: force error {force}"
        );
        assert!(orders.contains(&p), "{name} {derivatives}: order {p}");
    }
}
