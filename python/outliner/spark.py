"""Per-group shapes on a Spark DataFrame (PySpark's ``applyInPandas``): Spark brings every
group's rows to one Python worker, which computes its shape. Needs the ``spark`` extra
(``pip install ".[spark]"``) and a Java runtime (Spark 4 needs Java 17 or later)::

    from pyspark.sql import SparkSession
    import geopandas, shapely, outliner.spark

    spark = SparkSession.builder.getOrCreate()
    points = spark.read.parquet("points.parquet")        # columns: tree, x, y
    hulls = outliner.spark.by_group(points, "concave_hull", by="tree", ratio=0.2)
    table = hulls.toPandas()                              # tree, geometry as WKB bytes
    gdf = geopandas.GeoDataFrame(table, geometry=shapely.from_wkb(table.geometry), crs=3857)

Spark DataFrames hold no Python objects, so each shape comes back as WKB (``bytes``). The
result is lazy and its rows come in no particular order. Each group's points must fit one
worker's memory.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd
import shapely

from .groups import method_function, shapes_by_code


def by_group(
    frame: Any,
    method: str,
    by: str | list[str],
    x: str = "x",
    y: str = "y",
    **params: Any,
) -> Any:
    """One shape per group of a Spark DataFrame of points (lazy), with the arguments of
    :func:`outliner.dask.by_group`: a Spark DataFrame with the key column(s) ``by`` and the
    coordinate columns ``x``, ``y`` in, a Spark DataFrame with the key column(s) and
    ``geometry`` (WKB, binary) out, one row per group."""
    from pyspark.sql.types import BinaryType, StructField, StructType

    method_function(method)  # an unknown method fails now, not on a worker
    keys = [by] if isinstance(by, str) else list(by)
    schema = StructType([frame.schema[k] for k in keys] + [StructField("geometry", BinaryType())])

    def group_shape(part: pd.DataFrame) -> pd.DataFrame:
        coords = np.column_stack([part[x].to_numpy(np.float64), part[y].to_numpy(np.float64)])
        key = tuple(part[k].iloc[:1].tolist()[0] for k in keys)  # Python scalars
        name = key if len(keys) > 1 else key[0]
        (shape,) = shapes_by_code(coords, np.zeros(len(part), dtype=np.int64), 1, method, params, [name])
        row = {k: [v] for k, v in zip(keys, key)} | {"geometry": [shapely.to_wkb(shape)]}
        return pd.DataFrame(row)

    return frame.select(*keys, x, y).groupBy(*keys).applyInPandas(group_shape, schema)
