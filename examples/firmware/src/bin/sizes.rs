//! One kernel, chosen by a `kernel-*` and a `type-*` feature, called on inputs the compiler
//! cannot see through, its whole hit kept (`black_box`): a kernel whose full hit is built
//! after the decision would otherwise lose that part to dead-code elimination.
//! `.ci/size-report` builds it for every kernel and type and reports the growth of `.text`
//! over the build with no kernel: the flash each kernel costs.

#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
#[allow(unused_imports)]
use isect::{Interval, Plane, Ray, Scalar, Shape, Sphere, Vec3};

#[cfg(feature = "type-f32")]
type S = f32;
#[cfg(feature = "type-q16")]
type S = isect::fixed_point::Q16;
#[cfg(not(any(feature = "type-f32", feature = "type-q16")))]
type S = f32;

#[allow(dead_code)]
fn v(x: S) -> Vec3<S> {
    Vec3::new(black_box(x), black_box(x), black_box(x))
}

#[allow(unused_variables, unused_mut)]
fn query(x: S) -> bool {
    let ray = Ray::new(v(x), v(x));
    let i = Interval::new(black_box(x), black_box(<S as isect::Arithmetic>::INFINITY));
    let mut hit = false;
    #[cfg(feature = "kernel-sphere")]
    {
        hit |= black_box(Sphere::new(v(x), x).closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-plane")]
    {
        hit |= black_box(Plane::new(v(x), x).closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-cuboid")]
    {
        let b = isect::cuboid::Cuboid::new(v(x), v(x));
        hit |= black_box(b.closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-disc")]
    {
        hit |= black_box(isect::disc::Disc::new(v(x), v(x), x).closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-cylinder")]
    {
        let c = isect::cylinder::Cylinder::new(v(x), isect::Axis::ALL[black_box(1) % 3], x, x);
        hit |= black_box(c.closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-capsule")]
    {
        let c = isect::capsule::Capsule::new(v(x), isect::Axis::ALL[black_box(1) % 3], x, x);
        hit |= black_box(c.closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-cone")]
    {
        let c = isect::cone::Cone::new(v(x), isect::Axis::ALL[black_box(1) % 3], x, x);
        hit |= black_box(c.closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-bilinear")]
    {
        let p = isect::bilinear::BilinearPatch::new(v(x), v(x), v(x), v(x));
        hit |= black_box(p.closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-oriented-box")]
    {
        let b = isect::oriented_box::OrientedBox::new(v(x), [v(x), v(x), v(x)], v(x));
        hit |= black_box(b.closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-parametric")]
    {
        use isect::parametric::{Parametric, Subdivision};
        // A saddle, polynomial: the surface's own cost is a few multiplications.
        fn saddle(u: S, v: S) -> Vec3<S> {
            Vec3::new(u, v, u * v)
        }
        let search = Subdivision {
            levels: black_box(6),
            boxes: black_box(64),
            newton: black_box(8),
            tolerance: x,
        };
        let p = Parametric::new(saddle, [Interval::new(x, x); 2], [x, x], search, x);
        hit |= black_box(p.closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-cramer")]
    {
        let t = isect::triangle::Triangle::new(v(x), v(x), v(x));
        hit |= black_box(t.closest_hit_with::<isect::triangle::Cramer>(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-moller-trumbore")]
    {
        let t = isect::triangle::Triangle::new(v(x), v(x), v(x));
        hit |= black_box(t.closest_hit_with::<isect::triangle::MollerTrumbore>(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-projection")]
    {
        let t = isect::triangle::Triangle::new(v(x), v(x), v(x));
        hit |= black_box(t.closest_hit_with::<isect::triangle::Projection>(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-watertight")]
    {
        let t = isect::triangle::Triangle::new(v(x), v(x), v(x));
        hit |= black_box(t.closest_hit_with::<isect::triangle::Watertight>(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-prepared")]
    {
        let t = isect::triangle::Triangle::new(v(x), v(x), v(x));
        hit |= black_box(isect::triangle::PreparedTriangle::from(t).closest_hit(&ray, i)).is_some();
    }
    #[cfg(feature = "kernel-scene")]
    {
        use isect::scene::{Object, Scene};
        let t = isect::triangle::Triangle::new(v(x), v(x), v(x));
        let objects = [
            Object::Sphere(Sphere::new(v(x), x)),
            Object::Plane(Plane::new(v(x), x)),
            Object::Triangle(t),
        ];
        hit |= black_box(Scene::new(&objects).closest_hit(&ray, i)).is_some();
    }
    hit
}

#[entry]
fn main() -> ! {
    let x: S = black_box(<S as isect::Arithmetic>::ONE);
    black_box(query(x));
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        cortex_m::asm::wfi();
    }
}
