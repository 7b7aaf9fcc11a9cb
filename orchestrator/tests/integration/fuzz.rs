//! Property tests with a fixed seed: the readers of untrusted XML never panic on mutated
//! modelDescriptions and SSDs (each case a valid file with random edits), and what they
//! accept can be checked and written again. Bounded: a few seconds in CI.

use std::path::Path;

use abi_harness::mutate::{Mutator, cases, no_panic};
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
    let mut mutator = Mutator::new(16);
    let mut accepted = 0;
    for case in 0..cases(3000) {
        let input = mutator.mutate(originals[case % originals.len()].as_bytes());
        no_panic("modelDescription", case, &input, || {
            let text = String::from_utf8_lossy(&input);
            if let Ok(md) = ModelDescription::from_xml(&text) {
                accepted += 1;
                let _ = md.problems();
                let xml = md.to_xml().expect("an accepted description writes");
                ModelDescription::from_xml(&xml).expect("and reads back");
            }
        });
    }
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
    let mut mutator = Mutator::new(1616);
    let mut accepted = 0;
    for case in 0..cases(600) {
        let input = mutator.mutate(original.as_bytes());
        std::fs::write(folder.join("SystemStructure.ssd"), &input).unwrap();
        no_panic("SSD", case, &input, || {
            match ssp::read(&folder) {
                Ok(_) => accepted += 1,
                // Errors never quote the file: a message stays short whatever the input.
                Err(error) => {
                    let message = error.to_string();
                    assert!(message.len() < 2000, "case {case}: {message}");
                }
            }
        });
    }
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
    let mut mutator = Mutator::new(33);
    let mut accepted = 0;
    for case in 0..cases(2000) {
        let input = mutator.mutate(originals[case % originals.len()].as_bytes());
        no_panic("FMI 3.0 modelDescription", case, &input, || {
            let text = String::from_utf8_lossy(&input);
            if let Ok(md) = fmi3_schema::ModelDescription::from_xml(&text) {
                accepted += 1;
                let view = orchestrator::fmu::fmi3::view::fmi2_view(&md);
                let _ = orchestrator::fmu::problems(&view);
                let xml = md.to_xml().expect("an accepted description writes");
                fmi3_schema::ModelDescription::from_xml(&xml).expect("and reads back");
            }
        });
    }
    assert!(
        accepted > 50,
        "only {accepted} mutated FMI 3.0 descriptions parsed"
    );
}
