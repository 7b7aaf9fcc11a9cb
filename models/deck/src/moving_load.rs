//! Moving point loads on any modal deck: modal forces, exact modal time stepping, deflections.
//!
//! Mode `k` obeys `q̈_k + 2ζω_k q̇_k + ω_k² q_k = Σ_l F_l φ_k(x_l, y_l) / M_k` and the deflection is
//! `w = Σ φ_k q_k`. Each step is exact for a modal force linear over the step
//! ([`MovingLoadSolver::step`], first-order hold between the loads at the start and at the end)
//! or constant ([`MovingLoadSolver::step_constant`]); the only error left is how well a linear
//! (constant) force represents `F φ(x(t))` along the step, second (first) order in `h`.
//!
//! Cost: a load with zero force adds nothing and is skipped, and a load that is all zeros (an
//! unconnected input: at the support `x = 0`, where every mode vanishes) reads a deflection of
//! zero without evaluating the modes, so spare load slots cost next to nothing. The forces at
//! the end of a first-order-hold step are kept for the start of the next one. No allocation in
//! a step.

use crate::deck::{ModalDeck, PointLoad};
use crate::effects::{EffectPoint, EffectScratch, Effects, dot, static_effects};
use crate::statics::Supports;
use modal::{ModalError, ModalPropagator, ModalState, ModeDynamics};

/// Loads remembered for the first-order hold without reallocating (the units' 40 and spares).
const LOAD_CAPACITY: usize = 64;

/// Time integration of a modal deck under moving point loads.
#[derive(Debug, Clone)]
pub struct MovingLoadSolver<D: ModalDeck> {
    deck: D,
    eval: D::Evaluator,
    propagator: ModalPropagator,
    state: ModalState,
    time: f64,
    inv_stiff: Vec<f64>,
    p_start: Vec<f64>,
    p_end: Vec<f64>,
    last_end: Vec<PointLoad>,
    last_end_valid: bool,
    monitor_phi: Vec<f64>,
    scratch: Vec<f64>,
    omega: Vec<f64>,
    supports: Supports,
    effect_scratch: EffectScratch,
}

impl<D: ModalDeck> MovingLoadSolver<D> {
    /// A solver at rest at `t = 0`, with coefficients for step `h` (s); `h` may change later.
    ///
    /// # Errors
    /// [`ModalError`] for an invalid step, frequency or damping.
    pub fn new(deck: D, h: f64) -> Result<Self, ModalError> {
        let n = deck.mode_count();
        let zeta = deck.zeta();
        let dynamics: Vec<ModeDynamics> = (0..n)
            .map(|k| ModeDynamics {
                omega: deck.omega(k),
                zeta,
            })
            .collect();
        let propagator = ModalPropagator::new(&dynamics, h)?;
        let mut eval = deck.evaluator();
        let (xm, ym) = deck.monitor_point();
        let mut monitor_phi = vec![0.0; n];
        deck.mode_values(&mut eval, xm, ym, &mut monitor_phi);
        let omega = (0..n).map(|k| deck.omega(k)).collect();
        let supports = Supports::new(&deck.supports());
        Ok(Self {
            inv_stiff: (0..n)
                .map(|k| 1.0 / (deck.modal_mass(k) * deck.omega(k) * deck.omega(k)))
                .collect(),
            deck,
            eval,
            propagator,
            state: ModalState::at_rest(n),
            time: 0.0,
            p_start: vec![0.0; n],
            p_end: vec![0.0; n],
            last_end: Vec::with_capacity(LOAD_CAPACITY),
            last_end_valid: false,
            monitor_phi,
            scratch: vec![0.0; n],
            omega,
            supports,
            effect_scratch: EffectScratch::new(n),
        })
    }

    /// The deck and its modes.
    pub fn deck(&self) -> &D {
        &self.deck
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Modal displacements and velocities.
    pub fn state(&self) -> &ModalState {
        &self.state
    }

    /// Continue from modal displacements `q`, velocities `v` at `time`: a saved state put back
    /// into a solver rebuilt from the same parameters (an FMU state read back from bytes).
    ///
    /// # Panics
    /// If `q` or `v` does not have one entry per mode.
    pub fn set_state(&mut self, q: &[f64], v: &[f64], time: f64) {
        self.state.q.copy_from_slice(q);
        self.state.v.copy_from_slice(v);
        self.time = time;
        self.last_end_valid = false;
    }

    /// Back to rest at `t = 0`.
    pub fn reset(&mut self) {
        self.state.reset();
        self.time = 0.0;
        self.last_end_valid = false;
    }

    /// `out = Σ_l F_l φ(x_l, y_l) / M`, or weighted by `weight` instead of `1/M`; a zero force
    /// adds exactly nothing, so it is skipped.
    fn sum_forces(
        deck: &D,
        eval: &mut D::Evaluator,
        weight: Option<&[f64]>,
        loads: &[PointLoad],
        out: &mut [f64],
    ) {
        out.fill(0.0);
        for l in loads.iter().filter(|l| l.force != 0.0) {
            match weight {
                None => deck.add_modal_forces(eval, l.x, l.y, l.force, out),
                Some(w) => deck.add_weighted(eval, l.x, l.y, l.force, w, out),
            }
        }
    }

    /// Advance by `h` with the loads moving and changing linearly from `start` (at the current
    /// time) to `end` (at `t + h`), first-order hold on the modal forces.
    ///
    /// # Errors
    /// [`ModalError::InvalidStep`] for an invalid `h`.
    pub fn step(
        &mut self,
        h: f64,
        start: &[PointLoad],
        end: &[PointLoad],
    ) -> Result<(), ModalError> {
        self.propagator.set_step_size(h)?;
        let (deck, eval) = (&self.deck, &mut self.eval);
        if self.last_end_valid && self.last_end.as_slice() == start {
            std::mem::swap(&mut self.p_start, &mut self.p_end);
        } else {
            Self::sum_forces(deck, eval, None, start, &mut self.p_start);
        }
        Self::sum_forces(deck, eval, None, end, &mut self.p_end);
        self.propagator
            .advance_foh(&mut self.state, &self.p_start, &self.p_end);
        self.last_end.clear();
        self.last_end.extend_from_slice(end);
        self.last_end_valid = true;
        self.time += h;
        Ok(())
    }

    /// Advance by `h` with the loads held where and as they are (zero-order hold).
    ///
    /// # Errors
    /// [`ModalError::InvalidStep`] for an invalid `h`.
    pub fn step_constant(&mut self, h: f64, loads: &[PointLoad]) -> Result<(), ModalError> {
        self.propagator.set_step_size(h)?;
        // The modal forces of the loads are kept with them: a load held over several steps,
        // the next first-order-hold step starting from them and the load effects of the
        // outputs reuse them (the same numbers: the same sum).
        if !(self.last_end_valid && self.last_end.as_slice() == loads) {
            Self::sum_forces(&self.deck, &mut self.eval, None, loads, &mut self.p_end);
            self.last_end.clear();
            self.last_end.extend_from_slice(loads);
            self.last_end_valid = true;
        }
        self.propagator.advance_zoh(&mut self.state, &self.p_end);
        self.time += h;
        Ok(())
    }

    /// Deflection `w(x, y)` now (m, down); zero off the deck.
    pub fn deflection(&mut self, x: f64, y: f64) -> f64 {
        self.deck.combine(&mut self.eval, x, y, &self.state.q)
    }

    /// Deflection at the monitor point now (m, down).
    pub fn monitor_deflection(&self) -> f64 {
        self.monitor_phi
            .iter()
            .zip(&self.state.q)
            .map(|(p, q)| p * q)
            .sum()
    }

    /// Time rate of the deflection under a point moving at `(x_rate, y_rate)` (m/s) that is at
    /// `(x, y)` now (m/s, down): `Σ φ_k(x, y) q̇_k + ∂w/∂x·ẋ + ∂w/∂y·ẏ`, the slopes by central
    /// differences over ±1 mm (the modes vary over metres: a relative error ~1e-6; next to a
    /// support, where the deck ends, the difference is one-sided in effect). Zero off the deck.
    pub fn deflection_rate(&mut self, x: f64, y: f64, x_rate: f64, y_rate: f64) -> f64 {
        const D: f64 = 1e-3;
        let (deck, eval, q) = (&self.deck, &mut self.eval, &self.state.q);
        let mut rate = deck.combine(eval, x, y, &self.state.v);
        if x_rate != 0.0 {
            let dw = deck.combine(eval, x + D, y, q) - deck.combine(eval, x - D, y, q);
            rate += dw / (2.0 * D) * x_rate;
        }
        if y_rate != 0.0 {
            let dw = deck.combine(eval, x, y + D, q) - deck.combine(eval, x, y - D, q);
            rate += dw / (2.0 * D) * y_rate;
        }
        rate
    }

    /// Time rate of the deflection at the monitor point now (m/s, down).
    pub fn monitor_deflection_rate(&self) -> f64 {
        self.monitor_phi
            .iter()
            .zip(&self.state.v)
            .map(|(p, v)| p * v)
            .sum()
    }

    /// Deflection under each load now, into `out` (zero for a load off the deck, and for an
    /// all-zero load, which sits on the support `x = 0`).
    ///
    /// # Panics
    /// If `out` is shorter than `loads`.
    pub fn deflections_under(&mut self, loads: &[PointLoad], out: &mut [f64]) {
        assert!(
            out.len() >= loads.len(),
            "{} loads but room for {} deflections",
            loads.len(),
            out.len()
        );
        for (l, w) in loads.iter().zip(out.iter_mut()) {
            *w = if *l == PointLoad::default() {
                0.0
            } else {
                self.deck.combine(&mut self.eval, l.x, l.y, &self.state.q)
            };
        }
    }

    /// Static deflection at `(x, y)` under `loads`, by the modal static sum with the solver's
    /// modes (the quasi-static limit of [`Self::step`], hence the consistent reference for an
    /// impact factor). No allocation.
    pub fn static_deflection(&mut self, loads: &[PointLoad], x: f64, y: f64) -> f64 {
        let (deck, eval, w) = (&self.deck, &mut self.eval, &self.inv_stiff);
        Self::sum_forces(deck, eval, Some(w), loads, &mut self.scratch);
        self.deck.combine(&mut self.eval, x, y, &self.scratch)
    }

    /// The deck's supports, for the static part of the load effects.
    pub fn supports(&self) -> &Supports {
        &self.supports
    }

    /// A point where [`Self::effects`] are wanted: `(x, y)` (m) with its modal coefficients
    /// (set-up: allocates). Every effect is 0 at a point off the deck but the static moment
    /// and shear, which are those of its section `x`.
    pub fn effect_point(&mut self, x: f64, y: f64) -> EffectPoint {
        EffectPoint::new(&self.deck, &mut self.eval, &self.supports, x, y)
    }

    /// The load effects now at each of `points` into `out`, the loads being `loads` (those in
    /// effect now: the static part and the quasi-static modal part are theirs). The moment
    /// and the shear by the mode-acceleration method (module [`crate::effects`]). No
    /// allocation.
    ///
    /// # Panics
    /// If `out` is shorter than `points`.
    pub fn effects(&mut self, loads: &[PointLoad], points: &[EffectPoint], out: &mut [Effects]) {
        assert!(out.len() >= points.len(), "room for every point's effects");
        let zeta = self.deck.zeta();
        let s = &mut self.effect_scratch;
        if self.last_end_valid && self.last_end.as_slice() == loads {
            s.force.copy_from_slice(&self.p_end);
        } else {
            Self::sum_forces(&self.deck, &mut self.eval, None, loads, &mut s.force);
        }
        for k in 0..self.omega.len() {
            let (w, f) = (self.omega[k], s.force[k]);
            let (q, v) = (self.state.q[k], self.state.v[k]);
            s.dynamic[k] = q - f / (w * w);
            s.accel[k] = f - 2.0 * zeta * w * v - w * w * q;
        }
        static_effects(&self.deck, &self.supports, loads, points, out);
        for (p, o) in points.iter().zip(out.iter_mut()) {
            o.w = dot(&p.phi, &self.state.q);
            o.accel = dot(&p.phi, &s.accel);
            o.moment += dot(&p.moment, &s.dynamic);
            o.shear += dot(&p.shear, &s.dynamic);
            o.moment_per_width = dot(&p.per_width, &self.state.q);
        }
    }
}

#[cfg(test)]
mod tests;
