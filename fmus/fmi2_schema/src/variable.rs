//! `ScalarVariable` and its typed child element (FMI 2.0 section 2.2.7).

use fmi_schema_common::elements;
use serde::{Deserialize, Serialize};

use crate::{Initial, Variability};

/// How a variable is visible from the outside (FMI 2.0 `causality`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    /// Set by the environment before initialization.
    Parameter,
    /// Computed by the FMU from parameters during initialization.
    CalculatedParameter,
    /// Set by the environment between steps.
    Input,
    /// Computed by the FMU, read by the environment.
    Output,
    /// Internal, may be read for inspection.
    Local,
    /// The independent variable (time).
    Independent,
}

impl Causality {
    /// The value of the attribute when it is absent.
    pub const DEFAULT: Causality = Causality::Local;
}

fmi_schema_common::xml_names! {
    Causality {
        Parameter => "parameter", CalculatedParameter => "calculatedParameter",
        Input => "input", Output => "output", Local => "local", Independent => "independent"
    }
}

elements! {
    /// One `<ScalarVariable>`. Exactly one of the typed children is present.
    pub struct ScalarVariable {
        /// Unique name, e.g. `x[3]`.
        attr name: String = "@name",
        /// Handle used in the `fmi2Get*`/`fmi2Set*` calls.
        attr value_reference: u32 = "@valueReference",
        /// Human-readable description.
        opt_attr description: String = "@description",
        /// Causality; `local` when absent.
        opt_attr causality: Causality = "@causality",
        /// Variability; `continuous` when absent.
        opt_attr variability: Variability = "@variability",
        /// Initial; its default depends on causality and variability.
        opt_attr initial: Initial = "@initial",
        /// `<Real>` child.
        opt real: RealType = "Real",
        /// `<Integer>` child.
        opt integer: IntegerType = "Integer",
        /// `<Boolean>` child.
        opt boolean: BooleanType = "Boolean",
        /// `<String>` child.
        opt string: StringType = "String",
        /// `<Enumeration>` child.
        opt enumeration: EnumerationType = "Enumeration",
    }
}

/// The FMI base type of a variable, which selects the `fmi2Get*`/`fmi2Set*` family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DataType {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32), also used for enumerations.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

fmi_schema_common::xml_names! {
    DataType { Real => "Real", Integer => "Integer", Boolean => "Boolean", String => "String" }
}

/// A start value of any base type.
#[derive(Debug, Clone, PartialEq)]
pub enum StartValue {
    /// Real start.
    Real(f64),
    /// Integer or enumeration start.
    Integer(i32),
    /// Boolean start.
    Boolean(bool),
    /// String start.
    String(String),
}

impl ScalarVariable {
    /// Causality with the standard's default applied.
    pub fn causality(&self) -> Causality {
        self.causality.unwrap_or(Causality::DEFAULT)
    }

    /// Variability with the standard's default applied.
    pub fn variability(&self) -> Variability {
        self.variability.unwrap_or(Variability::Continuous)
    }

    /// Initial with the standard's default for the causality/variability pair applied
    /// (FMI 2.0 table in section 2.2.7); `None` where `initial` is not allowed.
    pub fn initial(&self) -> Option<Initial> {
        self.initial
            .or_else(|| default_initial(self.causality(), self.variability()))
    }

    /// The base type, or `None` when the element has not exactly one typed child.
    pub fn data_type(&self) -> Option<DataType> {
        let present = [
            (self.real.is_some(), DataType::Real),
            (
                self.integer.is_some() || self.enumeration.is_some(),
                DataType::Integer,
            ),
            (self.boolean.is_some(), DataType::Boolean),
            (self.string.is_some(), DataType::String),
        ];
        let children = usize::from(self.real.is_some())
            + usize::from(self.integer.is_some())
            + usize::from(self.enumeration.is_some())
            + usize::from(self.boolean.is_some())
            + usize::from(self.string.is_some());
        if children != 1 {
            return None;
        }
        present.iter().find(|(is, _)| *is).map(|(_, t)| *t)
    }

    /// The start value, if the variable has one.
    pub fn start(&self) -> Option<StartValue> {
        if let Some(r) = &self.real {
            return r.start.map(StartValue::Real);
        }
        if let Some(i) = &self.integer {
            return i.start.map(StartValue::Integer);
        }
        if let Some(e) = &self.enumeration {
            return e.start.map(StartValue::Integer);
        }
        if let Some(b) = &self.boolean {
            return b.start.map(StartValue::Boolean);
        }
        self.string
            .as_ref()
            .and_then(|s| s.start.clone().map(StartValue::String))
    }

    /// The declared unit of a Real variable.
    pub fn unit(&self) -> Option<&str> {
        self.real.as_ref().and_then(|r| r.unit.as_deref())
    }
}

/// The default of `initial` for a causality/variability pair, `None` where `initial` is not
/// allowed (FMI 2.0 section 2.2.7, the table after the `initial` attribute).
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Parameter, V::Fixed | V::Tunable) => Some(Initial::Exact),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => Some(Initial::Calculated),
        (C::Local, V::Fixed | V::Tunable) => Some(Initial::Calculated),
        (C::Output | C::Local, V::Constant) => Some(Initial::Exact),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(Initial::Calculated),
        _ => None,
    }
}

elements! {
    /// `<Real>` attributes.
    pub struct RealType {
        /// Name of a type definition.
        opt_attr declared_type: String = "@declaredType",
        /// Physical quantity.
        opt_attr quantity: String = "@quantity",
        /// Unit, one of `UnitDefinitions`.
        opt_attr unit: String = "@unit",
        /// Lower bound.
        opt_attr min: f64 = "@min",
        /// Upper bound.
        opt_attr max: f64 = "@max",
        /// Start value.
        opt_attr start: f64 = "@start",
        /// Index (1-based) of the state whose derivative this is.
        opt_attr derivative: u32 = "@derivative",
    }

    /// `<Integer>` attributes.
    pub struct IntegerType {
        /// Name of a type definition.
        opt_attr declared_type: String = "@declaredType",
        /// Lower bound.
        opt_attr min: i32 = "@min",
        /// Upper bound.
        opt_attr max: i32 = "@max",
        /// Start value.
        opt_attr start: i32 = "@start",
    }

    /// `<Boolean>` attributes.
    pub struct BooleanType {
        /// Name of a type definition.
        opt_attr declared_type: String = "@declaredType",
        /// Start value.
        opt_attr start: bool = "@start",
    }

    /// `<String>` attributes.
    pub struct StringType {
        /// Name of a type definition.
        opt_attr declared_type: String = "@declaredType",
        /// Start value.
        opt_attr start: String = "@start",
    }

    /// `<Enumeration>` attributes (values are exchanged as `fmi2Integer`).
    pub struct EnumerationType {
        /// Name of the enumeration type definition (required by the standard).
        default_attr declared_type: String = "@declaredType",
        /// Start value.
        opt_attr start: i32 = "@start",
    }
}
