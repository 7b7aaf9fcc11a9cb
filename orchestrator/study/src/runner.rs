//! Runs a study on the general master: builds each case's SSP system from its plan, runs the
//! cases in parallel (each with its own FMU instances) and gathers the results.
//!
//! [`run`] reads as the study does: plan the first cases → run them → derive the peak loads
//! from the one-way runs → run the peak-load cases → assemble the results. The truck cases
//! (two-way, one-way), the crawl and the constant-load side studies run together; the
//! peak-load cases need each one-way run's peak tire forces and run after.
//!
//! The same steps also run apart, on other machines ([`crate::record`] has the files):
//! [`plan`] writes every first-round case's SSD (the FMUs once, in `ssp/resources/`) and
//! returns the manifest's cases, the peak-load ones depending on their one-way case;
//! [`run_case`] runs one case from its SSD into its record (a dependent case first builds
//! its SSD from its dependency's record); [`collect`] reads the records back into exactly
//! the results [`run`] assembles, through the same assembly.
//!
//! On the FE deck (`bridge_fe`) the deck is built once per study: the study keeps each FMU
//! loaded while it runs, and the unit's instances with equal parameters share one deck in the
//! process (`bridge_fe::cache`), so only the first case pays the 0.1–0.3 s of meshing,
//! factoring and subspace iteration; the results are bit for bit those of a deck built per
//! case. The FE study then takes about the plate study's wall time (2026-12-21, two loaded
//! cores, `--realizations 1`: FE/plate 0.8–0.9, before 5.3–5.4).

use std::path::{Path, PathBuf};

use orchestrator::master::{
    self, AlgorithmEntry, AlgorithmSettings, IterativeOptions, MasterError, Options, Record,
};
use orchestrator::ssp::{self, ParameterStyle, SspError, System};
use rayon::prelude::*;

use crate::analysis::CaseMetrics;
use crate::plan::{CasePlan, Value, moving_load_case, peak_load_case, truck_case, truck_couplings};
use crate::record::{
    CaseEntry, CaseRecord, Dependency, ManifestPart, RECORD_FORMAT, RESOURCES, SSP_DIR,
};
use crate::recorder::{Stoppable, StudyRecorder};
use crate::results::{CaseOutcome, RunInfo, SideStudy, StudyResults, TireDampingStudy, Trace};
use crate::static_reference::{StaticReference, WheelLoads};
use crate::{Coupling, StudyConfig, StudyError};

/// Why a study run failed; each names the file or case (causes boxed: the enum stays
/// small on the success path).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A unit the study needs is not packaged.
    #[error("{} is missing: run `cargo fmu` first to package the units", path.display())]
    MissingUnit {
        /// The `.fmu` looked for.
        path: PathBuf,
    },
    /// A unit the study needs does not open (archive, description or binary).
    #[error("opening {}", path.display())]
    OpenUnit {
        /// The `.fmu`.
        path: PathBuf,
        /// Why.
        #[source]
        cause: Box<orchestrator::fmu::FmuError>,
    },
    /// The output folder could not be made.
    #[error("creating {}", path.display())]
    Folder {
        /// The folder.
        path: PathBuf,
        /// The OS error.
        #[source]
        cause: std::io::Error,
    },
    /// The configuration does not make a deck or truck.
    #[error(transparent)]
    Study(#[from] StudyError),
    /// A case's system is wrong (the SSP error names the component and variable).
    #[error("case {case}")]
    System {
        /// The case.
        case: String,
        /// What is wrong.
        #[source]
        cause: Box<SspError>,
    },
    /// A case's `.ssp` could not be written.
    #[error("writing {}", path.display())]
    WriteSsp {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        cause: Box<SspError>,
    },
    /// A case's co-simulation failed.
    #[error("case {case}")]
    Run {
        /// The case.
        case: String,
        /// The master's error.
        #[source]
        cause: Box<MasterError>,
    },
    /// A case finished without a recorded row.
    #[error("case {case}: the master recorded no rows")]
    NoRows {
        /// The case.
        case: String,
    },
    /// The worker threads could not start.
    #[error("starting the worker threads")]
    Pool(#[from] rayon::ThreadPoolBuildError),
    /// A plan folder's manifest or a case record could not be read or written.
    #[error(transparent)]
    Record(#[from] crate::record::RecordError),
    /// A case that the plan does not have.
    #[error("the plan in {} has no case {case:?}", dir.display())]
    UnknownCase {
        /// The plan folder.
        dir: PathBuf,
        /// The case asked for.
        case: String,
    },
    /// A dependent case asked to run before the case it depends on was recorded.
    #[error("case {case} needs the record of case {needs}, which has not run yet")]
    Dependency {
        /// The dependent case.
        case: String,
        /// The case it needs.
        needs: String,
    },
    /// Cases without a record when the study is collected.
    #[error(
        "{} of the plan's cases have no record yet (run them first), e.g. {}",
        missing.len(),
        missing.iter().take(3).cloned().collect::<Vec<_>>().join(", ")
    )]
    MissingRecords {
        /// The cases.
        missing: Vec<String>,
    },
    /// The plan folder does not match the configuration its manifest names.
    #[error(
        "the plan's case {listed} is case {planned} of its configuration: the plan folder \
             was changed or written by another version"
    )]
    PlanMismatch {
        /// In the manifest.
        listed: String,
        /// From the configuration.
        planned: String,
    },
    /// [`Progress::cancelled`] said stop: the running cases ended between two rows.
    #[error("the study was interrupted")]
    Interrupted,
}

impl RunError {
    /// The master's error of a failed case (the CLI's exit code tells a failed
    /// co-simulation from bad input).
    pub fn master_error(&self) -> Option<&MasterError> {
        match self {
            RunError::Run { cause, .. } => Some(cause),
            _ => None,
        }
    }
}

type Result<T, E = RunError> = std::result::Result<T, E>;

/// Where the study reads and writes, and how it runs.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Folder of the packaged units (`road.fmu`, …).
    pub fmu_dir: PathBuf,
    /// Output folder (`ssp/` goes below it).
    pub out: PathBuf,
    /// Write an SSD per case into `ssp/`, every case naming the one copy of each FMU in
    /// `ssp/resources/`.
    pub write_ssp: bool,
    /// Also write a self-contained `.ssp` archive per case (each with its own FMUs) beside
    /// its SSD.
    pub ssp_archives: bool,
    /// Worker threads (default: all cores).
    pub jobs: Option<usize>,
    /// Options of the iterative coupling (the algorithm is the study's `algorithm`).
    pub iterative: IterativeOptions,
    /// Pass input derivatives to the units that interpolate (default off: the golden
    /// numbers hold their inputs).
    pub input_derivatives: bool,
}

/// Told how many co-simulations a study runs and when each is done (a progress bar).
pub trait Progress: Sync {
    /// The total is known (called once).
    fn start(&self, total: u64);
    /// One co-simulation finished.
    fn advance(&self);
    /// Whether the study is to stop (a signal arrived): asked before each case starts and
    /// before each row of a running case, which then ends with [`RunError::Interrupted`].
    fn cancelled(&self) -> bool {
        false
    }
}

/// No progress report.
impl Progress for () {
    fn start(&self, _total: u64) {}
    fn advance(&self) {}
}

/// A case and what to keep of it.
struct Job {
    plan: CasePlan,
    deck_span: f64,
    keep_trace: bool,
    kind: JobKind,
}

#[derive(Clone, Copy, PartialEq)]
enum JobKind {
    Truck,
    Crawl,
    Side(usize),
    Sensitivity,
    TireDamping,
    /// The crawl with the vehicle itself (beside the constant loads' crawl).
    VehicleCrawl,
}

struct Done {
    plan: CasePlan,
    kind: JobKind,
    metrics: CaseMetrics,
    trace: Option<Trace>,
}

/// The cases of the first round and what the assembly needs to know about them.
struct StudyPlan {
    jobs: Vec<Job>,
    static_reference: StaticReference,
    /// The static effects at the monitor point and the sections.
    static_effects: Vec<crate::static_reference::StaticEffects>,
    /// The deck's natural frequencies (Hz).
    deck_frequencies_hz: Vec<f64>,
    /// The vehicle's natural frequencies (Hz).
    truck_frequencies_hz: Vec<f64>,
    /// The vehicle.
    vehicle: crate::vehicles::VehicleFacts,
    /// Side studies with their static deflections; their maxima come from the runs.
    side_studies: Vec<SideStudy>,
    /// The coupling and D1 of the D1-sensitivity runs, if they run.
    sensitivity: Option<(Coupling, f64)>,
    /// The tire damping of the study and of the tire-damping runs, in words, if they run.
    tire_damping: Option<(String, String)>,
    /// Peak-load cases the second round will run (for the progress total).
    peak_cases: usize,
}

/// The system of a plan, with the FMUs from `fmu_dir`.
pub fn system_of(plan: &CasePlan, fmu_dir: &Path) -> Result<System> {
    build_system(plan, fmu_dir).map_err(|cause| RunError::System {
        case: plan.name.clone(),
        cause: Box::new(cause),
    })
}

fn build_system(plan: &CasePlan, fmu_dir: &Path) -> Result<System, SspError> {
    let mut system = System::new(&plan.name);
    for component in &plan.components {
        let fmu = fmu_dir.join(format!("{}.fmu", component.fmu));
        let index = system.add_component(&component.name, &fmu)?;
        for (name, value) in &component.parameters {
            let value = match *value {
                Value::Real(v) => ssp::Value::Real(v),
                Value::Integer(v) => ssp::Value::Integer(v),
                Value::Boolean(v) => ssp::Value::Boolean(v),
            };
            system.set_value(index, name, value, "study")?;
        }
    }
    for c in &plan.connections {
        let (from, to) = (
            format!("{}.{}", c.from.0, c.from.1),
            format!("{}.{}", c.to.0, c.to.1),
        );
        system.connect(&from, &to)?;
    }
    system.experiment.start = Some(0.0);
    system.experiment.stop = Some(plan.stop_time);
    system.experiment.step = Some(plan.step);
    Ok(system)
}

/// Write a case's files into `ssp/` if asked: its SSD (naming the FMUs of
/// `ssp/resources/`) and, with `ssp_archives`, its self-contained `.ssp`.
pub(crate) fn write_case_files(system: &System, name: &str, settings: &Settings) -> Result<()> {
    let dir = settings.out.join(SSP_DIR);
    let failed = |path: PathBuf| {
        move |cause| RunError::WriteSsp {
            path,
            cause: Box::new(cause),
        }
    };
    if settings.write_ssp {
        let path = dir.join(format!("{name}.ssd"));
        ssp::write_ssd(system, &path, RESOURCES).map_err(failed(path.clone()))?;
    }
    if settings.ssp_archives {
        let path = dir.join(format!("{name}.ssp"));
        ssp::write_ssp(system, &path, ParameterStyle::Inline).map_err(failed(path.clone()))?;
    }
    Ok(())
}

/// Run one case's system on the master and reduce it as the study does.
fn reduce(
    system: &System,
    algorithm: &'static AlgorithmEntry,
    plan: &CasePlan,
    deck_span: f64,
    keep_trace: bool,
    settings: &Settings,
    progress: &dyn Progress,
) -> Result<(CaseMetrics, Option<Trace>)> {
    let options = Options {
        start: 0.0,
        stop: plan.stop_time,
        step: plan.step,
        record: Record::Variables(plan.record.clone()),
        algorithm,
        settings: AlgorithmSettings {
            iterative: settings.iterative,
            ..AlgorithmSettings::default()
        },
        input_derivatives: settings.input_derivatives,
        ..Options::default()
    };
    let mut recorder = StudyRecorder::new(plan, deck_span, keep_trace);
    let stop = || {
        progress
            .cancelled()
            .then(|| "the study was interrupted".to_owned())
    };
    let mut stoppable = Stoppable::new(&mut recorder, &stop);
    let run = master::run(system, &options, &mut stoppable, &mut |_, _| {});
    if progress.cancelled() {
        return Err(RunError::Interrupted);
    }
    run.map_err(|cause| RunError::Run {
        case: plan.name.clone(),
        cause: Box::new(cause),
    })?;
    let metrics = recorder.metrics.take().ok_or_else(|| RunError::NoRows {
        case: plan.name.clone(),
    })?;
    Ok((metrics, recorder.trace.take()))
}

fn simulate(
    job: Job,
    algorithm: &'static AlgorithmEntry,
    settings: &Settings,
    progress: &dyn Progress,
) -> Result<Done> {
    if progress.cancelled() {
        return Err(RunError::Interrupted);
    }
    let system = system_of(&job.plan, &settings.fmu_dir)?;
    write_case_files(&system, &job.plan.name, settings)?;
    let (metrics, trace) = reduce(
        &system,
        algorithm,
        &job.plan,
        job.deck_span,
        job.keep_trace,
        settings,
        progress,
    )?;
    Ok(Done {
        plan: job.plan,
        kind: job.kind,
        metrics,
        trace,
    })
}

/// Run `jobs` on the pool; the first failure stops the study.
fn run_all(
    jobs: Vec<Job>,
    algorithm: &'static AlgorithmEntry,
    settings: &Settings,
    progress: &dyn Progress,
) -> Result<Vec<Done>> {
    jobs.into_par_iter()
        .map(|job| {
            let result = simulate(job, algorithm, settings, progress);
            progress.advance();
            result
        })
        .collect()
}

/// Traces kept: the first realization, two-way (else one-way), slowest, middle and fastest speed.
fn keeps_trace(config: &StudyConfig, coupling: Coupling, speed: f64, seed: u32) -> bool {
    let traced = if config.couplings.contains(&Coupling::TwoWay) {
        Coupling::TwoWay
    } else {
        Coupling::OneWay
    };
    let speeds = &config.speeds_mph;
    let picks = [speeds.first(), speeds.get(speeds.len() / 2), speeds.last()];
    coupling == traced && seed == config.road.first_seed && picks.contains(&Some(&speed))
}

/// Open the FMU at `path`.
fn open_unit(path: PathBuf) -> Result<orchestrator::fmu::Fmu> {
    orchestrator::fmu::Fmu::open(&path, Default::default()).map_err(|cause| RunError::OpenUnit {
        path,
        cause: Box::new(cause),
    })
}

/// Every `.fmu` in `dir`, opened: held while cases run, they share each unit's extracted
/// FMU instead of unpacking and loading it again (the process cache keeps an FMU only
/// while held).
pub fn open_units(dir: &Path) -> Result<Vec<orchestrator::fmu::Fmu>> {
    let folder = |cause| RunError::Folder {
        path: dir.to_owned(),
        cause,
    };
    let mut open = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(folder)? {
        let path = entry.map_err(folder)?.path();
        if path.extension().is_some_and(|e| e == "fmu") {
            open.push(open_unit(path)?);
        }
    }
    Ok(open)
}

/// Fail early, naming the file, when a unit the study needs is not packaged; open each
/// once. The returned FMUs stay open while the study runs, so every case shares them
/// instead of unpacking and loading each unit again (the fixed cost of a case).
pub(crate) fn check_units(
    config: &StudyConfig,
    settings: &Settings,
) -> Result<Vec<orchestrator::fmu::Fmu>> {
    let mut open = Vec::new();
    for unit in units(config)? {
        let path = settings.fmu_dir.join(format!("{unit}.fmu"));
        if !path.is_file() {
            return Err(RunError::MissingUnit { path });
        }
        open.push(open_unit(path)?);
    }
    if settings.write_ssp || settings.ssp_archives {
        let dir = settings.out.join(SSP_DIR);
        std::fs::create_dir_all(&dir).map_err(|cause| RunError::Folder { path: dir, cause })?;
    }
    if settings.write_ssp {
        share_units(config, settings)?;
    }
    Ok(open)
}

/// The units the cases of `config` use, each once.
fn units(config: &StudyConfig) -> Result<Vec<&'static str>> {
    let mut units = vec!["road", "moving_loads"];
    // A traffic study's events run on the `vehicle` unit.
    if config.traffic.is_some() {
        units.push("vehicle");
    }
    for (_, vehicle) in config.group()?.members {
        if !units.contains(&vehicle.fmu) {
            units.push(vehicle.fmu);
        }
    }
    units.push(config.bridge.fmu());
    Ok(units)
}

/// Copy each unit the cases use once into `ssp/resources/`, where every case's SSD names it.
fn share_units(config: &StudyConfig, settings: &Settings) -> Result<()> {
    let dir = settings.out.join(SSP_DIR).join(RESOURCES);
    std::fs::create_dir_all(&dir).map_err(|cause| RunError::Folder {
        path: dir.clone(),
        cause,
    })?;
    for unit in units(config)? {
        let file = format!("{unit}.fmu");
        let (from, to) = (settings.fmu_dir.join(&file), dir.join(&file));
        // Through a temporary name: a case reading the folder never sees half an FMU.
        let copied = tempfile::NamedTempFile::new_in(&dir)
            .and_then(|mut temp| {
                std::io::copy(&mut std::fs::File::open(&from)?, &mut temp)?;
                crate::record::readable_by_all(temp.as_file())?;
                temp.persist(&to).map_err(|e| e.error)
            })
            .map_err(|cause| RunError::Folder {
                path: to.clone(),
                cause,
            });
        copied?;
    }
    Ok(())
}

/// The configuration of the tire-damping side study (every vehicle's tires damped, or
/// undamped when they are damped) and its damping in words (the first vehicle's).
fn tire_damping_counterpart(config: &StudyConfig) -> Result<(StudyConfig, String)> {
    let mut other = config.clone();
    if config.vehicles.is_empty() {
        let (vehicle, words) = config.vehicle.tire_damping_counterpart(config.units)?;
        other.vehicle = vehicle;
        return Ok((other, words));
    }
    let mut words = String::new();
    for (k, placed) in other.vehicles.iter_mut().enumerate() {
        let (vehicle, text) = placed.vehicle.tire_damping_counterpart(config.units)?;
        placed.vehicle = vehicle;
        if k == 0 {
            words = text;
        }
    }
    Ok((other, words))
}

/// The side studies' loads (tables 14 and 15): one and two 10,000 lb loads 10 ft apart on
/// the first vehicle's line, wired to as many slots as its `wheels`.
fn side_loads(lateral: f64, wheels: usize) -> [(String, WheelLoads); 2] {
    use us_customary::{FOOT, LBF};
    let load = 10_000.0 * LBF;
    [
        (
            "one 10,000 lb load".to_owned(),
            WheelLoads::in_line(&[0.0], &[load], lateral, wheels),
        ),
        (
            "two 10,000 lb loads 10 ft apart".to_owned(),
            WheelLoads::in_line(&[0.0, -10.0 * FOOT], &[load, load], lateral, wheels),
        ),
    ]
}

/// Plan the first round: the truck cases, the crawl, the side studies and the D1 runs.
fn plan_study(config: &StudyConfig) -> Result<StudyPlan> {
    let group = config.group()?;
    let vehicle = group.facts();
    let truck = group.loads();
    let members = (0..group.members.len())
        .map(|k| group.member_loads(k))
        .collect::<Result<Vec<_>, _>>()?;
    let sides = if config.side_studies {
        let (first, lateral) = (&group.members[0].1, group.members[0].0.lateral_offset);
        side_loads(lateral, first.wheels()).to_vec()
    } else {
        Vec::new()
    };
    let mut loads = vec![&truck];
    loads.extend(sides.iter().map(|(_, l)| l));
    let facts = config.bridge.facts(&loads, &config.effect_points())?;
    let static_reference = facts.references[0];
    let first_seed = config.road.first_seed;
    let job = |plan, keep_trace, kind| Job {
        plan,
        deck_span: config.length(),
        keep_trace,
        kind,
    };
    let couplings = truck_couplings(config);
    let seeds = config.seeds();
    let mut jobs = Vec::new();
    for &coupling in &couplings {
        for &speed in &config.speeds_mph {
            for &seed in &seeds {
                let plan = truck_case(config, coupling, speed, seed)?;
                let keep = keeps_trace(config, coupling, speed, seed);
                jobs.push(job(plan, keep, JobKind::Truck));
            }
        }
    }
    let crawl_name = format!("crawl_{}mph", config.crawl_mph);
    let crawl = moving_load_case(config, crawl_name, &members, config.crawl_mph);
    jobs.push(job(crawl, false, JobKind::Crawl));

    let mut side_studies = Vec::new();
    let mut sensitivity = None;
    let mut tire_damping = None;
    if config.side_studies {
        for (k, ((title, loads), r)) in sides.iter().zip(&facts.references[1..]).enumerate() {
            side_studies.push(SideStudy {
                title: title.clone(),
                static_deflection: r.deflection,
                maxima: Vec::new(),
            });
            for &speed in &config.speeds_mph {
                let name = format!("side{}_{speed}mph", k + 1);
                let plan = moving_load_case(config, name, std::slice::from_ref(loads), speed);
                jobs.push(job(plan, false, JobKind::Side(k)));
            }
        }
        // D1 enters only the plate equations (not the T-beam's section, nor a beam).
        if let (Some(&coupling), Some((bridge, d1))) =
            (couplings.first(), config.bridge.with_d1_of_h())
        {
            let varied = StudyConfig {
                bridge,
                ..config.clone()
            };
            for &speed in &config.speeds_mph {
                let mut plan = truck_case(&varied, coupling, speed, first_seed)?;
                plan.name = format!("d1-sensitivity_{}", plan.name);
                jobs.push(job(plan, false, JobKind::Sensitivity));
            }
            sensitivity = Some((coupling, d1));
        }
        // The crawl with the vehicle itself: not static when its own bounce does not decay.
        for &coupling in &couplings {
            let mut plan = truck_case(config, coupling, config.crawl_mph, first_seed)?;
            plan.name = format!("crawl_{}", plan.name);
            jobs.push(job(plan, false, JobKind::VehicleCrawl));
        }
        let (other, words) = tire_damping_counterpart(config)?;
        let deck_hz = &facts.frequencies_hz;
        for speed in crate::resonance::tire_damping_speeds(config, deck_hz, &vehicle) {
            for &coupling in &couplings {
                let mut plan = truck_case(&other, coupling, speed, first_seed)?;
                plan.name = format!("tire-damping_{}", plan.name);
                jobs.push(job(plan, false, JobKind::TireDamping));
            }
        }
        let damping = config.units.damping();
        let study = match vehicle.tire_damping() {
            Some(0.0) if vehicle.is_seed_truck => {
                format!("undamped tires (0 {}, the seed's)", damping.unit)
            }
            Some(0.0) => format!("undamped tires (0 {})", damping.unit),
            Some(c) => format!("{} per wheel", damping.text(c, 2)),
            None => "the tire damping given per wheel".to_owned(),
        };
        tire_damping = Some((study, words));
    }
    let peak_cases = if config.couplings.contains(&Coupling::PeakLoad) {
        config.speeds_mph.len() * seeds.len()
    } else {
        0
    };
    Ok(StudyPlan {
        jobs,
        static_reference,
        static_effects: facts.effects,
        deck_frequencies_hz: facts.frequencies_hz,
        truck_frequencies_hz: vehicle.frequencies_hz.clone(),
        vehicle,
        side_studies,
        sensitivity,
        tire_damping,
        peak_cases,
    })
}

/// The peak-load cases: each one-way run's peak axle tire forces moved across as constant
/// loads (the dissertation's method).
fn peak_load_jobs(config: &StudyConfig, first: &[Done]) -> Result<Vec<Job>> {
    if !config.couplings.contains(&Coupling::PeakLoad) {
        return Ok(Vec::new());
    }
    first
        .iter()
        .filter(|d| d.kind == JobKind::Truck && d.plan.coupling == Some(Coupling::OneWay))
        .map(|done| {
            let seed = done.plan.seed.unwrap_or(0);
            let peaks = done.metrics.peak_axle_tire();
            let plan = peak_load_case(config, done.plan.speed_mph, seed, &peaks)?;
            Ok(Job {
                plan,
                deck_span: config.length(),
                keep_trace: false,
                kind: JobKind::Truck,
            })
        })
        .collect()
}

/// Sort the finished cases into the results.
fn assemble(
    config: &StudyConfig,
    settings: &Settings,
    plan: StudyPlan,
    done: Vec<Done>,
) -> Result<StudyResults> {
    let StudyPlan {
        static_reference,
        static_effects,
        deck_frequencies_hz,
        truck_frequencies_hz,
        vehicle,
        mut side_studies,
        sensitivity,
        tire_damping,
        ..
    } = plan;
    let first_seed = Some(config.road.first_seed);
    // The study's own first-realization impact of each truck coupling and speed.
    let baseline = |coupling: Option<Coupling>, speed: f64| {
        done.iter()
            .find(|d| {
                d.kind == JobKind::Truck
                    && d.plan.coupling == coupling
                    && d.plan.speed_mph == speed
                    && d.plan.seed == first_seed
            })
            .map(|d| d.metrics.impact(static_reference.deflection))
    };
    let mut damped_rows = Vec::new();
    for d in done.iter().filter(|d| d.kind == JobKind::TireDamping) {
        if let (Some(c), Some(own)) = (d.plan.coupling, baseline(d.plan.coupling, d.plan.speed_mph))
        {
            damped_rows.push((
                c,
                d.plan.speed_mph,
                own,
                d.metrics.impact(static_reference.deflection),
            ));
        }
    }
    damped_rows.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let tire_damping = tire_damping.map(|(study, other)| TireDampingStudy {
        study,
        other,
        rows: damped_rows,
    });
    let mut cases = Vec::new();
    let mut traces = Vec::new();
    let mut crawl_deflection = None;
    let mut vehicle_crawl = Vec::new();
    let mut varied = Vec::new();
    let simulated_seconds = done.iter().map(|d| d.plan.stop_time).sum();
    for done in done {
        match done.kind {
            JobKind::Truck => {
                if done
                    .plan
                    .coupling
                    .is_some_and(|c| config.couplings.contains(&c))
                {
                    traces.extend(done.trace);
                    cases.push(CaseOutcome {
                        name: done.plan.name,
                        coupling: done.plan.coupling,
                        speed_mph: done.plan.speed_mph,
                        seed: done.plan.seed,
                        metrics: done.metrics,
                    });
                }
            }
            JobKind::Crawl => crawl_deflection = Some(done.metrics.max_deflection),
            JobKind::Side(k) => side_studies[k]
                .maxima
                .push((done.plan.speed_mph, done.metrics.max_deflection)),
            JobKind::Sensitivity => varied.push(done.metrics.impact(static_reference.deflection)),
            JobKind::TireDamping => {}
            JobKind::VehicleCrawl => {
                if let Some(c) = done.plan.coupling {
                    vehicle_crawl.push((c, done.metrics));
                }
            }
        }
    }
    for study in &mut side_studies {
        study.maxima.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    traces.sort_by(|a, b| a.speed_mph.total_cmp(&b.speed_mph));
    let mut d1_sensitivity = Vec::new();
    if let (Some((coupling, d1)), seed, false) =
        (sensitivity, config.road.first_seed, varied.is_empty())
    {
        let baseline: Vec<f64> = cases
            .iter()
            .filter(|c| c.coupling == Some(coupling) && c.seed == Some(seed))
            .map(|c| c.metrics.impact(static_reference.deflection))
            .collect();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
        d1_sensitivity.push((config.bridge.d1(), mean(&baseline)));
        d1_sensitivity.push((d1, mean(&varied)));
    }
    Ok(StudyResults {
        config: config.clone(),
        static_reference,
        static_effects,
        crawl_deflection,
        vehicle_crawl,
        cases,
        side_studies,
        d1_sensitivity,
        traces,
        wall_seconds: 0.0,
        simulated_seconds,
        deck_frequencies_hz,
        truck_frequencies_hz,
        vehicle,
        run: RunInfo {
            ssp: settings.write_ssp,
            side_studies: config.side_studies,
        },
        tire_damping,
        fe_companion: None,
    })
}

/// The worker threads of `settings.jobs` (default: all cores).
pub(crate) fn pool(settings: &Settings) -> Result<rayon::ThreadPool> {
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(n) = settings.jobs {
        builder = builder.num_threads(n.max(1));
    }
    Ok(builder.build()?)
}

/// The master's coupling algorithm of `config.algorithm`.
fn algorithm_of(config: &StudyConfig) -> Result<&'static AlgorithmEntry> {
    orchestrator::master::algorithm(&config.algorithm).ok_or_else(|| {
        RunError::Study(StudyError::invalid(
            "algorithm",
            format!("{:?}", config.algorithm),
            "not a coupling algorithm".into(),
        ))
    })
}

/// Run the study `config`: plan → run → derive peak loads → run → assemble.
pub fn run(
    config: &StudyConfig,
    settings: &Settings,
    progress: &dyn Progress,
) -> Result<StudyResults> {
    let algorithm = algorithm_of(config)?;
    let _open = check_units(config, settings)?;
    let clock = std::time::Instant::now();
    let mut plan = plan_study(config)?;
    progress.start((plan.jobs.len() + plan.peak_cases) as u64);
    let pool = pool(settings)?;
    let jobs = std::mem::take(&mut plan.jobs);
    let mut done = pool.install(|| run_all(jobs, algorithm, settings, progress))?;
    let peak_jobs = peak_load_jobs(config, &done)?;
    done.extend(pool.install(|| run_all(peak_jobs, algorithm, settings, progress))?);
    let mut results = assemble(config, settings, plan, done)?;
    results.wall_seconds = clock.elapsed().as_secs_f64();
    Ok(results)
}

/// A job's kind as a manifest names it.
fn kind_name(kind: JobKind) -> String {
    match kind {
        JobKind::Truck => "truck".into(),
        JobKind::Crawl => "crawl".into(),
        JobKind::Side(k) => format!("side{}", k + 1),
        JobKind::Sensitivity => "d1-sensitivity".into(),
        JobKind::TireDamping => "tire-damping".into(),
        JobKind::VehicleCrawl => "vehicle-crawl".into(),
    }
}

/// The manifest entry of a case of kind `kind` (as the manifest names it), its SSD in `ssp/`.
pub(crate) fn case_entry(plan: &CasePlan, kind: String, history: bool) -> CaseEntry {
    CaseEntry {
        id: plan.name.clone(),
        kind,
        coupling: plan.coupling.map(|c| c.name().to_owned()),
        speed_mph: plan.speed_mph,
        seed: plan.seed,
        stop_time: plan.stop_time,
        step: plan.step,
        ssd: format!("{SSP_DIR}/{}.ssd", plan.name),
        record: plan.record.clone(),
        history,
        depends_on: None,
    }
}

/// The manifest part of a planned study: the first round's cases, then each peak-load case
/// depending on its one-way case (its SSD is written when it runs, from that record).
fn part_of(config: &StudyConfig, jobs: &[Job]) -> Result<ManifestPart> {
    let mut cases: Vec<CaseEntry> = jobs
        .iter()
        .map(|j| case_entry(&j.plan, kind_name(j.kind), j.keep_trace))
        .collect();
    if config.couplings.contains(&Coupling::PeakLoad) {
        // A peak-load case's name, stop time and records do not depend on its forces: plan it
        // with the static axle loads to describe it; it runs with its dependency's peaks.
        let loads = config.group()?.loads();
        let axle_loads: Vec<f64> = loads.forces.iter().step_by(2).copied().collect();
        for job in jobs
            .iter()
            .filter(|j| j.kind == JobKind::Truck && j.plan.coupling == Some(Coupling::OneWay))
        {
            let seed = job.plan.seed.unwrap_or(0);
            let plan = peak_load_case(config, job.plan.speed_mph, seed, &axle_loads)?;
            let mut entry = case_entry(&plan, kind_name(JobKind::Truck), false);
            entry.depends_on = Some(Dependency {
                case: job.plan.name.clone(),
                takes: "peak_axle_tire".into(),
            });
            cases.push(entry);
        }
    }
    Ok(ManifestPart {
        config: config.clone(),
        deck_span: config.length(),
        cases,
    })
}

/// The manifest part of `config`'s cases (what [`plan`] writes), without writing anything.
pub fn manifest_part(config: &StudyConfig) -> Result<ManifestPart> {
    part_of(config, &plan_study(config)?.jobs)
}

/// Plan `config` into the folder `settings.out` without running a case: every unit once in
/// `ssp/resources/`, an SSD per case of the first round in `ssp/` (a dependent case's is
/// written when it runs). Returns the cases for the manifest, which the caller writes with
/// the other bridge's (see [`crate::record`]).
pub fn plan(config: &StudyConfig, settings: &Settings) -> Result<ManifestPart> {
    let settings = Settings {
        write_ssp: true,
        ..settings.clone()
    };
    let plan = plan_study(config)?;
    let cases = plan.jobs.iter().map(|j| &j.plan).collect();
    write_plan(config, &settings, cases)?;
    part_of(config, &plan.jobs)
}

/// Write the SSD of each of `cases` (and the units once) into `ssp/` of `settings.out`.
pub(crate) fn write_plan(
    config: &StudyConfig,
    settings: &Settings,
    cases: Vec<&CasePlan>,
) -> Result<()> {
    let _open = check_units(config, settings)?;
    pool(settings)?.install(|| {
        cases.par_iter().try_for_each(|plan| {
            let system = system_of(plan, &settings.fmu_dir)?;
            write_case_files(&system, &plan.name, settings)
        })
    })
}

/// Run the case `entry` of the plan in the folder `settings.out` (of the manifest part
/// `part`, planned from `config`) from its SSD and write its record. A case that has a
/// record already is not run again (`Ok(false)`); a dependent case first builds and writes
/// its SSD from its dependency's record, and fails if that has none yet.
/// `settings.fmu_dir` is not read: the plan's own `ssp/resources/` is. A case that
/// `progress` cancels ends with [`RunError::Interrupted`] and leaves no record.
pub fn run_case(
    config: &StudyConfig,
    settings: &Settings,
    part: &ManifestPart,
    entry: &CaseEntry,
    progress: &dyn Progress,
) -> Result<bool> {
    let dir = &settings.out;
    if crate::record::read_record(dir, &entry.id)?.is_some() {
        return Ok(false);
    }
    let clock = std::time::Instant::now();
    let coupling = match &entry.coupling {
        Some(name) => Some(name.parse::<Coupling>()?),
        None => None,
    };
    // The case as the recorder sees it; its system is the SSD's.
    let mut plan = CasePlan {
        name: entry.id.clone(),
        coupling,
        speed_mph: entry.speed_mph,
        seed: entry.seed,
        components: Vec::new(),
        connections: Vec::new(),
        stop_time: entry.stop_time,
        step: entry.step,
        record: entry.record.clone(),
    };
    if let Some(dependency) = &entry.depends_on {
        let needed = crate::record::read_record(dir, &dependency.case)?.ok_or_else(|| {
            RunError::Dependency {
                case: entry.id.clone(),
                needs: dependency.case.clone(),
            }
        })?;
        let peaks = needed.metrics.peak_axle_tire();
        let built = peak_load_case(config, entry.speed_mph, entry.seed.unwrap_or(0), &peaks)?;
        if built.name != entry.id {
            return Err(RunError::PlanMismatch {
                listed: entry.id.clone(),
                planned: built.name,
            });
        }
        let shared = Settings {
            fmu_dir: dir.join(SSP_DIR).join(RESOURCES),
            write_ssp: true,
            ssp_archives: false,
            ..settings.clone()
        };
        write_case_files(&system_of(&built, &shared.fmu_dir)?, &built.name, &shared)?;
        plan = built;
    }
    let ssd = dir.join(&entry.ssd);
    let system = ssp::read(&ssd).map_err(|cause| RunError::System {
        case: entry.id.clone(),
        cause: Box::new(cause),
    })?;
    let (metrics, history) = reduce(
        &system,
        algorithm_of(config)?,
        &plan,
        part.deck_span,
        entry.history,
        settings,
        progress,
    )?;
    let record = CaseRecord {
        format: RECORD_FORMAT.into(),
        id: entry.id.clone(),
        metrics,
        history,
        wall_seconds: clock.elapsed().as_secs_f64(),
    };
    Ok(crate::record::write_record(dir, &record)?)
}

/// The results of `config`'s part of the plan in the folder `settings.out`, assembled from
/// its cases' records exactly as [`run`] assembles the cases it ran. Every case must have
/// a record. The wall time is the sum of the cases' own.
pub fn collect(
    config: &StudyConfig,
    settings: &Settings,
    part: &ManifestPart,
) -> Result<StudyResults> {
    let dir = &settings.out;
    let missing: Vec<String> = part
        .cases
        .iter()
        .filter(|c| !crate::record::record_path(dir, &c.id).is_file())
        .map(|c| c.id.clone())
        .collect();
    if !missing.is_empty() {
        return Err(RunError::MissingRecords { missing });
    }
    let mut plan = plan_study(config)?;
    let mut wall = 0.0;
    let mut load = |job: Job| -> Result<Done> {
        let record = crate::record::read_record(dir, &job.plan.name)?.ok_or_else(|| {
            RunError::MissingRecords {
                missing: vec![job.plan.name.clone()],
            }
        })?;
        wall += record.wall_seconds;
        Ok(Done {
            plan: job.plan,
            kind: job.kind,
            metrics: record.metrics,
            trace: record.history,
        })
    };
    let jobs = std::mem::take(&mut plan.jobs);
    for (job, entry) in jobs.iter().zip(&part.cases) {
        if job.plan.name != entry.id {
            return Err(RunError::PlanMismatch {
                listed: entry.id.clone(),
                planned: job.plan.name.clone(),
            });
        }
    }
    let mut done = jobs
        .into_iter()
        .map(&mut load)
        .collect::<Result<Vec<_>>>()?;
    let peak_jobs = peak_load_jobs(config, &done)?;
    if done.len() + peak_jobs.len() != part.cases.len() {
        return Err(RunError::PlanMismatch {
            listed: format!("list of {} cases", part.cases.len()),
            planned: format!("list of {}", done.len() + peak_jobs.len()),
        });
    }
    let peaks = peak_jobs
        .into_iter()
        .map(&mut load)
        .collect::<Result<Vec<_>>>()?;
    done.extend(peaks);
    let mut results = assemble(config, settings, plan, done)?;
    results.wall_seconds = wall;
    Ok(results)
}
