//! A study in three steps (`--plan`, `--run-case`, `--collect`, issue 17) gives exactly the
//! local run's results; a case is recorded once; a dependent case waits for its dependency.

use std::path::Path;
use std::process::{Command, Output};

use super::support::{ONE_CASE, study_in, succeeded, target_dir};

/// The reduced study of these tests: one speed, one realization, every coupling and the
/// side studies, so every kind of case and the peak-load dependency occur.
const STUDY: [&str; 6] = ["--speeds", "60", "--realizations", "1", "--approach", "10"];

fn study(args: &[&str], dirs: &[&Path]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("study")
        .args(args)
        .args(dirs)
        .output()
        .unwrap()
}

/// The case ids of a plan, in the manifest's order, with the cases they depend on.
fn cases(dir: &Path) -> Vec<(String, Option<String>)> {
    let manifest = bridge_study::record::read_manifest(dir).unwrap();
    manifest
        .cases()
        .map(|c| (c.id.clone(), c.depends_on.as_ref().map(|d| d.case.clone())))
        .collect()
}

fn assert_same_files(a: &Path, b: &Path, names: &[&str]) {
    for name in names {
        let (x, y) = (a.join(name), b.join(name));
        let (x, y) = (std::fs::read(&x).unwrap(), std::fs::read(&y).unwrap());
        assert!(
            x == y,
            "{name} differs between the local and the collected study"
        );
    }
}

#[test]
fn plan_run_each_case_and_collect_equals_the_local_run_bit_for_bit() {
    let local = tempfile::tempdir().unwrap();
    study_in(local.path(), &STUDY);
    let planned = tempfile::tempdir().unwrap();
    let fmu_dir = target_dir().join("fmu");
    let mut plan_args = STUDY.to_vec();
    plan_args.extend(["--fmu-dir", fmu_dir.to_str().unwrap(), "--plan"]);
    let stdout = succeeded(&study(&plan_args, &[planned.path()]));
    assert!(stdout.contains("planned 11 cases (1 of them"), "{stdout}");
    let dir = planned.path();
    // The FMUs once; SSDs of the first round only (the peak-load case's needs its peaks).
    let cases = cases(dir);
    // Three couplings, the crawl, two side studies, the D1 check, two tire-damping reruns and
    // the crawl with the truck itself (two-way and one-way).
    assert_eq!(cases.len(), 11, "{cases:?}");
    let (peak, one_way) = cases
        .iter()
        .find_map(|(id, dep)| dep.as_ref().map(|d| (id.clone(), d.clone())))
        .unwrap();
    assert_eq!(
        (peak.as_str(), one_way.as_str()),
        ("peak-load_60mph_seed1", "one-way_60mph_seed1")
    );
    assert!(!dir.join(format!("ssp/{peak}.ssd")).exists());
    assert!(dir.join("ssp/resources/bridge_plate.fmu").is_file());
    // A dependent case refuses to run before its dependency, naming it.
    let early = study(&["--run-case"], &[dir, Path::new(&peak)]);
    assert_eq!(early.status.code(), Some(3));
    let message = String::from_utf8_lossy(&early.stderr);
    assert!(
        message.contains("needs the record of case one-way_60mph_seed1"),
        "{message}"
    );
    // Collecting before every case has run names what is missing.
    let partial = study(&["--collect"], &[dir]);
    assert!(!partial.status.success());
    assert!(String::from_utf8_lossy(&partial.stderr).contains("11 of the plan's cases"));
    // Run every case in the reverse order of the manifest, dependents when they can.
    let mut waiting: Vec<_> = cases.iter().rev().collect();
    while !waiting.is_empty() {
        waiting.retain(|(id, dep)| {
            let ready = dep
                .as_ref()
                .is_none_or(|d| bridge_study::record::record_path(dir, d).is_file());
            if ready {
                let out = succeeded(&study(&["--run-case"], &[dir, Path::new(id)]));
                assert!(out.contains("recorded in"), "{out}");
            }
            !ready
        });
    }
    assert!(
        dir.join(format!("ssp/{peak}.ssd")).is_file(),
        "written when it ran"
    );
    // Run again: recorded already, not run again, the record unchanged.
    let record = bridge_study::record::record_path(dir, &one_way);
    let before = std::fs::read(&record).unwrap();
    let again = succeeded(&study(&["--run-case"], &[dir, Path::new(&one_way)]));
    assert!(again.contains("recorded already"), "{again}");
    assert_eq!(std::fs::read(&record).unwrap(), before);
    succeeded(&study(&["--collect"], &[dir]));
    assert_same_files(
        local.path(),
        dir,
        &[
            "cases.csv",
            "summary.csv",
            "side_studies.csv",
            "tire_damping.csv",
            "histories/two-way_60mph_seed1.csv",
        ],
    );
    // The local run's folder is a plan too: its manifest lists the same cases.
    assert_eq!(self::cases(local.path()), cases);
}

#[test]
fn an_unknown_case_and_a_folder_without_a_plan_are_refused() {
    let empty = tempfile::tempdir().unwrap();
    let done = study(&["--collect"], &[empty.path()]);
    assert_eq!(done.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&done.stderr).contains("manifest.json"));
    let planned = tempfile::tempdir().unwrap();
    let fmu_dir = target_dir().join("fmu");
    let plan = [
        "--no-side-studies",
        "--fmu-dir",
        fmu_dir.to_str().unwrap(),
        "--plan",
    ];
    succeeded(&study(&[&ONE_CASE[..], &plan].concat(), &[planned.path()]));
    let done = study(
        &["--run-case"],
        &[planned.path(), Path::new("two-way_61mph_seed1")],
    );
    assert_eq!(done.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&done.stderr).contains("has no case \"two-way_61mph_seed1\""));
}
