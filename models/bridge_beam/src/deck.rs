//! The beam as a [`ModalDeck`]: the one moving-load solver of `deck-model` drives it, as it
//! drives the plate and finite-element decks. The lateral position `y` is not read (a beam
//! has no width), so the beam swaps with the decks in a system file.

use crate::Beam;
use deck_model::{ModalDeck, Rigidities};

impl ModalDeck for Beam {
    /// Mode values need no working memory: one `sin_cos` and the recurrence per point.
    type Evaluator = ();

    fn evaluator(&self) {}

    fn mode_count(&self) -> usize {
        Beam::mode_count(self)
    }

    fn omega(&self, k: usize) -> f64 {
        Beam::omega(self, k)
    }

    fn modal_mass(&self, _k: usize) -> f64 {
        Beam::modal_mass(self)
    }

    fn zeta(&self) -> f64 {
        self.params().zeta
    }

    fn monitor_point(&self) -> (f64, f64) {
        (self.params().monitor_x(), 0.0)
    }

    /// A beam has one rigidity: `EI` (N·m²) stands as `Dx` (a 1 m wide strip), the rest 0.
    fn rigidities(&self) -> Rigidities {
        Rigidities {
            dx: self.params().ei,
            dy: 0.0,
            h: 0.0,
            d1: 0.0,
            dxy: 0.0,
        }
    }

    fn add_modal_forces(&self, _: &mut (), x: f64, _y: f64, f: f64, out: &mut [f64]) {
        let scale = f / Beam::modal_mass(self);
        self.for_each_mode(x, |k, phi| out[k] += scale * phi);
    }

    fn add_weighted(&self, _: &mut (), x: f64, _y: f64, f: f64, weight: &[f64], out: &mut [f64]) {
        self.for_each_mode(x, |k, phi| out[k] += weight[k] * f * phi);
    }

    fn combine(&self, _: &mut (), x: f64, _y: f64, c: &[f64]) -> f64 {
        Beam::combine(self, x, c)
    }

    fn on_deck(&self, x: f64, _y: f64) -> bool {
        (0.0..=self.params().length()).contains(&x)
    }

    fn supports(&self) -> Vec<f64> {
        Beam::supports(self)
    }

    fn section_modes(&self, x: f64, moment: &mut [f64], shear: &mut [f64]) {
        Beam::section_modes(self, x, moment, shear);
    }
}
