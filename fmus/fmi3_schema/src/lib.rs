//! The FMI 3.0 `modelDescription.xml` schema (standard, section 2.4), described once.
//!
//! The FMI 3.0 exporter writes these types and an importer reads them back, so both share one
//! definition of the XML. What FMI 3.0 kept unchanged from FMI 2.0 (`<UnitDefinitions>`,
//! `<LogCategories>`, `<DefaultExperiment>`, `variability`, `initial`) is declared once in
//! `fmi-schema-common`, which `fmi2-schema` re-exports too. New here:
//! the root's `instantiationToken`, one element per value type (`<Float64>`, `<Int32>`,
//! `<Boolean>` …) instead of `<ScalarVariable>`, the FMI 3.0 capability flags and a
//! `<ModelStructure>` that names value references instead of indices, arrays' `<Dimension>`s,
//! the `<Start>` elements of String and Binary variables, and enumeration types. Elements
//! this product does not use (terminals, annotations, aliases) are ignored when read.
//! [`ModelDescription::problems`] lists what breaks FMI 3.0's own rules.
#![forbid(unsafe_code)]

mod checks;
mod problems;
mod types;

use fmi_schema_common::elements;
use serde::{Deserialize, Serialize};

pub use problems::{Problem, ProblemKind};
pub use types::{
    Dimension, EnumerationType, Item, NamedType, StartValue, TypeDefinition, TypeDefinitions,
};

pub use fmi_schema_common::{
    BaseUnit, Category, DefaultExperiment, Initial, LogCategories, Unit, UnitDefinitions,
    Variability,
};

/// Failure to read or write an FMI 3.0 `modelDescription.xml`.
#[derive(Debug, thiserror::Error)]
pub enum SchemaError {
    /// The text is not well-formed XML or does not match the FMI 3.0 schema.
    #[error("modelDescription.xml does not match the FMI 3.0 schema: {0}")]
    Read(#[from] quick_xml::DeError),
    /// The XML matches the schema's shape but a value breaks its type (see `checks`).
    #[error("modelDescription.xml breaks the FMI 3.0 schema: {0}")]
    Invalid(String),
    /// Serialization failed (a value that XML cannot carry).
    #[error("cannot write modelDescription.xml: {0}")]
    Write(#[from] quick_xml::SeError),
}

elements! {
    /// The root element of an FMI 3.0 `modelDescription.xml`; field order is the XSD's.
    #[serde(rename = "fmiModelDescription")]
    pub struct ModelDescription {
        /// `3.0` (or `3.0.x`).
        attr fmi_version: String = "@fmiVersion",
        /// Model name.
        attr model_name: String = "@modelName",
        /// Fingerprint of the interface, checked by `fmi3Instantiate*`.
        attr instantiation_token: String = "@instantiationToken",
        /// What the model is.
        opt_attr description: String = "@description",
        /// Model version.
        opt_attr version: String = "@version",
        /// Tool that wrote the FMU.
        opt_attr generation_tool: String = "@generationTool",
        /// `flat` or `structured` (names like `x[3]`).
        opt_attr variable_naming_convention: String = "@variableNamingConvention",
        /// Present when the FMU supports Model Exchange.
        opt model_exchange: Interface = "ModelExchange",
        /// Present when the FMU supports Co-Simulation.
        opt co_simulation: CoSimulation = "CoSimulation",
        /// Present when the FMU supports Scheduled Execution.
        opt scheduled_execution: Interface = "ScheduledExecution",
        /// Units used by the variables.
        opt unit_definitions: UnitDefinitions = "UnitDefinitions",
        /// Named types; enumerations carry their items.
        opt type_definitions: TypeDefinitions = "TypeDefinitions",
        /// Log categories that `fmi3SetDebugLogging` accepts.
        opt log_categories: LogCategories = "LogCategories",
        /// Suggested experiment.
        opt default_experiment: DefaultExperiment = "DefaultExperiment",
        /// The variables.
        child model_variables: ModelVariables = "ModelVariables",
        /// Outputs and initial unknowns.
        child model_structure: ModelStructure = "ModelStructure",
    }
}

impl ModelDescription {
    /// Parse a `modelDescription.xml` text.
    pub fn from_xml(xml: &str) -> Result<Self, SchemaError> {
        let md = fmi_schema_common::from_xml(xml)?;
        checks::check(&md)?;
        Ok(md)
    }

    /// Write the description as an indented XML document with declaration.
    pub fn to_xml(&self) -> Result<String, SchemaError> {
        Ok(fmi_schema_common::to_xml(self)?)
    }

    /// The variables in document order.
    pub fn variables(&self) -> &[Variable] {
        &self.model_variables.variables
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables()
            .iter()
            .find(|v| v.attributes().name == name)
    }

    /// The variable with this value reference (unique in FMI 3.0).
    pub fn variable_by_reference(&self, value_reference: u32) -> Option<&Variable> {
        self.variables()
            .iter()
            .find(|v| v.attributes().value_reference == value_reference)
    }

    /// The items of the enumeration type `name`.
    pub fn enumeration_items(&self, name: &str) -> Option<&[Item]> {
        self.type_definitions
            .as_ref()?
            .types
            .iter()
            .find_map(|t| match t {
                TypeDefinition::EnumerationType(e) if e.name == name => Some(e.items.as_slice()),
                _ => None,
            })
    }

    /// The sizes of `variable`'s dimensions (empty for a scalar): each a fixed `start` or
    /// the start value of the structural parameter (or constant) its `valueReference`
    /// names; `Err` says why a size is not known.
    pub fn dimension_sizes(&self, variable: &Variable) -> Result<Vec<u64>, String> {
        variable
            .attributes()
            .dimensions
            .iter()
            .map(|d| match (d.start, d.value_reference) {
                (Some(size), _) => Ok(size),
                (None, Some(vr)) => {
                    let Some(v) = self.variable_by_reference(vr) else {
                        return Err(format!(
                            "its dimension names value reference {vr}, no variable"
                        ));
                    };
                    let a = v.attributes();
                    a.start
                        .as_deref()
                        .and_then(|s| s.trim().parse::<u64>().ok())
                        .ok_or_else(|| {
                            format!("its dimension's size {} has no whole start value", a.name)
                        })
                }
                (None, None) => Err("a dimension has neither start nor valueReference".into()),
            })
            .collect()
    }
}

elements! {
    /// `<ModelExchange>` / `<ScheduledExecution>`: read only so that their presence is known.
    pub struct Interface {
        /// Name of the shared library without extension.
        attr model_identifier: String = "@modelIdentifier",
    }

    /// `<CoSimulation>` and the FMI 3.0 capability flags this product writes or reads.
    pub struct CoSimulation {
        /// Name of the shared library (`binaries/x86_64-linux/<id>.so`).
        attr model_identifier: String = "@modelIdentifier",
        /// Needs an external tool.
        opt_attr needs_execution_tool: bool = "@needsExecutionTool",
        /// At most one instance per process.
        opt_attr can_be_instantiated_only_once_per_process: bool = "@canBeInstantiatedOnlyOncePerProcess",
        /// `fmi3GetFMUState`/`fmi3SetFMUState` work.
        opt_attr can_get_and_set_fmu_state: bool = "@canGetAndSetFMUState",
        /// `fmi3SerializeFMUState` works.
        opt_attr can_serialize_fmu_state: bool = "@canSerializeFMUState",
        /// `fmi3GetDirectionalDerivative` works.
        opt_attr provides_directional_derivatives: bool = "@providesDirectionalDerivatives",
        /// `fmi3GetAdjointDerivative` works.
        opt_attr provides_adjoint_derivatives: bool = "@providesAdjointDerivatives",
        /// `fmi3GetVariableDependencies` works.
        opt_attr provides_per_element_dependencies: bool = "@providesPerElementDependencies",
        /// The step size may change between steps.
        opt_attr can_handle_variable_communication_step_size: bool = "@canHandleVariableCommunicationStepSize",
        /// Highest order of `fmi3GetOutputDerivatives`.
        opt_attr max_output_derivative_order: u32 = "@maxOutputDerivativeOrder",
        /// The intermediate-update callback is called.
        opt_attr provides_intermediate_update: bool = "@providesIntermediateUpdate",
        /// `fmi3DoStep` may return early.
        opt_attr might_return_early_from_do_step: bool = "@mightReturnEarlyFromDoStep",
        /// The FMU has an event mode.
        opt_attr has_event_mode: bool = "@hasEventMode",
        /// `fmi3EvaluateDiscreteStates` works.
        opt_attr provides_evaluate_discrete_states: bool = "@providesEvaluateDiscreteStates",
    }

    /// `<ModelVariables>`: one element per variable, named by its type.
    pub struct ModelVariables {
        /// The variables in document order.
        list variables: Variable = "$value",
    }
}

/// One variable; the element name is its type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(missing_docs)]
pub enum Variable {
    Float32(Attributes),
    Float64(Attributes),
    Int8(Attributes),
    UInt8(Attributes),
    Int16(Attributes),
    UInt16(Attributes),
    Int32(Attributes),
    UInt32(Attributes),
    Int64(Attributes),
    UInt64(Attributes),
    Boolean(Attributes),
    String(Attributes),
    Binary(Attributes),
    Clock(Attributes),
    Enumeration(Attributes),
}

impl Variable {
    /// The attributes common to every type.
    pub fn attributes(&self) -> &Attributes {
        match self {
            Variable::Float32(a)
            | Variable::Float64(a)
            | Variable::Int8(a)
            | Variable::UInt8(a)
            | Variable::Int16(a)
            | Variable::UInt16(a)
            | Variable::Int32(a)
            | Variable::UInt32(a)
            | Variable::Int64(a)
            | Variable::UInt64(a)
            | Variable::Boolean(a)
            | Variable::String(a)
            | Variable::Binary(a)
            | Variable::Clock(a)
            | Variable::Enumeration(a) => a,
        }
    }

    /// The element name (`Float64`, `Int32` …).
    pub fn type_name(&self) -> &'static str {
        match self {
            Variable::Float32(_) => "Float32",
            Variable::Float64(_) => "Float64",
            Variable::Int8(_) => "Int8",
            Variable::UInt8(_) => "UInt8",
            Variable::Int16(_) => "Int16",
            Variable::UInt16(_) => "UInt16",
            Variable::Int32(_) => "Int32",
            Variable::UInt32(_) => "UInt32",
            Variable::Int64(_) => "Int64",
            Variable::UInt64(_) => "UInt64",
            Variable::Boolean(_) => "Boolean",
            Variable::String(_) => "String",
            Variable::Binary(_) => "Binary",
            Variable::Clock(_) => "Clock",
            Variable::Enumeration(_) => "Enumeration",
        }
    }
}

elements! {
    /// The attributes of a variable element (those of every type, plus `unit` and `start`).
    pub struct Attributes {
        /// Name, `x[3]` for the elements of this product's arrays.
        attr name: String = "@name",
        /// Value reference.
        attr value_reference: u32 = "@valueReference",
        /// Description.
        opt_attr description: String = "@description",
        /// Causality (FMI 3.0 default: `local`).
        opt_attr causality: Causality = "@causality",
        /// Variability (default `continuous` for floats, `discrete` otherwise).
        opt_attr variability: Variability = "@variability",
        /// Initial.
        opt_attr initial: Initial = "@initial",
        /// Unit (floats only).
        opt_attr unit: String = "@unit",
        /// Lower bound as written (numeric types).
        opt_attr min: String = "@min",
        /// Upper bound as written (numeric types).
        opt_attr max: String = "@max",
        /// Start value as written (space-separated for an array; String and Binary variables
        /// write theirs as `<Start>` elements instead).
        opt_attr start: String = "@start",
        /// The named type (`<EnumerationType>` …) of an Enumeration or other variable.
        opt_attr declared_type: String = "@declaredType",
        /// The array dimensions, outermost first; none for a scalar.
        opt_list dimensions: Dimension = "Dimension",
        /// `<Start value=…>` of a String or Binary variable (one per element).
        opt_list start_values: StartValue = "Start",
    }
}

impl Attributes {
    /// The start values as texts, one per element: the `start` attribute split at white
    /// space, or the `<Start>` elements; empty when there is none.
    pub fn start_texts(&self) -> Vec<&str> {
        match &self.start {
            Some(start) => start.split_whitespace().collect(),
            None => self.start_values.iter().map(|s| s.value.as_str()).collect(),
        }
    }
}

/// FMI 3.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
#[allow(missing_docs)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    StructuralParameter,
    Input,
    Output,
    Local,
    Independent,
}

fmi_schema_common::xml_names! {
    Causality {
        Parameter => "parameter", CalculatedParameter => "calculatedParameter",
        StructuralParameter => "structuralParameter", Input => "input", Output => "output",
        Local => "local", Independent => "independent"
    }
}

impl Variable {
    /// Float32 or Float64: the types that may be continuous.
    pub fn is_float(&self) -> bool {
        matches!(self, Variable::Float32(_) | Variable::Float64(_))
    }

    /// The causality, FMI 3.0's default (`local`) when absent.
    pub fn causality(&self) -> Causality {
        self.attributes().causality.unwrap_or(Causality::Local)
    }

    /// The variability, FMI 3.0's default when absent: `continuous` for floats, `discrete`
    /// for the other types.
    pub fn variability(&self) -> Variability {
        self.attributes().variability.unwrap_or(if self.is_float() {
            Variability::Continuous
        } else {
            Variability::Discrete
        })
    }

    /// `initial`, or FMI 3.0's default for the causality and variability (section 2.4.7.5);
    /// `None` where no `initial` applies (the independent variable).
    pub fn initial(&self) -> Option<Initial> {
        self.attributes()
            .initial
            .or_else(|| problems::default_initial(self.causality(), self.variability()))
    }
}

elements! {
    /// `<ModelStructure>`: its entries in document order.
    pub struct ModelStructure {
        /// `<Output>`, `<InitialUnknown>` … elements.
        list entries: StructureEntry = "$value",
    }
}

/// One entry of `<ModelStructure>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(missing_docs)]
pub enum StructureEntry {
    Output(Unknown),
    ContinuousStateDerivative(Unknown),
    ClockedState(Unknown),
    InitialUnknown(Unknown),
    EventIndicator(Unknown),
}

elements! {
    /// An unknown of the model structure and what it depends on.
    pub struct Unknown {
        /// Value reference of the unknown.
        attr value_reference: u32 = "@valueReference",
        /// Value references it depends on (space separated); absent means "on every known".
        opt_attr dependencies: String = "@dependencies",
    }
}
