//! The report's CSV files: every case, the per-speed statistics, the side studies and the
//! kept histories.
//!
//! Their units are the study's `units` ([`crate::units::UnitSystem`]), named in each header
//! (`max_deflection_m`, `peak_tire_steer_kip`; `effects.csv` has a `unit` column): SI in the
//! base units m, N, N·m (as the FMI variables, for scripts), US in in, kip, kip·ft. The
//! histories are the units' FMI variables under their own names, always SI, as `cosim run`
//! writes them.

use std::path::{Path, PathBuf};

use crate::codes::standard_impact;
use crate::contact::{AxleContact, LiftOff};
use crate::recorder::left_tire;
use crate::report::ReportError;
use crate::results::StudyResults;
use crate::units::Shown;

/// A CSV writer on a file created without following a link at its name.
fn writer(path: &Path) -> Result<csv::Writer<std::fs::File>, ReportError> {
    let file = orchestrator::confine::create_file(path).map_err(|e| ReportError::Io {
        path: path.to_owned(),
        source: std::io::Error::other(e),
    })?;
    Ok(csv::Writer::from_writer(file))
}

fn rows(
    path: PathBuf,
    header: &[&str],
    body: impl Iterator<Item = Vec<String>>,
) -> Result<PathBuf, ReportError> {
    let fail = |source| ReportError::Csv {
        path: path.clone(),
        source,
    };
    let mut w = writer(&path)?;
    w.write_record(header).map_err(fail)?;
    for row in body {
        w.write_record(&row).map_err(fail)?;
    }
    w.flush().map_err(|e| fail(e.into()))?;
    Ok(path)
}

/// The unit of a recorded load effect by its variable (`bridge.M_sec[2]`), one of
/// `(deflection, moment, force)`: deflection `w`, moment `M`, shear `V`; an acceleration `a`
/// stays in m/s² (the limits' unit).
pub(crate) fn effect_unit(effect: &str, (w, m, v): (Shown, Shown, Shown)) -> Shown {
    let variable = effect.rsplit('.').next().unwrap_or(effect);
    match variable.chars().next() {
        Some('w') => w,
        Some('M') => m,
        Some('V') => v,
        _ => Shown {
            unit: "m/s²",
            size: 1.0,
        },
    }
}

/// Write `cases.csv`, `summary.csv`, `side_studies.csv` and `histories/<case>.csv`.
pub(crate) fn write_all(
    results: &StudyResults,
    out_dir: &Path,
) -> Result<Vec<PathBuf>, ReportError> {
    let static_w = results.static_reference.deflection;
    let axles = results.vehicle.axles();
    let units = results.config.units;
    let (d, f) = (units.csv_deflection(), units.csv_force());
    let mut files = Vec::new();
    let mut header: Vec<String> = [
        "case",
        "coupling",
        "speed_mph",
        "seed",
        &format!("max_deflection_{}", d.tag()),
        "time_of_max_s",
        "impact",
    ]
    .map(String::from)
    .to_vec();
    for quantity in ["tire", "susp"] {
        header.extend((0..axles).map(|a| {
            format!(
                "peak_{quantity}_{}_{}",
                results.vehicle.axle_names[a],
                f.tag()
            )
        }));
    }
    for figure in ["fraction", "longest_s", "longest_m"] {
        header.extend(
            (0..axles).map(|a| format!("lift_off_{}_{figure}", results.vehicle.axle_names[a])),
        );
    }
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    files.push(rows(
        out_dir.join("cases.csv"),
        &header,
        results.cases.iter().map(|c| {
            let tire = c.metrics.peak_axle_tire();
            let susp = c.metrics.peak_axle_suspension();
            let mut row = vec![
                c.name.clone(),
                c.coupling.map(|k| k.name().to_owned()).unwrap_or_default(),
                c.speed_mph.to_string(),
                c.seed.map(|s| s.to_string()).unwrap_or_default(),
                d.of(c.metrics.max_deflection).to_string(),
                c.metrics.time_of_max.to_string(),
                c.metrics.impact(static_w).to_string(),
            ];
            // NaN for a case without a vehicle (the constant loads of peak-load).
            let axle =
                |v: &[f64], a: usize| f.of(v.get(a).copied().unwrap_or(f64::NAN)).to_string();
            row.extend((0..axles).map(|a| axle(&tire, a)));
            row.extend((0..axles).map(|a| axle(&susp, a)));
            let contact = c.metrics.axle_contact();
            for figure in [
                |c: &AxleContact| c.fraction,
                |c: &AxleContact| c.longest_s,
                |c: &AxleContact| c.longest_m,
            ] {
                let values: Vec<f64> = contact.iter().map(figure).collect();
                row.extend((0..axles).map(|a| axle(&values, a)));
            }
            row
        }),
    )?);
    let aashto = standard_impact(results.config.span());
    files.push(rows(
        out_dir.join("summary.csv"),
        &[
            "coupling",
            "speed_mph",
            "realizations",
            &format!("static_{}", d.tag()),
            &format!("max_deflection_mean_{}", d.tag()),
            "impact_mean",
            "impact_std",
            "impact_min",
            "impact_max",
            "impact_percentile",
            "percentile",
            "aashto_standard",
            "aashto_lrfd",
            "lift_off_cases",
            "lift_off_fraction_max",
        ],
        results.summaries().into_iter().map(|s| {
            let lift = LiftOff::of(results.cases_of(s.coupling, s.speed_mph));
            let fraction = match (&lift.worst, lift.cases) {
                (_, 0) => f64::NAN,
                (None, _) => 0.0,
                (Some(w), _) => w.0,
            };
            vec![
                s.coupling.name().to_owned(),
                s.speed_mph.to_string(),
                s.impact.count.to_string(),
                d.of(static_w).to_string(),
                d.of(s.deflection.mean).to_string(),
                s.impact.mean.to_string(),
                s.impact.std_dev.to_string(),
                s.impact.min.to_string(),
                s.impact.max.to_string(),
                s.impact.percentile.to_string(),
                results.config.percentile.to_string(),
                aashto.to_string(),
                crate::codes::LRFD_DYNAMIC_ALLOWANCE.to_string(),
                lift.lifted.to_string(),
                fraction.to_string(),
            ]
        }),
    )?);
    files.push(rows(
        out_dir.join("side_studies.csv"),
        &[
            "study",
            "speed_mph",
            &format!("max_deflection_{}", d.tag()),
            &format!("static_{}", d.tag()),
            "impact",
        ],
        results
            .side_studies
            .iter()
            .flat_map(|s| {
                s.maxima.iter().map(move |&(v, w)| {
                    vec![
                        s.title.clone(),
                        v.to_string(),
                        d.of(w).to_string(),
                        d.of(s.static_deflection).to_string(),
                        (w / s.static_deflection - 1.0).to_string(),
                    ]
                })
            })
            .chain(results.vehicle_crawl.iter().map(|(coupling, m)| {
                vec![
                    format!("crawl with the vehicle, {coupling}"),
                    results.config.crawl_mph.to_string(),
                    d.of(m.max_deflection).to_string(),
                    d.of(static_w).to_string(),
                    m.impact(static_w).to_string(),
                ]
            })),
    )?);
    if let Some(study) = &results.tire_damping {
        files.push(rows(
            out_dir.join("tire_damping.csv"),
            &[
                "coupling",
                "speed_mph",
                "seed",
                "impact_study",
                "impact_other",
                "study_tire_damping",
                "other_tire_damping",
            ],
            study.rows.iter().map(|&(c, v, own, other)| {
                vec![
                    c.name().to_owned(),
                    v.to_string(),
                    results.config.road.first_seed.to_string(),
                    own.to_string(),
                    other.to_string(),
                    study.study.clone(),
                    study.other.clone(),
                ]
            }),
        )?);
    }
    let limit = results.config.acceleration_limit;
    files.push(rows(
        out_dir.join("effects.csv"),
        &[
            "case",
            "coupling",
            "speed_mph",
            "seed",
            "effect",
            "peak",
            "static",
            "dynamic_factor",
            "acceleration_limit",
            "unit",
        ],
        results.effect_rows().into_iter().map(|r| {
            let shown = effect_unit(
                r.effect,
                (
                    units.csv_deflection(),
                    units.csv_moment(),
                    units.csv_force(),
                ),
            );
            let or_empty = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_default();
            vec![
                r.case.name.clone(),
                r.case
                    .coupling
                    .map(|k| k.name().to_owned())
                    .unwrap_or_default(),
                r.case.speed_mph.to_string(),
                r.case.seed.map(|s| s.to_string()).unwrap_or_default(),
                r.effect.to_owned(),
                shown.of(r.peak).to_string(),
                or_empty(r.static_value.map(|v| shown.of(v))),
                or_empty(r.factor()),
                or_empty(r.static_value.is_none().then_some(limit)),
                shown.unit.to_owned(),
            ]
        }),
    )?);
    files.push(rows(
        out_dir.join("codes.csv"),
        &["code", "dynamic_increment"],
        crate::codes::increments(results.config.span(), results.vehicle.axles())
            .into_iter()
            .map(|(code, v)| vec![code.to_owned(), v.to_string()]),
    )?);
    let histories = out_dir.join("histories");
    // Never a `histories/` linked elsewhere.
    orchestrator::confine::create_dir_below(out_dir, Path::new("histories")).map_err(|e| {
        ReportError::Io {
            path: histories.clone(),
            source: std::io::Error::other(e),
        }
    })?;
    for trace in &results.traces {
        // The first vehicle's axles: a history keeps its left tires.
        let mut header = vec!["time".to_owned(), "bridge.w_mon".to_owned()];
        header.extend((0..trace.tire.len()).map(left_tire));
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        files.push(rows(
            histories.join(format!("{}.csv", trace.case)),
            &header,
            (0..trace.time.len()).map(|k| {
                let mut row = vec![trace.time[k].to_string(), trace.deflection[k].to_string()];
                row.extend(trace.tire.iter().map(|tire| tire[k].to_string()));
                row
            }),
        )?);
    }
    Ok(files)
}
