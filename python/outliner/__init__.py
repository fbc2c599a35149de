"""Shapes of planar point sets: exact Delaunay triangulation, Voronoi cells, α-shapes,
concave hulls (χ-shapes), and curves from samples (crust, NN-crust, HNN-crust, strokes,
fit, or the automatic choice), with NumPy in and Shapely out.

Every function takes points as an ``(n, 2)`` array (a float64 C-contiguous array is read
in place), a Shapely geometry (``MultiPoint``, or any geometry's vertices), a GeoSeries or
GeoDataFrame, or anything with ``__geo_interface__``. The computation runs in Rust with the
GIL released. Bad input (NaN, infinities, wrong shape or dtype) raises ``ValueError``;
errors from the library are :class:`OutlinerError` (a ``ValueError``) with its message.

>>> import numpy as np, outliner
>>> square = np.array([[0, 0], [4, 0], [4, 4], [0, 4], [1, 1]], dtype=float)
>>> outliner.delaunay(square).simplices.shape
(4, 3)
>>> outliner.concave_hull(square, ratio=1.0).area  # ratio 1 is the convex hull
16.0

For the index arrays behind a result, build a :class:`Triangulation` once and ask it:
``Triangulation(points).alpha_shape(optimal=True).triangles``.
"""

from __future__ import annotations

from functools import cached_property
from typing import Any, Literal

import numpy as np
import shapely

from . import _outliner
from ._outliner import OutlinerError
from ._points import as_points

__all__ = [
    "AlphaShape",
    "ChiShape",
    "CurveSet",
    "OutlinerError",
    "Triangulation",
    "alpha_shape",
    "alpha_spectrum",
    "as_points",
    "by_group",
    "concave_hull",
    "crust",
    "curve",
    "delaunay",
    "fit",
    "hnn_crust",
    "nn_crust",
    "optimal_radius",
    "strokes",
    "voronoi",
]


def _polygon(points: np.ndarray, rings: tuple) -> shapely.Polygon:
    exterior, holes = rings
    return shapely.Polygon(points[exterior], [points[h] for h in holes])


def _multipolygon(points: np.ndarray, polygons: list) -> shapely.MultiPolygon:
    return shapely.MultiPolygon([_polygon(points, p) for p in polygons])


class AlphaShape:
    """An α-shape at one radius, with the indices behind it.

    Attributes:
        radius: the radius of the carving disk (the shape's α in Edelsbrunner's sense).
        alpha_sq: the same as a squared radius (CGAL's and PostGIS's convention).
        polygons: per polygon ``(exterior, [holes])``, each ring an index array into the
            points, the exterior counter-clockwise, holes clockwise, largest area first.
        triangles: ``(m, 3)`` indices of the shape's triangles (None when not asked for).
        singular_edges: ``(e, 2)`` indices of the edges on no triangle (general mode).
        isolated_points: indices of the points on no edge nor triangle (general mode).
    """

    def __init__(self, points: np.ndarray, raw: dict, general: bool):
        self._points = points
        self._general = general
        self.alpha_sq: float = raw["alpha_sq"]
        self.radius: float = float(np.sqrt(self.alpha_sq))
        self.polygons: list = raw["polygons"]
        self.triangles: np.ndarray | None = raw["triangles"]
        self.singular_edges: np.ndarray = raw["singular_edges"]
        self.isolated_points: np.ndarray = raw["isolated_points"]

    @cached_property
    def geometry(self) -> shapely.Geometry:
        """The regularized shape as a MultiPolygon; in general mode a GeometryCollection of
        that MultiPolygon, the singular edges (MultiLineString) and the isolated points
        (MultiPoint)."""
        shape = _multipolygon(self._points, self.polygons)
        if not self._general:
            return shape
        edges = shapely.MultiLineString(list(self._points[self.singular_edges]))
        isolated = shapely.MultiPoint(self._points[self.isolated_points])
        return shapely.GeometryCollection([shape, edges, isolated])


class ChiShape:
    """A χ-shape (concave hull), with the indices behind it.

    Attributes:
        exterior: index array of the outer ring, counter-clockwise.
        holes: index arrays of the holes, clockwise.
        length: the edge-length threshold the erosion used.
        edge_lengths: ``(min, max)`` of the Delaunay edge lengths (what ``ratio`` scales).
        triangles: ``(m, 3)`` indices of the shape's triangles (None when not asked for).
    """

    def __init__(self, points: np.ndarray, raw: dict):
        self._points = points
        ((self.exterior, self.holes),) = raw["polygon"]
        self.length: float = raw["length"]
        self.edge_lengths: tuple = tuple(raw["edge_lengths"])
        self.triangles: np.ndarray | None = raw["triangles"]

    @cached_property
    def geometry(self) -> shapely.Polygon:
        """The shape as a Shapely Polygon."""
        return _polygon(self._points, (self.exterior, self.holes))


CurveMethod = Literal["auto", "crust", "nn-crust", "hnn-crust", "strokes", "fit"]


class CurveSet:
    """Curves reconstructed from samples, with the indices behind them and an account of
    how they were made.

    Attributes:
        edges: ``(e, 2)`` indices, ``i < j``, sorted.
        curves: per curve ``(closed, indices)``, the vertices in order along it.
        branch_vertices: indices of the vertices with more than two edges.
        method: the method that ran (after ``"auto"``, the one it chose).
        reason: why it ran: ``"requested"``, or the measurements behind the automatic
            choice.
        noise: indices of the points left out because a curve vertex next to them
            stands for them (``fit``).
        outliers: indices of the points on no curve for any other reason (for the methods
            that keep every point, the points they left unconnected).
        denoised_vertices: indices of the curve vertices the method moved (``fit``).
        denoised_points: ``(k, 2)`` their new positions, in the input's coordinates.
    """

    def __init__(self, points: np.ndarray, raw: dict, projection: Any = None):
        self._points = points
        self.edges: np.ndarray = raw["edges"]
        self.curves: list = raw["curves"]
        self.branch_vertices: np.ndarray = raw["branch_vertices"]
        self.method: str = raw["method"]
        self.reason: str = raw["reason"]
        self.noise: np.ndarray = raw["noise"]
        self.outliers: np.ndarray = raw["outliers"]
        self.denoised_vertices, moved = raw["denoised"]
        if projection is not None and len(moved):
            moved = projection.inverse(np.ascontiguousarray(moved))
        self.denoised_points: np.ndarray = moved

    def _positions(self, denoised: bool) -> np.ndarray:
        if not denoised or len(self.denoised_vertices) == 0:
            return self._points
        positions = self._points.copy()
        positions[self.denoised_vertices] = self.denoised_points
        return positions

    def _lines(self, denoised: bool) -> shapely.MultiLineString:
        positions = self._positions(denoised)
        lines = []
        for closed, vertices in self.curves:
            ring = np.append(vertices, vertices[0]) if closed else vertices
            lines.append(positions[ring])
        return shapely.MultiLineString(lines)

    @cached_property
    def geometry(self) -> shapely.MultiLineString:
        """Every curve as a LineString through the input points (a closed one repeats its
        first point at the end)."""
        return self._lines(denoised=False)

    @cached_property
    def denoised_geometry(self) -> shapely.MultiLineString:
        """The curves through the denoised positions where the method moved the points,
        the input points elsewhere (the same as :attr:`geometry` for every method but
        ``fit``)."""
        return self._lines(denoised=True)

    def to_polygons(self, denoised: bool = False) -> shapely.Geometry:
        """The closed curves nested into polygons with holes (a curve inside another is
        its hole, one inside that an island), by Shapely's ``build_area``; through the
        denoised positions if ``denoised``."""
        positions = self._positions(denoised)
        rings = [positions[np.append(v, v[0])] for closed, v in self.curves if closed]
        return shapely.build_area(shapely.MultiLineString(rings))


class Triangulation:
    """The exact Delaunay triangulation of a point set, and every shape built on it.

    Vertex ids are input indices. Points that repeat an earlier point exactly are merged
    onto it (listed in :attr:`duplicates`); none is dropped silently.

    With ``geographic=True`` the points are longitude/latitude: they are triangulated in a
    local transverse Mercator projection (metres, :attr:`projection`), so every length
    (radius, ``length=``, thresholds as square metres) is in metres, while the results'
    vertices are the input points themselves, in degrees.

    >>> t = Triangulation([[0, 0], [1, 0], [0, 1], [1, 1]])
    >>> t.simplices.shape, list(t.hull)
    ((2, 3), [0, 1, 3, 2])
    """

    def __init__(self, points: Any, geographic: bool = False):
        self.points: np.ndarray = as_points(points)
        self.projection = _outliner.LocalProjection(self.points) if geographic else None
        metric = self.points if self.projection is None else self.projection.forward(self.points)
        self._core = _outliner.Triangulation(metric)

    def __len__(self) -> int:
        return len(self._core)

    @property
    def is_collinear(self) -> bool:
        """Whether every point lies on one line (there is then no triangle)."""
        return self._core.is_collinear

    @cached_property
    def simplices(self) -> np.ndarray:
        """``(m, 3)`` int64 indices, each triangle counter-clockwise (SciPy's
        ``Delaunay.simplices``)."""
        return self._core.simplices()

    @cached_property
    def neighbors(self) -> np.ndarray:
        """``(m, 3)``: the triangle opposite each corner, -1 across the hull (SciPy's
        ``Delaunay.neighbors``)."""
        return self._core.neighbors()

    @cached_property
    def hull(self) -> np.ndarray:
        """The convex hull's vertex indices, counter-clockwise from the smallest."""
        return self._core.hull()

    @cached_property
    def convex_hull(self) -> np.ndarray:
        """The hull's edges as ``(k, 2)`` indices (SciPy's ``Delaunay.convex_hull``)."""
        h = self.hull
        if self.is_collinear:
            return np.stack([h[:-1], h[1:]], axis=1)
        return np.stack([h, np.roll(h, -1)], axis=1)

    @cached_property
    def edges(self) -> np.ndarray:
        """Every Delaunay edge once, ``(e, 2)`` with ``i < j``."""
        return self._core.edges()

    @cached_property
    def duplicates(self) -> np.ndarray:
        """``(d, 2)`` rows ``[merged, kept]``: point ``merged`` repeats point ``kept``."""
        return self._core.duplicates()

    @cached_property
    def triangles(self) -> np.ndarray:
        """The triangles as an array of Shapely Polygons, in the order of
        :attr:`simplices`."""
        return shapely.polygons(self.points[self.simplices])

    def voronoi(self, bounds: tuple[float, float, float, float] | None = None) -> np.ndarray:
        """The Voronoi cell of every input point, clipped to ``bounds``: an array of
        Shapely Polygons aligned with the input (a duplicate gets its kept point's cell).

        Args:
            bounds: ``(xmin, ymin, xmax, ymax)``, Shapely's ``bounds`` order. Default: the
                points' box grown by a tenth of its larger side on every side.
        """
        if self.projection is not None:
            if bounds is not None:
                raise ValueError("geographic Voronoi cells are clipped to the points' box: give no bounds")
            metric = self.projection.forward(self.points)
            cells = self._core.voronoi_cells(_default_bounds(metric))
            cells = [self.projection.inverse(np.ascontiguousarray(c)) for c in cells]
        else:
            if bounds is None:
                bounds = _default_bounds(self.points)
            cells = self._core.voronoi_cells(tuple(float(b) for b in bounds))
        for merged, kept in self.duplicates:
            cells[merged] = cells[kept]
        cells = [shapely.Polygon(c) if len(c) >= 3 else shapely.Polygon() for c in cells]
        return np.array(cells, dtype=object)

    def alpha_spectrum(self) -> np.ndarray:
        """The critical radii in increasing order: between two consecutive ones every
        α-shape is the same (CGAL's spectrum, as radii rather than squared)."""
        return np.sqrt(self._core.alpha_spectrum())

    def optimal_radius(self, components: int = 1) -> float:
        """The smallest radius at which the regularized α-shape has at most
        ``components`` regions and covers every point (CGAL's ``find_optimal_alpha``
        conditions, computed exactly)."""
        return self.alpha_shape(optimal=True, components=components, triangles=False).radius

    def alpha_shape(
        self,
        radius: float | None = None,
        *,
        alpha_sq: float | None = None,
        optimal: bool = False,
        components: int = 1,
        mode: Literal["regularized", "general"] = "regularized",
        hole_threshold: float = 0.0,
        region_threshold: float = 0.0,
        triangles: bool = True,
    ) -> AlphaShape:
        """The α-shape, with its indices; see :func:`alpha_shape`. With
        ``triangles=False`` the triangle list is not made (at 10⁶ points it costs about a
        tenth of the call)."""
        if sum(x is not None for x in (radius, alpha_sq)) + bool(optimal) != 1:
            raise ValueError("give exactly one of radius=, alpha_sq= and optimal=True")
        if mode not in ("regularized", "general"):
            raise ValueError(f"mode must be 'regularized' or 'general', got {mode!r}")
        if radius is not None:
            radius = float(radius)
            if not radius >= 0:
                raise ValueError(f"radius must be a non-negative number, got {radius}")
            alpha_sq = radius * radius
        if components < 1:
            raise ValueError(f"components must be at least 1, got {components}")
        general = mode == "general"
        raw = self._core.alpha_shape(
            None if alpha_sq is None else float(alpha_sq),
            int(components),
            general,
            float(hole_threshold),
            float(region_threshold),
            bool(triangles),
        )
        return AlphaShape(self.points, raw, general)

    def chi_shape(
        self,
        ratio: float | None = None,
        *,
        length: float | None = None,
        grid_factor: float | None = None,
        allow_holes: bool = False,
        hole_order: Literal["geos", "jts"] = "geos",
        target_vertices: int | None = None,
        triangles: bool = True,
    ) -> ChiShape:
        """The χ-shape (concave hull) with its indices; see :func:`concave_hull`.

        Args:
            ratio: λ in [0, 1] scaling between the shortest and longest Delaunay edge
                (Shapely's ``ratio``); default 0.
            length: an absolute edge-length threshold instead (JTS ``maxEdgeLength``).
            grid_factor: a multiple of √(hull area / n) instead.
            allow_holes: let holes open from inside.
            hole_order: ``"geos"`` seeds holes as GEOS does (shortest edge first, to
                reproduce Shapely), ``"jts"`` longest first.
            target_vertices: stop eroding when the outline has this many vertices.
            triangles: whether to list the shape's triangles (at 10⁶ points they cost about
                a tenth of the call).
        """
        if hole_order not in ("geos", "jts"):
            raise ValueError(f"hole_order must be 'geos' or 'jts', got {hole_order!r}")
        raw = self._core.chi_shape(
            None if ratio is None else float(ratio),
            None if length is None else float(length),
            None if grid_factor is None else float(grid_factor),
            bool(allow_holes),
            hole_order == "geos",
            None if target_vertices is None else int(target_vertices),
            bool(triangles),
        )
        return ChiShape(self.points, raw)

    def curve(self, method: CurveMethod = "auto") -> CurveSet:
        """Curves through the points taken as samples; see :func:`curve`."""
        return CurveSet(self.points, self._core.curve(method), self.projection)

    def crust(self) -> CurveSet:
        """The crust of the points as samples of curves; see :func:`crust`."""
        return self.curve("crust")

    def nn_crust(self) -> CurveSet:
        """The NN-crust of the points as samples of curves; see :func:`nn_crust`."""
        return self.curve("nn-crust")

    def hnn_crust(self) -> CurveSet:
        """The HNN-crust of the points as samples of curves; see :func:`hnn_crust`."""
        return self.curve("hnn-crust")

    def strokes(self) -> CurveSet:
        """Strokes through the points (open ends, corners, T-junctions); see
        :func:`strokes`."""
        return self.curve("strokes")

    def fit(self) -> CurveSet:
        """Curves fitted through noisy samples, with the points left out and the denoised
        positions; see :func:`fit`."""
        return self.curve("fit")


def _default_bounds(points: np.ndarray) -> tuple[float, float, float, float]:
    if len(points) == 0:
        return (0.0, 0.0, 0.0, 0.0)
    low, high = points.min(axis=0), points.max(axis=0)
    margin = 0.1 * float((high - low).max()) or 1.0
    return (low[0] - margin, low[1] - margin, high[0] + margin, high[1] + margin)


def delaunay(points: Any, geographic: bool = False) -> Triangulation:
    """The exact Delaunay triangulation: ``.simplices`` (SciPy's shape), ``.neighbors``,
    ``.hull``, ``.convex_hull``, ``.duplicates``, ``.edges`` and ``.triangles`` (Shapely
    Polygons).

    In general position (no four points on a circle) the triangles are SciPy's
    ``Delaunay(points).simplices`` as sets; on cocircular points SciPy (Qhull) joggles or
    triangulates arbitrarily, while this triangulation breaks ties by the points
    themselves, exactly.
    """
    return Triangulation(points, geographic)


def voronoi(
    points: Any, bounds: tuple[float, float, float, float] | None = None, geographic: bool = False
) -> np.ndarray:
    """The Voronoi cells clipped to ``bounds`` ``(xmin, ymin, xmax, ymax)``: an array of
    Shapely Polygons aligned with the input points."""
    return Triangulation(points, geographic).voronoi(bounds)


def alpha_shape(
    points: Any,
    radius: float | None = None,
    *,
    alpha_sq: float | None = None,
    optimal: bool = False,
    components: int = 1,
    mode: Literal["regularized", "general"] = "regularized",
    hole_threshold: float = 0.0,
    region_threshold: float = 0.0,
    geographic: bool = False,
) -> shapely.Geometry:
    """The α-shape of the points as a Shapely MultiPolygon (valid, with holes).

    Give exactly one of:
        radius: the radius of the carving disk (MATLAB's ``alphaShape`` ``Alpha``; the
            ``alphashape`` package's ``alpha`` is its inverse, 1 / radius);
        alpha_sq: the squared radius (CGAL, PostGIS ``ST_AlphaShape``);
        optimal: the smallest radius giving at most ``components`` regions that cover every
            point (exact; CGAL's ``find_optimal_alpha`` returns the next spectrum value).

    A triangle belongs to the shape when its circumradius is at most the radius (CGAL's
    rule; ``alphashape`` keeps it only when strictly below, so the two differ on ties).

    Args:
        mode: ``"general"`` adds singular edges and isolated points (GeometryCollection).
        hole_threshold: holes of at most this area are filled (MATLAB's HoleThreshold).
        region_threshold: regions of at most this area are dropped (RegionThreshold).
        geographic: the points are longitude/latitude; radii and areas are in metres (see
            :class:`Triangulation`).
    """
    return (
        Triangulation(points, geographic)
        .alpha_shape(
            radius,
            alpha_sq=alpha_sq,
            optimal=optimal,
            components=components,
            mode=mode,
            hole_threshold=hole_threshold,
            region_threshold=region_threshold,
            triangles=False,
        )
        .geometry
    )


def alpha_spectrum(points: Any) -> np.ndarray:
    """The critical radii of the points' α-shapes, increasing."""
    return Triangulation(points).alpha_spectrum()


def optimal_radius(points: Any, components: int = 1) -> float:
    """The smallest radius whose α-shape has at most ``components`` regions covering every
    point."""
    return Triangulation(points).optimal_radius(components)


def concave_hull(
    geometry: Any, ratio: float = 0.0, allow_holes: bool = False, geographic: bool = False
) -> shapely.Geometry:
    """A drop-in for ``shapely.concave_hull(geometry, ratio, allow_holes)``: the χ-shape
    of the geometry's vertices.

    The polygons are GEOS's (Shapely 2, GEOS ≥ 3.11): the same erosion of the Delaunay
    triangulation by edges longer than ``min + ratio·(max − min)``, holes seeded in GEOS's
    order. Where they differ: an array or GeoSeries is taken as *one* point set (Shapely
    would return one hull per element); on cocircular points (ties) the triangulations may
    differ, this one breaking ties by the points themselves; ring start vertices may
    differ (compare with ``normalize()``). Fewer than three distinct points or collinear
    points give the convex hull (a Point or a LineString), as in Shapely.
    """
    t = Triangulation(geometry, geographic)
    if t.is_collinear:
        return _degenerate_hull(t)
    return t.chi_shape(ratio, allow_holes=allow_holes, triangles=False).geometry


def _degenerate_hull(t: Triangulation) -> shapely.Geometry:
    hull = t.hull
    if len(hull) == 0:
        return shapely.Polygon()
    if len(hull) == 1:
        return shapely.Point(t.points[hull[0]])
    return shapely.LineString(t.points[[hull[0], hull[-1]]])


def crust(points: Any, geographic: bool = False) -> shapely.MultiLineString:
    """The crust (Amenta, Bern & Eppstein 1998) of points sampled along curves: the
    curves as a MultiLineString (closed curves repeat their first point). Exact for an
    ε-sample of smooth closed curves with ε ≤ 0.25. For polygons from the closed curves:
    ``Triangulation(points).crust().to_polygons()``."""
    return Triangulation(points, geographic).crust().geometry


def nn_crust(points: Any, geographic: bool = False) -> shapely.MultiLineString:
    """The NN-crust (Dey & Kumar 1999): each point joined to its nearest neighbour and to
    its nearest neighbour on the other side; exact for ε < 1/3. A MultiLineString."""
    return Triangulation(points, geographic).nn_crust().geometry


def hnn_crust(points: Any, geographic: bool = False) -> shapely.MultiLineString:
    """The HNN-crust (Ohrhallinger, Mitchell & Wimmer 2016): nearest-neighbour edges, then
    half-neighbour edges only where a point still lacks its second edge, never a third, so
    open ends and sharp corners survive. A MultiLineString."""
    return Triangulation(points, geographic).hnn_crust().geometry


def strokes(points: Any, geographic: bool = False) -> shapely.MultiLineString:
    """Strokes through clean samples that may be open, turn sharp corners and meet at
    T-junctions (drawings, pixel outlines): Delaunay edges taken shortest first, at most
    two per point, none much longer than the edges already at its ends. A
    MultiLineString."""
    return Triangulation(points, geographic).strokes().geometry


def fit(points: Any, denoised: bool = True, geographic: bool = False) -> shapely.MultiLineString:
    """Curves through noisy samples (scans, thick bands): each sample is projected onto a
    line fitted to its neighbourhood, the projections are thinned and joined as strokes.
    A MultiLineString through the denoised positions (the input points with
    ``denoised=False``). The points left out as noise or outliers are in
    ``Triangulation(points).fit()``'s ``noise`` and ``outliers``."""
    shape = Triangulation(points, geographic).fit()
    return shape.denoised_geometry if denoised else shape.geometry


def curve(
    points: Any, method: CurveMethod = "auto", denoised: bool = True, geographic: bool = False
) -> shapely.MultiLineString:
    """Curves through points sampled along them, by ``method``: ``"auto"`` measures the
    input (noise level, density, how strokes come out) and runs ``strokes``, or ``fit`` on
    noisy samples; or one of ``"crust"``, ``"nn-crust"``, ``"hnn-crust"``, ``"strokes"``,
    ``"fit"``. A MultiLineString through the denoised positions where the method moved
    points (the input points with ``denoised=False``). Which method ran and why:
    ``Triangulation(points).curve(method)``'s ``method`` and ``reason``."""
    shape = Triangulation(points, geographic).curve(method)
    return shape.denoised_geometry if denoised else shape.geometry


def by_group(frame: Any, method: str, by: str | list[str], **params: Any) -> Any:
    """Per-group shapes of a GeoDataFrame of points; see :func:`outliner.groups.by_group`."""
    from .groups import by_group as run

    return run(frame, method, by, **params)
