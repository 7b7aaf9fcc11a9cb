//! How close a generated stream comes to the statistics it was generated from: the GVW
//! histogram of a class against its mixture, the mean of each axle spacing, the headways'
//! distribution against the measured model, and the flow.

use crate::mixture::Mixture;
use crate::vehicle::Vehicle;

/// One bin of a histogram: its range, the generated and the model's probability.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bin {
    /// Lower end.
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
    /// Fraction of the generated values in it.
    pub generated: f64,
    /// The model's probability of it.
    pub model: f64,
}

/// The histogram of `values` in bins of `width` from `start` to `end`, against `law`'s
/// truncated distribution.
pub fn histogram(values: &[f64], law: &Mixture, start: f64, end: f64, width: f64) -> Vec<Bin> {
    let n = values.len().max(1) as f64;
    let bins = ((end - start) / width).round() as usize;
    (0..bins)
        .map(|b| {
            let (lower, upper) = (start + b as f64 * width, start + (b + 1) as f64 * width);
            Bin {
                lower,
                upper,
                generated: values.iter().filter(|&&v| v >= lower && v < upper).count() as f64 / n,
                model: law.truncated_cdf(upper) - law.truncated_cdf(lower),
            }
        })
        .collect()
}

/// The largest difference of probability over the bins.
pub fn largest_difference(bins: &[Bin]) -> f64 {
    bins.iter()
        .map(|b| (b.generated - b.model).abs())
        .fold(0.0, f64::max)
}

/// Mean and standard deviation.
pub fn moments(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

/// The headways (s) between consecutive trucks of `lane`.
pub fn headways(vehicles: &[Vehicle], lane: usize) -> Vec<f64> {
    let times: Vec<f64> = vehicles
        .iter()
        .filter(|v| v.lane == lane)
        .map(|v| v.time)
        .collect();
    times.windows(2).map(|w| w[1] - w[0]).collect()
}

/// The fraction of `values` below `x`.
pub fn fraction_below(values: &[f64], x: f64) -> f64 {
    values.iter().filter(|&&v| v < x).count() as f64 / values.len().max(1) as f64
}

/// One class of a lane against its model.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassReport {
    /// The class's name.
    pub name: String,
    /// Generated share of the lane's trucks.
    pub share: f64,
    /// The model's share.
    pub model_share: f64,
    /// Generated GVW mean (N).
    pub gvw_mean: f64,
    /// The truncated mixture's GVW mean (N), by 50 kN bins.
    pub model_gvw_mean: f64,
    /// The untruncated mixture's mean (N).
    pub mixture_mean: f64,
    /// The GVW histogram in 50 kN bins from 0 to 1000 kN.
    pub bins: Vec<Bin>,
    /// Each spacing's generated and model mean (m).
    pub spacings: Vec<(f64, f64)>,
}

/// One lane of a stream against its model.
#[derive(Debug, Clone, PartialEq)]
pub struct LaneReport {
    /// Lane number.
    pub lane: usize,
    /// Generated trucks per day.
    pub per_day: f64,
    /// The model's.
    pub model_per_day: f64,
    /// Each class.
    pub classes: Vec<ClassReport>,
    /// The headways (s).
    pub headways: Vec<f64>,
}

/// The calibration sample docs/traffic.md quotes and the calibration test checks: 20 days of
/// the built-in Auxerre traffic (seed 2026, trucks of a lane 30 m apart), every lane against
/// the model.
pub fn auxerre_sample() -> Result<Vec<LaneReport>, crate::TrafficError> {
    let model = crate::TrafficModel::auxerre();
    let days = 20.0;
    let vehicles = crate::generate(&crate::Generator {
        model: model.clone(),
        seed: 2026,
        days,
        no_overlap: 30.0,
    })?;
    Ok(report(&model, &vehicles, days))
}

/// Every lane of `vehicles` (generated from `model` over `days`) against the model.
pub fn report(model: &crate::TrafficModel, vehicles: &[Vehicle], days: f64) -> Vec<LaneReport> {
    model
        .lanes
        .iter()
        .map(|lane| {
            let mine: Vec<&Vehicle> = vehicles.iter().filter(|v| v.lane == lane.lane).collect();
            let total: f64 = lane.classes.iter().map(|c| c.share).sum();
            let classes = lane
                .classes
                .iter()
                .map(|c| {
                    let axles = c.spacings.len() + 1;
                    let of: Vec<&&Vehicle> =
                        mine.iter().filter(|v| v.loads.len() == axles).collect();
                    let gvw: Vec<f64> = of.iter().map(|v| v.gvw()).collect();
                    let bins = histogram(&gvw, &c.gvw, 0.0, 1000e3, 50e3);
                    ClassReport {
                        name: c.name.clone(),
                        share: of.len() as f64 / mine.len().max(1) as f64,
                        model_share: c.share / total,
                        gvw_mean: moments(&gvw).0,
                        model_gvw_mean: bins
                            .iter()
                            .map(|b| b.model * 0.5 * (b.lower + b.upper))
                            .sum(),
                        mixture_mean: c.gvw.mean(),
                        bins,
                        spacings: c
                            .spacings
                            .iter()
                            .enumerate()
                            .map(|(k, sp)| {
                                let s: Vec<f64> = of.iter().map(|v| v.spacings[k]).collect();
                                (moments(&s).0, sp.mean())
                            })
                            .collect(),
                    }
                })
                .collect();
            LaneReport {
                lane: lane.lane,
                per_day: mine.len() as f64 / days,
                model_per_day: lane.flow.trucks_per_day(),
                classes,
                headways: headways(vehicles, lane.lane),
            }
        })
        .collect()
}
