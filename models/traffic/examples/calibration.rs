//! Prints, as Markdown, how close 20 days of the built-in Auxerre traffic (seed 2026) come to
//! the published statistics they are drawn from: docs/traffic.md quotes this output.
//! Run: `cargo run --release -p traffic-model --example calibration`.

use traffic::calibration::{auxerre_sample, fraction_below, largest_difference, moments};

fn main() {
    for lane in auxerre_sample().expect("the built-in model generates") {
        println!("\n### Lane {}\n", lane.lane);
        println!(
            "trucks/day: generated {:.0}, model {:.0}\n",
            lane.per_day, lane.model_per_day
        );
        println!(
            "| class | share gen. % | model % | GVW mean gen. kN | model kN | worst 50 kN bin (points) | spacing means gen./model m |"
        );
        println!("|---|---|---|---|---|---|---|");
        for c in &lane.classes {
            let sp: Vec<String> = c
                .spacings
                .iter()
                .map(|(g, m)| format!("{g:.3}/{m:.3}"))
                .collect();
            println!(
                "| {} | {:.2} | {:.2} | {:.1} | {:.1} | {:.2} | {} |",
                c.name,
                100.0 * c.share,
                100.0 * c.model_share,
                c.gvw_mean / 1e3,
                c.model_gvw_mean / 1e3,
                100.0 * largest_difference(&c.bins),
                sp.join(", ")
            );
        }
        let row: Vec<String> = lane.classes[3].bins[3..14]
            .iter()
            .map(|b| {
                format!(
                    "{:.0}–{:.0}: {:.1}/{:.1}",
                    b.lower / 1e3,
                    b.upper / 1e3,
                    100.0 * b.generated,
                    100.0 * b.model
                )
            })
            .collect();
        println!(
            "\n5-axle GVW histogram (%, generated/model): {}",
            row.join("; ")
        );
        let h = &lane.headways;
        println!(
            "\nheadways: mean {:.1} s (86 400/flow = {:.1} s); below 1.5 s {:.2} %, below 4 s {:.2} %",
            moments(h).0,
            86_400.0 / lane.model_per_day,
            100.0 * fraction_below(h, 1.5),
            100.0 * fraction_below(h, 4.0)
        );
    }
}
