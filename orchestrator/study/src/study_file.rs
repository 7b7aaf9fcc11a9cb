//! The study file: a user's own bridge, vehicle and road as TOML (`cosim study --config`).
//!
//! One rule of precedence: **embedded defaults < study file < command line**. The file sets
//! any subset of the keys of [`write_defaults`] (which writes them all, each with its
//! meaning, unit and range); an option typed on the command line overrides the file's key.
//! Lengths follow the command line's rule ([`crate::units::LENGTH_RULE`]): a string with a
//! unit (`"112.5ft"`, `"34.29m"`, `"6.96in"`) or a bare number in metres; every other value
//! is SI (N·m, kg/m³, N/m, N·s/m, s), speeds in mph.
//!
//! Errors name the file and line: an unknown key (`deny_unknown_fields`, the line of the key),
//! a value of the wrong type, a key of another `kind` (`bridge.ei` on a plate), and, after the
//! command-line overrides are applied, every range check of [`StudyConfig::validate`] whose
//! option came from the file ([`Loaded::locate`]): `my.toml:12: bridge.span = "1e9m": …`.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::config::{Bridge, StudyError, Vehicle};
use crate::units::parse_length;
use crate::{Coupling, StudyConfig};

/// A study file that cannot be used, with where.
#[derive(Debug, thiserror::Error)]
pub enum StudyFileError {
    /// The file could not be read.
    #[error("reading the study file {}: {cause}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The OS error.
        cause: std::io::Error,
    },
    /// Something at a line of the file is wrong.
    #[error("{}:{line}: {message}", path.display())]
    At {
        /// The file.
        path: PathBuf,
        /// Line (from 1).
        line: usize,
        /// What is wrong, naming the key.
        message: String,
    },
}

/// A length as the file gives it: a number (metres) or a string with a unit.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Length(f64);

impl<'de> Deserialize<'de> for Length {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Number(f64),
            Text(String),
        }
        match Raw::deserialize(d)? {
            Raw::Number(v) => Ok(Length(v)),
            Raw::Text(t) => parse_length(&t)
                .map(Length)
                .map_err(serde::de::Error::custom),
        }
    }
}

type S<T> = Option<Spanned<T>>;

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileToml {
    speeds: S<Vec<f64>>,
    couplings: S<Vec<String>>,
    step: S<f64>,
    algorithm: S<String>,
    lateral_offset: S<Length>,
    percentile: S<f64>,
    crawl_speed: S<f64>,
    side_studies: S<bool>,
    #[serde(default)]
    road: RoadToml,
    #[serde(default)]
    bridge: BridgeToml,
    #[serde(default)]
    vehicle: VehicleToml,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RoadToml {
    roughness: S<f64>,
    iso_class: S<String>,
    method: S<String>,
    spacing: S<Length>,
    detrend: S<bool>,
    realizations: S<u32>,
    first_seed: S<u32>,
    approach: S<Length>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct BridgeToml {
    kind: S<String>,
    span: S<Length>,
    zeta: S<f64>,
    monitor_x: S<Length>,
    // plate and fe
    width: S<Length>,
    thickness: S<Length>,
    density: S<f64>,
    dx: S<f64>,
    dy: S<f64>,
    h_torsion: S<f64>,
    d1: S<f64>,
    monitor_y: S<Length>,
    // plate
    modes_m: S<usize>,
    modes_n: S<usize>,
    // fe
    model: S<String>,
    nx: S<usize>,
    ny: S<usize>,
    girders: S<usize>,
    girder_width: S<Length>,
    girder_height: S<Length>,
    diaphragms: S<usize>,
    diaphragm_width: S<Length>,
    diaphragm_height: S<Length>,
    youngs_modulus: S<f64>,
    poisson: S<f64>,
    // fe and beam
    modes: S<usize>,
    // beam
    ei: S<f64>,
    mass: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleToml {
    kind: S<String>,
    tire_damping: S<f64>,
    // hs20
    coupling: S<String>,
    friction_law: S<String>,
    // vehicle
    preset: S<String>,
    axles: S<usize>,
    m_body: S<f64>,
    i_pitch: S<f64>,
    i_roll: S<f64>,
    axle_x: S<Vec<Length>>,
    track: S<Vec<Length>>,
    m_axle: S<Vec<f64>>,
    k_susp: S<Vec<f64>>,
    c_susp: S<Vec<f64>>,
    k_tire: S<Vec<f64>>,
    c_tire: S<Vec<f64>>,
}

/// Run settings a study file may give besides the configuration.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FileSettings {
    /// `algorithm`: a coupling algorithm of the master's registry.
    pub algorithm: Option<String>,
    /// `side_studies`: run the side studies (default true).
    pub side_studies: Option<bool>,
}

/// A study file read and applied to the embedded defaults.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The file.
    pub path: PathBuf,
    /// The defaults with the file's keys applied.
    pub config: StudyConfig,
    /// Run settings of the file.
    pub settings: FileSettings,
    /// Every key given: its dotted name → (line, value as written).
    keys: BTreeMap<String, (usize, String)>,
}

/// The study file's key of each command-line option name that [`StudyConfig::validate`]
/// reports (the file's words for the same check).
const OPTION_KEYS: &[(&str, &str)] = &[
    ("--speeds", "speeds"),
    ("--couplings", "couplings"),
    ("--step", "step"),
    ("--lateral-offset", "lateral_offset"),
    ("--percentile", "percentile"),
    ("crawl speed", "crawl_speed"),
    ("--roughness", "road.roughness"),
    ("--iso-class", "road.iso_class"),
    ("--road-method", "road.method"),
    ("--road-spacing", "road.spacing"),
    ("--realizations", "road.realizations"),
    ("--first-seed", "road.first_seed"),
    ("--approach", "road.approach"),
    ("--span", "bridge.span"),
    ("--width", "bridge.width"),
    ("--thickness", "bridge.thickness"),
    ("--rho", "bridge.density"),
    ("--dx", "bridge.dx"),
    ("--dy", "bridge.dy"),
    ("--h-torsion", "bridge.h_torsion"),
    ("--d1", "bridge.d1"),
    ("--zeta", "bridge.zeta"),
    ("--modes-m", "bridge.modes_m"),
    ("--modes-n", "bridge.modes_n"),
    ("--fe-model", "bridge.model"),
    ("--fe-nx", "bridge.nx"),
    ("--fe-ny", "bridge.ny"),
    ("--fe-modes", "bridge.modes"),
    ("bridge.modes", "bridge.modes"),
    ("bridge.ei", "bridge.ei"),
    ("bridge.mass", "bridge.mass"),
    ("bridge.monitor_x", "bridge.monitor_x"),
    ("bridge.monitor_y", "bridge.monitor_y"),
    ("bridge.girders", "bridge.girders"),
    ("bridge.girder_width", "bridge.girder_width"),
    ("bridge.girder_height", "bridge.girder_height"),
    ("bridge.diaphragms", "bridge.diaphragms"),
    ("bridge.diaphragm_width", "bridge.diaphragm_width"),
    ("bridge.diaphragm_height", "bridge.diaphragm_height"),
    ("bridge.youngs_modulus", "bridge.youngs_modulus"),
    ("bridge.poisson", "bridge.poisson"),
    ("--tire-damping", "vehicle.tire_damping"),
];

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The `[section]` whose body holds byte `offset` (empty at the top level).
fn section_at(text: &str, offset: usize) -> String {
    text[..offset.min(text.len())]
        .lines()
        .rev()
        .find_map(|l| {
            let t = l.trim();
            (t.starts_with('[') && t.ends_with(']'))
                .then(|| t.trim_matches(|c| c == '[' || c == ']').trim().to_owned())
        })
        .unwrap_or_default()
}

struct Reader<'a> {
    path: &'a Path,
    text: &'a str,
    keys: BTreeMap<String, (usize, String)>,
}

impl Reader<'_> {
    fn error(&self, span: Range<usize>, message: String) -> StudyFileError {
        StudyFileError::At {
            path: self.path.to_owned(),
            line: line_of(self.text, span.start),
            message,
        }
    }

    /// Record `key` and return its value.
    fn take<T>(&mut self, key: &str, value: S<T>) -> Option<(T, Range<usize>)> {
        let v = value?;
        let span = v.span();
        let raw = self.text.get(span.clone()).unwrap_or("").trim().to_owned();
        self.keys
            .insert(key.to_owned(), (line_of(self.text, span.start), raw));
        Some((v.into_inner(), span))
    }

    fn set<T>(&mut self, key: &str, value: S<T>, target: &mut T) {
        if let Some((v, _)) = self.take(key, value) {
            *target = v;
        }
    }

    /// A key that belongs to another kind is an error naming it.
    fn refuse<T>(
        &self,
        key: &str,
        value: &S<T>,
        kinds: &str,
        kind: &str,
    ) -> Result<(), StudyFileError> {
        match value {
            Some(v) => Err(self.error(
                v.span(),
                format!("{key} is a key of kind = {kinds}, not of kind = \"{kind}\""),
            )),
            None => Ok(()),
        }
    }
}

/// Read `path` and apply it to the embedded defaults.
///
/// # Errors
/// The file cannot be read, or a key is unknown, of the wrong type or of another kind
/// (naming the file, line and key). Ranges are checked later, by [`StudyConfig::validate`]
/// after the command line's overrides, and located with [`Loaded::locate`].
pub fn load(path: &Path) -> Result<Loaded, StudyFileError> {
    // A regular file of at most MAX_STUDY_FILE_BYTES: `--config /dev/zero` or a 100 MB
    // file is refused before it is read, not after it took gigabytes.
    let cap = orchestrator::fmu::ByteSize(MAX_STUDY_FILE_BYTES);
    let text =
        orchestrator::confine::read_text_capped(path, cap, "no option: a study file is a few KiB")
            .map_err(|e| StudyFileError::Read {
                path: path.to_owned(),
                cause: std::io::Error::other(e),
            })?;
    parse(path, &text)
}

/// Largest study file read (a study file is a few KiB; a thousand times that is a mistake
/// or an attack).
pub const MAX_STUDY_FILE_BYTES: u64 = 4 << 20;

/// [`load`] of `text` read from `path`.
///
/// # Errors
/// As [`load`].
pub fn parse(path: &Path, text: &str) -> Result<Loaded, StudyFileError> {
    let file: FileToml = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        let section = section_at(text, span.start);
        let mut message = e.message().trim().to_owned();
        if let Some(rest) = message.strip_prefix("unknown field `") {
            let name = rest.split('`').next().unwrap_or_default();
            let key = if section.is_empty() {
                name.to_owned()
            } else {
                format!("{section}.{name}")
            };
            let expected = rest.split_once(", expected ").map(|(_, e)| e).unwrap_or("");
            message = format!("unknown key {key} (expected {expected})");
        } else if !section.is_empty() {
            message = format!("[{section}]: {message}");
        }
        StudyFileError::At {
            path: path.to_owned(),
            line: line_of(text, span.start),
            message,
        }
    })?;
    let mut r = Reader {
        path,
        text,
        keys: BTreeMap::new(),
    };
    let mut c = StudyConfig::default();
    let mut settings = FileSettings::default();
    top_level(&mut r, file.speeds, file.couplings, &mut c)?;
    r.set("step", file.step, &mut c.step);
    settings.algorithm = r.take("algorithm", file.algorithm).map(|v| v.0);
    if let Some((Length(v), _)) = r.take("lateral_offset", file.lateral_offset) {
        c.lateral_offset = v;
    }
    r.set("percentile", file.percentile, &mut c.percentile);
    r.set("crawl_speed", file.crawl_speed, &mut c.crawl_mph);
    settings.side_studies = r.take("side_studies", file.side_studies).map(|v| v.0);
    road(&mut r, file.road, &mut c)?;
    bridge(&mut r, file.bridge, &mut c)?;
    vehicle(&mut r, file.vehicle, &mut c)?;
    Ok(Loaded {
        path: path.to_owned(),
        config: c,
        settings,
        keys: r.keys,
    })
}

fn top_level(
    r: &mut Reader<'_>,
    speeds: S<Vec<f64>>,
    couplings: S<Vec<String>>,
    c: &mut StudyConfig,
) -> Result<(), StudyFileError> {
    r.set("speeds", speeds, &mut c.speeds_mph);
    if let Some((names, span)) = r.take("couplings", couplings) {
        let mut list = Vec::new();
        for name in names {
            list.push(
                name.parse::<Coupling>()
                    .map_err(|e| r.error(span.clone(), format!("couplings: {e}")))?,
            );
        }
        list.sort();
        list.dedup();
        c.couplings = list;
    }
    Ok(())
}

fn road(r: &mut Reader<'_>, t: RoadToml, c: &mut StudyConfig) -> Result<(), StudyFileError> {
    if let (Some(a), Some(_)) = (&t.roughness, &t.iso_class) {
        return Err(r.error(
            a.span(),
            "road.roughness and road.iso_class both given: give one (the class sets A)".into(),
        ));
    }
    r.set("road.roughness", t.roughness, &mut c.road.roughness);
    if let Some((class, span)) = r.take("road.iso_class", t.iso_class) {
        let letters = ["A", "B", "C", "D", "E", "F", "G", "H"];
        let k = letters
            .iter()
            .position(|l| l.eq_ignore_ascii_case(class.trim()))
            .ok_or_else(|| {
                r.error(
                    span,
                    format!("road.iso_class = {class:?}: must be one of \"A\" to \"H\" (ISO 8608)"),
                )
            })?;
        c.road.iso_class = k as i32 + 1;
    }
    if let Some((method, span)) = r.take("road.method", t.method) {
        c.road.method = match method.as_str() {
            "filter" => 1,
            "spectral" => 2,
            other => {
                return Err(r.error(
                    span,
                    format!(
                        "road.method = {other:?}: must be \"filter\" (the dissertation's \
                         recursive filter) or \"spectral\""
                    ),
                ));
            }
        };
    }
    if let Some((Length(v), _)) = r.take("road.spacing", t.spacing) {
        c.road.spacing = v;
    }
    r.set("road.detrend", t.detrend, &mut c.road.detrend);
    let first = r
        .take("road.first_seed", t.first_seed)
        .map(|v| v.0)
        .unwrap_or(1);
    let n = r
        .take("road.realizations", t.realizations)
        .map(|v| v.0)
        .unwrap_or(c.seeds.len() as u32);
    c.seeds = (0..n).map(|k| first.saturating_add(k)).collect();
    if let Some((Length(v), _)) = r.take("road.approach", t.approach) {
        c.approach = v;
    }
    Ok(())
}

fn bridge(
    r: &mut Reader<'_>,
    mut t: BridgeToml,
    c: &mut StudyConfig,
) -> Result<(), StudyFileError> {
    let kind = match r.take("bridge.kind", t.kind.take()) {
        None => Bridge::Plate,
        Some((k, span)) => match k.as_str() {
            "plate" => Bridge::Plate,
            "fe" => Bridge::Fe,
            "beam" => Bridge::Beam,
            other => {
                return Err(r.error(
                    span,
                    format!("bridge.kind = {other:?}: must be \"plate\", \"fe\" or \"beam\""),
                ));
            }
        },
    };
    c.bridge = kind;
    let name = kind.name();
    if kind == Bridge::Beam {
        let deck = "\"plate\" or \"fe\"";
        r.refuse("bridge.width", &t.width, deck, name)?;
        r.refuse("bridge.thickness", &t.thickness, deck, name)?;
        r.refuse("bridge.density", &t.density, deck, name)?;
        r.refuse("bridge.dx", &t.dx, deck, name)?;
        r.refuse("bridge.dy", &t.dy, deck, name)?;
        r.refuse("bridge.h_torsion", &t.h_torsion, deck, name)?;
        r.refuse("bridge.d1", &t.d1, deck, name)?;
        r.refuse("bridge.monitor_y", &t.monitor_y, deck, name)?;
        r.refuse("bridge.modes_m", &t.modes_m, "\"plate\"", name)?;
        r.refuse("bridge.modes_n", &t.modes_n, "\"plate\"", name)?;
        r.refuse("bridge.model", &t.model, "\"fe\"", name)?;
        r.refuse("bridge.nx", &t.nx, "\"fe\"", name)?;
        r.refuse("bridge.ny", &t.ny, "\"fe\"", name)?;
        refuse_section(r, &t, name)?;
        let b = &mut c.beam;
        if let Some((Length(l), _)) = r.take("bridge.span", t.span) {
            b.l = l;
            b.x_mon = 0.5 * l;
        }
        r.set("bridge.ei", t.ei, &mut b.ei);
        r.set("bridge.mass", t.mass, &mut b.m);
        r.set("bridge.zeta", t.zeta, &mut b.zeta);
        r.set("bridge.modes", t.modes, &mut b.modes);
        if let Some((Length(x), _)) = r.take("bridge.monitor_x", t.monitor_x) {
            b.x_mon = x;
        }
        return Ok(());
    }
    r.refuse("bridge.ei", &t.ei, "\"beam\"", name)?;
    r.refuse("bridge.mass", &t.mass, "\"beam\"", name)?;
    if kind == Bridge::Plate {
        r.refuse("bridge.model", &t.model, "\"fe\"", name)?;
        r.refuse("bridge.nx", &t.nx, "\"fe\"", name)?;
        r.refuse("bridge.ny", &t.ny, "\"fe\"", name)?;
        r.refuse("bridge.modes", &t.modes, "\"fe\" or \"beam\"", name)?;
        refuse_section(r, &t, name)?;
    } else {
        r.refuse("bridge.modes_m", &t.modes_m, "\"plate\"", name)?;
        r.refuse("bridge.modes_n", &t.modes_n, "\"plate\"", name)?;
    }
    let d = &mut c.deck;
    if let Some((Length(a), _)) = r.take("bridge.span", t.span) {
        d.a = a;
        d.x_mon = 0.5 * a;
    }
    for (key, value, target) in [
        ("bridge.width", t.width, &mut d.b),
        ("bridge.thickness", t.thickness, &mut d.h),
    ] {
        if let Some((Length(v), _)) = r.take(key, value) {
            *target = v;
        }
    }
    r.set("bridge.density", t.density, &mut d.rho);
    r.set("bridge.dx", t.dx, &mut d.dx);
    r.set("bridge.dy", t.dy, &mut d.dy);
    r.set("bridge.h_torsion", t.h_torsion, &mut d.h_torsion);
    if let Some((v, _)) = r.take("bridge.d1", t.d1) {
        d.d1 = Some(v);
    }
    r.set("bridge.zeta", t.zeta, &mut d.zeta);
    r.set("bridge.modes_m", t.modes_m, &mut d.modes_m);
    r.set("bridge.modes_n", t.modes_n, &mut d.modes_n);
    for (key, value, target) in [
        ("bridge.monitor_x", t.monitor_x, &mut d.x_mon),
        ("bridge.monitor_y", t.monitor_y, &mut d.y_mon),
    ] {
        if let Some((Length(v), _)) = r.take(key, value) {
            *target = v;
        }
    }
    if let Some((model, span)) = r.take("bridge.model", t.model) {
        c.fe.model = match model.as_str() {
            "plate" => 1,
            "t-beam" => 2,
            other => {
                return Err(r.error(
                    span,
                    format!(
                        "bridge.model = {other:?}: must be \"t-beam\" (slab, girders and \
                         diaphragms) or \"plate\" (orthotropic plate)"
                    ),
                ));
            }
        };
    }
    r.set("bridge.nx", t.nx, &mut c.fe.nx);
    r.set("bridge.ny", t.ny, &mut c.fe.ny);
    r.set("bridge.modes", t.modes, &mut c.fe.modes);
    let s = &mut c.fe.section;
    r.set("bridge.girders", t.girders, &mut s.girders);
    r.set("bridge.diaphragms", t.diaphragms, &mut s.diaphragms);
    for (key, value, target) in [
        (
            "bridge.girder_width",
            t.girder_width,
            &mut s.girder_web_width,
        ),
        (
            "bridge.girder_height",
            t.girder_height,
            &mut s.girder_web_height,
        ),
        (
            "bridge.diaphragm_width",
            t.diaphragm_width,
            &mut s.diaphragm_web_width,
        ),
        (
            "bridge.diaphragm_height",
            t.diaphragm_height,
            &mut s.diaphragm_web_height,
        ),
    ] {
        if let Some((Length(v), _)) = r.take(key, value) {
            *target = v;
        }
    }
    r.set("bridge.youngs_modulus", t.youngs_modulus, &mut s.e);
    r.set("bridge.poisson", t.poisson, &mut s.nu);
    Ok(())
}

/// The T-beam layout's keys belong to kind = "fe".
fn refuse_section(r: &Reader<'_>, t: &BridgeToml, kind: &str) -> Result<(), StudyFileError> {
    let fe = "\"fe\"";
    r.refuse("bridge.girders", &t.girders, fe, kind)?;
    r.refuse("bridge.girder_width", &t.girder_width, fe, kind)?;
    r.refuse("bridge.girder_height", &t.girder_height, fe, kind)?;
    r.refuse("bridge.diaphragms", &t.diaphragms, fe, kind)?;
    r.refuse("bridge.diaphragm_width", &t.diaphragm_width, fe, kind)?;
    r.refuse("bridge.diaphragm_height", &t.diaphragm_height, fe, kind)?;
    r.refuse("bridge.youngs_modulus", &t.youngs_modulus, fe, kind)?;
    r.refuse("bridge.poisson", &t.poisson, fe, kind)
}

fn vehicle(r: &mut Reader<'_>, t: VehicleToml, c: &mut StudyConfig) -> Result<(), StudyFileError> {
    let kind = r.take("vehicle.kind", t.kind);
    let is_unit = match &kind {
        None => false,
        Some((k, span)) => match k.as_str() {
            "hs20" => false,
            "vehicle" => true,
            other => {
                return Err(r.error(
                    span.clone(),
                    format!(
                        "vehicle.kind = {other:?}: must be \"hs20\" (the truck_hs20 unit) or \
                         \"vehicle\" (the vehicle unit: a preset or your parameters)"
                    ),
                ));
            }
        },
    };
    if !is_unit {
        let name = "hs20";
        for (key, span) in [
            ("vehicle.preset", t.preset.as_ref().map(|v| v.span())),
            ("vehicle.axles", t.axles.as_ref().map(|v| v.span())),
            ("vehicle.m_body", t.m_body.as_ref().map(|v| v.span())),
            ("vehicle.i_pitch", t.i_pitch.as_ref().map(|v| v.span())),
            ("vehicle.i_roll", t.i_roll.as_ref().map(|v| v.span())),
            ("vehicle.axle_x", t.axle_x.as_ref().map(|v| v.span())),
            ("vehicle.track", t.track.as_ref().map(|v| v.span())),
            ("vehicle.m_axle", t.m_axle.as_ref().map(|v| v.span())),
            ("vehicle.k_susp", t.k_susp.as_ref().map(|v| v.span())),
            ("vehicle.c_susp", t.c_susp.as_ref().map(|v| v.span())),
            ("vehicle.k_tire", t.k_tire.as_ref().map(|v| v.span())),
            ("vehicle.c_tire", t.c_tire.as_ref().map(|v| v.span())),
        ] {
            if let Some(span) = span {
                return Err(r.error(
                    span,
                    format!("{key} is a key of kind = \"vehicle\", not of kind = \"{name}\""),
                ));
            }
        }
        if let Some((law, span)) = r.take("vehicle.coupling", t.coupling) {
            use truck_model::params::Coupling as C;
            c.truck.coupling = match law.as_str() {
                "pivot" => C::Pivot,
                "lever-ratio" => C::LeverRatio,
                "as-printed" => C::LeverRatioAsPrinted,
                other => {
                    return Err(r.error(
                        span,
                        format!(
                            "vehicle.coupling = {other:?}: must be \"pivot\", \"lever-ratio\" \
                             or \"as-printed\""
                        ),
                    ));
                }
            };
        }
        if let Some((law, span)) = r.take("vehicle.friction_law", t.friction_law) {
            use truck_model::params::FrictionLaw as F;
            c.truck.friction_law = match law.as_str() {
                "elasto-plastic" => F::ElastoPlastic,
                "coulomb" => F::Coulomb,
                other => {
                    return Err(r.error(
                        span,
                        format!(
                            "vehicle.friction_law = {other:?}: must be \"elasto-plastic\" or \
                             \"coulomb\""
                        ),
                    ));
                }
            };
        }
        if let Some((v, _)) = r.take("vehicle.tire_damping", t.tire_damping) {
            c.set_tire_damping(v);
        }
        return Ok(());
    }
    r.refuse("vehicle.coupling", &t.coupling, "\"hs20\"", "vehicle")?;
    r.refuse(
        "vehicle.friction_law",
        &t.friction_law,
        "\"hs20\"",
        "vehicle",
    )?;
    let (name, mut p) = match r.take("vehicle.preset", t.preset) {
        Some((name, span)) => {
            let preset = vehicle::Preset::ALL
                .into_iter()
                .find(|p| p.name() == name)
                .ok_or_else(|| {
                    let names: Vec<&str> = vehicle::Preset::ALL.iter().map(|p| p.name()).collect();
                    r.error(
                        span,
                        format!(
                            "vehicle.preset = {name:?}: no such preset (examples/vehicles/*.ssv: \
                             {})",
                            names.join(", ")
                        ),
                    )
                })?;
            (name, preset.params())
        }
        None => ("custom".to_owned(), blank_vehicle()),
    };
    r.set("vehicle.axles", t.axles, &mut p.axles);
    r.set("vehicle.m_body", t.m_body, &mut p.m_body);
    r.set("vehicle.i_pitch", t.i_pitch, &mut p.i_pitch);
    r.set("vehicle.i_roll", t.i_roll, &mut p.i_roll);
    let axles = p.axles;
    let per_axle = |r: &mut Reader<'_>,
                    key: &str,
                    value: Option<(Vec<f64>, Range<usize>)>,
                    target: &mut [f64; vehicle::AXLES]| {
        if let Some((values, span)) = value {
            if values.len() != axles {
                return Err(r.error(
                    span,
                    format!(
                        "{key} has {} value(s): give one per axle (vehicle.axles = {axles})",
                        values.len()
                    ),
                ));
            }
            target[..axles].copy_from_slice(&values);
        }
        Ok(())
    };
    let lengths = |v: Option<(Vec<Length>, Range<usize>)>| {
        v.map(|(l, s)| (l.iter().map(|x| x.0).collect(), s))
    };
    let axle_x = lengths(r.take("vehicle.axle_x", t.axle_x));
    per_axle(r, "vehicle.axle_x", axle_x, &mut p.axle_x)?;
    let track = lengths(r.take("vehicle.track", t.track));
    per_axle(r, "vehicle.track", track, &mut p.track)?;
    for (key, value, target) in [
        ("vehicle.m_axle", t.m_axle, &mut p.m_axle),
        ("vehicle.k_susp", t.k_susp, &mut p.k_susp),
        ("vehicle.c_susp", t.c_susp, &mut p.c_susp),
        ("vehicle.k_tire", t.k_tire, &mut p.k_tire),
    ] {
        let v = r.take(key, value);
        per_axle(r, key, v, target)?;
    }
    if let (Some(d), Some(_)) = (&t.tire_damping, &t.c_tire) {
        return Err(r.error(
            d.span(),
            "vehicle.tire_damping and vehicle.c_tire both given: give one".into(),
        ));
    }
    let v = r.take("vehicle.c_tire", t.c_tire);
    per_axle(r, "vehicle.c_tire", v, &mut p.c_tire)?;
    let damping = r.take("vehicle.tire_damping", t.tire_damping);
    c.vehicle = Vehicle::Unit {
        name,
        params: Box::new(p),
    };
    if let Some((v, _)) = damping {
        c.set_tire_damping(v);
    }
    Ok(())
}

/// A `vehicle` unit with nothing set (every axle entry 0, tracks 1.8 m): a custom vehicle
/// gives its own values, and the model's checks name the first one missing.
fn blank_vehicle() -> vehicle::VehicleParams {
    vehicle::VehicleParams {
        axles: 1,
        m_body: 0.0,
        i_pitch: 0.0,
        i_roll: 0.0,
        axle_x: [0.0; vehicle::AXLES],
        track: [1.8; vehicle::AXLES],
        m_axle: [0.0; vehicle::AXLES],
        k_susp: [0.0; vehicle::AXLES],
        c_susp: [0.0; vehicle::AXLES],
        k_tire: [0.0; vehicle::AXLES],
        c_tire: [0.0; vehicle::AXLES],
        speed: 0.0,
        x0: 0.0,
        y0: 0.0,
    }
}

impl Loaded {
    /// The file's line and key of a value [`StudyConfig::validate`] refused, when it came
    /// from this file and not from the command line (`overridden` names the options typed).
    pub fn locate(&self, error: &StudyError, overridden: &[&str]) -> Option<StudyFileError> {
        let (key, reason) = match error {
            StudyError::InvalidOption { name, reason, .. } => {
                if overridden.contains(name) {
                    return None;
                }
                let key = OPTION_KEYS.iter().find(|(o, _)| o == name)?.1;
                (key.to_owned(), reason.clone())
            }
            StudyError::InvalidVehicle {
                name,
                value,
                reason,
            } => {
                let base = name.split('[').next().unwrap_or(name);
                let key = format!("vehicle.{}", base.to_ascii_lowercase());
                let at = name.strip_prefix(base).unwrap_or("");
                let which = if at.is_empty() {
                    String::new()
                } else {
                    format!(
                        " (axle {}: {value})",
                        at.trim_matches(|c| c == '[' || c == ']')
                    )
                };
                if !self.keys.contains_key(&key) {
                    // A preset's own value: say which one.
                    let (line, raw) = self.keys.get("vehicle.preset")?;
                    return Some(StudyFileError::At {
                        path: self.path.clone(),
                        line: *line,
                        message: format!("vehicle.preset = {raw}: its {name} = {value} {reason}"),
                    });
                }
                (key, format!("{reason}{which}"))
            }
            _ => return None,
        };
        let (line, raw) = self.keys.get(&key)?;
        Some(StudyFileError::At {
            path: self.path.clone(),
            line: *line,
            message: format!("{key} = {raw}: {reason}"),
        })
    }

    /// Whether the file gives `key` (dotted, `road.roughness`).
    pub fn has(&self, key: &str) -> bool {
        self.keys.contains_key(key)
    }
}

/// `{:?}` of a float: the shortest text that reads back to the same number.
fn num(v: f64) -> String {
    format!("{v:?}")
}

fn length(v: f64) -> String {
    format!("\"{v:?}m\"")
}

fn list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| num(*x)).collect();
    format!("[{}]", items.join(", "))
}

/// The study file of the embedded defaults: every key with its meaning, unit and range;
/// the keys of the other kinds commented out. Read back, it runs the default study exactly.
pub fn write_defaults() -> String {
    let c = StudyConfig::default();
    let d = &c.deck;
    let b = &c.beam;
    let half_car = vehicle::Preset::HalfCar.params();
    let per_axle = |v: &[f64; vehicle::AXLES]| list(&v[..half_car.axles]);
    let per_axle_len = |v: &[f64; vehicle::AXLES]| {
        let items: Vec<String> = v[..half_car.axles].iter().map(|x| length(*x)).collect();
        format!("[{}]", items.join(", "))
    };
    let couplings: Vec<String> = c.couplings.iter().map(|k| format!("\"{k}\"")).collect();
    let mut s = String::new();
    let _ = write!(
        s,
        r#"# cosim study file: the embedded defaults (the dissertation's chapter VII study).
# Run it with `cosim study --config FILE`. Precedence: embedded defaults < this file <
# command-line options (an option typed on the command line overrides the key here).
# Lengths: a string with a unit ("112.5ft", "34.29m", "6.96in", "580mm", "58cm") or a bare
# number in metres. Speeds in mph; every other value SI (N·m, kg/m³, N/m, N·s/m, s).
# A key not listed here is an error naming its line. Delete the keys you do not change.

# Truck speeds (mph), each in [{smin}, {smax}]; one case per speed and road realization.
speeds = {speeds}
# Couplings to run: "two-way" (vehicle–bridge interaction), "one-way" (tire forces of the
# rigid road as moving loads), "peak-load" (the dissertation's method).
couplings = [{couplings}]
# Communication step (s), in [{stmin}, {stmax}].
step = {step}
# Coupling algorithm of the master: "jacobi" (explicit, the default) or "iterative" (see
# `cosim study --help` for its options, given on the command line).
algorithm = "jacobi"
# Lateral offset of the vehicle's centre line from the deck's (length, + left); every wheel
# must stay on the deck.
lateral_offset = {offset}
# Percentile reported over the road realizations, in [0, 100].
percentile = {percentile}
# Speed of the dissertation's "static" crawl (mph), in [{smin}, {smax}].
crawl_speed = {crawl}
# Run the side studies (tables 14 and 15, the D1 sensitivity, the tire-damping runs).
side_studies = true

[road]
# Roughness coefficient A (m³/cycle), in (0, {amax}]: 2e-6 to 8e-6 is a very good road.
roughness = {a}
# Or an ISO 8608 class "A" to "H" instead of roughness (give one of the two):
# iso_class = "C"
# Generation: "filter" (the dissertation's recursive filter) or "spectral".
method = "filter"
# Sample spacing (length), in [0.1mm, 1m].
spacing = {spacing}
# Remove the least-squares line of each generated road.
detrend = {detrend}
# Road realizations per speed, 1 to {rmax}; seeds first_seed, first_seed + 1, …
realizations = {realizations}
# First road seed, 0 to 2147483647.
first_seed = {first_seed}
# Road before the deck where the vehicle starts (length), in [0m, {approach_max}m].
approach = {approach}

[bridge]
# "plate" (bridge_plate, orthotropic Levy plate), "fe" (bridge_fe, finite elements) or
# "beam" (bridge_beam, Euler–Bernoulli beam).
kind = "plate"
# Span between the simply supported ends (length): the plate's a, the beam's L.
span = {span}
# Modal damping ratio of every deck mode, in [0, 1).
zeta = {zeta}
# Monitor point along the span (length, on the span; default mid-span).
monitor_x = {x_mon}
# --- kind = "plate" or "fe" ---
# Deck width b (length), free edges at ±b/2.
width = {width}
# Slab thickness h (length; with density the mass per area).
thickness = {thickness}
# Density ρ (kg/m³), > 0 (the dissertation's slab only; girder webs would add mass).
density = {rho}
# Flexural rigidity along the span Dx (N·m), > 0.
dx = {dx}
# Flexural rigidity across the span Dy (N·m), > 0.
dy = {dy}
# Torsional rigidity H = D1 + 2·Dxy (N·m), ≥ 0.
h_torsion = {h}
# Poisson coupling rigidity D1 (N·m), in [0, H] (0: see the report's D1 note).
d1 = {d1}
# Monitor point across the deck from the centre line (length).
monitor_y = {y_mon}
# --- kind = "plate" ---
# Half-waves along the span, 1 to {mmax}.
modes_m = {modes_m}
# Modes across the width per half-wave, 1 to {nmax}.
modes_n = {modes_n}
# --- kind = "fe" (delete modes_m and modes_n) ---
# Structural model: "t-beam" (slab shell, eccentric girders and diaphragms) or "plate".
# model = "t-beam"
# Elements along the span, 1 to {fe_nx} (t-beam: a multiple of 10).
# nx = {nx}
# Elements across the width, 1 to {fe_ny} (t-beam: a multiple of 8).
# ny = {ny}
# Modes kept (fe: 1 to {fe_modes}; beam: 1 to {beam_modes}).
# modes = {fe_m}
# The T-beam layout (model = "t-beam"): girders equally spaced at width/girders (the outer
# ones half a spacing from the free edges), diaphragms at span/diaphragms, (k + ½)·spacing;
# the mesh puts them on element lines (nx a multiple of 2·diaphragms, ny of 2·girders).
# Longitudinal girders, ≥ 1.
# girders = {girders}
# Girder web width and height below the slab (lengths), > 0.
# girder_width = {gw}
# girder_height = {gh}
# Transverse diaphragms, ≥ 1.
# diaphragms = {diaphragms}
# Diaphragm web width and height below the slab (lengths), > 0.
# diaphragm_width = {dw}
# diaphragm_height = {dh}
# Young's modulus (Pa), > 0, and Poisson's ratio, in [0, 0.5), of the concrete.
# youngs_modulus = {e}
# poisson = {nu}
# --- kind = "beam" (delete the plate keys above; span and zeta apply) ---
# Bending rigidity EI (N·m²), > 0.
# ei = {ei}
# Mass per length (kg/m), > 0.
# mass = {mass}
# modes = {beam_m}

[vehicle]
# "hs20" (truck_hs20, the dissertation's HS20-44 tractor–semitrailer) or "vehicle" (the
# vehicle unit: 1 to 5 axles, two wheels each; a preset and/or your parameters).
kind = "hs20"
# Tire damping (N·s/m per wheel), in [0, 1e6]; the seed's truck has none.
tire_damping = {tire}
# --- kind = "hs20" ---
# Tractor–semitrailer joint: "pivot" (fifth wheel as a constraint), "lever-ratio" or
# "as-printed" (the dissertation's eq. 4.2).
coupling = "pivot"
# Leaf-spring friction: "elasto-plastic" or "coulomb" (the dissertation's ±Fy).
friction_law = "elasto-plastic"
# --- kind = "vehicle" (delete coupling and friction_law) ---
# A preset of examples/vehicles/*.ssv: {presets}.
# The keys below override the preset (without a preset every one must be given); the
# per-axle lists have one value per axle (shown: the half_car preset).
# preset = "half_car"
# Axles, 1 to 5.
# axles = {axles}
# Body (sprung) mass (kg), > 0.
# m_body = {m_body}
# Body pitch inertia about its centre of mass (kg·m²), > 0 with two or more axles.
# i_pitch = {i_pitch}
# Body roll inertia (kg·m²), > 0.
# i_roll = {i_roll}
# Axle positions behind the body's centre of mass (lengths; negative ahead of it).
# axle_x = {axle_x}
# Wheel gauge of each axle (lengths), > 0.
# track = {track}
# Unsprung mass of each axle (kg, half per wheel), ≥ 0; 0: suspension and tire in series.
# m_axle = {m_axle}
# Suspension stiffness per wheel (N/m), > 0.
# k_susp = {k_susp}
# Suspension damping per wheel (N·s/m), ≥ 0.
# c_susp = {c_susp}
# Tire stiffness per wheel (N/m), ≥ 0 (> 0 on an axle with mass).
# k_tire = {k_tire}
# Tire damping per wheel and axle (N·s/m), ≥ 0 (or tire_damping for all).
# c_tire = {c_tire}
"#,
        smin = crate::config::bounds::SPEED_MPH.0,
        smax = crate::config::bounds::SPEED_MPH.1,
        speeds = list(&c.speeds_mph),
        couplings = couplings.join(", "),
        stmin = crate::config::bounds::STEP.0,
        stmax = crate::config::bounds::STEP.1,
        step = num(c.step),
        offset = length(c.lateral_offset),
        percentile = num(c.percentile),
        crawl = num(c.crawl_mph),
        amax = crate::config::bounds::ROUGHNESS,
        a = num(c.road.roughness),
        spacing = length(c.road.spacing),
        detrend = c.road.detrend,
        rmax = crate::config::bounds::REALIZATIONS,
        realizations = c.seeds.len(),
        first_seed = c.seeds.first().copied().unwrap_or(1),
        approach_max = crate::config::bounds::APPROACH,
        approach = length(c.approach),
        span = length(d.a),
        zeta = num(d.zeta),
        x_mon = length(d.x_mon),
        width = length(d.b),
        thickness = length(d.h),
        rho = num(d.rho),
        dx = num(d.dx),
        dy = num(d.dy),
        h = num(d.h_torsion),
        d1 = num(d.d1.unwrap_or(0.0)),
        y_mon = length(d.y_mon),
        mmax = crate::config::bounds::MODES_M,
        modes_m = d.modes_m,
        nmax = crate::config::bounds::MODES_N,
        modes_n = d.modes_n,
        fe_nx = crate::config::bounds::FE_ELEMENTS.0,
        fe_ny = crate::config::bounds::FE_ELEMENTS.1,
        nx = c.fe.nx,
        ny = c.fe.ny,
        fe_modes = crate::config::bounds::FE_MODES,
        beam_modes = crate::config::bounds::BEAM_MODES,
        fe_m = c.fe.modes,
        girders = c.fe.section.girders,
        gw = length(c.fe.section.girder_web_width),
        gh = length(c.fe.section.girder_web_height),
        diaphragms = c.fe.section.diaphragms,
        dw = length(c.fe.section.diaphragm_web_width),
        dh = length(c.fe.section.diaphragm_web_height),
        e = num(c.fe.section.e),
        nu = num(c.fe.section.nu),
        ei = num(b.ei),
        mass = num(b.m),
        beam_m = b.modes,
        tire = num(c.tire_damping().unwrap_or(0.0)),
        presets = vehicle::Preset::ALL
            .iter()
            .map(|p| format!("\"{}\"", p.name()))
            .collect::<Vec<_>>()
            .join(", "),
        axles = half_car.axles,
        m_body = num(half_car.m_body),
        i_pitch = num(half_car.i_pitch),
        i_roll = num(half_car.i_roll),
        axle_x = per_axle_len(&half_car.axle_x),
        track = per_axle_len(&half_car.track),
        m_axle = per_axle(&half_car.m_axle),
        k_susp = per_axle(&half_car.k_susp),
        c_susp = per_axle(&half_car.c_susp),
        k_tire = per_axle(&half_car.k_tire),
        c_tire = per_axle(&half_car.c_tire),
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_text(text: &str) -> Result<Loaded, StudyFileError> {
        parse(Path::new("my.toml"), text)
    }

    #[test]
    fn the_written_defaults_read_back_as_the_defaults() {
        let loaded = parse_text(&write_defaults()).unwrap();
        assert_eq!(loaded.config, StudyConfig::default());
        assert_eq!(loaded.settings.algorithm.as_deref(), Some("jacobi"));
        assert_eq!(loaded.settings.side_studies, Some(true));
    }

    #[test]
    fn every_commented_key_of_the_other_kinds_reads_too() {
        // Uncomment the FE keys (dropping the plate-only ones) and the vehicle keys: each
        // is a key of the schema, and the values read back as written.
        let text = write_defaults()
            .replace("modes_m = ", "# modes_m = ")
            .replace("modes_n = ", "# modes_n = ")
            .replace("kind = \"plate\"", "kind = \"fe\"")
            .replace("# model = ", "model = ")
            .replace("# nx = ", "nx = ")
            .replace("# ny = ", "ny = ")
            .replace("# modes = 20", "modes = 20")
            .replace("# girders = ", "girders = ")
            .replace("# girder_width = ", "girder_width = ")
            .replace("# girder_height = ", "girder_height = ")
            .replace("# diaphragms = ", "diaphragms = ")
            .replace("# diaphragm_width = ", "diaphragm_width = ")
            .replace("# diaphragm_height = ", "diaphragm_height = ")
            .replace("# youngs_modulus = ", "youngs_modulus = ")
            .replace("# poisson = ", "poisson = ")
            .replace("coupling = \"pivot\"", "")
            .replace("friction_law = \"elasto-plastic\"", "")
            .replace("kind = \"hs20\"", "kind = \"vehicle\"")
            .replace("tire_damping = 0.0", "")
            .replace("# preset = ", "preset = ")
            .replace("# axles = ", "axles = ")
            .replace("# m_body = ", "m_body = ")
            .replace("# i_pitch = ", "i_pitch = ")
            .replace("# i_roll = ", "i_roll = ")
            .replace("# axle_x = ", "axle_x = ")
            .replace("# track = ", "track = ")
            .replace("# m_axle = ", "m_axle = ")
            .replace("# k_susp = ", "k_susp = ")
            .replace("# c_susp = ", "c_susp = ")
            .replace("# k_tire = ", "k_tire = ")
            .replace("# c_tire = ", "c_tire = ");
        let loaded = parse_text(&text).unwrap();
        let c = &loaded.config;
        assert_eq!(c.bridge, Bridge::Fe);
        assert_eq!(c.fe, crate::FeSpec::default());
        assert_eq!(
            c.vehicle,
            Vehicle::Unit {
                name: "half_car".into(),
                params: Box::new(vehicle::Preset::HalfCar.params())
            }
        );
        c.validate().unwrap();
    }

    #[test]
    fn an_unknown_key_is_named_with_its_line() {
        let e = parse_text("speeds = [40]\n\n[bridge]\nkind = \"plate\"\nspam = 3\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("my.toml:5: unknown key bridge.spam"), "{e}");
        let e = parse_text("sped = [40]\n").unwrap_err().to_string();
        assert!(e.starts_with("my.toml:1: unknown key sped"), "{e}");
    }

    #[test]
    fn wrong_types_and_other_kinds_keys_name_their_line() {
        let e = parse_text("step = \"fast\"\n").unwrap_err().to_string();
        assert!(e.starts_with("my.toml:1:"), "{e}");
        let e = parse_text("[bridge]\nkind = \"plate\"\nei = 1e9\n")
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "my.toml:3: bridge.ei is a key of kind = \"beam\", not of kind = \"plate\""
        );
        let e = parse_text("[road]\nspacing = \"3 furlongs\"\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("my.toml:2:") && e.contains("not a length"),
            "{e}"
        );
        let e =
            parse_text("[vehicle]\nkind = \"vehicle\"\npreset = \"half_car\"\nk_susp = [1.0]\n")
                .unwrap_err()
                .to_string();
        assert!(
            e.starts_with("my.toml:4: vehicle.k_susp has 1 value(s)"),
            "{e}"
        );
    }

    #[test]
    fn a_bad_value_is_located_in_the_file_unless_the_command_line_gave_it() {
        let loaded = parse_text("[bridge]\nkind = \"beam\"\nspan = \"30m\"\nzeta = 1.5\n").unwrap();
        let e = loaded.config.validate().unwrap_err();
        let at = loaded.locate(&e, &[]).expect("from the file").to_string();
        assert_eq!(at, "my.toml:4: bridge.zeta = 1.5: must be in [0, 1)");
        assert!(loaded.locate(&e, &["--zeta"]).is_none());
        let loaded = parse_text(
            "[vehicle]\nkind = \"vehicle\"\npreset = \"half_car\"\nk_susp = [0.0, 5e5]\n",
        )
        .unwrap();
        let e = loaded.config.validate().unwrap_err();
        let at = loaded.locate(&e, &[]).unwrap().to_string();
        assert!(
            at.starts_with(
                "my.toml:4: vehicle.k_susp = [0.0, 5e5]: must be finite and > 0 (axle 1"
            ),
            "{at}"
        );
    }

    #[test]
    fn a_t_beam_layout_is_read_and_checked() {
        let text = "[bridge]\nkind = \"fe\"\nny = 12\ngirders = 6\ngirder_width = \"10in\"\n\
                    poisson = 0.7\n";
        let loaded = parse_text(text).unwrap();
        let s = loaded.config.fe.section;
        assert_eq!((s.girders, s.girder_web_width), (6, 10.0 * 0.0254));
        let e = loaded.config.validate().unwrap_err();
        let at = loaded.locate(&e, &[]).unwrap().to_string();
        assert_eq!(at, "my.toml:6: bridge.poisson = 0.7: must be in [0, 0.5)");
        let e = parse_text("[bridge]\nkind = \"plate\"\ngirders = 6\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("my.toml:3: bridge.girders is a key of kind = \"fe\""),
            "{e}"
        );
    }

    #[test]
    fn lengths_take_units_and_bare_numbers_are_metres() {
        let loaded =
            parse_text("[bridge]\nspan = \"100ft\"\nwidth = 12\n[road]\napproach = \"20m\"\n")
                .unwrap();
        assert_eq!(loaded.config.deck.a, 100.0 * 0.3048);
        assert_eq!(loaded.config.deck.x_mon, 50.0 * 0.3048);
        assert_eq!(loaded.config.deck.b, 12.0);
        assert_eq!(loaded.config.approach, 20.0);
    }

    #[test]
    fn a_study_file_is_a_regular_file_of_bounded_size() {
        let error = load(Path::new("/dev/zero")).unwrap_err().to_string();
        assert!(error.contains("not a regular file"), "{error}");
        let dir = tempfile::tempdir().unwrap();
        let big = dir.path().join("big.toml");
        std::fs::write(&big, vec![b'#'; (MAX_STUDY_FILE_BYTES + 1) as usize]).unwrap();
        let error = load(&big).unwrap_err().to_string();
        assert!(error.contains("larger than the limit of 4MiB"), "{error}");
    }
}
