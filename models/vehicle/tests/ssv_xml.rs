//! Every shipped `.ssv` parameter file is well-formed XML 1.0, read by a strict parser: no
//! `--` inside a comment, matching end tags, one root element, attributes unique and their
//! entities known (an importer other than ours, libcosim or fmpy's SSP reader, is that strict).

use quick_xml::Reader;
use quick_xml::events::Event;
use std::path::{Path, PathBuf};

/// Every `.ssv` under `dir`, recursively.
fn ssv_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.is_dir() {
            ssv_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "ssv") {
            out.push(path);
        }
    }
}

/// Parses `text` strictly; the error names the byte offset.
fn check(text: &str) -> Result<(), String> {
    let mut reader = Reader::from_str(text);
    let config = reader.config_mut();
    config.check_comments = true;
    config.check_end_names = true;
    let (mut depth, mut roots) = (0usize, 0usize);
    loop {
        let at = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| format!("at byte {at}: {e}"))?;
        match event {
            Event::Start(e) | Event::Empty(e) if depth == 0 && roots == 1 => {
                return Err(format!(
                    "at byte {at}: a second root element <{}>",
                    String::from_utf8_lossy(e.name().as_ref())
                ));
            }
            Event::Start(ref e) | Event::Empty(ref e) => {
                for attr in e.attributes().with_checks(true) {
                    let attr = attr.map_err(|e| format!("at byte {at}: {e}"))?;
                    attr.unescape_value()
                        .map_err(|e| format!("at byte {at}: {e}"))?;
                }
                if depth == 0 {
                    roots += 1;
                }
                if matches!(event, Event::Start(_)) {
                    depth += 1;
                }
            }
            Event::End(_) => depth -= 1,
            Event::Text(t) if depth == 0 && !t.iter().all(u8::is_ascii_whitespace) => {
                return Err(format!("at byte {at}: text outside the root element"));
            }
            Event::Text(t) => {
                t.unescape().map_err(|e| format!("at byte {at}: {e}"))?;
            }
            Event::Eof if depth == 0 && roots == 1 => return Ok(()),
            Event::Eof => return Err("no single, closed root element".into()),
            _ => {}
        }
    }
}

#[test]
fn the_checker_refuses_a_double_hyphen_in_a_comment_and_bad_nesting() {
    assert!(check("<?xml version=\"1.0\"?>\n<!-- ok - fine -->\n<a b=\"1\"/>\n").is_ok());
    assert!(check("<?xml version=\"1.0\"?>\n<!-- cargo run --example x -->\n<a/>\n").is_err());
    assert!(check("<a><b></a></b>").is_err());
    assert!(check("<a/><a/>").is_err());
    assert!(check("<a x=\"1\" x=\"2\"/>").is_err());
    assert!(check("<a x=\"&nope;\"/>").is_err());
}

#[test]
fn every_shipped_ssv_is_strict_xml() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut files = Vec::new();
    ssv_files(&root, &mut files);
    assert!(files.len() >= vehicle_model::Preset::ALL.len(), "{files:?}");
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        if let Err(e) = check(&text) {
            panic!("{}: {e}", path.display());
        }
    }
    // And what the generator writes, before it is committed.
    for preset in vehicle_model::Preset::ALL {
        check(&preset.ssv()).unwrap_or_else(|e| panic!("{preset:?}: {e}"));
    }
}
