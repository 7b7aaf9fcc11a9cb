//! Lengths as a user types them (`112.5ft`, `34.29m`, `6.96in`, `580mm`, `58cm`, or a bare
//! number in metres), read once for the study file and every vehicle's table: a bare `112.5`
//! meant as feet would silently run a 369 ft span, so the unit suffix makes the intent visible.

use crate::{FOOT, INCH};

/// The accepted units and their size in metres, longest suffix first.
const UNITS: [(&str, f64); 5] = [
    ("mm", 1e-3),
    ("cm", 1e-2),
    ("ft", FOOT),
    ("in", INCH),
    ("m", 1.0),
];

/// The rule, as the help and the README state it.
pub const LENGTH_RULE: &str = "Lengths take a unit (112.5ft, 34.29m, 6.96in, 580mm, 58cm); a \
                               bare number is metres.";

/// A length in metres from `text` (see the module text).
pub fn parse_length(text: &str) -> Result<f64, String> {
    parse_with(
        text,
        &UNITS,
        "length",
        "give a number with a unit (ft, in, m, cm, mm); a bare number is metres",
    )
}

/// `text` as a number with one of `units` (suffix, size) or bare (size 1), finite: the one
/// reading of lengths and speeds.
pub fn parse_with(
    text: &str,
    units: &[(&str, f64)],
    what: &str,
    rule: &str,
) -> Result<f64, String> {
    let t = text.trim();
    let (number, factor) = units
        .iter()
        .find_map(|&(suffix, f)| t.strip_suffix(suffix).map(|n| (n, f)))
        .unwrap_or((t, 1.0));
    let value: f64 = number
        .trim()
        .parse()
        .map_err(|_| format!("{text:?} is not a {what}: {rule}"))?;
    if !value.is_finite() {
        return Err(format!("{text:?} is not a finite {what}"));
    }
    Ok(value * factor)
}

/// A length as a study file gives it: a number (metres) or a string with a unit (the schema
/// of every length key; the values are `f64` metres).
#[derive(serde::Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum Length {
    /// Metres.
    Metres(f64),
    /// A number with a unit: `112.5ft`, `34.29m`, `6.96in`, `580mm`, `58cm`.
    Text(String),
}

impl Length {
    fn metres<E: serde::de::Error>(self) -> Result<f64, E> {
        match self {
            Length::Metres(v) => Ok(v),
            Length::Text(t) => parse_length(&t).map_err(E::custom),
        }
    }
}

/// Deserialize a [`Length`] into metres (`#[serde(deserialize_with)]`).
pub fn length<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    <Length as serde::Deserialize>::deserialize(d)?.metres()
}

/// Deserialize an optional [`Length`] into metres.
pub fn opt_length<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    length(d).map(Some)
}

/// Deserialize a list of [`Length`]s into metres.
pub fn lengths<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    opt_lengths(d).map(Option::unwrap_or_default)
}

/// Deserialize an optional list of [`Length`]s into metres.
pub fn opt_lengths<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Vec<f64>>, D::Error> {
    <Vec<Length> as serde::Deserialize>::deserialize(d)?
        .into_iter()
        .map(Length::metres)
        .collect::<Result<_, _>>()
        .map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_convert_and_bare_numbers_are_metres() {
        assert_eq!(parse_length("112.5ft").unwrap(), 112.5 * 0.3048);
        assert_eq!(parse_length("6.96in").unwrap(), 6.96 * 0.0254);
        assert_eq!(parse_length("34.29m").unwrap(), 34.29);
        assert_eq!(parse_length("34.29").unwrap(), 34.29);
        assert_eq!(parse_length(" 580 mm").unwrap(), 0.58);
        assert_eq!(parse_length("-1.5m").unwrap(), -1.5);
        assert!((parse_length("58cm").unwrap() - 0.58).abs() < 1e-15);
        for bad in ["ft", "12 furlongs", "1e999m", ""] {
            assert!(parse_length(bad).is_err(), "{bad}");
        }
    }
}
