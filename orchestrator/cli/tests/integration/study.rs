//! `cosim study` end to end on a reduced case set, and its refusals.

use super::support::{
    ONE_CASE, cosim, exited, interrupt, packaged_fmu, refused_study, run_study, study_in,
    succeeded, target_dir,
};

#[test]
fn a_reduced_study_writes_the_whole_report() {
    let (out, stdout) = run_study(&["--speeds", "60", "--realizations", "2", "--approach", "20"]);
    for needle in ["two-way coupling", "one-way coupling", "peak-load coupling"] {
        assert!(stdout.contains(needle), "{needle} missing:\n{stdout}");
    }
    // 2 realizations × 3 couplings, plus the crawl, 2 side studies, 1 D1 sensitivity case and
    // the tire-damping runs (two-way and one-way at the one, non-resonant, speed) and the
    // crawl with the truck itself (two-way and one-way), an SSD each, sharing one copy of
    // each unit (issue 14: no FMU embedded per case).
    let files = |dir: &str, extension: &str| {
        std::fs::read_dir(out.path().join(dir))
            .unwrap()
            .filter(|e| {
                e.as_ref()
                    .unwrap()
                    .path()
                    .extension()
                    .is_some_and(|x| x == extension)
            })
            .count()
    };
    assert_eq!(files("ssp", "ssd"), 6 + 1 + 2 + 1 + 2 + 2);
    assert_eq!(files("ssp", "ssp"), 0, "archives only with --ssp-archives");
    assert_eq!(
        files("ssp/resources", "fmu"),
        4,
        "road, truck, loads, deck once each"
    );
    let damped = std::fs::read_to_string(out.path().join("tire_damping.csv")).unwrap();
    assert_eq!(damped.lines().count(), 1 + 2, "{damped}");
    let summary = std::fs::read_to_string(out.path().join("summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 1 + 3, "{summary}");
    assert_summary(&summary);
    let html = std::fs::read_to_string(out.path().join("report.html")).unwrap();
    assert_eq!(html.matches("<svg").count(), 5);
    // The dissertation's crawl must land within 0.5 % of the true static deflection: a
    // quasi-static crossing at 5 mph with 2 % damping excites the 3.6 Hz deck very little.
    let crawl_line = stdout
        .lines()
        .find(|l| l.contains("crawl (the dissertation's static)"))
        .expect("crawl line");
    let offset: f64 = crawl_line
        .rsplit_once(", ")
        .and_then(|(_, rest)| rest.split_whitespace().next())
        .and_then(|v| v.trim_start_matches('+').parse().ok())
        .expect("crawl offset");
    assert!(offset.abs() < 0.5, "{crawl_line}");
}

/// This case's own answer (2026-12-15; re-pinned 2026-12-22 for the converged default
/// coupling, Gauss–Seidel at 0.25 ms, docs/coupling.md): per coupling the mean maximum centre
/// deflection (m) and the mean, smallest and largest impact over the two realizations. The tolerance
/// (1e-9 relative) passes a reordered sum and fails any change of model, wiring or coupling.
const PINNED: [(&str, [f64; 4]); 3] = [
    (
        "two-way",
        [
            0.007570417208181802,
            0.1334813330881428,
            0.10343443645451278,
            0.16352822972177283,
        ],
    ),
    (
        "one-way",
        [
            0.008579153553713467,
            0.2845144645821335,
            0.2834370847406191,
            0.2855918444236478,
        ],
    ),
    (
        "peak-load",
        [
            0.008907965909450932,
            0.33374592132593806,
            0.30929837729149656,
            0.35819346536037955,
        ],
    ),
];
/// The true static centre deflection of the default deck and truck (m).
const PINNED_STATIC: f64 = 0.0066789077042463335;

fn assert_summary(summary: &str) {
    let mut lines = summary.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let columns = [
        at("max_deflection_mean_m"),
        at("impact_mean"),
        at("impact_min"),
        at("impact_max"),
    ];
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), PINNED.len(), "{summary}");
    let close = |actual: &str, expected: f64, what: &str| {
        let actual: f64 = actual.parse().unwrap();
        assert!(
            (actual - expected).abs() <= 1e-9 * expected.abs(),
            "{what}: {actual}, pinned {expected}"
        );
    };
    for (row, (coupling, pinned)) in rows.iter().zip(PINNED) {
        assert_eq!(row[at("coupling")], coupling, "{summary}");
        close(row[at("static_m")], PINNED_STATIC, "static deflection");
        assert_eq!(columns.len(), pinned.len());
        for (&column, expected) in columns.iter().zip(pinned) {
            close(
                row[column],
                expected,
                &format!("{coupling} {}", header[column]),
            );
        }
    }
}

/// `cosim study ARGS` exits with `code` and names the problem on stderr; with exit 2 (an
/// option checked up front) nothing is written, not even the output folder.
fn assert_refused_with(code: i32, args: &[&str], needle: &str) {
    let stderr = refused_study(code, args);
    assert!(stderr.contains(needle), "{args:?}: {stderr}");
}

fn assert_refused(args: &[&str], needle: &str) {
    assert_refused_with(2, args, needle);
}

#[test]
fn bad_options_and_missing_units_are_named() {
    assert_refused(&["--speeds=-5"], "speeds = -5 mph: a negative speed");
    assert_refused_with(
        3,
        &["--fmu-dir", "/nonexistent/fmus"],
        "road.fmu is missing: run `cargo fmu`",
    );
    assert_refused(
        &["--set", "bridge.dx=-1"],
        "bridge.dx = -1: must be finite and > 0",
    );
    assert_refused(
        &["--couplings", "sideways"],
        "--couplings: unknown coupling \"sideways\"",
    );
    assert_refused(&["--set", "bridge.ei=1e9"], "unknown field `ei`");
    assert_refused(&["--set", "novalue"], "KEY=VALUE");
}

/// The keys found wrong when the study was tried (issue 14): each refused before the run
/// by its key, exit 2, nothing written.
#[test]
fn every_option_is_checked_before_the_run() {
    assert_refused(
        &["--set", "lateral_offset=10"],
        "lateral_offset = 10 m: puts wheel 1 at y = 10.86 m, off the 13.00 m wide deck",
    );
    assert_refused(
        &["--set", "lateral_offset=\"-21ft\""],
        "lateral_offset = -6.4008 m",
    );
    assert_refused(&["--set", "road.iso_class=\"I\""], "unknown variant `I`");
    assert_refused(
        &["--set", "road.roughness=0"],
        "road.roughness = 0: must be in (0, 0.1]",
    );
    assert_refused(&["--set", "step=1e-7"], "step = 0.0000001");
    assert_refused(&["--speeds", "0.01"], "speeds = 0.01");
    assert_refused(&["--realizations", "100000"], "road.realizations = 100000");
    assert_refused(&["--jobs", "0"], "--jobs");
    assert_refused(
        &["--set", "bridge.modes_m=1000"],
        "bridge.modes_m = 1000: must be 1 to 100",
    );
    assert_refused(
        &["--set", "bridge.modes_n=0"],
        "bridge.modes_n = 0: must be 1 to 20",
    );
    assert_refused(
        &["--set", "bridge.kind=fe", "--set", "bridge.nx=24"],
        "bridge.nx = 24: must be a multiple of 10 for the T-beam",
    );
    assert_refused(
        &["--set", "bridge.kind=fe", "--set", "bridge.nx=4000"],
        "bridge.nx = 4000",
    );
    assert_refused(
        &["--set", "bridge.span=\"112.5 furlongs\""],
        "is not a length",
    );
    assert_refused(
        &["--vehicle", "tricycle"],
        "vehicle.preset = \"tricycle\": not a preset",
    );
    assert_refused(
        &["--set", "algorithm=\"newton\""],
        "not a coupling algorithm",
    );
    // Affordable options, far too many steps: refused by the cost estimate unless forced.
    assert_refused(
        &["--set", "step=1e-5", "--realizations", "1000"],
        "over the 1 h limit",
    );
}

#[test]
fn the_help_states_the_precedence_and_set_takes_lengths_with_units() {
    let help = cosim().args(["study", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    assert!(help.contains("a bare number is metres"), "{help}");
    assert!(
        help.contains("embedded defaults < study file < --set"),
        "{help}"
    );
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.toml");
    std::fs::write(&file, "[bridge]\nkind = \"plate\"\nspan = \"100ft\"\n").unwrap();
    let loaded = bridge_study::file::load(Some(&file), &["bridge.width=\"40ft\"".into()]).unwrap();
    let deck = loaded.config.bridge.plate().unwrap();
    assert_eq!((deck.a, deck.b), (100.0 * 0.3048, 40.0 * 0.3048));
}

/// The report says what was run (`--iso-class`, `--no-ssp`, `--no-side-studies`, version,
/// date, command line) and leads with the two-way result; a re-run into the same folder
/// leaves nothing of the earlier one.
#[test]
fn the_report_is_true_to_the_run_and_a_rerun_leaves_no_stale_files() {
    let out = tempfile::tempdir().unwrap();
    let study = |args: &[&str]| {
        let common = ["--realizations", "1", "--approach", "10m"];
        study_in(out.path(), &[&common[..], args].concat())
    };
    study(&["--speeds", "40,90"]);
    // The user's own file in an earlier study's output (a folder of theirs alone is refused).
    std::fs::write(out.path().join("notes.txt"), "mine").unwrap();
    let histories = |dir: &std::path::Path| {
        let mut names: Vec<String> = std::fs::read_dir(dir.join("histories"))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    };
    assert_eq!(histories(out.path()).len(), 2);
    assert!(out.path().join("side_studies.svg").is_file());
    let stdout = study(&[
        "--speeds",
        "60",
        "--set",
        "road.iso_class=C",
        "--no-ssp",
        "--no-side-studies",
        "--couplings",
        "one-way,two-way",
    ]);
    assert_eq!(histories(out.path()), ["two-way_60mph_seed1.csv"]);
    assert!(!out.path().join("ssp").exists(), "stale ssp/ kept");
    assert!(
        !out.path().join("side_studies.svg").exists(),
        "stale side-study plot kept"
    );
    assert_eq!(
        std::fs::read_to_string(out.path().join("notes.txt")).unwrap(),
        "mine"
    );
    let html = std::fs::read_to_string(out.path().join("report.html")).unwrap();
    assert!(
        html.contains("ISO 8608 class C (Gd(n0) = 2.560e-4 m³, A = 1.011e-4 m³/cycle)"),
        "{html}"
    );
    assert!(!html.contains("5.000e-6"), "the default A is not what ran");
    assert!(html.contains("No SSP files were written"));
    assert!(!html.contains("<code>ssp/</code>"));
    // Impact, histories, tire forces, along the span: no empty side-study plot.
    assert_eq!(html.matches("<svg").count(), 4, "no empty side-study plot");
    assert!(!html.contains("position of the first axle"));
    assert!(html.contains(&format!("bridge-cosim {}", env!("CARGO_PKG_VERSION"))));
    assert!(
        html.contains("--set road.iso_class=C --no-ssp --no-side-studies"),
        "command line"
    );
    assert!(html.contains(" UTC"), "date");
    // The headline leads with two-way against both codes, then one-way.
    let headline = &html[html.find("<div id=\"headline\">").unwrap()..];
    let two = headline.find("Two-way coupling").unwrap();
    let one = headline.find("One-way coupling").unwrap();
    assert!(two < one, "{headline}");
    for needle in ["AASHTO", "21.1 %", "LRFD", "33.0 %", "p90"] {
        assert!(headline[..one].contains(needle), "{needle}: {headline}");
    }
    assert!(stdout.contains("Two-way coupling"), "{stdout}");
}

/// One-way at 40 mph is flagged resonant (a truck mode in step with the deck's 3.6 Hz and
/// ≥ 7.5 deck cycles while the truck is on it); 90 mph and two-way are not.
#[test]
fn resonant_one_way_cases_are_flagged() {
    let (_out, stdout) = run_study(&[
        "--speeds",
        "40,90",
        "--realizations",
        "2",
        "--no-side-studies",
        "--couplings",
        "two-way,one-way",
        "--no-ssp",
    ]);
    let flagged: Vec<&str> = stdout.lines().filter(|l| l.ends_with("resonant")).collect();
    assert_eq!(flagged.len(), 1, "{stdout}");
    // 40 mph in the table's km/h.
    assert!(flagged[0].trim_start().starts_with("64.37 "), "{stdout}");
    assert!(stdout.contains("Flagged resonant"), "{stdout}");
}

/// The deck response of a co-simulated one-way case equals the plate model driven directly
/// with the loads the truck emitted: the whole chain (SSP wiring, Jacobi hold, FMI glue) adds
/// nothing. One-way, so the truck's forces do not depend on the deck.
#[test]
fn one_way_deck_response_is_the_plate_model_under_the_recorded_loads() {
    use bridge_plate_model::{MovingLoadSolver, Plate, PlateParams, PointLoad};
    const WHEELS: usize = 6;
    use orchestrator::master::{self, MemoryRecorder, Options, Record};
    use orchestrator::ssp::{self, Value};

    for unit in ["road", "truck_hs20", "bridge_plate", "moving_loads"] {
        packaged_fmu(unit);
    }
    let out = tempfile::tempdir().unwrap();
    let done = cosim()
        .args([
            "study",
            "--speeds",
            "70",
            "--realizations",
            "1",
            "--couplings",
            "one-way",
        ])
        .args([
            "--approach",
            "10",
            "--no-side-studies",
            "--set",
            "bridge.zeta=0.03",
        ])
        .arg("--out")
        .arg(out.path())
        .arg("--fmu-dir")
        .arg(target_dir().join("fmu"))
        .output()
        .unwrap();
    succeeded(&done);
    let system = ssp::read(&out.path().join("ssp/one-way_70mph_seed1.ssd")).unwrap();
    let bridge = &system.components[system.component("bridge").unwrap()];
    let real = |name: &str| match bridge.parameters.iter().find(|p| p.0 == name).map(|p| &p.1) {
        Some(Value::Real(v)) => *v,
        other => panic!("bridge.{name}: {other:?}"),
    };
    let integer = |name: &str| match bridge.parameters.iter().find(|p| p.0 == name).map(|p| &p.1) {
        Some(Value::Integer(v)) => *v as usize,
        other => panic!("bridge.{name}: {other:?}"),
    };
    let params = PlateParams {
        a: real("a"),
        b: real("b"),
        h: real("h"),
        rho: real("rho"),
        dx: real("Dx"),
        dy: real("Dy"),
        h_torsion: real("H"),
        d1: Some(real("D1")),
        nu_xy: real("nu_xy"),
        zeta: real("zeta"),
        modes_m: integer("modes_m"),
        modes_n: integer("modes_n"),
        x_mon: real("x_mon"),
        y_mon: real("y_mon"),
        allow_negative_twist: false,
    };
    let mut columns = vec!["bridge.w_mon".to_owned()];
    for v in ["x", "y", "F_tire"] {
        columns.extend((1..=WHEELS).map(|i| format!("truck.{v}[{i}]")));
    }
    let (stop, step) = (
        system.experiment.stop.unwrap(),
        system.experiment.step.unwrap(),
    );
    let options = Options {
        stop,
        step,
        record: Record::Variables(columns),
        ..Options::default()
    };
    let mut rows = MemoryRecorder::default();
    master::run(&system, &options, &mut rows, &mut |_, _| {}).unwrap();

    let mut solver = MovingLoadSolver::new(Plate::new(params).unwrap(), step).unwrap();
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for k in 0..rows.rows.len() - 1 {
        let row = &rows.rows[k];
        let loads: Vec<PointLoad> = (0..WHEELS)
            .map(|i| PointLoad {
                x: row[1 + i],
                y: row[1 + WHEELS + i],
                force: row[1 + 2 * WHEELS + i],
            })
            .collect();
        solver.step_constant(step, &loads).unwrap();
        let cosimulated = rows.rows[k + 1][0];
        worst = worst.max((solver.monitor_deflection() - cosimulated).abs());
        peak = peak.max(cosimulated.abs());
    }
    assert!(peak > 1e-3, "the truck crossed the deck: peak {peak} m");
    // The same arithmetic on the same held loads: agreement to rounding.
    assert!(
        worst <= 1e-12 * peak,
        "largest difference {worst} m of a {peak} m peak"
    );
}

/// `--bridge both` on a reduced case set: the plate run as before, the same cases on the FE
/// T-beam deck (bridge_fe, model 2) with their own report in `fe/`, and the plate and FE
/// impacts side by side beside the dissertation's tables 23 and 24.
#[test]
fn a_reduced_study_on_both_bridges_sets_plate_and_fe_side_by_side() {
    let (out, stdout) = run_study(&[
        "--bridge",
        "both",
        "--speeds",
        "60",
        "--realizations",
        "1",
        "--approach",
        "20",
        "--no-side-studies",
    ]);
    // 3 couplings and the crawl on each bridge.
    let ssds: Vec<String> = std::fs::read_dir(out.path().join("ssp"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".ssd"))
        .collect();
    assert_eq!(ssds.len(), 8, "{ssds:?}");
    assert!(
        ssds.contains(&"fe_two-way_60mph_seed1.ssd".to_owned()),
        "{ssds:?}"
    );
    let system =
        orchestrator::ssp::read(&out.path().join("ssp/fe_two-way_60mph_seed1.ssd")).unwrap();
    let bridge = &system.components[system.component("bridge").unwrap()];
    assert!(bridge.fmu.ends_with("bridge_fe.fmu"), "{:?}", bridge.fmu);
    assert!(out.path().join("fe/report.html").is_file());
    let html = std::fs::read_to_string(out.path().join("report.html")).unwrap();
    assert!(html.contains("Plate and finite elements side by side (table 25)"));
    let fe_html = std::fs::read_to_string(out.path().join("fe/report.html")).unwrap();
    assert!(
        fe_html.contains("T-beam model"),
        "the FE report names its deck"
    );
    assert!(stdout.contains("finite-element deck:"), "{stdout}");
}

#[test]
fn a_t_beam_mesh_off_the_members_is_refused_naming_the_option() {
    let out = tempfile::tempdir().unwrap();
    let stderr = exited(
        &cosim()
            .args([
                "study",
                "--bridge",
                "fe",
                "--set",
                "bridge.kind=fe",
                "--set",
                "bridge.nx=24",
            ])
            .arg("--out")
            .arg(out.path())
            .output()
            .unwrap(),
        2,
    );
    assert!(
        stderr.contains("bridge.nx = 24: must be a multiple of 10"),
        "{stderr}"
    );
}

#[test]
fn ssp_archives_are_written_beside_the_ssds_only_when_asked_and_hold_the_same_case() {
    let archives = ["--approach", "10", "--no-side-studies", "--ssp-archives"];
    let (out, _) = run_study(&[&ONE_CASE[..], &archives].concat());
    let ssp = out.path().join("ssp");
    for case in ["two-way_60mph_seed1", "crawl_5mph"] {
        let shared = orchestrator::ssp::read(&ssp.join(format!("{case}.ssd"))).unwrap();
        let archive = orchestrator::ssp::read(&ssp.join(format!("{case}.ssp"))).unwrap();
        assert_eq!(shared.components.len(), archive.components.len());
        for (a, b) in shared.components.iter().zip(&archive.components) {
            assert_eq!((&a.name, &a.parameters), (&b.name, &b.parameters), "{case}");
            // The SSD names the shared copy, the archive its own.
            assert!(a.fmu.starts_with(ssp.join("resources")), "{:?}", a.fmu);
            assert!(!b.fmu.starts_with(&ssp), "{:?}", b.fmu);
        }
        assert_eq!(shared.connections.len(), archive.connections.len());
    }
}

#[test]
fn an_interrupted_study_stops_its_cases_and_leaves_no_report() {
    for unit in ["road", "truck_hs20", "bridge_plate", "moving_loads"] {
        packaged_fmu(unit);
    }
    for (signal, code) in [("-INT", 130), ("-TERM", 143)] {
        let dir = tempfile::tempdir().unwrap();
        let scratch = dir.path().join("tmp");
        std::fs::create_dir(&scratch).unwrap();
        let out = dir.path().join("study");
        // 11 speeds × 3 couplings × 4 realizations: far longer than the wait for the first
        // case's .ssp file.
        let child = cosim()
            .args([
                "study",
                "--realizations",
                "4",
                "--no-progress",
                "--jobs",
                "2",
            ])
            .arg("--fmu-dir")
            .arg(target_dir().join("fmu"))
            .arg("--out")
            .arg(&out)
            .env("TMPDIR", &scratch)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let started = std::time::Instant::now();
        let ssp = out.join("ssp");
        while std::fs::read_dir(&ssp).map_or(0, |d| d.count()) < 2 {
            assert!(
                started.elapsed().as_secs() < 120,
                "the study never started its cases"
            );
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let output = interrupt(child, signal);
        let stderr = exited(&output, code);
        let name = format!("SIG{}", &signal[1..]);
        assert!(
            stderr.contains(&format!("interrupted by {name}")) && stderr.contains("no report"),
            "{stderr}"
        );
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(!stdout.contains("report:"), "{stdout}");
        assert!(
            !out.exists(),
            "nothing of the interrupted study is left in its folder"
        );
        let left: Vec<_> = std::fs::read_dir(&scratch).unwrap().collect();
        assert!(left.is_empty(), "temporary folders left: {left:?}");
    }
}
