//! `--bridge both`: the mean impact of the plate and of the FE deck on one plot.

use super::{coupling_color, speed_axis, speed_range};
use crate::chart::{Chart, Figure, Marker, Series};
use crate::results::StudyResults;

/// Name of the plot (its file stem).
pub(crate) const NAME: &str = "impact_plate_and_fe";

/// Mean impact per speed, each coupling in its colour: the plate as a thick line with dots,
/// the FE deck as a thin line with squares; each deck's fundamental in the legend.
pub(crate) fn draw(plate: &StudyResults, fe: &StudyResults) -> Figure {
    let units = plate.config.units;
    let v = units.speed();
    let mut series = Vec::new();
    for (results, deck, width, marker) in [
        (plate, "plate", 2.5, Marker::Dot),
        (fe, "FE", 1.5, Marker::Square),
    ] {
        let summaries = results.summaries();
        let f1 = results.deck_frequencies_hz.first().copied().unwrap_or(0.0);
        for &c in &results.config.couplings {
            let points = summaries
                .iter()
                .filter(|s| s.coupling == c)
                .map(|s| (v.of(s.speed_mph), 100.0 * s.impact.mean))
                .collect();
            series.push(
                Series::line(
                    format!("{c}: {deck} ({f1:.2} Hz)"),
                    coupling_color(c),
                    points,
                )
                .with_markers(width, marker),
            );
        }
    }
    let lo = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(0.0, f64::min);
    let hi = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(lo + 1.0, f64::max);
    let (x_label, x_unit) = speed_axis(units);
    Figure::single(
        NAME,
        Chart {
            title: "Mean impact versus speed: plate and finite-element deck".into(),
            x_label,
            y_label: "mean impact (%)".into(),
            series,
            x_range: Some(speed_range(units, plate.config.speeds_mph.iter().copied())),
            y_range: Some((lo, hi + 0.06 * (hi - lo))),
            units: (x_unit, "%".into()),
        },
    )
}
