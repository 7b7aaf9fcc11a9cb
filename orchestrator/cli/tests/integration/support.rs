//! Shared helpers: where the packaged units are, the `cosim` command, its outcome checks and
//! the short studies most end-to-end checks run.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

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

/// The workspace `target/` folder.
pub(crate) fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target"),
    }
}

/// `target/fmu/<id>.fmu`, or a failure that says how to build it.
pub(crate) fn packaged_fmu(id: &str) -> PathBuf {
    let path = target_dir().join("fmu").join(format!("{id}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: run `cargo fmu` (it packages every unit, including the test-only \
         ones) before `cargo test -p cosim`",
        path.display()
    );
    path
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
