//! The solver's own promises, on a two-mode beam: spare load slots change nothing and cost
//! nothing, and the first-order hold's reuse of the end forces is exact.

use crate::{ModalDeck, MovingLoadSolver, PointLoad, Rigidities};
use std::f64::consts::PI;

/// A simply supported beam of span 10 m, modes sin(πx/a) and sin(2πx/a), counting its mode
/// evaluations.
#[derive(Debug, Clone)]
struct Beam;

const SPAN: f64 = 10.0;

impl ModalDeck for Beam {
    type Evaluator = usize;
    fn evaluator(&self) -> usize {
        0
    }
    fn mode_count(&self) -> usize {
        2
    }
    fn omega(&self, k: usize) -> f64 {
        [20.0, 80.0][k]
    }
    fn modal_mass(&self, k: usize) -> f64 {
        [2.0, 3.0][k]
    }
    fn zeta(&self) -> f64 {
        0.02
    }
    fn monitor_point(&self) -> (f64, f64) {
        (0.5 * SPAN, 0.0)
    }
    fn rigidities(&self) -> Rigidities {
        Rigidities {
            dx: 1.0,
            dy: 1.0,
            h: 0.0,
            d1: 0.0,
            dxy: 0.0,
        }
    }
    fn add_modal_forces(&self, n: &mut usize, x: f64, y: f64, f: f64, out: &mut [f64]) {
        let inv_mass = [0.5, 1.0 / 3.0];
        self.add_weighted(n, x, y, f, &inv_mass, out);
    }
    fn add_weighted(&self, n: &mut usize, x: f64, _: f64, f: f64, w: &[f64], out: &mut [f64]) {
        *n += 1;
        if (0.0..=SPAN).contains(&x) {
            for (k, o) in out.iter_mut().enumerate() {
                *o += w[k] * f * ((k + 1) as f64 * PI * x / SPAN).sin();
            }
        }
    }
    fn combine(&self, n: &mut usize, x: f64, _: f64, c: &[f64]) -> f64 {
        *n += 1;
        if !(0.0..=SPAN).contains(&x) {
            return 0.0;
        }
        (0..2)
            .map(|k| c[k] * ((k + 1) as f64 * PI * x / SPAN).sin())
            .sum()
    }
    fn on_deck(&self, x: f64, _: f64) -> bool {
        (0.0..=SPAN).contains(&x)
    }
    fn supports(&self) -> Vec<f64> {
        vec![0.0, SPAN]
    }
    fn section_modes(&self, x: f64, moment: &mut [f64], shear: &mut [f64]) {
        // ω_k² M_k (L/kπ)² · (2/L) sin: the static moment of the mode's inertia load.
        for k in 0..2 {
            let kk = (k + 1) as f64 * PI / SPAN;
            let scale = self.omega(k).powi(2) * self.modal_mass(k) * 2.0 / SPAN;
            moment[k] = scale / (kk * kk) * (kk * x).sin();
            shear[k] = scale / kk * (kk * x).cos();
        }
    }
}

fn load(t: f64) -> PointLoad {
    PointLoad {
        x: 25.0 * t,
        y: 0.0,
        force: 1e4,
    }
}

#[test]
fn spare_load_slots_change_no_bit_and_are_not_evaluated() {
    let h = 1e-3;
    let mut one = MovingLoadSolver::new(Beam, h).unwrap();
    let mut ten = MovingLoadSolver::new(Beam, h).unwrap();
    // A lifted wheel (no force, on the deck) and eight unconnected slots.
    let lifted = PointLoad {
        x: 3.0,
        y: 0.0,
        force: 0.0,
    };
    let mut slots = [PointLoad::default(); 10];
    for k in 0..300 {
        let t = k as f64 * h;
        one.step_constant(h, &[load(t)]).unwrap();
        slots[0] = load(t);
        slots[1] = lifted;
        ten.step_constant(h, &slots).unwrap();
    }
    assert_eq!(one.state(), ten.state());
    let before = ten.eval;
    let mut w = [f64::NAN; 10];
    ten.deflections_under(&slots, &mut w);
    assert_eq!(
        ten.eval - before,
        2,
        "only the two loads in use are evaluated"
    );
    assert!(w[0] > 0.0 && w[1] > 0.0, "{w:?}");
    assert!(w[2..].iter().all(|&v| v == 0.0), "{w:?}");
    assert_eq!(w[1], one.deflection(3.0, 0.0));
}

#[test]
fn reusing_the_end_forces_is_exact_and_a_new_start_is_recomputed() {
    let h = 1e-3;
    let mut reused = MovingLoadSolver::new(Beam, h).unwrap();
    let mut fresh = MovingLoadSolver::new(Beam, h).unwrap();
    for k in 0..300 {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        reused.step(h, &[load(t0)], &[load(t1)]).unwrap();
        // Putting the state back forgets the end forces: every step computes both ends.
        let (q, v) = (fresh.state().q.clone(), fresh.state().v.clone());
        fresh.set_state(&q, &v, fresh.time());
        fresh.step(h, &[load(t0)], &[load(t1)]).unwrap();
    }
    assert_eq!(reused.state(), fresh.state());
    assert!(reused.eval < fresh.eval);
    // A start that is not the last end (the master moved the loads) is recomputed.
    let mut jumped = reused.clone();
    let far = PointLoad {
        x: 9.0,
        ..load(0.0)
    };
    jumped.step(h, &[far], &[far]).unwrap();
    let mut zoh = reused.clone();
    zoh.step_constant(h, &[far]).unwrap();
    let rel = (jumped.monitor_deflection() - zoh.monitor_deflection()).abs()
        / zoh.monitor_deflection().abs();
    assert!(rel < 1e-12, "{rel}");
}

#[test]
fn static_deflection_is_the_weighted_modal_sum() {
    let mut s = MovingLoadSolver::new(Beam, 1e-3).unwrap();
    let l = [load(0.2)];
    let x = 0.5 * SPAN;
    let expected: f64 = (0..2)
        .map(|k| {
            let m = (k + 1) as f64;
            let w2 = Beam.omega(k).powi(2);
            (m * PI * l[0].x / SPAN).sin() * 1e4 / (Beam.modal_mass(k) * w2)
                * (m * PI * x / SPAN).sin()
        })
        .sum();
    let got = s.static_deflection(&l, x, 0.0);
    assert!(
        ((got - expected) / expected).abs() < 1e-14,
        "{got} {expected}"
    );
}
