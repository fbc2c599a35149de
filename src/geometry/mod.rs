//! Points, exact predicates, circles and boxes: the geometry every other layer stands on.
//!
//! Every topological decision in outliner goes through the exact predicates
//! ([`orientation`], [`circle_side`] and its tie-broken form [`in_circle`], [`angle`],
//! [`distance_order`]), exact for every finite double: Shewchuk's adaptive arithmetic from
//! the `robust` crate where it cannot overflow or underflow, exact dyadic arithmetic
//! beyond. The constructions in [`circle`] are floating point and serve measurement and
//! output only.

mod bbox;
pub mod circle;
mod dyadic;
pub mod geographic;
pub mod measure;
pub mod nesting;
mod point;
pub mod polygon;
mod predicates;
pub mod scale;
pub mod simplify;
pub mod smooth;

pub use bbox::BoundingBox;
pub use point::{Point, PointError, lexicographic, validate_points};
pub use polygon::Polygon;
pub use predicates::{
    Angle, CircleSide, Orientation, angle, circle_side, distance_order, in_circle, length_order,
    orientation, orientation_determinant,
};

/// A xorshift generator for the unit tests' random inputs.
#[cfg(test)]
pub(crate) fn xorshift(seed: u64) -> impl FnMut() -> u64 {
    let mut state = seed;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    }
}
