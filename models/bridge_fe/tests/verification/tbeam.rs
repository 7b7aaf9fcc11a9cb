//! The detailed T-beam model against the equivalent orthotropic plate and the dissertation's
//! FE (NISA) numbers.

use crate::support::rel;
use bridge_fe_model::reference::{
    HS20_STATIC_TIRE_KIP, NISA_TABLE_18_STATIC_IN, NISA_TABLE_24_STATIC_IN,
    PLATE_TABLE_23_STATIC_IN,
};
use bridge_fe_model::{
    DeckModel, FeDeck, FeParams, PointLoad, TBeamSection, static_deflection_direct,
};
use bridge_plate_model::PlateParams;
use bridge_plate_model::reference::T_BEAM_TABLE_14_STATIC_IN;
use truck_model::params::appendix_a::{D_IN, L1_IN, L2_IN};
use us_customary::{INCH, KIP, LBF};

fn tbeam(nx: usize, ny: usize, modes: usize) -> FeDeck {
    FeDeck::new(FeParams {
        model: DeckModel::TBeam(TBeamSection::default()),
        nx,
        ny,
        modes,
        deck: PlateParams::default(),
    })
    .unwrap()
}

/// The orthotropic plate with the section's own (Cusens–Pama) rigidities and its real mass
/// per area (slab, girder and diaphragm webs smeared: 821.7 kg/m²), D1 = 0.
fn equivalent_plate(nx: usize, ny: usize, modes: usize) -> FeDeck {
    let p = TBeamSection::default().smeared_plate(&PlateParams::default());
    FeDeck::new(FeParams::plate(p, nx, ny, modes)).unwrap()
}

fn centre_under_10_kips(deck: &FeDeck) -> f64 {
    let d = &deck.params().deck;
    let load = [PointLoad {
        x: 0.5 * d.a,
        y: 0.0,
        force: 10_000.0 * LBF,
    }];
    static_deflection_direct(deck, &load, 0.5 * d.a, 0.0) / INCH
}

/// The HS20-44 truck as [`Axle`]s: appendix A axle and wheel spacings, static tire forces.
fn hs20() -> [bridge_fe_model::Axle; 3] {
    let behind = [0.0, L1_IN * INCH, (L1_IN + L2_IN) * INCH];
    std::array::from_fn(|k| (behind[k], D_IN[k] * INCH, HS20_STATIC_TIRE_KIP[k] * KIP))
}

/// Maximum static centre deflection (in) under the HS20-44 truck on the centre line.
fn hs20_static_centre_in(deck: &FeDeck) -> f64 {
    bridge_fe_model::peak_static_centre_deflection(deck, &hs20()) / INCH
}

/// Composite action from the geometry: the T-beam model's lowest (bending) frequency is within
/// 1 % of the equivalent plate's (2.604 vs 2.619 Hz on 40 × 16: the T-beam is 0.6 % softer, its
/// slab flange not fully effective between girders, shear lag, which the smeared rigidity
/// ignores) and its centre deflection under 10,000 lb within 1 % (0.0386 vs 0.0386 in). The
/// first antisymmetric (torsion) mode is 7.1 % stiffer (2.975 vs 2.777 Hz): the real deck's
/// mass sits partly in the girders, nearer the centre line than a smeared mass, and its
/// diaphragms act at discrete sections.
#[test]
fn t_beam_against_the_equivalent_plate() {
    let tb = tbeam(40, 16, 4);
    let pl = equivalent_plate(40, 16, 4);
    let (ft, fp) = (tb.frequencies_hz(), pl.frequencies_hz());
    eprintln!("T-beam f {ft:?}\nplate  f {fp:?}");
    assert!(rel(ft[0], fp[0]).abs() < 0.01, "{} {}", ft[0], fp[0]);
    assert!(rel(ft[1], fp[1]) > 0.03 && rel(ft[1], fp[1]) < 0.10);
    let (wt, wp) = (centre_under_10_kips(&tb), centre_under_10_kips(&pl));
    eprintln!("10 kips: T-beam {wt:.4} in, plate {wp:.4} in");
    assert!(rel(wt, wp).abs() < 0.01, "{wt} {wp}");
}

/// Mesh convergence of the T-beam model: f1 changes by 0.1 % and the centre deflection by 1 %
/// from 20 × 8 to 40 × 16 (measured 2.601 → 2.604 Hz, 0.0390 → 0.0386 in; 80 × 32 gives 2.605 Hz
/// and 0.0385 in, see `examples/t_beam_section.rs`).
#[test]
fn t_beam_mesh_convergence() {
    let (coarse, fine) = (tbeam(20, 8, 1), tbeam(40, 16, 1));
    let df = rel(coarse.frequencies_hz()[0], fine.frequencies_hz()[0]);
    assert!(df.abs() < 2e-3, "{df}");
    let dw = rel(centre_under_10_kips(&coarse), centre_under_10_kips(&fine));
    assert!(dw.abs() < 0.02, "{dw}");
}

/// Beside the dissertation's numbers. Under 10,000 lb at mid-span: ours 0.0386 in (T-beam and
/// plate alike); NISA's orthotropic plate 0.0362 in (table 18), the dissertation's Levy plate
/// 0.0321 in (table 14: four modes, which undershoot under a point load). A beam of EI = Dx·b
/// alone gives P L³/48EI = 0.0358 in, so NISA's plate is barely more than the beam: the local
/// lateral bending under the load (+8 %) is what a coarse shell mesh misses. Under the static
/// HS20-44 truck: ours 0.2618 in (T-beam 40 × 16) and 0.2627 in (plate); NISA's T-beam model
/// 0.2557 in (table 24, 2.4 % below ours), the dissertation's plate 0.2184 in (table 23, four
/// modes). Tolerances: 10 % against NISA, 1 % between our two models.
#[test]
fn t_beam_beside_the_dissertation() {
    let tb = tbeam(40, 16, 1);
    let pl = equivalent_plate(20, 8, 1);
    let w10 = centre_under_10_kips(&tb);
    assert!(rel(w10, NISA_TABLE_18_STATIC_IN).abs() < 0.10, "{w10}");
    assert!(w10 > T_BEAM_TABLE_14_STATIC_IN);
    let (ht, hp) = (hs20_static_centre_in(&tb), hs20_static_centre_in(&pl));
    eprintln!(
        "HS20-44 static: T-beam {ht:.4} in, plate {hp:.4} in; NISA {NISA_TABLE_24_STATIC_IN}, \
         plate theory {PLATE_TABLE_23_STATIC_IN}"
    );
    assert!(rel(ht, NISA_TABLE_24_STATIC_IN).abs() < 0.10, "{ht}");
    assert!(rel(ht, hp).abs() < 0.01, "{ht} {hp}");
    assert!(ht > PLATE_TABLE_23_STATIC_IN);
}

/// Girders and diaphragms must fall on mesh lines; the model code of the FMI contract.
#[test]
fn t_beam_mesh_alignment_and_model_codes() {
    let err = FeDeck::new(FeParams {
        model: DeckModel::TBeam(TBeamSection::default()),
        nx: 20,
        ny: 6,
        modes: 2,
        deck: PlateParams::default(),
    })
    .unwrap_err();
    assert!(matches!(
        err,
        bridge_fe_model::FeError::MeshNotAligned {
            members: "girders",
            count: 4,
            elements: 6
        }
    ));
    assert_eq!(DeckModel::from_code(2).unwrap().code(), 2);
    assert_eq!(
        DeckModel::from_code(1).unwrap(),
        DeckModel::OrthotropicPlate
    );
    assert!(DeckModel::from_code(3).is_err());
}
