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
        f64::set(self)?;
        i32::set(self)?;
        bool::set(self)?;
        String::set(self)
    }

    /// Read the output buffers from the slave.
    pub(crate) fn get_outputs(&mut self) -> Result<(), FmuError> {
        f64::get(self)?;
        i32::get(self)?;
        bool::get(self)?;
        String::get(self)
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
    // Not short-circuiting: every type is copied.
    pull_typed::<f64>(nodes, i, &from)
        | pull_typed::<i32>(nodes, i, &from)
        | pull_typed::<bool>(nodes, i, &from)
        | pull_typed::<String>(nodes, i, &from)
}

/// [`pull_from`] of the connections of one type.
fn pull_typed<T: Exchanged>(nodes: &mut [Node], i: usize, from: &impl Fn(usize) -> bool) -> bool {
    let mut changed = false;
    for k in 0..T::links(&nodes[i]).len() {
        let link = T::links(&nodes[i])[k];
        if !from(link.source) {
            continue;
        }
        // Borrow the source and this node apart (a String is not Copy).
        let (source, node) = if link.source < i {
            let (left, right) = nodes.split_at_mut(i);
            (&left[link.source], &mut right[0])
        } else if link.source > i {
            let (left, right) = nodes.split_at_mut(link.source);
            (&right[0], &mut left[i])
        } else {
            let node = &mut nodes[i];
            let value = T::outputs(node).values[link.from].clone();
            changed |= T::store(&mut T::inputs(node).values[link.to], &value);
            continue;
        };
        changed |= T::store(
            &mut T::inputs(node).values[link.to],
            &T::outputs(source).values[link.from],
        );
    }
    changed
}

/// One connection of type `T` from output `vrs.0` of node `s` to input `vrs.1` of node `e`:
/// the two slots (added if new) and the link between them.
fn connect<T: Exchanged>(
    nodes: &mut [Node],
    (s, e): (usize, usize),
    vrs: (u32, u32),
    link: impl Fn(usize, usize) -> Link,
) {
    let from = T::outputs_mut(&mut nodes[s]).slot(vrs.0);
    let to = T::inputs(&mut nodes[e]).slot(vrs.1);
    T::links_mut(&mut nodes[e]).push(link(from, to));
}

/// A value type the master exchanges (Real, Integer, Boolean, String): where its buffers and
/// links are on a node and the slave calls that move them, so that each exchange is written
/// once for the four types.
pub(crate) trait Exchanged: Clone + Default + PartialEq + Sized {
    /// The connections of this type that end at `node`.
    fn links(node: &Node) -> &[Link];
    /// The same, to add one.
    fn links_mut(node: &mut Node) -> &mut Vec<Link>;
    /// `node`'s output buffer of this type, to add a slot.
    fn outputs_mut(node: &mut Node) -> &mut Batch<Self>;
    /// `node`'s input buffer of this type.
    fn inputs(node: &mut Node) -> &mut Batch<Self>;
    /// `node`'s output buffer of this type.
    fn outputs(node: &Node) -> &Batch<Self>;
    /// Push the input buffer into the slave (nothing when it is empty).
    fn set(node: &mut Node) -> Result<(), FmuError>;
    /// Read the output buffer from the slave (nothing when it is empty).
    fn get(node: &mut Node) -> Result<(), FmuError>;
    /// Copy `value` into `slot`; true if it changed it.
    fn store(slot: &mut Self, value: &Self) -> bool {
        let changed = slot != value;
        if changed {
            slot.clone_from(value);
        }
        changed
    }
}

/// The four [`Exchanged`] types: value type, links, input and output buffers, slave calls.
macro_rules! exchanged {
    ($($t:ident: $links:ident $in:ident $out:ident $set:ident $get:ident;)*) => {$(
        impl Exchanged for $t {
            fn links(node: &Node) -> &[Link] {
                &node.$links
            }
            fn links_mut(node: &mut Node) -> &mut Vec<Link> {
                &mut node.$links
            }
            fn outputs_mut(node: &mut Node) -> &mut Batch<Self> {
                &mut node.$out
            }
            fn inputs(node: &mut Node) -> &mut Batch<Self> {
                &mut node.$in
            }
            fn outputs(node: &Node) -> &Batch<Self> {
                &node.$out
            }
            fn set(node: &mut Node) -> Result<(), FmuError> {
                let batch = &node.$in;
                if batch.vrs.is_empty() {
                    return Ok(());
                }
                node.slave.$set(&batch.vrs, &batch.values)
            }
            fn get(node: &mut Node) -> Result<(), FmuError> {
                let batch = &mut node.$out;
                if batch.vrs.is_empty() {
                    return Ok(());
                }
                node.slave.$get(&batch.vrs, &mut batch.values)
            }
            exchanged!(@store $t);
        }
    )*};
    // Bitwise, so that a NaN that stays NaN counts as settled.
    (@store f64) => {
        fn store(slot: &mut f64, value: &f64) -> bool {
            let changed = slot.to_bits() != value.to_bits();
            *slot = *value;
            changed
        }
    };
    (@store $t:ident) => {};
}

exchanged! {
    f64: links_real in_real out_real set_real get_real;
    i32: links_int in_int out_int set_integer get_integer;
    bool: links_bool in_bool out_bool set_boolean get_boolean;
    String: links_str in_str out_str set_string get_string;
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
        let vrs = (start.value_reference, end.value_reference);
        match start.data_type {
            DataType::Real => connect::<f64>(nodes, (s, e), vrs, link),
            DataType::Integer => connect::<i32>(nodes, (s, e), vrs, link),
            DataType::Boolean => connect::<bool>(nodes, (s, e), vrs, link),
            DataType::String => connect::<String>(nodes, (s, e), vrs, link),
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
