import json

import numpy as np
import pytest
import shapely

import outliner


def test_float64_contiguous_array_is_used_in_place(rng):
    points = rng.random((50, 2))
    assert outliner.as_points(points) is points
    assert outliner.Triangulation(points).points is points


def test_other_layouts_and_dtypes_are_converted(rng):
    points = rng.random((50, 2))
    fortran = np.asfortranarray(points)
    assert outliner.delaunay(fortran).simplices.tolist() == outliner.delaunay(points).simplices.tolist()
    strided = np.column_stack([points, points])[:, ::2]
    assert np.array_equal(outliner.as_points(strided), strided)
    integers = np.array([[0, 0], [3, 0], [0, 3]], dtype=np.int32)
    assert outliner.as_points(integers).dtype == np.float64
    assert outliner.delaunay(integers).simplices.shape == (1, 3)
    assert outliner.delaunay([[0, 0], [3, 0], [0, 3]]).simplices.shape == (1, 3)
    assert outliner.as_points(points.astype(np.float32)).dtype == np.float64


def test_shapely_geometries_and_geo_interface(rng):
    points = rng.random((40, 2))
    expected = outliner.concave_hull(points, ratio=0.3)
    multipoint = shapely.MultiPoint(points)
    assert outliner.concave_hull(multipoint, ratio=0.3).equals_exact(expected, 0)
    array = shapely.points(points)
    assert outliner.concave_hull(array, ratio=0.3).equals_exact(expected, 0)
    assert outliner.concave_hull(list(array), ratio=0.3).equals_exact(expected, 0)

    class Foreign:
        """Something from another library that speaks __geo_interface__."""

        __geo_interface__ = json.loads(shapely.to_geojson(multipoint))

    assert outliner.concave_hull(Foreign(), ratio=0.3).equals_exact(expected, 0)

    class Features:
        __geo_interface__ = {
            "type": "FeatureCollection",
            "features": [
                {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": list(p)}}
                for p in points
            ],
        }

    assert outliner.concave_hull(Features(), ratio=0.3).equals_exact(expected, 0)


def test_geoseries_and_geodataframe(rng):
    geopandas = pytest.importorskip("geopandas")
    points = rng.random((40, 2))
    expected = outliner.alpha_shape(points, optimal=True)
    series = geopandas.GeoSeries(shapely.points(points))
    assert outliner.alpha_shape(series, optimal=True).equals_exact(expected, 0)
    frame = geopandas.GeoDataFrame({"k": range(40)}, geometry=series)
    assert outliner.alpha_shape(frame, optimal=True).equals_exact(expected, 0)


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.array([[0.0, 1.0], [np.nan, 2.0], [1.0, 1.0]]), "point 1: coordinate NaN is not a finite number"),
        (np.array([[0.0, 1.0], [2.0, np.inf], [1.0, 1.0]]), "point 1: coordinate inf is not a finite number"),
        (np.array([[0.0, 1.0], [1.0, 2.0], [-np.inf, 1.0]]), "point 2: coordinate -inf is not a finite number"),
        (np.zeros((4, 3)), "shape (n, 2)"),
        (np.zeros(6), "shape (n, 2)"),
        (np.zeros((2, 2, 2)), "shape (n, 2)"),
        (np.array([["a", "b"], ["c", "d"]]), "dtype <U1"),
        (np.array([[1 + 1j, 0], [0, 1]]), "dtype complex128"),
        (np.array([[True, False], [False, True]]), "dtype bool"),
        ([1, "x", None], "not a geometry"),
        ([[0, 0], [1]], ""),
    ],
)
@pytest.mark.parametrize(
    "function",
    [outliner.delaunay, outliner.concave_hull, lambda p: outliner.alpha_shape(p, radius=1.0), outliner.crust, outliner.nn_crust, outliner.hnn_crust, outliner.strokes, outliner.fit, outliner.curve, outliner.voronoi],
)
def test_bad_input_is_a_value_error(bad, message, function):
    with pytest.raises(ValueError, match=None if not message else __import__("re").escape(message)):
        function(bad)


def test_library_errors_are_outliner_errors():
    assert issubclass(outliner.OutlinerError, ValueError)
    with pytest.raises(outliner.OutlinerError):
        outliner.delaunay(np.array([[np.nan, 0.0]]))


def test_core_rejects_what_the_wrapper_would_convert():
    core = outliner._outliner.Triangulation
    with pytest.raises(ValueError, match="shape"):
        core(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="contiguous"):
        core(np.asfortranarray(np.random.default_rng(0).random((3, 2))))
    with pytest.raises(TypeError):
        core(np.zeros((3, 2), dtype=np.float32))
