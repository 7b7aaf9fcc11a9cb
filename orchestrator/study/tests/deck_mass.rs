//! The numbers the report's deck-mass paragraph quotes, checked against the decks themselves.

use bridge_study::StudyConfig;
use bridge_study::deck_mass::DeckMass;
use bridge_study::fe::FeDeck;

/// Chapter VII: h = 0.58 ft, ρ = 4.658 slug/ft³ give ρh = 424.4 kg/m² (the slab alone); the
/// default T-beam section (4 girder webs 8.55 × 77.77 in at 128 in, 5 diaphragms) smeared
/// over the deck weighs 1.94 times as much. With the slab's mass the plate's fundamental is the
/// study's 3.64 Hz; with the section's it falls by √1.94 to within 1 % of the FE T-beam
/// model's (measured +0.5 %, 2.61 against 2.60 Hz on the default 20 × 8 mesh: the FE model is
/// softer by its shear lag, 0.6 % in `bridge_fe_model`'s T-beam test, and its 20 × 8 mesh is
/// within 0.1 % of converged), so the two decks differ by their mass, not their stiffness.
#[test]
fn the_sections_own_mass_gives_the_plate_the_fe_t_beams_frequency() {
    let config = StudyConfig::default();
    let mass = DeckMass::of(&config).unwrap();
    eprintln!("{mass:?}");
    assert!((mass.plate_per_area - 424.4).abs() < 0.1, "{mass:?}");
    let ratio = mass.section_per_area / mass.plate_per_area;
    assert!((ratio - 1.94).abs() < 0.01, "{ratio}");
    assert!((mass.plate_f1 - 3.64).abs() < 0.005, "{mass:?}");
    // Frequencies scale as 1/√(ρh) for a plate: the same ratio to rounding.
    let scaled = mass.plate_f1 / ratio.sqrt();
    assert!((mass.plate_f1_section_mass / scaled - 1.0).abs() < 1e-9);
    let bridge_study::Bridge::Fe(deck) = config.bridge.as_kind(bridge_study::BridgeKind::Fe) else {
        panic!("an FE deck")
    };
    assert_eq!(
        deck.model,
        bridge_study::bridges::FeModel::TBeam,
        "the study's FE deck is the T-beam model"
    );
    let fe = FeDeck::new(deck.params()).unwrap();
    let fe_f1 = fe.frequencies_hz()[0];
    let off = mass.plate_f1_section_mass / fe_f1 - 1.0;
    eprintln!(
        "FE T-beam f1 {fe_f1:.4} Hz, plate with the section's mass {:.4} Hz ({:+.2} %)",
        mass.plate_f1_section_mass,
        100.0 * off
    );
    assert!(off.abs() < 0.01, "{off}");
    // Against the slab-only plate the FE deck is 28 % lower.
    assert!((fe_f1 / mass.plate_f1 - 0.715).abs() < 0.01, "{fe_f1}");
}
