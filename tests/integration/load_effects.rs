//! Load effects of the plate decks against the beam and against statics: the whole
//! cross-section's moment and shear of a plate carried on two abutments are the beam's, by
//! equilibrium. The errors are printed (`--nocapture`) for docs/load_effects.md.
//!
//! Reasoning for the plate checks: cut the deck at `x_s`; the part `x < x_s` is held by the
//! support line `x = 0` and by the cut. Moments about the transverse axis through the cut give
//! `∫ M_x dy = R_0 x_s − Σ_{x_l < x_s} F_l (x_s − x_l)`, and the reaction `R_0 = Σ F_l (a − x_l)/a`
//! follows from the moments of the whole deck about `x = a`: the integrated moment is the
//! simply supported beam's, whatever the rigidities and the lateral positions (twisting
//! moments on the cut act about the longitudinal axis, and vanish at the free edges). In a
//! dynamic run the loads are joined by the inertia `−ρh ẅ`; with `D1 = 0` the uniform lateral
//! shape `Y = 1` is a Levy mode for every `m` (free edges: `M_y = −(Dy Y'' + D1 …) = 0`,
//! `V_y = 0`), every other lateral mode is mass-orthogonal to it (`∫Y dy = 0`), so only those
//! beam-like modes carry a section moment and the plate's integrated moment is exactly that of
//! the beam with `EI = Dx·b`, `m = ρh·b` under the same loads.

use bridge_beam_model::{Beam, BeamParams};
use bridge_fe_model::{FeDeck, FeParams};
use bridge_plate_model::{Plate, PlateParams};
use deck_model::{Effects, ModalDeck, MovingLoadSolver, PointLoad};

const P: f64 = 7.1e4;

/// Step `solver` over a crossing of one load at `speed` on lateral position `y` (first-order
/// hold), returning the effects at `x` (on the centre line) after every step.
fn crossing<D: ModalDeck>(deck: D, speed: f64, y: f64, x: f64, h: f64) -> Vec<Effects> {
    let length = *deck.supports().last().unwrap();
    let mut solver = MovingLoadSolver::new(deck, h).unwrap();
    let points = [solver.effect_point(x, 0.0)];
    let at = |t: f64| {
        [PointLoad {
            x: speed * t,
            y,
            force: P,
        }]
    };
    let mut out = [Effects::default()];
    (1..(length / speed / h) as usize)
        .map(|s| {
            let t = s as f64 * h;
            solver.step(h, &at(t - h), &at(t)).unwrap();
            solver.effects(&at(t), &points, &mut out);
            out[0]
        })
        .collect()
}

fn plate_params() -> PlateParams {
    PlateParams {
        zeta: 0.02,
        modes_m: 10,
        modes_n: 4,
        ..PlateParams::default()
    }
}

/// [`plate_params`] with D1 = 0 (no Poisson coupling), the plate whose section acts as the
/// equivalent beam's.
fn plate_without_poisson() -> PlateParams {
    PlateParams {
        d1: Some(0.0),
        ..plate_params()
    }
}

/// The beam of the same span, `EI = Dx·b`, `m = ρh·b`, damping, 10 modes.
fn equivalent_beam(p: &PlateParams) -> Beam {
    Beam::new(BeamParams {
        l: p.a,
        ei: p.dx * p.b,
        m: p.mass_per_area() * p.b,
        zeta: p.zeta,
        modes: 10,
        x_mon: 0.5 * p.a,
        ..BeamParams::default()
    })
    .unwrap()
}

/// Largest difference over the run, relative to the largest value.
fn relative(a: &[Effects], b: &[Effects], of: impl Fn(&Effects) -> f64) -> f64 {
    let peak = b.iter().map(|e| of(e).abs()).fold(0.0, f64::max);
    let diff = a
        .iter()
        .zip(b)
        .map(|(x, y)| (of(x) - of(y)).abs())
        .fold(0.0, f64::max);
    diff / peak
}

#[test]
fn the_plates_section_moment_is_the_beams() {
    let p = plate_without_poisson();
    let (speed, h) = (25.0, 1e-3);
    let plate = crossing(Plate::new(p.clone()).unwrap(), speed, 0.9, 0.5 * p.a, h);
    let beam = crossing(equivalent_beam(&p), speed, 0.0, 0.5 * p.a, h);
    let (em, ev) = (
        relative(&plate, &beam, |e| e.moment),
        relative(&plate, &beam, |e| e.shear),
    );
    println!(
        "Levy plate (D1 = 0, load 0.9 m off centre) vs beam EI = Dx b: moment {em:.1e}, shear {ev:.1e} of the peak"
    );
    assert!(em < 1e-9 && ev < 1e-9, "moment {em}, shear {ev}");
}

#[test]
fn a_centred_static_load_gives_the_beams_l_p_over_4() {
    let p = PlateParams {
        zeta: 0.3,
        ..plate_without_poisson()
    };
    let h = 1e-3;
    let load = [PointLoad {
        x: 0.5 * p.a,
        y: 0.0,
        force: P,
    }];
    let mut solver = MovingLoadSolver::new(Plate::new(p.clone()).unwrap(), h).unwrap();
    let points = [solver.effect_point(0.5 * p.a, 0.0)];
    for _ in 0..8000 {
        solver.step_constant(h, &load).unwrap();
    }
    let mut out = [Effects::default()];
    solver.effects(&load, &points, &mut out);
    let err = out[0].moment / (P * p.a / 4.0) - 1.0;
    println!("Levy plate, centred static load: integrated M/(L P/4) - 1 = {err:.1e}");
    assert!(err.abs() < 1e-9, "{err}");
    // The moment per unit width is the plain modal sum of −Dx w_xx (D1 = 0): across the width
    // it integrates to the plain modal sum of the section moment, which the beam-like modes
    // alone carry: the beam's plain sum with the same 10 half-waves (−4.0 % of PL/4 at
    // midspan under the load, the 1/n² tail the static correction removes from M).
    let n = 40;
    let across: Vec<_> = (0..=n)
        .map(|j| solver.effect_point(0.5 * p.a, -0.5 * p.b + p.b * j as f64 / n as f64))
        .collect();
    let mut values = vec![Effects::default(); across.len()];
    solver.effects(&load, &across, &mut values);
    let simpson: f64 = values
        .iter()
        .enumerate()
        .map(|(j, e)| {
            let w = if j == 0 || j == n {
                1.0
            } else if j % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * e.moment_per_width
        })
        .sum::<f64>()
        * p.b
        / (3.0 * n as f64);
    let beam = equivalent_beam(&p);
    let mut plain = 0.0;
    let (mut m, mut v) = (vec![0.0; 10], vec![0.0; 10]);
    beam.section_modes(0.5 * p.a, &mut m, &mut v);
    beam.for_each_mode(0.5 * p.a, |k, phi| {
        plain += m[k] * P * phi / (beam.modal_mass() * beam.omega(k).powi(2));
    });
    let err = simpson / plain - 1.0;
    println!(
        "  the moment per width integrated across: {err:.1e} from the beam's plain modal sum ({:.1e} from PL/4)",
        plain / (P * p.a / 4.0) - 1.0
    );
    assert!(err.abs() < 1e-4, "{simpson} vs {plain}");
    assert!(
        values[n / 2].moment_per_width > simpson / p.b,
        "peaks under the load"
    );
}

#[test]
fn the_fe_decks_section_moment_is_close_to_the_beams() {
    let p = plate_without_poisson();
    let (speed, h) = (25.0, 1e-3);
    let fe = FeDeck::new(FeParams::plate(p.clone(), 20, 8, 20)).unwrap();
    let fe = crossing(fe, speed, 0.9, 0.5 * p.a, h);
    let beam = crossing(equivalent_beam(&p), speed, 0.0, 0.5 * p.a, h);
    let (em, ev) = (
        relative(&fe, &beam, |e| e.moment),
        relative(&fe, &beam, |e| e.shear),
    );
    println!("FE deck 20 x 8 (D1 = 0) vs beam: moment {em:.1e}, shear {ev:.1e} of the peak");
    assert!(em < 5e-3 && ev < 2e-2, "moment {em}, shear {ev}");
}

#[test]
fn the_acceleration_is_the_second_rate_of_the_deflection() {
    let p = plate_params();
    let h = 1e-4;
    let run = crossing(Plate::new(p.clone()).unwrap(), 25.0, 0.9, 0.5 * p.a, h);
    let peak = run.iter().map(|e| e.accel.abs()).fold(0.0, f64::max);
    let worst = run
        .windows(3)
        .map(|w| ((w[0].w - 2.0 * w[1].w + w[2].w) / (h * h) - w[1].accel).abs())
        .fold(0.0, f64::max);
    println!(
        "plate acceleration against the second difference of w: {:.1e} of the peak",
        worst / peak
    );
    assert!(worst < 1e-2 * peak, "{worst} vs peak {peak}");
}
