//! The traffic study end to end on the packaged units: `cosim study --traffic` on a small
//! beam, its files, and the same result through `--plan`, `--run-case` and `--collect`.

use super::support::run_study;

const SMALL: [&str; 12] = [
    "--traffic",
    "--bridge",
    "beam",
    "--set",
    "traffic.days=10",
    "--set",
    "traffic.trucks_per_day=500",
    "--set",
    "traffic.dynamic_sample=2",
    "--set",
    "sections=[\"7.5m\"]",
    "--no-side-studies",
];

fn rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn a_small_traffic_study_writes_its_tables_and_collects_the_same_from_a_plan() {
    let (out, stdout) = run_study(&SMALL);
    assert!(stdout.contains("events co-simulated"), "{stdout}");
    let read = |name: &str| std::fs::read_to_string(out.path().join(name)).unwrap();
    let vehicles = rows(&read("vehicles.csv"));
    assert!(vehicles.len() > 9000, "{} vehicles", vehicles.len());
    let events = rows(&read("events.csv"));
    let head = &events[0];
    let col = |name: &str| head.iter().position(|h| h == name).unwrap();
    // Every vehicle is in exactly one event, in order.
    let (first, last) = (col("first_vehicle"), col("last_vehicle"));
    let mut next = 1;
    for e in &events[1..] {
        assert_eq!(e[first].parse::<usize>().unwrap(), next);
        next = e[last].parse::<usize>().unwrap() + 1;
    }
    assert_eq!(next, vehicles.len(), "vehicles.csv has a header line");
    // 10 daily maxima and 2 sampled events ran; their dynamic/static ratios of the midspan
    // moment lie within 0.8 to 1.6 (a beam of 25 m on a very good road).
    let ratio = col("ratio_M_mon_Nm");
    let ran: Vec<f64> = events[1..]
        .iter()
        .filter(|e| !e[ratio].is_empty())
        .map(|e| e[ratio].parse().unwrap())
        .collect();
    assert_eq!(ran.len(), 12, "{ran:?}");
    assert!(ran.iter().all(|r| (0.8..1.6).contains(r)), "{ran:?}");
    let characteristic = read("characteristic.csv");
    let c = rows(&characteristic);
    // Two return periods for each of six effects (w, M, V at the monitor and one section).
    assert_eq!(c.len(), 1 + 12, "{characteristic}");
    for r in &c[1..] {
        let (s, lo, hi): (f64, f64, f64) = (
            r[6].parse().unwrap(),
            r[7].parse().unwrap(),
            r[8].parse().unwrap(),
        );
        assert!(lo <= s && s <= hi && s > 0.0, "{r:?}");
    }
    assert!(read("report.html").contains("<svg"));
    for png in ["return_levels.png", "dynamic_ratios.png"] {
        let bytes = std::fs::read(out.path().join(png)).unwrap();
        assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "{png}");
    }
    // The same study as a plan: every case run by --run-case, then --collect.
    let plan = tempfile::tempdir().unwrap();
    let dir = plan.path().join("plan");
    let cosim = env!("CARGO_BIN_EXE_cosim");
    let fmu = super::support::target_dir().join("fmu");
    let status = std::process::Command::new(cosim)
        .arg("study")
        .args(SMALL)
        .arg("--fmu-dir")
        .arg(&fmu)
        .arg("--plan")
        .arg(&dir)
        .status()
        .unwrap();
    assert!(status.success());
    let ids = std::fs::read_to_string(dir.join("independent.txt")).unwrap();
    let ids: Vec<&str> = ids.lines().collect();
    assert_eq!(ids.len(), 12);
    let status = std::process::Command::new(cosim)
        .args(["study", "--run-case"])
        .arg(&dir)
        .args(&ids)
        .status()
        .unwrap();
    assert!(status.success());
    let status = std::process::Command::new(cosim)
        .args(["study", "--collect"])
        .arg(&dir)
        .status()
        .unwrap();
    assert!(status.success());
    let collected = std::fs::read_to_string(dir.join("characteristic.csv")).unwrap();
    assert_eq!(
        collected, characteristic,
        "the plan's characteristic values are the run's"
    );
}
