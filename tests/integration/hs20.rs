//! How much the HS20-44's articulation and leaf-spring friction matter: the `vehicle` unit's
//! `hs20_rigid` preset (tractor and semitrailer as one rigid body, no friction) against the
//! `truck_hs20` model (the dissertation's articulated truck, appendix A, with and without its
//! leaf-spring friction) crossing the chapter VII T-beam deck (the orthotropic plate of the
//! study, 8 × 6 Levy modes), two-way coupled at 1 ms as the study runs it, on a smooth road and
//! on the study's very good road (A = 5e-6 m³/cycle, recursive filter, seed 0), at 40, 65 and
//! 90 mph from 20 m ahead of the deck.
//!
//! The crossing is the master's explicit exchange written out with the model crates the units
//! wrap: at each communication point the deck's deflection under each wheel (0 off the deck)
//! and the road give the contact elevations, the vehicle's tire forces on them (direct
//! feedthrough) load the deck, and both advance one step with their inputs held.
//! `cargo test --release -p cross-checks --test integration hs20 -- --nocapture` prints the
//! table docs/vbi.md quotes.

use bridge_plate_model::{Plate, PlateParams};
use deck_model::{MovingLoadSolver, PointLoad};
use road_model::{RoadParams, RoadProfile};
use truck_model::{Truck, TruckParams};
use us_customary::{KIP, MPH};
use vehicle_model::{Preset, Vehicle, WHEELS};

/// Communication step (s), the study's.
const STEP: f64 = 1e-3;
/// Steer axle's distance ahead of the deck at t = 0 (m).
const APPROACH: f64 = 20.0;
/// Speeds (mph).
const SPEEDS: [f64; 3] = [40.0, 65.0, 90.0];

/// The three HS20-44 models.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Model {
    /// `truck_hs20`: articulated, leaf-spring friction (the study's truck).
    Articulated,
    /// `truck_hs20` with every friction level 0.
    Frictionless,
    /// The `vehicle` unit's `hs20_rigid` preset.
    Rigid,
}

enum Rider {
    Truck(Box<Truck>),
    Vehicle(Box<Vehicle>),
}

impl Rider {
    fn new(model: Model, speed: f64) -> Self {
        match model {
            Model::Rigid => {
                let mut p = Preset::Hs20Rigid.params();
                p.speed = speed;
                p.x0 = -APPROACH;
                Rider::Vehicle(Box::new(Vehicle::new(p).unwrap()))
            }
            _ => {
                let mut p = TruckParams {
                    speed,
                    x0: -APPROACH,
                    ..TruckParams::default()
                };
                if model == Model::Frictionless {
                    p.f_fric = [0.0; 6];
                }
                Rider::Truck(Box::new(Truck::new(p).unwrap()))
            }
        }
    }

    /// Wheels 1..6: (x, y) at `t`.
    fn positions(&self, t: f64) -> ([f64; 6], [f64; 6]) {
        match self {
            Rider::Truck(truck) => truck.wheel_positions(t),
            Rider::Vehicle(v) => {
                let (x, y) = v.wheel_positions(t);
                (first6(&x), first6(&y))
            }
        }
    }

    fn tire_forces_on(&self, contact: &[f64; 6]) -> [f64; 6] {
        match self {
            Rider::Truck(truck) => truck.tire_forces_on(contact),
            Rider::Vehicle(v) => first6(&v.tire_forces_on(&wide(contact))),
        }
    }

    fn step(&mut self, t: f64, contact: &[f64; 6]) {
        match self {
            Rider::Truck(truck) => truck.step(t, STEP, contact).unwrap(),
            Rider::Vehicle(v) => v.step(t, STEP, &wide(contact)).unwrap(),
        }
    }
}

fn first6(a: &[f64; WHEELS]) -> [f64; 6] {
    std::array::from_fn(|i| a[i])
}

fn wide(a: &[f64; 6]) -> [f64; WHEELS] {
    std::array::from_fn(|i| if i < 6 { a[i] } else { 0.0 })
}

/// What one crossing gives.
#[derive(Debug, Clone, Copy)]
struct Outcome {
    /// Largest deflection at the deck centre (m).
    peak_w: f64,
    /// Static tire force of each axle's left wheel (N).
    static_tire: [f64; 3],
    /// Largest tire force of each axle's left wheel while it is on the deck (N).
    peak_tire: [f64; 3],
}

fn deck() -> MovingLoadSolver<Plate> {
    let plate = Plate::new(PlateParams {
        modes_m: 8,
        modes_n: 6,
        ..PlateParams::default()
    })
    .unwrap();
    MovingLoadSolver::new(plate, STEP).unwrap()
}

/// Road realizations averaged on the rough road.
const SEEDS: u64 = 5;

fn rough_road(seed: u64) -> RoadProfile {
    RoadProfile::generate(&RoadParams {
        x_start: -APPROACH - 30.0,
        length: 120.0,
        samples: 7200,
        seed,
        ..RoadParams::default()
    })
    .unwrap()
}

fn cross(model: Model, speed_mph: f64, road: Option<&RoadProfile>) -> Outcome {
    let speed = speed_mph * MPH;
    let mut rider = Rider::new(model, speed);
    let mut deck = deck();
    let a = deck.deck().params().a;
    let static_tire = {
        let f = rider.tire_forces_on(&[0.0; 6]);
        [f[0], f[2], f[4]]
    };
    let mut out = Outcome {
        peak_w: 0.0,
        static_tire,
        peak_tire: [0.0; 3],
    };
    let mut w = [0.0; 6];
    let mut t = 0.0;
    for k in 0.. {
        let (x, y) = rider.positions(t);
        if x[5] > a {
            break;
        }
        let mut loads: [PointLoad; 6] = std::array::from_fn(|i| PointLoad {
            x: x[i],
            y: y[i],
            force: 0.0,
        });
        deck.deflections_under(&loads, &mut w);
        let contact: [f64; 6] = std::array::from_fn(|i| {
            let z = road.map_or(0.0, |r| r.wheel_elevation(i + 1, x[i]).unwrap());
            z - w[i]
        });
        let f = rider.tire_forces_on(&contact);
        for (load, force) in loads.iter_mut().zip(f) {
            load.force = force;
        }
        out.peak_w = out.peak_w.max(deck.monitor_deflection());
        for axle in 0..3 {
            let i = 2 * axle;
            if (0.0..=a).contains(&x[i]) {
                out.peak_tire[axle] = out.peak_tire[axle].max(f[i]);
            }
        }
        rider.step(t, &contact);
        deck.step_constant(STEP, &loads).unwrap();
        t = (k + 1) as f64 * STEP;
    }
    out
}

/// Every model at every speed: `[model][speed]`, averaged over `roads` (the smooth road when
/// empty).
fn table(roads: &[RoadProfile]) -> [[Outcome; 3]; 3] {
    [Model::Articulated, Model::Frictionless, Model::Rigid].map(|m| {
        SPEEDS.map(|v| {
            if roads.is_empty() {
                return cross(m, v, None);
            }
            let runs: Vec<Outcome> = roads.iter().map(|r| cross(m, v, Some(r))).collect();
            let n = runs.len() as f64;
            Outcome {
                peak_w: runs.iter().map(|o| o.peak_w).sum::<f64>() / n,
                static_tire: runs[0].static_tire,
                peak_tire: std::array::from_fn(|k| {
                    runs.iter().map(|o| o.peak_tire[k]).sum::<f64>() / n
                }),
            }
        })
    })
}

fn print(title: &str, t: &[[Outcome; 3]; 3]) {
    eprintln!("{title}");
    eprintln!("model          mph  w_max (mm)  F_tire/static - 1 (%): steer  tractor  trailer");
    for (name, row) in ["articulated", "frictionless", "rigid preset"]
        .iter()
        .zip(t)
    {
        for (v, o) in SPEEDS.iter().zip(row) {
            let inc: Vec<String> = (0..3)
                .map(|k| format!("{:7.2}", 100.0 * (o.peak_tire[k] / o.static_tire[k] - 1.0)))
                .collect();
            eprintln!(
                "{name:13} {v:4.0}  {:9.3}   {}",
                o.peak_w * 1e3,
                inc.join("  ")
            );
        }
    }
}

/// What articulation and friction change, measured (the table of docs/vbi.md):
/// - **Statics.** The rigid preset's axle loads are 7.0/33.9/31.0 kips instead of the
///   truck's 8/32/32: three axles on one body are statically indeterminate, so the springs
///   share the load by their rates.
/// - **Smooth road** (the deck's own interaction only). Without friction the articulated
///   truck and the rigid body give the same peak centre deflection to 1.5 % (measured
///   ≤ 0.8 %): the articulation hardly matters. The leaf-spring friction lowers it at every
///   speed (measured 1.7–4.4 %): stuck springs make a stiffer, less responsive truck.
/// - **Very good road**, mean of 5 realizations. The three models' peak deflections agree
///   within 7 % of the articulated truck's (measured ≤ 5.1 %); the tire forces differ more:
///   the steer axle's peak dynamic increment is lowest with friction and articulation
///   (25–29 % against 30–44 % without friction and 37–47 % rigid).
#[test]
fn hs20_rigid_preset_against_truck_hs20_on_the_t_beam_deck() {
    let smooth = table(&[]);
    let roads: Vec<RoadProfile> = (0..SEEDS).map(rough_road).collect();
    let rough = table(&roads);
    print("smooth road", &smooth);
    print("very good road (A = 5e-6), mean of seeds 0-4", &rough);
    let [articulated, frictionless, rigid] = &smooth;
    // Statics: the truck's 8/32/32 kips per axle (±1 %: appendix A's masses), the rigid
    // preset's 7.0/33.9/31.0 kips (±0.1 kip).
    let axle = |o: &Outcome| o.static_tire.map(|f| 2.0 * f / KIP);
    for (got, want) in axle(&articulated[0]).iter().zip([8.0, 32.0, 32.0]) {
        assert!(
            (got / want - 1.0).abs() < 0.01,
            "truck statics {got} vs {want} kips"
        );
    }
    for (got, want) in axle(&rigid[0]).iter().zip([7.0, 33.9, 31.0]) {
        assert!(
            (got - want).abs() < 0.1,
            "rigid statics {got} vs {want} kips"
        );
    }
    for k in 0..SPEEDS.len() {
        let v = SPEEDS[k];
        let rel = |a: &Outcome, b: &Outcome| a.peak_w / b.peak_w - 1.0;
        let d = rel(&rigid[k], &frictionless[k]);
        assert!(d.abs() < 0.015, "{v} mph smooth: rigid vs frictionless {d}");
        let d = rel(&articulated[k], &frictionless[k]);
        assert!(d < 0.0, "{v} mph smooth: friction lowers the peak ({d})");
        for other in [&rough[1][k], &rough[2][k]] {
            let d = rel(other, &rough[0][k]);
            assert!(d.abs() < 0.07, "{v} mph rough: peak deflection {d} off");
        }
        let steer = |o: &Outcome| o.peak_tire[0] / o.static_tire[0] - 1.0;
        let a = steer(&rough[0][k]);
        for other in [&rough[1][k], &rough[2][k]] {
            assert!(
                steer(other) > a,
                "{v} mph rough: steer increment {} vs {a}",
                steer(other)
            );
        }
    }
}
