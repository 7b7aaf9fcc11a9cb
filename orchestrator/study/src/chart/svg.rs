//! The chart as SVG text: every mark an element with its class and its hover `<title>`.

use std::fmt::Write;

use super::{Anchor, Area, Canvas, Grid, Marker, Text};

fn esc(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The SVG being written.
pub(super) struct SvgCanvas {
    svg: String,
}

impl SvgCanvas {
    /// An SVG of `width` × `height` px on white.
    pub(super) fn new(width: f64, height: f64) -> Self {
        Self {
            svg: format!(
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\">\n\
                 <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
            ),
        }
    }

    /// The whole text.
    pub(super) fn finish(mut self) -> String {
        self.svg.push_str("</svg>\n");
        self.svg
    }
}

/// ` x=".." y=".." width=".." height=".."` of `area`.
fn rect_attributes(area: Area) -> String {
    format!(
        " x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\"",
        area.x0,
        area.y0,
        area.x1 - area.x0,
        area.y1 - area.y0
    )
}

impl Canvas for SvgCanvas {
    fn clip(&mut self, clip: &str, area: Area) {
        let _ = writeln!(
            self.svg,
            "<clipPath id=\"{clip}\"><rect{}/></clipPath>",
            rect_attributes(area)
        );
    }

    fn text(&mut self, t: &Text<'_>) {
        let class = t
            .class
            .map(|c| format!(" class=\"{c}\""))
            .unwrap_or_default();
        let position = if t.rotated {
            format!(
                " transform=\"translate({:.1} {:.1}) rotate(-90)\"",
                t.x, t.y
            )
        } else {
            format!(" x=\"{:.1}\" y=\"{:.1}\"", t.x, t.y)
        };
        let weight = if t.bold { " font-weight=\"bold\"" } else { "" };
        let anchor = match t.anchor {
            Anchor::Start => "",
            Anchor::Middle => " text-anchor=\"middle\"",
            Anchor::End => " text-anchor=\"end\"",
        };
        let fill = t.fill.map(|c| format!(" fill=\"{c}\"")).unwrap_or_default();
        let _ = writeln!(
            self.svg,
            "<text{class}{position} font-size=\"{}\"{weight}{anchor}{fill}>{}</text>",
            t.size,
            esc(t.text)
        );
    }

    fn grid(&mut self, lines: &[Grid]) {
        let mut d = String::new();
        for line in lines {
            let _ = match *line {
                Grid::Vertical(x, y0, y1) => write!(d, "M{x:.1} {y0:.1}V{y1:.1}"),
                Grid::Horizontal(y, x0, x1) => write!(d, "M{x0:.1} {y:.1}H{x1:.1}"),
            };
        }
        let _ = writeln!(
            self.svg,
            "<path class=\"grid\" d=\"{d}\" stroke=\"#e3e3e3\" stroke-width=\"0.8\" fill=\"none\"/>"
        );
    }

    fn frame(&mut self, id: &str, area: Area) {
        let _ = writeln!(
            self.svg,
            "<rect id=\"{id}\" class=\"plot-area\"{} fill=\"none\" stroke=\"#444\"/>",
            rect_attributes(area)
        );
    }

    fn legend_box(&mut self, id: &str, area: Area) {
        let _ = writeln!(
            self.svg,
            "<rect id=\"{id}\" class=\"legend\"{} fill=\"white\" stroke=\"#999\"/>",
            rect_attributes(area)
        );
    }

    fn shade(&mut self, area: Area, color: &str, opacity: f64, title: Option<&str>) {
        let rect = rect_attributes(area);
        let _ = match title {
            Some(title) => writeln!(
                self.svg,
                "<rect class=\"band\"{rect} fill=\"{color}\" fill-opacity=\"{opacity}\"><title>{}</title></rect>",
                esc(title)
            ),
            None => write!(
                self.svg,
                "<rect{rect} fill=\"{color}\" fill-opacity=\"{opacity}\"/>"
            ),
        };
    }

    fn rule(&mut self, x0: f64, x1: f64, y: f64, color: &str, width: f64, dashed: bool) {
        let dash = if dashed {
            " stroke-dasharray=\"8 4\""
        } else {
            ""
        };
        let _ = write!(
            self.svg,
            "<path d=\"M{x0:.1} {y:.1}H{x1:.1}\" stroke=\"{color}\" stroke-width=\"{width}\"{dash}/>"
        );
    }

    fn line(&mut self, clip: &str, points: &[(f64, f64)], color: &str, width: f64, title: &str) {
        let mut d = String::new();
        for (i, &(x, y)) in points.iter().enumerate() {
            let _ = write!(d, "{}{x:.2} {y:.2}", if i == 0 { "M" } else { "L" });
        }
        let _ = writeln!(
            self.svg,
            "<path class=\"line\" clip-path=\"url(#{clip})\" d=\"{d}\" stroke=\"{color}\" stroke-width=\"{width}\" fill=\"none\"><title>{}</title></path>",
            esc(title)
        );
    }

    fn marker(&mut self, marker: Marker, c: &str, x: f64, y: f64, title: Option<&str>) {
        let (class, title) = match title {
            Some(title) => ("marker", format!("<title>{}</title>", esc(title))),
            None => ("sample", String::new()),
        };
        let r = super::MARKER_RADIUS;
        let svg = &mut self.svg;
        let _ = match marker {
            Marker::Dot => write!(
                svg,
                "<circle class=\"{class}\" cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3\" fill=\"{c}\">{title}</circle>"
            ),
            Marker::Ring => write!(
                svg,
                "<circle class=\"{class}\" cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{r}\" fill=\"white\" stroke=\"{c}\" stroke-width=\"1.8\">{title}</circle>"
            ),
            Marker::Cross => write!(
                svg,
                "<path class=\"{class}\" data-x=\"{x:.1}\" data-y=\"{y:.1}\" d=\"M{:.1} {:.1}l8 8m0 -8l-8 8\" stroke=\"{c}\" stroke-width=\"2.2\">{title}</path>",
                x - r,
                y - r
            ),
            Marker::Square => write!(
                svg,
                "<rect class=\"{class}\" data-x=\"{x:.1}\" data-y=\"{y:.1}\" x=\"{:.1}\" y=\"{:.1}\" width=\"7\" height=\"7\" fill=\"white\" stroke=\"{c}\" stroke-width=\"1.8\">{title}</rect>",
                x - 3.5,
                y - 3.5
            ),
        };
        svg.push('\n');
    }

    fn group(&mut self, class: &str, title: &str) {
        let _ = write!(
            self.svg,
            "<g class=\"{class}\"><title>{}</title>",
            esc(title)
        );
    }

    fn end_group(&mut self) {
        self.svg.push_str("</g>\n");
    }
}
