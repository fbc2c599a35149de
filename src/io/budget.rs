//! The point budget: how many points any one input may give, checked before the points
//! are allocated, so a small hostile file (a sparse glTF accessor, a huge blank image, a
//! node hierarchy with shared children) is an error instead of a machine out of memory.
//!
//! The default, [`DEFAULT_MAX_POINTS`], is above what a triangulation of real data fits
//! in on a machine of a few dozen gigabytes (each point costs about a hundred bytes of
//! working memory there); the command line raises it with `--max-points`.
//!
//! ```
//! use outliner::io::budget::PointBudget;
//! let budget = PointBudget::new(1000);
//! assert!(budget.check("scan.png", 1000).is_ok());
//! let err = budget.check("scan.png", 4_000_000).unwrap_err();
//! assert!(err.to_string().starts_with("scan.png: 4000000 points is more than the point budget of 1000"));
//! ```

/// The default budget: 10⁸ points.
pub const DEFAULT_MAX_POINTS: u64 = 100_000_000;

/// The bytes of input each point of the budget allows, on top of [`MIN_INPUT_BYTES`]:
/// more than any reader's record takes (a LAS point is 20–67 bytes, a text line or a
/// GeoJSON position a few dozen), so that real data within the budget is never refused.
pub const BYTES_PER_POINT: u64 = 128;

/// The bytes of input any budget allows: a small budget still reads a file whose few
/// points carry large properties or textures.
pub const MIN_INPUT_BYTES: u64 = 64 << 20;

/// The most points one input may give.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PointBudget {
    max: u64,
}

impl Default for PointBudget {
    fn default() -> PointBudget {
        PointBudget::new(DEFAULT_MAX_POINTS)
    }
}

impl PointBudget {
    /// A budget of `max` points.
    pub const fn new(max: u64) -> PointBudget {
        PointBudget { max }
    }

    /// The most points allowed.
    ///
    /// ```
    /// assert_eq!(outliner::io::budget::PointBudget::default().max(), 100_000_000);
    /// ```
    pub fn max(self) -> u64 {
        self.max
    }

    /// The most bytes of input read for this budget ([`MIN_INPUT_BYTES`] plus
    /// [`BYTES_PER_POINT`] a point): an input that never ends, or is larger than any data
    /// within the budget, is refused at this size instead of filling the memory.
    ///
    /// ```
    /// use outliner::io::budget::PointBudget;
    /// assert_eq!(PointBudget::new(0).max_bytes(), 64 << 20);
    /// assert_eq!(PointBudget::default().max_bytes(), (64 << 20) + 128 * 100_000_000);
    /// assert_eq!(PointBudget::new(u64::MAX).max_bytes(), u64::MAX);
    /// ```
    pub fn max_bytes(self) -> u64 {
        self.max
            .saturating_mul(BYTES_PER_POINT)
            .saturating_add(MIN_INPUT_BYTES)
    }

    /// Checks that `count` points (about to be allocated for `input`) fit the budget.
    /// Compute `count` with saturating arithmetic: an overflow is over any budget.
    ///
    /// # Errors
    /// [`BudgetError`] when `count` is above the budget.
    ///
    /// # Example
    /// ```
    /// use outliner::io::budget::PointBudget;
    /// let budget = PointBudget::default();
    /// assert!(budget.check("a.txt", 20_000u64.saturating_mul(20_000)).is_err());
    /// assert!(budget.check("a.txt", 0).is_ok());
    /// ```
    pub fn check(self, input: &str, count: u64) -> Result<(), BudgetError> {
        if count > self.max {
            return Err(BudgetError {
                input: input.to_owned(),
                count,
                max: self.max,
            });
        }
        Ok(())
    }

    /// Checks a `usize` count, as [`check`](PointBudget::check).
    ///
    /// # Errors
    /// As [`check`](PointBudget::check).
    pub fn check_len(self, input: &str, count: usize) -> Result<(), BudgetError> {
        self.check(input, u64::try_from(count).unwrap_or(u64::MAX))
    }
}

/// An input would give more points than the budget allows.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "{input}: {count} points is more than the point budget of {max}; read fewer with --stride N or crop the input, or raise the budget with --max-points N"
)]
pub struct BudgetError {
    /// What would give the points: the input's path or `<stdin>`, or a part of an input
    /// a reader counts on its own (`the outline` of an image, `the image's 20000 × 20000
    /// pixels`), which its reader's error puts after the input's name.
    pub input: String,
    /// How many points the input would give (at least).
    pub count: u64,
    /// The budget.
    pub max: u64,
}
