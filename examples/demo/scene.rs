//! The demo scene, shared by the host renderer and the firmware: two spheres, a floor, a
//! triangle-mesh pyramid, a box, a disc, a cylinder, a capsule, a turned box, a cone, a
//! twisted wall and a light, as `static`s in each numeric type.
//!
//! `demo_scene!(module, Type, convert, scale)` defines `module::SCENE`, `module::LIGHT` and
//! `module::EYE`, where `convert` is a `const fn(f64) -> Type` and the scene is `scale` times
//! its unit size (a coarse fixed-point format wants a larger scene; `t` does not change).

macro_rules! demo_scene {
    ($module:ident, $t:ty, $c:expr, $scale:expr) => {
        pub mod $module {
            #[allow(unused_imports)]
            use super::*;
            use isect::capsule::Capsule;
            use isect::cone::Cone;
            use isect::cuboid::Cuboid;
            use isect::cylinder::Cylinder;
            use isect::disc::Disc;
            use isect::oriented_box::OrientedBox;
            use isect::scene::{Mesh, Object, Scene};
            use isect::{Axis, Plane, Sphere, Vec3};

            const fn v(x: f64, y: f64, z: f64) -> Vec3<$t> {
                let k = $scale;
                Vec3::new($c(x * k), $c(y * k), $c(z * k))
            }

            /// A square pyramid standing on the floor, four sides and a base.
            static PYRAMID_VERTICES: [Vec3<$t>; 5] = [
                v(-2.9, 0.0, -4.1),
                v(-1.5, 0.0, -4.1),
                v(-1.5, 0.0, -5.5),
                v(-2.9, 0.0, -5.5),
                v(-2.2, 1.6, -4.8),
            ];
            static PYRAMID_FACES: [[u16; 3]; 6] = [
                [0, 1, 4],
                [1, 2, 4],
                [2, 3, 4],
                [3, 0, 4],
                [0, 2, 1],
                [0, 3, 2],
            ];
            static PYRAMID: Mesh<'static, $t> =
                match Mesh::try_new(&PYRAMID_VERTICES, &PYRAMID_FACES) {
                    Ok(mesh) => mesh,
                    Err(_) => panic!("bad pyramid index"),
                };

            /// A unit vector (not scaled with the scene).
            const fn unit(x: f64, y: f64, z: f64) -> Vec3<$t> {
                Vec3::new($c(x), $c(y), $c(z))
            }

            /// A small block on the floor at the front right, turned 35° about the vertical.
            static BLOCK: OrientedBox<$t> = OrientedBox::new(
                v(1.4, 0.2, -1.6),
                [
                    unit(0.819_152_044_288_992, 0.0, -0.573_576_436_351_046),
                    unit(0.0, 1.0, 0.0),
                    unit(0.573_576_436_351_046, 0.0, 0.819_152_044_288_992),
                ],
                v(0.25, 0.2, 0.2),
            );

            /// A marker cone (a shape of its own in the scene: `Object::Custom`).
            static MARKER: Cone<$t> = Cone::new(
                v(-1.8, 0.35, -1.9),
                Axis::Y,
                $c(0.35 * $scale),
                $c(0.25 * $scale),
            );

            /// A twisted wall: its corners `p00, p10, p01, p11` (the quad around them runs
            /// `p00, p10, p11, p01`).
            static WALL: isect::bilinear::BilinearPatch<$t> = isect::bilinear::BilinearPatch::new(
                v(0.9, 0.0, -6.0),
                v(3.6, 0.0, -6.9),
                v(0.9, 2.1, -7.2),
                v(3.6, 2.1, -5.7),
            );

            /// The scene.
            pub static SCENE: Scene<'static, $t> = Scene::new(&[
                Object::Plane(Plane::new(v(0.0, 1.0, 0.0), $c(0.0))),
                Object::Sphere(Sphere::new(v(0.0, 1.0, -4.0), $c(1.0 * $scale))),
                Object::Sphere(Sphere::new(v(1.7, 0.5, -3.0), $c(0.5 * $scale))),
                Object::Mesh(PYRAMID),
                // A crate behind the small sphere, and a round sign leaning back on the left.
                Object::Cuboid(Cuboid::new(v(2.0, 0.0, -5.6), v(3.1, 1.1, -4.5))),
                Object::Disc(Disc::new(
                    v(-1.1, 0.6, -2.7),
                    v(0.3, 0.2, 1.0),
                    $c(0.45 * $scale),
                )),
                // A post standing on the floor at the left.
                Object::Cylinder(Cylinder::new(
                    v(-3.0, 0.6, -3.4),
                    Axis::Y,
                    $c(0.6 * $scale),
                    $c(0.3 * $scale),
                )),
                // A pill lying on the floor in front of the big sphere, across the view.
                Object::Capsule(Capsule::new(
                    v(0.6, 0.22, -2.4),
                    Axis::X,
                    $c(0.35 * $scale),
                    $c(0.22 * $scale),
                )),
                Object::OrientedBox(&BLOCK),
                // A marker cone standing on the floor at the front left.
                Object::Custom(&MARKER),
                // A twisted wall at the back right, behind the crate.
                Object::Custom(&WALL),
            ]);

            /// The point light.
            pub static LIGHT: Vec3<$t> = v(-4.0, 6.0, 1.0);

            /// The camera position.
            pub static EYE: Vec3<$t> = v(0.0, 1.8, 0.5);

            /// The ray through pixel `(i, j)` of a `width × height` frame whose pixels are
            /// `aspect` times as tall as wide, at `t = 1` on the image plane.
            pub fn primary(
                i: usize,
                j: usize,
                width: usize,
                height: usize,
                aspect: f64,
            ) -> isect::Ray<$t> {
                let x = (i as f64 + 0.5) / width as f64 * 2.0 - 1.0;
                let y = 1.0 - (j as f64 + 0.5) / height as f64 * 2.0;
                let wide = width as f64 / height as f64 / aspect;
                isect::Ray::new(EYE, v(x * wide * 0.7, y * 0.7 - 0.45, -1.0))
            }
        }
    };
}
