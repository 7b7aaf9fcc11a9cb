//! Exact modes of a continuous Euler–Bernoulli beam over two or three spans (constant `EI`
//! and `m`, simply supported at both ends and on every interior support).
//!
//! In span `i` (local coordinate `ξ ∈ [0, l_i]`) a mode with `ω = β² √(EI/m)` is
//! `φ(ξ) = A sin βξ + B cos βξ + C e^{−βξ} + D e^{−β(l_i−ξ)}`: the hyperbolic part written with
//! decaying exponentials, so every coefficient of the characteristic matrix is bounded and its
//! determinant is an entire function of `β` without overflow. Conditions: `w = 0` at both ends
//! of every span, `M = 0` (`φ'' = 0`) at the two ends of the beam, slope and moment continuous
//! over each interior support: `4·spans` equations for as many coefficients. The roots of the
//! determinant are bracketed by a scan (step `π/(64 L_total)`; the continuous beam is the
//! simply supported beam of length `L_total` with added constraints, so its `k`-th `β` is at
//! least `kπ/L_total`, where the scan starts from half the first) and refined by bisection to
//! rounding. Each shape is the null vector of the matrix at its root (inverse iteration), scaled
//! to the modal mass `m L_total / 2` of the single span's `sin` shapes and signed so that its
//! largest value is positive. Two close roots closer than the scan step would be missed; the
//! tests check the count against the closed forms of two and three equal spans.

/// One mode: its wave number and the coefficients `[A, B, C, D]` in each span.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanMode {
    /// Wave number β (1/m), `ω = β² √(EI/m)`.
    pub beta: f64,
    /// `[A, B, C, D]` per span.
    pub coefficients: Vec<[f64; 4]>,
}

/// The basis `[sin βξ, cos βξ, e^{−βξ}, e^{−β(l−ξ)}]` and its derivatives up to the third,
/// each divided by `β^order`: `out[order][term]`.
fn basis(beta: f64, l: f64, xi: f64) -> [[f64; 4]; 4] {
    let (s, c) = (beta * xi).sin_cos();
    let e0 = (-beta * xi).exp();
    let e1 = (-beta * (l - xi)).exp();
    [
        [s, c, e0, e1],
        [c, -s, -e0, e1],
        [-s, -c, e0, e1],
        [-c, s, -e0, e1],
    ]
}

/// The characteristic matrix (row-major, `4s × 4s`) at `beta`.
fn matrix(lengths: &[f64], beta: f64) -> Vec<f64> {
    let s = lengths.len();
    let n = 4 * s;
    let mut a = vec![0.0; n * n];
    let mut row = 0;
    let put = |row: usize, span: usize, v: [f64; 4], sign: f64, a: &mut Vec<f64>| {
        for (t, x) in v.iter().enumerate() {
            a[row * n + 4 * span + t] += sign * x;
        }
    };
    for (i, &l) in lengths.iter().enumerate() {
        let (at0, at_l) = (basis(beta, l, 0.0), basis(beta, l, l));
        put(row, i, at0[0], 1.0, &mut a);
        put(row + 1, i, at_l[0], 1.0, &mut a);
        row += 2;
        if i == 0 {
            put(row, i, at0[2], 1.0, &mut a);
            row += 1;
        }
        if i + 1 == s {
            put(row, i, at_l[2], 1.0, &mut a);
            row += 1;
        } else {
            let next = basis(beta, lengths[i + 1], 0.0);
            for order in [1, 2] {
                put(row, i, at_l[order], 1.0, &mut a);
                put(row, i + 1, next[order], -1.0, &mut a);
                row += 1;
            }
        }
    }
    debug_assert_eq!(row, n);
    a
}

/// LU with partial pivoting in place; returns the determinant's sign and the pivots' order.
fn lu(a: &mut [f64], n: usize) -> (f64, Vec<usize>) {
    let mut sign = 1.0;
    let mut perm: Vec<usize> = (0..n).collect();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i * n + c].abs().total_cmp(&a[j * n + c].abs()))
            .expect("c < n");
        if p != c {
            for k in 0..n {
                a.swap(c * n + k, p * n + k);
            }
            perm.swap(c, p);
            sign = -sign;
        }
        let d = a[c * n + c];
        if d == 0.0 {
            continue;
        }
        for r in c + 1..n {
            let f = a[r * n + c] / d;
            a[r * n + c] = f;
            for k in c + 1..n {
                a[r * n + k] -= f * a[c * n + k];
            }
        }
    }
    for c in 0..n {
        sign *= a[c * n + c].signum();
    }
    (sign, perm)
}

/// The sign of the characteristic determinant at `beta` (0 at an exact root).
fn det_sign(lengths: &[f64], beta: f64) -> f64 {
    let n = 4 * lengths.len();
    let mut a = matrix(lengths, beta);
    lu(&mut a, n).0
}

/// The null vector of the matrix at a root, by two steps of inverse iteration.
fn null_vector(lengths: &[f64], beta: f64) -> Vec<f64> {
    let n = 4 * lengths.len();
    let mut a = matrix(lengths, beta);
    let (_, perm) = lu(&mut a, n);
    let scale = (0..n).map(|i| a[i * n + i].abs()).fold(0.0, f64::max);
    for i in 0..n {
        // An exact zero pivot (the root hit to rounding) stands for a tiny one.
        if a[i * n + i].abs() < 1e-300 {
            a[i * n + i] = 1e-300_f64.max(f64::EPSILON * scale * 1e-8);
        }
    }
    let mut x = vec![1.0; n];
    for _ in 0..2 {
        let mut y: Vec<f64> = perm.iter().map(|&p| x[p]).collect();
        for i in 0..n {
            for k in 0..i {
                y[i] -= a[i * n + k] * y[k];
            }
        }
        for i in (0..n).rev() {
            for k in i + 1..n {
                y[i] -= a[i * n + k] * y[k];
            }
            y[i] /= a[i * n + i];
        }
        let norm = y.iter().map(|v| v * v).sum::<f64>().sqrt();
        x = y.iter().map(|v| v / norm).collect();
    }
    x
}

/// The lowest `count` modes of the beam with span lengths `lengths` (m, two or more).
pub fn modes(lengths: &[f64], count: usize) -> Vec<SpanMode> {
    let total: f64 = lengths.iter().sum();
    let step = std::f64::consts::PI / (64.0 * total);
    let mut found = Vec::with_capacity(count);
    let mut lo = 0.5 * std::f64::consts::PI / total;
    let mut s_lo = det_sign(lengths, lo);
    while found.len() < count {
        let hi = lo + step;
        let s_hi = det_sign(lengths, hi);
        if s_hi == 0.0 {
            found.push(hi);
        } else if s_hi != s_lo && s_lo != 0.0 {
            let (mut a, mut b) = (lo, hi);
            for _ in 0..200 {
                let mid = 0.5 * (a + b);
                if mid <= a || mid >= b {
                    break;
                }
                if det_sign(lengths, mid) == s_lo {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            found.push(0.5 * (a + b));
        }
        (lo, s_lo) = (hi, s_hi);
    }
    found
        .into_iter()
        .map(|beta| SpanMode {
            beta,
            coefficients: null_vector(lengths, beta)
                .chunks(4)
                .map(|c| [c[0], c[1], c[2], c[3]])
                .collect(),
        })
        .collect()
}

impl SpanMode {
    /// `φ^(order)(ξ)` in span `span` of length `l` (not divided by β).
    pub fn derivative(&self, span: usize, l: f64, xi: f64, order: usize) -> f64 {
        let b = basis(self.beta, l, xi)[order];
        let c = &self.coefficients[span];
        (c[0] * b[0] + c[1] * b[1] + c[2] * b[2] + c[3] * b[3]) * self.beta.powi(order as i32)
    }

    /// `φ(ξ)` in span `span` of length `l`: the value alone, for the step's loads.
    #[inline]
    pub fn value(&self, span: usize, l: f64, xi: f64) -> f64 {
        let (s, c) = (self.beta * xi).sin_cos();
        let k = &self.coefficients[span];
        k[0] * s + k[1] * c + k[2] * (-self.beta * xi).exp() + k[3] * (-self.beta * (l - xi)).exp()
    }

    /// Multiply every coefficient by `f`.
    pub fn scale(&mut self, f: f64) {
        for c in &mut self.coefficients {
            for v in c.iter_mut() {
                *v *= f;
            }
        }
    }
}

/// `∫ φ_i φ_j dx` over the whole beam by composite Simpson (2000 intervals per span: the
/// exponential terms vary over `1/β`, well resolved for the modes a unit keeps).
pub fn overlap(lengths: &[f64], a: &SpanMode, b: &SpanMode) -> f64 {
    const N: usize = 2000;
    let mut sum = 0.0;
    for (i, &l) in lengths.iter().enumerate() {
        let h = l / N as f64;
        let f = |k: usize| {
            let xi = k as f64 * h;
            a.derivative(i, l, xi, 0) * b.derivative(i, l, xi, 0)
        };
        let mut s = f(0) + f(N);
        for k in 1..N {
            s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k);
        }
        sum += s * h / 3.0;
    }
    sum
}
