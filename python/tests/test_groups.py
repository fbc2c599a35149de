import numpy as np
import pandas as pd
import pytest
import shapely

import outliner
import outliner.groups

geopandas = pytest.importorskip("geopandas")


def clustered(rng, groups, per_group):
    """`per_group` points around each of `groups` centres, rows shuffled."""
    centres = rng.random((groups, 2)) * 1000
    keys = np.repeat(np.arange(groups), per_group)
    xy = centres[keys] + rng.normal(0, 3, (groups * per_group, 2))
    order = rng.permutation(len(keys))
    return pd.DataFrame({"key": keys[order], "x": xy[order, 0], "y": xy[order, 1]})


def to_frame(table, crs="EPSG:3857"):
    return geopandas.GeoDataFrame(
        table.drop(columns=["x", "y"]),
        geometry=geopandas.points_from_xy(table.x, table.y),
        crs=crs,
    )


@pytest.mark.parametrize(
    "method, params",
    [
        ("concave_hull", {"ratio": 0.3}),
        ("alpha_shape", {"optimal": True}),
        ("crust", {}),
        ("nn_crust", {}),
        ("hnn_crust", {}),
        ("strokes", {}),
        ("fit", {}),
        ("curve", {}),
        ("convex_hull", {}),
    ],
)
def test_by_group_equals_each_group_alone(rng, method, params):
    table = clustered(rng, 12, 40)
    frame = to_frame(table)
    result = outliner.by_group(frame, method, by="key", **params)
    assert isinstance(result, geopandas.GeoDataFrame)
    assert result.crs == frame.crs
    assert list(result.columns) == ["key", "geometry"]
    assert result["key"].tolist() == list(range(12))
    function = outliner.groups.method_function(method)
    for key, shape in zip(result["key"], result.geometry):
        rows = table[table.key == key]
        alone = function(rows[["x", "y"]].to_numpy(), **params)
        assert shapely.normalize(shape).equals_exact(shapely.normalize(alone), 0)


def test_by_group_with_two_keys_and_missing_keys(rng):
    table = clustered(rng, 6, 30)
    table["zone"] = np.where(table.key % 2 == 0, "even", None)
    frame = to_frame(table, crs="EPSG:25832")
    result = outliner.by_group(frame, "concave_hull", by=["zone", "key"])
    assert result.crs.to_epsg() == 25832
    assert len(result) == 6
    assert set(result["zone"].dropna()) == {"even"} and result["zone"].isna().sum() == 3
    # Every point is inside its group's hull: none was dropped.
    for (zone, key), shape in zip(zip(result["zone"], result["key"]), result.geometry):
        rows = frame[frame.key == key]
        assert shape.buffer(1e-9).covers(shapely.MultiPoint(shapely.get_coordinates(rows.geometry)))


def test_by_group_reports_the_group_of_an_error(rng):
    table = clustered(rng, 3, 10)
    table.loc[table.key == 2, ["x", "y"]] = [[float(i), float(i)] for i in range(10)]
    frame = to_frame(table)
    with pytest.raises(ValueError, match="group 2: the input has no triangle"):
        outliner.by_group(frame, "alpha_shape", by="key", optimal=True)
    with pytest.raises(ValueError, match="method must be one of"):
        outliner.by_group(frame, "magic", by="key")


def test_lon_lat_groups_use_metres(rng):
    table = clustered(rng, 4, 60)
    table["x"] = 8.5 + table.x / 1e5  # about a kilometre across: degrees near Zurich
    table["y"] = 47.4 + table.y / 1e5
    frame = to_frame(table, crs="EPSG:4326")
    result = outliner.by_group(frame, "alpha_shape", by="key", radius=2.0)  # 2 m, not 2°
    for key, shape in zip(result["key"], result.geometry):
        rows = table[table.key == key][["x", "y"]].to_numpy()
        alone = outliner.alpha_shape(rows, radius=2.0, geographic=True)
        assert shapely.normalize(shape).equals_exact(shapely.normalize(alone), 0)
        assert not alone.equals(outliner.alpha_shape(rows, radius=2.0))
