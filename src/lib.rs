//! # outliner
//!
//! Recover the shape of a planar point set. One exact, fast Delaunay triangulation
//! ([`delaunay::Triangulation`]) feeds the reconstructions; its dual Voronoi diagram, convex
//! hull and point location come with it.
//!
//! ```
//! use outliner::delaunay::Triangulation;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let points = [[0.0, 0.0], [3.0, 0.0], [3.0, 2.0], [0.0, 2.0], [1.5, 1.0]];
//! let t = Triangulation::new(&points)?;
//! t.validate()?; // Euler counts, orientation, empty circles: all exact
//! assert_eq!(t.triangle_count(), 4);
//! # Ok(())
//! # }
//! ```
#![forbid(unsafe_code)]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![warn(missing_docs)]

pub mod delaunay;
#[cfg(feature = "geo-types")]
#[cfg_attr(docsrs, doc(cfg(feature = "geo-types")))]
pub mod geo;
pub mod geometry;
pub mod io;
mod parallel;
pub mod reconstruct;
pub mod render;
pub mod synth;
