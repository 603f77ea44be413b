//! Text for the plots, laid out with ab_glyph directly.
//!
//! plotters 0.3.7 draws each glyph of an ab_glyph font at the pen position
//! without the glyph's left side bearing, so letters bunch up and gaps open
//! after wide ones ("tim e t (s)"). [`Typeset`] wraps a backend and replaces
//! its text drawing and measuring: each glyph is placed at its pen position
//! (kerning included) and drawn inside its own pixel bounds. Everything
//! else goes to the wrapped backend unchanged.

use ab_glyph::{point, Font, FontRef, Glyph, PxScale, ScaleFont};
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};

/// A backend whose text is laid out by [`layout`].
pub struct Typeset<B> {
    inner: B,
    font: FontRef<'static>,
}

impl<B> Typeset<B> {
    /// Wraps `inner`; all text is drawn in `font`.
    pub fn new(inner: B, font: FontRef<'static>) -> Self {
        Typeset { inner, font }
    }
}

/// Glyphs positioned on a baseline `ascent` below the top of the text box,
/// and the box's size in pixels.
struct Layout {
    glyphs: Vec<Glyph>,
    width: f32,
    height: f32,
}

/// Lays out one line of `text` at `size` pixels (ascent minus descent, as
/// plotters sizes its fonts).
fn layout(font: &FontRef<'static>, size: f64, text: &str) -> Layout {
    let scale = PxScale::from(size as f32);
    let scaled = font.as_scaled(scale);
    let ascent = scaled.ascent();
    let mut caret = 0.0f32;
    let mut previous = None;
    let mut glyphs = Vec::with_capacity(text.len());
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(previous) = previous {
            caret += scaled.kern(previous, id);
        }
        glyphs.push(id.with_scale_and_position(scale, point(caret, ascent)));
        caret += scaled.h_advance(id);
        previous = Some(id);
    }
    Layout {
        glyphs,
        width: caret,
        height: ascent - scaled.descent(),
    }
}

impl<B: DrawingBackend> DrawingBackend for Typeset<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(vert, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let layout = layout(&self.font, style.size(), text);
        Ok((layout.width.ceil() as u32, layout.height.ceil() as u32))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let layout = layout(&self.font, style.size(), text);
        let (width, height) = (layout.width.ceil() as i32, layout.height.ceil() as i32);
        let anchor = style.anchor();
        let dx = match anchor.h_pos {
            HPos::Left => 0,
            HPos::Right => -width,
            HPos::Center => -width / 2,
        };
        let dy = match anchor.v_pos {
            VPos::Top => 0,
            VPos::Center => -height / 2,
            VPos::Bottom => -height,
        };
        let transform = style.transform();
        let mut pixels = Vec::new();
        for glyph in layout.glyphs {
            if let Some(outline) = self.font.outline_glyph(glyph) {
                let bounds = outline.px_bounds();
                let (left, top) = (bounds.min.x as i32, bounds.min.y as i32);
                outline.draw(|x, y, coverage| {
                    if coverage > 0.0 {
                        pixels.push((left + x as i32 + dx, top + y as i32 + dy, coverage));
                    }
                });
            }
        }
        for (x, y, coverage) in pixels {
            let (x, y) = transform.transform(x, y);
            let pixel = BackendColor {
                alpha: color.alpha * f64::from(coverage.min(1.0)),
                rgb: color.rgb,
            };
            self.inner.draw_pixel((pos.0 + x, pos.1 + y), pixel)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ink of each glyph of `text`: (left, right) in px.
    fn ink(text: &str) -> Vec<(char, f32, f32)> {
        let font = FontRef::try_from_slice(crate::plot::FONT).unwrap();
        let layout = layout(&font, 15.0, text);
        text.chars()
            .zip(layout.glyphs)
            .filter_map(|(c, glyph)| {
                font.outline_glyph(glyph)
                    .map(|o| (c, o.px_bounds().min.x, o.px_bounds().max.x))
            })
            .collect()
    }

    #[test]
    fn letters_of_a_word_sit_closer_than_words() {
        // The axis label that plotters drew as "tim e t (s)".
        let glyphs = ink("time t (s)");
        let gap = |i: usize| glyphs[i + 1].1 - glyphs[i].2;
        let within_word = (0..3).map(gap).fold(f32::MIN, f32::max);
        let across_space = gap(3);
        assert!(
            within_word < 0.5 * across_space,
            "letters {within_word} px apart, words {across_space} px: {glyphs:?}"
        );
        // No two glyphs overlap by more than antialiasing.
        assert!((0..glyphs.len() - 1).all(|i| gap(i) > -1.0), "{glyphs:?}");
    }
}
