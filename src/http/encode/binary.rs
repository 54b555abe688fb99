//! Little-endian f32 rows of samples; a number beyond f32's range is a 422
//! naming its row.

use crate::curve::sampling::SampleSet;
use crate::error::Error;

/// Appends `xs` as little-endian f32; a number outside f32's range (which
/// would become an infinity) is refused.
pub(super) fn f32s(out: &mut Vec<u8>, xs: &[f64]) -> Result<(), f64> {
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
pub(super) fn outside_f32(x: f64, row: usize) -> Error {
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
    let time = set.time.len() >= n && !set.time.is_empty();
    let width = 1 + usize::from(time) + columns.iter().sum::<usize>() + usize::from(arc);
    // The rows are written in place into a buffer sized once: a store per
    // number instead of a growth check and a copy.
    let start = out.len();
    out.resize(start + 4 * width * n, 0);
    let rows = &mut out[start..];
    if columns == [dim, 0, 0] && !arc && !time && dim > 0 && values_rows(set, dim, width, rows) {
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
            if time {
                put(set.time[i])?;
            }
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
/// number (whether each is finite folded into one flag), which is faster
/// (docs/performance.md, f32 rows). `false` when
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
