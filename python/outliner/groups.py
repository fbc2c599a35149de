"""Per-group shapes of a GeoDataFrame of points: one shape per value of a key column.

>>> import geopandas as gpd, numpy as np, outliner.groups
>>> rng = np.random.default_rng(1)
>>> xy = rng.random((200, 2))
>>> points = gpd.GeoDataFrame({"tree": np.repeat(["oak", "elm"], 100)},
...                           geometry=gpd.points_from_xy(xy[:, 0], xy[:, 1]), crs=3857)
>>> hulls = outliner.groups.by_group(points, "concave_hull", by="tree", ratio=0.3)
>>> list(hulls["tree"]), hulls.crs.to_epsg()
(['elm', 'oak'], 3857)
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np
import shapely

METHODS = ("alpha_shape", "concave_hull", "crust", "nn_crust", "hnn_crust", "strokes", "fit", "curve", "convex_hull")


def method_function(method: str) -> Callable[..., shapely.Geometry]:
    """The function of ``outliner`` (points, **params) → geometry that ``method`` names."""
    import outliner

    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}; got {method!r}")
    if method == "convex_hull":
        return lambda points: shapely.convex_hull(shapely.MultiPoint(points))
    return getattr(outliner, method)


def shapes_by_code(
    coords: np.ndarray,
    codes: np.ndarray,
    groups: int,
    method: str,
    params: dict,
    keys: list,
) -> list:
    """One shape per group code ``0..groups``: the points whose code is ``g`` go into
    group ``g`` (all of them: the grouping drops none). ``keys`` name the groups in
    errors."""
    function = method_function(method)
    order = np.argsort(codes, kind="stable")
    starts = np.searchsorted(codes[order], np.arange(groups + 1))
    shapes = []
    for g in range(groups):
        points = np.ascontiguousarray(coords[order[starts[g] : starts[g + 1]]])
        try:
            shapes.append(function(points, **params))
        except ValueError as e:
            raise type(e)(f"group {keys[g]!r}: {e}") from e
    return shapes


def by_group(frame: Any, method: str, by: str | list[str], **params: Any) -> Any:
    """One shape per group of a GeoDataFrame of points.

    Args:
        frame: a GeoDataFrame whose geometries are points (or any geometries: all their
            vertices count as points of their row's group).
        method: ``"concave_hull"``, ``"alpha_shape"``, a curve method (``"crust"``,
            ``"nn_crust"``, ``"hnn_crust"``, ``"strokes"``, ``"fit"``, or ``"curve"``, the
            automatic choice) or ``"convex_hull"``.
        by: the key column, or a list of them. Missing keys form their own group.
        **params: passed to the method, e.g. ``ratio=0.2`` or ``optimal=True``. In a
            geographic CRS (lon/lat) ``geographic=True`` is the default: radii in metres.

    Returns:
        A GeoDataFrame with the key column(s) and ``geometry``, one row per group sorted by
        key, in the input's CRS.
    """
    import geopandas as gpd

    keys = [by] if isinstance(by, str) else list(by)
    if method != "convex_hull" and frame.crs is not None and frame.crs.is_geographic:
        params.setdefault("geographic", True)  # lon/lat: lengths in metres
    grouper = frame.groupby(keys, sort=True, dropna=False)
    row_codes = grouper.ngroup().to_numpy()
    coords, rows = shapely.get_coordinates(np.asarray(frame.geometry), return_index=True)
    index = grouper.size().index
    shapes = shapes_by_code(coords, row_codes[rows], len(index), method, params, list(index))
    table = index.to_frame(index=False)
    return gpd.GeoDataFrame(table, geometry=shapes, crs=frame.crs)
