//! The plate's natural modes: eigenvalues for every `m`, normalised shapes, modal masses.
//!
//! Mode `k` is `φ_k(x, y) = Y_k(y) sin(m_k π x / a)`. `Y_k` is normalised to a mean square of 1
//! over the width and signed so that `Y_k(b/2) ≥ 0`; its modal mass
//! `M_k = ρh ∫∫ φ_k² = ρh (a/2) ∫ Y_k² dy` is computed by Gauss–Legendre quadrature (it equals
//! `ρh a b / 2` to rounding, which the tests check). For each `m` the lowest `modes_n` lateral
//! modes are kept, symmetric and antisymmetric counted together in order of frequency, and
//! numbered `n = 1, 2, …` in that order; that is the dissertation's labelling, in which (1,2) is
//! the first antisymmetric mode for the plates of tables 6 and 7.

use crate::characteristic::{LateralShape, LevyStrip, Parity, RootCategory};
use crate::error::PlateError;
use crate::params::{PlateParams, Rigidities};
use crate::quadrature::GaussLegendre;
use crate::ritz::ritz_lambda2;
use crate::roots::lateral_eigenvalues;

/// What a mode is and how fast it vibrates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeInfo {
    /// Half-waves along the span.
    pub m: usize,
    /// Rank of the mode among the kept lateral modes of this `m`, 1 = lowest.
    pub n: usize,
    /// Symmetry about the centre line.
    pub parity: Parity,
    /// Root category of the lateral equation at this frequency.
    pub category: RootCategory,
    /// Rank among the modes of this parity and `m`, 1 = lowest.
    pub rank_in_parity: usize,
    /// Frequency parameter `λ² = ω a² √(ρh/Dy)`.
    pub lambda2: f64,
    /// Circular frequency ω (rad/s).
    pub omega: f64,
    /// Frequency f = ω/2π (Hz).
    pub frequency_hz: f64,
    /// Modal mass `ρh ∫∫ φ² dA` of the normalised shape (kg).
    pub modal_mass: f64,
}

/// A plate deck with its modes, ordered by ascending frequency.
#[derive(Debug, Clone)]
pub struct Plate {
    params: PlateParams,
    rigidities: Rigidities,
    modes: Vec<ModeInfo>,
    shapes: Vec<LateralShape>,
}

/// With `Dxy < 0` the scan (which starts at ω = 0) would silently skip a mode with ω² < 0; the
/// lowest Ritz value of each parity (an upper bound) tells whether there is one.
fn check_positive_energy(r: &Rigidities, phi: f64, m: usize) -> Result<(), PlateError> {
    for parity in [Parity::Symmetric, Parity::Antisymmetric] {
        let lowest = ritz_lambda2(r, phi, m, parity, 8)[0];
        if lowest.is_nan() || lowest <= 0.0 {
            return Err(PlateError::IndefiniteStiffness {
                m,
                parity: parity.name(),
                dxy: r.dxy,
            });
        }
    }
    Ok(())
}

/// Panels and points of the width quadrature (over the half width, by parity).
const PANELS: usize = 8;
const POINTS: usize = 12;

impl Plate {
    /// Check `params` and compute `modes_m × modes_n` modes.
    ///
    /// # Errors
    /// Any [`PlateParams::validate`] error, or [`PlateError::RootsNotFound`].
    pub fn new(params: PlateParams) -> Result<Self, PlateError> {
        let rigidities = params.validate()?;
        let phi = params.b / params.a;
        let freq_scale = (params.dy / params.mass_per_area()).sqrt() / (params.a * params.a);
        let rule = GaussLegendre::new(POINTS);
        let mut entries = Vec::with_capacity(params.modes_m * params.modes_n);
        for m in 1..=params.modes_m {
            let strip = LevyStrip::new(&rigidities, phi, m);
            if rigidities.dxy < 0.0 {
                check_positive_energy(&rigidities, phi, m)?;
            }
            let mut candidates = Vec::with_capacity(2 * params.modes_n);
            for parity in [Parity::Symmetric, Parity::Antisymmetric] {
                let roots = lateral_eigenvalues(&strip, parity, params.modes_n, m)?;
                candidates.extend(
                    roots
                        .into_iter()
                        .enumerate()
                        .map(|(i, l)| (l, parity, i + 1)),
                );
            }
            candidates.sort_by(|x, y| x.0.total_cmp(&y.0));
            for (n0, &(big_lambda, parity, rank)) in
                candidates.iter().take(params.modes_n).enumerate()
            {
                let mut shape = LateralShape::new(&strip, parity, big_lambda, params.b);
                // Mean square over the width (even integrand: twice the half width).
                let ms = 2.0 / params.b
                    * rule.integrate(0.0, 0.5 * params.b, PANELS, |y| shape.value(y).powi(2));
                let sign = if shape.value(0.5 * params.b) < 0.0 {
                    -1.0
                } else {
                    1.0
                };
                shape.scale(sign / ms.sqrt());
                let int_y2 =
                    2.0 * rule.integrate(0.0, 0.5 * params.b, PANELS, |y| shape.value(y).powi(2));
                let lambda2 = big_lambda.sqrt() / (phi * phi);
                let omega = lambda2 * freq_scale;
                let info = ModeInfo {
                    m,
                    n: n0 + 1,
                    parity,
                    category: strip.category(big_lambda),
                    rank_in_parity: rank,
                    lambda2,
                    omega,
                    frequency_hz: omega / (2.0 * std::f64::consts::PI),
                    modal_mass: params.mass_per_area() * 0.5 * params.a * int_y2,
                };
                entries.push((info, shape));
            }
        }
        entries.sort_by(|x, y| x.0.omega.total_cmp(&y.0.omega));
        let (modes, shapes) = entries.into_iter().unzip();
        Ok(Self {
            params,
            rigidities,
            modes,
            shapes,
        })
    }

    /// The parameters the plate was built from.
    pub fn params(&self) -> &PlateParams {
        &self.params
    }

    /// The rigidities in use, including the twisting rigidity `Dxy`.
    pub fn rigidities(&self) -> &Rigidities {
        &self.rigidities
    }

    /// All modes, ascending in frequency.
    pub fn modes(&self) -> &[ModeInfo] {
        &self.modes
    }

    /// Natural frequencies (Hz), ascending.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.frequency_hz).collect()
    }

    /// The mode with half-wave number `m` and lateral rank `n`, if kept.
    pub fn find(&self, m: usize, n: usize) -> Option<(usize, &ModeInfo)> {
        self.modes
            .iter()
            .enumerate()
            .find(|(_, i)| i.m == m && i.n == n)
    }

    /// `φ_k(x, y)`; zero off the deck (`x` outside `[0, a]` or `|y| > b/2`).
    pub fn mode_shape(&self, k: usize, x: f64, y: f64) -> f64 {
        if !(0.0..=self.params.a).contains(&x) || y.abs() > 0.5 * self.params.b {
            return 0.0;
        }
        let m = self.modes[k].m as f64;
        self.shapes[k].value(y) * (m * std::f64::consts::PI * x / self.params.a).sin()
    }

    /// The lateral shapes, in mode order (for the load and response evaluators).
    pub(crate) fn shapes(&self) -> &[LateralShape] {
        &self.shapes
    }

    /// The lateral shape `Y_k(y)` (the analytic continuation beyond `|y| = b/2`).
    pub fn lateral_shape(&self, k: usize, y: f64) -> f64 {
        self.shapes[k].value(y)
    }

    /// `[Y, dY/dy, d²Y/dy², d³Y/dy³]` of mode `k` at `y`.
    pub fn lateral_derivatives(&self, k: usize, y: f64) -> [f64; 4] {
        let b = self.params.b;
        let d = self.shapes[k].derivatives_eta(y / b);
        [d[0], d[1] / b, d[2] / (b * b), d[3] / (b * b * b)]
    }

    /// `∫ Y_k dy` across the width (m): the share of mode `k` in the whole cross-section's
    /// moment and shear (0 for an antisymmetric mode).
    pub fn lateral_integral(&self, k: usize) -> f64 {
        let half_b = 0.5 * self.params.b;
        GaussLegendre::new(POINTS)
            .integrate(-half_b, half_b, 2 * PANELS, |y| self.shapes[k].value(y))
    }

    /// Modal stiffness `∫∫ [Dx φ_xx² + 2 D1 φ_xx φ_yy + Dy φ_yy² + 4 Dxy φ_xy²] dA` by
    /// quadrature: a check on the shapes, since `K_k / M_k` must equal `ω_k²`.
    pub fn modal_stiffness(&self, k: usize) -> f64 {
        let r = &self.rigidities;
        let kx = self.modes[k].m as f64 * std::f64::consts::PI / self.params.a;
        let k2 = kx * kx;
        let rule = GaussLegendre::new(POINTS);
        let half_b = 0.5 * self.params.b;
        let per_y = |y: f64| {
            let [w, w1, w2, _] = self.lateral_derivatives(k, y);
            r.dx * k2 * k2 * w * w - 2.0 * r.d1 * k2 * w * w2
                + r.dy * w2 * w2
                + 4.0 * r.dxy * k2 * w1 * w1
        };
        0.5 * self.params.a * 2.0 * rule.integrate(0.0, half_b, PANELS, per_y)
    }
}
