//! SSP systems: round trip through the writer and reader, and each kind of wrong system
//! refused with a message naming the component, connector or variable.

use std::path::{Path, PathBuf};

use orchestrator::fmu::{CheckOptions, Limit, Limits};
use orchestrator::ssp::{self, ParameterStyle, SspError, System, Value};

use crate::support::{
    assert_archive_xml_well_formed, description_only, description_xml, packaged_fmu, write_zip,
};

/// An FMU with only a description (enough for every check before loading).
fn interface_fmu(dir: &Path, id: &str) -> PathBuf {
    let xml = description_xml(
        id,
        &[
            ("k", "parameter"),
            ("u", "input"),
            ("y", "output"),
            ("z", "output"),
        ],
    );
    description_only(dir, &format!("{id}.fmu"), &xml)
}

fn two_components(dir: &Path) -> System {
    let mut system = System::new("pair");
    system
        .add_component("a", &interface_fmu(dir, "ma"))
        .unwrap();
    system
        .add_component("b", &interface_fmu(dir, "mb"))
        .unwrap();
    system
}

/// A folder system with this SSD text and the two interface FMUs under resources/.
fn folder_system(ssd: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let resources = dir.path().join("resources");
    std::fs::create_dir(&resources).unwrap();
    interface_fmu(&resources, "ma");
    interface_fmu(&resources, "mb");
    std::fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
    let path = dir.path().to_owned();
    (dir, path)
}

fn ssd(connectors_b: &str, connections: &str, bindings_a: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="t">
 <ssd:System name="t">
  <ssd:Elements>
   <ssd:Component name="a" source="resources/ma.fmu">
    <ssd:Connectors>
     <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
     <ssd:Connector name="u" kind="input"/>
    </ssd:Connectors>
    {bindings_a}
   </ssd:Component>
   <ssd:Component name="b" source="resources/mb.fmu">
    <ssd:Connectors>{connectors_b}</ssd:Connectors>
   </ssd:Component>
  </ssd:Elements>
  <ssd:Connections>{connections}</ssd:Connections>
 </ssd:System>
 <ssd:DefaultExperiment startTime="0" stopTime="2"/>
</ssd:SystemStructureDescription>"#
    )
}

const B_CONNECTORS: &str =
    r#"<ssd:Connector name="u" kind="input"/><ssd:Connector name="y" kind="output"/>"#;
const LOOP: &str = r#"<ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
<ssd:Connection startElement="b" startConnector="y" endElement="a" endConnector="u"/>"#;

#[test]
fn a_folder_system_reads_with_inline_parameters() {
    let bindings = r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
        <ssv:Parameter name="k"><ssv:Real value="2.5"/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#;
    let (_dir, path) = folder_system(&ssd(B_CONNECTORS, LOOP, bindings));
    let system = ssp::read(&path).unwrap();
    assert_eq!(system.components.len(), 2);
    assert_eq!(system.connections.len(), 2);
    assert_eq!(
        system.components[0].parameters,
        vec![("k".to_owned(), Value::Real(2.5))]
    );
    assert_eq!(system.experiment.stop, Some(2.0));
}

#[test]
fn unknown_variable_in_a_connection_is_named() {
    let connections = r#"<ssd:Connection startElement="a" startConnector="nope" endElement="b" endConnector="u"/>"#;
    let (_dir, path) = folder_system(&ssd(B_CONNECTORS, connections, ""));
    let error = ssp::read(&path).unwrap_err();
    assert!(
        matches!(&error, SspError::UnknownVariable { component, variable, .. } if component == "a" && variable == "nope"),
        "{error}"
    );
}

#[test]
fn unknown_variable_in_a_connector_or_parameter_is_named() {
    let connectors = r#"<ssd:Connector name="w[3]" kind="input"/>"#;
    let (_dir, path) = folder_system(&ssd(connectors, "", ""));
    let error = ssp::read(&path).unwrap_err().to_string();
    assert!(
        error.contains("\"b\"") && error.contains("\"w[3]\""),
        "{error}"
    );
    let bindings = r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
        <ssv:Parameter name="gain"><ssv:Real value="1"/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#;
    let (_dir, path) = folder_system(&ssd(B_CONNECTORS, "", bindings));
    let error = ssp::read(&path).unwrap_err().to_string();
    assert!(
        error.contains("parameter binding of a") && error.contains("\"gain\""),
        "{error}"
    );
}

#[test]
fn unknown_component_is_named() {
    let connections =
        r#"<ssd:Connection startElement="c" startConnector="y" endElement="b" endConnector="u"/>"#;
    let (_dir, path) = folder_system(&ssd(B_CONNECTORS, connections, ""));
    let error = ssp::read(&path).unwrap_err().to_string();
    assert!(error.contains("no component named \"c\""), "{error}");
}

#[test]
fn output_to_output_is_refused() {
    let connections =
        r#"<ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="y"/>"#;
    let (_dir, path) = folder_system(&ssd(B_CONNECTORS, connections, ""));
    let error = ssp::read(&path).unwrap_err();
    assert!(matches!(error, SspError::BadDirection { .. }), "{error}");
    assert!(
        error
            .to_string()
            .contains("a.y → b.y: the end is an output, not an input"),
        "{error}"
    );
}

#[test]
fn input_fed_twice_is_refused() {
    let connectors = r#"<ssd:Connector name="u" kind="input"/><ssd:Connector name="y" kind="output"/><ssd:Connector name="z" kind="output"/>"#;
    let connections = r#"<ssd:Connection startElement="b" startConnector="y" endElement="a" endConnector="u"/>
<ssd:Connection startElement="b" startConnector="z" endElement="a" endConnector="u"/>"#;
    let (_dir, path) = folder_system(&ssd(connectors, connections, ""));
    let error = ssp::read(&path).unwrap_err().to_string();
    assert_eq!(error, "input a.u is fed twice: by b.y and by b.z");
}

#[test]
fn connector_kind_must_match_causality() {
    let connectors = r#"<ssd:Connector name="y" kind="input"/>"#;
    let (_dir, path) = folder_system(&ssd(connectors, "", ""));
    let error = ssp::read(&path).unwrap_err();
    assert!(matches!(error, SspError::KindMismatch { .. }), "{error}");
}

#[test]
fn malformed_ssd_is_an_xml_error() {
    let (_dir, path) = folder_system("<ssd:SystemStructureDescription");
    assert!(matches!(ssp::read(&path), Err(SspError::Xml { .. })));
}

#[test]
fn builder_checks_like_the_reader() {
    let dir = tempfile::tempdir().unwrap();
    let mut system = two_components(dir.path());
    system.connect("a.y", "b.u").unwrap();
    let error = system.connect("a.z", "b.u").unwrap_err().to_string();
    assert_eq!(error, "input b.u is fed twice: by a.y and by a.z");
    assert!(matches!(
        system.connect("a.y", "b.z"),
        Err(SspError::BadDirection { .. })
    ));
    assert!(matches!(
        system.set("a.k", "x", "--set"),
        Err(SspError::BadValue { .. })
    ));
    assert!(matches!(
        system.set("a.y", "1", "--set"),
        Err(SspError::BadValue { .. })
    ));
    assert!(matches!(
        system.set("c.k", "1", "--set"),
        Err(SspError::UnknownComponent { .. })
    ));
    system.set("a.k", "3", "--set").unwrap();
}

#[test]
fn unconnected_declared_input_is_not_written() {
    let dir = tempfile::tempdir().unwrap();
    let mut system = two_components(dir.path());
    system.connect("a.y", "b.u").unwrap();
    system.declare(0, "u", "test").unwrap();
    let error = ssp::write_ssp(&system, &dir.path().join("x.ssp"), ParameterStyle::Inline)
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("a.u is declared but not connected"),
        "{error}"
    );
}

#[test]
fn written_ssp_reads_back_the_same_system() {
    let fmu = packaged_fmu("faulty");
    for style in [ParameterStyle::Inline, ParameterStyle::Ssv] {
        let dir = tempfile::tempdir().unwrap();
        let mut system = System::new("loop");
        system.add_component("first", &fmu).unwrap();
        system.add_component("second", &fmu).unwrap();
        system.connect("first.y", "second.u").unwrap();
        system.connect("second.y", "first.u").unwrap();
        system.declare(0, "x", "test").unwrap();
        system.set("first.x0", "1", "test").unwrap();
        system.set("second.a", "-0.5", "test").unwrap();
        system.experiment.stop = Some(3.0);
        system.experiment.step = Some(0.01);
        let path = dir.path().join("loop.ssp");
        ssp::write_ssp(&system, &path, style).unwrap();
        let back = ssp::read(&path).unwrap();
        assert_eq!(back.name, "loop");
        assert_eq!(back.connections, system.connections, "{style:?}");
        for (a, b) in back.components.iter().zip(&system.components) {
            assert_eq!(a.name, b.name);
            assert_eq!(a.connectors, b.connectors);
            assert_eq!(a.parameters, b.parameters, "{style:?}");
        }
        assert_eq!(back.experiment, system.experiment);
        // One copy of the shared FMU.
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let fmus = zip
            .file_names()
            .filter(|n| n.as_ref().is_ok_and(|n| n.ends_with(".fmu")))
            .count();
        assert_eq!(fmus, 1);
        // Well-formed to a strict parser: the SSD, and each .ssv of the Ssv style.
        let documents = assert_archive_xml_well_formed(&path);
        assert_eq!(documents, if style == ParameterStyle::Ssv { 3 } else { 1 });
        // Namespaces as fmpy's SSP 1.0 schema wants them (checked there with lxml; these are
        // the places a local-name reader cannot notice).
        let mut ssd = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("SystemStructure.ssd").unwrap(), &mut ssd)
            .unwrap();
        for expected in [
            r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription""#,
            r#"version="1.0""#,
            "<ssd:DefaultExperiment",
            "<ssd:Annotations>",
            "<ssc:Annotation type=",
            "<ssc:Real/>",
        ] {
            assert!(ssd.contains(expected), "{expected}: {ssd}");
        }
    }
}

#[test]
fn connected_types_must_match() {
    let dir = tempfile::tempdir().unwrap();
    let xml = description_xml("mi", &[("y", "output")]).replace("<Real/>", "<Integer/>");
    let int_fmu = description_only(dir.path(), "mi.fmu", &xml);
    let mut system = System::new("t");
    system.add_component("i", &int_fmu).unwrap();
    system
        .add_component("b", &interface_fmu(dir.path(), "mb"))
        .unwrap();
    let error = system.connect("i.y", "b.u").unwrap_err().to_string();
    assert_eq!(error, "connection i.y → b.u: Integer cannot feed Real");
}

#[test]
fn ssp_archives_are_vetted_like_fmus() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = write_zip(
        dir.path(),
        "evil.ssp",
        &[
            ("SystemStructure.ssd", b"<x/>"),
            ("../../escaped.txt", b"owned"),
        ],
    );
    let error = ssp::read(&ssp).unwrap_err().to_string();
    assert!(
        error.contains("refusing unsafe archive entry \"../../escaped.txt\""),
        "{error}"
    );
}

#[test]
fn model_exchange_components_are_refused() {
    let ssd = ssd(B_CONNECTORS, "", "").replace(
        r#"source="resources/mb.fmu""#,
        r#"source="resources/mb.fmu" implementation="ModelExchange""#,
    );
    let (_dir, path) = folder_system(&ssd);
    let error = ssp::read(&path).unwrap_err().to_string();
    assert!(error.contains("ModelExchange is not supported"), "{error}");
}

/// A secret outside the SSP, the way `/etc/passwd` or `/proc/self/environ` is.
const SECRET: &str = "TOPSECRET-7f3a";

/// `bindings_a` binding component a's parameters to the file at `uri`.
fn binding_from(uri: &str) -> String {
    format!(
        r#"<ssd:ParameterBindings><ssd:ParameterBinding source="{uri}"/></ssd:ParameterBindings>"#
    )
}

fn read_error(path: &Path) -> SspError {
    match ssp::read(path) {
        Ok(_) => panic!("{} read", path.display()),
        Err(error) => error,
    }
}

#[test]
fn a_binding_reads_only_regular_files_inside_the_ssp() {
    let outside = tempfile::tempdir().unwrap();
    let secret = outside.path().join("secret.ssv");
    std::fs::write(&secret, SECRET).unwrap();
    let secret_uri = secret.to_str().unwrap().to_owned();
    let (dir, path) = folder_system(&ssd(B_CONNECTORS, "", ""));
    let inside = dir.path().join("resources");
    std::os::unix::fs::symlink(&secret, inside.join("link.ssv")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", inside.join("zero.ssv")).unwrap();
    let fifo = inside.join("fifo.ssv");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let climb = format!(
        "../{}/secret.ssv",
        outside.path().file_name().unwrap().to_str().unwrap()
    );
    for (uri, reason) in [
        (secret_uri.as_str(), "is outside the SSP"),
        (climb.as_str(), "is outside the SSP"),
        (&format!("file://{secret_uri}"), "is outside the SSP"),
        ("/etc/passwd", "is outside the SSP"),
        ("/proc/self/environ", "is outside the SSP"),
        ("/dev/zero", "is outside the SSP"),
        ("resources/link.ssv", "is outside the SSP"),
        ("resources/zero.ssv", "is outside the SSP"),
        ("resources/fifo.ssv", "is not a regular file"),
        ("resources", "is a folder"),
        ("http://example.invalid/p.ssv", "URI scheme \"http\""),
    ] {
        let ssd_text = ssd(B_CONNECTORS, "", &binding_from(uri));
        std::fs::write(path.join("SystemStructure.ssd"), &ssd_text).unwrap();
        // The folder and the bare .ssd have the same root.
        for system in [path.clone(), path.join("SystemStructure.ssd")] {
            let error = read_error(&system);
            let text = error.to_string();
            assert!(matches!(error, SspError::BadSource { .. }), "{uri}: {text}");
            assert!(
                text.contains("parameter binding of a")
                    && text.contains(uri)
                    && text.contains(reason),
                "{uri}: {text}"
            );
            assert!(!text.contains(SECRET), "{uri}: {text}");
        }
    }
}

#[test]
fn parameter_files_are_read_with_a_size_cap() {
    let (dir, path) = folder_system(&ssd(B_CONNECTORS, "", &binding_from("resources/p.ssv")));
    let ssv = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p"><ssv:Parameters>
        <ssv:Parameter name="k"><ssv:Real value="4.5"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>"#;
    std::fs::write(dir.path().join("resources/p.ssv"), ssv).unwrap();
    let system = ssp::read(&path).unwrap();
    assert_eq!(
        system.components[0].parameters,
        vec![("k".to_owned(), Value::Real(4.5))]
    );
    let options = CheckOptions {
        limits: Limits {
            xml_size: "256B".parse().unwrap(),
            ..Limits::default()
        },
        ..Default::default()
    };
    // The SSD itself is over 256 bytes: both are held to the limit.
    let text = ssp::read_with(&path, &options).unwrap_err().to_string();
    assert!(
        text.contains("SystemStructure.ssd: is ")
            && text.contains("past the XML size limit of 256 bytes (raise with --max-xml-size)"),
        "{text}"
    );
    let options = CheckOptions {
        limits: Limits {
            xml_size: "4KiB".parse().unwrap(),
            ..Limits::default()
        },
        ..Default::default()
    };
    std::fs::write(dir.path().join("resources/p.ssv"), " ".repeat(5000) + ssv).unwrap();
    let error = ssp::read_with(&path, &options).unwrap_err();
    assert!(
        matches!(&error, SspError::Limit { path, exceeded } if path.ends_with("resources/p.ssv") && exceeded.limit == Limit::XmlSize),
        "{error}"
    );
}

#[test]
fn xml_errors_give_the_position_and_reason_never_the_content() {
    let (dir, path) = folder_system(&ssd(B_CONNECTORS, "", &binding_from("resources/p.ssv")));
    let set = |inner: &str| {
        format!(
            r#"<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>{inner}</ssv:Parameters></ssv:ParameterSet>"#
        )
    };
    for (content, expected) in [
        // What /etc/passwd looks like to an XML reader.
        (format!("root:x:0:0:{SECRET}:/root:/bin/bash\n"), "expected"),
        (format!("<{SECRET}>\n<b>text</{SECRET}x>"), "line 2, column"),
        (format!("<a>{SECRET}</b>"), "line 1, column"),
        (
            format!(r#"<{SECRET} version="1.0" name="p"/>"#),
            "missing field",
        ),
        (
            set(&format!(
                r#"<ssv:Parameter name="k"><ssv:Real value="&{SECRET};"/></ssv:Parameter>"#
            )),
            "reference",
        ),
        (
            set(&format!(
                r#"<ssv:Parameter name="k"><ssv:Real value="1"/></ssv:Parameter><{SECRET}"#
            )),
            "line 1, column",
        ),
        (
            format!(r#"<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters {SECRET}/>"#),
            "attribute",
        ),
    ] {
        std::fs::write(dir.path().join("resources/p.ssv"), &content).unwrap();
        let error = read_error(&path);
        let text = error.to_string();
        assert!(matches!(error, SspError::Xml { .. }), "{content}: {text}");
        assert!(
            text.contains("p.ssv: not a readable SSP 1.0 file"),
            "{content}: {text}"
        );
        assert!(text.contains(expected), "{content}: {text}");
        assert!(!text.contains(SECRET), "{content}: {text}");
    }
    // The SSD's own errors too.
    std::fs::write(path.join("SystemStructure.ssd"), format!("<a>{SECRET}</b>")).unwrap();
    let text = read_error(&path).to_string();
    assert!(
        text.contains("line 1, column") && !text.contains(SECRET),
        "{text}"
    );
}

#[test]
fn a_component_outside_the_ssp_needs_an_explicit_allowance() {
    let (dir, path) = folder_system(&ssd(B_CONNECTORS, "", ""));
    let outside = tempfile::tempdir().unwrap();
    let fmu = interface_fmu(outside.path(), "mb");
    let fmu_text = fmu.to_str().unwrap().to_owned();
    let climb = format!(
        "../{}/mb.fmu",
        outside.path().file_name().unwrap().to_str().unwrap()
    );
    std::os::unix::fs::symlink(&fmu, dir.path().join("resources/link.fmu")).unwrap();
    for uri in [
        fmu_text.clone(),
        climb,
        format!("file://{fmu_text}"),
        "resources/link.fmu".to_owned(),
    ] {
        let ssd_text = ssd(B_CONNECTORS, "", "").replace(
            r#"source="resources/mb.fmu""#,
            &format!(r#"source="{uri}""#),
        );
        std::fs::write(path.join("SystemStructure.ssd"), &ssd_text).unwrap();
        let error = read_error(&path);
        let text = error.to_string();
        assert!(
            matches!(&error, SspError::ExternalFmu { component, uri: u, .. } if component == "b" && *u == uri),
            "{uri}: {text}"
        );
        assert!(text.contains("--allow-external-fmus"), "{text}");
        let allowed = CheckOptions {
            allow_external_fmus: true,
            ..Default::default()
        };
        let system = ssp::read_with(&path, &allowed).unwrap();
        assert_eq!(
            system.components[1].fmu.canonicalize().unwrap(),
            fmu.canonicalize().unwrap(),
            "{uri}"
        );
    }
}

#[test]
fn a_component_source_must_be_a_regular_file() {
    let (dir, path) = folder_system(&ssd(B_CONNECTORS, "", ""));
    std::fs::create_dir(dir.path().join("resources/dir.fmu")).unwrap();
    let ssd_text = ssd(B_CONNECTORS, "", "").replace(
        r#"source="resources/mb.fmu""#,
        r#"source="resources/dir.fmu""#,
    );
    std::fs::write(path.join("SystemStructure.ssd"), ssd_text).unwrap();
    let text = read_error(&path).to_string();
    assert!(
        text.contains("component \"b\"") && text.contains("is a folder"),
        "{text}"
    );
}
