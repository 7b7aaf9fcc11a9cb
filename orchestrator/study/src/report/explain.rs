//! The headline's explanations, each chosen by the run's own numbers: why one-way and
//! peak-load differ from two-way (resonance only where [`crate::resonance`] flags it), and
//! the caveat on a plate that carries the slab's mass alone. No sentence here is written
//! unless the figures it rests on were computed and say so.

use crate::Coupling;
use crate::deck_mass::DeckMass;
use crate::resonance::{self, BAND, MARGIN, MARGIN_RATIO, MIN_CYCLES};
use crate::results::StudyResults;
use crate::stats::Summary;

/// Means closer than this (impact, fraction) are "close to two-way".
pub(crate) const CLOSE: f64 = 0.02;
/// A plate density (kg/m³) up to reinforced concrete's own (about 2500; the dissertation's
/// 4.658 slug/ft³ is 2401) over the slab's thickness is the slab's mass alone; a larger one
/// smears girders in (the section's mass is `--set bridge.density=4647.8`).
pub(crate) const SLAB_DENSITY_MAX: f64 = 2600.0;

/// Speeds (mph) in the study's unit: `64.37, 72.42 km/h`.
fn list(results: &StudyResults, speeds: &[f64]) -> String {
    results.config.units.speeds_text(speeds)
}

/// The margin of [`resonance::exceeds_two_way`] in words.
fn margin_text() -> String {
    format!(
        "{:.0} points and {:.0} % of it",
        100.0 * MARGIN,
        100.0 * MARGIN_RATIO
    )
}

/// "higher than two-way" / "lower than two-way" / "close to two-way" by the mean.
pub(crate) fn comparison(s: &Summary, two_way: Option<&Summary>) -> String {
    let Some(t) = two_way else {
        return "different from the interaction result".to_owned();
    };
    let d = s.mean - t.mean;
    if d.abs() < CLOSE {
        "close to two-way".to_owned()
    } else if d > 0.0 {
        format!("{:.1} points above two-way on the mean", 100.0 * d)
    } else {
        format!("{:.1} points below two-way on the mean", -100.0 * d)
    }
}

/// Why the one-way result stands where it does against two-way (the clause after the
/// comparison, ending the sentence), and the flagged speeds.
pub(crate) fn one_way(results: &StudyResults, s: &Summary, two_way: Option<&Summary>) -> String {
    let Some(t) = two_way else {
        return "; its tire forces are those of the rigid road, with no feedback of the deck's \
                motion to the truck (no two-way cases ran to compare with, so no speed is \
                flagged resonant)."
            .to_owned();
    };
    let band = 100.0 * BAND;
    let deck_hz = results.deck_frequencies_hz.first().copied();
    let mode = deck_hz.and_then(|f| resonance::mode_in_step(f, &results.truck_frequencies_hz));
    let resonant: Vec<f64> = speeds(results)
        .into_iter()
        .filter(|&v| resonance::is_resonant(results, Coupling::OneWay, v))
        .collect();
    if let (Some(f1), Some(ft), false) = (deck_hz, mode, resonant.is_empty()) {
        return format!(
            " because at {} the truck on the rigid road bounces at its own {ft:.2} Hz mode \
             whatever the deck does, within {band:.0} % of the deck's {f1:.2} Hz, and the \
             one-way impact there exceeds the two-way by more than {}: the deck is driven in \
             resonance; with the deck's motion fed back (two-way) the pair detunes. Flagged \
             resonant (≥ {MIN_CYCLES} deck cycles while the truck is on the deck): {}.",
            list(results, &resonant),
            margin_text(),
            list(results, &resonant)
        );
    }
    let reason = match (deck_hz, mode) {
        (Some(f1), None) => {
            format!("no truck mode lies within {band:.0} % of the deck's {f1:.2} Hz")
        }
        (Some(f1), Some(ft)) => {
            let in_step: Vec<f64> = speeds(results)
                .into_iter()
                .filter(|&v| resonance::forcing_in_step(results, v))
                .collect();
            if in_step.is_empty() {
                format!(
                    "the truck's {ft:.2} Hz mode lies within {band:.0} % of the deck's {f1:.2} Hz, \
                     but no crossing lasts the {MIN_CYCLES} deck cycles a resonance needs"
                )
            } else {
                format!(
                    "the truck's {ft:.2} Hz mode lies within {band:.0} % of the deck's {f1:.2} Hz \
                     and the crossings at {} last {MIN_CYCLES} deck cycles, but their \
                     one-way impact does not exceed the two-way by {}",
                    list(results, &in_step),
                    margin_text()
                )
            }
        }
        (None, _) => "the deck's frequencies were not computed".to_owned(),
    };
    let d = s.mean - t.mean;
    let effect = if d.abs() < CLOSE {
        "the deck's motion under the tires hardly changes the tire forces"
    } else if d > 0.0 {
        "the truck's forces on the rigid road lack the deck's motion under the tires, which \
         two-way feeds back"
    } else {
        "the deck's motion fed back to the truck (two-way) adds to the tire forces' variation"
    };
    format!(", with no speed in resonance: {reason}; {effect}.")
}

/// The speeds run, in configuration order, each once.
fn speeds(results: &StudyResults) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for &v in &results.config.speeds_mph {
        if !out.contains(&v) {
            out.push(v);
        }
    }
    out
}

/// Why the peak-load result stands where it does against two-way, and how much it varies
/// with speed (the clause after the comparison, ending the sentence).
pub(crate) fn peak_load(results: &StudyResults, s: &Summary, two_way: Option<&Summary>) -> String {
    let means: Vec<f64> = speeds(results)
        .into_iter()
        .filter_map(|v| resonance::mean_impact(results, Coupling::PeakLoad, v))
        .collect();
    let (lo, hi) = means
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &m| {
            (a.min(m), b.max(m))
        });
    let spread = if means.len() < 2 {
        String::new()
    } else if hi - lo < 0.1 {
        format!(
            ", so it hardly varies with speed (means {:.1}–{:.1} %)",
            100.0 * lo,
            100.0 * hi
        )
    } else {
        format!(
            "; its means range {:.1}–{:.1} % over the speeds",
            100.0 * lo,
            100.0 * hi
        )
    };
    let held = "each axle's peak tire force of the whole run is held as a constant load across \
                the deck, peaks that never occur together";
    match two_way.map(|t| s.mean - t.mean) {
        Some(d) if d >= CLOSE => format!(" because {held}{spread}."),
        Some(d) if d > -CLOSE => format!(
            ": {held}, and here that adds about as much as the deck's own dynamics add in \
             two-way{spread}."
        ),
        Some(_) => format!(
            ": although {held}, constant loads excite the deck less than the truck's varying \
             forces with the deck's motion fed back{spread}."
        ),
        None => format!(": {held}{spread}."),
    }
}

/// The caveat on a plate carrying the slab's mass alone (see [`crate::deck_mass`]), if these
/// results' deck is one.
pub(crate) fn deck_mass(results: &StudyResults) -> Option<String> {
    let config = &results.config;
    if config.bridge.kind() != crate::BridgeKind::Plate {
        return None;
    }
    if config.bridge.plate()?.rho > SLAB_DENSITY_MAX {
        return None;
    }
    let mass = DeckMass::of(config).ok()?;
    if mass.plate_per_area >= mass.section_per_area {
        return None;
    }
    let area_mass = config.units.area_mass();
    Some(format!(
        "Deck mass: this plate carries {}, the slab's alone, while its rigidities are \
         the whole T-beam section's, whose own mass is {}; with the section's mass its \
         fundamental falls from {:.2} to {:.2} Hz and the speeds in step with the truck move, \
         so these impacts rest on that choice (section \"Deck mass\"; \
         --set bridge.density={:.1} runs the section's mass).",
        area_mass.text(mass.plate_per_area, 0),
        area_mass.text(mass.section_per_area, 0),
        mass.plate_f1,
        mass.plate_f1_section_mass,
        mass.section_rho(config)
    ))
}

/// The crawl with the vehicle itself beside the constant-load crawl, its dynamic part
/// explained by the vehicle's own tire forces and damping; none when it did not run.
pub(crate) fn vehicle_crawl(results: &StudyResults) -> Option<String> {
    let static_w = results.static_reference.deflection;
    if results.vehicle_crawl.is_empty() {
        return None;
    }
    let statics = crate::analysis::per_axle(&results.vehicle.loads.forces);
    let mut parts = Vec::new();
    let mut largest: f64 = 0.0;
    let mut tire: f64 = 0.0;
    for (coupling, metrics) in &results.vehicle_crawl {
        let impact = metrics.impact(static_w);
        largest = largest.max(impact.abs());
        for (peak, s) in metrics.peak_axle_tire().iter().zip(&statics) {
            if *s > 0.0 && peak.is_finite() {
                tire = tire.max(peak / s - 1.0);
            }
        }
        parts.push(format!("{coupling} {:+.1} %", 100.0 * impact));
    }
    let constant = results
        .crawl_deflection
        .map(|w| {
            format!(
                "; the constant loads' crawl {:+.2} %",
                100.0 * (w / static_w - 1.0)
            )
        })
        .unwrap_or_default();
    let why = if largest < 0.01 {
        format!("static to within {:.1} %", 100.0 * largest)
    } else {
        let damping = match results.vehicle.tire_damping() {
            Some(0.0) => {
                let whose = if results.vehicle.is_seed_truck {
                    " (the dissertation's data)"
                } else {
                    ""
                };
                format!(
                    "its tires are undamped{whose}, so the bounce the road excites on the \
                     approach never decays"
                )
            }
            Some(c) => format!(
                "its tires ({} per wheel) and suspension let the bounce the road excites \
                 decay only slowly",
                results.config.units.damping().text(c, 2)
            ),
            None => "its tires and suspension keep the bounce the road excites".to_owned(),
        };
        format!(
            "not static: its tire forces reach {:.1} % above their static values on the deck \
             because {damping}",
            100.0 * tire
        )
    };
    Some(format!(
        "{} crawl with the vehicle itself (first road realization): {} from static{constant}: \
         the crawl with the vehicle is {why}.",
        results
            .config
            .units
            .speeds_text(&[results.config.crawl_mph]),
        parts.join(", ")
    ))
}
