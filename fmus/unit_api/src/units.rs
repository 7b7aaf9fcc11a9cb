//! SI units that variables may declare, with their base-unit exponents.
//!
//! A modelDescription must define every unit a variable names (FMI 2.0 and 3.0 both give
//! each unit its SI base-unit exponents); keeping the known units in one table means a unit
//! crate cannot declare a unit its modelDescription does not explain.

/// SI base-unit exponents of a unit (only the base units these units use).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Dimension {
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
}

/// A row of [`KNOWN`]: name, the exponents of kg, m, s and rad, and the envelope.
type Known = (&'static str, i32, i32, i32, i32, (f64, f64));

/// (name, kg, m, s, rad, envelope) for every unit the glue can declare. The envelope is the
/// range a Real *parameter* in that unit gets when its unit declares no bounds of its own:
/// what any road, vehicle or bridge can have in SI, with orders of magnitude to spare, so
/// that a junk value (`1e300`, `-1e300`) is refused at the boundary while every real one
/// passes (the model still checks its own conditions, such as a positive mass).
const KNOWN: &[Known] = &[
    ("s", 0, 0, 1, 0, (-1e6, 1e6)),
    ("Hz", 0, 0, -1, 0, (0.0, 1e6)),
    ("m", 0, 1, 0, 0, (-1e6, 1e6)),
    ("m2", 0, 2, 0, 0, (0.0, 1e12)),
    ("m3/cycle", 0, 3, 0, 0, (0.0, 1.0)),
    ("m/s", 0, 1, -1, 0, (-1e4, 1e4)),
    ("m/s2", 0, 1, -2, 0, (-1e6, 1e6)),
    ("rad", 0, 0, 0, 1, (-1e3, 1e3)),
    ("rad/s", 0, 0, -1, 1, (-1e6, 1e6)),
    ("kg", 1, 0, 0, 0, (0.0, 1e9)),
    ("kg.m2", 1, 2, 0, 0, (0.0, 1e12)),
    ("kg/m3", 1, -3, 0, 0, (0.0, 1e6)),
    ("N", 1, 1, -2, 0, (-1e10, 1e10)),
    ("N/m", 1, 0, -2, 0, (0.0, 1e13)),
    ("N.s/m", 1, 0, -1, 0, (0.0, 1e12)),
    ("N.m", 1, 2, -2, 0, (-1e16, 1e16)),
    ("N.m2", 1, 3, -2, 0, (0.0, 1e18)),
    ("kg/m", 1, -1, 0, 0, (0.0, 1e9)),
    ("Pa", 1, -1, -2, 0, (0.0, 1e13)),
];

/// The envelope of a dimensionless Real parameter (ratios, exponents, damping).
pub const DIMENSIONLESS_ENVELOPE: (f64, f64) = (-1e6, 1e6);

/// The default range `(min, max)` of a Real parameter in unit `name` (`None`:
/// dimensionless); `None` for a unit this table does not know.
pub fn envelope(name: Option<&str>) -> Option<(f64, f64)> {
    match name {
        None => Some(DIMENSIONLESS_ENVELOPE),
        Some(name) => KNOWN.iter().find(|row| row.0 == name).map(|row| row.5),
    }
}

/// The base-unit exponents of a known unit name.
pub fn dimension(name: &str) -> Option<Dimension> {
    KNOWN
        .iter()
        .find(|row| row.0 == name)
        .map(|&(_, kg, m, s, rad, _)| Dimension { kg, m, s, rad })
}
