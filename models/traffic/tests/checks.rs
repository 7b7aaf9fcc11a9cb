//! Physics and statistics checks of the traffic crate that can fail: closed forms of the
//! static path, superposition, the influence path against the direct one, and the generated
//! traffic against the published statistics it was drawn from.

use traffic::calibration::{auxerre_sample, fraction_below, headways, largest_difference, moments};
use traffic::events::{Event, events};
use traffic::influence::{InfluenceLines, LaneLine, ModalStatics};
use traffic::static_effects::{Direct, Peak, all_peaks, event_peaks};
use traffic::{Direction, Flow, Generator, Headway, TrafficModel, Vehicle, generate};

const L: f64 = 30.0;

fn beam(spans: usize, modes: usize) -> beam::Beam {
    beam::Beam::new(beam::BeamParams {
        l: L,
        modes,
        spans,
        x_mon: -1.0,
        ..beam::BeamParams::default()
    })
    .unwrap()
}

fn lanes() -> Vec<LaneLine> {
    vec![
        LaneLine { y: 1.8, track: 1.8 },
        LaneLine {
            y: -1.8,
            track: 1.8,
        },
    ]
}

fn truck(time: f64, lane: usize, direction: Direction, loads: &[f64], spacings: &[f64]) -> Vehicle {
    Vehicle {
        time,
        lane,
        direction,
        speed: 20.0,
        loads: loads.to_vec(),
        spacings: spacings.to_vec(),
    }
}

fn peaks_of(lines: &InfluenceLines, vehicles: &[Vehicle]) -> Vec<Vec<Peak>> {
    let ev = events(vehicles, lines.length());
    all_peaks(lines, vehicles, &ev, 0.1).unwrap()
}

/// One vehicle's event gives the closed forms of the simply supported span at its worst
/// position: two equal axles P, s apart: M = P(L − s)/2 at midspan (one axle there); one axle: w = PL³/48EI (to the
/// 40-mode truncation, 1e-4) and V just right of the quarter point = 3P/4.
#[test]
fn a_single_vehicle_gives_the_closed_forms() {
    let deck = beam(1, 40);
    let ei = deck.params().ei;
    let statics = ModalStatics::new(deck, &[(0.5 * L, 0.0), (0.25 * L, 0.0)]);
    let lines = InfluenceLines::new(&statics, &lanes(), 0.1).unwrap();
    let p = 100e3;
    for direction in [Direction::Forward, Direction::Backward] {
        let pair = [truck(0.0, 1, direction, &[p, p], &[4.0])];
        let peaks = &peaks_of(&lines, &pair)[0];
        let m = p * (L - 4.0) / 2.0;
        assert!(
            (peaks[1].value / m - 1.0).abs() < 1e-9,
            "{direction:?} {:?} vs {m}",
            peaks[1]
        );
        let single = [truck(0.0, 2, direction, &[p], &[])];
        let peaks = &peaks_of(&lines, &single)[0];
        let w = p * L.powi(3) / (48.0 * ei);
        assert!(
            (peaks[0].value / w - 1.0).abs() < 1e-4,
            "{:?} vs {w}",
            peaks[0]
        );
        assert!((peaks[1].value / (p * L / 4.0) - 1.0).abs() < 1e-9);
        // Shear at the quarter point: 3P/4 with the load just past it (forward: the load
        // leaves the left part; backward: it has just arrived on the right), sign + either way.
        let v = peaks[5].value;
        assert!((v.abs() / (0.75 * p) - 1.0).abs() < 1e-2, "{v}");
    }
}

/// Two identical vehicles side by side double every effect of one on a beam; on a plate,
/// two lanes symmetric about the centre line double the centre deflection of one.
#[test]
fn two_identical_vehicles_side_by_side_double_a_linear_effect() {
    let one = |lane| {
        truck(
            1.0,
            lane,
            Direction::Forward,
            &[50e3, 90e3, 90e3],
            &[3.5, 1.3],
        )
    };
    let deck = beam(2, 30);
    let statics = ModalStatics::new(deck, &[(15.0, 0.0), (30.0, 0.0), (45.0, 0.0)]);
    let lines = InfluenceLines::new(&statics, &lanes(), 0.1).unwrap();
    let single = &peaks_of(&lines, &[one(1)])[0];
    let both = &peaks_of(&lines, &[one(1), one(2)])[0];
    for (s, b) in single.iter().zip(both) {
        assert!(
            (b.value - 2.0 * s.value).abs() <= 1e-12 * s.value.abs().max(1e-30),
            "{s:?} {b:?}"
        );
    }
    let plate = plate::Plate::new(plate::PlateParams {
        modes_m: 8,
        modes_n: 4,
        ..plate::PlateParams::default()
    })
    .unwrap();
    let a = plate.params().a;
    let statics = ModalStatics::new(plate, &[(0.5 * a, 0.0)]);
    let lines = InfluenceLines::new(&statics, &lanes(), 0.1).unwrap();
    let single = &peaks_of(&lines, &[one(1)])[0];
    let both = &peaks_of(&lines, &[one(1), one(2)])[0];
    assert!(single[0].value > 0.0);
    assert!(
        (both[0].value / (2.0 * single[0].value) - 1.0).abs() < 1e-9,
        "{single:?} {both:?}"
    );
}

/// The influence path agrees with the deck's static solution for the axles on the deck at each
/// instant, event by event, over two hours of generated two-way traffic: to 1e-9 of the
/// largest value for M and V on a simply supported span (the lines are exact there), to 1e-4
/// for w and for a two-span continuous beam (linear interpolation between nodes 0.1 m apart,
/// measured errors near 1e-6).
#[test]
fn the_influence_path_agrees_with_the_direct_solution() {
    let model = TrafficModel::auxerre();
    let vehicles = generate(&Generator {
        model,
        seed: 5,
        days: 2.0 / 24.0,
        no_overlap: 2.0 * L,
    })
    .unwrap();
    assert!(vehicles.len() > 300, "{}", vehicles.len());
    for (spans, m_tol) in [(1, 1e-9), (2, 1e-4)] {
        let deck = beam(spans, 30);
        let length = L * spans as f64;
        let sections = [(0.5 * L, 0.0), (0.37 * length, 0.0), (L, 0.0)];
        let statics = ModalStatics::new(deck, &sections);
        let lines = InfluenceLines::new(&statics, &lanes(), 0.1).unwrap();
        let direct = Direct {
            statics,
            lanes: lanes(),
        };
        let ev: Vec<Event> = events(&vehicles, length);
        assert!(ev.iter().any(|e| e.vehicles.len() > 1), "multiple presence");
        let fast = all_peaks(&lines, &vehicles, &ev, 0.1).unwrap();
        let slow = all_peaks(&direct, &vehicles, &ev, 0.1).unwrap();
        let scale: Vec<f64> = (0..fast[0].len())
            .map(|k| slow.iter().map(|p| p[k].value.abs()).fold(0.0, f64::max))
            .collect();
        for (f, s) in fast.iter().zip(&slow) {
            for (k, (a, b)) in f.iter().zip(s).enumerate() {
                let tol = if k % 3 == 0 { 1e-4 } else { m_tol };
                assert!(
                    (a.value - b.value).abs() <= tol * scale[k],
                    "spans {spans} effect {k}: {a:?} vs {b:?}"
                );
            }
        }
    }
}

/// A vehicle in a lane the bridge does not have is refused with its index and lane.
#[test]
fn a_vehicle_in_a_missing_lane_is_refused() {
    let statics = ModalStatics::new(beam(1, 10), &[(15.0, 0.0)]);
    let lines = InfluenceLines::new(&statics, &lanes(), 0.5).unwrap();
    let v = [truck(0.0, 3, Direction::Forward, &[1e4], &[])];
    let e = all_peaks(&lines, &v, &events(&v, L), 0.1)
        .unwrap_err()
        .to_string();
    assert!(e.contains("lane 3") && e.contains("lanes 1 to 2"), "{e}");
    let mut w = lines.lanes().to_vec();
    w[0].y = 40.0;
    let plate = plate::Plate::new(plate::PlateParams {
        modes_m: 2,
        modes_n: 2,
        ..plate::PlateParams::default()
    })
    .unwrap();
    let e = InfluenceLines::new(&ModalStatics::new(plate, &[(10.0, 0.0)]), &w, 0.5)
        .unwrap_err()
        .to_string();
    assert!(e.contains("lane 1") && e.contains("on the deck"), "{e}");
    let _ = event_peaks::<InfluenceLines>;
}

/// The same seed gives the same stream; another seed another.
#[test]
fn a_seed_reproduces_the_traffic() {
    let g = |seed| Generator {
        model: TrafficModel::auxerre(),
        seed,
        days: 0.05,
        no_overlap: L,
    };
    let (a, b, c) = (
        generate(&g(1)).unwrap(),
        generate(&g(1)).unwrap(),
        generate(&g(2)).unwrap(),
    );
    assert_eq!(a, b);
    assert_ne!(a, c);
    assert!(a.windows(2).all(|w| w[0].time <= w[1].time));
}

/// The generated Auxerre traffic against its published statistics (docs/traffic.md has the
/// numbers): 20 days, about 130 000 trucks. Tolerances are about five standard errors of the
/// sample: GVW mean of the 5-axle trucks of each direction within 1 % of the mixture's
/// (truncated) mean, every 50 kN bin of their GVW histogram within 0.6 percentage points of
/// the mixture's probability, the class shares within 0.6 points, the mean of every spacing of
/// the 5-axle class within 0.5 %, the daily flow within 1 %.
#[test]
fn generated_traffic_matches_the_published_statistics() {
    for lane in auxerre_sample().unwrap() {
        let n = lane.lane;
        assert!(
            (lane.per_day / lane.model_per_day - 1.0).abs() < 0.01,
            "lane {n}: {lane:?}"
        );
        for c in &lane.classes {
            assert!(
                (c.share - c.model_share).abs() < 0.006,
                "{n} {}: {}",
                c.name,
                c.share
            );
        }
        let five = &lane.classes[3];
        for mean in [five.model_gvw_mean, five.mixture_mean] {
            assert!(
                (five.gvw_mean / mean - 1.0).abs() < 0.01,
                "{n}: {} vs {mean}",
                five.gvw_mean
            );
        }
        let worst = largest_difference(&five.bins);
        assert!(worst < 0.006, "lane {n} worst GVW bin {worst}");
        for (k, (got, want)) in five.spacings.iter().enumerate() {
            assert!(
                (got / want - 1.0).abs() < 0.005,
                "{n} s{}: {got} vs {want}",
                k + 1
            );
        }
    }
}

/// Headways at a steady 100 trucks an hour: the measured model's fraction below 1.5 s, 2.5 s
/// and 4 s within 0.5 points of its table (the minimum gap moves a few of the shortest) and the
/// mean headway within 1 % of 36 s; free flow: Poisson, the fraction below 36 s within 0.5
/// points of 1 − e⁻¹; congestion: the mean headway (L + 5 m)/v within 1 %.
#[test]
fn headways_follow_their_models() {
    let steady = |headway: Headway| {
        let mut model = TrafficModel::auxerre();
        model.lanes.truncate(1);
        model.lanes[0].flow = Flow::per_day(2400.0, 1.0);
        model.lanes[0].headway = headway;
        let v = generate(&Generator {
            model,
            seed: 9,
            days: 25.0,
            no_overlap: L,
        })
        .unwrap();
        (headways(&v, 1), v)
    };
    let table = traffic::auxerre::headway_table();
    let f = table.cdf_table(100.0);
    let (h, _) = steady(Headway::Measured(table));
    for (t, i) in [(1.5, 150), (2.5, 250), (4.0, 400)] {
        let got = fraction_below(&h, t);
        assert!((got - f[i]).abs() < 0.005, "F({t}) {got} vs {}", f[i]);
    }
    let (mean, _) = moments(&h);
    assert!((mean / 36.0 - 1.0).abs() < 0.01, "{mean}");
    let (h, _) = steady(Headway::FreeFlow);
    let got = fraction_below(&h, 36.0);
    assert!((got - (1.0 - (-1f64).exp())).abs() < 0.005, "{got}");
    let gap = traffic::Normal {
        mean: 5.0,
        sd: 0.25,
    };
    let (h, v) = steady(Headway::Congested {
        gap,
        speed: 30.0 / 3.6,
    });
    let (mean, _) = moments(&h);
    let lengths: Vec<f64> = v.iter().map(Vehicle::length).collect();
    let (lead, _) = moments(&lengths);
    let expected = (lead + 5.0) / (30.0 / 3.6);
    assert!((mean / expected - 1.0).abs() < 0.01, "{mean} vs {expected}");
}
