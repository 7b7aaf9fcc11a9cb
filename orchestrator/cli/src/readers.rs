//! Which importers read an FMU, for `cosim inspect`: from its FMI version, the platforms
//! its archive holds binaries for and its String connectors, by the rules docs/interop.md
//! records as tested (tests/python/test_xtool_libcosim.py, test_conformance.py).
//!
//! The rules are data ([`READERS`]), one entry a tool, so that a tool or version tested
//! later is one more entry.

use std::path::Path;

use anyhow::{Context, Result};

/// What decides whether a tool reads an FMU.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Facts {
    /// FMI 3.0 (else FMI 2.0).
    pub fmi3: bool,
    /// The `binaries/<platform>/` folders of the archive.
    pub platforms: Vec<String>,
    /// Declares a String variable.
    pub strings: bool,
}

/// One importer and the FMUs it was tested to run.
pub(crate) struct Reader {
    /// Tool and the version tested.
    pub name: &'static str,
    /// Runs FMI 2.0 co-simulation FMUs.
    pub fmi2: bool,
    /// Runs FMI 3.0 co-simulation FMUs.
    pub fmi3: bool,
    /// Why not FMI 3.0 (when it does not).
    pub no_fmi3: &'static str,
    /// A restriction on a part of the tool that still holds for an FMU it runs.
    pub note: fn(&Facts) -> Option<&'static str>,
}

fn no_note(_: &Facts) -> Option<&'static str> {
    None
}

fn fmpy_note(facts: &Facts) -> Option<&'static str> {
    if facts.fmi3 {
        Some("simulate_fmu only: simulate_ssp runs FMI 1.0/2.0 components")
    } else if facts.strings {
        Some("simulate_fmu; simulate_ssp passes no String connector")
    } else {
        Some("simulate_fmu and simulate_ssp")
    }
}

/// The importers tested with this project's FMUs.
pub(crate) const READERS: &[Reader] = &[
    Reader {
        name: "cosim",
        fmi2: true,
        fmi3: true,
        no_fmi3: "",
        note: no_note,
    },
    Reader {
        name: "fmpy 0.3.32",
        fmi2: true,
        fmi3: true,
        no_fmi3: "",
        note: fmpy_note,
    },
    Reader {
        name: "libcosim 0.11 (libcosimpy 0.0.6)",
        fmi2: true,
        fmi3: false,
        no_fmi3: "libcosim 0.11 has no FMI 3.0 (it crashes on one): give it the FMI 2.0 build",
        note: no_note,
    },
];

/// The platform folder a Linux x86-64 binary has in the FMU's version.
fn linux_platform(fmi3: bool) -> &'static str {
    if fmi3 { "x86_64-linux" } else { "linux64" }
}

/// The `binaries/<platform>/` folders of the FMU archive at `path`, sorted.
pub(crate) fn platforms(path: &Path) -> Result<Vec<String>> {
    let file = std::fs::File::open(path).with_context(|| format!("opening {}", path.display()))?;
    let archive = zip::ZipArchive::new(file)
        .with_context(|| format!("reading the archive {}", path.display()))?;
    let mut platforms: Vec<String> = archive
        .file_names()
        .filter_map(|name| {
            let name = name.ok()?;
            let mut parts = name.strip_prefix("binaries/")?.split('/');
            let platform = parts.next()?;
            // A file inside the folder, not the folder entry itself.
            parts
                .next()
                .is_some_and(|f| !f.is_empty())
                .then(|| platform.to_owned())
        })
        .collect();
    platforms.sort();
    platforms.dedup();
    Ok(platforms)
}

/// One line per importer: whether it reads the FMU described by `facts`, and why not.
pub(crate) fn lines(facts: &Facts) -> Vec<String> {
    let platform = linux_platform(facts.fmi3);
    READERS
        .iter()
        .map(|reader| {
            let runs_version = if facts.fmi3 { reader.fmi3 } else { reader.fmi2 };
            let verdict = if !runs_version {
                format!("no: {}", reader.no_fmi3)
            } else if !facts.platforms.iter().any(|p| p == platform) {
                format!("no binary for {platform} (binaries/ holds: {})", {
                    let held = facts.platforms.join(", ");
                    if held.is_empty() { "none".into() } else { held }
                })
            } else {
                match (reader.note)(facts) {
                    Some(note) => format!("yes, on {platform}: {note}"),
                    None => format!("yes, on {platform}"),
                }
            };
            format!("{:<34} {verdict}", reader.name)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn facts(fmi3: bool, platforms: &[&str], strings: bool) -> Facts {
        Facts {
            fmi3,
            platforms: platforms.iter().map(|p| (*p).to_owned()).collect(),
            strings,
        }
    }

    #[test]
    fn libcosim_reads_fmi2_only_and_fmpy_runs_ssps_of_fmi2_only() {
        let two = lines(&facts(false, &["linux64"], false));
        assert!(two.iter().all(|l| l.contains("yes, on linux64")), "{two:?}");
        assert!(two[1].contains("simulate_ssp"), "{two:?}");
        let three = lines(&facts(true, &["x86_64-linux"], false));
        assert!(three[0].contains("yes") && three[1].contains("simulate_fmu only"));
        assert!(
            three[2].contains("no: libcosim 0.11 has no FMI 3.0")
                && three[2].contains("FMI 2.0 build")
        );
        let strings = lines(&facts(false, &["linux64"], true));
        assert!(strings[1].contains("no String"), "{strings:?}");
    }

    #[test]
    fn a_missing_binary_is_named_with_what_the_archive_holds() {
        let other = lines(&facts(false, &["win64"], false));
        assert!(
            other
                .iter()
                .all(|l| l.contains("no binary for linux64 (binaries/ holds: win64)")),
            "{other:?}"
        );
        let none = lines(&facts(true, &[], false));
        assert!(none[0].contains("holds: none"), "{none:?}");
    }
}
