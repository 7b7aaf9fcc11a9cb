//! FMU import: bad archives are refused with a message naming the fault; a good FMU runs.

use orchestrator::fmu::{CheckOptions, Fmu, FmuError, LogOptions, State, Status};
use orchestrator::slave::Slave;

use crate::support::{description_of, description_only, description_xml, packaged_fmu, write_zip};

fn open(path: &std::path::Path) -> Result<Fmu, FmuError> {
    Fmu::open(path, CheckOptions::default())
}

#[test]
fn malformed_xml_is_a_schema_error() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = description_only(dir.path(), "bad.fmu", "<fmiModelDescription fmiVersion=");
    let error = open(&fmu).unwrap_err();
    assert!(matches!(error, FmuError::Schema { .. }), "{error}");
    assert!(error.to_string().contains("bad.fmu"), "{error}");
}

#[test]
fn missing_description_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = write_zip(dir.path(), "empty.fmu", &[("readme.txt", b"hi")]);
    let error = open(&fmu).unwrap_err().to_string();
    assert!(error.contains("has no modelDescription.xml"), "{error}");
}

#[test]
fn not_a_zip_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("text.fmu");
    std::fs::write(&fmu, "not a zip").unwrap();
    assert!(matches!(open(&fmu), Err(FmuError::Zip { .. })));
}

#[test]
fn missing_binary_names_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let xml = description_xml("m", &[("y", "output")]);
    let fmu = description_only(dir.path(), "m.fmu", &xml);
    let error = open(&fmu).unwrap_err().to_string();
    assert!(
        error.contains("has no binaries/linux64/m.so (platform folders present: none)"),
        "{error}"
    );
}

#[test]
fn wrong_platform_folder_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let xml = description_xml("m", &[("y", "output")]);
    let fmu = write_zip(
        dir.path(),
        "m.fmu",
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/win64/m.dll", b"MZ"),
            ("binaries/darwin64/m.dylib", b"x"),
        ],
    );
    let error = open(&fmu).unwrap_err();
    let FmuError::MissingBinary { platforms, .. } = &error else {
        panic!("{error}");
    };
    assert_eq!(platforms, &["darwin64", "win64"]);
    assert!(
        error.to_string().contains("binaries/linux64/m.so"),
        "{error}"
    );
}

#[test]
fn zip_slip_entries_are_refused_before_anything_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let xml = description_xml("m", &[("y", "output")]);
    for evil in [
        "../escaped.txt",
        "resources/../../escaped.txt",
        "/tmp/escaped.txt",
    ] {
        let fmu = write_zip(
            dir.path(),
            "evil.fmu",
            &[("modelDescription.xml", xml.as_bytes()), (evil, b"owned")],
        );
        let error = open(&fmu).unwrap_err();
        assert!(
            matches!(&error, FmuError::UnsafeEntry { entry, .. } if entry == evil),
            "{evil}: {error}"
        );
    }
    assert!(!dir.path().parent().unwrap().join("escaped.txt").exists());
}

#[test]
fn symlink_entries_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("link.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.add_symlink("resources/passwd", "/etc/passwd", options)
        .unwrap();
    zip.finish().unwrap();
    let error = open(&path).unwrap_err().to_string();
    assert!(error.contains("symbolic link"), "{error}");
}

#[test]
fn rule_violations_are_errors_unless_lenient() {
    let dir = tempfile::tempdir().unwrap();
    // An output that ModelStructure does not list.
    let xml = description_xml("m", &[("y", "output")]).replace(r#"<Unknown index="1"/>"#, "");
    let fmu = description_only(dir.path(), "m.fmu", &xml);
    let error = open(&fmu).unwrap_err().to_string();
    assert!(error.contains("not in ModelStructure/Outputs"), "{error}");
    // Lenient: the problems are warnings, the next check (the binary) fails.
    let error = Fmu::open(
        &fmu,
        CheckOptions {
            lenient: true,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(matches!(error, FmuError::MissingBinary { .. }), "{error}");
}

#[test]
fn a_library_without_fmi_functions_names_the_first_missing_one() {
    // Any shared library that is not an FMU will do: the C math library.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
    ]
    .into_iter()
    .find(|p| std::path::Path::new(p).exists())
    .expect("libm.so.6 on this system");
    let dir = tempfile::tempdir().unwrap();
    let xml = description_xml("m", &[("y", "output")]);
    let so = std::fs::read(libm).unwrap();
    let fmu = write_zip(
        dir.path(),
        "m.fmu",
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/m.so", &so),
        ],
    );
    let error = open(&fmu).unwrap_err();
    assert!(
        matches!(
            error,
            FmuError::MissingFunction {
                function: "fmi2GetTypesPlatform",
                ..
            }
        ),
        "{error}"
    );
}

#[test]
fn packaged_unit_runs_through_the_state_machine() {
    let path = packaged_fmu("faulty");
    let fmu = open(&path).unwrap();
    let md = fmu.description();
    let vr = |name: &str| md.variable(name).unwrap().value_reference;
    let mut instance = fmu.instantiate("unit", LogOptions::default()).unwrap();
    // Stepping before initialization is refused without calling the FMU.
    let error = instance.do_step(0.0, 0.1).unwrap_err();
    assert!(matches!(error, FmuError::IllegalCall { .. }), "{error}");
    instance.set_real(&[vr("x0")], &[1.0]).unwrap();
    instance.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    assert_eq!(instance.state(), State::StepMode);
    let saved = instance.get_fmu_state().unwrap();
    let mut y = [0.0];
    for k in 0..10 {
        instance.do_step(f64::from(k) * 0.1, 0.1).unwrap();
    }
    instance.get_real(&[vr("y")], &mut y).unwrap();
    assert!((y[0] - (-1.0f64).exp()).abs() < 1e-12, "{}", y[0]);
    assert!((instance.last_successful_time().unwrap() - 1.0).abs() < 1e-12);
    instance.set_fmu_state(&saved).unwrap();
    instance.get_real(&[vr("y")], &mut y).unwrap();
    assert_eq!(y[0], 1.0, "restored to t = 0");
    instance.free_fmu_state(saved).unwrap();
    instance.terminate().unwrap();
    instance.reset().unwrap();
    assert_eq!(instance.state(), State::Instantiated);
    // The description read without extraction is the packaged one.
    assert!(description_of(&path).contains("fail_at"));
}

#[test]
fn do_step_error_names_file_function_status_and_message() {
    let fmu = open(&packaged_fmu("faulty")).unwrap();
    let fail_at = fmu
        .description()
        .variable("fail_at")
        .unwrap()
        .value_reference;
    let mut instance = fmu.instantiate("breaks", LogOptions::default()).unwrap();
    instance.set_real(&[fail_at], &[0.25]).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    instance.do_step(0.0, 0.1).unwrap();
    instance.do_step(0.1, 0.1).unwrap();
    let error = instance.do_step(0.2, 0.1).unwrap_err();
    let FmuError::Call {
        function,
        status,
        message,
        ..
    } = &error
    else {
        panic!("{error}");
    };
    assert_eq!((*function, *status), ("fmi2DoStep", Status::Error));
    let message = message.as_deref().unwrap_or("");
    assert!(message.contains("failing on request"), "{message}");
    let text = error.to_string();
    assert!(
        text.contains("faulty.fmu") && text.contains("breaks"),
        "{text}"
    );
    assert_eq!(instance.state(), State::Error);
    // Only reset (or free) may follow.
    assert!(matches!(
        instance.do_step(0.3, 0.1),
        Err(FmuError::IllegalCall { .. })
    ));
    instance.reset().unwrap();
}

#[test]
fn extraction_folder_is_removed_on_drop() {
    // A copy of its own: other tests share the packaged file's open FMU while they run.
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("faulty.fmu");
    std::fs::copy(packaged_fmu("faulty"), &copy).unwrap();
    let fmu = open(&copy).unwrap();
    let folder = fmu.archive().folder().to_owned();
    assert!(folder.join("binaries/linux64/faulty.so").is_file());
    let instance = fmu.instantiate("a", LogOptions::default()).unwrap();
    drop(fmu);
    assert!(folder.exists(), "the instance keeps the FMU alive");
    drop(instance);
    assert!(!folder.exists());
}

#[test]
fn an_fmu_open_in_the_process_is_shared_until_the_file_changes() {
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("faulty.fmu");
    std::fs::copy(packaged_fmu("faulty"), &copy).unwrap();
    let first = open(&copy).unwrap();
    let second = open(&copy).unwrap();
    assert_eq!(first.archive().folder(), second.archive().folder());
    let folder = first.archive().folder().to_owned();
    drop((first, second));
    assert!(!folder.exists(), "nobody holds it: unloaded and removed");
    let third = open(&copy).unwrap();
    assert_ne!(third.archive().folder(), folder);
}

#[test]
fn aliases_are_legal() {
    let dir = tempfile::tempdir().unwrap();
    // y and y_alias share value reference 1 (FMI 2.0 aliases).
    let xml = description_xml(
        "m",
        &[("u", "input"), ("y", "output"), ("y_alias", "output")],
    )
    .replace(
        r#"name="y_alias" valueReference="2""#,
        r#"name="y_alias" valueReference="1""#,
    );
    assert!(xml.contains(r#"name="y_alias" valueReference="1""#));
    let fmu = description_only(dir.path(), "m.fmu", &xml);
    let error = open(&fmu).unwrap_err();
    assert!(matches!(error, FmuError::MissingBinary { .. }), "{error}");
}
