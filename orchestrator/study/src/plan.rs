//! The cases of the study as plain data: which units, which parameters, which wiring.
//!
//! The master turns each [`CasePlan`] into an SSP system (written to the output folder, so a
//! user can re-run any case in fmpy) and runs it; nothing here depends on the master. The
//! wiring is the standard system of DESIGN.md:
//! `truck.x[i]` → `road.x[i]` and `bridge.x[i]`; `truck.y[i]` → `bridge.y[i]`;
//! `road.z[i]` → `truck.z_road[i]`; `truck.F_tire[i]` → `bridge.F[i]`; and, two-way only,
//! `bridge.w[i]` → `truck.w_bridge[i]`. Constant moving loads (the dissertation's tables 14, 15
//! and its peak-load method) come from the `moving_loads` unit, wired to the bridge the same
//! way. The bridge's unit and parameters come from [`crate::Bridge`], the vehicle's from its
//! [`VehicleFacts`] (instance `truck` whatever the vehicle): the wiring has one row per wheel
//! the vehicle has.

use crate::static_reference::WheelLoads;
use crate::traffic::Group;
use crate::vehicles::VehicleFacts;
use crate::{Coupling, StudyConfig, StudyError};

/// A parameter value of an FMI variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// `fmi2Real`.
    Real(f64),
    /// `fmi2Integer`.
    Integer(i32),
    /// `fmi2Boolean`.
    Boolean(bool),
}

impl Value {
    /// A vehicle unit's parameter as a plan writes it.
    pub(crate) fn of(p: vehicle_api::Parameter) -> (String, Value) {
        let value = match p.integer {
            true => Value::Integer(p.value as i32),
            false => Value::Real(p.value),
        };
        (p.name, value)
    }
}

/// One unit instance of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Instance name in the system (`road`, `truck`, `bridge`, `loads`; `truck2`, … for the
    /// later vehicles of a group).
    pub name: String,
    /// Model identifier of the FMU (`target/fmu/<fmu>.fmu`).
    pub fmu: &'static str,
    /// Parameter values by FMI name.
    pub parameters: Vec<(String, Value)>,
}

/// A connection `from.0.from.1 → to.0.to.1`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Connection {
    /// Source component and output.
    pub from: (String, String),
    /// Destination component and input.
    pub to: (String, String),
}

/// One co-simulation to run.
#[derive(Debug, Clone, PartialEq)]
pub struct CasePlan {
    /// Unique file-name-safe name, e.g. `two-way_65mph_seed3`.
    pub name: String,
    /// Coupling, or `None` for a constant-load case of the dissertation's side studies.
    pub coupling: Option<Coupling>,
    /// Speed (mph).
    pub speed_mph: f64,
    /// Road realization, for cases with a road.
    pub seed: Option<u32>,
    /// The units.
    pub components: Vec<Component>,
    /// The wiring.
    pub connections: Vec<Connection>,
    /// Stop time (s), a whole number of steps.
    pub stop_time: f64,
    /// Communication step (s).
    pub step: f64,
    /// Variables to record (`component.variable`).
    pub record: Vec<String>,
}

/// Position of the first axle at t = 0: the approach ahead of the deck (m, deck from 0 to a).
fn start_position(config: &StudyConfig) -> f64 {
    -config.road.approach
}

/// Each wheel's offset from the study's start `x0` at t = 0 and its rate: `loads` moved from
/// the reference at 0 to the reference at `x0` ([`WheelLoads`]; the offset itself at rate 1).
fn from_start(loads: &WheelLoads, x0: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
    loads
        .offsets
        .iter()
        .zip(&loads.rates)
        .map(move |(&x, &r)| (x + (r - 1.0) * x0, r))
}

/// Stop time when the last wheel of `loads` has left the deck by 1 m in its direction, rounded
/// up to whole steps at the case's `speed`.
fn stop_time(config: &StudyConfig, loads: &WheelLoads, speed: f64) -> f64 {
    let (approach, length) = (config.road.approach, config.length());
    let distance = from_start(loads, start_position(config))
        .map(|(x, r)| match r > 0.0 {
            // Forward at rate 1 this is `approach + length + (its distance behind) + 1`.
            true => (approach + length - x + 1.0) / r,
            false => (x - approach + 1.0) / -r,
        })
        .fold(0.0, f64::max);
    let steps = (distance / speed / config.step).ceil();
    steps * config.step
}

/// The deck's load effects every case records: at the monitor point, then at each section.
pub fn effect_columns(config: &StudyConfig) -> Vec<String> {
    let mut columns: Vec<String> = ["w_mon", "M_mon", "V_mon", "a_mon"]
        .map(|v| format!("bridge.{v}"))
        .to_vec();
    for i in 1..=config.sections.len() {
        columns.extend(["w_sec", "M_sec", "V_sec", "a_sec"].map(|v| format!("bridge.{v}[{i}]")));
    }
    columns
}

pub(crate) fn bridge(config: &StudyConfig) -> Component {
    let mut parameters = config.bridge.parameters();
    // Sections at the monitor's y on a plate (a beam accepts y_sec and ignores it).
    let y = config.bridge.plate().map_or(0.0, |p| p.y_mon);
    for (i, &x) in config.sections.iter().enumerate() {
        parameters.push((format!("x_sec[{}]", i + 1), Value::Real(x)));
        parameters.push((format!("y_sec[{}]", i + 1), Value::Real(y)));
    }
    Component {
        name: "bridge".into(),
        fmu: config.bridge.fmu(),
        parameters,
    }
}

/// A vehicle as instance `name` at the run's speed and position.
pub(crate) fn truck(
    name: String,
    vehicle: &VehicleFacts,
    speed: f64,
    x0: f64,
    y0: f64,
) -> Component {
    let mut parameters = vehicle.parameters.clone();
    parameters.extend([
        ("speed".to_owned(), Value::Real(speed)),
        ("x0".to_owned(), Value::Real(x0)),
        ("y0".to_owned(), Value::Real(y0)),
    ]);
    Component {
        name,
        fmu: vehicle.fmu,
        parameters,
    }
}

pub(crate) fn link(from: &str, out: &str, to: &str, input: &str) -> Connection {
    Connection {
        from: (from.to_owned(), out.to_owned()),
        to: (to.to_owned(), input.to_owned()),
    }
}

/// Wire `wheels` loads of a source (a vehicle or `loads`) to the bridge's slots after
/// `base`: positions and forces.
pub(crate) fn loads_to_bridge(
    wheels: usize,
    source: &str,
    force: &str,
    base: usize,
) -> Vec<Connection> {
    (1..=wheels)
        .flat_map(|i| {
            let slot = base + i;
            [
                link(source, &format!("x[{i}]"), "bridge", &format!("x[{slot}]")),
                link(source, &format!("y[{i}]"), "bridge", &format!("y[{slot}]")),
                link(
                    source,
                    &format!("{force}[{i}]"),
                    "bridge",
                    &format!("F[{slot}]"),
                ),
            ]
        })
        .collect()
}

/// A case's system as its vehicles are wired in: the components, the connections of the
/// roads, the tires on the deck (after every road's), the recorded columns and the deck's
/// next free load slot; [`Wiring::finish`] adds the deck and makes the plan.
pub(crate) struct Wiring {
    coupling: Option<Coupling>,
    components: Vec<Component>,
    connections: Vec<Connection>,
    tires: Vec<Connection>,
    record: Vec<String>,
    base: usize,
}

impl Wiring {
    /// No vehicle yet, coupled by `coupling` (none: constant loads), recording the deck's
    /// effects.
    pub(crate) fn new(config: &StudyConfig, coupling: Option<Coupling>) -> Self {
        Self {
            coupling,
            components: Vec::new(),
            connections: Vec::new(),
            tires: Vec::new(),
            record: effect_columns(config),
            base: 0,
        }
    }

    /// Add vehicle unit `truck` of `wheels` wheels on its road unit `road`, its wheels on the
    /// deck's next load slots; record its tire and suspension forces and wheel positions.
    pub(crate) fn vehicle(&mut self, road: Component, truck: Component, wheels: usize) {
        let (r, t, base) = (road.name.as_str(), truck.name.as_str(), self.base);
        for i in 1..=wheels {
            self.connections
                .push(link(t, &format!("x[{i}]"), r, &format!("x[{i}]")));
            self.connections
                .push(link(r, &format!("z[{i}]"), t, &format!("z_road[{i}]")));
        }
        self.tires
            .extend(loads_to_bridge(wheels, t, "F_tire", base));
        if self.coupling == Some(Coupling::TwoWay) {
            self.tires.extend((1..=wheels).map(|i| {
                let w = format!("w[{}]", base + i);
                link("bridge", &w, t, &format!("w_bridge[{i}]"))
            }));
        }
        for quantity in ["F_tire", "F_susp", "x"] {
            self.record
                .extend((1..=wheels).map(|i| format!("{t}.{quantity}[{i}]")));
        }
        self.base += wheels;
        self.components.extend([road, truck]);
    }

    /// Add the constant loads `source` (a `moving_loads` unit) of `wheels` loads on the
    /// deck's next load slots.
    pub(crate) fn loads(&mut self, source: Component, wheels: usize) {
        let loads = loads_to_bridge(wheels, &source.name, "F", self.base);
        self.tires.extend(loads);
        self.base += wheels;
        self.components.push(source);
    }

    /// The case `name` of these vehicles on the deck until `stop_time` (s).
    pub(crate) fn finish(
        mut self,
        config: &StudyConfig,
        name: String,
        speed_mph: f64,
        seed: Option<u32>,
        stop_time: f64,
    ) -> CasePlan {
        self.connections.extend(self.tires);
        self.components.push(bridge(config));
        CasePlan {
            name,
            coupling: self.coupling,
            speed_mph,
            seed,
            components: self.components,
            connections: self.connections,
            stop_time,
            step: config.step,
            record: self.record,
        }
    }
}

/// A `road` unit named `name` covering `x_start..x_end` (m) with road seed `seed`.
pub(crate) fn road_unit(
    config: &StudyConfig,
    name: String,
    (x_start, x_end): (f64, f64),
    seed: u32,
) -> Component {
    let samples = ((x_end - x_start) / config.road.spacing).ceil() as i32;
    Component {
        name,
        fmu: "road",
        parameters: vec![
            ("A".into(), Value::Real(config.road.roughness)),
            ("iso_class".into(), Value::Integer(config.road.iso_code())),
            ("method".into(), Value::Integer(config.road.method_code())),
            ("length".into(), Value::Real(x_end - x_start)),
            ("samples".into(), Value::Integer(samples)),
            ("x_start".into(), Value::Real(x_start)),
            ("seed".into(), Value::Integer(seed as i32)),
            ("tracks".into(), Value::Integer(1)),
            ("detrend".into(), Value::Boolean(config.road.detrend)),
        ],
    }
}

/// The vehicles on the rough road and the deck, coupled one-way or two-way (a peak-load
/// case is a constant-load case: [`peak_load_case`]): each vehicle on its own road unit (its
/// lane's seed), its wheels on the deck's slots after the vehicles before it.
pub fn truck_case(
    config: &StudyConfig,
    coupling: Coupling,
    speed_mph: f64,
    seed: u32,
) -> Result<CasePlan, StudyError> {
    let name = format!(
        "{}{coupling}_{speed_mph}mph_seed{seed}",
        config.bridge.kind().prefix()
    );
    if coupling == Coupling::PeakLoad {
        return Err(StudyError::Inconsistent {
            case: name,
            reason: "a peak-load case is built from its one-way case's peaks".into(),
        });
    }
    let group = config.group()?;
    let all = group.loads();
    let speed = StudyConfig::speed(speed_mph);
    let x0 = start_position(config);
    let stop = stop_time(config, &all, speed);
    // Every road covers every wheel of the group from t = 0 to the stop time (one range for
    // all, so that the vehicles of one lane read one profile).
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (x, r) in from_start(&all, x0) {
        let (at_start, travel) = (x0 + x, r * speed * stop);
        lo = lo.min(at_start + travel.min(0.0));
        hi = hi.max(at_start + travel.max(0.0));
    }
    let roads = (lo - 1.0, hi + 1.0);
    let mut wiring = Wiring::new(config, Some(coupling));
    for (k, (placed, vehicle)) in group.members.iter().enumerate() {
        let road = road_unit(
            config,
            Group::instance("road", k),
            roads,
            group.seed(k, seed),
        );
        let truck = truck(
            Group::instance("truck", k),
            vehicle,
            group.rate(k) * speed,
            x0 + group.front(k),
            placed.lateral_offset,
        );
        wiring.vehicle(road, truck, vehicle.wheels());
    }
    Ok(wiring.finish(config, name, speed_mph, Some(seed), stop))
}

/// Constant loads moving across the deck at `speed_mph`, each of `sources` one
/// `moving_loads` unit (`loads`, `loads2`, …; at most ten loads each) on the deck's slots
/// after those before it, at its rate of that speed (one rate per source, its first wheel's;
/// negative: towards −x); the offsets are from the study's start.
pub fn moving_load_case(
    config: &StudyConfig,
    name: String,
    sources: &[WheelLoads],
    speed_mph: f64,
) -> CasePlan {
    let speed = StudyConfig::speed(speed_mph);
    let x0 = start_position(config).min(0.0);
    let mut wiring = Wiring::new(config, None);
    let mut all = WheelLoads::in_line(&[], &[], 0.0, 0);
    for (k, loads) in sources.iter().enumerate() {
        let rate = loads.rates.first().copied().unwrap_or(1.0);
        let direction = vehicle_api::direction(rate);
        let mut parameters = vec![
            ("speed".to_owned(), Value::Real(rate * speed)),
            ("x0".to_owned(), Value::Real(x0)),
        ];
        for (i, (load, (from, _))) in loads.wheels().zip(from_start(loads, x0)).enumerate() {
            // The unit counts its offsets along the direction of travel.
            let offset = direction * from;
            parameters.push((format!("offset[{}]", i + 1), Value::Real(offset)));
            parameters.push((format!("lateral[{}]", i + 1), Value::Real(load.y)));
            parameters.push((format!("force[{}]", i + 1), Value::Real(load.force)));
        }
        let source = Component {
            name: Group::instance("loads", k),
            fmu: "moving_loads",
            parameters,
        };
        wiring.loads(source, loads.forces.len());
        all.extend(loads.clone());
    }
    let name = format!("{}{name}", config.bridge.kind().prefix());
    wiring.finish(
        config,
        name,
        speed_mph,
        None,
        stop_time(config, &all, speed),
    )
}

/// The dissertation's chapter VII method: the vehicles' wheels as constant loads, each equal
/// to its axle's peak tire force of the one-way run (`peak_tire[axle]`, N per wheel, the
/// axles vehicle after vehicle).
pub fn peak_load_case(
    config: &StudyConfig,
    speed_mph: f64,
    seed: u32,
    peak_tire: &[f64],
) -> Result<CasePlan, StudyError> {
    let group = config.group()?;
    let name = format!("peak-load_{speed_mph}mph_seed{seed}");
    let wheels = group.loads().forces.len();
    if 2 * peak_tire.len() != wheels {
        return Err(StudyError::Inconsistent {
            case: name,
            reason: format!(
                "{} axle peaks for vehicles of {wheels} wheels (one peak per axle of two)",
                peak_tire.len(),
            ),
        });
    }
    let mut sources = Vec::new();
    let mut axle = 0;
    for k in 0..group.members.len() {
        let mut loads = group.member_loads(k)?;
        for (i, force) in loads.forces.iter_mut().enumerate() {
            *force = peak_tire[axle + i / 2];
        }
        axle += loads.forces.len() / 2;
        sources.push(loads);
    }
    let mut plan = moving_load_case(config, name, &sources, speed_mph);
    plan.coupling = Some(Coupling::PeakLoad);
    plan.seed = Some(seed);
    Ok(plan)
}

/// What a study will cost before it runs: its co-simulations and their communication steps,
/// and an estimate of the wall time from the costs measured on the 2-core machine
/// (2026-12-15, 600 slow cases on 2 loaded cores): about 15 µs per step of a case with one
/// vehicle, the units' work included, each further vehicle adding 0.8 of that
/// (docs/load_effects.md: 1.82 and 3.51 for 2 and 4 trucks on the plate, 1.60 and 3.32 on
/// the beam, noisy to ±20 %); on the FE deck about 0.1 s per case to build a 20 × 8 T-beam,
/// growing as (nx·ny)^1.5 with the mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cost {
    /// Co-simulations.
    pub cases: usize,
    /// Communication steps summed over them.
    pub steps: f64,
    /// Estimated wall time (s) on `jobs` threads.
    pub wall_seconds: f64,
}

/// Seconds of one communication step of a case with one vehicle (see [`Cost`]).
const SECONDS_PER_STEP: f64 = 15e-6;
/// A further vehicle's share of [`SECONDS_PER_STEP`].
const PER_FURTHER_VEHICLE: f64 = 0.8;

/// The truck couplings to run: those asked for, and one-way when peak-load needs it.
pub(crate) fn truck_couplings(config: &StudyConfig) -> Vec<Coupling> {
    [Coupling::TwoWay, Coupling::OneWay]
        .into_iter()
        .filter(|c| {
            config.couplings.contains(c)
                || (*c == Coupling::OneWay && config.couplings.contains(&Coupling::PeakLoad))
        })
        .collect()
}

/// The cost of `config` on `jobs` threads.
pub fn cost(config: &StudyConfig, jobs: usize) -> Result<Cost, StudyError> {
    let side_studies = config.side_studies;
    let group = config.group()?;
    let loads = group.loads();
    let steps_at = |mph: f64| stop_time(config, &loads, StudyConfig::speed(mph)) / config.step;
    // With the side studies, each truck coupling also crawls with the vehicle itself and runs
    // the tire-damping side study at up to three (resonant) speeds, counted at the slowest
    // speed (the longest runs).
    let couplings = if side_studies {
        truck_couplings(config).len()
    } else {
        0
    };
    let truck =
        truck_couplings(config).len() + usize::from(config.couplings.contains(&Coupling::PeakLoad));
    let per_speed = truck * config.road.realizations as usize + if side_studies { 3 } else { 0 };
    let speeds = &config.speeds_mph;
    let damped = couplings * speeds.len().min(crate::resonance::TIRE_DAMPING_SPEEDS);
    let slowest = speeds.iter().copied().fold(f64::INFINITY, f64::min);
    let cases = 1 + per_speed * speeds.len() + damped + couplings;
    let steps = (1 + couplings) as f64 * steps_at(config.crawl_mph)
        + damped as f64 * steps_at(slowest)
        + speeds
            .iter()
            .map(|&v| per_speed as f64 * steps_at(v))
            .sum::<f64>();
    let vehicles = group.members.len().max(1) as f64;
    let per_step = SECONDS_PER_STEP * (1.0 + PER_FURTHER_VEHICLE * (vehicles - 1.0));
    let seconds = steps * per_step + cases as f64 * config.bridge.build_seconds();
    Ok(Cost {
        cases,
        steps,
        wall_seconds: seconds / jobs.max(1) as f64,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::BridgeKind;

    #[test]
    fn two_way_case_wires_the_standard_system() {
        let config = StudyConfig::default();
        let plan = truck_case(&config, Coupling::TwoWay, 65.0, 3).unwrap();
        assert_eq!(plan.name, "two-way_65mph_seed3");
        let names: Vec<_> = plan.components.iter().map(|c| c.fmu).collect();
        assert_eq!(names, ["road", "truck_hs20", "bridge_plate"]);
        // 6 wheels × (x→road, z→truck, x, y, F → bridge, w → truck).
        assert_eq!(plan.connections.len(), 36);
        let one_way = truck_case(&config, Coupling::OneWay, 65.0, 3).unwrap();
        assert_eq!(one_way.connections.len(), 30, "no deck feedback one-way");
        // The stop time is whole steps and the truck has left the deck by then.
        let steps = plan.stop_time / plan.step;
        assert!((steps - steps.round()).abs() < 1e-9);
        let speed = StudyConfig::speed(65.0);
        let length = config.vehicle.model().unwrap().length();
        let approach = config.road.approach;
        assert!(-approach + speed * plan.stop_time - length > config.span());
        // The road covers every wheel at every time.
        let road = &plan.components[0];
        let get = |n: &str| road.parameters.iter().find(|p| p.0 == n).map(|p| p.1);
        let (Some(Value::Real(x_start)), Some(Value::Real(len))) = (get("x_start"), get("length"))
        else {
            panic!("road parameters")
        };
        assert!(x_start < -approach - length);
        assert!(x_start + len > -approach + speed * plan.stop_time);
        // Appendix A truck: only the run's own parameters are passed.
        assert_eq!(plan.components[1].parameters.len(), 3);
        // A peak-load case is no truck case: an error, not a panic.
        assert!(truck_case(&config, Coupling::PeakLoad, 65.0, 3).is_err());
    }

    #[test]
    fn fe_cases_run_bridge_fe_with_its_mesh() {
        let config = StudyConfig {
            bridge: StudyConfig::default().bridge.as_kind(BridgeKind::Fe),
            ..StudyConfig::default()
        };
        let plan = truck_case(&config, Coupling::TwoWay, 65.0, 3).unwrap();
        assert_eq!(plan.name, "fe_two-way_65mph_seed3");
        let bridge = &plan.components[2];
        assert_eq!(bridge.fmu, "bridge_fe");
        let get = |n: &str| bridge.parameters.iter().find(|p| p.0 == n).map(|p| p.1);
        assert_eq!(get("model"), Some(Value::Integer(2)));
        assert_eq!(get("nx"), Some(Value::Integer(20)));
        assert_eq!(get("ny"), Some(Value::Integer(8)));
        assert_eq!(get("modes"), Some(Value::Integer(20)));
        assert_eq!(
            get("girders"),
            None,
            "the default section: the unit's start values"
        );
        let crate::Bridge::Fe(fe) = &config.bridge else {
            panic!("an FE deck")
        };
        let five = StudyConfig {
            bridge: crate::Bridge::Fe(crate::bridges::FeDeck {
                ny: 10,
                girders: 5,
                ..fe.clone()
            }),
            ..StudyConfig::default()
        };
        five.validate().unwrap();
        let own = truck_case(&five, Coupling::TwoWay, 65.0, 3).unwrap();
        let get5 = |n: &str| {
            own.components[2]
                .parameters
                .iter()
                .find(|p| p.0 == n)
                .map(|p| p.1)
        };
        assert_eq!(get5("girders"), Some(Value::Integer(5)));
        assert_eq!(get5("ny"), Some(Value::Integer(10)));
        let misaligned = StudyConfig {
            bridge: crate::Bridge::Fe(crate::bridges::FeDeck {
                ny: 8,
                girders: 5,
                ..fe.clone()
            }),
            ..StudyConfig::default()
        };
        let e = misaligned.validate().unwrap_err().to_string();
        assert!(e.contains("bridge.ny = 8: must be a multiple of 10"), "{e}");
        // The deck data are the plate's, name for name.
        let plate = truck_case(&StudyConfig::default(), Coupling::TwoWay, 65.0, 3).unwrap();
        assert_eq!(
            plate.components[2].parameters[..],
            bridge.parameters[..plate.components[2].parameters.len()]
        );
        assert_eq!(plate.connections, plan.connections);
    }

    #[test]
    fn cost_counts_the_default_cases_and_grows_with_the_step_count() {
        let config = StudyConfig::default();
        let c = cost(&config, 1).unwrap();
        // 11 speeds × (3 couplings × 5 seeds + 2 side studies + the D1 run) + the crawl +
        // the tire-damping runs (two-way and one-way at three speeds).
        // + the crawl with the vehicle (two-way and one-way).
        assert_eq!(c.cases, 11 * 18 + 1 + 6 + 2);
        // About 3.5 s at 0.25 ms per truck crossing: 8e5 to 4e6 steps in all.
        assert!((8e5..4e6).contains(&c.steps), "{c:?}");
        let fine = StudyConfig {
            step: 0.1 * config.step,
            ..config.clone()
        };
        let fine = cost(&fine, 1).unwrap();
        assert!((fine.steps / c.steps - 10.0).abs() < 0.1, "{fine:?}");
        assert!((cost(&config, 2).unwrap().wall_seconds - 0.5 * c.wall_seconds).abs() < 1e-12);
        // A second vehicle costs 0.8 of the first one's step (docs/load_effects.md).
        let lane = |lateral_offset| crate::traffic::Placed {
            vehicle: crate::Vehicle::default(),
            lateral_offset,
            x0: 0.0,
            direction: crate::traffic::Direction::Forward,
            speed_factor: 1.0,
        };
        let two = StudyConfig {
            vehicles: vec![lane(1.8), lane(-1.8)],
            ..config.clone()
        };
        let two = cost(&two, 1).unwrap();
        let per_step = |c: Cost| c.wall_seconds / c.steps;
        assert!((per_step(two) / per_step(c) - 1.8).abs() < 1e-9, "{two:?}");
    }

    #[test]
    fn peak_load_case_puts_each_axles_peak_on_its_wheels() {
        let config = StudyConfig::default();
        let plan = peak_load_case(&config, 40.0, 1, &[1.0, 2.0, 3.0]).unwrap();
        let loads = &plan.components[0];
        let force = |i: usize| {
            loads
                .parameters
                .iter()
                .find(|p| p.0 == format!("force[{i}]"))
                .unwrap()
                .1
        };
        assert_eq!(force(1), Value::Real(1.0));
        assert_eq!(force(4), Value::Real(2.0));
        assert_eq!(force(6), Value::Real(3.0));
        assert_eq!(plan.coupling, Some(Coupling::PeakLoad));
        // A peak per axle of another vehicle is an error naming the case, not a panic.
        let e = peak_load_case(&config, 40.0, 1, &[1.0; 5])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("peak-load_40mph_seed1") && e.contains("5 axle peaks"),
            "{e}"
        );
    }
}
