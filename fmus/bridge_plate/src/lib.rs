//! The `bridge_plate` unit: an orthotropic Kirchhoff plate deck under up to forty moving loads.
//!
//! The shared deck adapter `deck_unit` over `bridge-plate-model` (dissertation ch. V): x = 0 and x = a simply
//! supported, y = ±b/2 free, Levy modes, exact modal time stepping. Initialization validates
//! the parameters (an error names the FMI variable and its value) and computes the modes once;
//! each `fmi2DoStep(t, h)` advances the modal state under the loads `F[i]` at `(x[i], y[i])`.
//!
//! Choices the contract of DESIGN.md leaves open, made here:
//! - **D1.** `D1` is a parameter in its own right with start value 0, the value of
//!   `PlateParams::default()`: chapter V's `D1 = ν_xy·Dy` makes the default T-beam deck's
//!   twisting rigidity `Dxy = (H − D1)/2` negative. A negative `Dxy` is refused at
//!   `fmi2ExitInitializationMode` with a message naming D1, H and Dxy, unless the Boolean
//!   parameter `allow_negative_twist` is set. `nu_xy` does not enter the Levy plate's equations
//!   (only `D1` does; set `D1 = nu_xy·Dy` to get chapter V's free-edge condition); it is kept so
//!   that `bridge_plate` and `bridge_fe` share one variable set. `Dxy` is reported as a
//!   calculated parameter.
//! - **Frequencies.** `f[k]` is the k-th lowest natural frequency among the
//!   `modes_m·modes_n` modes kept; 0 when fewer than k modes are kept (no mode has f = 0: the
//!   stiffness is positive definite or the plate is refused). With the default 8 × 6 modes the
//!   ten lowest are the plate's ten lowest (tested against a wider truncation).
//! - **Monitor.** `x_mon`, `y_mon` must lie on the deck; their start values are the centre of
//!   the *default* deck, so a user who changes `a` sets `x_mon` too.
//!
//! Hold, loads, checks and the FMU state are those of every deck unit (`deck_unit`).
#![forbid(unsafe_code)]

use bridge_plate_model::{Plate, PlateParams};
use deck_unit::{DeckKind, DeckUnit, plate_error};
use serde::{Deserialize, Serialize};
use unit_api::ModelError;

pub use deck_unit::{FREQUENCIES, LOADS};

/// The Levy plate as a deck unit: no parameters beyond the common ones.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct LevyPlate;

impl DeckKind for LevyPlate {
    type Deck = Plate;
    type Params = PlateParams;
    const NAME: &'static str = "bridge_plate";
    const DESCRIPTION: &'static str = "Orthotropic Kirchhoff plate deck (x = 0, a simply supported; y = +-b/2 free) under up to forty moving loads, Levy modes and exact modal stepping";
    const USES_MODE_COUNTS: bool = true;

    fn params(&self, deck: PlateParams) -> Result<PlateParams, ModelError> {
        Ok(deck)
    }

    fn build(params: PlateParams) -> Result<Plate, ModelError> {
        Plate::new(params).map_err(plate_error)
    }
}

/// The `bridge_plate` unit.
pub type BridgePlateUnit = DeckUnit<LevyPlate>;

fmi2_export::export_fmi2!(BridgePlateUnit);
fmi3_export::export_fmi3!(BridgePlateUnit);
