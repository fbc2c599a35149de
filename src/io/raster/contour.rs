//! Marching squares: the outline of an image's foreground at a grey level, with sub-pixel
//! vertices, as polygons with holes.
//!
//! The pixel centres are the grid (pixel (column, row) at `(column, height − 1 − row)`,
//! y up, as everywhere in [`raster`](super)). Each pixel gets the signed value
//! `f = luma − level` (or `level − luma` when the dark side is the foreground), so the
//! foreground is `f > 0`. Along every grid edge whose two pixels lie on different sides,
//! the outline crosses where the linear interpolation of `f` is zero: on an anti-aliased or
//! scanned edge that is the true edge to a fraction of a pixel, on a two-valued mask it is
//! the middle between the two pixels. The image is surrounded by background, so a shape
//! touching the border closes there, half a pixel outside the border pixels' centres.
//!
//! A cell whose diagonal corners are foreground and the other two background (a saddle)
//! joins its foreground corners when the mean of its four values is foreground, and keeps
//! them apart otherwise: on a two-valued mask, foreground pixels that touch only at a corner
//! are separate regions, as in a regularized α-shape of the pixel centres.
//!
//! Each cell's pieces of outline are oriented with the foreground on their left, so linked
//! together they make rings that are counter-clockwise around foreground (exteriors) and
//! clockwise around background (holes). Rings are simple and never touch one another;
//! each hole goes into the smallest exterior around it (an exact point-in-ring test).
//!
//! # Complexity
//! One pass over the pixels to count the crossings (so a result over the budget is refused
//! before anything is allocated), one to trace them; memory is two rows of the image plus
//! the vertices. Nesting costs the point-in-ring tests of each hole against the exteriors
//! whose bounding box holds it.
//!
//! # Example
//! ```
//! use outliner::io::{budget::PointBudget, raster::{Luma, contour::trace}};
//! // A 4 × 4 bright square with a dark 2 × 2 hole, on a dark 6 × 6 ground.
//! let mut image = Luma::new(6, 6, vec![0; 36]);
//! for row in 1..5 {
//!     for col in 1..5 {
//!         let hole = (2..4).contains(&row) && (2..4).contains(&col);
//!         image.pixels[row * 6 + col] = if hole { 0 } else { 255 };
//!     }
//! }
//! let polygons = trace(&image, 127.5, true, PointBudget::default())?;
//! assert_eq!(polygons.len(), 1);
//! assert_eq!(polygons[0].holes.len(), 1);
//! // The outline runs between the pixels: the exterior is the 4 × 4 square's pixel edges
//! // with its corners cut, 16 − 4 · 0.125, less the hole: 1 + 4 · 0.5 + 4 · 0.125.
//! assert!((polygons[0].area() - (15.5 - 3.5)).abs() < 0.05);
//! # Ok::<(), outliner::io::raster::contour::ContourError>(())
//! ```

use crate::geometry::{Orientation, Point, Polygon, orientation, polygon::signed_area};
use std::cmp::Ordering;

use super::Luma;
use crate::io::budget::{BudgetError, PointBudget};

/// Why an image could not be traced.
///
/// ```
/// use outliner::io::budget::PointBudget;
/// use outliner::io::raster::{Luma, contour::{trace, ContourError}};
/// let board = Luma::new(4, 4, (0..16).map(|i| if (i + i / 4) % 2 == 0 { 255 } else { 0 }).collect());
/// let err = trace(&board, 127.5, true, PointBudget::new(10)).unwrap_err();
/// let ContourError::Budget(over) = err else { panic!() };
/// assert_eq!((over.input.as_str(), over.count, over.max), ("the outline", 32, 10));
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ContourError {
    /// The outline would have more vertices than the point budget allows.
    #[error(transparent)]
    Budget(#[from] BudgetError),
    /// The image has no pixels, or a pixel buffer that does not match its size.
    #[error("the image is {width} × {height} pixels with {len} values")]
    Shape {
        /// The width.
        width: usize,
        /// The height.
        height: usize,
        /// How many values there are.
        len: usize,
    },
}

/// How far below zero a value exactly at the level is pushed, so that no outline vertex
/// falls on a pixel centre (a 64th of a grey level: below any difference between lumas).
const AT_LEVEL: f64 = 1.0 / 64.0;

/// The outline of the foreground of `image` at `level` as polygons with holes, largest
/// first (see the [module](self) documentation). `bright` makes the foreground the pixels
/// brighter than `level`; otherwise it is those darker than it (at the level counts as
/// background either way).
///
/// # Errors
/// [`ContourError::Budget`] when the outline has more vertices than `budget` allows
/// (counted before they are allocated); [`ContourError::Shape`] for an image
/// without pixels or whose pixel buffer does not match its size.
pub fn trace(
    image: &Luma,
    level: f64,
    bright: bool,
    budget: PointBudget,
) -> Result<Vec<Polygon>, ContourError> {
    let (w, h) = (image.width, image.height);
    if w == 0 || h == 0 || w.checked_mul(h) != Some(image.pixels.len()) {
        return Err(ContourError::Shape {
            width: w,
            height: h,
            len: image.pixels.len(),
        });
    }
    let field = Field::new(image, level, bright);
    let count = field.crossings();
    budget.check("the outline", count)?;
    let links = field.link(usize::try_from(count).unwrap_or(usize::MAX));
    Ok(nest(links.rings()))
}

/// The signed values `f` of the pixels, foreground `f > 0`, with the surrounding
/// background: padded row `0` and `h + 1`, column `0` and `w + 1` lie outside the image,
/// each the mirror `−f` of the image pixel next to it (so the outline crosses half-way),
/// or slightly negative where that pixel is background too.
///
/// Which side each pixel is on comes from a table of the 256 lumas, a row at a time; the
/// values themselves are computed only at the cells the outline crosses.
struct Field<'a> {
    image: &'a Luma,
    level: f64,
    bright: bool,
    /// 1 for the lumas that are foreground, 0 for the others.
    side: [u8; 256],
}

impl Field<'_> {
    fn new(image: &Luma, level: f64, bright: bool) -> Field<'_> {
        let mut field = Field {
            image,
            level,
            bright,
            side: [0; 256],
        };
        for luma in 0..=u8::MAX {
            field.side[usize::from(luma)] = u8::from(field.value(luma) > 0.0);
        }
        field
    }

    fn value(&self, luma: u8) -> f64 {
        let f = if self.bright {
            f64::from(luma) - self.level
        } else {
            self.level - f64::from(luma)
        };
        if f > 0.0 { f } else { f.min(-AT_LEVEL) }
    }

    /// The value at padded row `rp` (0 ..= h + 1) and column `cp` (0 ..= w + 1).
    fn at(&self, rp: usize, cp: usize) -> f64 {
        let (w, h) = (self.image.width, self.image.height);
        let pixel = self.image.pixels[(rp.clamp(1, h) - 1) * w + cp.clamp(1, w) - 1];
        let f = self.value(pixel);
        match ((1..=h).contains(&rp), (1..=w).contains(&cp)) {
            (true, true) => f,
            (false, false) => -AT_LEVEL,
            _ if f > 0.0 => -f,
            _ => -AT_LEVEL,
        }
    }

    /// The sides of padded row `rp` (0 ..= h + 1) into `row` (length w + 2): 1 where the
    /// pixel is foreground; the padding is background.
    fn sides(&self, rp: usize, row: &mut [u8]) {
        let (w, h) = (self.image.width, self.image.height);
        if rp == 0 || rp > h {
            row.fill(0);
            return;
        }
        let pixels = &self.image.pixels[(rp - 1) * w..rp * w];
        for (out, &p) in row[1..=w].iter_mut().zip(pixels) {
            *out = self.side[usize::from(p)];
        }
        row[0] = 0;
        row[w + 1] = 0;
    }

    /// How many grid edges the outline crosses (each is one vertex).
    fn crossings(&self) -> u64 {
        let (w, h) = (self.image.width, self.image.height);
        let changes = |a: &[u8], b: &[u8]| -> u64 {
            a.chunks(1 << 16)
                .zip(b.chunks(1 << 16))
                .map(|(a, b)| {
                    u64::from(a.iter().zip(b).map(|(x, y)| u32::from(x ^ y)).sum::<u32>())
                })
                .sum()
        };
        let (mut above, mut here) = (vec![0u8; w + 2], vec![0u8; w + 2]);
        let mut count = 0u64;
        for rp in 1..=h + 1 {
            self.sides(rp, &mut here);
            count += changes(&here[..=w], &here[1..]) + changes(&above, &here);
            std::mem::swap(&mut above, &mut here);
        }
        count
    }

    /// Every crossing as a vertex, each linked to the next one along its ring.
    fn link(&self, capacity: usize) -> Links {
        let (w, h) = (self.image.width, self.image.height);
        let mut links = Links {
            points: Vec::with_capacity(capacity),
            next: vec![NONE; capacity],
        };
        let (mut top, mut bottom) = (vec![0u8; w + 2], vec![0u8; w + 2]);
        // The vertex on each horizontal edge of the row of cells' top side, and bottom side;
        // an entry is read only where its edge is crossed, and then the cell before wrote it.
        let (mut top_ids, mut bottom_ids) = (vec![NONE; w + 1], vec![NONE; w + 1]);
        for rp in 0..=h {
            self.sides(rp + 1, &mut bottom);
            // y of padded row rp, and of rp + 1.
            let (y_top, y_bottom) = (h as f64 - rp as f64, h as f64 - rp as f64 - 1.0);
            let mut left_id = NONE;
            for cp in 0..=w {
                let corners = [bottom[cp], bottom[cp + 1], top[cp + 1], top[cp]];
                if corners == [0; 4] || corners == [1; 4] {
                    continue;
                }
                let fg = corners.map(|c| c != 0);
                let x = cp as f64 - 1.0;
                // The corners' values, computed where they are needed.
                let tl = || self.at(rp, cp);
                let tr = || self.at(rp, cp + 1);
                let bl = || self.at(rp + 1, cp);
                let br = || self.at(rp + 1, cp + 1);
                let bottom_id = if fg[0] != fg[1] {
                    let (l, r) = (bl(), br());
                    links.add([x + l / (l - r), y_bottom])
                } else {
                    NONE
                };
                let right_id = if fg[1] != fg[2] {
                    let (t, b) = (tr(), br());
                    links.add([x + 1.0, y_top - t / (t - b)])
                } else {
                    NONE
                };
                bottom_ids[cp] = bottom_id;
                // Counter-clockwise: bottom (BL → BR), right (BR → TR), top (TR → TL),
                // left (TL → BL); edge i runs from corner fg[i] to fg[i + 1].
                let edges = [bottom_id, right_id, top_ids[cp], left_id];
                left_id = right_id;
                let saddle = fg[0] == fg[2] && fg[1] == fg[3];
                let joined = saddle && (tl() + tr() + bl() + br()) > 0.0;
                for i in (0..4).filter(|&i| fg[i] && !fg[(i + 1) % 4]) {
                    // A saddle's leaving edge goes round a background corner to the next
                    // entering edge when the foreground is joined, round its own
                    // foreground corner to the previous one otherwise; any other cell has
                    // one entering edge.
                    let enter = match (saddle, joined) {
                        (true, true) => (i + 1) % 4,
                        (true, false) => (i + 3) % 4,
                        (false, _) => (1..4)
                            .map(|k| (i + k) % 4)
                            .find(|&j| !fg[j] && fg[(j + 1) % 4])
                            .unwrap_or(i),
                    };
                    links.next[edges[i] as usize] = edges[enter];
                }
            }
            std::mem::swap(&mut top, &mut bottom);
            std::mem::swap(&mut top_ids, &mut bottom_ids);
        }
        links
    }
}

const NONE: u32 = u32::MAX;

/// The outline's vertices and, for each, the next one along its ring.
struct Links {
    points: Vec<Point>,
    next: Vec<u32>,
}

impl Links {
    fn add(&mut self, p: Point) -> u32 {
        self.points.push(p);
        (self.points.len() - 1) as u32
    }

    /// The rings, each in the order of its links, in the order of their first vertex.
    fn rings(self) -> Vec<Vec<Point>> {
        let mut seen = vec![false; self.points.len()];
        let mut rings = Vec::new();
        for start in 0..self.points.len() {
            if seen[start] {
                continue;
            }
            let mut ring = Vec::new();
            let mut v = start;
            while !seen[v] {
                seen[v] = true;
                ring.push(self.points[v]);
                v = self.next[v] as usize;
            }
            rings.push(ring);
        }
        rings
    }
}

/// Rings (counter-clockwise exteriors, clockwise holes, none touching another) into
/// polygons with holes, largest first; each hole goes into the smallest exterior that
/// holds it. A hole no exterior holds cannot come from marching squares (the image is
/// surrounded by background) and becomes nothing.
pub(crate) fn nest(rings: Vec<Vec<Point>>) -> Vec<Polygon> {
    let (mut exteriors, mut holes): (Vec<_>, Vec<_>) = rings
        .into_iter()
        .map(|ring| (signed_area(&ring), ring))
        .partition(|(area, _)| *area > 0.0);
    exteriors.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap_or(Ordering::Equal));
    let boxes: Vec<[Point; 2]> = exteriors.iter().map(|(_, r)| bounds(r)).collect();
    let mut polygons: Vec<Polygon> = exteriors
        .into_iter()
        .map(|(_, exterior)| Polygon {
            exterior,
            holes: Vec::new(),
        })
        .collect();
    holes.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(Ordering::Equal));
    for (_, hole) in holes {
        let [lo, hi] = bounds(&hole);
        let parent = (0..polygons.len()).find(|&k| {
            let [plo, phi] = boxes[k];
            plo[0] <= lo[0]
                && plo[1] <= lo[1]
                && phi[0] >= hi[0]
                && phi[1] >= hi[1]
                && inside(hole[0], &polygons[k].exterior)
        });
        if let Some(k) = parent {
            polygons[k].holes.push(hole);
        }
    }
    polygons.reverse();
    polygons
}

fn bounds(ring: &[Point]) -> [Point; 2] {
    ring.iter().fold(
        [[f64::INFINITY; 2], [f64::NEG_INFINITY; 2]],
        |[lo, hi], p| {
            [
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            ]
        },
    )
}

/// Whether `p`, which lies on no edge of `ring`, is inside it: the even–odd count of the
/// edges crossing the ray from `p` to the right, decided by exact orientation tests.
fn inside(p: Point, ring: &[Point]) -> bool {
    let mut odd = false;
    for (&a, &b) in ring.iter().zip(ring.iter().cycle().skip(1)) {
        if (a[1] > p[1]) == (b[1] > p[1]) {
            continue;
        }
        // The edge straddles the ray's line; it crosses the ray when p is on the side of
        // the edge where the ray points (left of an upward edge, right of a downward one).
        let side = orientation(a, b, p);
        let upward = b[1] > a[1];
        if (upward && side == Orientation::CounterClockwise)
            || (!upward && side == Orientation::Clockwise)
        {
            odd = !odd;
        }
    }
    odd
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::raster::tests::draw;

    const ALL: PointBudget = PointBudget::new(u64::MAX);

    #[test]
    fn single_pixel_is_a_diamond_around_its_centre() {
        let image = draw(3, 3, |c, r| if (c, r) == (1, 1) { 255 } else { 0 });
        let polygons = trace(&image, 127.5, true, ALL).unwrap();
        assert_eq!(polygons.len(), 1);
        let ring = &polygons[0].exterior;
        assert_eq!(ring.len(), 4);
        assert!(signed_area(ring) > 0.0);
        for p in ring {
            let d = (p[0] - 1.0).abs() + (p[1] - 1.0).abs();
            assert!((d - 0.5).abs() < 0.01, "{p:?}");
        }
        // Dark foreground: the ground is one region around a hole at the pixel.
        let dark = trace(&image, 127.5, false, ALL).unwrap();
        assert_eq!(dark.len(), 1);
        assert_eq!(dark[0].holes.len(), 1);
        assert!(signed_area(&dark[0].holes[0]) < 0.0);
        // The frame: half a pixel outside the border pixels, corners cut.
        assert!((dark[0].area() - (9.0 - 4.0 * 0.125 - 0.5)).abs() < 0.02);
    }

    #[test]
    fn whole_image_closes_at_the_border() {
        let image = draw(4, 3, |_, _| 200);
        let polygons = trace(&image, 100.0, true, ALL).unwrap();
        assert_eq!(polygons.len(), 1);
        assert_eq!(polygons[0].exterior.len(), 2 * (4 + 3));
        assert!((polygons[0].area() - (12.0 - 0.5)).abs() < 1e-12);
        assert!(trace(&image, 200.0, true, ALL).unwrap().is_empty());
    }

    #[test]
    fn saddles_follow_the_cell_mean() {
        // Two pixels touching at a corner.
        let diagonal = |hi: u8, lo: u8| {
            draw(4, 4, move |c, r| {
                if (c, r) == (1, 1) || (c, r) == (2, 2) {
                    hi
                } else {
                    lo
                }
            })
        };
        // Two-valued: the mean is the level, background: two regions.
        let apart = trace(&diagonal(255, 0), 127.5, true, ALL).unwrap();
        assert_eq!(apart.len(), 2);
        // Brighter foreground: the mean is above the level, one region.
        let joined = trace(&diagonal(255, 60), 127.5, true, ALL).unwrap();
        assert_eq!(joined.len(), 1);
        assert!(joined[0].holes.is_empty());
    }

    #[test]
    fn sub_pixel_edge_from_grey_levels() {
        // A vertical edge at x = e rendered with exact area coverage (pixel c covers
        // [c − 0.5, c + 0.5]); the outline finds it to within an eighth of a pixel, where
        // pixel centres see the points only the nearest whole pixel would.
        for e in [3.0, 3.1, 3.3, 3.5, 3.77] {
            let image = draw(8, 5, |c, _| {
                let coverage = (e - (c as f64 - 0.5)).clamp(0.0, 1.0);
                (coverage * 255.0).round() as u8
            });
            let polygons = trace(&image, 127.5, true, ALL).unwrap();
            let right: Vec<f64> = polygons[0]
                .exterior
                .iter()
                .filter(|p| p[0] > 2.5 && p[1] > -0.25 && p[1] < 4.25)
                .map(|p| p[0])
                .collect();
            assert_eq!(right.len(), 5);
            for x in right {
                assert!((x - e).abs() <= 0.13, "edge {e}: {x}");
            }
        }
    }

    #[test]
    fn nested_islands_in_holes() {
        // Rings of alternating brightness: square 0..13 bright, 2..11 dark, 4..9 bright,
        // 6..7 dark.
        let image = draw(15, 15, |c, r| {
            let d = (c as i64 - 7).abs().max((r as i64 - 7).abs());
            if d % 4 == 3 || d % 4 == 2 { 255 } else { 0 }
        });
        let polygons = trace(&image, 127.5, true, ALL).unwrap();
        // d in {2, 3}: an annulus; {6, 7}: another; centre d ≤ 1 dark.
        assert_eq!(polygons.len(), 2);
        assert!(polygons.iter().all(|p| p.holes.len() == 1));
        assert!(polygons[0].area() > polygons[1].area());
        // Every hole lies within its own exterior's box.
        for p in &polygons {
            let [lo, hi] = bounds(&p.exterior);
            let [hlo, hhi] = bounds(&p.holes[0]);
            assert!(lo[0] < hlo[0] && hi[0] > hhi[0] && lo[1] < hlo[1] && hi[1] > hhi[1]);
        }
    }

    #[test]
    fn crossings_are_counted_before_tracing() {
        let board = draw(50, 40, |c, r| if (c + r) % 2 == 0 { 255 } else { 0 });
        let field = Field::new(&board, 127.5, true);
        let count = field.crossings();
        let links = field.link(count as usize);
        assert_eq!(links.points.len() as u64, count);
        assert!(links.next.iter().all(|&n| n != NONE));
        assert!(matches!(
            trace(&board, 127.5, true, PointBudget::new(count - 1)),
            Err(ContourError::Budget(BudgetError { count: c, .. })) if c == count
        ));
    }
}
