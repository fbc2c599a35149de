import numpy as np
import pytest
import shapely

import outliner
from conftest import annulus, circle


def normalized(geometry):
    return shapely.normalize(geometry)


@pytest.mark.parametrize("ratio", [0.0, 0.05, 0.2, 0.5, 1.0])
@pytest.mark.parametrize("n", [30, 500, 3000])
def test_concave_hull_equals_shapely(rng, n, ratio):
    points = annulus(rng, n)
    multipoint = shapely.MultiPoint(points)
    ours = outliner.concave_hull(multipoint, ratio=ratio)
    theirs = shapely.concave_hull(multipoint, ratio=ratio)
    assert ours.geom_type == theirs.geom_type == "Polygon"
    assert normalized(ours).equals_exact(normalized(theirs), 0)


@pytest.mark.parametrize("ratio", [0.0, 0.05, 0.1, 0.2])
def test_concave_hull_with_holes_equals_shapely(rng, ratio):
    points = annulus(rng, 2000, inner=0.5)
    multipoint = shapely.MultiPoint(points)
    ours = outliner.concave_hull(multipoint, ratio=ratio, allow_holes=True)
    theirs = shapely.concave_hull(multipoint, ratio=ratio, allow_holes=True)
    assert len(ours.interiors) == len(theirs.interiors)
    assert normalized(ours).equals_exact(normalized(theirs), 0)
    if ratio == 0.2:
        assert len(ours.interiors) == 1  # the annulus' hole, alone


@pytest.mark.parametrize(
    "points, kind",
    [
        (np.zeros((0, 2)), "Polygon"),
        (np.array([[1.0, 2.0]]), "Point"),
        (np.array([[1.0, 2.0], [1.0, 2.0]]), "Point"),
        (np.array([[0.0, 0.0], [2.0, 2.0], [1.0, 1.0]]), "LineString"),
    ],
)
def test_concave_hull_of_degenerate_input_is_shapelys(points, kind):
    ours = outliner.concave_hull(points)
    theirs = shapely.concave_hull(shapely.MultiPoint(points))
    assert ours.geom_type == kind
    assert ours.equals(theirs) or (ours.is_empty and theirs.is_empty)


def test_chi_shape_details(rng):
    points = annulus(rng, 800)
    t = outliner.Triangulation(points)
    chi = t.chi_shape(0.1)
    low, high = chi.edge_lengths
    assert chi.length == pytest.approx(low + 0.1 * (high - low))
    assert chi.geometry.is_valid
    union = shapely.union_all(shapely.polygons(points[chi.triangles]))
    assert union.area == pytest.approx(chi.geometry.area)
    # Every point on the boundary or inside.
    assert shapely.covers(chi.geometry.buffer(1e-9), shapely.points(points)).all()
    fewer = t.chi_shape(0.0, target_vertices=50)
    assert len(fewer.exterior) == 50
    by_length = t.chi_shape(length=chi.length)
    assert by_length.geometry.equals_exact(chi.geometry, 0)
    unlisted = t.chi_shape(0.1, triangles=False)
    assert unlisted.triangles is None and unlisted.geometry.equals_exact(chi.geometry, 0)
    with pytest.raises(ValueError, match="at most one"):
        t.chi_shape(0.1, length=1.0)
    with pytest.raises(ValueError):
        t.chi_shape(1.5)


def test_alpha_shape_of_a_grid_with_a_missing_centre():
    # 5 × 5 grid without its centre: at r² = ½ one region with a diamond hole.
    points = np.array([[i % 5, i // 5] for i in range(25) if i != 12], dtype=float)
    shape = outliner.alpha_shape(points, alpha_sq=0.5)
    assert shape.geom_type == "MultiPolygon" and len(shape.geoms) == 1
    assert len(shape.geoms[0].interiors) == 1
    assert shape.area == pytest.approx(14.0)
    listed = outliner.Triangulation(points).alpha_shape(alpha_sq=0.5)
    assert len(listed.triangles) == 28 and listed.geometry.equals_exact(shape, 0)
    assert outliner.Triangulation(points).alpha_shape(alpha_sq=0.5, triangles=False).triangles is None
    assert outliner.optimal_radius(points) == pytest.approx(np.sqrt(0.5))
    assert outliner.alpha_shape(points, radius=np.sqrt(0.5)).equals_exact(shape, 0)
    filled = outliner.alpha_shape(points, alpha_sq=0.5, hole_threshold=2.0)
    assert filled.area == pytest.approx(16.0)


def test_alpha_shape_optimal_covers_every_point_in_one_region(rng):
    points = annulus(rng, 3000)
    t = outliner.Triangulation(points)
    best = t.alpha_shape(optimal=True)
    assert len(best.geometry.geoms) == 1 and best.geometry.is_valid
    assert shapely.covers(best.geometry.buffer(1e-9), shapely.points(points)).all()
    assert len(best.geometry.geoms[0].interiors) >= 1  # the annulus' hole
    spectrum = t.alpha_spectrum()
    assert (np.diff(spectrum) > 0).all()
    assert best.radius in spectrum
    below = spectrum[np.searchsorted(spectrum, best.radius) - 1]
    smaller = t.alpha_shape(below)
    assert len(smaller.geometry.geoms) > 1 or not shapely.covers(
        smaller.geometry.buffer(1e-9), shapely.points(points)
    ).all()
    two = t.alpha_shape(optimal=True, components=2)
    assert two.radius <= best.radius


def test_alpha_shape_general_mode_has_singular_edges_and_isolated_points():
    points = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [4, 0.5], [1.4, 0.5]], dtype=float)
    shape = outliner.Triangulation(points).alpha_shape(0.75, mode="general")
    assert shape.geometry.geom_type == "GeometryCollection"
    polygons, edges, isolated = shape.geometry.geoms
    assert polygons.area == pytest.approx(1.0 + 0.2)
    assert 4 in shape.isolated_points
    assert isolated.geom_type == "MultiPoint"
    assert edges.geom_type == "MultiLineString"


def test_alpha_shape_parameters_are_checked(rng):
    points = rng.random((20, 2))
    for kwargs in [{}, {"radius": 1.0, "optimal": True}, {"radius": 1.0, "alpha_sq": 1.0}]:
        with pytest.raises(ValueError, match="exactly one"):
            outliner.alpha_shape(points, **kwargs)
    with pytest.raises(ValueError, match="non-negative"):
        outliner.alpha_shape(points, radius=-1.0)
    with pytest.raises(ValueError, match="non-negative"):
        outliner.alpha_shape(points, alpha_sq=float("nan"))
    with pytest.raises(ValueError, match="mode"):
        outliner.alpha_shape(points, radius=1.0, mode="fancy")
    with pytest.raises(ValueError, match="hole_threshold"):
        outliner.alpha_shape(points, radius=1.0, hole_threshold=-1)
    with pytest.raises(outliner.OutlinerError, match="no triangle"):
        outliner.alpha_shape([[0, 0], [1, 1], [2, 2]], optimal=True)


def test_voronoi_cells_tile_the_bounds(rng):
    points = rng.random((200, 2))
    points = np.vstack([points, points[:3]])  # three duplicates
    cells = outliner.voronoi(points, bounds=(-1, -1, 2, 2))
    assert len(cells) == len(points)
    assert all(cell.is_valid and cell.geom_type == "Polygon" for cell in cells)
    assert all(cells[200 + k].equals(cells[k]) for k in range(3))
    assert sum(c.area for c in cells[:200]) == pytest.approx(9.0)
    assert all(cell.covers(shapely.Point(p)) for cell, p in zip(cells, points))
    # Each cell's site is its nearest point (checked at the cell's centroid).
    centroids = shapely.get_coordinates(shapely.centroid(cells[:200]))
    nearest = np.argmin(((centroids[:, None, :] - points[None, :200, :]) ** 2).sum(-1), axis=1)
    assert (nearest == np.arange(200)).all()
    with pytest.raises(ValueError, match="bounds"):
        outliner.voronoi(points, bounds=(1, 0, 0, 1))


def test_crust_and_nn_crust_join_circle_neighbours():
    points = circle(60)
    for method in (outliner.Triangulation(points).crust, outliner.Triangulation(points).nn_crust):
        curves = method()
        assert len(curves.edges) == 60
        ((closed, vertices),) = curves.curves
        assert closed and sorted(vertices.tolist()) == list(range(60))
        steps = np.abs(np.diff(np.append(vertices, vertices[0])))
        assert set(steps.tolist()) <= {1, 59}
        assert len(curves.branch_vertices) == 0
    geometry = outliner.crust(points)
    assert geometry.geom_type == "MultiLineString" and geometry.geoms[0].is_closed


def test_crust_polygons_nest_curves_into_holes():
    points = np.vstack([circle(80, 2.0), circle(40, 0.8)])
    curves = outliner.Triangulation(points).crust()
    assert len(curves.curves) == 2
    area = curves.to_polygons()
    assert len(area.interiors) == 1
    assert area.area == pytest.approx(shapely.Polygon(circle(80, 2.0)).area - shapely.Polygon(circle(40, 0.8)).area)
    lines = outliner.nn_crust(points)
    assert len(lines.geoms) == 2
