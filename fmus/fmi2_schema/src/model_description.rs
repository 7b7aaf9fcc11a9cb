//! The `<fmiModelDescription>` root and its elements other than variables.

use fmi_schema_common::elements;

use crate::{DefaultExperiment, LogCategories, ScalarVariable, SchemaError, UnitDefinitions};

elements! {
    /// The root element of `modelDescription.xml`.
    ///
    /// Field order is the element order of the FMI 2.0 XSD, which serialization follows.
    #[serde(rename = "fmiModelDescription")]
    pub struct ModelDescription {
        /// Always `2.0` for this standard.
        attr fmi_version: String = "@fmiVersion",
        /// Model name.
        attr model_name: String = "@modelName",
        /// Fingerprint of the model's interface, checked by `fmi2Instantiate`.
        attr guid: String = "@guid",
        /// What the model is.
        opt_attr description: String = "@description",
        /// Author.
        opt_attr author: String = "@author",
        /// Model version.
        opt_attr version: String = "@version",
        /// Tool that wrote the FMU.
        opt_attr generation_tool: String = "@generationTool",
        /// `flat` or `structured` (names like `x[3]`).
        opt_attr variable_naming_convention: String = "@variableNamingConvention",
        /// Number of event indicators (model exchange only).
        opt_attr number_of_event_indicators: u32 = "@numberOfEventIndicators",
        /// Present when the FMU supports model exchange.
        opt model_exchange: ModelExchange = "ModelExchange",
        /// Present when the FMU supports co-simulation.
        opt co_simulation: CoSimulation = "CoSimulation",
        /// Units used by the variables.
        opt unit_definitions: UnitDefinitions = "UnitDefinitions",
        /// Named types; the enumerations' items are read from here.
        opt type_definitions: TypeDefinitions = "TypeDefinitions",
        /// Log categories that `fmi2SetDebugLogging` accepts.
        opt log_categories: LogCategories = "LogCategories",
        /// Suggested experiment.
        opt default_experiment: DefaultExperiment = "DefaultExperiment",
        /// The variables, in value-reference-independent order; `ModelStructure` indices point here.
        child model_variables: ModelVariables = "ModelVariables",
        /// Outputs, derivatives and initial unknowns with their dependencies.
        child model_structure: ModelStructure = "ModelStructure",
    }
}

impl ModelDescription {
    /// Parse a `modelDescription.xml` text.
    pub fn from_xml(xml: &str) -> Result<Self, SchemaError> {
        Ok(fmi_schema_common::from_xml(xml)?)
    }

    /// Write the description as an indented XML document with declaration.
    pub fn to_xml(&self) -> Result<String, SchemaError> {
        Ok(fmi_schema_common::to_xml(self)?)
    }

    /// The variables in document order.
    pub fn variables(&self) -> &[ScalarVariable] {
        &self.model_variables.variables
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables().iter().find(|v| v.name == name)
    }

    /// The items of an Enumeration variable (from its declared type), `None` for other
    /// variables or an undeclared type.
    pub fn enumeration_items(&self, variable: &ScalarVariable) -> Option<&[EnumerationItem]> {
        let declared = &variable.enumeration.as_ref()?.declared_type;
        self.type_definitions
            .as_ref()?
            .types
            .iter()
            .find(|t| &t.name == declared)?
            .enumeration
            .as_ref()
            .map(|e| e.items.as_slice())
    }
}

elements! {
    /// `<TypeDefinitions>`.
    pub struct TypeDefinitions {
        /// The named types.
        list types: SimpleType = "SimpleType",
    }

    /// `<SimpleType>`: a named type; only enumerations are read beyond the name.
    pub struct SimpleType {
        /// The name variables refer to with `declaredType`.
        attr name: String = "@name",
        /// `<Enumeration>` with its items.
        opt enumeration: EnumerationDefinition = "Enumeration",
    }

    /// The `<Enumeration>` of a type definition.
    pub struct EnumerationDefinition {
        /// The items in document order.
        list items: EnumerationItem = "Item",
    }

    /// `<Item name=… value=…>` of an enumeration.
    pub struct EnumerationItem {
        /// The item name (what SSP's `ssv:Enumeration value=` holds).
        attr name: String = "@name",
        /// The integer exchanged through `fmi2GetInteger`/`fmi2SetInteger`.
        attr value: i32 = "@value",
        /// What the item means.
        opt_attr description: String = "@description",
    }

    /// `<ModelExchange>`: read only so that its presence is known.
    pub struct ModelExchange {
        /// Name of the shared library without extension.
        attr model_identifier: String = "@modelIdentifier",
    }

    /// `<CoSimulation>` and its capability flags.
    pub struct CoSimulation {
        /// Name of the shared library without extension (`binaries/linux64/<id>.so`).
        attr model_identifier: String = "@modelIdentifier",
        /// The FMU needs an external tool.
        opt_attr needs_execution_tool: bool = "@needsExecutionTool",
        /// The communication step may change from step to step.
        opt_attr can_handle_variable_communication_step_size: bool = "@canHandleVariableCommunicationStepSize",
        /// `fmi2SetRealInputDerivatives` is supported.
        opt_attr can_interpolate_inputs: bool = "@canInterpolateInputs",
        /// Highest order of `fmi2GetRealOutputDerivatives`.
        opt_attr max_output_derivative_order: u32 = "@maxOutputDerivativeOrder",
        /// Asynchronous `fmi2DoStep` (the standard's spelling).
        opt_attr can_run_asynchronuously: bool = "@canRunAsynchronuously",
        /// Only one instance per process.
        opt_attr can_be_instantiated_only_once_per_process: bool = "@canBeInstantiatedOnlyOncePerProcess",
        /// The FMU ignores the memory callbacks.
        opt_attr can_not_use_memory_management_functions: bool = "@canNotUseMemoryManagementFunctions",
        /// `fmi2GetFMUstate`/`fmi2SetFMUstate` are supported.
        opt_attr can_get_and_set_fmu_state: bool = "@canGetAndSetFMUstate",
        /// FMU state serialization is supported.
        opt_attr can_serialize_fmu_state: bool = "@canSerializeFMUstate",
        /// `fmi2GetDirectionalDerivative` is supported.
        opt_attr provides_directional_derivative: bool = "@providesDirectionalDerivative",
    }

    /// `<ModelVariables>`.
    pub struct ModelVariables {
        /// The variables in document order.
        list variables: ScalarVariable = "ScalarVariable",
    }

    /// `<ModelStructure>`.
    pub struct ModelStructure {
        /// Every variable with causality `output`.
        opt outputs: Unknowns = "Outputs",
        /// State derivatives (model exchange).
        opt derivatives: Unknowns = "Derivatives",
        /// Variables computed during initialization.
        opt initial_unknowns: Unknowns = "InitialUnknowns",
    }

    /// A list of `<Unknown>`.
    pub struct Unknowns {
        /// The unknowns.
        list unknowns: Unknown = "Unknown",
    }

    /// `<Unknown>`: a variable (1-based index into `ModelVariables`) and what it depends on.
    pub struct Unknown {
        /// 1-based index into `ModelVariables`.
        attr index: u32 = "@index",
        /// Space-separated 1-based indices; absent means "depends on all knowns".
        opt_attr dependencies: String = "@dependencies",
    }
}
