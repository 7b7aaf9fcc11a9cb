//! `cosim plot`: variables of a results CSV against time, as a self-contained SVG.
//!
//! The chart is the study report's ([`bridge_study::chart`]): legend beside the plot, a
//! tooltip naming each line. Partial results (a file that ends with `# INCOMPLETE: …`) are
//! plotted with the marker in the title. `--out` names an SVG or a PNG (the same picture:
//! [`bridge_study::chart::Figure::png`]).

use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use bridge_study::chart::{Chart, Figure, Series, color};
use orchestrator::ssp::{closest, is_pattern, matches};

use crate::InvalidInput;

/// Most points drawn per line; longer histories keep each stretch's minimum and maximum.
const MAX_POINTS: usize = 4000;

/// Arguments of `cosim plot`.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  \
    cosim plot results.csv bridge.w_mon\n  \
    cosim plot results.csv 'truck.F_tire[*]' --panels --out tires.svg\n\n\
    VAR is a column of the CSV (component.variable) or a pattern with * and ? \
    (brackets match themselves). The first column (time) is the x axis.")]
pub(crate) struct Args {
    /// The results CSV (as `cosim run` or fmpy writes it).
    csv: PathBuf,
    /// Columns to plot (names or * / ? patterns).
    #[arg(required = true, value_name = "VAR")]
    variables: Vec<String>,
    /// The SVG or PNG file to write (by its extension); default: the CSV's name with .svg.
    #[arg(long)]
    out: Option<PathBuf>,
    /// One panel per variable instead of all in one plot.
    #[arg(long)]
    panels: bool,
    /// Largest CSV read (B, KiB, MiB, GiB): the file is streamed, but a device or a file
    /// beyond this is refused before any of it is read.
    #[arg(long, value_name = "SIZE", default_value = "8GiB")]
    max_csv_size: orchestrator::fmu::ByteSize,
}

/// Refuse what is not a regular file of at most `cap` (`/dev/zero` would be read forever).
fn check_csv(path: &Path, cap: orchestrator::fmu::ByteSize) -> Result<()> {
    let meta = std::fs::metadata(path).with_context(|| format!("reading {}", path.display()))?;
    if !meta.is_file() {
        return Err(anyhow::anyhow!(
            "{} is not a regular file (a device, a FIFO or a folder is not read)",
            path.display()
        )
        .context(InvalidInput));
    }
    if meta.len() > cap.0 {
        return Err(anyhow::anyhow!(
            "{} is larger than the limit of {cap} (raise with --max-csv-size)",
            path.display()
        )
        .context(InvalidInput));
    }
    Ok(())
}

pub(crate) fn main(args: Args) -> Result<ExitCode> {
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| args.csv.with_extension("svg"));
    let png = out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !png
        && out
            .extension()
            .is_none_or(|e| !e.eq_ignore_ascii_case("svg"))
    {
        return Err(anyhow::anyhow!(
            "--out {}: only SVG or PNG is written (name it .svg or .png)",
            out.display()
        )
        .context(InvalidInput));
    }
    check_csv(&args.csv, args.max_csv_size)?;
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(&args.csv)
        .with_context(|| format!("reading {}", args.csv.display()))?;
    let header: Vec<String> = reader
        .headers()
        .with_context(|| format!("reading the header of {}", args.csv.display()))?
        .iter()
        .map(str::to_owned)
        .collect();
    let Some(x_name) = header.first().cloned() else {
        bail!("{}: no header", args.csv.display());
    };
    let columns = select(&header, &args.variables, &args.csv).context(InvalidInput)?;
    let mut points: Vec<Vec<(f64, f64)>> = vec![Vec::new(); columns.len()];
    for (line, record) in reader.records().enumerate() {
        let record = record.with_context(|| format!("reading {}", args.csv.display()))?;
        let number = |i: usize| -> Result<f64> {
            let text = record.get(i).unwrap_or("").trim();
            text.parse().with_context(|| {
                format!(
                    "{} row {}: {} = {text:?} is not a number",
                    args.csv.display(),
                    line + 1,
                    header[i]
                )
            })
        };
        let x = number(0)?;
        for (k, &c) in columns.iter().enumerate() {
            points[k].push((x, number(c)?));
        }
    }
    if points.first().is_none_or(Vec::is_empty) {
        bail!("{}: no rows to plot", args.csv.display());
    }
    let incomplete = marker(&args.csv)?;
    let name = args
        .csv
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let title = |what: &str| match &incomplete {
        Some(line) => format!("{what} ({line})"),
        None => what.to_owned(),
    };
    let x_label = if x_name == "time" {
        "time (s)".to_owned()
    } else {
        x_name.clone()
    };
    let unit = if x_name == "time" { "s" } else { "" };
    let series: Vec<Series> = columns
        .iter()
        .zip(points)
        .enumerate()
        .map(|(k, (&c, p))| Series::line(header[c].clone(), color(k), decimate(p)))
        .collect();
    let panels = if args.panels {
        series
            .into_iter()
            .map(|s| Chart {
                title: title(&s.label),
                x_label: x_label.clone(),
                y_label: s.label.clone(),
                units: (unit.into(), String::new()),
                series: vec![s],
                ..Chart::default()
            })
            .collect()
    } else {
        vec![Chart {
            title: title(&name),
            x_label,
            y_label: if series.len() == 1 {
                series[0].label.clone()
            } else {
                "value".into()
            },
            units: (unit.into(), String::new()),
            series,
            ..Chart::default()
        }]
    };
    let figure = Figure {
        id: "plot".into(),
        panels,
    };
    let bytes = if png {
        figure
            .png()
            .map_err(|e| anyhow::anyhow!("drawing {}: {e}", out.display()))?
    } else {
        figure.svg().into_bytes()
    };
    std::fs::write(&out, bytes).with_context(|| format!("writing {}", out.display()))?;
    eprintln!("{} written", out.display());
    Ok(ExitCode::SUCCESS)
}

/// The header columns the user's names and patterns pick, in the order given.
fn select(header: &[String], wanted: &[String], csv: &Path) -> Result<Vec<usize>> {
    let mut columns = Vec::new();
    for name in wanted {
        let found: Vec<usize> = (1..header.len())
            .filter(|&i| {
                if is_pattern(name) {
                    matches(name, &header[i])
                } else {
                    header[i] == *name
                }
            })
            .collect();
        if found.is_empty() {
            let hint = closest(name, header[1..].iter().map(String::as_str))
                .map(|c| format!("; did you mean {c:?}?"))
                .unwrap_or_default();
            bail!("{}: no column {name:?}{hint}", csv.display());
        }
        for i in found {
            if !columns.contains(&i) {
                columns.push(i);
            }
        }
    }
    Ok(columns)
}

/// The `# INCOMPLETE: …` line a partial results file ends with (it is at most a few
/// hundred bytes).
fn marker(path: &Path) -> Result<Option<String>> {
    let mut file =
        std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let length = file.metadata().map(|m| m.len()).unwrap_or(0);
    file.seek(SeekFrom::Start(length.saturating_sub(1024)))?;
    let mut tail = Vec::new();
    file.read_to_end(&mut tail)?;
    let tail = String::from_utf8_lossy(&tail);
    Ok(tail
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .filter(|l| l.starts_with("# INCOMPLETE"))
        .map(|l| l.trim_start_matches("# ").trim_end().to_owned()))
}

/// At most about [`MAX_POINTS`] points: each stretch keeps its first, lowest and highest
/// point, so peaks survive.
fn decimate(points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if points.len() <= MAX_POINTS {
        return points;
    }
    let stretch = points.len().div_ceil(MAX_POINTS / 3);
    let mut kept = Vec::with_capacity(MAX_POINTS);
    for chunk in points.chunks(stretch) {
        let lowest = chunk.iter().min_by(|a, b| a.1.total_cmp(&b.1)).copied();
        let highest = chunk.iter().max_by(|a, b| a.1.total_cmp(&b.1)).copied();
        let mut three: Vec<(f64, f64)> = [Some(chunk[0]), lowest, highest]
            .into_iter()
            .flatten()
            .collect();
        three.sort_by(|a, b| a.0.total_cmp(&b.0));
        three.dedup();
        kept.extend(three);
    }
    if let Some(&last) = points.last()
        && kept.last() != Some(&last)
    {
        kept.push(last);
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::decimate;

    #[test]
    fn decimation_keeps_the_peaks_and_the_ends() {
        let points: Vec<(f64, f64)> = (0..100_000)
            .map(|k| {
                let t = k as f64 * 1e-4;
                (t, (t * 7.0).sin() + if k == 54_321 { 5.0 } else { 0.0 })
            })
            .collect();
        let kept = decimate(points.clone());
        assert!(kept.len() <= 4001, "{}", kept.len());
        assert_eq!(kept.first(), points.first());
        assert_eq!(kept.last(), points.last());
        assert!(kept.contains(&points[54_321]), "the spike survives");
        assert!(kept.windows(2).all(|w| w[0].0 < w[1].0), "in time order");
    }
}
