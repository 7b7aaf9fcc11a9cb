//! Wheel lift-off end to end: counted in `cases.csv`, `summary.csv` and the headline when a
//! rough road at speed throws the wheels off it, and never on a smooth road.

use super::support::run_compared;

/// `cases.csv` as (header, rows).
fn cases(out: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_path(out.join("cases.csv")).unwrap();
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// The lift-off fractions of every axle of every case with a vehicle.
fn fractions(out: &std::path::Path) -> Vec<f64> {
    let (header, rows) = cases(out);
    let columns: Vec<usize> = (0..header.len())
        .filter(|&j| header[j].starts_with("lift_off_") && header[j].ends_with("_fraction"))
        .collect();
    assert!(!columns.is_empty(), "no lift-off columns in {header:?}");
    rows.iter()
        .flat_map(|r| columns.iter().map(|&j| r[j].parse::<f64>().unwrap()))
        .filter(|f| !f.is_nan())
        .collect()
}

/// The class 9 on an ISO class C road at 60 mph: issue 29 measured its tires at zero force in
/// 0.5–3.1 % of the samples; some axle must lift, every figure stays a fraction.
#[test]
fn a_rough_road_at_speed_lifts_wheels_and_the_report_says_so() {
    let (out, stdout) = run_compared(
        "2",
        &[
            "--vehicle",
            "class9",
            "--set",
            "road.iso_class=\"C\"",
            "--speeds",
            "60",
        ],
    );
    let f = fractions(out.path());
    assert!(f.iter().all(|f| (0.0..=1.0).contains(f)), "{f:?}");
    let worst = f.iter().copied().fold(0.0, f64::max);
    assert!(
        worst > 0.001 && worst < 0.2,
        "largest lift-off fraction {worst}"
    );
    let (header, rows) = cases(out.path());
    let longest: Vec<usize> = (0..header.len())
        .filter(|&j| header[j].ends_with("_longest_m"))
        .collect();
    assert_eq!(longest.len(), 5, "{header:?}");
    // Some loss of contact lasts at least a few centimetres of travel.
    assert!(
        rows.iter()
            .any(|r| longest.iter().any(|&j| r[j].parse::<f64>().unwrap() > 0.05))
    );
    assert!(stdout.contains("Wheels left the road"), "{stdout}");
    let summary = std::fs::read_to_string(out.path().join("summary.csv")).unwrap();
    assert!(summary.lines().next().unwrap().contains("lift_off_cases"));
    let html = std::fs::read_to_string(out.path().join("report.html")).unwrap();
    assert!(html.contains("Wheels left the road"));
}

#[test]
fn a_smooth_road_lifts_no_wheel() {
    let (out, stdout) = run_compared(
        "1",
        &[
            "--vehicle",
            "class9",
            "--set",
            "road.roughness=1e-12",
            "--speeds",
            "60",
        ],
    );
    let f = fractions(out.path());
    assert!(!f.is_empty() && f.iter().all(|&f| f == 0.0), "{f:?}");
    assert!(!stdout.contains("Wheels left the road"), "{stdout}");
}
