//! Traces the demo scene (two spheres, a floor plane, a triangle) and prints it as ASCII art,
//! with diffuse shading and hard shadows from any-hit rays.
//!
//! ```text
//! cargo run --release --example render -- [--type f32|f64] [--width N] [--height N]
//! ```

use isect::triangle::Triangle;
use isect::{Hit, Interval, Plane, Ray, Scalar, Shape, Sphere, Vec3};
use std::time::Instant;

/// The scalar types the example can trace in, with the conversions it needs.
trait Real: Scalar {
    fn of(x: f64) -> Self;
    fn get(self) -> f64;
}

impl Real for f32 {
    fn of(x: f64) -> Self {
        x as f32
    }
    fn get(self) -> f64 {
        self.into()
    }
}

impl Real for f64 {
    fn of(x: f64) -> Self {
        x
    }
    fn get(self) -> f64 {
        self
    }
}

fn v<S: Real>(x: f64, y: f64, z: f64) -> Vec3<S> {
    Vec3::new(S::of(x), S::of(y), S::of(z))
}

struct Scene<S> {
    spheres: [Sphere<S>; 2],
    floor: Plane<S>,
    triangle: Triangle<S>,
    light: Vec3<S>,
}

impl<S: Real> Scene<S> {
    fn demo() -> Self {
        Self {
            spheres: [
                Sphere::new(v(0.0, 1.0, -4.0), S::of(1.0)),
                Sphere::new(v(1.7, 0.5, -3.0), S::of(0.5)),
            ],
            floor: Plane::new(v(0.0, 1.0, 0.0), S::ZERO),
            triangle: Triangle::new(v(-3.2, 0.0, -4.6), v(-1.3, 0.0, -4.0), v(-2.4, 2.0, -4.5)),
            light: v(-4.0, 6.0, 1.0),
        }
    }

    fn shapes(&self) -> [&dyn Shape<S>; 4] {
        [
            &self.spheres[0],
            &self.spheres[1],
            &self.floor,
            &self.triangle,
        ]
    }

    /// The closest hit over all shapes, each searched only up to the best `t` so far.
    fn closest_hit(&self, ray: &Ray<S>) -> Option<Hit<S>> {
        let mut interval = Interval::new(S::of(1e-4), S::of(100.0));
        let mut best = None;
        for shape in self.shapes() {
            if let Some(hit) = shape.closest_hit(ray, interval) {
                interval.max = hit.t;
                best = Some(hit);
            }
        }
        best
    }

    /// Diffuse brightness in `[0, 1]` of the first surface `ray` meets; `None` for the sky.
    fn shade(&self, ray: &Ray<S>, shadow_rays: &mut u64) -> Option<f64> {
        let hit = self.closest_hit(ray)?;
        let normal = if hit.front_face {
            hit.normal
        } else {
            -hit.normal
        };
        // The shadow ray reaches the light at t = 1; start it just off the surface.
        let to_light = Ray::through(hit.point, self.light);
        *shadow_rays += 1;
        let blocked = self
            .shapes()
            .iter()
            .any(|s| s.any_hit(&to_light, Interval::new(S::of(1e-3), S::ONE)));
        let lambert = normal.dot(to_light.direction).get() / to_light.direction.length().get();
        let ambient = 0.08;
        Some(if blocked {
            ambient
        } else {
            ambient + 0.92 * lambert.max(0.0)
        })
    }
}

fn render<S: Real>(width: usize, height: usize) {
    let scene = Scene::<S>::demo();
    let eye = v::<S>(0.0, 1.8, 0.5);
    let ramp = b".,:;=+*#%@";
    let start = Instant::now();
    let mut shadow_rays = 0;
    let mut rows = Vec::with_capacity(height);
    for j in 0..height {
        let mut row = String::with_capacity(width);
        for i in 0..width {
            // Pixels on the plane z = eye.z − 1; terminal cells are about twice as tall as wide.
            let x = (i as f64 + 0.5) / width as f64 * 2.0 - 1.0;
            let y = 1.0 - (j as f64 + 0.5) / height as f64 * 2.0;
            let aspect = width as f64 / height as f64 / 2.0;
            let pixel = eye + v(x * aspect * 0.7, y * 0.7 - 0.45, -1.0);
            let ray = Ray::through(eye, pixel);
            row.push(match scene.shade(&ray, &mut shadow_rays) {
                None => ' ',
                Some(b) => ramp[((b * ramp.len() as f64) as usize).min(ramp.len() - 1)] as char,
            });
        }
        rows.push(row);
    }
    let elapsed = start.elapsed();
    for row in rows {
        println!("{row}");
    }
    let rays = (width * height) as u64 + shadow_rays;
    let seconds = elapsed.as_secs_f64();
    println!(
        "{} rays ({} primary, {shadow_rays} shadow) in {:.3} ms: {:.1} Mrays/s",
        rays,
        width * height,
        seconds * 1e3,
        rays as f64 / seconds / 1e6
    );
}

fn main() {
    let mut args = std::env::args().skip(1);
    let (mut ty, mut width, mut height) = (String::from("f32"), 78, 32);
    while let Some(flag) = args.next() {
        let value = args.next().unwrap_or_default();
        match flag.as_str() {
            "--type" => ty = value,
            "--width" => width = value.parse().expect("--width takes a number"),
            "--height" => height = value.parse().expect("--height takes a number"),
            _ => {
                eprintln!("usage: render [--type f32|f64] [--width N] [--height N]");
                std::process::exit(2);
            }
        }
    }
    match ty.as_str() {
        "f32" => render::<f32>(width, height),
        "f64" => render::<f64>(width, height),
        other => {
            eprintln!("unknown type {other}: use f32 or f64");
            std::process::exit(2);
        }
    }
}
