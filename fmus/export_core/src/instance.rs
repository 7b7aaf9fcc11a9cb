//! One FMU instance: the model value plus what the glue tracks around it, for either ABI.

use unit_api::{
    Access, Causality, CoSimModel, Context, Level, LogCategory, LogSink, ModelError, Phase,
    VarTable,
};

use crate::{Abi, MachineState, Status};

/// The importer's logger and which categories it asked for.
pub struct Log<A: Abi> {
    logger: A::Logger,
    /// `logEvents` (the glue's life-cycle messages).
    pub events: bool,
    /// `logStatusDiscard` (only declared by units that can discard).
    pub discards: bool,
    /// One switch per entry of the unit's `LOG_CATEGORIES`, in order.
    pub unit: Vec<bool>,
}

impl<A: Abi> Log<A> {
    /// A log to `logger` with every category on or off.
    pub fn new<M: CoSimModel>(logger: A::Logger, on: bool) -> Self {
        Self {
            logger,
            events: on,
            discards: on,
            unit: vec![on; M::LOG_CATEGORIES.len()],
        }
    }

    /// Switch every category on or off.
    pub fn set_all(&mut self, on: bool) {
        self.events = on;
        self.discards = on;
        self.unit.fill(on);
    }

    /// Send a glue message. Errors and fatal errors are always sent; events and discards
    /// only when debug logging enabled their category.
    pub fn glue(&self, status: Status, message: &str) {
        let (category, enabled) = match status {
            Status::Error => (A::LOG_ERROR, true),
            Status::Fatal => (A::LOG_FATAL, true),
            Status::Discard => (A::LOG_DISCARD, self.discards),
            Status::Ok | Status::Warning => (A::LOG_EVENTS, self.events),
        };
        if enabled {
            A::send(&self.logger, status, category.name, message);
        }
    }
}

/// The unit's own categories, looked up among its `LOG_CATEGORIES`.
struct UnitSink<'a, A: Abi> {
    log: &'a Log<A>,
    categories: &'static [LogCategory],
}

impl<A: Abi> LogSink for UnitSink<'_, A> {
    fn enabled(&self, category: &LogCategory) -> bool {
        // A category the unit did not declare is a unit bug; its messages are dropped
        // rather than sent under a name the modelDescription does not list.
        self.categories
            .iter()
            .position(|c| c.name == category.name)
            .is_some_and(|i| self.log.unit[i])
    }

    fn emit(&mut self, category: &LogCategory, level: Level, message: &str) {
        let status = match level {
            Level::Info => Status::Ok,
            Level::Warning => Status::Warning,
        };
        A::send(&self.log.logger, status, category.name, message);
    }
}

/// Run a unit call with a context logging to `log`; also returns whether the call warned.
pub fn with_context<M: CoSimModel, A: Abi, T>(
    log: &Log<A>,
    call: impl FnOnce(&mut Context<'_>) -> T,
) -> (T, bool) {
    let mut sink = UnitSink {
        log,
        categories: M::LOG_CATEGORIES,
    };
    let mut ctx = Context::new(&mut sink);
    let result = call(&mut ctx);
    let warned = ctx.warned();
    (result, warned)
}

/// The heap object behind a handle (`fmi2Component`, `fmi3Instance`).
pub struct Instance<M: CoSimModel, A: Abi> {
    /// The unit's variable table (value reference = row).
    pub table: &'static VarTable<M>,
    /// The interface fingerprint (GUID, instantiation token) saved states must carry.
    pub fingerprint: &'static str,
    /// The importer's logger.
    pub log: Log<A>,
    /// Where the instance is in its life cycle.
    pub state: MachineState,
    /// The start time of the experiment.
    pub start_time: f64,
    /// The time reached.
    pub time: f64,
    /// The unit's whole state.
    pub model: M,
    /// `initialize` has run since the last parameter change.
    pub initialized: bool,
    /// Inputs changed or a step was taken since outputs were last computed.
    pub outputs_stale: bool,
    /// A unit call warned during the current call (reported as a warning).
    pub warned: bool,
}

impl<M: CoSimModel, A: Abi> Instance<M, A> {
    /// A new instance in [`MachineState::Instantiated`] with the unit's defaults.
    pub fn new(table: &'static VarTable<M>, fingerprint: &'static str, log: Log<A>) -> Self {
        Self {
            table,
            fingerprint,
            log,
            state: MachineState::Instantiated,
            start_time: 0.0,
            time: 0.0,
            model: M::default(),
            initialized: false,
            outputs_stale: true,
            warned: false,
        }
    }

    /// Back to the state after instantiation, keeping the logger.
    pub fn reset(&mut self) {
        self.state = MachineState::Instantiated;
        self.start_time = 0.0;
        self.time = 0.0;
        self.model = M::default();
        self.initialized = false;
        self.outputs_stale = true;
    }

    /// Send a glue message to the importer's logger (see [`Log::glue`]).
    pub fn log(&self, status: Status, message: &str) {
        self.log.glue(status, message);
    }

    /// Run a unit call with a context logging to this instance's log; a warning is
    /// remembered for the call's status.
    pub fn call_unit<T>(&mut self, call: impl FnOnce(&mut M, &mut Context<'_>) -> T) -> T {
        let model = &mut self.model;
        let (result, warned) = with_context::<M, A, _>(&self.log, |ctx| call(model, ctx));
        self.warned |= warned;
        result
    }

    /// Make the outputs current: build the model if a parameter changed during
    /// initialization, then recompute outputs if inputs changed or a step was taken; a
    /// non-finite output is an error naming it.
    pub fn refresh_outputs(&mut self) -> Result<(), ModelError> {
        let phase = match self.state {
            MachineState::InitializationMode => Phase::Initialization,
            MachineState::StepMode => Phase::Stepping,
            // Terminated or failed: report the last values as they are.
            _ => return Ok(()),
        };
        if phase == Phase::Initialization && !self.initialized {
            // Declared bounds and budgets first: the unit is never built from values
            // outside them (a huge mode count would be a huge allocation).
            self.table
                .check_parameters(&self.model)
                .map_err(|e| ModelError::new(format!("{}: {e}", M::NAME)))?;
            let start = self.start_time;
            self.call_unit(|model, ctx| model.initialize(ctx, start))?;
            self.initialized = true;
            self.outputs_stale = true;
        }
        if self.outputs_stale {
            let time = self.time;
            self.call_unit(|model, ctx| model.update_outputs(ctx, time, phase))?;
            outputs_finite(self.table, &self.model, self.time)?;
            self.outputs_stale = false;
        }
        Ok(())
    }
}

/// A NaN or infinite output is an error of this unit, never a result handed on: the
/// message names the output, so an importer blames the unit that produced it.
pub fn outputs_finite<M: CoSimModel>(
    table: &VarTable<M>,
    model: &M,
    time: f64,
) -> Result<(), ModelError> {
    for var in table.vars() {
        if var.causality != Causality::Output {
            continue;
        }
        if let Access::Real { get, .. } = var.access {
            let value = get(model, var.element);
            if !value.is_finite() {
                return Err(ModelError::new(format!(
                    "{}: output {} = {value} at t = {time} is not a finite number",
                    M::NAME,
                    var.name
                )));
            }
        }
    }
    Ok(())
}
