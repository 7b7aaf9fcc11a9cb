//! The vehicles the study runs, as data: the one registry of vehicle kinds, each a
//! `[vehicle]` table by `kind` that its model crate defines ([`vehicle_api::VehicleTable`]),
//! and [`VehicleFacts`], everything the study needs of a vehicle.
//!
//! A kind's table keys, their checks, its unit's FMI parameters and the names of its axles
//! live with its model; this file only lists the kinds (`registry!`) and reads each
//! through the trait: the rest of the study sees a vehicle's unit, its FMI parameters, its
//! wheels (in axles of two, numbered from the front), its static wheel loads, its natural
//! frequencies and its tire damping through [`VehicleFacts`]. A new vehicle is its model
//! crate (with its table), its unit crate, and one line of the registry (with the model
//! crate's line in this crate's `Cargo.toml`).

use std::path::Path;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use vehicle_api::{TableError, VehicleModel, VehicleTable};

use crate::config::StudyError;
use crate::plan::Value;
use crate::static_reference::WheelLoads;
use crate::units::UnitSystem;

pub use truck_model::table::{Friction, Hs20, Joint};
pub use vehicle::table::Table as VehicleUnit;
pub use vehicle_api::TireDamping;

/// Damping ratio of each tire in the tire-damping side study when the study's tires are
/// undamped (ours: the seed's truck has none; 5 % of critical is a damped rubber tire's
/// order of magnitude, its effect on the deck being the point, not the value).
pub const TIRE_DAMPING_RATIO: f64 = 0.05;

/// The registry: the [`Vehicle`] enum of every kind's table (the first is the default) and
/// its dispatch, each kind read through [`VehicleTable`] alone.
macro_rules! registry {
    ($(#[$first_doc:meta])* $first:ident($first_table:ty),
     $($(#[$doc:meta])* $kind:ident($table:ty),)*) => {
        /// The vehicle of every case.
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
        #[serde(tag = "kind", rename_all = "lowercase")]
        // Read once per study and cloned a handful of times: a box would only make the
        // schema's serde noisier.
        #[allow(clippy::large_enum_variant)]
        pub enum Vehicle {
            $(#[$first_doc])* $first($first_table),
            $($(#[$doc])* $kind($table),)*
        }

        impl Default for Vehicle {
            fn default() -> Self {
                Vehicle::$first(<$first_table>::default())
            }
        }

        impl Vehicle {
            /// Everything the study needs of this vehicle.
            ///
            /// # Errors
            /// A key of the table, or its model's refusal.
            pub fn model(&self) -> Result<VehicleFacts, StudyError> {
                match self {
                    Vehicle::$first(t) => facts(t),
                    $(Vehicle::$kind(t) => facts(t),)*
                }
            }

            /// The vehicle of `--vehicle NAME` (`hs20`, a preset or a `.ssv` parameter
            /// file): the first kind that takes the name.
            pub fn named(name: &str) -> Option<Vehicle> {
                <$first_table>::named(name).map(Vehicle::$first)
                    $(.or_else(|| <$table>::named(name).map(Vehicle::$kind)))*
            }

            /// A vehicle known by its axles alone (a traffic record), as the first kind that
            /// models such vehicles ([`VehicleTable::of_axles`]).
            ///
            /// # Errors
            /// No kind does, or the kind's refusal.
            pub fn of_axles(loads: &[f64], spacings: &[f64], track: f64) -> Result<Vehicle, StudyError> {
                <$first_table>::of_axles(loads, spacings, track).map(|t| t.map(Vehicle::$first))
                    $(.or_else(|| <$table>::of_axles(loads, spacings, track).map(|t| t.map(Vehicle::$kind))))*
                    .ok_or_else(|| StudyError::invalid("vehicle", "axle loads", "no vehicle kind models a vehicle by its axles".into()))?
                    .map_err(study_error)
            }

            /// Each kind's example table (a template's).
            pub fn examples() -> Vec<Vehicle> {
                vec![Vehicle::$first(<$first_table>::example()), $(Vehicle::$kind(<$table>::example()),)*]
            }

            /// The same vehicle with every tire damped by `c` (N·s/m per tire).
            fn with_tire_damping(&self, c: &[f64]) -> Vehicle {
                match self {
                    Vehicle::$first(t) => Vehicle::$first(t.with_tire_damping(c)),
                    $(Vehicle::$kind(t) => Vehicle::$kind(t.with_tire_damping(c)),)*
                }
            }

            /// The parameter file the table names.
            fn parameter_file(&mut self) -> Option<&mut String> {
                match self {
                    Vehicle::$first(t) => t.parameter_file(),
                    $(Vehicle::$kind(t) => t.parameter_file(),)*
                }
            }

            /// The same vehicle with every key a unit slip is looked for in given, and those
            /// keys with their SI units.
            ///
            /// # Errors
            /// As [`Vehicle::model`].
            pub fn resolved(&self) -> Result<(Vehicle, &'static [(&'static str, &'static str)]), StudyError> {
                Ok(match self {
                    Vehicle::$first(t) => (Vehicle::$first(t.resolved(&read_ssv).map_err(study_error)?), <$first_table>::SLIP_KEYS),
                    $(Vehicle::$kind(t) => (Vehicle::$kind(t.resolved(&read_ssv).map_err(study_error)?), <$table>::SLIP_KEYS),)*
                })
            }
        }
    };
}

registry! {
    /// `truck_hs20`: the dissertation's HS20-44 tractor–semitrailer.
    Hs20(Hs20),
    /// The `vehicle` unit: a preset, a parameter file or your own parameters.
    Vehicle(VehicleUnit),
}

/// Everything the study needs of a vehicle, whatever its model.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleFacts {
    /// Model identifier of the unit.
    pub fmu: &'static str,
    /// The unit's parameters (without `speed`, `x0`, `y0`, which each case sets).
    pub parameters: Vec<(String, Value)>,
    /// Each axle's name in the report's columns, from the front.
    pub axle_names: Vec<String>,
    /// The vehicle in words (report titles).
    pub text: String,
    /// Its static wheel loads on a flat rigid road, on the deck's centre line.
    pub loads: WheelLoads,
    /// Its natural frequencies on the rigid road (Hz, ascending).
    pub frequencies_hz: Vec<f64>,
    /// Each tire's damping (N·s/m).
    pub c_tire: Vec<f64>,
    /// Each tire's stiffness (N/m) and the unsprung mass it carries (kg), for the
    /// tire-damping side study.
    pub tire_mass: Vec<(f64, f64)>,
    /// The dissertation's own truck (the report compares its forces with tables 20 and 21).
    pub is_seed_truck: bool,
}

impl VehicleFacts {
    /// Wheels (two per axle).
    pub fn wheels(&self) -> usize {
        self.loads.forces.len()
    }

    /// Axles.
    pub fn axles(&self) -> usize {
        self.wheels() / 2
    }

    /// Its static wheel loads on a lateral line `y0` (m, + left).
    pub fn static_loads(&self, y0: f64) -> Result<WheelLoads, StudyError> {
        let mut loads = self.loads.clone();
        loads.y.iter_mut().for_each(|y| *y += y0);
        Ok(loads)
    }

    /// Distance from the first to the last axle (m).
    pub fn length(&self) -> f64 {
        self.loads.length()
    }

    /// The tire damping (N·s/m per wheel) when every wheel has the same, else `None`.
    pub fn tire_damping(&self) -> Option<f64> {
        let c = &self.c_tire;
        c.iter().all(|&v| v == c[0]).then(|| c[0])
    }
}

/// A table's error named as the study file names it (`vehicle.k_susp`).
fn study_error(e: TableError) -> StudyError {
    match e {
        TableError::Key {
            key,
            value,
            requirement,
        } => StudyError::invalid(format!("vehicle.{key}"), value, requirement),
        TableError::Model { what, cause } => StudyError::Model { what, cause },
    }
}

/// A `.ssv` parameter file's values by FMI name.
fn read_ssv(name: &str) -> Result<Vec<(String, f64)>, String> {
    let set = orchestrator::ssp::read_ssv(Path::new(name), &Default::default())
        .map_err(|e| e.to_string())?;
    set.parameters
        .parameters
        .iter()
        .map(|p| {
            let text = p
                .real
                .as_ref()
                .or(p.integer.as_ref())
                .map(|t| t.value.as_str())
                .ok_or_else(|| format!("{}: not a Real or Integer", p.name))?;
            let v = text
                .trim()
                .parse()
                .map_err(|_| format!("{} = {text:?}: not a number", p.name))?;
            Ok((p.name.clone(), v))
        })
        .collect()
}

/// What the study reads of any kind, through [`VehicleTable`] and [`VehicleModel`] alone: its
/// wheels at rest (the first axle at x = 0 on the centre line y = 0, standing still) with
/// their static loads, and its natural frequencies.
fn facts<T: VehicleTable>(table: &T) -> Result<VehicleFacts, StudyError> {
    let built = table.build(&read_ssv).map_err(study_error)?;
    let model = &built.model;
    let n = model.wheel_count();
    let (mut offsets, mut y) = (vec![0.0; n], vec![0.0; n]);
    model.wheel_positions(0.0, &mut offsets, &mut y);
    Ok(VehicleFacts {
        fmu: T::UNIT,
        parameters: built.parameters.into_iter().map(Value::of).collect(),
        axle_names: built.axle_names,
        text: built.text,
        loads: WheelLoads {
            rates: vec![1.0; n],
            offsets,
            y,
            forces: model.static_wheel_loads(),
        },
        frequencies_hz: model.natural_frequencies(),
        c_tire: built.c_tire,
        tire_mass: built.tire_mass,
        is_seed_truck: built.is_seed_truck,
    })
}

impl Vehicle {
    /// Check the vehicle before anything runs.
    pub fn validate(&self) -> Result<(), StudyError> {
        self.model().map(|_| ())
    }

    /// A relative parameter file made relative to `dir` (the study file's folder).
    pub fn resolve_paths(&mut self, dir: &Path) {
        if let Some(name) = self.parameter_file()
            && Path::new(name).is_relative()
        {
            *name = dir.join(&*name).display().to_string();
        }
    }

    /// The vehicle the tire-damping side study compares with, and its damping in words:
    /// undamped tires when this one damps them; otherwise [`TIRE_DAMPING_RATIO`] of critical
    /// on each tire (`c = 2ζ√(k_t·m_a/2)`, the tire spring on its half of the axle mass).
    /// The words give dampings in `units`.
    pub fn tire_damping_counterpart(
        &self,
        units: UnitSystem,
    ) -> Result<(Vehicle, String), StudyError> {
        let model = self.model()?;
        let shown = units.damping();
        if model.c_tire.iter().any(|&c| c != 0.0) {
            let zero = vec![0.0; model.wheels()];
            return Ok((
                self.with_tire_damping(&zero),
                format!("undamped tires (0 {})", shown.unit),
            ));
        }
        let values: Vec<f64> = model
            .tire_mass
            .iter()
            .map(|&(k, m_axle)| 2.0 * TIRE_DAMPING_RATIO * (k * 0.5 * m_axle).sqrt())
            .collect();
        let (lo, hi) = values.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &c| {
            (lo.min(c), hi.max(c))
        });
        Ok((
            self.with_tire_damping(&values),
            format!(
                "{:.0} % of critical on each tire ({:.2} to {} per wheel)",
                100.0 * TIRE_DAMPING_RATIO,
                shown.of(lo),
                shown.text(hi, 2)
            ),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use us_customary::{INCH, LBF};

    #[test]
    fn a_preset_stands_on_its_weight_and_a_file_runs_like_it() {
        let half = Vehicle::named("half_car").unwrap().model().unwrap();
        assert_eq!(half.wheels(), 4);
        let total: f64 = half.loads.forces.iter().sum();
        let weight = vehicle::Preset::HalfCar.params().weight();
        assert!((total / weight - 1.0).abs() < 1e-9, "{total} vs {weight}");
        assert!((half.length() - 4.75).abs() < 1e-12);
        let loads = half.static_loads(0.5).unwrap();
        assert!(
            (loads.y[0] - (0.5 + 0.9)).abs() < 1e-12,
            "left wheel of a 1.8 m track"
        );
        // The same preset from its parameter file.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("mine.ssv");
        std::fs::write(&path, vehicle::Preset::HalfCar.ssv()).unwrap();
        let mine = Vehicle::named(path.to_str().unwrap())
            .unwrap()
            .model()
            .unwrap();
        assert_eq!(mine.loads, half.loads);
        assert_eq!(mine.parameters, half.parameters);
    }

    #[test]
    fn every_kind_of_the_registry_reads_back_and_stands_on_its_weight() {
        for example in Vehicle::examples() {
            let table = toml::Value::try_from(&example).unwrap();
            let text = format!("{table:?}");
            assert_eq!(Vehicle::deserialize(table).unwrap(), example, "{text}");
            let facts = example.model().unwrap();
            let total: f64 = facts.loads.forces.iter().sum();
            assert!(
                total > 0.0 && facts.wheels() == 2 * facts.axle_names.len(),
                "{text}"
            );
            assert_eq!(facts.c_tire.len(), facts.wheels());
            let (other, _) = example.tire_damping_counterpart(UnitSystem::Us).unwrap();
            assert_ne!(other.model().unwrap().c_tire, facts.c_tire, "{text}");
        }
    }

    #[test]
    fn the_tire_damping_words_are_in_the_units_asked_for() {
        let seed = Vehicle::default();
        let (_, si) = seed.tire_damping_counterpart(UnitSystem::Si).unwrap();
        let (_, us) = seed.tire_damping_counterpart(UnitSystem::Us).unwrap();
        assert!(si.ends_with(" kN·s/m per wheel)"), "{si}");
        assert!(
            us.ends_with(" lbf·s/in per wheel)") && !us.contains("kN"),
            "{us}"
        );
        // The same dampings: the upper one in lbf·s/in is the SI one over 0.1751 kN·s/m.
        let upper = |words: &str| -> f64 {
            let number = words.rsplit(" to ").next().unwrap();
            number.split(' ').next().unwrap().parse().unwrap()
        };
        let ratio = upper(&si) * 1e3 / upper(&us);
        assert!(
            (ratio - LBF / INCH).abs() < 0.01 * LBF / INCH,
            "{si} / {us}"
        );
    }

    #[test]
    fn a_vehicle_of_its_own_needs_every_key() {
        let e = Vehicle::Vehicle(VehicleUnit {
            axles: Some(2),
            ..VehicleUnit::default()
        })
        .model()
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("vehicle.m_body"), "{e}");
        let e = Vehicle::Vehicle(VehicleUnit {
            preset: Some("half_car".into()),
            k_susp: Some(vec![1.0]),
            ..VehicleUnit::default()
        })
        .model()
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("vehicle.k_susp = [1.0]: has 1 value(s)"),
            "{e}"
        );
    }
}
