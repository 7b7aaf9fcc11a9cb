//! The run plan: one node per component (its slave, value references and value buffers) and
//! every connection as an index pair into those buffers, built once before the first step.
//!
//! Per communication step the master then only calls one batched set and get per slave
//! and type and copies between preallocated arrays: no lookups by name, no hashing,
//! no allocation.

use std::collections::HashMap;

use fmi2_schema::DataType;

use crate::fmu::FmuError;
use crate::slave::Slave;
use crate::ssp::{ConnectorKind, System};

use super::{MasterError, StepError};

/// Value references and values of one base type, in one batch.
#[derive(Debug, Default)]
pub(crate) struct Batch<T> {
    pub(crate) vrs: Vec<u32>,
    pub(crate) values: Vec<T>,
    /// Value reference → slot: wiring stays linear in the number of connectors.
    slots: HashMap<u32, usize>,
}

impl<T: Clone + Default> Batch<T> {
    /// The slot of `vr`, added if new.
    fn slot(&mut self, vr: u32) -> usize {
        if let Some(&i) = self.slots.get(&vr) {
            return i;
        }
        self.slots.insert(vr, self.vrs.len());
        self.vrs.push(vr);
        self.values.push(T::default());
        self.vrs.len() - 1
    }
}

/// A copy from a source node's output slot to this node's input slot.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Link {
    /// Index into `System::connections`, to name it in errors.
    pub(crate) connection: usize,
    pub(crate) source: usize,
    pub(crate) from: usize,
    pub(crate) to: usize,
}

/// One component at run time: its slave, value buffers and incoming links.
pub(crate) struct Node {
    pub(crate) slave: Box<dyn Slave>,
    pub(crate) in_real: Batch<f64>,
    pub(crate) in_int: Batch<i32>,
    pub(crate) in_bool: Batch<bool>,
    pub(crate) out_real: Batch<f64>,
    pub(crate) out_int: Batch<i32>,
    pub(crate) out_bool: Batch<bool>,
    pub(crate) in_str: Batch<String>,
    pub(crate) out_str: Batch<String>,
    /// Connections that end at this node, per type.
    pub(crate) links_real: Vec<Link>,
    pub(crate) links_int: Vec<Link>,
    pub(crate) links_bool: Vec<Link>,
    pub(crate) links_str: Vec<Link>,
    /// Input and output derivatives (empty unless the run passes them).
    pub(crate) der: super::derivatives::Derivs,
}

impl Node {
    /// A node with no buffers yet ([`wire`] adds them).
    pub(crate) fn new(slave: Box<dyn Slave>) -> Self {
        Self {
            slave,
            in_real: Batch::default(),
            in_int: Batch::default(),
            in_bool: Batch::default(),
            out_real: Batch::default(),
            out_int: Batch::default(),
            out_bool: Batch::default(),
            in_str: Batch::default(),
            out_str: Batch::default(),
            links_real: Vec::new(),
            links_int: Vec::new(),
            links_bool: Vec::new(),
            links_str: Vec::new(),
            der: Default::default(),
        }
    }

    /// Push the input buffers into the slave.
    pub(crate) fn set_inputs(&mut self) -> Result<(), FmuError> {
        if !self.in_real.vrs.is_empty() {
            self.slave
                .set_real(&self.in_real.vrs, &self.in_real.values)?;
        }
        if !self.in_int.vrs.is_empty() {
            self.slave
                .set_integer(&self.in_int.vrs, &self.in_int.values)?;
        }
        if !self.in_bool.vrs.is_empty() {
            self.slave
                .set_boolean(&self.in_bool.vrs, &self.in_bool.values)?;
        }
        if !self.in_str.vrs.is_empty() {
            self.slave
                .set_string(&self.in_str.vrs, &self.in_str.values)?;
        }
        Ok(())
    }

    /// Read the output buffers from the slave.
    pub(crate) fn get_outputs(&mut self) -> Result<(), FmuError> {
        if !self.out_real.vrs.is_empty() {
            self.slave
                .get_real(&self.out_real.vrs, &mut self.out_real.values)?;
        }
        if !self.out_int.vrs.is_empty() {
            self.slave
                .get_integer(&self.out_int.vrs, &mut self.out_int.values)?;
        }
        if !self.out_bool.vrs.is_empty() {
            self.slave
                .get_boolean(&self.out_bool.vrs, &mut self.out_bool.values)?;
        }
        if !self.out_str.vrs.is_empty() {
            self.slave
                .get_string(&self.out_str.vrs, &mut self.out_str.values)?;
        }
        Ok(())
    }

    /// Read the output derivatives the run passes on (none without input derivatives).
    pub(crate) fn get_output_derivatives(&mut self) -> Result<(), FmuError> {
        let der = &mut self.der;
        if !der.outputs.is_empty() {
            self.slave.get_real_output_derivatives(&mut der.outputs)?;
        }
        Ok(())
    }

    /// Inputs (and their derivatives), a step, outputs (and theirs): what one slave does in
    /// a communication step.
    pub(crate) fn step(&mut self, time: f64, step: f64) -> Result<(), FmuError> {
        self.set_inputs()?;
        if self.der.interpolates() {
            self.slave.set_real_input_derivatives(&self.der.inputs)?;
        }
        self.slave.do_step(time, step)?;
        self.get_outputs()?;
        self.get_output_derivatives()
    }

    /// [`Node::step`] with the interpolated inputs starting at `start` (this node's Real
    /// inputs at the start of the step) and reaching their buffered values at its end: the
    /// derivative is the secant. The buffers are left as they were.
    pub(crate) fn step_secant(
        &mut self,
        time: f64,
        step: f64,
        start: &[f64],
    ) -> Result<(), FmuError> {
        for k in 0..self.der.in_slots.len() {
            let slot = self.der.in_slots[k];
            let end = self.in_real.values[slot];
            self.der.inputs.values[k] = (end - start[slot]) / step;
            self.der.scratch[k] = end;
            self.in_real.values[slot] = start[slot];
        }
        let result = self.step(time, step);
        for k in 0..self.der.in_slots.len() {
            self.in_real.values[self.der.in_slots[k]] = self.der.scratch[k];
        }
        result
    }

    /// [`Node::step`] with the interpolated inputs whose source passes `ended` taken as
    /// values at the *end* of the step (a source that already stepped, under Gauss–Seidel):
    /// they start at `value − h·derivative`. The buffers are left as they were.
    pub(crate) fn step_ending(
        &mut self,
        time: f64,
        step: f64,
        ended: impl Fn(usize) -> bool,
    ) -> Result<(), FmuError> {
        let mut shifted = false;
        for k in 0..self.der.in_slots.len() {
            let slot = self.der.in_slots[k];
            self.der.scratch[k] = self.in_real.values[slot];
            if let Some((source, _)) = self.der.in_source[k]
                && ended(source)
            {
                self.in_real.values[slot] -= step * self.der.inputs.values[k];
                shifted = true;
            }
        }
        let result = self.step(time, step);
        if shifted {
            for k in 0..self.der.in_slots.len() {
                self.in_real.values[self.der.in_slots[k]] = self.der.scratch[k];
            }
        }
        result
    }
}

/// The first Real output read (connected or recorded) that is NaN or infinite, named by
/// its component and variable: the unit that produced it, not the one it would reach.
pub(crate) fn non_finite(system: &System, nodes: &[Node]) -> Option<StepError> {
    nodes.iter().enumerate().find_map(|(i, node)| {
        let (slot, &value) = node
            .out_real
            .values
            .iter()
            .enumerate()
            .find(|(_, v)| !v.is_finite())?;
        let component = &system.components[i];
        let vr = node.out_real.vrs[slot];
        let variable = component
            .description
            .variables()
            .iter()
            .find(|v| v.value_reference == vr && v.data_type() == Some(DataType::Real))
            .map_or_else(|| format!("(value reference {vr})"), |v| v.name.clone());
        Some(StepError::NonFinite {
            component: component.name.clone(),
            variable,
            value,
        })
    })
}

/// Copy the connected outputs into node `i`'s input buffers; true if any value changed.
pub(crate) fn pull(nodes: &mut [Node], i: usize) -> bool {
    pull_from(nodes, i, |_| true)
}

/// [`pull`] of only the connections whose source node passes `from` (input derivatives
/// included, when the run passes them).
pub(crate) fn pull_from(nodes: &mut [Node], i: usize, from: impl Fn(usize) -> bool) -> bool {
    super::derivatives::pull_derivatives(nodes, i, &from);
    let mut changed = false;
    for k in 0..nodes[i].links_real.len() {
        let link = nodes[i].links_real[k];
        if !from(link.source) {
            continue;
        }
        let value = nodes[link.source].out_real.values[link.from];
        let slot = &mut nodes[i].in_real.values[link.to];
        // Bitwise, so that a NaN that stays NaN counts as settled.
        changed |= slot.to_bits() != value.to_bits();
        *slot = value;
    }
    for k in 0..nodes[i].links_int.len() {
        let link = nodes[i].links_int[k];
        if !from(link.source) {
            continue;
        }
        let value = nodes[link.source].out_int.values[link.from];
        let slot = &mut nodes[i].in_int.values[link.to];
        changed |= *slot != value;
        *slot = value;
    }
    for k in 0..nodes[i].links_bool.len() {
        let link = nodes[i].links_bool[k];
        if !from(link.source) {
            continue;
        }
        let value = nodes[link.source].out_bool.values[link.from];
        let slot = &mut nodes[i].in_bool.values[link.to];
        changed |= *slot != value;
        *slot = value;
    }
    for k in 0..nodes[i].links_str.len() {
        let link = nodes[i].links_str[k];
        // Borrow the source and this node apart (a String is not Copy).
        let (source, node) = if link.source < i {
            let (left, right) = nodes.split_at_mut(i);
            (&left[link.source], &mut right[0])
        } else if link.source > i {
            let (left, right) = nodes.split_at_mut(link.source);
            (&right[0], &mut left[i])
        } else {
            let node = &mut nodes[i];
            let value = node.out_str.values[link.from].clone();
            changed |= node.in_str.values[link.to] != value;
            node.in_str.values[link.to] = value;
            continue;
        };
        let value = &source.out_str.values[link.from];
        let slot = &mut node.in_str.values[link.to];
        if slot != value {
            changed = true;
            slot.clone_from(value);
        }
    }
    changed
}

/// A recorded column: node, type and output slot.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Column {
    pub(crate) node: usize,
    pub(crate) data_type: DataType,
    pub(crate) slot: usize,
}

/// Which variables go to the results.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub enum Record {
    /// Every output connector declared in the system, connected or not (the default).
    #[default]
    DeclaredOutputs,
    /// These `component.variable` names, in this order.
    Variables(Vec<String>),
}

/// Add the buffers and links of the system's connections to the nodes, and the recorded
/// columns; returns the column names and slots.
pub(crate) fn wire(
    system: &System,
    nodes: &mut [Node],
    record: &Record,
) -> Result<(Vec<String>, Vec<Column>), MasterError> {
    for (index, connection) in system.connections.iter().enumerate() {
        let start =
            &system.components[connection.start.component].connectors[connection.start.connector];
        let end = &system.components[connection.end.component].connectors[connection.end.connector];
        let (s, e) = (connection.start.component, connection.end.component);
        let link = |from, to| Link {
            connection: index,
            source: s,
            from,
            to,
        };
        match start.data_type {
            DataType::Real => {
                let from = nodes[s].out_real.slot(start.value_reference);
                let to = nodes[e].in_real.slot(end.value_reference);
                nodes[e].links_real.push(link(from, to));
            }
            DataType::Integer => {
                let from = nodes[s].out_int.slot(start.value_reference);
                let to = nodes[e].in_int.slot(end.value_reference);
                nodes[e].links_int.push(link(from, to));
            }
            DataType::Boolean => {
                let from = nodes[s].out_bool.slot(start.value_reference);
                let to = nodes[e].in_bool.slot(end.value_reference);
                nodes[e].links_bool.push(link(from, to));
            }
            DataType::String => {
                let from = nodes[s].out_str.slot(start.value_reference);
                let to = nodes[e].in_str.slot(end.value_reference);
                nodes[e].links_str.push(link(from, to));
            }
        }
    }
    let mut wanted: Vec<(usize, String)> = Vec::new();
    match record {
        Record::DeclaredOutputs => {
            for (i, component) in system.components.iter().enumerate() {
                for connector in &component.connectors {
                    if connector.kind == ConnectorKind::Output {
                        wanted.push((i, connector.name.clone()));
                    }
                }
            }
        }
        Record::Variables(names) => {
            for name in names {
                let (i, variable) = system.split_path(name, "--record")?;
                wanted.push((i, variable.to_owned()));
            }
        }
    }
    let mut names = Vec::with_capacity(wanted.len());
    let mut columns = Vec::with_capacity(wanted.len());
    for (i, variable) in wanted {
        let component = &system.components[i];
        let var = component
            .variable(&variable)
            .ok_or_else(|| component.unknown_variable("--record", &variable))?;
        let vr = var.value_reference;
        let data_type = var.data_type().unwrap_or(DataType::String);
        let slot = match data_type {
            DataType::Real => nodes[i].out_real.slot(vr),
            DataType::Integer => nodes[i].out_int.slot(vr),
            DataType::Boolean => nodes[i].out_bool.slot(vr),
            DataType::String => nodes[i].out_str.slot(vr),
        };
        names.push(format!("{}.{variable}", component.name));
        columns.push(Column {
            node: i,
            data_type,
            slot,
        });
    }
    Ok((names, columns))
}

/// The recorded values of the current outputs, as f64 (integers and booleans are exact;
/// String columns hold NaN there and their text, in column order, in `texts`).
pub(crate) fn sample(nodes: &[Node], columns: &[Column], row: &mut [f64], texts: &mut [String]) {
    let mut text = texts.iter_mut();
    for (value, column) in row.iter_mut().zip(columns) {
        let node = &nodes[column.node];
        *value = match column.data_type {
            DataType::Real => node.out_real.values[column.slot],
            DataType::Integer => f64::from(node.out_int.values[column.slot]),
            DataType::Boolean => f64::from(u8::from(node.out_bool.values[column.slot])),
            DataType::String => {
                if let Some(text) = text.next() {
                    text.clone_from(&node.out_str.values[column.slot]);
                }
                f64::NAN
            }
        };
    }
}
