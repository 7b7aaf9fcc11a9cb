//! The truck as a stepping object: state, inputs held over a step, and outputs.
//!
//! This is the layer the FMI adapter talks to. It owns the state vector (coordinates,
//! velocities, friction forces), the contact elevations of the current step (zero-order hold)
//! and the internal sub-step; the physics lives in [`crate::system`] and the stepper in
//! [`crate::integrator`]. `Truck` is `Clone` (an FMU snapshot is a clone) and deterministic:
//! the same calls give bit-identical results. `step` does not allocate.
//!
//! `Truck` is also serde-serializable (an FMU's serialized state): it is written as its
//! parameters, state vector, held contact and time only; the matrices are rebuilt from the
//! parameters on reading, by the same deterministic code, so a restored truck continues bit
//! for bit like the original.

use crate::integrator::{MAX_SUBSTEPS, integrate, integrate_ramp, substeps};
use crate::kinematics::{NCOORD, NDOF};
use crate::modes::{Mode, max_omega, natural_modes};
use crate::system::{DofMatrix, StateVec, System};
use crate::{Start, TruckError, TruckParams};
use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

/// Largest `ω·h` allowed for the stiffest (leaf springs stuck) linear mode: RK4's phase error
/// per step is then ~ (ωh)⁵/120 ≈ 3e-4 and stability has a factor 5 of margin.
const MAX_OMEGA_H: f64 = 0.5;

/// Length of the integrated state vector ([`Truck::state`]): the 11 independent
/// coordinates ([`crate::DOF_NAMES`]), their velocities, and the six friction forces.
pub const STATE_LEN: usize = crate::system::NSTATE;

/// The 12-coordinate HS20-44 tractor–semitrailer.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(into = "TruckRepr", try_from = "TruckRepr")]
pub struct Truck {
    params: TruckParams,
    sys: System,
    y: StateVec,
    contact: [f64; 6],
    time: f64,
    dt_max: f64,
    /// Tire forces at rest on the flat road ([`Truck::static_tire_forces`]).
    static_loads: [f64; 6],
}

/// What a serialized [`Truck`] holds: everything that is not derived from the parameters.
#[derive(Serialize, Deserialize)]
struct TruckRepr {
    params: TruckParams,
    state: [f64; crate::system::NSTATE],
    contact: [f64; 6],
    time: f64,
}

impl From<Truck> for TruckRepr {
    fn from(truck: Truck) -> Self {
        Self {
            state: truck.y.into(),
            params: truck.params,
            contact: truck.contact,
            time: truck.time,
        }
    }
}

impl TryFrom<TruckRepr> for Truck {
    type Error = TruckError;

    /// Rebuilds the matrices from the parameters (validated again: the bytes may come from
    /// anywhere) and puts the saved state back.
    fn try_from(repr: TruckRepr) -> Result<Self, TruckError> {
        let mut truck = Truck::new(repr.params)?;
        check_contact(&repr.contact)?;
        truck.y = StateVec::from(repr.state);
        truck.contact = repr.contact;
        truck.time = repr.time;
        Ok(truck)
    }
}

fn check_contact(contact: &[f64; 6]) -> Result<(), TruckError> {
    match contact.iter().position(|r| !r.is_finite()) {
        Some(i) => Err(TruckError::NonFiniteContact {
            wheel: i + 1,
            value: contact[i],
        }),
        None => Ok(()),
    }
}

impl Truck {
    /// Validates `params` and builds the truck at rest in static equilibrium on a flat
    /// contact surface at elevation 0 (or unloaded, as `params.start` says; the equilibrium
    /// must exist either way).
    pub fn new(params: TruckParams) -> Result<Self, TruckError> {
        params.validate()?;
        let sys = System::new(&params);
        let omega = max_omega(&sys.mass, &sys.stiffness_stuck());
        let dt_max = params.max_substep.min(MAX_OMEGA_H / omega);
        // The statics on the flat road exist whatever the start state (or the truck is refused).
        let mut rest = StateVec::zeros();
        rest.fixed_rows_mut::<NDOF>(0)
            .copy_from(&sys.static_solution(&[0.0; 6])?);
        let static_loads = sys.tire_forces(&rest, &[0.0; 6]);
        let mut truck = Self {
            params,
            sys,
            y: StateVec::zeros(),
            contact: [0.0; 6],
            time: 0.0,
            dt_max,
            static_loads,
        };
        truck.settle([0.0; 6])?;
        Ok(truck)
    }

    /// The parameters.
    pub fn params(&self) -> &TruckParams {
        &self.params
    }

    /// Puts the truck at rest on contact elevations `contact` (m, up; wheels 1..6), in the
    /// state `params.start` names. [`Start::StaticEquilibrium`]: friction does not act at
    /// rest, every friction force is set to zero and the springs carry the whole static load
    /// (the dissertation's statics); tires that would have to pull are lifted (active-set
    /// search). [`Start::Unloaded`]: every coordinate zero, so gravity drops the truck onto
    /// its springs when it is stepped.
    pub fn settle(&mut self, contact: [f64; 6]) -> Result<(), TruckError> {
        check_contact(&contact)?;
        self.y = StateVec::zeros();
        if self.params.start == Start::StaticEquilibrium {
            let q = self.sys.static_solution(&contact)?;
            self.y.fixed_rows_mut::<NDOF>(0).copy_from(&q);
        }
        self.contact = contact;
        Ok(())
    }

    /// Tire forces (N) at rest in static equilibrium on the flat road at elevation 0, friction
    /// not acting (the statics of [`Truck::settle`]), whatever the state and `params.start`.
    pub fn static_tire_forces(&self) -> [f64; 6] {
        self.static_loads
    }

    /// Contact positions `(x, y)` (m) of wheels 1..6 at time `t`: the steer axle at
    /// `x0 + speed·t`, the tractor axle `L1` and the trailer axle `L1 + L2` behind it in the
    /// direction of travel; left wheels (odd numbers) at `y0 + D/2`, right ones at `y0 − D/2`.
    /// At a negative speed the truck is turned around (`vehicle_api::Travel::direction`):
    /// the axles behind the steer axle at larger `x`, its left wheels at `y0 − D/2`.
    pub fn wheel_positions(&self, t: f64) -> ([f64; 6], [f64; 6]) {
        let p = &self.params;
        let d = vehicle_api::direction(p.speed);
        let front = p.x0 + p.speed * t;
        // Subtracted one length at a time, as before directions existed: bit for bit at +x.
        let axle_x = [front, front - d * p.l[0], front - d * p.l[0] - d * p.l[1]];
        let x = std::array::from_fn(|i| axle_x[i / 2]);
        let y = std::array::from_fn(|i| {
            let half = d * 0.5 * p.d[i / 2];
            if i % 2 == 0 { p.y0 + half } else { p.y0 - half }
        });
        (x, y)
    }

    /// Advances the state from communication point `t` over `h` (s) with the contact
    /// elevations `contact` (m, up: road elevation minus bridge deflection) held constant.
    /// The internal sub-step is `h/n` with `n = ⌈h / substep()⌉`. The contact surface is
    /// taken as level over the step (zero-order hold), so a tire damper sees only the wheel's
    /// own velocity. On error the state is unchanged. No heap allocation.
    pub fn step(&mut self, t: f64, h: f64, contact: &[f64; 6]) -> Result<(), TruckError> {
        let n = self.substeps(t, h, &[contact])?;
        let mut y = self.y;
        integrate(&self.sys, &mut y, contact, h / n as f64, n);
        self.accept(t, h, y, *contact)
    }

    /// The number of internal sub-steps of a step `h` at `t` on these contact elevations,
    /// or why there is no such step (checked in this order: the step, the elevations, the
    /// sub-step limit).
    fn substeps(&self, t: f64, h: f64, contacts: &[&[f64; 6]]) -> Result<usize, TruckError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(TruckError::InvalidStep { t, h });
        }
        for contact in contacts {
            check_contact(contact)?;
        }
        substeps(h, self.dt_max).map_err(|substeps| TruckError::TooManySubsteps {
            t,
            h,
            substep: self.dt_max,
            substeps,
            limit: MAX_SUBSTEPS,
        })
    }

    /// Takes the state `y` integrated over the step `h` from `t`, ending on `contact`,
    /// unless it diverged (then the state is unchanged).
    fn accept(&mut self, t: f64, h: f64, y: StateVec, contact: [f64; 6]) -> Result<(), TruckError> {
        if y.iter().any(|v| !v.is_finite()) {
            return Err(TruckError::Diverged { t });
        }
        self.y = y;
        self.contact = contact;
        self.time = t + h;
        Ok(())
    }

    /// [`Truck::step`] with the contact elevations moving linearly over the step, `contact +
    /// rate·s` at `s` into it (m, m/s): an interpolated input (FMI 2.0
    /// `fmi2SetRealInputDerivatives` of order 1). The same sub-step grid; each Runge–Kutta
    /// stage sees the contact of its own time, and the contact at the end of the step is
    /// `contact + rate·h`. As in [`Truck::step`] the tire damper sees the wheel's velocity
    /// only (the contact rate enters through the elevation, not the damper), so a zero
    /// `rate` is the zero-order hold; [`Truck::step`] is the cheaper call for it. On error
    /// the state is unchanged.
    pub fn step_ramp(
        &mut self,
        t: f64,
        h: f64,
        contact: &[f64; 6],
        rate: &[f64; 6],
    ) -> Result<(), TruckError> {
        let end: [f64; 6] = std::array::from_fn(|i| contact[i] + rate[i] * h);
        let n = self.substeps(t, h, &[contact, &end])?;
        let mut y = self.y;
        integrate_ramp(&self.sys, &mut y, contact, rate, h / n as f64, n);
        self.accept(t, h, y, end)
    }

    /// Time rates of the tire forces (N/s) of the current state on contact elevations
    /// `contact` moving at `rate` (m/s): `K_ty·(ṙ − ż_w) − D_ty·z̈_w` for a tire in contact
    /// (the derivative of `tire_forces_on`), 0 for one that is lifted. An output derivative.
    pub fn tire_force_rates(&self, contact: &[f64; 6], rate: &[f64; 6]) -> [f64; 6] {
        self.sys.tire_force_rates(&self.y, contact, rate)
    }

    /// The integrated state (see [`STATE_LEN`]): what a monolithic solver that couples this
    /// truck with other models in one ODE system integrates.
    pub fn state(&self) -> [f64; STATE_LEN] {
        self.y.into()
    }

    /// The right-hand side `ẏ = F(y, r)` of the equations of motion at state `state` on the
    /// contact elevations `contact` (m, up), the one every step integrates. For a monolithic
    /// solver; the truck itself is not changed.
    pub fn state_rate(&self, state: &[f64; STATE_LEN], contact: &[f64; 6]) -> [f64; STATE_LEN] {
        self.sys.derivative(&StateVec::from(*state), contact).into()
    }

    /// Tire forces (N) of state `state` on `contact`, as [`Truck::tire_forces_on`].
    pub fn tire_forces_of(&self, state: &[f64; STATE_LEN], contact: &[f64; 6]) -> [f64; 6] {
        self.sys.tire_forces(&StateVec::from(*state), contact)
    }

    /// Largest relaxation rate of the friction states of `state` (1/s): an explicit
    /// integrator's step must stay below about 1 over it (the truck's own stepper splits its
    /// sub-steps to keep the product ≤ 1).
    pub fn friction_relaxation_of(&self, state: &[f64; STATE_LEN]) -> f64 {
        self.sys.friction_relaxation(&StateVec::from(*state))
    }

    /// Time at the end of the last step (s); 0 after construction.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Internal sub-step bound actually used (s): `max_substep`, or less if the stiffest
    /// mode (leaf springs stuck) needs it.
    pub fn substep(&self) -> f64 {
        self.dt_max
    }

    /// Contact elevations of the last step (m).
    pub fn contact(&self) -> [f64; 6] {
        self.contact
    }

    /// The 12 reported coordinates ([`crate::COORDINATE_NAMES`]; m, rad).
    pub fn coordinates(&self) -> [f64; NCOORD] {
        let p = self.sys.kin.t * self.y.fixed_rows::<NDOF>(0);
        std::array::from_fn(|i| p[i])
    }

    /// Their time derivatives (m/s, rad/s).
    pub fn velocities(&self) -> [f64; NCOORD] {
        let p = self.sys.kin.t * self.y.fixed_rows::<NDOF>(NDOF);
        std::array::from_fn(|i| p[i])
    }

    /// Tire forces of wheels 1..6 (N, compression +, ≥ 0, static weight included) on the
    /// contact of the last step or settle.
    pub fn tire_forces(&self) -> [f64; 6] {
        self.sys.tire_forces(&self.y, &self.contact)
    }

    /// Tire forces of the current state on other contact elevations `contact` (m, up): the
    /// direct feedthrough of a contact surface that changed since the last step (an FMI
    /// master that sets new inputs before reading outputs). Equal to [`Truck::tire_forces`]
    /// when `contact` is [`Truck::contact`].
    pub fn tire_forces_on(&self, contact: &[f64; 6]) -> [f64; 6] {
        self.sys.tire_forces(&self.y, contact)
    }

    /// Total force in suspensions 1..6 (N, compression +): spring (with static preload),
    /// viscous damper and friction.
    pub fn suspension_forces(&self) -> [f64; 6] {
        self.sys.suspension_forces(&self.y)
    }

    /// Friction part of the suspension forces (N, resists compression +, |f| ≤ Fy).
    pub fn friction_forces(&self) -> [f64; 6] {
        self.sys.friction_forces(&self.y)
    }

    /// Spring parts `K_sy·U_sy` of suspensions 1..6 (N, compression +, static preload
    /// included) and their compression rates `U̇_sy` (m/s): eq. 4.31 reports the suspension
    /// force as `K·U ± Fy` from these, without the damper.
    pub fn spring_forces_and_rates(&self) -> ([f64; 6], [f64; 6]) {
        self.sys.spring_forces_and_rates(&self.y)
    }

    /// Vertical force of the fifth wheel on the semitrailer (N, up +).
    pub fn pivot_force(&self) -> f64 {
        self.sys.pivot_force(&self.y, &self.contact)
    }

    /// Mechanical energy (J): kinetic, springs, tires and gravity (friction not included).
    pub fn energy(&self) -> f64 {
        self.sys.energy(&self.y, &self.contact)
    }

    /// Mass matrix over the 11 independent degrees of freedom ([`crate::DOF_NAMES`]).
    pub fn mass_matrix(&self) -> DofMatrix {
        self.sys.mass
    }

    /// Linear stiffness matrix (all tires in contact, friction left out).
    pub fn stiffness_matrix(&self) -> DofMatrix {
        self.sys.stiffness()
    }

    /// Linear viscous damping matrix (all tires in contact).
    pub fn damping_matrix(&self) -> DofMatrix {
        self.sys.damping()
    }

    /// The constraint matrix `T` (12 × 11): reported coordinates `p = T q`.
    pub fn constraint_matrix(&self) -> SMatrix<f64, NCOORD, NDOF> {
        self.sys.kin.t
    }

    /// The 11 natural modes of the linearised undamped, frictionless truck, ascending. With
    /// [`crate::Coupling::LeverRatioAsPrinted`] K is not symmetric and these are the modes of
    /// its symmetric part (the true eigenvalues of M⁻¹K include a complex pair there).
    pub fn natural_modes(&self) -> Vec<Mode> {
        natural_modes(&self.sys)
    }
}
