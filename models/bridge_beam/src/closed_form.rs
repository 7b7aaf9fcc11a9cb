//! Closed-form solutions of the simply supported beam, for tests and benchmarks.
//!
//! Frýba, *Vibration of Solids and Structures under Moving Loads* (1972/1999), ch. 1: a
//! constant force `P` moving at speed `v` over an undamped beam from `x = 0` at `t = 0`
//! excites mode `n` as
//! `q_n(t) = (2P/(mL)) / (ω_n² − Ω_n²) · (sin Ω_n t − (Ω_n/ω_n) sin ω_n t)`, `Ω_n = nπv/L`,
//! while the force is on the span (`0 ≤ t ≤ L/v`), and `w = Σ q_n sin(nπx/L)`.

use crate::Beam;

/// Frýba's deflection (m, down) at `x` and time `t ≤ L/v` under a force `p` (N) moving at
/// `v` (m/s), summed over the beam's modes. The undamped solution: the beam's `zeta` is not
/// read. At resonance (`ω_n = Ω_n`) the limit is taken.
pub fn moving_force_deflection(beam: &Beam, p: f64, v: f64, x: f64, t: f64) -> f64 {
    beam.combine(x, &moving_force_modes(beam, p, v, t))
}

/// Frýba's modal coordinates `q_n(t)` (m) of the single span under a force `p` (N) moving at
/// `v` (m/s) from `x = 0` at `t = 0`, `t ≤ L/v`, undamped; every load effect is a combination of
/// them (the moment `Σ EI (nπ/L)² sin(nπx/L) q_n`).
pub fn moving_force_modes(beam: &Beam, p: f64, v: f64, t: f64) -> Vec<f64> {
    let bp = beam.params();
    let scale = 2.0 * p / (bp.m * bp.l);
    let mut q = vec![0.0; beam.mode_count()];
    for (k, qk) in q.iter_mut().enumerate() {
        let w = beam.omega(k);
        let big = (k + 1) as f64 * std::f64::consts::PI * v / bp.l;
        *qk = if (w - big).abs() < 1e-9 * w {
            // Limit Ω → ω: (sin ωt − ωt cos ωt) / (2ω²).
            scale * ((w * t).sin() - w * t * (w * t).cos()) / (2.0 * w * w)
        } else {
            scale / (w * w - big * big) * ((big * t).sin() - big / w * (w * t).sin())
        };
    }
    q
}

/// Static deflection (m, down) at `x` under a force `p` at `a`, by the modal sum with the
/// beam's modes (converges to the exact solution as `1/N³`).
pub fn static_deflection_modal(beam: &Beam, p: f64, a: f64, x: f64) -> f64 {
    let mut q = vec![0.0; beam.mode_count()];
    let mm = beam.modal_mass();
    beam.for_each_mode(a, |k, phi| q[k] = p * phi / (mm * beam.omega(k).powi(2)));
    beam.combine(x, &q)
}

/// Exact static deflection (m, down) at `x` under a force `p` at `a` (beam tables).
pub fn static_deflection_exact(beam: &Beam, p: f64, a: f64, x: f64) -> f64 {
    let bp = beam.params();
    let (l, ei) = (bp.l, bp.ei);
    // Deflection at x ≤ a of a simply supported beam: P b x (L² − b² − x²) / (6 L EI).
    let (x, a) = if x <= a { (x, a) } else { (l - x, l - a) };
    let b = l - a;
    p * b * x * (l * l - b * b - x * x) / (6.0 * l * ei)
}
