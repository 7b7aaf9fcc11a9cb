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

// The element types are declared with `fmi_schema_common::elements!` (one line a field; the
// FMI schemas use it too): attributes as `@name`, children written with their prefix and read
// by their local name.
use fmi_schema_common::elements;

elements! {
    /// `<ssd:SystemStructureDescription>`.
    #[serde(rename = "ssd:SystemStructureDescription")]
    pub struct Ssd {
        /// `xmlns:ssd` (written only).
        opt_attr xmlns_ssd: String = "@xmlns:ssd",
        /// `xmlns:ssc` (written only).
        opt_attr xmlns_ssc: String = "@xmlns:ssc",
        /// `xmlns:ssv` (written only).
        opt_attr xmlns_ssv: String = "@xmlns:ssv",
        /// `xmlns:cosim` (written only): on the root, with every other declaration, because
        /// libcosim reads each child of an annotation's element as content, an attribute too.
        opt_attr xmlns_cosim: String = "@xmlns:cosim",
        /// `xmlns:osp` (written only): on the root, where libcosim's parser does not walk it
        /// as an `osp:Algorithm` child (it refused a declaration there: "Unknown algorithm").
        opt_attr xmlns_osp: String = "@xmlns:osp",
        /// `1.0`.
        attr version: String = "@version",
        /// Name of the system structure.
        attr name: String = "@name",
        /// Tool that wrote the file.
        opt_attr generation_tool: String = "@generationTool",
        /// The top-level system.
        child system: SystemElement = "ssd:System" "System",
        /// Suggested start and stop time.
        opt default_experiment: DefaultExperiment = "ssd:DefaultExperiment" "DefaultExperiment",
    }

    /// `<ssd:System>`.
    pub struct SystemElement {
        /// Element name.
        attr name: String = "@name",
        /// Connectors of the system itself (ignored by the master: it has no outside).
        opt connectors: Connectors = "ssd:Connectors" "Connectors",
        /// Parameter bindings at system level (names `component.variable`).
        opt parameter_bindings: ParameterBindings = "ssd:ParameterBindings" "ParameterBindings",
        /// The components.
        opt elements: Elements = "ssd:Elements" "Elements",
        /// The connections.
        opt connections: Connections = "ssd:Connections" "Connections",
    }

    /// `<ssd:Connectors>`.
    pub struct Connectors {
        /// The connectors in document order.
        list connectors: Connector = "ssd:Connector" "Connector",
    }

    /// `<ssd:Connector>` with its type element (`<ssc:Real/>` …).
    pub struct Connector {
        /// The variable name of the component.
        attr name: String = "@name",
        /// `input`, `output`, `parameter`, `calculatedParameter`, `inout`, `unspecified`.
        attr kind: String = "@kind",
        types ConnectorType =
            ["ssc:Real" "ssc:Integer" "ssc:Boolean" "ssc:String" "ssc:Enumeration"],
    }

    /// The type element of a connector; only its presence and unit matter here.
    pub struct ConnectorType {
        /// Unit of a Real connector.
        opt_attr unit: String = "@unit",
    }

    /// `<ssd:Elements>`.
    pub struct Elements {
        /// The FMU components.
        list components: Component = "ssd:Component" "Component",
        /// Nested systems: not supported, read only to refuse them.
        refused systems: Vec<Named> = "ssd:System" "System",
    }

    /// `<ssd:Component>`.
    pub struct Component {
        /// Component name, unique in the system.
        attr name: String = "@name",
        /// MIME type; FMUs are `application/x-fmu-sharedlibrary` (the default).
        opt_attr component_type: String = "@type",
        /// Relative URI of the FMU, e.g. `resources/road.fmu`.
        attr source: String = "@source",
        /// `CoSimulation` (or `Any`).
        opt_attr implementation: String = "@implementation",
        /// Declared connectors.
        opt connectors: Connectors = "ssd:Connectors" "Connectors",
        /// Parameter bindings (names are the component's variable names).
        opt parameter_bindings: ParameterBindings = "ssd:ParameterBindings" "ParameterBindings",
    }

    /// `<ssd:ParameterBindings>`.
    pub struct ParameterBindings {
        /// The bindings, applied in order (later ones win).
        list bindings: ParameterBinding = "ssd:ParameterBinding" "ParameterBinding",
    }

    /// `<ssd:ParameterBinding>`: inline values or a `.ssv` file.
    pub struct ParameterBinding {
        /// MIME type, `application/x-ssp-parameter-set` (the default).
        opt_attr binding_type: String = "@type",
        /// Relative URI of a `.ssv` file.
        opt_attr source: String = "@source",
        /// Prefix removed from parameter names before they are matched.
        opt_attr prefix: String = "@prefix",
        /// Inline values.
        opt values: ParameterValues = "ssd:ParameterValues" "ParameterValues",
        /// Parameter mappings: not supported, read only to refuse them.
        refused mapping: Option<Named> = "ssd:ParameterMapping" "ParameterMapping",
    }

    /// `<ssd:ParameterValues>`.
    pub struct ParameterValues {
        /// The inline set.
        child set: ParameterSet = "ssv:ParameterSet" "ParameterSet",
    }

    /// `<ssv:ParameterSet>`, inline or the root of a `.ssv` file.
    #[serde(rename = "ssv:ParameterSet")]
    pub struct ParameterSet {
        /// `xmlns:ssv` (written only, on a `.ssv` root).
        opt_attr xmlns_ssv: String = "@xmlns:ssv",
        /// `1.0`.
        attr version: String = "@version",
        /// Set name.
        attr name: String = "@name",
        /// The parameters.
        child parameters: Parameters = "ssv:Parameters" "Parameters",
    }

    /// `<ssv:Parameters>`.
    pub struct Parameters {
        /// The parameters.
        list parameters: Parameter = "ssv:Parameter" "Parameter",
    }

    /// `<ssv:Parameter>` with one typed child (`<ssv:Real value=…>` …; an Enumeration's value
    /// is an integer here).
    pub struct Parameter {
        /// Variable name.
        attr name: String = "@name",
        types TypedValue =
            ["ssv:Real" "ssv:Integer" "ssv:Boolean" "ssv:String" "ssv:Enumeration"],
    }

    /// The `value` attribute of a typed parameter, kept as text until its variable is known.
    pub struct TypedValue {
        /// The value as written.
        attr value: String = "@value",
    }

    /// `<ssd:Connections>`.
    pub struct Connections {
        /// The connections.
        list connections: Connection = "ssd:Connection" "Connection",
    }

    /// `<ssd:Connection>`.
    pub struct Connection {
        /// Source component; absent for a connector of the system itself.
        opt_attr start_element: String = "@startElement",
        /// Source connector.
        attr start_connector: String = "@startConnector",
        /// Destination component; absent for a connector of the system itself.
        opt_attr end_element: String = "@endElement",
        /// Destination connector.
        attr end_connector: String = "@endConnector",
        /// Unit conversions: not supported, read only to refuse them.
        refused linear_transformation: Option<Named> =
            "ssc:LinearTransformation" "LinearTransformation",
    }

    /// `<ssd:DefaultExperiment>`.
    pub struct DefaultExperiment {
        /// Start time (s).
        opt_attr start_time: f64 = "@startTime",
        /// Stop time (s).
        opt_attr stop_time: f64 = "@stopTime",
        /// Annotations; one of type [`STEP_ANNOTATION`] may carry the step.
        opt annotations: Annotations = "ssd:Annotations" "Annotations",
    }

    /// `<ssd:Annotations>` (an element of the SSD namespace holding `ssc:Annotation`s).
    pub struct Annotations {
        /// The annotations.
        list annotations: Annotation = "ssc:Annotation" "Annotation",
    }

    /// `<ssc:Annotation type=…>`; only this project's experiment annotation is understood.
    pub struct Annotation {
        /// Annotation type.
        attr annotation_type: String = "@type",
        /// `<cosim:Experiment stepSize=…>`.
        opt experiment: StepAnnotation = "cosim:Experiment" "Experiment",
        /// `<osp:Algorithm>` of an [`OSP_ANNOTATION`] (where libcosim reads the step).
        opt osp_algorithm: OspAlgorithm = "osp:Algorithm" "Algorithm",
    }

    /// `<osp:Algorithm>`: libcosim's master algorithm of a system.
    pub struct OspAlgorithm {
        /// `<osp:FixedStepAlgorithm baseStepSize=…>`.
        opt fixed_step: OspFixedStep = "osp:FixedStepAlgorithm" "FixedStepAlgorithm",
    }

    /// `<osp:FixedStepAlgorithm>`.
    pub struct OspFixedStep {
        /// The communication step (s).
        attr base_step_size: f64 = "@baseStepSize",
    }

    /// The communication step of this project's annotation.
    pub struct StepAnnotation {
        /// Communication step (s).
        opt_attr step_size: f64 = "@stepSize",
    }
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

/// Anything with a name, read to name it in an error.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Named {
    /// Its name.
    #[serde(rename = "@name", default)]
    pub name: String,
}
