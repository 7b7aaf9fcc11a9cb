//! Shared helpers: the packaged test FMUs and archives built on the fly.

use std::io::Write;
use std::path::{Path, PathBuf};

pub(crate) use crate::packaged::{packaged_fmu, target_dir};

/// A zip archive with these (name, bytes) entries, written to `dir/name`.
pub(crate) fn write_zip(dir: &Path, name: &str, entries: &[(&str, &[u8])]) -> PathBuf {
    let path = dir.join(name);
    let file = std::fs::File::create(&path).expect("create zip");
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default();
    for (entry, bytes) in entries {
        zip.start_file(*entry, options).expect("start entry");
        zip.write_all(bytes).expect("write entry");
    }
    zip.finish().expect("finish zip");
    path
}

/// An archive `dir/name` holding only this `modelDescription.xml` (no binary).
pub(crate) fn description_only(dir: &Path, name: &str, xml: &str) -> PathBuf {
    write_zip(dir, name, &[("modelDescription.xml", xml.as_bytes())])
}

/// The `modelDescription.xml` of a packaged FMU.
pub(crate) fn description_of(fmu: &Path) -> String {
    let file = std::fs::File::open(fmu).expect("open fmu");
    let mut zip = zip::ZipArchive::new(file).expect("read fmu");
    let mut entry = zip.by_name("modelDescription.xml").expect("description");
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut entry, &mut xml).expect("read description");
    xml
}

/// A minimal legal co-simulation description with Real variables given as
/// (name, causality) pairs; value references are the indices.
pub(crate) fn description_xml(id: &str, variables: &[(&str, &str)]) -> String {
    let mut vars = String::new();
    let mut outputs = String::new();
    for (i, (name, causality)) in variables.iter().enumerate() {
        let (attributes, real) = match *causality {
            "parameter" => (
                r#"causality="parameter" variability="fixed""#,
                r#"<Real start="1"/>"#,
            ),
            "input" => (r#"causality="input""#, r#"<Real start="0"/>"#),
            "output" => (r#"causality="output""#, "<Real/>"),
            other => panic!("causality {other}"),
        };
        vars.push_str(&format!(
            r#"<ScalarVariable name="{name}" valueReference="{i}" {attributes}>{real}</ScalarVariable>"#
        ));
        if *causality == "output" {
            outputs.push_str(&format!(r#"<Unknown index="{}"/>"#, i + 1));
        }
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{{00000000-0000-0000-0000-000000000000}}">
<CoSimulation modelIdentifier="{id}"/>
<ModelVariables>{vars}</ModelVariables>
<ModelStructure><Outputs>{outputs}</Outputs></ModelStructure>
</fmiModelDescription>"#
    )
}

/// Rewrite the uncompressed size of entry `name` in both its local and its central header
/// of the zip at `path`: a header that lies, as a hostile archive's can.
pub(crate) fn lie_about_size(path: &Path, name: &str, size: u32) {
    let mut bytes = std::fs::read(path).expect("read zip");
    // (signature, offset of the uncompressed size, offset of the name length, header length)
    let headers: [(&[u8], usize, usize, usize); 2] =
        [(b"PK\x03\x04", 22, 26, 30), (b"PK\x01\x02", 24, 28, 46)];
    for (signature, size_at, name_len_at, fixed) in headers {
        let mut patched = false;
        for start in 0..bytes.len().saturating_sub(fixed) {
            if &bytes[start..start + 4] != signature {
                continue;
            }
            let len =
                u16::from_le_bytes([bytes[start + name_len_at], bytes[start + name_len_at + 1]]);
            let stored = &bytes[start + fixed..start + fixed + usize::from(len)];
            if stored == name.as_bytes() {
                bytes[start + size_at..start + size_at + 4].copy_from_slice(&size.to_le_bytes());
                patched = true;
            }
        }
        assert!(patched, "no {signature:?} header for {name}");
    }
    std::fs::write(path, bytes).expect("write zip");
}

/// The entries of a co-simulation FMU `id` that pass every check before extraction (its
/// binary is not a real library: enough for [`orchestrator::fmu::FmuArchive::open`]).
pub(crate) fn fmu_entries(id: &str) -> Vec<(String, Vec<u8>)> {
    vec![
        (
            "modelDescription.xml".into(),
            description_xml(id, &[("y", "output")]).into_bytes(),
        ),
        (
            format!("binaries/linux64/{id}.so"),
            b"not a library".to_vec(),
        ),
    ]
}

/// [`write_zip`] for owned entries.
pub(crate) fn write_zip_owned(dir: &Path, name: &str, entries: &[(String, Vec<u8>)]) -> PathBuf {
    let borrowed: Vec<(&str, &[u8])> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    write_zip(dir, name, &borrowed)
}

/// Fail unless `xml` is a well-formed XML 1.0 document whose element and attribute prefixes
/// are all declared, as a strict parser (expat, libxml2, Boost's XML) needs it: one root
/// element, matched end tags, no `--` inside a comment, no repeated attribute, no unbound
/// prefix. `what` names the document in the failure.
pub(crate) fn assert_well_formed(xml: &str, what: &str) {
    use quick_xml::events::Event;
    use quick_xml::name::ResolveResult;
    let mut reader = quick_xml::NsReader::from_str(xml);
    reader.config_mut().enable_all_checks(true);
    let (mut depth, mut roots) = (0usize, 0usize);
    loop {
        let position = reader.buffer_position();
        let (namespace, event) = reader
            .read_resolved_event()
            .unwrap_or_else(|e| panic!("{what} is not well-formed at byte {position}: {e}"));
        let element = match &event {
            Event::Start(e) | Event::Empty(e) => e.clone(),
            Event::End(_) => {
                depth -= 1;
                continue;
            }
            Event::Text(t) if depth == 0 => {
                let text = t.unescape().unwrap_or_default();
                assert!(
                    text.trim().is_empty(),
                    "{what}: text outside the root element"
                );
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        if depth == 0 {
            roots += 1;
        }
        if matches!(event, Event::Start(_)) {
            depth += 1;
        }
        let name = String::from_utf8_lossy(element.name().as_ref()).into_owned();
        assert!(
            !matches!(namespace, ResolveResult::Unknown(_)),
            "{what}: the prefix of <{name}> is not declared"
        );
        for attribute in element.attributes() {
            let attribute =
                attribute.unwrap_or_else(|e| panic!("{what}: an attribute of <{name}>: {e}"));
            let key = attribute.key;
            let (namespace, _) = reader.resolve_attribute(key);
            assert!(
                !matches!(namespace, ResolveResult::Unknown(_)),
                "{what}: the prefix of attribute {} of <{name}> is not declared",
                String::from_utf8_lossy(key.as_ref())
            );
        }
    }
    assert_eq!(depth, 0, "{what}: an element is not closed");
    assert_eq!(roots, 1, "{what}: {roots} root elements");
}

/// Every `.ssd`, `.ssv`, `.ssm` and `.xml` entry of the zip archive at `path`, checked with
/// [`assert_well_formed`]; returns how many were checked.
pub(crate) fn assert_archive_xml_well_formed(path: &Path) -> usize {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).expect("open archive"))
        .expect("read archive");
    let names: Vec<String> = zip
        .file_names()
        .filter_map(|n| n.ok().map(|n| n.into_owned()))
        .collect();
    let mut checked = 0;
    for name in names {
        let xml = [".ssd", ".ssv", ".ssm", ".xml"]
            .iter()
            .any(|suffix| name.ends_with(suffix));
        if xml {
            let mut text = String::new();
            std::io::Read::read_to_string(&mut zip.by_name(&name).unwrap(), &mut text)
                .unwrap_or_else(|e| panic!("{}!{name} is not UTF-8: {e}", path.display()));
            assert_well_formed(&text, &format!("{}!{name}", path.display()));
            checked += 1;
        }
    }
    checked
}

#[test]
fn the_well_formedness_check_refuses_what_strict_parsers_refuse() {
    let bad = [
        "<!-- a -- b --><a/>",
        "<a><b></a></b>",
        "<a/><b/>",
        r#"<a x="1" x="2"/>"#,
        "<p:a/>",
        r#"<a p:x="1"/>"#,
        "<a>",
    ];
    for xml in bad {
        let refused = std::panic::catch_unwind(|| assert_well_formed(xml, "test"));
        assert!(refused.is_err(), "accepted {xml:?}");
    }
    assert_well_formed(
        r#"<?xml version="1.0"?><!-- fine --><p:a xmlns:p="urn:x" p:y="1"><b/></p:a>"#,
        "test",
    );
}
