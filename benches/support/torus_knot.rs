//! The benches' mesh: a closed tube around the (2, 3) torus knot, generated (no asset file),
//! and the rays they trace through it. Shared by `benches/bvh.rs` and `benches/compare`.

/// A tube of `rings × sides` quads (two triangles each) around the (2, 3) torus knot.
pub fn torus_knot(rings: usize, sides: usize) -> (Vec<[f32; 3]>, Vec<[u16; 3]>) {
    use std::f64::consts::TAU;
    let curve = |s: f64| {
        let (p, q) = (2.0, 3.0);
        let r = 2.0 + (q * s).cos();
        [r * (p * s).cos(), r * (p * s).sin(), -(q * s).sin()]
    };
    let mut vertices = Vec::with_capacity(rings * sides);
    for i in 0..rings {
        let s = TAU * i as f64 / rings as f64;
        let (a, b) = (curve(s), curve(s + 1e-4));
        let t = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let norm = |v: [f64; 3]| {
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            v.map(|x| x / l)
        };
        let t = norm(t);
        let cross = |u: [f64; 3], v: [f64; 3]| {
            [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ]
        };
        let n = norm(cross(t, [0.0, 0.0, 1.0]));
        let m = cross(t, n);
        for j in 0..sides {
            let phi = TAU * j as f64 / sides as f64;
            let (c, s) = (0.4 * phi.cos(), 0.4 * phi.sin());
            let v = [0, 1, 2].map(|k| a[k] + c * n[k] + s * m[k]);
            vertices.push(v.map(|x| x as f32));
        }
    }
    let id = |i: usize, j: usize| ((i % rings) * sides + j % sides) as u16;
    let mut indices = Vec::with_capacity(2 * rings * sides);
    for i in 0..rings {
        for j in 0..sides {
            let [a, b, c, d] = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
            indices.push([a, b, c]);
            indices.push([a, c, d]);
        }
    }
    (vertices, indices)
}

struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 40) as f32) / (1u64 << 24) as f32
    }
}

/// Rays per side of the camera grid; the random set has as many rays.
pub const SIDE: usize = 256;

/// Coherent rays from one eye through a grid over the knot: `(origin, direction)`.
pub fn camera_rays() -> Vec<([f32; 3], [f32; 3])> {
    let eye = [0.0, -9.0, 4.0];
    (0..SIDE * SIDE)
        .map(|k| {
            let (x, y) = ((k % SIDE) as f32, (k / SIDE) as f32);
            let (u, v) = (x / SIDE as f32 - 0.5, y / SIDE as f32 - 0.5);
            let target = [7.0 * u, 0.0, -7.0 * v];
            (eye, [0, 1, 2].map(|k| target[k] - eye[k]))
        })
        .collect()
}

/// Rays between two random points of the knot's box: `(origin, direction)`.
pub fn random_rays() -> Vec<([f32; 3], [f32; 3])> {
    let mut rng = Rng(7);
    let mut point = |half: f32| {
        [
            (rng.unit() - 0.5) * 2.0 * half,
            (rng.unit() - 0.5) * 2.0 * half,
            (rng.unit() - 0.5) * half,
        ]
    };
    (0..SIDE * SIDE)
        .map(|_| {
            let (a, b) = (point(4.0), point(4.0));
            (a, [0, 1, 2].map(|k| b[k] - a[k]))
        })
        .collect()
}
