//! Work split over the machine's cores with the `parallel` feature (rayon), done in one
//! thread without it. Every helper gives the same result either way: sorts are of totally
//! ordered keys, fills write each slot from its own index, and joins run independent
//! halves of a recursion.

use std::cmp::Ordering;

/// Below this many items a split costs more than it saves.
#[cfg(feature = "parallel")]
const SMALLEST_SPLIT: usize = 1 << 14;

/// Sorts `items` (their order must be total: equal items are indistinguishable).
pub(crate) fn sort_unstable<T: Ord + Send>(items: &mut [T]) {
    #[cfg(feature = "parallel")]
    if items.len() >= SMALLEST_SPLIT {
        use rayon::slice::ParallelSliceMut;
        return items.par_sort_unstable();
    }
    items.sort_unstable();
}

/// Sorts `items` by `order`, which must be total on them (no two different items equal),
/// so the result does not depend on how the work was split.
pub(crate) fn sort_unstable_by<T: Send>(
    items: &mut [T],
    order: impl Fn(&T, &T) -> Ordering + Sync,
) {
    #[cfg(feature = "parallel")]
    if items.len() >= SMALLEST_SPLIT {
        use rayon::slice::ParallelSliceMut;
        return items.par_sort_unstable_by(order);
    }
    items.sort_unstable_by(order);
}

/// Sets every `slots[i]` to `value(i)`.
pub(crate) fn fill<T: Send>(slots: &mut [T], value: impl Fn(usize) -> T + Sync) {
    #[cfg(feature = "parallel")]
    if slots.len() >= SMALLEST_SPLIT {
        use rayon::iter::{IndexedParallelIterator, IntoParallelRefMutIterator, ParallelIterator};
        return slots
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, slot)| *slot = value(i));
    }
    for (i, slot) in slots.iter_mut().enumerate() {
        *slot = value(i);
    }
}

/// `keep(i)` for every `i` in `0..n` that gives one, in the order of `i`.
pub(crate) fn filter_map<T: Send>(n: usize, keep: impl Fn(usize) -> Option<T> + Sync) -> Vec<T> {
    #[cfg(feature = "parallel")]
    if n >= SMALLEST_SPLIT {
        use rayon::iter::{IntoParallelIterator, ParallelIterator};
        return (0..n).into_par_iter().filter_map(&keep).collect();
    }
    (0..n).filter_map(keep).collect()
}

/// `value(scratch, item)` for every item, in order; each thread makes its own scratch
/// space with `scratch`, and `value` must not depend on what an earlier item left in it.
pub(crate) fn map_with<I: Sync, S, T: Send>(
    items: &[I],
    scratch: impl Fn() -> S + Sync + Send,
    value: impl Fn(&mut S, &I) -> T + Sync + Send,
) -> Vec<T> {
    #[cfg(feature = "parallel")]
    if items.len() >= SMALLEST_SPLIT {
        use rayon::iter::{IntoParallelRefIterator, ParallelIterator};
        return items.par_iter().map_init(&scratch, &value).collect();
    }
    let mut space = scratch();
    items.iter().map(|item| value(&mut space, item)).collect()
}

/// `work(range)` for the consecutive ranges of `0..n` of `size` items each (the last one
/// shorter), in order; the ranges run on all threads when `n` is worth it.
pub(crate) fn map_ranges<T: Send>(
    n: usize,
    size: usize,
    work: impl Fn(std::ops::Range<usize>) -> T + Sync + Send,
) -> Vec<T> {
    let size = size.max(1);
    let range = |k: usize| k * size..((k + 1) * size).min(n);
    let count = n.div_ceil(size);
    #[cfg(feature = "parallel")]
    if n >= SMALLEST_SPLIT {
        use rayon::iter::{IntoParallelIterator, ParallelIterator};
        return (0..count).into_par_iter().map(|k| work(range(k))).collect();
    }
    (0..count).map(|k| work(range(k))).collect()
}

/// Runs `a` and `b`, at the same time when `size` (the work's item count) is worth it.
pub(crate) fn join(size: usize, a: impl FnOnce() + Send, b: impl FnOnce() + Send) {
    #[cfg(feature = "parallel")]
    if size >= SMALLEST_SPLIT {
        rayon::join(a, b);
        return;
    }
    let _ = size;
    a();
    b();
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Large enough to split: the helpers agree with their one-thread meaning.
    #[test]
    fn helpers_match_their_sequential_meaning() {
        let n = 100_000;
        let key = |i: usize| (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 7;
        let mut keys: Vec<u64> = (0..n).map(key).collect();
        let mut expected = keys.clone();
        expected.sort_unstable();
        sort_unstable(&mut keys);
        assert_eq!(keys, expected);
        sort_unstable_by(&mut keys, |a, b| b.cmp(a));
        expected.reverse();
        assert_eq!(keys, expected);

        let mut slots = vec![0u64; n];
        fill(&mut slots, key);
        assert!(slots.iter().enumerate().all(|(i, &v)| v == key(i)));

        let odd = filter_map(n, |i| (key(i) % 2 == 1).then_some(i));
        assert_eq!(odd, (0..n).filter(|&i| key(i) % 2 == 1).collect::<Vec<_>>());

        let lengths = map_with(&slots, Vec::new, |digits: &mut Vec<u8>, &v| {
            digits.clear();
            digits.extend(v.to_string().bytes());
            digits.len()
        });
        assert!(
            lengths
                .iter()
                .zip(&slots)
                .all(|(&l, v)| l == v.to_string().len())
        );

        let sums = map_ranges(n, 999, |r| r.map(key).max());
        assert_eq!(sums.len(), n.div_ceil(999));
        assert!(
            sums.iter()
                .enumerate()
                .all(|(k, &s)| { s == (k * 999..((k + 1) * 999).min(n)).map(key).max() })
        );

        let (mut left, mut right) = (Vec::new(), Vec::new());
        join(n, || left.push(1), || right.push(2));
        assert_eq!((left, right), (vec![1], vec![2]));
    }
}
