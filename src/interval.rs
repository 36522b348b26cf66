//! The closed range of ray parameters a query accepts.

use crate::scalar::Arithmetic;

/// The closed interval `[min, max]` of ray parameters `t` a query accepts.
///
/// Both ends are inclusive: a hit at exactly `t = min` or `t = max` counts, as do tangent hits
/// and hits exactly on a triangle's edge. An interval with `min > max`, or with a `NaN` end,
/// is empty and every query on it misses.
///
/// ```
/// use isect::Interval;
///
/// let i = Interval::new(0.0f32, 10.0);
/// assert!(i.contains(0.0) && i.contains(10.0) && !i.contains(10.5));
/// assert!(Interval::<f32>::FORWARD.contains(f32::INFINITY));
/// assert!(!Interval::new(1.0f32, f32::NAN).contains(1.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Interval<T> {
    /// Smallest accepted `t`.
    pub min: T,
    /// Largest accepted `t`.
    pub max: T,
}

impl<T> Interval<T> {
    /// The interval `[min, max]`.
    #[inline]
    pub const fn new(min: T, max: T) -> Self {
        Self { min, max }
    }
}

impl<T: Arithmetic> Interval<T> {
    /// `[0, +∞]`: the origin and everything in front of it.
    ///
    /// A secondary ray that starts on a surface may hit that surface at `t = 0` here; start
    /// such rays with [`Hit::spawn`](crate::Hit::spawn), which moves the origin off the surface
    /// by the kernels' error bounds and gives the interval to use.
    pub const FORWARD: Self = Self::new(T::ZERO, T::INFINITY);

    /// `true` if `min ≤ t ≤ max`; `false` when `t` or an end is `NaN`.
    #[inline]
    #[must_use]
    pub fn contains(&self, t: T) -> bool {
        self.min <= t && t <= self.max
    }
}
