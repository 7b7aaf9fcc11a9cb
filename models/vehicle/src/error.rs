//! The crate's one error type: each variant names the parameter (as the FMI unit spells it)
//! and the value, or the time and wheel at which stepping failed.

use thiserror::Error;

/// Everything that can go wrong when building or stepping a [`crate::Vehicle`].
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VehicleError {
    /// A parameter is outside its range.
    #[error("parameter {name} = {value} must be {requirement}")]
    InvalidParameter {
        /// FMI name, e.g. `k_tire[2]`.
        name: String,
        /// The value given.
        value: f64,
        /// What it must be, e.g. `"> 0"`.
        requirement: &'static str,
    },
    /// Static equilibrium would need a tire to pull.
    #[error(
        "no static equilibrium with every tire in compression: wheel {wheel} would carry {force} N"
    )]
    TireInTension {
        /// Wheel number (1-based).
        wheel: usize,
        /// Its static force (N, compression +).
        force: f64,
    },
    /// The static stiffness is singular (a rigid-body motion is not held by any spring).
    #[error("the vehicle has no static equilibrium: its stiffness matrix is singular")]
    Singular,
    /// A contact elevation is NaN or infinite.
    #[error("contact elevation under wheel {wheel} must be finite, got {value}")]
    NonFiniteContact {
        /// Wheel number (1-based).
        wheel: usize,
        /// The value given.
        value: f64,
    },
    /// A step size that is not finite and > 0.
    #[error("step at t = {t} s must have a finite size > 0, got {h}")]
    InvalidStep {
        /// Time of the step (s).
        t: f64,
        /// Its size (s).
        h: f64,
    },
    /// One step would take more internal sub-steps than [`crate::MAX_SUBSTEPS`] (a huge
    /// step): refused so that a call always returns.
    #[error(
        "step h = {h} s at t = {t} s needs {substeps} internal sub-steps of {substep} s, more \
         than the limit MAX_SUBSTEPS = {limit} per step"
    )]
    TooManySubsteps {
        /// Time of the step (s).
        t: f64,
        /// Its size (s).
        h: f64,
        /// Internal sub-step bound in force (s).
        substep: f64,
        /// Sub-steps the step would need (possibly infinite).
        substeps: f64,
        /// The limit.
        limit: usize,
    },
    /// The state became NaN or infinite.
    #[error("the vehicle's state diverged in the step from t = {t} s")]
    Diverged {
        /// Time of the step (s).
        t: f64,
    },
}
