//! The `vehicle` unit's `[vehicle]` table in a study (`kind = "vehicle"`): a preset, a
//! parameter file of the unit (`preset = "my_truck.ssv"`, its FMI names, as
//! `examples/vehicles/*.ssv`) or every parameter given in the table; keys given in the table
//! override the preset's ([`vehicle_api::VehicleTable`]).

use std::path::Path;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use vehicle_api::{Built, TableError, TireDamping, VehicleTable, table::ReadFile};

use crate::{AXLES, Preset, Vehicle, VehicleError, VehicleParams};

/// The `vehicle` unit: a rigid body on 1 to 5 axles of two wheels.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Table {
    /// A preset ("sprung_mass", "quarter_car", "half_car", "hs20_rigid", "class9") or a
    /// parameter file of the unit (`.ssv`, relative to the study file); the keys below
    /// override it, and without one every key below must be given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Tire damping (N·s/m), in [0, 1e6]: one value for every tire or one per axle (instead
    /// of c_tire).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tire_damping: Option<TireDamping>,
    /// Axles, 1 to 5.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axles: Option<usize>,
    /// Body (sprung) mass (kg), > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m_body: Option<f64>,
    /// Body pitch inertia about its centre of mass (kg·m²), > 0 with two or more axles.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub i_pitch: Option<f64>,
    /// Body roll inertia (kg·m²), > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub i_roll: Option<f64>,
    /// Axle positions behind the body's centre of mass (lengths, one per axle; negative
    /// ahead of it).
    #[serde(
        default,
        deserialize_with = "us_customary::text::opt_lengths",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(with = "Option<Vec<us_customary::text::Length>>")]
    pub axle_x: Option<Vec<f64>>,
    /// Wheel gauge of each axle (lengths), > 0.
    #[serde(
        default,
        deserialize_with = "us_customary::text::opt_lengths",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(with = "Option<Vec<us_customary::text::Length>>")]
    pub track: Option<Vec<f64>>,
    /// Unsprung mass of each axle (kg, half per wheel), ≥ 0; 0: suspension and tire in series.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m_axle: Option<Vec<f64>>,
    /// Suspension stiffness per wheel of each axle (N/m), > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_susp: Option<Vec<f64>>,
    /// Suspension damping per wheel of each axle (N·s/m), ≥ 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c_susp: Option<Vec<f64>>,
    /// Tire stiffness per wheel of each axle (N/m), ≥ 0 (> 0 on an axle with mass).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_tire: Option<Vec<f64>>,
    /// Tire damping per wheel of each axle (N·s/m), ≥ 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c_tire: Option<Vec<f64>>,
    /// Load-equalizing group of each axle: consecutive axles with one nonzero number share
    /// their load (a tandem or tridem); 0: its own suspension (none without a preset).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub group: Option<Vec<i32>>,
    /// Each equalizer's inertia reduced to its mounts (kg), > 0; default 30.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m_equalizer: Option<f64>,
    /// Each equalizer's damping reduced to its mounts (N·s/m), ≥ 0; default 30 000.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c_equalizer: Option<f64>,
}

/// The parameters of a preset by name, or of a `.ssv` parameter file read by `read`.
fn preset(name: &str, read: ReadFile<'_>) -> Result<VehicleParams, TableError> {
    if let Some(p) = Preset::ALL.into_iter().find(|p| p.name() == name) {
        return Ok(p.params());
    }
    let bad = |reason: String| TableError::key("preset", format!("{name:?}"), reason);
    if !name.ends_with(".ssv") {
        let names: Vec<&str> = Preset::ALL.iter().map(|p| p.name()).collect();
        return Err(bad(format!(
            "not a preset ({}) nor a parameter file (.ssv)",
            names.join(", ")
        )));
    }
    // Every parameter must be in the file: start from nothing the unit would not take.
    let mut p = VehicleParams {
        axles: 0,
        ..Preset::QuarterCar.params()
    };
    for (fmi, v) in read(name).map_err(bad)? {
        p.set_fmi(&fmi, v).map_err(bad)?;
    }
    if p.axles == 0 {
        return Err(bad("the file sets no `axles`".into()));
    }
    Ok(p)
}

/// `e` named as the table names its keys: `k_susp[2]` is the table's `k_susp`, axle 2.
pub(crate) fn table_error(e: VehicleError) -> TableError {
    match e {
        VehicleError::InvalidParameter {
            name,
            value,
            requirement,
        } => {
            let (key, axle) = match name.split_once('[') {
                Some((key, k)) => (key, format!(" (axle {})", k.trim_end_matches(']'))),
                None => (name.as_str(), String::new()),
            };
            TableError::key(
                key.to_lowercase(),
                value,
                format!("must be {requirement}{axle}"),
            )
        }
        other => TableError::Model {
            what: "vehicle parameters",
            cause: Box::new(other),
        },
    }
}

/// `list` into `target` (one value per axle), or the error of key `key`.
fn per_axle<T: Copy + std::fmt::Debug>(
    key: &str,
    list: &[T],
    target: &mut [T],
) -> Result<(), TableError> {
    if list.len() != target.len() {
        return Err(TableError::key(
            key,
            format!("{list:?}"),
            format!(
                "has {} value(s), must have one per axle ({})",
                list.len(),
                target.len()
            ),
        ));
    }
    target.copy_from_slice(list);
    Ok(())
}

impl Table {
    /// Every key of `p` given (the axle groups and equalizers when there are groups), beside
    /// the preset `preset`.
    pub fn of_params(p: &VehicleParams, preset: Option<String>) -> Self {
        let n = p.axles;
        let list = |v: &[f64; AXLES]| Some(v[..n].to_vec());
        let grouped = p.group[..n].iter().any(|&g| g != 0);
        Self {
            preset,
            tire_damping: None,
            axles: Some(n),
            m_body: Some(p.m_body),
            i_pitch: Some(p.i_pitch),
            i_roll: Some(p.i_roll),
            axle_x: list(&p.axle_x),
            track: list(&p.track),
            m_axle: list(&p.m_axle),
            k_susp: list(&p.k_susp),
            c_susp: list(&p.c_susp),
            k_tire: list(&p.k_tire),
            c_tire: list(&p.c_tire),
            group: grouped.then(|| p.group[..n].to_vec()),
            m_equalizer: grouped.then_some(p.m_equalizer),
            c_equalizer: grouped.then_some(p.c_equalizer),
        }
    }

    /// Every key of `preset` given, no preset named (the template's example).
    pub fn of_preset(preset: Preset) -> Self {
        Self::of_params(&preset.params(), None)
    }

    /// The unit's parameters: the preset's, then every key given.
    ///
    /// # Errors
    /// A key missing without a preset, a list of the wrong length, a value the model refuses.
    pub fn params(&self, read: ReadFile<'_>) -> Result<VehicleParams, TableError> {
        let missing = |key: &str| {
            TableError::key(
                key,
                "(none)",
                "must be given when there is no preset".into(),
            )
        };
        let mut base = match &self.preset {
            Some(name) => preset(name, read)?,
            None => VehicleParams {
                axles: self.axles.ok_or_else(|| missing("axles"))?,
                ..Preset::QuarterCar.params()
            },
        };
        let given = self.preset.is_some();
        if let Some(n) = self.axles {
            base.axles = n;
        }
        if !(1..=AXLES).contains(&base.axles) {
            return Err(TableError::key(
                "axles",
                base.axles,
                format!("must be 1 to {AXLES}"),
            ));
        }
        let n = base.axles;
        for (key, value, target) in [
            ("m_body", self.m_body, &mut base.m_body),
            ("i_pitch", self.i_pitch, &mut base.i_pitch),
            ("i_roll", self.i_roll, &mut base.i_roll),
        ] {
            match value {
                Some(v) => *target = v,
                None if !given => return Err(missing(key)),
                None => {}
            }
        }
        let c_tire = match &self.tire_damping {
            Some(t) => Some(t.values(n, "tire_damping")?),
            None => self.c_tire.clone(),
        };
        for (key, value, target) in [
            ("axle_x", &self.axle_x, &mut base.axle_x),
            ("track", &self.track, &mut base.track),
            ("m_axle", &self.m_axle, &mut base.m_axle),
            ("k_susp", &self.k_susp, &mut base.k_susp),
            ("c_susp", &self.c_susp, &mut base.c_susp),
            ("k_tire", &self.k_tire, &mut base.k_tire),
            ("c_tire", &c_tire, &mut base.c_tire),
        ] {
            match value {
                Some(list) => per_axle(key, list, &mut target[..n])?,
                None if !given => return Err(missing(key)),
                None => {}
            }
        }
        // Optional even without a preset: no groups, the default equalizers.
        if let Some(list) = &self.group {
            per_axle("group", list, &mut base.group[..n])?;
        }
        base.m_equalizer = self.m_equalizer.unwrap_or(base.m_equalizer);
        base.c_equalizer = self.c_equalizer.unwrap_or(base.c_equalizer);
        base.validate().map_err(table_error)?;
        Ok(base)
    }
}

impl VehicleTable for Table {
    type Model = Vehicle;
    const UNIT: &'static str = "vehicle";
    const SLIP_KEYS: &'static [(&'static str, &'static str)] = &[
        ("m_body", "kg"),
        ("m_axle", "kg"),
        ("k_susp", "N/m"),
        ("k_tire", "N/m"),
    ];

    fn build(&self, read: ReadFile<'_>) -> Result<Built<Vehicle>, TableError> {
        let params = self.params(read)?;
        let model = Vehicle::new(VehicleParams {
            x0: 0.0,
            y0: 0.0,
            speed: 0.0,
            ..params.clone()
        })
        .map_err(table_error)?;
        let n = 2 * params.axles;
        let name = self.preset.as_deref().unwrap_or("custom");
        let name = Path::new(name)
            .file_stem()
            .map_or(name.to_owned(), |s| s.to_string_lossy().into_owned());
        let mut parameters = params.parameters();
        parameters.retain(|p| !matches!(p.name.as_str(), "speed" | "x0" | "y0"));
        let axles = params.axles;
        Ok(Built {
            model,
            parameters,
            axle_names: (1..=axles).map(|k| format!("axle{k}")).collect(),
            text: format!(
                "{name} vehicle ({axles} axle{}, {:.1} kN)",
                if axles == 1 { "" } else { "s" },
                params.weight() / 1e3
            ),
            c_tire: (0..n).map(|w| params.c_tire[w / 2]).collect(),
            tire_mass: (0..n)
                .map(|w| (params.k_tire[w / 2], params.m_axle[w / 2]))
                .collect(),
            is_seed_truck: false,
        })
    }

    /// One damping per axle: its left wheel's (both wheels of an axle are alike).
    fn with_tire_damping(&self, c: &[f64]) -> Self {
        Table {
            tire_damping: Some(TireDamping::Each(c.iter().step_by(2).copied().collect())),
            ..self.clone()
        }
    }

    fn named(name: &str) -> Option<Self> {
        Some(Table {
            preset: Some(name.to_owned()),
            ..Table::default()
        })
    }

    /// The `half_car` preset's parameters, every key given.
    fn example() -> Self {
        Self::of_preset(Preset::HalfCar)
    }

    fn of_axles(loads: &[f64], spacings: &[f64], track: f64) -> Option<Result<Self, TableError>> {
        Some(Table::weighed(loads, spacings, track))
    }

    fn parameter_file(&mut self) -> Option<&mut String> {
        self.preset.as_mut().filter(|name| name.ends_with(".ssv"))
    }

    fn resolved(&self, read: ReadFile<'_>) -> Result<Self, TableError> {
        Ok(Self::of_params(&self.params(read)?, self.preset.clone()))
    }
}
