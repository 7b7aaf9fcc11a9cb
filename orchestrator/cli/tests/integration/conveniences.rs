//! `cosim run` as a user asked for it (issue 14): a bare `.fmu` with its default
//! experiment, `--record` patterns, "did you mean", no file for a run that wrote no row,
//! `cosim plot`; and a full disk mid-run (issue 16).

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::support::packaged_fmu;

fn cosim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
}

fn run(args: &[&str], out: &Path) -> Output {
    cosim()
        .arg("run")
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn faulty() -> String {
    packaged_fmu("faulty").to_str().unwrap().to_owned()
}

/// A copy of the faulty unit with its modelDescription.xml edited by `edit`.
fn edited_faulty(dir: &Path, edit: impl Fn(&str) -> String) -> PathBuf {
    let source = packaged_fmu("faulty");
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&source).unwrap()).unwrap();
    let path = dir.join("faulty.fmu");
    let mut copy = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).unwrap();
        let name = entry.name().unwrap().into_owned();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            bytes = edit(&String::from_utf8(bytes).unwrap()).into_bytes();
        }
        copy.start_file(name, options).unwrap();
        copy.write_all(&bytes).unwrap();
    }
    copy.finish().unwrap();
    path
}

#[test]
fn a_bare_fmu_runs_its_default_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    // faulty.fmu: DefaultExperiment startTime 0, stopTime 1, stepSize 0.01.
    let output = run(&[&faulty()], &out);
    assert!(output.status.success(), "{}", stderr(&output));
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0], "time,faulty.y,faulty.x",
        "every output, named after the file"
    );
    assert_eq!(lines.len(), 1 + 101);
    assert!(lines[101].starts_with("1.0,"), "{}", lines[101]);
    // Options still override the defaults.
    let output = run(&[&faulty(), "--stop", "0.5", "--step", "0.1"], &out);
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(
        std::fs::read_to_string(&out).unwrap().lines().count(),
        1 + 6
    );
}

#[test]
fn a_bare_fmu_without_a_default_experiment_asks_for_stop_and_step() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = edited_faulty(dir.path(), |xml| {
        let start = xml.find("<DefaultExperiment").unwrap();
        let end = start + xml[start..].find("/>").unwrap() + 2;
        format!("{}{}", &xml[..start], &xml[end..])
    });
    let out = dir.path().join("out.csv");
    let output = run(&[fmu.to_str().unwrap()], &out);
    assert_eq!(output.status.code(), Some(3), "{}", stderr(&output));
    let text = stderr(&output);
    assert!(
        text.contains("no stop time: give --stop")
            && text.contains("modelDescription.xml has no DefaultExperiment stopTime"),
        "{text}"
    );
    let output = run(&[fmu.to_str().unwrap(), "--stop", "0.2"], &out);
    assert!(
        stderr(&output).contains("give --step"),
        "{}",
        stderr(&output)
    );
    assert!(!out.exists());
    let output = run(
        &[fmu.to_str().unwrap(), "--stop", "0.2", "--step", "0.1"],
        &out,
    );
    assert!(output.status.success(), "{}", stderr(&output));
}

#[test]
fn record_takes_patterns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    let road = packaged_fmu("road");
    let output = run(
        &[
            road.to_str().unwrap(),
            "--stop",
            "0.01",
            "--record",
            "road.z[*]",
        ],
        &out,
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let csv = std::fs::read_to_string(&out).unwrap();
    let header = csv.lines().next().unwrap();
    let expected: Vec<String> = (1..=10).map(|i| format!("road.z[{i}]")).collect();
    assert_eq!(header, format!("time,{}", expected.join(",")));
    // `*` matches whole names too; a pattern that matches nothing is an error.
    let output = run(&[&faulty(), "--record", "faulty.*"], &out);
    assert!(output.status.success(), "{}", stderr(&output));
    let csv = std::fs::read_to_string(&out).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("time,faulty.a,faulty.b,"), "{header}");
    assert!(
        header.contains("faulty.fail_at") && header.ends_with("faulty.x"),
        "{header}"
    );
    let output = run(&[&faulty(), "--record", "faulty.nothing*"], &out);
    assert_eq!(output.status.code(), Some(3));
    assert!(
        stderr(&output).contains("--record \"faulty.nothing*\": no variable of the system matches"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn a_misspelt_name_gets_a_suggestion() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    for (args, expected) in [
        (
            vec!["--record", "faulty.fail_ta"],
            "did you mean \"fail_at\"?",
        ),
        (vec!["--set", "faulty.x00=1"], "did you mean \"x0\"?"),
        (vec!["--set", "faulyt.x0=1"], "did you mean \"faulty\"?"),
    ] {
        let mut all = vec![faulty()];
        all.extend(args.iter().map(|a| a.to_string()));
        let all: Vec<&str> = all.iter().map(String::as_str).collect();
        let output = run(&all, &out);
        assert_eq!(output.status.code(), Some(3), "{args:?}");
        assert!(
            stderr(&output).contains(expected),
            "{args:?}: {}",
            stderr(&output)
        );
    }
    // No suggestion when nothing is close.
    let output = run(&[&faulty(), "--record", "faulty.temperature"], &out);
    assert!(
        !stderr(&output).contains("did you mean"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn a_run_that_fails_before_its_first_row_writes_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    // x0 = NaN: the output x is not finite at t = 0, before the first row.
    let output = run(&[&faulty(), "--set", "faulty.x0=nan"], &out);
    let text = stderr(&output);
    assert_eq!(output.status.code(), Some(1), "{text}");
    assert!(text.contains("no row was written"), "{text}");
    assert!(!text.contains("partial results"), "{text}");
    assert!(!out.exists());
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn a_full_disk_leaves_whole_rows_the_marker_and_exit_one() {
    // The file size limit (RLIMIT_FSIZE, `ulimit -f`, in KiB, SIGXFSZ ignored so the write
    // fails with EFBIG) stands in for a full disk, which a test cannot make without root: the
    // write fails the same way, part of a chunk written. 10^6 rows need ~40 MB.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    // The limit holds for every file the process writes: room for the unpacked FMU too.
    let mut archive =
        zip::ZipArchive::new(std::fs::File::open(packaged_fmu("faulty")).unwrap()).unwrap();
    let largest = (0..archive.len())
        .map(|i| archive.by_index(i).unwrap().size())
        .max()
        .unwrap() as usize;
    let limit_kib = largest / 1024 + 300;
    let script = format!(
        "trap '' XFSZ; ulimit -f {limit_kib}; exec \"$0\" run \"$1\" --stop 100 --step 1e-4 \
         --out \"$2\""
    );
    let output = Command::new("bash")
        .args(["-c", &script, env!("CARGO_BIN_EXE_cosim"), &faulty()])
        .arg(&out)
        .output()
        .unwrap();
    let text = stderr(&output);
    assert_eq!(output.status.code(), Some(1), "{text}");
    assert!(
        text.contains("writing the results failed") && text.contains("marked incomplete"),
        "{text}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(csv.len() <= limit_kib * 1024);
    assert!(csv.ends_with('\n'));
    let lines: Vec<&str> = csv.lines().collect();
    let (last, rows) = lines.split_last().unwrap();
    assert!(last.starts_with("# INCOMPLETE: writing failed: "), "{last}");
    assert!(rows.len() > 1000, "{} rows", rows.len());
    assert_eq!(rows[0], "time,faulty.y,faulty.x");
    for row in &rows[1..] {
        let fields: Vec<f64> = row.split(',').map(|f| f.parse().unwrap()).collect();
        assert_eq!(fields.len(), 3, "{row}");
    }
    let last_time = rows.last().unwrap().split(',').next().unwrap();
    assert!(last.ends_with(&format!("at t = {last_time}")), "{last}");
    assert!(
        text.contains(&format!("the {} whole rows", rows.len() - 1)),
        "{text}"
    );
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["out.csv"], "no temporary file left");
}

#[test]
fn plot_writes_an_svg_of_the_chosen_columns_against_time() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("results.csv");
    let output = run(&[&faulty(), "--stop", "0.5"], &csv);
    assert!(output.status.success(), "{}", stderr(&output));
    let plot = |args: &[&str]| cosim().arg("plot").arg(&csv).args(args).output().unwrap();
    let output = plot(&["faulty.*"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let svg = std::fs::read_to_string(dir.path().join("results.svg")).unwrap();
    assert!(
        svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""),
        "{svg}"
    );
    assert!(svg.contains(">time (s)</text>"), "time on x");
    for name in ["faulty.y", "faulty.x"] {
        assert!(
            svg.contains(&format!("<title>{name}</title>")),
            "{name}: {svg}"
        );
    }
    // One panel per variable, to a file of one's choice.
    let panels = dir.path().join("panels.svg");
    let output = plot(&[
        "faulty.y",
        "faulty.x",
        "--panels",
        "--out",
        panels.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let svg = std::fs::read_to_string(&panels).unwrap();
    assert_eq!(svg.matches("class=\"plot-area\"").count(), 2);
    // A misspelt column, a PNG.
    let output = plot(&["faulty.yy"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("did you mean \"faulty.y\"?"),
        "{}",
        stderr(&output)
    );
    // A PNG of the same picture: 2 pixels a px of the SVG's 900 × 400.
    let x_png = dir.path().join("x.png");
    let output = plot(&["faulty.y", "--out", x_png.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let png = std::fs::read(&x_png).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let be = |at: usize| u32::from_be_bytes(png[at..at + 4].try_into().unwrap());
    assert_eq!((&png[12..16], be(16), be(20)), (&b"IHDR"[..], 1800, 800));
    let x_jpg = dir.path().join("x.jpg");
    let output = plot(&["faulty.y", "--out", x_jpg.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("only SVG or PNG"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn plot_reads_only_a_regular_csv_of_bounded_size() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("results.csv");
    let output = run(&[&faulty(), "--stop", "0.5"], &csv);
    assert!(output.status.success(), "{}", stderr(&output));
    let out = dir.path().join("p.svg");
    let plot = |file: &Path, extra: &[&str]| {
        cosim()
            .arg("plot")
            .arg(file)
            .arg("faulty.y")
            .arg("--out")
            .arg(&out)
            .args(extra)
            .output()
            .unwrap()
    };
    // A device is refused before it is read (it would never end).
    let output = plot(Path::new("/dev/zero"), &[]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("not a regular file"),
        "{}",
        stderr(&output)
    );
    // A file beyond the limit names the option that raises it.
    let output = plot(&csv, &["--max-csv-size", "16"]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("--max-csv-size"),
        "{}",
        stderr(&output)
    );
    assert!(!out.exists(), "nothing written");
    // Within it, the plot is written.
    let output = plot(&csv, &[]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(out.exists());
}
