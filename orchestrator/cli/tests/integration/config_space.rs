//! The configuration space of `cosim study`: a short case (0.2 s simulated) of every deck
//! kind × every vehicle × every coupling, on the FMI 2.0 and the FMI 3.0 builds of the units.
//! No case may fail or panic, no recorded value may be NaN, and each vehicle must stand on
//! its weight at rest (the tire forces of the first row sum to the model's weight to 1e-6).
//! Then whole crossings of every deck × vehicle check the physics: the crawl's deflection is
//! the static solution, a slow crossing of a smooth road has a small impact, and the tire
//! forces stay within stated bounds on the smooth and on the default road.

use bridge_study::plan::{CasePlan, moving_load_case, peak_load_case, truck_case};
use bridge_study::runner::system_of;
use bridge_study::static_reference::WheelLoads;
use bridge_study::traffic::Placed;
use bridge_study::vehicles::VehicleUnit;
use bridge_study::{BridgeKind, Coupling, StudyConfig, Vehicle};
use orchestrator::master::{self, MemoryRecorder, Options, Record};

use super::support::target_dir;

/// Every deck kind: the plate, the FE plate, the FE T-beam, the beam.
fn decks() -> Vec<bridge_study::Bridge> {
    let plate = bridge_study::Bridge::default();
    let mut fe_plate = plate.as_kind(BridgeKind::Fe);
    if let bridge_study::Bridge::Fe(fe) = &mut fe_plate {
        fe.model = bridge_study::bridges::FeModel::Plate;
    }
    vec![
        plate.clone(),
        fe_plate,
        plate.as_kind(BridgeKind::Fe),
        plate.as_kind(BridgeKind::Beam),
    ]
}

/// Every vehicle: the HS20 truck, every preset, and a user's own 4-axle vehicle given key by key.
fn vehicles() -> Vec<Vehicle> {
    let mut all = vec![Vehicle::default()];
    all.extend(
        bridge_study::vehicle::Preset::ALL
            .iter()
            .map(|p| Vehicle::named(p.name()).unwrap()),
    );
    all.push(Vehicle::Vehicle(VehicleUnit {
        axles: Some(4),
        m_body: Some(20e3),
        i_pitch: Some(1.5e5),
        i_roll: Some(2e4),
        axle_x: Some(vec![-3.0, 1.0, 2.3, 3.6]),
        track: Some(vec![2.0, 1.8, 1.8, 1.8]),
        m_axle: Some(vec![600.0, 900.0, 900.0, 900.0]),
        k_susp: Some(vec![3e5, 5e5, 5e5, 5e5]),
        c_susp: Some(vec![8e3, 1e4, 1e4, 1e4]),
        k_tire: Some(vec![1.6e6, 2e6, 2e6, 2e6]),
        c_tire: Some(vec![0.0; 4]),
        ..VehicleUnit::default()
    }));
    all
}

/// Run `plan` for 0.2 s on the units of `fmu_dir`; every column of every row.
fn run(plan: &CasePlan, fmu_dir: &std::path::Path) -> MemoryRecorder {
    run_for(plan, fmu_dir, 0.2)
}

/// Run `plan` until `stop` (s).
fn run_for(plan: &CasePlan, fmu_dir: &std::path::Path, stop: f64) -> MemoryRecorder {
    let system = system_of(plan, fmu_dir).unwrap_or_else(|e| panic!("{}: {e:?}", plan.name));
    let options = Options {
        stop,
        step: plan.step,
        record: Record::Variables(plan.record.clone()),
        ..Options::default()
    };
    let mut rows = MemoryRecorder::default();
    master::run(&system, &options, &mut rows, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{}: {e:#}", plan.name));
    rows
}

#[test]
fn every_deck_vehicle_and_coupling_runs_on_both_fmi_versions() {
    let mut ran = 0;
    for fmu_dir in [target_dir().join("fmu"), target_dir().join("fmu/fmi3")] {
        assert!(
            fmu_dir.join("vehicle.fmu").is_file(),
            "run `cargo fmu` first"
        );
        for bridge in decks() {
            for vehicle in vehicles() {
                let mut config = StudyConfig {
                    bridge: bridge.clone(),
                    vehicle: vehicle.clone(),
                    ..StudyConfig::default()
                };
                // The first axle 1 m before the deck: on it within the 0.2 s.
                config.road.approach = 1.0;
                config
                    .validate()
                    .unwrap_or_else(|e| panic!("{vehicle:?}: {e}"));
                let model = config.vehicle.model().unwrap();
                let weight: f64 = model.loads.forces.iter().sum();
                for coupling in [Coupling::TwoWay, Coupling::OneWay] {
                    let plan = truck_case(&config, coupling, 60.0, 1).unwrap();
                    let what = format!("{} in {}", plan.name, fmu_dir.display());
                    assert_stands_clean(&run(&plan, &fmu_dir), model.wheels(), weight, &what);
                    ran += 1;
                }
                // Peak-load: the vehicle's static axle loads as constant moving loads.
                assert_peak_load_runs(&config, &model.loads, &fmu_dir);
                ran += 1;
            }
        }
    }
    assert_eq!(ran, 2 * 4 * 7 * 3);
}

/// A run's tire forces (`wheels` of them) at rest sum to `weight` (to 1e-6), and no recorded
/// value is NaN.
fn assert_stands_clean(rows: &MemoryRecorder, wheels: usize, weight: f64, what: &str) {
    let tires: Vec<usize> = (0..rows.columns.len())
        .filter(|&j| rows.columns[j].contains(".F_tire["))
        .collect();
    assert_eq!(tires.len(), wheels, "{what}");
    let at_rest: f64 = tires.iter().map(|&j| rows.rows[0][j]).sum();
    assert!(
        (at_rest / weight - 1.0).abs() < 1e-6,
        "{what}: tires {at_rest} N at rest, weight {weight} N"
    );
    assert!(
        rows.rows.iter().flatten().all(|v| !v.is_nan()),
        "{what}: NaN"
    );
}

/// The peak-load case of `loads`' static axle loads (as constant moving loads) runs with
/// finite values.
fn assert_peak_load_runs(config: &StudyConfig, loads: &WheelLoads, fmu_dir: &std::path::Path) {
    let axles: Vec<f64> = loads.forces.iter().step_by(2).copied().collect();
    let plan = peak_load_case(config, 60.0, 1, &axles).unwrap();
    let rows = run(&plan, fmu_dir);
    assert!(
        rows.rows.iter().flatten().all(|v| v.is_finite()),
        "{}",
        plan.name
    );
}

/// The column of `name`.
fn col(rows: &MemoryRecorder, name: &str) -> usize {
    rows.columns.iter().position(|c| c == name).unwrap()
}

/// The largest monitor deflection of a run (m).
fn max_deflection(rows: &MemoryRecorder) -> f64 {
    let w = col(rows, "bridge.w_mon");
    rows.rows
        .iter()
        .map(|r| r[w])
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Every deck × vehicle as a configuration whose vehicle starts 1 m before the deck, with
/// its static wheel loads and their worst static deflection on the deck's own modes.
fn cases() -> Vec<(StudyConfig, WheelLoads, f64)> {
    let mut all = Vec::new();
    for bridge in decks() {
        for vehicle in vehicles() {
            let mut config = StudyConfig {
                bridge: bridge.clone(),
                vehicle,
                ..StudyConfig::default()
            };
            config.road.approach = 1.0;
            let loads = config.vehicle.model().unwrap().static_loads(0.0).unwrap();
            let reference = config.bridge.facts(&[&loads], &[]).unwrap().references[0];
            all.push((config, loads, reference.deflection));
        }
    }
    all
}

/// The smallest and the largest tire force of a run, each over its wheel's static load.
fn tire_ratios(rows: &MemoryRecorder, loads: &WheelLoads) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (i, &f) in loads.forces.iter().enumerate() {
        let j = col(rows, &format!("truck.F_tire[{}]", i + 1));
        for r in &rows.rows {
            (lo, hi) = (lo.min(r[j] / f), hi.max(r[j] / f));
        }
    }
    (lo, hi)
}

/// The deck's deflection under the crawl (the vehicle's static wheel loads as constant
/// loads at 5 mph, the study's own crawl case) equals its static solution to 0.5 %: the
/// crawl keeps a dynamic part of the order of Frýba's speed parameter v/(2·f1·L) (0.009 on
/// the plate, 0.012 on the FE T-beam) damped to a tenth by the entry of the axles one by one;
/// measured: at most +0.12 % (FE T-beam), the beam +0.002 %.
#[test]
fn the_crawl_deflects_every_deck_as_its_static_solution() {
    for fmu_dir in [target_dir().join("fmu"), target_dir().join("fmu/fmi3")] {
        for (config, loads, reference) in cases() {
            let crawl = moving_load_case(
                &config,
                "crawl".into(),
                std::slice::from_ref(&loads),
                config.crawl_mph,
            );
            let crawled = max_deflection(&run_for(&crawl, &fmu_dir, crawl.stop_time));
            let error = crawled / reference - 1.0;
            assert!(
                error.abs() < 5e-3,
                "{} under {:?} in {}: crawl {crawled} m, static {reference} m ({:+.3} %)",
                crawl.name,
                config.vehicle,
                fmu_dir.display(),
                100.0 * error
            );
        }
    }
}

/// On a smooth road (A = 1e-15 m³/cycle) at 10 mph, two-way, the impact is within 2 % and
/// every tire force within 5 % of its static load: the only excitation is the deck's own
/// deflection of a few millimetres, taken at v/(2·f1·L) ≈ 0.02. Measured: impacts −0.02 %
/// to +0.93 % (the FE T-beam and the light vehicles), tire forces 0.994 to 1.010 of static.
#[test]
fn on_a_smooth_road_at_low_speed_the_impact_is_small_and_tires_carry_their_loads() {
    let fmu_dir = target_dir().join("fmu");
    for (mut config, loads, reference) in cases() {
        config.road.roughness = 1e-15;
        let plan = truck_case(&config, Coupling::TwoWay, 10.0, 1).unwrap();
        let rows = run_for(&plan, &fmu_dir, plan.stop_time);
        let impact = max_deflection(&rows) / reference - 1.0;
        assert!(
            impact.abs() < 0.02,
            "{} with {:?}: impact {:+.3} %",
            plan.name,
            config.vehicle,
            100.0 * impact
        );
        let (lo, hi) = tire_ratios(&rows, &loads);
        assert!(
            lo > 0.95 && hi < 1.05,
            "{} with {:?}: tire forces {lo:.3} to {hi:.3} of static",
            plan.name,
            config.vehicle
        );
    }
}

/// On the default road (very good, A = 5e-6 m³/cycle) at 60 mph, crossing the whole deck
/// two-way after the study's 50 m approach, no wheel lifts off and none carries more than
/// twice its static load. Heavy vehicles' dynamic load coefficients (tire-force standard
/// deviation over the static load) are 0.05–0.3 on roads from good to poor (Cebon, Vehicle-
/// generated road damage: a review, Vehicle System Dynamics 18, 1989), so twice static is
/// more than three standard deviations above the worst. Measured: 0.31 to 1.63 of static
/// (the sprung mass, which has no unsprung mass to filter the road).
#[test]
fn on_the_default_road_no_tire_lifts_off_or_carries_twice_its_load() {
    let fmu_dir = target_dir().join("fmu");
    for (mut config, loads, _) in cases() {
        config.road.approach = StudyConfig::default().road.approach;
        let plan = truck_case(&config, Coupling::TwoWay, 60.0, 1).unwrap();
        let (lo, hi) = tire_ratios(&run_for(&plan, &fmu_dir, plan.stop_time), &loads);
        assert!(
            lo > 0.0 && hi <= 2.0,
            "{} with {:?}: tire forces {lo:.3} to {hi:.3} of static",
            plan.name,
            config.vehicle
        );
    }
}

/// `config` with `vehicles` as its `[[vehicles]]` (vehicle, lateral offset, x0).
fn with_vehicles(mut config: StudyConfig, vehicles: &[(Vehicle, f64, f64)]) -> StudyConfig {
    config.vehicles = vehicles
        .iter()
        .map(|(vehicle, lateral_offset, x0)| Placed {
            vehicle: vehicle.clone(),
            lateral_offset: *lateral_offset,
            x0: *x0,
            direction: bridge_study::traffic::Direction::Forward,
            speed_factor: 1.0,
        })
        .collect();
    config
}

/// Two vehicles on every deck kind, on both FMI builds: an HS20 truck in the left lane and a
/// half car 10 m behind it in the right one, each coupling; no failure, no NaN, their tire
/// forces at rest sum to their weights, each wheel on its own deck slot.
#[test]
fn two_vehicles_run_on_every_deck_and_both_fmi_versions() {
    for fmu_dir in [target_dir().join("fmu"), target_dir().join("fmu/fmi3")] {
        for bridge in decks() {
            let mut config = StudyConfig {
                bridge,
                ..StudyConfig::default()
            };
            config.road.approach = 11.0;
            let config = with_vehicles(
                config,
                &[
                    (Vehicle::default(), 1.8, 0.0),
                    (Vehicle::named("half_car").unwrap(), -1.8, -10.0),
                ],
            );
            config.validate().unwrap();
            let loads = config.group().unwrap().loads();
            let weight: f64 = loads.forces.iter().sum();
            for coupling in [Coupling::TwoWay, Coupling::OneWay] {
                let plan = truck_case(&config, coupling, 60.0, 1).unwrap();
                let slots = plan
                    .connections
                    .iter()
                    .filter(|c| c.to.0 == "bridge" && c.to.1.starts_with("F["))
                    .count();
                assert_eq!(slots, 10, "{}: 6 + 4 wheels on the deck's slots", plan.name);
                assert_stands_clean(&run(&plan, &fmu_dir), 10, weight, &plan.name);
            }
            assert_peak_load_runs(&config, &loads, &fmu_dir);
        }
    }
}

/// The monitor deflections of a one-way run.
fn deflections(config: &StudyConfig, stop: f64) -> Vec<f64> {
    deflections_of(config, Coupling::OneWay, stop)
}

/// The monitor deflections of a run coupled by `coupling`.
fn deflections_of(config: &StudyConfig, coupling: Coupling, stop: f64) -> Vec<f64> {
    let plan = truck_case(config, coupling, 60.0, 1).unwrap();
    let rows = run_for(&plan, &target_dir().join("fmu"), stop);
    let w = col(&rows, "bridge.w_mon");
    rows.rows.iter().map(|r| r[w]).collect()
}

/// Largest difference of two histories over the largest magnitude of the first.
fn misfit(expected: &[f64], got: &[f64]) -> f64 {
    let scale = expected.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = expected
        .iter()
        .zip(got)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    diff / scale
}

/// The deck is linear and, one-way, the tire forces do not see it: on a smooth road two HS20
/// trucks side by side give twice one truck's deflection (on the beam in one lane; on the
/// plate decks mirrored about the centre line, the monitor on it, so each gives the same),
/// and two following 20 m apart give the sum of each alone (both on the deck from 1.53 s), to
/// 1e-9 of the peak (measured: at most 2.8e-11, the FE T-beam's mesh being symmetric only to
/// rounding; following, 7.5e-13).
#[test]
fn two_vehicles_superpose_on_every_deck() {
    for bridge in decks() {
        let mut base = StudyConfig {
            bridge,
            ..StudyConfig::default()
        };
        // A = 1e-30 m³/cycle: the lanes' roads (their own seeds) differ by 1e-15 m; at 1e-15
        // they differ by 1e-7 m, which moves the tire forces by 3e-6 of their weight.
        base.road.roughness = 1e-30;
        base.road.approach = 21.0;
        let y = if base.bridge.width().is_some() {
            1.8
        } else {
            0.0
        };
        let hs20 = Vehicle::default();
        // 2.4 s: the first truck is on the deck from 0.78 s, the second from 1.53 s, and the
        // first's road (its own run's) ends at 2.42 s.
        let one = deflections(&with_vehicles(base.clone(), &[(hs20.clone(), y, 0.0)]), 2.4);
        let side = with_vehicles(
            base.clone(),
            &[(hs20.clone(), y, 0.0), (hs20.clone(), -y, 0.0)],
        );
        let pair = deflections(&side, 2.4);
        let twice: Vec<f64> = one.iter().map(|w| 2.0 * w).collect();
        let off = misfit(&twice, &pair);
        assert!(
            off < 1e-9,
            "{:?} side by side: misfit {off:e}",
            base.bridge.kind()
        );
        let behind = deflections(
            &with_vehicles(base.clone(), &[(hs20.clone(), y, -20.0)]),
            2.4,
        );
        let both = with_vehicles(
            base.clone(),
            &[(hs20.clone(), y, 0.0), (hs20.clone(), y, -20.0)],
        );
        let following = deflections(&both, 2.4);
        let sum: Vec<f64> = one.iter().zip(&behind).map(|(a, b)| a + b).collect();
        let off = misfit(&sum, &following);
        assert!(
            off < 1e-9,
            "{:?} following: misfit {off:e}",
            base.bridge.kind()
        );
    }
}

/// A continuous beam of two 30 m spans crossed by two HS20 trucks 15 m apart at 10 mph on a
/// smooth road, one-way: the hogging moment over the interior support and the sagging one at
/// mid-span 1 peak within 1 % of their static values at the group's worst positions (the
/// quasi-static limit; measured 1.00001 and 0.9997), through the FMU's mode-acceleration
/// outputs.
#[test]
fn a_continuous_beam_hogs_over_its_support_as_its_statics_say() {
    let mut config = StudyConfig {
        bridge: bridge_study::Bridge::Beam(bridge_study::bridges::BeamDeck {
            span: 30.0,
            spans: 2,
            ..Default::default()
        }),
        sections: vec![30.0, 15.0],
        ..StudyConfig::default()
    };
    config.road.roughness = 1e-30;
    config.road.approach = 1.0;
    let hs20 = Vehicle::default();
    let config = with_vehicles(config, &[(hs20.clone(), 0.0, 0.0), (hs20, 0.0, -15.0)]);
    config.validate().unwrap();
    let loads = config.group().unwrap().loads();
    let facts = config
        .bridge
        .facts(&[&loads], &config.effect_points())
        .unwrap();
    let (support, mid) = (facts.effects[1], facts.effects[2]);
    assert!(
        support.moment < 0.0 && mid.moment > 0.0,
        "{support:?} {mid:?}"
    );
    let plan = truck_case(&config, Coupling::OneWay, 10.0, 1).unwrap();
    let rows = run_for(&plan, &target_dir().join("fmu"), plan.stop_time);
    for (column, reference) in [
        ("bridge.M_sec[1]", support.moment),
        ("bridge.M_sec[2]", mid.moment),
    ] {
        let j = col(&rows, column);
        let peak = rows.rows.iter().fold(0.0f64, |m, r| m.max(r[j].abs()));
        let factor = peak / reference.abs();
        assert!(
            (factor - 1.0).abs() < 0.01,
            "{column}: {peak} vs {reference} ({factor})"
        );
    }
}

/// Two-way on the default rough road, two HS20 trucks following 20 m apart on the beam
/// interact through the deck: the second rides on the deflection the first makes, so their
/// response is not the sum of each alone (every run on the pair's road window, so that each
/// truck meets the same profile; the smooth road's following runs above superpose to 1e-9,
/// so what differs is the interaction). Measured: 3.8e-2 of the peak, the default beam being
/// light for its 34 m span.
#[test]
fn following_vehicles_interact_through_the_deck_on_a_rough_road() {
    let mut base = StudyConfig {
        bridge: StudyConfig::default()
            .bridge
            .as_kind(bridge_study::BridgeKind::Beam),
        ..StudyConfig::default()
    };
    base.road.approach = 21.0;
    let hs20 = Vehicle::default();
    let pair = truck_case(
        &with_vehicles(
            base.clone(),
            &[(hs20.clone(), 0.0, 0.0), (hs20.clone(), 0.0, -20.0)],
        ),
        Coupling::TwoWay,
        60.0,
        1,
    )
    .unwrap();
    let road = pair.components[0].parameters.clone();
    let run = |plan: &CasePlan| {
        let mut plan = plan.clone();
        for c in plan.components.iter_mut().filter(|c| c.fmu == "road") {
            c.parameters = road.clone();
        }
        // Both trucks on the deck from 1.53 s to 2.38 s.
        let rows = run_for(&plan, &target_dir().join("fmu"), 3.0);
        let w = col(&rows, "bridge.w_mon");
        rows.rows.iter().map(|r| r[w]).collect::<Vec<f64>>()
    };
    let alone = |x0: f64| {
        let config = with_vehicles(base.clone(), &[(hs20.clone(), 0.0, x0)]);
        run(&truck_case(&config, Coupling::TwoWay, 60.0, 1).unwrap())
    };
    let sum: Vec<f64> = alone(0.0)
        .iter()
        .zip(&alone(-20.0))
        .map(|(a, b)| a + b)
        .collect();
    let off = misfit(&sum, &run(&pair));
    eprintln!("two-way following on the rough road: misfit {off:e} of the peak");
    assert!((1e-3..0.2).contains(&off), "misfit {off:e}");
}
