//! Writing a system as an `.ssp` that fmpy's `fmpy.ssp.simulate_ssp` runs unchanged.
//!
//! The archive holds `SystemStructure.ssd` (SSP 1.0 namespaces, elements in XSD order) and
//! each distinct FMU once under `resources/`. Only what fmpy's reader uses is written:
//! components with `source`, connectors with `kind` and a type element (`ssc:Enumeration`
//! for enumerations), connections between component connectors, parameter bindings (inline
//! `ssv:ParameterSet`, or one `.ssv` file per component; enumerations by item name), and
//! `ssd:DefaultExperiment` with the step in this project's annotation and in libcosim's
//! (`com.opensimulationplatform`, `osp:FixedStepAlgorithm baseStepSize`). Every namespace
//! is declared on the root: libcosim walks each child of `osp:Algorithm` as an algorithm,
//! and Boost's property tree holds a declaration there as one more child. fmpy fails on an input connector that no
//! connection feeds, so writing one is an error here ([`SspError::NotPortable`]): leave such
//! inputs undeclared and they keep their start values in both masters.
//!
//! Note for comparisons: fmpy's `simulate_ssp` does not apply the SSD's parameter bindings
//! (only its `parameter_set` argument, names `component.variable`), starts every connector
//! at 0.0, and labels each row with the time at the *start* of the step whose result it
//! holds.

use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::SspError;
use super::schema::{self, Ssd};
use super::system::{ConnectorKind, System};
use fmi2_schema::DataType;

/// Where parameter values go.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum ParameterStyle {
    /// Inline `ssd:ParameterValues/ssv:ParameterSet` in each component.
    #[default]
    Inline,
    /// One `resources/<component>.ssv` per component, bound by `source`.
    Ssv,
}

fn io(path: &Path, source: std::io::Error) -> SspError {
    SspError::Io {
        path: path.to_owned(),
        cause: source,
    }
}

/// Serialize a serde value as an XML document with declaration.
fn to_xml(value: &impl Serialize, path: &Path) -> Result<String, SspError> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    value.serialize(ser).map_err(|e| SspError::Xml {
        path: path.to_owned(),
        message: e.to_string(),
    })?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// Check that fmpy can run the system: every declared input is connected.
fn check_portable(system: &System, path: &Path) -> Result<(), SspError> {
    for (ci, component) in system.components.iter().enumerate() {
        for (k, connector) in component.connectors.iter().enumerate() {
            let fed = system
                .connections
                .iter()
                .any(|c| c.end.component == ci && c.end.connector == k);
            if connector.kind == ConnectorKind::Input && !fed {
                return Err(SspError::NotPortable {
                    path: path.to_owned(),
                    reason: format!(
                        "input connector {}.{} is declared but not connected (fmpy fails on \
                         that; do not declare it)",
                        component.name, connector.name
                    ),
                });
            }
        }
    }
    Ok(())
}

/// The `.fmu` file names under `resources/`, one per distinct source.
fn resource_names(system: &System) -> HashMap<PathBuf, String> {
    let mut names: HashMap<PathBuf, String> = HashMap::new();
    for component in &system.components {
        if names.contains_key(&component.fmu) {
            continue;
        }
        let stem = component
            .fmu
            .file_stem()
            .map_or_else(|| "unit".into(), |s| s.to_string_lossy().into_owned());
        let mut name = format!("{stem}.fmu");
        let mut n = 2;
        while names.values().any(|v| *v == name) {
            name = format!("{stem}_{n}.fmu");
            n += 1;
        }
        names.insert(component.fmu.clone(), name);
    }
    names
}

/// The parameter set of a component; an Enumeration value is written by its item name, as
/// SSP 1.0's `ssv:Enumeration` holds it.
fn parameter_set(component: &super::system::Component, root: bool) -> schema::ParameterSet {
    let parameter = |variable: &String, value: &super::Value| {
        let item = match value {
            super::Value::Integer(number) => component
                .variable(variable)
                .and_then(|v| component.description.enumeration_items(v))
                .and_then(|items| items.iter().find(|i| i.value == *number)),
            _ => None,
        };
        match item {
            Some(item) => schema::Parameter {
                name: variable.clone(),
                enumeration: Some(schema::TypedValue {
                    value: item.name.clone(),
                }),
                ..Default::default()
            },
            None => schema::Parameter {
                name: variable.clone(),
                ..schema::Parameter::from(value)
            },
        }
    };
    schema::ParameterSet {
        xmlns_ssv: root.then(|| schema::NS_SSV.to_owned()),
        version: "1.0".into(),
        name: component.name.clone(),
        parameters: schema::Parameters {
            parameters: component
                .parameters
                .iter()
                .map(|(variable, value)| parameter(variable, value))
                .collect(),
        },
    }
}

fn type_element(connector: &mut schema::Connector, data_type: DataType, enumeration: bool) {
    let empty = Some(schema::ConnectorType::default());
    match data_type {
        DataType::Integer if enumeration => connector.enumeration = empty,
        DataType::Real => connector.real = empty,
        DataType::Integer => connector.integer = empty,
        DataType::Boolean => connector.boolean = empty,
        DataType::String => connector.string = empty,
    }
}

/// The SSD document of `system` (its XML text) and the `.ssv` files it binds (name inside
/// the SSP, parameter set); `source` is the `source` URI of each component's FMU.
fn ssd_document(
    system: &System,
    path: &Path,
    style: ParameterStyle,
    source: &dyn Fn(&super::system::Component) -> String,
) -> Result<(String, Vec<(String, schema::ParameterSet)>), SspError> {
    check_portable(system, path)?;
    let mut ssv_files = Vec::new();
    let components = system
        .components
        .iter()
        .map(|c| {
            let connectors = c
                .connectors
                .iter()
                .map(|k| {
                    let mut connector = schema::Connector {
                        name: k.name.clone(),
                        kind: k.kind.as_str().to_owned(),
                        ..Default::default()
                    };
                    let enumeration = c.variable(&k.name).is_some_and(|v| v.enumeration.is_some());
                    type_element(&mut connector, k.data_type, enumeration);
                    connector
                })
                .collect::<Vec<_>>();
            let binding = match style {
                _ if c.parameters.is_empty() => None,
                ParameterStyle::Inline => Some(schema::ParameterBinding {
                    values: Some(schema::ParameterValues {
                        set: parameter_set(c, false),
                    }),
                    ..Default::default()
                }),
                ParameterStyle::Ssv => {
                    let file = format!("resources/{}.ssv", c.name);
                    ssv_files.push((file.clone(), parameter_set(c, true)));
                    Some(schema::ParameterBinding {
                        source: Some(file),
                        ..Default::default()
                    })
                }
            };
            schema::Component {
                name: c.name.clone(),
                component_type: Some("application/x-fmu-sharedlibrary".into()),
                source: source(c),
                implementation: Some("CoSimulation".into()),
                connectors: (!connectors.is_empty()).then_some(schema::Connectors { connectors }),
                parameter_bindings: binding
                    .map(|b| schema::ParameterBindings { bindings: vec![b] }),
            }
        })
        .collect::<Vec<_>>();
    let connections = system
        .connections
        .iter()
        .map(|c| {
            let start = &system.components[c.start.component];
            let end = &system.components[c.end.component];
            schema::Connection {
                start_element: Some(start.name.clone()),
                start_connector: start.connectors[c.start.connector].name.clone(),
                end_element: Some(end.name.clone()),
                end_connector: end.connectors[c.end.connector].name.clone(),
                linear_transformation: None,
            }
        })
        .collect::<Vec<_>>();
    let e = system.experiment;
    let default_experiment =
        (e.start.is_some() || e.stop.is_some() || e.step.is_some()).then(|| {
            schema::DefaultExperiment {
                start_time: e.start,
                stop_time: e.stop,
                annotations: e.step.map(|step| schema::Annotations {
                    annotations: vec![
                        schema::Annotation {
                            annotation_type: schema::STEP_ANNOTATION.into(),
                            experiment: Some(schema::StepAnnotation {
                                step_size: Some(step),
                            }),
                            osp_algorithm: None,
                        },
                        // Where libcosim (OSP) reads the step.
                        schema::Annotation {
                            annotation_type: schema::OSP_ANNOTATION.into(),
                            experiment: None,
                            osp_algorithm: Some(schema::OspAlgorithm {
                                fixed_step: Some(schema::OspFixedStep {
                                    base_step_size: step,
                                }),
                            }),
                        },
                    ],
                }),
            }
        });
    let ssd = Ssd {
        xmlns_ssd: Some(schema::NS_SSD.into()),
        xmlns_ssc: Some(schema::NS_SSC.into()),
        xmlns_ssv: Some(schema::NS_SSV.into()),
        // Declared on the root even without a step annotation: one fixed header.
        xmlns_cosim: Some(schema::NS_COSIM.into()),
        xmlns_osp: Some(schema::NS_OSP.into()),
        version: "1.0".into(),
        name: system.name.clone(),
        generation_tool: Some("bridge-cosim orchestrator".into()),
        system: schema::SystemElement {
            name: system.name.clone(),
            elements: Some(schema::Elements {
                components,
                systems: Vec::new(),
            }),
            connections: (!connections.is_empty()).then_some(schema::Connections { connections }),
            ..Default::default()
        },
        default_experiment,
    };
    Ok((to_xml(&ssd, path)?, ssv_files))
}

/// Write `system` as an `.ssp` archive at `path`, each distinct FMU once under `resources/`.
pub fn write_ssp(system: &System, path: &Path, style: ParameterStyle) -> Result<(), SspError> {
    let names = resource_names(system);
    let (xml, ssv_files) = ssd_document(system, path, style, &|c| {
        format!("resources/{}", names[&c.fmu])
    })?;
    let file = std::fs::File::create(path).map_err(|e| io(path, e))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let zip_error = |e: zip::result::ZipError| io(path, std::io::Error::other(e));
    zip.start_file("SystemStructure.ssd", options)
        .map_err(zip_error)?;
    zip.write_all(xml.as_bytes()).map_err(|e| io(path, e))?;
    zip.add_directory("resources/", options)
        .map_err(zip_error)?;
    let mut written: Vec<&str> = Vec::new();
    for component in &system.components {
        let name = &names[&component.fmu];
        if written.contains(&name.as_str()) {
            continue;
        }
        written.push(name);
        let bytes = std::fs::read(&component.fmu).map_err(|e| io(&component.fmu, e))?;
        // FMUs are compressed already.
        let stored = options.compression_method(zip::CompressionMethod::Stored);
        zip.start_file(format!("resources/{name}"), stored)
            .map_err(zip_error)?;
        zip.write_all(&bytes).map_err(|e| io(path, e))?;
    }
    for (file, set) in &ssv_files {
        let xml = to_xml(set, path)?;
        zip.start_file(file.as_str(), options).map_err(zip_error)?;
        zip.write_all(xml.as_bytes()).map_err(|e| io(path, e))?;
    }
    zip.finish().map_err(zip_error)?;
    Ok(())
}

/// Write `system` as a bare `.ssd` file at `path` whose components name their FMUs as
/// `<resources>/<file name of the component's FMU>`, relative to the SSD's folder (its SSP
/// root), with inline parameter values: many SSDs of one folder then share one `resources/`
/// folder of FMUs, and `cosim run <file>.ssd` runs each within the SSP's source confinement.
/// Every such FMU must already be there (else [`SspError::NotPortable`]). The file is written
/// to a temporary name beside it and renamed, so a reader never sees half of it.
pub fn write_ssd(system: &System, path: &Path, resources: &str) -> Result<(), SspError> {
    let root = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    let source = |c: &super::system::Component| {
        let file = c
            .fmu
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        format!("{resources}/{file}")
    };
    for component in &system.components {
        let uri = source(component);
        if !root.join(&uri).is_file() {
            return Err(SspError::NotPortable {
                path: path.to_owned(),
                reason: format!(
                    "the FMU of component {} is not at {uri} beside the SSD",
                    component.name
                ),
            });
        }
    }
    let (xml, _) = ssd_document(system, path, ParameterStyle::Inline, &source)?;
    let mut file = tempfile::NamedTempFile::new_in(root).map_err(|e| io(path, e))?;
    file.write_all(xml.as_bytes()).map_err(|e| io(path, e))?;
    readable_by_all(file.as_file()).map_err(|e| io(path, e))?;
    file.persist(path).map_err(|e| io(path, e.error))?;
    Ok(())
}

/// Read permission for everyone, as a file the user wrote normally has (a temporary file is
/// created private, and the SSD may be read by other users' workers of a cluster).
fn readable_by_all(file: &std::fs::File) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        file.set_permissions(std::fs::Permissions::from_mode(0o644))?;
    }
    #[cfg(not(unix))]
    let _ = file;
    Ok(())
}
