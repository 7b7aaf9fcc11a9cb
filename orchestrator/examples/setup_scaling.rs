//! Set-up cost against the number of variables: a source component with N outputs wired
//! one to one to a sink with N inputs, described (the two descriptions read from XML),
//! wired (connectors declared and connected) and run for one step through the master with
//! in-process slaves (no FMU binary: only the master's own set-up is measured), for N from
//! 10^4 to 10^5. Linear set-up shows as a ratio near 10 between the largest and the
//! smallest N; the target is 10^5 variables described and wired in under a second:
//! `cargo run --release -p orchestrator --example setup_scaling`

use std::path::Path;
use std::time::Instant;

use anyhow::Result;
use fmi2_schema::ModelDescription;
use orchestrator::fmu::FmuError;
use orchestrator::master::{self, MemoryRecorder, Options};
use orchestrator::slave::{Slave, SlaveState};
use orchestrator::ssp::System;

/// A description with `n` Real variables `v[1]` … `v[n]` of `causality`.
fn description(n: usize, causality: &str) -> String {
    let mut xml = String::with_capacity(n * 120);
    xml.push_str(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wide" guid="{00000000-0000-0000-0000-000000000002}">
<CoSimulation modelIdentifier="wide"/>
<ModelVariables>"#,
    );
    let start = if causality == "input" {
        r#" start="0""#
    } else {
        ""
    };
    for i in 0..n {
        xml.push_str(&format!(
            r#"<ScalarVariable name="v[{}]" valueReference="{i}" causality="{causality}"><Real{start}/></ScalarVariable>"#,
            i + 1
        ));
    }
    xml.push_str("</ModelVariables><ModelStructure>");
    if causality == "output" {
        xml.push_str("<Outputs>");
        for i in 0..n {
            xml.push_str(&format!(r#"<Unknown index="{}" dependencies=""/>"#, i + 1));
        }
        xml.push_str("</Outputs>");
    }
    xml.push_str("</ModelStructure></fmiModelDescription>");
    xml
}

/// A slave that keeps the values it is given and returns zeros.
struct Wide {
    name: String,
}

impl Slave for Wide {
    fn name(&self) -> &str {
        &self.name
    }
    fn setup_experiment(&mut self, _: f64, _: Option<f64>) -> Result<(), FmuError> {
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        Ok(())
    }
    fn set_real(&mut self, _: &[u32], _: &[f64]) -> Result<(), FmuError> {
        Ok(())
    }
    fn get_real(&mut self, _: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        values.fill(0.0);
        Ok(())
    }
    fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), FmuError> {
        Ok(())
    }
    fn get_integer(&mut self, _: &[u32], _: &mut [i32]) -> Result<(), FmuError> {
        Ok(())
    }
    fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Result<(), FmuError> {
        Ok(())
    }
    fn get_boolean(&mut self, _: &[u32], _: &mut [bool]) -> Result<(), FmuError> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64) -> Result<(), FmuError> {
        Ok(())
    }
    fn get_state(&mut self) -> Result<SlaveState, FmuError> {
        Ok(SlaveState::new(()))
    }
    fn set_state(&mut self, _: &SlaveState) -> Result<(), FmuError> {
        Ok(())
    }
    fn free_state(&mut self, _: SlaveState) -> Result<(), FmuError> {
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), FmuError> {
        Ok(())
    }
}

/// CPU seconds this process has used (user + system, from `/proc/self/stat`, in the
/// kernel's 100 Hz ticks): on a shared machine the wall time measures the neighbours too.
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the command name in parentheses; utime and stime are the 14th and 15th.
    let after = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| {
        fields
            .get(i)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    (ticks(11) + ticks(12)) / 100.0
}

/// Seconds to describe, to wire, and to run one step with `n` variables per side.
fn set_up(n: usize, outputs: &str, inputs: &str) -> Result<[f64; 3]> {
    let clock = Instant::now();
    let mut system = System::new("wide");
    let source = ModelDescription::from_xml(outputs)?;
    let sink = ModelDescription::from_xml(inputs)?;
    system.add_described_component("a", Path::new("a.fmu"), source)?;
    system.add_described_component("b", Path::new("b.fmu"), sink)?;
    let described = clock.elapsed().as_secs_f64();
    for i in 1..=n {
        system.connect(&format!("a.v[{i}]"), &format!("b.v[{i}]"))?;
    }
    let wired = clock.elapsed().as_secs_f64();
    let slaves: Vec<Box<dyn Slave>> = ["a", "b"]
        .iter()
        .map(|name| {
            Box::new(Wide {
                name: (*name).into(),
            }) as Box<dyn Slave>
        })
        .collect();
    let options = Options {
        stop: 1e-3,
        step: 1e-3,
        ..Options::default()
    };
    let mut recorder = MemoryRecorder::default();
    master::run_slaves(&system, slaves, &options, &mut recorder, &mut |_, _| {})?;
    let ran = clock.elapsed().as_secs_f64();
    Ok([described, wired - described, ran - wired])
}

fn main() -> Result<()> {
    let sizes: Vec<usize> = match std::env::args().nth(1) {
        Some(n) => vec![n.parse()?],
        None => vec![10_000, 20_000, 50_000, 100_000],
    };
    println!(
        "{:>8} {:>10} {:>10} {:>10} {:>10} {:>14} {:>8}",
        "N", "read (s)", "wire (s)", "run (s)", "total (s)", "per var (us)", "CPU (s)"
    );
    let mut times = Vec::new();
    for &n in &sizes {
        let (outputs, inputs) = (description(n, "output"), description(n, "input"));
        let cpu = cpu_seconds();
        let [read, wire, run] = set_up(n, &outputs, &inputs)?;
        let cpu = cpu_seconds() - cpu;
        let t = read + wire + run;
        println!(
            "{n:>8} {read:>10.3} {wire:>10.3} {run:>10.3} {t:>10.3} {:>14.2} {cpu:>8.2}",
            t / n as f64 * 1e6
        );
        times.push(cpu.max(0.01));
    }
    if sizes.len() > 1 {
        let ratio = times[times.len() - 1] / times[0];
        let span = sizes[sizes.len() - 1] as f64 / sizes[0] as f64;
        println!(
            "CPU time ratio {ratio:.1} for {span:.0}x the variables (linear: about {span:.0}, \
             quadratic: about {:.0}); {} variables in {:.2} CPU s (target < 1 s)",
            span * span,
            sizes[sizes.len() - 1],
            times[times.len() - 1]
        );
    }
    Ok(())
}
