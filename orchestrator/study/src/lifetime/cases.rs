//! A loading event as a case of the study's plan: each of its vehicles the registry's vehicle
//! of its axles ([`crate::Vehicle::of_axles`]) on its lane's road, entering the deck when the traffic says, wired to the deck as the study's own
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
use crate::config::{Coupling, StudyConfig, StudyError};
use crate::plan::{CasePlan, Wiring, road_unit, truck};
use crate::traffic::{DECK_SLOTS, Group, LANE_SEED_STRIDE};

/// The registry's vehicle of traffic vehicle `v`, every axle `track` wide.
fn vehicle(v: &Vehicle, track: f64) -> Result<crate::Vehicle, StudyError> {
    crate::Vehicle::of_axles(&v.loads, &v.spacings, track)
}

/// Why an event cannot run as a co-simulation, if it cannot.
pub fn unrunnable(view: &[Vehicle], track: f64) -> Option<String> {
    if let Some(e) = view.iter().find_map(|v| vehicle(v, track).err()) {
        return Some(e.to_string());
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
    if let Some(why) = unrunnable(view, traffic.track) {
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
        let facts = vehicle(v, traffic.track)?.model()?;
        let truck = truck(
            Group::instance("truck", k),
            &facts,
            speed,
            x0,
            lane.lateral_offset,
        );
        wiring.vehicle(road, truck, facts.wheels());
    }
    let speed_mph = view[0].speed / us_customary::MPH;
    Ok(wiring.finish(config, name, speed_mph, Some(config.road.first_seed), stop))
}
