//! Input derivatives: the master hands a unit that can interpolate its inputs
//! (`canInterpolateInputs`) the first time derivative of each connected Real input, so the
//! unit steps on an input that changes linearly over the communication step instead of one
//! held at its start value.
//!
//! Where the derivative comes from:
//! - **explicit schemes** (`jacobi`, `gauss-seidel`): the source's output derivative
//!   (`fmi2GetRealOutputDerivatives`, `maxOutputDerivativeOrder` ≥ 1), read after each step;
//!   the input is extrapolated from the communication point, `u(t) = u_k + u̇_k·(t − t_k)`.
//!   Under Gauss–Seidel, a source that has already stepped gives its value and derivative at
//!   the end of the step, and the input is interpolated back from there, `u(t) = u_{k+1} +
//!   u̇_{k+1}·(t − t_{k+1})`. A link whose source has no output derivatives gets none (the
//!   input is held, as without the option).
//! - **the iterative coupling**: the secant over the step between the input at the start and
//!   the current iterate of its value at the end, `u̇ = (ũ_{k+1} − u_k)/h`: the converged
//!   step interpolates every coupled input linearly between its two end values (the
//!   trapezoidal coupling), without needing output derivatives.
//!
//! Output derivatives are read from FMI 2.0 units only (this master's FMI 3.0 importer does
//! not call `fmi3GetOutputDerivatives`); FMI 3.0 has no input derivatives at all. A unit or
//! link without the capability keeps the zero-order hold, and [`DerivativeUse::notes`] says
//! so, once per unit. With the option off (the default) no derivative call is made: results
//! are bit for bit those of a master without this module.

use crate::fmu::FmuError;
use crate::ssp::System;

use super::plan::Node;
use crate::slave::Derivatives;

/// The derivative buffers of one node (empty: the node gets and gives none).
#[derive(Debug, Default)]
pub(crate) struct Derivs {
    /// Slots into `in_real` of the inputs that get a derivative, and their first derivatives.
    pub(crate) in_slots: Vec<usize>,
    pub(crate) inputs: Derivatives,
    /// Per input: the source node and index into its `outputs`, if the source gives
    /// output derivatives.
    pub(crate) in_source: Vec<Option<(usize, usize)>>,
    /// Saved input values while a node steps on shifted ones.
    pub(crate) scratch: Vec<f64>,
    /// Outputs whose first derivatives are read after each step (their value references in
    /// `out_real` order of first use).
    pub(crate) outputs: Derivatives,
}

impl Derivs {
    /// True when this node takes input derivatives.
    pub(crate) fn interpolates(&self) -> bool {
        !self.inputs.is_empty()
    }
}

/// What the run did with input derivatives, in its [`Summary`](super::Summary).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DerivativeUse {
    /// Connections whose input got a derivative.
    pub interpolated: usize,
    /// Connections whose input was held (a side without the capability).
    pub held: usize,
    /// One line per unit that lacks a capability, naming it and the consequence.
    pub notes: Vec<String>,
}

/// Does `component` declare `canInterpolateInputs`?
fn interpolates(system: &System, component: usize) -> bool {
    system.components[component]
        .description
        .co_simulation
        .as_ref()
        .and_then(|cs| cs.can_interpolate_inputs)
        == Some(true)
}

/// Does `component` give first output derivatives that this master reads (FMI 2.0)?
fn gives_derivatives(system: &System, component: usize) -> bool {
    let d = &system.components[component].description;
    d.fmi_version.starts_with("2.")
        && d.co_simulation
            .as_ref()
            .and_then(|cs| cs.max_output_derivative_order)
            .unwrap_or(0)
            >= 1
}

/// Set up the derivative buffers of every node. `secant`: the algorithm forms derivatives
/// itself (iterative), so only the destination's capability matters.
pub(crate) fn plan(system: &System, nodes: &mut [Node], secant: bool) -> DerivativeUse {
    let mut used = DerivativeUse::default();
    let mut noted = vec![(false, false); nodes.len()];
    for i in 0..nodes.len() {
        let links = nodes[i].links_real.clone();
        for link in links {
            let component = &system.components[i];
            if !interpolates(system, i) {
                used.held += 1;
                if !noted[i].0 {
                    noted[i].0 = true;
                    used.notes.push(format!(
                        "{} ({}) does not declare canInterpolateInputs: its inputs are held \
                         over each step",
                        component.name,
                        component.fmu.display()
                    ));
                }
                continue;
            }
            let source = link.source;
            let from = if secant {
                None
            } else if gives_derivatives(system, source) {
                let vr = nodes[source].out_real.vrs[link.from];
                Some((source, nodes[source].der.outputs.first_of(vr)))
            } else {
                used.held += 1;
                if !noted[source].1 {
                    noted[source].1 = true;
                    let s = &system.components[source];
                    let why = if s.description.fmi_version.starts_with("2.") {
                        "does not declare maxOutputDerivativeOrder >= 1"
                    } else {
                        "is an FMI 3.0 unit, whose output derivatives this master does not read"
                    };
                    used.notes.push(format!(
                        "{} ({}) {why}: the inputs it feeds are held over each step",
                        s.name,
                        s.fmu.display()
                    ));
                }
                continue;
            };
            let vr = nodes[i].in_real.vrs[link.to];
            let der = &mut nodes[i].der;
            if der.in_slots.contains(&link.to) {
                continue;
            }
            der.in_slots.push(link.to);
            der.inputs.first_of(vr);
            der.in_source.push(from);
            der.scratch.push(0.0);
            used.interpolated += 1;
        }
    }
    used
}

/// Read every node's output derivatives now (after initialization), and hand them on.
pub(crate) fn prime(nodes: &mut [Node]) -> Result<(), FmuError> {
    for node in nodes.iter_mut() {
        node.get_output_derivatives()?;
    }
    for i in 0..nodes.len() {
        pull_derivatives(nodes, i, |_| true);
    }
    Ok(())
}

/// Copy the output derivatives of the sources that pass `from` into node `i`'s input
/// derivatives.
pub(crate) fn pull_derivatives(nodes: &mut [Node], i: usize, from: impl Fn(usize) -> bool) {
    for k in 0..nodes[i].der.in_source.len() {
        if let Some((source, j)) = nodes[i].der.in_source[k]
            && from(source)
        {
            let value = nodes[source].der.outputs.values[j];
            nodes[i].der.inputs.values[k] = value;
        }
    }
}
