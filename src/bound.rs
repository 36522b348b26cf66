//! Measured error bounds, stated in the units the differential tests measure.

/// A kernel's measured error against the [`reference`](mod@crate::reference) oracle.
///
/// The figures hold for every test case whose reference
/// [`margin`](crate::reference::Outcome::margin) is at least `band`: rays that pass no closer
/// than that (relative) distance to a hit/miss boundary (a silhouette, an edge, an interval end,
/// the parallel case). Inside the band, a kernel may report a hit where the reference misses or
/// the other way round; outside it, hit or miss always agrees and the errors below hold.
///
/// All three are relative, so they hold at any scene scale:
/// - `band` and `t` are distances divided by the query's length scale `L`, the oracle's
///   [`scale`](crate::reference::Outcome::scale): `t` bounds `|t − t_ref|·|D|·cos θ / L`, the
///   error of the hit's position along the ray projected on the normal (`θ` the angle between
///   ray and reference normal). The projection removes the ill-conditioning of grazing hits,
///   whose position along the ray no float type can pin down, and keeps what matters: how far
///   the reported point is from the surface;
/// - `normal` bounds `|n − n_ref| / κ`, the angle between the normals in radians (to first
///   order) over the [`condition`](crate::reference::Outcome::condition) `κ` of the query;
/// - `weights` bounds `|w_i − w_ref,i|·h_i·cos θ / L` for each barycentric weight, `h_i` the
///   triangle's height over the edge opposite vertex `i`: the weight's error as a distance in
///   the plane, like `t`; zero for shapes that report no weights.
///
/// For the fixed-point types, whose step is absolute, so are the figures: `band` is a distance
/// in scene units (`margin · L`), `t` bounds `|t − t_ref|`, `normal` bounds `|n − n_ref|` (times
/// `r / (r + 1)` for a sphere, whose normal also carries its quantised point's error over `r`)
/// and
/// `weights` bounds `|w_i − w_ref,i|`, and directions of about unit length are assumed (`t` is
/// quantised to the type's step, so a long direction magnifies it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorBound {
    /// The boundary band: cases with a reference margin below it are not checked.
    pub band: f64,
    /// Largest `|t − t_ref|·|D|·cos θ / L` outside the band.
    pub t: f64,
    /// Largest `|n − n_ref| / κ` outside the band.
    pub normal: f64,
    /// Largest barycentric weight error outside the band (triangles only).
    pub weights: f64,
}

impl ErrorBound {
    /// A bound given in multiples of `unit` (a float type's ε, or a fixed-point type's step).
    ///
    /// ```
    /// use isect::ErrorBound;
    ///
    /// let b = ErrorBound::in_units(0.5, 16.0, 4.0, 2.0, 0.0);
    /// assert_eq!((b.band, b.t, b.normal, b.weights), (8.0, 2.0, 1.0, 0.0));
    /// ```
    #[must_use]
    pub const fn in_units(unit: f64, band: f64, t: f64, normal: f64, weights: f64) -> Self {
        Self {
            band: band * unit,
            t: t * unit,
            normal: normal * unit,
            weights: weights * unit,
        }
    }
}

/// A kernel whose error has been measured in the scalar type `S`, against the
/// [`reference`](mod@crate::reference) oracle: one implementation per kernel and type, written
/// once in the kernel's file. A test or fuzz body that asks for the bound of a kernel or a type
/// that has none does not compile.
///
/// The kernels are the triangle tests' marker types ([`Cramer`](crate::triangle::Cramer), ...)
/// and the shapes themselves ([`Sphere<S>`](crate::Sphere), [`Plane<S>`](crate::Plane),
/// [`PreparedTriangle<S>`](crate::triangle::PreparedTriangle)).
///
/// ```
/// use isect::triangle::Cramer;
/// use isect::{ErrorBound, Measured, Sphere};
///
/// fn band<K: Measured<f32>>() -> f64 {
///     K::ERROR_BOUND.band
/// }
/// assert_eq!(<Sphere<f32> as Measured<f32>>::NAME, "sphere");
/// assert_eq!(band::<Cramer>(), 16.0 * f32::EPSILON as f64);
/// ```
pub trait Measured<S> {
    /// The kernel's name, as tests, fuzz targets and reports print it.
    const NAME: &'static str;
    /// Its measured error, with the band it holds outside of.
    const ERROR_BOUND: ErrorBound;
}

/// A kernel's [`Measured`] figures in every type, in multiples of the type's unit (`ε` for the
/// floats, the step for fixed point): `[band, t, normal, weights]` each. `shape K` measures
/// `K<S>`, `test K` the marker type `K`.
macro_rules! measured {
    (shape $kernel:ident, $($rest:tt)*) => {
        $crate::bound::measured!(@all
            $kernel<f32>, $kernel<f64>,
            $kernel<$crate::fixed_point::Q16>, $kernel<$crate::fixed_point::Q24>, $($rest)*);
    };
    (test $kernel:ident, $($rest:tt)*) => {
        $crate::bound::measured!(@all $kernel, $kernel, $kernel, $kernel, $($rest)*);
    };
    (@all $f32k:ty, $f64k:ty, $q16k:ty, $q24k:ty, $name:literal,
        f32: $f32:tt, f64: $f64:tt, Q16: $q16:tt, Q24: $q24:tt $(,)?) => {
        #[cfg(feature = "libm")]
        $crate::bound::measured!(@one $f32k, f32, $name, f32::EPSILON as f64, $f32);
        #[cfg(feature = "libm")]
        $crate::bound::measured!(@one $f64k, f64, $name, f64::EPSILON, $f64);
        #[cfg(feature = "fixed")]
        $crate::bound::measured!(@one $q16k, $crate::fixed_point::Q16, $name, 1.0 / 65536.0, $q16);
        #[cfg(feature = "fixed")]
        $crate::bound::measured!(@one $q24k, $crate::fixed_point::Q24, $name, 1.0 / 256.0, $q24);
    };
    (@one $kernel:ty, $t:ty, $name:literal, $unit:expr, [$band:expr, $tt:expr, $n:expr, $w:expr]) => {
        impl $crate::bound::Measured<$t> for $kernel {
            const NAME: &'static str = $name;
            const ERROR_BOUND: $crate::bound::ErrorBound =
                $crate::bound::ErrorBound::in_units($unit, $band, $tt, $n, $w);
        }
    };
}
pub(crate) use measured;
