//! The compiled core of the `outliner` Python package (`outliner._outliner`).
//!
//! One class, [`Triangulation`], owns an exact Delaunay triangulation and answers every
//! reconstruction with plain index arrays; the Python package (`python/outliner/`) turns
//! inputs into a contiguous `(n, 2)` float64 array and results into Shapely geometries.
//! Every computation releases the GIL; every library error becomes `OutlinerError`, a
//! subclass of `ValueError`, carrying the library's message.

use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods,
};
use outliner::delaunay::{self, TriangleId, VertexId};
use outliner::geometry::BoundingBox;
use outliner::geometry::geographic;
use outliner::reconstruct::alpha::{AlphaFiltration, AlphaOptions, Mode, Radius};
use outliner::reconstruct::boundary::{Curves, IndexPolygon};
use outliner::reconstruct::chi::{ChiOptions, HoleSeeds, chi_shape};
use outliner::reconstruct::curve::{CurveResult, Method, reconstruct};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

create_exception!(
    outliner,
    OutlinerError,
    PyValueError,
    "An error reported by the outliner library (bad points or parameters)."
);

fn library_error(e: impl std::fmt::Display) -> PyErr {
    OutlinerError::new_err(e.to_string())
}

/// Index arrays are int64, as NumPy and SciPy index arrays are on 64-bit machines.
fn index(v: VertexId) -> i64 {
    v.index() as i64
}

/// Rows as a `(count, K)` array, handed to NumPy without a copy.
fn index_array<'py, const K: usize>(
    py: Python<'py>,
    rows: Vec<[i64; K]>,
) -> PyResult<Bound<'py, PyArray2<i64>>> {
    let count = rows.len();
    rows.into_flattened().into_pyarray(py).reshape([count, K])
}

fn vertex_array<'py>(py: Python<'py>, vertices: &[VertexId]) -> IndexArray<'py> {
    vertices
        .iter()
        .map(|&v| index(v))
        .collect::<Vec<_>>()
        .into_pyarray(py)
}

/// A ring or chain of vertices, as an index array.
type IndexArray<'py> = Bound<'py, PyArray1<i64>>;

/// `[exterior, [hole, ...]]` per polygon, each ring an index array without the closing
/// repeat.
fn polygon_list<'py>(py: Python<'py>, polygons: &[IndexPolygon]) -> PyResult<Bound<'py, PyAny>> {
    let rings: Vec<(IndexArray<'py>, Vec<IndexArray<'py>>)> = polygons
        .iter()
        .map(|p| {
            let holes = p.holes.iter().map(|h| vertex_array(py, h)).collect();
            (vertex_array(py, &p.exterior), holes)
        })
        .collect();
    rings.into_pyobject(py).map(Bound::into_any)
}

/// A curve result as the dict `Triangulation.curve` documents.
fn curves_dict<'py>(py: Python<'py>, r: &CurveResult) -> PyResult<Bound<'py, PyDict>> {
    let Curves {
        curves,
        branch_vertices,
    } = &r.reconstruction.curves;
    let out = PyDict::new(py);
    out.set_item(
        "edges",
        index_array(
            py,
            r.reconstruction
                .edges
                .iter()
                .map(|e| e.map(index))
                .collect(),
        )?,
    )?;
    let chains: Vec<(bool, IndexArray<'py>)> = curves
        .iter()
        .map(|c| (c.closed, vertex_array(py, &c.vertices)))
        .collect();
    out.set_item("curves", chains)?;
    out.set_item("branch_vertices", vertex_array(py, branch_vertices))?;
    out.set_item("method", r.method)?;
    out.set_item("reason", r.reason.as_str())?;
    out.set_item("noise", vertex_array(py, &r.noise))?;
    out.set_item("outliers", vertex_array(py, &r.outliers))?;
    let (moved, positions): (Vec<VertexId>, Vec<[f64; 2]>) = r.denoised.iter().copied().unzip();
    let count = positions.len();
    let positions = positions
        .into_iter()
        .flatten()
        .collect::<Vec<f64>>()
        .into_pyarray(py)
        .reshape([count, 2])?;
    out.set_item("denoised", (vertex_array(py, &moved), positions))?;
    Ok(out)
}

/// The exact Delaunay triangulation of an `(n, 2)` C-contiguous float64 array, read in
/// place (no copy on the way in). Vertex ids are input indices; duplicates are merged onto
/// their first occurrence.
#[pyclass(frozen, module = "outliner._outliner")]
struct Triangulation {
    inner: delaunay::Triangulation,
}

#[pymethods]
impl Triangulation {
    #[new]
    fn new(py: Python<'_>, points: PyReadonlyArray2<'_, f64>) -> PyResult<Triangulation> {
        let shape = points.shape();
        if shape[1] != 2 {
            return Err(PyValueError::new_err(format!(
                "points must have shape (n, 2), got {shape:?}"
            )));
        }
        // `as_slice` alone would also accept Fortran order, whose memory is not pairs.
        let pairs = pairs(&points)?;
        let inner = py
            .detach(|| delaunay::Triangulation::new(pairs))
            .map_err(library_error)?;
        Ok(Triangulation { inner })
    }

    /// The number of input points, duplicates included.
    fn __len__(&self) -> usize {
        self.inner.points().len()
    }

    /// Whether every point lies on one line (then there is no triangle).
    #[getter]
    fn is_collinear(&self) -> bool {
        self.inner.is_collinear()
    }

    /// The number of distinct points.
    #[getter]
    fn vertex_count(&self) -> usize {
        self.inner.vertex_count()
    }

    /// The triangles, `(m, 3)` input indices, each counter-clockwise, in id order.
    fn simplices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let rows: Vec<[i64; 3]> = self.inner.triangles().map(|t| t.map(index)).collect();
        index_array(py, rows)
    }

    /// Per triangle (in the order of `simplices`), the triangle across the edge opposite
    /// each corner, or -1 across the hull: SciPy's `Delaunay.neighbors`.
    fn neighbors<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let t = &self.inner;
        let mut row_of = vec![-1i64; t.half_edge_count() / 3];
        for (row, tri) in t.triangle_ids().enumerate() {
            row_of[tri.index()] = row as i64;
        }
        // Half-edge k of a triangle runs from corner k to corner k + 1, so it is opposite
        // corner k + 2.
        let rows: Vec<[i64; 3]> = t
            .triangle_ids()
            .map(|tri| {
                let across = tri.half_edges().map(|h| {
                    let other: TriangleId = t.twin(h).triangle();
                    row_of[other.index()]
                });
                [across[1], across[2], across[0]]
            })
            .collect();
        index_array(py, rows)
    }

    /// The convex hull's vertices, counter-clockwise from the smallest index (points on
    /// hull edges included); for collinear input the distinct points along the line.
    fn hull<'py>(&self, py: Python<'py>) -> IndexArray<'py> {
        vertex_array(py, self.inner.hull())
    }

    /// Every edge once, `(e, 2)` with `i < j`.
    fn edges<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let rows: Vec<[i64; 2]> = self.inner.edges().map(|e| e.map(index)).collect();
        index_array(py, rows)
    }

    /// `(d, 2)` rows `[merged, kept]`: point `merged` repeats point `kept`.
    fn duplicates<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let rows = self.inner.duplicates().iter().map(|d| d.map(|i| i as i64));
        index_array(py, rows.collect())
    }

    /// The Voronoi cell of every input point clipped to the box `(xmin, ymin, xmax, ymax)`,
    /// each a counter-clockwise `(k, 2)` float array (empty for a duplicate, whose cell is
    /// its kept point's, and for a cell that misses the box).
    fn voronoi_cells<'py>(
        &self,
        py: Python<'py>,
        bounds: (f64, f64, f64, f64),
    ) -> PyResult<Vec<Bound<'py, PyArray2<f64>>>> {
        let (xmin, ymin, xmax, ymax) = bounds;
        if !(xmin.is_finite() && ymin.is_finite() && xmax.is_finite() && ymax.is_finite())
            || xmin > xmax
            || ymin > ymax
        {
            return Err(PyValueError::new_err(format!(
                "bounds must be finite (xmin, ymin, xmax, ymax) with xmin <= xmax and ymin <= ymax, got {bounds:?}"
            )));
        }
        let bbox = BoundingBox {
            min: [xmin, ymin],
            max: [xmax, ymax],
        };
        let t = &self.inner;
        let cells: Vec<Vec<[f64; 2]>> = py.detach(|| {
            let voronoi = t.voronoi();
            (0..t.points().len())
                .map(|i| voronoi.clipped_cell(VertexId::from_index(i), bbox))
                .collect()
        });
        cells
            .into_iter()
            .map(|c| {
                let count = c.len();
                c.into_iter()
                    .flatten()
                    .collect::<Vec<f64>>()
                    .into_pyarray(py)
                    .reshape([count, 2])
            })
            .collect()
    }

    /// The sorted distinct squared critical radii of the α-complex (CGAL's spectrum).
    fn alpha_spectrum<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let t = &self.inner;
        let values = py.detach(|| {
            // In input units (the filtration's values are of its scaled points).
            let alpha = AlphaFiltration::new(t);
            let scale = alpha.scale();
            let squared = alpha.squared_spectrum().iter();
            squared
                .map(|&v| scale.square_from_unit(v))
                .collect::<Vec<f64>>()
        });
        values.into_pyarray(py)
    }

    /// The α-shape at squared radius `alpha_sq`, or at the optimal radius for
    /// `components` regions when `alpha_sq` is None. Returns a dict: `alpha_sq` (the one
    /// used), `polygons`, `triangles` (rows of `simplices`' form; None unless
    /// `with_triangles`), `singular_edges`, `isolated_points`.
    #[pyo3(signature = (alpha_sq, components, general, hole_threshold, region_threshold, with_triangles))]
    #[allow(clippy::too_many_arguments)]
    fn alpha_shape<'py>(
        &self,
        py: Python<'py>,
        alpha_sq: Option<f64>,
        components: usize,
        general: bool,
        hole_threshold: f64,
        region_threshold: f64,
        with_triangles: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let t = &self.inner;
        let options = AlphaOptions::default()
            .mode(if general {
                Mode::General
            } else {
                Mode::Regularized
            })
            .hole_threshold(hole_threshold)
            .region_threshold(region_threshold);
        let (radius, polygons, triangles, singular, isolated) = py
            .detach(|| {
                let filtration = AlphaFiltration::new(t);
                let radius = match alpha_sq {
                    Some(value) => Radius::from_squared(value)?,
                    None => filtration.optimal_radius(components)?,
                };
                let shape = filtration.shape(radius, &options)?;
                let triangles: Option<Vec<[i64; 3]>> = with_triangles.then(|| {
                    shape
                        .triangles
                        .iter()
                        .map(|&tri| t.corners(tri).map(index))
                        .collect()
                });
                let singular: Vec<[i64; 2]> =
                    shape.singular_edges.iter().map(|e| e.map(index)).collect();
                Ok((
                    radius,
                    shape.polygons,
                    triangles,
                    singular,
                    shape.isolated_points,
                ))
            })
            .map_err(|e: outliner::reconstruct::alpha::AlphaError| library_error(e))?;
        let out = PyDict::new(py);
        out.set_item("alpha_sq", radius.squared())?;
        out.set_item("polygons", polygon_list(py, &polygons)?)?;
        out.set_item(
            "triangles",
            triangles.map(|r| index_array(py, r)).transpose()?,
        )?;
        out.set_item("singular_edges", index_array(py, singular)?)?;
        out.set_item("isolated_points", vertex_array(py, &isolated))?;
        Ok(out)
    }

    /// The χ-shape (concave hull) with exactly one of `ratio`, `length`, `grid_factor`
    /// (none: ratio 0), holes if `allow_holes` (seeded shortest edge first, as GEOS does,
    /// when `geos_holes`), stopping at `target_vertices` boundary vertices if given.
    /// Returns a dict: `polygon` (`[exterior, holes]`), `length`, `edge_lengths`,
    /// `triangles` (None unless `with_triangles`).
    #[pyo3(signature = (ratio, length, grid_factor, allow_holes, geos_holes, target_vertices, with_triangles))]
    #[allow(clippy::too_many_arguments)]
    fn chi_shape<'py>(
        &self,
        py: Python<'py>,
        ratio: Option<f64>,
        length: Option<f64>,
        grid_factor: Option<f64>,
        allow_holes: bool,
        geos_holes: bool,
        target_vertices: Option<usize>,
        with_triangles: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mut options = ChiOptions::default().allow_holes(allow_holes);
        match (ratio, length, grid_factor) {
            (Some(r), None, None) => options = options.ratio(r),
            (None, Some(l), None) => options = options.length(l),
            (None, None, Some(f)) => options = options.grid_factor(f),
            (None, None, None) => {}
            _ => {
                return Err(PyValueError::new_err(
                    "give at most one of ratio, length and grid_factor",
                ));
            }
        }
        if geos_holes {
            options = options.hole_seeds(HoleSeeds::ShortestFirst);
        }
        if let Some(k) = target_vertices {
            options = options.target_vertices(k);
        }
        let t = &self.inner;
        let (shape, triangles) = py
            .detach(|| {
                let shape = chi_shape(t, &options)?;
                let triangles: Option<Vec<[i64; 3]>> = with_triangles.then(|| {
                    shape
                        .triangles()
                        .map(|tri| t.corners(tri).map(index))
                        .collect()
                });
                Ok((shape, triangles))
            })
            .map_err(|e: outliner::reconstruct::chi::ChiError| library_error(e))?;
        let out = PyDict::new(py);
        out.set_item(
            "polygon",
            polygon_list(py, std::slice::from_ref(&shape.polygon))?,
        )?;
        out.set_item("length", shape.length)?;
        out.set_item("edge_lengths", shape.edge_lengths)?;
        out.set_item(
            "triangles",
            triangles.map(|r| index_array(py, r)).transpose()?,
        )?;
        Ok(out)
    }

    /// Curves through the points taken as samples, by `method`: `auto` (measures the
    /// input and chooses), `crust`, `nn-crust`, `hnn-crust`, `strokes` or `fit`. Returns a
    /// dict of `edges` `(e, 2)`, `curves` (a list of `(closed, vertex indices)`),
    /// `branch_vertices`, `method` (the one that ran), `reason` (why), the points left out
    /// as `noise` and `outliers`, and `denoised`: `(vertices, (k, 2) positions)` of the
    /// curve vertices the method moved.
    fn curve<'py>(&self, py: Python<'py>, method: &str) -> PyResult<Bound<'py, PyDict>> {
        let method = Method::from_name(method).ok_or_else(|| {
            let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
            PyValueError::new_err(format!(
                "unknown curve method {method:?}: one of {}",
                names.join(", ")
            ))
        })?;
        let t = &self.inner;
        let result = py
            .detach(|| reconstruct(t, method))
            .map_err(library_error)?;
        curves_dict(py, &result)
    }
}

/// A local metric projection of longitude/latitude points (transverse Mercator on WGS 84
/// around their centre, metres; refused across the antimeridian, at a pole, or where the
/// scale error would pass 1 %).
#[pyclass(frozen, module = "outliner._outliner")]
struct LocalProjection {
    inner: geographic::LocalProjection,
}

fn pairs<'a>(points: &'a PyReadonlyArray2<'_, f64>) -> PyResult<&'a [[f64; 2]]> {
    let not_pairs =
        || PyValueError::new_err("points must be a C-contiguous float64 array of shape (n, 2)");
    if points.shape()[1] != 2 || !points.is_c_contiguous() {
        return Err(not_pairs());
    }
    Ok(points
        .as_slice()
        .map_err(|_| not_pairs())?
        .as_chunks::<2>()
        .0)
}

fn mapped<'py>(
    py: Python<'py>,
    points: &[[f64; 2]],
    map: impl Fn([f64; 2]) -> [f64; 2] + Sync,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = py.detach(|| points.iter().flat_map(|&p| map(p)).collect());
    flat.into_pyarray(py).reshape([points.len(), 2])
}

#[pymethods]
impl LocalProjection {
    #[new]
    fn new(points: PyReadonlyArray2<'_, f64>) -> PyResult<LocalProjection> {
        let inner = geographic::LocalProjection::around(pairs(&points)?).map_err(library_error)?;
        Ok(LocalProjection { inner })
    }

    /// Longitude/latitude rows to metres.
    fn forward<'py>(
        &self,
        py: Python<'py>,
        points: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        mapped(py, pairs(&points)?, |p| self.inner.forward(p))
    }

    /// Metre rows back to longitude/latitude.
    fn inverse<'py>(
        &self,
        py: Python<'py>,
        points: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        mapped(py, pairs(&points)?, |p| self.inner.inverse(p))
    }

    /// The largest relative scale error over the points it was made for.
    #[getter]
    fn scale_error(&self) -> f64 {
        self.inner.scale_error()
    }
}

/// The compiled module.
#[pymodule]
fn _outliner(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Triangulation>()?;
    m.add_class::<LocalProjection>()?;
    m.add("OutlinerError", m.py().get_type::<OutlinerError>())?;
    Ok(())
}
