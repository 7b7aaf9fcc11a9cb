//! `cosim run`: one simulation of an SSP system to a CSV file.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use orchestrator::fmu::{CheckOptions, LogOptions};
use orchestrator::master::{self, AlgorithmSettings, MasterError, Options, Record, RecordError};
use orchestrator::results::CsvRecorder;
use orchestrator::ssp;

use crate::algorithm::AlgorithmArg;
use crate::output::Output;
use bridge_study::recorder::Stoppable;

use crate::signals::{self, Signals};

/// Arguments of `cosim run`.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  \
    cosim run system.ssp --stop 3.5 --step 0.001 --out results.csv\n  \
    cosim run system/ --stop 1 --step 0.01 --algorithm gauss-seidel --order road,truck,bridge \\\n      \
        --set truck.speed=25 --set road.seed=7 --record truck.F_tire[1] --every 10 --out run.csv\n  \
    cosim run target/fmu/road.fmu --record 'road.z[*]' --out road.csv   # its DefaultExperiment\n\n\
    The stop time must be a whole number of steps from the start. Without --record, every \
    output connector declared in the SSD is recorded, connected or not.\n\n\
    Ranges: --start, --stop, --step finite with --stop > --start and --step > 0; at most \
    1e9 steps (MAX_STEPS); --every >= 1; archive limits as listed above.")]
pub(crate) struct Args {
    /// The system: a .ssp archive, a folder holding SystemStructure.ssd, a .ssd file, or one
    /// bare .fmu (a component named after the file, every output recorded).
    system: PathBuf,
    /// Stop time (s); default: the SSD's (or bare FMU's) DefaultExperiment stopTime.
    #[arg(long)]
    stop: Option<f64>,
    /// Communication step (s); default: the SSD's step annotation (a bare FMU's stepSize).
    #[arg(long)]
    step: Option<f64>,
    /// Start time (s); default: the DefaultExperiment's startTime, else 0.
    #[arg(long)]
    start: Option<f64>,
    #[command(flatten)]
    algorithm: AlgorithmArg,
    /// Gauss-Seidel order, every component once (comma-separated); default: graph order.
    #[arg(long, value_delimiter = ',')]
    order: Option<Vec<String>>,
    /// Step the units of a Jacobi step on parallel threads.
    #[arg(long)]
    parallel: bool,
    /// Set a parameter or input start value: component.variable=value (repeatable).
    #[arg(long = "set", value_name = "COMP.VAR=VALUE")]
    set: Vec<String>,
    /// Record these variables (component.variable; repeatable or comma-separated); `*` and
    /// `?` match any run of characters and one character (`bridge.*`, `truck.F_tire[*]`).
    #[arg(long, value_delimiter = ',', value_name = "COMP.VAR")]
    record: Vec<String>,
    /// Record every N communication steps, N >= 1 (the first and last rows are always
    /// written).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    every: u64,
    /// Results CSV file, in an existing folder and not one of the inputs. Written beside it
    /// under a temporary name and renamed at the end, so an old file stays until then.
    #[arg(long)]
    out: PathBuf,
    /// Warn about FMI rule violations in modelDescription.xml instead of refusing the FMU.
    #[arg(long)]
    lenient: bool,
    /// Run components whose FMU lies outside the SSP (absolute path, ../, file: URI).
    #[arg(long)]
    allow_external_fmus: bool,
    /// Switch on the FMUs' debug logging and print all their messages.
    #[arg(long)]
    debug_log: bool,
    /// Never show a progress bar.
    #[arg(long)]
    no_progress: bool,
    /// Initialize as fmpy.ssp.simulate_ssp does, for cross-tool comparisons: no propagation
    /// during initialization and 0 in every connected input for the first step. (fmpy also
    /// labels each row with the time at the start of the step whose result it holds, and
    /// applies only its parameter_set argument, not the SSD's bindings.)
    #[arg(long)]
    fmpy_initialization: bool,
    #[command(flatten)]
    limits: orchestrator::fmu::Limits,
}

pub(crate) fn main(args: Args) -> Result<ExitCode> {
    let check = CheckOptions {
        lenient: args.lenient,
        limits: args.limits,
        allow_external_fmus: args.allow_external_fmus,
    };
    let bare_fmu = args.system.extension().is_some_and(|e| e == "fmu");
    let mut system = if bare_fmu {
        ssp::read_fmu(&args.system, &check)
            .with_context(|| format!("reading the FMU {}", args.system.display()))?
    } else {
        ssp::read_with(&args.system, &check)
            .with_context(|| format!("reading the system {}", args.system.display()))?
    };
    // Where the defaults come from, for the messages when one is missing.
    let defaults = if bare_fmu {
        format!(
            "{}'s modelDescription.xml has no DefaultExperiment",
            args.system.display()
        )
    } else {
        "the SSD has no DefaultExperiment".to_owned()
    };
    for assignment in &args.set {
        let Some((path, value)) = assignment.split_once('=') else {
            bail!("--set {assignment:?}: expected component.variable=value");
        };
        system
            .set(path.trim(), value, "--set")
            .with_context(|| format!("--set {assignment}"))?;
    }
    let stop = args
        .stop
        .or(system.experiment.stop)
        .with_context(|| format!("no stop time: give --stop ({defaults} stopTime)"))?;
    let step = args.step.or(system.experiment.step).with_context(|| {
        if bare_fmu {
            format!("no communication step: give --step ({defaults} stepSize)")
        } else {
            "no communication step: give --step".to_owned()
        }
    })?;
    let mut record = Vec::new();
    for name in &args.record {
        record.extend(system.expand(name.trim(), "--record")?);
    }
    let start = args.start.or(system.experiment.start).unwrap_or(0.0);
    let options = Options {
        start,
        stop,
        step,
        algorithm: args.algorithm.algorithm,
        settings: AlgorithmSettings {
            order: args.order,
            parallel: args.parallel,
            iterative: args.algorithm.iterative,
        },
        input_derivatives: args.algorithm.input_derivatives,
        record: if record.is_empty() {
            Record::DeclaredOutputs
        } else {
            Record::Variables(record)
        },
        every: args.every,
        check,
        log: LogOptions {
            debug: args.debug_log,
        },
        fmpy_initialization: args.fmpy_initialization,
        ..Options::default()
    };
    let steps = master::step_count(start, stop, step)?;
    // Everything is validated; only now is a results file opened, beside --out.
    let mut inputs: Vec<&std::path::Path> = vec![&args.system];
    // A folder system's own description is an input too, never a results file.
    let folder_ssd = args.system.join("SystemStructure.ssd");
    if args.system.is_dir() {
        inputs.push(&folder_ssd);
    }
    inputs.extend(system.components.iter().map(|c| c.fmu.as_path()));
    let output = Output::prepare(&args.out, &inputs)?;
    let signals = Signals::install()?;
    let mut csv = CsvRecorder::create(output.temporary_path())
        .with_context(|| format!("creating {}", output.temporary_path().display()))?;
    let stop = || {
        signals
            .caught()
            .map(|s| format!("interrupted by {}", signals::name(s)))
    };
    let mut recorder = Stoppable::new(&mut csv, &stop);
    let bar =
        (!args.no_progress && std::io::stderr().is_terminal() && steps >= 10_000).then(|| {
            let bar = indicatif::ProgressBar::new(steps);
            bar.set_style(
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps, ETA {eta}")
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            bar
        });
    let result = master::run(&system, &options, &mut recorder, &mut |done, _| {
        if let Some(bar) = &bar {
            bar.set_position(done);
        }
    });
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let running = format!("running {}", args.system.display());
    let out = args.out.display();
    // Rows in the file: none means nothing is committed and --out is left as it was.
    let wrote_rows = recorder.last_time.is_some();
    // Stopped by a signal between two rows: mark them, keep them under the final name.
    if let Some(signal) = recorder.stopped.as_ref().and(signals.caught()) {
        let signal_name = signals::name(signal);
        if !wrote_rows {
            eprintln!(
                "{running}: interrupted by {signal_name} before the first row; nothing was \
                 written ({out} left as it was)"
            );
            return Ok(ExitCode::from(signals::exit_code(signal)));
        }
        recorder.mark_stopped()?;
        drop(csv);
        commit(output, &args.out)?;
        eprintln!(
            "{running}: interrupted by {signal_name}; the rows so far are in {out}, marked \
             incomplete"
        );
        return Ok(ExitCode::from(signals::exit_code(signal)));
    }
    // Rows in the file (a failed write cut it back to its last whole row).
    let rows = csv.rows();
    drop(csv);
    // A run that failed after it wrote rows has marked them: they keep the final name. One
    // that wrote none leaves --out untouched (the temporary file goes with `output`).
    let summary = match result {
        Ok(summary) => {
            commit(output, &args.out)?;
            summary
        }
        Err(error @ MasterError::Failed { .. }) if rows > 0 => {
            commit(output, &args.out)?;
            let partial = format!("{running} (partial results in {out})");
            return Err(anyhow::Error::new(error).context(partial));
        }
        // The disk filled up (or the file size limit was reached): the file was cut back to
        // its last whole row and marked.
        Err(error @ MasterError::Record(RecordError::Write { .. })) if rows > 0 => {
            commit(output, &args.out)?;
            let partial = format!(
                "{running}: writing the results failed; the {rows} whole rows written before \
                 are in {out}, marked incomplete"
            );
            return Err(anyhow::Error::new(error).context(crate::FailedRun(partial)));
        }
        Err(error) => {
            let untouched = format!("{running} (no row was written; {out} left as it was)");
            return Err(anyhow::Error::new(error).context(untouched));
        }
    };
    if let Some(stopped) = summary.stopped {
        let name = &system.components[stopped.component].name;
        let end = match stopped.last_successful_time {
            Some(at) => format!(
                "the last row is at its last successful time t = {at} (every output read \
                 after the request)"
            ),
            None => "there".into(),
        };
        eprintln!(
            "{name} asked to stop the simulation (fmi2Terminated, terminateSimulation) in the \
             step from t = {}; the run ended cleanly, {end}",
            stopped.time
        );
    }
    eprintln!(
        "{} steps, {} rows written to {} ({:.3} s stepping, {:.2} µs per step)",
        summary.steps,
        summary.rows,
        args.out.display(),
        summary.stepping_seconds,
        summary.stepping_seconds * 1e6 / summary.steps.max(1) as f64
    );
    if let Some(line) = crate::algorithm::iteration_line(&summary) {
        eprintln!("{}: {line}", options.algorithm.name);
    }
    for line in crate::algorithm::derivative_lines(&summary) {
        eprintln!("input derivatives: {line}");
    }
    Ok(ExitCode::SUCCESS)
}

/// Rename the results into place, telling when this run's results replaced another's.
fn commit(output: Output, out: &std::path::Path) -> Result<()> {
    if output.commit()? {
        eprintln!(
            "note: another run wrote {} while this one ran; this run finished last, so its \
             results replace those",
            out.display()
        );
    }
    Ok(())
}
