//! The one interval search of the crate: which of a sorted run of starts
//! (segment breaks, key times, arc-length leaves) a parameter falls in.

/// The index of the last of `starts` (sorted, not empty) that is `<= x`,
/// or 0 when none is: the interval `[starts[i], starts[i + 1])` that holds
/// `x`, the first for `x` before it and the last for `x` past it. A binary
/// search.
pub fn interval(starts: &[f64], x: f64) -> usize {
    starts[1..].partition_point(|&s| s <= x)
}

/// [`interval`] over `items` (not empty) by their `key`, from `cursor`
/// (left where the last search ended): for increasing `x` a few steps
/// forward, which is all that sorted input needs, then a binary search of
/// the rest; for `x` before the cursor a binary search of what is before.
pub fn locate<T>(items: &[T], key: impl Fn(&T) -> f64, x: f64, cursor: &mut usize) -> usize {
    let last = items.len() - 1;
    let mut i = (*cursor).min(last);
    if key(&items[i]) <= x {
        let mut steps = 0;
        while i < last && key(&items[i + 1]) <= x {
            i += 1;
            steps += 1;
            if steps == 8 {
                i += items[i + 1..].partition_point(|l| key(l) <= x);
                break;
            }
        }
    } else {
        i = items[..i]
            .partition_point(|l| key(l) <= x)
            .saturating_sub(1);
    }
    *cursor = i;
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    const STARTS: [f64; 5] = [0.0, 1.0, 1.0, 2.5, 4.0];

    /// The last start at or below x, by counting: what both searches give.
    fn by_count(x: f64) -> usize {
        STARTS.iter().rposition(|&s| s <= x).unwrap_or(0)
    }

    #[test]
    fn interval_is_the_last_start_at_or_below() {
        for x in [-1.0, 0.0, 0.5, 1.0, 2.0, 2.5, 3.9, 4.0, 9.0] {
            assert_eq!(interval(&STARTS, x), by_count(x), "x = {x}");
        }
        // A repeated start: x at it is in the later of the two intervals.
        assert_eq!(interval(&STARTS, 1.0), 2);
        assert_eq!(interval(&[3.0], 7.0), 0);
    }

    /// From any cursor, forward, backward and in jumps past the eight
    /// linear steps, the cursor agrees with the plain search.
    #[test]
    fn locate_agrees_with_interval_from_any_cursor() {
        let starts: Vec<f64> = (0..40).map(|i| i as f64 * 0.5).collect();
        let xs = [-3.0, 0.0, 0.2, 0.7, 7.3, 7.2, 19.6, 25.0, 1.1, 12.0, 12.0];
        for from in 0..starts.len() + 3 {
            let mut cursor = from;
            for &x in &xs {
                let want = starts.iter().rposition(|&s| s <= x).unwrap_or(0);
                assert_eq!(locate(&starts, |&s| s, x, &mut cursor), want, "x = {x}");
                assert_eq!(cursor, want);
            }
        }
    }
}
