//! An Euler–Bernoulli beam of one to three spans by its exact modes, in SI and without FMI
//! code.
//!
//! A single span is simply supported at `x = 0` and `x = L`; two or three spans (`spans`,
//! lengths `L`, `L2`, `L3`) are continuous over interior supports at `L` and `L + L2`, with
//! the same `EI` and `m` throughout, their modes found exactly by [`continuous`]. Positions run
//! along the whole length.
//!
//! Mode `n` (1-based) of a beam of span `L`, rigidity `EI` and mass `m` per length is
//! `φ_n(x) = sin(nπx/L)` with `ω_n = (nπ/L)² √(EI/m)` and modal mass `M_n = mL/2`; a point
//! off the span `[0, L]` has every `φ_n = 0`. Mode values at a point are summed over the
//! modes with `sin(nθ)` by the Chebyshev recurrence `sin((n+1)θ) = 2 cos θ sin(nθ) −
//! sin((n−1)θ)`: one `sin_cos` per point, none per mode.
//!
//! The single span:
//!
//! The beam is a `deck_model::ModalDeck`, so `deck_model::MovingLoadSolver` steps it.
//! [`closed_form`] has Frýba's moving-force solution and the static deflections the tests
//! and benchmarks compare with.
//!
//! ```
//! use bridge_beam_model::{Beam, BeamParams};
//! let beam = Beam::new(BeamParams::default())?;
//! let f1 = beam.frequencies_hz()[0];
//! assert!((f1 - 15.30).abs() < 0.01);
//! # Ok::<(), bridge_beam_model::BeamError>(())
//! ```
#![forbid(unsafe_code)]

pub mod closed_form;
pub mod continuous;
mod deck;

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use thiserror::Error;

/// A bad beam parameter.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BeamError {
    /// A parameter is outside its range.
    #[error("parameter {name} = {value} must be {requirement}")]
    InvalidParameter {
        /// FMI name of the parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
}

/// Parameters of a [`Beam`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BeamParams {
    /// Span (m).
    pub l: f64,
    /// Bending rigidity (N·m²).
    pub ei: f64,
    /// Mass per length (kg/m).
    pub m: f64,
    /// Modal damping ratio of every mode, in [0, 1).
    pub zeta: f64,
    /// Number of modes kept.
    pub modes: usize,
    /// Monitor point (m) along the whole length; negative: midspan of the first span.
    pub x_mon: f64,
    /// Number of spans, 1 to 3.
    #[serde(default = "one")]
    pub spans: usize,
    /// Length of the second span (m), when `spans ≥ 2`.
    #[serde(default = "default_span")]
    pub l2: f64,
    /// Length of the third span (m), when `spans = 3`.
    #[serde(default = "default_span")]
    pub l3: f64,
}

fn one() -> usize {
    1
}

fn default_span() -> f64 {
    BeamParams::default().l
}

/// Most spans of a continuous beam.
pub const MAX_SPANS: usize = 3;

impl Default for BeamParams {
    /// The beam of the moving-sprung-mass benchmark (Yang & Yau 1997, J. Struct. Eng.
    /// 123(11); Yang, Yau & Wu 2004, *Vehicle–Bridge Interaction Dynamics*): L = 25 m,
    /// E = 2.943e10 Pa, I = 2.9 m⁴, m = 2303 kg/m, undamped, 10 modes, monitored at midspan.
    fn default() -> Self {
        Self {
            l: 25.0,
            ei: 2.943e10 * 2.9,
            m: 2303.0,
            zeta: 0.0,
            modes: 10,
            x_mon: 12.5,
            spans: 1,
            l2: 25.0,
            l3: 25.0,
        }
    }
}

impl BeamParams {
    /// Checks every parameter; the error names the first bad one.
    ///
    /// # Errors
    /// [`BeamError::InvalidParameter`].
    pub fn validate(&self) -> Result<(), BeamError> {
        let bad = |name, value, requirement| {
            Err(BeamError::InvalidParameter {
                name,
                value,
                requirement,
            })
        };
        for (name, v) in [("L", self.l), ("EI", self.ei), ("m", self.m)] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, v, "finite and > 0");
            }
        }
        if !(0.0..1.0).contains(&self.zeta) {
            return bad("zeta", self.zeta, "in [0, 1)");
        }
        if self.modes == 0 {
            return bad("modes", 0.0, ">= 1");
        }
        if !(1..=MAX_SPANS).contains(&self.spans) {
            return bad("spans", self.spans as f64, "1, 2 or 3");
        }
        for (name, v, needed) in [("L2", self.l2, 2), ("L3", self.l3, 3)] {
            if self.spans >= needed && !(v.is_finite() && v > 0.0) {
                return bad(name, v, "finite and > 0");
            }
        }
        if !(self.x_mon < 0.0 || (0.0..=self.length()).contains(&self.x_mon)) {
            return bad(
                "x_mon",
                self.x_mon,
                "on the beam, in [0, L + L2 + L3] (negative: midspan of the first span)",
            );
        }
        Ok(())
    }

    /// The lengths of the spans in use (m).
    pub fn span_lengths(&self) -> Vec<f64> {
        [self.l, self.l2, self.l3][..self.spans.clamp(1, MAX_SPANS)].to_vec()
    }

    /// Total length (m), the last support (no allocation: read in the step).
    pub fn length(&self) -> f64 {
        let spans = self.spans.clamp(1, MAX_SPANS);
        [self.l, self.l2, self.l3][..spans].iter().sum()
    }

    /// The monitor point (m): `x_mon`, or midspan of the first span when `x_mon` is negative.
    pub fn monitor_x(&self) -> f64 {
        if self.x_mon < 0.0 {
            0.5 * self.l
        } else {
            self.x_mon
        }
    }
}

/// The beam and its modes.
#[derive(Debug, Clone, PartialEq)]
pub struct Beam {
    params: BeamParams,
    omega1: f64,
    /// The modes of two or three spans (none for one span: `sin(nπx/L)`).
    continuous: Option<Continuous>,
}

/// The continuous beam's spans and modes.
#[derive(Debug, Clone, PartialEq)]
struct Continuous {
    /// Start of each span (m).
    starts: Vec<f64>,
    /// Length of each span (m).
    lengths: Vec<f64>,
    modes: Vec<continuous::SpanMode>,
}

impl Continuous {
    fn new(params: &BeamParams) -> Self {
        let lengths = params.span_lengths();
        let starts = lengths
            .iter()
            .scan(0.0, |at, l| {
                let s = *at;
                *at += l;
                Some(s)
            })
            .collect();
        let mut modes = continuous::modes(&lengths, params.modes);
        let half = 0.5 * params.length();
        for mode in &mut modes {
            // Sign: the largest value positive; scale: ∫φ² = L_total/2, as sin(nπx/L) has.
            let mut peak = 0.0_f64;
            for (i, &l) in lengths.iter().enumerate() {
                for k in 0..=64 {
                    let v = mode.derivative(i, l, l * k as f64 / 64.0, 0);
                    if v.abs() > peak.abs() {
                        peak = v;
                    }
                }
            }
            let norm = continuous::overlap(&lengths, mode, mode);
            mode.scale(peak.signum() * (half / norm).sqrt());
        }
        Self {
            starts,
            lengths,
            modes,
        }
    }

    /// The span holding `x` and the local coordinate: a point on an interior support belongs
    /// to the span on its left (so a shear there is the one just left of the support).
    fn locate(&self, x: f64) -> (usize, f64) {
        let i = self.starts.iter().rposition(|&s| s < x).unwrap_or(0);
        (i, x - self.starts[i])
    }
}

impl Beam {
    /// Validates `params` and computes the modes.
    ///
    /// # Errors
    /// A bad parameter.
    pub fn new(params: BeamParams) -> Result<Self, BeamError> {
        params.validate()?;
        let omega1 = (PI / params.l).powi(2) * (params.ei / params.m).sqrt();
        let continuous = (params.spans > 1).then(|| Continuous::new(&params));
        Ok(Self {
            params,
            omega1,
            continuous,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &BeamParams {
        &self.params
    }

    /// Number of modes kept.
    pub fn mode_count(&self) -> usize {
        self.params.modes
    }

    /// ω of mode `k` (0-based: mode `n = k + 1`), rad/s.
    pub fn omega(&self, k: usize) -> f64 {
        match &self.continuous {
            None => {
                let n = (k + 1) as f64;
                n * n * self.omega1
            }
            Some(c) => c.modes[k].beta.powi(2) * (self.params.ei / self.params.m).sqrt(),
        }
    }

    /// Modal mass `m L_total / 2` (kg) of every mode (`mL/2` for one span).
    pub fn modal_mass(&self) -> f64 {
        0.5 * self.params.m * self.params.length()
    }

    /// The wave number β (1/m) of mode `k`, `ω = β² √(EI/m)`: `λ = βL` is the tables' number.
    pub fn beta(&self, k: usize) -> f64 {
        match &self.continuous {
            None => (k + 1) as f64 * PI / self.params.l,
            Some(c) => c.modes[k].beta,
        }
    }

    /// The supports (m): 0, the interior ones, the total length.
    pub fn supports(&self) -> Vec<f64> {
        let mut at = vec![0.0];
        for l in self.params.span_lengths() {
            at.push(at[at.len() - 1] + l);
        }
        at
    }

    /// The section moment `−EI φ_k″` (N·m, sagging +, `w` down) and shear `dM/dx = −EI φ_k‴`
    /// (N) of every mode at `x` (the shear just left of an interior support on one).
    pub fn section_modes(&self, x: f64, moment: &mut [f64], shear: &mut [f64]) {
        let ei = self.params.ei;
        match &self.continuous {
            None => {
                for k in 0..self.mode_count() {
                    let kk = (k + 1) as f64 * PI / self.params.l;
                    let (s, c) = (kk * x).sin_cos();
                    moment[k] = ei * kk * kk * s;
                    shear[k] = ei * kk * kk * kk * c;
                }
            }
            Some(cont) => {
                let (i, xi) = cont.locate(x);
                let l = cont.lengths[i];
                for (k, mode) in cont.modes.iter().enumerate() {
                    moment[k] = -ei * mode.derivative(i, l, xi, 2);
                    shear[k] = -ei * mode.derivative(i, l, xi, 3);
                }
            }
        }
    }

    /// Natural frequencies (Hz) of the modes kept, ascending.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        (0..self.mode_count())
            .map(|k| self.omega(k) / (2.0 * PI))
            .collect()
    }

    /// Calls `each(k, φ_k(x))` for every mode at `x`; nothing off the beam.
    pub fn for_each_mode(&self, x: f64, mut each: impl FnMut(usize, f64)) {
        if let Some(c) = &self.continuous {
            if (0.0..=self.params.length()).contains(&x) {
                let (i, xi) = c.locate(x);
                for (k, mode) in c.modes.iter().enumerate() {
                    each(k, mode.value(i, c.lengths[i], xi));
                }
            }
            return;
        }
        if !(0.0..=self.params.l).contains(&x) {
            return;
        }
        let (s, c) = (PI * x / self.params.l).sin_cos();
        let (mut prev, mut cur) = (0.0, s);
        for k in 0..self.mode_count() {
            each(k, cur);
            (prev, cur) = (cur, 2.0 * c * cur - prev);
        }
    }

    /// `Σ_k c[k] φ_k(x)`; zero off the span.
    pub fn combine(&self, x: f64, c: &[f64]) -> f64 {
        let mut sum = 0.0;
        self.for_each_mode(x, |k, phi| sum += c[k] * phi);
        sum
    }
}
