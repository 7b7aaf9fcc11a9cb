//! The report's explanations follow the run's own numbers, on real runs: no resonance on a
//! smooth road or where the deck has no truck mode in step, the deck-mass caveat only on the
//! slab-only plate, and the crawl with the truck itself beside the constant loads' crawl.

use super::support::{run_compared, run_study};

fn headline_lines(stdout: &str) -> Vec<&str> {
    stdout.lines().filter(|l| !l.trim().is_empty()).collect()
}

/// Issue 29: `--roughness 1e-12 --speeds 5,20` flagged both speeds resonant with a one-way
/// impact of 0.09 %. A smooth road has no forcing to resonate with.
#[test]
fn a_smooth_road_at_crawl_speeds_is_not_resonant() {
    let (_out, stdout) = run_compared("1", &["--set", "road.roughness=1e-12", "--speeds", "5,20"]);
    assert!(!stdout.contains("driven in resonance"), "{stdout}");
    assert!(
        !headline_lines(&stdout)
            .iter()
            .any(|l| l.ends_with("resonant")),
        "{stdout}"
    );
    assert!(stdout.contains("with no speed in resonance"), "{stdout}");
    // The default plate carries the slab's mass alone: the caveat is in the headline.
    assert!(
        stdout.contains("Deck mass: this plate carries 424 kg/m²"),
        "{stdout}"
    );
}

/// The FE T-beam deck (2.60 Hz, its members' own mass) has no truck mode in step: one-way
/// is not explained by resonance, and there is no slab-mass caveat.
#[test]
fn the_fe_deck_is_not_said_to_resonate() {
    let (_out, stdout) = run_compared("1", &["--bridge", "fe", "--speeds", "40"]);
    assert!(!stdout.contains("driven in resonance"), "{stdout}");
    assert!(!stdout.contains("Deck mass: this plate"), "{stdout}");
    assert!(stdout.contains("no speed in resonance"), "{stdout}");
}

/// The crawl with the HS20 itself is not static on the default road (its tires are undamped),
/// and the report says so beside the constant loads' crawl.
#[test]
fn the_crawl_with_the_truck_itself_is_reported_and_explained() {
    let (out, stdout) = run_study(&[
        "--speeds",
        "60",
        "--realizations",
        "1",
        "--couplings",
        "two-way,one-way",
        "--no-ssp",
    ]);
    let line = stdout
        .lines()
        .find(|l| l.contains("crawl with the vehicle itself"))
        .unwrap_or_else(|| panic!("no vehicle crawl in\n{stdout}"));
    assert!(
        line.contains("two-way +") && line.contains("one-way +"),
        "{line}"
    );
    assert!(line.contains("the constant loads' crawl +0.0"), "{line}");
    assert!(
        line.contains("tires are undamped (the dissertation's data)"),
        "{line}"
    );
    let side = std::fs::read_to_string(out.path().join("side_studies.csv")).unwrap();
    assert!(
        side.contains("\"crawl with the vehicle, two-way\",5,"),
        "{side}"
    );
}
