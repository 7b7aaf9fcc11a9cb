//! The study's entry points: what `cosim study` calls (and a Python API will call the same
//! way): run a study and report it ([`run`]), plan it without running ([`plan`]), run cases
//! of a plan ([`run_cases`]) and collect a plan's records into the report ([`collect`]).
//!
//! A [`Study`] is one configuration per bridge (two with `--bridge both`, the plate first,
//! the FE deck's report going to `<out>/fe/`) and the runner's settings. The caller parses
//! its input, calls one function and prints the [`Outcome`]'s text; nothing here prints.

use std::path::{Path, PathBuf};

use crate::StudyConfig;
use crate::record::{self, Manifest, ManifestPart};
use crate::report::{self, Provenance, ReportError};
use crate::results::StudyResults;
use crate::runner::{self, Progress, RunError, Settings};

/// Why a study could not be run or reported.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// Running, planning or collecting failed.
    #[error(transparent)]
    Run(#[from] RunError),
    /// The report could not be written.
    #[error("writing the report in {}", dir.display())]
    Report {
        /// The folder.
        dir: PathBuf,
        /// Why.
        #[source]
        cause: ReportError,
    },
    /// A folder or list file could not be written.
    #[error("{}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The OS error.
        #[source]
        cause: std::io::Error,
    },
    /// The plan's manifest has no part for a configuration, or no cases at all.
    #[error("the plan in {}: {reason}", dir.display())]
    Plan {
        /// The plan folder.
        dir: PathBuf,
        /// What does not match.
        reason: String,
    },
}

impl ApiError {
    /// The master's error of a failed case, if that is what this is.
    pub fn master_error(&self) -> Option<&orchestrator::master::MasterError> {
        match self {
            ApiError::Run(e) => e.master_error(),
            _ => None,
        }
    }
}

type Result<T, E = ApiError> = std::result::Result<T, E>;

/// A study to run: one configuration per bridge, how to run it, and where it came from.
#[derive(Debug, Clone)]
pub struct Study {
    /// The configurations, plate first with `--bridge both`.
    pub configs: Vec<StudyConfig>,
    /// The runner's settings (`settings.out` is the output or plan folder).
    pub settings: Settings,
    /// Version, date and command line for the report.
    pub about: Provenance,
    /// The arguments a plan's manifest keeps to be parsed again by `--run-case` and
    /// `--collect`.
    pub arguments: Vec<String>,
}

/// What a finished study says: the terminal text and the report's file.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The tables and totals to print.
    pub text: String,
    /// The HTML report.
    pub report: PathBuf,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ApiError + '_ {
    move |cause| ApiError::Io {
        path: path.to_owned(),
        cause,
    }
}

/// Make `dir` and remove what an earlier study wrote there (and nothing else).
fn fresh_folder(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    report::clear_previous(dir).map_err(|cause| ApiError::Report {
        dir: dir.to_owned(),
        cause,
    })
}

/// Run every configuration of `study` and write its report into `settings.out` (the output
/// folder is a plan too: its manifest lets any case run again with [`run_cases`]).
pub fn run(study: &Study, progress: &dyn Progress) -> Result<Outcome> {
    let out = &study.settings.out;
    fresh_folder(out)?;
    let mut runs = Vec::new();
    for config in &study.configs {
        runs.push(runner::run(config, &study.settings, progress)?);
    }
    if study.settings.write_ssp {
        let parts = study
            .configs
            .iter()
            .map(runner::manifest_part)
            .collect::<Result<Vec<_>, _>>()?;
        let manifest = runner::manifest(
            study.about.command_line.clone(),
            study.arguments.clone(),
            parts,
        );
        record::write_manifest(out, &manifest).map_err(RunError::from)?;
    }
    write(runs, out, &study.about)
}

/// Plan `study` into `settings.out` without running a case: the SSDs, the manifest and the
/// lists of case ids (`independent.txt`, then `dependent.txt`) for a job array.
pub fn plan(study: &Study) -> Result<String> {
    let dir = &study.settings.out;
    fresh_folder(dir)?;
    let parts = study
        .configs
        .iter()
        .map(|c| runner::plan(c, &study.settings))
        .collect::<Result<Vec<_>, _>>()?;
    let manifest = runner::manifest(
        study.about.command_line.clone(),
        study.arguments.clone(),
        parts,
    );
    let path = record::write_manifest(dir, &manifest).map_err(RunError::from)?;
    for (file, dependent) in [("independent.txt", false), ("dependent.txt", true)] {
        let ids: String = manifest
            .cases()
            .filter(|c| c.depends_on.is_some() == dependent)
            .map(|c| format!("{}\n", c.id))
            .collect();
        let list = dir.join(file);
        std::fs::write(&list, ids).map_err(io(&list))?;
    }
    let (cases, dependent) = manifest.cases().fold((0, 0), |(n, d), c| {
        (n + 1, d + usize::from(c.depends_on.is_some()))
    });
    Ok(format!(
        "planned {cases} cases ({dependent} of them run after the case they depend on): {}",
        path.display()
    ))
}

/// The configuration of `study` that planned `part` (by its bridge).
fn config_of<'a>(study: &'a Study, part: &ManifestPart) -> Result<&'a StudyConfig> {
    study
        .configs
        .iter()
        .find(|c| c.bridge.kind().name() == part.bridge)
        .ok_or_else(|| ApiError::Plan {
            dir: study.settings.out.clone(),
            reason: format!("its bridge {:?} is not one of its options", part.bridge),
        })
}

/// The plan's manifest in `dir`.
pub fn manifest(dir: &Path) -> Result<Manifest> {
    Ok(record::read_manifest(dir).map_err(RunError::from)?)
}

/// Run the cases `ids` of the plan in `settings.out` (planned as `study`), one after the
/// other on one thread, sharing the plan's opened FMUs; `done(id, ran)` is told after each
/// (`ran` false: recorded already). A cancelled case leaves no record.
pub fn run_cases(
    study: &Study,
    manifest: &Manifest,
    ids: &[String],
    progress: &dyn Progress,
    done: &mut dyn FnMut(&str, bool),
) -> Result<()> {
    let dir = &study.settings.out;
    // Held open while the cases run, so that they share each unit's extracted FMU instead of
    // unpacking and loading it again (the process cache keeps an FMU only while held).
    let mut open = Vec::new();
    if ids.len() > 1 {
        let resources = dir.join(record::SSP_DIR).join(record::RESOURCES);
        for entry in std::fs::read_dir(&resources).map_err(io(&resources))? {
            let path = entry.map_err(io(&resources))?.path();
            if path.extension().is_some_and(|e| e == "fmu") {
                let fmu =
                    orchestrator::fmu::Fmu::open(&path, Default::default()).map_err(|cause| {
                        RunError::OpenUnit {
                            path: path.clone(),
                            cause: Box::new(cause),
                        }
                    })?;
                open.push(fmu);
            }
        }
    }
    let settings = Settings {
        jobs: Some(1),
        ..study.settings.clone()
    };
    for id in ids {
        let (part, entry) = manifest.case(id).ok_or_else(|| RunError::UnknownCase {
            dir: dir.clone(),
            case: id.clone(),
        })?;
        let ran = runner::run_case(config_of(study, part)?, &settings, part, entry, progress)?;
        done(id, ran);
    }
    Ok(())
}

/// Build the tables, CSV files and report in `settings.out` from the records of the plan
/// there, as a local run does.
pub fn collect(study: &Study, manifest: &Manifest) -> Result<Outcome> {
    let dir = &study.settings.out;
    let mut runs = Vec::new();
    for part in &manifest.parts {
        runs.push(runner::collect(
            config_of(study, part)?,
            &study.settings,
            part,
        )?);
    }
    let about = Provenance {
        command_line: format!(
            "{} (planned by: {})",
            study.about.command_line, manifest.command_line
        ),
        ..study.about.clone()
    };
    write(runs, dir, &about)
}

/// Write the report of the first results (with the FE companion of `--bridge both`, whose
/// own report goes to `<out>/fe/`) into `out`, and the text to print.
fn write(runs: Vec<StudyResults>, out: &Path, about: &Provenance) -> Result<Outcome> {
    let mut runs = runs.into_iter();
    let mut results = runs.next().ok_or_else(|| ApiError::Plan {
        dir: out.to_owned(),
        reason: "no cases".into(),
    })?;
    let failed = |dir: &Path| {
        let dir = dir.to_owned();
        move |cause| ApiError::Report { dir, cause }
    };
    let mut text = String::new();
    if let Some(fe) = runs.next() {
        let dir = out.join("fe");
        std::fs::create_dir_all(&dir).map_err(io(&dir))?;
        text.push_str("finite-element deck:\n");
        text.push_str(&report::terminal_table(&fe));
        report::write_report(&fe, &dir, about).map_err(failed(&dir))?;
        results.fe_companion = Some(Box::new(fe));
        text.push_str("plate:\n");
    }
    text.push_str(&report::terminal_table(&results));
    let files = report::write_report(&results, out, about).map_err(failed(out))?;
    // Totals over both bridges with --bridge both.
    let all = std::iter::once(&results).chain(results.fe_companion.as_deref());
    let (cases, simulated, wall) = all.fold((0, 0.0, 0.0), |(n, s, w), r| {
        (
            n + r.cases.len(),
            s + r.simulated_seconds,
            w + r.wall_seconds,
        )
    });
    text.push_str(&format!(
        "\n{cases} co-simulations, {simulated:.1} simulated s in {wall:.2} s wall ({:.2} ms per \
         simulated s)\nreport: {}\n",
        1e3 * wall / f64::max(simulated, 1e-12),
        files.html.display()
    ));
    Ok(Outcome {
        text,
        report: files.html,
    })
}
