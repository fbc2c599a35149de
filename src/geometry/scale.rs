//! A power of two for a whole point set, under which its floating-point constructions
//! (squared radii, squared lengths, areas) neither overflow nor underflow.

use super::Point;
use super::dyadic::power_of_two_times;
use std::borrow::Cow;

/// The power of two `2^e` that a point set's coordinates are divided by before squared
/// quantities are computed from them, so that a squared radius or length of coordinates
/// near 2⁹⁹⁶ does not overflow to infinity, nor one near 2⁻¹⁰⁰⁰ underflow to zero.
///
/// `e` is 0 when every coordinate magnitude is at most 2²⁰⁰ and the largest is at least
/// 2⁻²⁰⁰ (all ordinary data: their values are the plain ones, bit for bit); otherwise the
/// largest coordinate magnitude divided by `2^e` lies in [½, 1). Dividing by a power of
/// two is exact (but for coordinates more than 2¹⁰²² below the largest, which round as
/// subnormals), and so is multiplying a result back, so comparisons made on the scaled
/// values are the same at every scale: a point set multiplied by `2^k` gives the same
/// decisions as the set itself.
///
/// # Example
/// ```
/// use outliner::geometry::scale::Scale;
/// assert_eq!(Scale::of(&[[3.0, -4.0], [1e6, 2.0]]).exponent(), 0);
/// let huge = Scale::of(&[[3.0, 2f64.powi(996)]]);
/// assert_eq!(huge.exponent(), 997);
/// assert_eq!(huge.to_unit([0.0, 2f64.powi(996)]), [0.0, 0.5]);
/// // A squared length of the scaled points, back in input units when it is a double.
/// assert_eq!(huge.square_from_unit(0.25), f64::INFINITY);
/// assert_eq!(huge.length_from_unit(0.5), 2f64.powi(996));
/// let tiny = Scale::of(&[[5e-324, 0.0]]);
/// assert_eq!((tiny.exponent(), tiny.to_unit([5e-324, 0.0])), (-1073, [0.5, 0.0]));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Scale {
    exponent: i32,
}

/// Coordinate magnitudes within which a set keeps exponent 0 (2⁻²⁰⁰, 2²⁰⁰): their squares
/// and the squares of their circumradii stay far from both ends of the doubles.
const PLAIN_MIN: f64 = f64::from_bits((1023 - 200) << 52);
const PLAIN_MAX: f64 = f64::from_bits((1023 + 200) << 52);

impl Scale {
    /// The identity, `2^0`.
    pub const ONE: Scale = Scale { exponent: 0 };

    /// The scale of a set of finite points (the identity for an empty set, or all zeros).
    pub fn of(points: &[Point]) -> Scale {
        let largest = points
            .iter()
            .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()));
        Scale::of_magnitude(largest)
    }

    /// The scale of a set whose largest coordinate magnitude is `largest`.
    pub fn of_magnitude(largest: f64) -> Scale {
        if largest == 0.0 || !largest.is_finite() || (PLAIN_MIN..=PLAIN_MAX).contains(&largest) {
            return Scale::ONE;
        }
        Scale {
            exponent: binary_exponent(largest) + 1,
        }
    }

    /// `2^exponent` itself.
    pub(crate) fn from_exponent(exponent: i32) -> Scale {
        Scale { exponent }
    }

    /// `e`: coordinates are divided by `2^e`.
    pub fn exponent(self) -> i32 {
        self.exponent
    }

    /// Whether this is the identity (no scaling).
    pub fn is_one(self) -> bool {
        self.exponent == 0
    }

    /// `p / 2^e`.
    #[inline]
    pub fn to_unit(self, p: Point) -> Point {
        if self.exponent == 0 {
            p
        } else {
            // Two factors, each a double: |e| ≤ 1075.
            let half = -self.exponent / 2;
            let (first, second) = (2f64.powi(half), 2f64.powi(-self.exponent - half));
            p.map(|x| x * first * second)
        }
    }

    /// Every point divided by `2^e`: borrowed when the scale is the identity, so ordinary
    /// data is not copied.
    pub fn points_to_unit(self, points: &[Point]) -> Cow<'_, [Point]> {
        if self.is_one() {
            Cow::Borrowed(points)
        } else {
            Cow::Owned(points.iter().map(|&p| self.to_unit(p)).collect())
        }
    }

    /// A length `x` in input units, divided by `2^e`.
    #[inline]
    pub fn length_to_unit(self, x: f64) -> f64 {
        times_power_of_two(x, -self.exponent)
    }

    /// A length of the scaled points back in input units: `x · 2^e` (infinite or subnormal
    /// where the doubles cannot hold it).
    #[inline]
    pub fn length_from_unit(self, x: f64) -> f64 {
        times_power_of_two(x, self.exponent)
    }

    /// A squared length (or an area) in input units, divided by `4^e`.
    #[inline]
    pub fn square_to_unit(self, x: f64) -> f64 {
        times_power_of_two(x, -2 * self.exponent)
    }

    /// A squared length (or an area) of the scaled points back in input units: `x · 4^e`.
    #[inline]
    pub fn square_from_unit(self, x: f64) -> f64 {
        times_power_of_two(x, 2 * self.exponent)
    }
}

/// The cosine of the angle between the vectors `u` and `v` (NaN when one is zero), each
/// divided by a power of two near its length first, so that the products neither overflow
/// (components near 2⁹⁹⁶) nor underflow (near 2⁻¹⁰⁰⁰): the same at every scale.
///
/// # Example
/// ```
/// use outliner::geometry::scale::cosine;
/// let big = 2f64.powi(1000);
/// assert_eq!(cosine([big, 0.0], [big, big]), cosine([1.0, 0.0], [1.0, 1.0]));
/// assert!((cosine([1.0, 0.0], [1.0, 1.0]) - 0.5f64.sqrt()).abs() < 1e-15);
/// assert_eq!(cosine([5e-324, 0.0], [0.0, 1e300]), 0.0);
/// ```
pub fn cosine(u: Point, v: Point) -> f64 {
    let [u, v] = [u, v].map(|w| Scale::of(&[w]).to_unit(w));
    (u[0] * v[0] + u[1] * v[1]) / (u[0].hypot(u[1]) * v[0].hypot(v[1]))
}

/// `⌊log₂ x⌋` for a finite `x > 0`, subnormals included.
fn binary_exponent(x: f64) -> i32 {
    let bits = x.to_bits();
    let field = ((bits >> 52) & 0x7ff) as i32;
    if field == 0 {
        let mantissa = bits & ((1 << 52) - 1);
        -1074 + (63 - mantissa.leading_zeros() as i32)
    } else {
        field - 1023
    }
}

/// `x · 2^k` (exact unless the result leaves the normal range).
#[inline]
fn times_power_of_two(x: f64, k: i32) -> f64 {
    if k == 0 {
        x
    } else {
        power_of_two_times(x, i64::from(k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_of_every_range() {
        assert_eq!(binary_exponent(1.0), 0);
        assert_eq!(binary_exponent(0.75), -1);
        assert_eq!(binary_exponent(f64::MAX), 1023);
        assert_eq!(binary_exponent(f64::MIN_POSITIVE), -1022);
        assert_eq!(binary_exponent(5e-324), -1074);
        assert_eq!(binary_exponent(3.0 * 2f64.powi(-1060)), -1059);
        for k in [-1073, -1060, -1000, -201, 201, 500, 1000, 1023] {
            let x = 1.5 * 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
            let s = Scale::of_magnitude(x);
            assert_eq!(s.exponent(), k + 1, "{k}");
            assert_eq!(s.to_unit([x, 0.0]), [0.75, 0.0]);
            assert_eq!(s.length_from_unit(0.75), x);
        }
        assert!(Scale::of_magnitude(2f64.powi(200)).is_one());
        assert!(Scale::of_magnitude(2f64.powi(-200)).is_one());
        assert!(Scale::of(&[]).is_one());
        let s = Scale::of_magnitude(2f64.powi(900));
        assert_eq!(s.square_from_unit(s.square_to_unit(1e300)), 1e300);
        assert_eq!(s.square_from_unit(1.0), f64::INFINITY);
    }
}
