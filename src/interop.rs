//! Conversions with the vector types of other crates, each behind its own feature, so that a
//! program's own values pass in with `.into()` and hits come back the same way, without glue.
//!
//! | feature | types | both ways with |
//! |---|---|---|
//! | `glam` | `f32`, `f64` | `glam::Vec3`, `glam::Vec3A` (`f32`), `glam::DVec3` (`f64`) |
//! | `nalgebra` | `f32`, `f64` | `nalgebra::Vector3`, `nalgebra::Point3` |
//! | `mint` | any | `mint::Vector3`, `mint::Point3` (and `mint::IntoMint`), which cgmath and others speak |
//! | `bytemuck` | any `Pod` | `Pod` and `Zeroable` for [`Vec3`], so `bytemuck::cast_slice` turns a loader's flat `[f32]` into `[Vec3<f32>]` in place |
//!
//! Without the features, [`Vec3`] already converts with `[T; 3]` and `(T, T, T)`.
//!
//! ```
//! # #[cfg(all(feature = "glam", feature = "nalgebra"))] {
//! use isect::{Interval, Ray, Shape, Sphere};
//!
//! let ball = Sphere::new(glam::Vec3::new(0.0, 0.0, -3.0).into(), 1.0);
//! let ray = Ray::new(nalgebra::Point3::origin().into(), nalgebra::Vector3::new(0.0, 0.0, -1.0).into());
//! let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
//! assert_eq!(glam::Vec3::from(hit.point), glam::Vec3::new(0.0, 0.0, -2.0));
//! # }
//! ```

#[allow(unused_imports)]
use crate::vec3::Vec3;

/// Both directions between [`Vec3<$t>`] and a foreign type with public `x`, `y`, `z` fields
/// and a constructor.
#[allow(unused_macros)]
macro_rules! both_ways {
    ($t:ty, $foreign:ty, |$x:ident, $y:ident, $z:ident| $make:expr) => {
        impl From<$foreign> for Vec3<$t> {
            #[inline]
            fn from(v: $foreign) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<Vec3<$t>> for $foreign {
            #[inline]
            fn from(
                Vec3 {
                    x: $x,
                    y: $y,
                    z: $z,
                }: Vec3<$t>,
            ) -> Self {
                $make
            }
        }
    };
}

#[cfg(feature = "glam")]
mod glam_conversions {
    use super::Vec3;

    both_ways!(f32, glam::Vec3, |x, y, z| glam::Vec3::new(x, y, z));
    both_ways!(f32, glam::Vec3A, |x, y, z| glam::Vec3A::new(x, y, z));
    both_ways!(f64, glam::DVec3, |x, y, z| glam::DVec3::new(x, y, z));
}

#[cfg(feature = "nalgebra")]
mod nalgebra_conversions {
    use super::Vec3;

    both_ways!(f32, nalgebra::Vector3<f32>, |x, y, z| {
        nalgebra::Vector3::new(x, y, z)
    });
    both_ways!(f64, nalgebra::Vector3<f64>, |x, y, z| {
        nalgebra::Vector3::new(x, y, z)
    });
    both_ways!(f32, nalgebra::Point3<f32>, |x, y, z| nalgebra::Point3::new(
        x, y, z
    ));
    both_ways!(f64, nalgebra::Point3<f64>, |x, y, z| nalgebra::Point3::new(
        x, y, z
    ));
}

#[cfg(feature = "mint")]
mod mint_conversions {
    use super::Vec3;

    /// mint's types are generic, and so are these.
    macro_rules! generic_both_ways {
        ($mint:ident) => {
            impl<T> From<mint::$mint<T>> for Vec3<T> {
                #[inline]
                fn from(v: mint::$mint<T>) -> Self {
                    Self::new(v.x, v.y, v.z)
                }
            }

            impl<T> From<Vec3<T>> for mint::$mint<T> {
                #[inline]
                fn from(Vec3 { x, y, z }: Vec3<T>) -> Self {
                    Self { x, y, z }
                }
            }
        };
    }

    generic_both_ways!(Vector3);
    generic_both_ways!(Point3);

    impl<T> mint::IntoMint for Vec3<T> {
        type MintType = mint::Vector3<T>;
    }
}

// SAFETY: `Vec3<T>` is `#[repr(C)]` with three fields of the one type `T`, so it has no
// padding and every bit pattern of its bytes is three valid `T`s when `T` is `Pod`; it is
// `Copy` and `'static` whenever `T` is.
#[cfg(feature = "bytemuck")]
#[allow(unsafe_code)]
unsafe impl<T: bytemuck::Zeroable> bytemuck::Zeroable for Vec3<T> {}

// SAFETY: as above.
#[cfg(feature = "bytemuck")]
#[allow(unsafe_code)]
unsafe impl<T: bytemuck::Pod> bytemuck::Pod for Vec3<T> {}

#[cfg(test)]
mod tests {
    #[allow(unused_imports)]
    use super::Vec3;

    #[cfg(feature = "glam")]
    #[test]
    fn glam_round_trips() {
        let v = Vec3::new(1.0f32, -2.0, 3.5);
        assert_eq!(Vec3::from(glam::Vec3::from(v)), v);
        assert_eq!(Vec3::from(glam::Vec3A::from(v)), v);
        let d = Vec3::new(1.0f64, -2.0, 3.5);
        assert_eq!(Vec3::from(glam::DVec3::from(d)), d);
    }

    #[cfg(feature = "nalgebra")]
    #[test]
    fn nalgebra_round_trips() {
        let v = Vec3::new(1.0f32, -2.0, 3.5);
        assert_eq!(Vec3::from(nalgebra::Vector3::from(v)), v);
        assert_eq!(Vec3::from(nalgebra::Point3::from(v)), v);
        let d = Vec3::new(1.0f64, -2.0, 3.5);
        assert_eq!(Vec3::from(nalgebra::Vector3::from(d)), d);
        assert_eq!(Vec3::from(nalgebra::Point3::from(d)), d);
    }

    #[cfg(feature = "bytemuck")]
    #[test]
    fn a_flat_buffer_is_vectors_in_place() {
        let flat = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0];
        let vectors: &[Vec3<f32>] = bytemuck::cast_slice(&flat);
        assert_eq!(
            vectors,
            [Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)]
        );
        assert_eq!(vectors.as_ptr().cast::<f32>(), flat.as_ptr());
    }
}
