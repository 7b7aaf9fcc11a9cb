//! Load-equalizing axle groups: statics (the weight, equal axles in a group on any ground),
//! the equalizer's mode against its hand formula, energy on a smooth road, and the checks.

use approx::assert_relative_eq;
use vehicle_api::VehicleModel;
use vehicle_model::{G, Preset, Vehicle, VehicleError, VehicleParams, WHEELS};

const KIP: f64 = 4448.2216152605;

fn axle_loads(v: &Vehicle) -> Vec<f64> {
    VehicleModel::axle_loads(v)
}

/// A steer axle and a tridem on one body, the tridem's springs deliberately unequal.
fn tridem_truck(groups: bool) -> VehicleParams {
    let mut p = Preset::Class9.params();
    p.axles = 4;
    p.axle_x = [-3.0, 2.0, 3.3, 4.6, 0.0];
    p.m_axle = [600.0, 900.0, 900.0, 900.0, 0.0];
    p.k_susp = [0.3e6, 0.8e6, 1.0e6, 1.3e6, 0.0];
    p.m_body = 25_000.0;
    p.group = if groups { [0, 1, 1, 1, 0] } else { [0; 5] };
    p
}

#[test]
fn class9_stands_on_12_34_34_kips_with_equal_tandem_axles() {
    let v = Vehicle::new(Preset::Class9.params()).unwrap();
    let f = v.tire_forces();
    assert_relative_eq!(
        f.iter().sum::<f64>(),
        v.params().weight(),
        max_relative = 1e-12
    );
    let axles = axle_loads(&v);
    let groups = [axles[0], axles[1] + axles[2], axles[3] + axles[4]];
    for (got, want) in groups.iter().zip([12.0, 34.0, 34.0]) {
        assert_relative_eq!(got / KIP, want, max_relative = 0.01);
    }
    for (a, b) in [(1, 2), (3, 4)] {
        assert_relative_eq!(axles[a], axles[b], max_relative = 0.01);
    }
}

#[test]
fn a_tridem_shares_its_load_equally_whatever_its_springs() {
    let v = Vehicle::new(tridem_truck(true)).unwrap();
    let loads = axle_loads(&v);
    assert_relative_eq!(
        loads.iter().sum::<f64>(),
        v.params().weight(),
        max_relative = 1e-12
    );
    // Two supports, the steer and the tridem: the lever rule about the tridem's centre.
    let p = v.params();
    let centre = p.axle_x[2];
    let body = p.m_body * G;
    let steer = body * centre / (centre - p.axle_x[0]) + p.m_axle[0] * G;
    assert_relative_eq!(loads[0], steer, max_relative = 1e-9);
    for k in 2..4 {
        assert_relative_eq!(loads[k], loads[1], max_relative = 1e-9);
    }
    // The same springs without the equalizers do not share it (the test can fail): here
    // the body pitches until the last axle would pull.
    assert!(matches!(
        Vehicle::new(tridem_truck(false)),
        Err(VehicleError::TireInTension { wheel: 7, .. })
    ));
}

#[test]
fn a_tandem_stays_equalized_on_uneven_ground() {
    // Axle 2 on a 3 cm step, axle 3 not: the equalizer turns, the loads stay equal.
    let mut r = [0.0; WHEELS];
    r[2] = 0.03;
    r[3] = 0.03;
    let mut p = Preset::Class9.params();
    let mut v = Vehicle::new(p.clone()).unwrap();
    v.settle(r).unwrap();
    let f = v.tire_forces();
    let (a2, a3) = (f[2] + f[3], f[4] + f[5]);
    assert_relative_eq!(a2, a3, max_relative = 1e-9);
    assert_relative_eq!(f.iter().sum::<f64>(), p.weight(), max_relative = 1e-12);
    p.group = [0; 5];
    let mut rigid = Vehicle::new(p).unwrap();
    rigid.settle(r).unwrap();
    let f = rigid.tire_forces();
    assert!((f[2] + f[3]) > 1.2 * (f[4] + f[5]), "{f:?}");
}

#[test]
fn the_equalizer_mode_matches_its_hand_formula() {
    // Massless axles with undamped series springs under a body too heavy to move: each
    // side's equalizer swings on the two springs k_eq, ω² = 2 k_eq / m_eq.
    let mut p = tridem_truck(true);
    p.axles = 3;
    p.group = [0, 1, 1, 0, 0];
    p.m_axle = [0.0; 5];
    p.c_susp = [0.0; 5];
    p.c_tire = [0.0; 5];
    p.k_susp = [0.5e6, 1.0e6, 1.0e6, 0.0, 0.0];
    p.m_body *= 1e4;
    p.i_pitch = p.m_body * 25.0;
    p.i_roll = p.m_body;
    let k_eq = 1.0e6 * p.k_tire[1] / (1.0e6 + p.k_tire[1]);
    let hand = (2.0 * k_eq / p.m_equalizer).sqrt() / (2.0 * std::f64::consts::PI);
    let v = Vehicle::new(p).unwrap();
    let f = v.natural_frequencies();
    // Three body modes, then the two equalizers (left and right).
    assert_eq!(f.len(), 5, "{f:?}");
    for got in &f[3..] {
        assert_relative_eq!(*got, hand, max_relative = 1e-3);
    }
    // And with class 9's axles it is the highest mode, far above the body's.
    let f = Vehicle::new(Preset::Class9.params())
        .unwrap()
        .natural_frequencies();
    assert!(f[f.len() - 1] > 20.0 && f[0] < 3.0, "{f:?}");
}

/// Steps `v` on a flat held road for `n` steps of `h`, returning the energies after each.
fn energies(v: &mut Vehicle, n: usize, h: f64) -> Vec<f64> {
    (0..n)
        .map(|s| {
            v.step(s as f64 * h, h, &[0.0; WHEELS]).unwrap();
            v.energy()
        })
        .collect()
}

/// Released from rest on a rough patch onto the smooth road: every mode rings, the
/// equalizers' too.
fn released(p: VehicleParams) -> Vehicle {
    let rough: [f64; WHEELS] = std::array::from_fn(|i| 0.01 * ((i * 7 % 5) as f64 - 2.0));
    let mut v = Vehicle::new(p).unwrap();
    v.settle(rough).unwrap();
    v
}

#[test]
fn energy_is_kept_undamped_and_only_lost_with_dampers_on_a_smooth_road() {
    let mut p = Preset::Class9.params();
    p.c_susp = [0.0; 5];
    p.c_tire = [0.0; 5];
    p.c_equalizer = 0.0;
    let rest = Vehicle::new(p.clone()).unwrap().energy();
    // Undamped: RK4 only loses energy (≈ (ωh)⁶/144 a step of the 25 Hz equalizer modes),
    // never gains it, and the loss falls at its order when the step is halved: the
    // equalizers' coupling is conservative.
    let loss = |h: f64| {
        let mut v = released(p.clone());
        v.step(0.0, h, &[0.0; WHEELS]).unwrap();
        let start = v.energy();
        let e = energies(&mut v, (3.0 / h) as usize, h);
        let gain = e.iter().map(|x| x - start).fold(f64::MIN, f64::max);
        assert!(gain < 1e-4 * (start - rest), "h = {h}: gains {gain} J");
        (start - e[e.len() - 1]) / (start - rest)
    };
    let (coarse, fine) = (loss(1e-3), loss(0.5e-3));
    assert!(coarse > 0.0 && coarse < 1e-3, "{coarse}");
    assert!(fine < coarse / 16.0, "{coarse} then {fine}");
    // Damped: the energy falls every step, by more than half in 3 s.
    let mut damped = released(Preset::Class9.params());
    let rest = Vehicle::new(Preset::Class9.params()).unwrap().energy();
    let e = energies(&mut damped, 3000, 1e-3);
    for w in e.windows(2) {
        assert!(w[1] <= w[0] + 1e-9 * (e[0] - rest), "{} > {}", w[1], w[0]);
    }
    assert!(e[e.len() - 1] - rest < 0.5 * (e[0] - rest));
}

#[test]
fn bad_groups_are_refused_by_name() {
    let refused = |f: fn(&mut VehicleParams)| {
        let mut p = Preset::Class9.params();
        f(&mut p);
        match Vehicle::new(p) {
            Err(VehicleError::InvalidParameter { name, .. }) => name,
            other => panic!("{other:?}"),
        }
    };
    assert_eq!(refused(|p| p.group = [1, 0, 0, 0, 0]), "group[1]");
    assert_eq!(refused(|p| p.group = [0, 1, 2, 1, 0]), "group[2]");
    assert_eq!(
        refused(|p| p.group[3..].copy_from_slice(&[6, 6])),
        "group[4]"
    );
    assert_eq!(refused(|p| p.group[0] = -1), "group[1]");
    assert_eq!(refused(|p| p.m_equalizer = 0.0), "m_equalizer");
    assert_eq!(refused(|p| p.c_equalizer = -1.0), "c_equalizer");
    assert_eq!(refused(|p| p.c_equalizer = f64::NAN), "c_equalizer");
    // Every axle on one walking beam holds no pitch: refused, not a singular solve.
    let mut p = Preset::HalfCar.params();
    p.group = [1, 1, 0, 0, 0];
    assert_eq!(Vehicle::new(p).unwrap_err(), VehicleError::Singular);
}

#[test]
fn every_preset_stands_on_its_documented_loads() {
    // The axle loads of docs/vehicles.md, in kN or kips, each to 1 %; class 9 by axle group.
    let kn = 1e3;
    let table: [(Preset, &[f64], f64); 5] = [
        (Preset::SprungMass, &[56.4], kn),
        (Preset::QuarterCar, &[5.64], kn),
        (Preset::HalfCar, &[70.4, 106.1], kn),
        (Preset::Hs20Rigid, &[7.0, 33.9, 31.0], KIP),
        (Preset::Class9, &[12.0, 17.0, 17.0, 17.0, 17.0], KIP),
    ];
    for (preset, loads, unit) in table {
        let v = Vehicle::new(preset.params()).unwrap();
        let got = axle_loads(&v);
        assert_eq!(got.len(), loads.len(), "{preset:?}");
        for (g, want) in got.iter().zip(loads) {
            assert_relative_eq!(g / unit, *want, max_relative = 0.01);
        }
        assert_relative_eq!(
            got.iter().sum::<f64>(),
            v.params().weight(),
            max_relative = 1e-12
        );
    }
    // The HS20 rigid body weighs the dissertation's 71.94 kips.
    let hs20 = Vehicle::new(Preset::Hs20Rigid.params()).unwrap();
    assert_relative_eq!(hs20.params().weight() / KIP, 71.94, max_relative = 1e-3);
}

/// A vehicle known by its axles alone stands on its own axle loads (to 1e-6): a 2S3 with a
/// tridem (three supports, statically indeterminate) and a two-axle truck.
#[test]
fn a_weighed_vehicle_stands_on_its_axle_loads() {
    for (loads, spacings) in [
        (
            vec![60e3, 110e3, 80e3, 80e3, 80e3],
            vec![3.2, 5.4, 1.2, 1.2],
        ),
        (vec![30e3, 70e3], vec![5.5]),
    ] {
        let table = vehicle_model::table::Table::weighed(&loads, &spacings, 1.8).unwrap();
        let model = Vehicle::new(table.params(&|_| Err(String::new())).unwrap()).unwrap();
        let axles = axle_loads(&model);
        for (k, f) in loads.iter().enumerate() {
            assert!(
                (axles[k] / f - 1.0).abs() < 1e-6,
                "axle {k}: {} vs {f}",
                axles[k]
            );
        }
    }
    assert!(vehicle_model::table::Table::weighed(&[1e4; 6], &[3.0; 5], 1.8).is_err());
}
