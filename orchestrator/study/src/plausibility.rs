//! Plausibility checks before a study runs: is this a bridge and a vehicle at all?
//!
//! Every key of the study file is checked against its own range ([`StudyConfig::validate`]),
//! but a value can be in range and still be a unit slip: `thickness = 580` (metres, mm meant),
//! `ei = 8.75e7` (N·m², kN·m² meant), `mass = 14` (kg/m, t/m meant). Each such slip runs, and
//! reports an impact of −85 % or +4748 %. These checks set the deck and the vehicle against the
//! ranges of real bridges and vehicles before anything runs, and refuse the study with the
//! reason and the likely slip, unless the user insists (`--force`, or `plausibility = false`
//! in the study file). The ranges are wide on purpose: an unusual but real structure passes,
//! while a factor of 1000 in a stiffness or a mass (a factor 31.6 in a frequency) does not.
//!
//! The deck:
//! - **Fundamental frequency against span.** EN 1991-2 6.4.4 and its figure 6.10 bound the
//!   fundamental frequency of the bridges the code was calibrated on: upper
//!   n0 = 94.76 L^−0.748, lower n0 = 80/L (4 m ≤ L ≤ 20 m) and 23.58 L^−0.592 (20 m < L ≤
//!   100 m), L in metres. Measured road bridges follow the same trend (Cantieni 1983: f ≈
//!   95.4 L^−0.933 for 224 Swiss bridges; Paultre, Chaallal & Proulx 1992: f ≈ 100/L as the
//!   common rule). Ours: the band is widened by a factor 3 each way (the chapter VII FE T-beam
//!   is at 2.60 Hz against the lower bound's 2.91 Hz at 34.3 m), and the formulas are
//!   extended beyond 4–100 m.
//! - **Static deflection over span.** AASHTO LRFD 2.5.2.6.2 limits the live-load deflection to
//!   L/800 (L/1000 with pedestrians); a deck that sags beyond L/100 under its vehicles at rest
//!   is eight times past that and cannot be a real bridge under one truck.
//! - **Mass.** A plate deck's mass per area between 30 kg/m² (a light timber or FRP
//!   footbridge deck is about 50) and 6000 kg/m² (a heavy concrete box girder about 2500);
//!   a beam's mass per length between 200 kg/m (a light footbridge) and 100 t/m (a heavy
//!   long-span box girder is 30–40 t/m). Ours, from those orders of magnitude.
//!
//! The vehicle (each of `[[vehicles]]`):
//! - **Frequencies.** Body bounce and pitch of road vehicles lie at 1–4 Hz and axle hop at
//!   8–20 Hz (Cebon, Handbook of Vehicle–Road Interaction, 1999, ch. 5; Gillespie,
//!   Fundamentals of Vehicle Dynamics, 1992: cars ride at 1–1.5 Hz, wheel hop near 10 Hz). Ours,
//!   widened: the lowest natural frequency in [0.5, 8] Hz (the HS20-44 pitches at 0.74 Hz), the highest in [0.5, 40] Hz (the class 9
//!   preset's axle tramp is at 24.8 Hz).
//! - **Static loads.** An axle carries between 1 kN (a light car's) and 300 kN (the heaviest
//!   legal single axles are 115 kN: EU Directive 96/53/EC, 11.5 t driven axle; US 20 kips =
//!   89 kN; a permit load's axle is rarely beyond 250 kN); the gross weight lies between 2 kN
//!   and 10 MN (the heaviest road permit loads, self-propelled transporters, are about 1000 t).

use serde::Serialize;
use us_customary::{FOOT, G, INCH, KIP, LBF};

use crate::config::StudyError;
use crate::static_reference::WheelLoads;
use crate::vehicles::{Vehicle, VehicleFacts};
use crate::{Bridge, StudyConfig};

/// The widening of EN 1991-2 figure 6.10's band each way.
pub const FREQUENCY_MARGIN: f64 = 3.0;
/// The largest static deflection over span under the vehicles (L/100).
pub const MAX_DEFLECTION_OVER_SPAN: f64 = 1.0 / 100.0;
/// A plate deck's mass per area (kg/m²).
pub const MASS_PER_AREA: (f64, f64) = (30.0, 6000.0);
/// A beam's mass per length (kg/m).
pub const MASS_PER_LENGTH: (f64, f64) = (200.0, 1e5);
/// A vehicle's lowest natural frequency (Hz).
pub const LOWEST_VEHICLE_FREQUENCY: (f64, f64) = (0.5, 8.0);
/// A vehicle's highest natural frequency (Hz).
pub const HIGHEST_VEHICLE_FREQUENCY: (f64, f64) = (0.5, 40.0);
/// The static load of one axle (N).
pub const AXLE_LOAD: (f64, f64) = (1e3, 300e3);
/// A vehicle's gross weight (N).
pub const GROSS_WEIGHT: (f64, f64) = (2e3, 10e6);

/// EN 1991-2 figure 6.10's (lower, upper) fundamental frequency (Hz) of a span `l` (m),
/// the formulas extended beyond 4–100 m.
pub fn en_frequency_band(l: f64) -> (f64, f64) {
    let upper = 94.76 * l.powf(-0.748);
    let lower = if l <= 20.0 {
        80.0 / l
    } else {
        23.58 * l.powf(-0.592)
    };
    (lower, upper)
}

/// What the checks read of a deck under the study's vehicles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DeckQuantities {
    /// Span (m): the first of a continuous beam's.
    pub span: f64,
    /// Fundamental frequency (Hz).
    pub f1: f64,
    /// Static deflection at the monitor point, the vehicles at their worst position (m).
    pub deflection: f64,
    /// Mass per area (kg/m², plate and FE decks, the members' own mass on the T-beam) or
    /// per length (kg/m, a beam).
    pub mass: f64,
    /// Whether `mass` is per length (a beam).
    pub per_length: bool,
}

impl DeckQuantities {
    /// The quantities of `bridge` under `loads`.
    ///
    /// # Errors
    /// A deck its model refuses.
    pub fn of(bridge: &Bridge, loads: &WheelLoads) -> Result<Self, StudyError> {
        // A coarse scan: the check is an order of magnitude, and it runs before every study.
        let facts = bridge.facts_scanned(&[loads], &[], bridge.length() / 40.0)?;
        let f1 = facts
            .frequencies_hz
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let (mass, per_length) = match (bridge, bridge.plate()) {
            (Bridge::Beam(b), _) => (b.mass, true),
            (_, Some(p)) if bridge.carries_section_mass() => (
                bridge.section().map_or(p.mass_per_area(), |s| {
                    s.equivalent_plate(p.a, p.b, p.h, p.rho).mass_per_area
                }),
                false,
            ),
            (_, Some(p)) => (p.mass_per_area(), false),
            (_, None) => (f64::NAN, false),
        };
        Ok(Self {
            span: bridge.span(),
            f1,
            deflection: facts.references.first().map_or(0.0, |r| r.deflection),
            mass,
            per_length,
        })
    }

    /// What is implausible about them, in words (empty: nothing).
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        let l = self.span;
        let (lower, upper) = en_frequency_band(l);
        let (lo, hi) = (lower / FREQUENCY_MARGIN, upper * FREQUENCY_MARGIN);
        if !(lo..=hi).contains(&self.f1) {
            out.push(format!(
                "gives a fundamental frequency of {} Hz on a {l:.2} m span, where real bridges \
                 lie at {lower:.2}–{upper:.2} Hz (EN 1991-2 fig. 6.10; about 100/L = {:.2} Hz) \
                 and this check allows {lo:.2}–{hi:.2} Hz",
                sig(self.f1),
                100.0 / l
            ));
        }
        let w = self.deflection.abs();
        if !w.is_finite() || w > MAX_DEFLECTION_OVER_SPAN * l {
            out.push(format!(
                "gives a static deflection of {} (L/{:.0}) under the vehicles at rest, where \
                 AASHTO LRFD 2.5.2.6.2 allows L/800 and no real bridge sags beyond L/100",
                length_text(w),
                l / w
            ));
        }
        let (range, unit, what) = match self.per_length {
            true => (MASS_PER_LENGTH, "kg/m", "mass per length"),
            false => (MASS_PER_AREA, "kg/m²", "mass per area"),
        };
        if !(range.0..=range.1).contains(&self.mass) {
            out.push(format!(
                "gives a {what} of {} {unit}, where real decks lie in [{}, {}] {unit}",
                sig(self.mass),
                range.0,
                range.1
            ));
        }
        out
    }
}

/// What the checks read of a vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehicleQuantities {
    /// Its natural frequencies on a rigid road (Hz, ascending).
    pub frequencies_hz: Vec<f64>,
    /// Each axle's static load (N), from the front.
    pub axle_loads: Vec<f64>,
}

impl VehicleQuantities {
    /// The quantities of a vehicle's facts.
    pub fn of(facts: &VehicleFacts) -> Self {
        let mut frequencies_hz = facts.frequencies_hz.clone();
        frequencies_hz.sort_by(f64::total_cmp);
        Self {
            frequencies_hz,
            axle_loads: facts
                .loads
                .forces
                .chunks(2)
                .map(|w| w.iter().sum())
                .collect(),
        }
    }

    /// What is implausible about them, in words (empty: nothing).
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        let outside = |v: f64, (lo, hi): (f64, f64)| !(v.is_finite() && (lo..=hi).contains(&v));
        if let (Some(&low), Some(&high)) = (self.frequencies_hz.first(), self.frequencies_hz.last())
        {
            if outside(low, LOWEST_VEHICLE_FREQUENCY) {
                out.push(format!(
                    "gives a lowest natural frequency (body bounce or pitch) of {} Hz, where \
                     road vehicles' lie at 1–4 Hz (this check allows {}–{} Hz)",
                    sig(low),
                    LOWEST_VEHICLE_FREQUENCY.0,
                    LOWEST_VEHICLE_FREQUENCY.1
                ));
            }
            if outside(high, HIGHEST_VEHICLE_FREQUENCY) {
                out.push(format!(
                    "gives a highest natural frequency (axle hop) of {} Hz, where road \
                     vehicles' axles hop at 8–20 Hz (this check allows up to {} Hz)",
                    sig(high),
                    HIGHEST_VEHICLE_FREQUENCY.1
                ));
            }
        }
        for (k, &load) in self.axle_loads.iter().enumerate() {
            if outside(load, AXLE_LOAD) {
                out.push(format!(
                    "puts {} kN on axle {} at rest, where real axles carry {}–{} kN (the \
                     heaviest legal single axles 115 kN)",
                    sig(load / 1e3),
                    k + 1,
                    AXLE_LOAD.0 / 1e3,
                    AXLE_LOAD.1 / 1e3
                ));
            }
        }
        let gross: f64 = self.axle_loads.iter().sum();
        if outside(gross, GROSS_WEIGHT) {
            out.push(format!(
                "weighs {} kN, where road vehicles weigh {}–{} kN",
                sig(gross / 1e3),
                GROSS_WEIGHT.0 / 1e3,
                GROSS_WEIGHT.1 / 1e3
            ));
        }
        out
    }
}

/// A number with four significant digits, in exponent form when large or small.
fn sig(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{v:.3e}")
    } else {
        let digits = (3 - a.log10().floor().max(-3.0) as i32).clamp(0, 6) as usize;
        format!("{v:.digits$}")
    }
}

/// A length in the unit that reads best (mm below 1 m).
fn length_text(m: f64) -> String {
    if m.abs() < 1.0 {
        format!("{} mm", sig(m * 1e3))
    } else {
        format!("{} m", sig(m))
    }
}

/// Units a user may have meant for a key: (unit, its size in the key's SI unit).
type Guesses = &'static [(&'static str, f64)];

const LENGTHS: Guesses = &[("mm", 1e-3), ("cm", 1e-2), ("in", INCH), ("ft", FOOT)];
const BEAM_RIGIDITY: Guesses = &[
    ("kN·m²", 1e3),
    ("MN·m²", 1e6),
    ("kip·ft²", KIP * FOOT * FOOT),
    ("kip·in²", KIP * INCH * INCH),
    ("N·mm²", 1e-6),
];
const PLATE_RIGIDITY: Guesses = &[
    ("kN·m", 1e3),
    ("MN·m", 1e6),
    ("kip·ft", KIP * FOOT),
    ("N·mm", 1e-3),
];
const MASS_LENGTH: Guesses = &[
    ("t/m", 1e3),
    ("kN/m (a weight)", 1e3 / G),
    ("lb/ft", LBF / G / FOOT),
];
const DENSITY: Guesses = &[
    ("t/m³", 1e3),
    ("kN/m³ (a unit weight)", 1e3 / G),
    ("lb/ft³", LBF / G / (FOOT * FOOT * FOOT)),
];
const MODULUS: Guesses = &[
    ("MPa", 1e6),
    ("GPa", 1e9),
    ("ksi", 1e3 * LBF / (INCH * INCH)),
];
const MASS: Guesses = &[("t", 1e3), ("lb", LBF / G), ("kN (a weight)", 1e3 / G)];
const STIFFNESS: Guesses = &[
    ("kN/m", 1e3),
    ("kN/mm", 1e6),
    ("lb/in", LBF / INCH),
    ("kip/in", KIP / INCH),
];

/// The deck's keys a unit slip is looked for in, with their SI unit and the units meant.
fn deck_keys(bridge: &Bridge) -> Vec<(&'static str, &'static str, Guesses)> {
    let mut keys = vec![("span", "m", LENGTHS)];
    match bridge {
        Bridge::Beam(_) => {
            keys.extend([("ei", "N·m²", BEAM_RIGIDITY), ("mass", "kg/m", MASS_LENGTH)]);
        }
        _ => {
            keys.extend([
                ("thickness", "m", LENGTHS),
                ("density", "kg/m³", DENSITY),
                ("dx", "N·m", PLATE_RIGIDITY),
                ("dy", "N·m", PLATE_RIGIDITY),
                ("h_torsion", "N·m", PLATE_RIGIDITY),
            ]);
            if bridge.carries_section_mass() {
                keys.extend([
                    ("youngs_modulus", "Pa", MODULUS),
                    ("girder_width", "m", LENGTHS),
                    ("girder_height", "m", LENGTHS),
                ]);
            }
        }
    }
    keys
}

/// The units meant for a vehicle's key of SI unit `si` (a kind's
/// [`vehicle_api::VehicleTable::SLIP_KEYS`]).
fn vehicle_guesses(si: &str) -> Guesses {
    match si {
        "kg" => MASS,
        "N/m" => STIFFNESS,
        _ => &[],
    }
}

/// `table` (a bridge or a vehicle) with its key `key` (every value of a list) times `factor`,
/// through its serialized table: one mechanism for every key of every kind.
fn scaled<T: Serialize + serde::de::DeserializeOwned>(
    table: &T,
    key: &str,
    factor: f64,
) -> Option<T> {
    let mut value = toml::Value::try_from(table).ok()?;
    let scale = |v: &mut toml::Value| {
        *v = toml::Value::Float(v.as_float()? * factor);
        Some(())
    };
    match value.get_mut(key)? {
        toml::Value::Array(list) => list.iter_mut().try_for_each(scale)?,
        v => scale(v)?,
    }
    T::deserialize(value).ok()
}

/// The unit slips of `keys` in `table` that would each explain every problem (`passes` of the
/// table so fixed): (`prefix.key`, the value as given with its SI unit, the unit meant).
fn slips<T: Serialize + serde::de::DeserializeOwned>(
    prefix: &str,
    table: &T,
    keys: &[(&str, &str, Guesses)],
    passes: impl Fn(&T) -> bool,
) -> Vec<(String, String, &'static str)> {
    let text = toml::Value::try_from(table).ok();
    let mut out = Vec::new();
    for &(key, si, guesses) in keys {
        for &(unit, factor) in guesses {
            if scaled(table, key, factor).is_some_and(|fixed| passes(&fixed)) {
                let given = text
                    .as_ref()
                    .and_then(|t| t.get(key))
                    .map_or_else(String::new, value_text);
                out.push((format!("{prefix}.{key}"), format!("{given} {si}"), unit));
            }
        }
    }
    out
}

/// The study file's text of a key's value.
fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::Float(f) => sig_plain(*f),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Array(a) => format!(
            "[{}]",
            a.iter().map(value_text).collect::<Vec<_>>().join(", ")
        ),
        other => format!("{other:?}"),
    }
}

/// A float as a user would type it back (`8.75e7`, `580`, `0.177`).
fn sig_plain(f: f64) -> String {
    let a = f.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{f:e}")
    } else {
        format!("{f}")
    }
}

/// One implausible finding: the key to blame (when a unit slip explains it) and the message.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// The study file's key a slip explains (`bridge.ei`), if one does.
    pub key: Option<String>,
    /// What is wrong and the likely slip, in words.
    pub message: String,
}

/// Every implausible thing about `config`'s deck and vehicles (empty: it may run).
///
/// # Errors
/// A deck or vehicle its model refuses (which [`StudyConfig::validate`] has already ruled out).
pub fn findings(config: &StudyConfig) -> Result<Vec<Finding>, StudyError> {
    let group = config.group()?;
    let loads = group.loads();
    let mut out = Vec::new();
    let deck = DeckQuantities::of(&config.bridge, &loads)?;
    let problems = deck.problems();
    if !problems.is_empty() {
        let keys = deck_keys(&config.bridge);
        let slips = slips("bridge", &config.bridge, &keys, |fixed: &Bridge| {
            fixed.validate().is_ok()
                && DeckQuantities::of(fixed, &loads).is_ok_and(|q| q.problems().is_empty())
        });
        out.push(finding("the deck", &problems, &slips));
    }
    let several = !config.vehicles.is_empty();
    for (k, (placed, facts)) in group.members.iter().enumerate() {
        let problems = VehicleQuantities::of(facts).problems();
        if problems.is_empty() {
            continue;
        }
        let prefix = match several {
            true => format!("vehicles[{}]", k + 1),
            false => "vehicle".to_owned(),
        };
        let slips = match placed.vehicle.resolved() {
            Ok((resolved, keys)) => {
                let keys: Vec<_> = keys
                    .iter()
                    .map(|&(key, si)| (key, si, vehicle_guesses(si)))
                    .collect();
                slips(&prefix, &resolved, &keys, |fixed: &Vehicle| {
                    fixed
                        .model()
                        .is_ok_and(|f| VehicleQuantities::of(&f).problems().is_empty())
                })
            }
            Err(_) => Vec::new(),
        };
        out.push(finding(
            &format!("{prefix} ({})", facts.text),
            &problems,
            &slips,
        ));
    }
    Ok(out)
}

/// The finding of `what` with its `problems` and the slips that would each explain all of
/// them: (key, value as given with its SI unit, the unit probably meant).
fn finding(what: &str, problems: &[String], slips: &[(String, String, &str)]) -> Finding {
    let reasons = problems.join("; it ");
    match slips {
        [(key, given, unit), rest @ ..] => {
            let others: Vec<String> = rest
                .iter()
                .map(|(k, g, u)| format!("{k} = {g} in {u}"))
                .collect();
            let also = match others.is_empty() {
                true => String::new(),
                false => format!(" (or {})", others.join(", or ")),
            };
            Finding {
                key: Some(key.clone()),
                message: format!("{key} = {given} {reasons}: did you mean {unit}?{also}"),
            }
        }
        [] => Finding {
            key: None,
            message: format!("{what} {reasons}"),
        },
    }
}

/// Refuse `config` when its deck or a vehicle is implausible, unless its `plausibility` is
/// off.
///
/// # Errors
/// [`StudyError::Implausible`] with every finding, or a model's refusal.
pub fn check(config: &StudyConfig) -> Result<(), StudyError> {
    if !config.plausibility {
        return Ok(());
    }
    let found = findings(config)?;
    if found.is_empty() {
        Ok(())
    } else {
        Err(StudyError::Implausible {
            findings: found.into_iter().map(|f| f.message).collect(),
        })
    }
}

/// Mean impacts below this (−5 %) cannot come from a vehicle on its own weight: the static
/// influence line alone reaches the static value at the worst position during every crossing,
/// so each realization's maximum is at least about the static one.
pub const LOWEST_MEAN_IMPACT: f64 = -0.05;

/// Refuse results that cannot be right: a case whose deflection or tire forces are not finite,
/// or a mean impact below [`LOWEST_MEAN_IMPACT`] at any coupling and speed.
///
/// # Errors
/// [`StudyError::Inconsistent`] naming the case or the coupling and speed.
pub fn check_results(results: &crate::results::StudyResults) -> Result<(), StudyError> {
    for case in &results.cases {
        let m = &case.metrics;
        let finite = m.max_deflection.is_finite()
            && m.peak_tire.iter().all(|v| v.is_finite())
            && m.peak_effects.iter().all(|v| v.is_finite());
        if !finite {
            return Err(StudyError::Inconsistent {
                case: case.name.clone(),
                reason: format!(
                    "its results are not numbers (maximum deflection {} m, peak tire forces \
                     {:?} N): the study stops rather than report without it",
                    m.max_deflection, m.peak_tire
                ),
            });
        }
    }
    let static_w = results.static_reference.deflection;
    if !(static_w.is_finite() && static_w > 0.0) {
        return Err(StudyError::Inconsistent {
            case: "static reference".into(),
            reason: format!("the static deflection is {static_w} m, not a positive number"),
        });
    }
    for s in results.summaries() {
        if s.impact.mean < LOWEST_MEAN_IMPACT {
            return Err(StudyError::Inconsistent {
                case: format!("{} at {} mph", s.coupling, s.speed_mph),
                reason: format!(
                    "the mean impact is {:.1} %: the dynamic maximum below the static one by \
                     more than {:.0} % over every realization cannot come from vehicles on \
                     their own weight (a unit slip in the deck or the vehicle, or a model \
                     error; check the deck's and vehicle's numbers in the report)",
                    100.0 * s.impact.mean,
                    -100.0 * LOWEST_MEAN_IMPACT
                ),
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::BridgeKind;

    /// Every deck kind: the plate, the FE plate, the FE T-beam, the beam.
    fn decks() -> Vec<Bridge> {
        let plate = Bridge::default();
        let mut fe_plate = plate.as_kind(BridgeKind::Fe);
        if let Bridge::Fe(fe) = &mut fe_plate {
            fe.model = crate::bridges::FeModel::Plate;
        }
        vec![
            plate.clone(),
            fe_plate,
            plate.as_kind(BridgeKind::Fe),
            plate.as_kind(BridgeKind::Beam),
            Bridge::Beam(crate::bridges::BeamDeck::default()),
        ]
    }

    fn vehicles() -> Vec<Vehicle> {
        let mut all = vec![Vehicle::default()];
        all.extend(
            vehicle::Preset::ALL
                .iter()
                .map(|p| Vehicle::named(p.name()).unwrap()),
        );
        all
    }

    #[test]
    fn every_deck_and_vehicle_preset_is_plausible() {
        for bridge in decks() {
            for vehicle in vehicles() {
                let config = StudyConfig {
                    bridge: bridge.clone(),
                    vehicle: vehicle.clone(),
                    ..StudyConfig::default()
                };
                let found = findings(&config).unwrap();
                assert!(found.is_empty(), "{}: {found:?}", bridge.model_text());
            }
        }
    }

    #[test]
    fn the_examples_are_plausible() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
        let mut seen = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                let loaded = crate::file::load(Some(&path), &[]).unwrap();
                let found = findings(&loaded.config).unwrap();
                assert!(found.is_empty(), "{}: {found:?}", path.display());
                seen += 1;
            }
        }
        assert!(seen >= 2, "{seen} example study files");
    }

    /// The default study with `sets`.
    fn parsed(sets: &[&str]) -> StudyConfig {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        crate::file::parse(None, String::new(), &sets)
            .unwrap()
            .config
    }

    /// The first finding of the default study with `sets`.
    fn refused(sets: &[&str]) -> Finding {
        let config = parsed(sets);
        config.validate().unwrap();
        let found = findings(&config).unwrap();
        assert!(!found.is_empty(), "{sets:?} passed");
        let e = check(&config).unwrap_err().to_string();
        assert!(e.contains("--force"), "{e}");
        found[0].clone()
    }

    #[test]
    fn unit_slips_are_refused_with_the_unit_meant() {
        // The engineer: a 30 m beam of EI = 8.75e10 N·m², 14 t/m, under a class 9.
        let beam = ["bridge.kind=beam", "bridge.span=\"30m\"", "vehicle=class9"];
        let with = |extra: &[&'static str]| [&beam[..], extra].concat();
        let real = parsed(&with(&["bridge.ei=8.75e10", "bridge.mass=14e3"]));
        assert!(
            findings(&real).unwrap().is_empty(),
            "the engineer's own beam is a real one"
        );
        let f = refused(&with(&["bridge.ei=8.75e7", "bridge.mass=14e3"]));
        assert_eq!(f.key.as_deref(), Some("bridge.ei"));
        assert!(
            f.message
                .starts_with("bridge.ei = 8.75e7 N·m² gives a fundamental frequency")
                && f.message.contains("static deflection of 1.790 m (L/17)")
                && f.message.contains("did you mean kN·m²?"),
            "{}",
            f.message
        );
        let f = refused(&with(&["bridge.ei=8.75e10", "bridge.mass=14"]));
        assert_eq!(f.key.as_deref(), Some("bridge.mass"));
        assert!(
            f.message.contains("mass per length of 14.00 kg/m")
                && f.message.contains("did you mean t/m?"),
            "{}",
            f.message
        );
        let f = refused(&["bridge.thickness=580"]);
        assert!(
            f.message.starts_with("bridge.thickness = 580 m ")
                && f.message.contains("did you mean mm?"),
            "{}",
            f.message
        );
        // The dissertation's span typed as a bare number of feet.
        let f = refused(&["bridge.span=112.5"]);
        assert!(f.message.contains("did you mean ft?"), "{}", f.message);
    }

    /// A class 9 whose body mass is given in tonnes.
    const CLASS9_LIGHT: &str = "vehicle={kind=\"vehicle\", preset=\"class9\", m_body=30}";

    #[test]
    fn a_vehicle_slip_names_its_key_and_forcing_runs_it() {
        let f = refused(&["vehicle={kind=\"vehicle\", preset=\"quarter_car\", k_tire=[1.6e3]}"]);
        assert!(
            f.message.starts_with("vehicle.k_tire = [1600] N/m")
                && f.message.contains("did you mean kN/m?"),
            "{}",
            f.message
        );
        let f = refused(&[CLASS9_LIGHT]);
        assert!(f.message.contains("did you mean t?"), "{}", f.message);
        let mut config = parsed(&[CLASS9_LIGHT]);
        config.plausibility = false;
        check(&config).expect("plausibility = false runs it anyway");
    }

    #[test]
    fn the_band_is_en_1991_2s() {
        // Figure 6.10 at 20 m: 80/20 = 4 Hz below, 94.76·20^−0.748 = 10.08 Hz above.
        let (lo, hi) = en_frequency_band(20.0);
        assert!(
            (lo - 4.0).abs() < 1e-12 && (hi - 10.08).abs() < 0.01,
            "{lo} {hi}"
        );
        // At 100 m: 23.58·100^−0.592 = 1.544 Hz, 94.76·100^−0.748 = 3.024 Hz.
        let (lo, hi) = en_frequency_band(100.0);
        assert!(
            (lo - 1.544).abs() < 1e-3 && (hi - 3.024).abs() < 1e-3,
            "{lo} {hi}"
        );
    }
}
