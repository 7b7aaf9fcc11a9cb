//! The chapter VII T-beam deck three ways: the detailed FE model (slab shell, eccentric girders
//! and diaphragms), the FE orthotropic plate with the section's Cusens–Pama rigidities and its
//! real (smeared) mass, and the dissertation's plate (slab mass only). Lowest frequencies and
//! the static centre deflection under 10,000 lb at mid-span, against mesh density.
//!
//! Run: `cargo run --release -p bridge-fe-model --example t_beam_section`.

use bridge_fe_model::{
    DeckModel, FeDeck, FeParams, PointLoad, TBeamSection, static_deflection_direct,
};
use bridge_plate_model::PlateParams;
use us_customary::{INCH, LBF};

fn report(name: &str, deck: &FeDeck) {
    let d = &deck.params().deck;
    let load = [PointLoad {
        x: 0.5 * d.a,
        y: 0.0,
        force: 10_000.0 * LBF,
    }];
    let w = static_deflection_direct(deck, &load, 0.5 * d.a, 0.0);
    let f: Vec<String> = deck
        .frequencies_hz()
        .iter()
        .take(8)
        .map(|f| format!("{f:.3}"))
        .collect();
    println!(
        "{name:34} {:5} eq  w_c {:.4} in  HS20 {:.4} in  f (Hz) {}",
        deck.mesh().equation_count(),
        w / INCH,
        hs20_static_centre(deck) / INCH,
        f.join(" ")
    );
}

fn main() {
    let base = PlateParams::default();
    let s = TBeamSection::default();
    let eq = s.equivalent_plate(base.a, base.b, base.h, base.rho);
    println!(
        "equivalent plate: Dx {:.4e} Dy {:.4e} H {:.4e} N·m, mass {:.1} kg/m² (slab only {:.1})",
        eq.dx,
        eq.dy,
        eq.h,
        eq.mass_per_area,
        base.mass_per_area()
    );
    for (nx, ny) in [(20, 8), (40, 16), (80, 32)] {
        let t = std::time::Instant::now();
        let tb = FeDeck::new(FeParams {
            model: DeckModel::TBeam(s),
            nx,
            ny,
            modes: 8,
            deck: base.clone(),
        })
        .unwrap();
        report(
            &format!(
                "T-beam {nx}×{ny} ({:.0} ms)",
                t.elapsed().as_secs_f64() * 1e3
            ),
            &tb,
        );
    }
    let smeared = s.smeared_plate(&base);
    for (nx, ny) in [(20, 8), (40, 16)] {
        let p = FeDeck::new(FeParams::plate(smeared.clone(), nx, ny, 8)).unwrap();
        report(&format!("equivalent plate, real mass {nx}×{ny}"), &p);
        let p = FeDeck::new(FeParams::plate(base.clone(), nx, ny, 8)).unwrap();
        report(&format!("dissertation plate {nx}×{ny}"), &p);
    }
}

/// Maximum static centre deflection (m) under the HS20-44 truck on the centre line (static tire
/// forces, appendix A axle and wheel spacings), steer axle every 0.1 m.
fn hs20_static_centre(deck: &FeDeck) -> f64 {
    use bridge_fe_model::reference::HS20_STATIC_TIRE_KIP;
    use truck_model::params::appendix_a::{D_IN, L1_IN, L2_IN};
    use us_customary::KIP;
    let behind = [0.0, L1_IN * INCH, (L1_IN + L2_IN) * INCH];
    let axles: [bridge_fe_model::Axle; 3] =
        std::array::from_fn(|k| (behind[k], D_IN[k] * INCH, HS20_STATIC_TIRE_KIP[k] * KIP));
    bridge_fe_model::peak_static_centre_deflection(deck, &axles)
}
