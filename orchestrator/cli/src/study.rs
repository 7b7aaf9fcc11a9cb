//! `cosim study`: the dissertation's chapter VII study as FMI co-simulations, with a report.
//!
//! This module only parses: the study file (`--config`), `--set KEY=VALUE` and a handful of
//! shortcuts (turned into `--set`s after the user's own) go to [`bridge_study::api::configure`],
//! then one function of [`bridge_study::api`] runs, plans, runs cases of a plan or collects
//! it, and the outcome is printed. Precedence: embedded defaults < study file < `--set` <
//! shortcuts.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use bridge_study::api::{self, Study};
use bridge_study::report::Provenance;
use bridge_study::runner::{Progress, Settings};
use bridge_study::units::{parse_length, parse_speed};
use bridge_study::{BridgeKind, Coupling};

use crate::InvalidInput;
use crate::signals::{self, Signals};

/// Longest estimated wall time a study runs without `--force` (s).
const COST_LIMIT_SECONDS: f64 = 3600.0;

/// Arguments of `cosim study`.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  \
    cosim study                                   # chapter VII with the embedded defaults\n  \
    cosim study --speeds 40,65,90 --realizations 10 --out study-out\n  \
    cosim study --vehicle class9 --speeds 60 --realizations 1\n  \
    cosim study --bridge both --speeds 40,65,90 --realizations 2   # plate and FE side by side\n  \
    cosim study --set bridge.span=100ft --set bridge.width=40ft --set lateral_offset=1.2m\n  \
    cosim study --set 'speeds=[60, 70]' --set road.iso_class=C --set bridge.zeta=0\n  \
    cosim study --write-config my.toml           # every key, with its meaning, unit and range\n  \
    cosim study --config examples/study_beam_half_car.toml --speeds 40,60\n\n\
    Study file: --config FILE reads a TOML study file (docs/study.md lists every key); \
    --set KEY=VALUE sets any key of it (TOML value syntax; a bare word is a string). \
    Precedence: embedded defaults < study file < --set < the shortcuts below (--speeds, \
    --realizations, --couplings, --approach, --bridge, --vehicle, --algorithm, \
    --no-side-studies).\n\
    Units: speeds take a unit (60km/h, 40mph, 27.8m/s), a bare number is mph; lengths take a \
    unit (112.5ft, 34.29m, 6.96in, 580mm, 58cm), a bare number is metres; every other value \
    is SI (N·m, kg/m³, N·s/m, s). The report's tables, plots and CSV headers are in --units \
    (si: mm, kN, kN·m, km/h; us: in, kip, kip·ft, mph), its text too.\n\
    Before anything runs, the deck and the vehicles are set against real bridges and \
    vehicles (fundamental frequency against span, static deflection over span, mass, the \
    vehicle's frequencies and axle loads): an implausible one is refused with the likely \
    unit slip unless --force (or plausibility = false in the study file).\n\
    Every key is checked before anything runs or is written (exit 2 on a bad one, a study \
    file's value named by file:line and key); a study estimated to take over an hour is \
    refused unless --force. Re-running into the same --out first removes what an earlier \
    study wrote there (report, CSV, SVG, ssp/, histories/, fe/) and nothing else; an --out \
    holding other files and no earlier study's report is refused, and a study that fails in a \
    folder it made leaves none.\n\n\
    Needs the packaged FMUs: run `cargo fmu` first (or use the README's main command).")]
pub(crate) struct Args {
    /// Study file (TOML) of your own bridge, vehicle and road.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Set a key of the study file: KEY=VALUE, the value in TOML syntax (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Write the defaults as a study file (every key with its meaning, unit and range) and exit.
    #[arg(long, value_name = "FILE")]
    write_config: Option<PathBuf>,
    /// Output folder (report.html, CSV files, SVG plots, one SSD per case).
    #[arg(long, default_value = "study-out")]
    out: PathBuf,
    /// Folder holding the units (road, truck_hs20, vehicle, bridge_plate, bridge_fe,
    /// bridge_beam, moving_loads .fmu).
    #[arg(long, default_value = "target/fmu")]
    fmu_dir: PathBuf,
    /// Speeds, comma-separated, each with a unit (60km/h, 40mph, 27.8m/s) or a bare number
    /// in mph: `speeds`.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = parse_speed)]
    speeds: Option<Vec<f64>>,
    /// Road realizations per speed: `road.realizations`.
    #[arg(long)]
    realizations: Option<u32>,
    /// Couplings (comma-separated: two-way, one-way, peak-load): `couplings`.
    #[arg(long, value_delimiter = ',')]
    couplings: Option<Vec<String>>,
    /// Road before the deck (a length): `road.approach`.
    #[arg(long, value_parser = parse_length, allow_hyphen_values = true)]
    approach: Option<f64>,
    /// ISO 8608 road class, A (very good) to H: `road.iso_class`.
    #[arg(long, value_name = "A-H", value_parser = parse_iso_class)]
    iso_class: Option<char>,
    /// Unit system of the report's text, tables, plots and CSV headers: si (mm, kN, kN·m,
    /// km/h) or us (in, kip, kip·ft, mph): `units`.
    #[arg(long, value_enum)]
    units: Option<UnitsArg>,
    /// Bridge unit: plate, fe, beam, or both (plate and FE side by side); the deck data carry
    /// over from the study file's bridge.
    #[arg(long, value_enum)]
    bridge: Option<BridgeArg>,
    /// Vehicle: hs20, a preset (sprung_mass, quarter_car, half_car, hs20_rigid, class9) or a
    /// parameter file of the vehicle unit (.ssv): replaces `[vehicle]`.
    #[arg(long)]
    vehicle: Option<String>,
    /// Coupling algorithm of the master: `algorithm`.
    #[arg(long)]
    algorithm: Option<String>,
    #[command(flatten)]
    iterative: orchestrator::master::IterativeOptions,
    /// Pass first-order input derivatives to units that declare canInterpolateInputs.
    #[arg(long)]
    input_derivatives: bool,
    /// Skip the side studies: `side_studies = false`.
    #[arg(long)]
    no_side_studies: bool,
    /// Do not write an SSD per case (nor its FMUs into ssp/resources/).
    #[arg(long)]
    no_ssp: bool,
    /// Also write a self-contained .ssp archive per case (each embeds its own copies of the
    /// FMUs: about 1 MB a case) beside its SSD, for tools that read only archives.
    #[arg(long, conflicts_with = "no_ssp")]
    ssp_archives: bool,
    /// Plan only: write every case (one SSD each in DIR/ssp/, sharing the FMUs of
    /// DIR/ssp/resources/) and DIR/manifest.json, run nothing. Run the cases with
    /// --run-case (or the Dask driver, or a job array), then --collect.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["out", "no_ssp", "run_case", "collect"])]
    plan: Option<PathBuf>,
    /// Run cases of the plan in DIR, one after the other, each writing its record
    /// DIR/records/ID.json (a case recorded already is not run again; a peak-load case needs
    /// its one-way case's record first). The study options are the plan's, from its
    /// manifest. Several IDs in one process share the opened FMUs.
    #[arg(long, num_args = 2.., value_names = ["DIR", "ID"], conflicts_with = "collect")]
    run_case: Option<Vec<String>>,
    /// Build the tables, CSV files and report in DIR from the records of the plan there,
    /// as a local run does. The study options are the plan's, from its manifest.
    #[arg(long, value_name = "DIR")]
    collect: Option<PathBuf>,
    /// Worker threads, 1 to 1024 (default: all cores).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..=1024))]
    jobs: Option<u16>,
    /// A traffic study: the study file's `[traffic]`, else its defaults (two lanes of
    /// Auxerre trucks, 20 days, docs/traffic.md).
    #[arg(long)]
    traffic: bool,
    /// Run a study even when its estimated wall time exceeds the limit (one hour), or when
    /// its deck or a vehicle fails the plausibility checks (`plausibility = false`).
    #[arg(long)]
    force: bool,
    /// Never show a progress bar.
    #[arg(long)]
    no_progress: bool,
}

/// `--units`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum UnitsArg {
    /// mm, kN, kN·m, km/h (CSV files: m, N, N·m).
    Si,
    /// in, kip, kip·ft, mph.
    Us,
}

/// `--iso-class`: one letter A to H, either case.
fn parse_iso_class(text: &str) -> Result<char, String> {
    match text.trim().to_ascii_uppercase().as_str() {
        c @ ("A" | "B" | "C" | "D" | "E" | "F" | "G" | "H") => Ok(c.chars().next().unwrap_or('A')),
        _ => Err(format!(
            "{text:?} is not an ISO 8608 road class: give one letter, A (very good) to H (very \
             poor)"
        )),
    }
}

/// `--bridge`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum BridgeArg {
    /// The orthotropic Levy plate (`bridge_plate`).
    Plate,
    /// The finite-element deck (`bridge_fe`).
    Fe,
    /// Both, side by side.
    Both,
    /// The Euler–Bernoulli beam (`bridge_beam`).
    Beam,
}

impl Args {
    /// The shortcuts as `--set`s, after the user's own: the one precedence rule.
    fn sets(&self) -> Result<Vec<String>> {
        let mut sets = self.set.clone();
        let list = |v: &[String]| v.join(", ");
        if let Some(s) = &self.speeds {
            let speeds: Vec<String> = s.iter().map(f64::to_string).collect();
            sets.push(format!("speeds=[{}]", list(&speeds)));
        }
        if let Some(n) = self.realizations {
            sets.push(format!("road.realizations={n}"));
        }
        if let Some(names) = &self.couplings {
            let couplings = names
                .iter()
                .map(|s| Ok(format!("{:?}", s.parse::<Coupling>()?.name())))
                .collect::<Result<Vec<_>, bridge_study::StudyError>>()
                .context("--couplings")
                .context(InvalidInput)?;
            sets.push(format!("couplings=[{}]", list(&couplings)));
        }
        if let Some(a) = self.approach {
            sets.push(format!("road.approach={a:?}"));
        }
        if let Some(c) = self.iso_class {
            sets.push(format!("road.iso_class=\"{c}\""));
        }
        if let Some(u) = self.units {
            let name = match u {
                UnitsArg::Si => "si",
                UnitsArg::Us => "us",
            };
            sets.push(format!("units=\"{name}\""));
        }
        if self.force {
            sets.push("plausibility=false".into());
        }
        if let Some(name) = &self.algorithm {
            sets.push(format!("algorithm={name:?}"));
        }
        if self.no_side_studies {
            sets.push("side_studies=false".into());
        }
        if let Some(name) = &self.vehicle {
            let name = match name.ends_with(".ssv") {
                true => std::path::absolute(name).map_or(name.clone(), |p| p.display().to_string()),
                false => name.clone(),
            };
            sets.push(format!("vehicle={name:?}"));
        }
        Ok(sets)
    }

    /// Worker threads the study will use.
    fn threads(&self) -> usize {
        self.jobs.map(usize::from).unwrap_or_else(|| {
            std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
        })
    }

    /// The study of these arguments writing into `out`, checked as a whole (keys, ranges,
    /// cost) before anything runs.
    fn study(&self, out: PathBuf) -> Result<Study> {
        let bridges = match self.bridge {
            None => vec![],
            Some(BridgeArg::Plate) => vec![BridgeKind::Plate],
            Some(BridgeArg::Fe) => vec![BridgeKind::Fe],
            Some(BridgeArg::Both) => vec![BridgeKind::Plate, BridgeKind::Fe],
            Some(BridgeArg::Beam) => vec![BridgeKind::Beam],
        };
        let (mut configs, notes) =
            api::configure_noting(self.config.as_deref(), &self.sets()?, &bridges)?;
        for note in notes {
            eprintln!("cosim study: {note}");
        }
        if self.traffic {
            for c in configs.iter_mut().filter(|c| c.traffic.is_none()) {
                c.traffic = Some(Default::default());
            }
        }
        let cost = api::estimate(&configs, self.threads())?;
        if cost > COST_LIMIT_SECONDS && !self.force {
            return Err(anyhow::anyhow!(
                "this study is estimated to take {:.1} h of wall time on {} thread(s), over the \
                 {:.0} h limit: choose fewer speeds or realizations, a larger step, or pass \
                 --force",
                cost / 3600.0,
                self.threads(),
                COST_LIMIT_SECONDS / 3600.0
            )
            .context(InvalidInput));
        }
        Ok(Study {
            configs,
            settings: Settings {
                fmu_dir: self.fmu_dir.clone(),
                out,
                write_ssp: !self.no_ssp,
                ssp_archives: self.ssp_archives,
                jobs: self.jobs.map(usize::from),
                iterative: self.iterative,
                input_derivatives: self.input_derivatives,
            },
            about: Provenance::now(command_line()),
        })
    }
}

pub(crate) fn main(args: Args) -> Result<ExitCode> {
    if let Some(path) = &args.write_config {
        return write_config(path);
    }
    if let Some(dir) = &args.collect {
        out!("{}", api::collect(dir, &command_line())?.text);
        return Ok(ExitCode::SUCCESS);
    }
    if let Some([dir, ids @ ..]) = args.run_case.as_deref() {
        return run_cases(Path::new(dir), ids);
    }
    if let Some(dir) = &args.plan {
        outln!("{}", api::plan(&args.study(dir.clone())?)?);
        return Ok(ExitCode::SUCCESS);
    }
    let study = args.study(args.out.clone())?;
    // From here on SIGINT, SIGTERM and SIGHUP stop the running cases between two rows.
    let signals = Signals::install()?;
    let existed = args.out.exists();
    let outcome = api::run(&study, &Bar::new(!args.no_progress, &signals));
    if let Some(signal) = signals.caught() {
        // Nothing of an interrupted study stays to be taken for a finished one.
        let removed = bridge_study::report::clear_previous(&args.out);
        if !existed {
            let _ = std::fs::remove_dir(&args.out);
        }
        removed.with_context(|| {
            format!(
                "removing the interrupted study's files in {}",
                args.out.display()
            )
        })?;
        eprintln!(
            "cosim study: interrupted by {}; the running cases were stopped and no report was \
             written (nothing of this study is left in {})",
            signals::name(signal),
            args.out.display()
        );
        return Ok(ExitCode::from(signals::exit_code(signal)));
    }
    out!("{}", outcome?.text);
    Ok(ExitCode::SUCCESS)
}

/// `--run-case DIR ID…`: a case stopped by a signal leaves no record (a worker's scheduler
/// may kill it) and runs again next time.
fn run_cases(dir: &Path, ids: &[String]) -> Result<ExitCode> {
    let signals = Signals::install()?;
    let cancel = Bar::new(false, &signals);
    let mut report = |id: &str, ran: bool| {
        if ran {
            let record = bridge_study::record::record_path(dir, id);
            outln!("{id}: recorded in {}", record.display());
        } else {
            outln!("{id}: recorded already, not run again");
        }
    };
    let ran = api::run_cases(dir, ids, &cancel, &mut report);
    if let Some(signal) = signals.caught() {
        eprintln!(
            "cosim study: a case was interrupted by {}; no record written for it",
            signals::name(signal)
        );
        return Ok(ExitCode::from(signals::exit_code(signal)));
    }
    ran?;
    Ok(ExitCode::SUCCESS)
}

/// `--write-config FILE`: the defaults as a study file; an existing file is not replaced.
fn write_config(path: &Path) -> Result<ExitCode> {
    use std::io::Write;
    let mut file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
        .with_context(|| {
            format!(
                "writing the study file {} (an existing file is not replaced)",
                path.display()
            )
        })?;
    file.write_all(bridge_study::file::write_defaults().as_bytes())
        .with_context(|| format!("writing {}", path.display()))?;
    outln!(
        "wrote {}: the embedded defaults with every key; run it with `cosim study --config {}`",
        path.display(),
        path.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// The command line as typed, each argument quoted when the shell would need it.
fn command_line() -> String {
    let quote = |a: String| {
        if !a.is_empty()
            && a.chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_./=,:+@%".contains(c))
        {
            a
        } else {
            format!("'{}'", a.replace('\'', r"'\''"))
        }
    };
    let mut args = std::env::args();
    let program = args.next().map(|p| {
        Path::new(&p)
            .file_name()
            .map_or(p.clone(), |f| f.to_string_lossy().into_owned())
    });
    program
        .into_iter()
        .chain(args.map(quote))
        .collect::<Vec<_>>()
        .join(" ")
}

/// A progress bar on a terminal (cleared when dropped), nothing otherwise; it also tells
/// the runner when a stop signal arrived.
struct Bar<'a>(Option<indicatif::ProgressBar>, &'a Signals);

impl<'a> Bar<'a> {
    fn new(wanted: bool, signals: &'a Signals) -> Self {
        Self(
            (wanted && std::io::IsTerminal::is_terminal(&std::io::stderr())).then(|| {
                let bar = indicatif::ProgressBar::new(0);
                bar.set_style(
                    indicatif::ProgressStyle::with_template(
                        "{bar:40} {pos}/{len} co-simulations, ETA {eta}",
                    )
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
                );
                bar
            }),
            signals,
        )
    }
}

impl Drop for Bar<'_> {
    fn drop(&mut self) {
        if let Some(bar) = &self.0 {
            bar.finish_and_clear();
        }
    }
}

impl Progress for Bar<'_> {
    fn cancelled(&self) -> bool {
        self.1.caught().is_some()
    }

    fn start(&self, total: u64) {
        if let Some(bar) = &self.0 {
            bar.set_length(total);
        }
    }
    fn advance(&self) {
        if let Some(bar) = &self.0 {
            bar.inc(1);
        }
    }
}
