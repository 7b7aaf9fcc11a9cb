//! The `truck_hs20` unit: the 12-coordinate AASHTO HS20-44 tractor–semitrailer of
//! `truck-model` behind the FMI 2.0 Co-Simulation interface of DESIGN.md.
//!
//! A thin adapter. Parameters are every row of the model's own table [`truck_model::PARAMS`]
//! (Appendix A in SI, `speed`, `x0`, `y0` and the two numerical settings), exposed row by row
//! so that no parameter is retyped here. The inputs `z_road[i]` and `w_bridge[i]` make the
//! contact surface `z_road − w_bridge` under each wheel.
//!
//! Life cycle and the choices behind it:
//! - While the master initializes, every output request settles the truck at rest in static
//!   equilibrium on the contact surface it currently sees, so a master can iterate its
//!   initialization loop (road → truck → bridge → truck) until the contact is consistent.
//! - `fmi2DoStep(t, h)` integrates with the contact held over the step (zero-order hold), or,
//!   when the master set input derivatives of `z_road`/`w_bridge` (`canInterpolateInputs`),
//!   with the contact moving linearly over it; the outputs `x`, `y`, `F_tire` have first
//!   derivatives (`maxOutputDerivativeOrder = 1`).
//! - Outputs at a communication point are the state there and, for `F_tire` (the one output
//!   with direct feedthrough), the contact surface of the *current* inputs: a tire force is
//!   `K·(r − z)` at one instant, so a master that sets new inputs before reading (Gauss–Seidel,
//!   the initialization loop) gets the force on the new surface. A master that reads before
//!   setting (Jacobi, fmpy) sees the contact of the last step, which is the same value.
//! - Bad parameters are refused at `fmi2ExitInitializationMode` by the model's validation,
//!   whose message names the parameter and its value.
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};
use truck_model::{
    COORDINATE_DESCRIPTIONS, COORDINATE_NAMES, COORDINATE_UNITS, Coupling, FrictionLaw, NCOORD,
    PARAMS, Truck, TruckParams,
};
use unit_api::{
    CoSimModel, Context, DerivativeOf, Experiment, ModelError, Phase, StepOutcome, VarTable,
};

/// Number of wheels of the contract.
pub const WHEELS: usize = 6;

/// Default forward speed (m/s, 44.7 mph): inside the dissertation's 15–50 mph range.
pub const DEFAULT_SPEED: f64 = 20.0;

/// The unit's state: parameters as set, inputs, the model once built, and the outputs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TruckUnit {
    /// The FMI parameters, in the model's own struct.
    pub params: TruckParams,
    /// Road elevation under each wheel (m, up).
    pub z_road: [f64; WHEELS],
    /// Deck deflection under each wheel (m, down; 0 off the bridge).
    pub w_bridge: [f64; WHEELS],
    /// Time derivatives of `z_road` set by the master (m/s); zero (the hold) unless set.
    pub z_road_rate: [f64; WHEELS],
    /// Time derivatives of `w_bridge` set by the master (m/s).
    pub w_bridge_rate: [f64; WHEELS],
    /// The model, built from `params` by `initialize`.
    truck: Option<Truck>,
    /// Wheel contact positions along the road (m).
    pub x: [f64; WHEELS],
    /// Wheel contact positions across the road (m, left +).
    pub y: [f64; WHEELS],
    /// Tire forces (N, compression +, ≥ 0).
    pub f_tire: [f64; WHEELS],
    /// Suspension forces (N, compression +).
    pub f_susp: [f64; WHEELS],
    /// The 12 generalized coordinates ([`COORDINATE_NAMES`]; m, rad).
    pub coordinates: [f64; NCOORD],
    /// `coupling` as set: 1 pivot constraint, 2 eq. 4.2's lever ratios with its errata
    /// corrected, 3 eq. 4.2 as printed ([`Coupling`]); checked at initialization.
    pub coupling: i32,
    /// `friction_law` as set: 1 elasto-plastic, 2 the dissertation's ±Fy ([`FrictionLaw`]).
    pub friction_law: i32,
}

/// The FMI codes of [`Coupling`], in parameter order.
const COUPLINGS: [(i32, Coupling); 3] = [
    (1, Coupling::Pivot),
    (2, Coupling::LeverRatio),
    (3, Coupling::LeverRatioAsPrinted),
];
/// The FMI codes of [`FrictionLaw`].
const FRICTION_LAWS: [(i32, FrictionLaw); 2] =
    [(1, FrictionLaw::ElastoPlastic), (2, FrictionLaw::Coulomb)];

/// The option with FMI code `code`, or an error naming the parameter and its legal codes.
fn option_of<T: Copy>(name: &str, code: i32, options: &[(i32, T)]) -> Result<T, ModelError> {
    options
        .iter()
        .find(|(c, _)| *c == code)
        .map(|(_, option)| *option)
        .ok_or_else(|| {
            let legal: Vec<String> = options.iter().map(|(c, _)| c.to_string()).collect();
            ModelError::new(format!(
                "parameter {name} = {code} must be one of {}",
                legal.join(", ")
            ))
        })
}

impl Default for TruckUnit {
    /// Appendix A of the dissertation ([`TruckParams::default`]) at [`DEFAULT_SPEED`], steer
    /// axle at x = 0, on the road centre line, on a level contact surface.
    fn default() -> Self {
        Self {
            params: TruckParams {
                speed: DEFAULT_SPEED,
                ..TruckParams::default()
            },
            z_road: [0.0; WHEELS],
            w_bridge: [0.0; WHEELS],
            z_road_rate: [0.0; WHEELS],
            w_bridge_rate: [0.0; WHEELS],
            truck: None,
            x: [0.0; WHEELS],
            y: [0.0; WHEELS],
            f_tire: [0.0; WHEELS],
            f_susp: [0.0; WHEELS],
            coordinates: [0.0; NCOORD],
            coupling: 1,
            friction_law: 1,
        }
    }
}

impl TruckUnit {
    /// The contact surface under each wheel: road elevation minus deck deflection (m, up).
    pub fn contact(&self) -> [f64; WHEELS] {
        std::array::from_fn(|i| self.z_road[i] - self.w_bridge[i])
    }

    /// The rate of the contact surface under each wheel (m/s): from the input derivatives.
    pub fn contact_rate(&self) -> [f64; WHEELS] {
        std::array::from_fn(|i| self.z_road_rate[i] - self.w_bridge_rate[i])
    }

    fn truck(&mut self) -> Result<&mut Truck, ModelError> {
        // The glue calls `initialize` before any output or step; this guards the contract.
        self.truck
            .as_mut()
            .ok_or_else(|| ModelError::new("truck_hs20 used before initialization"))
    }
}

impl CoSimModel for TruckUnit {
    const NAME: &'static str = "truck_hs20";
    const DESCRIPTION: &'static str = "AASHTO HS20-44 tractor-semitrailer, 12 coordinates, leaf-spring friction, tires that can lift off (dissertation ch. IV, appendix A)";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: 3.5,
        step_size: 1e-3,
    };

    fn variables() -> VarTable<Self> {
        let table = PARAMS
            .iter()
            .enumerate()
            .fold(VarTable::<Self>::new(), |table, (row, field)| {
                table.indexed_parameter(
                    field.name,
                    row,
                    field.unit,
                    field.description,
                    |m, row| (PARAMS[row].get)(&m.params),
                    |m, row, v| (PARAMS[row].set)(&mut m.params, v),
                )
            })
            .inputs("z_road", WHEELS, "m", "Road elevation under the wheel (up)",
                |m, i| m.z_road[i], |m, i, v| m.z_road[i] = v)
            .inputs("w_bridge", WHEELS, "m", "Deck deflection under the wheel (down; 0 off the bridge); contact surface = z_road - w_bridge",
                |m, i| m.w_bridge[i], |m, i, v| m.w_bridge[i] = v)
            .outputs("x", WHEELS, "m", "Wheel contact position along the road (steer axle at x0 + speed*t)", |m, i| m.x[i])
            .outputs("y", WHEELS, "m", "Wheel contact position across the road (left +)", |m, i| m.y[i])
            // Contact positions follow the truck's travel, not the road or deck inputs.
            .without_feedthrough("x")
            .without_feedthrough("y")
            .outputs("F_tire", WHEELS, "N", "Tire force on the contact surface (compression +, >= 0, static weight included)", |m, i| m.f_tire[i])
            .outputs("F_susp", WHEELS, "N", "Suspension force: spring with static preload, damper and leaf friction (compression +)", |m, i| m.f_susp[i]);
        COORDINATE_NAMES
            .iter()
            .enumerate()
            .fold(table, |table, (row, name)| {
                table.indexed_output(
                    name,
                    row,
                    COORDINATE_UNITS[row],
                    COORDINATE_DESCRIPTIONS[row],
                    |m, row| m.coordinates[row],
                )
            })
            // Appended after the coordinates so that every earlier value reference stays.
            .integer_parameter("coupling", "Tractor-semitrailer coupling: 1 = fifth wheel as a pivot constraint (derived from the energies, default); 2 = eq. 4.2 lever ratios with its sign errata corrected; 3 = eq. 4.2 as printed (not symmetric, unstable on rough roads)",
                |m, _| m.coupling, |m, _, v| m.coupling = v)
            .integer_parameter("friction_law", "Leaf-spring friction: 1 = elasto-plastic (default); 2 = +Fy sign(relative velocity) added to the spring force, as the dissertation states it",
                |m, _| m.friction_law, |m, _, v| m.friction_law = v)
            .bounds("coupling", 1.0, 3.0)
            .bounds("friction_law", 1.0, 2.0)
    }

    fn initialize(&mut self, _ctx: &mut Context<'_>, _start_time: f64) -> Result<(), ModelError> {
        self.params.coupling = option_of("coupling", self.coupling, &COUPLINGS)?;
        self.params.friction_law = option_of("friction_law", self.friction_law, &FRICTION_LAWS)?;
        self.truck = Some(Truck::new(self.params.clone())?);
        Ok(())
    }

    fn update_outputs(
        &mut self,
        _ctx: &mut Context<'_>,
        time: f64,
        phase: Phase,
    ) -> Result<(), ModelError> {
        let contact = self.contact();
        let truck = self.truck()?;
        if phase == Phase::Initialization {
            truck.settle(contact)?;
        }
        let (x, y) = truck.wheel_positions(time);
        let f_tire = truck.tire_forces_on(&contact);
        let f_susp = truck.suspension_forces();
        let coordinates = truck.coordinates();
        (self.x, self.y, self.f_tire, self.f_susp) = (x, y, f_tire, f_susp);
        self.coordinates = coordinates;
        Ok(())
    }

    /// `z_road` and `w_bridge` interpolate: with first derivatives the contact surface moves
    /// linearly over the step inside the sub-steps (`Truck::step_ramp`).
    const CAN_INTERPOLATE_INPUTS: bool = true;
    /// `x`, `y` and `F_tire` have first derivatives.
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    fn set_input_derivative(
        &mut self,
        of: DerivativeOf<'_>,
        _order: u32,
        value: f64,
    ) -> Result<(), ModelError> {
        let rates = match of.base {
            "z_road" => &mut self.z_road_rate,
            "w_bridge" => &mut self.w_bridge_rate,
            _ => return Err(of.unsupported("input derivative")),
        };
        rates[of.element] = value;
        Ok(())
    }

    fn output_derivative(&mut self, of: DerivativeOf<'_>, _order: u32) -> Result<f64, ModelError> {
        let (contact, rate) = (self.contact(), self.contact_rate());
        let truck = self.truck()?;
        match of.base {
            // Every wheel travels at the truck's speed, on a straight line.
            "x" => Ok(truck.params().speed),
            "y" => Ok(0.0),
            "F_tire" => Ok(truck.tire_force_rates(&contact, &rate)[of.element]),
            _ => Err(of.unsupported("output derivative")),
        }
    }

    fn do_step(
        &mut self,
        _ctx: &mut Context<'_>,
        time: f64,
        step: f64,
    ) -> Result<StepOutcome, ModelError> {
        let (contact, rate) = (self.contact(), self.contact_rate());
        if rate.iter().all(|&r| r == 0.0) {
            self.truck()?.step(time, step, &contact)?;
        } else {
            self.truck()?.step_ramp(time, step, &contact, &rate)?;
            // The inputs stand at their end values until the master sets new ones.
            for i in 0..WHEELS {
                self.z_road[i] += self.z_road_rate[i] * step;
                self.w_bridge[i] += self.w_bridge_rate[i] * step;
            }
        }
        Ok(StepOutcome::Complete)
    }
}

fmi2_export::export_fmi2!(TruckUnit);
fmi3_export::export_fmi3!(TruckUnit);
