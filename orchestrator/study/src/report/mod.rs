//! The study's answer for people: a terminal table, CSV files, SVG plots and one
//! self-contained HTML page that gathers them beside the dissertation's numbers.

mod csv_files;
mod deck_mass;
mod explain;
mod headline;
mod html;
mod plots;
mod table;

use std::path::{Path, PathBuf};

pub use headline::{headline, resonant_speeds, road_text, tire_damping_text};
pub use table::terminal_table;

use crate::results::StudyResults;

/// Failure to write a report file, naming it.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A CSV file could not be written.
    #[error("cannot write {path}: {source}")]
    Csv {
        /// The file.
        path: PathBuf,
        /// Why.
        source: csv::Error,
    },
    /// A plot could not be drawn.
    #[error("cannot draw plot {name}: {message}")]
    Plot {
        /// The plot.
        name: &'static str,
        /// Why.
        message: String,
    },
    /// A plot's PNG could not be drawn or encoded.
    #[error("cannot write {path}: {message}")]
    Png {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
}

/// What the report says about the run itself: the program, when, and the command typed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Provenance {
    /// The program's version (`cosim --version`).
    pub version: String,
    /// When the study ran (UTC).
    pub date: String,
    /// The command line as typed.
    pub command_line: String,
}

impl Provenance {
    /// This program's version, now, and `command_line`.
    pub fn now(command_line: String) -> Self {
        Self {
            version: env!("CARGO_PKG_VERSION").to_owned(),
            date: utc_now(),
            command_line,
        }
    }
}

/// Now, as `YYYY-MM-DD HH:MM UTC` (the civil date of the Unix day, H. Hinnant's algorithm).
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02} {:02}:{:02} UTC",
        rem / 3600,
        rem % 3600 / 60
    )
}

/// Files and folders a study writes into its output folder; [`clear_previous`] removes
/// exactly these, so a re-run leaves nothing of an earlier one.
pub const OWNED_FILES: [&str; 22] = [
    "report.html",
    "impact_plate_and_fe.svg",
    "impact_plate_and_fe.png",
    "manifest.json",
    "independent.txt",
    "dependent.txt",
    "cases.csv",
    "summary.csv",
    "side_studies.csv",
    "tire_damping.csv",
    "effects.csv",
    "codes.csv",
    "impact_vs_speed.svg",
    "deflection_histories.svg",
    "tire_forces.svg",
    "side_studies.svg",
    "along_the_span.svg",
    "impact_vs_speed.png",
    "deflection_histories.png",
    "tire_forces.png",
    "side_studies.png",
    "along_the_span.png",
];

/// Folders the study owns: (folder, extensions of the files in it it writes), a folder
/// before the folder holding it.
pub const OWNED_FOLDERS: [(&str, &[&str]); 5] = [
    ("ssp/resources", &["fmu"]),
    ("ssp", &["ssd", "ssp"]),
    ("histories", &["csv"]),
    ("resources", &["fmu"]),
    ("records", &["json"]),
];

/// Remove what an earlier study wrote into `out_dir` (and its `fe/` companion), nothing else:
/// the files of [`OWNED_FILES`], the files of the owned folders with their extension, and the
/// folders when that leaves them empty.
pub fn clear_previous(out_dir: &Path) -> Result<(), ReportError> {
    let io = |path: &Path| {
        let path = path.to_owned();
        move |source| ReportError::Io { path, source }
    };
    for name in OWNED_FILES {
        let path = out_dir.join(name);
        if path.is_file() {
            std::fs::remove_file(&path).map_err(io(&path))?;
        }
    }
    for (folder, extensions) in OWNED_FOLDERS {
        let dir = out_dir.join(folder);
        if !dir.is_dir() {
            continue;
        }
        for entry in std::fs::read_dir(&dir).map_err(io(&dir))? {
            let path = entry.map_err(io(&dir))?.path();
            let owned = path
                .extension()
                .is_some_and(|e| extensions.iter().any(|x| e == *x));
            if path.is_file() && owned {
                std::fs::remove_file(&path).map_err(io(&path))?;
            }
        }
        // Left in place when the user keeps files of their own there.
        let _ = std::fs::remove_dir(&dir);
    }
    let fe = out_dir.join("fe");
    if fe.is_dir() {
        clear_previous(&fe)?;
        let _ = std::fs::remove_dir(&fe);
    }
    Ok(())
}

/// The files a report consists of.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportFiles {
    /// The HTML page.
    pub html: PathBuf,
    /// Every file written, the page included.
    pub all: Vec<PathBuf>,
}

/// Write a report file, never through a symbolic link at its name
/// (`orchestrator::confine::create_file`).
pub(crate) fn write_file(path: &Path, bytes: impl AsRef<[u8]>) -> Result<PathBuf, ReportError> {
    let fail = |source| ReportError::Io {
        path: path.to_owned(),
        source,
    };
    let mut file =
        orchestrator::confine::create_file(path).map_err(|e| fail(std::io::Error::other(e)))?;
    std::io::Write::write_all(&mut file, bytes.as_ref()).map_err(fail)?;
    Ok(path.to_owned())
}

/// Write `figure` as `name.svg` and, beside it, `name.png` (the same picture) into `out_dir`,
/// adding both paths to `written`; the SVG text back, for the page.
pub(crate) fn write_figure(
    out_dir: &Path,
    name: &str,
    figure: &crate::chart::Figure,
    written: &mut Vec<PathBuf>,
) -> Result<String, ReportError> {
    let svg = figure.svg();
    written.push(write_file(&out_dir.join(format!("{name}.svg")), &svg)?);
    let path = out_dir.join(format!("{name}.png"));
    let png = figure.png().map_err(|message| ReportError::Png {
        path: path.clone(),
        message,
    })?;
    written.push(write_file(&path, png)?);
    Ok(svg)
}

/// Write every report file into `out_dir` (which must exist).
pub fn write_report(
    results: &StudyResults,
    out_dir: &Path,
    about: &Provenance,
) -> Result<ReportFiles, ReportError> {
    let mut all = csv_files::write_all(results, out_dir)?;
    // Every plot as SVG (in the page too) and, beside it, as PNG: the same picture.
    let mut svgs = Vec::new();
    for (name, figure) in plots::draw_all(results)? {
        let svg = write_figure(out_dir, name, &figure, &mut all)?;
        svgs.push((name, svg));
    }
    let html = write_file(
        &out_dir.join("report.html"),
        html::page(results, &svgs, about),
    )?;
    all.push(html.clone());
    Ok(ReportFiles { html, all })
}

#[cfg(test)]
pub(crate) mod tests {
    #[test]
    fn the_page_has_hover_values_and_needs_no_network() {
        let dir = tempfile::tempdir().unwrap();
        let about = super::Provenance {
            version: "0".into(),
            date: "today".into(),
            command_line: "cosim study".into(),
        };
        let files = super::write_report(&small_results(), dir.path(), &about).unwrap();
        let page = std::fs::read_to_string(&files.html).unwrap();
        // Impact, deflection and tire histories, deflection and moment along the span, side
        // studies.
        assert_eq!(page.matches("<svg ").count(), 5, "every plot inline");
        assert!(
            page.contains("<title>two-way: mean: 64.37 km/h, "),
            "hover values"
        );
        assert!(!page.contains("<script"), "no script");
        let links = page.matches("http").count();
        let namespaces = page.matches("http://www.w3.org/2000/svg").count();
        assert_eq!(
            links, namespaces,
            "nothing fetched: only the SVG namespace names a URL"
        );
        // Element ids are unique across the inline figures (clip paths, areas, legends).
        let mut ids: Vec<&str> = page
            .match_indices(" id=\"")
            .map(|(i, _)| {
                let rest = &page[i + 5..];
                &rest[..rest.find('"').unwrap()]
            })
            .collect();
        let all = ids.len();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), all, "duplicate ids");
    }

    use crate::analysis::CaseMetrics;
    use crate::plan::truck_case;
    use crate::results::{CaseOutcome, RunInfo, SideStudy, StudyResults, Trace};
    use crate::static_reference::StaticReference;
    use crate::{Coupling, StudyConfig};

    /// Study results of the default configuration's shape with made-up numbers, for the
    /// report's own tests (no FMU runs).
    pub(crate) fn small_results() -> StudyResults {
        let mut config = StudyConfig::default();
        config.road.realizations = 2;
        let static_w = 0.012;
        let mut cases = Vec::new();
        for (c, &coupling) in Coupling::ALL.iter().enumerate() {
            for &speed in &config.speeds_mph {
                for seed in config.seeds() {
                    // Any plan gives the metrics their column; peak-load has no truck case.
                    let plan = truck_case(&config, Coupling::TwoWay, speed, seed).unwrap();
                    let mut metrics =
                        CaseMetrics::new(&plan, &["bridge.w_mon".to_owned()], config.span())
                            .unwrap();
                    let impact = 0.05 * (c + 1) as f64 + 0.002 * speed + 0.01 * seed as f64;
                    metrics.observe(1.0, &[static_w * (1.0 + impact)]);
                    cases.push(CaseOutcome {
                        name: format!("{coupling}_{speed}mph_seed{seed}"),
                        coupling: Some(coupling),
                        speed_mph: speed,
                        seed: Some(seed),
                        metrics,
                    });
                }
            }
        }
        let trace = |speed: f64| {
            let time: Vec<f64> = (0..60).map(|k| k as f64 * 0.05).collect();
            Trace {
                case: format!("two-way-{speed}"),
                coupling: Coupling::TwoWay,
                speed_mph: speed,
                front_position: time.iter().map(|t| t * speed * 0.447).collect(),
                deflection: time.iter().map(|t| static_w * (t * 2.0).sin()).collect(),
                tire: (0..3)
                    .map(|a| {
                        time.iter()
                            .map(|t| 1e4 * (a + 1) as f64 * (1.0 + 0.1 * (9.0 * t).sin()))
                            .collect()
                    })
                    .collect(),
                moment: time.iter().map(|t| 1e6 * (t * 2.0).sin()).collect(),
                time,
            }
        };
        let side = |title: &str, scale: f64| SideStudy {
            title: title.to_owned(),
            static_deflection: 0.001 * scale,
            maxima: config
                .speeds_mph
                .iter()
                .map(|&v| (v, 0.001 * scale * (1.0 + v / 1000.0)))
                .collect(),
        };
        StudyResults {
            static_reference: StaticReference {
                deflection: static_w,
                front_at: 5.0,
            },
            static_effects: Vec::new(),
            crawl_deflection: None,
            vehicle_crawl: Vec::new(),
            cases,
            side_studies: vec![side("one load", 1.0), side("two loads", 2.0)],
            d1_sensitivity: Vec::new(),
            traces: vec![trace(40.0), trace(65.0)],
            wall_seconds: 1.0,
            simulated_seconds: 10.0,
            deck_frequencies_hz: vec![3.6],
            truck_frequencies_hz: vec![2.0],
            vehicle: config.vehicle.model().unwrap(),
            run: RunInfo {
                ssp: false,
                side_studies: true,
            },
            tire_damping: None,
            fe_companion: None,
            config,
        }
    }
}
