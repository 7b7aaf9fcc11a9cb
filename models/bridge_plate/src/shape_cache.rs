//! Fast evaluation of all mode shapes at a point, for loads and outputs in the time loop.
//!
//! `φ_k(x, y) = Y_k(y) sin(m_k πx/a)`. The lateral factors `Y_k(y)` cost a few complex
//! exponentials each, but a truck keeps its lateral position, so they are cached per distinct
//! `y` (exact key: the bits of `y`) in a fixed set of slots allocated up front. The span factors
//! come from the Chebyshev recurrence `sin((m+1)θ) = 2cosθ sin(mθ) − sin((m−1)θ)`: one `sin_cos`
//! per point for all `m`. Nothing here allocates after construction. The cache is the plate's
//! [`ModalDeck::Evaluator`]: [`Plate`] is a deck of the generic moving-load solver.

use crate::characteristic::LateralShape;
use crate::modes::Plate;
use deck_model::{ModalDeck, Rigidities};

/// Lateral positions remembered at once (40 loads, the monitor point and a few spares; the
/// load-effect points are evaluated once, at set-up).
const SLOTS: usize = 48;

/// The plate's mode evaluator: lateral shapes cached per distinct `y`, span factors by
/// recurrence.
#[derive(Debug, Clone)]
pub struct ShapeCache {
    shapes: Vec<LateralShape>,
    m_of: Vec<usize>,
    /// `1/M_k`: the weight of a modal force per unit modal mass.
    inv_mass: Vec<f64>,
    a: f64,
    half_b: f64,
    keys: [Option<u64>; SLOTS],
    values: Vec<Vec<f64>>,
    next: usize,
    sin_m: Vec<f64>,
}

impl ShapeCache {
    fn new(plate: &Plate) -> Self {
        let n = plate.modes().len();
        let m_max = plate.modes().iter().map(|i| i.m).max().unwrap_or(0);
        Self {
            shapes: plate.shapes().to_vec(),
            m_of: plate.modes().iter().map(|i| i.m).collect(),
            inv_mass: plate.modes().iter().map(|i| 1.0 / i.modal_mass).collect(),
            a: plate.params().a,
            half_b: 0.5 * plate.params().b,
            keys: [None; SLOTS],
            values: vec![vec![0.0; n]; SLOTS],
            next: 0,
            sin_m: vec![0.0; m_max + 1],
        }
    }

    /// Index of the slot holding `Y_k(y)` for all k, computing it on a miss.
    fn slot(&mut self, y: f64) -> usize {
        let key = y.to_bits();
        if let Some(i) = self.keys.iter().position(|k| *k == Some(key)) {
            return i;
        }
        let i = self.next;
        self.next = (self.next + 1) % SLOTS;
        for (v, s) in self.values[i].iter_mut().zip(&self.shapes) {
            *v = s.value(y);
        }
        self.keys[i] = Some(key);
        i
    }

    /// Fill `sin_m[m] = sin(mπx/a)`; false if `(x, y)` is off the deck.
    fn span_factors(&mut self, x: f64, y: f64) -> bool {
        if !(0.0..=self.a).contains(&x) || y.abs() > self.half_b {
            return false;
        }
        let (s, c) = (std::f64::consts::PI * x / self.a).sin_cos();
        let two_c = 2.0 * c;
        if self.sin_m.len() > 1 {
            self.sin_m[1] = s;
        }
        for m in 2..self.sin_m.len() {
            self.sin_m[m] = two_c * self.sin_m[m - 1] - self.sin_m[m - 2];
        }
        true
    }

    /// `out[k] += weight[k] · f · φ_k(x, y)`, by default `weight[k] = 1/M_k`; nothing for a
    /// point off the deck.
    fn accumulate(&mut self, x: f64, y: f64, f: f64, weight: Option<&[f64]>, out: &mut [f64]) {
        if !self.span_factors(x, y) {
            return;
        }
        let i = self.slot(y);
        let weight = weight.unwrap_or(&self.inv_mass);
        let lat = &self.values[i];
        for k in 0..out.len() {
            out[k] += weight[k] * f * lat[k] * self.sin_m[self.m_of[k]];
        }
    }

    /// `Σ_k c[k] φ_k(x, y)`; zero for a point off the deck.
    fn combine(&mut self, x: f64, y: f64, c: &[f64]) -> f64 {
        if !self.span_factors(x, y) {
            return 0.0;
        }
        let i = self.slot(y);
        let lat = &self.values[i];
        let mut sum = 0.0;
        for k in 0..c.len() {
            sum += c[k] * lat[k] * self.sin_m[self.m_of[k]];
        }
        sum
    }
}

impl ModalDeck for Plate {
    type Evaluator = ShapeCache;

    fn evaluator(&self) -> ShapeCache {
        ShapeCache::new(self)
    }

    fn mode_count(&self) -> usize {
        self.modes().len()
    }

    fn omega(&self, k: usize) -> f64 {
        self.modes()[k].omega
    }

    fn modal_mass(&self, k: usize) -> f64 {
        self.modes()[k].modal_mass
    }

    fn zeta(&self) -> f64 {
        self.params().zeta
    }

    fn monitor_point(&self) -> (f64, f64) {
        (self.params().x_mon, self.params().y_mon)
    }

    fn rigidities(&self) -> Rigidities {
        *Plate::rigidities(self)
    }

    fn add_modal_forces(&self, eval: &mut ShapeCache, x: f64, y: f64, f: f64, out: &mut [f64]) {
        eval.accumulate(x, y, f, None, out);
    }

    fn add_weighted(
        &self,
        eval: &mut ShapeCache,
        x: f64,
        y: f64,
        f: f64,
        weight: &[f64],
        out: &mut [f64],
    ) {
        eval.accumulate(x, y, f, Some(weight), out);
    }

    fn combine(&self, eval: &mut ShapeCache, x: f64, y: f64, c: &[f64]) -> f64 {
        eval.combine(x, y, c)
    }

    fn on_deck(&self, x: f64, y: f64) -> bool {
        (0.0..=self.params().a).contains(&x) && y.abs() <= 0.5 * self.params().b
    }

    fn supports(&self) -> Vec<f64> {
        vec![0.0, self.params().a]
    }

    /// `φ_k = Y_k(y) sin(mπx/a)` carries the elastic load `ω_k² ρh φ_k`; its whole-section
    /// moment is `ω_k² ρh ∫Y_k dy · (a/mπ)² sin(mπx/a)` and its shear the derivative in `x`,
    /// by the equilibrium of the simply supported span (exact for the Levy modes, whatever
    /// `D1`: the section integral only sees the load).
    fn section_modes(&self, x: f64, moment: &mut [f64], shear: &mut [f64]) {
        let p = self.params();
        for (k, info) in self.modes().iter().enumerate() {
            let integral = self.lateral_integral(k);
            let kx = info.m as f64 * std::f64::consts::PI / p.a;
            let scale = info.omega.powi(2) * p.mass_per_area() * integral;
            let (s, c) = (kx * x).sin_cos();
            moment[k] = scale * s / (kx * kx);
            shear[k] = scale * c / kx;
        }
    }

    fn frequencies_hz(&self) -> Vec<f64> {
        Plate::frequencies_hz(self)
    }
}
