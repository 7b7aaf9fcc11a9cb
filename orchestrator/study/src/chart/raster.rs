//! The chart as pixels: the marks of [`Canvas`] drawn with `tiny-skia` (the rasterizer
//! resvg draws with, anti-aliased), the texts with the stroke font of [`super::font`], and
//! encoded as PNG.

use std::collections::HashMap;

use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Mask, Paint, Path, PathBuilder, Pixmap, Rect, Stroke,
    StrokeDash, Transform,
};

use super::{Anchor, Area, Canvas, Grid, MARKER_RADIUS, Marker, Text, font};

/// The picture being drawn.
pub(super) struct RasterCanvas {
    pixmap: Pixmap,
    /// px of the SVG to pixels.
    base: Transform,
    clips: HashMap<String, Mask>,
    /// The first mark that could not be drawn (a colour the PNG does not know).
    error: Option<String>,
}

/// `#rrggbb`, `#rgb`, `white` or `black` as (r, g, b).
fn rgb(color: &str) -> Option<(u8, u8, u8)> {
    let hex = |s: &str| u8::from_str_radix(s, 16).ok();
    match color {
        "white" => Some((255, 255, 255)),
        "black" => Some((0, 0, 0)),
        c if c.len() == 7 && c.starts_with('#') => {
            Some((hex(&c[1..3])?, hex(&c[3..5])?, hex(&c[5..7])?))
        }
        c if c.len() == 4 && c.starts_with('#') => {
            let one = |k: usize| hex(&c[k..=k]).map(|v| v * 17);
            Some((one(1)?, one(2)?, one(3)?))
        }
        _ => None,
    }
}

fn f(v: f64) -> f32 {
    v as f32
}

fn rect_path(area: Area) -> Option<Path> {
    Rect::from_ltrb(f(area.x0), f(area.y0), f(area.x1), f(area.y1)).map(PathBuilder::from_rect)
}

fn polyline(points: &[(f64, f64)]) -> Option<Path> {
    let mut pb = PathBuilder::new();
    let (&(x, y), rest) = points.split_first()?;
    pb.move_to(f(x), f(y));
    for &(x, y) in rest {
        pb.line_to(f(x), f(y));
    }
    pb.finish()
}

impl RasterCanvas {
    /// A white picture of `width` × `height` px of the SVG at `scale` pixels per px.
    pub(super) fn new(width: f64, height: f64, scale: f64) -> Result<Self, String> {
        let (w, h) = ((width * scale).round(), (height * scale).round());
        let mut pixmap = Pixmap::new(w as u32, h as u32)
            .ok_or_else(|| format!("a picture of {w} × {h} pixels cannot be made"))?;
        pixmap.fill(Color::WHITE);
        Ok(Self {
            pixmap,
            base: Transform::from_scale(f(scale), f(scale)),
            clips: HashMap::new(),
            error: None,
        })
    }

    /// The PNG file's bytes, or the first mark that could not be drawn.
    pub(super) fn finish(self) -> Result<Vec<u8>, String> {
        if let Some(error) = self.error {
            return Err(error);
        }
        self.pixmap.encode_png().map_err(|e| e.to_string())
    }

    fn paint(&mut self, color: &str, opacity: f64) -> Option<Paint<'static>> {
        let Some((r, g, b)) = rgb(color) else {
            self.error.get_or_insert_with(|| {
                format!("colour {color:?} is not #rrggbb, #rgb, white or black")
            });
            return None;
        };
        let mut paint = Paint::default();
        paint.set_color_rgba8(r, g, b, (255.0 * opacity.clamp(0.0, 1.0)).round() as u8);
        paint.anti_alias = true;
        Some(paint)
    }

    fn stroke(
        &mut self,
        path: &Path,
        color: &str,
        stroke: &Stroke,
        transform: Transform,
        clip: Option<&str>,
    ) {
        let Some(paint) = self.paint(color, 1.0) else {
            return;
        };
        let mask = clip.and_then(|c| self.clips.get(c));
        self.pixmap
            .stroke_path(path, &paint, stroke, transform, mask);
    }

    fn fill(&mut self, path: &Path, color: &str, opacity: f64) {
        let Some(paint) = self.paint(color, opacity) else {
            return;
        };
        self.pixmap
            .fill_path(path, &paint, FillRule::Winding, self.base, None);
    }

    fn stroke_px(&mut self, path: &Path, color: &str, width: f64) {
        let stroke = Stroke {
            width: f(width),
            ..Stroke::default()
        };
        self.stroke(path, color, &stroke, self.base, None);
    }
}

impl Canvas for RasterCanvas {
    fn clip(&mut self, clip: &str, area: Area) {
        let (Some(mut mask), Some(path)) = (
            Mask::new(self.pixmap.width(), self.pixmap.height()),
            rect_path(area),
        ) else {
            return;
        };
        mask.fill_path(&path, FillRule::Winding, true, self.base);
        self.clips.insert(clip.to_owned(), mask);
    }

    fn text(&mut self, t: &Text<'_>) {
        let shift = match t.anchor {
            Anchor::Start => 0.0,
            Anchor::Middle => font::width(t.text, t.size) / 2.0,
            Anchor::End => font::width(t.text, t.size),
        };
        let mut transform = self.base.pre_translate(f(t.x), f(t.y));
        if t.rotated {
            transform = transform.pre_rotate(-90.0);
        }
        let mut pb = PathBuilder::new();
        for stroke in font::strokes(t.text, t.size) {
            let Some((&(x, y), rest)) = stroke.split_first() else {
                continue;
            };
            pb.move_to(f(x - shift), f(y));
            if rest.is_empty() {
                // A dot: a pen touch.
                pb.line_to(f(x - shift + 0.01), f(y));
            }
            for &(x, y) in rest {
                pb.line_to(f(x - shift), f(y));
            }
        }
        let Some(path) = pb.finish() else {
            return;
        };
        let stroke = Stroke {
            width: f(t.size * if t.bold { 0.13 } else { 0.08 }),
            line_cap: LineCap::Round,
            line_join: LineJoin::Round,
            ..Stroke::default()
        };
        self.stroke(&path, t.fill.unwrap_or("black"), &stroke, transform, None);
    }

    fn grid(&mut self, lines: &[Grid]) {
        let mut pb = PathBuilder::new();
        for line in lines {
            let ((x0, y0), (x1, y1)) = match *line {
                Grid::Vertical(x, y0, y1) => ((x, y0), (x, y1)),
                Grid::Horizontal(y, x0, x1) => ((x0, y), (x1, y)),
            };
            pb.move_to(f(x0), f(y0));
            pb.line_to(f(x1), f(y1));
        }
        if let Some(path) = pb.finish() {
            self.stroke_px(&path, "#e3e3e3", 0.8);
        }
    }

    fn frame(&mut self, _id: &str, area: Area) {
        if let Some(path) = rect_path(area) {
            self.stroke_px(&path, "#444444", 1.0);
        }
    }

    fn legend_box(&mut self, _id: &str, area: Area) {
        if let Some(path) = rect_path(area) {
            self.fill(&path, "white", 1.0);
            self.stroke_px(&path, "#999999", 1.0);
        }
    }

    fn shade(&mut self, area: Area, color: &str, opacity: f64, _title: Option<&str>) {
        if let Some(path) = rect_path(area) {
            self.fill(&path, color, opacity);
        }
    }

    fn rule(&mut self, x0: f64, x1: f64, y: f64, color: &str, width: f64, dashed: bool) {
        let Some(path) = polyline(&[(x0, y), (x1, y)]) else {
            return;
        };
        let stroke = Stroke {
            width: f(width),
            dash: if dashed {
                StrokeDash::new(vec![8.0, 4.0], 0.0)
            } else {
                None
            },
            ..Stroke::default()
        };
        self.stroke(&path, color, &stroke, self.base, None);
    }

    fn line(&mut self, clip: &str, points: &[(f64, f64)], color: &str, width: f64, _title: &str) {
        let Some(path) = polyline(points) else {
            return;
        };
        let stroke = Stroke {
            width: f(width),
            ..Stroke::default()
        };
        self.stroke(&path, color, &stroke, self.base, Some(clip));
    }

    fn marker(&mut self, marker: Marker, color: &str, x: f64, y: f64, _title: Option<&str>) {
        let r = MARKER_RADIUS;
        match marker {
            Marker::Dot => {
                if let Some(path) = PathBuilder::from_circle(f(x), f(y), 3.0) {
                    self.fill(&path, color, 1.0);
                }
            }
            Marker::Ring => {
                if let Some(path) = PathBuilder::from_circle(f(x), f(y), f(r)) {
                    self.fill(&path, "white", 1.0);
                    self.stroke_px(&path, color, 1.8);
                }
            }
            Marker::Cross => {
                let mut pb = PathBuilder::new();
                pb.move_to(f(x - r), f(y - r));
                pb.line_to(f(x + r), f(y + r));
                pb.move_to(f(x + r), f(y - r));
                pb.line_to(f(x - r), f(y + r));
                if let Some(path) = pb.finish() {
                    self.stroke_px(&path, color, 2.2);
                }
            }
            Marker::Square => {
                let square = Area {
                    x0: x - 3.5,
                    y0: y - 3.5,
                    x1: x + 3.5,
                    y1: y + 3.5,
                };
                if let Some(path) = rect_path(square) {
                    self.fill(&path, "white", 1.0);
                    self.stroke_px(&path, color, 1.8);
                }
            }
        }
    }

    fn group(&mut self, _class: &str, _title: &str) {}

    fn end_group(&mut self) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_are_read_or_refused_by_name() {
        assert_eq!(rgb("#1f77b4"), Some((0x1f, 0x77, 0xb4)));
        assert_eq!(rgb("#555"), Some((0x55, 0x55, 0x55)));
        assert_eq!(rgb("white"), Some((255, 255, 255)));
        assert_eq!(rgb("teal"), None);
        let mut canvas = RasterCanvas::new(10.0, 10.0, 1.0).unwrap();
        canvas.rule(1.0, 9.0, 5.0, "teal", 1.0, false);
        let error = canvas.finish().unwrap_err();
        assert!(error.contains("\"teal\""), "{error}");
    }
}
