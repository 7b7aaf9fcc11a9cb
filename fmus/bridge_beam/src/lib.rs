//! The `bridge_beam` unit: a simply supported Euler–Bernoulli beam (`bridge-beam-model`)
//! under up to ten moving loads, stepped by the decks' one moving-load solver
//! (`deck_model::MovingLoadSolver`).
//!
//! Its parameters are the beam's own (`L`, `EI`, `m`, `zeta`, `modes`, `x_mon`), not the plate
//! rows of `deck_unit::DeckUnit`; its loads, outputs, hold, state and life cycle are the deck
//! units' own, `deck_unit::ModalLoads`: loads held over each step (zero-order hold, exact modal
//! propagation), ten load slots of which an unconnected one (0 N at x = 0) costs nothing, the
//! modal state as the FMU state, the beam rebuilt from the parameters after a state is read
//! back. `y[i]` is accepted and not read, so the unit swaps with `bridge_plate` and
//! `bridge_fe` in a system file.
#![forbid(unsafe_code)]

use bridge_beam_model::{Beam, BeamParams};
use deck_unit::{HasModalLoads, LoadTexts, ModalLoads, count, load_rows};
use serde::{Deserialize, Serialize};
use unit_api::{CoSimModel, Context, Experiment, ModelError, Phase, StepOutcome, VarTable};

/// The unit: parameters, loads, outputs and the modal state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BridgeBeamUnit {
    /// The beam's parameters (`modes` as set through FMI, checked at initialization).
    pub params: BeamParams,
    /// `modes` as set (an Integer; checked at initialization).
    pub modes: i32,
    /// Loads, outputs and the modal state.
    pub modal: ModalLoads<Beam>,
}

impl Default for BridgeBeamUnit {
    /// The beam of the moving-sprung-mass benchmark ([`BeamParams::default`]).
    fn default() -> Self {
        let params = BeamParams::default();
        Self {
            modes: params.modes as i32,
            params,
            modal: ModalLoads::default(),
        }
    }
}

/// The beam the FMI values `params` and `modes` describe; an error names the bad variable.
fn beam_of(params: &BeamParams, modes: i32) -> Result<Beam, ModelError> {
    let modes = count("modes", f64::from(modes))?;
    Ok(Beam::new(BeamParams {
        modes,
        ..params.clone()
    })?)
}

impl BridgeBeamUnit {
    /// The beam these FMI values describe; an error names the bad variable and its value.
    ///
    /// # Errors
    /// A bad parameter.
    pub fn beam(&self) -> Result<Beam, ModelError> {
        beam_of(&self.params, self.modes)
    }
}

impl HasModalLoads for BridgeBeamUnit {
    type Deck = Beam;

    fn modal(&self) -> &ModalLoads<Beam> {
        &self.modal
    }

    fn modal_mut(&mut self) -> &mut ModalLoads<Beam> {
        &mut self.modal
    }
}

impl CoSimModel for BridgeBeamUnit {
    const NAME: &'static str = "bridge_beam";
    const DESCRIPTION: &'static str = "Simply supported Euler-Bernoulli beam by its exact modes under up to ten moving loads (y ignored), exact modal stepping";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 1e-3,
    };

    #[rustfmt::skip]
    fn variables() -> VarTable<Self> {
        let table = VarTable::<Self>::new()
            .parameter("L", "m", "Span (supports at x = 0 and x = L)", |m, _| m.params.l, |m, _, v| m.params.l = v)
            .parameter("EI", "N.m2", "Bending rigidity", |m, _| m.params.ei, |m, _, v| m.params.ei = v)
            .parameter("m", "kg/m", "Mass per length", |m, _| m.params.m, |m, _, v| m.params.m = v)
            .parameter("zeta", "", "Modal damping ratio of every mode, in [0, 1)", |m, _| m.params.zeta, |m, _, v| m.params.zeta = v)
            .integer_parameter("modes", "Number of modes kept (sin(n pi x / L), n = 1..modes)", |m, _| m.modes, |m, _, v| m.modes = v)
            .parameter("x_mon", "m", "Monitor point along the span (default midspan of the default beam)", |m, _| m.params.x_mon, |m, _, v| m.params.x_mon = v)
            // Each mode costs a few numbers per load: a thousand is far beyond convergence
            // and far below an allocation that hurts (2^31 modes would be 16 GB).
            .bounds("modes", 1.0, 1000.0)
            ;
        load_rows(table, &LoadTexts {
            force: "Load (down), held over the communication step; 0 when unconnected",
            x: "Load position along the span (off the beam outside [0, L])",
            y: "Load position across (not read: kept so the beam swaps with the decks)",
            w: "Deflection under the load (down; 0 off the beam)",
            w_mon: "Deflection at the monitor point (down)",
            f: "Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them",
        })
    }

    fn initialize(&mut self, _ctx: &mut Context<'_>, start_time: f64) -> Result<(), ModelError> {
        self.modal.initialize(self.beam(), start_time)
    }

    fn update_outputs(
        &mut self,
        _ctx: &mut Context<'_>,
        _time: f64,
        _phase: Phase,
    ) -> Result<(), ModelError> {
        let Self {
            params,
            modes,
            modal,
        } = self;
        modal.update_outputs(|| beam_of(params, *modes))
    }

    fn do_step(
        &mut self,
        _ctx: &mut Context<'_>,
        _time: f64,
        step: f64,
    ) -> Result<StepOutcome, ModelError> {
        let Self {
            params,
            modes,
            modal,
        } = self;
        modal.do_step(step, || beam_of(params, *modes))
    }
}

fmi2_export::export_fmi2!(BridgeBeamUnit);
fmi3_export::export_fmi3!(BridgeBeamUnit);
