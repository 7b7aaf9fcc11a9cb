//! The subset of SSP 1.0 XML this master reads and writes, as serde types.
//!
//! Reading matches local names (quick-xml drops the namespace prefix), so SSP 1.0 files and
//! the earlier draft namespace that old fmpy versions wrote both read. Writing puts the
//! standard prefixes on every element (`ssd:`, `ssc:`, `ssv:`), declared on the root. Elements
//! outside the subset are ignored on reading unless they change the meaning of the system
//! (nested systems, parameter mappings, connection transformations), which
//! [`super::read`] refuses by name.

use serde::{Deserialize, Serialize};

/// The SSD namespace of SSP 1.0.
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// The common namespace of SSP 1.0.
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// The parameter-values namespace of SSP 1.0.
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// This project's namespace for its annotation (the communication step): a `urn:uuid:` URI
/// (RFC 4122), which is unique and stable without a domain of its own. Files written with
/// the earlier placeholder namespace still read (reading matches local names).
pub const NS_COSIM: &str = "urn:uuid:9aee33ea-d606-4687-b641-1ad2e604b6c5";
/// The namespace of the Open Simulation Platform's SSP annotations (libcosim, OSP).
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// `type` of the OSP annotation that carries the master algorithm and its base step.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// `type` of the annotation that carries the communication step.
pub const STEP_ANNOTATION: &str = "org.bridge-cosim.experiment";

/// `<ssd:SystemStructureDescription>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename = "ssd:SystemStructureDescription")]
pub struct Ssd {
    /// `xmlns:ssd` (written only).
    #[serde(
        rename = "@xmlns:ssd",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssd: Option<String>,
    /// `xmlns:ssc` (written only).
    #[serde(
        rename = "@xmlns:ssc",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssc: Option<String>,
    /// `xmlns:ssv` (written only).
    #[serde(
        rename = "@xmlns:ssv",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssv: Option<String>,
    /// `xmlns:cosim` (written only): on the root, with every other declaration, because
    /// libcosim reads each child of an annotation's element as content, an attribute too.
    #[serde(
        rename = "@xmlns:cosim",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_cosim: Option<String>,
    /// `xmlns:osp` (written only): on the root, where libcosim's parser does not walk it as
    /// an `osp:Algorithm` child (it refused a declaration there: "Unknown algorithm").
    #[serde(
        rename = "@xmlns:osp",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_osp: Option<String>,
    /// `1.0`.
    #[serde(rename = "@version")]
    pub version: String,
    /// Name of the system structure.
    #[serde(rename = "@name")]
    pub name: String,
    /// Tool that wrote the file.
    #[serde(
        rename = "@generationTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_tool: Option<String>,
    /// The top-level system.
    #[serde(rename(serialize = "ssd:System", deserialize = "System"))]
    pub system: SystemElement,
    /// Suggested start and stop time.
    #[serde(
        rename(serialize = "ssd:DefaultExperiment", deserialize = "DefaultExperiment"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
}

/// `<ssd:System>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SystemElement {
    /// Element name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Connectors of the system itself (ignored by the master: it has no outside).
    #[serde(
        rename(serialize = "ssd:Connectors", deserialize = "Connectors"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub connectors: Option<Connectors>,
    /// Parameter bindings at system level (names `component.variable`).
    #[serde(
        rename(serialize = "ssd:ParameterBindings", deserialize = "ParameterBindings"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub parameter_bindings: Option<ParameterBindings>,
    /// The components.
    #[serde(
        rename(serialize = "ssd:Elements", deserialize = "Elements"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub elements: Option<Elements>,
    /// The connections.
    #[serde(
        rename(serialize = "ssd:Connections", deserialize = "Connections"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub connections: Option<Connections>,
}

/// `<ssd:Connectors>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Connectors {
    /// The connectors in document order.
    #[serde(
        rename(serialize = "ssd:Connector", deserialize = "Connector"),
        default
    )]
    pub connectors: Vec<Connector>,
}

/// `<ssd:Connector>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Connector {
    /// The variable name of the component.
    #[serde(rename = "@name")]
    pub name: String,
    /// `input`, `output`, `parameter`, `calculatedParameter`, `inout`, `unspecified`.
    #[serde(rename = "@kind")]
    pub kind: String,
    /// `<ssc:Real/>`.
    #[serde(
        rename(serialize = "ssc:Real", deserialize = "Real"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub real: Option<ConnectorType>,
    /// `<ssc:Integer/>`.
    #[serde(
        rename(serialize = "ssc:Integer", deserialize = "Integer"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub integer: Option<ConnectorType>,
    /// `<ssc:Boolean/>`.
    #[serde(
        rename(serialize = "ssc:Boolean", deserialize = "Boolean"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub boolean: Option<ConnectorType>,
    /// `<ssc:String/>`.
    #[serde(
        rename(serialize = "ssc:String", deserialize = "String"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub string: Option<ConnectorType>,
    /// `<ssc:Enumeration/>`.
    #[serde(
        rename(serialize = "ssc:Enumeration", deserialize = "Enumeration"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<ConnectorType>,
}

impl Connector {
    /// The declared type element's name (`Real`, …, `Enumeration`), if exactly one is
    /// given; `Err` names all when there are several.
    pub fn declared_type(&self) -> Result<Option<&'static str>, Vec<&'static str>> {
        let declared: Vec<&'static str> = [
            (self.real.is_some(), "Real"),
            (self.integer.is_some(), "Integer"),
            (self.boolean.is_some(), "Boolean"),
            (self.string.is_some(), "String"),
            (self.enumeration.is_some(), "Enumeration"),
        ]
        .into_iter()
        .filter_map(|(present, name)| present.then_some(name))
        .collect();
        match declared.as_slice() {
            [] => Ok(None),
            [one] => Ok(Some(one)),
            _ => Err(declared),
        }
    }
}

/// The type element of a connector; only its presence and unit matter here.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ConnectorType {
    /// Unit of a Real connector.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
}

/// `<ssd:Elements>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Elements {
    /// The FMU components.
    #[serde(
        rename(serialize = "ssd:Component", deserialize = "Component"),
        default
    )]
    pub components: Vec<Component>,
    /// Nested systems: not supported, read only to refuse them.
    #[serde(
        rename(serialize = "ssd:System", deserialize = "System"),
        default,
        skip_serializing
    )]
    pub systems: Vec<Named>,
}

/// Anything with a name, read to name it in an error.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Named {
    /// Its name.
    #[serde(rename = "@name", default)]
    pub name: String,
}

/// `<ssd:Component>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Component {
    /// Component name, unique in the system.
    #[serde(rename = "@name")]
    pub name: String,
    /// MIME type; FMUs are `application/x-fmu-sharedlibrary` (the default).
    #[serde(rename = "@type", default, skip_serializing_if = "Option::is_none")]
    pub component_type: Option<String>,
    /// Relative URI of the FMU, e.g. `resources/road.fmu`.
    #[serde(rename = "@source")]
    pub source: String,
    /// `CoSimulation` (or `Any`).
    #[serde(
        rename = "@implementation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub implementation: Option<String>,
    /// Declared connectors.
    #[serde(
        rename(serialize = "ssd:Connectors", deserialize = "Connectors"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub connectors: Option<Connectors>,
    /// Parameter bindings (names are the component's variable names).
    #[serde(
        rename(serialize = "ssd:ParameterBindings", deserialize = "ParameterBindings"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub parameter_bindings: Option<ParameterBindings>,
}

/// `<ssd:ParameterBindings>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterBindings {
    /// The bindings, applied in order (later ones win).
    #[serde(
        rename(serialize = "ssd:ParameterBinding", deserialize = "ParameterBinding"),
        default
    )]
    pub bindings: Vec<ParameterBinding>,
}

/// `<ssd:ParameterBinding>`: inline values or a `.ssv` file.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterBinding {
    /// MIME type, `application/x-ssp-parameter-set` (the default).
    #[serde(rename = "@type", default, skip_serializing_if = "Option::is_none")]
    pub binding_type: Option<String>,
    /// Relative URI of a `.ssv` file.
    #[serde(rename = "@source", default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// Prefix removed from parameter names before they are matched.
    #[serde(rename = "@prefix", default, skip_serializing_if = "Option::is_none")]
    pub prefix: Option<String>,
    /// Inline values.
    #[serde(
        rename(serialize = "ssd:ParameterValues", deserialize = "ParameterValues"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub values: Option<ParameterValues>,
    /// Parameter mappings: not supported, read only to refuse them.
    #[serde(
        rename(serialize = "ssd:ParameterMapping", deserialize = "ParameterMapping"),
        default,
        skip_serializing
    )]
    pub mapping: Option<Named>,
}

/// `<ssd:ParameterValues>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterValues {
    /// The inline set.
    #[serde(rename(serialize = "ssv:ParameterSet", deserialize = "ParameterSet"))]
    pub set: ParameterSet,
}

/// `<ssv:ParameterSet>`, inline or the root of a `.ssv` file.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename = "ssv:ParameterSet")]
pub struct ParameterSet {
    /// `xmlns:ssv` (written only, on a `.ssv` root).
    #[serde(
        rename = "@xmlns:ssv",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssv: Option<String>,
    /// `1.0`.
    #[serde(rename = "@version")]
    pub version: String,
    /// Set name.
    #[serde(rename = "@name")]
    pub name: String,
    /// The parameters.
    #[serde(rename(serialize = "ssv:Parameters", deserialize = "Parameters"))]
    pub parameters: Parameters,
}

/// `<ssv:Parameters>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// The parameters.
    #[serde(
        rename(serialize = "ssv:Parameter", deserialize = "Parameter"),
        default
    )]
    pub parameters: Vec<Parameter>,
}

/// `<ssv:Parameter>` with one typed child.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    /// Variable name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `<ssv:Real value=…>`.
    #[serde(
        rename(serialize = "ssv:Real", deserialize = "Real"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub real: Option<TypedValue>,
    /// `<ssv:Integer value=…>`.
    #[serde(
        rename(serialize = "ssv:Integer", deserialize = "Integer"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub integer: Option<TypedValue>,
    /// `<ssv:Boolean value=…>`.
    #[serde(
        rename(serialize = "ssv:Boolean", deserialize = "Boolean"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub boolean: Option<TypedValue>,
    /// `<ssv:String value=…>`.
    #[serde(
        rename(serialize = "ssv:String", deserialize = "String"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub string: Option<TypedValue>,
    /// `<ssv:Enumeration value=…>` (an integer here).
    #[serde(
        rename(serialize = "ssv:Enumeration", deserialize = "Enumeration"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<TypedValue>,
}

/// The `value` attribute of a typed parameter, kept as text until its variable is known.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TypedValue {
    /// The value as written.
    #[serde(rename = "@value")]
    pub value: String,
}

/// `<ssd:Connections>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Connections {
    /// The connections.
    #[serde(
        rename(serialize = "ssd:Connection", deserialize = "Connection"),
        default
    )]
    pub connections: Vec<Connection>,
}

/// `<ssd:Connection>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Connection {
    /// Source component; absent for a connector of the system itself.
    #[serde(
        rename = "@startElement",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_element: Option<String>,
    /// Source connector.
    #[serde(rename = "@startConnector")]
    pub start_connector: String,
    /// Destination component; absent for a connector of the system itself.
    #[serde(
        rename = "@endElement",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub end_element: Option<String>,
    /// Destination connector.
    #[serde(rename = "@endConnector")]
    pub end_connector: String,
    /// Unit conversions: not supported, read only to refuse them.
    #[serde(
        rename(
            serialize = "ssc:LinearTransformation",
            deserialize = "LinearTransformation"
        ),
        default,
        skip_serializing
    )]
    pub linear_transformation: Option<Named>,
}

/// `<ssd:DefaultExperiment>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    /// Start time (s).
    #[serde(
        rename = "@startTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_time: Option<f64>,
    /// Stop time (s).
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    /// Annotations; one of type [`STEP_ANNOTATION`] may carry the step.
    #[serde(
        rename(serialize = "ssd:Annotations", deserialize = "Annotations"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub annotations: Option<Annotations>,
}

/// `<ssd:Annotations>` (an element of the SSD namespace holding `ssc:Annotation`s).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Annotations {
    /// The annotations.
    #[serde(
        rename(serialize = "ssc:Annotation", deserialize = "Annotation"),
        default
    )]
    pub annotations: Vec<Annotation>,
}

/// `<ssc:Annotation type=…>`; only this project's experiment annotation is understood.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Annotation {
    /// Annotation type.
    #[serde(rename = "@type")]
    pub annotation_type: String,
    /// `<cosim:Experiment stepSize=…>`.
    #[serde(
        rename(serialize = "cosim:Experiment", deserialize = "Experiment"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub experiment: Option<StepAnnotation>,
    /// `<osp:Algorithm>` of an [`OSP_ANNOTATION`] (where libcosim reads the step).
    #[serde(
        rename(serialize = "osp:Algorithm", deserialize = "Algorithm"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub osp_algorithm: Option<OspAlgorithm>,
}

/// `<osp:Algorithm>`: libcosim's master algorithm of a system.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct OspAlgorithm {
    /// `<osp:FixedStepAlgorithm baseStepSize=…>`.
    #[serde(
        rename(
            serialize = "osp:FixedStepAlgorithm",
            deserialize = "FixedStepAlgorithm"
        ),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub fixed_step: Option<OspFixedStep>,
}

/// `<osp:FixedStepAlgorithm>`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct OspFixedStep {
    /// The communication step (s).
    #[serde(rename = "@baseStepSize")]
    pub base_step_size: f64,
}

/// The communication step of this project's annotation.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct StepAnnotation {
    /// Communication step (s).
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}
