//! The traffic study's files, each a plain table a user can check by hand: `vehicles.csv`
//! (every vehicle, the records format of docs/traffic.md), `events.csv` (every event, its
//! vehicles, static peaks, dynamic peaks where run), `maxima.csv` (block maxima),
//! `characteristic.csv` (return levels, static, dynamic and their ratio) and
//! `influence_lines.csv` (the lines the static effects were read from).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use traffic::lifetime::Law;

use super::outcome::{Dynamic, EffectStats};
use super::statics::Statics;

/// The files the traffic study writes (removed before a study writes them again).
pub const OWNED: [&str; 9] = [
    "vehicles.csv",
    "events.csv",
    "maxima.csv",
    "characteristic.csv",
    "influence_lines.csv",
    "return_levels.svg",
    "dynamic_ratios.svg",
    "return_levels.png",
    "dynamic_ratios.png",
];

/// Each effect's column name with its unit: `w_mon_m`, `M_mon_Nm`, `V_mon_N`, `w_sec1_m`, …
pub fn effect_names(points: usize) -> Vec<String> {
    (0..points)
        .flat_map(|p| {
            let at = super::statics::point_name(p);
            [
                format!("w_{at}_m"),
                format!("M_{at}_Nm"),
                format!("V_{at}_N"),
            ]
        })
        .collect()
}

fn write(dir: &Path, name: &str, text: String) -> Result<PathBuf, std::io::Error> {
    let path = dir.join(name);
    std::fs::write(&path, text)?;
    Ok(path)
}

/// `events.csv`: one row an event.
pub fn events_csv(statics: &Statics, names: &[String], dynamic: &[(usize, Dynamic)]) -> String {
    let mut out =
        String::from("event,start_s,end_s,first_vehicle,last_vehicle,vehicles,lanes,gvw_kN");
    for n in names {
        let _ = write!(out, ",static_{n}");
    }
    out.push_str(",dynamic_case,dynamic_reason");
    for n in names {
        let _ = write!(out, ",dynamic_{n}");
    }
    for n in names {
        let _ = write!(out, ",ratio_{n}");
    }
    out.push('\n');
    let mut d = dynamic.iter().peekable();
    for (i, (e, peaks)) in statics.events.iter().zip(&statics.peaks).enumerate() {
        let on = &statics.vehicles[e.vehicles.clone()];
        let mut lanes: Vec<usize> = on.iter().map(|v| v.lane).collect();
        lanes.sort_unstable();
        lanes.dedup();
        let lanes: Vec<String> = lanes.iter().map(usize::to_string).collect();
        let gvw: f64 = on.iter().map(traffic::Vehicle::gvw).sum();
        let _ = write!(
            out,
            "{},{:.3},{:.3},{},{},{},{},{:.1}",
            i + 1,
            e.start,
            e.end,
            e.vehicles.start + 1,
            e.vehicles.end,
            on.len(),
            lanes.join(" "),
            gvw / 1e3
        );
        for p in peaks {
            let _ = write!(out, ",{:e}", p.value);
        }
        match d.next_if(|(j, _)| *j == i) {
            Some((_, run)) => {
                let _ = write!(out, ",{},{}", run.case, run.reason.name());
                for v in &run.peaks {
                    let _ = write!(out, ",{v:e}");
                }
                for (v, s) in run.peaks.iter().zip(&run.static_peaks) {
                    let _ = write!(out, ",{:.5}", v / s.value.abs());
                }
            }
            None => out.push_str(&",".repeat(1 + 2 * names.len() + 1)),
        }
        out.push('\n');
    }
    out
}

/// `maxima.csv`: every block's static and dynamic maximum of every effect.
pub fn maxima_csv(stats: &[EffectStats], names: &[String]) -> String {
    let mut out = String::from("block,index,effect,static_max,dynamic_max\n");
    for s in stats {
        let dynamic: std::collections::HashMap<u64, f64> = s
            .dynamic_fit
            .as_ref()
            .map(|d| {
                d.maxima
                    .blocks
                    .iter()
                    .copied()
                    .zip(d.maxima.maxima.iter().copied())
                    .collect()
            })
            .unwrap_or_default();
        for (b, m) in s
            .static_fit
            .maxima
            .blocks
            .iter()
            .zip(&s.static_fit.maxima.maxima)
        {
            let dyn_max = dynamic.get(b).map_or(String::new(), |v| format!("{v:e}"));
            let _ = writeln!(
                out,
                "{},{},{},{m:e},{dyn_max}",
                s.block.name(),
                b,
                names[s.effect]
            );
        }
    }
    out
}

fn law(l: Law) -> &'static str {
    match l {
        Law::Gev => "GEV",
        Law::Gumbel => "Gumbel",
    }
}

/// `characteristic.csv`: each effect, block and return period: the static and dynamic levels
/// with their 95 % intervals and the ratio dynamic/static.
pub fn characteristic_csv(stats: &[EffectStats], names: &[String]) -> String {
    let mut out = String::from(
        "effect,block,blocks,period_years,static_law,static_shape,static,static_lower,static_upper,\
         dynamic_law,dynamic_blocks,dynamic,dynamic_lower,dynamic_upper,ratio\n",
    );
    for r in super::outcome::rows(stats) {
        let (s, st) = (r.stats, r.level);
        let _ = write!(
            out,
            "{},{},{},{},{},{:.4},{:e},{:e},{:e}",
            names[s.effect],
            s.block.name(),
            s.static_fit.maxima.maxima.len(),
            r.period,
            law(s.static_fit.law),
            s.static_fit.fit().law.shape,
            st.level,
            st.lower,
            st.upper
        );
        match r.dynamic {
            Some((dy, d)) => {
                let _ = writeln!(
                    out,
                    ",{},{},{:e},{:e},{:e},{:.5}",
                    law(d.law),
                    d.maxima.maxima.len(),
                    dy.level,
                    dy.lower,
                    dy.upper,
                    dy.level / st.level
                );
            }
            None => out.push_str(",,,,,,\n"),
        }
    }
    out
}

/// Write every file into `dir`; the paths written.
pub fn write_all(
    dir: &Path,
    statics: &Statics,
    names: &[String],
    dynamic: &[(usize, Dynamic)],
    stats: &[EffectStats],
) -> Result<Vec<PathBuf>, (PathBuf, std::io::Error)> {
    let files = [
        ("vehicles.csv", traffic::records::to_csv(&statics.vehicles)),
        ("events.csv", events_csv(statics, names, dynamic)),
        ("maxima.csv", maxima_csv(stats, names)),
        ("characteristic.csv", characteristic_csv(stats, names)),
        ("influence_lines.csv", statics.lines.to_csv()),
    ];
    files
        .into_iter()
        .map(|(name, text)| write(dir, name, text).map_err(|e| (dir.join(name), e)))
        .collect()
}
