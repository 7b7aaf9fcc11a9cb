//! The exact static bending moment and shear force of point loads on a deck carried by line
//! supports across its whole width: the static part of the load effects (module
//! [`crate::effects`]).
//!
//! For a deck supported along the lines `x = s_0 = 0, s_1, …, s_n` (each across the whole
//! width), the moment of the *whole cross-section* about the transverse axis and its shear
//! force follow from the equilibrium of the part `x < x_s` alone when there are two supports
//! (`n = 1`): they are the simply supported beam's, whatever the plate rigidities, the lateral
//! positions of the loads or the mesh. With interior supports they are the continuous beam's of
//! constant `EI`, found by the flexibility method: the simply supported beam over the whole
//! length with the interior reactions as redundants `X_j`, chosen so that the deflection at every
//! interior support is zero (`Σ_j δ(s_i, s_j) X_j = −δ(s_i, a)` for a unit load at `a`, with
//! `δ` the simply supported beam's deflection, `EI` cancelling out).
//!
//! Signs: sagging moment positive; the shear force at `x_s` is `V = dM/dx`, i.e. the upward
//! forces on the part `x < x_s` minus the loads on it, taken just left of the section (a load
//! exactly at `x_s` counts on the right).

/// Most interior supports (line supports other than the two ends).
pub const MAX_INTERIOR: usize = 4;

/// Line supports across the deck at fixed positions along the span.
#[derive(Debug, Clone, PartialEq)]
pub struct Supports {
    length: f64,
    interior: Vec<f64>,
    /// `Δ⁻¹`, row-major, `Δ_ij = δ(s_i, s_j)` over the interior supports.
    inverse: Vec<f64>,
}

/// Moment and shear of a unit load at `a` on the simply supported span `[0, l]`, at `x`.
fn simple(l: f64, x: f64, a: f64) -> (f64, f64) {
    let moment = if x <= a {
        x * (l - a) / l
    } else {
        a * (l - x) / l
    };
    let shear = if a >= x { (l - a) / l } else { -a / l };
    (moment, shear)
}

/// Deflection at `x` of the simply supported span `[0, l]` under a unit load at `a`, `EI = 1`.
fn deflection(l: f64, x: f64, a: f64) -> f64 {
    let (x, a) = if x <= a { (x, a) } else { (l - x, l - a) };
    let b = l - a;
    b * x * (l * l - b * b - x * x) / (6.0 * l)
}

/// The precomputed part of one section: the moment and shear there of a unit load at each
/// interior support.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticSection {
    /// Position along the span (m).
    pub x: f64,
    moment: [f64; MAX_INTERIOR],
    shear: [f64; MAX_INTERIOR],
}

/// The redundants of one load (interior reactions as downward forces, per unit load).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Redundants([f64; MAX_INTERIOR]);

impl Supports {
    /// Supports at `at` (m): ascending, the first at 0, the last at the deck's length.
    ///
    /// # Panics
    /// If there are fewer than two, more than `MAX_INTERIOR + 2`, the first is not 0 or they
    /// do not ascend (a deck states its own supports: a programming error).
    pub fn new(at: &[f64]) -> Self {
        assert!(
            (2..=MAX_INTERIOR + 2).contains(&at.len()),
            "2 to {} supports, not {}",
            MAX_INTERIOR + 2,
            at.len()
        );
        assert!(at[0] == 0.0, "the first support is at x = 0, not {}", at[0]);
        assert!(
            at.windows(2).all(|w| w[1] > w[0]),
            "supports ascend: {at:?}"
        );
        let length = at[at.len() - 1];
        let interior = at[1..at.len() - 1].to_vec();
        let n = interior.len();
        let mut delta: Vec<f64> = (0..n * n)
            .map(|ij| deflection(length, interior[ij / n], interior[ij % n]))
            .collect();
        let inverse = invert(&mut delta, n);
        Self {
            length,
            interior,
            inverse,
        }
    }

    /// The deck's length (m), the last support.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The section at `x` (m), precomputed.
    pub fn section(&self, x: f64) -> StaticSection {
        let mut s = StaticSection {
            x,
            moment: [0.0; MAX_INTERIOR],
            shear: [0.0; MAX_INTERIOR],
        };
        for (j, &sj) in self.interior.iter().enumerate() {
            (s.moment[j], s.shear[j]) = simple(self.length, x, sj);
        }
        s
    }

    /// The interior reactions of a unit load at `a` (downward, so negative for a support that
    /// pushes up).
    pub fn redundants(&self, a: f64) -> Redundants {
        let n = self.interior.len();
        let mut d = [0.0; MAX_INTERIOR];
        for (di, &si) in d.iter_mut().zip(&self.interior) {
            *di = deflection(self.length, si, a);
        }
        let mut x = [0.0; MAX_INTERIOR];
        for (i, xi) in x.iter_mut().enumerate().take(n) {
            *xi = -(0..n).map(|j| self.inverse[i * n + j] * d[j]).sum::<f64>();
        }
        Redundants(x)
    }

    /// Moment (N·m) and shear (N) at `section` of a unit load at `a` whose redundants are `r`.
    pub fn unit_effects(&self, section: &StaticSection, a: f64, r: &Redundants) -> (f64, f64) {
        let (mut m, mut v) = simple(self.length, section.x, a);
        for j in 0..self.interior.len() {
            m += r.0[j] * section.moment[j];
            v += r.0[j] * section.shear[j];
        }
        (m, v)
    }

    /// Moment and shear at `x` of a unit load at `a` (for checks; the solver keeps the
    /// section and the redundants).
    pub fn influence(&self, x: f64, a: f64) -> (f64, f64) {
        self.unit_effects(&self.section(x), a, &self.redundants(a))
    }
}

/// The inverse of the `n × n` matrix `a` (row-major, destroyed) by Gauss–Jordan with partial
/// pivoting; `Δ` is a flexibility matrix, symmetric positive definite.
fn invert(a: &mut [f64], n: usize) -> Vec<f64> {
    let mut inv: Vec<f64> = (0..n * n)
        .map(|ij| if ij / n == ij % n { 1.0 } else { 0.0 })
        .collect();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i * n + c].abs().total_cmp(&a[j * n + c].abs()))
            .expect("c < n");
        for k in 0..n {
            a.swap(c * n + k, p * n + k);
            inv.swap(c * n + k, p * n + k);
        }
        let d = a[c * n + c];
        for k in 0..n {
            a[c * n + k] /= d;
            inv[c * n + k] /= d;
        }
        for r in (0..n).filter(|&r| r != c) {
            let f = a[r * n + c];
            for k in 0..n {
                a[r * n + k] -= f * a[c * n + k];
                inv[r * n + k] -= f * inv[c * n + k];
            }
        }
    }
    inv
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Simply supported: PL/4 and P/2 at midspan under the load.
    #[test]
    fn simply_supported_midspan() {
        let s = Supports::new(&[0.0, 20.0]);
        let (m, v) = s.influence(10.0, 10.0);
        assert!((m - 5.0).abs() < 1e-12, "{m}");
        assert!((v - 0.5).abs() < 1e-12, "{v}");
        let (m, v) = s.influence(5.0, 10.0);
        assert!((m - 2.5).abs() < 1e-12 && (v - 0.5).abs() < 1e-12);
        let (_, v) = s.influence(15.0, 10.0);
        assert!((v + 0.5).abs() < 1e-12);
    }

    /// Two equal spans, unit load at mid-span 1: support moment −3L/32 and 13L/64 under the
    /// load (beam tables, e.g. Roark table 8.2 / any continuous-beam table).
    #[test]
    fn two_equal_spans() {
        let l = 20.0;
        let s = Supports::new(&[0.0, l, 2.0 * l]);
        let (m_support, _) = s.influence(l, 0.5 * l);
        assert!((m_support + 3.0 * l / 32.0).abs() < 1e-12, "{m_support}");
        let (m_load, _) = s.influence(0.5 * l, 0.5 * l);
        assert!((m_load - 13.0 * l / 64.0).abs() < 1e-12, "{m_load}");
        // End reaction 13/32: the shear just right of x = 0.
        let (_, v) = s.influence(1e-9, 0.5 * l);
        assert!((v - 13.0 / 32.0).abs() < 1e-9, "{v}");
        // A load on an interior support goes straight into it.
        let (m, v) = s.influence(0.3 * l, l);
        assert!(m.abs() < 1e-12 && v.abs() < 1e-12, "{m} {v}");
    }

    /// Three equal spans, unit load at mid-span 2: support moments −3L/40 (symmetric
    /// loading of the middle span: M_B = M_C = −PL·3/40).
    #[test]
    fn three_equal_spans() {
        let l = 10.0;
        let s = Supports::new(&[0.0, l, 2.0 * l, 3.0 * l]);
        for x in [l, 2.0 * l] {
            let (m, _) = s.influence(x, 1.5 * l);
            assert!((m + 3.0 * l / 40.0).abs() < 1e-12, "{x}: {m}");
        }
    }
}
