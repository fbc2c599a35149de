//! Synthetic inputs with known answers: point clouds for the triangulation, and shapes
//! (curves and regions) with samplers that return the ground truth, and the scores that
//! judge a reconstruction against it.
//!
//! ```
//! use outliner::synth::{lfs::LocalFeatureSize, sample, shapes};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let rose = shapes::shape("rose").unwrap();
//! let s = sample::sample_curves(&rose, &sample::CurveSampling::epsilon(0.3).seed(1))?;
//! let eps = sample::epsilon_of(&rose, &s.points, &LocalFeatureSize::of(&rose));
//! assert!(eps <= 0.3);
//! # Ok(())
//! # }
//! ```

pub mod clouds;
pub mod curve;
pub mod drawn;
pub mod lfs;
pub mod nearest;
pub mod region;
pub mod sample;
pub mod score;
pub mod shapes;
pub mod svg;
pub mod svg_path;
