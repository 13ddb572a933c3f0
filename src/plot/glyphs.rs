//! The PNG text path with each glyph at its proper place. plotters 0.3.7's ab_glyph
//! renderer (`style/font/ab_glyph.rs`, `draw`) offsets each glyph's bitmap by the glyph's
//! top (`px_bounds().min.y`) but not by its left side bearing (`px_bounds().min.x`): every
//! glyph is drawn flush left in its advance box. In DejaVu Sans a "1" is narrow and centred
//! in the digits' common advance, so it lands a few pixels left of its place and leaves a
//! gap after it: "AIC 10.9" reads "AIC 1 0.9" in the PNG (the SVG back end writes the text
//! as text and is right). [`GlyphFix`] wraps a bitmap back end and draws text itself the
//! way plotters does — same layout box, anchors and rotations — with the bearing added.

use plotters::prelude::*;
use plotters_backend::{
    text_anchor::{HPos, VPos},
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};

use ab_glyph::{Font, FontRef, ScaleFont};

/// The one font of every chart (the `sans-serif` family that `font` registers).
fn font() -> FontRef<'static> {
    FontRef::try_from_slice(dejavu::sans::regular()).expect("embedded DejaVu Sans parses")
}

/// Every inked pixel of `text` at `size` px: (x, y, coverage) with the pen starting at x = 0
/// and y = 0 at the top of the line, as plotters' renderer places them plus each glyph's
/// left side bearing.
pub(crate) fn glyph_pixels(size: f64, text: &str, mut ink: impl FnMut(i32, i32, f32)) {
    let f = font();
    let font = f.as_scaled(size as f32);
    let mut pen = 0f32;
    let mut prev = None;
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(p) = prev {
            pen += font.kern(p, id);
        }
        prev = Some(id);
        if let Some(q) = font.outline_glyph(font.scaled_glyph(c)) {
            let rect = q.px_bounds();
            let y_shift = ((size as f32) / 2.0 + rect.min.y) as i32;
            // The fix: the bitmap starts at the glyph's left edge, pen + bearing.
            let x_shift = (pen + rect.min.x) as i32;
            q.draw(|x, y, a| ink(x as i32 + x_shift, y as i32 + y_shift, a));
        }
        pen += font.h_advance(id);
    }
}

/// A drawing back end whose text is drawn by [`glyph_pixels`]; everything else goes to `B`.
pub struct GlyphFix<B>(pub B);

impl<B: DrawingBackend> DrawingBackend for GlyphFix<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.0.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.present()
    }
    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_pixel(point, color)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.fill_polygon(vert, style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.blit_bitmap(pos, size, src)
    }

    /// plotters' default `draw_text` with [`glyph_pixels`] as the renderer.
    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let ((min_x, min_y), (max_x, max_y)) = style
            .layout_box(text)
            .map_err(|e| DrawingErrorKind::FontError(Box::new(e)))?;
        let (width, height) = (max_x - min_x, max_y - min_y);
        let dx = match style.anchor().h_pos {
            HPos::Left => 0,
            HPos::Right => -width,
            HPos::Center => -width / 2,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0,
            VPos::Center => -height / 2,
            VPos::Bottom => -height,
        };
        let trans = style.transform();
        let (w, h) = self.get_size();
        let mut result = Ok(());
        glyph_pixels(style.size(), text, |x, y, a| {
            let (x, y) = trans.transform(x + dx - min_x, y + dy - min_y);
            let (x, y) = (pos.0 + x, pos.1 + y);
            if result.is_ok() && x >= 0 && x < w as i32 && y >= 0 && y < h as i32 {
                let c = BackendColor {
                    alpha: color.alpha * a as f64,
                    rgb: color.rgb,
                };
                result = self.0.draw_pixel((x, y), c);
            }
        });
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Size of the test text: large enough that the bearings (≈ 0.1 em) are several pixels.
    const SIZE: f64 = 48.0;

    /// Runs of columns holding any ink, (first, last), in a white RGB buffer of width `w`.
    fn ink_runs(buf: &[u8], w: usize) -> Vec<(usize, usize)> {
        let inked: Vec<bool> = (0..w)
            .map(|x| buf.chunks(3).skip(x).step_by(w).any(|p| p[0] < 255))
            .collect();
        let mut runs: Vec<(usize, usize)> = Vec::new();
        for (x, &on) in inked.iter().enumerate() {
            match runs.last_mut() {
                Some(r) if on && r.1 + 1 == x => r.1 = x,
                _ if on => runs.push((x, x)),
                _ => {}
            }
        }
        runs
    }

    /// Render `text` on a white 400 × 70 bitmap, fixed or through plotters alone.
    fn render(text: &str, fixed: bool) -> Vec<u8> {
        crate::plot::font::ensure_registered().unwrap();
        let (w, h) = (400u32, 70u32);
        let mut buf = vec![255u8; (w * h * 3) as usize];
        {
            let bm = BitMapBackend::with_buffer(&mut buf, (w, h));
            let style = ("sans-serif", SIZE).into_font().color(&BLACK);
            let text = Text::new(text, (4, 4), style);
            if fixed {
                GlyphFix(bm).into_drawing_area().draw(&text).unwrap();
            } else {
                bm.into_drawing_area().draw(&text).unwrap();
            }
        }
        buf
    }

    /// The empty columns between consecutive glyphs of `text` as the font places them
    /// (pen advance + each glyph's pixel bounds).
    fn font_gaps(text: &str) -> Vec<f32> {
        let f = font();
        let s = f.as_scaled(SIZE as f32);
        let mut pen = 0.0;
        let mut spans = Vec::new();
        for c in text.chars() {
            let b = f.outline_glyph(s.scaled_glyph(c)).unwrap().px_bounds();
            spans.push((pen + b.min.x, pen + b.max.x));
            pen += s.h_advance(s.glyph_id(c));
        }
        spans.windows(2).map(|w| w[1].0 - w[0].1).collect()
    }

    fn measured_gaps(text: &str, fixed: bool) -> Vec<f32> {
        let runs = ink_runs(&render(text, fixed), 400);
        runs.windows(2)
            .map(|w| (w[1].0 - w[0].1 - 1) as f32)
            .collect()
    }

    #[test]
    fn digits_of_10_9_sit_where_the_font_places_them() {
        // "10.9": four glyphs, each one run of ink columns. DejaVu's "1" has a wider left
        // bearing than "0" and ".", so a renderer that drops bearings opens the 1–0 gap and
        // closes the 0–. one: "1 0.9".
        let expected = font_gaps("10.9");
        let fixed = measured_gaps("10.9", true);
        assert_eq!(fixed.len(), 3, "{fixed:?}");
        for (m, e) in fixed.iter().zip(&expected) {
            assert!(
                (m - e).abs() <= 1.0,
                "gaps {fixed:?}, the font says {expected:?}"
            );
        }
        let plain = measured_gaps("10.9", false);
        let skew = (plain[0] - expected[0]) - (plain[1] - expected[1]);
        assert!(
            skew >= 2.5,
            "plotters alone {plain:?}, the font {expected:?}"
        );
    }
}
