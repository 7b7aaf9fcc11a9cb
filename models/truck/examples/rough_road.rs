//! Which of the dissertation's own choices reproduces its tables 2–5 (peak suspension and
//! tire-force increments of the HS20-44 on a very good and a good road, 15–50 mph)? Each
//! variant changes one choice of our model to the dissertation's and is run at every speed
//! of the tables over the same road seeds; the statistic is the tables' own, peak force over
//! the static force minus one.
//!
//! ```text
//! cargo run --release -p truck-model --example rough_road -- [--seeds N] [--threads N] [--only NAME]
//! ```
//!
//! Set-up (ours): road from white noise through the first-order recursive filter of ch. III
//! (σ² = Aλ/2), 256 m in 2048 intervals, one profile under both wheel tracks, A = 5e-6 (very
//! good) and 16e-6 m³/cycle (good; the same seed, so the same profile × 1.79); the truck at
//! rest in static equilibrium with its trailer axle on the first road point, running until
//! its steer axle reaches the last; communication step 1 ms, RK4 sub-step 0.25 ms. The
//! dissertation shows one road per roughness, so each table column is one realization: every
//! variant is run over 20 seeds and reported as seed-mean ± seed-std (its scatter as one
//! realization) and as its best single seed (smallest RMS difference from the table over the
//! eight speeds). With one road under both tracks left and right wheels have the same peak
//! (largest difference 0.0, relative), so per wheel and per axle (sum of both) give the same
//! increment; the tables' "% Impact" is `max F / F_static − 1` of Fsy1/Fty1 etc.
//!
//! # Result (20 seeds, 3520 runs, 2026-12-15)
//! Seed-mean ± seed-std averaged over the 8 speeds, then the table's mean over the speeds, in
//! %; "best" = RMS over the 8 speeds of the best seed against the table (points):
//!
//! ```text
//!                        steer susp  tractor susp trailer susp | steer tire  tractor tire trailer tire
//! very good (T2, T3)         32.7        60.8        43.4      |    31.5        47.4        28.3
//! ours                    26±3 (7.0)  29±2 (28.9) 31±2 (12.2)  | 29±2 (5.1)  29±2 (16.6)  30±2 (1.4)
//! frictionless            36±6 (4.3)  28±5 (30.9) 31±5 (11.8)  | 37±5 (3.7)  29±5 (17.7)  32±5 (4.8)
//! (1) lever, corrected    28±3 (6.0)  23±2 (37.2) 31±3 (12.3)  | 31±3 (4.8)  60±6 (20.1)  57±6 (27.1)
//! (1) lever, as printed   22±3 (9.6)  57±5 (4.7)  42±3 (3.0)   | 41±4 (7.9)  68±5 (17.1)  44±3 (12.9)
//! (2) Coulomb ±Fy         26±2 (7.0)  29±2 (29.1) 31±2 (12.6)  | 29±2 (4.8)  30±2 (16.8)  30±2 (1.1)
//! (3) staircase road      26±2 (7.0)  29±2 (29.1) 31±2 (12.3)  | 30±3 (4.9)  30±2 (16.0)  31±2 (1.9)
//! (3) steer at start      26±2 (7.0)  29±2 (28.9) 31±2 (12.4)  | 29±2 (5.6)  30±2 (16.6)  30±2 (1.4)
//! (4) unloaded start      102±4(66.7) 83±1 (21.8) 88±0 (44.2)  | 84±5 (48.0) 80±1 (31.1)  79±0 (50.3)
//! (2)+(4) Coulomb, RK4 4ms 21±2(10.4) 29±1 (31.6) 30±1 (12.4)  | 26±2 (6.0)  23±3 (22.7)  23±2 (4.1)
//! (1)-(4) combined        21±2 (10.1) 55±5 (8.0)  41±3 (4.4)   | 39±3 (8.0)  65±6 (12.7)  43±3 (12.5)
//! good (T4, T5)              61.4        68.5        49.3      |    59.3        58.5        22.8
//! ours                    36±4 (26.7) 38±3 (26.1) 41±4 (7.1)   | 41±4 (16.8) 38±3 (17.7)  39±3 (13.8)
//! frictionless            65±10 (8.1) 50±9 (16.6) 55±9 (6.3)   | 67±9 (9.2)  52±9 (11.9)  56±9 (28.5)
//! (1) lever, corrected    38±5 (24.1) 30±3 (36.1) 41±3 (6.7)   | 44±4 (16.8) 77±7 (19.2)  70±6 (43.8)
//! (1) lever, as printed   diverges: seed-mean 128–401, at 50 mph 788–2555 (best seeds 7–31)
//! (1)-(4) combined        35±5 (24.0) 82±10 (8.4) 60±6 (6.7)   | 56±6 (9.8)  97±11 (29.9) 60±6 (31.3)
//! ```
//! (2), (3) and the 4 ms step move ours on the good road by at most 4.3 points; the per-speed
//! seed-means of every variant follow in the example's output. Eq. 4.31's reported
//! force `K·U ± Fy` (spring and friction level, no damper) instead of the total suspension
//! force changes every bounded suspension column by 0.2–1.8 points (printed as separate rows).
//!
//! # Conclusion
//! **No choice and no combination of the dissertation's reproduces tables 2–5.** The nearest:
//! - **(1) the lever-ratio coupling as printed** is the only choice that reaches the two
//!   columns ours misses most, the tractor- and trailer-suspension increments of table 2
//!   (57 ± 5 % against 60.8 %, 42 ± 3 % against 43.4 %; best seeds 4.7 and 3.0 points RMS over
//!   the eight speeds, i.e. within one realization's scatter). In the same runs it misses the
//!   tires: tractor 68 ± 5 % against table 3's 47.4 % (best seed 17 points), trailer 44 ± 3 %
//!   against 28.3 %, and the steer suspension falls to 22 % against 32.7 %. It inverts the
//!   tables' order (there suspension > tire on the tractor axle, 61 > 47; here 57 < 68). On the
//!   good road it is unbounded: the printed model is not derived from an energy (K not
//!   symmetric; M⁻¹K has a complex pair, √λ/2π = 14.73 ± 0.82i Hz, which only the dampers keep
//!   from growing, slowest decay 0.027 1/s), and once wheels leave the road it gains energy
//!   (53 of 320 runs lift a wheel; at 50 mph the seed-means are 400–2600 %), while table 4
//!   shows 68 %.
//! - The corrected (symmetric) lever ratios move the tractor *tires* up (60 %) and its
//!   suspension down (23 %), the opposite of the tables.
//! - (2) the ±Fy law in the dynamics moves every column by less than 1 point against the
//!   elasto-plastic law; its RK4 at a 4 ms step (the largest with ωh ≤ 0.5) lowers the peaks by
//!   up to 7. (3) A held (staircase) road and the truck's placement move them by at most 2.1.
//!   (4) A run started from unloaded springs puts the drop into every peak: 80–102 %, flat in
//!   speed, every run lifts a wheel; the tables show nothing of that kind.
//! - Our own model (pivot, elasto-plastic friction) stays 18–32 points below the tractor
//!   columns and 19–26 below the good-road steer columns; its best single seeds are 28.9
//!   (T2 tractor) and 26.7 (T4 steer) points RMS away, so the gap is not one realization's
//!   luck. The trailer tire on the very good road (30 ± 2 % against 28.3 %, best seed 1.4) and
//!   the steer tire (29 against 31.5) agree.
//!
//! The friction locking offered earlier as the explanation does not hold: frictionless, the
//! tractor suspension is 28 % (ours 29 %) against 60.8 %.
//!
//! # Evidence that the tables hold errors
//! - Table 5's Fty5 kips column repeats table 3's digit for digit (20.37, 20.892, …) while its
//!   % column differs and does not follow from those kips (20.37/15.99 − 1 = 27.4 %, printed
//!   21.59 %); and it makes the trailer tire increment *smaller* on the good road (21.5–24.5 %)
//!   than on the very good one (25–32 %), unlike every other column of the tables and every
//!   bounded variant here (good road higher by 9–25 points; equal only with the unloaded
//!   start, where the drop sets both).
//! - Table 3's 40 and 45 mph steer rows are identical (5.378 kips, 34.79 %).
//! - Table 20 (ch. VII) gives the same tractor suspension increments (54–66 %) from a road 7.5
//!   times shorter and finer (34.3 m, λ = 0.0167 m) as table 2 (52–73 %): they hardly depend
//!   on the road, which points to the model (as the printed lever ratios' large tractor
//!   suspension peaks do) rather than to the roughness. (Not run here: the 34 m road.)
//! - **New erratum (eq. 4.2):** U_sy5,6 carry `−l5·(l8/l7)·θt1`, but the pivot lies l5 behind
//!   the tractor's centre, so its drop is `y_t1 − l5·θt1` and the term is `+l5·(l8/l7)·θt1`, the
//!   sign eq. 4.14 uses. Lagrange's equations of eq. 4.2 as printed have no static equilibrium
//!   (gravity loads the one motion the lever springs do not resist and the trailer falls along
//!   it at 0.94 g); the printed equations of motion have one, the tables' statics, but are not
//!   Lagrange's equations of any energy. Either way eq. 4.2 and 4.13–4.24 disagree, and the
//!   symmetric version does not give the tables either.

use std::error::Error;

use road_model::{RoadParams, RoadProfile};
use truck_model::{Coupling, Crossing, FrictionLaw, Start, TruckParams, cross};

/// 1 mph in m/s (exact: 1609.344 m / 3600 s).
const MPH: f64 = 0.44704;
/// Speeds of tables 2–5 (mph).
const SPEEDS_MPH: [f64; 8] = [15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0];
/// Our communication step (s).
const STEP: f64 = 1e-3;

/// The "% Impact" columns of one table: per speed, steer, tractor and trailer axle.
type ImpactTable = [[f64; 3]; 8];

/// Table 2 (suspension, very good road, A = 5e-6).
const TABLE_2: ImpactTable = [
    [25.90, 62.88, 42.76],
    [23.47, 55.74, 38.70],
    [28.91, 53.59, 42.37],
    [29.65, 73.31, 51.52],
    [33.02, 62.86, 40.75],
    [32.67, 51.64, 46.88],
    [44.71, 61.18, 43.69],
    [43.19, 65.22, 40.63],
];
/// Table 3 (tires, very good road).
const TABLE_3: ImpactTable = [
    [22.86, 50.08, 27.39],
    [21.85, 49.57, 30.66],
    [36.27, 46.67, 25.12],
    [25.59, 49.69, 25.34],
    [31.63, 41.80, 26.34],
    [34.79, 42.60, 28.49],
    [34.79, 47.40, 32.21],
    [44.21, 51.20, 30.98],
];
/// Table 4 (suspension, good road, A = 16e-6).
const TABLE_4: ImpactTable = [
    [37.95, 67.87, 44.56],
    [38.64, 60.70, 50.11],
    [56.81, 64.07, 43.32],
    [50.72, 66.39, 43.03],
    [77.95, 66.77, 47.88],
    [73.01, 75.07, 52.53],
    [63.95, 64.92, 54.15],
    [91.78, 81.98, 58.75],
];
/// Table 5 (tires, good road).
const TABLE_5: ImpactTable = [
    [48.27, 67.03, 21.59],
    [39.07, 55.64, 21.54],
    [57.89, 52.21, 22.67],
    [46.47, 50.06, 21.50],
    [78.84, 67.68, 23.01],
    [58.40, 58.95, 23.49],
    [64.11, 56.94, 24.45],
    [81.42, 59.38, 23.91],
];

/// How the road is sampled under a wheel.
#[derive(Clone, Copy, PartialEq)]
enum Sampling {
    /// Linear between the 2049 road points (the road model's own interpolation).
    Linear,
    /// Each point held until the next (a sampled signal fed to a simulation without
    /// interpolation): steps of σ = √(Aλ/2) every λ = 0.125 m.
    Staircase,
}

/// Where the truck stands at t = 0.
#[derive(Clone, Copy, PartialEq)]
enum Placement {
    /// Trailer axle on the first road point; the run ends when the steer axle reaches the last.
    TrailerAtStart,
    /// Steer axle on the first road point, the axles behind on level road (elevation 0, where
    /// the random walk starts); the run ends when the steer axle reaches the last point.
    SteerAtStart,
}

/// One variant: our model with one (or more) of the dissertation's choices.
#[derive(Clone)]
struct Variant {
    name: &'static str,
    what: &'static str,
    coupling: Coupling,
    friction_law: FrictionLaw,
    /// Leaf-spring friction levels × this (0 = frictionless dynamics).
    friction: f64,
    start: Start,
    sampling: Sampling,
    placement: Placement,
    /// Communication step = internal RK4 step (s); `None` = ours (1 ms, sub-step 0.25 ms).
    rk4_step: Option<f64>,
}

impl Variant {
    const OURS: Variant = Variant {
        name: "ours",
        what: "pivot, elasto-plastic friction, static start, linear road, RK4 0.25 ms",
        coupling: Coupling::Pivot,
        friction_law: FrictionLaw::ElastoPlastic,
        friction: 1.0,
        start: Start::StaticEquilibrium,
        sampling: Sampling::Linear,
        placement: Placement::TrailerAtStart,
        rk4_step: None,
    };
}

fn variants() -> Vec<Variant> {
    let o = Variant::OURS;
    vec![
        o.clone(),
        Variant {
            name: "frictionless",
            what: "ours without leaf-spring friction",
            friction: 0.0,
            ..o.clone()
        },
        Variant {
            name: "lever",
            what: "(1) eq. 4.2 lever ratios, sign errata corrected (symmetric)",
            coupling: Coupling::LeverRatio,
            ..o.clone()
        },
        Variant {
            name: "lever-printed",
            what: "(1) eq. 4.2 as printed, forces as eqs. 4.13-4.24 (K not symmetric)",
            coupling: Coupling::LeverRatioAsPrinted,
            ..o.clone()
        },
        Variant {
            name: "coulomb",
            what: "(2) ±Fy by the sign of U̇ in the dynamics (eqs. 4.13-4.24, 4.31)",
            friction_law: FrictionLaw::Coulomb,
            ..o.clone()
        },
        Variant {
            name: "staircase",
            what: "(3) road points held, not interpolated",
            sampling: Sampling::Staircase,
            ..o.clone()
        },
        Variant {
            name: "steer-at-start",
            what: "(3) steer axle on the first road point, axles behind on level road",
            placement: Placement::SteerAtStart,
            ..o.clone()
        },
        Variant {
            name: "unloaded-start",
            what: "(4) run started from q = 0 (springs unloaded): the drop is in the peaks",
            start: Start::Unloaded,
            placement: Placement::SteerAtStart,
            ..o.clone()
        },
        Variant {
            name: "coulomb-rk4-4ms",
            what: "(2)+(4) Coulomb law, RK4 at a 4 ms step (communication step too)",
            friction_law: FrictionLaw::Coulomb,
            rk4_step: Some(4e-3),
            ..o.clone()
        },
        Variant {
            name: "lever-printed-nofric",
            what: "(1) eq. 4.2 as printed, frictionless dynamics",
            coupling: Coupling::LeverRatioAsPrinted,
            friction: 0.0,
            ..o.clone()
        },
        Variant {
            name: "combined",
            what: "(1)-(4) lever as printed, Coulomb, staircase, steer at start, RK4 4 ms",
            coupling: Coupling::LeverRatioAsPrinted,
            friction_law: FrictionLaw::Coulomb,
            sampling: Sampling::Staircase,
            placement: Placement::SteerAtStart,
            rk4_step: Some(4e-3),
            ..o
        },
    ]
}

/// Road of roughness `roughness` from `seed`: the dissertation's generator (ch. III-b),
/// 256 m in 2048 intervals, one profile under both wheel tracks.
fn road(roughness: f64, seed: u64) -> Result<RoadProfile, Box<dyn Error + Send + Sync>> {
    Ok(RoadProfile::generate(&RoadParams {
        roughness,
        seed,
        // The rest is the dissertation's road: 256 m in 2048 intervals, the recursive
        // filter, one profile under both wheel tracks.
        ..RoadParams::default()
    })?)
}

/// One run of `variant` at `speed_mph` over `road`.
fn run(
    variant: &Variant,
    road: &RoadProfile,
    speed_mph: f64,
) -> Result<Crossing, Box<dyn Error + Send + Sync>> {
    let defaults = TruckParams::default();
    let x0 = match variant.placement {
        Placement::TrailerAtStart => defaults.l[0] + defaults.l[1],
        Placement::SteerAtStart => 0.0,
    };
    let speed = speed_mph * MPH;
    let h = variant.rk4_step.unwrap_or(STEP);
    let params = TruckParams {
        speed,
        x0,
        f_fric: defaults.f_fric.map(|f| f * variant.friction),
        coupling: variant.coupling,
        friction_law: variant.friction_law,
        start: variant.start,
        max_substep: variant.rk4_step.unwrap_or(defaults.max_substep),
        ..defaults
    };
    let duration = ((road.x_end() - x0) / speed / h).floor() * h - h;
    let z = road.samples(0)?;
    let lambda = road.spacing();
    let crossing = cross(params, h, duration, |wheel, x| {
        if x < road.x_start() {
            return Ok(0.0);
        }
        match variant.sampling {
            Sampling::Linear => road
                .wheel_elevation(wheel, x)
                .map_err(|e| -> Box<dyn Error + Send + Sync> { e.into() }),
            Sampling::Staircase => {
                let i = ((x - road.x_start()) / lambda).floor() as usize;
                Ok(z[i.min(z.len() - 1)])
            }
        }
    })?;
    Ok(crossing)
}

/// The four tables: label, road, dissertation values, increment per axle of one run.
type Pick = fn(&Crossing) -> [f64; 6];
struct Table {
    label: &'static str,
    road: usize,
    values: &'static ImpactTable,
    pick: Pick,
}

fn tables() -> [Table; 6] {
    [
        Table {
            label: "T2 susp, very good",
            road: 0,
            values: &TABLE_2,
            pick: Crossing::susp_increment,
        },
        Table {
            label: "T2 as eq.4.31 K·U±Fy",
            road: 0,
            values: &TABLE_2,
            pick: Crossing::susp_increment_eq431,
        },
        Table {
            label: "T3 tire, very good",
            road: 0,
            values: &TABLE_3,
            pick: Crossing::tire_increment,
        },
        Table {
            label: "T4 susp, good",
            road: 1,
            values: &TABLE_4,
            pick: Crossing::susp_increment,
        },
        Table {
            label: "T4 as eq.4.31 K·U±Fy",
            road: 1,
            values: &TABLE_4,
            pick: Crossing::susp_increment_eq431,
        },
        Table {
            label: "T5 tire, good",
            road: 1,
            values: &TABLE_5,
            pick: Crossing::tire_increment,
        },
    ]
}

/// Increment (%) of axle `axle` (its left wheel: both tracks are one road, checked below).
fn axle_pct(c: &Crossing, pick: Pick, axle: usize) -> f64 {
    100.0 * pick(c)[2 * axle]
}

fn main() -> Result<(), Box<dyn Error + Send + Sync>> {
    let mut seeds = 20u64;
    let mut threads = 2usize;
    let mut only: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--seeds" => seeds = value()?.parse()?,
            "--threads" => threads = value()?.parse()?,
            "--only" => only = Some(value()?),
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    let variants: Vec<Variant> = variants()
        .into_iter()
        .filter(|v| only.as_deref().is_none_or(|n| n == v.name))
        .collect();
    if variants.is_empty() {
        let names: Vec<&str> = self::variants().iter().map(|v| v.name).collect();
        let asked = only.unwrap_or_default();
        return Err(format!(
            "no variant named {asked:?}; the variants: {}",
            names.join(", ")
        )
        .into());
    }
    let roughness = [5e-6, 16e-6];
    let roads: Vec<Vec<RoadProfile>> = roughness
        .iter()
        .map(|&a| (0..seeds).map(|k| road(a, k)).collect::<Result<_, _>>())
        .collect::<Result<_, _>>()?;
    let ns = seeds as usize;
    let nv = SPEEDS_MPH.len();
    // Every (variant, road, speed, seed), shared out over the threads by index.
    let jobs: Vec<(usize, usize, usize, usize)> = (0..variants.len())
        .flat_map(|v| {
            (0..2).flat_map(move |r| (0..nv).flat_map(move |s| (0..ns).map(move |k| (v, r, s, k))))
        })
        .collect();
    let started = std::time::Instant::now();
    let threads = threads.max(1);
    let results: Vec<Crossing> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|w| {
                let (jobs, roads, variants) = (&jobs, &roads, &variants);
                scope.spawn(move || {
                    jobs.iter()
                        .enumerate()
                        .filter(|(j, _)| j % threads == w)
                        .map(|(j, &(v, r, s, k))| {
                            (j, run(&variants[v], &roads[r][k], SPEEDS_MPH[s]))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut all: Vec<_> = workers
            .into_iter()
            .flat_map(|w| w.join().expect("worker"))
            .collect();
        all.sort_by_key(|(j, _)| *j);
        all.into_iter()
            .map(|(_, r)| r)
            .collect::<Result<Vec<_>, _>>()
    })?;
    let at = |v: usize, r: usize, s: usize, k: usize| &results[((v * 2 + r) * nv + s) * ns + k];
    println!(
        "{} runs, {seeds} road seeds per (road, speed), in {:.0} s; increments in % of the static force",
        results.len(),
        started.elapsed().as_secs_f64()
    );
    let kip = 4448.2216;
    let c0 = at(0, 0, 0, 0);
    println!(
        "static (kips): F_susp {:.4} {:.4} {:.4}, F_tire {:.3} {:.3} {:.3} (tables: 2.9119 14.178 14.5579, 3.99 15.97 15.99)",
        c0.static_susp[0] / kip,
        c0.static_susp[2] / kip,
        c0.static_susp[4] / kip,
        c0.static_tire[0] / kip,
        c0.static_tire[2] / kip,
        c0.static_tire[4] / kip
    );
    let axles = ["steer", "tractor", "trailer"];
    let mut lr: f64 = 0.0;
    let mut lifted = vec![0usize; variants.len()];
    for (v, count) in lifted.iter_mut().enumerate() {
        for r in 0..2 {
            for s in 0..nv {
                for k in 0..ns {
                    let c = at(v, r, s, k);
                    for a in 0..3 {
                        let (l, rr) = (c.peak_tire[2 * a], c.peak_tire[2 * a + 1]);
                        lr = lr.max((l - rr).abs() / l);
                    }
                    if c.min_tire.contains(&0.0) {
                        *count += 1;
                    }
                }
            }
        }
    }
    println!("largest left/right difference of a peak tire force: {lr:.1e} (relative)");
    // Summary: per variant, table and axle, the mean over speeds of the seed-mean and the
    // best single seed (smallest RMS difference from the table over the 8 speeds).
    println!(
        "\nSUMMARY: seed-mean ± seed-std, averaged over the 8 speeds | table | best seed: RMS over speeds (seed)"
    );
    for (v, var) in variants.iter().enumerate() {
        println!(
            "\n[{}] {} — runs with a wheel off the road: {} of {}",
            var.name,
            var.what,
            lifted[v],
            16 * ns
        );
        for t in tables() {
            let mut line = format!("  {:<22}", t.label);
            for (a, axle) in axles.iter().enumerate() {
                let mean: f64 = (0..nv)
                    .map(|s| {
                        (0..ns)
                            .map(|k| axle_pct(at(v, t.road, s, k), t.pick, a))
                            .sum::<f64>()
                            / ns as f64
                    })
                    .sum::<f64>()
                    / nv as f64;
                let table: f64 = (0..nv).map(|s| t.values[s][a]).sum::<f64>() / nv as f64;
                // Scatter of one realization: std over seeds, averaged over the speeds.
                let std: f64 = (0..nv)
                    .map(|s| {
                        let x: Vec<f64> = (0..ns)
                            .map(|k| axle_pct(at(v, t.road, s, k), t.pick, a))
                            .collect();
                        let m = x.iter().sum::<f64>() / ns as f64;
                        (x.iter().map(|v| (v - m).powi(2)).sum::<f64>()
                            / (ns as f64 - 1.0).max(1.0))
                        .sqrt()
                    })
                    .sum::<f64>()
                    / nv as f64;
                let (best_k, best_rms) = (0..ns)
                    .map(|k| {
                        let ms = (0..nv)
                            .map(|s| {
                                (axle_pct(at(v, t.road, s, k), t.pick, a) - t.values[s][a]).powi(2)
                            })
                            .sum::<f64>()
                            / nv as f64;
                        (k, ms.sqrt())
                    })
                    .min_by(|x, y| x.1.total_cmp(&y.1))
                    .unwrap_or((0, f64::NAN));
                line += &format!(
                    " | {axle}: {mean:5.1}±{std:4.1} {table:5.1} {best_rms:4.1}({best_k:2})"
                );
            }
            println!("{line}");
        }
    }
    // Per speed: seed-mean of every variant next to the table, one block per table.
    for t in tables() {
        println!(
            "\n{} — seed-mean per speed (steer / tractor / trailer)",
            t.label
        );
        let mut head = format!("{:<20}", "variant");
        for mph in SPEEDS_MPH {
            head += &format!(" | {mph:>2.0} mph        ");
        }
        println!("{head}");
        let mut line = format!("{:<20}", "TABLE");
        for s in 0..nv {
            line += &format!(
                " | {:4.0} {:4.0} {:4.0}",
                t.values[s][0], t.values[s][1], t.values[s][2]
            );
        }
        println!("{line}");
        for (v, var) in variants.iter().enumerate() {
            let mut line = format!("{:<20}", var.name);
            for s in 0..nv {
                line += " |";
                for a in 0..3 {
                    let m = (0..ns)
                        .map(|k| axle_pct(at(v, t.road, s, k), t.pick, a))
                        .sum::<f64>()
                        / ns as f64;
                    line += &format!(" {m:4.0}");
                }
            }
            println!("{line}");
        }
    }
    Ok(())
}
