//! A vehicle as a study gives it: the `[vehicle]` table of one kind, in the kind's own crate.
//!
//! A study lists its kinds in one registry (a tagged enum over their tables) and asks each
//! table through [`VehicleTable`] alone for everything it writes and reads: the unit that
//! runs the vehicle and its parameters by FMI name, the model at rest (its wheels, static
//! loads and frequencies through [`VehicleModel`]), the names of its axles, its tires. So the
//! table's keys, their checks and their FMI names live beside the model they describe, and a
//! new vehicle is its model crate (with its table), its unit crate and one registry line.

use std::error::Error;

use crate::VehicleModel;

/// Why a table does not make a vehicle.
#[derive(Debug)]
pub enum TableError {
    /// A key of the table is wrong.
    Key {
        /// The key as the table names it (`k_susp`, `preset`).
        key: String,
        /// The value given, as the user wrote it.
        value: String,
        /// What is required of it.
        requirement: String,
    },
    /// The model refused parameters that passed the table's own checks.
    Model {
        /// Whose parameters (`truck parameters`).
        what: &'static str,
        /// The model's error.
        cause: Box<dyn Error + Send + Sync>,
    },
}

impl TableError {
    /// Key `key`'s error.
    pub fn key(key: impl Into<String>, value: impl std::fmt::Display, requirement: String) -> Self {
        TableError::Key {
            key: key.into(),
            value: value.to_string(),
            requirement,
        }
    }
}

/// One parameter of the unit, by its FMI name.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// FMI name (`k_susp[2]`).
    pub name: String,
    /// Its value (a whole number for an Integer).
    pub value: f64,
    /// An Integer parameter (else Real).
    pub integer: bool,
}

/// What a table makes: the vehicle as its unit runs it, and as the study reads it.
#[derive(Debug, Clone)]
pub struct Built<M> {
    /// The model standing still at rest, its first axle at x = 0 on the centre line y = 0.
    pub model: M,
    /// The unit's parameters, without `speed`, `x0`, `y0` (which each case sets).
    pub parameters: Vec<Parameter>,
    /// Each axle's name in a report's columns, from the front.
    pub axle_names: Vec<String>,
    /// The vehicle in words (report titles).
    pub text: String,
    /// Each tire's damping (N·s/m).
    pub c_tire: Vec<f64>,
    /// Each tire's stiffness (N/m) and the unsprung mass of its axle (kg).
    pub tire_mass: Vec<(f64, f64)>,
    /// The dissertation's own truck (a report compares it with the dissertation's tables).
    pub is_seed_truck: bool,
}

/// Reads a parameter file (its path as the table names it) into FMI names and values, or
/// says why not.
pub type ReadFile<'a> = &'a dyn Fn(&str) -> Result<Vec<(String, f64)>, String>;

/// A kind's `[vehicle]` table.
pub trait VehicleTable: Clone + PartialEq + std::fmt::Debug + Default + 'static {
    /// The model the table describes.
    type Model: VehicleModel;
    /// Model identifier of the unit that runs it.
    const UNIT: &'static str;
    /// The keys a unit slip (a mass in tonnes, a stiffness in kN/m) is looked for in: the key
    /// and its SI unit (`kg`, `N/m`), each given by [`Self::resolved`].
    const SLIP_KEYS: &'static [(&'static str, &'static str)] = &[];

    /// The vehicle, checked (`read` reads a parameter file the table names).
    ///
    /// # Errors
    /// A key's value, or the model's refusal.
    fn build(&self, read: ReadFile<'_>) -> Result<Built<Self::Model>, TableError>;

    /// The same vehicle with each tire damped by `c` (N·s/m, one per wheel).
    fn with_tire_damping(&self, c: &[f64]) -> Self;

    /// The table a bare name stands for (`--vehicle NAME`), if this kind takes it.
    fn named(name: &str) -> Option<Self>;

    /// The table a study file's template shows of this kind (every key given when the
    /// default gives few).
    fn example() -> Self {
        Self::default()
    }

    /// The table of a vehicle known by its axles alone (a weigh-in-motion record): axle
    /// `loads` (N, from the front) `spacings` apart (m), every axle `track` wide; `None` when
    /// this kind does not model such vehicles.
    fn of_axles(loads: &[f64], spacings: &[f64], track: f64) -> Option<Result<Self, TableError>> {
        let _ = (loads, spacings, track);
        None
    }

    /// The parameter file the table names, to be made relative to the study file's folder.
    fn parameter_file(&mut self) -> Option<&mut String> {
        None
    }

    /// The same vehicle with every key of [`Self::SLIP_KEYS`] given.
    ///
    /// # Errors
    /// As [`Self::build`].
    fn resolved(&self, read: ReadFile<'_>) -> Result<Self, TableError> {
        let _ = read;
        Ok(self.clone())
    }
}

/// Tire damping (N·s/m) in a table: one value for every tire, or one per tire or axle.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum TireDamping {
    /// Every tire alike.
    All(f64),
    /// One value per tire (HS20) or per axle (vehicle unit).
    Each(Vec<f64>),
}

impl Default for TireDamping {
    fn default() -> Self {
        TireDamping::All(0.0)
    }
}

/// Tire damping per wheel (N·s/m): beyond it the tire is a dashpot, not a tire.
pub const TIRE_DAMPING: (f64, f64) = (0.0, 1e6);

impl TireDamping {
    /// The `n` values, or the error of key `key`.
    ///
    /// # Errors
    /// Neither one value nor `n`, or one outside [`TIRE_DAMPING`].
    pub fn values(&self, n: usize, key: &str) -> Result<Vec<f64>, TableError> {
        let values = match self {
            TireDamping::All(c) => vec![*c; n],
            TireDamping::Each(list) if list.len() == n => list.clone(),
            TireDamping::Each(list) => {
                return Err(TableError::key(
                    key,
                    format!("{list:?}"),
                    format!("must give one value or {n}"),
                ));
            }
        };
        let (lo, hi) = TIRE_DAMPING;
        match values
            .iter()
            .find(|c| !(c.is_finite() && (lo..=hi).contains(*c)))
        {
            Some(c) => Err(TableError::key(
                key,
                c,
                format!("must be in [{lo}, {hi}] N·s/m"),
            )),
            None => Ok(values),
        }
    }
}
