//! Benchmark: assembly, factorization and the lowest 20 modes of a ~10,000-DOF mesh of the
//! chapter VII T-beam deck (orthotropic plate, 60 × 40 BFS elements), then one crossing of a
//! moving load; wall times and peak resident memory (VmHWM of /proc/self/status).
//!
//! Run: `cargo run --release -p bridge-fe-model --example benchmark [nx ny modes] [tbeam]`
//! (`tbeam`: the detailed T-beam model, 6 DOFs per node, e.g. `40 40 20 tbeam` ≈ 10,000 DOFs).

use bridge_fe_model::{
    DeckModel, EigenSettings, FeParams, MovingLoadSolver, PointLoad, TBeamSection, lowest_modes,
};
use std::time::Instant;

fn peak_rss_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

fn main() {
    let tbeam = std::env::args().any(|a| a == "tbeam");
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let (nx, ny, modes) = match args[..] {
        [a, b, c] => (a, b, c),
        _ => (60, 40, 20),
    };
    let params = FeParams {
        nx,
        ny,
        modes,
        model: if tbeam {
            DeckModel::TBeam(TBeamSection::default())
        } else {
            DeckModel::OrthotropicPlate
        },
        ..FeParams::default()
    };
    println!(
        "rss at start: {:.1} MiB",
        peak_rss_mib().unwrap_or(f64::NAN)
    );

    let t = Instant::now();
    let (mesh, k, m) = params.assemble().unwrap();
    let t_asm = t.elapsed();
    println!(
        "mesh {nx} × {ny}: {} node DOFs, {} equations, K has {} stored entries",
        mesh.dof_count(),
        mesh.equation_count(),
        k.nonzeros()
    );
    let t = Instant::now();
    let chol = k.cholesky().unwrap();
    let t_chol = t.elapsed();
    let t = Instant::now();
    let mut b = vec![1.0; k.order()];
    chol.solve_in_place(&mut b);
    let t_solve = t.elapsed();
    let t = Instant::now();
    let pairs = lowest_modes(&k, &m, &chol, modes, &EigenSettings::default()).unwrap();
    let t_eig = t.elapsed();
    println!(
        "assembly {:.1} ms | Cholesky {:.1} ms | one solve {:.2} ms | {modes} modes {:.1} ms ({} passes of {} vectors)",
        t_asm.as_secs_f64() * 1e3,
        t_chol.as_secs_f64() * 1e3,
        t_solve.as_secs_f64() * 1e3,
        t_eig.as_secs_f64() * 1e3,
        pairs.iterations,
        (2 * modes).max(modes + 8),
    );
    let f: Vec<String> = pairs
        .values
        .iter()
        .map(|w2| format!("{:.3}", w2.sqrt() / (2.0 * std::f64::consts::PI)))
        .collect();
    println!("frequencies (Hz): {}", f.join(" "));
    println!(
        "peak rss after modes: {:.1} MiB",
        peak_rss_mib().unwrap_or(f64::NAN)
    );

    // The whole deck build through the public path, then a 3.5 s crossing at 1 ms.
    let t = Instant::now();
    let deck = bridge_fe_model::FeDeck::new(params).unwrap();
    let t_deck = t.elapsed();
    let (a, h) = (deck.params().deck.a, 1e-3);
    let v = a / 3.5;
    let mut s = MovingLoadSolver::new(deck, h).unwrap();
    let load = |i: usize| {
        let x = i as f64 * h * v;
        [
            PointLoad {
                x,
                y: 0.9,
                force: 7e4,
            },
            PointLoad {
                x,
                y: -0.9,
                force: 7e4,
            },
        ]
    };
    let t = Instant::now();
    let mut wmax: f64 = 0.0;
    for i in 0..3500 {
        s.step(h, &load(i), &load(i + 1)).unwrap();
        wmax = wmax.max(s.monitor_deflection());
    }
    let t_run = t.elapsed();
    println!(
        "FeDeck::new {:.1} ms | 3500 steps with 2 loads: {:.2} ms ({:.2} µs/step), max w_mon {:.3} mm",
        t_deck.as_secs_f64() * 1e3,
        t_run.as_secs_f64() * 1e3,
        t_run.as_secs_f64() * 1e6 / 3500.0,
        wmax * 1e3
    );
    println!(
        "peak rss at end: {:.1} MiB",
        peak_rss_mib().unwrap_or(f64::NAN)
    );
}
