//! A rigid-body road vehicle with 1 to 5 axles, two wheels each, in SI and without FMI code.
//!
//! One rigid body (bounce, pitch, roll about its centre of mass) stands on its wheels through
//! per-wheel suspensions (spring and viscous damper) and tires (spring and damper, point
//! contact, lift-off). Each axle's unsprung mass is split equally between its two wheels,
//! which move vertically on their own (independent suspension, or, for consecutive axles of
//! one `group`, hung from load-equalizing rockers on each side); an axle of mass 0 puts
//! suspension and tire in series between the body and the road. The model is the classical
//! vehicle of the vehicle–bridge interaction literature, from the single moving sprung mass
//! (one axle, no unsprung mass, rigid tire) to a five-axle tractor–semitrailer taken as one
//! rigid body, with small rotations (linear kinematics).
//!
//! ```
//! use vehicle_model::{Preset, Vehicle};
//! let mut car = Vehicle::new(Preset::QuarterCar.params())?;
//! let weight: f64 = car.tire_forces().iter().sum();
//! assert!((weight - car.params().weight()).abs() < 1e-6 * weight);
//! car.step(0.0, 1e-3, &[0.01; 10])?;
//! assert!(car.tire_forces().iter().all(|&f| f >= 0.0));
//! # Ok::<(), vehicle_model::VehicleError>(())
//! ```
//!
//! Module map: [`params`] parameters and their checks; [`presets`] the vehicles of the
//! literature as parameter sets; [`system`] the wheels, forces and equations of motion;
//! [`vehicle`] state, stepping and outputs; `modes` the linear
//! natural frequencies and damped modes ([`Mode`]); `seam` the vehicle as a
//! `vehicle_api::VehicleModel`; `axles` a vehicle known by its axle loads alone as a
//! [`table::Table`].
#![forbid(unsafe_code)]

mod axles;
mod error;
mod modes;
pub mod params;
pub mod presets;
mod seam;
pub mod system;
pub mod table;
pub mod vehicle;

pub use axles::GROUP_SPACING;
pub use error::VehicleError;
pub use modes::Mode;
pub use params::{AXLES, G, VehicleParams, WHEELS};
pub use presets::Preset;
pub use system::{COORDINATE_NAMES, COORDINATES};
pub use vehicle::{MAX_SUBSTEPS, Vehicle};
