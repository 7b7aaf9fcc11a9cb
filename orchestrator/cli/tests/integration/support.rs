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
