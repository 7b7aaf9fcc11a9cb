//! The load effects every deck unit reports: at the monitor point and at up to five sections.
//!
//! Parameters `x_sec[1..5]` (m, along the whole length) and `y_sec[1..5]` (m, across; read by
//! the plate decks only, for `w_sec` and `a_sec`); a negative `x_sec[i]` (the start value)
//! leaves section `i` unused and its outputs 0, any other must lie on the deck. Outputs:
//! `M_mon`, `V_mon`, `a_mon` at the monitor point, `w_sec`, `M_sec`, `V_sec`, `a_sec` at the
//! sections, and on the plate decks `m_mon`, the moment per unit width at the monitor point.
//! The moment and the shear are the whole cross-section's (about the transverse axis, sagging
//! +; `V = dM/dx`, just left of the section), by the mode-acceleration method over the exact
//! static solution; `w_sec` and the accelerations (down +) are modal sums; `m_mon` is the modal
//! sum of `−(Dx w_xx + D1 w_yy)`, without a static correction (`deck_model::effects`).

use deck_model::{EffectPoint, Effects, ModalDeck, MovingLoadSolver};
use serde::{Deserialize, Serialize};
use unit_api::{ModelError, VarTable};

use crate::modal_loads::HasModalLoads;

/// Number of sections.
pub const SECTIONS: usize = 5;

/// The sections where load effects are wanted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sections {
    /// Along the span (m); negative: unused.
    pub x: [f64; SECTIONS],
    /// Across the deck (m).
    pub y: [f64; SECTIONS],
}

impl Default for Sections {
    /// Every section unused.
    fn default() -> Self {
        Self {
            x: [-1.0; SECTIONS],
            y: [0.0; SECTIONS],
        }
    }
}

/// Whether a section at `x` is in use: not negative (a NaN is, and the check refuses it).
fn in_use(x: f64) -> bool {
    x >= 0.0 || x.is_nan()
}

impl Sections {
    /// The sections in use, by index.
    fn used(&self) -> impl Iterator<Item = usize> + '_ {
        (0..SECTIONS).filter(|&i| in_use(self.x[i]))
    }

    /// Every section in use lies on `deck`; an error names the parameters and their values.
    ///
    /// # Errors
    /// A section off the deck (or not a number).
    pub fn check<D: ModalDeck>(&self, deck: &D) -> Result<(), ModelError> {
        for i in self.used() {
            let (x, y) = (self.x[i], self.y[i]);
            if !deck.on_deck(x, y) {
                let n = i + 1;
                return Err(ModelError::new(format!(
                    "parameter x_sec[{n}] = {x} (with y_sec[{n}] = {y}) must lie on the deck \
                     (a negative x_sec[{n}] leaves the section unused)"
                )));
            }
        }
        Ok(())
    }

    /// The monitor point, then every section in use, as effect points of `solver`.
    pub fn points<D: ModalDeck>(&self, solver: &mut MovingLoadSolver<D>) -> Vec<EffectPoint> {
        let (xm, ym) = solver.deck().monitor_point();
        std::iter::once((xm, ym))
            .chain(self.used().map(|i| (self.x[i], self.y[i])))
            .map(|(x, y)| solver.effect_point(x, y))
            .collect()
    }
}

/// The load-effect outputs.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LoadEffects {
    /// Section moment at the monitor point (N·m).
    pub m_mon: f64,
    /// Section shear at the monitor point (N).
    pub v_mon: f64,
    /// Acceleration at the monitor point (m/s², down).
    pub a_mon: f64,
    /// Moment per unit width at the monitor point (N·m/m).
    pub per_width_mon: f64,
    /// Deflection at each section (m).
    pub w_sec: [f64; SECTIONS],
    /// Section moment (N·m).
    pub m_sec: [f64; SECTIONS],
    /// Section shear (N).
    pub v_sec: [f64; SECTIONS],
    /// Acceleration (m/s², down).
    pub a_sec: [f64; SECTIONS],
}

impl LoadEffects {
    /// The outputs from the effects at the points of [`Sections::points`].
    pub fn set(&mut self, sections: &Sections, values: &[Effects]) {
        let mon = values[0];
        (self.m_mon, self.v_mon, self.a_mon) = (mon.moment, mon.shear, mon.accel);
        self.per_width_mon = mon.moment_per_width;
        let mut at = values[1..].iter();
        for i in 0..SECTIONS {
            let e = if in_use(sections.x[i]) {
                *at.next().expect("one point per section in use")
            } else {
                Effects::default()
            };
            (self.w_sec[i], self.m_sec[i]) = (e.w, e.moment);
            (self.v_sec[i], self.a_sec[i]) = (e.shear, e.accel);
        }
    }
}

/// The rows of the load effects, in this order: parameters `x_sec[1..5]`, `y_sec[1..5]` (m);
/// outputs `M_mon` (N·m), `V_mon` (N), `a_mon` (m/s²), with `per_width` `m_mon` (N·m/m, declared
/// as N), then `w_sec[1..5]` (m), `M_sec[1..5]`, `V_sec[1..5]`, `a_sec[1..5]`.
#[rustfmt::skip]
pub fn effect_rows<M: HasModalLoads>(table: VarTable<M>, per_width: bool) -> VarTable<M> {
    let table = table
        .parameters("x_sec", SECTIONS, "m", "Section for the load effects, along the span (negative: unused, outputs 0)", |m, i| m.modal().sections.x[i], |m, i, v| m.modal_mut().sections.x[i] = v)
        .parameters("y_sec", SECTIONS, "m", "Point of the section across the deck, for w_sec and a_sec (plate decks)", |m, i| m.modal().sections.y[i], |m, i, v| m.modal_mut().sections.y[i] = v)
        .output("M_mon", "N.m", "Bending moment of the whole cross-section at the monitor point (sagging +; static solution + dynamic modal part)", |m, _| m.modal().effects.m_mon)
        .output("V_mon", "N", "Shear force of the whole cross-section at the monitor point (dM/dx, just left of it)", |m, _| m.modal().effects.v_mon)
        .output("a_mon", "m/s2", "Vertical acceleration at the monitor point (down)", |m, _| m.modal().effects.a_mon);
    let table = if per_width {
        table.output("m_mon", "N", "Bending moment per unit width -(Dx w_xx + D1 w_yy) at the monitor point (N.m/m, sagging +; modal sum, no static correction)", |m, _| m.modal().effects.per_width_mon)
    } else {
        table
    };
    table
        .outputs("w_sec", SECTIONS, "m", "Deflection at the section point (down; 0 when unused)", |m, i| m.modal().effects.w_sec[i])
        .outputs("M_sec", SECTIONS, "N.m", "Bending moment of the whole cross-section at the section (sagging +)", |m, i| m.modal().effects.m_sec[i])
        .outputs("V_sec", SECTIONS, "N", "Shear force of the whole cross-section at the section (dM/dx, just left of it)", |m, i| m.modal().effects.v_sec[i])
        .outputs("a_sec", SECTIONS, "m/s2", "Vertical acceleration at the section point (down)", |m, i| m.modal().effects.a_sec[i])
}

/// Serde for the load arrays (serde derives arrays up to 32 only): a sequence of `N` values.
pub mod fixed {
    use serde::de::Error;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// As a sequence.
    ///
    /// # Errors
    /// The serializer's.
    pub fn serialize<S: Serializer, const N: usize>(a: &[f64; N], s: S) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }

    /// From a sequence of exactly `N` values.
    ///
    /// # Errors
    /// Another length, or the deserializer's.
    pub fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<[f64; N], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        let len = v.len();
        v.try_into()
            .map_err(|_| D::Error::invalid_length(len, &"one value per load slot"))
    }
}
