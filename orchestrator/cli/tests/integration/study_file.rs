//! `cosim study --config`: the worked example of the README on a reduced case set, the study
//! file's refusals by file, line and key, and the precedence of the command line over it.
//! (The round trip `--write-config` → `--config` against the golden numbers is in `golden.rs`.)

use std::path::{Path, PathBuf};

use super::support::{refused_study, run_study, study_in};

/// The README's worked example, `examples/study_beam_half_car.toml`.
fn worked_example() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/study_beam_half_car.toml")
}

/// `cosim study --config FILE ARGS` refused with exit 2, naming `needle` on stderr, with
/// nothing written.
fn assert_file_refused(text: &str, args: &[&str], needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("my.toml");
    std::fs::write(&file, text).unwrap();
    let stderr = refused_study(2, &[&["--config", file.to_str().unwrap()], args].concat());
    assert!(
        stderr.contains(needle),
        "{text}:\n{stderr}\nwanted: {needle}"
    );
}

#[test]
fn the_worked_example_runs_a_beam_and_a_two_axle_vehicle() {
    let example = worked_example();
    let (out, stdout) = run_study(&[
        "--config",
        example.to_str().unwrap(),
        "--speeds",
        "40",
        "--realizations",
        "1",
        "--no-side-studies",
    ]);
    assert!(
        stdout.contains("simply supported Euler–Bernoulli beam (bridge_beam)"),
        "{stdout}"
    );
    assert!(stdout.contains("span 30.00 m"), "{stdout}");
    assert!(stdout.contains("ISO 8608 class B"), "{stdout}");
    // The cases wire the vehicle unit's four wheels to the beam.
    let system =
        orchestrator::ssp::read(&out.path().join("ssp/beam_two-way_40mph_seed1.ssd")).unwrap();
    let fmus: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(fmus, ["road", "truck", "bridge"]);
    let links = system.connections.len();
    assert_eq!(
        links,
        4 * 6,
        "4 wheels × (x→road, z→truck, x, y, F → bridge, w → truck)"
    );
    // One column per axle, by number.
    let cases = std::fs::read_to_string(out.path().join("cases.csv")).unwrap();
    let header = cases.lines().next().unwrap();
    assert!(
        header.contains("peak_tire_axle1_N,peak_tire_axle2_N,peak_susp_axle1_N,peak_susp_axle2_N,")
            && header.ends_with("lift_off_axle1_longest_m,lift_off_axle2_longest_m"),
        "{header}"
    );
    assert_eq!(
        cases.lines().count(),
        1 + 2,
        "two-way and one-way at 40 mph"
    );
    // The static reference: the half car's 175.6 kN on the 30 m beam, about PL³/48EI less
    // the spread of its two axles (2.82 mm for the whole weight at mid-span).
    let summary = std::fs::read_to_string(out.path().join("summary.csv")).unwrap();
    let row: Vec<&str> = summary.lines().nth(1).unwrap().split(',').collect();
    let static_mm = row[3].parse::<f64>().unwrap() * 1e3;
    assert!((2.6..2.82).contains(&static_mm), "static {static_mm} mm");
}

#[test]
fn an_unknown_key_and_a_bad_value_are_named_by_file_and_line() {
    assert_file_refused(
        "speeds = [40]\n[bridge]\nkind = \"beam\"\nspam = 1\n",
        &[],
        "my.toml:4: unknown key bridge.spam (expected one of",
    );
    assert_file_refused(
        "[road]\nrealizations = 2\nroughness = -1e-6\n",
        &[],
        "my.toml:3: road.roughness = -1e-6: must be in (0, 0.1]",
    );
    assert_file_refused("[bridge]\nspan = \"112.5 furlongs\"\n", &[], "my.toml:2:");
    assert_file_refused(
        "[vehicle]\nkind = \"vehicle\"\npreset = \"half_car\"\nk_susp = [2e5, -1]\n",
        &[],
        "my.toml:4: vehicle.k_susp = [2e5, -1]: must be finite and > 0 (axle 2",
    );
    assert_file_refused(
        "[vehicle]\nkind = \"vehicle\"\npreset = \"bicycle\"\n",
        &[],
        "my.toml:3: vehicle.preset = \"bicycle\": not a preset",
    );
    // A file value overridden on the command line is checked in the command line's words.
    assert_file_refused(
        "step = 0.001\n",
        &["--set", "step=1"],
        "step = 1: must be in",
    );
}

#[test]
fn the_command_line_overrides_the_study_file() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("my.toml");
    // A value out of range in the file is no error when the command line replaces it.
    std::fs::write(
        &file,
        "speeds = [40, 50]\ncouplings = [\"two-way\"]\n[bridge]\nzeta = 7\n[road]\n\
         realizations = 1\napproach = \"10m\"\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let stdout = study_in(
        &out,
        &[
            "--config",
            file.to_str().unwrap(),
            "--speeds",
            "60",
            "--set",
            "bridge.zeta=0.03",
            "--no-side-studies",
        ],
    );
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let rows: Vec<&str> = summary.lines().skip(1).collect();
    assert_eq!(rows.len(), 1, "the command line's one speed:\n{summary}");
    assert!(
        rows[0].starts_with("two-way,60,1,"),
        "the file's coupling and realizations: {}",
        rows[0]
    );
    assert!(!stdout.contains("one-way coupling"), "{stdout}");
}
