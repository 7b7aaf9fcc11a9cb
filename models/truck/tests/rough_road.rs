//! The rough-road set-up of tables 2–5 (example `rough_road`), cut down to one speed and a
//! few seeds so that it runs with the tests: the peak dynamic increments lie in a plausible
//! band and grow with the roughness on the same random stream.

use road_model::{RoadParams, RoadProfile};
use truck_model::{Crossing, TruckParams, cross};

/// 40 mph (m/s).
const SPEED: f64 = 40.0 * 0.44704;

/// The HS20-44 at 40 mph over 256 m of road of roughness `a` from `seed` (the example's run).
fn crossing(a: f64, seed: u64) -> Crossing {
    let road = RoadProfile::generate(&RoadParams {
        roughness: a,
        seed,
        // The rest is the dissertation's road: 256 m in 2048 intervals, the recursive
        // filter, one profile under both wheel tracks.
        ..RoadParams::default()
    })
    .unwrap();
    let defaults = TruckParams::default();
    let x0 = defaults.l[0] + defaults.l[1];
    let params = TruckParams {
        speed: SPEED,
        x0,
        ..defaults
    };
    let duration = (road.x_end() - x0) / SPEED - 1e-3;
    cross(params, 1e-3, duration, |wheel, x| {
        road.wheel_elevation(wheel, x)
            .map_err(|e| -> Box<dyn std::error::Error> { e.into() })
    })
    .unwrap()
}

#[test]
fn increments_are_plausible_and_grow_with_roughness() {
    for seed in 0..3 {
        let very_good = crossing(5e-6, seed);
        let good = crossing(16e-6, seed);
        let increments = |c: &Crossing| [c.susp_increment(), c.tire_increment()];
        for (kind, (v, g)) in ["suspension", "tire"]
            .iter()
            .zip(increments(&very_good).iter().zip(&increments(&good)))
        {
            println!("seed {seed} {kind}: A = 5e-6 {v:.3?}, A = 16e-6 {g:.3?}");
            for i in 0..6 {
                // Tables 2–5 span 22–92 %. Below 10 % the road would hardly load the
                // truck; above 100 % the peak would be twice the static force, the order of
                // a wheel hop, which these roads do not cause (checked below).
                assert!(
                    (0.10..1.0).contains(&v[i]),
                    "{kind} {} very good: {}",
                    i + 1,
                    v[i]
                );
                assert!(
                    (0.10..1.0).contains(&g[i]),
                    "{kind} {} good: {}",
                    i + 1,
                    g[i]
                );
                // Same stream, elevations √(16/5) = 1.79 times larger: more load on every
                // wheel (not 1.79 times: friction makes the response non-linear).
                assert!(g[i] > 1.05 * v[i], "{kind} {}: {} vs {}", i + 1, g[i], v[i]);
            }
        }
        for c in [&very_good, &good] {
            assert!(
                c.min_tire.iter().all(|&f| f > 0.0),
                "a tire left the road: {c:?}"
            );
            // Left and right see the same road: the same peaks up to round-off.
            for axle in 0..3 {
                let (l, r) = (c.peak_tire[2 * axle], c.peak_tire[2 * axle + 1]);
                assert!((l - r).abs() < 1e-6 * l, "axle {axle}: {l} vs {r}");
            }
        }
    }
}
