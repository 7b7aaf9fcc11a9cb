//! Text as pen strokes for the PNG: the Hershey simplex Roman font.
//!
//! The glyphs are `futural.jhf` beside this file, as the Debian package `hershey-fonts-data`
//! ships it (`/usr/share/hershey-fonts/futural.jhf`), unchanged. Its terms ask that these
//! acknowledgements travel with the data: the Hershey Fonts were originally created by
//! Dr. A. V. Hershey while working at the U. S. National Bureau of Standards; the format of
//! the font data in this distribution was originally created by James Hurt, Cognition, Inc.,
//! 900 Technology Park Drive, Billerica, MA 01821. The data may be used by anyone for any
//! purpose and converted into any format except the NTIS one.
//!
//! A stroke font needs no font files, shaping or hinting on the machine (the reason the PNG
//! does not need resvg's text stack); its capitals are scaled to a sans-serif's cap height,
//! 0.72 em, and its widths condensed to the 0.56 em a character the chart's layout
//! reserves. A character outside ASCII is drawn as its nearest
//! ASCII look-alike (`–` as `-`, `·` as a raised dot, `²` as a small raised 2); one without a
//! look-alike as `?`.

use std::sync::OnceLock;

/// The font data (96 glyphs, ASCII 32–127, the last a filled box; one line each: number, vertex count, then pairs
/// of letters, each a coordinate offset from `R`; the first pair is the glyph's left and
/// right edge, ` R` lifts the pen).
const DATA: &str = include_str!("futural.jhf");

/// Font units of the glyphs' cap height (`A` runs from y = −12 to the baseline at 9).
const CAP_HEIGHT: f64 = 21.0;
/// A sans-serif's cap height in em.
const CAP_EM: f64 = 0.72;
/// The baseline in font units.
const BASELINE: f64 = 9.0;
/// The glyphs' widths relative to their height: the simplex Roman is wider than the
/// Helvetica-like sans-serif whose widths the chart's layout assumes (0.56 em a character),
/// so it is condensed to about that.
const CONDENSED: f64 = 0.88;

/// One glyph: its advance edges and its strokes (font units, y down).
#[derive(Debug, Clone, PartialEq)]
struct Glyph {
    left: f64,
    right: f64,
    strokes: Vec<Vec<(f64, f64)>>,
}

fn parse(data: &str) -> Result<Vec<Glyph>, String> {
    let coordinate = |b: u8| f64::from(b) - f64::from(b'R');
    let mut glyphs = Vec::new();
    for (n, line) in data
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let bad = |why: &str| format!("futural.jhf line {}: {why}", n + 1);
        let bytes = line.as_bytes();
        let count: usize = line
            .get(5..8)
            .and_then(|c| c.trim().parse().ok())
            .ok_or_else(|| bad("no vertex count in columns 6–8"))?;
        let body = &bytes[8..];
        if body.len() != 2 * count || count == 0 {
            return Err(bad(&format!("{count} vertices, {} letters", body.len())));
        }
        let mut strokes = vec![Vec::new()];
        for pair in body[2..].chunks(2) {
            if pair == b" R" {
                strokes.push(Vec::new());
            } else if let Some(stroke) = strokes.last_mut() {
                stroke.push((coordinate(pair[0]), coordinate(pair[1])));
            }
        }
        strokes.retain(|s| !s.is_empty());
        glyphs.push(Glyph {
            left: coordinate(body[0]),
            right: coordinate(body[1]),
            strokes,
        });
    }
    if glyphs.len() < 95 {
        return Err(format!("futural.jhf has {} glyphs, not 95", glyphs.len()));
    }
    Ok(glyphs)
}

fn glyphs() -> &'static [Glyph] {
    static GLYPHS: OnceLock<Vec<Glyph>> = OnceLock::new();
    // The data is part of the source; its own test parses it.
    GLYPHS.get_or_init(|| parse(DATA).unwrap_or_default())
}

/// A character as glyphs of the font: (ASCII character, scale, raise in font units).
fn pieces(c: char) -> Vec<(char, f64, f64)> {
    let plain = |s: &str| s.chars().map(|c| (c, 1.0, 0.0)).collect();
    match c {
        ' '..='~' => vec![(c, 1.0, 0.0)],
        '–' | '—' | '−' | '‐' => plain("-"),
        '·' | '•' => vec![('.', 1.0, -7.0)],
        '²' => vec![('2', 0.6, -9.0)],
        '³' => vec![('3', 0.6, -9.0)],
        '¹' => vec![('1', 0.6, -9.0)],
        '°' => vec![('o', 0.6, -9.0)],
        'µ' | 'μ' => plain("u"),
        'ρ' => plain("p"),
        '≥' => plain(">="),
        '≤' => plain("<="),
        '×' => plain("x"),
        '→' => plain("->"),
        '±' => plain("+-"),
        'é' | 'è' | 'ê' => plain("e"),
        'ý' => plain("y"),
        _ => plain("?"),
    }
}

/// px per font unit at font size `size` (px).
fn unit(size: f64) -> f64 {
    size * CAP_EM / CAP_HEIGHT
}

/// The width of `text` at font size `size` (px).
pub fn width(text: &str, size: f64) -> f64 {
    let glyphs = glyphs();
    let units: f64 = text
        .chars()
        .flat_map(pieces)
        .filter_map(|(c, scale, _)| {
            let g = glyphs.get((c as usize).checked_sub(32)?)?;
            Some(scale * (g.right - g.left))
        })
        .sum();
    units * unit(size) * CONDENSED
}

/// The pen strokes of `text` at font size `size` (px), from its start on the baseline at
/// (0, 0), y down.
pub fn strokes(text: &str, size: f64) -> Vec<Vec<(f64, f64)>> {
    let (glyphs, u) = (glyphs(), unit(size));
    let mut out = Vec::new();
    let mut pen = 0.0;
    for (c, scale, raise) in text.chars().flat_map(pieces) {
        let Some(g) = (c as usize).checked_sub(32).and_then(|k| glyphs.get(k)) else {
            continue;
        };
        for stroke in &g.strokes {
            out.push(
                stroke
                    .iter()
                    .map(|&(x, y)| {
                        (
                            pen + scale * (x - g.left) * u * CONDENSED,
                            (scale * (y - BASELINE) + raise) * u,
                        )
                    })
                    .collect(),
            );
        }
        pen += scale * (g.right - g.left) * u * CONDENSED;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_font_data_parses_into_the_95_printable_characters() {
        let glyphs = parse(DATA).unwrap();
        assert_eq!(glyphs.len(), 96, "ASCII 32-126 and a filled box");
        assert!(glyphs[0].strokes.is_empty(), "a space draws nothing");
        // `A`: three strokes, cap height 21 units down to the baseline.
        let a = &glyphs[usize::from(b'A' - 32)];
        assert_eq!(a.strokes.len(), 3);
        let ys: Vec<f64> = a.strokes.iter().flatten().map(|p| p.1).collect();
        assert_eq!(ys.iter().copied().fold(f64::INFINITY, f64::min), -12.0);
        assert_eq!(
            ys.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            BASELINE
        );
        assert!(
            parse("12345 99AB").is_err(),
            "a short glyph line is refused"
        );
    }

    #[test]
    fn text_is_about_as_wide_as_the_layout_reserves() {
        // The legend wraps at 31 characters and leaves 216 px for a line: a long label of
        // the report fits, and an average text is near the 0.56 em a character reserved.
        let text = "two-way 144.84 km/h on the deck";
        assert_eq!(text.chars().count(), 31);
        assert!(width(text, 12.0) < 216.0, "{}", width(text, 12.0));
        let text = "Impact at the deck centre versus speed";
        let per_char = width(text, 12.0) / 12.0 / text.chars().count() as f64;
        assert!((0.48..0.56).contains(&per_char), "{per_char} em");
        // Capitals reach 0.72 em above the baseline, nothing falls below the descenders.
        let ys: Vec<f64> = strokes("E", 12.0)
            .into_iter()
            .flatten()
            .map(|p| p.1)
            .collect();
        let top = ys.iter().copied().fold(f64::INFINITY, f64::min);
        assert!((top + 0.72 * 12.0).abs() < 1e-9, "{top}");
        assert!(width("kN·m²", 12.0) > width("kNm", 12.0));
        assert_eq!(strokes("\u{1F600}", 12.0), strokes("?", 12.0));
    }
}
