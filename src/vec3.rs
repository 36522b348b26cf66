//! Three-component vectors: the crate's one home for vector arithmetic.

use crate::scalar::{Arithmetic, Exact, Scalar};
use core::ops::{
    Add, AddAssign, Div, DivAssign, Index, IndexMut, Mul, MulAssign, Neg, Sub, SubAssign,
};

/// A point or direction in 3D.
///
/// ```
/// use isect::Vec3;
///
/// let x = Vec3::new(1.0f32, 0.0, 0.0);
/// let y = Vec3::new(0.0, 1.0, 0.0);
/// assert_eq!(x.cross(y), Vec3::new(0.0, 0.0, 1.0));
/// assert_eq!((x + y).length_squared(), 2.0);
/// ```
///
/// It converts both ways with `[T; 3]` and `(T, T, T)`, is indexed by [`Axis`] (an index that
/// cannot be out of range), and is `#[repr(C)]`: three components in order, no padding, so a
/// loader's flat `[f32]` buffer is a `[Vec3<f32>]` in place (feature `bytemuck`). The features
/// `glam`, `nalgebra` and `mint` convert it both ways with those crates' vectors
/// ([`interop`](crate::interop)).
///
/// ```
/// use isect::{Axis, Vec3};
///
/// let mut v = Vec3::from([1.0f32, 2.0, 3.0]);
/// v += Vec3::from((1.0, 1.0, 1.0));
/// v *= 2.0;
/// v[Axis::Z] = 0.0;
/// assert_eq!(<[f32; 3]>::from(v), [4.0, 6.0, 0.0]);
/// assert_eq!(0.5 * v, Vec3::new(2.0, 3.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Vec3<T> {
    /// First component.
    pub x: T,
    /// Second component.
    pub y: T,
    /// Third component.
    pub z: T,
}

impl<T> Vec3<T> {
    /// A vector from its components.
    #[inline]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }
}

impl<T: Exact> Vec3<T> {
    /// All components zero.
    pub const ZERO: Self = Self::new(T::ZERO, T::ZERO, T::ZERO);

    /// All three components equal to `v`.
    #[inline]
    pub const fn splat(v: T) -> Self {
        Self::new(v, v, v)
    }

    /// `true` if every component is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        T::all_finite(self.x, self.y, self.z)
    }
}

impl<T: Copy> Vec3<T> {
    /// Dot product. Its type is the components' product type: the same for floats, the next
    /// degree for the exact fixed-point types of [`Scalar`].
    #[inline]
    pub fn dot<R: Copy, U: Add<Output = U>>(self, rhs: Vec3<R>) -> U
    where
        T: Mul<R, Output = U>,
    {
        self.x * rhs.x + self.y * rhs.y + self.z * rhs.z
    }

    /// Cross product (right-handed), in the components' product type like [`Vec3::dot`].
    #[inline]
    pub fn cross<U: Sub<Output = U>>(self, rhs: Self) -> Vec3<U>
    where
        T: Mul<Output = U>,
    {
        Vec3::new(
            self.y * rhs.z - self.z * rhs.y,
            self.z * rhs.x - self.x * rhs.z,
            self.x * rhs.y - self.y * rhs.x,
        )
    }

    /// `s` times each component, in their product type.
    #[inline]
    pub fn scale<R, U>(self, s: R) -> Vec3<U>
    where
        R: Copy + Mul<T, Output = U>,
    {
        Vec3::new(s * self.x, s * self.y, s * self.z)
    }

    /// `f` applied to each component.
    ///
    /// ```
    /// use isect::Vec3;
    ///
    /// assert_eq!(Vec3::new(1.0f32, -2.0, 3.0).map(f32::abs), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    pub fn map<U>(self, f: impl Fn(T) -> U) -> Vec3<U> {
        Vec3::new(f(self.x), f(self.y), f(self.z))
    }

    /// Each component converted to the next degree (`From`), exactly.
    #[inline]
    pub fn lift<U: From<T>>(self) -> Vec3<U> {
        Vec3::new(self.x.into(), self.y.into(), self.z.into())
    }

    /// Squared Euclidean length, in the components' product type.
    #[inline]
    pub fn length_squared<U: Add<Output = U>>(self) -> U
    where
        T: Mul<Output = U>,
    {
        self.dot(self)
    }
}

impl<T: Arithmetic> Vec3<T> {
    /// Euclidean length.
    #[inline]
    pub fn length(self) -> T {
        self.length_squared().sqrt()
    }

    /// The largest absolute value of the components.
    #[inline]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// The unit vector in this direction, or `None` for a zero or non-finite vector.
    ///
    /// Vectors whose squared length would underflow or overflow are rescaled first, so a
    /// direction of length `1e-30` (f32) still normalises.
    ///
    /// ```
    /// use isect::Vec3;
    ///
    /// let n = Vec3::new(0.0f32, 3e-30, 4e-30).try_normalize().unwrap();
    /// assert!((n.y - 0.6).abs() < 1e-6 && (n.z - 0.8).abs() < 1e-6);
    /// assert_eq!(Vec3::<f32>::ZERO.try_normalize(), None);
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Option<Self> {
        let len2 = self.length_squared();
        if len2.is_positive_normal() {
            return Some(self / len2.sqrt());
        }
        // Rare: rescale so the largest component is one, then normalise that.
        let m = self.max_abs();
        if !(m > T::ZERO && self.is_finite()) {
            return None;
        }
        let v = self / m;
        Some(v / v.length())
    }
}

/// A coordinate axis: what [`Vec3`] is indexed by.
///
/// ```
/// use isect::{Axis, Vec3};
///
/// let v = Vec3::new(1, 2, 3);
/// assert_eq!(Axis::ALL.map(|axis| v[axis]), [1, 2, 3]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Axis {
    /// The first component.
    X,
    /// The second component.
    Y,
    /// The third component.
    Z,
}

impl Axis {
    /// The three axes in order.
    ///
    /// ```
    /// use isect::Axis;
    ///
    /// assert_eq!(Axis::ALL, [Axis::X, Axis::Y, Axis::Z]);
    /// ```
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The next axis in the cyclic order x → y → z → x.
    #[cfg(feature = "libm")]
    #[inline]
    pub(crate) const fn next(self) -> Self {
        match self {
            Axis::X => Axis::Y,
            Axis::Y => Axis::Z,
            Axis::Z => Axis::X,
        }
    }
}

impl<T> Index<Axis> for Vec3<T> {
    type Output = T;
    #[inline]
    fn index(&self, axis: Axis) -> &T {
        match axis {
            Axis::X => &self.x,
            Axis::Y => &self.y,
            Axis::Z => &self.z,
        }
    }
}

impl<T> IndexMut<Axis> for Vec3<T> {
    #[inline]
    fn index_mut(&mut self, axis: Axis) -> &mut T {
        match axis {
            Axis::X => &mut self.x,
            Axis::Y => &mut self.y,
            Axis::Z => &mut self.z,
        }
    }
}

#[cfg(feature = "libm")]
impl<T: Arithmetic> Vec3<T> {
    /// The axis of the largest absolute component (the first one on ties).
    #[inline]
    pub(crate) fn dominant_axis(self) -> Axis {
        let (x, y, z) = (self.x.abs(), self.y.abs(), self.z.abs());
        if x >= y && x >= z {
            Axis::X
        } else if y >= z {
            Axis::Y
        } else {
            Axis::Z
        }
    }
}

/// The same operations as `const fn` for the float types, for constructors that must run at
/// compile time (a prepared triangle in a `static`). Trait methods cannot be `const` on stable
/// Rust, so these few are written again on the concrete types.
#[cfg(feature = "libm")]
macro_rules! impl_const_float {
    ($t:ty) => {
        impl Vec3<$t> {
            pub(crate) const fn const_add(self, rhs: Self) -> Self {
                Self::new(self.x + rhs.x, self.y + rhs.y, self.z + rhs.z)
            }

            pub(crate) const fn const_sub(self, rhs: Self) -> Self {
                Self::new(self.x - rhs.x, self.y - rhs.y, self.z - rhs.z)
            }

            pub(crate) const fn const_scale(self, s: $t) -> Self {
                Self::new(self.x * s, self.y * s, self.z * s)
            }

            pub(crate) const fn const_dot(self, rhs: Self) -> $t {
                self.x * rhs.x + self.y * rhs.y + self.z * rhs.z
            }

            pub(crate) const fn const_max_abs(self) -> $t {
                self.x.abs().max(self.y.abs()).max(self.z.abs())
            }

            pub(crate) const fn const_cross(self, rhs: Self) -> Self {
                Self::new(
                    self.y * rhs.z - self.z * rhs.y,
                    self.z * rhs.x - self.x * rhs.z,
                    self.x * rhs.y - self.y * rhs.x,
                )
            }
        }
    };
}

#[cfg(feature = "libm")]
impl_const_float!(f32);
#[cfg(feature = "libm")]
impl_const_float!(f64);

impl<S: Scalar> Vec3<S> {
    /// Each component as the scalar's degree-one [`Scalar::E1`], exactly.
    #[inline]
    pub fn exact(self) -> Vec3<S::E1> {
        Vec3::new(self.x.exact(), self.y.exact(), self.z.exact())
    }

    /// Whether every component is within the scalar's domain ([`Scalar::in_domain`]).
    #[inline]
    pub fn in_domain(self) -> bool {
        self.outside_domain() == 0
    }

    /// The components' [`Scalar::outside_domain`], ORed: zero if all are inside.
    #[inline]
    pub(crate) fn outside_domain(self) -> u32 {
        self.x.outside_domain() | self.y.outside_domain() | self.z.outside_domain()
    }
}

impl<T> From<[T; 3]> for Vec3<T> {
    #[inline]
    fn from([x, y, z]: [T; 3]) -> Self {
        Self::new(x, y, z)
    }
}

impl<T> From<Vec3<T>> for [T; 3] {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        [v.x, v.y, v.z]
    }
}

impl<T> From<(T, T, T)> for Vec3<T> {
    #[inline]
    fn from((x, y, z): (T, T, T)) -> Self {
        Self::new(x, y, z)
    }
}

impl<T> From<Vec3<T>> for (T, T, T) {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        (v.x, v.y, v.z)
    }
}

impl<T: Exact> Add for Vec3<T> {
    type Output = Self;
    #[inline]
    fn add(self, rhs: Self) -> Self {
        Self::new(self.x + rhs.x, self.y + rhs.y, self.z + rhs.z)
    }
}

impl<T: Exact> Sub for Vec3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, rhs: Self) -> Self {
        Self::new(self.x - rhs.x, self.y - rhs.y, self.z - rhs.z)
    }
}

impl<T: Exact> Neg for Vec3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<T: Arithmetic> Mul<T> for Vec3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

impl<T: Arithmetic> Div<T> for Vec3<T> {
    type Output = Self;
    #[inline]
    fn div(self, s: T) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}

impl<T: Exact> AddAssign for Vec3<T> {
    #[inline]
    fn add_assign(&mut self, rhs: Self) {
        *self = *self + rhs;
    }
}

impl<T: Exact> SubAssign for Vec3<T> {
    #[inline]
    fn sub_assign(&mut self, rhs: Self) {
        *self = *self - rhs;
    }
}

impl<T: Arithmetic> MulAssign<T> for Vec3<T> {
    #[inline]
    fn mul_assign(&mut self, s: T) {
        *self = *self * s;
    }
}

impl<T: Arithmetic> DivAssign<T> for Vec3<T> {
    #[inline]
    fn div_assign(&mut self, s: T) {
        *self = *self / s;
    }
}

/// `s * v` for a concrete scalar type (a generic `impl<T> Mul<Vec3<T>> for T` is not allowed
/// by Rust's orphan rules): the same as `v * s`.
#[allow(unused_macros)] // neither `libm` nor `fixed`: no scalar to invoke it for
macro_rules! scalar_times_vector {
    ($($t:ty),*) => {$(
        impl core::ops::Mul<$crate::vec3::Vec3<$t>> for $t {
            type Output = $crate::vec3::Vec3<$t>;
            #[inline]
            fn mul(self, v: $crate::vec3::Vec3<$t>) -> $crate::vec3::Vec3<$t> {
                v * self
            }
        }
    )*};
}
#[allow(unused_imports)] // used only with the `fixed` feature
pub(crate) use scalar_times_vector;

#[cfg(feature = "libm")]
scalar_times_vector!(f32, f64);

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;

    #[test]
    fn normalize_handles_every_magnitude() {
        for scale in [1e-44f32, 1e-30, 1e-3, 1.0, 1e17, 1e30, 8e37] {
            let n = Vec3::new(0.0f32, 3.0 * scale, 4.0 * scale)
                .try_normalize()
                .unwrap_or_else(|| panic!("{scale}"));
            assert!((n.length() - 1.0).abs() < 4.0 * f32::EPSILON, "{scale}");
            assert!(n.y > 0.0 && n.z > n.y, "{scale}");
        }
    }

    #[test]
    fn normalize_rejects_zero_and_non_finite() {
        assert_eq!(Vec3::<f64>::ZERO.try_normalize(), None);
        assert_eq!(Vec3::new(f64::NAN, 0.0, 1.0).try_normalize(), None);
        assert_eq!(Vec3::new(f32::INFINITY, 0.0, 1.0).try_normalize(), None);
    }

    #[test]
    fn cross_is_right_handed_and_orthogonal() {
        let a = Vec3::new(1.0f64, 2.0, 3.0);
        let b = Vec3::new(-4.0, 0.5, 2.0);
        let c = a.cross(b);
        assert_eq!(c.dot(a), 0.0);
        assert_eq!(c.dot(b), 0.0);
        assert_eq!(
            Vec3::new(1.0, 0.0, 0.0).cross(Vec3::new(0.0, 1.0, 0.0)),
            Vec3::new(0.0, 0.0, 1.0)
        );
    }

    #[test]
    fn const_operations_match_the_generic_ones() {
        let a = Vec3::new(0.1f64, -2.5, 3.0);
        let b = Vec3::new(7.0f64, 0.3, -1.25);
        assert_eq!(a.const_add(b), a + b);
        assert_eq!(a.const_sub(b), a - b);
        assert_eq!(a.const_scale(0.7), a * 0.7);
        assert_eq!(a.const_dot(b), a.dot(b));
        assert_eq!(a.const_cross(b), a.cross(b));
        assert_eq!(a.const_max_abs(), a.max_abs());
        const C: Vec3<f64> = Vec3::<f64>::new(1.0, 2.0, 3.0).const_cross(Vec3::new(4.0, 5.0, 6.0));
        assert_eq!(C, Vec3::new(-3.0, 6.0, -3.0));
    }

    #[test]
    fn axes_and_dominant_axis() {
        let v = Vec3::new(1.0f64, -3.0, 2.0);
        assert_eq!(v.dominant_axis(), Axis::Y);
        assert_eq!(v[Axis::Y.next()], 2.0);
        assert_eq!(Vec3::new(0.0f32, 0.0, -0.5).dominant_axis(), Axis::Z);
        assert_eq!(Vec3::splat(1.0f32).dominant_axis(), Axis::X);
        assert_eq!(Axis::Z.next(), Axis::X);
    }

    #[test]
    fn max_abs_and_arrays() {
        let v = Vec3::from([-5.0f32, 2.0, 4.0]);
        assert_eq!(v.max_abs(), 5.0);
        assert_eq!(<[f32; 3]>::from(-v), [5.0, -2.0, -4.0]);
        assert!(!Vec3::new(0.0, f32::NAN, 0.0).is_finite());
    }
}
