//! The configuration space of `cosim study`: a short case (0.2 s simulated) of every deck
//! kind × every vehicle × every coupling, on the FMI 2.0 and the FMI 3.0 builds of the units.
//! No case may fail or panic, no recorded value may be NaN, and each vehicle must stand on
//! its weight at rest (the tire forces of the first row sum to the model's weight to 1e-6).

use bridge_study::plan::{CasePlan, peak_load_case, truck_case};
use bridge_study::runner::system_of;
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
            .map(|p| Vehicle::named(p.name())),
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
    let system = system_of(plan, fmu_dir).unwrap_or_else(|e| panic!("{}: {e:?}", plan.name));
    let options = Options {
        stop: 0.2,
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
                    let rows = run(&plan, &fmu_dir);
                    let tires: Vec<usize> = (0..rows.columns.len())
                        .filter(|&j| rows.columns[j].starts_with("truck.F_tire["))
                        .collect();
                    assert_eq!(tires.len(), model.wheels(), "{}", plan.name);
                    let at_rest: f64 = tires.iter().map(|&j| rows.rows[0][j]).sum();
                    assert!(
                        (at_rest / weight - 1.0).abs() < 1e-6,
                        "{} in {}: tires {at_rest} N at rest, weight {weight} N",
                        plan.name,
                        fmu_dir.display()
                    );
                    assert!(
                        rows.rows.iter().flatten().all(|v| !v.is_nan()),
                        "{}: NaN in {}",
                        plan.name,
                        fmu_dir.display()
                    );
                    ran += 1;
                }
                // Peak-load: the vehicle's static axle loads as constant moving loads.
                let axles: Vec<f64> = model.loads.forces.iter().step_by(2).copied().collect();
                let plan = peak_load_case(&config, 60.0, 1, &axles).unwrap();
                let rows = run(&plan, &fmu_dir);
                assert!(
                    rows.rows.iter().flatten().all(|v| v.is_finite()),
                    "{}",
                    plan.name
                );
                ran += 1;
            }
        }
    }
    assert_eq!(ran, 2 * 4 * 7 * 3);
}
