//! The bridges the study runs, as data: the `[bridge]` table by `kind`, and the one registry
//! that turns each kind into its unit, its FMI parameters and its deck model.
//!
//! This is the only place that matches on a bridge's kind. Everything else in the study sees
//! a deck through [`Bridge`]'s methods and, for the static reference and the frequencies,
//! through [`deck_model::ModalDeck`] ([`Bridge::facts`]). A new deck is a variant here, its
//! unit and its model crate.

use deck_model::ModalDeck;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::config::{StudyError, count, within};
use crate::plan::Value;
use crate::static_reference::{
    StaticEffects, StaticReference, WheelLoads, static_effects, worst_position,
};

/// The three kinds of bridge unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BridgeKind {
    /// `bridge_plate`.
    Plate,
    /// `bridge_fe`.
    Fe,
    /// `bridge_beam`.
    Beam,
}

impl BridgeKind {
    /// Its name (the study file's `kind`, case names, file names, the report), its unit's
    /// model identifier and its case-name prefix (none on the plate, so the plate's and FE's
    /// cases share a folder).
    fn names(self) -> [&'static str; 3] {
        match self {
            BridgeKind::Plate => ["plate", "bridge_plate", ""],
            BridgeKind::Fe => ["fe", "bridge_fe", "fe_"],
            BridgeKind::Beam => ["beam", "bridge_beam", "beam_"],
        }
    }

    /// Name used in the study file's `kind`, case names, file names and the report.
    pub fn name(self) -> &'static str {
        self.names()[0]
    }

    /// Model identifier of the unit.
    pub fn fmu(self) -> &'static str {
        self.names()[1]
    }

    /// Case-name prefix: none on the plate, so the plate's and FE's cases share a folder.
    pub fn prefix(self) -> &'static str {
        self.names()[2]
    }
}

impl std::fmt::Display for BridgeKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The plate's data, shared by the Levy plate and the FE deck (one list of doc comments).
macro_rules! plate_deck {
    ($(#[$meta:meta])* pub struct $name:ident { $($extra:tt)* }) => {
        $(#[$meta])*
        pub struct $name {
            /// Span a between the simply supported ends (length).
            #[serde(deserialize_with = "crate::units::length")]
            #[schemars(with = "crate::units::Length")]
            pub span: f64,
            /// Deck width b (length), free edges at ±b/2.
            #[serde(deserialize_with = "crate::units::length")]
            #[schemars(with = "crate::units::Length")]
            pub width: f64,
            /// Slab thickness h (length; with density the mass per area).
            #[serde(deserialize_with = "crate::units::length")]
            #[schemars(with = "crate::units::Length")]
            pub thickness: f64,
            /// Density ρ (kg/m³), > 0 (the dissertation's slab only; girder webs would add mass).
            pub density: f64,
            /// Flexural rigidity along the span Dx (N·m), > 0.
            pub dx: f64,
            /// Flexural rigidity across the span Dy (N·m), > 0.
            pub dy: f64,
            /// Torsional rigidity H = D1 + 2·Dxy (N·m), ≥ 0.
            pub h_torsion: f64,
            /// Poisson coupling rigidity D1 (N·m), in [0, H] (0: see the report's D1 note).
            pub d1: f64,
            /// Modal damping ratio of every deck mode, in [0, 1).
            pub zeta: f64,
            /// Monitor point along the span (length; absent: mid-span).
            #[serde(default, deserialize_with = "crate::units::opt_length", skip_serializing_if = "Option::is_none")]
            #[schemars(with = "Option<crate::units::Length>")]
            pub monitor_x: Option<f64>,
            /// Monitor point across the deck from the centre line (length).
            #[serde(deserialize_with = "crate::units::length")]
            #[schemars(with = "crate::units::Length")]
            pub monitor_y: f64,
            $($extra)*
        }
    };
}

plate_deck! {
    /// `bridge_plate`: the orthotropic Kirchhoff plate by Levy modes (chapter V).
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
    #[serde(deny_unknown_fields, default)]
    pub struct PlateDeck {
        /// Half-waves along the span, 1 to 100.
        pub modes_m: usize,
        /// Modes across the width per half-wave, 1 to 20.
        pub modes_n: usize,
    }
}

/// The FE deck's structural model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum FeModel {
    /// Orthotropic plate with the rigidities above (BFS elements).
    Plate,
    /// Slab shell with eccentric girders and diaphragms (the dissertation's table 24 model).
    #[default]
    TBeam,
}

plate_deck! {
    /// `bridge_fe`: the same deck by finite elements (chapter VI). The T-beam layout:
    /// girders equally spaced at width/girders (the outer ones half a spacing from the free
    /// edges), diaphragms at span/diaphragms, (k + ½)·spacing; the mesh puts them on element
    /// lines (nx a multiple of 2·diaphragms, ny of 2·girders).
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
    #[serde(deny_unknown_fields, default)]
    pub struct FeDeck {
        /// Structural model: "t-beam" (slab shell, eccentric girders and diaphragms) or "plate".
        pub model: FeModel,
        /// Elements along the span, 1 to 400.
        pub nx: usize,
        /// Elements across the width, 1 to 200.
        pub ny: usize,
        /// Modes kept, 1 to 200.
        pub modes: usize,
        /// T-beam: longitudinal girders, ≥ 1.
        pub girders: usize,
        /// T-beam: girder web width below the slab (length), > 0.
        #[serde(deserialize_with = "crate::units::length")]
        #[schemars(with = "crate::units::Length")]
        pub girder_width: f64,
        /// T-beam: girder web height below the slab (length), > 0.
        #[serde(deserialize_with = "crate::units::length")]
        #[schemars(with = "crate::units::Length")]
        pub girder_height: f64,
        /// T-beam: transverse diaphragms, ≥ 1.
        pub diaphragms: usize,
        /// T-beam: diaphragm web width below the slab (length), > 0.
        #[serde(deserialize_with = "crate::units::length")]
        #[schemars(with = "crate::units::Length")]
        pub diaphragm_width: f64,
        /// T-beam: diaphragm web height below the slab (length), > 0.
        #[serde(deserialize_with = "crate::units::length")]
        #[schemars(with = "crate::units::Length")]
        pub diaphragm_height: f64,
        /// T-beam: Young's modulus of the concrete (Pa), > 0.
        pub youngs_modulus: f64,
        /// T-beam: Poisson's ratio of the concrete, in [0, 0.5).
        pub poisson: f64,
    }
}

/// `bridge_beam`: the Euler–Bernoulli beam by exact modes, simply supported or continuous
/// over 2 or 3 spans (no width: the wheels' lateral positions are not read).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct BeamDeck {
    /// Span L between the supports (length), in [1m, 1000m].
    #[serde(deserialize_with = "crate::units::length")]
    #[schemars(with = "crate::units::Length")]
    pub span: f64,
    /// Bending rigidity EI (N·m²), > 0.
    pub ei: f64,
    /// Mass per length (kg/m), > 0.
    pub mass: f64,
    /// Modal damping ratio of every mode, in [0, 1).
    pub zeta: f64,
    /// Modes kept, 1 to 200.
    pub modes: usize,
    /// Monitor point along the span (length; absent: mid-span).
    #[serde(
        default,
        deserialize_with = "crate::units::opt_length",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(with = "Option<crate::units::Length>")]
    pub monitor_x: Option<f64>,
    /// Spans, 1 to 3: continuous over interior supports at `span` and `span + span2`.
    pub spans: usize,
    /// Second span (length; absent: as the first), read with 2 or 3 spans.
    #[serde(
        default,
        deserialize_with = "crate::units::opt_length",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(with = "Option<crate::units::Length>")]
    pub span2: Option<f64>,
    /// Third span (length; absent: as the first), read with 3 spans.
    #[serde(
        default,
        deserialize_with = "crate::units::opt_length",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(with = "Option<crate::units::Length>")]
    pub span3: Option<f64>,
}

/// The bridge unit of every case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Bridge {
    /// `bridge_plate`: the orthotropic Levy plate (chapter V).
    Plate(PlateDeck),
    /// `bridge_fe`: the finite-element deck (chapter VI), by default the T-beam.
    Fe(FeDeck),
    /// `bridge_beam`: the Euler–Bernoulli beam.
    Beam(BeamDeck),
}

impl Default for Bridge {
    fn default() -> Self {
        Bridge::Plate(PlateDeck::default())
    }
}

impl Default for PlateDeck {
    /// Chapter VII's T-beam deck as an orthotropic plate, 2 % damping, 8 × 6 modes (the static
    /// deflection under a load converges to < 1 %; 8 × 4 misses it by up to 1.5 %).
    fn default() -> Self {
        let p = plate::PlateParams::default();
        Self {
            span: p.a,
            width: p.b,
            thickness: p.h,
            density: p.rho,
            dx: p.dx,
            dy: p.dy,
            h_torsion: p.h_torsion,
            d1: p.d1.unwrap_or(0.0),
            zeta: 0.02,
            monitor_x: None,
            monitor_y: p.y_mon,
            modes_m: p.modes_m,
            modes_n: 6,
        }
    }
}

impl Default for FeDeck {
    /// The T-beam on 20 × 8 elements with 20 modes: its ten lowest frequencies are within
    /// 0.4 % and its centre deflection under a truck within 0.5 % of a 40 × 16 mesh, and it
    /// builds in about 0.1 s; the chapter VII section.
    fn default() -> Self {
        Self::on(&PlateDeck::default())
    }
}

impl FeDeck {
    /// The default FE model of `plate`'s deck data.
    fn on(plate: &PlateDeck) -> Self {
        let s = fe::TBeamSection::default();
        Self {
            span: plate.span,
            width: plate.width,
            thickness: plate.thickness,
            density: plate.density,
            dx: plate.dx,
            dy: plate.dy,
            h_torsion: plate.h_torsion,
            d1: plate.d1,
            zeta: plate.zeta,
            monitor_x: plate.monitor_x,
            monitor_y: plate.monitor_y,
            model: FeModel::TBeam,
            nx: 20,
            ny: 8,
            modes: 20,
            girders: s.girders,
            girder_width: s.girder_web_width,
            girder_height: s.girder_web_height,
            diaphragms: s.diaphragms,
            diaphragm_width: s.diaphragm_web_width,
            diaphragm_height: s.diaphragm_web_height,
            youngs_modulus: s.e,
            poisson: s.nu,
        }
    }

    /// The T-beam section.
    pub fn section(&self) -> fe::TBeamSection {
        fe::TBeamSection {
            girders: self.girders,
            girder_web_width: self.girder_width,
            girder_web_height: self.girder_height,
            diaphragms: self.diaphragms,
            diaphragm_web_width: self.diaphragm_width,
            diaphragm_web_height: self.diaphragm_height,
            e: self.youngs_modulus,
            nu: self.poisson,
            ..fe::TBeamSection::default()
        }
    }

    /// The plate data as the plate model takes them (the FE unit reads them under the
    /// plate's names; its modes are `modes`).
    pub fn plate(&self) -> plate::PlateParams {
        let d = PlateDeck::default();
        plate_params(
            self.span,
            [self.width, self.thickness, self.density, self.dx, self.dy],
            (self.h_torsion, self.d1, self.zeta),
            (self.monitor_x, self.monitor_y),
            (d.modes_m, d.modes_n),
        )
    }

    /// The model crate's parameters of this deck.
    pub fn params(&self) -> fe::FeParams {
        fe::FeParams {
            deck: self.plate(),
            model: match self.model {
                FeModel::Plate => fe::DeckModel::OrthotropicPlate,
                FeModel::TBeam => fe::DeckModel::TBeam(self.section()),
            },
            nx: self.nx,
            ny: self.ny,
            modes: self.modes,
        }
    }
}

/// The plate model's parameters from the study's deck data.
fn plate_params(
    span: f64,
    [b, h, rho, dx, dy]: [f64; 5],
    (h_torsion, d1, zeta): (f64, f64, f64),
    (x_mon, y_mon): (Option<f64>, f64),
    (modes_m, modes_n): (usize, usize),
) -> plate::PlateParams {
    plate::PlateParams {
        a: span,
        b,
        h,
        rho,
        dx,
        dy,
        h_torsion,
        d1: Some(d1),
        zeta,
        modes_m,
        modes_n,
        x_mon: x_mon.unwrap_or(0.5 * span),
        y_mon,
        ..plate::PlateParams::default()
    }
}

impl PlateDeck {
    /// The plate model's parameters.
    pub fn params(&self) -> plate::PlateParams {
        plate_params(
            self.span,
            [self.width, self.thickness, self.density, self.dx, self.dy],
            (self.h_torsion, self.d1, self.zeta),
            (self.monitor_x, self.monitor_y),
            (self.modes_m, self.modes_n),
        )
    }
}

impl Default for BeamDeck {
    /// The beam model's default beam with 2 % damping.
    fn default() -> Self {
        let b = beam::BeamParams::default();
        Self {
            span: b.l,
            ei: b.ei,
            mass: b.m,
            zeta: 0.02,
            modes: b.modes,
            monitor_x: None,
            spans: 1,
            span2: None,
            span3: None,
        }
    }
}

impl BeamDeck {
    /// The beam model's parameters.
    pub fn params(&self) -> beam::BeamParams {
        beam::BeamParams {
            l: self.span,
            ei: self.ei,
            m: self.mass,
            zeta: self.zeta,
            modes: self.modes,
            x_mon: self.monitor_x.unwrap_or(0.5 * self.span),
            spans: self.spans,
            l2: self.span2.unwrap_or(self.span),
            l3: self.span3.unwrap_or(self.span),
        }
    }
}

/// What the study needs of a deck model before the cases run.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckFacts {
    /// The lowest natural frequencies (Hz) of the modes the cases use.
    pub frequencies_hz: Vec<f64>,
    /// The worst static position of each set of loads asked for, in order.
    pub references: Vec<StaticReference>,
    /// The static effects of the first set of loads at each point asked for, in order.
    pub effects: Vec<StaticEffects>,
}

/// Work done with a deck's model whatever its kind: [`Bridge::with_model`] builds the model and
/// hands it over, so code over any `ModalDeck` (the traffic study's influence lines) needs no
/// match on the kind of its own.
pub trait DeckVisitor {
    /// What the work gives.
    type Output;
    /// Do it with `deck`.
    fn visit<D: ModalDeck + Sync>(self, deck: D) -> Self::Output
    where
        D::Evaluator: Send;
}

/// The study file's key of a plate parameter the plate model names by its field.
fn plate_key(field: &str) -> String {
    let key = match field {
        "a" => "span",
        "b" => "width",
        "h" => "thickness",
        "rho" => "density",
        "x_mon" => "monitor_x",
        "y_mon" => "monitor_y",
        other => other,
    };
    format!("bridge.{key}")
}

/// The study file's key of a T-beam parameter the FE model names by its field.
fn section_key(field: &str) -> String {
    let key = match field {
        "girder_web_width" => "girder_width",
        "girder_web_height" => "girder_height",
        "diaphragm_web_width" => "diaphragm_width",
        "diaphragm_web_height" => "diaphragm_height",
        "e" => "youngs_modulus",
        "nu" => "poisson",
        other => other,
    };
    format!("bridge.{key}")
}

/// A model's parameter refusal as the study file's key.
fn refused(key: String, value: f64, requirement: &str) -> StudyError {
    StudyError::invalid(key, value, format!("must be {requirement}"))
}

fn check_plate(p: &plate::PlateParams) -> Result<(), StudyError> {
    p.validate().map(|_| ()).map_err(|e| match e {
        plate::PlateError::InvalidParameter {
            name,
            value,
            requirement,
        } => refused(plate_key(name), value, requirement),
        other => StudyError::model("deck parameters", other),
    })
}

impl Bridge {
    /// Its kind.
    pub fn kind(&self) -> BridgeKind {
        match self {
            Bridge::Plate(_) => BridgeKind::Plate,
            Bridge::Fe(_) => BridgeKind::Fe,
            Bridge::Beam(_) => BridgeKind::Beam,
        }
    }

    /// The same deck data on a unit of `kind` (`--bridge fe` on a plate study's deck): the
    /// plate's data carry over between plate and FE, a beam keeps its span and damping.
    pub fn as_kind(&self, kind: BridgeKind) -> Bridge {
        let plate = match self {
            Bridge::Plate(p) => p.clone(),
            Bridge::Fe(f) => PlateDeck {
                span: f.span,
                width: f.width,
                thickness: f.thickness,
                density: f.density,
                dx: f.dx,
                dy: f.dy,
                h_torsion: f.h_torsion,
                d1: f.d1,
                zeta: f.zeta,
                monitor_x: f.monitor_x,
                monitor_y: f.monitor_y,
                ..PlateDeck::default()
            },
            Bridge::Beam(_) => PlateDeck::default(),
        };
        match (kind, self) {
            (k, _) if k == self.kind() => self.clone(),
            (BridgeKind::Plate, _) => Bridge::Plate(plate),
            (BridgeKind::Fe, _) => Bridge::Fe(FeDeck::on(&plate)),
            (BridgeKind::Beam, _) => Bridge::Beam(BeamDeck {
                span: plate.span,
                zeta: plate.zeta,
                ..BeamDeck::default()
            }),
        }
    }

    /// The deck's whole length between its end supports (m): the span, or a continuous
    /// beam's spans together.
    pub fn length(&self) -> f64 {
        match self {
            Bridge::Beam(b) => b.params().length(),
            other => other.span(),
        }
    }

    /// Span (m): the first span of a continuous beam (what the codes' span-dependent
    /// factors take).
    pub fn span(&self) -> f64 {
        match self {
            Bridge::Plate(p) => p.span,
            Bridge::Fe(f) => f.span,
            Bridge::Beam(b) => b.span,
        }
    }

    /// Width (m), `None` for a beam.
    pub fn width(&self) -> Option<f64> {
        match self {
            Bridge::Plate(p) => Some(p.width),
            Bridge::Fe(f) => Some(f.width),
            Bridge::Beam(_) => None,
        }
    }

    /// The plate model's parameters of a plate or FE deck (the deck data), `None` for a beam.
    pub fn plate(&self) -> Option<plate::PlateParams> {
        match self {
            Bridge::Plate(p) => Some(p.params()),
            Bridge::Fe(f) => Some(f.plate()),
            Bridge::Beam(_) => None,
        }
    }

    /// Model identifier of the unit.
    pub fn fmu(&self) -> &'static str {
        self.kind().fmu()
    }

    /// The monitor point `(x, y)` (m).
    pub fn monitor(&self) -> (f64, f64) {
        match (self, self.plate()) {
            (_, Some(p)) => (p.x_mon, p.y_mon),
            (Bridge::Beam(b), None) => (b.params().x_mon, 0.0),
            _ => (0.5 * self.span(), 0.0),
        }
    }

    /// Check every key of the deck, naming it as the study file does.
    pub fn validate(&self) -> Result<(), StudyError> {
        match self {
            Bridge::Plate(p) => {
                count("bridge.modes_m", p.modes_m, 100)?;
                count("bridge.modes_n", p.modes_n, 20)?;
                check_plate(&p.params())
            }
            Bridge::Fe(f) => {
                count("bridge.nx", f.nx, 400)?;
                count("bridge.ny", f.ny, 200)?;
                count("bridge.modes", f.modes, 200)?;
                check_plate(&f.plate())?;
                if f.model != FeModel::TBeam {
                    return Ok(());
                }
                let section = f.section();
                section.validate().map_err(|e| match e {
                    fe::FeError::InvalidParameter {
                        name,
                        value,
                        requirement,
                    } => refused(section_key(name), value, requirement),
                    other => StudyError::model("T-beam section", other),
                })?;
                // Girders and diaphragms lie on mesh lines halfway between their spacings.
                for (key, n, layout, what) in [
                    ("bridge.nx", f.nx, section.diaphragms, "diaphragms"),
                    ("bridge.ny", f.ny, section.girders, "girders"),
                ] {
                    if !n.is_multiple_of(2 * layout) {
                        return Err(StudyError::invalid(
                            key,
                            n,
                            format!(
                                "must be a multiple of {} for the T-beam ({layout} {what} on \
                                 mesh lines)",
                                2 * layout
                            ),
                        ));
                    }
                }
                Ok(())
            }
            Bridge::Beam(b) => {
                within("bridge.span", b.span, (1.0, 1000.0), "m")?;
                count("bridge.modes", b.modes, 200)?;
                b.params().validate().map_err(|e| {
                    let beam::BeamError::InvalidParameter {
                        name,
                        value,
                        requirement,
                    } = e;
                    let key = match name {
                        "L" => "span",
                        "L2" => "span2",
                        "L3" => "span3",
                        "EI" => "ei",
                        "m" => "mass",
                        "x_mon" => "monitor_x",
                        other => other,
                    };
                    refused(format!("bridge.{key}"), value, requirement)
                })
            }
        }
    }

    /// The unit's FMI parameters.
    pub fn parameters(&self) -> Vec<(String, Value)> {
        let real = |name: &str, v: f64| (name.to_owned(), Value::Real(v));
        let integer = |name: &str, v: usize| (name.to_owned(), Value::Integer(v as i32));
        let deck = |p: &plate::PlateParams| -> Vec<(String, Value)> {
            // Every deck parameter under its name in the deck table; a switch only when set.
            plate::PARAMS
                .iter()
                .filter_map(|row| {
                    let v = (row.get)(p);
                    let value = match row.kind {
                        plate::ParamKind::Real => Value::Real(v),
                        plate::ParamKind::Integer => Value::Integer(v as i32),
                        plate::ParamKind::Boolean if v != 0.0 => Value::Boolean(true),
                        plate::ParamKind::Boolean => return None,
                    };
                    Some((row.name.to_owned(), value))
                })
                .collect()
        };
        match self {
            Bridge::Plate(p) => deck(&p.params()),
            Bridge::Fe(f) => {
                let mut parameters = deck(&f.plate());
                let model = match f.model {
                    FeModel::Plate => 1,
                    FeModel::TBeam => 2,
                };
                parameters.push(("model".into(), Value::Integer(model)));
                parameters.extend([
                    integer("nx", f.nx),
                    integer("ny", f.ny),
                    integer("modes", f.modes),
                ]);
                let section = f.section();
                // The T-beam layout only when it is not the unit's default (chapter VII's).
                if f.model == FeModel::TBeam && section != fe::TBeamSection::default() {
                    parameters.extend([
                        integer("girders", section.girders),
                        real("girder_width", section.girder_web_width),
                        real("girder_height", section.girder_web_height),
                        integer("diaphragms", section.diaphragms),
                        real("diaphragm_width", section.diaphragm_web_width),
                        real("diaphragm_height", section.diaphragm_web_height),
                        real("E", section.e),
                        real("nu", section.nu),
                    ]);
                }
                parameters
            }
            Bridge::Beam(b) => {
                let p = b.params();
                let mut parameters = vec![
                    real("L", p.l),
                    real("EI", p.ei),
                    real("m", p.m),
                    real("zeta", p.zeta),
                    integer("modes", p.modes),
                    // Absent: the unit's own midspan (a negative x_mon), so that the system
                    // monitors the middle of whatever span it is run with (`--set bridge.L`).
                    real("x_mon", b.monitor_x.unwrap_or(-1.0)),
                ];
                // Spans only when continuous: a single span's system stays as it was.
                if p.spans > 1 {
                    parameters.extend([
                        integer("spans", p.spans),
                        real("L2", p.l2),
                        real("L3", p.l3),
                    ]);
                }
                parameters
            }
        }
    }

    /// Build the deck model and find its frequencies, the worst static position of each of
    /// `loads` for the monitor point, on the deck's own modes (the quasi-static limit of the
    /// cases' dynamics), and the static effects of the first of `loads` at `points`.
    pub fn facts(
        &self,
        loads: &[&WheelLoads],
        points: &[(f64, f64)],
    ) -> Result<DeckFacts, StudyError> {
        self.facts_scanned(loads, points, 0.05)
    }

    /// [`Self::facts`] with the worst positions bracketed by a scan at `resolution` (m)
    /// before they are refined (a coarse scan may miss the worst of several maxima).
    pub fn facts_scanned(
        &self,
        loads: &[&WheelLoads],
        points: &[(f64, f64)],
        resolution: f64,
    ) -> Result<DeckFacts, StudyError> {
        struct Facts<'a>(f64, &'a [&'a WheelLoads], &'a [(f64, f64)], f64);
        impl DeckVisitor for Facts<'_> {
            type Output = DeckFacts;
            fn visit<D: ModalDeck + Sync>(self, deck: D) -> DeckFacts
            where
                D::Evaluator: Send,
            {
                let Facts(span, loads, points, resolution) = self;
                DeckFacts {
                    frequencies_hz: deck.frequencies_hz(),
                    references: loads
                        .iter()
                        .map(|l| worst_position(&deck, span, l, resolution))
                        .collect(),
                    effects: match loads.first() {
                        Some(l) => points
                            .iter()
                            .map(|&p| static_effects(&deck, span, l, p, 0.05))
                            .collect(),
                        None => Vec::new(),
                    },
                }
            }
        }
        self.with_model(Facts(self.length(), loads, points, resolution))
    }

    /// Build the deck's model and give it to `visitor`.
    pub fn with_model<V: DeckVisitor>(&self, visitor: V) -> Result<V::Output, StudyError> {
        Ok(match self {
            Bridge::Plate(p) => visitor
                .visit(plate::Plate::new(p.params()).map_err(|e| StudyError::model("deck", e))?),
            Bridge::Fe(f) => visitor
                .visit(fe::FeDeck::new(f.params()).map_err(|e| StudyError::model("FE deck", e))?),
            Bridge::Beam(b) => visitor
                .visit(beam::Beam::new(b.params()).map_err(|e| StudyError::model("beam", e))?),
        })
    }

    /// The deck with D1 = H, and that D1, when D1 enters the model (the plate and the FE
    /// plate; not the T-beam, whose section has its own stiffness, nor a beam).
    pub fn with_d1_of_h(&self) -> Option<(Bridge, f64)> {
        match self {
            Bridge::Plate(p) => Some((
                Bridge::Plate(PlateDeck {
                    d1: p.h_torsion,
                    ..p.clone()
                }),
                p.h_torsion,
            )),
            Bridge::Fe(f) if f.model == FeModel::Plate => Some((
                Bridge::Fe(FeDeck {
                    d1: f.h_torsion,
                    ..f.clone()
                }),
                f.h_torsion,
            )),
            _ => None,
        }
    }

    /// The T-beam section whose own mass the deck-mass comparison smears over the deck: the
    /// FE T-beam's, else chapter VII's; none for a beam, which has no mass per area.
    pub fn section(&self) -> Option<fe::TBeamSection> {
        match self {
            Bridge::Fe(f) if f.model == FeModel::TBeam => Some(f.section()),
            Bridge::Beam(_) => None,
            _ => Some(fe::TBeamSection::default()),
        }
    }

    /// Whether the deck carries its members' own mass (the FE T-beam model) rather than the
    /// slab's alone with the section's rigidities (the dissertation's plate).
    pub fn carries_section_mass(&self) -> bool {
        matches!(self, Bridge::Fe(f) if f.model == FeModel::TBeam)
    }

    /// The dissertation's published impacts of this deck: table 23 the plate's, table 24 the
    /// FE deck's; a beam has none.
    pub fn published(&self) -> Option<crate::dissertation::DeflectionTable> {
        match self.kind() {
            BridgeKind::Plate => Some(crate::dissertation::TABLE_23),
            BridgeKind::Fe => Some(crate::dissertation::TABLE_24),
            BridgeKind::Beam => None,
        }
    }

    /// D1 in use (N·m), 0 for a beam.
    pub fn d1(&self) -> f64 {
        self.plate().map_or(0.0, |p| p.d1_effective())
    }

    /// Estimated seconds to build the deck once per case (the FE mesh: 0.1 s for 20 × 8,
    /// growing as (nx·ny)^1.5; measured 2026-12-15 on the 2-core machine).
    pub fn build_seconds(&self) -> f64 {
        match self {
            Bridge::Fe(f) => 0.1 * ((f.nx * f.ny) as f64 / 160.0).powf(1.5),
            _ => 0.0,
        }
    }

    /// The deck in a title: the chapter VII T-beam deck, or the user's.
    pub fn text(&self) -> String {
        match self {
            Bridge::Beam(b) => format!("{:.1} m beam", b.span),
            _ if self.plate() == Bridge::default().plate() => "T-beam deck".to_owned(),
            other => format!(
                "{:.1} m × {:.1} m deck",
                other.span(),
                other.width().unwrap_or(0.0)
            ),
        }
    }

    /// What the deck is, in words (the report's set-up paragraph).
    pub fn model_text(&self) -> String {
        match self {
            Bridge::Beam(b) => format!(
                "{} Euler–Bernoulli beam (bridge_beam), EI = {:.4e} N·m², m = {:.1} kg/m, {} \
                 modes",
                match b.spans {
                    1 => "simply supported".to_owned(),
                    n => format!("{n}-span continuous ({:.1} m in all)", self.length()),
                },
                b.ei,
                b.mass,
                b.modes
            ),
            Bridge::Plate(p) => format!(
                "orthotropic Levy plate (bridge_plate), {} × {} modes",
                p.modes_m, p.modes_n
            ),
            Bridge::Fe(f) => format!(
                "finite elements (bridge_fe), {} on a {} × {} mesh, {} modes",
                match f.model {
                    FeModel::TBeam => "T-beam model (slab shell, eccentric girders and diaphragms)",
                    FeModel::Plate => "orthotropic plate model",
                },
                f.nx,
                f.ny,
                f.modes
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_beam_without_a_monitor_point_is_monitored_at_the_midspan_of_whatever_span_it_runs() {
        let beam = Bridge::Beam(BeamDeck {
            span: 30.0,
            ..BeamDeck::default()
        });
        let x_mon = |bridge: &Bridge| match bridge.parameters().iter().find(|p| p.0 == "x_mon") {
            Some((_, Value::Real(v))) => *v,
            other => panic!("{other:?}"),
        };
        // The system carries the unit's "midspan" (negative), not 15 m: a system run with
        // another L (`cosim run case.ssd --set bridge.L=40`) still monitors its middle.
        assert_eq!(x_mon(&beam), -1.0);
        let run_at_40 = beam::BeamParams {
            l: 40.0,
            x_mon: x_mon(&beam),
            ..beam::BeamParams::default()
        };
        assert_eq!(run_at_40.monitor_x(), 20.0);
        // The study's own analysis reads the same point.
        assert_eq!(beam.monitor(), (15.0, 0.0));
        // A monitor point given is written as given.
        let given = Bridge::Beam(BeamDeck {
            span: 30.0,
            monitor_x: Some(10.0),
            ..BeamDeck::default()
        });
        assert_eq!(x_mon(&given), 10.0);
    }
}
