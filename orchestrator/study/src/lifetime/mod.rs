//! A year of traffic as co-simulation (issue 25): the `[traffic]` study.
//!
//! The stages are BTLS's, each a plain table (crate `traffic`, docs/traffic.md): the traffic
//! of every lane ([`statics::vehicles`]: generated from the Auxerre WIM statistics or read
//! from the user's records), the loading events, every event's static effects at the monitor
//! point and the sections by influence lines of the study's own deck ([`statics`]), block
//! maxima and return levels ([`outcome`]). The events that matter run as co-simulations
//! ([`selection`]): each is a case of the study's plan ([`cases`], each vehicle the registry's
//! vehicle of its axles) with its SSD in `ssp/`, so `--plan`, `--run-case`,
//! `--collect` and the Dask driver run it as they run any case, and [`collect`] rebuilds the
//! static side (seeded, so the same) and reads the cases' records. [`files`] writes the tables,
//! [`report`] the page.

pub mod cases;
pub mod config;
pub mod files;
pub mod outcome;
pub mod report;
pub mod selection;
pub mod statics;

use std::path::Path;

pub use config::TrafficConfig;

use traffic::events::Event;
use traffic::static_effects::event_peaks;

use crate::api::{ApiError, Outcome};
use crate::plan::CasePlan;
use crate::record::{self, ManifestPart, RESOURCES, SSP_DIR};
use crate::report::Provenance;
use crate::runner::{self, Progress, RunError, Settings};
use crate::{StudyConfig, StudyError};
use outcome::Dynamic;
use selection::Reason;

/// A case's kind in the manifest.
pub const KIND: &str = "traffic-event";

/// The static side and the cases chosen from it.
struct Prepared {
    statics: statics::Statics,
    /// Each chosen event: its index, why, the static peaks of its vehicles as they run, and
    /// its case.
    chosen: Vec<(usize, Reason, Vec<traffic::static_effects::Peak>, CasePlan)>,
}

fn traffic_of(config: &StudyConfig) -> Result<&TrafficConfig, StudyError> {
    config.traffic.as_ref().ok_or_else(|| {
        StudyError::invalid("traffic", "none", "a traffic study needs [traffic]".into())
    })
}

fn prepare(config: &StudyConfig) -> Result<Prepared, StudyError> {
    let traffic = traffic_of(config)?;
    let statics = statics::run(config, traffic)?;
    let on = |e: &Event| &statics.vehicles[e.vehicles.clone()];
    let runnable: Vec<bool> = statics
        .events
        .iter()
        .map(|e| cases::unrunnable(on(e), traffic.track).is_none())
        .collect();
    let starts: Vec<f64> = statics.events.iter().map(|e| e.start).collect();
    let picks = selection::choose(
        &starts,
        &statics.peaks,
        traffic.govern.index(),
        &runnable,
        traffic.dynamic_per_day,
        traffic.dynamic_sample,
        traffic.seed,
    );
    let views: Vec<(usize, Reason, Vec<traffic::Vehicle>)> = picks
        .into_iter()
        .map(|(i, r)| {
            (
                i,
                r,
                statics.vehicles[statics.events[i].vehicles.clone()].to_vec(),
            )
        })
        .collect();
    let margin = views
        .iter()
        .map(|(i, _, v)| cases::reach(config, v, &statics.events[*i]))
        .fold(0.0, f64::max);
    let mut work = vec![0.0; statics.lines.effect_count()];
    let mut chosen = Vec::new();
    for (i, reason, view) in views {
        let e = &statics.events[i];
        let local = Event {
            start: e.start,
            end: e.end,
            vehicles: 0..view.len(),
        };
        let peaks = event_peaks(
            &statics.lines,
            &mut work,
            &view,
            &local,
            traffic.static_step,
        );
        let case = cases::event_case(config, traffic, i + 1, e, &view, margin)?;
        chosen.push((i, reason, peaks, case));
    }
    Ok(Prepared { statics, chosen })
}

fn write_plan(
    config: &StudyConfig,
    settings: &Settings,
    p: &Prepared,
) -> Result<ManifestPart, RunError> {
    let settings = Settings {
        write_ssp: true,
        ..settings.clone()
    };
    runner::write_plan(config, &settings, p.chosen.iter().map(|c| &c.3).collect())?;
    Ok(ManifestPart {
        config: config.clone(),
        deck_span: config.length(),
        cases: p
            .chosen
            .iter()
            .map(|c| runner::case_entry(&c.3, KIND.into(), false))
            .collect(),
    })
}

/// Plan the traffic study `config` into `settings.out`: its chosen events' SSDs; the
/// manifest part for the caller to write.
pub fn plan(config: &StudyConfig, settings: &Settings) -> Result<ManifestPart, RunError> {
    let p = prepare(config)?;
    write_plan(config, settings, &p)
}

/// Wall-time estimate (s) on `threads`: the static path (≈ 30 µs a truck on a core) and the
/// co-simulations (the study's cost per step, a case as long as a crossing with the
/// approach).
pub fn estimate(config: &StudyConfig, threads: usize) -> Result<f64, StudyError> {
    let t = traffic_of(config)?;
    let trucks = t.days * t.trucks_per_day * t.lanes.len() as f64;
    let cases = t.days * t.dynamic_per_day as f64 + t.dynamic_sample as f64;
    let crossing = (config.road.approach + config.length() + 25.0) / 20.0;
    let steps = cases * crossing / config.step;
    let seconds = 30e-6 * trucks + steps * 20e-6 + cases * config.bridge.build_seconds();
    Ok(seconds / threads.max(1) as f64)
}

/// Run the traffic study `configs` (one bridge) into `settings.out`: plan, run every case,
/// collect.
pub fn run(
    configs: &[StudyConfig],
    settings: &Settings,
    about: &Provenance,
    progress: &dyn Progress,
) -> Result<Outcome, ApiError> {
    let [config] = configs else {
        return Err(StudyError::invalid(
            "bridge",
            format!("{} bridges", configs.len()),
            "a traffic study runs on one bridge".into(),
        )
        .into());
    };
    let out = &settings.out;
    clear(out)?;
    let p = prepare(config)?;
    let part = write_plan(config, settings, &p)?;
    progress.start(part.cases.len() as u64);
    let run_settings = Settings {
        fmu_dir: out.join(SSP_DIR).join(RESOURCES),
        write_ssp: true,
        ssp_archives: false,
        ..settings.clone()
    };
    let pool = runner::pool(settings).map_err(ApiError::Run)?;
    {
        use rayon::prelude::*;
        let _open = runner::open_units(&run_settings.fmu_dir)?;
        pool.install(|| {
            part.cases.par_iter().try_for_each(|entry| {
                runner::run_case(config, &run_settings, &part, entry, progress)?;
                progress.advance();
                Ok::<(), RunError>(())
            })
        })?;
    }
    let manifest = crate::api::manifest_of(about, settings, vec![part]);
    record::write_manifest(out, &manifest).map_err(RunError::from)?;
    finish(config, out, p, about)
}

/// Remove what an earlier study wrote in `out` (the study's own files and the traffic
/// study's).
fn clear(out: &Path) -> Result<(), ApiError> {
    let io = |cause| ApiError::Io {
        path: out.to_owned(),
        cause,
    };
    std::fs::create_dir_all(out).map_err(io)?;
    crate::report::clear_previous(out).map_err(|cause| ApiError::Report {
        dir: out.to_owned(),
        cause,
    })?;
    for name in files::OWNED {
        let path = out.join(name);
        if path.is_file() {
            std::fs::remove_file(&path).map_err(|cause| ApiError::Io { path, cause })?;
        }
    }
    Ok(())
}

/// Build the files and the report of the traffic plan `part` in `dir` from its records.
pub fn collect(dir: &Path, part: &ManifestPart, about: &Provenance) -> Result<Outcome, ApiError> {
    let p = prepare(&part.config)?;
    let planned: Vec<&str> = p.chosen.iter().map(|c| c.3.name.as_str()).collect();
    let listed: Vec<&str> = part.cases.iter().map(|c| c.id.as_str()).collect();
    if planned != listed {
        return Err(ApiError::Run(RunError::PlanMismatch {
            listed: listed.join(" "),
            planned: planned.join(" "),
        }));
    }
    finish(&part.config, dir, p, about)
}

/// Read the records of `part`'s cases, write the files and the report.
fn finish(
    config: &StudyConfig,
    dir: &Path,
    p: Prepared,
    about: &Provenance,
) -> Result<Outcome, ApiError> {
    let traffic = traffic_of(config)?;
    let points = statics::points(config).len();
    let names = files::effect_names(points);
    let mut missing = Vec::new();
    let mut dynamic = Vec::new();
    let mut case_seconds = 0.0;
    for (i, reason, static_peaks, case) in p.chosen {
        match record::read_record(dir, &case.name).map_err(RunError::from)? {
            None => missing.push(case.name.clone()),
            Some(r) => {
                case_seconds += r.wall_seconds;
                // The record has w, M, V, a per point; the static side w, M, V.
                let peaks = (0..3 * points)
                    .map(|k| {
                        r.metrics
                            .peak_effects
                            .get(4 * (k / 3) + k % 3)
                            .copied()
                            .unwrap_or(f64::NAN)
                    })
                    .collect();
                dynamic.push((
                    i,
                    Dynamic {
                        case: case.name,
                        reason,
                        static_peaks,
                        peaks,
                    },
                ));
            }
        }
    }
    if !missing.is_empty() {
        return Err(ApiError::Run(RunError::MissingRecords { missing }));
    }
    let s = &p.statics;
    let starts: Vec<f64> = s.events.iter().map(|e| e.start).collect();
    let stats = outcome::effect_stats(&names, &starts, &s.peaks, &dynamic, s.days)?;
    files::write_all(dir, s, &names, &dynamic, &stats)
        .map_err(|(path, cause)| ApiError::Io { path, cause })?;
    let govern = traffic.govern.index();
    let (unit, scale) = [("mm", 1e-3), ("kN·m", 1e3), ("kN", 1e3)][govern];
    let daily = stats
        .iter()
        .find(|x| x.effect == govern && x.block == traffic::lifetime::Block::Day)
        .ok_or_else(|| {
            ApiError::Results(StudyError::invalid(
                "traffic.govern",
                names[govern].clone(),
                "no daily block maxima of the governing effect to plot".into(),
            ))
        })?;
    let figures = [
        report::return_levels(daily, &names[govern], unit, scale),
        report::ratios(&dynamic, govern, &names[govern], unit, scale),
    ];
    let mut svgs = Vec::new();
    for (fig, name) in figures.iter().zip(["return_levels", "dynamic_ratios"]) {
        let svg =
            crate::report::write_figure(dir, name, fig, &mut Vec::new()).map_err(|cause| {
                ApiError::Report {
                    dir: dir.to_owned(),
                    cause,
                }
            })?;
        svgs.push(svg);
    }
    let trucks = s.vehicles.len();
    let per_core_second = dynamic.len() as f64 / case_seconds.max(1e-9);
    let facts = vec![
        format!(
            "{trucks} trucks in {} days on {} lanes ({}), {} loading events; bridge: {} of {:.2} m",
            s.days,
            traffic.lanes.len(),
            if traffic.records.is_some() {
                "the user's records"
            } else {
                "generated from the Auxerre WIM statistics"
            },
            s.events.len(),
            config.bridge.kind().name(),
            config.length()
        ),
        format!(
            "static effects of every event by influence lines: {:.2} s for the traffic, {:.2} s for the events ({:.1} µs a truck)",
            s.traffic_seconds,
            s.static_seconds,
            1e6 * s.static_seconds / trucks.max(1) as f64
        ),
        format!(
            "{} events co-simulated ({} per day by static {}, {} at random): {:.1} s of case wall time, {per_core_second:.2} events per core-second",
            dynamic.len(),
            traffic.dynamic_per_day,
            names[govern],
            traffic.dynamic_sample,
            case_seconds
        ),
    ];
    let notes = vec![
        "Fit: the GEV by maximum likelihood where the likelihood-ratio test rejects the Gumbel law at 5 %, the Gumbel law otherwise; 250 days of traffic a year (BTLS); 95 % intervals by the delta method.".to_owned(),
        format!(
            "The dynamic block maximum of a day is that of its co-simulated events, chosen by the static {}: for the other effects an approximation.",
            names[govern]
        ),
        "2- and 3-axle trucks' axle-load shares are an assumption (docs/traffic.md); each truck runs as the vehicle unit standing level on its own axle loads, tandems and tridems load-equalized.".to_owned(),
    ];
    let title = format!(
        "A year of traffic: {} events on the {}",
        s.events.len(),
        config.bridge.kind().name()
    );
    let html = report::html(&title, &facts, &names, &stats, &svgs, &notes, about);
    let report_path = dir.join("report.html");
    std::fs::write(&report_path, html).map_err(|cause| ApiError::Io {
        path: report_path.clone(),
        cause,
    })?;
    let mut text = facts.join("\n");
    for st in stats.iter().filter(|x| x.effect == govern) {
        for (k, t) in outcome::PERIODS.iter().enumerate() {
            let (_, l) = st.static_fit.levels[k];
            let _ = std::fmt::Write::write_fmt(
                &mut text,
                format_args!(
                    "\n{} {}-year ({} maxima): static {:.4e} [{:.4e}, {:.4e}]",
                    names[govern],
                    t,
                    st.block.name(),
                    l.level,
                    l.lower,
                    l.upper
                ),
            );
            if let Some(d) = &st.dynamic_fit {
                let (_, dl) = d.levels[k];
                let _ = std::fmt::Write::write_fmt(
                    &mut text,
                    format_args!(
                        ", dynamic {:.4e}, ratio {:.3}",
                        dl.level,
                        dl.level / l.level
                    ),
                );
            }
        }
    }
    text.push_str(&format!("\nreport: {}\n", report_path.display()));
    Ok(Outcome {
        text,
        report: report_path,
    })
}
