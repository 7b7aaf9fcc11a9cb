//! An instance of either FMI version as a master's [`Slave`]: every call goes through the
//! instance's state machine, states are [`FmuState`]s.

use crate::slave::{Derivatives, Slave, SlaveState};

use super::version::{Fmi, Value};
use super::{FmuError, FmuState, Instance};

/// The trait's typed set and get of each value type, through that type's view.
macro_rules! views {
    ($($set:ident, $get:ident: $t:ty;)*) => {$(
        fn $set(&mut self, vrs: &[u32], values: &[$t]) -> Result<(), FmuError> {
            <$t>::set_view(self, vrs, values)
        }
        fn $get(&mut self, vrs: &[u32], values: &mut [$t]) -> Result<(), FmuError> {
            <$t>::get_view(self, vrs, values)
        }
    )*};
}

impl<V: Fmi> Instance<V> {
    fn saved<'s>(
        &self,
        function: &'static str,
        state: &'s SlaveState,
    ) -> Result<&'s FmuState, FmuError> {
        state
            .downcast_ref::<FmuState>()
            .ok_or_else(|| FmuError::ForeignState {
                instance: self.name().to_owned(),
                function,
            })
    }
}

impl<V: Fmi> Slave for Instance<V>
where
    f64: Value<V>,
    i32: Value<V>,
    bool: Value<V>,
    String: Value<V>,
{
    fn name(&self) -> &str {
        Instance::name(self)
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        V::setup_experiment(self, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        V::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        Instance::exit_initialization_mode(self)
    }
    views! {
        set_real, get_real: f64;
        set_integer, get_integer: i32;
        set_boolean, get_boolean: bool;
        set_string, get_string: String;
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), FmuError> {
        V::do_step(self, time, step)
    }
    fn get_state(&mut self) -> Result<SlaveState, FmuError> {
        self.get_fmu_state().map(SlaveState::new)
    }
    fn set_state(&mut self, state: &SlaveState) -> Result<(), FmuError> {
        let state = self.saved(V::NAMES.states[1], state)?;
        self.set_fmu_state(state)
    }
    fn free_state(&mut self, state: SlaveState) -> Result<(), FmuError> {
        let function = V::NAMES.states[2];
        let state = state
            .downcast::<FmuState>()
            .map_err(|_| FmuError::ForeignState {
                instance: self.name().to_owned(),
                function,
            })?;
        self.free_fmu_state(state)
    }
    fn terminate(&mut self) -> Result<(), FmuError> {
        Instance::terminate(self)
    }
    fn stop_requested(&mut self) -> bool {
        V::stop_requested(self)
    }
    fn last_successful_time(&mut self) -> Option<f64> {
        V::last_successful_time(self)
    }
    fn set_real_input_derivatives(&mut self, inputs: &Derivatives) -> Result<(), FmuError> {
        V::set_real_input_derivatives(self, inputs)
    }
    fn get_real_output_derivatives(&mut self, outputs: &mut Derivatives) -> Result<(), FmuError> {
        V::get_real_output_derivatives(self, outputs)
    }
}
