//! `/v1/animation`'s answer as JSON (three.js's `AnimationClip` shape,
//! flat arrays) and as CSV (one `t` column, then each track's).

use super::number::{number, number_array, reserve_numbers, separated};
use crate::compute::clip::{Clip, ClipTrack};
use crate::error::Error;

/// Coordinate names of a track's values: none for a number, else x, y, z, w.
fn coordinates(dimension: usize) -> &'static [&'static str] {
    match dimension {
        1 => &[""],
        _ => &["x", "y", "z", "w"][..dimension],
    }
}

/// `s` as a JSON string.
fn string(out: &mut Vec<u8>, s: &str) -> Result<(), Error> {
    serde_json::to_writer(&mut *out, s).map_err(|e| Error::Internal {
        detail: format!("could not write a name: {e}"),
    })
}

/// The numbers the answer writes.
fn numbers(clip: &Clip) -> usize {
    clip.tracks
        .iter()
        .map(|t| clip.times.len() + t.parameters.len() + t.values.len() + t.d1.len() + t.d2.len())
        .sum()
}

/// The JSON answer: `{"name", "duration", "count", "tracks": [{"name",
/// "type", "dimension", "times", ["t",] "values", ["derivatives",
/// "second_derivatives"]}]}`, every number shortest round trip. Written
/// whole: streamed in 64 KiB pieces through the server's channel, a clip of
/// 100 tracks (1.8 MB) measured 10-25% slower, each piece a hop between
/// threads.
pub fn clip_json(clip: &Clip) -> Result<Vec<u8>, Error> {
    let mut out = Vec::new();
    reserve_numbers(&mut out, numbers(clip), 128 * (1 + clip.tracks.len()));
    out.extend_from_slice(b"{\"name\":");
    string(&mut out, &clip.name)?;
    out.extend_from_slice(b",\"duration\":");
    number(&mut out, clip.duration());
    let count = clip.times.len();
    out.extend_from_slice(format!(",\"count\":{count},\"tracks\":[").as_bytes());
    // Every track has the clock's times: written once, copied into each.
    let mut times = Vec::new();
    number_array(&mut times, &clip.times);
    for (i, track) in clip.tracks.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        track_json(&mut out, track, &times)?;
    }
    out.extend_from_slice(b"]}");
    Ok(out)
}

/// One track's object; `times` is the clock's JSON array, written.
fn track_json(out: &mut Vec<u8>, track: &ClipTrack, times: &[u8]) -> Result<(), Error> {
    out.extend_from_slice(b"{\"name\":");
    string(out, &track.name)?;
    out.extend_from_slice(b",\"type\":\"");
    out.extend_from_slice(track.kind.name().as_bytes());
    out.extend_from_slice(format!("\",\"dimension\":{},\"times\":", track.dimension).as_bytes());
    out.extend_from_slice(times);
    if !track.parameters.is_empty() {
        out.extend_from_slice(b",\"t\":");
        number_array(out, &track.parameters);
    }
    out.extend_from_slice(b",\"values\":");
    number_array(out, &track.values);
    for (field, column) in [
        ("derivatives", &track.d1),
        ("second_derivatives", &track.d2),
    ] {
        if !column.is_empty() {
            out.extend_from_slice(format!(",\"{field}\":").as_bytes());
            number_array(out, column);
        }
    }
    out.push(b'}');
    Ok(())
}

/// A CSV field: quoted (its quotes doubled) when it holds a comma, a quote
/// or a line end (RFC 4180).
fn csv_field(out: &mut Vec<u8>, field: &str) {
    if field.contains([',', '"', '\r', '\n']) {
        out.push(b'"');
        out.extend_from_slice(field.replace('"', "\"\"").as_bytes());
        out.push(b'"');
    } else {
        out.extend_from_slice(field.as_bytes());
    }
}

/// The column names of a track: a retimed curve track's parameter
/// `name.t`, then `name` for a number, else `name.x`, ...;
/// its derivatives' `name.dx`, ... (`name.dvalue` for a number's), and
/// `name.ddx`, ....
fn track_columns(track: &ClipTrack) -> Vec<String> {
    let retimed = (!track.parameters.is_empty()).then(|| format!("{}.t", track.name));
    let mut columns: Vec<String> = retimed.into_iter().collect();
    columns.extend(coordinates(track.dimension).iter().map(|c| match *c {
        "" => track.name.clone(),
        c => format!("{}.{c}", track.name),
    }));
    for (prefix, column) in [("d", &track.d1), ("dd", &track.d2)] {
        if column.is_empty() {
            continue;
        }
        let names = match track.derivative_dimension() {
            1 => &["value"][..],
            n => &["x", "y", "z", "w"][..n],
        };
        columns.extend(names.iter().map(|c| format!("{}.{prefix}{c}", track.name)));
    }
    columns
}

/// The CSV answer: a header row, then one row per clock time.
pub fn clip_csv(clip: &Clip) -> Vec<u8> {
    let mut out = Vec::new();
    reserve_numbers(&mut out, numbers(clip), 2 * clip.times.len());
    out.push(b't');
    for track in &clip.tracks {
        for column in track_columns(track) {
            out.push(b',');
            csv_field(&mut out, &column);
        }
    }
    out.extend_from_slice(b"\r\n");
    let mut row = Vec::new();
    for (k, &t) in clip.times.iter().enumerate() {
        row.clear();
        row.push(t);
        for track in &clip.tracks {
            row.extend(track.parameters.get(k));
            let (d, dd) = (track.dimension, track.derivative_dimension());
            for (column, width) in [(&track.values, d), (&track.d1, dd), (&track.d2, dd)] {
                row.extend_from_slice(column.get(k * width..(k + 1) * width).unwrap_or(&[]));
            }
        }
        separated(&mut out, &row, b',', true);
        out.extend_from_slice(b"\r\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::clip::TrackType;

    fn track(name: &str, kind: TrackType, dimension: usize, d1: Vec<f64>) -> ClipTrack {
        ClipTrack {
            name: name.into(),
            kind,
            dimension,
            parameters: Vec::new(),
            values: vec![0.5; 2 * dimension],
            d1,
            d2: Vec::new(),
        }
    }

    #[test]
    fn csv_names_each_dimension() {
        let clip = Clip {
            name: "a".into(),
            times: vec![0.0, 1.0],
            tracks: vec![
                track("lamp.intensity", TrackType::Number, 1, vec![2.0, 3.0]),
                track("ship.quaternion", TrackType::Quaternion, 4, vec![1.0; 6]),
                track("odd,name.p", TrackType::Vector, 2, Vec::new()),
            ],
        };
        let text = String::from_utf8(clip_csv(&clip)).expect("utf-8");
        let mut lines = text.split("\r\n");
        assert_eq!(
            lines.next(),
            Some(
                "t,lamp.intensity,lamp.intensity.dvalue,ship.quaternion.x,ship.quaternion.y,ship.quaternion.z,ship.quaternion.w,ship.quaternion.dx,ship.quaternion.dy,ship.quaternion.dz,\"odd,name.p.x\",\"odd,name.p.y\""
            )
        );
        assert_eq!(
            lines.next(),
            Some("0.0,0.5,2.0,0.5,0.5,0.5,0.5,1.0,1.0,1.0,0.5,0.5")
        );
    }
}
