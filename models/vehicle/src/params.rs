//! The vehicle's parameters, in SI, and their checks.
//!
//! Axle arrays have [`AXLES`] entries; only the first `axles` are read, the rest may hold
//! anything finite. Suspension and tire data are per wheel (both wheels of an axle are
//! alike). `axle_x[k]` is measured backwards from the body's centre of mass, so a front axle
//! has a negative value.

use crate::VehicleError;
use serde::{Deserialize, Serialize};

/// Most axles a vehicle has.
pub const AXLES: usize = 5;
/// Most wheels (two per axle).
pub const WHEELS: usize = 2 * AXLES;
/// Standard gravity (m/s²).
pub const G: f64 = 9.80665;

/// Parameters of a [`crate::Vehicle`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Number of axles, 1..=5.
    pub axles: usize,
    /// Body (sprung) mass (kg).
    pub m_body: f64,
    /// Body pitch inertia about its centre of mass (kg·m²); not read with one axle.
    pub i_pitch: f64,
    /// Body roll inertia about its centre of mass (kg·m²).
    pub i_roll: f64,
    /// Axle position behind the body's centre of mass (m; negative ahead of it).
    pub axle_x: [f64; AXLES],
    /// Wheel gauge of each axle (m).
    pub track: [f64; AXLES],
    /// Unsprung mass of each axle (kg), half on each wheel; 0: none.
    pub m_axle: [f64; AXLES],
    /// Suspension stiffness per wheel (N/m).
    pub k_susp: [f64; AXLES],
    /// Suspension damping per wheel (N·s/m).
    pub c_susp: [f64; AXLES],
    /// Tire stiffness per wheel (N/m); with `m_axle = 0`, 0 means no tire (the suspension
    /// stands on the contact point: the moving sprung mass of the literature).
    pub k_tire: [f64; AXLES],
    /// Tire damping per wheel (N·s/m).
    pub c_tire: [f64; AXLES],
    /// Speed along the road (m/s): negative towards −x, the vehicle turned around
    /// ([`crate::Vehicle::wheel_positions`]).
    pub speed: f64,
    /// Position of axle 1 at t = 0 (m).
    pub x0: f64,
    /// Lateral offset of the vehicle's centre line (m, left +).
    pub y0: f64,
    /// Load-equalizing group of each axle: consecutive axles with the same nonzero number
    /// share their load through equalizers on each side (a tandem or tridem); 0: the axle is
    /// on its own suspension.
    #[serde(default)]
    pub group: [i32; AXLES],
    /// Inertia of each equalizer reduced to its suspension mounts, `I/ℓ²` (kg); read only when
    /// a group exists.
    #[serde(default = "default_m_equalizer")]
    pub m_equalizer: f64,
    /// Damping of each equalizer's motion on the frame, reduced to its suspension mounts
    /// like [`VehicleParams::m_equalizer`] (N·s/m): the friction of its pivot and of the
    /// spring ends sliding in their hangers as a viscous equivalent. Read only when a group
    /// exists.
    #[serde(default = "default_c_equalizer")]
    pub c_equalizer: f64,
}

/// Default [`VehicleParams::m_equalizer`] (kg): a 25 kg cast rocker 0.5 m long pivoted at its
/// centre, the leaf springs' ends at its tips, each axle at a spring's middle, so an axle's
/// mount moves `ℓ = L/4` per radian: `I/ℓ² = (25 · 0.5²/12) / 0.125² ≈ 33 kg`, rounded to 30
/// (an estimate: the equalizer's mode lies far above the body's, its mass matters little).
pub const DEFAULT_M_EQUALIZER: f64 = 30.0;

fn default_m_equalizer() -> f64 {
    DEFAULT_M_EQUALIZER
}

/// Default [`VehicleParams::c_equalizer`] (N·s/m): the viscous equivalent (equal work per
/// cycle, `c = 4F/(πωX)`) of a Coulomb friction of about 3 kN at the equalizer's mounts, 8 %
/// of a tandem wheel's 37 kN, at the walking mode's 12.8 Hz and 1.5 mm: a third of the
/// dissertation's leaf-spring friction ratio (appendix A, 3.2 kips on 14.2 kips springs).
/// It damps class 9's walking modes to 7–8 % of critical (docs/vehicles.md, "The walking
/// mode").
pub const DEFAULT_C_EQUALIZER: f64 = 30e3;

fn default_c_equalizer() -> f64 {
    DEFAULT_C_EQUALIZER
}

impl Default for VehicleParams {
    /// The quarter car ([`crate::Preset::QuarterCar`]).
    fn default() -> Self {
        crate::Preset::QuarterCar.params()
    }
}

fn invalid(name: String, value: f64, requirement: &'static str) -> VehicleError {
    VehicleError::InvalidParameter {
        name,
        value,
        requirement,
    }
}

impl VehicleParams {
    /// Total weight (N).
    pub fn weight(&self) -> f64 {
        (self.m_body + self.m_axle[..self.axles].iter().sum::<f64>()) * G
    }

    /// Checks every parameter read; the error names the first bad one.
    ///
    /// # Errors
    /// [`VehicleError::InvalidParameter`].
    pub fn validate(&self) -> Result<(), VehicleError> {
        if !(1..=AXLES).contains(&self.axles) {
            return Err(invalid("axles".into(), self.axles as f64, "in 1..=5"));
        }
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(invalid(name.into(), v, "finite and > 0"))
            }
        };
        let non_negative = |name: String, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(invalid(name, v, "finite and >= 0"))
            }
        };
        positive("m_body", self.m_body)?;
        positive("I_roll", self.i_roll)?;
        if self.axles > 1 {
            positive("I_pitch", self.i_pitch)?;
        }
        // A negative speed is opposing traffic (the vehicle turned around).
        for (name, v) in [("speed", self.speed), ("x0", self.x0), ("y0", self.y0)] {
            if !v.is_finite() {
                return Err(invalid(name.into(), v, "finite"));
            }
        }
        for k in 0..self.axles {
            let n = |s: &str| format!("{s}[{}]", k + 1);
            if !self.axle_x[k].is_finite() {
                return Err(invalid(n("axle_x"), self.axle_x[k], "finite"));
            }
            positive(&n("track"), self.track[k])?;
            non_negative(n("m_axle"), self.m_axle[k])?;
            positive(&n("k_susp"), self.k_susp[k])?;
            non_negative(n("c_susp"), self.c_susp[k])?;
            non_negative(n("k_tire"), self.k_tire[k])?;
            non_negative(n("c_tire"), self.c_tire[k])?;
            if self.m_axle[k] > 0.0 && self.k_tire[k] == 0.0 {
                return Err(invalid(n("k_tire"), 0.0, "> 0 on an axle with mass"));
            }
            if self.m_axle[k] == 0.0 && self.k_tire[k] == 0.0 && self.c_tire[k] != 0.0 {
                return Err(invalid(
                    n("c_tire"),
                    self.c_tire[k],
                    "0 without a tire (k_tire = 0)",
                ));
            }
            // A massless node between a bare spring and a damped tire cannot move once the
            // tire lifts off (its position would jump): refused rather than regularised.
            if self.m_axle[k] == 0.0 && self.c_tire[k] > 0.0 && self.c_susp[k] == 0.0 {
                return Err(invalid(
                    n("c_susp"),
                    0.0,
                    "> 0 when m_axle = 0 and c_tire > 0 (a massless wheel needs a damped suspension)",
                ));
            }
        }
        self.validate_groups()?;
        if self.axles > 1
            && self.axle_x[..self.axles]
                .iter()
                .all(|&a| a == self.axle_x[0])
        {
            return Err(invalid(
                "axle_x[2]".into(),
                self.axle_x[1],
                "different from axle_x[1] (two axles at one place hold no pitch)",
            ));
        }
        Ok(())
    }

    /// Groups are runs of at least two consecutive axles, numbered 0..=5, with an equalizer
    /// mass > 0 if any.
    fn validate_groups(&self) -> Result<(), VehicleError> {
        let groups = &self.group[..self.axles];
        for (k, &g) in groups.iter().enumerate() {
            let name = format!("group[{}]", k + 1);
            if !(0..=AXLES as i32).contains(&g) {
                return Err(invalid(name, f64::from(g), "in 0..=5"));
            }
            if g == 0 {
                continue;
            }
            let members: Vec<usize> = (0..self.axles).filter(|&j| groups[j] == g).collect();
            if members.len() < 2 {
                return Err(invalid(
                    name,
                    f64::from(g),
                    "shared by at least two axles (a group of one has nothing to equalize with; 0 for none)",
                ));
            }
            if members.windows(2).any(|w| w[1] != w[0] + 1) {
                return Err(invalid(
                    name,
                    f64::from(g),
                    "shared by consecutive axles only (equalizers join neighbours)",
                ));
            }
        }
        if groups.iter().any(|&g| g != 0)
            && !(self.m_equalizer.is_finite() && self.m_equalizer > 0.0)
        {
            return Err(invalid(
                "m_equalizer".into(),
                self.m_equalizer,
                "finite and > 0 when an axle group exists",
            ));
        }
        if groups.iter().any(|&g| g != 0)
            && !(self.c_equalizer.is_finite() && self.c_equalizer >= 0.0)
        {
            return Err(invalid(
                "c_equalizer".into(),
                self.c_equalizer,
                "finite and >= 0 when an axle group exists",
            ));
        }
        Ok(())
    }

    /// Every parameter by its FMI name with its value (the Integers of
    /// [`VehicleParams::is_integer`] as whole numbers), in the order of the unit's table: what
    /// a parameter file or a system sets.
    pub fn fmi_values(&self) -> Vec<(String, f64)> {
        let mut out = vec![("axles".to_owned(), self.axles as f64)];
        for (name, v) in [
            ("m_body", self.m_body),
            ("I_pitch", self.i_pitch),
            ("I_roll", self.i_roll),
        ] {
            out.push((name.to_owned(), v));
        }
        let arrays = [
            ("axle_x", self.axle_x),
            ("track", self.track),
            ("m_axle", self.m_axle),
            ("k_susp", self.k_susp),
            ("c_susp", self.c_susp),
            ("k_tire", self.k_tire),
            ("c_tire", self.c_tire),
        ];
        for (name, values) in arrays {
            for (k, v) in values.iter().enumerate() {
                out.push((format!("{name}[{}]", k + 1), *v));
            }
        }
        for (name, v) in [("speed", self.speed), ("x0", self.x0), ("y0", self.y0)] {
            out.push((name.to_owned(), v));
        }
        for (k, g) in self.group.iter().enumerate() {
            out.push((format!("group[{}]", k + 1), f64::from(*g)));
        }
        out.push(("m_equalizer".to_owned(), self.m_equalizer));
        out.push(("c_equalizer".to_owned(), self.c_equalizer));
        out
    }

    /// [`Self::fmi_values`] with their types, as a study writes them.
    pub fn parameters(&self) -> Vec<vehicle_api::Parameter> {
        self.fmi_values()
            .into_iter()
            .map(|(name, value)| vehicle_api::Parameter {
                integer: Self::is_integer(&name),
                name,
                value,
            })
            .collect()
    }

    /// Sets the parameter of FMI name `name` (`k_susp[2]`, as [`Self::fmi_values`] names it)
    /// to `v` (an Integer's whole number), unchecked: what a parameter file sets.
    ///
    /// # Errors
    /// A name that is no parameter of the unit, or an axle index outside 1 to [`AXLES`].
    pub fn set_fmi(&mut self, name: &str, v: f64) -> Result<(), String> {
        let not_ours = || format!("{name}: not a parameter of the vehicle unit");
        let (base, index) = match name.split_once('[') {
            Some((base, rest)) => {
                let k: usize = rest
                    .strip_suffix(']')
                    .and_then(|k| k.parse().ok())
                    .filter(|k| (1..=AXLES).contains(k))
                    .ok_or_else(|| format!("{name}: not an axle index 1 to {AXLES}"))?;
                (base, Some(k - 1))
            }
            None => (name, None),
        };
        let target = match (base, index) {
            ("axles", None) => {
                self.axles = v as usize;
                return Ok(());
            }
            ("group", Some(k)) => {
                self.group[k] = v as i32;
                return Ok(());
            }
            ("m_body", None) => &mut self.m_body,
            ("m_equalizer", None) => &mut self.m_equalizer,
            ("c_equalizer", None) => &mut self.c_equalizer,
            ("I_pitch", None) => &mut self.i_pitch,
            ("I_roll", None) => &mut self.i_roll,
            ("speed", None) => &mut self.speed,
            ("x0", None) => &mut self.x0,
            ("y0", None) => &mut self.y0,
            (base, Some(k)) => match base {
                "axle_x" => &mut self.axle_x[k],
                "track" => &mut self.track[k],
                "m_axle" => &mut self.m_axle[k],
                "k_susp" => &mut self.k_susp[k],
                "c_susp" => &mut self.c_susp[k],
                "k_tire" => &mut self.k_tire[k],
                "c_tire" => &mut self.c_tire[k],
                _ => return Err(not_ours()),
            },
            _ => return Err(not_ours()),
        };
        *target = v;
        Ok(())
    }

    /// Whether the FMI parameter `name` is an Integer (`axles`, `group[k]`); the others are
    /// Real.
    pub fn is_integer(name: &str) -> bool {
        name == "axles" || name.starts_with("group[")
    }

    /// The axle of wheel `i` (0-based) and the wheel's lateral arm (m, left +).
    pub fn wheel_arm(&self, i: usize) -> (usize, f64) {
        let k = i / 2;
        let half = 0.5 * self.track[k];
        (k, if i.is_multiple_of(2) { half } else { -half })
    }
}
