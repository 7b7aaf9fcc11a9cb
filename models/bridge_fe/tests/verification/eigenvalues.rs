//! Eigenvalues: convergence of the BFS mesh to the Levy plate at O(h⁴), published cases.

use crate::support::{fe_sorted, levy_sorted, ratio_params, rel};
use bridge_plate_model::Plate;
use bridge_plate_model::reference::{GORMAN_NU, GORMAN_TABLE_6, JAYARAMAN_NU, JAYARAMAN_TABLE_7};

/// Index of the Levy mode `(m, n)` in the ascending list of all modes of `p`.
fn sorted_index(p: &bridge_plate_model::PlateParams, m: usize, n: usize) -> usize {
    let plate = Plate::new(p.clone()).unwrap();
    let l = plate.find(m, n).unwrap().1.lambda2;
    levy_sorted(p).iter().position(|v| *v == l).unwrap()
}

/// Isotropic square plate of table 6 (ν = 0.333), lowest 8 modes on 4×4, 8×8, 16×16 meshes.
/// The BFS element is conforming, so every FE value lies above the Levy value, and the error
/// falls by 2⁴ per halving: measured rates 3.3–4.0 from 4×4 to 8×8 and 3.87–3.99 from 8×8 to
/// 16×16 (1.2e-6 for (1,1) and ≤ 9e-5 for the 8th mode on 16×16). The 8×8 mesh is already
/// within 0.14 % for all eight and within 0.03 % for the four published modes.
#[test]
fn isotropic_square_converges_at_fourth_order() {
    let p = ratio_params(1.0, 1.0, 1.0, GORMAN_NU, 4, 4);
    let levy = levy_sorted(&p);
    let errs: Vec<Vec<f64>> = [4, 8, 16]
        .iter()
        .map(|&n| {
            fe_sorted(&p, n, n, 8)
                .iter()
                .zip(&levy)
                .map(|(f, l)| rel(*f, *l))
                .collect()
        })
        .collect();
    for k in 0..8 {
        assert!(errs.iter().all(|e| e[k] > 0.0), "mode {k}: {errs:?}");
        let rate = (errs[1][k] / errs[2][k]).log2();
        assert!(rate > 3.8 && rate < 4.2, "mode {k}: rate {rate}");
        assert!(errs[1][k] < 1.5e-3, "8×8 mode {k}: {}", errs[1][k]);
    }
    // The published values (four digits), identified by (m, n) in the Levy list.
    let fe8 = fe_sorted(&p, 8, 8, 8);
    for r in GORMAN_TABLE_6 {
        let i = sorted_index(&p, r.m, r.n);
        assert!(rel(fe8[i], r.lambda2).abs() < 1e-3, "{r:?}: {}", fe8[i]);
    }
}

/// All nine plates of table 7 (Jayaraman et al., ν_xy = 0.3, D1 = ν·Dy): on an 8×8 mesh the FE
/// values of the four published modes are within 0.2 % of the published numbers and above the
/// Levy values by less than 0.15 %.
#[test]
fn table_7_orthotropic_on_a_moderate_mesh() {
    for case in JAYARAMAN_TABLE_7 {
        let p = ratio_params(1.0, case.dx_dy, case.h_dy, JAYARAMAN_NU, 3, 4);
        let levy = levy_sorted(&p);
        let fe = fe_sorted(&p, 8, 8, 8);
        for r in case.values {
            let i = sorted_index(&p, r.m, r.n);
            let over = rel(fe[i], levy[i]);
            assert!(over > 0.0 && over < 1.5e-3, "{case:?} {r:?}: {over}");
            assert!(
                rel(fe[i], r.lambda2).abs() < 2e-3,
                "{case:?} {r:?}: {}",
                fe[i]
            );
        }
    }
}

/// The chapter VII T-beam deck (default parameters, D1 = 0): its weak lateral rigidity crowds
/// many modes of categories I and II into a narrow band; the FE list follows the complete Levy
/// list mode for mode (lowest 12 within 0.3 % on a 16 × 8 mesh), none missed or duplicated.
#[test]
fn t_beam_deck_mode_for_mode() {
    let p = bridge_plate_model::PlateParams {
        modes_m: 4,
        modes_n: 8,
        ..bridge_plate_model::PlateParams::default()
    };
    let levy = levy_sorted(&p);
    let fe = fe_sorted(&p, 16, 8, 12);
    // `zip` stops at the shorter list: both must hold the 12 modes compared.
    assert_eq!(fe.len(), 12, "FE modes");
    assert!(levy.len() >= fe.len(), "{} Levy modes", levy.len());
    for (k, (f, l)) in fe.iter().zip(&levy).enumerate() {
        let d = rel(*f, *l);
        assert!(d > -1e-9 && d < 3e-3, "mode {k}: FE {f} Levy {l}");
    }
}

/// The deck's modes are mass-normalised and satisfy `K φ = ω² M φ`: `φᵢᵀ M φⱼ = δᵢⱼ` to 1e-9
/// and the residual `‖K φ − ω² M φ‖ / ‖K φ‖` below 1e-5 (the eigenvalue converges to 1e-12,
/// the vector to about its square root) for the 12 lowest modes of the T-beam deck plate.
#[test]
fn modes_are_mass_normalised_eigenvectors() {
    use bridge_fe_model::{FeDeck, FeParams};
    let deck = FeDeck::new(FeParams::plate(
        bridge_plate_model::PlateParams::default(),
        16,
        8,
        12,
    ))
    .unwrap();
    let (k, m) = (deck.stiffness(), deck.mass());
    let n = k.order();
    // The deck keeps shapes at the nodes; the same (deterministic) solve gives them in
    // equation order, with the same frequencies.
    let mesh = deck.mesh();
    let (x0, y0) = mesh.node_position(3, 2);
    assert!(deck.mode_shape(0, x0, y0).abs() > 0.0);
    let pairs = bridge_fe_model::lowest_modes(
        k,
        m,
        deck.stiffness_factor(),
        12,
        &bridge_fe_model::EigenSettings::default(),
    )
    .unwrap();
    let mut kv = vec![0.0; n];
    let mut mv = vec![0.0; n];
    for i in 0..12 {
        let v = pairs.vector(i);
        for j in 0..12 {
            let mij = m.inner(v, pairs.vector(j));
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((mij - want).abs() < 1e-9, "({i},{j}) {mij}");
        }
        k.mul_vec(v, &mut kv);
        m.mul_vec(v, &mut mv);
        let w2 = pairs.values[i];
        let res: f64 = kv
            .iter()
            .zip(&mv)
            .map(|(a, b)| (a - w2 * b).powi(2))
            .sum::<f64>()
            .sqrt();
        let norm: f64 = kv.iter().map(|a| a * a).sum::<f64>().sqrt();
        assert!(res / norm < 1e-5, "mode {i}: residual {}", res / norm);
        assert!((w2.sqrt() - deck.modes()[i].omega).abs() < 1e-9 * deck.modes()[i].omega);
        assert_eq!(deck.modes()[i].modal_mass, 1.0);
    }
}

/// Table 16, Wu's plate (b/a = 1/3): our FE (24 × 8) beside NISA's shell model and the
/// dissertation's MATLAB Levy values, modes identified by (m, n) in our Levy list. Ours:
/// 9.466, 39.830, 38.233, 86.478 for (1,1), (1,2), (2,1), (2,2), within 0.1 % of the MATLAB
/// column (its 0.1-step root search) and of our Levy values; NISA is 0.06 % above for (1,1) and
/// up to 1.2 % below for the others (a shell with transverse shear, on an unknown mesh).
#[test]
fn table_16_wu_plate_beside_nisa() {
    use bridge_fe_model::reference::NISA_TABLE_16;
    let p = bridge_plate_model::reference::wu_plate(3, 3);
    let levy = levy_sorted(&p);
    let fe = {
        let deck =
            bridge_fe_model::FeDeck::new(bridge_fe_model::FeParams::plate(p.clone(), 24, 8, 10))
                .unwrap();
        // λ² with D (= Dy) for the isotropic plate, as the table.
        deck.modes().iter().map(|m| m.lambda2).collect::<Vec<_>>()
    };
    for ((m, n), _f, nisa, matlab) in NISA_TABLE_16 {
        let i = sorted_index(&p, m, n);
        assert!(
            rel(fe[i], levy[i]).abs() < 1e-3,
            "({m},{n}) {} {}",
            fe[i],
            levy[i]
        );
        assert!(
            rel(fe[i], nisa).abs() < 0.015,
            "({m},{n}) FE {} NISA {nisa}",
            fe[i]
        );
        assert!(
            rel(fe[i], matlab).abs() < 2e-3,
            "({m},{n}) FE {} MATLAB {matlab}",
            fe[i]
        );
    }
}
