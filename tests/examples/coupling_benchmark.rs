//! The coupling benchmark of docs/coupling.md: every coupling algorithm of
//! `cosim` on the standard two-way crossing (road, truck_hs20 at 20 m/s, bridge_plate with
//! ζ = 0.02, 2 s), with and without input derivatives, at h = 0.5, 1, 2, 5, 10 ms, against the
//! monolithic reference (`cross_checks::monolithic`, RK4 at 0.05 ms); then the light deck
//! (100 kg/m³); then the wall-time ratio of the iterative coupling with input derivatives at
//! 5 ms to explicit Jacobi at the step that reaches the same accuracy, both measured here.
//!
//! `cargo fmu && cargo run --release -p cross-checks --example coupling_benchmark`
//! (a few minutes). Prints Markdown tables.

use anyhow::Result;
use cross_checks::monolithic::{self, CoRun, Crossing, Run};
use orchestrator::master::{Options, algorithm};

/// One coupling configuration.
struct Scheme {
    label: &'static str,
    algorithm: &'static str,
    derivatives: bool,
}

const SCHEMES: [Scheme; 6] = [
    Scheme {
        label: "jacobi",
        algorithm: "jacobi",
        derivatives: false,
    },
    Scheme {
        label: "gauss-seidel",
        algorithm: "gauss-seidel",
        derivatives: false,
    },
    Scheme {
        label: "iterative",
        algorithm: "iterative",
        derivatives: false,
    },
    Scheme {
        label: "jacobi + derivatives",
        algorithm: "jacobi",
        derivatives: true,
    },
    Scheme {
        label: "gauss-seidel + derivatives",
        algorithm: "gauss-seidel",
        derivatives: true,
    },
    Scheme {
        label: "iterative + derivatives",
        algorithm: "iterative",
        derivatives: true,
    },
];

const STEPS_MS: [f64; 5] = [0.5, 1.0, 2.0, 5.0, 10.0];

fn options(scheme: &Scheme, step: f64) -> Options {
    Options {
        step,
        algorithm: algorithm(scheme.algorithm).expect("registered"),
        input_derivatives: scheme.derivatives,
        ..Options::default()
    }
}

fn co(crossing: &Crossing, scheme: &Scheme, step: f64) -> Result<CoRun> {
    monolithic::cosimulate(&cross_checks::fmu_dir(), crossing, &options(scheme, step))
}

fn table(crossing: &Crossing, reference: &Run, schemes: &[&Scheme]) -> Result<()> {
    println!(
        "reference (monolithic RK4, dt = 0.05 ms) peak w_mon {:.4} mm",
        reference.peak_on_grid(0.5e-3) * 1e3
    );
    println!(
        "| coupling | h (ms) | peak w_mon (mm) | peak error | tire-force error | order (peak / force) | sweeps/step | stepping wall (s) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for scheme in schemes {
        let mut last: Option<(f64, f64)> = None;
        for &ms in &STEPS_MS {
            let h = ms * 1e-3;
            match co(crossing, scheme, h) {
                Ok(run) => {
                    let e = run.peak_error(reference, h);
                    let f = run.tire_force_error(reference, h);
                    let order = last.map_or(String::new(), |(le, lf)| {
                        let r = (ms / prev(ms)).ln();
                        format!(
                            "{:.2} / {:.2}",
                            (e.abs() / le.abs()).ln() / r,
                            (f / lf).ln() / r
                        )
                    });
                    println!(
                        "| {} | {ms} | {:.4} | {:+.3} % | {:.3} % | {order} | {:.2} | {:.3} |",
                        scheme.label,
                        run.peak() * 1e3,
                        100.0 * e,
                        100.0 * f,
                        run.sweeps,
                        run.wall
                    );
                    last = Some((e, f));
                }
                Err(error) => {
                    println!("| {} | {ms} | failed: {error:#} | | | | | |", scheme.label);
                    last = None;
                }
            }
        }
    }
    Ok(())
}

/// The step before `ms` in [`STEPS_MS`].
fn prev(ms: f64) -> f64 {
    let i = STEPS_MS
        .iter()
        .position(|&s| s == ms)
        .expect("a benchmark step");
    STEPS_MS[i.saturating_sub(1)]
}

fn main() -> Result<()> {
    cross_checks::packaged_fmu("truck_hs20");
    let standard = Crossing::STANDARD;
    let reference = monolithic::run(&standard, 0.05e-3, 0.05e-3)?;
    println!("## standard deck (2400 kg/m³)\n");
    table(&standard, &reference, &SCHEMES.iter().collect::<Vec<_>>())?;

    // The target: iterative + derivatives at 5 ms, against explicit Jacobi at the steps
    // that reach its accuracy (in the peak, and in the peak and the tire forces), walls and
    // their ratios measured in this one run.
    println!("\n## the same accuracy for less: wall times in one run\n");
    println!(
        "| coupling | h (ms) | peak error | tire-force error | stepping wall (s) | wall / iterative + derivatives at 5 ms |"
    );
    println!("|---|---|---|---|---|---|");
    let target = co(&standard, &SCHEMES[5], 5e-3)?;
    let (te, tf) = (
        target.peak_error(&reference, 5e-3).abs(),
        target.tire_force_error(&reference, 5e-3),
    );
    let row = |label: &str, h: f64, run: &CoRun| {
        println!(
            "| {label} | {} | {:.3} % | {:.3} % | {:.3} | {:.2} |",
            (h * 1e6).round() / 1e3,
            100.0 * run.peak_error(&reference, h).abs(),
            100.0 * run.tire_force_error(&reference, h),
            run.wall,
            run.wall / target.wall
        );
    };
    row(SCHEMES[5].label, 5e-3, &target);
    let gs = co(&standard, &SCHEMES[4], 5e-3)?;
    row(SCHEMES[4].label, 5e-3, &gs);
    let (mut peak_step, mut both_step) = (None, None);
    for us in [500.0, 250.0, 100.0, 50.0] {
        let h = us * 1e-6;
        let j = co(&standard, &SCHEMES[0], h)?;
        row(SCHEMES[0].label, h, &j);
        let (je, jf) = (
            j.peak_error(&reference, h).abs(),
            j.tire_force_error(&reference, h),
        );
        if je <= te && peak_step.is_none() {
            peak_step = Some((h, j.wall));
        }
        if je <= te && jf <= tf && both_step.is_none() {
            both_step = Some((h, j.wall));
        }
    }
    for (what, found) in [
        ("the peak", peak_step),
        ("the peak and the tire forces", both_step),
    ] {
        match found {
            Some((h, wall)) => println!(
                "\njacobi first as accurate in {what} at {} ms: wall ratio jacobi / iterative + derivatives = {:.2}",
                (h * 1e6).round() / 1e3,
                wall / target.wall
            ),
            None => println!("\njacobi is not as accurate in {what} down to 0.05 ms"),
        }
    }

    let light = Crossing::LIGHT;
    let light_reference = monolithic::run(&light, 0.05e-3, 0.5e-3)?;
    println!("\n## light deck (100 kg/m³)\n");
    table(
        &light,
        &light_reference,
        &[&SCHEMES[0], &SCHEMES[2], &SCHEMES[3], &SCHEMES[5]],
    )?;
    Ok(())
}
