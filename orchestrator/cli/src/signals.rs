//! SIGINT, SIGTERM and SIGHUP during `cosim run` and `cosim study`: stop between two rows,
//! never inside one.
//!
//! In `cosim study` the runner asks [`Signals::caught`] (through its `Progress`) before each
//! case and each row; the running cases end, no new one starts, the files the study wrote
//! are removed (an interrupted study leaves no report that could pass for a finished one),
//! the temporary folders go as the FMUs are dropped, and the exit code is 128 + N as below.
//!
//! The handlers (signal-hook: an async-signal-safe store into an atomic, no thread, all
//! three signals; `ctrlc` covers SIGINT alone unless a feature is on, and runs a thread)
//! only note the signal. `bridge_study::recorder::Stoppable` wraps the results recorder and
//! refuses the next row once one arrived, which ends the master's loop through its ordinary error path: the
//! rows written so far are whole, the caller adds the `# INCOMPLETE: interrupted by …`
//! marker with the time of the last row, renames the file into place, and returns normally,
//! so the temporary folders of the run (extracted `.ssp` and `.fmu` archives) are removed.
//! The exit code is the shell's for a death by that signal, 128 + its number (130, 143,
//! 129). A unit that never returns from one step is not interrupted (a second signal
//! does not kill either: use SIGKILL).
//!
//! SIGXFSZ (a write beyond the file size limit, `ulimit -f`) kills at its default
//! disposition before the writer can react; with a handler installed
//! ([`note_file_size_limit`], first thing in `main`, so extracting an archive is covered
//! too) the write fails with
//! `EFBIG` instead, and the results writer's ordinary failure path runs: the file is cut
//! back to its last whole row, the `# INCOMPLETE: writing failed …` marker goes over the
//! reserve it already holds, and the temporary files are removed as for any failed run.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use anyhow::{Context, Result};
use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM, SIGXFSZ};

/// The signals that stop a run.
const STOPPING: [i32; 3] = [SIGINT, SIGTERM, SIGHUP];

/// The stop signals, once installed.
pub(crate) struct Signals {
    caught: Arc<AtomicUsize>,
}

impl Signals {
    /// Install the handlers; from now on these signals are only noted.
    pub(crate) fn install() -> Result<Self> {
        let caught = Arc::new(AtomicUsize::new(0));
        for signal in STOPPING {
            signal_hook::flag::register_usize(signal, Arc::clone(&caught), signal as usize)
                .with_context(|| format!("installing a handler for {}", name(signal)))?;
        }
        Ok(Self { caught })
    }

    /// The last stop signal that arrived, if any.
    pub(crate) fn caught(&self) -> Option<i32> {
        match self.caught.load(Ordering::Relaxed) {
            0 => None,
            signal => Some(signal as i32),
        }
    }
}

/// Note SIGXFSZ only, so that a write beyond the file size limit fails with `EFBIG` and
/// takes the writer's failure path (see the module text); the extraction of an archive
/// included, hence before anything else.
pub(crate) fn note_file_size_limit() -> Result<()> {
    signal_hook::flag::register(SIGXFSZ, Arc::new(AtomicBool::new(false)))
        .context("installing a handler for SIGXFSZ")?;
    Ok(())
}

/// The name of a stop signal.
pub(crate) fn name(signal: i32) -> &'static str {
    match signal {
        SIGINT => "SIGINT",
        SIGTERM => "SIGTERM",
        SIGHUP => "SIGHUP",
        _ => "a signal",
    }
}

/// The exit code of a run stopped by `signal`: 128 + its number, as a shell reports a
/// process killed by it.
pub(crate) fn exit_code(signal: i32) -> u8 {
    (128 + signal) as u8
}
