//! The report is complete and self-contained for a small synthetic study.

use bridge_study::analysis::CaseMetrics;
use bridge_study::plan::truck_case;
use bridge_study::report::{Provenance, headline, terminal_table, write_report};
use bridge_study::results::{
    CaseOutcome, RunInfo, SideStudy, StudyResults, TireDampingStudy, Trace,
};
use bridge_study::static_reference::StaticReference;
use bridge_study::{Coupling, StudyConfig};

fn synthetic() -> StudyResults {
    let mut config = StudyConfig {
        speeds_mph: vec![40.0, 65.0],
        ..StudyConfig::default()
    };
    config.road.realizations = 2;
    let mut cases = Vec::new();
    for &coupling in &config.couplings {
        for &speed in &config.speeds_mph {
            for seed in config.seeds() {
                let plan = truck_case(&config, Coupling::OneWay, speed, seed).unwrap();
                let mut metrics = CaseMetrics::new(&plan, &plan.record, config.span()).unwrap();
                let mut row = vec![0.0; plan.record.len()];
                row[0] = 0.006 + 1e-4 * f64::from(seed) + 1e-5 * speed;
                // One-way far above two-way at 40 mph, where the 3.5 Hz truck mode drives the
                // 3.64 Hz deck (a resonance the numbers show).
                if coupling == Coupling::OneWay && speed == 40.0 {
                    row[0] += 0.003;
                }
                row[1] = 20e3;
                // Every wheel in contact: no lift-off sentence in this headline.
                for (j, name) in plan.record.iter().enumerate() {
                    if name.contains(".F_tire[") {
                        row[j] = 20e3;
                    }
                }
                metrics.observe(1.0, &row);
                cases.push(CaseOutcome {
                    name: format!("{coupling}_{speed}mph_seed{seed}"),
                    coupling: Some(coupling),
                    speed_mph: speed,
                    seed: Some(seed),
                    metrics,
                });
            }
        }
    }
    let trace = Trace {
        case: "two-way_40mph_seed1".into(),
        coupling: Coupling::TwoWay,
        speed_mph: 40.0,
        time: vec![0.0, 0.5, 1.0],
        front_position: vec![-50.0, -41.0, -32.0],
        deflection: vec![0.0, 0.006, 0.001],
        tire: vec![vec![18e3; 3], vec![70e3; 3], vec![71e3; 3]],
        moment: vec![0.0, 5e5, 1e5],
    };
    StudyResults {
        config,
        static_reference: StaticReference {
            deflection: 0.005,
            front_at: 22.9,
        },
        static_effects: Vec::new(),
        crawl_deflection: Some(0.00502),
        vehicle_crawl: Vec::new(),
        cases,
        side_studies: vec![SideStudy {
            title: "one 10,000 lb load".into(),
            static_deflection: 0.001,
            maxima: vec![(40.0, 0.00106), (65.0, 0.00112)],
        }],
        d1_sensitivity: vec![(0.0, 0.25), (1.0e7, 0.251)],
        traces: vec![trace],
        wall_seconds: 2.0,
        simulated_seconds: 40.0,
        deck_frequencies_hz: vec![3.64, 3.9],
        truck_frequencies_hz: vec![1.2, 3.5, 10.0],
        vehicle: bridge_study::Vehicle::default().model().unwrap(),
        run: RunInfo {
            ssp: true,
            side_studies: true,
        },
        tire_damping: Some(TireDampingStudy {
            study: "undamped tires (0 N·s/m, the seed's)".into(),
            other: "5 % of critical on each tire".into(),
            rows: vec![(Coupling::OneWay, 40.0, 0.5, 0.3)],
        }),
        fe_companion: None,
    }
}

#[test]
fn terminal_table_has_every_coupling_and_speed() {
    let table = terminal_table(&synthetic());
    for needle in [
        "two-way coupling",
        "one-way coupling",
        "peak-load coupling",
        "AASHTO %",
        "p90 %",
    ] {
        assert!(table.contains(needle), "{needle} missing from\n{table}");
    }
    // Seeds 1 and 2 at 40 mph (64.37 km/h): w = 6.5 and 6.6 mm over a 5 mm static value:
    // mean 31 %, max 32 %, 90th percentile 31.8 %.
    assert!(
        table.contains("   km/h ")
            && table.contains("  64.37      6.550      5.000     31.00     32.00     31.80"),
        "{table}"
    );
    // The same in US units: inches and mph.
    let mut us = synthetic();
    us.config.units = bridge_study::units::UnitSystem::Us;
    let table = terminal_table(&us);
    assert!(
        table.contains("w_max in")
            && table.contains("    mph ")
            && table.contains("     40     0.2579     0.1969     31.00     32.00     31.80"),
        "{table}"
    );
    assert!(
        table.contains("21.05"),
        "AASHTO for the 112.5 ft span:\n{table}"
    );
}

#[test]
fn report_files_are_written_and_self_contained() {
    let dir = tempfile::tempdir().unwrap();
    let about = Provenance {
        version: "9.9.9".into(),
        date: "2026-12-15 20:00 UTC".into(),
        command_line: "cosim study --speeds 40,65 --realizations 2".into(),
    };
    let files = write_report(&synthetic(), dir.path(), &about).unwrap();
    let html = std::fs::read_to_string(&files.html).unwrap();
    assert_eq!(html.matches("<svg").count(), 5, "five inline plots");
    assert!(!html.contains("src=\""), "no external resources");
    assert!(html.contains("Table 14"), "the dissertation side by side");
    for name in [
        "cases.csv",
        "summary.csv",
        "side_studies.csv",
        "tire_damping.csv",
        "impact_vs_speed.svg",
        "histories/two-way_40mph_seed1.csv",
    ] {
        assert!(dir.path().join(name).is_file(), "{name}");
    }
    // The tire-damping side study, in the page and its own CSV.
    assert!(
        html.contains("<h2>Tire damping</h2>"),
        "tire-damping section"
    );
    assert!(html.contains("one-way 50.0 % → 30.0 %"), "its sentence");
    let damped = std::fs::read_to_string(dir.path().join("tire_damping.csv")).unwrap();
    assert_eq!(damped.lines().count(), 2, "{damped}");
    let summary = std::fs::read_to_string(dir.path().join("summary.csv")).unwrap();
    assert_eq!(
        summary.lines().count(),
        1 + 3 * 2,
        "header + couplings × speeds"
    );
}

/// Two speeds of the tire-damping side study give two numbers, each at its own speed.
#[test]
fn the_tire_damping_sentence_is_per_speed() {
    let mut results = synthetic();
    results.tire_damping.as_mut().unwrap().rows = vec![
        (Coupling::TwoWay, 40.0, 0.25, 0.24),
        (Coupling::OneWay, 40.0, 0.5, 0.3),
        (Coupling::TwoWay, 65.0, 0.1, 0.12),
        (Coupling::OneWay, 65.0, 0.2, 0.4),
    ];
    let sentence = bridge_study::report::tire_damping_text(&results).unwrap();
    assert!(
        sentence.contains(
            "at 64.37 km/h two-way 25.0 % → 24.0 %, one-way 50.0 % → 30.0 %; at 104.61 km/h \
             two-way 10.0 % → 12.0 %, one-way 20.0 % → 40.0 %."
        ),
        "{sentence}"
    );
    results.config.units = bridge_study::units::UnitSystem::Us;
    let sentence = bridge_study::report::tire_damping_text(&results).unwrap();
    assert!(sentence.contains("at 40 mph two-way") && sentence.contains("; at 65 mph two-way"));
}

/// With `--units us` the prose, the tables and the plots of the page speak in, kip, kip·ft,
/// ft, mph and lb/ft²: no SI unit of the unit system is left but in the study's own inputs
/// (`--set bridge.density=… (kg/m³)`) and the road's and the accelerations' units.
#[test]
fn us_units_reach_the_prose_and_every_speed() {
    let dir = tempfile::tempdir().unwrap();
    let mut results = synthetic();
    results.config.units = bridge_study::units::UnitSystem::Us;
    let about = Provenance {
        version: "9.9.9".into(),
        date: "2026-12-22 14:00 UTC".into(),
        command_line: "cosim study --units us".into(),
    };
    let files = write_report(&results, dir.path(), &about).unwrap();
    let html = std::fs::read_to_string(&files.html).unwrap();
    let table = terminal_table(&results);
    for text in [&html, &table] {
        for si in [" mm", "km/h", " kN", "kg/m²", " m)", " m:"] {
            let at = text.find(si).map(|i| &text[i.saturating_sub(80)..i + 20]);
            assert!(at.is_none(), "{si} left in the US report: {at:?}");
        }
    }
    for needle in [
        "speed (mph)",
        "5 mph crawl (the dissertation's static): 0.1976 in",
        "87 lb/ft²",
        "0.1969 in, by the modal static sum",
        "at 40 mph one-way",
        "at x = 75.13 ft",
        "0.03580 in for 10.0 kip",
    ] {
        assert!(
            html.contains(needle) || table.contains(needle),
            "{needle} missing"
        );
    }
    let svg = std::fs::read_to_string(dir.path().join("impact_vs_speed.svg")).unwrap();
    assert!(svg.contains(">speed (mph)</text>") && !svg.contains("km/h"));
}

#[test]
fn the_headline_leads_with_two_way_against_both_codes() {
    let sentences = headline(&synthetic());
    assert_eq!(sentences.len(), 4, "{sentences:#?}");
    assert!(
        sentences[0].starts_with("Two-way coupling"),
        "{sentences:#?}"
    );
    // Two-way impacts 30–37 %: mean 33.5 % over 4 cases, above AASHTO's 21.05 % and the 33 %.
    for needle in [
        "mean 33.5 %",
        "max 37.0 %",
        "over 4 case(s)",
        "21.1 %",
        "33.0 %",
        "mean above both, p90 above both, max above both",
    ] {
        assert!(sentences[0].contains(needle), "{needle}: {}", sentences[0]);
    }
    // The default plate carries the slab's mass alone: the caveat follows the answer.
    assert!(sentences[1].starts_with("Deck mass: this plate carries 424 kg/m²"));
    assert!(sentences[1].contains("822 kg/m²"), "{}", sentences[1]);
    assert!(sentences[2].starts_with("One-way coupling"));
    // A 3.5 Hz truck mode lies within 15 % of the 3.64 Hz deck; 40 mph builds up, and its
    // one-way impact is far above the two-way one.
    assert!(sentences[2].contains("3.50 Hz"), "{}", sentences[2]);
    assert!(
        sentences[2].contains("driven in resonance"),
        "{}",
        sentences[2]
    );
    assert!(
        sentences[2].contains(
            "Flagged resonant (≥ 7.5 deck cycles while the truck is on the deck): 64.37 km/h."
        ),
        "{}",
        sentences[2]
    );
    assert!(sentences[3].starts_with("Peak-load"));
}

/// The one-way explanation follows the numbers: no resonance is claimed where the deck has no
/// truck mode in step, where one-way does not exceed two-way, or without two-way to compare.
#[test]
fn resonance_is_claimed_only_where_the_numbers_show_it() {
    let one_way = |r: &StudyResults| {
        headline(r)
            .into_iter()
            .find(|s| s.starts_with("One-way"))
            .unwrap()
    };
    // An FE-like deck (2.60 Hz): no truck mode within 15 %.
    let mut fe_like = synthetic();
    fe_like.deck_frequencies_hz = vec![2.60, 3.1];
    let text = one_way(&fe_like);
    assert!(!text.contains("driven in resonance"), "{text}");
    assert!(
        text.contains("no truck mode lies within 15 % of the deck's 2.60 Hz"),
        "{text}"
    );
    assert!(bridge_study::report::resonant_speeds(&fe_like, Coupling::OneWay).is_empty());
    // A mode in step, but one-way equal to two-way (the section's mass, a smooth road).
    let mut equal = synthetic();
    for case in &mut equal.cases {
        if case.coupling == Some(Coupling::OneWay) {
            let twin = synthetic()
                .cases
                .into_iter()
                .find(|c| {
                    c.coupling == Some(Coupling::TwoWay)
                        && c.speed_mph == case.speed_mph
                        && c.seed == case.seed
                })
                .unwrap();
            case.metrics = twin.metrics;
        }
    }
    let text = one_way(&equal);
    assert!(!text.contains("driven in resonance"), "{text}");
    assert!(text.contains("close to two-way"), "{text}");
    assert!(
        text.contains("does not exceed the two-way by 5 points and 50 % of it"),
        "{text}"
    );
    assert!(!terminal_table(&equal).contains("resonant\n"));
    // No two-way cases: nothing to compare with, nothing flagged.
    let mut alone = synthetic();
    alone.config.couplings = vec![Coupling::OneWay];
    alone.cases.retain(|c| c.coupling == Some(Coupling::OneWay));
    let text = one_way(&alone);
    assert!(!text.contains("driven in resonance"), "{text}");
    assert!(text.contains("no two-way cases ran"), "{text}");
}

/// A plate with the section's own mass gets no deck-mass caveat; the FE T-beam neither.
#[test]
fn the_deck_mass_caveat_is_there_only_for_the_slabs_mass() {
    let caveat = |r: &StudyResults| headline(r).iter().any(|s| s.starts_with("Deck mass"));
    let slab = synthetic();
    assert!(caveat(&slab));
    let mut section = synthetic();
    let mass = bridge_study::deck_mass::DeckMass::of(&section.config).unwrap();
    let rho = mass.section_rho(&section.config);
    section.config = bridge_study::api::configure(None, &[format!("bridge.density={rho}")], &[])
        .unwrap()
        .remove(0);
    assert!(!caveat(&section), "{:#?}", headline(&section));
    let mut fe = synthetic();
    fe.config.bridge = fe.config.bridge.as_kind(bridge_study::BridgeKind::Fe);
    assert!(!caveat(&fe));
}

/// The deck-mass paragraph quotes what the dissertation's plate carries (the slab: 424 kg/m²),
/// what the T-beam section's own mass is, and the plate's fundamental with each; with
/// `--bridge both` the FE deck's fundamental beside them and both decks on one plot.
#[test]
fn the_report_explains_the_deck_mass_and_plots_both_decks() {
    let mass = bridge_study::deck_mass::DeckMass::of(&StudyConfig::default()).unwrap();
    let mut results = synthetic();
    let mut fe = synthetic();
    fe.config.bridge = fe.config.bridge.as_kind(bridge_study::BridgeKind::Fe);
    fe.deck_frequencies_hz = vec![2.60, 2.98];
    for case in &mut fe.cases {
        case.metrics.max_deflection *= 0.9;
    }
    results.fe_companion = Some(Box::new(fe));
    let dir = tempfile::tempdir().unwrap();
    let about = Provenance {
        version: "9.9.9".into(),
        date: "2026-12-21 14:00 UTC".into(),
        command_line: "cosim study --bridge both".into(),
    };
    let files = write_report(&results, dir.path(), &about).unwrap();
    let html = std::fs::read_to_string(&files.html).unwrap();
    assert!(dir.path().join("impact_plate_and_fe.svg").is_file());
    assert_eq!(html.matches("<svg").count(), 6, "the plate-and-FE plot too");
    let section = &html[html
        .find("id=\"deck_mass\"")
        .expect("the deck-mass section")..];
    for needle in [
        format!("{:.0} kg/m²", mass.plate_per_area),
        format!("{:.0} kg/m²", mass.section_per_area),
        format!("{:.2} Hz</b> with the slab's mass", mass.plate_f1),
        format!(
            "{:.2} Hz</b> with the section's",
            mass.plate_f1_section_mass
        ),
        "<b>2.60 Hz</b> for the FE T-beam model".to_owned(),
        "the plate's 3.64 Hz lies within 15 % of the truck's 3.50 Hz mode and completes 7.5 \
         cycles during crossings below 75 km/h"
            .to_owned(),
        "the FE deck's 2.60 Hz has no truck mode within 15 % of it".to_owned(),
        format!(
            "--set bridge.density={:.1}",
            mass.section_rho(&StudyConfig::default())
        ),
    ] {
        assert!(section.contains(&needle), "{needle} missing from {section}");
    }
}
