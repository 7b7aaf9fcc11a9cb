//! `cargo fmu`: build and package every FMI unit of the workspace.
//!
//! A unit is a workspace package with `[package.metadata.fmu] model-identifier = "…"`, a
//! `cdylib` library and a `<package>-model-description` binary that prints its
//! `modelDescription.xml` (generated from the same variable table as the library, so the two
//! cannot disagree). This tool
//! 1. builds the workspace's libraries and binaries in release mode, one `cargo build
//!    --workspace` and not one `-p` per unit: a `-p` build resolves the dependencies'
//!    features for the units alone, so the workspace's own builds (`cargo cosim`) would
//!    compile those dependencies again. `--no-build` skips this step and packages the
//!    cdylibs of the last release build: `tests/run.sh` builds every target once (the tests'
//!    dev-dependencies add features, so a build without them would compile again) and then
//!    only copies its cdylibs into the archives; then, for each unit, it
//! 2. writes the description to `<unit folder>/modelDescription.xml` (committed, so a change
//!    of interface shows in review; `cargo fmu --check`, CI's drift check, packages too but
//!    fails instead of rewriting a stale copy),
//! 3. writes the unit's reference page `docs/units/<id>.md` from that description (also
//!    drift-checked),
//! 4. zips `modelDescription.xml` and `binaries/linux64/<id>.so` into
//!    `target/fmu/<id>.fmu`, with fixed timestamps so the archive is reproducible.
//!
//! A unit that also exports FMI 3.0 has a `<package>-fmi3-model-description` binary; its
//! description is committed as `<unit folder>/fmi3/modelDescription.xml` (drift-checked the
//! same way) and packaged with the *same* shared library (which carries both the `fmi2*` and
//! the `fmi3*` functions) under FMI 3.0's platform folder, `binaries/x86_64-linux/<id>.so`,
//! as `target/fmu/fmi3/<id>.fmu`.

mod docs;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail, ensure};
use serde::Deserialize;

/// The part of `cargo metadata` this tool reads.
#[derive(Deserialize)]
struct Metadata {
    packages: Vec<Package>,
    target_directory: PathBuf,
    workspace_root: PathBuf,
}

#[derive(Deserialize)]
struct Package {
    name: String,
    manifest_path: PathBuf,
    #[serde(default)]
    metadata: Option<serde_json::Value>,
    #[serde(default)]
    targets: Vec<Target>,
}

#[derive(Deserialize)]
struct Target {
    name: String,
}

/// One unit to package.
struct Unit {
    package: String,
    model_identifier: String,
    folder: PathBuf,
    /// The unit has a `<package>-fmi3-model-description` binary (it exports FMI 3.0 too).
    fmi3: bool,
}

/// The FMI versions a unit is packaged as: binary suffix, committed XML folder, `.fmu`
/// folder under `target/fmu`, platform folder in the archive.
struct Version {
    binary_suffix: &'static str,
    xml_folder: &'static str,
    fmu_folder: &'static str,
    platform: &'static str,
}

const FMI2: Version = Version {
    binary_suffix: "model-description",
    xml_folder: "",
    fmu_folder: "",
    platform: "linux64",
};
const FMI3: Version = Version {
    binary_suffix: "fmi3-model-description",
    xml_folder: "fmi3",
    fmu_folder: "fmi3",
    platform: "x86_64-linux",
};

fn main() {
    if let Err(error) = run() {
        eprintln!("cargo fmu: error: {error:#}");
        std::process::exit(1);
    }
}

fn run() -> Result<()> {
    let mut check_only = false;
    let mut build = true;
    for arg in std::env::args().skip(1) {
        match arg.as_str() {
            "--check" => check_only = true,
            "--no-build" => build = false,
            "-h" | "--help" => {
                println!(
                    "cargo fmu [--check] [--no-build]\n\nBuild the workspace in release mode and write \
                     target/fmu/<modelIdentifier>.fmu (and target/fmu/fmi3/<modelIdentifier>.fmu for units that export FMI 3.0), each unit's modelDescription.xml and its \
                     page docs/units/<modelIdentifier>.md.\n  --check  also fail if a committed \
                     modelDescription.xml or unit page differs from the generated one (never \
                     rewrites it)\n  --no-build  package what the last release build made (after `cargo build \
                     --workspace --release --all-targets`); a missing file is an error"
                );
                return Ok(());
            }
            other => bail!("unknown argument {other:?} (try --help)"),
        }
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let metadata = workspace_metadata(&cargo)?;
    let units = units(&metadata)?;
    ensure!(!units.is_empty(), "no package has [package.metadata.fmu]");
    ensure!(
        cfg!(all(target_os = "linux", target_arch = "x86_64")),
        "binaries/linux64 (FMI 2.0) and binaries/x86_64-linux (FMI 3.0) need an x86_64 Linux host"
    );

    if build {
        // The whole workspace, so the dependencies' features are the workspace build's (see the
        // module docs); `--lib --bins`: the units' cdylibs and description binaries, and no tests.
        let status = Command::new(&cargo)
            .args([
                "build",
                "--release",
                "--quiet",
                "--workspace",
                "--lib",
                "--bins",
            ])
            .status()
            .context("running cargo build")?;
        ensure!(status.success(), "cargo build --workspace --release failed");
    }
    let release = metadata.target_directory.join("release");
    let out_dir = metadata.target_directory.join("fmu");
    std::fs::create_dir_all(&out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let docs_dir = metadata.workspace_root.join("docs/units");
    std::fs::create_dir_all(&docs_dir)
        .with_context(|| format!("creating {}", docs_dir.display()))?;
    let mut drifted = Vec::new();
    for unit in &units {
        let xml = model_description(&release, unit, &FMI2)?;
        let page = docs::unit_page(&xml)
            .with_context(|| format!("writing the reference page of {}", unit.package))?;
        let page_path = docs_dir.join(format!("{}.md", unit.model_identifier));
        sync(&page_path, &page, check_only, &mut drifted)?;
        let versions: &[&Version] = if unit.fmi3 { &[&FMI2, &FMI3] } else { &[&FMI2] };
        for version in versions {
            let xml = if version.xml_folder.is_empty() {
                xml.clone()
            } else {
                model_description(&release, unit, version)?
            };
            let xml_dir = unit.folder.join(version.xml_folder);
            std::fs::create_dir_all(&xml_dir)
                .with_context(|| format!("creating {}", xml_dir.display()))?;
            sync(
                &xml_dir.join("modelDescription.xml"),
                &xml,
                check_only,
                &mut drifted,
            )?;
            let library = release.join(format!("lib{}.so", unit.package.replace('-', "_")));
            let fmu_dir = out_dir.join(version.fmu_folder);
            std::fs::create_dir_all(&fmu_dir)
                .with_context(|| format!("creating {}", fmu_dir.display()))?;
            let fmu = fmu_dir.join(format!("{}.fmu", unit.model_identifier));
            package(
                &fmu,
                &xml,
                &library,
                &unit.model_identifier,
                version.platform,
            )?;
            println!("packaged {}", fmu.display());
        }
    }
    ensure!(
        drifted.is_empty(),
        "generated files differ from the committed ones (run `cargo fmu` and commit): {}",
        drifted.join(", ")
    );
    Ok(())
}

/// Write `text` to `path` unless it is already there; with `check_only`, record the path
/// as drifted instead of writing it.
fn sync(path: &Path, text: &str, check_only: bool, drifted: &mut Vec<String>) -> Result<()> {
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    if committed == text {
        return Ok(());
    }
    if check_only {
        drifted.push(path.display().to_string());
        Ok(())
    } else {
        std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
    }
}

fn workspace_metadata(cargo: &str) -> Result<Metadata> {
    let output = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .context("running cargo metadata")?;
    ensure!(
        output.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).context("reading cargo metadata")
}

fn units(metadata: &Metadata) -> Result<Vec<Unit>> {
    let mut units = Vec::new();
    for package in &metadata.packages {
        let Some(fmu) = package.metadata.as_ref().and_then(|m| m.get("fmu")) else {
            continue;
        };
        let id = fmu
            .get("model-identifier")
            .and_then(|v| v.as_str())
            .with_context(|| {
                format!(
                    "{}: [package.metadata.fmu] needs model-identifier",
                    package.name
                )
            })?;
        let folder = package
            .manifest_path
            .parent()
            .with_context(|| format!("{}: manifest has no folder", package.name))?;
        let fmi3_binary = format!("{}-{}", package.name, FMI3.binary_suffix);
        units.push(Unit {
            package: package.name.clone(),
            model_identifier: id.to_owned(),
            folder: folder.to_owned(),
            fmi3: package.targets.iter().any(|t| t.name == fmi3_binary),
        });
    }
    units.sort_by(|a, b| a.model_identifier.cmp(&b.model_identifier));
    Ok(units)
}

fn model_description(release: &Path, unit: &Unit, version: &Version) -> Result<String> {
    let binary = release.join(format!("{}-{}", unit.package, version.binary_suffix));
    let output = Command::new(&binary)
        .output()
        .with_context(|| format!("running {}", binary.display()))?;
    ensure!(
        output.status.success(),
        "{} failed: {}",
        binary.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout)
        .with_context(|| format!("{} printed non-UTF-8", binary.display()))
}

fn package(
    fmu: &Path,
    xml: &str,
    library: &Path,
    model_identifier: &str,
    platform: &str,
) -> Result<()> {
    let so = std::fs::read(library).with_context(|| format!("reading {}", library.display()))?;
    let file = std::fs::File::create(fmu).with_context(|| format!("creating {}", fmu.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    zip.start_file("modelDescription.xml", options.unix_permissions(0o644))?;
    zip.write_all(xml.as_bytes())?;
    zip.add_directory("binaries/", options)?;
    zip.add_directory(format!("binaries/{platform}/"), options)?;
    zip.start_file(
        format!("binaries/{platform}/{model_identifier}.so"),
        options.unix_permissions(0o755),
    )?;
    zip.write_all(&so)?;
    zip.finish()
        .with_context(|| format!("finishing {}", fmu.display()))?;
    Ok(())
}
