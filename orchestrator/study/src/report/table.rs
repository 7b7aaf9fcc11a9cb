//! The table printed on the terminal.

use std::fmt::Write;

use crate::codes::{LRFD_DYNAMIC_ALLOWANCE, standard_impact};
use crate::results::StudyResults;

/// Per coupling: speed, maximum centre deflection (mean over realizations) and the static
/// deflection in the study's unit system (mm or in), the impact (mean, max, chosen
/// percentile) and the AASHTO values.
pub fn terminal_table(results: &StudyResults) -> String {
    let units = results.config.units;
    let (w, digits) = (units.deflection(), units.deflection_decimals());
    let static_w = results.static_reference.deflection;
    let aashto = 100.0 * standard_impact(results.config.span());
    let lrfd = 100.0 * LRFD_DYNAMIC_ALLOWANCE;
    let p = results.config.percentile;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}, span {}; static centre deflection {} at the worst position; {} road \
         realization(s) per speed; road {}",
        super::html::bridge_text(&results.config),
        units.length().text(results.config.span(), 2),
        w.text(static_w, digits),
        results.config.road.realizations,
        super::road_text(&results.config)
    );
    for sentence in super::headline(results) {
        let _ = writeln!(out, "\n{sentence}");
    }
    if let Some(crawl) = results.crawl_deflection {
        let _ = writeln!(
            out,
            "{} crawl (the dissertation's static): {}, {:+.2} % from static",
            units.speeds_text(&[results.config.crawl_mph]),
            w.text(crawl, digits),
            100.0 * (crawl / static_w - 1.0)
        );
    }
    if let Some(sentence) = super::explain::vehicle_crawl(results) {
        let _ = writeln!(out, "{sentence}");
    }
    if let Some(sentence) = super::tire_damping_text(results) {
        let _ = writeln!(out, "{sentence}");
    }
    let summaries = results.summaries();
    for &coupling in &results.config.couplings {
        let _ = writeln!(out, "\n{coupling} coupling");
        let _ = writeln!(
            out,
            "{:>7} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9} {:>9}",
            units.speed().unit,
            format!("w_max {}", w.unit),
            format!("static {}", w.unit),
            "impact %",
            "max %",
            format!("p{p:.0} %"),
            "AASHTO %",
            "LRFD %"
        );
        for s in summaries.iter().filter(|s| s.coupling == coupling) {
            let _ = writeln!(
                out,
                "{:>7} {:>10.digits$} {:>10.digits$} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>9.2}{}",
                units.speed_text(s.speed_mph),
                w.of(s.deflection.mean),
                w.of(static_w),
                100.0 * s.impact.mean,
                100.0 * s.impact.max,
                100.0 * s.impact.percentile,
                aashto,
                lrfd,
                if crate::resonance::is_resonant(results, coupling, s.speed_mph) {
                    "  resonant"
                } else {
                    ""
                }
            );
        }
    }
    out.push_str(&effects_text(results));
    out
}

/// The load effects' largest mean dynamic factors, the peak acceleration against its limit
/// and the codes, in words.
fn effects_text(results: &StudyResults) -> String {
    let mut out = String::from(
        "\nload effects: the largest mean dynamic factor over the speeds (peak over the static \
         value at the vehicles' worst position)\n",
    );
    for (coupling, effect, mean, speed) in results.effect_summary() {
        let _ = writeln!(
            out,
            "  {coupling:<10} {effect:<18} {mean:.3} at {}",
            results.config.units.speeds_text(&[speed])
        );
    }
    if let Some((a, case, effect)) = results.peak_acceleration() {
        let limit = results.config.acceleration_limit;
        let _ = writeln!(
            out,
            "peak deck acceleration {a:.3} m/s² ({effect}, {case}): {} the limit of {limit} m/s² \
             (EN 1990 A2.4.4.2.1: 3.5 ballasted, 5 direct fastening; A2.4.3.2: 0.7 footbridges)",
            if a <= limit { "within" } else { "beyond" }
        );
    }
    let codes: Vec<String> =
        crate::codes::increments(results.config.span(), results.vehicle.axles())
            .into_iter()
            .map(|(code, v)| format!("{code} {:.1} %", 100.0 * v))
            .collect();
    let _ = writeln!(
        out,
        "codes: {}; EN 1991-2 road traffic: included in the load models' values (4.3.2)",
        codes.join(", ")
    );
    out
}
