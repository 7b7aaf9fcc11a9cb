//! The stepper: classical fourth-order Runge–Kutta on a fixed internal grid.
//!
//! Why RK4 with a fixed sub-step: the stiffest motion is the tractor axle on its stuck leaf
//! springs (110.6 Hz with the default β; 16.1 Hz for the free trailer-axle tramp); with a
//! sub-step of 0.25 ms the largest `ω·h` is 0.17, far inside RK4's stability limit (2.8 on
//! the imaginary axis), so an implicit method buys nothing and RK4's accuracy is spent on
//! the motion that matters. The contact and friction
//! non-smoothness (a kink in `max(0, ·)` and `|U̇|`, no jumps) lowers the observed order but
//! not convergence. A fixed sub-step that divides the communication step makes the result
//! independent of how the caller chops time: `n = ⌈h/h_max⌉` equal sub-steps per call, so
//! any communication step that is a multiple of `h_max` reproduces the same grid bit for bit.
//!
//! One stiffness is not fixed: a slipping friction state relaxes at the rate `|∂ḟ/∂f|`, between
//! `|U̇|/β` and `RATE_FACTOR·|U̇|/β` (see [`crate::friction`]), which a hard bump pushes to
//! 10⁴ per second. Each sub-step is therefore split into `m` equal RK4 steps with `m` chosen
//! from the local rate at its start (floored at `|U̇|/β`) so that `dt` times that rate stays
//! ≤ 1 (RK4's real-axis stability limit is 2.78). The decision depends only on the state on the
//! fixed grid, so the independence from the communication step is kept.

use crate::system::{StateVec, System};
use vehicle_api::{ramp, rk4};

/// Most internal sub-steps one communication step may take (each split at most
/// `MAX_SPLIT` times): 250 s of simulated time at the default 0.25 ms sub-step, a few
/// seconds of work. A larger step is refused rather than run for hours (h = 1e300).
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// Number of equal sub-steps for a communication step `h` with bound `h_max`, or the
/// (possibly infinite) count when it exceeds [`MAX_SUBSTEPS`].
pub(crate) fn substeps(h: f64, h_max: f64) -> Result<usize, f64> {
    // The relative slack keeps h = 4·h_max from rounding up to 5 sub-steps.
    let n = ((h / h_max) * (1.0 - 1e-12)).ceil().max(1.0);
    if n <= MAX_SUBSTEPS as f64 {
        Ok(n as usize)
    } else {
        Err(n)
    }
}

/// Largest `dt` × friction relaxation rate allowed in one RK4 step.
const MAX_FRICTION_RATE_DT: f64 = 1.0;
/// Cap on the split of one sub-step (a state this violent is diverging anyway).
const MAX_SPLIT: f64 = 256.0;

/// The RK4 steps of one sub-step `dt` from `y`: as many as keep `dt` × the friction
/// relaxation rate at most [`MAX_FRICTION_RATE_DT`] each (at most [`MAX_SPLIT`]), and their size.
fn split(sys: &System, y: &StateVec, dt: f64) -> (usize, f64) {
    let split = (dt * sys.friction_relaxation(y) / MAX_FRICTION_RATE_DT)
        .ceil()
        .clamp(1.0, MAX_SPLIT);
    (split as usize, dt / split)
}

/// Advances `y` by `n` sub-steps of size `dt` with the contact elevations `r` held.
pub(crate) fn integrate(sys: &System, y: &mut StateVec, r: &[f64; 6], dt: f64, n: usize) {
    for _ in 0..n {
        let (m, h) = split(sys, y, dt);
        for _ in 0..m {
            rk4(y, h, |y, _| sys.derivative(y, r));
        }
    }
}

/// [`integrate`] with the contact elevations moving linearly over the step, `r0 + rate·s` at
/// offset `s` (an interpolated input: the same grid and friction splits, each RK4 stage on
/// the contact of its own time).
pub(crate) fn integrate_ramp(
    sys: &System,
    y: &mut StateVec,
    r0: &[f64; 6],
    rate: &[f64; 6],
    dt: f64,
    n: usize,
) {
    for j in 0..n {
        let (m, h) = split(sys, y, dt);
        for k in 0..m {
            let s = j as f64 * dt + k as f64 * h;
            rk4(y, h, |y, off| sys.derivative(y, &ramp(r0, rate, s + off)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{MAX_SUBSTEPS, substeps};

    #[test]
    fn substep_count_is_exact_for_multiples() {
        assert_eq!(substeps(1e-3, 0.25e-3), Ok(4));
        assert_eq!(substeps(0.5e-3, 0.25e-3), Ok(2));
        assert_eq!(substeps(2e-3, 0.25e-3), Ok(8));
        assert_eq!(substeps(1e-3, 0.3e-3), Ok(4));
        assert_eq!(substeps(1e-5, 0.25e-3), Ok(1));
    }

    #[test]
    fn huge_steps_exceed_the_limit_instead_of_saturating() {
        assert_eq!(substeps(250.0, 0.25e-3), Ok(MAX_SUBSTEPS));
        assert!(substeps(1e6, 0.25e-3).is_err());
        assert!(substeps(1e300, 0.25e-3).is_err());
        assert_eq!(substeps(1e300, 1e-300), Err(f64::INFINITY));
    }
}
