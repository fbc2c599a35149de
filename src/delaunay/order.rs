//! Insertion orders: biased randomized insertion order along a Hilbert curve (BRIO), a
//! plain random permutation, or the input order.

use crate::geometry::{BoundingBox, Point};
use crate::parallel;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};

/// The order in which the incremental construction inserts the points.
///
/// Every order gives a Delaunay triangulation; they differ in speed, and on cocircular
/// inputs in which of the equally valid triangulations comes out (each is deterministic
/// for a given seed).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InsertionOrder {
    /// Biased randomized insertion order (Amenta, Choi & Rote 2003): random rounds of
    /// doubling size, each sorted along a Hilbert curve, so consecutive points are
    /// neighbours and each walk is a few steps. The default.
    Brio {
        /// Seed of the random rounds.
        seed: u64,
    },
    /// A uniformly random permutation: the seeds' randomized incremental construction,
    /// O(n log n) expected with a history-free walk that is slower in practice.
    Random {
        /// Seed of the permutation.
        seed: u64,
    },
    /// The order of the input, as given.
    Input,
}

impl Default for InsertionOrder {
    fn default() -> Self {
        InsertionOrder::Brio { seed: 0x5EED }
    }
}

/// An insertion order, and for every point a walk start: an earlier point near it.
pub(crate) struct Plan {
    /// The input indices in insertion order.
    pub(crate) order: Vec<u32>,
    /// The points in insertion order: `points[k]` is the input's `order[k]`.
    pub(crate) points: Vec<Point>,
    /// `near[k] < k` (for `k ≥ 1`): the insertion position of a point near point `k` that
    /// is inserted before it, where the walk locating point `k` starts.
    pub(crate) near: Vec<u32>,
}

impl Plan {
    /// Each walk starts from the point inserted just before.
    pub(crate) fn following(points: &[Point], order: Vec<u32>) -> Plan {
        let near = (0..order.len() as u32)
            .map(|k| k.saturating_sub(1))
            .collect();
        Plan {
            points: gather(points, &order),
            order,
            near,
        }
    }
}

/// `points[i]` for every `i` of `indices`, in that order.
fn gather(points: &[Point], indices: &[u32]) -> Vec<Point> {
    let mut gathered = vec![[0.0; 2]; indices.len()];
    parallel::fill(&mut gathered, |k| points[indices[k] as usize]);
    gathered
}

impl InsertionOrder {
    /// The input indices in insertion order.
    #[cfg(test)]
    pub(crate) fn permutation(self, points: &[Point]) -> Vec<u32> {
        self.plan(points).order
    }

    /// The insertion order with the walks' starts.
    pub(crate) fn plan(self, points: &[Point]) -> Plan {
        match self {
            InsertionOrder::Input => Plan::following(points, (0..points.len() as u32).collect()),
            InsertionOrder::Random { seed } => {
                let mut order: Vec<u32> = (0..points.len() as u32).collect();
                order.shuffle(&mut StdRng::seed_from_u64(seed));
                Plan::following(points, order)
            }
            InsertionOrder::Brio { seed } => brio(points, seed),
        }
    }
}

/// Rounds are numbered by how early they come; a point joins round `r` with probability
/// 2^-(r+1) (the trailing zeros of a random word), capped here.
const ROUNDS: u32 = 31;
/// Ranges this small are left as they are by the adaptive sort: their order barely changes
/// the walks.
const SORTED_SMALLEST: usize = 16;
/// Hilbert curve order of the fixed grid: 2^16 × 2^16 cells over the bounding box, so a
/// cell's curve index fills the upper half of a `u64` key.
const HILBERT_ORDER: u32 = 16;
const HILBERT_CELLS: f64 = (1u32 << HILBERT_ORDER) as f64;
/// More points in one grid cell than this, and the grid has lost locality (the order
/// inside a cell is arbitrary).
const CROWDED: usize = 32;

/// Biased randomized insertion order: each point draws a round, about half of them the
/// last, a quarter the one before, and so on; rounds go smallest first, and each round
/// follows one Hilbert curve through all the points.
///
/// The curve is first laid on a fixed grid over the bounding box (one sort of packed keys,
/// the fastest); when that grid is crowded (a far outlier or a tight cluster squeezes many
/// points into one cell, whose order would then be arbitrary), the curve is adapted to the
/// points by median splits instead, which keeps its locality at every scale.
///
/// Consecutive points of a round are near along the curve, but not always in the plane:
/// where the curve leaves one quadrant for the next it jumps, and on points along a line or
/// a curve a jump of length `d` crosses about `d` times the sample density of thin
/// triangles. So each point's walk starts from the nearer of its neighbours along the
/// whole curve that are already inserted: the last one before it (of its own round or an
/// earlier one) and the first one after it of an earlier round. One of the two is on the
/// point's side of any jump.
fn brio(points: &[Point], seed: u64) -> Plan {
    let mut rng = StdRng::seed_from_u64(seed);
    let rounds: Vec<u8> = points
        .iter()
        .map(|_| (ROUNDS - rng.next_u64().trailing_zeros().min(ROUNDS)) as u8)
        .collect();
    let curve = grid_curve(points).unwrap_or_else(|| adaptive_curve(points));
    by_rounds(&gather(points, &curve), &curve, &rounds)
}

/// Splits the `curve` (input indices along a Hilbert curve, and their points in that
/// order) into rounds, each in curve order, and picks each point's walk start (see
/// [`brio`]). Everything is read along the curve, none of it gathered from the input
/// again: on shuffled input each such gather would be a cache miss per point.
fn by_rounds(along: &[Point], curve: &[u32], rounds: &[u8]) -> Plan {
    let n = curve.len();
    let mut fill = [0u32; ROUNDS as usize + 2];
    for &r in rounds {
        fill[usize::from(r) + 1] += 1;
    }
    for r in 0..=ROUNDS as usize {
        fill[r + 1] += fill[r];
    }
    // position[g]: the insertion position of the g-th point along the curve.
    let mut position = vec![0u32; n];
    let mut order = vec![0u32; n];
    let mut points = vec![[0.0; 2]; n];
    for (g, &i) in curve.iter().enumerate() {
        let r = usize::from(rounds[i as usize]);
        let k = fill[r] as usize;
        position[g] = fill[r];
        order[k] = i;
        points[k] = along[g];
        fill[r] += 1;
    }
    // before[g]: the last curve position before g of a round no later than g's.
    let mut before = vec![u32::MAX; n];
    let mut last = [u32::MAX; ROUNDS as usize + 1];
    for (g, &i) in curve.iter().enumerate() {
        let r = usize::from(rounds[i as usize]);
        before[g] = last[r];
        last[r..].fill(g as u32);
    }
    let mut near = vec![0u32; n];
    let mut next = [u32::MAX; ROUNDS as usize + 1];
    let distance = |g: u32, h: usize| {
        let (a, b) = (along[g as usize], along[h]);
        (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
    };
    for (g, &i) in curve.iter().enumerate().rev() {
        let r = usize::from(rounds[i as usize]);
        // after: the first curve position after g of a round earlier than g's.
        let after = next[r];
        let start = match (before[g], after) {
            (u32::MAX, u32::MAX) => g as u32,
            (b, u32::MAX) => b,
            (u32::MAX, a) => a,
            (b, a) if distance(a, g) < distance(b, g) => a,
            (b, _) => b,
        };
        near[position[g] as usize] = position[start as usize];
        next[r + 1..].fill(g as u32);
    }
    Plan {
        order,
        points,
        near,
    }
}

/// The points along the Hilbert curve of the fixed grid, by one sort of keys
/// `(curve index, point)`; `None` when some cell holds more than [`CROWDED`] points.
fn grid_curve(points: &[Point]) -> Option<Vec<u32>> {
    let bbox = BoundingBox::of(points)?;
    let [w, h] = bbox.size();
    let side = w.max(h);
    let scale = if side > 0.0 {
        HILBERT_CELLS / side
    } else {
        0.0
    };
    let cell = |v: f64, min: f64| ((v - min) * scale).min(HILBERT_CELLS - 1.0) as u32;
    let mut keys: Vec<u64> = vec![0; points.len()];
    parallel::fill(&mut keys, |i| {
        let p = points[i];
        let curve = hilbert_index(cell(p[0], bbox.min[0]), cell(p[1], bbox.min[1]));
        (u64::from(curve) << 32) | i as u64
    });
    // Keys are distinct (each holds its index), so any sort gives the same order.
    parallel::sort_unstable(&mut keys);
    let crowded = keys
        .windows(CROWDED + 1)
        .any(|w| w[0] >> 32 == w[CROWDED] >> 32);
    (!crowded).then(|| keys.into_iter().map(|k| k as u32).collect())
}

/// The distance along the Hilbert curve of the cell `(x, y)`, `x, y < 2^HILBERT_ORDER`.
///
/// One quadrant digit per level from the top; the orientation of the sub-curve is the
/// parity of two commuting transforms of the remaining bits (swap x and y, complement
/// both), updated without branches, so the loop has no unpredictable jumps.
fn hilbert_index(x: u32, y: u32) -> u32 {
    let (mut d, mut swap, mut flip) = (0u32, 0u32, 0u32);
    for level in (0..HILBERT_ORDER).rev() {
        let (a, b) = (((x >> level) & 1) ^ flip, ((y >> level) & 1) ^ flip);
        let exchange = swap & (a ^ b);
        let (rx, ry) = (a ^ exchange, b ^ exchange);
        d = (d << 2) | ((3 * rx) ^ ry);
        let lower = ry ^ 1; // in a lower quadrant the sub-curve turns
        swap ^= lower;
        flip ^= lower & rx;
    }
    d
}

/// A point with its input index, sorted in place (contiguous, so the median splits read
/// memory in order rather than gathering through indices).
#[derive(Debug, Clone, Copy)]
struct Item {
    point: Point,
    index: u32,
}

/// The points along the adaptive Hilbert curve.
fn adaptive_curve(points: &[Point]) -> Vec<u32> {
    let mut items: Vec<Item> = points
        .iter()
        .zip(0u32..)
        .map(|(&point, index)| Item { point, index })
        .collect();
    hilbert_sort(&mut items, 0, false, false);
    items.iter().map(|item| item.index).collect()
}

/// Sorts `items` along a Hilbert curve adapted to them (CGAL's median policy): split at
/// the median along `axis`, each half at the median along the other axis, and recurse into
/// the four quarters with the orientations that keep the curve continuous. Every level
/// halves the points by count, so the order keeps its locality at every scale: a far
/// outlier or a tight cluster cannot crowd the rest into one cell, as it would on a fixed
/// grid over the bounding box.
fn hilbert_sort(items: &mut [Item], axis: usize, up_x: bool, up_y: bool) {
    if items.len() <= SORTED_SMALLEST {
        return;
    }
    let other = 1 - axis;
    let (low, high) = split(items, axis, up_x);
    let (q0, q1) = split(low, other, up_y);
    let (q2, q3) = split(high, other, !up_y);
    // The quarters are disjoint: sorting them side by side changes nothing.
    let (low, high) = (q0.len() + q1.len(), q2.len() + q3.len());
    parallel::join(
        low + high,
        || {
            parallel::join(
                low,
                || hilbert_sort(q0, other, up_y, up_x),
                || hilbert_sort(q1, axis, up_x, up_y),
            )
        },
        || {
            parallel::join(
                high,
                || hilbert_sort(q2, axis, up_x, up_y),
                || hilbert_sort(q3, other, !up_y, !up_x),
            )
        },
    );
}

/// Partitions `items` at their median along `axis` (ascending if `up`) into the halves
/// before and from the median.
fn split(items: &mut [Item], axis: usize, up: bool) -> (&mut [Item], &mut [Item]) {
    let middle = items.len() / 2;
    if middle > 0 {
        items.select_nth_unstable_by(middle, |a, b| {
            // Ties go by the other coordinate: points on one line parallel to an axis
            // then split into two intervals, not two interleaved halves.
            let order = a.point[axis]
                .total_cmp(&b.point[axis])
                .then(a.point[1 - axis].total_cmp(&b.point[1 - axis]));
            if up { order } else { order.reverse() }
        });
    }
    items.split_at_mut(middle)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On a grid the adaptive curve walks between near cells: ranges of at most
    /// `SORTED_SMALLEST` points (4 × 4 cells) are left in any order, so steps stay within
    /// two such blocks, and on average are short.
    #[test]
    fn a_grid_is_walked_between_near_cells() {
        let side = 64;
        let points: Vec<Point> = (0..side * side)
            .map(|i| [(i % side) as f64, (i / side) as f64])
            .collect();
        let curve: Vec<Point> = adaptive_curve(&points)
            .iter()
            .map(|&i| points[i as usize])
            .collect();
        let steps: Vec<f64> = curve
            .windows(2)
            .map(|w| (w[0][0] - w[1][0]).abs().max((w[0][1] - w[1][1]).abs()))
            .collect();
        let longest = steps.iter().copied().fold(0.0, f64::max);
        let mean = steps.iter().sum::<f64>() / steps.len() as f64;
        assert!(
            longest <= 7.0 && mean < 2.5,
            "longest {longest}, mean {mean}"
        );
        // A shuffled order, for contrast, jumps across the grid.
        let shuffled = InsertionOrder::Random { seed: 1 }.permutation(&points);
        let jump = shuffled
            .windows(2)
            .map(|w| (points[w[0] as usize][0] - points[w[1] as usize][0]).abs())
            .sum::<f64>();
        assert!(jump / steps.len() as f64 > 10.0);
    }

    /// Consecutive cells along the fixed grid's curve are grid neighbours, and every cell is
    /// visited once.
    #[test]
    fn hilbert_curve_is_continuous_and_bijective() {
        let shift = HILBERT_ORDER - 3; // an 8 × 8 grid of coarse cells
        let mut cells = vec![None; 64];
        for cx in 0..8u32 {
            for cy in 0..8u32 {
                let d = hilbert_index(cx << shift, cy << shift) >> (2 * shift);
                assert!(cells[d as usize].is_none());
                cells[d as usize] = Some((cx, cy));
            }
        }
        let cells: Vec<(u32, u32)> = cells.into_iter().map(Option::unwrap).collect();
        for w in cells.windows(2) {
            assert_eq!(
                w[0].0.abs_diff(w[1].0) + w[0].1.abs_diff(w[1].1),
                1,
                "{:?} -> {:?}",
                w[0],
                w[1]
            );
        }
    }

    /// Spread-out points take the fixed grid; a far outlier crowds it, and the adaptive
    /// curve takes over.
    #[test]
    fn a_crowded_grid_falls_back_to_the_adaptive_curve() {
        let mut points: Vec<Point> = (0..4096)
            .map(|i| [(i % 64) as f64, (i / 64) as f64])
            .collect();
        assert!(grid_curve(&points).is_some());
        points.push([1e12, -1e12]);
        assert!(grid_curve(&points).is_none());
    }

    /// One far outlier or a tight cluster must not crowd the other points together in the
    /// order (as a fixed grid over the bounding box would).
    #[test]
    fn outliers_and_clusters_keep_the_order_local() {
        let mut points: Vec<Point> = (0..4096)
            .map(|i| [(i % 64) as f64, (i / 64) as f64])
            .collect();
        points.push([1e12, -1e12]);
        points.extend(
            (0..1000).map(|i| [30.5 + 1e-9 * (i % 31) as f64, 30.5 + 1e-9 * (i / 31) as f64]),
        );
        let order = InsertionOrder::default().permutation(&points);
        let grid_steps: Vec<f64> = order
            .windows(2)
            .filter(|w| w.iter().all(|&i| (i as usize) < 4096))
            .map(|w| {
                let (a, b) = (points[w[0] as usize], points[w[1] as usize]);
                (a[0] - b[0]).abs().max((a[1] - b[1]).abs())
            })
            .collect();
        let mean = grid_steps.iter().sum::<f64>() / grid_steps.len() as f64;
        assert!(mean < 8.0, "mean step {mean}");
    }

    /// Every walk starts from a point inserted before, and on a curve sample from a near
    /// one: nearer than the point inserted just before, which sits across the curve's
    /// jumps between quadrants.
    #[test]
    fn walks_start_from_near_earlier_points() {
        let n = 20_000;
        let points: Vec<Point> = (0..n)
            .map(|i| {
                let a = (i as f64 * 0.618_033_988_75).fract() * std::f64::consts::TAU;
                [a.cos(), a.sin()]
            })
            .collect();
        let plan = InsertionOrder::default().plan(&points);
        assert!(plan.near.iter().skip(1).zip(1u32..).all(|(&s, k)| s < k));
        // Medians: the early, sparse rounds are far apart whatever the start.
        let median = |start: &dyn Fn(usize) -> usize| {
            let mut d: Vec<f64> = (1..n)
                .map(|k| {
                    let (a, b) = (plan.order[k], plan.order[start(k)]);
                    let (a, b) = (points[a as usize], points[b as usize]);
                    (a[0] - b[0]).hypot(a[1] - b[1])
                })
                .collect();
            d.sort_by(f64::total_cmp);
            d[d.len() / 2]
        };
        let spacing = std::f64::consts::TAU / n as f64;
        let near = median(&|k| plan.near[k] as usize);
        let previous = median(&|k| k - 1);
        assert!(near < 4.0 * spacing, "near {near}, spacing {spacing}");
        assert!(near < previous / 2.0, "near {near}, previous {previous}");
    }

    #[test]
    fn orders_are_permutations_and_seeded() {
        let points: Vec<Point> = (0..1000)
            .map(|i| [(i * 7 % 31) as f64, (i * 13 % 17) as f64])
            .collect();
        for order in [
            InsertionOrder::Input,
            InsertionOrder::Random { seed: 3 },
            InsertionOrder::Brio { seed: 3 },
        ] {
            let mut p = order.permutation(&points);
            assert_eq!(p, order.permutation(&points));
            p.sort_unstable();
            assert!(p.iter().enumerate().all(|(i, &j)| i as u32 == j));
        }
        assert_ne!(
            InsertionOrder::Brio { seed: 1 }.permutation(&points),
            InsertionOrder::Brio { seed: 2 }.permutation(&points)
        );
    }
}
