//! NDJSON lines of samples, one JSON object a line.

use super::number::{number, number_array, numbers_in, reserve_numbers};
use crate::curve::sampling::SampleSet;

/// NDJSON lines of a chunk of samples:
/// `{"t":..,"value":[..],"derivative":[..],"second_derivative":[..],"arc_length":..}`.
pub fn ndjson_rows(set: &SampleSet, out: &mut Vec<u8>) {
    let dim = set.dim;
    // The keys, brackets and braces of a line, by the columns present.
    let keys = 16
        + if set.time.is_empty() { 0 } else { 8 }
        + if set.d1.is_empty() { 0 } else { 16 }
        + if set.d2.is_empty() { 0 } else { 23 }
        + if set.arc_length.is_empty() { 0 } else { 14 };
    reserve_numbers(out, numbers_in(set), keys * set.len());
    for i in 0..set.len() {
        let range = i * dim..(i + 1) * dim;
        out.extend_from_slice(b"{\"t\":");
        number(out, set.t[i]);
        if let Some(&time) = set.time.get(i) {
            out.extend_from_slice(b",\"time\":");
            number(out, time);
        }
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
