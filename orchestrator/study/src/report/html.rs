//! The one self-contained HTML page: tables, inline SVG plots, the dissertation side by side.

use std::fmt::Write;

use us_customary::{INCH, KIP};

use super::Provenance;
use super::headline::{headline, road_text};
use crate::Coupling;
use crate::codes::{LRFD_DYNAMIC_ALLOWANCE, standard_impact};
use crate::dissertation::{self, row_of};
use crate::resonance;
use crate::results::StudyResults;
use crate::units::UnitSystem;

fn esc(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn percent(x: f64) -> String {
    if x.is_finite() {
        format!("{:.2}", 100.0 * x)
    } else {
        "–".into()
    }
}

fn or_dash(value: Option<f64>, digits: usize) -> String {
    value
        .map(|v| format!("{v:.digits$}"))
        .unwrap_or_else(|| "–".into())
}

/// The page.
pub(crate) fn page(
    results: &StudyResults,
    svgs: &[(&'static str, String)],
    about: &Provenance,
) -> String {
    let config = &results.config;
    let static_w = results.static_reference.deflection;
    let (w_unit, digits) = (
        config.units.deflection(),
        config.units.deflection_decimals(),
    );
    let aashto = standard_impact(config.span());
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>bridge-cosim study: impact factor of the {}</title><style>\
         body{{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.4}}\
         table{{border-collapse:collapse;margin:1em 0}}td,th{{border:1px solid #bbb;\
         padding:2px 8px;text-align:right}}th{{background:#eee}}caption{{font-weight:bold;\
         text-align:left}}figure{{margin:1em 0}}</style></head><body>\n\
         <h1>Impact factor of the {} under the {}</h1>",
        esc(&deck_name(config)),
        esc(&deck_name(config)),
        esc(&results.vehicle.text)
    );
    let _ = writeln!(h, "<p>Bridge: {}.</p>", esc(&bridge_text(config)));
    let summaries = results.summaries();
    h.push_str("<div id=\"headline\">");
    for sentence in headline(results) {
        let _ = writeln!(h, "<p>{}</p>", esc(&sentence));
    }
    h.push_str("</div>\n");
    let _ = writeln!(
        h,
        "<p>Span {}, speeds {}, {} road realization(s) per speed; \
         road: {}. The true static centre deflection under the truck's static wheel loads at \
         the worst position is <b>{}</b>; deck fundamental {}.</p>",
        config.units.length().text(config.span(), 2),
        super::headline::speed_span(config),
        config.road.realizations,
        esc(&road_text(config)),
        w_unit.text(static_w, digits),
        results
            .deck_frequencies_hz
            .first()
            .map(|f| format!("{f:.2} Hz"))
            .unwrap_or_else(|| "–".into()),
    );
    h.push_str(
        "<p class=\"hint\">In the plots, hold the pointer over a point, a line or a legend \
         entry for its values.</p>\n",
    );
    for (name, svg) in svgs.iter().filter(|(n, _)| *n == "impact_vs_speed") {
        let _ = writeln!(h, "<figure id=\"{name}\">{svg}</figure>");
    }
    for &coupling in &config.couplings {
        let _ = writeln!(
            h,
            "<table><caption>{coupling} coupling</caption><tr>{}\
             <th>w<sub>max</sub> mean ({u})</th><th>static ({u})</th><th>impact mean (%)</th>\
             <th>std (%)</th><th>max (%)</th><th>p{:.0} (%)</th><th>AASHTO (%)</th>\
             <th>LRFD (%)</th><th>note</th></tr>",
            speed_th(config.units),
            config.percentile,
            u = w_unit.unit
        );
        for s in summaries.iter().filter(|s| s.coupling == coupling) {
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{:.digits$}</td><td>{:.digits$}</td><td>{}</td>\
                 <td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                config.units.speed_text(s.speed_mph),
                w_unit.of(s.deflection.mean),
                w_unit.of(static_w),
                percent(s.impact.mean),
                percent(s.impact.std_dev),
                percent(s.impact.max),
                percent(s.impact.percentile),
                percent(aashto),
                percent(LRFD_DYNAMIC_ALLOWANCE),
                if resonance::is_resonant(results, coupling, s.speed_mph) {
                    "resonant"
                } else {
                    ""
                }
            );
        }
        h.push_str("</table>\n");
    }
    h.push_str(
        "<h2>The three couplings</h2><p><b>two-way</b>: the deck deflection under each wheel \
         is fed back to the truck (vehicle–bridge interaction). <b>one-way</b>: the tire \
         forces of the truck on the rigid rough road are applied to the deck as moving \
         loads. <b>peak-load</b>: the dissertation's chapter VII method: each axle's peak \
         tire force on the deck (of the one-way run) is moved across as a constant load, \
         which combines peaks that never occur together and is therefore much harsher.</p>\n",
    );
    let elsewhere = ["impact_vs_speed", super::plots::PLATE_AND_FE];
    for (name, svg) in svgs.iter().filter(|(n, _)| !elsewhere.contains(n)) {
        let _ = writeln!(h, "<figure id=\"{name}\">{svg}</figure>");
    }
    static_section(&mut h, results);
    super::deck_mass::section(&mut h, results);
    side_study_section(&mut h, results);
    tire_damping_section(&mut h, results);
    forces_section(&mut h, results);
    peak_load_section(&mut h, results);
    effects_section(&mut h, results);
    if let Some(fe) = &results.fe_companion {
        plate_and_fe_section(&mut h, results, fe);
        for (name, svg) in svgs
            .iter()
            .filter(|(n, _)| *n == super::plots::PLATE_AND_FE)
        {
            let _ = writeln!(h, "<figure id=\"{name}\">{svg}</figure>");
        }
    }
    let ssp = if results.run.ssp {
        "Every case is an SSD file in <code>ssp/</code>, all sharing the FMUs of \
         <code>ssp/resources/</code>: run one with <code>cargo cosim run ssp/&lt;case&gt;.ssd</code>; \
         fmpy's <code>fmpy.ssp.simulate_ssp</code> reads only archives: zip a case's SSD as \
         <code>SystemStructure.ssd</code> with <code>resources/</code>, or write them with \
         <code>--ssp-archives</code>. <code>manifest.json</code> lists the cases \
         (<code>cosim study --run-case</code>)."
    } else {
        "No SSP files were written (<code>--no-ssp</code>)."
    };
    let _ = writeln!(
        h,
        "<h2>Run</h2><p>{} co-simulations, {:.1} simulated seconds in {:.2} s of wall time \
         ({:.2} ms per simulated second). {ssp} Per-case maxima are in <code>cases.csv</code>, \
         statistics in <code>summary.csv</code>, histories in <code>histories/</code>.</p>\
         <p id=\"provenance\">bridge-cosim {}, run on {}: <code>{}</code></p></body></html>",
        results.cases.len(),
        results.simulated_seconds,
        results.wall_seconds,
        1e3 * results.wall_seconds / results.simulated_seconds.max(1e-12),
        esc(&about.version),
        esc(&about.date),
        esc(&about.command_line),
    );
    h
}

/// The load effects (deflection, moment, shear at the monitor point and the sections) as
/// dynamic factors, the peak acceleration against its limit, and the codes' factors.
fn effects_section(h: &mut String, results: &StudyResults) {
    let units = results.config.units;
    let _ = write!(
        h,
        "<h2 id=\"effects\">Load effects and the codes</h2><p>Each effect's dynamic factor is \
         its peak magnitude in a case over its static value at the vehicles' worst position \
         (the deflection on the deck's own modes, the moment and the shear of the whole \
         cross-section by exact statics). Per coupling, the largest mean over the \
         realizations of a speed (every case in <code>effects.csv</code>):</p>\n<table>\
         <tr><th>coupling</th><th>effect</th><th>static</th><th>dynamic factor</th>\
         <th>at ({})</th></tr>\n",
        units.speed().unit
    );
    for (coupling, effect, mean, speed) in results.effect_summary() {
        let value = results.static_effect(&effect).unwrap_or(f64::NAN);
        let _ = writeln!(
            h,
            "<tr><td>{coupling}</td><td><code>{}</code></td><td>{}</td>\
             <td>{mean:.3}</td><td>{}</td></tr>",
            esc(&effect),
            esc(&effect_text(units, &effect, value)),
            units.speed_text(speed)
        );
    }
    h.push_str("</table>\n");
    if let Some((a, case, effect)) = results.peak_acceleration() {
        let limit = results.config.acceleration_limit;
        let _ = writeln!(
            h,
            "<p>The largest deck acceleration is <b>{a:.3} m/s²</b> (<code>{}</code>, case \
             {}), {} the limit of {limit} m/s² (EN 1990 Annex A2: A2.4.4.2.1 3.5 m/s² for \
             ballasted track, 5 m/s² for direct fastening on railway bridges; A2.4.3.2 0.7 m/s² \
             vertical for footbridges; key <code>acceleration_limit</code>).</p>",
            esc(effect),
            esc(case),
            if a <= limit {
                "within"
            } else {
                "<b>beyond</b>"
            }
        );
    }
    h.push_str("<p>The codes' dynamic increments for this span and these vehicles:</p><ul>");
    for (code, v) in crate::codes::increments(results.config.span(), results.vehicle.axles()) {
        let _ = write!(h, "<li>{}: {} %</li>", esc(code), percent(v));
    }
    h.push_str(
        "<li>EN 1991-2 road traffic: the load models' values include the dynamic \
         amplification (4.3.2, 4.3.3).</li></ul>\n",
    );
}

/// A load effect's static value in the study's units: `6.679 mm`, `3301.5 kN·m`.
fn effect_text(units: UnitSystem, effect: &str, value: f64) -> String {
    let shown =
        super::csv_files::effect_unit(effect, (units.deflection(), units.moment(), units.force()));
    let digits = if shown.unit == units.deflection().unit {
        units.deflection_decimals()
    } else {
        1
    };
    shown.text(value, digits)
}

/// The deck in a title: the chapter VII T-beam deck, or the user's.
fn deck_name(config: &crate::StudyConfig) -> String {
    config.bridge.text()
}

/// What the deck of these results is, in words.
pub(crate) fn bridge_text(config: &crate::StudyConfig) -> String {
    config.bridge.model_text()
}

/// The plate and the FE deck side by side, as the dissertation's table 25 sets its tables 23
/// (plate) and 24 (FEM): static deflection and mean impact per speed and coupling.
fn plate_and_fe_section(h: &mut String, plate: &StudyResults, fe: &StudyResults) {
    let units = plate.config.units;
    let (d, digits) = (units.deflection(), units.deflection_decimals() + 1);
    let (ps, fs) = (
        plate.static_reference.deflection,
        fe.static_reference.deflection,
    );
    let (theirs_plate, theirs_fe) = (
        dissertation::TABLE_23.static_in * INCH,
        dissertation::TABLE_24.static_in * INCH,
    );
    let _ = writeln!(
        h,
        "<h2>Plate and finite elements side by side (table 25)</h2><p>Plate: {}. FE: {}. \
         Static centre deflection under the truck: plate {}, FE {} ({:+.1} %); the \
         dissertation's {} (table 23, plate) and {} (table 24, FEM, {:+.1} %). Each impact is \
         against its own deck's static value. The FE cases are in <code>fe/</code> with their \
         own report.</p>",
        esc(&bridge_text(&plate.config)),
        esc(&bridge_text(&fe.config)),
        d.text(ps, digits),
        d.text(fs, digits),
        100.0 * (fs / ps - 1.0),
        d.text(theirs_plate, digits),
        d.text(theirs_fe, digits),
        100.0 * (theirs_fe / theirs_plate - 1.0)
    );
    let (plate_summaries, fe_summaries) = (plate.summaries(), fe.summaries());
    let mean = |summaries: &[crate::results::SpeedSummary], c: Coupling, speed: f64| {
        summaries
            .iter()
            .find(|s| s.coupling == c && s.speed_mph == speed)
            .map(|s| percent(s.impact.mean))
            .unwrap_or_else(|| "–".into())
    };
    let _ = write!(h, "<table><tr>{}", speed_th(units));
    for c in &plate.config.couplings {
        let _ = write!(h, "<th>{c}, plate (%)</th><th>{c}, FE (%)</th>");
    }
    h.push_str("<th>table 23, plate (%)</th><th>table 24, FEM (%)</th></tr>\n");
    for &speed in &plate.config.speeds_mph {
        let _ = write!(h, "<tr><td>{}</td>", units.speed_text(speed));
        for &c in &plate.config.couplings {
            let _ = write!(
                h,
                "<td>{}</td><td>{}</td>",
                mean(&plate_summaries, c, speed),
                mean(&fe_summaries, c, speed)
            );
        }
        let row = row_of(speed);
        let _ = writeln!(
            h,
            "<td>{}</td><td>{}</td></tr>",
            or_dash(row.map(|r| dissertation::TABLE_23.impact_percent[r]), 2),
            or_dash(row.map(|r| dissertation::TABLE_24.impact_percent[r]), 2)
        );
    }
    h.push_str("</table>\n");
}

/// `<th>speed (km/h)</th>`: a table's speed column in the study's unit.
fn speed_th(units: UnitSystem) -> String {
    format!("<th>speed ({})</th>", units.speed().unit)
}

fn static_section(h: &mut String, results: &StudyResults) {
    let static_w = results.static_reference.deflection;
    let units = results.config.units;
    let (d, digits) = (units.deflection(), units.deflection_decimals());
    // The dissertation's inches in the study's unit.
    let theirs = |inches: f64| d.text(inches * INCH, digits + 1);
    let _ = write!(
        h,
        "<h2>Static reference</h2><p>Static wheel loads of the settled truck at the position \
         that deflects the deck centre most (first axle at x = {}): {}, by the modal static \
         sum of the deck's own modes ({}), the quasi-static limit of the dynamic solution. \
         The dissertation's plate value is {} (table 23) and its FEM value {} (table 24).",
        units.length().text(results.static_reference.front_at, 2),
        d.text(static_w, digits),
        esc(&bridge_text(&results.config)),
        theirs(dissertation::TABLE_23.static_in),
        theirs(dissertation::TABLE_24.static_in)
    );
    if let Some(crawl) = results.crawl_deflection {
        let _ = write!(
            h,
            " The dissertation's {} crawl with the same loads gives {} ({:+.2} % from the true \
             static value).",
            units.speeds_text(&[results.config.crawl_mph]),
            d.text(crawl, digits),
            100.0 * (crawl / static_w - 1.0)
        );
    }
    if let Some(sentence) = super::explain::vehicle_crawl(results) {
        let _ = write!(h, " {}", esc(&sentence));
    }
    let _ = writeln!(
        h,
        " The dissertation's plate values are about 20 % below ours for every load case, \
         single loads included; since a load on the centre line cannot deflect the deck \
         centre less than the same load spread over the full width (the beam value \
         PL³/(48 D<sub>x</sub> b), {} for {}), its {} of table 14 is not consistent with the \
         rigidities it states; its FEM (table 18: {}) is.</p>",
        theirs(0.0358),
        units.force().text(10.0 * KIP, 1),
        theirs(0.0321),
        theirs(0.0362)
    );
    if !results.d1_sensitivity.is_empty() {
        h.push_str("<table><caption>Sensitivity to D1 (mean impact over all two-way and one-way cases)</caption><tr><th>D1 (N·m)</th><th>mean impact (%)</th></tr>\n");
        for (d1, impact) in &results.d1_sensitivity {
            let _ = writeln!(h, "<tr><td>{d1:.4e}</td><td>{}</td></tr>", percent(*impact));
        }
        h.push_str("</table>\n");
    }
}

fn side_study_section(h: &mut String, results: &StudyResults) {
    let tables = [dissertation::TABLE_14, dissertation::TABLE_15];
    let units = results.config.units;
    let (d, digits) = (units.deflection(), units.deflection_decimals());
    // The dissertation's inches in the study's unit.
    let theirs = |inches: f64| d.of(inches * INCH);
    for (study, table) in results.side_studies.iter().zip(tables) {
        let _ = writeln!(
            h,
            "<table><caption>{} beside {}</caption><tr>{st}\
             <th>w<sub>max</sub> ({u})</th><th>static ({u})</th><th>impact (%)</th>\
             <th>dissertation w<sub>max</sub> ({u})</th><th>dissertation static ({u})</th>\
             <th>dissertation impact (%)</th></tr>",
            esc(&study.title),
            esc(table.title),
            u = d.unit,
            st = speed_th(units)
        );
        for &(speed, w) in &study.maxima {
            let row = row_of(speed);
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{:.digits$}</td><td>{:.digits$}</td><td>{}</td><td>{}</td>\
                 <td>{:.digits$}</td><td>{}</td></tr>",
                units.speed_text(speed),
                d.of(w),
                d.of(study.static_deflection),
                percent(w / study.static_deflection - 1.0),
                or_dash(row.map(|r| theirs(table.max_in[r])), digits),
                theirs(table.static_in),
                or_dash(row.map(|r| table.impact_percent[r]), 2)
            );
        }
        h.push_str("</table>\n");
    }
}

fn forces_section(h: &mut String, results: &StudyResults) {
    let coupling = if results.config.couplings.contains(&Coupling::TwoWay) {
        Coupling::TwoWay
    } else {
        Coupling::OneWay
    };
    if !results.vehicle.is_seed_truck {
        return vehicle_forces_section(h, results, coupling);
    }
    let units = results.config.units;
    let force = units.force();
    let _ = writeln!(
        h,
        "<h2>Peak truck forces on the deck (tables 20 and 21)</h2><p>Mean over road \
         realizations of each axle's peak force while it is on the deck, {coupling} \
         coupling, per spring and per tire, against the dissertation's single \
         realization (its kips in {u}).</p><table><tr>{st}\
         <th>F<sub>sy1</sub> ({u})</th><th>table 20</th><th>F<sub>sy3</sub></th>\
         <th>table 20</th><th>F<sub>sy5</sub></th><th>table 20</th>\
         <th>F<sub>ty1</sub> ({u})</th><th>table 21</th><th>F<sub>ty3</sub></th>\
         <th>table 21</th><th>F<sub>ty5</sub></th><th>table 21</th></tr>",
        u = force.unit,
        st = speed_th(results.config.units)
    );
    for &speed in &results.config.speeds_mph {
        let cases: Vec<_> = results.cases_of(coupling, speed).collect();
        if cases.is_empty() {
            continue;
        }
        let mean = |f: &dyn Fn(&crate::results::CaseOutcome) -> f64| {
            force.of(cases.iter().map(|c| f(c)).sum::<f64>() / cases.len() as f64)
        };
        let row = row_of(speed);
        let _ = write!(h, "<tr><td>{}</td>", units.speed_text(speed));
        for axle in 0..3 {
            let ours = mean(&|c| axle_of(&c.metrics.peak_axle_suspension(), axle));
            let theirs = row.map(|r| force.of(dissertation::TABLE_20_KIPS[r][axle] * KIP));
            let _ = write!(h, "<td>{ours:.3}</td><td>{}</td>", or_dash(theirs, 3));
        }
        for axle in 0..3 {
            let ours = mean(&|c| axle_of(&c.metrics.peak_axle_tire(), axle));
            let theirs = row.map(|r| force.of(dissertation::TABLE_21_KIPS[r][axle] * KIP));
            let _ = write!(h, "<td>{ours:.3}</td><td>{}</td>", or_dash(theirs, 3));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
}

/// The tire-damping side study: impact with the study's and the other tire damping.
fn tire_damping_section(h: &mut String, results: &StudyResults) {
    let Some(study) = &results.tire_damping else {
        return;
    };
    let units = results.config.units;
    let _ = writeln!(
        h,
        "<h2>Tire damping</h2><p>{}</p><table><caption>Impact of the first road realization \
         with {} and with {}</caption><tr><th>coupling</th>{st}\
         <th>impact, study (%)</th><th>impact, other (%)</th><th>change (points)</th></tr>",
        esc(&super::headline::tire_damping_text(results).unwrap_or_default()),
        esc(&study.study),
        esc(&study.other),
        st = speed_th(results.config.units)
    );
    for &(c, v, own, other) in &study.rows {
        let _ = writeln!(
            h,
            "<tr><td>{c}</td><td>{}</td><td>{}</td><td>{}</td><td>{:+.2}</td></tr>",
            units.speed_text(v),
            percent(own),
            percent(other),
            100.0 * (other - own)
        );
    }
    h.push_str("</table>\n");
}

/// Peak forces per axle of a vehicle other than the dissertation's (no published values).
fn vehicle_forces_section(h: &mut String, results: &StudyResults, coupling: Coupling) {
    let config = &results.config;
    let units = config.units;
    let force = units.force();
    let _ = write!(
        h,
        "<h2>Peak vehicle forces on the deck</h2><p>Mean over road realizations of each \
         axle's peak force while it is on the deck, {coupling} coupling ({}, the larger of \
         its two wheels).</p><table><tr>{st}",
        force.unit,
        st = speed_th(config.units)
    );
    for what in ["suspension", "tire"] {
        for axle in 0..results.vehicle.axles() {
            let _ = write!(
                h,
                "<th>{what}, {}</th>",
                esc(&results.vehicle.axle_names[axle])
            );
        }
    }
    h.push_str("</tr>\n");
    for &speed in &config.speeds_mph {
        let cases: Vec<_> = results.cases_of(coupling, speed).collect();
        if cases.is_empty() {
            continue;
        }
        let mean = |f: &dyn Fn(&crate::results::CaseOutcome) -> f64| {
            force.of(cases.iter().map(|c| f(c)).sum::<f64>() / cases.len() as f64)
        };
        let _ = write!(h, "<tr><td>{}</td>", units.speed_text(speed));
        for axle in 0..results.vehicle.axles() {
            let v = mean(&|c| axle_of(&c.metrics.peak_axle_suspension(), axle));
            let _ = write!(h, "<td>{v:.2}</td>");
        }
        for axle in 0..results.vehicle.axles() {
            let v = mean(&|c| axle_of(&c.metrics.peak_axle_tire(), axle));
            let _ = write!(h, "<td>{v:.2}</td>");
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
}

fn peak_load_section(h: &mut String, results: &StudyResults) {
    let summaries = results.summaries();
    let units = results.config.units;
    let _ = writeln!(
        h,
        "<h2>Impact beside the dissertation (tables 23 and 25)</h2><table><tr>\
         {st}<th>two-way mean (%)</th><th>one-way mean (%)</th>\
         <th>two-way − one-way (points)</th><th>peak-load mean (%)</th><th>table 23, plate (%)</th><th>table 24/25, FEM (%)</th></tr>",
        st = speed_th(units)
    );
    for &speed in &results.config.speeds_mph {
        let mean = |c: Coupling| {
            summaries
                .iter()
                .find(|s| s.coupling == c && s.speed_mph == speed)
                .map(|s| s.impact.mean)
        };
        let of = |c: Coupling| mean(c).map(percent).unwrap_or_else(|| "–".into());
        let difference = match (mean(Coupling::TwoWay), mean(Coupling::OneWay)) {
            (Some(two), Some(one)) => format!("{:+.2}", 100.0 * (two - one)),
            _ => "–".into(),
        };
        let row = row_of(speed);
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td></tr>",
            units.speed_text(speed),
            of(Coupling::TwoWay),
            of(Coupling::OneWay),
            difference,
            of(Coupling::PeakLoad),
            or_dash(row.map(|r| dissertation::TABLE_23.impact_percent[r]), 2),
            or_dash(row.map(|r| dissertation::TABLE_24.impact_percent[r]), 2)
        );
    }
    h.push_str("</table>\n");
}

/// Axle `axle`'s value, NaN for a vehicle without it (the dissertation's tables have the
/// HS20-44's three axles).
fn axle_of(per_axle: &[f64], axle: usize) -> f64 {
    per_axle.get(axle).copied().unwrap_or(f64::NAN)
}
