//! Gauss–Seidel coupling: slaves step one after another, each on the newest outputs.
//!
//! Order: a user-given order (every component once), or the connection graph's topological
//! order, ties going to document order. A feedback loop has no topological order; it is
//! broken at the unit that comes first in the document among those left: that unit steps
//! first, on the previous communication point's outputs of the loop's other units (for that
//! edge, Jacobi), and every unit after it sees values of the current step.

use crate::ssp::System;

use super::MasterError;
use super::algorithm::{Algorithm, AlgorithmEntry, AlgorithmSettings, Coupling, StepError};
use super::error::OrderProblem;

/// The registry entry.
pub(crate) const ENTRY: AlgorithmEntry = AlgorithmEntry {
    name: "gauss-seidel",
    help: "slaves step in order (--order, else the connection graph), each on the newest outputs",
    build,
    secant_inputs: false,
};

struct GaussSeidel {
    order: Vec<usize>,
    /// Which slaves stepped already in this step (input derivatives only).
    stepped: Vec<bool>,
}

fn build(system: &System, options: &AlgorithmSettings) -> Result<Box<dyn Algorithm>, MasterError> {
    Ok(Box::new(GaussSeidel {
        order: order(system, options.order.as_deref())?,
        stepped: vec![false; system.components.len()],
    }))
}

impl Algorithm for GaussSeidel {
    /// One communication step from `time` over `step`, slaves in `order`.
    fn step(&mut self, coupling: &mut Coupling<'_>, time: f64, step: f64) -> Result<(), StepError> {
        self.stepped.fill(false);
        for &i in &self.order {
            coupling.exchange(i);
            if coupling.interpolates(i) {
                // Inputs from slaves that stepped already are end-of-step values.
                let stepped = &self.stepped;
                coupling.step_slave_ending(i, time, step, |source| stepped[source])?;
            } else {
                coupling.step_slave(i, time, step)?;
            }
            self.stepped[i] = true;
        }
        Ok(())
    }
}

/// The stepping order as component indices.
pub(super) fn order(system: &System, given: Option<&[String]>) -> Result<Vec<usize>, MasterError> {
    let n = system.components.len();
    if let Some(names) = given {
        let mut order = Vec::with_capacity(n);
        for name in names {
            let index = system
                .component(name)
                .ok_or_else(|| MasterError::BadOrder {
                    problem: OrderProblem::Unknown(name.clone()),
                })?;
            if order.contains(&index) {
                return Err(MasterError::BadOrder {
                    problem: OrderProblem::Twice(name.clone()),
                });
            }
            order.push(index);
        }
        if let Some(missing) = (0..n).find(|i| !order.contains(i)) {
            return Err(MasterError::BadOrder {
                problem: OrderProblem::Missing(system.components[missing].name.clone()),
            });
        }
        return Ok(order);
    }
    // Kahn's algorithm over unit-to-unit edges (self-loops do not constrain the order).
    let mut indegree = vec![0usize; n];
    let mut edges: Vec<(usize, usize)> = system
        .connections
        .iter()
        .map(|c| (c.start.component, c.end.component))
        .filter(|(s, e)| s != e)
        .collect();
    edges.sort_unstable();
    edges.dedup();
    for &(_, e) in &edges {
        indegree[e] += 1;
    }
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = (0..n)
            .find(|&i| !done[i] && indegree[i] == 0)
            // A loop: break it at the first unit in document order.
            .or_else(|| (0..n).find(|&i| !done[i]))
            .unwrap_or(0);
        done[next] = true;
        order.push(next);
        for &(s, e) in &edges {
            if s == next && !done[e] {
                indegree[e] = indegree[e].saturating_sub(1);
            }
        }
    }
    Ok(order)
}
