//! A nonlinear model of the AASHTO HS20-44 tractor–semitrailer of the dissertation
//! (chapter IV, data of Appendix A), in SI units and without any FMI code.
//!
//! Five rigid bodies — tractor, semitrailer, steer, tractor and trailer axle — joined by
//! leaf-spring suspensions (linear spring, viscous damper, interleaf friction) and standing on
//! six point-contact tires that can lose contact. The fifth wheel is a vertical constraint, so
//! 11 degrees of freedom drive the 12 reported coordinates of the dissertation
//! ([`kinematics`]). The caller supplies, per communication step, the contact-surface
//! elevation under each wheel (road up minus bridge deflection), held over the step; the
//! model integrates internally on its own fixed grid ([`integrator`]).
//!
//! ```
//! use truck_model::{Truck, TruckParams};
//! let mut truck = Truck::new(TruckParams { speed: 20.0, ..TruckParams::default() })?;
//! truck.settle([0.0; 6])?;
//! let (x, _y) = truck.wheel_positions(0.0);
//! let road = x.map(|xi| if xi > -1.0 { 0.01 } else { 0.0 });
//! truck.step(0.0, 1e-3, &road)?;
//! assert!(truck.tire_forces().iter().all(|&f| f >= 0.0));
//! # Ok::<(), truck_model::TruckError>(())
//! ```
//!
//! Module map: [`params`] data and parameter table; [`kinematics`] coordinates, pivot
//! constraint, deflections; [`system`] equations of motion and matrices; [`friction`] the
//! leaf-spring friction law; [`integrator`] the stepper; [`modes`] natural modes; [`truck`]
//! state and outputs; `seam` the truck as a `vehicle_api::VehicleModel`; [`crossing`] one run along a road reduced to peak forces (tables 2–5).
#![forbid(unsafe_code)]

pub mod crossing;
mod error;
pub mod friction;
pub mod integrator;
pub mod kinematics;
pub mod modes;
pub mod params;
mod seam;
pub mod system;
pub mod table;
pub mod truck;

pub use crossing::{Crossing, cross};
pub use error::TruckError;
pub use integrator::MAX_SUBSTEPS;
pub use kinematics::{
    COORDINATE_DESCRIPTIONS, COORDINATE_NAMES, COORDINATE_UNITS, DOF_NAMES, NCOORD, NDOF,
};
pub use modes::{Body, Mode, ModeLabel, Motion};
pub use params::{Bound, Coupling, FrictionLaw, PARAMS, ParamField, Start, TruckParams};
pub use system::{DofMatrix, DofVector};
pub use truck::{STATE_LEN, Truck};
