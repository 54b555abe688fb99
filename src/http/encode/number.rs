//! Numbers as the answers write them: shortest round trip, as serde_json
//! does, into a byte buffer.

use crate::curve::sampling::SampleSet;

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
pub(super) fn numbers_in(set: &SampleSet) -> usize {
    set.t.len()
        + set.time.len()
        + set.values.len()
        + set.d1.len()
        + set.d2.len()
        + set.arc_length.len()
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
/// fixed-size copies instead of a call to `memcpy`, which is slow for so
/// few bytes (docs/performance.md).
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
/// first of them is copied: a copy made the moment zmij has written its
/// number waits on zmij's stores, and formatting ahead hides that wait
/// (docs/performance.md).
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
