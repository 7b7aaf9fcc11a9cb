//! A study on disk, so its cases can run anywhere and in any order: the plan's manifest and
//! one result record per case.
//!
//! `cosim study --plan DIR` writes `DIR/manifest.json` ([`Manifest`]) beside the cases'
//! SSD files (`DIR/ssp/<case>.ssd`, sharing the FMUs of `DIR/ssp/resources/`); running a case
//! writes `DIR/records/<case>.json` ([`CaseRecord`]); `cosim study --collect DIR` reads the
//! records back into the same results a local run assembles. Both are JSON; every number is
//! written in its shortest text that reads back to the same `f64` (`NaN` and infinities as
//! the strings `"NaN"`, `"inf"`, `"-inf"`), so a collected study equals a local one bit for
//! bit.
//!
//! A record is written once: to a temporary file in `records/`, then linked to its name,
//! which fails if the name exists. Two attempts at one case (a worker presumed dead that was
//! not) therefore leave one record, the first complete one, and a reader never sees half a
//! record.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::analysis::CaseMetrics;
use crate::results::Trace;

/// `format` of a manifest this version reads and writes.
pub const MANIFEST_FORMAT: &str = "bridge-cosim study manifest 2";
/// `format` of a case record this version reads and writes.
pub const RECORD_FORMAT: &str = "bridge-cosim case record 1";
/// The manifest's file name in a plan folder.
pub const MANIFEST: &str = "manifest.json";
/// The folder of the cases' SSD files in a plan folder (their FMUs in `ssp/resources/`).
pub const SSP_DIR: &str = "ssp";
/// The folder of the FMUs under [`SSP_DIR`], as the SSDs name it.
pub const RESOURCES: &str = "resources";
/// The folder of the case records in a plan folder.
pub const RECORDS_DIR: &str = "records";

/// Why a manifest or record could not be read or written; each names the file.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// Reading or writing failed.
    #[error("{}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        #[source]
        cause: std::io::Error,
    },
    /// The file is not a manifest or record of this version.
    #[error("{}: {reason}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
}

/// What a plan folder holds: the study that was planned, resolved, and every case in it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// [`MANIFEST_FORMAT`].
    pub format: String,
    /// Version of `cosim` that planned it.
    pub version: String,
    /// The command line that planned it, as typed (for the reader).
    pub command_line: String,
    /// Options of the iterative coupling the cases run with.
    pub iterative: orchestrator::master::IterativeOptions,
    /// Whether the cases pass input derivatives to the units that interpolate.
    pub input_derivatives: bool,
    /// One part per bridge (`--bridge both` plans the plate's and the FE deck's cases).
    pub parts: Vec<ManifestPart>,
}

/// The cases of one bridge and the configuration they were planned from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ManifestPart {
    /// The resolved configuration (every key; a study file's paths made absolute), from
    /// which `--run-case` builds a dependent case and `--collect` assembles the results.
    pub config: crate::StudyConfig,
    /// Span of the deck (m): a wheel's peak forces count while it is on the deck.
    pub deck_span: f64,
    /// The cases, in the order the results list them.
    pub cases: Vec<CaseEntry>,
}

/// One case of a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseEntry {
    /// The case's name, unique in the plan (also its SSD's and record's file name).
    pub id: String,
    /// `truck`, `crawl`, `side<k>` (the k-th constant-load side study, from 1) or
    /// `d1-sensitivity`.
    pub kind: String,
    /// `two-way`, `one-way` or `peak-load`; none for a constant-load case.
    pub coupling: Option<String>,
    /// Speed (mph).
    pub speed_mph: f64,
    /// Road seed, for a case with a road or derived from one.
    pub seed: Option<u32>,
    /// Stop time (s).
    pub stop_time: f64,
    /// Communication step (s).
    pub step: f64,
    /// The case's SSD, relative to the plan folder. A dependent case's SSD is written when
    /// it runs, from its dependency's record.
    pub ssd: String,
    /// What the run reduces: the recorded variables (`component.variable`), from which the
    /// record's metrics come.
    pub record: Vec<String>,
    /// Keep a decimated history in the record (the report plots it).
    pub history: bool,
    /// The case whose record this one needs before it can be built, if any.
    pub depends_on: Option<Dependency>,
}

/// A case built from another's result.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Dependency {
    /// The case whose record is needed.
    pub case: String,
    /// What is taken from it: `peak_axle_tire` (each axle's peak tire force, the
    /// dissertation's peak-load method).
    pub takes: String,
}

impl Manifest {
    /// The entry of case `id` and the part it belongs to.
    pub fn case(&self, id: &str) -> Option<(&ManifestPart, &CaseEntry)> {
        self.parts
            .iter()
            .find_map(|p| p.cases.iter().find(|c| c.id == id).map(|c| (p, c)))
    }

    /// Every case, in order.
    pub fn cases(&self) -> impl Iterator<Item = &CaseEntry> {
        self.parts.iter().flat_map(|p| &p.cases)
    }
}

/// What running one case produced: the metrics the study needs, optionally a history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseRecord {
    /// [`RECORD_FORMAT`].
    pub format: String,
    /// The case.
    pub id: String,
    /// The reduction of its history.
    pub metrics: CaseMetrics,
    /// The decimated history, if the manifest asked for it.
    pub history: Option<Trace>,
    /// Wall time of the run (s), for the reader; the results do not depend on it.
    pub wall_seconds: f64,
}

/// `path` is not what it should be, for `reason`.
fn invalid(path: &Path, reason: impl std::fmt::Display) -> RecordError {
    RecordError::Invalid {
        path: path.to_owned(),
        reason: reason.to_string(),
    }
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> RecordError + '_ {
    move |cause| RecordError::Io {
        path: path.to_owned(),
        cause,
    }
}

/// Largest manifest or record read: far beyond any study's (a record with a full history
/// is a few MB), far below what could exhaust memory.
pub const MAX_JSON_BYTES: u64 = 256 << 20;

fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, RecordError> {
    let cap = orchestrator::fmu::ByteSize(MAX_JSON_BYTES);
    let text = orchestrator::confine::read_text_capped(
        path,
        cap,
        "(no option: a manifest or record is never this large)",
    )
    .map_err(|e| invalid(path, e))?;
    serde_json::from_str(&text).map_err(|e| invalid(path, e))
}

fn json(value: &impl Serialize, path: &Path, pretty: bool) -> Result<String, RecordError> {
    let text = if pretty {
        serde_json::to_string_pretty(value)
    } else {
        serde_json::to_string(value)
    };
    text.map_err(|e| invalid(path, e))
}

/// Give `file` (a new temporary file, private) the permissions of a file written normally,
/// readable by all: the workers of a cluster may run as other users.
pub(crate) fn readable_by_all(file: &std::fs::File) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        file.set_permissions(std::fs::Permissions::from_mode(0o644))?;
    }
    #[cfg(not(unix))]
    let _ = file;
    Ok(())
}

/// `text` in a new temporary file in `dir`, readable by all, to be renamed or linked to
/// `path`.
fn temporary(dir: &Path, path: &Path, text: &str) -> Result<tempfile::NamedTempFile, RecordError> {
    let mut file = tempfile::NamedTempFile::new_in(dir).map_err(io(path))?;
    std::io::Write::write_all(&mut file, text.as_bytes()).map_err(io(path))?;
    readable_by_all(file.as_file()).map_err(io(path))?;
    Ok(file)
}

/// Read `DIR/manifest.json`.
pub fn read_manifest(dir: &Path) -> Result<Manifest, RecordError> {
    let path = dir.join(MANIFEST);
    let manifest: Manifest = read_json(&path)?;
    check_names(&manifest, dir).map_err(|reason| invalid(&path, reason))?;
    if manifest.format != MANIFEST_FORMAT {
        let reason = format!(
            "format {:?}, this cosim reads {MANIFEST_FORMAT:?}",
            manifest.format
        );
        return Err(invalid(&path, reason));
    }
    Ok(manifest)
}

/// The names a manifest gives files below its plan folder: a case `id` is one plain file
/// name (records and histories are named by it), an `ssd` a plain relative path (no
/// absolute path, no `..`), a dependency names a case of the manifest. So `--run-case` and
/// `--collect` never read or write outside the plan folder whatever the manifest says.
fn check_names(manifest: &Manifest, dir: &Path) -> Result<(), String> {
    use orchestrator::confine::plain_relative;
    let cases: Vec<&CaseEntry> = manifest.parts.iter().flat_map(|p| &p.cases).collect();
    let ids: std::collections::HashSet<&str> = cases.iter().map(|c| c.id.as_str()).collect();
    for case in &cases {
        plain_relative("case id", &case.id, dir).map_err(|e| e.to_string())?;
        if case.id.contains('/') {
            return Err(format!(
                "case id {:?} holds a '/': it names files, so it must be one plain name",
                case.id
            ));
        }
        plain_relative(&format!("ssd of case {}", case.id), &case.ssd, dir)
            .map_err(|e| e.to_string())?;
        if let Some(dependency) = &case.depends_on
            && !ids.contains(dependency.case.as_str())
        {
            return Err(format!(
                "case {} depends on {:?}, which the manifest does not list",
                case.id, dependency.case
            ));
        }
    }
    Ok(())
}

/// Write `DIR/manifest.json` (through a temporary file, renamed).
pub fn write_manifest(dir: &Path, manifest: &Manifest) -> Result<PathBuf, RecordError> {
    let path = dir.join(MANIFEST);
    let file = temporary(dir, &path, &json(manifest, &path, true)?)?;
    file.persist(&path).map_err(|e| io(&path)(e.error))?;
    Ok(path)
}

/// Where case `id`'s record lies in the plan folder `dir`.
pub fn record_path(dir: &Path, id: &str) -> PathBuf {
    dir.join(RECORDS_DIR).join(format!("{id}.json"))
}

/// The record of case `id`, if it has one.
pub fn read_record(dir: &Path, id: &str) -> Result<Option<CaseRecord>, RecordError> {
    let path = record_path(dir, id);
    if !path.is_file() {
        return Ok(None);
    }
    let record: CaseRecord = read_json(&path)?;
    if record.format != RECORD_FORMAT || record.id != id {
        let (format, case) = (&record.format, &record.id);
        let reason =
            format!("not the {RECORD_FORMAT:?} of case {id} (format {format:?}, case {case:?})");
        return Err(invalid(&path, reason));
    }
    Ok(Some(record))
}

/// Write `record` once: `Ok(true)` if this call wrote it, `Ok(false)` if the case already
/// had a record (which is kept as it is).
pub fn write_record(dir: &Path, record: &CaseRecord) -> Result<bool, RecordError> {
    let path = record_path(dir, &record.id);
    let folder = dir.join(RECORDS_DIR);
    // The id names the file, and `records/` is never reached through a link.
    orchestrator::confine::plain_relative("case id", &record.id, dir)
        .map_err(|e| invalid(&path, e))?;
    if record.id.contains('/') {
        return Err(invalid(
            &path,
            format!("case id {:?} holds a '/'", record.id),
        ));
    }
    orchestrator::confine::create_dir_below(dir, Path::new(RECORDS_DIR))
        .map_err(|e| invalid(&path, e))?;
    // Compact: a study has many records.
    let file = temporary(&folder, &path, &json(record, &path, false)?)?;
    file.as_file().sync_all().map_err(io(&path))?;
    // A hard link fails if the name exists: the first complete record stays.
    match std::fs::hard_link(file.path(), &path) {
        Ok(()) => Ok(true),
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Ok(false),
        Err(e) => Err(io(&path)(e)),
    }
}

/// An `f64` as a JSON number, or `"NaN"`, `"inf"`, `"-inf"`, which JSON has no number for.
pub(crate) mod real {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    #[serde(untagged)]
    pub(super) enum Real {
        Number(f64),
        Text(String),
    }

    pub(super) fn to(v: f64) -> Real {
        if v.is_finite() {
            Real::Number(v)
        } else if v.is_nan() {
            Real::Text("NaN".into())
        } else if v > 0.0 {
            Real::Text("inf".into())
        } else {
            Real::Text("-inf".into())
        }
    }

    pub(super) fn from<E: serde::de::Error>(r: Real) -> Result<f64, E> {
        match r {
            Real::Number(v) => Ok(v),
            Real::Text(t) => match t.as_str() {
                "NaN" => Ok(f64::NAN),
                "inf" => Ok(f64::INFINITY),
                "-inf" => Ok(f64::NEG_INFINITY),
                other => Err(E::custom(format!("{other:?} is not a number"))),
            },
        }
    }

    pub(crate) fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        to(*v).serialize(s)
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        from(Real::deserialize(d)?)
    }
}

/// A list of `f64` as [`real`] writes each.
pub(crate) mod reals {
    use super::real::{Real, from, to};
    use serde::{Deserialize, Deserializer, Serializer};

    pub(crate) fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|&x| to(x)))
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        Vec::<Real>::deserialize(d)?.into_iter().map(from).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::truck_case;
    use crate::{Coupling, StudyConfig};

    fn record(id: &str) -> CaseRecord {
        let plan = truck_case(&StudyConfig::default(), Coupling::OneWay, 40.0, 1).unwrap();
        let mut metrics = CaseMetrics::new(&plan, &plan.record, 30.0).unwrap();
        // Every wheel before the deck (x = −1 m), so no peak force counts.
        let mut row = vec![-1.0; plan.record.len()];
        row[0] = 0.1 + 0.2; // 0.30000000000000004: not the shortest decimal of 0.3
        metrics.observe(1.0 / 3.0, &row);
        CaseRecord {
            format: RECORD_FORMAT.into(),
            id: id.into(),
            metrics,
            history: Some(Trace {
                case: id.into(),
                coupling: Coupling::TwoWay,
                speed_mph: 40.0,
                time: vec![0.0, std::f64::consts::PI],
                front_position: vec![-50.0, 1e-300],
                deflection: vec![f64::MIN_POSITIVE, 6.02e23],
                tire: vec![vec![1.0]; 3],
                moment: vec![2.0; 3],
            }),
            wall_seconds: 0.5,
        }
    }

    #[test]
    fn a_record_reads_back_bit_for_bit_nan_included() {
        let dir = tempfile::tempdir().unwrap();
        let written = record("one-way_40mph_seed1");
        // Off the deck: the peaks stay NaN, which JSON has no number for.
        assert!(written.metrics.peak_tire[0].is_nan());
        assert!(write_record(dir.path(), &written).unwrap());
        let read = read_record(dir.path(), "one-way_40mph_seed1")
            .unwrap()
            .unwrap();
        assert_eq!(
            read.metrics.max_deflection.to_bits(),
            written.metrics.max_deflection.to_bits()
        );
        assert!(read.metrics.peak_tire.iter().all(|v| v.is_nan()));
        assert_eq!(read.history, written.history);
        assert_eq!(read.metrics.time_of_max, 1.0 / 3.0);
        assert_eq!(read_record(dir.path(), "absent").unwrap(), None);
    }

    #[test]
    fn a_case_is_recorded_once() {
        let dir = tempfile::tempdir().unwrap();
        let first = record("c");
        let mut second = record("c");
        second.wall_seconds = 9.0;
        assert!(write_record(dir.path(), &first).unwrap());
        assert!(!write_record(dir.path(), &second).unwrap());
        let kept = read_record(dir.path(), "c").unwrap().unwrap();
        assert_eq!(kept.wall_seconds, 0.5, "the first record stays");
        // No temporary file is left behind.
        let files = std::fs::read_dir(dir.path().join(RECORDS_DIR))
            .unwrap()
            .count();
        assert_eq!(files, 1);
        // A record under another case's name is refused.
        std::fs::copy(record_path(dir.path(), "c"), record_path(dir.path(), "d")).unwrap();
        let err = read_record(dir.path(), "d").unwrap_err().to_string();
        assert!(err.contains("of case d"), "{err}");
    }

    fn manifest_with(id: &str, ssd: &str) -> Manifest {
        let plan = truck_case(&StudyConfig::default(), Coupling::OneWay, 40.0, 1).unwrap();
        Manifest {
            format: MANIFEST_FORMAT.into(),
            version: "test".into(),
            command_line: String::new(),
            iterative: Default::default(),
            input_derivatives: false,
            parts: vec![ManifestPart {
                config: StudyConfig::default(),
                deck_span: 30.0,
                cases: vec![CaseEntry {
                    id: id.into(),
                    kind: "truck".into(),
                    coupling: None,
                    speed_mph: 40.0,
                    seed: None,
                    stop_time: 1.0,
                    step: 1e-3,
                    ssd: ssd.into(),
                    record: plan.record.clone(),
                    history: false,
                    depends_on: None,
                }],
            }],
        }
    }

    #[test]
    fn a_manifest_naming_files_outside_its_folder_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        write_manifest(dir.path(), &manifest_with("c", "ssp/c.ssd")).unwrap();
        read_manifest(dir.path()).unwrap();
        for (id, ssd, says) in [
            ("/tmp/evil", "ssp/c.ssd", "absolute"),
            ("../evil", "ssp/c.ssd", ".."),
            ("a/b", "ssp/c.ssd", "'/'"),
            ("c", "../outside.ssd", ".."),
            ("c", "/etc/outside.ssd", "absolute"),
        ] {
            write_manifest(dir.path(), &manifest_with(id, ssd)).unwrap();
            let error = read_manifest(dir.path()).unwrap_err().to_string();
            assert!(error.contains(says), "{id} {ssd}: {error}");
        }
        let error = write_record(dir.path(), &record("../escaped"))
            .unwrap_err()
            .to_string();
        assert!(error.contains(".."), "{error}");
        assert!(!dir.path().join("escaped.json").exists());
    }

    #[cfg(unix)]
    #[test]
    fn records_are_never_written_through_a_link() {
        let dir = tempfile::tempdir().unwrap();
        let outside = tempfile::tempdir().unwrap();
        std::os::unix::fs::symlink(outside.path(), dir.path().join(RECORDS_DIR)).unwrap();
        let error = write_record(dir.path(), &record("c"))
            .unwrap_err()
            .to_string();
        assert!(error.contains("symbolic link"), "{error}");
        assert_eq!(std::fs::read_dir(outside.path()).unwrap().count(), 0);
    }

    #[test]
    fn a_manifest_that_is_no_regular_file_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join(MANIFEST)).unwrap();
        let error = read_manifest(dir.path()).unwrap_err().to_string();
        assert!(error.contains("not a regular file"), "{error}");
    }
}
