//! The report's paragraph on the deck's mass: what the dissertation's plate carries, what the
//! T-beam section's own mass gives, and why the plate and the FE deck answer differently.

use std::fmt::Write;

use us_customary::{FOOT, MPH, SLUG_PER_FT3};

use crate::deck_mass::DeckMass;
use crate::resonance::{BAND, MIN_CYCLES, mode_in_step};
use crate::results::StudyResults;
use crate::{BridgeKind, StudyConfig};

/// The plate's and the FE deck's fundamentals (Hz) of these results and their companion
/// (the section only runs on a deck with a plate's data).
fn fundamentals(results: &StudyResults) -> (Option<f64>, Option<f64>) {
    let f1 = |r: &StudyResults| r.deck_frequencies_hz.first().copied();
    match (&results.fe_companion, results.config.bridge.kind()) {
        (Some(fe), _) => (f1(results), f1(fe)),
        (None, BridgeKind::Fe) => (None, f1(results)),
        (None, _) => (f1(results), None),
    }
}

/// How a one-way forcing meets a deck of fundamental `deck_hz`, in words: the truck mode
/// within the resonance band, if any, and the speed below which a crossing lasts the deck
/// cycles a resonance needs (module `resonance`).
fn in_step(config: &StudyConfig, deck_hz: f64, truck_hz: &[f64]) -> String {
    let length = config.vehicle_length();
    let up_to = deck_hz * (config.length() + length) / MIN_CYCLES / MPH;
    let speed = config.units.speed();
    match mode_in_step(deck_hz, truck_hz) {
        Some(f) => format!(
            "{deck_hz:.2} Hz lies within {:.0} % of the truck's {f:.2} Hz mode and completes \
             {MIN_CYCLES} cycles during crossings below {:.0} {}",
            100.0 * BAND,
            speed.of(up_to),
            speed.unit
        ),
        None => format!(
            "{deck_hz:.2} Hz has no truck mode within {:.0} % of it",
            100.0 * BAND
        ),
    }
}

/// The paragraph (HTML), or nothing when the deck cannot be computed (it ran, so it can).
pub(crate) fn section(h: &mut String, results: &StudyResults) {
    let config = &results.config;
    let Some(deck) = config.bridge.plate() else {
        return;
    };
    // The FE deck of these results or of their companion, if it is the T-beam model.
    let fe_deck = match &results.fe_companion {
        Some(fe) => &fe.config.bridge,
        None => &config.bridge,
    };
    let t_beam = fe_deck.carries_section_mass();
    let Ok(mass) = DeckMass::of(config) else {
        return;
    };
    let (plate_f1, fe_f1) = fundamentals(results);
    let area_mass = config.units.area_mass();
    let _ = write!(
        h,
        "<h2 id=\"deck_mass\">Deck mass</h2><p>The dissertation's plate (chapter VII: h = {:.2} ft, \
         ρ = {:.3} slug/ft³) carries the mass of the slab alone, ρh = <b>{}</b>, \
         while its rigidities D<sub>x</sub>, D<sub>y</sub>, H are those of the whole T-beam \
         section, girders included. The section's own mass (slab, girder webs and \
         diaphragms smeared over the deck) is <b>{}</b>, {:.2} times as much. A \
         plate's frequencies scale as 1/√(ρh): this plate's fundamental is <b>{:.2} Hz</b> \
         with the slab's mass and <b>{:.2} Hz</b> with the section's",
        deck.h / FOOT,
        deck.rho / SLUG_PER_FT3,
        area_mass.text(mass.plate_per_area, 0),
        area_mass.text(mass.section_per_area, 0),
        mass.section_per_area / mass.plate_per_area,
        mass.plate_f1,
        mass.plate_f1_section_mass,
    );
    match fe_f1 {
        Some(fe) if t_beam => {
            let _ = write!(
                h,
                ", against <b>{fe:.2} Hz</b> for the FE T-beam model, which carries its \
                 members' own mass ({:+.1} %). The plate and the FE deck differ by their mass, \
                 not by their stiffness.",
                100.0 * (mass.plate_f1_section_mass / fe - 1.0)
            );
        }
        Some(fe) => {
            let _ = write!(
                h,
                "; the FE orthotropic plate model (the plate's own mass) has {fe:.2} Hz."
            );
        }
        None => h.push('.'),
    }
    let truck = &results.truck_frequencies_hz;
    if let Some(plate) = plate_f1 {
        let other = match fe_f1 {
            Some(fe) => format!("the FE deck's {}", in_step(config, fe, truck)),
            None => format!(
                "with the section's mass the plate's {}",
                in_step(config, mass.plate_f1_section_mass, truck)
            ),
        };
        let _ = write!(
            h,
            " The mass matters most to the one-way coupling, whose truck forcing on the rigid \
             road builds up on a deck in step with a truck mode: the plate's {}; {other}. So \
             the resonant speeds move with the mass, and the one-way impacts of the two decks \
             differ most where one resonates and the other does not. To run the plate with the section's mass: \
             <code>--set bridge.density={:.1}</code> (kg/m³, with the same h).",
            in_step(config, plate, truck),
            mass.section_rho(config)
        );
    }
    h.push_str("</p>\n");
}
