//! The user's units and the plausibility checks end to end (issue 29): speeds with a unit,
//! negative values, road classes by letter, the output unit system, a unit slip refused with
//! the unit meant, `--force`, and results that cannot be right failing the study.

use std::process::{Command, Output};

use super::support::{exited, run_study, study_output, succeeded};

/// `cosim study ARGS --out OUT`, whatever its outcome.
fn study(args: &[&str], out: &std::path::Path) -> Output {
    study_output(out, args)
}

/// One short case: one speed, one realization, one coupling, no side studies.
const SHORT: [&str; 5] = [
    "--realizations",
    "1",
    "--no-side-studies",
    "--couplings",
    "one-way",
];

#[test]
fn a_unit_slip_is_refused_with_the_unit_meant_and_force_runs_into_the_results_check() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let stderr = exited(&study(&["--set", "bridge.thickness=580"], &out), 2);
    assert!(
        stderr.contains("bridge.thickness = 580 m gives a fundamental frequency of 0.06361 Hz")
            && stderr.contains("did you mean mm?")
            && stderr.contains("--force"),
        "{stderr}"
    );
    assert!(!out.exists(), "a refused study writes nothing");
    let beam = [
        "--set",
        "bridge.kind=beam",
        "--set",
        "bridge.span=\"30m\"",
        "--set",
        "bridge.mass=14e3",
        "--set",
        "bridge.ei=8.75e7",
        "--vehicle",
        "class9",
    ];
    let stderr = exited(&study(&beam, &out), 2);
    assert!(
        stderr.contains("bridge.ei = 8.75e7 N·m²") && stderr.contains("did you mean kN·m²?"),
        "{stderr}"
    );
    // Forced, the slab of 580 m runs, and its impact of about −85 % fails the study: exit 1,
    // no report.
    let mut args = vec!["--set", "bridge.thickness=580", "--force", "--speeds", "60"];
    args.extend(SHORT);
    let stderr = exited(&study(&args, &out), 1);
    assert!(
        stderr.contains("results cannot be right") && stderr.contains("the mean impact is -8"),
        "{stderr}"
    );
    assert!(!out.join("report.html").exists());
}

#[test]
fn speeds_take_units_run_once_and_print_unrounded() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut args = vec!["--speeds", "60km/h,40mph,40", "--iso-class", "a"];
    args.extend(SHORT);
    let done = study(&args, &out);
    let stdout = String::from_utf8_lossy(&done.stdout);
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(done.status.success(), "{stderr}");
    assert!(
        stderr.contains("speed 40 mph is listed more than once: it runs once"),
        "{stderr}"
    );
    // The tables show speeds in the unit system's unit (SI: km/h), unrounded.
    assert!(
        stdout.contains("  64.37 ") && stdout.contains("     60 "),
        "40 mph is 64.37 km/h, 60 km/h stays 60:\n{stdout}"
    );
    assert!(stdout.contains("ISO 8608 class A"), "{stdout}");
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(
        summary.lines().count(),
        3,
        "two speeds, each once:\n{summary}"
    );
    assert!(summary.contains("one-way,37.28227"), "{summary}");
}

#[test]
fn us_units_reach_the_tables_and_the_csv_headers() {
    let mut args = vec!["--units", "us", "--speeds", "60"];
    args.extend(SHORT);
    let (out, stdout) = run_study(&args);
    assert!(
        stdout.contains("w_max in") && stdout.contains("static in"),
        "{stdout}"
    );
    assert!(!stdout.contains("w_max mm"), "{stdout}");
    // Speeds in mph, the prose in inches too.
    assert!(
        stdout.contains("    mph ") && stdout.contains("in at the worst position"),
        "{stdout}"
    );
    let read = |name: &str| std::fs::read_to_string(out.path().join(name)).unwrap();
    let summary = read("summary.csv");
    assert!(
        summary.starts_with(
            "coupling,speed_mph,realizations,static_in,max_deflection_mean_in,impact_mean"
        ),
        "{summary}"
    );
    // The static deflection of the default deck, 6.679 mm, in inches.
    let static_in: f64 = summary
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(3)
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (static_in - 0.006_678_9 / 0.0254).abs() < 1e-5,
        "{static_in}"
    );
    let cases = read("cases.csv");
    assert!(
        cases
            .lines()
            .next()
            .unwrap()
            .contains("peak_tire_steer_kip"),
        "{cases}"
    );
    let effects = read("effects.csv");
    assert!(
        effects.contains(",kip·ft\n") && effects.contains(",in\n"),
        "{effects}"
    );
    let report = read("report.html");
    assert!(
        report.contains("static (in)") && report.contains("(kip)"),
        "tables in inches and kips"
    );
}

#[test]
fn negative_values_parse_and_are_refused_by_their_own_rule() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let stderr = exited(&study(&["--speeds", "-40,60"], &out), 2);
    assert!(
        stderr.contains("speeds = -40 mph: a negative speed"),
        "{stderr}"
    );
    let stderr = exited(&study(&["--approach", "-5m"], &out), 2);
    assert!(stderr.contains("road.approach = -5"), "{stderr}");
    let done = study(&["--speeds", "60 knots"], &out);
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(stderr.contains("is not a speed"), "{stderr}");
    let done = study(&["--iso-class", "I"], &out);
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(stderr.contains("not an ISO 8608 road class"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn an_out_folder_of_someone_elses_is_refused_and_a_failed_run_leaves_no_folder() {
    let dir = tempfile::tempdir().unwrap();
    let theirs = dir.path().join("theirs");
    std::fs::create_dir_all(theirs.join("ssp")).unwrap();
    std::fs::write(theirs.join("ssp/mine.ssd"), "keep").unwrap();
    std::fs::write(theirs.join("notes.txt"), "keep").unwrap();
    let mut args = vec!["--speeds", "60"];
    args.extend(SHORT);
    let stderr = exited(&study(&args, &theirs), 2);
    assert!(
        stderr.contains("the folder holds \"notes.txt\", which no study wrote"),
        "{stderr}"
    );
    assert!(
        theirs.join("ssp/mine.ssd").is_file(),
        "nothing of theirs removed"
    );
    // An earlier study's output (its report beside the user's notes) is taken, the notes kept.
    let (out, _) = run_study(&args);
    std::fs::write(out.path().join("notes.txt"), "keep").unwrap();
    let again = study(&args, out.path());
    succeeded(&again);
    assert!(out.path().join("notes.txt").is_file());
    // A run that fails (no units where it looks) in a new folder leaves no folder.
    let new = dir.path().join("new");
    let failed = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args([
            "study",
            "--no-progress",
            "--fmu-dir",
            "/nonexistent/fmus",
            "--out",
        ])
        .arg(&new)
        .output()
        .unwrap();
    assert_eq!(failed.status.code(), Some(3));
    assert!(!new.exists(), "a failed run left {}", new.display());
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    use std::process::Stdio;
    let fmu = super::support::packaged_fmu("truck_hs20");
    // The reader is gone before cosim writes its first line (it opens the FMU first), as
    // `head` is after its lines: cosim must neither panic nor report an error.
    let mut child = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("inspect")
        .arg(&fmu)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let done = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(done.status.code(), Some(0), "{stderr}");
}

#[test]
fn the_help_names_both_fmi_versions_and_the_study() {
    let help = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("--help")
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    assert!(
        help.contains("FMI 2.0 and FMI 3.0 Co-Simulation master") && help.contains("cosim study"),
        "{help}"
    );
    assert!(!help.contains("FMI 2.0 master"), "{help}");
}
