//! α-shapes: CGAL's `Alpha_shape_2` answers matched exactly (fixtures in
//! `tests/fixtures/cgal-alpha/`), the mathematics as properties (nesting in r, the convex
//! hull at the top of the spectrum, nothing below it, every point in general mode), and
//! an independent validity checker for the polygons.

use outliner::delaunay::{Triangulation, VertexId};
use outliner::geometry::{Orientation, Point, Polygon, orientation, polygon::signed_area};
use outliner::reconstruct::alpha::{
    AlphaError, AlphaFiltration, AlphaOptions, AlphaShape, Classification, Critical, Mode, Radius,
};
use outliner::synth::{clouds, sample::sample_region, shapes};
use std::collections::HashSet;
use std::path::Path;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/cgal-alpha");

// ---------------------------------------------------------------------------------------
// Reading the fixtures.

fn read_points(path: &Path) -> Vec<Point> {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .filter_map(|line| {
            let mut fields = line.split_whitespace().map(|f| f.parse::<f64>().unwrap());
            Some([fields.next()?, fields.next()?])
        })
        .collect()
}

fn read_edges(path: &Path) -> Vec<[usize; 2]> {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let mut fields = line.split_whitespace().map(|f| f.parse::<usize>().unwrap());
            [fields.next().unwrap(), fields.next().unwrap()]
        })
        .collect()
}

/// What a `NAME.summary.txt` says.
#[derive(Debug, Default)]
struct Summary {
    spectrum_size: usize,
    /// `(K, alpha, solid components)` for each `NAME.alpha_K.edges`.
    alphas: Vec<(usize, f64, usize)>,
    cgal_optimal: f64,
    true_optimal: f64,
}

fn read_summary(path: &Path) -> Summary {
    let text = std::fs::read_to_string(path).unwrap();
    let mut summary = Summary::default();
    for line in text.lines() {
        let tokens: Vec<&str> = line.split_whitespace().collect();
        let after = |key: &str| {
            tokens
                .iter()
                .position(|&t| t == key)
                .map(|i| tokens[i + 1].parse::<f64>().unwrap())
        };
        if let Some(size) = after("alpha_spectrum_size") {
            summary.spectrum_size = size as usize;
        }
        match tokens.first() {
            Some(&"find_optimal_alpha(1)") => summary.cgal_optimal = tokens[1].parse().unwrap(),
            Some(&"true_optimal") => summary.true_optimal = tokens[1].parse().unwrap(),
            Some(key) if key.starts_with("alpha_") => {
                let k = key["alpha_".len()..].parse().unwrap();
                let components = after("solid_components").unwrap() as usize;
                summary
                    .alphas
                    .push((k, tokens[1].parse().unwrap(), components));
            }
            _ => {}
        }
    }
    summary
}

/// Equal up to rounding: CGAL computes a triangle's squared circumradius from one corner,
/// outliner takes the smallest over the three, and the two differ in the last bits (in
/// more of them for the slivers along the hull, where the formula is ill-conditioned).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

fn indices(edges: &[[VertexId; 2]]) -> Vec<[usize; 2]> {
    edges.iter().map(|e| e.map(VertexId::index)).collect()
}

// ---------------------------------------------------------------------------------------
// An independent validity checker for OGC polygons, and a point-in-shape reference.

/// Whether segment `ab` and `cd` meet other than at a shared endpoint: a proper crossing,
/// an endpoint of one inside the other, or a collinear overlap.
fn segments_conflict(a: Point, b: Point, c: Point, d: Point) -> bool {
    let shared = |p: Point| p == c || p == d;
    let (o1, o2) = (orientation(a, b, c), orientation(a, b, d));
    let (o3, o4) = (orientation(c, d, a), orientation(c, d, b));
    let strictly_between = |p: Point, q: Point, x: Point| {
        orientation(p, q, x) == Orientation::Collinear
            && x != p
            && x != q
            && (x[0] - p[0]) * (x[0] - q[0]) <= 0.0
            && (x[1] - p[1]) * (x[1] - q[1]) <= 0.0
    };
    let proper = o1 != o2
        && o3 != o4
        && [o1, o2, o3, o4]
            .iter()
            .all(|&o| o != Orientation::Collinear);
    if proper {
        return true;
    }
    // A vertex of one lying inside the other segment (a T-touch along a whole edge is an
    // overlap; at a point it is allowed by OGC, but Delaunay edges never do it on input
    // vertices, so it would mean a broken ring).
    let touching = strictly_between(a, b, c)
        || strictly_between(a, b, d)
        || strictly_between(c, d, a)
        || strictly_between(c, d, b);
    let same = (a == c && b == d) || (a == d && b == c);
    touching || same || (shared(a) && shared(b))
}

/// Crossing number of `p` with a ring (p must not be on it).
fn inside_ring(ring: &[Point], p: Point) -> bool {
    let mut inside = false;
    for (k, &a) in ring.iter().enumerate() {
        let b = ring[(k + 1) % ring.len()];
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

fn inside_polygon(polygon: &Polygon, p: Point) -> bool {
    inside_ring(&polygon.exterior, p) && !polygon.holes.iter().any(|h| inside_ring(h, p))
}

/// Every rule of a valid OGC (multi)polygon that the rings alone can be checked for.
fn check_valid(polygons: &[Polygon], context: &str) {
    let mut segments: Vec<(usize, [Point; 2])> = Vec::new();
    for (k, polygon) in polygons.iter().enumerate() {
        for (r, ring) in polygon.rings().enumerate() {
            assert!(
                ring.len() >= 3,
                "{context}: polygon {k} ring {r} has {} vertices",
                ring.len()
            );
            assert_ne!(
                ring.first(),
                ring.last(),
                "{context}: polygon {k} ring {r} repeats its start"
            );
            let distinct: HashSet<(u64, u64)> = ring
                .iter()
                .map(|p| (p[0].to_bits(), p[1].to_bits()))
                .collect();
            assert_eq!(
                distinct.len(),
                ring.len(),
                "{context}: polygon {k} ring {r} repeats a vertex"
            );
            let area = signed_area(ring);
            if r == 0 {
                assert!(
                    area > 0.0,
                    "{context}: polygon {k} exterior is not counter-clockwise"
                );
            } else {
                assert!(
                    area < 0.0,
                    "{context}: polygon {k} hole {r} is not clockwise"
                );
            }
            for i in 0..ring.len() {
                segments.push((k, [ring[i], ring[(i + 1) % ring.len()]]));
            }
        }
        for (h, hole) in polygon.holes.iter().enumerate() {
            // Inside the shell: every vertex inside or on it, and the hole's area within.
            let on_shell: HashSet<(u64, u64)> = polygon
                .exterior
                .iter()
                .map(|p| (p[0].to_bits(), p[1].to_bits()))
                .collect();
            for &p in hole {
                let on = on_shell.contains(&(p[0].to_bits(), p[1].to_bits()));
                assert!(
                    on || inside_ring(&polygon.exterior, p),
                    "{context}: polygon {k} hole {h} leaves its shell"
                );
            }
            assert!(signed_area(hole).abs() < signed_area(&polygon.exterior));
        }
    }
    for i in 0..segments.len() {
        for j in i + 1..segments.len() {
            let ([a, b], [c, d]) = (segments[i].1, segments[j].1);
            assert!(
                !segments_conflict(a, b, c, d),
                "{context}: rings cross or overlap at {a:?}-{b:?} and {c:?}-{d:?}"
            );
        }
    }
}

/// The shape's polygons are valid, and they cover exactly the shape's triangles: the areas
/// agree, and sample points are in one polygon exactly when they are in a triangle.
fn check_shape(shape: &AlphaShape<'_>, context: &str) {
    let t = shape.triangulation();
    let polygons = shape.to_polygons();
    check_valid(&polygons, context);
    let triangle_area: f64 = shape
        .triangles
        .iter()
        .map(|&tri| {
            let [a, b, c] = t.corners(tri).map(|v| t.point(v));
            signed_area(&[a, b, c])
        })
        .sum();
    let polygon_area: f64 = polygons.iter().map(Polygon::area).sum();
    assert!(
        (triangle_area - polygon_area).abs() <= 1e-9 * triangle_area.max(1.0),
        "{context}: triangles {triangle_area} vs polygons {polygon_area}"
    );
    // One sample point in each triangle of the triangulation, at its centroid.
    for tri in t.triangle_ids().step_by(3) {
        let [a, b, c] = t.corners(tri).map(|v| t.point(v));
        let p = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        let want = shape.has_triangle(tri);
        let count = polygons
            .iter()
            .filter(|poly| inside_polygon(poly, p))
            .count();
        assert_eq!(count, usize::from(want), "{context}: centroid of {tri:?}");
        assert_eq!(
            shape.contains(p).unwrap(),
            want,
            "{context}: contains {p:?}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// CGAL's answers.

fn check_fixture(name: &str) {
    let dir = Path::new(FIXTURES);
    let points = read_points(&dir.join(format!("{name}.txt")));
    let summary = read_summary(&dir.join(format!("{name}.summary.txt")));
    let t = Triangulation::new(&points).unwrap();
    let alpha = AlphaFiltration::new(&t);

    // The spectrum: every triangle's squared circumradius and every Gabriel edge's squared
    // half-length, the same doubles CGAL computed.
    let spectrum = alpha.squared_spectrum();
    assert_eq!(
        spectrum.len(),
        summary.spectrum_size,
        "{name}: spectrum size"
    );
    let spectrum_file = dir.join(format!("{name}.spectrum.txt"));
    if spectrum_file.exists() {
        let want: Vec<f64> = std::fs::read_to_string(&spectrum_file)
            .unwrap()
            .lines()
            .map(|l| l.trim().parse().unwrap())
            .collect();
        for (k, (&got, &want)) in spectrum.iter().zip(&want).enumerate() {
            assert!(
                close(got, want),
                "{name}: spectrum value {k}: {got} vs CGAL's {want}"
            );
        }
    }

    let edges_at = |radius: Radius| {
        let shape = alpha.shape(radius, &AlphaOptions::default()).unwrap();
        check_shape(&shape, &format!("{name} at {}", radius.squared()));
        (indices(&shape.boundary_edges()), shape.component_count())
    };
    assert!(!summary.alphas.is_empty());
    for &(k, a, components) in &summary.alphas {
        let want = read_edges(&dir.join(format!("{name}.alpha_{k}.edges")));
        let (got, got_components) = edges_at(Radius::from_squared(a).unwrap());
        assert_eq!(got, want, "{name}: regular edges at alpha_{k} = {a}");
        assert_eq!(
            got_components, components,
            "{name}: solid components at {a}"
        );
    }

    // The optimal radius: the smallest spectrum value with one region and every point
    // covered, exactly CGAL's value, and CGAL's edges there.
    let optimal = alpha.optimal_radius(1).unwrap();
    assert!(
        optimal.squared() <= summary.true_optimal,
        "{name}: optimal alpha"
    );
    assert!(
        close(optimal.squared(), summary.true_optimal),
        "{name}: optimal alpha"
    );
    assert_eq!(alpha.critical_radius(Critical::OneRegion).unwrap(), optimal);
    let want = read_edges(&dir.join(format!("{name}.true_optimal.edges")));
    assert_eq!(
        edges_at(optimal).0,
        want,
        "{name}: regular edges at the optimum"
    );
    let at_cgal_value = edges_at(Radius::from_squared(summary.true_optimal).unwrap()).0;
    assert_eq!(
        at_cgal_value, want,
        "{name}: regular edges at CGAL's optimum value"
    );
    // The radius as reported (rounded square root) reproduces the shape.
    let reported = Radius::new(optimal.radius()).unwrap();
    assert_eq!(edges_at(reported).0, want, "{name}: the reported radius");
    // One spectrum step lower, a point is left out or the shape splits.
    let k = spectrum.partition_point(|&s| s < optimal.squared());
    if k > 0 {
        let below = alpha
            .shape(
                Radius::from_squared(spectrum[k - 1]).unwrap(),
                &AlphaOptions::default(),
            )
            .unwrap();
        let covered: HashSet<usize> = below
            .triangles
            .iter()
            .flat_map(|&tri| t.corners(tri).map(VertexId::index))
            .collect();
        assert!(
            below.component_count() > 1 || covered.len() < t.vertex_count(),
            "{name}: the step below the optimum already qualifies"
        );
    }

    // CGAL's find_optimal_alpha(1) is one spectrum step past the optimum.
    let cgal = alpha.next_critical(optimal).unwrap();
    assert!(
        close(cgal.squared(), summary.cgal_optimal),
        "{name}: CGAL's find_optimal_alpha"
    );
    // Nothing of ours lies between the two optima (they are one and the same step).
    let optimum = Radius::from_squared(summary.true_optimal).unwrap();
    assert_eq!(alpha.next_critical(optimum), Some(cgal), "{name}");
    let want = read_edges(&dir.join(format!("{name}.optimal.edges")));
    assert_eq!(
        edges_at(cgal).0,
        want,
        "{name}: regular edges at CGAL's optimum"
    );
}

macro_rules! cgal_fixtures {
    ($($test:ident => $name:literal),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                check_fixture($name);
            }
        )*
    };
}

cgal_fixtures! {
    cgal_uniform200 => "ref_uniform200",
    cgal_annulus200 => "ref_annulus200",
    cgal_twoclusters500 => "ref_twoclusters500",
    cgal_gridhole172 => "ref_gridhole172",
    cgal_twoholes400 => "own_twoholes400",
    cgal_clustered300 => "own_clustered300",
}

/// The grid-with-hole fixture: every cell triangle ties at squared radius 0.5, and a
/// radius equal to that value must include them all (CGAL includes a simplex whose squared
/// radius is ≤ alpha).
#[test]
fn ties_at_a_critical_value_are_included() {
    let points = read_points(&Path::new(FIXTURES).join("ref_gridhole172.txt"));
    let t = Triangulation::new(&points).unwrap();
    let alpha = AlphaFiltration::new(&t);
    let at = |r: Radius| alpha.shape(r, &AlphaOptions::default()).unwrap();
    let half = Radius::from_squared(0.5).unwrap();
    let shape = at(half);
    assert_eq!((shape.component_count(), shape.hole_count()), (1, 1));
    // Every cell outside the 6 × 5 hole, and the four right triangles that cut its corners
    // (their circumcircles pass through a missing point).
    assert_eq!(shape.area(), 15.0 * 11.0 - 6.0 * 5.0 + 4.0 * 0.5);
    assert_eq!(shape.triangles.len(), 2 * (15 * 11 - 6 * 5) + 4);
    assert_eq!(shape.polygons[0].holes[0].len(), 18);
    // Just below, none; the reported radius √0.5 (rounded) includes them again.
    assert!(
        at(Radius::from_squared(0.5f64.next_down()).unwrap())
            .triangles
            .is_empty()
    );
    assert_eq!(
        at(Radius::new(half.radius()).unwrap()).triangles.len(),
        shape.triangles.len()
    );
    assert_eq!(alpha.optimal_radius(1).unwrap().squared(), 0.5);
    assert_eq!(
        alpha
            .critical_radius(Critical::AllPoints)
            .unwrap()
            .squared(),
        0.5
    );
}

// ---------------------------------------------------------------------------------------
// Properties.

/// Inputs for the properties: uniform and clustered clouds, a region with two holes, and
/// a grid (cocircular everywhere).
fn inputs() -> Vec<(String, Vec<Point>)> {
    let two_holes = shapes::shape("two-holes").unwrap();
    let annulus = shapes::shape("annulus").unwrap();
    vec![
        ("uniform".into(), clouds::uniform(400, 3)),
        ("clustered".into(), clouds::clustered(400, 5)),
        (
            "two-holes".into(),
            sample_region(&two_holes, 600, 7).unwrap().points,
        ),
        (
            "annulus".into(),
            sample_region(&annulus, 300, 9).unwrap().points,
        ),
        ("grid".into(), clouds::grid(144)),
    ]
}

/// A spread of radii through the spectrum, and beyond both ends.
fn radii(alpha: &AlphaFiltration<'_>) -> Vec<Radius> {
    let spectrum = alpha.squared_spectrum();
    let mut out = vec![Radius::ZERO];
    for k in (0..spectrum.len()).step_by((spectrum.len() / 12).max(1)) {
        out.push(Radius::from_squared(spectrum[k]).unwrap());
        out.push(Radius::from_squared(spectrum[k].next_down()).unwrap());
    }
    out.push(Radius::from_squared(*spectrum.last().unwrap()).unwrap());
    out.push(Radius::INFINITE);
    out.sort_by(|a, b| a.squared().total_cmp(&b.squared()));
    out
}

#[test]
fn shapes_are_nested_and_valid() {
    for (name, points) in inputs() {
        let t = Triangulation::new(&points).unwrap();
        let alpha = AlphaFiltration::new(&t);
        let mut previous: Option<AlphaShape<'_>> = None;
        for r in radii(&alpha) {
            let shape = alpha.shape(r, &AlphaOptions::default()).unwrap();
            check_shape(&shape, &format!("{name} at {}", r.squared()));
            if let Some(smaller) = &previous {
                let bigger: HashSet<_> = shape.triangles.iter().collect();
                assert!(
                    smaller.triangles.iter().all(|tri| bigger.contains(tri)),
                    "{name}: the shape at {} is not inside the one at {}",
                    smaller.radius.squared(),
                    r.squared()
                );
                assert!(shape.area() >= smaller.area() * (1.0 - 1e-12));
            }
            previous = Some(shape);
        }
    }
}

/// Pinch vertices and holes touching shells everywhere: random subsets of a grid, whose
/// cells fill at squared radius 0.5 and touch at corners; and small random clouds at
/// every critical radius.
#[test]
fn polygons_are_valid_at_every_critical_radius() {
    let mut state = 0x853C_49E6_748F_EA9B_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let (mut pinches, mut holes_touching) = (0, 0);
    for round in 0..40_usize {
        let keep = 55 + (round % 30) as u64;
        let points: Vec<Point> = (0..100)
            .filter(|_| next() % 100 < keep)
            .map(|i| [(i % 10) as f64, (i / 10) as f64])
            .collect::<Vec<_>>();
        let points = if round % 2 == 0 {
            points
        } else {
            clouds::uniform(40 + round, round as u64)
        };
        let t = Triangulation::new(&points).unwrap();
        let alpha = AlphaFiltration::new(&t);
        for &s in alpha.squared_spectrum() {
            let shape = alpha
                .shape(Radius::from_squared(s).unwrap(), &AlphaOptions::default())
                .unwrap();
            check_shape(&shape, &format!("round {round} at {s}"));
            // A vertex on two rings: a pinch, or a hole touching its shell or another.
            let mut seen = HashSet::new();
            let rings = shape
                .polygons
                .iter()
                .flat_map(|p| std::iter::once(&p.exterior).chain(&p.holes));
            if rings.flatten().any(|&v| !seen.insert(v)) {
                pinches += 1;
            }
            holes_touching += shape
                .polygons
                .iter()
                .filter(|p| {
                    let shell: HashSet<_> = p.exterior.iter().collect();
                    p.holes.iter().flatten().any(|v| shell.contains(v))
                })
                .count();
        }
    }
    assert!(
        pinches > 50 && holes_touching > 5,
        "{pinches} {holes_touching}"
    );
}

#[test]
fn the_top_of_the_spectrum_is_the_convex_hull_and_below_it_nothing() {
    for (name, points) in inputs() {
        let t = Triangulation::new(&points).unwrap();
        let alpha = AlphaFiltration::new(&t);
        let spectrum = alpha.squared_spectrum();
        for top in [
            Radius::INFINITE,
            Radius::from_squared(*spectrum.last().unwrap()).unwrap(),
        ] {
            let hull = alpha.shape(top, &AlphaOptions::default()).unwrap();
            assert_eq!(hull.triangles.len(), t.triangle_count(), "{name}");
            assert_eq!(
                (hull.component_count(), hull.hole_count()),
                (1, 0),
                "{name}"
            );
            let mut ring: Vec<VertexId> = hull.polygons[0].exterior.clone();
            let start = (0..ring.len()).min_by_key(|&k| ring[k]).unwrap();
            ring.rotate_left(start);
            assert_eq!(ring, t.hull(), "{name}: the shape's ring is the hull");
        }
        let below = Radius::from_squared(spectrum[0].next_down()).unwrap();
        let general = AlphaOptions::default().mode(Mode::General);
        let nothing = alpha.shape(below, &general).unwrap();
        assert!(
            nothing.triangles.is_empty() && nothing.polygons.is_empty(),
            "{name}"
        );
        assert!(nothing.singular_edges.is_empty(), "{name}");
        assert_eq!(nothing.isolated_points.len(), t.vertex_count(), "{name}");
        // The smallest critical value is the closest pair's Gabriel edge.
        let first = alpha
            .shape(Radius::from_squared(spectrum[0]).unwrap(), &general)
            .unwrap();
        assert!(
            first.triangles.is_empty() && !first.singular_edges.is_empty(),
            "{name}"
        );
    }
}

#[test]
fn general_mode_accounts_for_every_point_and_agrees_with_classify() {
    for (name, points) in inputs() {
        let t = Triangulation::new(&points).unwrap();
        let alpha = AlphaFiltration::new(&t);
        for r in radii(&alpha) {
            let general = AlphaOptions::default().mode(Mode::General);
            let shape = alpha.shape(r, &general).unwrap();
            let on_triangles: HashSet<usize> = shape
                .triangles
                .iter()
                .flat_map(|&tri| t.corners(tri).map(VertexId::index))
                .collect();
            let on_singular: HashSet<usize> = shape
                .singular_edges
                .iter()
                .flatten()
                .map(|v| v.index())
                .collect();
            let isolated: HashSet<usize> =
                shape.isolated_points.iter().map(|v| v.index()).collect();
            for i in (0..points.len()).filter(|&i| t.is_vertex(i)) {
                let places = [&on_triangles, &on_singular, &isolated]
                    .iter()
                    .filter(|set| set.contains(&i))
                    .count();
                assert!(
                    places >= 1,
                    "{name} at {}: point {i} is missing",
                    r.squared()
                );
                assert!(
                    !isolated.contains(&i) || places == 1,
                    "{name}: {i} isolated and not"
                );
                assert!(shape.contains(t.point(VertexId::from_index(i))).unwrap());
            }
            // The edges and vertices as CGAL classifies them.
            let boundary: HashSet<[VertexId; 2]> = shape.boundary_edges().into_iter().collect();
            let singular: HashSet<[VertexId; 2]> = shape.singular_edges.iter().copied().collect();
            for h in (0..t.half_edge_count()).map(outliner::delaunay::HalfEdgeId::from_index) {
                let (a, b) = (t.origin(h), t.destination(h));
                if a.is_ghost() || b.is_ghost() || a > b {
                    continue;
                }
                let class = alpha.classify_edge(h, r, Mode::General);
                assert_eq!(class == Classification::Regular, boundary.contains(&[a, b]));
                assert_eq!(
                    class == Classification::Singular,
                    singular.contains(&[a, b])
                );
                let regularized = alpha.classify_edge(h, r, Mode::Regularized);
                assert_ne!(regularized, Classification::Singular);
                assert_eq!(
                    regularized == Classification::Regular,
                    boundary.contains(&[a, b])
                );
                // An edge's entry is never after its first triangle's.
                let entry = alpha.edge_value(h, Mode::General).unwrap();
                assert!(entry <= alpha.edge_value(h, Mode::Regularized).unwrap());
            }
            for i in (0..points.len()).filter(|&i| t.is_vertex(i)) {
                let v = VertexId::from_index(i);
                let class = alpha.classify_vertex(v, r, Mode::Regularized);
                let on = on_triangles.contains(&i);
                assert_eq!(
                    matches!(class, Classification::Regular | Classification::Interior),
                    on,
                    "{name}: vertex {i}"
                );
                if !on {
                    assert_eq!(
                        alpha.classify_vertex(v, r, Mode::General),
                        Classification::Singular
                    );
                }
            }
        }
    }
}

#[test]
fn the_optimal_radius_is_the_smallest_that_qualifies() {
    for (name, points) in inputs() {
        let t = Triangulation::new(&points).unwrap();
        let alpha = AlphaFiltration::new(&t);
        let spectrum = alpha.squared_spectrum();
        let qualifies = |s: f64, k: usize| {
            let shape = alpha
                .shape(Radius::from_squared(s).unwrap(), &AlphaOptions::default())
                .unwrap();
            let covered: HashSet<usize> = shape
                .triangles
                .iter()
                .flat_map(|&tri| t.corners(tri).map(VertexId::index))
                .collect();
            (
                covered.len() == t.vertex_count(),
                shape.component_count() <= k,
            )
        };
        for k in [1, 2, 5] {
            let optimal = alpha.optimal_radius(k).unwrap().squared();
            assert_eq!(qualifies(optimal, k), (true, true), "{name}: k = {k}");
            // Brute force over the spectrum: nothing smaller qualifies.
            let first = spectrum
                .iter()
                .copied()
                .find(|&s| qualifies(s, k) == (true, true))
                .unwrap();
            assert_eq!(optimal, first, "{name}: k = {k}");
        }
        let all = alpha
            .critical_radius(Critical::AllPoints)
            .unwrap()
            .squared();
        assert!(qualifies(all, usize::MAX).0);
        let k = spectrum.partition_point(|&s| s < all);
        assert!(
            k == 0 || !qualifies(spectrum[k - 1], usize::MAX).0,
            "{name}"
        );
        assert!(all <= alpha.optimal_radius(1).unwrap().squared());
    }
}

#[test]
fn parameter_conventions_agree() {
    let points = clouds::uniform(300, 21);
    let t = Triangulation::new(&points).unwrap();
    let alpha = AlphaFiltration::new(&t);
    let options = AlphaOptions::default();
    for &s in alpha.squared_spectrum().iter().step_by(37) {
        let exact = alpha
            .shape(Radius::from_squared(s).unwrap(), &options)
            .unwrap();
        let radius = Radius::new(s.sqrt()).unwrap();
        assert!(radius.squared() >= s);
        let by_radius = alpha.shape(radius, &options).unwrap();
        assert_eq!(by_radius.triangles, exact.triangles);
        let r = 0.05 + s;
        let inverse = Radius::from_inverse(1.0 / r).unwrap();
        let direct = Radius::new(1.0 / (1.0 / r)).unwrap();
        assert_eq!(inverse, direct);
    }
    assert!(matches!(
        Radius::new(f64::NAN),
        Err(AlphaError::Parameter { .. })
    ));
}

#[test]
fn thresholds_on_a_region_with_holes() {
    let shape = shapes::shape("two-holes").unwrap();
    let points = sample_region(&shape, 800, 2).unwrap().points;
    let t = Triangulation::new(&points).unwrap();
    let alpha = AlphaFiltration::new(&t);
    let r = alpha.optimal_radius(1).unwrap();
    let plain = alpha.shape(r, &AlphaOptions::default()).unwrap();
    assert_eq!(plain.component_count(), 1);
    assert!(plain.hole_count() >= 2, "{}", plain.hole_count());
    let filled = alpha
        .shape(r, &AlphaOptions::default().hole_threshold(f64::INFINITY))
        .unwrap();
    check_shape(&filled, "filled");
    assert_eq!(filled.hole_count(), 0);
    let holes_area: f64 = plain
        .to_polygons()
        .iter()
        .flat_map(|p| p.holes.iter().map(|h| -signed_area(h)))
        .sum();
    assert!((filled.area() - plain.area() - holes_area).abs() < 1e-9);
    // A threshold between the small holes and the two big ones keeps just the big ones.
    let mut hole_areas: Vec<f64> = plain
        .to_polygons()
        .iter()
        .flat_map(|p| p.holes.iter().map(|h| -signed_area(h)).collect::<Vec<_>>())
        .collect();
    hole_areas.sort_by(f64::total_cmp);
    let big = hole_areas[hole_areas.len() - 2];
    let some = alpha
        .shape(r, &AlphaOptions::default().hole_threshold(big * 0.5))
        .unwrap();
    check_shape(&some, "some holes filled");
    assert_eq!(some.hole_count(), 2);
    // Dropping every region leaves nothing.
    let none = alpha
        .shape(r, &AlphaOptions::default().region_threshold(f64::INFINITY))
        .unwrap();
    assert!(none.polygons.is_empty() && none.triangles.is_empty());
}

#[test]
fn degenerate_inputs() {
    let general = AlphaOptions::default().mode(Mode::General);
    // Collinear: no triangle, the chain's edges enter at their half-lengths.
    let line: Vec<Point> = [0.0, 1.0, 3.0, 7.0].iter().map(|&x| [x, 2.0 * x]).collect();
    let t = Triangulation::new(&line).unwrap();
    let alpha = AlphaFiltration::new(&t);
    assert_eq!(alpha.squared_spectrum(), &[1.25, 5.0, 20.0]);
    let shape = alpha
        .shape(Radius::from_squared(5.0).unwrap(), &general)
        .unwrap();
    assert!(shape.polygons.is_empty());
    assert_eq!(indices(&shape.singular_edges), vec![[0, 1], [1, 2]]);
    assert_eq!(shape.isolated_points, vec![VertexId::from_index(3)]);
    assert!(shape.contains([0.5, 1.0]).unwrap() && !shape.contains([5.0, 10.0]).unwrap());
    assert_eq!(alpha.optimal_radius(1), Err(AlphaError::NoTriangles));
    let regularized = alpha
        .shape(Radius::INFINITE, &AlphaOptions::default())
        .unwrap();
    assert!(regularized.polygons.is_empty() && regularized.edges().is_empty());
    // No points, one point, duplicates.
    for points in [vec![], vec![[1.0, 1.0]], vec![[1.0, 1.0], [1.0, 1.0]]] {
        let t = Triangulation::new(&points).unwrap();
        let alpha = AlphaFiltration::new(&t);
        let shape = alpha.shape(Radius::INFINITE, &general).unwrap();
        assert_eq!(shape.isolated_points.len(), t.vertex_count());
        assert!(alpha.squared_spectrum().is_empty());
        assert_eq!(alpha.optimal_radius(1), Err(AlphaError::NoTriangles));
    }
    let t = Triangulation::new(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 0.0]]).unwrap();
    let alpha = AlphaFiltration::new(&t);
    assert_eq!(alpha.optimal_radius(0), Err(AlphaError::NoComponents));
    let optimal = alpha.optimal_radius(1).unwrap();
    assert_eq!(optimal.squared(), 0.5);
    let shape = alpha.shape(optimal, &general).unwrap();
    assert_eq!(shape.polygons.len(), 1);
    assert!(shape.isolated_points.is_empty()); // the duplicate is its first occurrence
}

#[cfg(feature = "geo-types")]
#[test]
fn converts_to_geo_types() {
    let points = sample_region(&shapes::shape("annulus").unwrap(), 400, 4)
        .unwrap()
        .points;
    let t = Triangulation::new(&points).unwrap();
    let alpha = AlphaFiltration::new(&t);
    let shape = alpha
        .shape(alpha.optimal_radius(1).unwrap(), &AlphaOptions::default())
        .unwrap();
    let multi: geo_types::MultiPolygon<f64> = (&shape).into();
    assert_eq!(multi.0.len(), shape.polygons.len());
    for (geo, ours) in multi.0.iter().zip(&shape.polygons) {
        assert_eq!(geo.exterior().0.len(), ours.exterior.len() + 1);
        assert!(geo.exterior().is_closed());
        assert_eq!(geo.interiors().len(), ours.holes.len());
        let first = t.point(ours.exterior[0]);
        assert_eq!(
            geo.exterior().0[0],
            geo_types::coord! { x: first[0], y: first[1] }
        );
    }
}

/// The filtration of a point set scaled by 2^k, from the subnormals to the top of the
/// doubles: the same spectrum up to the factor (each radius the one at scale 1 times 2^k,
/// to the subnormals' rounding), the optimal radius the same critical value by rank, the
/// same classification of every simplex, and a general-mode collinear chain likewise.
/// Squared radii near 2⁹⁹⁶ overflowed to infinity (a rose came out as its convex hull).
#[test]
fn the_filtration_is_the_same_at_every_scale() {
    let times = |x: f64, k: i32| x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
    // Integer points (exact at every scale, 2⁻¹⁰⁶⁰ included).
    let rose: Vec<Point> = (0..80)
        .map(|i| {
            let t = i as f64 / 80.0 * std::f64::consts::TAU;
            let r = 3000.0 * (3.0 * t).cos();
            [
                (r * t.cos()).round() + (i % 7) as f64,
                (r * t.sin()).round(),
            ]
        })
        .collect();
    let line: Vec<Point> = [0.0, 1.0, 3.0, 7.0].iter().map(|&x| [x, 2.0 * x]).collect();
    let base = Triangulation::new(&rose).unwrap();
    let base_alpha = AlphaFiltration::new(&base);
    let base_spectrum: Vec<f64> = base_alpha.spectrum().map(|r| r.radius()).collect();
    let rank = |spectrum: &[f64], r: f64| spectrum.iter().position(|&s| s == r);
    let base_optimal: Vec<Option<usize>> = (1..4)
        .map(|k| {
            rank(
                &base_spectrum,
                base_alpha.optimal_radius(k).unwrap().radius(),
            )
        })
        .collect();
    assert!(base_optimal.iter().all(Option::is_some));
    // By the edges' ends: the mesh is the same, its slots may be stored in another order.
    let classes = |alpha: &AlphaFiltration, r: Radius| {
        let t = alpha.triangulation();
        let mut out: Vec<(usize, usize, Classification)> = (0..t.half_edge_count())
            .map(outliner::delaunay::HalfEdgeId::from_index)
            .filter(|&h| !t.origin(h).is_ghost() && !t.destination(h).is_ghost())
            .map(|h| {
                let class = alpha.classify_edge(h, r, Mode::General);
                (t.origin(h).index(), t.destination(h).index(), class)
            })
            .collect();
        out.sort_by_key(|&(a, b, _)| (a, b));
        out
    };
    for k in [-1060, -1000, -500, 500, 900, 996, 1000] {
        let scaled: Vec<Point> = rose.iter().map(|p| p.map(|x| times(x, k))).collect();
        let t = Triangulation::new(&scaled).unwrap();
        let alpha = AlphaFiltration::new(&t);
        let spectrum: Vec<f64> = alpha.spectrum().map(|r| r.radius()).collect();
        assert_eq!(spectrum.len(), base_spectrum.len(), "2^{k}");
        for (s, b) in spectrum.iter().zip(&base_spectrum) {
            let want = times(*b, k);
            assert!(
                (s - want).abs() <= 1e-15 * want + 1e-322,
                "2^{k}: {s:e} for {want:e}"
            );
        }
        let optimal: Vec<Option<usize>> = (1..4)
            .map(|c| rank(&spectrum, alpha.optimal_radius(c).unwrap().radius()))
            .collect();
        assert_eq!(optimal, base_optimal, "2^{k}");
        // Every critical value, as the filtration reports it and as a radius given in
        // input units, classifies every edge as at scale 1.
        for (i, r) in alpha.spectrum().enumerate().step_by(7) {
            let at_one = base_alpha.spectrum().nth(i).unwrap();
            assert_eq!(
                classes(&alpha, r),
                classes(&base_alpha, at_one),
                "2^{k} #{i}"
            );
            if k > -1000 {
                let given = Radius::new(times(at_one.radius(), k)).unwrap();
                assert_eq!(
                    classes(&alpha, given),
                    classes(&base_alpha, at_one),
                    "2^{k} #{i}"
                );
            }
        }
        let chain: Vec<Point> = line.iter().map(|p| p.map(|x| times(x, k))).collect();
        let t = Triangulation::new(&chain).unwrap();
        let alpha = AlphaFiltration::new(&t);
        let shape = alpha
            .shape(
                Radius::new(times(5f64.sqrt(), k)).unwrap(),
                &AlphaOptions::default().mode(Mode::General),
            )
            .unwrap();
        assert_eq!(
            indices(&shape.singular_edges),
            vec![[0, 1], [1, 2]],
            "2^{k}"
        );
    }
}
