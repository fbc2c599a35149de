"""The package against the Rust library itself, through the command line built from the
same sources (its JSON carries the library's index results). The binary is found through
OUTLINER_BIN (CI sets it); without it these tests are skipped."""

import json
import os
import subprocess

import numpy as np
import pytest

import outliner
from conftest import annulus, circle

BINARY = os.environ.get("OUTLINER_BIN")
pytestmark = pytest.mark.skipif(not BINARY, reason="OUTLINER_BIN is not set")


def run(tmp_path, points, *arguments):
    path = tmp_path / "points.txt"
    np.savetxt(path, points, fmt="%.17g")
    out = subprocess.run([BINARY, *arguments, str(path), "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def rings(polygons):
    return [[p["exterior"], *p["holes"]] for p in polygons]


def ours(polygons):
    return [[exterior.tolist(), *[h.tolist() for h in holes]] for exterior, holes in polygons]


def test_delaunay(tmp_path, rng):
    points = rng.random((2000, 2))
    cli = run(tmp_path, points, "delaunay")
    t = outliner.delaunay(points)
    assert sorted(map(sorted, cli["triangles"])) == sorted(map(sorted, t.simplices.tolist()))
    assert cli["hull"] == t.hull.tolist()
    assert sorted(cli["edges"]) == sorted(t.edges.tolist())


@pytest.mark.parametrize("arguments, kwargs", [(["--optimal"], {"optimal": True}), (["--radius", "0.07"], {"radius": 0.07})])
def test_alpha_shape(tmp_path, rng, arguments, kwargs):
    points = annulus(rng, 3000)
    cli = run(tmp_path, points, "alpha", *arguments)
    shape = outliner.Triangulation(points).alpha_shape(**kwargs)
    assert rings(cli["polygons"]) == ours(shape.polygons)
    assert sorted(map(sorted, cli["triangles"])) == sorted(map(sorted, shape.triangles.tolist()))


@pytest.mark.parametrize("ratio", ["0", "0.1", "0.4"])
def test_chi_shape(tmp_path, rng, ratio):
    points = annulus(rng, 3000)
    cli = run(tmp_path, points, "chi", "--ratio", ratio)
    shape = outliner.Triangulation(points).chi_shape(float(ratio), hole_order="jts")
    assert rings(cli["polygons"]) == [[shape.exterior.tolist(), *[h.tolist() for h in shape.holes]]]


@pytest.mark.parametrize("command", ["crust", "nn-crust"])
def test_curves(tmp_path, command):
    points = np.vstack([circle(90, 2.0), circle(45, 0.7, (0.3, 0.1))])
    cli = run(tmp_path, points, command)
    t = outliner.Triangulation(points)
    curves = t.crust() if command == "crust" else t.nn_crust()
    assert cli["edges"] == curves.edges.tolist()
    assert [(c["closed"], c["vertices"]) for c in cli["curves"]] == [(c, v.tolist()) for c, v in curves.curves]


def noisy_circles(rng):
    """Two circles sampled with radial noise: `auto` fits them."""
    parts = []
    for n, radius, centre in [(400, 2.0, (0.0, 0.0)), (200, 0.8, (0.3, 0.1))]:
        angle = np.linspace(0, 2 * np.pi, n, endpoint=False)
        r = radius * (1 + rng.uniform(-0.04, 0.04, n))
        parts.append(np.column_stack([centre[0] + r * np.cos(angle), centre[1] + r * np.sin(angle)]))
    return np.vstack(parts)


@pytest.mark.parametrize(
    "command, method, noisy",
    [
        (["hnn-crust"], "hnn-crust", False),
        (["strokes"], "strokes", False),
        (["fit"], "fit", True),
        (["curve"], "auto", False),
        (["curve"], "auto", True),
        (["curve", "--method", "strokes"], "strokes", True),
    ],
)
def test_curve_methods(tmp_path, rng, command, method, noisy):
    points = noisy_circles(rng) if noisy else np.vstack([circle(90, 2.0), circle(45, 0.7, (0.3, 0.1)), [[5.0, 5.0]]])
    cli = run(tmp_path, points, *command)
    curves = outliner.Triangulation(points).curve(method)
    assert cli["edges"] == curves.edges.tolist()
    assert [(c["closed"], c["vertices"]) for c in cli["curves"]] == [(c, v.tolist()) for c, v in curves.curves]
    assert cli["stats"]["branch_vertices"] == curves.branch_vertices.tolist()
    assert cli["parameters"]["method"] == curves.method
    assert cli["parameters"]["reason"] == curves.reason
    assert cli["left_out"] == {"noise": curves.noise.tolist(), "outliers": curves.outliers.tolist()}
    denoised = [(d["vertex"], d["point"]) for d in cli.get("denoised", [])]
    assert denoised == [(v, p) for v, p in zip(curves.denoised_vertices.tolist(), curves.denoised_points.tolist())]
    if noisy and method != "strokes":
        assert curves.method == "fit" and len(curves.noise) > 0 and denoised
    if not noisy:  # the points on no edge
        assert curves.outliers.tolist() == sorted(set(range(len(points))) - set(curves.edges.ravel().tolist()))
