//! The request's `transform` as an affine map of the curve's dimension.

use glam::DMat3;

use crate::curve::rotation::unit_quaternion;

use crate::api::Transform;
use crate::curve::MAX_DIM;
use crate::curve::transform::Affine;
use crate::error::Error;

use crate::method::keys::per_dimension;

/// Checks `spec` against the curve's dimension and builds the map.
pub fn affine(spec: &Transform, dim: usize) -> Result<Affine, Error> {
    if let Some(m) = &spec.matrix {
        if spec.translate.is_some() || spec.rotate.is_some() || spec.scale.is_some() {
            return Err(Error::unprocessable(
                "/transform/matrix",
                "give either matrix or translate/rotate/scale",
            ));
        }
        return matrix(m, dim);
    }
    let translate = match &spec.translate {
        Some(v) => per_dimension(v, dim, "/transform/translate".into())?,
        None => [0.0; MAX_DIM],
    };
    let scale = match &spec.scale {
        Some(v) => per_dimension(v, dim, "/transform/scale".into())?,
        None => [1.0; MAX_DIM],
    };
    let rotation = spec.rotate.as_ref().map(|r| rotation(r, dim)).transpose()?;
    Ok(Affine::trs(dim, translate, rotation, scale))
}

/// 2-D: an angle in radians; 3-D: a quaternion `[x, y, z, w]` (normalised).
fn rotation(r: &crate::api::Vector, dim: usize) -> Result<[[f64; MAX_DIM]; MAX_DIM], Error> {
    let pointer = "/transform/rotate";
    let mut m = [[0.0; MAX_DIM]; MAX_DIM];
    match (dim, r.len, r.scalar) {
        (2, 1, _) => {
            let (s, c) = r.data[0].sin_cos();
            m[0][0] = c;
            m[0][1] = -s;
            m[1][0] = s;
            m[1][1] = c;
        }
        (3, 4, false) => {
            let q = unit_quaternion(r.data).ok_or_else(|| {
                Error::unprocessable(
                    pointer,
                    "the rotation quaternion [0, 0, 0, 0] has no direction",
                )
            })?;
            let r3 = DMat3::from_quat(q);
            for (i, row) in m.iter_mut().enumerate().take(3) {
                for (j, mij) in row.iter_mut().enumerate().take(3) {
                    *mij = r3.col(j)[i];
                }
            }
        }
        _ => {
            return Err(Error::unprocessable(
                pointer,
                format!(
                    "rotate is an angle in radians for 2-D curves or a quaternion [x, y, z, w] for 3-D ones; this curve has dimension {dim}"
                ),
            ));
        }
    }
    Ok(m)
}

/// A homogeneous `(dim + 1)`-square matrix whose last row is `[0, .., 0, 1]`.
fn matrix(rows: &[Vec<f64>], dim: usize) -> Result<Affine, Error> {
    let size = dim + 1;
    if rows.len() != size {
        return Err(Error::unprocessable(
            "/transform/matrix",
            format!(
                "a {dim}-D curve needs a {size}x{size} homogeneous matrix, got {} rows",
                rows.len()
            ),
        ));
    }
    if let Some(i) = rows.iter().position(|r| r.len() != size) {
        return Err(Error::unprocessable(
            format!("/transform/matrix/{i}"),
            format!("every row needs {size} numbers"),
        ));
    }
    let last = &rows[dim];
    if last[..dim].iter().any(|&x| x != 0.0) || last[dim] != 1.0 {
        return Err(Error::unprocessable(
            format!("/transform/matrix/{dim}"),
            "the last row of an affine matrix is [0, ..., 0, 1]",
        ));
    }
    let mut map = Affine::identity(dim);
    for i in 0..dim {
        for j in 0..dim {
            map.linear[i][j] = rows[i][j];
        }
        map.offset[i] = rows[i][dim];
    }
    Ok(map)
}
