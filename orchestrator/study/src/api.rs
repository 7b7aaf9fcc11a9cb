//! The study's entry points, one per step: what `cosim study` calls (and a Python API will
//! call the same way). [`configure`] reads the study file and `--set`, [`run`] runs a study
//! and writes its report, [`plan`] writes its cases without running them, [`run_cases`] runs
//! cases of a plan and [`collect`] reports a plan from its records.
//!
//! A [`Study`] is one configuration per bridge (two with `--bridge both`, the plate first,
//! the FE deck's report going to `<out>/fe/`), the runner's settings and the provenance of
//! the report. A plan's manifest keeps the resolved configurations and the run options, so
//! [`run_cases`] and [`collect`] need only the plan folder. Nothing here prints.

use std::path::{Path, PathBuf};

use crate::bridges::BridgeKind;
use crate::file::FileError;
use crate::record::{self, Manifest};
use crate::report::{self, Provenance, ReportError};
use crate::results::StudyResults;
use crate::runner::{self, Progress, RunError, Settings};
use crate::{StudyConfig, StudyError};

/// Why a study could not be configured, run or reported.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// The study file or a `--set` cannot be read (file:line and key named).
    #[error(transparent)]
    File(#[from] FileError),
    /// A key's value the study cannot run.
    #[error(transparent)]
    Study(#[from] StudyError),
    /// The cases ran but their results cannot be right (not numbers, or a mean impact far
    /// below zero): no report is written.
    #[error("the study's results cannot be right, no report written")]
    Results(#[source] StudyError),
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
    /// The output folder holds files no study wrote, and no earlier study's report: a study
    /// is not written over it.
    #[error(
        "--out {}: the folder holds {entry:?}, which no study wrote, and no earlier study's \
         report or manifest; give an empty or new folder, or an earlier study's output (whose \
         own files a study replaces, leaving yours)",
        dir.display()
    )]
    OutFolder {
        /// The folder.
        dir: PathBuf,
        /// An entry in it no study writes.
        entry: String,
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
}

impl ApiError {
    /// The master's error of a failed case, if that is what this is.
    pub fn master_error(&self) -> Option<&orchestrator::master::MasterError> {
        match self {
            ApiError::Run(e) => e.master_error(),
            _ => None,
        }
    }

    /// Whether the input itself is wrong (a key, a value, a case the plan does not have),
    /// found before anything ran or was written.
    pub fn is_input(&self) -> bool {
        matches!(
            self,
            ApiError::File(_)
                | ApiError::Study(_)
                | ApiError::OutFolder { .. }
                | ApiError::Run(RunError::UnknownCase { .. })
        )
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

/// The configurations of a study: the study file `path` (none: the embedded defaults), then
/// `sets` (`KEY=VALUE`, a later one winning), on each bridge of `bridges` (empty: the file's;
/// the deck data carry over, see [`crate::Bridge::as_kind`]), each checked as a whole.
///
/// # Errors
/// A key unknown or of the wrong type, or a value out of range: named by file, line and key
/// when the file gave it, by key when a `--set` did; a deck or vehicle that is not a real
/// one ([`crate::plausibility::check`], unless `plausibility = false`).
pub fn configure(
    path: Option<&Path>,
    sets: &[String],
    bridges: &[BridgeKind],
) -> Result<Vec<StudyConfig>> {
    configure_noting(path, sets, bridges).map(|(configs, _)| configs)
}

/// [`configure`], and what the user should be told about how the input was read (a speed
/// listed twice runs once).
///
/// # Errors
/// As [`configure`].
pub fn configure_noting(
    path: Option<&Path>,
    sets: &[String],
    bridges: &[BridgeKind],
) -> Result<(Vec<StudyConfig>, Vec<String>)> {
    let loaded = crate::file::load(path, sets)?;
    let kinds = match bridges {
        [] => vec![loaded.config.bridge.kind()],
        some => some.to_vec(),
    };
    kinds
        .into_iter()
        .map(|kind| {
            let config = StudyConfig {
                bridge: loaded.config.bridge.as_kind(kind),
                ..loaded.config.clone()
            };
            match config.validate() {
                Ok(()) => {
                    crate::plausibility::check(&config)?;
                    Ok(config)
                }
                Err(e) => Err(match loaded.locate(&e) {
                    Some(at) => at.into(),
                    None => e.into(),
                }),
            }
        })
        .collect::<Result<Vec<_>>>()
        .map(|configs| (configs, loaded.notes.clone()))
}

/// Estimated wall time (s) of `configs` on `threads` worker threads.
pub fn estimate(configs: &[StudyConfig], threads: usize) -> Result<f64> {
    configs.iter().try_fold(0.0, |sum, c| {
        Ok(sum
            + match c.traffic {
                Some(_) => crate::lifetime::estimate(c, threads)?,
                None => crate::plan::cost(c, threads)?.wall_seconds,
            })
    })
}

/// An entry of `dir` that shows it is no earlier study's output: a name no study writes, in
/// a folder without a study's report or manifest. `None` for a missing or empty folder, or
/// one a study wrote (a failed run's `ssp/` alone included).
fn foreign_entry(dir: &Path) -> Option<String> {
    let names: Vec<String> = std::fs::read_dir(dir)
        .ok()?
        .filter_map(|e| Some(e.ok()?.file_name().to_string_lossy().into_owned()))
        .collect();
    if report::OWNED_FILES.iter().any(|f| dir.join(f).is_file()) {
        return None;
    }
    let owned = |name: &str| {
        report::OWNED_FILES.contains(&name)
            || name == "fe"
            || report::OWNED_FOLDERS
                .iter()
                .any(|(folder, _)| folder.split('/').next() == Some(name))
    };
    names.into_iter().find(|n| !owned(n))
}

/// Run `work` in the output folder `dir`: refused when `dir` is no earlier study's output
/// ([`foreign_entry`]), made and cleared of an earlier study's files first (and nothing
/// else), and, when `work` fails in a folder this run made, removed with what it wrote.
fn in_out_folder<T>(dir: &Path, work: impl FnOnce() -> Result<T>) -> Result<T> {
    if let Some(entry) = foreign_entry(dir) {
        return Err(ApiError::OutFolder {
            dir: dir.to_owned(),
            entry,
        });
    }
    let existed = dir.exists();
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    report::clear_previous(dir).map_err(|cause| ApiError::Report {
        dir: dir.to_owned(),
        cause,
    })?;
    let done = work();
    if done.is_err() && !existed {
        let _ = report::clear_previous(dir);
        let _ = std::fs::remove_dir(dir);
    }
    done
}

/// The manifest of the cases `parts`, run with `settings`, of the study `about` says.
pub(crate) fn manifest_of(
    about: &Provenance,
    settings: &Settings,
    parts: Vec<record::ManifestPart>,
) -> Manifest {
    Manifest {
        format: record::MANIFEST_FORMAT.into(),
        version: env!("CARGO_PKG_VERSION").into(),
        command_line: about.command_line.clone(),
        iterative: settings.iterative,
        input_derivatives: settings.input_derivatives,
        parts,
    }
}

/// Run every configuration of `study` and write its report into `settings.out` (the output
/// folder is a plan too: its manifest lets any case run again with [`run_cases`]).
pub fn run(study: &Study, progress: &dyn Progress) -> Result<Outcome> {
    if study.configs.iter().any(|c| c.traffic.is_some()) {
        return crate::lifetime::run(&study.configs, &study.settings, &study.about, progress);
    }
    let out = &study.settings.out;
    in_out_folder(out, || {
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
            record::write_manifest(out, &manifest_of(&study.about, &study.settings, parts))
                .map_err(RunError::from)?;
        }
        write(runs, out, &study.about)
    })
}

/// Plan `study` into `settings.out` without running a case: the SSDs, the manifest and the
/// lists of case ids (`independent.txt`, then `dependent.txt`) for a job array. Returns
/// what was planned, in words.
pub fn plan(study: &Study) -> Result<String> {
    let dir = &study.settings.out;
    in_out_folder(dir, || plan_into(study, dir))
}

fn plan_into(study: &Study, dir: &Path) -> Result<String> {
    let parts = study
        .configs
        .iter()
        .map(|c| match c.traffic {
            Some(_) => crate::lifetime::plan(c, &study.settings),
            None => runner::plan(c, &study.settings),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let manifest = manifest_of(&study.about, &study.settings, parts);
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

/// The runner's settings of the plan in `dir`: its own FMUs, its run options, one thread.
fn plan_settings(dir: &Path, manifest: &Manifest) -> Settings {
    Settings {
        fmu_dir: dir.join(record::SSP_DIR).join(record::RESOURCES),
        out: dir.to_owned(),
        write_ssp: true,
        ssp_archives: false,
        jobs: Some(1),
        iterative: manifest.iterative,
        input_derivatives: manifest.input_derivatives,
    }
}

/// Run the cases `ids` of the plan in `dir`, one after the other on one thread, sharing
/// the plan's opened FMUs; `done(id, ran)` is told after each (`ran` false: recorded
/// already). Every id is checked before any case runs. A cancelled case leaves no record.
pub fn run_cases(
    dir: &Path,
    ids: &[String],
    progress: &dyn Progress,
    done: &mut dyn FnMut(&str, bool),
) -> Result<()> {
    let manifest = record::read_manifest(dir).map_err(RunError::from)?;
    let mut cases = Vec::new();
    for id in ids {
        cases.push(manifest.case(id).ok_or_else(|| RunError::UnknownCase {
            dir: dir.to_owned(),
            case: id.clone(),
        })?);
    }
    let settings = plan_settings(dir, &manifest);
    // Held open while the cases run, so that they share each unit's extracted FMU instead of
    // unpacking and loading it again (the process cache keeps an FMU only while held).
    let _open = if ids.len() > 1 {
        runner::open_units(&settings.fmu_dir)?
    } else {
        Vec::new()
    };
    for (id, (part, entry)) in ids.iter().zip(cases) {
        let ran = runner::run_case(&part.config, &settings, part, entry, progress)?;
        done(id, ran);
    }
    Ok(())
}

/// Build the tables, CSV files and report in the plan folder `dir` from its records, as a
/// local run does; `command_line` is the collecting command's, for the report.
pub fn collect(dir: &Path, command_line: &str) -> Result<Outcome> {
    let manifest = record::read_manifest(dir).map_err(RunError::from)?;
    let about = Provenance::now(format!(
        "{command_line} (planned by: {})",
        manifest.command_line
    ));
    if manifest.parts.iter().any(|p| p.config.traffic.is_some()) {
        return crate::lifetime::collect(dir, &manifest.parts[0], &about);
    }
    let settings = plan_settings(dir, &manifest);
    let mut runs = Vec::new();
    for part in &manifest.parts {
        runs.push(runner::collect(&part.config, &settings, part)?);
    }
    write(runs, dir, &about)
}

/// Write the report of the first results (with the FE companion of `--bridge both`, whose
/// own report goes to `<out>/fe/`) into `out`, and the text to print.
fn write(runs: Vec<StudyResults>, out: &Path, about: &Provenance) -> Result<Outcome> {
    for r in &runs {
        crate::plausibility::check_results(r).map_err(ApiError::Results)?;
    }
    let mut runs = runs.into_iter();
    let mut results = runs.next().ok_or_else(|| RunError::MissingRecords {
        missing: vec!["(the plan has no configuration)".into()],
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
