//! The [prepared triangle](crate::triangle::PreparedTriangle) in fixed point: its exact
//! integer preparation, a `const fn` per type.
//!
//! Fixed point keeps the exact integers: `n = e1 × e2` (three `i64`), `e2` and `−e1`, and per
//! query the weights' numerators are the exact edge numerators `(D × e2)·s` and `(D × −e1)·s`
//! over the same determinant `−n·D` (see [`Scalar::prepared_weights`]): the lecture's edge
//! normals `(e2 × n)/|n|²` dotted with `P − v0` are these numerators over `det`, but as
//! integers they would be of degree five. The domain is checked once, here: a triangle with a
//! vertex outside [`Scalar::DOMAIN`] prepares to one that is never hit.

use super::{Linear, Q16, Q24, Quadratic};
use crate::scalar::{Exact, Scalar};
use crate::triangle::PreparedTriangle;
use crate::vec3::Vec3;

macro_rules! prepare_exactly {
    ($t:ident) => {
        impl PreparedTriangle<$t> {
            /// [`PreparedTriangle::new`] as a `const fn`, for a `static`. A triangle with a
            /// vertex outside the domain prepares to one that is never hit.
            ///
            /// ```
            #[doc = concat!("use isect::fixed_point::", stringify!($t), ";")]
            /// use isect::triangle::PreparedTriangle;
            /// use isect::{Interval, Ray, Shape, Vec3};
            ///
            #[doc = concat!("const fn v(x: i32, y: i32, z: i32) -> Vec3<", stringify!($t), "> {")]
            #[doc = concat!("    Vec3::new(", stringify!($t), "::from_int(x), ", stringify!($t), "::from_int(y), ", stringify!($t), "::from_int(z))")]
            /// }
            #[doc = concat!("static TRI: PreparedTriangle<", stringify!($t), "> = PreparedTriangle::<", stringify!($t), ">::const_new(v(0, 0, 0), v(2, 0, 0), v(0, 2, 0));")]
            /// let down = Ray::new(v(1, 0, 1), v(0, 0, -1));
            /// assert_eq!(TRI.closest_hit(&down, Interval::FORWARD).unwrap().t.to_f64(), 1.0);
            /// let far = PreparedTriangle::new(v(0, 0, 0), v(1 << 22, 0, 0), v(0, 2, 0));
            /// assert!(!far.any_hit(&down, Interval::FORWARD));
            /// ```
            pub const fn const_new(
                v0: Vec3<$t>,
                v1: Vec3<$t>,
                v2: Vec3<$t>,
            ) -> Self {
                const fn bits(v: Vec3<$t>) -> [i32; 3] {
                    [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
                }
                let (a, b, c) = (bits(v0), bits(v1), bits(v2));
                // The domain is [−H, H) with H = DOMAIN + one step, as `Scalar::outside_domain`.
                let h = <$t as Scalar>::DOMAIN.to_bits() as i64 + 1;
                let mut k = 0;
                let mut inside = true;
                while k < 3 {
                    let (x, y, z) = (a[k] as i64, b[k] as i64, c[k] as i64);
                    inside &= -h <= x && x < h && -h <= y && y < h && -h <= z && z < h;
                    k += 1;
                }
                if !inside {
                    let zero = Vec3::new(Linear(0), Linear(0), Linear(0));
                    let origin = Vec3::new($t::ZERO, $t::ZERO, $t::ZERO);
                    let flat = Vec3::new(Quadratic(0), Quadratic(0), Quadratic(0));
                    return Self::from_parts(origin, flat, [zero, zero], false);
                }
                let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let n = [
                    e1[1] as i64 * e2[2] as i64 - e1[2] as i64 * e2[1] as i64,
                    e1[2] as i64 * e2[0] as i64 - e1[0] as i64 * e2[2] as i64,
                    e1[0] as i64 * e2[1] as i64 - e1[1] as i64 * e2[0] as i64,
                ];
                Self::from_parts(
                    v0,
                    Vec3::new(Quadratic(n[0]), Quadratic(n[1]), Quadratic(n[2])),
                    [
                        Vec3::new(Linear(e2[0]), Linear(e2[1]), Linear(e2[2])),
                        Vec3::new(Linear(-e1[0]), Linear(-e1[1]), Linear(-e1[2])),
                    ],
                    false,
                )
            }
        }
    };
}

prepare_exactly!(Q16);
prepare_exactly!(Q24);
