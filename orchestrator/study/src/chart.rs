//! Self-contained SVG charts written by hand: the report's plots and `cosim plot`.
//!
//! Written rather than drawn with a plotting crate so that what makes a plot readable is
//! decided here and can be tested on the SVG text: the legend sits in its own column right
//! of the plot area, so it never covers data; reference lines (codes, static values) are
//! thick, dashed and labelled with their value at the right edge, unlike the thin grey grid;
//! every series, markers included, has a legend entry; points outside the axes are left out
//! and counted in a note under the plot instead of piling up on the border; every marker
//! and line carries an SVG `<title>`, which a browser shows as a tooltip, so the page needs
//! no script and no network for hover values. A [`Figure`] stacks panels that share the
//! width (one per axle, say).
//!
//! The same picture as PNG ([`Figure::png`]): the layout calls a [`Canvas`] once per mark,
//! and the SVG text and the PNG's pixels are two canvases (`svg.rs`, `raster.rs`), so their
//! positions, lines, colours and labels agree by construction.
//!
//! Adding a series to a plot is one more [`Series`] in its [`Chart`]; nothing else changes.

pub mod font;
mod raster;
mod svg;

/// Colours that stay apart for the colour-blind (the Tableau 10 start).
pub const PALETTE: [&str; 8] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf",
];

/// The `k`-th colour of [`PALETTE`], cycling.
pub fn color(k: usize) -> &'static str {
    PALETTE[k % PALETTE.len()]
}

/// A marker shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// A filled dot.
    Dot,
    /// A hollow circle.
    Ring,
    /// A diagonal cross.
    Cross,
    /// A hollow square.
    Square,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// Points joined by a line of this width; markers at the points when given.
    Line {
        /// Stroke width (px).
        width: f64,
        /// Markers at the points (each with its hover value).
        marker: Option<Marker>,
    },
    /// Markers only.
    Markers(Marker),
    /// A horizontal reference line at this value across the whole plot: dashed, thick,
    /// labelled with the value at its right end.
    Reference(f64),
    /// A shaded interval of x from the first value to the second, the plot's full height
    /// (an interval of interest: the vehicle on the deck).
    Band(f64, f64),
}

/// One labelled series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; also the start of every hover text.
    pub label: String,
    /// Stroke and fill colour (any SVG colour).
    pub color: String,
    /// How it is drawn.
    pub style: Style,
    /// The (x, y) points (none for a reference line).
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A line without markers.
    pub fn line(label: impl Into<String>, color: &str, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            color: color.to_owned(),
            style: Style::Line {
                width: 1.5,
                marker: None,
            },
            points,
        }
    }

    /// Markers without a line.
    pub fn markers(
        label: impl Into<String>,
        color: &str,
        marker: Marker,
        points: Vec<(f64, f64)>,
    ) -> Self {
        Self {
            label: label.into(),
            color: color.to_owned(),
            style: Style::Markers(marker),
            points,
        }
    }

    /// A labelled horizontal reference line at `y`.
    pub fn reference(label: impl Into<String>, color: &str, y: f64) -> Self {
        Self {
            label: label.into(),
            color: color.to_owned(),
            style: Style::Reference(y),
            points: Vec::new(),
        }
    }

    /// A labelled shaded interval of x, `from` to `to`.
    pub fn band(label: impl Into<String>, color: &str, from: f64, to: f64) -> Self {
        Self {
            label: label.into(),
            color: color.to_owned(),
            style: Style::Band(from.min(to), from.max(to)),
            points: Vec::new(),
        }
    }

    /// The same series with a line of `width` and markers.
    pub fn with_markers(mut self, width: f64, marker: Marker) -> Self {
        self.style = Style::Line {
            width,
            marker: Some(marker),
        };
        self
    }
}

/// One plot area with its axes, series and legend.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Chart {
    /// Title above the plot area.
    pub title: String,
    /// Label of the x axis (with its unit).
    pub x_label: String,
    /// Label of the y axis (with its unit).
    pub y_label: String,
    /// The series, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// The x range; default: the points' range.
    pub x_range: Option<(f64, f64)>,
    /// The y range; default: the points' and references' range, padded.
    pub y_range: Option<(f64, f64)>,
    /// Unit of the hover values, after x and y (e.g. `("mph", "%")`).
    pub units: (String, String),
}

/// Panels stacked top to bottom in one SVG.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Figure {
    /// A prefix for the SVG's element ids (unique per page: several figures share one HTML).
    pub id: String,
    /// The panels.
    pub panels: Vec<Chart>,
}

/// Width of a figure (px).
pub const WIDTH: f64 = 900.0;
/// Height of one panel (px).
pub const PANEL_HEIGHT: f64 = 400.0;
const LEFT: f64 = 78.0;
const TOP: f64 = 34.0;
const BOTTOM: f64 = 62.0;
/// The gutter right of the plot area holding the reference lines' values.
const GUTTER: f64 = 80.0;
/// Width of the legend column.
const LEGEND: f64 = 260.0;
const FONT: f64 = 12.0;
/// Radius of the ring and half the size of the cross markers (px).
const MARKER_RADIUS: f64 = 4.0;

/// Pixels of the PNG per px of the SVG: 1800 × 800 a panel, sharp when pasted into a
/// document at the SVG's size.
pub const PNG_SCALE: f64 = 2.0;

/// How a text is placed on its point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Anchor {
    /// The point is the text's start.
    #[default]
    Start,
    /// Its middle.
    Middle,
    /// Its end.
    End,
}

/// A text of the chart, its baseline's point in px.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Text<'a> {
    /// x of the anchor point (px).
    pub x: f64,
    /// y of the baseline (px).
    pub y: f64,
    /// The text.
    pub text: &'a str,
    /// Font size (px).
    pub size: f64,
    /// Bold.
    pub bold: bool,
    /// Where the point is on the text.
    pub anchor: Anchor,
    /// Turned by −90° about its point (an y axis label).
    pub rotated: bool,
    /// Colour; black when none.
    pub fill: Option<&'a str>,
    /// Class in the SVG (what the tests find it by).
    pub class: Option<&'a str>,
}

impl<'a> Text<'a> {
    /// `text` at (x, y) in the chart's font, 12 px, black, anchored at its start.
    pub fn at(x: f64, y: f64, text: &'a str) -> Self {
        Self {
            x,
            y,
            text,
            size: FONT,
            bold: false,
            anchor: Anchor::Start,
            rotated: false,
            fill: None,
            class: None,
        }
    }
}

/// A grid line: vertical at x from y0 to y1, or horizontal at y from x0 to x1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grid {
    /// x, y0, y1.
    Vertical(f64, f64, f64),
    /// y, x0, x1.
    Horizontal(f64, f64, f64),
}

/// What a chart is drawn on, one call per mark in px of the SVG: the SVG text and the PNG's
/// pixels come from the same calls, so they are the same picture (layout, lines, colours,
/// labels). A `title` is the mark's hover text (SVG only).
pub trait Canvas {
    /// Lines drawn with `clip` stay inside `area`.
    fn clip(&mut self, clip: &str, area: Area);
    /// A text.
    fn text(&mut self, text: &Text<'_>);
    /// The grid: thin, light grey.
    fn grid(&mut self, lines: &[Grid]);
    /// The plot area's frame.
    fn frame(&mut self, id: &str, area: Area);
    /// The legend's white box.
    fn legend_box(&mut self, id: &str, area: Area);
    /// A translucent rectangle; with a title it is a data band, without a legend sample.
    fn shade(&mut self, area: Area, color: &str, opacity: f64, title: Option<&str>);
    /// A horizontal line from x0 to x1 at y, dashed (8 on, 4 off) or solid.
    fn rule(&mut self, x0: f64, x1: f64, y: f64, color: &str, width: f64, dashed: bool);
    /// A series' polyline (points in px), clipped to `clip`.
    fn line(&mut self, clip: &str, points: &[(f64, f64)], color: &str, width: f64, title: &str);
    /// A marker centred on (x, y); with a title a data point, without a legend sample.
    fn marker(&mut self, marker: Marker, color: &str, x: f64, y: f64, title: Option<&str>);
    /// The marks until [`Canvas::end_group`] form one group of `class`.
    fn group(&mut self, class: &str, title: &str);
    /// Ends the group.
    fn end_group(&mut self);
}

/// Where a panel's plot area lies, in px of the SVG.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Area {
    /// Left edge.
    pub x0: f64,
    /// Top edge.
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge.
    pub y1: f64,
}

/// The plot area of panel `k`.
pub fn plot_area(k: usize) -> Area {
    let top = k as f64 * PANEL_HEIGHT;
    Area {
        x0: LEFT,
        y0: top + TOP,
        x1: WIDTH - LEGEND - GUTTER,
        y1: top + PANEL_HEIGHT - BOTTOM,
    }
}

/// A value for people: up to 4 significant digits, no trailing zeros.
pub fn number(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let magnitude = value.abs().log10().floor() as i32;
    if !(-4..6).contains(&magnitude) {
        return format!("{value:.3e}");
    }
    let digits = (3 - magnitude).max(0) as usize;
    let text = format!("{value:.digits$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text
    }
}

/// Ticks at 1, 2 or 5 × 10^k covering [lo, hi], about `count` of them.
pub fn ticks(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let span = hi - lo;
    if span.is_nan() || span <= 0.0 || span.is_infinite() {
        return vec![lo];
    }
    let raw = span / count.max(1) as f64;
    let power = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * power);
    // A tick on the range's end stays despite rounding (-0.3 / 0.1 = -2.9999999999999996).
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last)
        .map(|i| {
            let t = i as f64 * step;
            // -0 and 1e-17 drift read badly as labels.
            if t.abs() < step * 1e-9 { 0.0 } else { t }
        })
        .collect()
}

/// The range of `values` (finite ones), widened by `pad` of its span on each side; a single
/// value still gets an axis of some width.
pub fn padded_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = (hi - lo).max(0.05 * lo.abs().max(hi.abs())).max(1e-9);
    let pad = if hi > lo { pad } else { 0.5 };
    (lo - pad * span, hi + pad * span)
}

impl Chart {
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let x = self.x_range.unwrap_or_else(|| {
            padded_range(
                self.series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.0)),
                0.0,
            )
        });
        let y = self.y_range.unwrap_or_else(|| {
            let inside = |p: &&(f64, f64)| p.0 >= x.0 && p.0 <= x.1;
            padded_range(
                self.series.iter().flat_map(|s| {
                    s.points
                        .iter()
                        .filter(inside)
                        .map(|p| p.1)
                        .chain(match s.style {
                            Style::Reference(y) => Some(y),
                            _ => None,
                        })
                }),
                0.06,
            )
        });
        (x, y)
    }

    fn draw(&self, canvas: &mut dyn Canvas, id: &str, k: usize) {
        let area = plot_area(k);
        let ((x0, x1), (y0, y1)) = self.ranges();
        let sx = |x: f64| area.x0 + (x - x0) / (x1 - x0) * (area.x1 - area.x0);
        let sy = |y: f64| area.y1 - (y - y0) / (y1 - y0) * (area.y1 - area.y0);
        let inside = |&(x, y): &(f64, f64)| {
            let tolerance = 1e-9 * ((x1 - x0).abs() + (y1 - y0).abs());
            x >= x0 - tolerance && x <= x1 + tolerance && y >= y0 - tolerance && y <= y1 + tolerance
        };
        let clip = format!("{id}-clip{k}");
        canvas.clip(&clip, area);
        canvas.text(&Text {
            size: 15.0,
            bold: true,
            ..Text::at(area.x0, area.y0 - 12.0, &self.title)
        });
        // Grid and ticks: thin, light, solid.
        let mut grid = Vec::new();
        for t in ticks(x0, x1, 8) {
            let x = sx(t);
            grid.push(Grid::Vertical(x, area.y0, area.y1));
            canvas.text(&Text {
                anchor: Anchor::Middle,
                ..Text::at(x, area.y1 + 16.0, &number(t))
            });
        }
        for t in ticks(y0, y1, 8) {
            let y = sy(t);
            grid.push(Grid::Horizontal(y, area.x0, area.x1));
            canvas.text(&Text {
                anchor: Anchor::End,
                ..Text::at(area.x0 - 6.0, y + 4.0, &number(t))
            });
        }
        canvas.grid(&grid);
        canvas.frame(&format!("{id}-area{k}"), area);
        canvas.text(&Text {
            size: 13.0,
            anchor: Anchor::Middle,
            ..Text::at((area.x0 + area.x1) / 2.0, area.y1 + 36.0, &self.x_label)
        });
        canvas.text(&Text {
            size: 13.0,
            anchor: Anchor::Middle,
            rotated: true,
            ..Text::at(area.x0 - 56.0, (area.y0 + area.y1) / 2.0, &self.y_label)
        });
        let (ux, uy) = (&self.units.0, &self.units.1);
        let hover = |label: &str, (x, y): (f64, f64)| {
            format!("{label}: {} {ux}, {} {uy}", number(x), number(y))
        };
        let mut omitted: Vec<(String, usize)> = Vec::new();
        for series in &self.series {
            let c = &series.color;
            let label = &series.label;
            match series.style {
                Style::Band(from, to) => {
                    let (a, b) = (from.max(x0), to.min(x1));
                    if a >= b {
                        omitted.push((label.clone(), 1));
                        continue;
                    }
                    let title = format!("{label}: {} to {} {ux}", number(from), number(to));
                    let rect = Area {
                        x0: sx(a),
                        y0: area.y0,
                        x1: sx(b),
                        y1: area.y1,
                    };
                    canvas.shade(rect, c, 0.12, Some(&title));
                }
                Style::Reference(y) => {
                    if !inside(&(x0, y)) {
                        omitted.push((label.clone(), 1));
                        continue;
                    }
                    let py = sy(y);
                    canvas.group("reference", &format!("{label}: {} {uy}", number(y)));
                    canvas.rule(area.x0, area.x1, py, c, 2.0, true);
                    canvas.text(&Text {
                        size: 11.0,
                        fill: Some(c.as_str()),
                        class: Some("reference-value"),
                        ..Text::at(
                            area.x1 + 4.0,
                            py + 4.0,
                            format!("{} {uy}", number(y)).trim_end(),
                        )
                    });
                    canvas.end_group();
                }
                Style::Line { width, marker } => {
                    let shown: Vec<(f64, f64)> = series
                        .points
                        .iter()
                        .filter(|p| p.0.is_finite() && p.1.is_finite())
                        .map(|&(x, y)| (sx(x), sy(y)))
                        .collect();
                    canvas.line(&clip, &shown, c, width, label);
                    if let Some(marker) = marker {
                        let n = draw_markers(canvas, marker, series, &inside, &sx, &sy, &hover);
                        if n > 0 {
                            omitted.push((label.clone(), n));
                        }
                    }
                }
                Style::Markers(marker) => {
                    let n = draw_markers(canvas, marker, series, &inside, &sx, &sy, &hover);
                    if n > 0 {
                        omitted.push((label.clone(), n));
                    }
                }
            }
        }
        self.legend(canvas, id, k);
        if !omitted.is_empty() {
            let what: Vec<String> = omitted
                .iter()
                .map(|(label, n)| format!("{label}: {n}"))
                .collect();
            canvas.text(&Text {
                size: 11.0,
                fill: Some("#555"),
                class: Some("omitted"),
                ..Text::at(
                    area.x0,
                    area.y1 + 54.0,
                    &format!("Outside the axes, not drawn: {}", what.join("; ")),
                )
            });
        }
    }

    fn legend(&self, canvas: &mut dyn Canvas, id: &str, k: usize) {
        let area = plot_area(k);
        let entries: Vec<&Series> = self.series.iter().filter(|s| !s.label.is_empty()).collect();
        if entries.is_empty() {
            return;
        }
        let (x, y) = (area.x1 + GUTTER, area.y0);
        // Long labels wrap at spaces within the column; a line is 14 px, an entry 4 px more.
        let max_chars = ((LEGEND - 48.0) / (0.56 * FONT)) as usize;
        let wrapped: Vec<Vec<String>> = entries.iter().map(|s| wrap(&s.label, max_chars)).collect();
        let height = wrapped
            .iter()
            .map(|w| 14.0 * w.len() as f64 + 4.0)
            .sum::<f64>()
            + 8.0;
        canvas.legend_box(
            &format!("{id}-legend{k}"),
            Area {
                x0: x,
                y0: y,
                x1: x + LEGEND - 8.0,
                y1: y + height,
            },
        );
        let mut cy = y + 13.0;
        for (s, lines) in entries.iter().zip(&wrapped) {
            let c = &s.color;
            let (sample_x0, sample_x1) = (x + 6.0, x + 30.0);
            canvas.group("legend-entry", &s.label);
            match s.style {
                Style::Band(..) => {
                    let rect = Area {
                        x0: sample_x0,
                        y0: cy - 5.0,
                        x1: sample_x1,
                        y1: cy + 5.0,
                    };
                    canvas.shade(rect, c, 0.25, None);
                }
                Style::Reference(_) => canvas.rule(sample_x0, sample_x1, cy, c, 2.0, true),
                Style::Line { width, marker } => {
                    canvas.rule(sample_x0, sample_x1, cy, c, width, false);
                    if let Some(m) = marker {
                        canvas.marker(m, c, (sample_x0 + sample_x1) / 2.0, cy, None);
                    }
                }
                Style::Markers(m) => canvas.marker(m, c, (sample_x0 + sample_x1) / 2.0, cy, None),
            }
            for line in lines {
                canvas.text(&Text::at(sample_x1 + 6.0, cy + 4.0, line));
                cy += 14.0;
            }
            cy += 4.0;
            canvas.end_group();
        }
    }
}

/// `text` in lines of at most `width` characters, broken at spaces (a longer word stays
/// whole on its own line).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_owned()),
        }
    }
    lines
}

/// Draw the markers of `series` that lie inside the axes; the number left out.
fn draw_markers(
    canvas: &mut dyn Canvas,
    marker: Marker,
    series: &Series,
    inside: &dyn Fn(&(f64, f64)) -> bool,
    sx: &dyn Fn(f64) -> f64,
    sy: &dyn Fn(f64) -> f64,
    hover: &dyn Fn(&str, (f64, f64)) -> String,
) -> usize {
    let mut omitted = 0;
    for &p in &series.points {
        if !(p.0.is_finite() && p.1.is_finite()) {
            continue;
        }
        if !inside(&p) {
            omitted += 1;
            continue;
        }
        let title = hover(&series.label, p);
        canvas.marker(marker, &series.color, sx(p.0), sy(p.1), Some(&title));
    }
    omitted
}

impl Figure {
    /// A figure of one panel.
    pub fn single(id: &str, chart: Chart) -> Self {
        Self {
            id: id.to_owned(),
            panels: vec![chart],
        }
    }

    /// Its height (px of the SVG).
    pub fn height(&self) -> f64 {
        PANEL_HEIGHT * self.panels.len().max(1) as f64
    }

    fn paint(&self, canvas: &mut dyn Canvas) {
        for (k, chart) in self.panels.iter().enumerate() {
            chart.draw(canvas, &self.id, k);
        }
    }

    /// The SVG text.
    pub fn svg(&self) -> String {
        let mut canvas = svg::SvgCanvas::new(WIDTH, self.height());
        self.paint(&mut canvas);
        canvas.finish()
    }

    /// The same picture as a PNG file's bytes, [`PNG_SCALE`] pixels per px of the SVG, drawn
    /// by the same layout ([`Canvas`]) with the stroke font of [`font`]; an error names
    /// what could not be drawn or encoded.
    pub fn png(&self) -> Result<Vec<u8>, String> {
        let mut canvas = raster::RasterCanvas::new(WIDTH, self.height(), PNG_SCALE)?;
        self.paint(&mut canvas);
        canvas.finish()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The value of attribute `name` in an SVG element's text.
    pub(crate) fn attribute(element: &str, name: &str) -> Option<f64> {
        let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
        let end = start + element[start..].find('"')?;
        element[start..end].parse().ok()
    }

    /// Every element `<tag …>` with `class="…"` in `svg`, as its opening text.
    pub(crate) fn elements<'a>(svg: &'a str, class: &str) -> Vec<&'a str> {
        let needle = format!("class=\"{class}\"");
        svg.match_indices(&needle)
            .map(|(i, _)| {
                let open = svg[..i].rfind('<').unwrap();
                let close = i + svg[i..].find('>').unwrap();
                &svg[open..=close]
            })
            .collect()
    }

    /// The (x, y) of a marker element.
    pub(crate) fn marker_position(element: &str) -> (f64, f64) {
        attribute(element, "cx")
            .zip(attribute(element, "cy"))
            .or_else(|| attribute(element, "data-x").zip(attribute(element, "data-y")))
            .expect("a marker has a position")
    }

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        assert_eq!(ticks(0.0, 10.0, 5), vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        let t = ticks(-0.3, 0.3, 6);
        assert_eq!(t.len(), 7, "{t:?}");
        for (got, want) in t.iter().zip([-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]) {
            assert!((got - want).abs() < 1e-12, "{t:?}");
        }
        assert_eq!(ticks(1.0, 1.0, 5), vec![1.0]);
        let t = ticks(3.7, 96.2, 8);
        assert!(t.first().unwrap() >= &3.7 && t.last().unwrap() <= &96.2);
        assert!(t.len() >= 4 && t.len() <= 12, "{t:?}");
    }

    #[test]
    fn numbers_for_people() {
        assert_eq!(number(21.052631), "21.05");
        assert_eq!(number(33.0), "33");
        assert_eq!(number(0.00125), "0.00125");
        assert_eq!(number(-4.0), "-4");
        assert_eq!(number(1.5e-7), "1.500e-7");
    }

    #[test]
    fn points_outside_the_axes_are_counted_not_drawn() {
        let chart = Chart {
            title: "t".into(),
            series: vec![Series::markers(
                "table",
                color(0),
                Marker::Cross,
                vec![(1.0, 1.0), (5.0, 2.0), (9.0, 3.0)],
            )],
            x_range: Some((2.0, 8.0)),
            ..Chart::default()
        };
        let svg = Figure::single("f", chart).svg();
        let area = plot_area(0);
        let markers = elements(&svg, "marker");
        assert_eq!(markers.len(), 1, "{svg}");
        let (x, _) = marker_position(markers[0]);
        assert!(x >= area.x0 && x <= area.x1);
        assert!(
            svg.contains("Outside the axes, not drawn: table: 2"),
            "{svg}"
        );
    }

    /// A pixel of `png` near (x, y) in px of the SVG (within one pixel of the PNG) of colour
    /// `hex`, to 24 levels a channel (anti-aliasing).
    pub(crate) fn has_colour_near(png: &tiny_skia::Pixmap, (x, y): (f64, f64), hex: &str) -> bool {
        let want: Vec<i32> = (0..3)
            .map(|k| i32::from_str_radix(&hex[1 + 2 * k..3 + 2 * k], 16).unwrap())
            .collect();
        let (px, py) = ((x * PNG_SCALE) as i64, (y * PNG_SCALE) as i64);
        (-1..=1).any(|dx| {
            (-1..=1).any(|dy| {
                let (Ok(x), Ok(y)) = (u32::try_from(px + dx), u32::try_from(py + dy)) else {
                    return false;
                };
                let Some(p) = png.pixel(x, y) else {
                    return false;
                };
                let c = p.demultiply();
                [c.red(), c.green(), c.blue()]
                    .iter()
                    .zip(&want)
                    .all(|(&got, &w)| (i32::from(got) - w).abs() <= 24)
            })
        })
    }

    /// Dark pixels (a text's strokes) in the box of px of the SVG from (x0, y0) to (x1, y1).
    pub(crate) fn dark_pixels(
        png: &tiny_skia::Pixmap,
        (x0, y0): (f64, f64),
        (x1, y1): (f64, f64),
    ) -> usize {
        let s = PNG_SCALE;
        let mut n = 0;
        for y in (y0 * s) as u32..(y1 * s) as u32 {
            for x in (x0 * s) as u32..(x1 * s) as u32 {
                if let Some(p) = png.pixel(x, y) {
                    let c = p.demultiply();
                    if u32::from(c.red()) + u32::from(c.green()) + u32::from(c.blue()) < 300 {
                        n += 1;
                    }
                }
            }
        }
        n
    }

    /// The PNG is the SVG's picture: its size, the series' colours where the SVG puts their
    /// points, text where the SVG writes its labels, white where it draws nothing.
    #[test]
    fn the_png_draws_what_the_svg_draws_where_it_draws_it() {
        let chart = Chart {
            title: "Impact versus speed".into(),
            x_label: "speed (km/h)".into(),
            y_label: "impact (%)".into(),
            series: vec![
                Series::band("on the deck", color(2), 62.0, 70.0),
                Series::line(
                    "two-way: mean",
                    color(0),
                    vec![(60.0, 10.0), (70.0, 20.0), (80.0, 15.0)],
                )
                .with_markers(2.0, Marker::Dot),
                Series::markers(
                    "published",
                    color(3),
                    Marker::Cross,
                    vec![(65.0, 5.0), (75.0, 25.0)],
                ),
                Series::reference("AASHTO", "#000000", 21.05),
            ],
            units: ("km/h".into(), "%".into()),
            ..Chart::default()
        };
        let figure = Figure::single("t", chart);
        let (svg, png) = (figure.svg(), figure.png().unwrap());
        let png = tiny_skia::Pixmap::decode_png(&png).unwrap();
        assert_eq!((png.width(), png.height()), (1800, 800));
        let markers = elements(&svg, "marker");
        assert_eq!(markers.len(), 5, "{svg}");
        for marker in markers {
            let c = if marker.contains(color(0)) {
                color(0)
            } else {
                color(3)
            };
            let at = marker_position(marker);
            assert!(
                has_colour_near(&png, at, c),
                "{c} missing at {at:?}: {marker}"
            );
        }
        // The line between its points (the middle of its first segment).
        let line = elements(&svg, "line")[0];
        let d = &line[line.find(" d=\"M").unwrap() + 5..];
        let numbers: Vec<f64> = d[..d.find('"').unwrap()]
            .split(['L', ' '])
            .filter_map(|v| v.parse().ok())
            .collect();
        let middle = (
            (numbers[0] + numbers[2]) / 2.0,
            (numbers[1] + numbers[3]) / 2.0,
        );
        assert!(
            has_colour_near(&png, middle, color(0)),
            "line at {middle:?}"
        );
        // The reference line's dashes, the value beside it, the title and the legend's texts.
        let area = plot_area(0);
        let reference = elements(&svg, "reference-value")[0];
        let (rx, ry) = (
            attribute(reference, "x").unwrap(),
            attribute(reference, "y").unwrap(),
        );
        assert!(has_colour_near(&png, (area.x0 + 2.0, ry - 4.0), "#000000"));
        assert!(dark_pixels(&png, (rx, ry - 9.0), (rx + 30.0, ry + 1.0)) > 10);
        assert!(
            dark_pixels(
                &png,
                (area.x0, area.y0 - 24.0),
                (area.x0 + 150.0, area.y0 - 10.0)
            ) > 50,
            "title"
        );
        assert!(
            dark_pixels(
                &png,
                (area.x0 + 200.0, area.y1 + 26.0),
                (area.x1 - 200.0, area.y1 + 40.0)
            ) > 30,
            "x label"
        );
        let legend = elements(&svg, "legend")[0];
        let (lx, ly) = (
            attribute(legend, "x").unwrap(),
            attribute(legend, "y").unwrap(),
        );
        assert!(
            dark_pixels(&png, (lx + 36.0, ly + 6.0), (lx + 200.0, ly + 20.0)) > 30,
            "legend"
        );
        // The band, translucent; nothing drawn in the page's corner.
        let band = elements(&svg, "band")[0];
        let (bx, bw) = (
            attribute(band, "x").unwrap(),
            attribute(band, "width").unwrap(),
        );
        let greenish = (0..(bw * PNG_SCALE) as u32).any(|dx| {
            let p = png.pixel(
                (bx * PNG_SCALE) as u32 + dx,
                ((area.y0 + 5.0) * PNG_SCALE) as u32,
            );
            p.is_some_and(|p| {
                let c = p.demultiply();
                c.green() > c.red() + 8 && c.red() > 200
            })
        });
        assert!(greenish, "the band's translucent green");
        let corner = png.pixel(2, 2).unwrap().demultiply();
        assert_eq!(
            (corner.red(), corner.green(), corner.blue()),
            (255, 255, 255)
        );
    }
}
