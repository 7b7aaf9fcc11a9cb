//! Load effects at a point of the deck: deflection, the whole cross-section's bending moment and
//! shear force, vertical acceleration, and the moment per unit width.
//!
//! Moments and shears from a plain modal sum converge slowly (`1/n²` and `1/n` for a point
//! load), so the moment and the shear are taken by the **mode-acceleration method**: with
//! `M ẅ + C ẇ + K w = F`, the elastic forces are `K w = F − M ẅ − C ẇ`, and in modal terms
//!
//! `R(t) = R_static(F(t)) + Σ_k r_k (q_k(t) − p_k(t) / (M_k ω_k²))`,
//!
//! where `R_static` is the exact static effect of the loads present now (module
//! [`crate::statics`]), `r_k` the effect of mode shape `k` (its section moment or shear, from
//! [`ModalDeck::section_modes`]) and `p_k/(M_k ω_k²)` the quasi-static part of mode `k`. A load
//! held still gives `q_k → p_k/(M_k ω_k²)` and `R → R_static` exactly, whatever the number of
//! modes; the modes carry only the dynamic part, which converges fast. The deflection and the
//! acceleration are the plain modal sums `Σ φ_k q_k` and `Σ φ_k q̈_k` (a deflection converges as
//! `1/n⁴`, and `w_sec` stays comparable with `w`), with `q̈_k = p_k/M_k − 2ζω_k q̇_k − ω_k² q_k`
//! from the modal equation at the loads present now. The moment per unit width `m_x =
//! −(Dx w_xx + D1 w_yy)` (sagging +) is the plain modal sum of the modes' curvatures, by
//! central differences at set-up: under a concentrated load it is singular in the exact
//! solution, so no static solution can correct it; it depends on the modes kept.

use crate::deck::{ModalDeck, PointLoad};
use crate::statics::{StaticSection, Supports};

/// The load effects at one point, at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Effects {
    /// Deflection (m, down).
    pub w: f64,
    /// The whole cross-section's bending moment about the transverse axis (N·m, sagging +).
    pub moment: f64,
    /// The whole cross-section's shear force, `dM/dx` (N).
    pub shear: f64,
    /// Vertical acceleration (m/s², down +).
    pub accel: f64,
    /// Bending moment per unit width `−(Dx w_xx + D1 w_yy)` at the point (N·m/m, sagging +).
    pub moment_per_width: f64,
}

/// A point where effects are wanted, with its modal coefficients, made once at set-up.
#[derive(Debug, Clone, PartialEq)]
pub struct EffectPoint {
    /// Position along the span (m).
    pub x: f64,
    /// Position across the deck (m).
    pub y: f64,
    pub(crate) phi: Vec<f64>,
    pub(crate) moment: Vec<f64>,
    pub(crate) shear: Vec<f64>,
    pub(crate) per_width: Vec<f64>,
    pub(crate) section: StaticSection,
}

impl EffectPoint {
    /// The point `(x, y)` of `deck`: mode values, section modes and curvatures (allocates).
    pub(crate) fn new<D: ModalDeck>(
        deck: &D,
        eval: &mut D::Evaluator,
        supports: &Supports,
        x: f64,
        y: f64,
    ) -> Self {
        let n = deck.mode_count();
        let mut phi = vec![0.0; n];
        deck.mode_values(eval, x, y, &mut phi);
        let (mut moment, mut shear) = (vec![0.0; n], vec![0.0; n]);
        deck.section_modes(x, &mut moment, &mut shear);
        let per_width = curvature_moments(deck, eval, x, y, supports.length(), &phi);
        Self {
            x,
            y,
            phi,
            moment,
            shear,
            per_width,
            section: supports.section(x),
        }
    }
}

/// `−(Dx φ_xx + D1 φ_yy)` of every mode at `(x, y)` by central differences over a step of
/// `length·1e-4`, the stencil moved inside the deck where it would leave it.
fn curvature_moments<D: ModalDeck>(
    deck: &D,
    eval: &mut D::Evaluator,
    x: f64,
    y: f64,
    length: f64,
    phi: &[f64],
) -> Vec<f64> {
    let r = deck.rigidities();
    let d = 1e-4 * length;
    let n = phi.len();
    let second = |eval: &mut D::Evaluator, at: &dyn Fn(f64) -> (f64, f64), c: f64| {
        let inside = |s: f64| {
            let (px, py) = at(s);
            deck.on_deck(px, py)
        };
        // Centre of the stencil: the point, or one step inside near an edge.
        let c = if inside(c - d) && inside(c + d) {
            c
        } else if inside(c + 2.0 * d) {
            c + d
        } else {
            c - d
        };
        let mut out = vec![0.0; n];
        let mut v = vec![0.0; n];
        for (s, wgt) in [(c - d, 1.0), (c, -2.0), (c + d, 1.0)] {
            let (px, py) = at(s);
            deck.mode_values(eval, px, py, &mut v);
            for (o, vi) in out.iter_mut().zip(&v) {
                *o += wgt * vi / (d * d);
            }
        }
        out
    };
    if phi.iter().all(|&p| p == 0.0) {
        return vec![0.0; n];
    }
    let wxx = second(eval, &|s| (s, y), x);
    let wyy = if r.d1 == 0.0 {
        vec![0.0; n]
    } else {
        second(eval, &|s| (x, s), y)
    };
    wxx.iter()
        .zip(&wyy)
        .map(|(a, b)| -(r.dx * a + r.d1 * b))
        .collect()
}

/// Working vectors of the effects, one entry per mode (no allocation in the time loop).
#[derive(Debug, Clone)]
pub(crate) struct EffectScratch {
    /// Modal force per unit modal mass of the loads present now.
    pub(crate) force: Vec<f64>,
    /// `q_k − p_k/(M_k ω_k²)`.
    pub(crate) dynamic: Vec<f64>,
    /// `q̈_k`.
    pub(crate) accel: Vec<f64>,
}

impl EffectScratch {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            force: vec![0.0; n],
            dynamic: vec![0.0; n],
            accel: vec![0.0; n],
        }
    }
}

/// The static moment and shear of `loads` at each point into `out` (added to nothing: set).
pub(crate) fn static_effects<D: ModalDeck>(
    deck: &D,
    supports: &Supports,
    loads: &[PointLoad],
    points: &[EffectPoint],
    out: &mut [Effects],
) {
    for o in out.iter_mut() {
        (o.moment, o.shear) = (0.0, 0.0);
    }
    for l in loads
        .iter()
        .filter(|l| l.force != 0.0 && deck.on_deck(l.x, l.y))
    {
        let r = supports.redundants(l.x);
        for (p, o) in points.iter().zip(out.iter_mut()) {
            let (m, v) = supports.unit_effects(&p.section, l.x, &r);
            o.moment += l.force * m;
            o.shear += l.force * v;
        }
    }
}

/// `Σ a_k b_k`.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
