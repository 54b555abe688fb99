//! Content negotiation and the non-JSON representations of samples and
//! camera frames: CSV, NDJSON (streamed), little-endian f32 rows, SVG.

use std::io::Write;

use axum::http::HeaderMap;
use axum::http::header::ACCEPT;

use crate::api::CameraFrame;
use crate::curve::Point;
use crate::curve::sampling::SampleSet;
use crate::error::Error;

/// A representation a response can take.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Representation {
    Json,
    Csv,
    Ndjson,
    Binary,
    Svg,
    /// glTF 2.0, self-contained (`.gltf`).
    Gltf,
    /// glTF 2.0 binary (`.glb`).
    Glb,
}

impl Representation {
    /// Its media type.
    pub fn media_type(self) -> &'static str {
        match self {
            Representation::Json => "application/json",
            Representation::Csv => "text/csv",
            Representation::Ndjson => "application/x-ndjson",
            Representation::Binary => "application/octet-stream",
            Representation::Svg => "image/svg+xml",
            Representation::Gltf => "model/gltf+json",
            Representation::Glb => "model/gltf-binary",
        }
    }

    /// The `Content-Type` header value.
    pub fn content_type(self) -> &'static str {
        match self {
            Representation::Csv => "text/csv; charset=utf-8; header=present",
            other => other.media_type(),
        }
    }
}

/// Picks the best of `offered` (in order of preference) for the request's
/// `Accept` header (absent: the first). Each offer takes the quality of the
/// most specific range that matches it; quality 0 refuses it.
pub fn negotiate(headers: &HeaderMap, offered: &[Representation]) -> Result<Representation, Error> {
    let accept: Vec<&str> = headers
        .get_all(ACCEPT)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .collect();
    if accept.is_empty() {
        return Ok(offered[0]);
    }
    let ranges: Vec<(String, f64)> = accept
        .iter()
        .flat_map(|v| v.split(','))
        .filter_map(|range| {
            let mut parts = range.split(';');
            let media = parts.next()?.trim().to_ascii_lowercase();
            if media.is_empty() {
                return None;
            }
            let q = parts
                .filter_map(|p| p.trim().strip_prefix("q="))
                .find_map(|q| q.trim().parse::<f64>().ok())
                .unwrap_or(1.0);
            Some((media, q))
        })
        .collect();
    let quality = |r: Representation| -> f64 {
        let media = r.media_type();
        let (kind, _) = media.split_once('/').unwrap_or((media, ""));
        let mut best: Option<(u8, f64)> = None;
        for (range, q) in &ranges {
            let specificity = if range == media {
                3
            } else if range.strip_suffix("/*") == Some(kind) {
                2
            } else if range == "*/*" {
                1
            } else {
                continue;
            };
            if best.is_none_or(|(s, _)| specificity > s) {
                best = Some((specificity, *q));
            }
        }
        best.map_or(0.0, |(_, q)| q)
    };
    let mut choice: Option<(Representation, f64)> = None;
    for &r in offered {
        let q = quality(r);
        if q > 0.0 && choice.is_none_or(|(_, best)| q > best) {
            choice = Some((r, q));
        }
    }
    choice.map(|(r, _)| r).ok_or_else(|| Error::NotAcceptable {
        detail: format!(
            "this resource is available as {}",
            offered
                .iter()
                .map(|r| r.media_type())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
}

/// The most bytes [`number`] writes: a sign, 17 digits, a point and an
/// exponent such as `e-308`.
pub const NUMBER_BYTES: usize = 24;

/// Room in `out` for `numbers` numbers with their separators and `other`
/// bytes besides, so that a chunk's rows do not move while written: 24
/// bytes a number, as the memory charge counts them (`row_bytes` in
/// `handlers.rs`). Only a number of all 24 characters (a sign, 17 digits
/// and a three-digit negative exponent) then takes more, and the buffer
/// grows for it.
pub fn reserve_numbers(out: &mut Vec<u8>, numbers: usize, other: usize) {
    out.reserve(numbers * NUMBER_BYTES + other);
}

/// The numbers of a chunk of samples (every column).
fn numbers_in(set: &SampleSet) -> usize {
    set.t.len() + set.values.len() + set.d1.len() + set.d2.len() + set.arc_length.len()
}

/// Writes a finite number as serde_json does: with zmij, the formatter
/// serde_json itself uses (shortest round trip, exponent form for large and
/// small ones), so that every writer of an answer prints the same bytes.
/// Callers check finiteness first.
pub fn number(out: &mut Vec<u8>, x: f64) {
    debug_assert!(x.is_finite());
    push_short(out, zmij::Buffer::new().format_finite(x).as_bytes());
}

/// Appends `bytes` (at most 32: a formatted number) with two overlapping
/// fixed-size copies instead of a call to `memcpy`, which measured a
/// quarter of the time of writing rows.
fn push_short(out: &mut Vec<u8>, bytes: &[u8]) {
    let n = bytes.len();
    if !(4..=32).contains(&n) {
        out.extend_from_slice(bytes);
        return;
    }
    out.reserve(32);
    let at = out.len();
    let dst = out.spare_capacity_mut().as_mut_ptr().cast::<u8>();
    // SAFETY: `reserve` made room for 32 bytes past the initialised part; the
    // two copies below write bytes[..k] and bytes[n-k..] (k <= n <= 32), so
    // every byte of dst[..n] is written and nothing past dst[32].
    unsafe {
        macro_rules! two_copies {
            ($ty:ty, $k:expr) => {{
                let head = <$ty>::from_ne_bytes(bytes[..$k].try_into().unwrap_or_default());
                let tail = <$ty>::from_ne_bytes(bytes[n - $k..].try_into().unwrap_or_default());
                dst.cast::<$ty>().write_unaligned(head);
                dst.add(n - $k).cast::<$ty>().write_unaligned(tail);
            }};
        }
        match n {
            4..=7 => two_copies!(u32, 4),
            8..=15 => two_copies!(u64, 8),
            _ => two_copies!(u128, 16),
        }
        out.set_len(at + n);
    }
}

/// Numbers formatted together before any is copied out.
const FORMAT_AHEAD: usize = 4;

/// Finite numbers `xs`, each after `sep` but the first (when `first`), as
/// [`number`] writes them. Up to [`FORMAT_AHEAD`] are formatted before the
/// first of them is copied. Copying a number out the moment zmij had
/// written it made that copy's load two thirds of `number`'s time in a
/// profile of the large answer (presumably waiting on zmij's stores);
/// formatting ahead measured 12% faster on that answer, though the load
/// is still the hottest instruction here (docs/performance.md).
pub fn separated(out: &mut Vec<u8>, xs: &[f64], sep: u8, first: bool) {
    for (g, group) in xs.chunks(FORMAT_AHEAD).enumerate() {
        let mut buffers: [zmij::Buffer; FORMAT_AHEAD] =
            std::array::from_fn(|_| zmij::Buffer::new());
        let mut texts: [&[u8]; FORMAT_AHEAD] = [&[]; FORMAT_AHEAD];
        for ((text, buffer), &x) in texts.iter_mut().zip(&mut buffers).zip(group) {
            debug_assert!(x.is_finite());
            *text = buffer.format_finite(x).as_bytes();
        }
        for (i, text) in texts[..group.len()].iter().enumerate() {
            if !(first && g == 0 && i == 0) {
                out.push(sep);
            }
            push_short(out, text);
        }
    }
}

/// `[x0,x1,...]` as JSON.
pub fn number_array(out: &mut Vec<u8>, xs: &[f64]) {
    out.push(b'[');
    separated(out, xs, b',', true);
    out.push(b']');
}

/// Column names of one coordinate set: `value` in 1-D, else x, y, z, w.
fn names(dim: usize) -> Vec<&'static str> {
    if dim == 1 {
        vec!["value"]
    } else {
        ["x", "y", "z", "w"][..dim].to_vec()
    }
}

/// The column names of samples, in row order: `t`, the values, then `d..`
/// and `dd..` for derivatives and `s` for arc length when present (the CSV
/// header row and the `x-columns` header of f32 rows).
pub fn sample_columns(set_dim: usize, d1: bool, d2: bool, s: bool) -> String {
    let mut cols = vec!["t".to_string()];
    let n = names(set_dim);
    cols.extend(n.iter().map(|c| c.to_string()));
    if d1 {
        cols.extend(n.iter().map(|c| format!("d{c}")));
    }
    if d2 {
        cols.extend(n.iter().map(|c| format!("dd{c}")));
    }
    if s {
        cols.push("s".into());
    }
    cols.join(",")
}

/// CSV rows of a chunk of samples.
pub fn csv_rows(set: &SampleSet, out: &mut Vec<u8>) {
    let dim = set.dim;
    reserve_numbers(out, numbers_in(set), 2 * set.len());
    // t, the values and both derivatives, and s at most.
    let mut row = [0.0; 2 + 3 * crate::curve::MAX_DIM];
    for i in 0..set.len() {
        let mut n = 0;
        let mut put = |x: f64| {
            debug_assert!(n < row.len(), "a CSV row has at most {} numbers", row.len());
            if let Some(slot) = row.get_mut(n) {
                *slot = x;
                n += 1;
            }
        };
        put(set.t[i]);
        for col in [&set.values, &set.d1, &set.d2] {
            for &x in col.get(i * dim..(i + 1) * dim).unwrap_or(&[]) {
                put(x);
            }
        }
        if let Some(&s) = set.arc_length.get(i) {
            put(s);
        }
        separated(out, &row[..n], b',', true);
        out.extend_from_slice(b"\r\n");
    }
}

/// NDJSON lines of a chunk of samples:
/// `{"t":..,"value":[..],"derivative":[..],"second_derivative":[..],"arc_length":..}`.
pub fn ndjson_rows(set: &SampleSet, out: &mut Vec<u8>) {
    let dim = set.dim;
    // The keys, brackets and braces of a line, by the columns present.
    let keys = 16
        + if set.d1.is_empty() { 0 } else { 16 }
        + if set.d2.is_empty() { 0 } else { 23 }
        + if set.arc_length.is_empty() { 0 } else { 14 };
    reserve_numbers(out, numbers_in(set), keys * set.len());
    for i in 0..set.len() {
        let range = i * dim..(i + 1) * dim;
        out.extend_from_slice(b"{\"t\":");
        number(out, set.t[i]);
        out.extend_from_slice(b",\"value\":");
        number_array(out, &set.values[range.clone()]);
        if let Some(d1) = set.d1.get(range.clone()) {
            out.extend_from_slice(b",\"derivative\":");
            number_array(out, d1);
        }
        if let Some(d2) = set.d2.get(range) {
            out.extend_from_slice(b",\"second_derivative\":");
            number_array(out, d2);
        }
        if let Some(&s) = set.arc_length.get(i) {
            out.extend_from_slice(b",\"arc_length\":");
            number(out, s);
        }
        out.extend_from_slice(b"}\n");
    }
}

/// Appends `xs` as little-endian f32; a number outside f32's range (which
/// would become an infinity) is refused.
fn f32s(out: &mut Vec<u8>, xs: &[f64]) -> Result<(), f64> {
    for &x in xs {
        out.extend_from_slice(&f32_bytes(x)?);
    }
    Ok(())
}

/// `x` as little-endian f32, or `x` back when f32 cannot carry it.
#[inline]
fn f32_bytes(x: f64) -> Result<[u8; 4], f64> {
    let y = x as f32;
    if y.is_finite() {
        Ok(y.to_le_bytes())
    } else {
        Err(x)
    }
}

/// The error of a number that f32 rows cannot carry.
fn outside_f32(x: f64, row: usize) -> Error {
    Error::unprocessable(
        "/keyframes",
        format!(
            "row {row} holds {x:?}, outside f32's range (about 3.4e38): application/octet-stream cannot carry it; ask for JSON, CSV or NDJSON"
        ),
    )
}

/// Little-endian f32 rows of a chunk of samples (rows `first..`), with the
/// columns of [`sample_columns`]: t, the values, the derivatives asked
/// for, the distance from the start.
pub fn binary_rows(set: &SampleSet, first: usize, out: &mut Vec<u8>) -> Result<(), Error> {
    let dim = set.dim;
    let n = set.len();
    // Each column present holds a row per sample (a SampleSet's invariant;
    // a column without one is left out rather than read past its end).
    let columns = [&set.values, &set.d1, &set.d2].map(|c| {
        if !c.is_empty() && c.len() >= n * dim {
            dim
        } else {
            0
        }
    });
    let arc = set.arc_length.len() >= n && !set.arc_length.is_empty();
    let width = 1 + columns.iter().sum::<usize>() + usize::from(arc);
    // The rows are written in place into a buffer sized once: a store per
    // number instead of a growth check and a copy.
    let start = out.len();
    out.resize(start + 4 * width * n, 0);
    let rows = &mut out[start..];
    if columns == [dim, 0, 0] && !arc && dim > 0 && values_rows(set, dim, width, rows) {
        return Ok(());
    }
    let mut at = 0;
    let mut put = |x: f64| -> Result<(), f64> {
        rows[at..at + 4].copy_from_slice(&f32_bytes(x)?);
        at += 4;
        Ok(())
    };
    for i in 0..n {
        let written = put(set.t[i]).and_then(|()| {
            for (col, &w) in [&set.values, &set.d1, &set.d2].iter().zip(&columns) {
                for &x in &col[i * w..(i + 1) * w] {
                    put(x)?;
                }
            }
            if arc { put(set.arc_length[i]) } else { Ok(()) }
        });
        if let Err(x) = written {
            out.truncate(start + 4 * width * i);
            return Err(outside_f32(x, first + i));
        }
    }
    Ok(())
}

/// The usual rows, t and the values alone, written without a branch per
/// number (whether each is finite folded into one flag): 3.22 -> 2.84 ms
/// for 200000 3-D rows (min of 11 alternating harness runs). `false` when
/// some number is outside f32's range; [`binary_rows`] then writes the
/// rows again number by number, to find the first such row.
fn values_rows(set: &SampleSet, dim: usize, width: usize, rows: &mut [u8]) -> bool {
    let mut finite = true;
    for ((row, &t), v) in rows
        .chunks_exact_mut(4 * width)
        .zip(&set.t)
        .zip(set.values.chunks_exact(dim))
    {
        let (head, tail) = row.split_at_mut(4);
        let y = t as f32;
        finite &= y.is_finite();
        head.copy_from_slice(&y.to_le_bytes());
        for (slot, &x) in tail.chunks_exact_mut(4).zip(v) {
            let y = x as f32;
            finite &= y.is_finite();
            slot.copy_from_slice(&y.to_le_bytes());
        }
    }
    finite
}

/// The CSV columns of camera frames.
pub const CAMERA_CSV_COLUMNS: &str = "t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov";
/// The columns of a binary camera row: t, position, quaternion, fov.
pub const CAMERA_BINARY_COLUMNS: &str = "t,x,y,z,qx,qy,qz,qw,fov";
/// Numbers after t in a binary camera row: position 3, quaternion 4, fov 1.
pub const CAMERA_BINARY_DIMENSION: usize = 8;

/// One camera frame (row `row`) in CSV, NDJSON, JSON (an element of
/// `frames`) or binary.
pub fn camera_row(
    frame: &CameraFrame,
    row: usize,
    representation: Representation,
    out: &mut Vec<u8>,
) -> Result<(), Error> {
    match representation {
        Representation::Csv => {
            number(out, frame.t);
            for x in frame
                .position
                .iter()
                .chain(&frame.orientation)
                .chain(&frame.forward)
                .chain(&frame.up)
                .chain([&frame.fov])
            {
                out.push(b',');
                number(out, *x);
            }
            out.extend_from_slice(b"\r\n");
        }
        Representation::Ndjson | Representation::Json => {
            if representation == Representation::Json && row > 0 {
                out.push(b',');
            }
            let _ = serde_json::to_writer(&mut *out, frame);
            if representation == Representation::Ndjson {
                out.push(b'\n');
            }
        }
        Representation::Binary => {
            let row_values: Vec<f64> = [frame.t]
                .iter()
                .chain(&frame.position)
                .chain(&frame.orientation)
                .chain([&frame.fov])
                .copied()
                .collect();
            f32s(out, &row_values).map_err(|x| outside_f32(x, row))?;
        }
        Representation::Svg | Representation::Gltf | Representation::Glb => {}
    }
    Ok(())
}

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
    let (mut x0, mut y0, mut x1, mut y1) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in points.iter().chain(&key_points) {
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
    // Pixels per unit, the same along x and y; the data centred.
    let k = ((WIDTH - LEFT - RIGHT) / dw).min((MAX_HEIGHT - TOP - BOTTOM) / dh);
    let height = (dh * k + TOP + BOTTOM)
        .clamp(MIN_HEIGHT, MAX_HEIGHT)
        .round();
    let (cx, cy) = (x0 + (x1 - x0) / 2.0, y0 + (y1 - y0) / 2.0);
    let (mid_x, mid_y) = (
        LEFT + (WIDTH - LEFT - RIGHT) / 2.0,
        TOP + (height - TOP - BOTTOM) / 2.0,
    );
    let px = |x: f64| mid_x + (x - cx) * k;
    let py = |y: f64| mid_y - (y - cy) * k;
    if !(k.is_finite() && k > 0.0 && px(x0).is_finite() && py(y0).is_finite()) {
        return Err(too_large());
    }
    let (left, right, top, bottom) = (LEFT, WIDTH - RIGHT, TOP, height - BOTTOM);
    let mut out = Vec::with_capacity(24 * (points.len() + key_points.len()) + 4096);
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height}\" viewBox=\"0 0 {WIDTH} {height}\"><rect fill=\"#ffffff\" width=\"{WIDTH}\" height=\"{height}\"/>"
    );
    // Axes: light grid lines at round values, labelled outside the plot area.
    let _ = write!(
        out,
        "<g class=\"axes\" stroke=\"#e3e6eb\" stroke-width=\"{THIN}\">"
    );
    let xt = ticks(cx + (left - mid_x) / k, cx + (right - mid_x) / k);
    let yt = ticks(cy - (bottom - mid_y) / k, cy - (top - mid_y) / k);
    for (x, _) in &xt {
        line(&mut out, px(*x), top, px(*x), bottom);
    }
    for (y, _) in &yt {
        line(&mut out, left, py(*y), right, py(*y));
    }
    let _ = write!(
        out,
        "</g><g class=\"labels\" fill=\"#5b6474\" font-family=\"sans-serif\" font-size=\"{FONT}\">"
    );
    for (x, label) in &xt {
        text(&mut out, px(*x), bottom + 1.4 * FONT, "middle", label);
    }
    for (y, label) in &yt {
        text(
            &mut out,
            left - 0.5 * FONT,
            py(*y) + 0.35 * FONT,
            "end",
            label,
        );
    }
    let _ = write!(
        out,
        "</g><polyline class=\"control\" fill=\"none\" stroke=\"#999999\" stroke-width=\"{THIN}\" stroke-dasharray=\"4 3\" points=\""
    );
    for (i, &(x, y)) in key_points.iter().enumerate() {
        if i > 0 {
            out.push(b' ');
        }
        svg_number(&mut out, px(x));
        out.push(b',');
        svg_number(&mut out, py(y));
    }
    let _ = write!(
        out,
        "\"/><path class=\"curve\" fill=\"none\" stroke=\"#0b63ce\" stroke-linejoin=\"round\" stroke-linecap=\"round\" stroke-width=\"{CURVE}\" d=\""
    );
    for (i, &(x, y)) in points.iter().enumerate() {
        out.extend_from_slice(if i == 0 { b"M" } else { b" L" });
        svg_number(&mut out, px(x));
        out.push(b' ');
        svg_number(&mut out, py(y));
    }
    out.extend_from_slice(b"\"/>");
    for &(x, y) in &key_points {
        out.extend_from_slice(b"<circle class=\"key\" fill=\"#d9480f\"");
        attr(&mut out, "cx", px(x));
        attr(&mut out, "cy", py(y));
        let _ = write!(out, " r=\"{KEY_RADIUS}\"/>");
    }
    out.extend_from_slice(b"</svg>\n");
    Ok(out)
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
    use axum::http::HeaderValue;

    /// Little-endian f32 rows back as numbers.
    fn decoded(rows: &[u8]) -> Vec<f32> {
        rows.chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect()
    }

    /// f32 rows: t, values, derivatives, distance per row, little-endian;
    /// a number beyond f32's range stops them at its row, which the error
    /// names (counting from `first`), leaving the rows before it.
    #[test]
    fn binary_rows_and_a_number_beyond_f32() {
        let set = SampleSet {
            dim: 2,
            t: vec![0.0, 0.5, 1.0],
            values: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            d1: vec![0.25, -0.5, 0.75, -1.0, 1.25, -1.5],
            arc_length: vec![0.0, 1.5, 3.0],
            ..SampleSet::default()
        };
        let mut out = b"head".to_vec();
        binary_rows(&set, 10, &mut out).expect("finite in f32");
        let f = decoded(&out[4..]);
        #[rustfmt::skip]
        let want = [0.0, 1.0, 2.0, 0.25, -0.5, 0.0,
                    0.5, 3.0, 4.0, 0.75, -1.0, 1.5,
                    1.0, 5.0, 6.0, 1.25, -1.5, 3.0];
        assert_eq!(f, want);
        let mut big = set.clone();
        big.d1[3] = -1e39;
        let mut out = b"head".to_vec();
        let e = binary_rows(&big, 10, &mut out).expect_err("-1e39 is beyond f32");
        assert!(format!("{e:?}").contains("row 11 holds -1e39"), "{e:?}");
        assert_eq!(out.len(), 4 + 6 * 4);
    }

    /// Rows of t and values alone (written by `values_rows`): the same
    /// layout, and a number beyond f32 is found at its row as above.
    #[test]
    fn value_rows_and_a_number_beyond_f32() {
        let set = SampleSet {
            dim: 3,
            t: vec![0.0, 0.5, 1.0],
            values: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 0.1],
            ..SampleSet::default()
        };
        let mut out = b"head".to_vec();
        binary_rows(&set, 10, &mut out).expect("finite in f32");
        let f = decoded(&out[4..]);
        #[rustfmt::skip]
        let want = [0.0, 1.0, 2.0, 3.0,
                    0.5, 4.0, 5.0, 6.0,
                    1.0, 7.0, 8.0, 0.1_f64 as f32];
        assert_eq!(f, want);
        for (at, row) in [(0, 10), (5, 11), (8, 12)] {
            let mut big = set.clone();
            big.values[at] = 1e39;
            let mut out = b"head".to_vec();
            let e = binary_rows(&big, 10, &mut out).expect_err("1e39 is beyond f32");
            assert!(
                format!("{e:?}").contains(&format!("row {row} holds 1e39")),
                "{e:?}"
            );
            assert_eq!(out.len(), 4 + (row - 10) * 16);
        }
        let mut late = set.clone();
        late.t[2] = f64::MAX;
        let e = binary_rows(&late, 0, &mut Vec::new()).expect_err("f64::MAX is beyond f32");
        assert!(format!("{e:?}").contains("row 2 holds"), "{e:?}");
    }

    fn pick(accept: &str) -> Result<Representation, Error> {
        let mut h = HeaderMap::new();
        h.insert(ACCEPT, HeaderValue::from_str(accept).unwrap());
        negotiate(
            &h,
            &[
                Representation::Json,
                Representation::Csv,
                Representation::Ndjson,
                Representation::Binary,
                Representation::Svg,
            ],
        )
    }

    #[test]
    fn accept_headers() {
        assert_eq!(pick("text/csv").unwrap(), Representation::Csv);
        assert_eq!(pick("*/*").unwrap(), Representation::Json);
        assert_eq!(
            pick("text/*, application/json;q=0.5").unwrap(),
            Representation::Csv
        );
        assert_eq!(
            pick("image/svg+xml, */*;q=0.1").unwrap(),
            Representation::Svg
        );
        assert_eq!(
            pick("application/json;q=0, */*").unwrap(),
            Representation::Csv
        );
        assert!(matches!(
            pick("application/xml"),
            Err(Error::NotAcceptable { .. })
        ));
        assert_eq!(
            negotiate(&HeaderMap::new(), &[Representation::Json]).unwrap(),
            Representation::Json
        );
    }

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

    #[test]
    fn columns() {
        assert_eq!(sample_columns(1, true, false, true), "t,value,dvalue,s");
        assert_eq!(sample_columns(3, false, true, false), "t,x,y,z,ddx,ddy,ddz");
    }
}
