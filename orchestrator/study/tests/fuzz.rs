//! The study's readers of untrusted text never panic: mutated study files (the template
//! `--write-config` writes and the shipped example) through the study-file parser and the
//! configuration's checks, and mutated plan manifests through `read_manifest` with its name
//! checks. Seeded and bounded: a few seconds in CI (`BRIDGE_FUZZ_CASES` raises the count).

use std::path::Path;

use abi_harness::mutate::accepted_mutations;
use bridge_study::file;
use bridge_study::record::{self, MANIFEST};

#[test]
fn mutated_study_files_never_panic_the_parser_or_the_checks() {
    let example =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/study_beam_half_car.toml");
    let originals = [
        file::write_defaults(),
        std::fs::read_to_string(&example).unwrap(),
    ];
    let originals = [originals[0].as_str(), originals[1].as_str()];
    let accepted = accepted_mutations("study file", 2727, 1500, &originals, |_, input| {
        let text = String::from_utf8_lossy(input).into_owned();
        let Ok(loaded) = file::parse(Some(Path::new("fuzz.toml")), text, &[]) else {
            return false;
        };
        let _ = loaded.config.validate();
        true
    });
    assert!(accepted > 20, "only {accepted} mutated study files parsed");
}

#[test]
fn mutated_manifests_never_panic_the_reader() {
    let dir = tempfile::tempdir().unwrap();
    let case =
        |id: &str, coupling: &str, depends_on: Option<record::Dependency>| record::CaseEntry {
            id: id.into(),
            kind: "truck".into(),
            coupling: Some(coupling.into()),
            speed_mph: 40.0,
            seed: Some(1),
            stop_time: 3.5,
            step: 0.001,
            ssd: format!("ssp/{id}.ssd"),
            record: vec!["bridge.w_mon".into()],
            history: depends_on.is_none(),
            depends_on,
        };
    let manifest = record::Manifest {
        format: record::MANIFEST_FORMAT.into(),
        version: "0".into(),
        command_line: "cosim study --plan p".into(),
        iterative: Default::default(),
        input_derivatives: false,
        parts: vec![record::ManifestPart {
            config: bridge_study::StudyConfig::default(),
            deck_span: 34.29,
            cases: vec![
                case("one-way_40mph_seed1", "one-way", None),
                case(
                    "peak-load_40mph_seed1",
                    "peak-load",
                    Some(record::Dependency {
                        case: "one-way_40mph_seed1".into(),
                        takes: "peak_axle_tire".into(),
                    }),
                ),
            ],
        }],
    };
    let original = serde_json::to_string(&manifest).unwrap();
    std::fs::write(dir.path().join(MANIFEST), &original).unwrap();
    assert!(
        record::read_manifest(dir.path()).is_ok(),
        "the unmutated manifest reads"
    );
    let accepted = accepted_mutations("manifest", 2828, 1500, &[&original], |_, input| {
        std::fs::write(dir.path().join(MANIFEST), input).unwrap();
        let Ok(manifest) = record::read_manifest(dir.path()) else {
            return false;
        };
        // What is accepted names nothing outside the plan folder.
        for case in manifest.parts.iter().flat_map(|p| &p.cases) {
            assert!(
                !case.id.contains('/') && case.id != "." && case.id != "..",
                "{}",
                case.id
            );
            let escapes = case.ssd.starts_with('/')
                || case
                    .ssd
                    .split('/')
                    .any(|p| p.is_empty() || p == "." || p == "..");
            assert!(!escapes, "{}", case.ssd);
        }
        true
    });
    assert!(accepted > 20, "only {accepted} mutated manifests read");
}
