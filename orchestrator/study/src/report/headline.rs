//! The report's opening: the two-way (interaction) answer against the codes first, then the
//! other couplings with one sentence each on why they differ. Plain text, shared by the
//! terminal and the HTML page.

use super::explain;
use crate::codes::{LRFD_DYNAMIC_ALLOWANCE, standard_impact};
use crate::contact::LiftOff;
use crate::resonance;
use crate::results::StudyResults;
use crate::stats::Summary;
use crate::{Coupling, StudyConfig};

fn pct(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

/// The road of `config` in words: the ISO class with its A, or A alone.
pub fn road_text(config: &StudyConfig) -> String {
    let road = &config.road;
    let method = match road.method {
        crate::config::RoadMethod::Filter => "the dissertation's recursive filter",
        crate::config::RoadMethod::Spectral => "the spectral method",
    };
    match road::IsoClass::from_fmi(road.iso_code()) {
        Ok(Some(class)) => format!(
            "ISO 8608 class {class:?} (Gd(n0) = {:.3e} m³, A = {:.3e} m³/cycle), {method}",
            class.gd_n0(),
            class.roughness(2.0)
        ),
        _ => format!("A = {:.3e} m³/cycle, {method}", road.roughness),
    }
}

/// Speeds whose cases of `coupling` are flagged resonant.
pub fn resonant_speeds(results: &StudyResults, coupling: Coupling) -> Vec<f64> {
    results
        .config
        .speeds_mph
        .iter()
        .copied()
        .filter(|&v| resonance::is_resonant(results, coupling, v))
        .collect()
}

fn stats_text(s: &Summary, p: f64) -> String {
    format!(
        "mean {}, p{p:.0} {}, max {} over {} case(s)",
        pct(s.mean),
        pct(s.percentile),
        pct(s.max),
        s.count
    )
}

/// The headline sentences (plain text).
pub fn headline(results: &StudyResults) -> Vec<String> {
    let config = &results.config;
    let aashto = standard_impact(config.span());
    let p = config.percentile;
    let mut out = Vec::new();
    let two_way = results.overall(Coupling::TwoWay);
    if let Some(s) = &two_way {
        let against = |x: f64| match (x > aashto, x > LRFD_DYNAMIC_ALLOWANCE) {
            (false, false) => "below both",
            (true, false) => "above AASHTO, below LRFD",
            (false, true) => "above LRFD, below AASHTO",
            (true, true) => "above both",
        };
        let verdict = format!(
            "mean {}, p{p:.0} {}, max {}",
            against(s.mean),
            against(s.percentile),
            against(s.max)
        );
        out.push(format!(
            "Two-way coupling (vehicle–bridge interaction, the study's answer): impact {} at \
             {}, against AASHTO's {} and the LRFD allowance of {}: {verdict}.",
            stats_text(s, p),
            speed_span(config),
            crate::codes::standard_impact_text(config.span()),
            pct(LRFD_DYNAMIC_ALLOWANCE),
        ));
    }
    out.extend(explain::deck_mass(results));
    out.extend(lift_off_text(results));
    if let Some(s) = results.overall(Coupling::OneWay) {
        out.push(format!(
            "One-way coupling (tire forces on the rigid road applied to the deck): {}; {}{}",
            stats_text(&s, p),
            explain::comparison(&s, two_way.as_ref()),
            explain::one_way(results, &s, two_way.as_ref())
        ));
    }
    if let Some(s) = results.overall(Coupling::PeakLoad) {
        out.push(format!(
            "Peak-load (the dissertation's chapter VII method): {}; {}{}",
            stats_text(&s, p),
            explain::comparison(&s, two_way.as_ref()),
            explain::peak_load(results, &s, two_way.as_ref())
        ));
    }
    out
}

/// One sentence on wheels leaving the road, when any did (see [`crate::contact`]).
fn lift_off_text(results: &StudyResults) -> Option<String> {
    let mut counts = Vec::new();
    let mut all = Vec::new();
    for &coupling in &results.config.couplings {
        let cases: Vec<_> = results
            .cases
            .iter()
            .filter(|c| c.coupling == Some(coupling))
            .collect();
        let lift = LiftOff::of(cases.iter().copied());
        if lift.lifted > 0 {
            counts.push(format!("{} of {} {coupling}", lift.lifted, lift.cases));
        }
        all.extend(cases);
    }
    let lift = LiftOff::of(all);
    let ((fraction, worst_case, worst_axle), (s, m, long_case, long_axle)) =
        (lift.worst?, lift.longest?);
    // "the steer axle", but "axle 2" for a preset's numbered axles.
    let axle = |k: usize| match results.vehicle.axle_names.get(k) {
        Some(name) if !name.starts_with("axle") => format!("the {name} axle"),
        _ => format!("axle {}", k + 1),
    };
    Some(format!(
        "Wheels left the road on the deck in {} case(s): the tires of {} were off the road \
         {} of its time on the deck ({worst_case}), the longest loss of contact {:.3} s over \
         {} ({}, {long_case}). The dynamic factors of those cases come partly from \
         wheels landing again, which a tire in permanent contact (the codes' picture) does \
         not have.",
        counts.join(", "),
        axle(worst_axle),
        pct(fraction),
        s,
        results.config.units.length().text(m, 2),
        axle(long_axle),
    ))
}

/// The speeds run, first to last, in the study's unit: `64.37–144.84 km/h`.
pub(crate) fn speed_span(config: &StudyConfig) -> String {
    let u = config.units;
    let end = |v: Option<&f64>| v.map(|&v| u.speed_text(v)).unwrap_or_default();
    format!(
        "{}–{} {}",
        end(config.speeds_mph.first()),
        end(config.speeds_mph.last()),
        u.speed().unit
    )
}

/// One sentence on the tire-damping side study: per speed run (the resonant speeds, or the
/// slowest), how the impact of each coupling moves with the other tire damping, if it ran.
pub fn tire_damping_text(results: &StudyResults) -> Option<String> {
    let study = results.tire_damping.as_ref()?;
    if study.rows.is_empty() {
        return None;
    }
    let units = results.config.units;
    let mut speeds: Vec<f64> = study.rows.iter().map(|r| r.1).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let per_speed: Vec<String> = speeds
        .iter()
        .map(|&v| {
            let parts: Vec<String> = Coupling::ALL
                .iter()
                .flat_map(|&c| study.rows.iter().filter(move |r| r.0 == c && r.1 == v))
                .map(|r| format!("{} {} → {}", r.0, pct(r.2), pct(r.3)))
                .collect();
            format!("at {} {}", units.speeds_text(&[v]), parts.join(", "))
        })
        .collect();
    Some(format!(
        "Tire damping: with {} instead of {}, the impact of the first road realization (at the \
         resonant speeds, or the slowest) goes {}.",
        study.other,
        study.study,
        per_speed.join("; ")
    ))
}
