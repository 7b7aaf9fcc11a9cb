//! Shared helpers: where the packaged units are, the `cosim` command, its outcome checks and
//! the short studies most end-to-end checks run.

use std::path::Path;
use std::process::{Command, Output};

pub(crate) use crate::packaged::{packaged_fmu, target_dir};

/// The `cosim` binary under test.
pub(crate) fn cosim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
}

/// `done`'s stdout, after checking that it succeeded (naming stdout and stderr otherwise).
pub(crate) fn succeeded(done: &Output) -> String {
    let stdout = String::from_utf8_lossy(&done.stdout).into_owned();
    assert!(
        done.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&done.stderr)
    );
    stdout
}

/// `done`'s stderr, after checking that it exited with `code` (naming stderr otherwise).
pub(crate) fn exited(done: &Output, code: i32) -> String {
    let stderr = String::from_utf8_lossy(&done.stderr).into_owned();
    assert_eq!(done.status.code(), Some(code), "{stderr}");
    stderr
}

/// One realization of the two-way coupling at 60 mph: the one case a check of the study's
/// files needs (the crawl is added unless the side studies are left out).
pub(crate) const ONE_CASE: [&str; 6] = [
    "--speeds",
    "60",
    "--realizations",
    "1",
    "--couplings",
    "two-way",
];

/// `cosim study ARGS --out OUT` into a new temporary folder, checked to exit with `code`;
/// returns stderr. With exit 2 (refused up front) nothing may be written, not even the output
/// folder.
pub(crate) fn refused_study(code: i32, args: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let done = cosim()
        .arg("study")
        .args(args)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = exited(&done, code);
    if code == 2 {
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }
    stderr
}

/// Send `signal` (`-TERM`, `-INT` …) to `child` and wait for it to end.
pub(crate) fn interrupt(child: std::process::Child, signal: &str) -> Output {
    let killed = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success(), "kill {signal}");
    child.wait_with_output().unwrap()
}

/// `cosim study ARGS --out OUT` on the packaged units (which must exist), without a progress
/// bar, whatever its outcome.
pub(crate) fn study_output(out: &Path, args: &[&str]) -> std::process::Output {
    for unit in [
        "road",
        "truck_hs20",
        "vehicle",
        "bridge_plate",
        "bridge_fe",
        "bridge_beam",
        "moving_loads",
    ] {
        packaged_fmu(unit);
    }
    cosim()
        .arg("study")
        .args(args)
        .args(["--no-progress", "--fmu-dir"])
        .arg(target_dir().join("fmu"))
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// Run `cosim study ARGS` into `out` on the packaged units (which must exist) without a
/// progress bar; fails naming the arguments and stderr unless it succeeds. Returns stdout.
pub(crate) fn study_in(out: &Path, args: &[&str]) -> String {
    succeeded(&study_output(out, args))
}

/// [`study_in`] a new temporary folder, returned with stdout.
pub(crate) fn run_study(args: &[&str]) -> (tempfile::TempDir, String) {
    let out = tempfile::tempdir().unwrap();
    let stdout = study_in(out.path(), args);
    (out, stdout)
}

/// [`run_study`] of `args` with `realizations` per speed and both couplings (two-way,
/// one-way) compared, without the side studies and the SSP export.
pub(crate) fn run_compared(realizations: &str, args: &[&str]) -> (tempfile::TempDir, String) {
    let short = [
        "--realizations",
        realizations,
        "--couplings",
        "two-way,one-way",
        "--no-side-studies",
        "--no-ssp",
    ];
    run_study(&[args, &short].concat())
}
