//! The `cosim` binary: exit codes, the results file, and `inspect`.

use std::path::Path;
use std::process::{Command, Output};

use orchestrator::ssp::{self, ParameterStyle, System};

use crate::packaged::faulty_oscillator;
use crate::support::{cosim, exited, interrupt, packaged_fmu, succeeded, target_dir};

/// `cosim run SYSTEM ARGS --out OUT`, whatever its outcome.
fn run(system: &Path, args: &[&str], out: &Path) -> Output {
    cosim()
        .arg("run")
        .arg(system)
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// The oscillator of the master tests as an .ssp file, with an unconnected declared output.
fn write_system(dir: &Path) -> std::path::PathBuf {
    let mut system = faulty_oscillator();
    system.declare(1, "x", "test").unwrap();
    system.experiment.stop = Some(1.0);
    let path = dir.join("oscillator.ssp");
    ssp::write_ssp(&system, &path, ParameterStyle::Inline).unwrap();
    path
}

#[test]
fn a_bare_ssd_beside_a_shared_resources_folder_runs_as_its_archive_does() {
    let dir = tempfile::tempdir().unwrap();
    let archive = write_system(dir.path());
    let mut system = ssp::read(&archive).unwrap();
    // Two SSDs of one folder share one copy of the FMU in resources/.
    let (first, second) = (dir.path().join("a.ssd"), dir.path().join("b.ssd"));
    let refused = ssp::write_ssd(&system, &first, "resources").unwrap_err();
    assert!(
        refused.to_string().contains("not at resources/faulty.fmu"),
        "{refused}"
    );
    std::fs::create_dir(dir.path().join("resources")).unwrap();
    std::fs::copy(
        packaged_fmu("faulty"),
        dir.path().join("resources/faulty.fmu"),
    )
    .unwrap();
    ssp::write_ssd(&system, &first, "resources").unwrap();
    system.set("p.x0", "2", "test").unwrap();
    ssp::write_ssd(&system, &second, "resources").unwrap();
    let run = |ssp: &Path, name: &str| {
        let out = dir.path().join(name);
        succeeded(&run(ssp, &["--step", "0.01", "--no-progress"], &out));
        std::fs::read_to_string(out).unwrap()
    };
    assert_eq!(run(&first, "a.csv"), run(&archive, "archive.csv"));
    assert_ne!(run(&second, "b.csv"), run(&first, "a.csv"));
    let text = std::fs::read_to_string(&first).unwrap();
    assert!(text.contains("source=\"resources/faulty.fmu\""), "{text}");
}

#[test]
fn run_writes_every_declared_output_and_exits_zero() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let out = dir.path().join("out.csv");
    succeeded(&run(&system, &["--step", "0.01"], &out));
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "time,p.y,q.y,q.x");
    assert_eq!(lines.len(), 102);
    assert!(lines[101].starts_with("1.0,"), "{}", lines[101]);
    assert!(!csv.contains("INCOMPLETE"));
}

#[test]
fn a_failed_run_exits_one_with_partial_marked_results() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let out = dir.path().join("out.csv");
    let stderr = exited(
        &run(&system, &["--step", "0.1", "--set", "p.fail_at=0.55"], &out),
        1,
    );
    assert!(
        stderr.contains("error: ") && stderr.contains("at t = 0.5"),
        "{stderr}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 1 + 6 + 1, "{csv}");
    assert!(
        csv.lines().last().unwrap().starts_with("# INCOMPLETE: "),
        "{csv}"
    );
}

#[test]
fn bad_input_exits_three_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let out = dir.path().join("out.csv");
    for (extra, message) in [
        (vec!["--step", "0.3"], "not a whole number"),
        (
            vec!["--step", "0.1", "--set", "p.nope=1"],
            "has no variable \"nope\"",
        ),
        (
            vec!["--step", "0.1", "--record", "r.y"],
            "no component named \"r\"",
        ),
    ] {
        let stderr = exited(&run(&system, &extra, &out), 3);
        assert!(stderr.contains(message), "{extra:?}: {stderr}");
    }
    exited(&run(Path::new("nowhere.ssp"), &[], &out), 3);
    let output = cosim().args(["run", "--bogus"]).output().unwrap();
    assert_eq!(output.status.code(), Some(2), "clap usage errors");
}

#[test]
fn inspect_lists_variables_and_capabilities() {
    let output = cosim()
        .arg("inspect")
        .arg(packaged_fmu("faulty"))
        .output()
        .unwrap();
    assert!(output.status.success());
    let text = String::from_utf8_lossy(&output.stdout);
    for expected in [
        "fail_at",
        "canGetAndSetFMUstate",
        "problems: none",
        "all 34 FMI 2.0 CS functions present",
    ] {
        assert!(text.contains(expected), "{expected}: {text}");
    }
}

#[test]
fn inspect_shows_an_fmi3_fmu_with_its_types_flags_and_problems() {
    let fmu = target_dir().join("fmu/fmi3/road.fmu");
    assert!(
        fmu.is_file(),
        "{} is missing: run `cargo fmu`",
        fmu.display()
    );
    let output = cosim().arg("inspect").arg(&fmu).output().unwrap();
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{text}");
    for expected in [
        "road (FMI 3.0)",
        "token",
        "hasEventMode                             false",
        "canGetAndSetFMUState                     true",
        "Float64",
        "Int32",
        "Boolean",
        "Independent",
        "problems: none",
        "binaries/x86_64-linux/ loads, fmi3GetVersion is 3.x",
    ] {
        assert!(text.contains(expected), "{expected}: {text}");
    }
    // A variable of a type cosim does not import is listed, and the FMU stays usable.
    let dir = tempfile::tempdir().unwrap();
    let xml = read_entry(&fmu, "modelDescription.xml").replace(
        "  </ModelVariables>",
        "    <Float32 name=\"f32\" valueReference=\"99\" causality=\"local\"/>\n  </ModelVariables>",
    );
    let so = read_entry_bytes(&fmu, "binaries/x86_64-linux/road.so");
    let edited = dir.path().join("road.fmu");
    let file = std::fs::File::create(&edited).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    std::io::Write::write_all(&mut zip, xml.as_bytes()).unwrap();
    zip.start_file("binaries/x86_64-linux/road.so", options)
        .unwrap();
    std::io::Write::write_all(&mut zip, &so).unwrap();
    zip.finish().unwrap();
    let output = cosim().arg("inspect").arg(&edited).output().unwrap();
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("not imported (1;"), "{text}");
    assert!(text.contains("f32 (Float32)"), "{text}");
}

fn read_entry_bytes(fmu: &Path, name: &str) -> Vec<u8> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut zip.by_name(name).unwrap(), &mut bytes).unwrap();
    bytes
}

fn read_entry(fmu: &Path, name: &str) -> String {
    String::from_utf8(read_entry_bytes(fmu, name)).unwrap()
}

#[test]
fn integer_and_boolean_settings_reach_the_fmu() {
    // A one-component system of the road unit: Integer and Boolean parameters set from the
    // command line change the profile.
    let dir = tempfile::tempdir().unwrap();
    let mut system = System::new("road");
    system.add_component("road", &packaged_fmu("road")).unwrap();
    system.declare(0, "z[1]", "test").unwrap();
    let path = dir.path().join("road.ssp");
    ssp::write_ssp(&system, &path, ParameterStyle::Inline).unwrap();
    let out = dir.path().join("road.csv");
    let short = |extra: &[&str]| {
        let common = ["--stop", "0.01", "--step", "0.01", "--set", "road.x[1]=3.7"];
        run(&path, &[&common[..], extra].concat(), &out)
    };
    let profile = |extra: &[&str]| {
        succeeded(&short(extra));
        std::fs::read_to_string(&out).unwrap()
    };
    let base = profile(&[]);
    assert_ne!(
        base,
        profile(&["--set", "road.seed=11"]),
        "Integer parameter"
    );
    let boolean = profile(&["--set", "road.detrend=true"]);
    assert_ne!(base, boolean, "Boolean parameter");
    let refused = exited(&short(&["--set", "road.detrend=maybe"]), 3);
    assert!(refused.contains("not a Boolean"), "{refused}");
}

#[test]
fn bench_reports_the_cost_per_step() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let output = cosim()
        .args([
            "bench",
            system.to_str().unwrap(),
            "--steps",
            "2000",
            "--repeat",
            "1",
        ])
        .output()
        .unwrap();
    succeeded(&output);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains("µs per step") && text.contains("2 units"),
        "{text}"
    );
}

#[test]
fn run_and_bench_list_every_registered_algorithm() {
    for command in ["run", "bench"] {
        let done = cosim().args([command, "--help"]).output().unwrap();
        let help = String::from_utf8_lossy(&done.stdout);
        assert!(done.status.success(), "{help}");
        for algorithm in orchestrator::master::ALGORITHMS {
            assert!(
                help.contains(&format!("- {}:", algorithm.name)) && help.contains(algorithm.help),
                "cosim {command} --help lacks {}:\n{help}",
                algorithm.name
            );
        }
    }
    // The old boolean beside --algorithm is gone.
    let done = cosim()
        .args(["bench", "x.ssp", "--gauss-seidel"])
        .output()
        .unwrap();
    assert_eq!(done.status.code(), Some(2));
}

#[test]
fn run_and_inspect_take_the_limits_and_the_external_fmu_allowance() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let out = dir.path().join("out.csv");
    let limited = |limits: &[&str]| run(&system, &[&["--step", "0.1"][..], limits].concat(), &out);
    // The .ssp holds faulty.fmu (about 250 KB), over 64 KiB.
    let stderr = exited(&limited(&["--max-entry-size", "64KiB"]), 3);
    assert!(
        stderr.contains("past the per-entry limit of 64KiB (raise with --max-entry-size)"),
        "{stderr}"
    );
    succeeded(&limited(&[
        "--max-entry-size",
        "64MiB",
        "--max-total-size",
        "1GiB",
    ]));

    // A folder system whose component lies outside it.
    let folder = dir.path().join("folder");
    std::fs::create_dir(&folder).unwrap();
    let fmu = packaged_fmu("faulty");
    let ssd = format!(
        r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="t">
 <ssd:System name="t"><ssd:Elements>
  <ssd:Component name="p" source="{}"><ssd:Connectors><ssd:Connector name="y" kind="output"/></ssd:Connectors></ssd:Component>
 </ssd:Elements></ssd:System></ssd:SystemStructureDescription>"#,
        fmu.display()
    );
    std::fs::write(folder.join("SystemStructure.ssd"), ssd).unwrap();
    let short = ["--stop", "0.2", "--step", "0.1"];
    let stderr = exited(&run(&folder, &short, &out), 3);
    assert!(
        stderr.contains("component \"p\"") && stderr.contains("--allow-external-fmus"),
        "{stderr}"
    );
    succeeded(&run(
        &folder,
        &[&short[..], &["--allow-external-fmus"]].concat(),
        &out,
    ));

    let stderr = exited(
        &cosim()
            .arg("inspect")
            .arg(&fmu)
            .args(["--max-xml-size", "1KiB"])
            .output()
            .unwrap(),
        3,
    );
    assert!(stderr.contains("raise with --max-xml-size"), "{stderr}");
}

/// The files in `dir` other than the system, sorted.
fn files_beside(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "oscillator.ssp")
        .collect();
    names.sort();
    names
}

#[test]
fn out_is_checked_first_never_the_input_and_an_old_file_survives_a_refused_run() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let archive = std::fs::read(&system).unwrap();
    let stderr = exited(&run(&system, &["--step", "0.1"], &system), 3);
    assert!(stderr.contains("refusing to overwrite it"), "{stderr}");
    assert_eq!(
        std::fs::read(&system).unwrap(),
        archive,
        "the input is intact"
    );

    // A run refused before it starts (an unknown parameter) leaves an old --out as it was.
    let out = dir.path().join("out.csv");
    std::fs::write(&out, "old results\n").unwrap();
    exited(
        &run(&system, &["--step", "0.1", "--set", "p.no_such=1"], &out),
        3,
    );
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old results\n");
    // Also one refused after the results file was opened (the FMUs load, then a recorded
    // variable does not exist).
    let refused = run(&system, &["--step", "0.1", "--record", "p.no_such"], &out);
    let stderr = exited(&refused, 3);
    assert!(stderr.contains("out.csv left as it was"), "{stderr}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old results\n");
    assert_eq!(
        files_beside(dir.path()),
        ["out.csv"],
        "no temporary file left"
    );
}

#[test]
fn option_ranges_are_checked_up_front() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let out = dir.path().join("out.csv");
    let system = system.to_str().unwrap();
    let out_arg = out.to_str().unwrap();
    for args in [
        vec![
            "run", system, "--step", "0.1", "--every", "0", "--out", out_arg,
        ],
        vec!["bench", system, "--repeat", "0"],
        vec!["bench", system, "--steps", "0"],
    ] {
        let output = cosim().args(&args).output().unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains("0 is not in 1.."), "{args:?}: {stderr}");
    }
    let steps = ["--stop", "1e300", "--step", "1e-300"];
    let stderr = exited(&run(Path::new(system), &steps, &out), 3);
    assert!(stderr.contains("MAX_STEPS"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn a_signal_stops_the_run_between_rows_marks_the_file_and_cleans_up() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let scratch = dir.path().join("tmp");
    std::fs::create_dir(&scratch).unwrap();
    let out = dir.path().join("out.csv");
    for (signal, code) in [("-TERM", 143), ("-INT", 130), ("-HUP", 129)] {
        // 10^7 steps: minutes, so the signal arrives mid-run.
        let child = cosim()
            .args([
                "run",
                system.to_str().unwrap(),
                "--stop",
                "10000",
                "--step",
                "1e-3",
            ])
            .arg("--out")
            .arg(&out)
            .env("TMPDIR", &scratch)
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Wait until rows are being written (the temporary file beside --out grows).
        let started = std::time::Instant::now();
        while files_beside(dir.path())
            .iter()
            .filter(|n| n.ends_with(".partial"))
            .all(|n| std::fs::metadata(dir.path().join(n)).map_or(0, |m| m.len()) < 100_000)
        {
            assert!(started.elapsed().as_secs() < 60, "the run never wrote rows");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        exited(&interrupt(child, signal), code);
        let csv = std::fs::read_to_string(&out).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        let (last, rows) = lines.split_last().unwrap();
        let name = format!("interrupted by SIG{}", &signal[1..]);
        assert!(
            last.starts_with(&format!("# INCOMPLETE: {name} at t = ")),
            "{last}"
        );
        // Every row is whole: four numbers, and the marker's time is the last row's.
        for row in &rows[1..] {
            let fields: Vec<f64> = row.split(',').map(|f| f.parse().unwrap()).collect();
            assert_eq!(fields.len(), 4, "{row}");
        }
        let last_time = rows.last().unwrap().split(',').next().unwrap();
        assert!(
            last.ends_with(&format!("at t = {last_time}")),
            "{last} vs {last_time}"
        );
        assert_eq!(
            files_beside(dir.path()),
            ["out.csv", "tmp"],
            "no temporary file left"
        );
        let left: Vec<_> = std::fs::read_dir(&scratch).unwrap().collect();
        assert!(left.is_empty(), "temporary folders left: {left:?}");
    }
}

#[test]
fn inspect_shows_enumerations_with_their_items() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = crate::textual::textual_fmu(dir.path(), str::to_owned);
    let output = cosim().arg("inspect").arg(&fmu).output().unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(output.status.code(), Some(0), "{stdout}");
    let mode = stdout
        .lines()
        .find(|l| l.trim_start().starts_with("mode "))
        .expect("the mode row");
    assert!(mode.contains("Enumeration"), "{mode}");
    assert!(
        stdout.contains("Enumeration Mode (used by mode, mode_out)")
            && stdout.contains("2 \"Option 2\""),
        "{stdout}"
    );
    assert!(stdout.contains("optional functions absent"), "{stdout}");
}

#[test]
fn inspect_reports_a_guid_the_binary_refuses_with_exit_three() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = crate::textual::textual_fmu(dir.path(), |xml| {
        xml.replace(
            "{7e3f0c2a-textual-test-fmu}",
            "{00000000-0000-0000-0000-000000000000}",
        )
    });
    let output = cosim().arg("inspect").arg(&fmu).output().unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(output.status.code(), Some(3), "{stdout}");
    assert!(
        stdout.contains("fmi2Instantiate") && stdout.contains("wrong GUID"),
        "{stdout}"
    );
}

#[test]
fn a_unit_that_asks_to_stop_ends_the_run_with_exit_zero_and_names_itself() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = crate::textual::textual_fmu(dir.path(), str::to_owned);
    let mut system = System::new("s");
    system.add_component("t", &fmu).unwrap();
    for output in ["y", "text_out"] {
        system.declare(0, output, "test").unwrap();
    }
    system.experiment.stop = Some(1.0);
    let path = dir.path().join("s.ssp");
    ssp::write_ssp(&system, &path, ParameterStyle::Inline).unwrap();
    let out = dir.path().join("out.csv");
    let settings = ["--set", "t.stop_at=0.3", "--set", "t.label=a \"b\""];
    let stderr = exited(
        &run(&path, &[&["--step", "0.1"][..], &settings].concat(), &out),
        0,
    );
    assert!(
        stderr.contains("t asked to stop") && stderr.contains("t = 0.3"),
        "{stderr}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 1 + 4, "{csv}");
    assert!(
        lines[4].starts_with("0.30000000000000004,") || lines[4].starts_with("0.3,"),
        "{csv}"
    );
    assert!(lines[4].ends_with(r#","a ""b""|""#), "{csv}");
    assert!(!csv.contains("INCOMPLETE"));
}

#[test]
fn the_file_size_limit_gives_whole_rows_and_the_marker_not_a_kill() {
    let dir = tempfile::tempdir().unwrap();
    let system = write_system(dir.path());
    let out = dir.path().join("out.csv");
    // `ulimit -f 4096`: 2 MiB, room for the unpacked FMU's library (about 0.7 MB), reached
    // by the CSV after some ten thousand rows; SIGXFSZ at its default disposition would
    // kill cosim with no marker and leave its `.partial` file behind.
    exited(
        &Command::new("bash")
            .arg("-c")
            .arg("ulimit -f 4096 && exec \"$@\"")
            .arg("cosim")
            .arg(env!("CARGO_BIN_EXE_cosim"))
            .args([
                "run",
                system.to_str().unwrap(),
                "--stop",
                "1000",
                "--step",
                "0.001",
            ])
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap(),
        1,
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    let last = csv.lines().last().unwrap();
    assert!(last.starts_with("# INCOMPLETE: "), "{last}");
    for line in csv.lines().skip(1).filter(|l| !l.starts_with('#')) {
        assert_eq!(
            line.split(',').count(),
            csv.lines().next().unwrap().split(',').count()
        );
    }
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".partial"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
}

#[test]
fn a_folder_systems_own_description_is_refused_as_out() {
    let dir = tempfile::tempdir().unwrap();
    let archive = write_system(dir.path());
    let folder = dir.path().join("folder");
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&archive).unwrap()).unwrap();
    zip.extract(&folder).unwrap();
    let ssd = folder.join("SystemStructure.ssd");
    let before = std::fs::read(&ssd).unwrap();
    let output = run(&folder, &["--step", "0.1"], &ssd);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_ne!(output.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("refusing to overwrite"), "{stderr}");
    assert_eq!(std::fs::read(&ssd).unwrap(), before);
}
