//! The `vehicle` unit: the rigid-body vehicle of `vehicle-model` (1 to 5 axles) behind the
//! FMI 2.0 Co-Simulation interface, with the variables of docs/CONTRACT.md.
//!
//! A thin adapter, with the life cycle of `truck_hs20`: while the master initializes, every
//! output request settles the vehicle in static equilibrium on the contact surface it sees
//! (`z_road − w_bridge`); `fmi2DoStep` integrates with the contact held; `F_tire` (the one
//! output with direct feedthrough) is computed on the current inputs. Wheels beyond `2·axles`
//! output 0 and their inputs are ignored. Bad parameters are refused at
//! `fmi2ExitInitializationMode`, the message naming the variable and its value.
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};
use unit_api::{CoSimModel, Context, Experiment, ModelError, Phase, StepOutcome, VarTable};
use vehicle_model::{AXLES, COORDINATE_NAMES, COORDINATES, Vehicle, VehicleParams, WHEELS};

/// The unit's state: parameters as set, inputs, the model once built, and the outputs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct VehicleUnit {
    /// The FMI parameters, in the model's own struct.
    pub params: VehicleParams,
    /// Road elevation under each wheel (m, up).
    pub z_road: [f64; WHEELS],
    /// Deck deflection under each wheel (m, down).
    pub w_bridge: [f64; WHEELS],
    vehicle: Option<Vehicle>,
    /// Wheel contact positions along the road (m).
    pub x: [f64; WHEELS],
    /// Wheel contact positions across the road (m, left +).
    pub y: [f64; WHEELS],
    /// Tire forces (N, compression +, ≥ 0).
    pub f_tire: [f64; WHEELS],
    /// Suspension forces (N, compression +).
    pub f_susp: [f64; WHEELS],
    /// Coordinates from static equilibrium: bounce, pitch, roll, wheels.
    pub coordinates: [f64; COORDINATES],
    /// Body vertical acceleration (m/s², up).
    pub a_body: f64,
}

impl Default for VehicleUnit {
    /// The quarter car preset ([`VehicleParams::default`]).
    fn default() -> Self {
        Self {
            params: VehicleParams::default(),
            z_road: [0.0; WHEELS],
            w_bridge: [0.0; WHEELS],
            vehicle: None,
            x: [0.0; WHEELS],
            y: [0.0; WHEELS],
            f_tire: [0.0; WHEELS],
            f_susp: [0.0; WHEELS],
            coordinates: [0.0; COORDINATES],
            a_body: 0.0,
        }
    }
}

impl VehicleUnit {
    /// The contact surface under each wheel (m, up).
    pub fn contact(&self) -> [f64; WHEELS] {
        std::array::from_fn(|i| self.z_road[i] - self.w_bridge[i])
    }

    fn vehicle(&mut self) -> Result<&mut Vehicle, ModelError> {
        self.vehicle
            .as_mut()
            .ok_or_else(|| ModelError::new("vehicle used before initialization"))
    }
}

/// Descriptions of the body coordinates, in the order of [`COORDINATE_NAMES`].
const BODY: [(&str, &str); 3] = [
    (
        "m",
        "Body bounce at its centre of mass from static equilibrium (up)",
    ),
    (
        "rad",
        "Body pitch from static equilibrium (nose up); 0 with one axle",
    ),
    ("rad", "Body roll from static equilibrium (left side up)"),
];

impl CoSimModel for VehicleUnit {
    const NAME: &'static str = "vehicle";
    const DESCRIPTION: &'static str = "Rigid-body road vehicle with 1 to 5 axles: body bounce, pitch and roll, wheel masses, suspensions and tires that can lift off";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: 2.0,
        step_size: 1e-3,
    };

    #[rustfmt::skip]
    fn variables() -> VarTable<Self> {
        let table = VarTable::<Self>::new()
            .integer_parameter("axles", "Number of axles, 1..5 (two wheels each: axle k has wheels 2k-1 left, 2k right)",
                |m, _| m.params.axles as i32, |m, _, v| m.params.axles = usize::try_from(v).unwrap_or(0))
            .parameter("m_body", "kg", "Body (sprung) mass", |m, _| m.params.m_body, |m, _, v| m.params.m_body = v)
            .parameter("I_pitch", "kg.m2", "Body pitch inertia about its centre of mass (not read with one axle)", |m, _| m.params.i_pitch, |m, _, v| m.params.i_pitch = v)
            .parameter("I_roll", "kg.m2", "Body roll inertia about its centre of mass", |m, _| m.params.i_roll, |m, _, v| m.params.i_roll = v)
            .parameters("axle_x", AXLES, "m", "Axle position behind the body's centre of mass (negative ahead of it)", |m, i| m.params.axle_x[i], |m, i, v| m.params.axle_x[i] = v)
            .parameters("track", AXLES, "m", "Wheel gauge of the axle", |m, i| m.params.track[i], |m, i, v| m.params.track[i] = v)
            .parameters("m_axle", AXLES, "kg", "Unsprung mass of the axle, half on each wheel; 0: none (suspension and tire in series)", |m, i| m.params.m_axle[i], |m, i, v| m.params.m_axle[i] = v)
            .parameters("k_susp", AXLES, "N/m", "Suspension stiffness per wheel", |m, i| m.params.k_susp[i], |m, i, v| m.params.k_susp[i] = v)
            .parameters("c_susp", AXLES, "N.s/m", "Suspension damping per wheel", |m, i| m.params.c_susp[i], |m, i, v| m.params.c_susp[i] = v)
            .parameters("k_tire", AXLES, "N/m", "Tire stiffness per wheel; with m_axle = 0, 0 means no tire (suspension on the contact point)", |m, i| m.params.k_tire[i], |m, i, v| m.params.k_tire[i] = v)
            .parameters("c_tire", AXLES, "N.s/m", "Tire damping per wheel", |m, i| m.params.c_tire[i], |m, i, v| m.params.c_tire[i] = v)
            .parameter("speed", "m/s", "Forward speed", |m, _| m.params.speed, |m, _, v| m.params.speed = v)
            .parameter("x0", "m", "Position of axle 1 at t = 0", |m, _| m.params.x0, |m, _, v| m.params.x0 = v)
            .parameter("y0", "m", "Lateral offset of the vehicle's centre line (left +)", |m, _| m.params.y0, |m, _, v| m.params.y0 = v)
            .inputs("z_road", WHEELS, "m", "Road elevation under the wheel (up)", |m, i| m.z_road[i], |m, i, v| m.z_road[i] = v)
            .inputs("w_bridge", WHEELS, "m", "Deck deflection under the wheel (down; 0 off the bridge); contact surface = z_road - w_bridge", |m, i| m.w_bridge[i], |m, i, v| m.w_bridge[i] = v)
            .outputs("x", WHEELS, "m", "Wheel contact position along the road (axle 1 at x0 + speed*t); 0 for an unused wheel", |m, i| m.x[i])
            .outputs("y", WHEELS, "m", "Wheel contact position across the road (left +); 0 for an unused wheel", |m, i| m.y[i])
            .outputs("F_tire", WHEELS, "N", "Tire force on the contact surface (compression +, >= 0, static weight included)", |m, i| m.f_tire[i])
            .outputs("F_susp", WHEELS, "N", "Suspension force: spring with static preload and damper (compression +)", |m, i| m.f_susp[i]);
        let table = COORDINATE_NAMES.iter().zip(BODY).enumerate().fold(table, |t, (row, (name, (unit, text)))| {
            t.indexed_output(name, row, unit, text, |m, row| m.coordinates[row])
        });
        table
            .outputs("z_wheel", WHEELS, "m", "Wheel elevation from static equilibrium (up; the contact point for a rigid tire, the node for a massless axle)", |m, i| m.coordinates[3 + i])
            .output("a_body", "m/s2", "Body vertical acceleration at its centre of mass (up): the drive-by signal", |m, _| m.a_body)
            .bounds("axles", 1.0, AXLES as f64)
    }

    fn initialize(&mut self, _ctx: &mut Context<'_>, _start_time: f64) -> Result<(), ModelError> {
        self.vehicle = Some(Vehicle::new(self.params.clone())?);
        Ok(())
    }

    fn update_outputs(
        &mut self,
        _ctx: &mut Context<'_>,
        time: f64,
        phase: Phase,
    ) -> Result<(), ModelError> {
        let contact = self.contact();
        let v = self.vehicle()?;
        if phase == Phase::Initialization {
            v.settle(contact)?;
        }
        let (x, y) = v.wheel_positions(time);
        let f_tire = v.tire_forces_on(&contact);
        let (f_susp, coordinates, a) = (
            v.suspension_forces(),
            v.coordinates(),
            v.body_accelerations(),
        );
        (self.x, self.y, self.f_tire, self.f_susp) = (x, y, f_tire, f_susp);
        self.coordinates = coordinates;
        self.a_body = a[0];
        Ok(())
    }

    fn do_step(
        &mut self,
        _ctx: &mut Context<'_>,
        time: f64,
        step: f64,
    ) -> Result<StepOutcome, ModelError> {
        let contact = self.contact();
        self.vehicle()?.step(time, step, &contact)?;
        Ok(StepOutcome::Complete)
    }
}

fmi2_export::export_fmi2!(VehicleUnit);
fmi3_export::export_fmi3!(VehicleUnit);
