//! An in-process mock slave for the master's tests, no FMU built: the `faulty` unit's
//! first-order linear system x' = a x + b u, y = c x + d u with its variables, failing its
//! step from `fail_at` on (`fmi2Error`), plus `max_step`: a longer step is rejected
//! (`fmi2Discard`), for algorithms that retry smaller.

use std::path::Path;

use fmi2_schema::ModelDescription;
use orchestrator::fmu::{FmuError, Status};
use orchestrator::master::{self, MasterError, Options, Recorder, Summary};
use orchestrator::slave::{Derivatives, Slave, SlaveState};
use orchestrator::ssp::System;

/// (name, causality, start) of the mock's variables; the index is the value reference.
const VARIABLES: [(&str, &str, f64); 10] = [
    ("a", "parameter", -1.0),
    ("b", "parameter", 1.0),
    ("c", "parameter", 1.0),
    ("d", "parameter", 0.0),
    ("x0", "parameter", 0.0),
    ("fail_at", "parameter", -1.0),
    ("max_step", "parameter", -1.0),
    ("u", "input", 0.0),
    ("y", "output", f64::NAN),
    ("x", "output", f64::NAN),
];
const U: usize = 7;
const Y: usize = 8;
const X: usize = 9;

/// The mock's modelDescription.
pub(crate) fn description() -> ModelDescription {
    description_with("")
}

/// The modelDescription of a mock that interpolates `u` and gives the derivatives of `y`
/// and `x`.
pub(crate) fn interpolating_description() -> ModelDescription {
    description_with(r#" canInterpolateInputs="true" maxOutputDerivativeOrder="1""#)
}

fn description_with(capabilities: &str) -> ModelDescription {
    let mut variables = String::new();
    for (vr, (name, causality, start)) in VARIABLES.iter().enumerate() {
        let (attributes, real) = match *causality {
            "parameter" => (
                r#"causality="parameter" variability="fixed""#,
                format!(r#"<Real start="{start}"/>"#),
            ),
            "input" => (
                r#"causality="input""#,
                format!(r#"<Real start="{start}"/>"#),
            ),
            _ => (r#"causality="output""#, "<Real/>".to_owned()),
        };
        variables.push_str(&format!(
            r#"<ScalarVariable name="{name}" valueReference="{vr}" {attributes}>{real}</ScalarVariable>"#
        ));
    }
    let xml = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="mock" guid="{{00000000-0000-0000-0000-000000000001}}">
<CoSimulation modelIdentifier="mock" canGetAndSetFMUstate="true"{capabilities}/>
<ModelVariables>{variables}</ModelVariables>
<ModelStructure><Outputs><Unknown index="{}"/><Unknown index="{}"/></Outputs></ModelStructure>
</fmiModelDescription>"#,
        Y + 1,
        X + 1
    );
    ModelDescription::from_xml(&xml).expect("the mock's description parses")
}

/// Add a mock component called `name`.
pub(crate) fn add(system: &mut System, name: &str) {
    system
        .add_described_component(name, Path::new("mock.fmu"), description())
        .unwrap();
}

/// Add a mock component called `name` that interpolates its input.
pub(crate) fn add_interpolating(system: &mut System, name: &str) {
    system
        .add_described_component(name, Path::new("mock.fmu"), interpolating_description())
        .unwrap();
}

/// The mock's state: every variable, the input's derivative and the time.
#[derive(Debug, Clone, PartialEq)]
struct State {
    values: [f64; 10],
    du: f64,
    time: f64,
}

/// One mock instance.
#[derive(Debug)]
pub(crate) struct Mock {
    name: String,
    state: State,
    /// Does it interpolate (declared in its description)? Otherwise the derivative calls
    /// are refused, as a third-party FMU without the capability refuses them.
    interpolates: bool,
    /// Derivative calls made (to check that none is made to a unit without the capability).
    pub(crate) derivative_calls: std::sync::Arc<std::sync::atomic::AtomicUsize>,
}

impl Mock {
    pub(crate) fn new(name: &str) -> Self {
        Self {
            name: name.to_owned(),
            state: State {
                values: VARIABLES.map(|(_, _, start)| if start.is_nan() { 0.0 } else { start }),
                du: 0.0,
                time: 0.0,
            },
            interpolates: false,
            derivative_calls: Default::default(),
        }
    }

    fn v(&self, vr: usize) -> f64 {
        self.state.values[vr]
    }

    fn update_outputs(&mut self) {
        let [_, _, c, d, ..] = self.state.values;
        self.state.values[Y] = c * self.v(X) + d * self.v(U);
    }

    fn refuse(&self, function: &'static str, status: Status, message: String) -> FmuError {
        FmuError::Call {
            path: "mock.fmu".into(),
            instance: self.name.clone(),
            function,
            status,
            message: Some(message),
        }
    }

    fn index(&self, function: &'static str, vr: u32) -> Result<usize, FmuError> {
        let i = vr as usize;
        if i < VARIABLES.len() {
            Ok(i)
        } else {
            Err(self.refuse(function, Status::Error, format!("no value reference {vr}")))
        }
    }
}

impl Slave for Mock {
    fn name(&self) -> &str {
        &self.name
    }
    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>) -> Result<(), FmuError> {
        self.state.time = start;
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.state.values[X] = self.v(4);
        self.update_outputs();
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        Ok(())
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let i = self.index("fmi2SetReal", vr)?;
            self.state.values[i] = value;
        }
        self.update_outputs();
        Ok(())
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        for (&vr, value) in vrs.iter().zip(values) {
            *value = self.state.values[self.index("fmi2GetReal", vr)?];
        }
        Ok(())
    }
    fn set_integer(&mut self, vrs: &[u32], _: &[i32]) -> Result<(), FmuError> {
        Err(self.refuse(
            "fmi2SetInteger",
            Status::Error,
            format!("no Integer {vrs:?}"),
        ))
    }
    fn get_integer(&mut self, vrs: &[u32], _: &mut [i32]) -> Result<(), FmuError> {
        Err(self.refuse(
            "fmi2GetInteger",
            Status::Error,
            format!("no Integer {vrs:?}"),
        ))
    }
    fn set_boolean(&mut self, vrs: &[u32], _: &[bool]) -> Result<(), FmuError> {
        Err(self.refuse(
            "fmi2SetBoolean",
            Status::Error,
            format!("no Boolean {vrs:?}"),
        ))
    }
    fn get_boolean(&mut self, vrs: &[u32], _: &mut [bool]) -> Result<(), FmuError> {
        Err(self.refuse(
            "fmi2GetBoolean",
            Status::Error,
            format!("no Boolean {vrs:?}"),
        ))
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), FmuError> {
        let [a, b, _, _, _, fail_at, max_step, ..] = self.state.values;
        if fail_at >= 0.0 && time + step > fail_at {
            let message = format!("failing on request (fail_at = {fail_at}) at t = {time}");
            return Err(self.refuse("fmi2DoStep", Status::Error, message));
        }
        if max_step > 0.0 && step > max_step {
            let message = format!("rejecting a step of {step} > max_step = {max_step}");
            return Err(self.refuse("fmi2DoStep", Status::Discard, message));
        }
        // The exact step of x' = a x + b u with u held, as the faulty unit takes it.
        let decay = (a * step).exp();
        let gain = if a.abs() < 1e-300 {
            step
        } else {
            (a * step).exp_m1() / a
        };
        let du = self.state.du;
        if du == 0.0 {
            self.state.values[X] = decay * self.v(X) + gain * b * self.v(U);
        } else {
            // u(s) = u + du·s: the ramp's part ∫ e^{a(h−s)} s ds = (e^{ah} − 1 − ah)/a².
            let ramp = if a.abs() < 1e-300 {
                0.5 * step * step
            } else {
                ((a * step).exp_m1() - a * step) / (a * a)
            };
            self.state.values[X] = decay * self.v(X) + b * (gain * self.v(U) + ramp * du);
            self.state.values[U] += du * step;
        }
        self.state.time = time + step;
        self.update_outputs();
        Ok(())
    }
    fn get_state(&mut self) -> Result<SlaveState, FmuError> {
        Ok(SlaveState::new(self.state.clone()))
    }
    fn set_state(&mut self, state: &SlaveState) -> Result<(), FmuError> {
        let state = state
            .downcast_ref::<State>()
            .ok_or_else(|| FmuError::ForeignState {
                instance: self.name.clone(),
                function: "fmi2SetFMUstate",
            })?;
        self.state = state.clone();
        Ok(())
    }
    fn free_state(&mut self, state: SlaveState) -> Result<(), FmuError> {
        state
            .downcast::<State>()
            .map(drop)
            .map_err(|_| FmuError::ForeignState {
                instance: self.name.clone(),
                function: "fmi2FreeFMUstate",
            })
    }
    fn terminate(&mut self) -> Result<(), FmuError> {
        Ok(())
    }
    fn set_real_input_derivatives(&mut self, inputs: &Derivatives) -> Result<(), FmuError> {
        const F: &str = "fmi2SetRealInputDerivatives";
        self.derivative_calls
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        if !self.interpolates {
            return Err(self.refuse(F, Status::Error, "canInterpolateInputs = false".into()));
        }
        let Derivatives {
            vrs,
            orders,
            values,
        } = inputs;
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            if vr as usize != U || order != 1 {
                return Err(self.refuse(F, Status::Error, format!("vr {vr} order {order}")));
            }
            self.state.du = value;
        }
        Ok(())
    }
    fn get_real_output_derivatives(&mut self, outputs: &mut Derivatives) -> Result<(), FmuError> {
        const F: &str = "fmi2GetRealOutputDerivatives";
        self.derivative_calls
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        if !self.interpolates {
            return Err(self.refuse(F, Status::Error, "maxOutputDerivativeOrder = 0".into()));
        }
        let [a, b, c, d, ..] = self.state.values;
        let x_dot = a * self.v(X) + b * self.v(U);
        let Derivatives {
            vrs,
            orders,
            values,
        } = outputs;
        for ((&vr, &order), value) in vrs.iter().zip(orders.iter()).zip(values.iter_mut()) {
            *value = match (vr as usize, order) {
                (Y, 1) => c * x_dot + d * self.state.du,
                (X, 1) => x_dot,
                _ => return Err(self.refuse(F, Status::Error, format!("vr {vr} order {order}"))),
            };
        }
        Ok(())
    }
}

/// Run `system` with a fresh mock per component.
pub(crate) fn run(
    system: &System,
    options: &Options,
    recorder: &mut dyn Recorder,
) -> Result<Summary, MasterError> {
    run_counting(system, options, recorder, &Default::default())
}

/// [`run`], counting every derivative call into `calls`.
pub(crate) fn run_counting(
    system: &System,
    options: &Options,
    recorder: &mut dyn Recorder,
    calls: &std::sync::Arc<std::sync::atomic::AtomicUsize>,
) -> Result<Summary, MasterError> {
    let slaves: Vec<Box<dyn Slave>> = system
        .components
        .iter()
        .map(|c| {
            let mut mock = Mock::new(&c.name);
            mock.interpolates = c
                .description
                .co_simulation
                .as_ref()
                .and_then(|cs| cs.can_interpolate_inputs)
                == Some(true);
            mock.derivative_calls = calls.clone();
            Box::new(mock) as Box<dyn Slave>
        })
        .collect();
    master::run_slaves(system, slaves, options, recorder, &mut |_, _| {})
}
