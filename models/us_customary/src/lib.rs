//! Unit conversion factors, written out once.
//!
//! The dissertation gives its data in kips, inches, feet, slugs and mph; every unit of this
//! workspace works in SI. Source data are converted with these factors, in one place per
//! data set, with the source value written beside the converted one.
#![forbid(unsafe_code)]

pub mod text;

/// Standard gravity (m/s²).
pub const G: f64 = 9.80665;
/// One inch in metres (exact).
pub const INCH: f64 = 0.0254;
/// One foot in metres (exact).
pub const FOOT: f64 = 0.3048;
/// One pound-force in newtons.
pub const LBF: f64 = 4.448_221_615_260_5;
/// One kip (1000 lbf) in newtons.
pub const KIP: f64 = 1000.0 * LBF;
/// One slug (lbf·s²/ft) in kilograms.
pub const SLUG: f64 = LBF / FOOT;
/// One mile per hour in m/s (exact).
pub const MPH: f64 = 1609.344 / 3600.0;
/// Mass unit kip·s²/in in kilograms.
pub const KIP_S2_PER_IN: f64 = KIP / INCH;
/// Rotational inertia unit kip·in·s² in kg·m².
pub const KIP_IN_S2: f64 = KIP * INCH;
/// Stiffness unit kip/in in N/m.
pub const KIP_PER_IN: f64 = KIP / INCH;
/// Damping unit kip·s/in in N·s/m.
pub const KIP_S_PER_IN: f64 = KIP / INCH;
/// Plate rigidity unit lb·ft in N·m.
pub const LBF_FT: f64 = LBF * FOOT;
/// Pressure unit lb/ft² (psf) in Pa.
pub const PSF: f64 = LBF / (FOOT * FOOT);
/// Pressure unit lb/in² (psi) in Pa.
pub const PSI: f64 = LBF / (INCH * INCH);
/// Density unit slug/ft³ in kg/m³.
pub const SLUG_PER_FT3: f64 = SLUG / (FOOT * FOOT * FOOT);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_match_design_md() {
        // DESIGN.md quotes 1 kip = 4448.2216 N and 1 slug = 14.593903 kg.
        assert!((KIP - 4448.2216).abs() < 1e-4);
        assert!((SLUG - 14.593903).abs() < 1e-6);
        assert!((MPH - 0.44704).abs() < 1e-12);
    }
}
