//! What the traffic study found: each event's static and (where run) dynamic peaks, the block
//! maxima of both, and the characteristic values (75- and 1000-year return levels) of the
//! static effects, the dynamic effects and their ratio.
//!
//! The dynamic block maximum of a day is the largest dynamic peak among the day's events that
//! ran dynamically, which include the day's largest static events of the governing effect
//! (`traffic.govern`): the dynamic maximum of a day is taken to come from its statically
//! largest events, as the assessment-dynamic-ratio studies assume (OBrien, Nowak & Caprani,
//! ch. 4; docs/traffic-sources.md §6). For the other effects that is an approximation, stated
//! in the report. Weekly maxima are fitted when there are at least ten weeks.

use extremes::ReturnLevel;
use traffic::lifetime::{Block, Characteristic, characteristic};
use traffic::static_effects::Peak;

use super::selection::Reason;
use crate::config::StudyError;

/// The return periods reported (years): AASHTO LRFD's design life and the Eurocode's basis.
pub const PERIODS: [f64; 2] = [75.0, 1000.0];

/// One event's dynamic run.
#[derive(Debug, Clone, PartialEq)]
pub struct Dynamic {
    /// The case's id.
    pub case: String,
    /// Why it ran.
    pub reason: Reason,
    /// The static peaks of the vehicles as they ran: what the dynamic peaks are divided by.
    pub static_peaks: Vec<Peak>,
    /// Largest magnitude of each effect (w, M, V per point) over the run.
    pub peaks: Vec<f64>,
}

/// The characteristic values of one effect for one block length.
#[derive(Debug, Clone)]
pub struct EffectStats {
    /// The effect's index (w, M, V per point).
    pub effect: usize,
    /// The block.
    pub block: Block,
    /// The static fit.
    pub static_fit: Characteristic,
    /// The dynamic fit, when enough blocks have a dynamic maximum.
    pub dynamic_fit: Option<Characteristic>,
}

/// `(time, |value|)` of every event for `effect`.
pub fn static_series(starts: &[f64], peaks: &[Vec<Peak>], effect: usize) -> Vec<(f64, f64)> {
    starts
        .iter()
        .zip(peaks)
        .map(|(&t, p)| (t, p[effect].value.abs()))
        .collect()
}

/// `(time, peak)` of every event that ran dynamically, for `effect`.
pub fn dynamic_series(
    starts: &[f64],
    dynamic: &[(usize, Dynamic)],
    effect: usize,
) -> Vec<(f64, f64)> {
    dynamic
        .iter()
        .map(|(i, d)| (starts[*i], d.peaks[effect]))
        .collect()
}

/// The blocks to fit over `days` of traffic: days, and weeks when there are ten.
pub fn blocks(days: f64) -> Vec<Block> {
    let mut b = vec![Block::Day];
    if days >= 10.0 * traffic::lifetime::DAYS_PER_WEEK {
        b.push(Block::Week);
    }
    b
}

/// The statistics of every effect for every block.
pub fn effect_stats(
    names: &[String],
    starts: &[f64],
    peaks: &[Vec<Peak>],
    dynamic: &[(usize, Dynamic)],
    days: f64,
) -> Result<Vec<EffectStats>, StudyError> {
    let fit_error = |e: traffic::TrafficError| StudyError::model("traffic statistics", e);
    let mut out = Vec::new();
    for block in blocks(days) {
        for (effect, name) in names.iter().enumerate() {
            let s = static_series(starts, peaks, effect);
            let static_fit = characteristic(name, &s, block, &PERIODS).map_err(fit_error)?;
            let d = dynamic_series(starts, dynamic, effect);
            // Too few dynamic block maxima (or no spread) leave the dynamic side unfitted.
            let dynamic_fit = characteristic(name, &d, block, &PERIODS).ok();
            out.push(EffectStats {
                effect,
                block,
                static_fit,
                dynamic_fit,
            });
        }
    }
    Ok(out)
}

/// One row of the characteristic values: an effect, a block, a return period.
#[derive(Debug, Clone, Copy)]
pub struct Row<'a> {
    /// The effect's statistics.
    pub stats: &'a EffectStats,
    /// The return period (years).
    pub period: f64,
    /// The static level.
    pub level: ReturnLevel,
    /// The dynamic level and its fit, if fitted.
    pub dynamic: Option<(ReturnLevel, &'a Characteristic)>,
}

/// Every row of `stats`: each effect and block at each of [`PERIODS`].
pub fn rows(stats: &[EffectStats]) -> impl Iterator<Item = Row<'_>> {
    stats.iter().flat_map(|s| {
        PERIODS.iter().enumerate().map(move |(k, &period)| Row {
            stats: s,
            period,
            level: s.static_fit.levels[k].1,
            dynamic: s.dynamic_fit.as_ref().map(|d| (d.levels[k].1, d)),
        })
    })
}
