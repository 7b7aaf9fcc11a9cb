//! FMI 3.0 import: each unit run as FMI 2.0 and as FMI 3.0 gives identical results, FMI 2.0
//! and 3.0 units mix in one system (equal to the all-FMI 2.0 run), and FMI 1.0 or Model
//! Exchange-only FMUs are refused with a message that says so.

use std::path::PathBuf;

use orchestrator::fmu::{self, CheckOptions, FmiVersion, Fmu, FmuError};
use orchestrator::master::{self, MemoryRecorder, Options};
use orchestrator::ssp::System;

use crate::support::{description_of, description_only, packaged_fmu, target_dir};

/// Every unit with an FMI 3.0 build.
const UNITS: [&str; 5] = [
    "road",
    "truck_hs20",
    "moving_loads",
    "bridge_plate",
    "bridge_fe",
];

/// `target/fmu/fmi3/<id>.fmu`, or a failure that says how to build it.
fn packaged_fmu3(id: &str) -> PathBuf {
    let path = target_dir().join("fmu/fmi3").join(format!("{id}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: run `cargo fmu`",
        path.display()
    );
    path
}

fn run(system: &System, stop: f64) -> MemoryRecorder {
    let options = Options {
        stop,
        ..Options::default()
    };
    let mut recorder = MemoryRecorder::default();
    master::run(system, &options, &mut recorder, &mut |_, _| {}).unwrap();
    recorder
}

/// The truck on the road on the plate deck, two-way; each flag picks the FMI 3.0 build of
/// road, truck, deck.
fn bridge_system(road3: bool, truck3: bool, bridge3: bool) -> System {
    let pick = |id: &str, v3: bool| {
        if v3 {
            packaged_fmu3(id)
        } else {
            packaged_fmu(id)
        }
    };
    let mut system = System::new("two-way");
    system.add_component("road", &pick("road", road3)).unwrap();
    system
        .add_component("truck", &pick("truck_hs20", truck3))
        .unwrap();
    system
        .add_component("bridge", &pick("bridge_plate", bridge3))
        .unwrap();
    // The truck starts with its rear axles behind x = 0.
    system.set("road.x_start", "-30", "test").unwrap();
    let wheels = [
        ("truck.x", "road.x"),
        ("road.z", "truck.z_road"),
        ("truck.x", "bridge.x"),
        ("truck.y", "bridge.y"),
        ("truck.F_tire", "bridge.F"),
        ("bridge.w", "truck.w_bridge"),
    ];
    for i in 1..=6 {
        for (from, to) in wheels {
            let (from, to) = (format!("{from}[{i}]"), format!("{to}[{i}]"));
            system.connect(&from, &to).unwrap();
        }
    }
    system
}

#[test]
fn fmi3_fmus_open_as_fmi3_with_the_fmi2_variables() {
    for id in UNITS {
        let fmu3 = Fmu::open(&packaged_fmu3(id), CheckOptions::default()).unwrap();
        let fmu2 = Fmu::open(&packaged_fmu(id), CheckOptions::default()).unwrap();
        assert_eq!(fmu3.version(), FmiVersion::V3);
        assert_eq!(fmu2.version(), FmiVersion::V2);
        let names = |f: &Fmu| -> Vec<(String, u32)> {
            f.description()
                .variables()
                .iter()
                .map(|v| (v.name.clone(), v.value_reference))
                .collect()
        };
        let (mut n3, n2) = (names(&fmu3), names(&fmu2));
        assert_eq!(n3.pop().map(|(n, _)| n).as_deref(), Some("time"));
        assert_eq!(n3, n2, "{id}");
        // An FMI 2.0 instance of an FMI 3.0 FMU is refused, not attempted.
        let error = fmu3.instantiate("x", Default::default()).unwrap_err();
        assert!(
            matches!(error, FmuError::UnsupportedVersion { .. }),
            "{error}"
        );
    }
}

#[test]
fn each_unit_as_fmi3_gives_the_fmi2_results_exactly() {
    for id in UNITS {
        let alone = |path: PathBuf| {
            let mut system = System::new(id);
            system.add_component("u", &path).unwrap();
            if id == "moving_loads" {
                system.set("u.speed", "25", "test").unwrap();
            }
            run(&system, 0.5)
        };
        let (r2, r3) = (alone(packaged_fmu(id)), alone(packaged_fmu3(id)));
        assert_eq!(r3.columns, r2.columns, "{id}");
        assert_eq!(r3.times, r2.times, "{id}");
        assert_eq!(r3.rows, r2.rows, "{id}");
    }
}

#[test]
fn a_mixed_fmi2_fmi3_system_equals_the_all_fmi2_run() {
    let all2 = run(&bridge_system(false, false, false), 0.5);
    // The issue's case: an FMI 3.0 truck with the FMI 2.0 road and deck.
    let truck3 = run(&bridge_system(false, true, false), 0.5);
    let both3 = run(&bridge_system(true, true, false), 0.5);
    let all3 = run(&bridge_system(true, true, true), 0.5);
    assert!(all2.incomplete.is_none());
    let w = all2.column("bridge.w[1]").unwrap();
    assert!(w.iter().any(|&w| w != 0.0), "the deck moves");
    assert_eq!(truck3, all2);
    assert_eq!(both3, all2);
    assert_eq!(all3, all2);
}

#[test]
fn fmi1_and_model_exchange_only_fmus_are_refused_saying_why() {
    let dir = tempfile::tempdir().unwrap();
    let fmi1 = r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="1.0" modelName="m" modelIdentifier="m" guid="{x}"><ModelVariables/></fmiModelDescription>"#;
    let path = description_only(dir.path(), "fmi1.fmu", fmi1);
    let error = Fmu::open(&path, CheckOptions::default())
        .unwrap_err()
        .to_string();
    assert!(error.contains("is an FMI 1.0 FMU"), "{error}");
    assert!(
        error.contains("FMI 2.0 and FMI 3.0 Co-Simulation FMUs only"),
        "{error}"
    );
    assert!(!error.contains("guid"), "{error}");

    // The FMI 3.0 road with <CoSimulation> renamed: Model Exchange only.
    let xml = description_of(&packaged_fmu3("road")).replace("<CoSimulation ", "<ModelExchange ");
    let path = description_only(dir.path(), "me3.fmu", &xml);
    let error = Fmu::open(&path, CheckOptions::default())
        .unwrap_err()
        .to_string();
    assert!(error.contains("does not support co-simulation"), "{error}");
    assert!(error.contains("Model Exchange"), "{error}");
    let limits = Default::default();
    assert!(
        fmu::read_fmi3_description(&path, &limits)
            .unwrap()
            .is_some()
    );
}

/// The packaged FMI 3.0 `id` with its description passed through `edit`, in `dir`.
fn edited_fmu3(dir: &std::path::Path, id: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    let path = packaged_fmu3(id);
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
    let names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    let mut entries = Vec::new();
    for name in names {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut zip.by_name(&name).unwrap(), &mut bytes).unwrap();
        if name == "modelDescription.xml" {
            bytes = edit(&String::from_utf8(bytes).unwrap()).into_bytes();
        }
        entries.push((name, bytes));
    }
    crate::support::write_zip_owned(dir, &format!("{id}.fmu"), &entries)
}

#[test]
fn fmi3_descriptions_are_checked_by_the_rules_of_fmi3() {
    let dir = tempfile::tempdir().unwrap();
    // An input with initial="exact": legal in FMI 3.0, though FMI 2.0 forbids an initial on
    // an input (issue 26: it was refused as breaking FMI 2.0 rules).
    let exact = edited_fmu3(dir.path(), "road", |xml| {
        xml.replacen(
            "causality=\"input\"",
            "causality=\"input\" initial=\"exact\"",
            1,
        )
    });
    Fmu::open(&exact, CheckOptions::default()).unwrap();
    // A parameter with initial="calculated" breaks FMI 3.0's rules: refused naming the
    // rule, the variable and the version.
    let sub = tempfile::tempdir().unwrap();
    let broken = edited_fmu3(sub.path(), "road", |xml| {
        xml.replacen(
            "initial=\"exact\" unit=\"m3/cycle\"",
            "initial=\"calculated\"",
            1,
        )
    });
    let error = Fmu::open(&broken, CheckOptions::default()).unwrap_err();
    let text = error.to_string();
    assert!(matches!(error, FmuError::Problems3 { .. }), "{text}");
    assert!(text.contains("breaks FMI 3.0 rules"), "{text}");
    assert!(
        text.contains("A: initial calculated is not allowed for causality parameter"),
        "{text}"
    );
    assert!(!text.contains("Some("), "{text}");
}
