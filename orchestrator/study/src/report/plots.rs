//! The report's plots, as [`chart`](crate::chart) figures: each is a list of series, so a
//! new curve (another deck, another table) is one more entry.

use crate::chart::{Chart, Figure, Marker, Series, color, padded_range};
use crate::codes::{LRFD_DYNAMIC_ALLOWANCE, standard_impact};
use crate::dissertation::{self, SPEEDS_MPH};
use crate::report::ReportError;
use crate::results::StudyResults;
use crate::units::UnitSystem;
use crate::{Coupling, chart};

mod plate_fe;

pub(crate) use plate_fe::NAME as PLATE_AND_FE;

/// Colour of the dissertation's published points.
const PUBLISHED: &str = "#d62728";
/// Colour of AASHTO's standard impact factor line.
const AASHTO: &str = "#000000";
/// Colour of the LRFD dynamic load allowance line.
const LRFD: &str = "#7b3294";

/// "dissertation table 23": a published table's name, short enough for a legend.
fn published(table: &dissertation::DeflectionTable) -> String {
    let name = table.title.split(':').next().unwrap_or(table.title);
    format!("dissertation {}", name.to_lowercase())
}

fn coupling_color(c: Coupling) -> &'static str {
    color(Coupling::ALL.iter().position(|&x| x == c).unwrap_or(0))
}

/// Every plot of the report as (file stem, SVG text).
pub(crate) fn draw_all(results: &StudyResults) -> Result<Vec<(&'static str, String)>, ReportError> {
    let mut plots = vec![("impact_vs_speed", impact_vs_speed(results).svg())];
    if !results.traces.is_empty() {
        plots.push(("deflection_histories", deflection_histories(results).svg()));
        plots.push(("tire_forces", tire_forces(results).svg()));
        plots.push(("along_the_span", along_the_span(results).svg()));
    }
    if let Some(fe) = &results.fe_companion {
        plots.push((PLATE_AND_FE, plate_fe::draw(results, fe).svg()));
    }
    // No side studies run, no plot of them.
    if !results.side_studies.is_empty() {
        plots.push(("side_studies", side_studies(results).svg()));
    }
    Ok(plots)
}

/// The x range of a plot over `speeds` (mph) in `units`' speed: padded so end points are not
/// on the frame.
fn speed_range(units: UnitSystem, speeds: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = padded_range(speeds.map(|v| units.speed().of(v)), 0.04);
    (lo.min(hi - 5.0), hi.max(lo + 5.0))
}

/// A speed plot's x label and hover unit: `speed (km/h)`, `km/h`.
fn speed_axis(units: UnitSystem) -> (String, String) {
    let unit = units.speed().unit;
    (format!("speed ({unit})"), unit.into())
}

fn impact_vs_speed(results: &StudyResults) -> Figure {
    let summaries = results.summaries();
    let units = results.config.units;
    let v = units.speed();
    let mut series = Vec::new();
    for &coupling in &results.config.couplings {
        let c = coupling_color(coupling);
        let mine: Vec<_> = summaries
            .iter()
            .filter(|s| s.coupling == coupling)
            .collect();
        series.push(
            Series::line(
                format!("{coupling}: mean"),
                c,
                mine.iter()
                    .map(|s| (v.of(s.speed_mph), 100.0 * s.impact.mean))
                    .collect(),
            )
            .with_markers(2.0, Marker::Dot),
        );
        series.push(Series::markers(
            format!("{coupling}: max over realizations"),
            c,
            Marker::Ring,
            mine.iter()
                .map(|s| (v.of(s.speed_mph), 100.0 * s.impact.max))
                .collect(),
        ));
    }
    let aashto = 100.0 * standard_impact(results.config.span());
    series.push(Series::reference("AASHTO 50/(L+125)", AASHTO, aashto));
    series.push(Series::reference(
        "AASHTO LRFD allowance",
        LRFD,
        100.0 * LRFD_DYNAMIC_ALLOWANCE,
    ));
    // The dissertation's points for its own decks (a beam has none).
    if let Some(table) = results.config.bridge.published() {
        series.push(Series::markers(
            published(&table),
            PUBLISHED,
            Marker::Cross,
            SPEEDS_MPH
                .iter()
                .map(|&mph| v.of(mph))
                .zip(table.impact_percent)
                .collect(),
        ));
    }
    let x_range = speed_range(units, results.config.speeds_mph.iter().copied());
    // The y axis from 0 (or below, for a negative impact) over what is drawn.
    let inside = |x: f64| x >= x_range.0 && x <= x_range.1;
    let (lo, hi) = padded_range(
        series
            .iter()
            .flat_map(|s| {
                s.points
                    .iter()
                    .filter(|p| inside(p.0))
                    .map(|p| p.1)
                    .chain(match s.style {
                        chart::Style::Reference(y) => Some(y),
                        _ => None,
                    })
            })
            .chain([0.0]),
        0.06,
    );
    let (x_label, x_unit) = speed_axis(units);
    Figure::single(
        "impact",
        Chart {
            title: "Impact at the deck centre versus speed".into(),
            x_label,
            y_label: "impact (%)".into(),
            series,
            x_range: Some(x_range),
            y_range: Some((lo.min(0.0), hi)),
            units: (x_unit, "%".into()),
        },
    )
}

/// The x axis of the history plots: they plot time.
const HISTORY_X: &str = "time (s)";

fn trace_label(results: &StudyResults, t: &crate::results::Trace) -> String {
    format!(
        "{} {}",
        t.coupling,
        results.config.units.speeds_text(&[t.speed_mph])
    )
}

/// When the trace's vehicle is on the deck: from its first axle reaching x = 0 to its last
/// axle leaving x = L (the first axle at L + the vehicle's length), in s; `None` when the
/// trace does not cover it.
pub(crate) fn on_deck(results: &StudyResults, t: &crate::results::Trace) -> Option<(f64, f64)> {
    let config = &results.config;
    let off = config.length() + config.vehicle_length();
    let at = |x: f64| {
        t.front_position
            .iter()
            .position(|&p| p >= x)
            .map(|k| t.time[k])
    };
    Some((at(0.0)?, at(off).unwrap_or(*t.time.last()?)))
}

/// A shaded band per trace over its on-deck interval, in the trace's colour.
fn on_deck_bands(results: &StudyResults) -> Vec<Series> {
    results
        .traces
        .iter()
        .enumerate()
        .filter_map(|(k, t)| {
            let (from, to) = on_deck(results, t)?;
            Some(Series::band(
                format!("{} on the deck", trace_label(results, t)),
                color(k),
                from,
                to,
            ))
        })
        .collect()
}

fn deflection_histories(results: &StudyResults) -> Figure {
    let d = results.config.units.deflection();
    let mut series = on_deck_bands(results);
    series.extend(results.traces.iter().enumerate().map(|(k, t)| {
        let points = t
            .time
            .iter()
            .zip(&t.deflection)
            .map(|(&x, &w)| (x, d.of(w)))
            .collect();
        Series::line(trace_label(results, t), color(k), points)
    }));
    series.push(Series::reference(
        "static, worst position",
        AASHTO,
        d.of(results.static_reference.deflection),
    ));
    Figure::single(
        "deflection",
        Chart {
            title: "Deflection at the deck centre".into(),
            x_label: HISTORY_X.into(),
            y_label: format!("deflection ({}, down)", d.unit),
            series,
            units: ("s".into(), d.unit.into()),
            ..Chart::default()
        },
    )
}

/// An axle's name in a title: "steer axle" (the HS20's names), "axle 1", "truck2 axle 1".
fn axle_title(name: &str) -> String {
    match name.contains("axle") {
        true => name.replacen("axle", "axle ", 1),
        false => format!("{name} axle"),
    }
}

/// One panel per axle (its left tire), the traced cases in the same colours in each.
fn tire_forces(results: &StudyResults) -> Figure {
    let force = results.config.units.force();
    let axles = results
        .traces
        .iter()
        .map(|t| t.tire.len())
        .max()
        .unwrap_or(0);
    let panels = (0..axles)
        .map(|a| {
            let mut series = on_deck_bands(results);
            series.extend(results.traces.iter().enumerate().filter_map(|(k, t)| {
                let tire = t.tire.get(a)?;
                let points = t
                    .time
                    .iter()
                    .zip(tire)
                    .map(|(&x, &f)| (x, force.of(f)))
                    .collect();
                Some(Series::line(trace_label(results, t), color(k), points))
            }));
            Chart {
                title: format!(
                    "Left tire force, {}",
                    axle_title(&results.vehicle.axle_names[a])
                ),
                x_label: HISTORY_X.into(),
                y_label: format!("tire force ({})", force.unit),
                series,
                units: ("s".into(), force.unit.into()),
                ..Chart::default()
            }
        })
        .collect();
    Figure {
        id: "tires".into(),
        panels,
    }
}

/// The deflection and the moment at the monitor point against where the first axle is on the
/// span (x/L, 0 to 1 + the vehicle's length over L while any axle is on the deck): the shape a
/// static influence line has, with the dynamics on top.
fn along_the_span(results: &StudyResults) -> Figure {
    let length = results.config.length();
    let last = 1.0 + results.config.vehicle_length() / length;
    let on = |x: f64| (0.0..=last).contains(&x);
    let panel = |title: &str,
                 y_label: &str,
                 unit: &str,
                 value: &dyn Fn(&crate::results::Trace, usize) -> Option<f64>| {
        let series = results
            .traces
            .iter()
            .enumerate()
            .map(|(k, t)| {
                let points = (0..t.time.len())
                    .filter_map(|i| {
                        let x = t.front_position[i] / length;
                        on(x).then_some(())?;
                        Some((x, value(t, i)?))
                    })
                    .collect();
                Series::line(trace_label(results, t), color(k), points)
            })
            .collect();
        Chart {
            title: title.into(),
            x_label: "first axle's position on the span, x/L".into(),
            y_label: y_label.into(),
            series,
            x_range: Some((0.0, last)),
            units: ("x/L".into(), unit.into()),
            ..Chart::default()
        }
    };
    let (d, moment) = (
        results.config.units.deflection(),
        results.config.units.moment(),
    );
    let mut panels = vec![panel(
        "Deflection at the monitor point against the vehicle's position",
        &format!("deflection ({}, down)", d.unit),
        d.unit,
        &|t, i| t.deflection.get(i).map(|&w| d.of(w)),
    )];
    if results.traces.iter().any(|t| !t.moment.is_empty()) {
        panels.push(panel(
            "Moment at the monitor section against the vehicle's position",
            &format!("moment ({}, sagging +)", moment.unit),
            moment.unit,
            &|t, i| t.moment.get(i).map(|&m| moment.of(m)),
        ));
    }
    Figure {
        id: "span".into(),
        panels,
    }
}

fn side_studies(results: &StudyResults) -> Figure {
    let tables = [dissertation::TABLE_14, dissertation::TABLE_15];
    let units = results.config.units;
    let v = units.speed();
    let mut series = Vec::new();
    for (k, study) in results.side_studies.iter().enumerate() {
        let c = color(k);
        series.push(
            Series::line(
                format!("{} (this study)", study.title),
                c,
                study
                    .maxima
                    .iter()
                    .map(|m| (v.of(m.0), 100.0 * (m.1 / study.static_deflection - 1.0)))
                    .collect(),
            )
            .with_markers(2.0, Marker::Dot),
        );
        if let Some(table) = tables.get(k) {
            series.push(Series::markers(
                published(table),
                c,
                Marker::Cross,
                SPEEDS_MPH
                    .iter()
                    .map(|&mph| v.of(mph))
                    .zip(table.impact_percent)
                    .collect(),
            ));
        }
    }
    let x_range = speed_range(
        units,
        results
            .side_studies
            .iter()
            .flat_map(|s| s.maxima.iter().map(|m| m.0)),
    );
    let (x_label, x_unit) = speed_axis(units);
    Figure::single(
        "side",
        Chart {
            title: "Constant moving loads: tables 14 and 15".into(),
            x_label,
            y_label: "impact (%)".into(),
            series,
            x_range: Some(x_range),
            units: (x_unit, "%".into()),
            ..Chart::default()
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chart::plot_area;
    use crate::chart::tests::{attribute, elements, marker_position};

    fn chart_svg(lines: Vec<Series>) -> String {
        Figure::single(
            "t",
            Chart {
                title: "caption".into(),
                x_label: HISTORY_X.into(),
                y_label: "w (mm)".into(),
                series: lines,
                ..Chart::default()
            },
        )
        .svg()
    }

    #[test]
    fn history_plots_label_their_x_axis_as_time() {
        let svg = chart_svg(vec![Series::line(
            "two-way 40 mph",
            color(0),
            vec![(0.0, 1.0), (2.5, 3.0)],
        )]);
        assert!(svg.contains("time (s)"), "{svg}");
        assert!(!svg.contains("position"), "{svg}");
    }

    /// The study results of a small plate study (no FMU: numbers made up to the shape).
    fn results() -> StudyResults {
        crate::report::tests::small_results()
    }

    #[test]
    fn the_legend_is_beside_the_data_never_over_it() {
        let results = results();
        for (name, svg) in draw_all(&results).unwrap() {
            let areas = elements(&svg, "plot-area");
            let legends = elements(&svg, "legend");
            assert_eq!(areas.len(), legends.len(), "{name}: one legend per panel");
            for (area, legend) in areas.iter().zip(&legends) {
                let right = attribute(area, "x").unwrap() + attribute(area, "width").unwrap();
                let legend_left = attribute(legend, "x").unwrap();
                assert!(
                    legend_left > right,
                    "{name}: legend at {legend_left}, data to {right}"
                );
            }
            // Reference values fit in the gutter between plot area and legend (11 px
            // sans-serif: under 0.6 em a character).
            let legend_left = attribute(legends[0], "x").unwrap();
            for value in elements(&svg, "reference-value") {
                let start = svg.find(value).unwrap() + value.len();
                let text = &svg[start..start + svg[start..].find('<').unwrap()];
                let width = 0.6 * 11.0 * text.chars().count() as f64;
                let right = attribute(value, "x").unwrap() + width;
                assert!(right < legend_left, "{name}: {text} runs into the legend");
            }
            // And every marker lies inside its plot area.
            for marker in elements(&svg, "marker") {
                let (x, y) = marker_position(marker);
                assert!(
                    (0..areas.len()).any(|k| {
                        let a = plot_area(k);
                        x >= a.x0 - 0.1 && x <= a.x1 + 0.1 && y >= a.y0 - 0.1 && y <= a.y1 + 0.1
                    }),
                    "{name}: marker at ({x}, {y}) outside the plot"
                );
            }
        }
    }

    #[test]
    fn the_max_markers_and_every_series_have_a_legend_entry() {
        let figure = impact_vs_speed(&results());
        let svg = figure.svg();
        for coupling in &results().config.couplings {
            assert!(
                svg.contains(&format!("{coupling}: max over realizations")),
                "{svg}"
            );
            assert!(svg.contains(&format!("{coupling}: mean")), "{svg}");
        }
        let entries = elements(&svg, "legend-entry").len();
        assert_eq!(
            entries,
            figure.panels[0].series.len(),
            "one entry per series"
        );
        // Hover values on the markers, no script needed.
        assert!(
            svg.contains("<title>two-way: max over realizations: 64.37 km/h, "),
            "{svg}"
        );
        assert!(!svg.contains("<script"), "{svg}");
    }

    #[test]
    fn reference_lines_are_labelled_dashed_and_unlike_the_grid() {
        let svg = impact_vs_speed(&results()).svg();
        let references: Vec<&str> = svg
            .match_indices("<g class=\"reference\">")
            .map(|(i, _)| {
                let end = i + svg[i..].find("</g>").unwrap();
                &svg[i..end]
            })
            .collect();
        assert_eq!(references.len(), 2, "AASHTO and LRFD");
        for (reference, (label, value)) in references.iter().zip([
            (
                "AASHTO 50/(L+125)",
                100.0 * standard_impact(results().config.span()),
            ),
            ("AASHTO LRFD allowance", 33.0),
        ]) {
            assert!(reference.contains("stroke-dasharray"), "{reference}");
            assert!(reference.contains("stroke-width=\"2\""), "{reference}");
            // The value is written beside the line, and the legend names it.
            let shown = format!(">{} %</text>", chart::number(value));
            assert!(reference.contains(&shown), "{reference} lacks {shown}");
            assert!(
                svg.contains(&format!(">{label}</text>")),
                "legend lacks {label}"
            );
        }
        let grid = elements(&svg, "grid");
        assert!(
            grid.iter()
                .all(|g| !g.contains("dasharray") && g.contains("stroke-width=\"0.8\""))
        );
    }

    #[test]
    fn published_points_outside_the_speeds_run_are_left_out_and_said() {
        let mut results = results();
        results.config.speeds_mph = vec![40.0, 45.0, 50.0];
        let svg = impact_vs_speed(&results).svg();
        let crosses = elements(&svg, "marker")
            .into_iter()
            .filter(|m| m.contains(PUBLISHED))
            .count();
        // Table 23 has 11 speeds, 40–90 mph by 5: 40, 45 and 50 mph are within the padded
        // axis of 40–50 mph in km/h.
        assert_eq!(crosses, 3, "{svg}");
        assert!(
            svg.contains("Outside the axes, not drawn: dissertation table 23")
                && svg.contains(": 8</text>"),
            "{svg}"
        );
    }

    #[test]
    fn tire_forces_have_one_panel_per_axle() {
        let results = results();
        let figure = tire_forces(&results);
        let axles = results.traces[0].tire.len();
        assert_eq!(figure.panels.len(), axles);
        let svg = figure.svg();
        assert_eq!(elements(&svg, "plot-area").len(), axles);
        for a in 0..axles {
            assert!(
                svg.contains(&format!(
                    "Left tire force, {} axle",
                    results.vehicle.axle_names[a]
                )),
                "{svg}"
            );
            // Each panel holds every traced case once, beside its on-deck band.
            let lines = |style: fn(&chart::Style) -> bool| {
                figure.panels[a]
                    .series
                    .iter()
                    .filter(|s| style(&s.style))
                    .count()
            };
            assert_eq!(
                lines(|s| matches!(s, chart::Style::Line { .. })),
                results.traces.len()
            );
            assert_eq!(
                lines(|s| matches!(s, chart::Style::Band(..))),
                results.traces.len()
            );
        }
    }

    /// The on-deck interval runs from the first axle at x = 0 to the last axle at x = L.
    #[test]
    fn the_on_deck_interval_is_marked_on_the_histories() {
        let results = results();
        let trace = &results.traces[0];
        let (from, to) = on_deck(&results, trace).unwrap();
        let at = |t: f64| {
            let k = trace.time.iter().position(|&x| x == t).unwrap();
            trace.front_position[k]
        };
        assert!(at(from) >= 0.0 && from >= trace.time[0], "{from}");
        let off = results.config.length() + results.config.vehicle_length();
        assert!(at(to) >= off || to == *trace.time.last().unwrap(), "{to}");
        let svg = deflection_histories(&results).svg();
        assert_eq!(elements(&svg, "band").len(), results.traces.len(), "{svg}");
        assert!(svg.contains("on the deck"), "{svg}");
    }

    /// Deflection and moment against x/L: one panel each, only while the vehicle is on it.
    #[test]
    fn deflection_and_moment_are_plotted_against_the_position_on_the_span() {
        let results = results();
        let figure = along_the_span(&results);
        assert_eq!(figure.panels.len(), 2);
        assert!(figure.panels[0].x_label.contains("x/L"));
        let last = 1.0 + results.config.vehicle_length() / results.config.length();
        for panel in &figure.panels {
            for s in &panel.series {
                assert!(s.points.iter().all(|p| (0.0..=last).contains(&p.0)));
            }
        }
        assert!(figure.svg().contains("Moment at the monitor section"));
    }

    #[test]
    fn axle_titles_read_as_words() {
        assert_eq!(axle_title("steer"), "steer axle");
        assert_eq!(axle_title("axle1"), "axle 1");
        assert_eq!(axle_title("truck2 axle3"), "truck2 axle 3");
    }
}
