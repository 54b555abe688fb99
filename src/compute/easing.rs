//! `/v1/easing`: an easing's points.

use crate::api::EasingRequest;
use crate::curve::sampling::count_grid;
use crate::error::Error;

use crate::limits::Limits;

/// The default number of points of `/v1/easing`.
pub const DEFAULT_EASING_COUNT: u64 = 100;

/// Serves `/v1/easing`: `(x, y)` with x evenly spaced on [0, 1].
pub fn easing_samples(req: &EasingRequest, limits: &Limits) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let easing = req.easing.easing("/easing")?;
    let count = req.count.unwrap_or(DEFAULT_EASING_COUNT);
    if count < 2 {
        return Err(Error::unprocessable("/count", "count must be at least 2"));
    }
    if count > limits.max_samples as u64 {
        return Err(Error::too_large(
            "/count",
            format!("{count} samples exceed the limit of {}", limits.max_samples),
        ));
    }
    let x = count_grid(0.0, 1.0, count as usize);
    let y = x.iter().map(|&x| easing.apply(x)).collect();
    Ok((x, y))
}
