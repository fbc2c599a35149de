//! The α parameter: a disk radius, with constructors for the peers' conventions.

use super::AlphaError;
use crate::geometry::scale::Scale;

/// The α parameter: the radius of the carving disk, in input units (Edelsbrunner's α,
/// MATLAB's `Alpha`).
///
/// The filtration stores *squared* radii, computed from the coordinates directly (so a
/// grid cell's circumradius² is exactly 0.5, not the square of a rounded square root), and
/// compares them with [`Radius::squared`]: a simplex belongs to the shape when its squared
/// critical radius is at most that value. The test is not strict, so a radius equal to a
/// critical value includes the simplices entering there.
///
/// - [`Radius::new`]`(r)` includes a simplex exactly when its critical radius as reported
///   (the rounded square root of the stored squared value) is at most `r`: a radius read
///   back from the spectrum or from `--optimal`'s output reproduces the same shape.
/// - [`Radius::from_squared`]`(a)` is CGAL's and PostGIS's alpha: it includes a simplex
///   exactly when its squared radius is at most `a`, as CGAL does.
/// - [`Radius::from_inverse`]`(x)` is Python `alphashape`'s and libpysal's alpha, the
///   radius `1/x` (`x = 0` is the infinite radius, the convex hull).
///
/// # Example
/// ```
/// use outliner::reconstruct::alpha::Radius;
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let r = Radius::new(0.5)?;
/// assert_eq!(r.radius(), 0.5);
/// // The largest square whose root rounds to 0.5: 0.25 and one ulp more.
/// assert_eq!(r.squared(), 0.25f64.next_up());
/// assert_eq!(Radius::from_squared(0.25)?.radius(), 0.5);
/// assert_eq!(Radius::from_inverse(2.0)?.radius(), 0.5);
/// // √½ rounds down; the squared threshold of that radius still includes 0.5 itself.
/// let grid = Radius::from_squared(0.5)?;
/// assert!(Radius::new(grid.radius())?.squared() >= 0.5);
/// assert!(Radius::new(-1.0).is_err());
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Radius {
    radius: f64,
    /// The largest squared critical radius included, as `squared · 4^exponent`: a radius far
    /// from one keeps its square as the square of `radius / 2^exponent`, which the doubles
    /// hold at any scale (the square of 2⁹⁹⁶ would be infinite).
    squared: f64,
    exponent: i32,
}

impl Radius {
    /// The zero radius: no triangle and no edge, only points.
    pub const ZERO: Radius = Radius {
        radius: 0.0,
        squared: 0.0,
        exponent: 0,
    };

    /// The infinite radius: every simplex, so the shape is the convex hull.
    pub const INFINITE: Radius = Radius {
        radius: f64::INFINITY,
        squared: f64::INFINITY,
        exponent: 0,
    };

    /// The radius `r` (in input units; `f64::INFINITY` allowed).
    ///
    /// # Errors
    /// [`AlphaError::Parameter`] for a negative or NaN `r`.
    pub fn new(r: f64) -> Result<Radius, AlphaError> {
        check("radius", r)?;
        let scale = Scale::of_magnitude(r);
        Ok(Radius {
            radius: r,
            squared: largest_square_at_most(scale.length_to_unit(r)),
            exponent: scale.exponent(),
        })
    }

    /// The radius whose square is `alpha` (CGAL's and PostGIS's alpha).
    ///
    /// # Errors
    /// [`AlphaError::Parameter`] for a negative or NaN `alpha`.
    pub fn from_squared(alpha: f64) -> Result<Radius, AlphaError> {
        check("squared radius", alpha)?;
        Ok(Radius {
            radius: alpha.sqrt(),
            squared: alpha,
            exponent: 0,
        })
    }

    /// The radius whose square is `squared · 4^exponent`: a critical value of a filtration
    /// whose points were divided by `2^exponent` (see [`Scale`]).
    pub(super) fn of_scaled_square(squared: f64, scale: Scale) -> Radius {
        Radius {
            radius: scale.length_from_unit(squared.sqrt()),
            squared,
            exponent: scale.exponent(),
        }
    }

    /// The radius `1 / inverse` (Python `alphashape`'s and libpysal's alpha); an inverse of
    /// zero is the infinite radius.
    ///
    /// # Errors
    /// [`AlphaError::Parameter`] for a negative or NaN `inverse`.
    pub fn from_inverse(inverse: f64) -> Result<Radius, AlphaError> {
        check("inverse radius", inverse)?;
        if inverse == 0.0 {
            return Ok(Radius::INFINITE);
        }
        Radius::new(1.0 / inverse)
    }

    /// The radius in input units.
    pub fn radius(self) -> f64 {
        self.radius
    }

    /// The largest squared critical radius included: what the filtration's squared values
    /// are compared with (`value <= squared()`). For [`Radius::new`]`(r)` it is the largest
    /// value whose rounded square root is at most `r`, which can exceed `r * r` by an ulp.
    /// Infinite (or zero) when the square is beyond the doubles (a radius above 2⁵¹² or
    /// below 2⁻⁵³⁷), although the radius itself still decides exactly.
    pub fn squared(self) -> f64 {
        self.square_in(Scale::ONE)
    }

    /// The squared threshold for points divided by `2^scale.exponent()`.
    #[inline]
    pub(super) fn square_in(self, scale: Scale) -> f64 {
        if self.exponent == scale.exponent() {
            return self.squared;
        }
        let shift = Scale::from_exponent(self.exponent - scale.exponent());
        shift.square_from_unit(self.squared)
    }

    /// The inverse radius `1 / r` (Python `alphashape`'s alpha; 0 for the infinite
    /// radius).
    pub fn inverse(self) -> f64 {
        1.0 / self.radius
    }

    /// Whether a simplex with squared critical radius `value` is included.
    #[inline]
    pub fn includes(self, value: f64) -> bool {
        value <= self.squared()
    }
}

fn check(name: &'static str, value: f64) -> Result<(), AlphaError> {
    if value.is_nan() || value < 0.0 {
        Err(AlphaError::Parameter { name, value })
    } else {
        Ok(())
    }
}

/// The largest `s` whose rounded square root is at most `r` (`√` is correctly rounded and
/// monotone, so these `s` form a down-set). `r * r` is within an ulp or two of it.
fn largest_square_at_most(r: f64) -> f64 {
    if r == f64::INFINITY {
        return f64::INFINITY;
    }
    let mut s = r * r;
    for _ in 0..64 {
        if s > 0.0 && s.sqrt() > r {
            s = s.next_down();
        } else {
            break;
        }
    }
    for _ in 0..64 {
        let up = s.next_up();
        if up.sqrt() <= r {
            s = up;
        } else {
            break;
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_thresholds_round_trip() {
        let mut x = 0x9E37_79B9_7F4A_7C15_u64;
        for _ in 0..10_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let s = f64::from_bits((x >> 12) | 0x3f00_0000_0000_0000) * 1e-3;
            let r = s.sqrt();
            let threshold = largest_square_at_most(r);
            assert!(threshold >= s, "{s} {r} {threshold}");
            assert!(threshold.sqrt() <= r);
            assert!(threshold.next_up().sqrt() > r);
        }
        assert_eq!(largest_square_at_most(0.0), 0.0);
        assert_eq!(largest_square_at_most(f64::MAX), f64::MAX);
        assert_eq!(largest_square_at_most(1e-300), 0.0);
        assert_eq!(largest_square_at_most(3.0), 9.0);
    }

    #[test]
    fn conventions() {
        assert_eq!(Radius::from_inverse(0.0).unwrap(), Radius::INFINITE);
        assert_eq!(Radius::from_inverse(4.0).unwrap().radius(), 0.25);
        assert_eq!(Radius::INFINITE.inverse(), 0.0);
        assert!(Radius::from_squared(f64::NAN).is_err());
        assert!(matches!(
            Radius::from_inverse(-2.0),
            Err(AlphaError::Parameter {
                name: "inverse radius",
                ..
            })
        ));
        assert!(Radius::new(f64::INFINITY).unwrap().includes(1e300));
        assert!(!Radius::ZERO.includes(1e-300));
    }
}
