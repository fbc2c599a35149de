"""The curve methods beyond crust and NN-crust: HNN-crust, strokes, fit and the automatic
choice, with the points they leave out and the positions they move."""

import numpy as np
import pytest
import shapely

import outliner
from conftest import circle


def l_stroke():
    """Two arms of 8 samples at a right angle, ends open: one open curve of 15 points."""
    arm = np.arange(8, dtype=float)
    return np.vstack([np.column_stack([arm, np.zeros(8)]), np.column_stack([np.zeros(7), arm[1:]])])


def noisy_circle(rng, n=400, noise=0.04):
    """n samples of the unit circle, each pushed off it radially by up to ``noise``."""
    angle = np.linspace(0, 2 * np.pi, n, endpoint=False)
    radius = 1 + rng.uniform(-noise, noise, n)
    return np.column_stack([radius * np.cos(angle), radius * np.sin(angle)])


def test_strokes_keep_a_corner_and_open_ends():
    points = l_stroke()
    curves = outliner.Triangulation(points).strokes()
    ((closed, vertices),) = curves.curves
    assert not closed and sorted(vertices.tolist()) == list(range(15))
    assert {vertices[0], vertices[-1]} == {7, 14}  # the arms' far ends
    assert len(curves.edges) == 14 and len(curves.branch_vertices) == 0
    assert curves.method == "strokes" and curves.reason == "requested"
    assert len(curves.outliers) == 0 and len(curves.noise) == 0
    line = outliner.strokes(points)
    assert line.geom_type == "MultiLineString" and not line.geoms[0].is_closed
    assert line.length == pytest.approx(14.0)


def test_strokes_join_a_t_junction():
    # A bar of 15 samples and a stem of 7 stopping 1.5 spacings short of its middle.
    bar = np.column_stack([np.arange(-7, 8, dtype=float), np.zeros(15)])
    stem = np.column_stack([np.zeros(7), -0.5 - np.arange(1, 8, dtype=float)])
    curves = outliner.Triangulation(np.vstack([bar, stem])).strokes()
    assert curves.branch_vertices.tolist() == [7]  # the bar's middle sample, (0, 0)
    assert len(curves.edges) == 21 and len(curves.curves) == 3
    assert all(vertices[0] == 7 or vertices[-1] == 7 for _, vertices in curves.curves)


def test_hnn_crust_closes_a_circle_and_leaves_an_arc_open():
    curves = outliner.Triangulation(circle(60)).hnn_crust()
    ((closed, vertices),) = curves.curves
    assert closed and sorted(vertices.tolist()) == list(range(60))
    assert curves.method == "hnn-crust"
    arc = circle(60)[:20]
    ((closed, vertices),) = outliner.Triangulation(arc).hnn_crust().curves
    assert not closed and {vertices[0], vertices[-1]} == {0, 19}
    assert outliner.hnn_crust(arc).length == pytest.approx(shapely.LineString(arc).length)


def test_fit_accounts_for_every_point_and_denoises(rng):
    points = noisy_circle(rng)
    t = outliner.Triangulation(points)
    f = t.fit()
    assert f.method == "fit"
    ((closed, vertices),) = f.curves
    assert closed
    # Every point is on the curve, noise or an outlier, and only one of them.
    parts = [vertices, f.noise, f.outliers]
    assert sum(len(p) for p in parts) == len(points)
    assert sorted(np.concatenate(parts).tolist()) == list(range(len(points)))
    assert len(f.noise) > 0
    # The moved vertices are the curve's, and they lie nearer the true circle than the
    # samples do.
    assert f.denoised_vertices.tolist() == sorted(vertices.tolist())
    assert f.denoised_points.shape == (len(vertices), 2)
    before = np.abs(np.hypot(*points.T) - 1)
    after = np.abs(np.hypot(*f.denoised_points.T) - 1)
    assert np.median(after) < 0.75 * np.median(before)
    # geometry runs through the input points, denoised_geometry through the new ones.
    assert set(map(tuple, shapely.get_coordinates(f.geometry))) <= set(map(tuple, points))
    moved = shapely.get_coordinates(f.denoised_geometry)
    assert set(map(tuple, moved)) == set(map(tuple, f.denoised_points))
    assert outliner.fit(points).equals_exact(f.denoised_geometry, 0)
    assert outliner.fit(points, denoised=False).equals_exact(f.geometry, 0)
    disc = f.to_polygons(denoised=True)
    assert disc.area == pytest.approx(shapely.Polygon(f.denoised_geometry.geoms[0]).area)
    assert disc.area == pytest.approx(np.pi, rel=0.05)  # a polygon on the thinned vertices


def test_auto_fits_noisy_samples_and_joins_clean_ones(rng):
    noisy = outliner.Triangulation(noisy_circle(rng)).curve()
    assert noisy.method == "fit" and noisy.reason.endswith("noisy and broken, fitted")
    assert "zigzag" in noisy.reason
    # Clean samples: crust and strokes have as many defects (the stroke's two open ends),
    # and a tie goes to the crust.
    clean = outliner.Triangulation(l_stroke()).curve("auto")
    assert clean.method == "crust" and clean.reason.endswith("joined as sampled")
    assert len(clean.edges) == 14
    assert outliner.curve(l_stroke()).equals_exact(outliner.crust(l_stroke()), 0)


@pytest.mark.parametrize("method", ["crust", "nn-crust", "hnn-crust", "strokes", "fit", "auto"])
def test_every_method_by_name(method):
    points = np.vstack([circle(90, 2.0), circle(45, 0.7, (0.3, 0.1))])
    curves = outliner.Triangulation(points).curve(method)
    assert len(curves.curves) == 2 and all(closed for closed, _ in curves.curves)
    assert curves.method == (method if method != "auto" else "crust")
    assert len(curves.to_polygons().interiors) == 1


def test_unconnected_points_are_outliers():
    # A circle and one far point: strokes take no edge much longer than their neighbours',
    # while the HNN-crust joins every point to its nearest neighbour.
    points = np.vstack([circle(40), [[10.0, 10.0]]])
    assert outliner.Triangulation(points).strokes().outliers.tolist() == [40]
    hnn = outliner.Triangulation(points).hnn_crust()
    assert len(hnn.outliers) == 0 and 40 in hnn.edges


def test_unknown_method_is_a_value_error():
    with pytest.raises(ValueError, match='unknown curve method "spline": one of crust, nn-crust'):
        outliner.Triangulation(circle(10)).curve("spline")


def test_geographic_fit_moves_points_in_degrees(rng):
    metres = noisy_circle(rng) * 500
    points = np.column_stack([8.54 + metres[:, 0] / 75_000, 47.37 + metres[:, 1] / 111_000])
    f = outliner.Triangulation(points, geographic=True).fit()
    assert len(f.curves) == 1 and len(f.noise) > 0
    shift = np.abs(f.denoised_points - points[f.denoised_vertices]).max()
    assert 0 < shift < 1e-3  # degrees: at most about 20 m × 1/75 000
