//! Regions bounded by rings under the even–odd rule: point containment, horizontal
//! cross-sections, and the polygons with holes they form.

use crate::geometry::{BoundingBox, Point, Polygon, polygon::signed_area};

/// A set of closed rings; a point is inside when a ray from it crosses them an odd number
/// of times. The bounding box is cut into horizontal bands, and the edges are kept in a
/// segment tree over the bands: an edge is held by the O(log bands) nodes that cover the
/// bands it crosses from bottom to top, and by the leaves of the (at most two) bands it
/// only enters. The edges of a node all cross its whole height; when they do not cross
/// each other there, they are sorted left to right and a point counts the ones right of
/// it by binary search. So building takes O(edges · log² edges), and a containment query
/// O(log² edges) plus the edges ending in its band, even when every horizontal line
/// crosses every edge (a comb of tall teeth).
#[derive(Debug, Clone)]
pub struct EvenOdd {
    rings: Vec<Vec<Point>>,
    edges: Vec<[Point; 2]>,
    bbox: BoundingBox,
    band_height: f64,
    /// How many bands: a power of two.
    band_count: usize,
    /// Node `k` of the tree (`1..2 · band_count`; leaves from `band_count`) holds the
    /// edges `node_edges[node_start[k]..node_start[k + 1]]`, which cross its whole height;
    /// sorted left to right when `ordered[k]`.
    node_start: Vec<u32>,
    node_edges: Vec<u32>,
    ordered: Vec<bool>,
    /// Band `b` holds the edges `band_edges[band_start[b]..band_start[b + 1]]` that end
    /// inside it.
    band_start: Vec<u32>,
    band_edges: Vec<u32>,
}

/// Lists of edge indices by slot, built by counting first (`slots` slots).
fn bucketed(slots: usize, each: impl Fn(&mut dyn FnMut(usize, u32))) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; slots + 1];
    each(&mut |slot, _| start[slot + 1] += 1);
    for k in 1..start.len() {
        start[k] += start[k - 1];
    }
    let mut filled = start.clone();
    let mut items = vec![0u32; start[slots] as usize];
    each(&mut |slot, edge| {
        items[filled[slot] as usize] = edge;
        filled[slot] += 1;
    });
    (start, items)
}

/// The x where edge `[a, b]` crosses the horizontal line at `y`.
fn x_at([a, b]: [Point; 2], y: f64) -> f64 {
    let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
    lo[0] + (y - lo[1]) / (hi[1] - lo[1]) * (hi[0] - lo[0])
}

impl EvenOdd {
    /// The region bounded by `rings`.
    ///
    /// # Example
    /// ```
    /// use outliner::synth::region::EvenOdd;
    /// let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    /// let hole = vec![[1.0, 1.0], [3.0, 1.0], [3.0, 3.0], [1.0, 3.0]];
    /// let region = EvenOdd::new(vec![outer, hole]);
    /// assert!(region.contains([0.5, 2.0]) && !region.contains([2.0, 2.0]));
    /// assert_eq!(region.cross_section(2.0), vec![[0.0, 1.0], [3.0, 4.0]]);
    /// assert_eq!(region.polygons().len(), 1);
    /// ```
    pub fn new(rings: Vec<Vec<Point>>) -> EvenOdd {
        let edges: Vec<[Point; 2]> = rings
            .iter()
            .flat_map(|ring| {
                ring.iter()
                    .zip(ring.iter().cycle().skip(1))
                    .map(|(&a, &b)| [a, b])
            })
            .filter(|[a, b]| a[1] != b[1])
            .collect();
        let all: Vec<Point> = rings.iter().flatten().copied().collect();
        let bbox = BoundingBox::of(&all).unwrap_or(BoundingBox {
            min: [0.0, 0.0],
            max: [0.0, 0.0],
        });
        let band_count = (edges.len() / 4).clamp(1, 1 << 16).next_power_of_two();
        let band_height = (bbox.size()[1] / band_count as f64).max(f64::MIN_POSITIVE);
        let band = |y: f64| (((y - bbox.min[1]) / band_height) as usize).min(band_count - 1);
        let floor = |b: usize| bbox.min[1] + b as f64 * band_height;
        // A margin so that a query rounded into a band is still inside every edge that
        // crosses the band from bottom to top.
        let margin = band_height * 1e-9;
        // For each edge: the bands it enters (lo..=hi) and those it crosses whole, bottom to
        // top (whole.0..whole.1, maybe none).
        let spans: Vec<((usize, usize), (usize, usize))> = edges
            .iter()
            .map(|[a, b]| {
                let (y0, y1) = (a[1].min(b[1]), a[1].max(b[1]));
                let (lo, hi) = (band(y0), band(y1));
                let first = if y0 <= floor(lo) - margin { lo } else { lo + 1 };
                let end = if y1 >= floor(hi + 1) + margin {
                    hi + 1
                } else {
                    hi
                };
                ((lo, hi), (first, end))
            })
            .collect();
        // The canonical nodes covering bands lo..=hi.
        let cover = |lo: usize, hi: usize, visit: &mut dyn FnMut(usize)| {
            let (mut l, mut r) = (lo + band_count, hi + band_count + 1);
            while l < r {
                if l & 1 == 1 {
                    visit(l);
                    l += 1;
                }
                if r & 1 == 1 {
                    r -= 1;
                    visit(r);
                }
                l >>= 1;
                r >>= 1;
            }
        };
        let (node_start, mut node_edges) = bucketed(2 * band_count, |put| {
            for (i, &(_, (first, end))) in spans.iter().enumerate() {
                if first < end {
                    cover(first, end - 1, &mut |k| put(k, i as u32));
                }
            }
        });
        let (band_start, band_edges) = bucketed(band_count, |put| {
            for (i, &((lo, hi), whole)) in spans.iter().enumerate() {
                let entered = |b: usize| !(whole.0..whole.1).contains(&b);
                if entered(lo) {
                    put(lo, i as u32);
                }
                if hi != lo && entered(hi) {
                    put(hi, i as u32);
                }
            }
        });
        // Sort each node's edges by their x at its bottom (then top); they are in order at
        // every height of the node when the tops are then in order too.
        let mut ordered = vec![false; 2 * band_count];
        for (k, flag) in ordered.iter_mut().enumerate().skip(1) {
            let held = &mut node_edges[node_start[k] as usize..node_start[k + 1] as usize];
            let level = k.ilog2();
            let width = band_count >> level;
            let first = (k - (1 << level)) * width;
            let (bottom, top) = (floor(first), floor(first + width));
            let key = |&i: &u32| {
                (
                    x_at(edges[i as usize], bottom),
                    x_at(edges[i as usize], top),
                )
            };
            held.sort_by(|a, b| {
                let (ka, kb) = (key(a), key(b));
                ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
            });
            *flag = held.windows(2).all(|w| key(&w[0]).1 <= key(&w[1]).1);
        }
        EvenOdd {
            rings,
            edges,
            bbox,
            band_height,
            band_count,
            node_start,
            node_edges,
            ordered,
            band_start,
            band_edges,
        }
    }

    /// The rings.
    pub fn rings(&self) -> &[Vec<Point>] {
        &self.rings
    }

    /// The bounding box of the rings.
    pub fn bbox(&self) -> BoundingBox {
        self.bbox
    }

    /// The band of `y`, if the line at `y` meets the box of the edges.
    fn band_of(&self, y: f64) -> Option<usize> {
        if self.edges.is_empty() || !(self.bbox.min[1] <= y && y <= self.bbox.max[1]) {
            return None;
        }
        Some((((y - self.bbox.min[1]) / self.band_height) as usize).min(self.band_count - 1))
    }

    /// The edges of tree node `k`.
    fn held(&self, k: usize) -> &[u32] {
        &self.node_edges[self.node_start[k] as usize..self.node_start[k + 1] as usize]
    }

    /// Calls `visit` with the x of every crossing of the horizontal line at `y` with the
    /// rings, in no order. Edges count on the half-open interval `[y_low, y_high)`, so
    /// vertices are not counted twice.
    fn each_crossing(&self, y: f64, mut visit: impl FnMut(f64)) {
        let Some(band) = self.band_of(y) else {
            return;
        };
        let ending =
            &self.band_edges[self.band_start[band] as usize..self.band_start[band + 1] as usize];
        let mut node = band + self.band_count;
        let nodes = std::iter::from_fn(|| {
            let k = node;
            node >>= 1;
            (k >= 1).then(|| self.held(k))
        });
        for &i in ending.iter().chain(nodes.flatten()) {
            let [a, b] = self.edges[i as usize];
            if a[1].min(b[1]) <= y && y < a[1].max(b[1]) {
                visit(x_at([a, b], y));
            }
        }
    }

    /// The x coordinates where the horizontal line at `y` crosses the rings, sorted.
    fn crossings(&self, y: f64) -> Vec<f64> {
        let mut xs = Vec::new();
        self.each_crossing(y, |x| xs.push(x));
        xs.sort_by(f64::total_cmp);
        xs
    }

    /// Whether `p` is inside.
    pub fn contains(&self, p: Point) -> bool {
        let y = p[1];
        let Some(band) = self.band_of(y) else {
            return false;
        };
        let mut right = 0usize;
        let crossing = |i: u32| {
            let [a, b] = self.edges[i as usize];
            a[1].min(b[1]) <= y && y < a[1].max(b[1]) && x_at([a, b], y) > p[0]
        };
        let ending =
            &self.band_edges[self.band_start[band] as usize..self.band_start[band + 1] as usize];
        right += ending.iter().filter(|&&i| crossing(i)).count();
        let mut k = band + self.band_count;
        while k >= 1 {
            let held = self.held(k);
            right += if self.ordered[k] {
                // Every edge here crosses the line, left to right: count those right of p.
                held.len() - held.partition_point(|&i| x_at(self.edges[i as usize], y) <= p[0])
            } else {
                held.iter().filter(|&&i| crossing(i)).count()
            };
            k >>= 1;
        }
        right % 2 == 1
    }

    /// The inside of the horizontal line at `y`, as sorted disjoint `[x_from, x_to]`
    /// intervals.
    pub fn cross_section(&self, y: f64) -> Vec<[f64; 2]> {
        self.crossings(y)
            .chunks_exact(2)
            .map(|c| [c[0], c[1]])
            .collect()
    }

    /// The enclosed area: each ring's area counted with the sign of its nesting depth.
    pub fn area(&self) -> f64 {
        self.polygons().iter().map(Polygon::area).sum()
    }

    /// The polygons with holes the rings form: a ring inside an even number of others is
    /// an exterior (made counter-clockwise), inside an odd number a hole (clockwise) of the
    /// innermost exterior around it. Assumes the rings do not cross.
    pub fn polygons(&self) -> Vec<Polygon> {
        // Each ring's own region, made once; a point outside a ring's box is not inside it.
        let alone: Vec<EvenOdd> = self
            .rings
            .iter()
            .map(|ring| EvenOdd::new(vec![ring.clone()]))
            .collect();
        let inside = |inner: &[Point], outer: &EvenOdd| {
            let p = inner[0];
            let b = outer.bbox;
            b.min[0] <= p[0] && p[0] <= b.max[0] && b.min[1] <= p[1] && outer.contains(p)
        };
        let n = self.rings.len();
        let containers: Vec<Vec<usize>> = (0..n)
            .map(|i| {
                (0..n)
                    .filter(|&j| {
                        j != i && !self.rings[i].is_empty() && inside(&self.rings[i], &alone[j])
                    })
                    .collect()
            })
            .collect();
        let oriented = |ring: &[Point], ccw: bool| {
            let mut ring = ring.to_vec();
            if (signed_area(&ring) > 0.0) != ccw {
                ring.reverse();
            }
            ring
        };
        let mut polygons: Vec<(usize, Polygon)> = (0..n)
            .filter(|&i| containers[i].len().is_multiple_of(2))
            .map(|i| {
                (
                    i,
                    Polygon {
                        exterior: oriented(&self.rings[i], true),
                        holes: Vec::new(),
                    },
                )
            })
            .collect();
        for i in (0..n).filter(|&i| containers[i].len() % 2 == 1) {
            let depth = containers[i].len();
            let parent = containers[i]
                .iter()
                .copied()
                .find(|&j| containers[j].len() == depth - 1);
            if let Some(slot) = parent.and_then(|j| polygons.iter_mut().find(|(k, _)| *k == j)) {
                slot.1.holes.push(oriented(&self.rings[i], false));
            }
        }
        polygons.into_iter().map(|(_, p)| p).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A zigzag ring of `n` full-height edges: the case that cost O(edges × bands).
    fn zigzag(n: usize) -> Vec<Point> {
        let mut ring: Vec<Point> = (0..n)
            .map(|i| [i as f64, if i % 2 == 0 { 0.0 } else { 100.0 }])
            .collect();
        ring.push([n as f64, -1.0]);
        ring.push([0.0, -1.0]);
        ring
    }

    #[test]
    fn crossings_match_a_scan_of_every_edge() {
        let ring = zigzag(101);
        let region = EvenOdd::new(vec![ring.clone()]);
        for k in 0..400 {
            let y = -1.5 + k as f64 * 0.26;
            let mut expected: Vec<f64> = ring
                .iter()
                .zip(ring.iter().cycle().skip(1))
                .filter(|(a, b)| a[1] != b[1])
                .filter_map(|(a, b)| {
                    let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
                    (lo[1] <= y && y < hi[1])
                        .then(|| lo[0] + (y - lo[1]) / (hi[1] - lo[1]) * (hi[0] - lo[0]))
                })
                .collect();
            expected.sort_by(f64::total_cmp);
            assert_eq!(region.crossings(y), expected, "y = {y}");
        }
    }

    #[test]
    fn long_edges_are_stored_a_logarithmic_number_of_times() {
        let region = EvenOdd::new(vec![zigzag(80_000)]);
        let depth = region.band_count.trailing_zeros() as usize + 1;
        assert!(region.band_count > 1 << 13);
        assert!(
            region.node_edges.len() <= region.edges.len() * 2 * depth,
            "{} references to {} edges",
            region.node_edges.len(),
            region.edges.len()
        );
        assert!(region.contains([1.0, 95.0]) && !region.contains([2.0, 95.0]));
    }

    /// Whether `p` is inside `rings` by a scan of every edge.
    fn scanned(rings: &[Vec<Point>], p: Point) -> bool {
        let crossings = rings
            .iter()
            .flat_map(|ring| ring.iter().zip(ring.iter().cycle().skip(1)))
            .filter(|(a, b)| {
                let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
                lo[1] <= p[1] && p[1] < hi[1] && x_at([**a, **b], p[1]) > p[0]
            })
            .count();
        crossings % 2 == 1
    }

    #[test]
    fn containment_matches_a_scan_of_every_edge() {
        // A comb (every line crosses every tooth), a pentagram (edges that cross, so its
        // nodes cannot be ordered), and a ring with a hole.
        let star: Vec<Point> = (0..5)
            .map(|k| {
                let t = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
                [t.cos() * 10.0, t.sin() * 10.0]
            })
            .collect();
        let square = |r: f64| vec![[-r, -r], [r, -r], [r, r], [-r, r]];
        for rings in [
            vec![zigzag(2001)],
            vec![star],
            vec![square(10.0), square(3.0)],
        ] {
            let region = EvenOdd::new(rings.clone());
            let bbox = region.bbox();
            let mut seed = 12345u64;
            let mut unit = || {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 11) as f64 / (1u64 << 53) as f64
            };
            for _ in 0..4000 {
                let p = [
                    bbox.min[0] - 1.0 + unit() * (bbox.size()[0] + 2.0),
                    bbox.min[1] - 1.0 + unit() * (bbox.size()[1] + 2.0),
                ];
                assert_eq!(region.contains(p), scanned(&rings, p), "{p:?}");
            }
        }
    }

    #[test]
    fn a_comb_is_answered_by_binary_search() {
        let region = EvenOdd::new(vec![zigzag(80_000)]);
        // The teeth do not cross: every node holds its edges in order, and a query in a
        // middle band counts them by binary search in O(log bands) nodes.
        assert!((1..2 * region.band_count).all(|k| region.ordered[k]));
        let biggest = (1..2 * region.band_count)
            .map(|k| region.held(k).len())
            .max();
        assert!(biggest >= Some(40_000), "{biggest:?}");
        let partial =
            region.band_start[region.band_count / 2 + 1] - region.band_start[region.band_count / 2];
        assert_eq!(partial, 0);
    }
}
