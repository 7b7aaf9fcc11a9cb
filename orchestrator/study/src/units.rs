//! Lengths and speeds as a user types them: one rule for every length and every speed of the
//! study.
//!
//! A length is a number with a unit, `112.5ft`, `34.29m`, `6.96in`, `580mm`, `58cm`, or a bare
//! number in metres (SI, as every value inside the study). The dissertation writes feet and
//! inches, so a bare `112.5` meant as feet would silently run a 369 ft span; the unit suffix
//! makes the intent visible, and the help shows every default in metres.
//!
//! A speed is a number with a unit, `60km/h`, `40mph`, `27.8m/s`, or a bare number in mph: the
//! dissertation's study is in mph, and its study files and command lines stay valid. The study
//! keeps speeds in mph (its case names and tables), converted once here.

use us_customary::{FOOT, G, INCH, KIP, LBF, MPH};

/// The unit system of the report's tables, plots and CSV headers (`units` of the study file,
/// `--units`). Inside the study every value stays SI; only what is shown converts.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Default,
    serde::Serialize,
    serde::Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum UnitSystem {
    /// mm, kN, kN·m, km/h in the text, tables and plots; the CSV files in m, N, N·m.
    #[default]
    Si,
    /// in, kip, kip·ft, mph in the text, tables, plots and the CSV files.
    Us,
}

/// A unit to show a quantity in: its name and its size in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shown {
    /// The unit's name (`mm`, `kip·ft`).
    pub unit: &'static str,
    /// Its size in the quantity's SI unit (1 in = 0.0254 m).
    pub size: f64,
}

impl Shown {
    /// `si` (in the SI unit) in this unit.
    pub fn of(&self, si: f64) -> f64 {
        si / self.size
    }

    /// `si` in this unit with `decimals`, and the unit: `6.68 mm`.
    pub fn text(&self, si: f64, decimals: usize) -> String {
        format!("{:.decimals$} {}", self.of(si), self.unit)
    }

    /// The unit as a CSV header's suffix (`mm`, `kip_ft`, `N_m`).
    pub fn tag(&self) -> String {
        self.unit.replace('·', "_")
    }
}

impl UnitSystem {
    /// The unit `si` (name, size) in SI, `us` in US customary units.
    fn pick(self, si: (&'static str, f64), us: (&'static str, f64)) -> Shown {
        let (unit, size) = match self {
            UnitSystem::Si => si,
            UnitSystem::Us => us,
        };
        Shown { unit, size }
    }

    /// Deflections in tables and plots: mm or in.
    pub fn deflection(self) -> Shown {
        self.pick(("mm", 1e-3), ("in", INCH))
    }

    /// Forces: kN or kip.
    pub fn force(self) -> Shown {
        self.pick(("kN", 1e3), ("kip", KIP))
    }

    /// Moments: kN·m or kip·ft.
    pub fn moment(self) -> Shown {
        self.pick(("kN·m", 1e3), ("kip·ft", KIP * FOOT))
    }

    /// Spans and positions: m or ft.
    pub fn length(self) -> Shown {
        self.pick(("m", 1.0), ("ft", FOOT))
    }

    /// Speeds: km/h or mph. The study keeps speeds in mph, so this `size` is in mph (1 km/h
    /// is 0.621 mph), not in m/s.
    pub fn speed(self) -> Shown {
        self.pick(("km/h", 1000.0 / 3600.0 / MPH), ("mph", 1.0))
    }

    /// A speed (mph) in this system's unit as the tables print it, without the unit: its own
    /// digits up to two decimals ([`speed_text`]).
    pub fn speed_text(self, mph: f64) -> String {
        speed_text(self.speed().of(mph))
    }

    /// Speeds (mph) as prose gives them: `64.37, 72.42 km/h`.
    pub fn speeds_text(self, mph: &[f64]) -> String {
        let list: Vec<String> = mph.iter().map(|&v| self.speed_text(v)).collect();
        format!("{} {}", list.join(", "), self.speed().unit)
    }

    /// Dampings (a tire's, a suspension's): kN·s/m or lbf·s/in.
    pub fn damping(self) -> Shown {
        self.pick(("kN·s/m", 1e3), ("lbf·s/in", LBF / INCH))
    }

    /// Mass per area of a deck: kg/m² or lb/ft².
    pub fn area_mass(self) -> Shown {
        self.pick(("kg/m²", 1.0), ("lb/ft²", LBF / G / (FOOT * FOOT)))
    }

    /// Decimals that show a deflection to about a thousandth of a millimetre: 3 for mm, 4
    /// for in.
    pub fn deflection_decimals(self) -> usize {
        match self {
            UnitSystem::Si => 3,
            UnitSystem::Us => 4,
        }
    }

    /// The CSV files' deflections: m (SI base unit, as the FMI variables) or in.
    pub fn csv_deflection(self) -> Shown {
        self.pick(("m", 1.0), ("in", INCH))
    }

    /// The CSV files' forces: N or kip.
    pub fn csv_force(self) -> Shown {
        self.pick(("N", 1.0), ("kip", KIP))
    }

    /// The CSV files' moments: N·m or kip·ft.
    pub fn csv_moment(self) -> Shown {
        self.pick(("N·m", 1.0), ("kip·ft", KIP * FOOT))
    }
}

use us_customary::text::parse_with;
pub use us_customary::text::{
    LENGTH_RULE, Length, length, lengths, opt_length, opt_lengths, parse_length,
};

/// The accepted speed units and their size in mph, longest suffix first.
const SPEED_UNITS: [(&str, f64); 4] = [
    ("km/h", 1000.0 / 3600.0 / MPH),
    ("kph", 1000.0 / 3600.0 / MPH),
    ("mph", 1.0),
    ("m/s", 1.0 / MPH),
];

/// The rule for speeds, as the help states it.
pub const SPEED_RULE: &str = "Speeds take a unit (60km/h, 40mph, 27.8m/s); a bare number is mph.";

/// A speed in mph from `text` (see the module text). Negative speeds parse (a vehicle
/// travelling towards −x); the study's own range check decides whether it runs them.
pub fn parse_speed(text: &str) -> Result<f64, String> {
    parse_with(
        text,
        &SPEED_UNITS,
        "speed",
        "give a number with a unit (km/h, mph, m/s); a bare number is mph",
    )
}

/// A speed as the study file gives it: a number (mph) or a string with a unit (the schema of
/// every speed key; the values are `f64` mph).
#[derive(serde::Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum Speed {
    /// Miles per hour.
    Mph(f64),
    /// A number with a unit: `60km/h`, `40mph`, `27.8m/s`.
    Text(String),
}

impl Speed {
    fn mph<E: serde::de::Error>(self) -> Result<f64, E> {
        match self {
            Speed::Mph(v) => Ok(v),
            Speed::Text(t) => parse_speed(&t).map_err(E::custom),
        }
    }
}

/// Deserialize a [`Speed`] into mph (`#[serde(deserialize_with)]`).
pub fn speed<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    <Speed as serde::Deserialize>::deserialize(d)?.mph()
}

/// Deserialize a list of [`Speed`]s into mph.
pub fn speeds<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    <Vec<Speed> as serde::Deserialize>::deserialize(d)?
        .into_iter()
        .map(Speed::mph)
        .collect()
}

/// A speed (mph) as the tables print it: its own digits up to two decimals (`37.28`, `40`),
/// never rounded to a whole mph.
pub fn speed_text(mph: f64) -> String {
    let text = format!("{mph:.2}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_take_units_and_bare_numbers_are_mph() {
        assert_eq!(parse_speed("40").unwrap(), 40.0);
        assert_eq!(parse_speed("40mph").unwrap(), 40.0);
        // 60 km/h = 16.667 m/s = 37.282 mph.
        assert!((parse_speed("60km/h").unwrap() - 37.282_272).abs() < 1e-6);
        assert_eq!(
            parse_speed(" 60 kph").unwrap(),
            parse_speed("60km/h").unwrap()
        );
        assert!((parse_speed("27.8m/s").unwrap() - 27.8 / 0.44704).abs() < 1e-12);
        assert_eq!(parse_speed("-40").unwrap(), -40.0);
        for bad in ["fast", "60 knots", "inf", ""] {
            assert!(parse_speed(bad).is_err(), "{bad}");
        }
        assert_eq!(speed_text(parse_speed("60km/h").unwrap()), "37.28");
        assert_eq!(speed_text(40.0), "40");
        assert_eq!(speed_text(42.5), "42.5");
        assert_eq!(UnitSystem::Si.speed_text(40.0), "64.37");
        assert_eq!(UnitSystem::Us.speeds_text(&[40.0, 45.0]), "40, 45 mph");
        assert!((UnitSystem::Us.area_mass().of(424.0) - 86.84).abs() < 0.01);
    }
}
