//! The chapter VII T-beam deck's cross-section, chosen to reproduce the published rigidities.
//!
//! The dissertation gives only the rigidities per unit width, by Cusens & Pama's formulas
//! (`Dx = E Ix/bx = 7983.53 E`, `Dy = E Iy/by = 883.36 E`, `2H = Bxy + Byx + E t³/6 = 117.72 E`,
//! in³, with `B = G k1 h t³ / b`, `k1 = 0.30` for the girders and `0.29` for the diaphragms,
//! `E = 3.5e6 psi`, `ν = 0.15`); its section figure is lost. [`TBeamSection::default`] is a
//! section that reproduces all three to 0.03 %: the 0.58 ft (6.96 in) slab on four longitudinal
//! girders (spacing `b/4` = 128 in, webs 8.55 in × 77.77 in below the slab, 84.7 in deep overall,
//! span/depth 16) and five transverse diaphragms (spacing `a/5` = 270 in, at `x = (k + ½)a/5`, one
//! at mid-span; webs 8.5 in × 41.91 in). The low torsional rigidity (H/Dy = 0.066) is what forces
//! webs this slender: a 12 in girder web alone would give `Bxy` = 125 E in³, more than the whole
//! published `2H`. `I` is the T-section of the full flange width `bx` (or `by`) about its own
//! centroid, beam theory (`E`, not `E/(1 − ν²)`), as Cusens & Pama do.

use bridge_plate_model::PlateParams;

use crate::error::FeError;
use us_customary::{INCH, PSI};

/// Cross-section of a slab-on-girder deck with transverse diaphragms (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TBeamSection {
    /// Longitudinal girders, equally spaced at `b / girders`, the outer ones half a spacing from
    /// the free edges.
    pub girders: usize,
    /// Girder web width (m).
    pub girder_web_width: f64,
    /// Girder web height below the slab (m).
    pub girder_web_height: f64,
    /// Cusens & Pama's torsion factor of the girder web (`J = k1 h t³`).
    pub girder_k1: f64,
    /// Transverse diaphragms, equally spaced at `a / diaphragms`, at `x = (k + ½)·a/diaphragms`.
    pub diaphragms: usize,
    /// Diaphragm web width (m).
    pub diaphragm_web_width: f64,
    /// Diaphragm web height below the slab (m).
    pub diaphragm_web_height: f64,
    /// Torsion factor of the diaphragm web.
    pub diaphragm_k1: f64,
    /// Young's modulus of the concrete (Pa).
    pub e: f64,
    /// Poisson's ratio of the concrete.
    pub nu: f64,
}

impl Default for TBeamSection {
    /// The section described in the module text (E = 3.5e6 psi, ν = 0.15, dissertation ch. V).
    fn default() -> Self {
        Self {
            girders: 4,
            girder_web_width: 8.55 * INCH,
            girder_web_height: 77.77 * INCH,
            girder_k1: 0.30,
            diaphragms: 5,
            diaphragm_web_width: 8.5 * INCH,
            diaphragm_web_height: 41.91 * INCH,
            diaphragm_k1: 0.29,
            e: 3.5e6 * PSI,
            nu: 0.15,
        }
    }
}

/// Smeared (equivalent orthotropic plate) properties of a section on a deck.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquivalentPlate {
    /// Dx = E Ix / bx (N·m).
    pub dx: f64,
    /// Dy = E Iy / by (N·m).
    pub dy: f64,
    /// H = (Bxy + Byx + E t³/6) / 2 (N·m).
    pub h: f64,
    /// Mass per unit area of slab, girders and diaphragms smeared (kg/m²).
    pub mass_per_area: f64,
}

/// Second moment of area of a T: flange `bf × t` on a web `tw × hw`, about its centroid.
pub fn t_section_inertia(bf: f64, t: f64, tw: f64, hw: f64) -> f64 {
    let (a1, a2) = (bf * t, tw * hw);
    let (y1, y2) = (0.5 * t, t + 0.5 * hw);
    let yc = (a1 * y1 + a2 * y2) / (a1 + a2);
    bf * t.powi(3) / 12.0 + a1 * (yc - y1).powi(2) + tw * hw.powi(3) / 12.0 + a2 * (y2 - yc).powi(2)
}

impl TBeamSection {
    /// Shear modulus G = E / 2(1 + ν) (Pa).
    pub fn shear_modulus(&self) -> f64 {
        self.e / (2.0 * (1.0 + self.nu))
    }

    /// Girder spacing `b / girders` (m).
    pub fn girder_spacing(&self, b: f64) -> f64 {
        b / self.girders as f64
    }

    /// Diaphragm spacing `a / diaphragms` (m).
    pub fn diaphragm_spacing(&self, a: f64) -> f64 {
        a / self.diaphragms as f64
    }

    /// Check the dimensions.
    ///
    /// # Errors
    /// [`FeError::InvalidParameter`] naming the first bad field.
    pub fn validate(&self) -> Result<(), FeError> {
        for (name, value) in [
            ("girder_web_width", self.girder_web_width),
            ("girder_web_height", self.girder_web_height),
            ("diaphragm_web_width", self.diaphragm_web_width),
            ("diaphragm_web_height", self.diaphragm_web_height),
            ("e", self.e),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(FeError::InvalidParameter {
                    name,
                    value,
                    requirement: "finite and > 0",
                });
            }
        }
        for (name, value) in [
            ("girder_k1", self.girder_k1),
            ("diaphragm_k1", self.diaphragm_k1),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(FeError::InvalidParameter {
                    name,
                    value,
                    requirement: "finite and >= 0",
                });
            }
        }
        if !(self.nu.is_finite() && (0.0..0.5).contains(&self.nu)) {
            return Err(FeError::InvalidParameter {
                name: "nu",
                value: self.nu,
                requirement: "in [0, 0.5)",
            });
        }
        for (name, n) in [("girders", self.girders), ("diaphragms", self.diaphragms)] {
            if n == 0 {
                return Err(FeError::InvalidParameter {
                    name,
                    value: 0.0,
                    requirement: ">= 1",
                });
            }
        }
        Ok(())
    }

    /// Cusens & Pama's rigidities of this section on an `a × b` deck with slab thickness `t` and
    /// density `rho` (the dissertation's formulas, so the default section reproduces its
    /// numbers).
    pub fn equivalent_plate(&self, a: f64, b: f64, t: f64, rho: f64) -> EquivalentPlate {
        let (bx, by) = (self.girder_spacing(b), self.diaphragm_spacing(a));
        let (tw, hw) = (self.girder_web_width, self.girder_web_height);
        let (ty, hy) = (self.diaphragm_web_width, self.diaphragm_web_height);
        let g = self.shear_modulus();
        let b_xy = g * self.girder_k1 * hw * tw.powi(3) / bx;
        let b_yx = g * self.diaphragm_k1 * hy * ty.powi(3) / by;
        EquivalentPlate {
            dx: self.e * t_section_inertia(bx, t, tw, hw) / bx,
            dy: self.e * t_section_inertia(by, t, ty, hy) / by,
            h: 0.5 * (b_xy + b_yx + self.e * t.powi(3) / 6.0),
            mass_per_area: rho * (t + tw * hw / bx + ty * hy / by),
        }
    }

    /// `deck` as the orthotropic plate of this section: its Cusens–Pama rigidities, its real
    /// mass per area (slab, girder and diaphragm webs smeared) as the density over the slab,
    /// D1 = 0.
    pub fn smeared_plate(&self, deck: &PlateParams) -> PlateParams {
        let eq = self.equivalent_plate(deck.a, deck.b, deck.h, deck.rho);
        PlateParams {
            dx: eq.dx,
            dy: eq.dy,
            h_torsion: eq.h,
            d1: Some(0.0),
            rho: eq.mass_per_area / deck.h,
            ..deck.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default section on the chapter VII deck reproduces the published rigidities per
    /// unit width (in³, times E): 7983.53, 883.36 and 2H = 117.72, to 0.05 %. With
    /// E = 3.5e6 psi these are Dx = 2.3285e9, Dy = 0.2577e9 and 2H = 0.0343e9 lb·ft; the
    /// dissertation prints 0.2575e9 and 0.0342e9 (cut, not rounded: −0.06 % and −0.4 %), and the
    /// deck's default parameters carry the printed values.
    #[test]
    fn default_section_reproduces_the_dissertation_rigidities() {
        let d = PlateParams::default();
        let s = TBeamSection::default();
        let eq = s.equivalent_plate(d.a, d.b, d.h, d.rho);
        let in3 = |v: f64| v / s.e / INCH.powi(3);
        for (ours, published) in [
            (in3(eq.dx), 7983.53),
            (in3(eq.dy), 883.36),
            (in3(2.0 * eq.h), 117.72),
        ] {
            assert!(
                ((ours - published) / published).abs() < 5e-4,
                "{ours} vs {published}"
            );
        }
        let lbft = us_customary::LBF_FT;
        assert!((eq.dx / lbft / 1e9 - 2.3285).abs() < 1e-3);
        assert!((eq.dy / lbft / 1e9 - 0.2577).abs() < 1e-4);
        assert!((2.0 * eq.h / lbft / 1e9 - 0.0343).abs() < 1e-4);
        // The deck's own plate parameters: the printed digits.
        assert!(((eq.dx - d.dx) / d.dx).abs() < 1e-3);
        assert!(((eq.dy - d.dy) / d.dy).abs() < 1e-3);
        assert!(((eq.h - d.h_torsion) / d.h_torsion).abs() < 5e-3);
    }

    #[test]
    fn t_section_inertia_of_a_rectangle() {
        // A "T" with a web as wide as the flange is one rectangle of depth t + hw.
        let i = t_section_inertia(2.0, 0.5, 2.0, 1.5);
        assert!((i - 2.0 * 2.0f64.powi(3) / 12.0).abs() < 1e-12);
    }
}
