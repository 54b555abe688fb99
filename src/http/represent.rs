//! Content negotiation and the non-JSON representations of samples and
//! camera frames: CSV, NDJSON (streamed), little-endian f32 rows, SVG.

use std::io::Write;

use axum::http::HeaderMap;
use axum::http::header::ACCEPT;
use serde::Serialize;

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

/// Writes a number as JSON does (shortest round trip; exponent form for large ones).
fn number(out: &mut Vec<u8>, x: f64) {
    // Writing into a Vec cannot fail.
    let _ = serde_json::to_writer(&mut *out, &x);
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
    for i in 0..set.len() {
        number(out, set.t[i]);
        for col in [&set.values, &set.d1, &set.d2] {
            for &x in col.get(i * dim..(i + 1) * dim).unwrap_or(&[]) {
                out.push(b',');
                number(out, x);
            }
        }
        if let Some(&s) = set.arc_length.get(i) {
            out.push(b',');
            number(out, s);
        }
        out.extend_from_slice(b"\r\n");
    }
}

#[derive(Serialize)]
struct NdjsonSample<'a> {
    t: f64,
    value: &'a [f64],
    #[serde(skip_serializing_if = "Option::is_none")]
    derivative: Option<&'a [f64]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    second_derivative: Option<&'a [f64]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    arc_length: Option<f64>,
}

/// NDJSON lines of a chunk of samples.
pub fn ndjson_rows(set: &SampleSet, out: &mut Vec<u8>) {
    let dim = set.dim;
    for i in 0..set.len() {
        let range = i * dim..(i + 1) * dim;
        let line = NdjsonSample {
            t: set.t[i],
            value: &set.values[range.clone()],
            derivative: set.d1.get(range.clone()),
            second_derivative: set.d2.get(range),
            arc_length: set.arc_length.get(i).copied(),
        };
        let _ = serde_json::to_writer(&mut *out, &line);
        out.push(b'\n');
    }
}

/// Little-endian f32 rows of a chunk of samples, with the columns of
/// [`sample_columns`]: t, the values, the derivatives asked for, the
/// distance from the start.
pub fn binary_rows(set: &SampleSet, out: &mut Vec<u8>) {
    let dim = set.dim;
    let f32s = |out: &mut Vec<u8>, xs: &[f64]| {
        for &x in xs {
            out.extend_from_slice(&(x as f32).to_le_bytes());
        }
    };
    for i in 0..set.len() {
        let row = i * dim..(i + 1) * dim;
        f32s(out, &[set.t[i]]);
        for col in [&set.values, &set.d1, &set.d2] {
            f32s(out, col.get(row.clone()).unwrap_or(&[]));
        }
        f32s(out, set.arc_length.get(i..i + 1).unwrap_or(&[]));
    }
}

/// The CSV columns of camera frames.
pub const CAMERA_CSV_COLUMNS: &str = "t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov";
/// The columns of a binary camera row: t, position, quaternion, fov.
pub const CAMERA_BINARY_COLUMNS: &str = "t,x,y,z,qx,qy,qz,qw,fov";
/// Numbers after t in a binary camera row: position 3, quaternion 4, fov 1.
pub const CAMERA_BINARY_DIMENSION: usize = 8;

/// One camera frame in CSV, NDJSON or binary.
pub fn camera_row(frame: &CameraFrame, representation: Representation, out: &mut Vec<u8>) {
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
        Representation::Ndjson => {
            let _ = serde_json::to_writer(&mut *out, frame);
            out.push(b'\n');
        }
        Representation::Binary => {
            for x in [frame.t]
                .iter()
                .chain(&frame.position)
                .chain(&frame.orientation)
                .chain([&frame.fov])
            {
                out.extend_from_slice(&(*x as f32).to_le_bytes());
            }
        }
        Representation::Json | Representation::Svg => {}
    }
}

/// An SVG drawing of a 2-D curve: the sampled curve as one path, the keys
/// as circles joined by a dashed control polygon, scaled to fit the view
/// (y up).
pub fn svg(values: &[f64], keys: &[Point]) -> Vec<u8> {
    let points: Vec<(f64, f64)> = values.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    let key_points: Vec<(f64, f64)> = keys.iter().map(|k| (k[0], k[1])).collect();
    let all = points.iter().chain(&key_points);
    let (mut x0, mut y0, mut x1, mut y1) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !x0.is_finite() {
        (x0, y0, x1, y1) = (0.0, 0.0, 1.0, 1.0);
    }
    let size = (x1 - x0).max(y1 - y0).max(1e-9);
    let pad = 0.05 * size;
    let (vx, vy, vw, vh) = (
        x0 - pad,
        -y1 - pad,
        (x1 - x0) + 2.0 * pad,
        (y1 - y0) + 2.0 * pad,
    );
    let (vw, vh) = (vw.max(2.0 * pad), vh.max(2.0 * pad));
    let radius = 0.012 * size;
    let mut out = Vec::with_capacity(64 * (points.len() + key_points.len()) + 512);
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"{}\" viewBox=\"",
        (800.0 * vh / vw).round().clamp(100.0, 2000.0)
    );
    for (i, x) in [vx, vy, vw, vh].iter().enumerate() {
        if i > 0 {
            out.push(b' ');
        }
        number(&mut out, *x);
    }
    out.extend_from_slice(b"\"><polyline class=\"control\" fill=\"none\" stroke=\"#999\" stroke-dasharray=\"4 3\" stroke-width=\"1\" vector-effect=\"non-scaling-stroke\" points=\"");
    for (i, &(x, y)) in key_points.iter().enumerate() {
        if i > 0 {
            out.push(b' ');
        }
        number(&mut out, x);
        out.push(b',');
        number(&mut out, -y);
    }
    out.extend_from_slice(b"\"/><path class=\"curve\" fill=\"none\" stroke=\"#0b63ce\" stroke-width=\"2\" vector-effect=\"non-scaling-stroke\" d=\"");
    for (i, &(x, y)) in points.iter().enumerate() {
        out.extend_from_slice(if i == 0 { b"M" } else { b" L" });
        number(&mut out, x);
        out.push(b' ');
        number(&mut out, -y);
    }
    out.extend_from_slice(b"\"/>");
    for &(x, y) in &key_points {
        out.extend_from_slice(b"<circle class=\"key\" fill=\"#d9480f\" cx=\"");
        number(&mut out, x);
        out.extend_from_slice(b"\" cy=\"");
        number(&mut out, -y);
        out.extend_from_slice(b"\" r=\"");
        number(&mut out, radius);
        out.extend_from_slice(b"\"/>");
    }
    out.extend_from_slice(b"</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use axum::http::HeaderValue;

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
    fn columns() {
        assert_eq!(sample_columns(1, true, false, true), "t,value,dvalue,s");
        assert_eq!(sample_columns(3, false, true, false), "t,x,y,z,ddx,ddy,ddz");
    }
}
