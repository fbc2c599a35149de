//! Seedable samplers that return points together with their ground truth.

use super::curve::Curve;
use super::lfs::LocalFeatureSize;
use super::nearest::NearestIndex;
use super::shapes::Shape;
use crate::geometry::{Point, Polygon};
use crate::io::budget::DEFAULT_MAX_POINTS;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use serde::Serialize;

/// How densely curves are sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Density {
    /// This many points in all (at least 3 per closed and 2 per open curve), spread over
    /// the curves by length, evenly spaced by arc length on each (a random phase on closed
    /// curves).
    Count(usize),
    /// An ε-sample: every curve point `x` has a sample within `ε · lfs(x)`. Spacing is
    /// randomized between 60% and 100% of what the bound allows. Smooth shapes only.
    Epsilon(f64),
    /// `count` points (split as for `Count`) whose density varies along each curve, from 1 to `ratio` times
    /// the sparsest, sinusoidally over one period of the curve.
    Varying {
        /// About how many points in all.
        count: usize,
        /// Densest over sparsest spacing.
        ratio: f64,
    },
}

/// Parameters of a curve sample: the density, perturbations, and the seed.
///
/// # Example
/// ```
/// use outliner::synth::{sample::{CurveSampling, sample_curves}, shapes};
/// let circle = shapes::shape("circle").unwrap();
/// let sample = sample_curves(&circle, &CurveSampling::count(100).seed(7))?;
/// assert_eq!(sample.points.len(), 100);
/// assert_eq!(sample.truth.edges.len(), 100); // a closed curve: as many edges as points
/// # Ok::<(), outliner::synth::sample::SampleError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CurveSampling {
    /// How densely.
    pub density: Density,
    /// Gaussian displacement along the normal, standard deviation `noise · lfs(x)`.
    pub noise: f64,
    /// Uniform outliers in the bounding box (grown by 10%), as a fraction of the curve
    /// samples.
    pub outliers: f64,
    /// The seed of every random choice.
    pub seed: u64,
}

impl CurveSampling {
    /// About `n` points, evenly spaced by arc length.
    pub fn count(n: usize) -> CurveSampling {
        Self::with(Density::Count(n))
    }

    /// An ε-sample.
    pub fn epsilon(eps: f64) -> CurveSampling {
        Self::with(Density::Epsilon(eps))
    }

    /// About `n` points with density varying by `ratio` along each curve.
    pub fn varying(n: usize, ratio: f64) -> CurveSampling {
        Self::with(Density::Varying { count: n, ratio })
    }

    fn with(density: Density) -> CurveSampling {
        CurveSampling {
            density,
            noise: 0.0,
            outliers: 0.0,
            seed: 0,
        }
    }

    /// Sets the normal noise (in units of the local feature size).
    pub fn noise(mut self, noise: f64) -> CurveSampling {
        self.noise = noise;
        self
    }

    /// Sets the fraction of outliers.
    pub fn outliers(mut self, fraction: f64) -> CurveSampling {
        self.outliers = fraction;
        self
    }

    /// Sets the seed.
    pub fn seed(mut self, seed: u64) -> CurveSampling {
        self.seed = seed;
        self
    }
}

/// The ground truth of a sample.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Truth {
    /// The curve each point was sampled from; `None` for outliers and area samples.
    pub curve_of: Vec<Option<usize>>,
    /// Each curve's samples in order along it.
    pub curves: Vec<TrueCurve>,
    /// The true neighbour edges: consecutive samples along each curve, `[i, j]` with
    /// `i < j`, sorted.
    pub edges: Vec<[usize; 2]>,
    /// For area samples, the true region: polygons with holes (dense rings).
    pub region: Vec<Polygon>,
}

impl Truth {
    /// The truth of `n` points made of `curves` (sample indices in order along each),
    /// for point sets whose truth comes from elsewhere (a file): `curve_of` names the first
    /// curve through each point, `edges` are the curves' edges.
    ///
    /// ```
    /// use outliner::synth::sample::{TrueCurve, Truth};
    /// let truth = Truth::of_curves(4, vec![TrueCurve { closed: false, vertices: vec![3, 0, 1] }]);
    /// assert_eq!(truth.edges, [[0, 1], [0, 3]]);
    /// assert_eq!(truth.curve_of, [Some(0), Some(0), None, Some(0)]);
    /// ```
    pub fn of_curves(n: usize, curves: Vec<TrueCurve>) -> Truth {
        let mut curve_of = vec![None; n];
        let mut edges = Vec::new();
        for (k, c) in curves.iter().enumerate() {
            for &v in &c.vertices {
                if let Some(slot) = curve_of.get_mut(v) {
                    slot.get_or_insert(k);
                }
            }
            edges.extend(c.edges());
        }
        edges.sort_unstable();
        edges.dedup();
        Truth {
            curve_of,
            curves,
            edges,
            region: Vec::new(),
        }
    }
}

/// One true curve: its samples in order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrueCurve {
    /// Whether the curve is closed (its last sample joins its first).
    pub closed: bool,
    /// Sample indices in order along the curve.
    pub vertices: Vec<usize>,
}

impl TrueCurve {
    /// Its edges, consecutive samples (and the last to the first when closed), each as
    /// `[i, j]` with `i < j`.
    pub fn edges(&self) -> impl Iterator<Item = [usize; 2]> + '_ {
        let n = self.vertices.len();
        let joins = if self.closed && n > 2 {
            n
        } else {
            n.saturating_sub(1)
        };
        (0..joins).map(move |i| {
            let (a, b) = (self.vertices[i], self.vertices[(i + 1) % n]);
            [a.min(b), a.max(b)]
        })
    }
}

/// Points and their truth.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// The points, in random order.
    pub points: Vec<Point>,
    /// What they should reconstruct to.
    pub truth: Truth,
}

/// Why a sample could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SampleError {
    /// ε-sampling needs a positive local feature size everywhere.
    #[error("shape {0} has sharp corners: ε-sampling needs a smooth shape (use a point count)")]
    NotSmooth(String),
    /// Area sampling needs closed curves.
    #[error("shape {0} has open curves: it bounds no region")]
    NoRegion(String),
    /// A parameter is out of range.
    #[error("{0}")]
    Parameter(String),
    /// The sample would hold more points than [`MAX_POINTS`].
    #[error("{what} would give {count} points, more than the {MAX_POINTS} a sample may hold")]
    TooMany {
        /// What asked for them (`a count`, `outliers`).
        what: &'static str,
        /// How many (at least).
        count: f64,
    },
    /// Area sampling found too few points inside the region (it has next to no area).
    #[error(
        "shape {shape}: {found} of {asked} points fell inside the region in {tries} tries: its area is too small to sample"
    )]
    NoArea {
        /// The shape.
        shape: String,
        /// How many were found.
        found: usize,
        /// How many were asked for.
        asked: usize,
        /// How many random points were tried.
        tries: u64,
    },
}

/// The most points a sample may hold: the point budget of an input
/// ([`DEFAULT_MAX_POINTS`]), so every sample can be read back.
pub const MAX_POINTS: u64 = DEFAULT_MAX_POINTS;

/// Samples the curves of `shape`.
///
/// # Errors
/// ε-sampling of a shape with corners, or parameters out of range (ε ≤ 0, a count below
/// two, negative noise or outliers).
pub fn sample_curves(shape: &Shape, sampling: &CurveSampling) -> Result<Sample, SampleError> {
    check(sampling)?;
    if matches!(sampling.density, Density::Epsilon(_)) && !shape.is_smooth() {
        return Err(SampleError::NotSmooth(shape.name().to_string()));
    }
    let mut rng = StdRng::seed_from_u64(sampling.seed);
    let needs_lfs = sampling.noise > 0.0 || matches!(sampling.density, Density::Epsilon(_));
    let lfs = needs_lfs.then(|| LocalFeatureSize::of(shape));
    let counts = match sampling.density {
        Density::Count(n) | Density::Varying { count: n, .. } => shares(n, shape.curves()),
        Density::Epsilon(_) => Vec::new(),
    };
    let mut points = Vec::new();
    let mut curves = Vec::new();
    for (k, curve) in shape.curves().iter().enumerate() {
        let lengths = match sampling.density {
            Density::Count(_) => even_lengths(curve, counts[k], &mut rng),
            Density::Varying { ratio, .. } => varying_lengths(curve, counts[k], ratio, &mut rng),
            Density::Epsilon(eps) => {
                let lfs = lfs.as_ref().expect("computed for ε");
                let lengths = epsilon_lengths(curve, eps, lfs, &mut rng);
                refined(curve, lengths, eps, lfs)?
            }
        };
        let first = points.len();
        for s in lengths {
            let at = curve.at_length(s);
            let shift = match &lfs {
                Some(lfs) if sampling.noise > 0.0 => {
                    sampling.noise * lfs.at(at.point) * gaussian(&mut rng)
                }
                _ => 0.0,
            };
            points.push([
                at.point[0] + shift * at.normal[0],
                at.point[1] + shift * at.normal[1],
            ]);
        }
        curves.push(TrueCurve {
            closed: curve.is_closed(),
            vertices: (first..points.len()).collect(),
        });
    }
    let on_curves = points.len();
    let outliers = sampling.outliers * on_curves as f64;
    if on_curves as f64 + outliers > MAX_POINTS as f64 {
        return Err(SampleError::TooMany {
            what: "outliers",
            count: (on_curves as f64 + outliers).round(),
        });
    }
    let outliers = outliers.round() as usize;
    if let Some(p) = points
        .iter()
        .find(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(SampleError::Parameter(format!(
            "noise {} moves points beyond the range of a double (to {p:?})",
            sampling.noise
        )));
    }
    let frame = shape.bbox();
    let margin = 0.1 * frame.size()[0].max(frame.size()[1]);
    let frame = frame.expanded(margin);
    let finite = frame.min.iter().chain(&frame.max).all(|c| c.is_finite());
    if outliers > 0 && !finite {
        // Found by fuzzing: a shape near the largest doubles has no finite frame to draw
        // outliers from.
        return Err(SampleError::Parameter(
            "outliers around a shape this large would lie beyond the range of a double".into(),
        ));
    }
    for _ in 0..outliers {
        points.push([
            rng.random_range(frame.min[0]..=frame.max[0]),
            rng.random_range(frame.min[1]..=frame.max[1]),
        ]);
    }
    let mut curve_of = vec![None; points.len()];
    for (k, c) in curves.iter().enumerate() {
        for &v in &c.vertices {
            curve_of[v] = Some(k);
        }
    }
    Ok(shuffled(
        points,
        Truth {
            curve_of,
            curves,
            edges: Vec::new(),
            region: Vec::new(),
        },
        &mut rng,
    ))
}

/// `n` points uniform in the region bounded by `shape`'s curves (holes excluded).
///
/// # Errors
/// A shape with open curves, more than [`MAX_POINTS`] points, or a region too thin for
/// rejection sampling to find `n` points in 1000 tries each ([`SampleError::NoArea`]).
///
/// # Example
/// ```
/// use outliner::synth::{sample::sample_region, shapes};
/// let annulus = shapes::shape("annulus").unwrap();
/// let sample = sample_region(&annulus, 500, 1)?;
/// assert_eq!(sample.points.len(), 500);
/// assert!(sample.points.iter().all(|p| p[0].hypot(p[1]) >= 0.55));
/// assert_eq!(sample.truth.region[0].holes.len(), 1);
/// # Ok::<(), outliner::synth::sample::SampleError>(())
/// ```
pub fn sample_region(shape: &Shape, n: usize, seed: u64) -> Result<Sample, SampleError> {
    let region = shape
        .region()
        .ok_or_else(|| SampleError::NoRegion(shape.name().to_string()))?;
    if n as u64 > MAX_POINTS {
        return Err(SampleError::TooMany {
            what: "a count",
            count: n as f64,
        });
    }
    let mut rng = StdRng::seed_from_u64(seed);
    let frame = region.bbox();
    // Rejection sampling: a region covering at least 1/1000 of its bounding box takes
    // about 1000 tries per point at worst; beyond that the region is too thin to sample.
    let tries = (n as u64).saturating_mul(1000).max(100_000);
    let mut points = Vec::with_capacity(n);
    let mut tried = 0;
    while points.len() < n {
        if tried == tries {
            return Err(SampleError::NoArea {
                shape: shape.name().to_string(),
                found: points.len(),
                asked: n,
                tries,
            });
        }
        tried += 1;
        let p = [
            rng.random_range(frame.min[0]..=frame.max[0]),
            rng.random_range(frame.min[1]..=frame.max[1]),
        ];
        if region.contains(p) {
            points.push(p);
        }
    }
    let truth = Truth {
        curve_of: vec![None; n],
        curves: Vec::new(),
        edges: Vec::new(),
        region: region.polygons(),
    };
    Ok(Sample { points, truth })
}

/// The smallest ε for which `points` are an ε-sample of `shape`'s curves: the largest
/// ratio, over the curves' dense points `x`, of the distance from `x` to its nearest
/// sample over `lfs(x)`. Independent of how the points were made.
pub fn epsilon_of(shape: &Shape, points: &[Point], lfs: &LocalFeatureSize) -> f64 {
    let index = NearestIndex::new(points.to_vec());
    shape
        .curves()
        .iter()
        .flat_map(Curve::dense)
        .map(|x| index.nearest(x).map_or(f64::INFINITY, |(_, d)| d) / lfs.at(x))
        .fold(0.0, f64::max)
}

fn check(sampling: &CurveSampling) -> Result<(), SampleError> {
    let bad = |what: String| Err(SampleError::Parameter(what));
    match sampling.density {
        Density::Count(n) | Density::Varying { count: n, .. } if n < 2 => {
            bad(format!("a count of {n} is too small"))
        }
        Density::Count(n) | Density::Varying { count: n, .. } if n as u64 > MAX_POINTS => {
            Err(SampleError::TooMany {
                what: "a count",
                count: n as f64,
            })
        }
        Density::Varying { ratio, .. } if !(ratio >= 1.0 && ratio.is_finite()) => {
            bad(format!("a density ratio must be at least 1, not {ratio}"))
        }
        Density::Epsilon(eps) if !(eps > 0.0 && eps.is_finite()) => {
            bad(format!("ε must be positive, not {eps}"))
        }
        _ if !(sampling.noise >= 0.0 && sampling.noise.is_finite()) => {
            bad(format!("noise must be ≥ 0, not {}", sampling.noise))
        }
        _ if !(sampling.outliers >= 0.0 && sampling.outliers.is_finite()) => bad(format!(
            "the outlier fraction must be ≥ 0, not {}",
            sampling.outliers
        )),
        _ => Ok(()),
    }
}

/// Splits `n` points over the curves by length (largest remainders), with at least 3 on a
/// closed curve and 2 on an open one; the total is `n` unless those minimums exceed it.
fn shares(n: usize, curves: &[Curve]) -> Vec<usize> {
    let total_length: f64 = curves.iter().map(Curve::length).sum();
    let least = |c: &Curve| if c.is_closed() { 3 } else { 2 };
    let exact: Vec<f64> = curves
        .iter()
        .map(|c| n as f64 * c.length() / total_length)
        .collect();
    let mut counts: Vec<usize> = curves
        .iter()
        .zip(&exact)
        // A length beyond the range of a double makes a share NaN or infinite: at most n.
        .map(|(c, &e)| (e.clamp(0.0, n as f64).floor() as usize).max(least(c)))
        .collect();
    let mut total: usize = counts.iter().sum();
    while total < n {
        let i = (0..counts.len()).max_by(|&i, &j| {
            (exact[i] - counts[i] as f64).total_cmp(&(exact[j] - counts[j] as f64))
        });
        let Some(i) = i else { break };
        counts[i] += 1;
        total += 1;
    }
    while total > n {
        let above = (0..counts.len()).filter(|&i| counts[i] > least(&curves[i]));
        let Some(i) = above.max_by(|&i, &j| {
            (counts[i] as f64 - exact[i]).total_cmp(&(counts[j] as f64 - exact[j]))
        }) else {
            break;
        };
        counts[i] -= 1;
        total -= 1;
    }
    counts
}

fn even_lengths(curve: &Curve, n: usize, rng: &mut StdRng) -> Vec<f64> {
    let length = curve.length();
    if curve.is_closed() {
        let phase: f64 = rng.random();
        (0..n)
            .map(|i| (phase + i as f64) / n as f64 * length)
            .collect()
    } else {
        (0..n).map(|i| i as f64 / (n - 1) as f64 * length).collect()
    }
}

/// Arc lengths where the cumulative density `1 + (ratio − 1)(1 + sin 2πs/L)/2` reaches
/// equal steps.
fn varying_lengths(curve: &Curve, n: usize, ratio: f64, rng: &mut StdRng) -> Vec<f64> {
    let length = curve.length();
    let density =
        |s: f64| 1.0 + (ratio - 1.0) * (1.0 + (std::f64::consts::TAU * s / length).sin()) / 2.0;
    let grid = 4096;
    let mut cumulative = vec![0.0; grid + 1];
    for k in 0..grid {
        let s = (k as f64 + 0.5) / grid as f64 * length;
        cumulative[k + 1] = cumulative[k] + density(s);
    }
    let total = cumulative[grid];
    let phase: f64 = if curve.is_closed() { rng.random() } else { 0.0 };
    let steps = if curve.is_closed() { n } else { n - 1 };
    (0..n)
        .map(|i| {
            let target = ((phase + i as f64) / steps as f64).min(1.0) * total;
            let k = cumulative.partition_point(|&c| c < target).clamp(1, grid);
            let (c0, c1) = (cumulative[k - 1], cumulative[k]);
            let f = if c1 > c0 {
                (target - c0) / (c1 - c0)
            } else {
                0.0
            };
            (k as f64 - 1.0 + f) / grid as f64 * length
        })
        .collect()
}

/// Greedy ε-sampling along a curve: from each sample, the next lies at most twice
/// `ε · lfs` ahead (the smallest lfs in between, less the table spacing), so every point in
/// between is within `ε · lfs` of one of the two.
fn epsilon_lengths(curve: &Curve, eps: f64, lfs: &LocalFeatureSize, rng: &mut StdRng) -> Vec<f64> {
    let dense = curve.dense();
    let at: Vec<f64> = curve.dense_lengths();
    let feature: Vec<f64> = dense.iter().map(|&x| lfs.at(x)).collect();
    let length = curve.length();
    let m = dense.len();
    let spacing = at
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(length - at[m - 1], f64::max);
    // The dense position k steps after index j, unwrapped past the end of a closed curve.
    let position = |j: usize, k: usize| {
        let i = j + k;
        if i < m {
            at[i]
        } else {
            at[i % m] + length * (i / m) as f64
        }
    };
    let start_index = if curve.is_closed() {
        rng.random_range(0..m)
    } else {
        0
    };
    let end = if curve.is_closed() {
        at[start_index] + length
    } else {
        length
    };
    let mut lengths = vec![at[start_index]];
    let mut j = start_index;
    loop {
        let s = position(j, 0);
        // Walk ahead while the spacing bound holds.
        let mut smallest = f64::INFINITY;
        let mut reach = 0;
        for k in 0..=m {
            smallest = smallest.min(feature[(j + k) % m]);
            let allowed = 2.0 * eps * (smallest - spacing);
            if position(j, k) - s > allowed || (!curve.is_closed() && j + k >= m) {
                break;
            }
            reach = k;
        }
        if position(j, reach) >= end || (!curve.is_closed() && j + reach >= m - 1) {
            if !curve.is_closed() && s < length {
                lengths.push(length);
            }
            return lengths;
        }
        let step = ((reach as f64) * rng.random_range(0.6..=1.0))
            .floor()
            .max(1.0) as usize;
        j += step;
        let next = position(j, 0);
        if next >= end {
            return lengths;
        }
        lengths.push(next);
    }
}

/// `lengths` (an ε-sample of `curve` by construction, up to the dense table's spacing) with
/// samples added at every dense point that is farther than `ε · lfs` from both samples
/// around it, until none is: what [`epsilon_of`] measures then holds. Returned in order
/// along the curve from the first sample; an error when a round adds nothing new (an ε
/// below what doubles resolve on the curve).
fn refined(
    curve: &Curve,
    mut lengths: Vec<f64>,
    eps: f64,
    lfs: &LocalFeatureSize,
) -> Result<Vec<f64>, SampleError> {
    let dense = curve.dense();
    let at = curve.dense_lengths();
    let feature: Vec<f64> = dense.iter().map(|&x| lfs.at(x)).collect();
    let length = curve.length();
    let Some(&start) = lengths.first() else {
        return Ok(lengths);
    };
    // Arc length from the first sample, along the curve.
    let along = |s: f64| {
        if curve.is_closed() {
            (s - start).rem_euclid(length)
        } else {
            s
        }
    };
    loop {
        lengths.sort_by(|&a, &b| along(a).total_cmp(&along(b)));
        lengths.dedup_by(|a, b| along(*a) == along(*b));
        let keys: Vec<f64> = lengths.iter().map(|&s| along(s)).collect();
        let points: Vec<Point> = lengths.iter().map(|&s| curve.at_length(s).point).collect();
        let n = points.len();
        let far = |x: Point, p: Point, bound: f64| (x[0] - p[0]).hypot(x[1] - p[1]) > bound;
        let extra: Vec<f64> = (0..dense.len())
            .filter(|&i| {
                let k = keys.partition_point(|&s| s <= along(at[i]));
                let closed = curve.is_closed();
                let before = (k > 0 || closed).then(|| points[(k + n - 1) % n]);
                let after = (k < n || closed).then(|| points[k % n]);
                let bound = eps * feature[i];
                [before, after]
                    .into_iter()
                    .flatten()
                    .all(|p| far(dense[i], p, bound))
            })
            .map(|i| at[i])
            .collect();
        if extra.is_empty() {
            return Ok(lengths);
        }
        let before = lengths.len();
        lengths.extend(extra);
        lengths.sort_by(|&a, &b| along(a).total_cmp(&along(b)));
        lengths.dedup_by(|a, b| along(*a) == along(*b));
        if lengths.len() == before {
            // Found by the hostile suite: every dense point is a sample already and still
            // farther than ε · lfs from itself by rounding (ε = 1e-300 looped forever).
            return Err(SampleError::Parameter(format!(
                "ε {eps} is finer than the curves can be sampled to in doubles"
            )));
        }
    }
}

fn gaussian(rng: &mut StdRng) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// Shuffles the points (so no method can lean on the order) and fills in the truth's
/// indices and edges accordingly.
fn shuffled(points: Vec<Point>, truth: Truth, rng: &mut StdRng) -> Sample {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.shuffle(rng);
    let mut new_index = vec![0; points.len()];
    for (new, &old) in order.iter().enumerate() {
        new_index[old] = new;
    }
    let points = order.iter().map(|&old| points[old]).collect();
    let curve_of = order.iter().map(|&old| truth.curve_of[old]).collect();
    let curves: Vec<TrueCurve> = truth
        .curves
        .into_iter()
        .map(|c| TrueCurve {
            closed: c.closed,
            vertices: c.vertices.iter().map(|&v| new_index[v]).collect(),
        })
        .collect();
    let mut edges: Vec<[usize; 2]> = curves.iter().flat_map(TrueCurve::edges).collect();
    edges.sort_unstable();
    Sample {
        points,
        truth: Truth {
            curve_of,
            curves,
            edges,
            region: truth.region,
        },
    }
}
