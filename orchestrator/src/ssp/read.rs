//! Reading an SSP system: a `.ssp` archive, a folder with `SystemStructure.ssd`, or a bare
//! `.ssd` file, resolved against the model descriptions of its FMUs.
//!
//! Supported: FMU components (`source` a URI reference inside the SSP root, e.g.
//! `resources/x.fmu`; outside only if allowed, see `source.rs`),
//! their connectors (kinds input, output, parameter, calculatedParameter; inout and
//! unspecified take the variable's causality), connections between component connectors,
//! parameter bindings with inline `ssv:ParameterSet` or a `.ssv` file (on components, names
//! are the variable names after removing `prefix`; on the system, `component.variable`), and
//! `ssd:DefaultExperiment` with this project's step annotation. Connections to connectors of
//! the system itself are ignored (a stand-alone run has no outside). Nested systems,
//! parameter mappings and connection transformations are refused by name.

use std::path::{Path, PathBuf};

use super::error::xml_message;
use super::schema::{self, Ssd};
use super::source::{self, Resolved};
use super::system::{Connection, DefaultExperiment, Endpoint, System, new_connector};
use super::{SspError, Value};
use crate::fmu::{CheckOptions, Limits};

const SSD: &str = "SystemStructure.ssd";
const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";

/// Read the system at `path` (`.ssp`, folder, or `.ssd`) with the default [`CheckOptions`]:
/// default limits, no FMU from outside the SSP.
pub fn read(path: &Path) -> Result<System, SspError> {
    read_with(path, &CheckOptions::default())
}

/// Read the system at `path` (`.ssp`, folder, or `.ssd`). Everything in it is untrusted:
/// archives are extracted within `options.limits`, every `source` must lie inside the SSP
/// (FMUs may lie outside with `options.allow_external_fmus`), and files are read only if they
/// are regular and within the XML size limit.
pub fn read_with(path: &Path, options: &CheckOptions) -> Result<System, SspError> {
    let (root, ssd_path, extracted) = if path.is_dir() {
        (path.to_owned(), path.join(SSD), None)
    } else if path.extension().is_some_and(|e| e == "ssd") {
        let root = path.parent().unwrap_or(Path::new(".")).to_owned();
        (root, path.to_owned(), None)
    } else {
        // The archive's name in the folder's, so messages about its FMUs say where from.
        let name = path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let dir = tempfile::Builder::new()
            .prefix(&format!("cosim-{name}-"))
            .tempdir()
            .map_err(|source| SspError::Io {
                path: std::env::temp_dir(),
                cause: source,
            })?;
        crate::fmu::extract_zip(path, dir.path(), &options.limits)?;
        (dir.path().to_owned(), dir.path().join(SSD), Some(dir))
    };
    let ssd: Ssd = parse(&ssd_path, &options.limits)?;
    let mut system = resolve(&ssd, &root, &ssd_path, options)?;
    system._extracted = extracted;
    Ok(system)
}

/// A system of one bare `.fmu`: one component named after the file (`road.fmu` → `road`),
/// every output declared (so recorded by default), and the FMU's own `DefaultExperiment`
/// (startTime, stopTime, stepSize) as the system's.
pub fn read_fmu(path: &Path, options: &CheckOptions) -> Result<System, SspError> {
    let name = path
        .file_stem()
        .map_or_else(|| "fmu".to_owned(), |s| s.to_string_lossy().into_owned());
    let mut system = System::new(&name);
    let index = system.add_fmu(&name, path, &options.limits)?;
    let description = &system.components[index].description;
    let outputs: Vec<String> = description
        .variables()
        .iter()
        .filter(|v| v.causality() == fmi2_schema::Causality::Output)
        .map(|v| v.name.clone())
        .collect();
    if let Some(experiment) = &description.default_experiment {
        system.experiment = DefaultExperiment {
            start: experiment.start_time,
            stop: experiment.stop_time,
            step: experiment.step_size,
        };
    }
    for output in outputs {
        system.declare(index, &output, "the FMU's outputs")?;
    }
    Ok(system)
}

/// Read a `.ssv` parameter set: a regular file within `limits.xml_size`.
pub fn read_ssv(path: &Path, limits: &Limits) -> Result<schema::ParameterSet, SspError> {
    parse(path, limits)
}

/// Read and parse the SSP XML file at `path`; errors never quote its content.
fn parse<T: serde::de::DeserializeOwned>(path: &Path, limits: &Limits) -> Result<T, SspError> {
    let text = source::read_text(path, limits)?;
    quick_xml::de::from_str(&text).map_err(|e| SspError::Xml {
        path: path.to_owned(),
        message: xml_message(&text, &e),
    })
}

fn unsupported(path: &Path, what: String) -> SspError {
    SspError::Unsupported {
        path: path.to_owned(),
        what,
    }
}

/// The FMU of `component`: inside the SSP, or outside it if the user allowed that.
fn component_fmu(
    component: &schema::Component,
    root: &Path,
    ssd_path: &Path,
    options: &CheckOptions,
) -> Result<PathBuf, SspError> {
    let bad = |reason: String| SspError::BadSource {
        context: format!("component {:?} in {}", component.name, ssd_path.display()),
        uri: component.source.clone(),
        reason,
    };
    let fmu = match source::resolve(root, &component.source).map_err(bad)? {
        Resolved::Inside(fmu) => fmu,
        Resolved::Outside(fmu) if options.allow_external_fmus => fmu,
        Resolved::Outside(fmu) => {
            return Err(SspError::ExternalFmu {
                component: component.name.clone(),
                uri: component.source.clone(),
                fmu,
            });
        }
    };
    match source::not_regular(&fmu) {
        // add_component() names a missing file.
        Some(reason) if fmu.exists() => Err(bad(reason.into())),
        _ => Ok(fmu),
    }
}

/// The `.ssv` file a binding names: a file inside the SSP, always.
fn binding_file(uri: &str, root: &Path, context: &str) -> Result<PathBuf, SspError> {
    let bad = |reason: String| SspError::BadSource {
        context: context.to_owned(),
        uri: uri.to_owned(),
        reason,
    };
    match source::resolve(root, uri).map_err(bad)? {
        Resolved::Inside(file) => match source::not_regular(&file) {
            Some(reason) => Err(bad(reason.into())),
            None => Ok(file),
        },
        Resolved::Outside(_) => Err(bad(
            "is outside the SSP (parameter files are read only from inside it)".into(),
        )),
    }
}

fn resolve(
    ssd: &Ssd,
    root: &Path,
    ssd_path: &Path,
    options: &CheckOptions,
) -> Result<System, SspError> {
    let mut system = System::new(&ssd.name);
    let elements = ssd.system.elements.clone().unwrap_or_default();
    if let Some(nested) = elements.systems.first() {
        return Err(unsupported(
            ssd_path,
            format!("the nested system {:?}", nested.name),
        ));
    }
    for component in &elements.components {
        if let Some(t) = &component.component_type
            && t != FMU_TYPE
        {
            return Err(unsupported(
                ssd_path,
                format!("component {:?} of type {t:?}", component.name),
            ));
        }
        if component.implementation.as_deref() == Some("ModelExchange") {
            return Err(unsupported(
                ssd_path,
                format!(
                    "component {:?} with implementation ModelExchange",
                    component.name
                ),
            ));
        }
        let fmu = component_fmu(component, root, ssd_path, options)?;
        let index = system.add_fmu(&component.name, &fmu, &options.limits)?;
        let context = format!("connector of {} in {}", component.name, ssd_path.display());
        for connector in component.connectors.iter().flat_map(|c| &c.connectors) {
            let c = &system.components[index];
            let resolved = new_connector(c, &connector.name, Some(&connector.kind), &context)?;
            check_connector_type(c, connector)?;
            system.components[index].push_connector(resolved);
        }
    }
    for connection in ssd.system.connections.iter().flat_map(|c| &c.connections) {
        // A connector of the enclosing system has no counterpart in a stand-alone run.
        let (Some(start_element), Some(end_element)) =
            (&connection.start_element, &connection.end_element)
        else {
            continue;
        };
        let name = format!(
            "connection {start_element}.{} → {end_element}.{}",
            connection.start_connector, connection.end_connector
        );
        if connection.linear_transformation.is_some() {
            return Err(unsupported(
                ssd_path,
                format!("the transformation of {name}"),
            ));
        }
        let start = endpoint(&system, start_element, &connection.start_connector, &name)?;
        let end = endpoint(&system, end_element, &connection.end_connector, &name)?;
        system.add_connection(Connection { start, end })?;
    }
    for (index, component) in elements.components.iter().enumerate() {
        for binding in component
            .parameter_bindings
            .iter()
            .flat_map(|b| &b.bindings)
        {
            let context = format!(
                "parameter binding of {} in {}",
                component.name,
                ssd_path.display()
            );
            for (name, declared, text) in
                binding_values(binding, (root, ssd_path), &context, &options.limits)?
            {
                let variable = strip(&name, binding.prefix.as_deref());
                check_binding_type(&system, index, variable, declared, &context)?;
                let value = system.parse_value(index, variable, &text, &context)?;
                system.set_value(index, variable, value, &context)?;
            }
        }
    }
    for binding in ssd
        .system
        .parameter_bindings
        .iter()
        .flat_map(|b| &b.bindings)
    {
        let context = format!("system parameter binding in {}", ssd_path.display());
        for (name, declared, text) in
            binding_values(binding, (root, ssd_path), &context, &options.limits)?
        {
            let path = strip(&name, binding.prefix.as_deref());
            let (index, variable) = system.split_path(path, &context)?;
            let variable = variable.to_owned();
            check_binding_type(&system, index, &variable, declared, &context)?;
            let value = system.parse_value(index, &variable, &text, &context)?;
            system.set_value(index, &variable, value, &context)?;
        }
    }
    if let Some(experiment) = &ssd.default_experiment {
        let annotations = || experiment.annotations.iter().flat_map(|a| &a.annotations);
        // Ours first, then libcosim's base step.
        let step = annotations()
            .filter(|a| a.annotation_type == schema::STEP_ANNOTATION)
            .find_map(|a| a.experiment.as_ref().and_then(|e| e.step_size))
            .or_else(|| {
                annotations()
                    .filter(|a| a.annotation_type == schema::OSP_ANNOTATION)
                    .find_map(|a| a.osp_algorithm.as_ref()?.fixed_step.as_ref())
                    .map(|f| f.base_step_size)
            });
        system.experiment = DefaultExperiment {
            start: experiment.start_time,
            stop: experiment.stop_time,
            step,
        };
    }
    Ok(system)
}

/// The connector's declared type element must be the FMU variable's type (`Enumeration`
/// for enumerations; none declared is accepted, as the type comes from the FMU).
fn check_connector_type(
    component: &super::system::Component,
    connector: &schema::Connector,
) -> Result<(), SspError> {
    let Some(variable) = component.variable(&connector.name) else {
        return Ok(());
    };
    let actual = variable_type_name(variable);
    let mismatch = |declared: String| SspError::ConnectorType {
        component: component.name.clone(),
        connector: connector.name.clone(),
        declared,
        variable: actual.to_owned(),
    };
    match connector.declared_type() {
        Ok(None) => Ok(()),
        Ok(Some(declared)) if declared == actual => Ok(()),
        Ok(Some(declared)) => Err(mismatch(declared.to_owned())),
        Err(several) => Err(mismatch(several.join(" and "))),
    }
}

/// The FMI type element of a variable: `Real`, `Integer`, `Boolean`, `String` or
/// `Enumeration` (which is exchanged as an Integer).
pub(crate) fn variable_type_name(variable: &fmi2_schema::ScalarVariable) -> &'static str {
    if variable.enumeration.is_some() {
        return "Enumeration";
    }
    match variable.data_type() {
        Some(fmi2_schema::DataType::Real) => "Real",
        Some(fmi2_schema::DataType::Integer) => "Integer",
        Some(fmi2_schema::DataType::Boolean) => "Boolean",
        Some(fmi2_schema::DataType::String) => "String",
        None => "untyped",
    }
}

fn strip<'a>(name: &'a str, prefix: Option<&str>) -> &'a str {
    prefix.and_then(|p| name.strip_prefix(p)).unwrap_or(name)
}

fn endpoint(
    system: &System,
    component: &str,
    connector: &str,
    context: &str,
) -> Result<Endpoint, SspError> {
    let index = system
        .component(component)
        .ok_or_else(|| system.unknown_component(context, component))?;
    let c = &system.components[index];
    match c.connector(connector) {
        Some(connector) => Ok(Endpoint {
            component: index,
            connector,
        }),
        // Name the real fault: a variable that does not exist at all, or one not declared.
        None if c.variable(connector).is_none() => Err(c.unknown_variable(context, connector)),
        None => Err(SspError::UndeclaredConnector {
            context: context.to_owned(),
            component: c.name.clone(),
            connector: connector.to_owned(),
        }),
    }
}

/// A binding's value type (`ssv:Real` …) must be the variable's: an `ssv:Real` on a String
/// parameter, or an `ssv:String` on a Real one, is refused naming both, rather than the text
/// being read as whatever the variable happens to be. `ssv:Integer` and `ssv:Enumeration`
/// both bind an enumeration (tools differ in which they write).
fn check_binding_type(
    system: &System,
    index: usize,
    variable: &str,
    declared: &'static str,
    context: &str,
) -> Result<(), SspError> {
    let component = &system.components[index];
    let Some(var) = component.variable(variable) else {
        // An unknown name is reported by the value's own lookup, naming it.
        return Ok(());
    };
    let actual = variable_type_name(var);
    let compatible = declared == actual
        || matches!(
            (declared, actual),
            ("Integer", "Enumeration") | ("Enumeration", "Integer")
        );
    if compatible {
        Ok(())
    } else {
        Err(SspError::BadValue {
            context: context.to_owned(),
            variable: format!("{}.{variable}", component.name),
            reason: format!("an ssv:{declared} value binds a variable of type {actual}"),
        })
    }
}

/// The (name, ssv value type, value text) triples of a binding, inline or from its `.ssv`
/// source.
fn binding_values(
    binding: &schema::ParameterBinding,
    (root, ssd_path): (&Path, &Path),
    context: &str,
    limits: &Limits,
) -> Result<Vec<(String, &'static str, String)>, SspError> {
    if binding.mapping.is_some() {
        return Err(unsupported(ssd_path, "a ParameterMapping".into()));
    }
    let mut sets = Vec::new();
    if let Some(uri) = &binding.source {
        sets.push(read_ssv(&binding_file(uri, root, context)?, limits)?);
    }
    if let Some(values) = &binding.values {
        sets.push(values.set.clone());
    }
    let mut pairs = Vec::new();
    for parameter in sets.iter().flat_map(|s| &s.parameters.parameters) {
        let text = [
            ("Real", &parameter.real),
            ("Integer", &parameter.integer),
            ("Boolean", &parameter.boolean),
            ("String", &parameter.string),
            ("Enumeration", &parameter.enumeration),
        ]
        .into_iter()
        .find_map(|(kind, v)| v.as_ref().map(|v| (kind, v.value.clone())));
        match text {
            Some((kind, text)) => pairs.push((parameter.name.clone(), kind, text)),
            None => {
                return Err(SspError::BadValue {
                    context: context.to_owned(),
                    variable: parameter.name.clone(),
                    reason: "has no typed value".into(),
                });
            }
        }
    }
    Ok(pairs)
}

impl From<&Value> for schema::Parameter {
    fn from(value: &Value) -> Self {
        let typed = Some(schema::TypedValue {
            value: value.to_string(),
        });
        let mut parameter = schema::Parameter::default();
        match value {
            Value::Real(_) => parameter.real = typed,
            Value::Integer(_) => parameter.integer = typed,
            Value::Boolean(_) => parameter.boolean = typed,
            Value::String(_) => parameter.string = typed,
        }
        parameter
    }
}
