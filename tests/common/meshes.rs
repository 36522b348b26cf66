//! Closed meshes the leak, crossing and containment tests share, built indexed so that
//! triangles share their vertices exactly.

use super::*;
use std::collections::HashMap;

/// A closed, convex triangle mesh whose triangles wind counter-clockwise seen from outside.
pub struct Mesh {
    pub name: String,
    pub vertices: Vec<[f64; 3]>,
    pub triangles: Vec<[usize; 3]>,
}

impl Mesh {
    pub fn new(name: &str, vertices: Vec<[f64; 3]>, mut triangles: Vec<[usize; 3]>) -> Self {
        let centroid = scale(
            vertices.iter().fold([0.0; 3], |a, &v| add(a, v)),
            1.0 / vertices.len() as f64,
        );
        for t in &mut triangles {
            let [a, b, c] = t.map(|i| vertices[i]);
            let outward = dot(cross(sub(b, a), sub(c, a)), sub(a, centroid));
            if outward < 0.0 {
                t.swap(1, 2);
            }
        }
        let mesh = Self {
            name: name.into(),
            vertices,
            triangles,
        };
        mesh.assert_closed();
        mesh
    }

    /// Every directed edge appears once, and its reverse once: a closed, oriented surface.
    pub fn assert_closed(&self) {
        let mut edges = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        for (&(a, b), &n) in &edges {
            assert_eq!(n, 1, "{}: edge {a}-{b} used {n} times", self.name);
            assert_eq!(
                edges.get(&(b, a)),
                Some(&1),
                "{}: edge {a}-{b} is open",
                self.name
            );
        }
    }

    pub fn centroid(&self) -> [f64; 3] {
        let sum = self.vertices.iter().fold([0.0; 3], |a, &v| add(a, v));
        scale(sum, 1.0 / self.vertices.len() as f64)
    }

    /// The edges, each once.
    pub fn edges(&self) -> Vec<(usize, usize)> {
        let mut edges: Vec<_> = self
            .triangles
            .iter()
            .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
            .filter(|&(a, b)| a < b)
            .collect();
        edges.sort_unstable();
        edges
    }

    /// The triangles around each vertex.
    pub fn rings(&self) -> Vec<Vec<usize>> {
        let mut rings = vec![Vec::new(); self.vertices.len()];
        for (i, t) in self.triangles.iter().enumerate() {
            for &v in t {
                rings[v].push(i);
            }
        }
        rings
    }
}

pub const PHI: f64 = 1.618_033_988_749_895;

pub fn icosphere(level: u32) -> Mesh {
    let mut vertices: Vec<[f64; 3]> = [
        [-1.0, PHI, 0.0],
        [1.0, PHI, 0.0],
        [-1.0, -PHI, 0.0],
        [1.0, -PHI, 0.0],
        [0.0, -1.0, PHI],
        [0.0, 1.0, PHI],
        [0.0, -1.0, -PHI],
        [0.0, 1.0, -PHI],
        [PHI, 0.0, -1.0],
        [PHI, 0.0, 1.0],
        [-PHI, 0.0, -1.0],
        [-PHI, 0.0, 1.0],
    ]
    .map(|v| scale(v, 1.0 / norm(v)))
    .to_vec();
    let mut triangles = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut midpoints = HashMap::new();
        let mut midpoint = |a: usize, b: usize, vertices: &mut Vec<[f64; 3]>| {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let m = scale(add(vertices[a], vertices[b]), 0.5);
                vertices.push(scale(m, 1.0 / norm(m)));
                vertices.len() - 1
            })
        };
        triangles = triangles
            .iter()
            .flat_map(|&[a, b, c]| {
                let ab = midpoint(a, b, &mut vertices);
                let bc = midpoint(b, c, &mut vertices);
                let ca = midpoint(c, a, &mut vertices);
                [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
            })
            .collect();
    }
    Mesh::new(&format!("icosphere level {level}"), vertices, triangles)
}

pub fn cube() -> Mesh {
    let vertices: Vec<[f64; 3]> = (0..8)
        .map(|i| [i & 1, (i >> 1) & 1, (i >> 2) & 1].map(|b| if b == 1 { 1.0 } else { -1.0 }))
        .collect();
    let mut triangles = Vec::new();
    for axis in 0..3 {
        for side in 0..2 {
            let corners: Vec<usize> = (0..8).filter(|i| (i >> axis) & 1 == side).collect();
            // The four corners of a face, in order around it.
            let [a, b, c, d] = [corners[0], corners[1], corners[3], corners[2]];
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    Mesh::new("cube", vertices, triangles)
}

/// Two fans of `n` thin triangles around the apexes of a double cone.
pub fn double_cone(n: usize) -> Mesh {
    let mut vertices = vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
    let angle = |i: usize| 2.0 * std::f64::consts::PI * i as f64 / n as f64;
    vertices.extend((0..n).map(|i| [angle(i).cos(), angle(i).sin(), 0.0]));
    let rim = |i: usize| 2 + i % n;
    let triangles = (0..n)
        .flat_map(|i| [[0, rim(i), rim(i + 1)], [1, rim(i + 1), rim(i)]])
        .collect();
    Mesh::new(
        &format!("double cone of {} thin triangles", 2 * n),
        vertices,
        triangles,
    )
}

/// A tetrahedron with one face split around a triangle `ratio` its size, itself split around
/// one `ratio²` its size: triangles of size 1, `ratio` and `ratio²` side by side.
pub fn nested_tetrahedron(ratio: f64) -> Mesh {
    let mut vertices = vec![
        [1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
    ];
    let mut triangles = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2]];
    let mut outer = [1, 2, 3];
    for _ in 0..2 {
        let [a, b, c] = outer.map(|i| vertices[i]);
        let centre = scale(add(add(a, b), c), 1.0 / 3.0);
        let first = vertices.len();
        for v in [a, b, c] {
            vertices.push(add(centre, scale(sub(v, centre), ratio)));
        }
        let inner = [first, first + 1, first + 2];
        for k in 0..3 {
            let (o0, o1) = (outer[k], outer[(k + 1) % 3]);
            let (i0, i1) = (inner[k], inner[(k + 1) % 3]);
            triangles.push([o0, o1, i0]);
            triangles.push([o1, i1, i0]);
        }
        outer = inner;
    }
    triangles.push(outer);
    Mesh::new(
        "tetrahedron with nested tiny triangles",
        vertices,
        triangles,
    )
}

/// The cube `[-1, 1]³` with each face split into `n × n` squares of two triangles (the diagonal
/// alternating from square to square): `12n²` triangles, coplanar in large groups, whose
/// vertices lie on a grid.
pub fn grid_cube(n: usize) -> Mesh {
    let mut index = HashMap::new();
    let mut vertices = Vec::new();
    let mut id = |p: [i64; 3], vertices: &mut Vec<[f64; 3]>| {
        *index.entry(p).or_insert_with(|| {
            vertices.push(p.map(|c| 2.0 * c as f64 / n as f64 - 1.0));
            vertices.len() - 1
        })
    };
    let n_i = n as i64;
    let mut triangles = Vec::new();
    for axis in 0..3 {
        for side in [0, n_i] {
            for i in 0..n_i {
                for j in 0..n_i {
                    let at = |a: i64, b: i64| {
                        let mut p = [0; 3];
                        p[axis] = side;
                        p[(axis + 1) % 3] = a;
                        p[(axis + 2) % 3] = b;
                        p
                    };
                    let [a, b, c, d] = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
                        .map(|p| id(p, &mut vertices));
                    if (i + j) % 2 == 0 {
                        triangles.push([a, b, c]);
                        triangles.push([a, c, d]);
                    } else {
                        triangles.push([a, b, d]);
                        triangles.push([b, c, d]);
                    }
                }
            }
        }
    }
    Mesh::new(
        &format!("cube of {} grid triangles", triangles.len()),
        vertices,
        triangles,
    )
}
