//! The HS20 truck's `[vehicle]` table in a study (`kind = "hs20"`): the tire damping and the
//! two model options, and what the `truck_hs20` unit is given of them
//! ([`vehicle_api::VehicleTable`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use vehicle_api::{Built, Parameter, TableError, TireDamping, VehicleTable, table::ReadFile};

use crate::{Coupling, FrictionLaw, PARAMS, Truck, TruckParams};

/// The HS20-44 tractor–semitrailer's fifth wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum Joint {
    /// The fifth wheel as a constraint.
    #[default]
    Pivot,
    /// Eq. 4.2's lever ratios with its sign errata corrected.
    LeverRatio,
    /// Eq. 4.2 as printed.
    AsPrinted,
}

/// The HS20-44's leaf-spring friction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum Friction {
    /// Single-state elasto-plastic law.
    #[default]
    ElastoPlastic,
    /// The dissertation's ±Fy read literally.
    Coulomb,
}

/// `truck_hs20`: the dissertation's HS20-44 tractor–semitrailer (appendix A).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Hs20 {
    /// Tire damping (N·s/m), in [0, 1e6]: one value for every wheel or six; the seed's truck
    /// has none.
    pub tire_damping: TireDamping,
    /// Tractor–semitrailer joint: "pivot" (fifth wheel as a constraint), "lever-ratio" or
    /// "as-printed" (the dissertation's eq. 4.2).
    pub coupling: Joint,
    /// Leaf-spring friction: "elasto-plastic" or "coulomb" (the dissertation's ±Fy).
    pub friction_law: Friction,
}

impl Hs20 {
    /// The truck model's parameters.
    ///
    /// # Errors
    /// A tire damping that is not one value or six, or outside its bounds.
    pub fn params(&self) -> Result<TruckParams, TableError> {
        let defaults = TruckParams::default();
        let c = self
            .tire_damping
            .values(defaults.c_tire.len(), "tire_damping")?;
        let mut c_tire = defaults.c_tire;
        c_tire.copy_from_slice(&c);
        Ok(TruckParams {
            c_tire,
            coupling: match self.coupling {
                Joint::Pivot => Coupling::Pivot,
                Joint::LeverRatio => Coupling::LeverRatio,
                Joint::AsPrinted => Coupling::LeverRatioAsPrinted,
            },
            friction_law: match self.friction_law {
                Friction::ElastoPlastic => FrictionLaw::ElastoPlastic,
                Friction::Coulomb => FrictionLaw::Coulomb,
            },
            ..defaults
        })
    }
}

impl VehicleTable for Hs20 {
    type Model = Truck;
    const UNIT: &'static str = "truck_hs20";

    fn build(&self, _read: ReadFile<'_>) -> Result<Built<Truck>, TableError> {
        let params = self.params()?;
        let at_rest = TruckParams {
            x0: 0.0,
            y0: 0.0,
            speed: 0.0,
            ..params.clone()
        };
        let model = Truck::new(at_rest).map_err(|e| TableError::Model {
            what: "truck parameters",
            cause: Box::new(e),
        })?;
        let defaults = TruckParams::default();
        let real = |name: &str, value| Parameter {
            name: name.to_owned(),
            value,
            integer: false,
        };
        // The parameters that differ from appendix A, and the options when not the default
        // (the unit's codes count from 1 in the enums' order).
        let mut parameters: Vec<Parameter> = PARAMS
            .iter()
            .filter(|p| !matches!(p.name, "speed" | "x0" | "y0"))
            .filter(|p| (p.get)(&params) != (p.get)(&defaults))
            .map(|p| real(p.name, (p.get)(&params)))
            .collect();
        for (name, code, default) in [
            ("coupling", self.coupling as i32, Joint::default() as i32),
            (
                "friction_law",
                self.friction_law as i32,
                Friction::default() as i32,
            ),
        ] {
            if code != default {
                parameters.push(Parameter {
                    integer: true,
                    ..real(name, f64::from(code + 1))
                });
            }
        }
        Ok(Built {
            model,
            parameters,
            axle_names: ["steer", "tractor", "trailer"].map(str::to_owned).to_vec(),
            text: "HS20-44 truck".to_owned(),
            c_tire: params.c_tire.to_vec(),
            tire_mass: (0..params.k_tire.len())
                .map(|w| (params.k_tire[w], params.m_a[w / 2]))
                .collect(),
            is_seed_truck: true,
        })
    }

    fn with_tire_damping(&self, c: &[f64]) -> Self {
        Hs20 {
            tire_damping: TireDamping::Each(c.to_vec()),
            ..self.clone()
        }
    }

    fn named(name: &str) -> Option<Self> {
        (name == "hs20").then(Self::default)
    }
}
