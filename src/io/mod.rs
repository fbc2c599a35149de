//! Readers and writers: text points in, JSON results and SVG drawings out.
//!
//! - [`text`]: `x y` per line, the input every tool can write;
//! - [`json`]: the result object of the command line, as serde structs;
//! - [`svg`]: a [`Scene`](crate::render::Scene) as SVG text;
//! - [`geojson`], [`wkt`]: polygons and curves for GIS tools;
//! - [`csv`], [`obj`]: edges and lines for spreadsheets and 3D tools.
//!
//! Inputs besides text, all through [`input`] and its bounded [`source`] (the format follows
//! the content):
//! [`geojson_read`] (positions of any geometry), [`mesh`] (projection and cross-sections
//! of triangle meshes) read by [`obj_read`] and [`gltf_read`] (feature `mesh`), and
//! [`raster`] (thresholded image pixels; decoding needs feature `raster`).
//!
//! ```
//! use outliner::delaunay::Triangulation;
//! use outliner::io::{json::Output, text};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let read = text::parse("0 0\n1 0\n0 1\n", "triangle.txt")?;
//! let t = Triangulation::new(&read.points)?;
//! let out = Output::new("delaunay", &t).with_triangles(&t).with_hull(&t);
//! assert_eq!(out.triangles.map(|t| t.len()), Some(1));
//! assert_eq!(out.hull, Some(vec![0, 1, 2])); // counter-clockwise from the smallest index
//! # Ok(())
//! # }
//! ```

pub mod attributes;
pub mod budget;
pub mod classes;
pub mod crs;
pub mod csv;
pub mod detect;
pub mod echo;
#[cfg(feature = "gis")]
pub mod fgb_read;
pub mod geojson;
pub mod geojson_read;
#[cfg(feature = "mesh")]
pub mod gltf_read;
pub mod input;
pub mod json;
#[cfg(feature = "gis")]
pub mod las_read;
pub mod mesh;
pub mod obj;
#[cfg(feature = "mesh")]
pub mod obj_read;
pub mod raster;
#[cfg(feature = "gis")]
pub mod shapefile_read;
#[cfg(feature = "gis")]
pub mod shapefile_write;
pub mod source;
pub mod svg;
pub mod text;
pub mod wkt;
pub mod wkt_read;
