//! The adapter every vehicle unit shares: a [`VehicleModel`] on the road and the deck under
//! its wheels.
//!
//! `truck_hs20` and `vehicle` are the same unit over two vehicle models, so their wheel
//! variables, life cycle and FMU state are written once here, generic over a
//! [`VehicleKind`]: the kind's parameters ([`VehicleKind::parameter_rows`]), then per wheel
//! slot the inputs `z_road[i]`, `w_bridge[i]` and the outputs `x[i]`, `y[i]`, `F_tire[i]`,
//! `F_susp[i]`, then the kind's own outputs ([`VehicleKind::output_rows`]). A cdylib
//! instantiates [`VehicleUnit`] with its kind and exports it; the kind only names its rows and
//! builds its model. A new vehicle is its model crate, a kind of a few dozen lines, and one
//! registry line in the study.
//!
//! Life cycle and the choices behind it (those of every vehicle unit):
//! - While the master initializes, every output request settles the vehicle at rest in
//!   static equilibrium on the contact surface `z_road − w_bridge` it currently sees, so a
//!   master can iterate its initialization loop (road → vehicle → bridge → vehicle) until the
//!   contact is consistent.
//! - `DoStep(t, h)` integrates with the contact held over the step (zero-order hold) or, for
//!   a kind that declares interpolated inputs and after the master set input derivatives,
//!   with the contact moving linearly over it ([`VehicleModel::step_ramp`]); the inputs then
//!   stand at their end values. A step the model refuses (too much work, a diverged state)
//!   is an error naming the step; the state is unchanged.
//! - Outputs at a communication point are the state there and, for `F_tire` (the one output
//!   with direct feedthrough), the contact surface of the *current* inputs: a master that sets
//!   new inputs before reading gets the force on the new surface. Wheel slots beyond the
//!   model's wheels output 0 and their inputs are not read.
//! - Bad parameters are refused when initialization ends, by the kind's checks and the
//!   model's validation, the message naming the variable and its value.
#![forbid(unsafe_code)]

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::fmt::Debug;
pub use unit_api::VarTable;
use unit_api::{CoSimModel, Context, DerivativeOf, Experiment, ModelError, Phase, StepOutcome};
use vehicle_api::{Ground, VehicleModel};

/// The descriptions of the wheel outputs that differ between vehicles.
#[derive(Debug, Clone, Copy)]
pub struct WheelTexts {
    /// Of `x[i]`.
    pub x: &'static str,
    /// Of `y[i]`.
    pub y: &'static str,
    /// Of `F_susp[i]`.
    pub f_susp: &'static str,
}

/// What makes one vehicle unit differ from another: its model, parameters, names and own
/// outputs. The kind's value holds its parameters as set and its own outputs.
pub trait VehicleKind:
    Default + Clone + Debug + Send + Serialize + DeserializeOwned + 'static
{
    /// The vehicle model.
    type Model: VehicleModel + Serialize + DeserializeOwned;
    /// `modelName` and `modelIdentifier`.
    const NAME: &'static str;
    /// One-line description of the unit.
    const DESCRIPTION: &'static str;
    /// The suggested experiment.
    const DEFAULT_EXPERIMENT: Experiment;
    /// Number of wheel slots (inputs and outputs per wheel); at least the model's wheels.
    const WHEELS: usize;
    /// Whether `z_road`, `w_bridge` accept first derivatives and `x`, `y`, `F_tire` have them
    /// (the model's [`VehicleModel::step_ramp`] and [`VehicleModel::tire_force_rates`]).
    const INTERPOLATES: bool;
    /// The descriptions of the wheel outputs.
    const TEXTS: WheelTexts;

    /// The parameter rows, before the wheel variables.
    fn parameter_rows(table: VarTable<VehicleUnit<Self>>) -> VarTable<VehicleUnit<Self>>;

    /// The rows after the wheel variables (the kind's own outputs, and anything appended
    /// later so that earlier value references stay).
    fn output_rows(table: VarTable<VehicleUnit<Self>>) -> VarTable<VehicleUnit<Self>>;

    /// Checks the parameters as set and builds the model.
    ///
    /// # Errors
    /// A message naming the FMI variable and its value.
    fn build(&self) -> Result<Self::Model, ModelError>;

    /// Updates the kind's own outputs from the model (after the wheel outputs).
    fn update_outputs(&mut self, model: &Self::Model);
}

/// A vehicle unit: the kind (parameters and own outputs), the wheel inputs and outputs, and
/// the model once built.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct VehicleUnit<K: VehicleKind> {
    /// The kind's parameters and own outputs.
    pub kind: K,
    /// Road elevation under each wheel slot (m, up).
    pub z_road: Vec<f64>,
    /// Deck deflection under each wheel slot (m, down; 0 off the bridge).
    pub w_bridge: Vec<f64>,
    /// Time derivatives of `z_road` set by the master (m/s); zero (the hold) unless set.
    pub z_road_rate: Vec<f64>,
    /// Time derivatives of `w_bridge` set by the master (m/s).
    pub w_bridge_rate: Vec<f64>,
    /// Wheel contact positions along the road (m).
    pub x: Vec<f64>,
    /// Wheel contact positions across the road (m, left +).
    pub y: Vec<f64>,
    /// Tire forces (N, compression +, ≥ 0).
    pub f_tire: Vec<f64>,
    /// Suspension forces (N, compression +).
    pub f_susp: Vec<f64>,
    /// The model, built from the parameters by `initialize`.
    model: Option<K::Model>,
}

impl<K: VehicleKind> Default for VehicleUnit<K> {
    /// The kind's defaults, on a level contact surface.
    fn default() -> Self {
        let zeros = vec![0.0; K::WHEELS];
        Self {
            kind: K::default(),
            z_road: zeros.clone(),
            w_bridge: zeros.clone(),
            z_road_rate: zeros.clone(),
            w_bridge_rate: zeros.clone(),
            x: zeros.clone(),
            y: zeros.clone(),
            f_tire: zeros.clone(),
            f_susp: zeros,
            model: None,
        }
    }
}

impl<K: VehicleKind> VehicleUnit<K> {
    /// The model, once initialized.
    pub fn model(&self) -> Option<&K::Model> {
        self.model.as_ref()
    }

    /// The ground of the current inputs, and that of their rates.
    fn ground(&self) -> (Ground<'_>, Ground<'_>) {
        (
            Ground {
                road: &self.z_road,
                deck: &self.w_bridge,
            },
            Ground {
                road: &self.z_road_rate,
                deck: &self.w_bridge_rate,
            },
        )
    }

    fn built(model: &mut Option<K::Model>) -> Result<&mut K::Model, ModelError> {
        // The glue calls `initialize` before any output or step; this guards the contract.
        model
            .as_mut()
            .ok_or_else(|| ModelError::new(format!("{} used before initialization", K::NAME)))
    }
}

impl<K: VehicleKind> CoSimModel for VehicleUnit<K> {
    const NAME: &'static str = K::NAME;
    const DESCRIPTION: &'static str = K::DESCRIPTION;
    const DEFAULT_EXPERIMENT: Experiment = K::DEFAULT_EXPERIMENT;
    const CAN_INTERPOLATE_INPUTS: bool = K::INTERPOLATES;
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = if K::INTERPOLATES { 1 } else { 0 };

    #[rustfmt::skip]
    fn variables() -> VarTable<Self> {
        let n = K::WHEELS;
        let table = K::parameter_rows(VarTable::<Self>::new())
            .inputs("z_road", n, "m", "Road elevation under the wheel (up)",
                |m, i| m.z_road[i], |m, i, v| m.z_road[i] = v)
            .inputs("w_bridge", n, "m", "Deck deflection under the wheel (down; 0 off the bridge); contact surface = z_road - w_bridge",
                |m, i| m.w_bridge[i], |m, i, v| m.w_bridge[i] = v)
            .outputs("x", n, "m", K::TEXTS.x, |m, i| m.x[i])
            .outputs("y", n, "m", K::TEXTS.y, |m, i| m.y[i])
            .outputs("F_tire", n, "N", "Tire force on the contact surface (compression +, >= 0, static weight included)", |m, i| m.f_tire[i])
            .outputs("F_susp", n, "N", K::TEXTS.f_susp, |m, i| m.f_susp[i]);
        K::output_rows(table)
    }

    fn initialize(&mut self, _ctx: &mut Context<'_>, _start_time: f64) -> Result<(), ModelError> {
        let model = self.kind.build()?;
        if model.wheel_count() > K::WHEELS {
            return Err(ModelError::new(format!(
                "{}: the vehicle has {} wheels, more than the unit's {} slots",
                K::NAME,
                model.wheel_count(),
                K::WHEELS
            )));
        }
        self.model = Some(model);
        Ok(())
    }

    fn update_outputs(
        &mut self,
        _ctx: &mut Context<'_>,
        time: f64,
        phase: Phase,
    ) -> Result<(), ModelError> {
        let Self {
            kind,
            z_road,
            w_bridge,
            x,
            y,
            f_tire,
            f_susp,
            model,
            ..
        } = self;
        let ground = Ground {
            road: z_road,
            deck: w_bridge,
        };
        let model = Self::built(model)?;
        if phase == Phase::Initialization {
            model.settle(ground)?;
        }
        model.wheel_positions(time, x, y);
        model.tire_forces(ground, f_tire);
        model.suspension_forces(f_susp);
        kind.update_outputs(model);
        Ok(())
    }

    /// With [`VehicleKind::INTERPOLATES`], `z_road` and `w_bridge` accept first derivatives.
    fn set_input_derivative(
        &mut self,
        of: DerivativeOf<'_>,
        _order: u32,
        value: f64,
    ) -> Result<(), ModelError> {
        let rates = match of.base {
            "z_road" if K::INTERPOLATES => &mut self.z_road_rate,
            "w_bridge" if K::INTERPOLATES => &mut self.w_bridge_rate,
            _ => return Err(of.unsupported("input derivative")),
        };
        rates[of.element] = value;
        Ok(())
    }

    /// With [`VehicleKind::INTERPOLATES`], `x`, `y` (every wheel travels at the vehicle's
    /// speed on a straight line) and `F_tire` have first derivatives.
    fn output_derivative(&mut self, of: DerivativeOf<'_>, _order: u32) -> Result<f64, ModelError> {
        let Some(model) = self.model.as_ref().filter(|_| K::INTERPOLATES) else {
            return Err(of.unsupported("output derivative"));
        };
        let (ground, rate) = self.ground();
        match of.base {
            "x" => Ok(model.speed()),
            "y" => Ok(0.0),
            "F_tire" => {
                let mut rates = vec![0.0; K::WHEELS];
                model
                    .tire_force_rates(ground, rate, &mut rates)
                    .map(|()| rates[of.element])
                    .ok_or_else(|| of.unsupported("output derivative"))
            }
            _ => Err(of.unsupported("output derivative")),
        }
    }

    fn do_step(
        &mut self,
        _ctx: &mut Context<'_>,
        time: f64,
        step: f64,
    ) -> Result<StepOutcome, ModelError> {
        let Self {
            z_road,
            w_bridge,
            z_road_rate,
            w_bridge_rate,
            model,
            ..
        } = self;
        let model = Self::built(model)?;
        let ground = Ground {
            road: z_road,
            deck: w_bridge,
        };
        let held = z_road_rate
            .iter()
            .chain(w_bridge_rate.iter())
            .all(|&r| r == 0.0);
        if held {
            model.step(time, step, ground)?;
        } else {
            let rate = Ground {
                road: z_road_rate,
                deck: w_bridge_rate,
            };
            model.step_ramp(time, step, ground, rate)?;
            // The inputs stand at their end values until the master sets new ones.
            for (z, r) in z_road.iter_mut().zip(z_road_rate.iter()) {
                *z += r * step;
            }
            for (w, r) in w_bridge.iter_mut().zip(w_bridge_rate.iter()) {
                *w += r * step;
            }
        }
        Ok(StepOutcome::Complete)
    }
}
