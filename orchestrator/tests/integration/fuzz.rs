//! Property tests with a fixed seed: the readers of untrusted XML never panic on mutated
//! modelDescriptions and SSDs (each case a valid file with random edits), and what they
//! accept can be checked and written again. Bounded: a few seconds in CI.

use std::path::Path;

use abi_harness::mutate::accepted_mutations;
use fmi2_schema::ModelDescription;
use orchestrator::ssp::{self, ParameterStyle};

use crate::packaged::faulty_oscillator;
use crate::support::{description_of, packaged_fmu};

#[test]
fn mutated_model_descriptions_never_panic_the_reader_or_the_checks() {
    let originals: Vec<String> = ["faulty", "truck_hs20", "bridge_plate"]
        .iter()
        .map(|id| description_of(&packaged_fmu(id)))
        .collect();
    let originals: Vec<&str> = originals.iter().map(String::as_str).collect();
    let accepted = accepted_mutations("modelDescription", 16, 3000, &originals, |_, input| {
        let Ok(md) = ModelDescription::from_xml(&String::from_utf8_lossy(input)) else {
            return false;
        };
        let _ = md.problems();
        let xml = md.to_xml().expect("an accepted description writes");
        ModelDescription::from_xml(&xml).expect("and reads back");
        true
    });
    // The mutations are not all fatal: the checks ran on accepted descriptions too.
    assert!(
        accepted > 100,
        "only {accepted} mutated descriptions parsed"
    );
}

/// A folder holding an oscillator system (two `faulty` units) as the SSP writer lays it out.
fn system_folder(dir: &Path) -> String {
    let mut system = faulty_oscillator();
    system.experiment.stop = Some(1.0);
    let archive = dir.join("oscillator.ssp");
    ssp::write_ssp(&system, &archive, ParameterStyle::Inline).unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&archive).unwrap()).unwrap();
    zip.extract(dir.join("system")).unwrap();
    std::fs::read_to_string(dir.join("system/SystemStructure.ssd")).unwrap()
}

#[test]
fn mutated_ssds_never_panic_the_reader() {
    let dir = tempfile::tempdir().unwrap();
    let original = system_folder(dir.path());
    let folder = dir.path().join("system");
    assert!(ssp::read(&folder).is_ok(), "the unmutated system reads");
    let accepted = accepted_mutations("SSD", 1616, 600, &[&original], |case, input| {
        std::fs::write(folder.join("SystemStructure.ssd"), input).unwrap();
        // Errors never quote the file: a message stays short whatever the input.
        ssp::read(&folder)
            .map_err(|error| {
                let message = error.to_string();
                assert!(message.len() < 2000, "case {case}: {message}");
            })
            .is_ok()
    });
    assert!(accepted > 10, "only {accepted} mutated SSDs were read");
}

#[test]
fn mutated_fmi3_descriptions_never_panic_the_reader_or_the_view() {
    let originals: Vec<String> = ["truck_hs20", "bridge_beam"]
        .iter()
        .map(|id| {
            let fmu = crate::support::target_dir()
                .join("fmu/fmi3")
                .join(format!("{id}.fmu"));
            description_of(&fmu)
        })
        .collect();
    let originals: Vec<&str> = originals.iter().map(String::as_str).collect();
    let what = "FMI 3.0 modelDescription";
    let accepted = accepted_mutations(what, 33, 2000, &originals, |_, input| {
        let text = String::from_utf8_lossy(input);
        let Ok(md) = fmi3_schema::ModelDescription::from_xml(&text) else {
            return false;
        };
        let view = orchestrator::fmu::fmi3::view::fmi2_view(&md);
        let _ = orchestrator::fmu::problems(&view);
        let xml = md.to_xml().expect("an accepted description writes");
        fmi3_schema::ModelDescription::from_xml(&xml).expect("and reads back");
        true
    });
    assert!(
        accepted > 50,
        "only {accepted} mutated FMI 3.0 descriptions parsed"
    );
}
