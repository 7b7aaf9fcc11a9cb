//! A loading event as a case of the study's plan: each of its vehicles a `vehicle` unit on its
//! lane's road, entering the deck when the traffic says, wired to the deck as the study's own
//! truck cases are (`crate::plan`), so `--plan`, `--run-case`, `--collect` and the Dask driver
//! run it unchanged.
//!
//! Case time 0 is the event's start less the time the first vehicle takes to cover the
//! study's approach (`road.approach`), so it starts on the rough road in static equilibrium;
//! the case stops when the last vehicle's last axle is 1 m past the deck. Every lane has one
//! road profile for the whole study (the bridge's own surface: seed `road.first_seed` plus
//! the lane's stride), one range of x for every case, so two events on a lane cross the same
//! road.

use traffic::events::Event;
use traffic::{Direction, Vehicle};

use super::config::TrafficConfig;
use super::mapping::vehicle_params;
use crate::config::{Coupling, StudyConfig, StudyError};
use crate::plan::{CasePlan, Component, Value, Wiring, road_unit};
use crate::traffic::{DECK_SLOTS, Group, LANE_SEED_STRIDE};

/// The vehicles of `event` as they run dynamically: opposing vehicles turned to travel
/// towards +x when the vehicle unit does not take negative speeds (`opposing` false), each
/// entering at x = 0 at its own time. The static effects the dynamic ones are compared with
/// are those of this view.
pub fn view(vehicles: &[Vehicle], event: &Event, opposing: bool) -> Vec<Vehicle> {
    vehicles[event.vehicles.clone()]
        .iter()
        .map(|v| {
            let mut v = v.clone();
            if !opposing {
                v.direction = Direction::Forward;
            }
            v
        })
        .collect()
}

/// Why an event cannot run as a co-simulation, if it cannot.
pub fn unrunnable(view: &[Vehicle]) -> Option<String> {
    if let Some(v) = view.iter().find(|v| v.loads.len() > vehicle::AXLES) {
        return Some(format!(
            "a vehicle of {} axles (the vehicle unit has at most {})",
            v.loads.len(),
            vehicle::AXLES
        ));
    }
    let wheels: usize = view.iter().map(|v| 2 * v.loads.len()).sum();
    (wheels > DECK_SLOTS).then(|| format!("{wheels} wheels (the deck takes {DECK_SLOTS} loads)"))
}

/// The case time of a traffic time `t` in `event`: 0 when the first vehicle is
/// `road.approach` before the deck.
fn origin(config: &StudyConfig, view: &[Vehicle], event: &Event) -> f64 {
    event.start - config.road.approach / view[0].speed
}

/// How far (m) the vehicles of `view` reach beyond the deck's ends in the case: the road
/// every case's road units cover is the deck widened by the largest of these.
pub fn reach(config: &StudyConfig, view: &[Vehicle], event: &Event) -> f64 {
    let t0 = origin(config, view, event);
    view.iter()
        .map(|v| v.speed * (v.time - t0) + v.length() + 2.0)
        .fold(config.road.approach + 2.0, f64::max)
}

/// The case of `event` (number `index`), its vehicles `view`, the roads covering `margin`
/// (m) beyond each end of the deck.
pub fn event_case(
    config: &StudyConfig,
    traffic: &TrafficConfig,
    index: usize,
    event: &Event,
    view: &[Vehicle],
    margin: f64,
) -> Result<CasePlan, StudyError> {
    let name = format!("{}event{index:07}", config.bridge.kind().prefix());
    if let Some(why) = unrunnable(view) {
        return Err(StudyError::Inconsistent {
            case: name,
            reason: why,
        });
    }
    let coupling = config
        .couplings
        .iter()
        .copied()
        .find(|c| *c != Coupling::PeakLoad)
        .unwrap_or(Coupling::TwoWay);
    let length = config.length();
    let t0 = origin(config, view, event);
    let slowest = view.iter().map(|v| v.speed).fold(f64::INFINITY, f64::min);
    let steps = ((event.end - t0 + 1.0 / slowest) / config.step).ceil();
    let stop = steps * config.step;
    let roads = (-margin, length + margin);
    let mut wiring = Wiring::new(config, Some(coupling));
    for (k, v) in view.iter().enumerate() {
        let lane = traffic.lanes.get(v.lane - 1).ok_or_else(|| {
            StudyError::invalid(
                "traffic.lanes",
                traffic.lanes.len(),
                format!("a vehicle at t = {} s is in lane {}", v.time, v.lane),
            )
        })?;
        let seed = config
            .road
            .first_seed
            .saturating_add((v.lane as u32 - 1).saturating_mul(LANE_SEED_STRIDE));
        let road = road_unit(config, Group::instance("road", k), roads, seed);
        let travelled = v.speed * (v.time - t0);
        let (x0, speed) = match v.direction {
            Direction::Forward => (-travelled, v.speed),
            Direction::Backward => (length + travelled, -v.speed),
        };
        let p = vehicle_params(v, traffic.track, x0, lane.lateral_offset, speed)?;
        let truck = Component {
            name: Group::instance("truck", k),
            fmu: "vehicle",
            parameters: p.parameters().into_iter().map(Value::of).collect(),
        };
        wiring.vehicle(road, truck, 2 * v.loads.len());
    }
    let speed_mph = view[0].speed / us_customary::MPH;
    Ok(wiring.finish(config, name, speed_mph, Some(config.road.first_seed), stop))
}
