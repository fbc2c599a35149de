"""The per-group operation on PySpark (applyInPandas, a local two-core Spark) against the
single-process result. Skipped without PySpark or without a Java runtime."""

import os
import shutil
import sys

import numpy as np
import pytest
import shapely

import outliner
import outliner.spark
from test_groups import clustered, to_frame

pytest.importorskip("pyspark")
pytest.importorskip("pyarrow")
if shutil.which("java") is None and "JAVA_HOME" not in os.environ:
    pytest.skip("no Java runtime for Spark", allow_module_level=True)


@pytest.fixture(scope="module")
def spark():
    from pyspark.sql import SparkSession

    os.environ["PYSPARK_PYTHON"] = sys.executable  # the workers import this outliner
    session = (
        SparkSession.builder.master("local[2]")
        .config("spark.ui.enabled", "false")
        .config("spark.sql.shuffle.partitions", "4")
        .getOrCreate()
    )
    yield session
    session.stop()


@pytest.mark.parametrize("method, params", [("concave_hull", {"ratio": 0.2}), ("alpha_shape", {"optimal": True})])
def test_groups_on_spark_equal_one_process(spark, method, params):
    table = clustered(np.random.default_rng(11), 300, 12)
    expected = outliner.by_group(to_frame(table), method, by="key", **params)

    result = outliner.spark.by_group(spark.createDataFrame(table), method, by="key", **params)
    rows = result.toPandas().sort_values("key").reset_index(drop=True)

    assert list(rows.columns) == ["key", "geometry"]
    assert rows["key"].tolist() == expected["key"].tolist()
    same = shapely.equals_exact(
        shapely.normalize(shapely.from_wkb(rows["geometry"].to_numpy())),
        shapely.normalize(np.asarray(expected.geometry)),
        0,
    )
    assert same.all(), f"{(~same).sum()} groups differ"


def test_a_group_error_names_its_key(spark):
    table = clustered(np.random.default_rng(2), 3, 5)
    table.loc[table.key == 1, "x"] = np.nan
    result = outliner.spark.by_group(spark.createDataFrame(table), "concave_hull", by="key")
    with pytest.raises(Exception, match="group 1: point 0: coordinate NaN"):
        result.collect()


def test_unknown_method_fails_before_computing(spark):
    frame = spark.createDataFrame(clustered(np.random.default_rng(1), 3, 5))
    with pytest.raises(ValueError, match="method must be one of"):
        outliner.spark.by_group(frame, "magic", by="key")
