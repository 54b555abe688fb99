//! An SVG drawing of a 2-D curve, laid out in pixels.

use std::io::Write;

use super::number::number;
use crate::curve::Point;
use crate::error::Error;

/// Pixel sizes of the SVG drawing: its width, margins around the data (room
/// for the tick labels), and the sizes of strokes, keys and labels. The
/// drawing's user units are pixels, so no size depends on `vector-effect`
/// (which librsvg ignores) or on the data's scale.
mod svg_px {
    pub const WIDTH: f64 = 800.0;
    pub const MIN_HEIGHT: f64 = 240.0;
    pub const MAX_HEIGHT: f64 = 2000.0;
    pub const LEFT: f64 = 64.0;
    pub const RIGHT: f64 = 20.0;
    pub const TOP: f64 = 20.0;
    pub const BOTTOM: f64 = 36.0;
    pub const CURVE: f64 = 2.0;
    pub const THIN: f64 = 1.0;
    pub const KEY_RADIUS: f64 = 4.5;
    pub const FONT: f64 = 12.0;
    pub const TICKS: f64 = 6.0;
}

/// A pixel coordinate as SVG writes it: to 1/100 px, never `-0`.
fn svg_number(out: &mut Vec<u8>, x: f64) {
    number(out, (x * 100.0).round() / 100.0 + 0.0);
}

/// The round step (1, 2 or 5 times a power of ten) that cuts `span` into
/// about `n` parts.
fn tick_step(span: f64, n: f64) -> f64 {
    let raw = span / n;
    let power = 10f64.powf(raw.log10().floor());
    let m = raw / power;
    power
        * if m < 1.5 {
            1.0
        } else if m < 3.5 {
            2.0
        } else if m < 7.5 {
            5.0
        } else {
            10.0
        }
}

/// Tick positions `k * step` within `[lo, hi]`, with their labels (as many
/// decimals as the step has, no `-0`).
fn ticks(lo: f64, hi: f64) -> Vec<(f64, String)> {
    let step = tick_step(hi - lo, svg_px::TICKS);
    if !(step.is_finite() && step > 0.0) {
        return Vec::new();
    }
    let decimals = (-step.log10().floor()).clamp(0.0, 15.0) as usize;
    let (first, last) = ((lo / step).ceil(), (hi / step).floor());
    if !(last - first).is_finite() || last - first > 50.0 {
        return Vec::new();
    }
    (0..=(last - first) as usize)
        .map(|i| {
            let v = (first + i as f64) * step;
            (v, format!("{:.*}", decimals, v + 0.0))
        })
        .collect()
}

/// An SVG drawing of a 2-D curve: light axes with tick labels, the keys as
/// circles joined by a dashed control polygon, and the sampled curve as one
/// path; x right, y up, one scale for both. Everything is placed in pixels
/// (the viewBox is the image's own size), so strokes, markers and labels
/// have their sizes in every renderer, librsvg as well as browsers. A curve
/// whose extent overflows f64 cannot be drawn (422).
pub fn svg(values: &[f64], keys: &[Point]) -> Result<Vec<u8>, Error> {
    use svg_px::*;
    let points: Vec<(f64, f64)> = values.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    let key_points: Vec<(f64, f64)> = keys.iter().map(|k| (k[0], k[1])).collect();
    let view = View::fit(&points, &key_points)?;
    let height = view.height;
    let mut out = Vec::with_capacity(24 * (points.len() + key_points.len()) + 4096);
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height}\" viewBox=\"0 0 {WIDTH} {height}\"><rect fill=\"#ffffff\" width=\"{WIDTH}\" height=\"{height}\"/>"
    );
    axes(&mut out, &view);
    let _ = write!(
        out,
        "<polyline class=\"control\" fill=\"none\" stroke=\"#999999\" stroke-width=\"{THIN}\" stroke-dasharray=\"4 3\" points=\""
    );
    for (i, &(x, y)) in key_points.iter().enumerate() {
        if i > 0 {
            out.push(b' ');
        }
        svg_number(&mut out, view.px(x));
        out.push(b',');
        svg_number(&mut out, view.py(y));
    }
    let _ = write!(
        out,
        "\"/><path class=\"curve\" fill=\"none\" stroke=\"#0b63ce\" stroke-linejoin=\"round\" stroke-linecap=\"round\" stroke-width=\"{CURVE}\" d=\""
    );
    for (i, &(x, y)) in points.iter().enumerate() {
        out.extend_from_slice(if i == 0 { b"M" } else { b" L" });
        svg_number(&mut out, view.px(x));
        out.push(b' ');
        svg_number(&mut out, view.py(y));
    }
    out.extend_from_slice(b"\"/>");
    for &(x, y) in &key_points {
        out.extend_from_slice(b"<circle class=\"key\" fill=\"#d9480f\"");
        attr(&mut out, "cx", view.px(x));
        attr(&mut out, "cy", view.py(y));
        let _ = write!(out, " r=\"{KEY_RADIUS}\"/>");
    }
    out.extend_from_slice(b"</svg>\n");
    Ok(out)
}

/// Where the data goes on the page: `k` pixels a unit along x and y alike,
/// the data's centre `(cx, cy)` at the plot area's centre `(mid_x, mid_y)`.
struct View {
    k: f64,
    cx: f64,
    cy: f64,
    mid_x: f64,
    mid_y: f64,
    height: f64,
}

impl View {
    /// The view of the points and keys; one whose extent overflows f64 is
    /// refused.
    fn fit(points: &[(f64, f64)], keys: &[(f64, f64)]) -> Result<Self, Error> {
        use svg_px::*;
        let (mut x0, mut y0, mut x1, mut y1) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for &(x, y) in points.iter().chain(keys) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !x0.is_finite() {
            (x0, y0, x1, y1) = (0.0, 0.0, 1.0, 1.0);
        }
        let too_large = || {
            Error::unprocessable(
                "/keyframes",
                "the curve's extent overflows f64: it cannot be drawn as SVG",
            )
        };
        let (dw, dh) = (x1 - x0, y1 - y0);
        if !(dw.is_finite() && dh.is_finite()) {
            return Err(too_large());
        }
        // A point or a flat line still gets a visible extent.
        let size = dw.max(dh);
        let least = if size > 0.0 {
            size * 1e-3
        } else {
            x0.abs().max(y0.abs()).max(1.0) * 1e-3
        };
        let (dw, dh) = (dw.max(least), dh.max(least));
        let k = ((WIDTH - LEFT - RIGHT) / dw).min((MAX_HEIGHT - TOP - BOTTOM) / dh);
        let height = (dh * k + TOP + BOTTOM)
            .clamp(MIN_HEIGHT, MAX_HEIGHT)
            .round();
        let view = View {
            k,
            cx: x0 + (x1 - x0) / 2.0,
            cy: y0 + (y1 - y0) / 2.0,
            mid_x: LEFT + (WIDTH - LEFT - RIGHT) / 2.0,
            mid_y: TOP + (height - TOP - BOTTOM) / 2.0,
            height,
        };
        if !(k.is_finite() && k > 0.0 && view.px(x0).is_finite() && view.py(y0).is_finite()) {
            return Err(too_large());
        }
        Ok(view)
    }

    fn px(&self, x: f64) -> f64 {
        self.mid_x + (x - self.cx) * self.k
    }

    fn py(&self, y: f64) -> f64 {
        self.mid_y - (y - self.cy) * self.k
    }
}

/// Axes: light grid lines at round values, labelled outside the plot area.
fn axes(out: &mut Vec<u8>, view: &View) {
    use svg_px::*;
    let (left, right, top, bottom) = (LEFT, WIDTH - RIGHT, TOP, view.height - BOTTOM);
    let View {
        k,
        cx,
        cy,
        mid_x,
        mid_y,
        ..
    } = *view;
    let _ = write!(
        out,
        "<g class=\"axes\" stroke=\"#e3e6eb\" stroke-width=\"{THIN}\">"
    );
    let xt = ticks(cx + (left - mid_x) / k, cx + (right - mid_x) / k);
    let yt = ticks(cy - (bottom - mid_y) / k, cy - (top - mid_y) / k);
    for (x, _) in &xt {
        line(out, view.px(*x), top, view.px(*x), bottom);
    }
    for (y, _) in &yt {
        line(out, left, view.py(*y), right, view.py(*y));
    }
    let _ = write!(
        out,
        "</g><g class=\"labels\" fill=\"#5b6474\" font-family=\"sans-serif\" font-size=\"{FONT}\">"
    );
    for (x, label) in &xt {
        text(out, view.px(*x), bottom + 1.4 * FONT, "middle", label);
    }
    for (y, label) in &yt {
        text(
            out,
            left - 0.5 * FONT,
            view.py(*y) + 0.35 * FONT,
            "end",
            label,
        );
    }
    out.extend_from_slice(b"</g>");
}

/// ` name="v"`.
fn attr(out: &mut Vec<u8>, name: &str, v: f64) {
    let _ = write!(out, " {name}=\"");
    svg_number(out, v);
    out.push(b'"');
}

/// `<line>` from (x1, y1) to (x2, y2).
fn line(out: &mut Vec<u8>, x1: f64, y1: f64, x2: f64, y2: f64) {
    out.extend_from_slice(b"<line");
    for (name, v) in [("x1", x1), ("y1", y1), ("x2", x2), ("y2", y2)] {
        attr(out, name, v);
    }
    out.extend_from_slice(b"/>");
}

/// `<text>` at (x, y), anchored, with a label of digits (nothing to escape).
fn text(out: &mut Vec<u8>, x: f64, y: f64, anchor: &str, label: &str) {
    out.extend_from_slice(b"<text");
    attr(out, "x", x);
    attr(out, "y", y);
    let _ = write!(out, " text-anchor=\"{anchor}\">{label}</text>");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_is_drawn_in_pixels_with_axes() {
        let p = |x: f64, y: f64| [x, y, 0.0, 0.0];
        for scale in [1e-6, 1.0, 1e6] {
            let values: Vec<f64> = (0..=20)
                .flat_map(|i| {
                    let u = i as f64 / 20.0;
                    [scale * u, scale * u * (1.0 - u)]
                })
                .collect();
            let keys = [p(0.0, 0.0), p(scale * 0.5, scale * 0.5), p(scale, 0.0)];
            let text = String::from_utf8(svg(&values, &keys).unwrap()).unwrap();
            // Sizes in pixels whatever the data's scale, no -0, no NaN.
            assert!(text.contains("viewBox=\"0 0 800 "), "{text}");
            assert!(text.contains("stroke-width=\"2\""), "{text}");
            assert!(text.contains("r=\"4.5\""), "{text}");
            assert!(!text.contains("-0.0") && !text.contains("NaN") && !text.contains("inf"));
            assert!(text.matches("<text").count() >= 6, "{text}");
        }
        let huge = [p(-1e308, 0.0), p(1e308, 1.0)];
        assert!(svg(&[-1e308, 0.0, 1e308, 1.0], &huge).is_err());
        assert_eq!(ticks(0.0, 1.0).len(), 6);
        let labels: Vec<String> = ticks(-0.31, 0.31).into_iter().map(|t| t.1).collect();
        assert_eq!(labels, ["-0.3", "-0.2", "-0.1", "0.0", "0.1", "0.2", "0.3"]);
    }
}
