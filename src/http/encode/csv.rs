//! CSV rows of samples (RFC 4180 line ends).

use super::number::{numbers_in, reserve_numbers, separated};
use crate::curve::sampling::SampleSet;

/// CSV rows of a chunk of samples.
pub fn csv_rows(set: &SampleSet, out: &mut Vec<u8>) {
    let dim = set.dim;
    reserve_numbers(out, numbers_in(set), 2 * set.len());
    // t, time, the values and both derivatives, and s at most.
    let mut row = [0.0; 3 + 3 * crate::curve::MAX_DIM];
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
        if let Some(&time) = set.time.get(i) {
            put(time);
        }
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
