//! Camera frames as rows: CSV, NDJSON, an element of JSON `frames`, or f32.

use super::binary::{f32s, outside_f32};
use super::number::number;
use crate::api::CameraFrame;
use crate::error::Error;
use crate::http::negotiate::Representation;

/// The CSV columns of camera frames (`time` after `t` when the flight is
/// re-timed).
pub fn camera_csv_columns(time: bool) -> &'static str {
    match time {
        false => "t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov",
        true => "t,time,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov",
    }
}

/// The columns of a binary camera row: t, (time,) position, quaternion, fov.
pub fn camera_binary_columns(time: bool) -> &'static str {
    match time {
        false => "t,x,y,z,qx,qy,qz,qw,fov",
        true => "t,time,x,y,z,qx,qy,qz,qw,fov",
    }
}

/// Numbers after t in a binary camera row: (time 1,) position 3,
/// quaternion 4, fov 1.
pub fn camera_binary_dimension(time: bool) -> usize {
    8 + usize::from(time)
}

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
                .time
                .iter()
                .chain(&frame.position)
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
                .chain(&frame.time)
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
