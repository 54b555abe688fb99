//! The bytes of answers other than serde's JSON: numbers, sample rows as
//! CSV, NDJSON and little-endian f32, camera frames in each, and SVG.

mod binary;
mod camera;
mod clip;
mod csv;
mod ndjson;
mod number;
mod svg;

pub use binary::binary_rows;
pub use camera::{camera_binary_columns, camera_binary_dimension, camera_csv_columns, camera_row};
pub use clip::{clip_csv, clip_json};
pub use csv::csv_rows;
pub use ndjson::ndjson_rows;
pub use number::{NUMBER_BYTES, number, number_array, reserve_numbers, separated};
pub use svg::svg;

/// Column names of one coordinate set: `value` in 1-D, else x, y, z, w.
fn names(dim: usize) -> Vec<&'static str> {
    if dim == 1 {
        vec!["value"]
    } else {
        ["x", "y", "z", "w"][..dim].to_vec()
    }
}

/// The column names of samples, in row order: `t`, `time` (the clock, when
/// the grid is re-timed), the values, then `d..` and `dd..` for derivatives
/// and `s` for arc length when present (the CSV header row and the
/// `x-columns` header of f32 rows).
pub fn sample_columns(set_dim: usize, time: bool, d1: bool, d2: bool, s: bool) -> String {
    let mut cols = vec!["t".to_string()];
    if time {
        cols.push("time".into());
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns() {
        assert_eq!(
            sample_columns(1, false, true, false, true),
            "t,value,dvalue,s"
        );
        assert_eq!(
            sample_columns(3, false, false, true, false),
            "t,x,y,z,ddx,ddy,ddz"
        );
        assert_eq!(sample_columns(2, true, false, false, true), "t,time,x,y,s");
    }
}
