//! Initialization: parameters and start values, initialization mode, and propagation of
//! outputs to inputs until nothing changes.
//!
//! Input buffers start at the inputs' start values (or a value the system sets). Each sweep
//! reads every slave's outputs, copies them along the connections and, if any input moved by
//! more than the tolerance, sets the inputs and sweeps again. Chains of any length settle in
//! as many sweeps as they are long; an algebraic loop through direct feedthrough settles only
//! if the fixed-point iteration contracts, else [`MasterError::AlgebraicLoop`] names the
//! inputs still moving.

use std::collections::HashMap;

use fmi2_schema::{DataType, StartValue};

use crate::fmu::FmuError;
use crate::ssp::{System, Value};

use super::plan::{Node, pull};
use super::{MasterError, Options};

/// Why initialization failed: an FMU call, or the system.
pub(crate) enum InitError {
    Fmu(FmuError),
    // Boxed: a MasterError is large and this is the cold path.
    Master(Box<MasterError>),
}

impl From<FmuError> for InitError {
    fn from(e: FmuError) -> Self {
        InitError::Fmu(e)
    }
}

/// Apply parameters, enter initialization mode, propagate, exit.
pub(crate) fn initialize(
    system: &System,
    nodes: &mut [Node],
    options: &Options,
) -> Result<(), InitError> {
    for (node, component) in nodes.iter_mut().zip(&system.components) {
        node.slave
            .setup_experiment(options.start, Some(options.stop))?;
        for (name, value) in &component.parameters {
            // The system checked that the variable exists with this type.
            let Some(vr) = component.variable(name).map(|v| v.value_reference) else {
                continue;
            };
            match value {
                Value::Real(v) => node.slave.set_real(&[vr], &[*v])?,
                Value::Integer(v) => node.slave.set_integer(&[vr], &[*v])?,
                Value::Boolean(v) => node.slave.set_boolean(&[vr], &[*v])?,
                Value::String(v) => node.slave.set_string(&[vr], std::slice::from_ref(v))?,
            }
        }
        seed_inputs(node, component);
        node.slave.enter_initialization_mode()?;
    }
    let mut before: Vec<Vec<f64>> = nodes.iter().map(|u| u.in_real.values.clone()).collect();
    let mut before_int: Vec<Vec<i32>> = nodes.iter().map(|u| u.in_int.values.clone()).collect();
    let mut before_bool: Vec<Vec<bool>> = nodes.iter().map(|u| u.in_bool.values.clone()).collect();
    let mut before_str: Vec<Vec<String>> = nodes.iter().map(|u| u.in_str.values.clone()).collect();
    // fmpy sets no input during initialization.
    let mut settled = options.fmpy_initialization;
    let mut sweeps = 0;
    while !settled && sweeps < options.max_init_iterations {
        sweeps += 1;
        for node in nodes.iter_mut() {
            node.get_outputs()?;
        }
        let mut changed = false;
        for i in 0..nodes.len() {
            before[i].clone_from(&nodes[i].in_real.values);
            before_int[i].clone_from(&nodes[i].in_int.values);
            before_bool[i].clone_from(&nodes[i].in_bool.values);
            before_str[i].clone_from(&nodes[i].in_str.values);
            pull(nodes, i);
            let node = &nodes[i];
            changed |= node
                .in_real
                .values
                .iter()
                .zip(&before[i])
                .any(|(new, old)| moved(*new, *old, options.init_tolerance))
                || node.in_int.values != before_int[i]
                || node.in_bool.values != before_bool[i]
                || node.in_str.values != before_str[i];
        }
        if !changed {
            settled = true;
            break;
        }
        for node in nodes.iter_mut() {
            node.set_inputs()?;
        }
    }
    if !settled {
        let mut inputs = Vec::new();
        for (i, node) in nodes.iter().enumerate() {
            for link in &node.links_real {
                if moved(
                    node.in_real.values[link.to],
                    before[i][link.to],
                    options.init_tolerance,
                ) {
                    let end = system.connections[link.connection].end;
                    inputs.push(system.endpoint_name(end));
                }
            }
        }
        if inputs.is_empty() {
            inputs.push("(Integer, Boolean or String inputs)".into());
        }
        return Err(InitError::Master(Box::new(MasterError::AlgebraicLoop {
            iterations: sweeps,
            inputs,
        })));
    }
    for node in nodes.iter_mut() {
        node.slave.exit_initialization_mode()?;
    }
    // The values at t0, and the inputs of the first step.
    for node in nodes.iter_mut() {
        node.get_outputs()?;
    }
    for i in 0..nodes.len() {
        pull(nodes, i);
    }
    if options.fmpy_initialization {
        // The buffers hold exactly the connected inputs.
        for node in nodes.iter_mut() {
            node.in_real.values.fill(0.0);
            node.in_int.values.fill(0);
            node.in_bool.values.fill(false);
            node.in_str.values.fill(String::new());
        }
    }
    Ok(())
}

fn moved(new: f64, old: f64, tolerance: f64) -> bool {
    if new.to_bits() == old.to_bits() {
        return false;
    }
    let limit = tolerance * (1.0 + old.abs());
    // A NaN change compares as None and counts as moved.
    !matches!(
        (new - old).abs().partial_cmp(&limit),
        Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
    )
}

/// Start the input buffers at the values the FMU starts from.
fn seed_inputs(node: &mut Node, component: &crate::ssp::Component) {
    // Indexes made once: a search per input made set-up quadratic in the inputs. The first
    // variable of a (value reference, type) and the first setting of a name win, as the
    // searches found them.
    let mut by_reference = HashMap::new();
    for v in component.description.variables() {
        by_reference
            .entry((v.value_reference, v.data_type()))
            .or_insert(v);
    }
    let mut settings = HashMap::new();
    for (name, value) in &component.parameters {
        settings.entry(name.as_str()).or_insert(value);
    }
    let start_of = |vr: u32, data_type: DataType| -> Option<Value> {
        let variable = *by_reference.get(&(vr, Some(data_type)))?;
        if let Some(&value) = settings.get(variable.name.as_str()) {
            return Some(value.clone());
        }
        Some(match variable.start()? {
            StartValue::Real(v) => Value::Real(v),
            StartValue::Integer(v) => Value::Integer(v),
            StartValue::Boolean(v) => Value::Boolean(v),
            StartValue::String(v) => Value::String(v),
        })
    };
    for (slot, &vr) in node.in_real.vrs.iter().enumerate() {
        if let Some(Value::Real(v)) = start_of(vr, DataType::Real) {
            node.in_real.values[slot] = v;
        }
    }
    for (slot, &vr) in node.in_int.vrs.iter().enumerate() {
        if let Some(Value::Integer(v)) = start_of(vr, DataType::Integer) {
            node.in_int.values[slot] = v;
        }
    }
    for (slot, &vr) in node.in_bool.vrs.iter().enumerate() {
        if let Some(Value::Boolean(v)) = start_of(vr, DataType::Boolean) {
            node.in_bool.values[slot] = v;
        }
    }
    for (slot, &vr) in node.in_str.vrs.iter().enumerate() {
        if let Some(Value::String(v)) = start_of(vr, DataType::String) {
            node.in_str.values[slot] = v;
        }
    }
}
