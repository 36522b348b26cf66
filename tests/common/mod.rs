//! The differential-test harness: seeded case generators, and a tally that checks each
//! kernel answer against the reference oracle and keeps the worst errors it saw.

#![allow(dead_code, unused_imports)] // each test file uses a different part
#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(x <= bound)` fails on NaN too

use isect::reference::check::{Answer, Checked, check};
pub use isect::reference::check::{Measures, hit_invariants};
use isect::reference::{Outcome, Query};
use isect::triangle::{Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, Watertight};
use isect::{ErrorBound, Hit, Interval, Measured, Ray, Shape, Vec3};
use std::fmt::Debug;

pub mod meshes;

/// Cases per distribution, type and routine.
pub const CASES: usize = 100_000;

/// SplitMix64 (Steele, Lea and Flood 2014): tiny, seedable, good enough for test inputs.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Log-uniform in `[lo, hi]`, both positive.
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (self.range(lo.ln(), hi.ln())).exp()
    }

    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    pub fn sign(&mut self) -> f64 {
        if self.chance(0.5) { 1.0 } else { -1.0 }
    }

    pub fn unit_vector(&mut self) -> [f64; 3] {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let len2 = dot(v, v);
            if len2 > 1e-4 && len2 <= 1.0 {
                return scale(v, 1.0 / len2.sqrt());
            }
        }
    }

    /// Uniform in the ball of radius `r`.
    pub fn in_ball(&mut self, r: f64) -> [f64; 3] {
        scale(self.unit_vector(), r * self.unit().cbrt())
    }

    pub fn in_cube(&mut self, half: f64) -> [f64; 3] {
        [
            self.range(-half, half),
            self.range(-half, half),
            self.range(-half, half),
        ]
    }
}

pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    a.map(|x| x * s)
}

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// A unit vector perpendicular to the unit vector `u`.
pub fn perpendicular(rng: &mut Rng, u: [f64; 3]) -> [f64; 3] {
    loop {
        let w = cross(u, rng.unit_vector());
        let len = norm(w);
        if len > 1e-3 {
            return scale(w, 1.0 / len);
        }
    }
}

/// A random rotation's rows, from a uniform unit quaternion; a signed permutation if
/// `quarter`.
pub fn rotation(rng: &mut Rng, quarter: bool) -> [[f64; 3]; 3] {
    if quarter {
        let first = (rng.next_u64() % 3) as usize;
        let second = (first + 1 + (rng.next_u64() % 2) as usize) % 3;
        let mut rows = [[0.0; 3]; 3];
        rows[0][first] = rng.sign();
        rows[1][second] = rng.sign();
        rows[2] = cross(rows[0], rows[1]);
        return rows;
    }
    let q = loop {
        let q = [0; 4].map(|_| rng.range(-1.0, 1.0));
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 0.1 && n <= 1.0 {
            break q.map(|x| x / n);
        }
    };
    let [w, x, y, z] = q;
    // Each row normalised once more: unit to about an ε of `f64`, as a user's axes would be.
    let unit = |a: [f64; 3]| scale(a, 1.0 / norm(a));
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y + w * z),
            2.0 * (x * z - w * y),
        ],
        [
            2.0 * (x * y - w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + w * x),
        ],
        [
            2.0 * (x * z + w * y),
            2.0 * (y * z - w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
    .map(unit)
}

/// A random axis and its index.
pub fn random_axis(rng: &mut Rng) -> (isect::Axis, usize) {
    let k = (rng.next_u64() % 3) as usize;
    (isect::Axis::ALL[k], k)
}

/// A point `c + ρ·u + z·e_k` for a random unit `u` across the axis `k`.
pub fn across_axis(rng: &mut Rng, c: [f64; 3], k: usize, rho: f64, z: f64) -> [f64; 3] {
    let mut e = [0.0; 3];
    e[k] = 1.0;
    let u = perpendicular(rng, e);
    let mut p = add(c, scale(u, rho));
    p[k] += z;
    p
}

/// The float types under test.
pub trait Float: Checked + Debug + 'static {
    const NAME: &'static str;
    /// Largest decimal exponent a "scaled" case may use, so that no kernel product leaves the
    /// type's normal range: the sphere's discriminant is quartic in the scale.
    const SCALE_EXPONENT: f64;
    /// `x` rounded to the type (fixed point: ±∞ to its largest magnitude).
    fn round(x: f64) -> Self {
        Self::from_f64(x)
    }

    /// How far from the coordinate origin a generator may place anything.
    const RANGE: f64 = 1e30;
    /// The sizes of "tiny" triangles.
    const TINY: (f64, f64) = (1e-8, 1e-3);

    /// Decimal digits of precision: how close to a boundary an adversarial case should go.
    fn digits() -> f64 {
        -Self::EPSILON.log10()
    }

    /// The scale of scene a generator builds for the type: its unit-scale scenes are
    /// multiplied by it, so that a coarse fixed-point format sees scenes of as many steps as a
    /// fine one.
    const UNIT: f64 = 1.0;

    /// A direction towards `offset` (in a scene scaled by `scene_scale`) and the `t` at which
    /// it gets there. Floats take any length from 10⁻² to 10² of the offset; fixed point
    /// quantises `t` to its step, so its directions stay near unit length, as its
    /// documentation asks.
    fn aim(rng: &mut Rng, offset: [f64; 3], scene_scale: f64) -> ([f64; 3], f64) {
        let speed = rng.log_range(1e-2, 1e2);
        (scale(offset, speed * scene_scale), 1.0 / speed)
    }
}

impl Float for f32 {
    const NAME: &'static str = "f32";
    const SCALE_EXPONENT: f64 = 6.0;
}

impl Float for f64 {
    const NAME: &'static str = "f64";
    const SCALE_EXPONENT: f64 = 60.0;
}

macro_rules! fixed_float {
    ($t:ty, $name:expr, $unit:expr, $range:expr) => {
        impl Float for $t {
            const NAME: &'static str = $name;
            const SCALE_EXPONENT: f64 = 0.0;
            const RANGE: f64 = $range;
            const TINY: (f64, f64) = (2e-3, 5e-2);
            const UNIT: f64 = $unit;

            fn round(x: f64) -> Self {
                use isect::Arithmetic;
                match x {
                    f64::INFINITY => Self::INFINITY,
                    f64::NEG_INFINITY => -Self::INFINITY,
                    _ => <$t>::from_f64(x).unwrap_or(<$t>::INVALID),
                }
            }

            fn aim(rng: &mut Rng, offset: [f64; 3], scene_scale: f64) -> ([f64; 3], f64) {
                let length = rng.range(0.5, 2.0);
                let distance = norm(offset) * scene_scale;
                (scale(offset, length / norm(offset)), distance / length)
            }
        }
    };
}

fixed_float!(isect::fixed_point::Q16, "q16", 1.0, 4000.0);
fixed_float!(isect::fixed_point::Q24, "q24", 256.0, 500_000.0);

/// How far from the coordinate origin, in units of [`Float::UNIT`], a point may be placed and
/// still have `margin` units around it inside the type's domain.
pub fn within_domain<S: Float>(margin: f64) -> f64 {
    let domain: f64 = S::DOMAIN.into();
    domain / S::UNIT - margin
}

/// Rounds an `f64` vector to the type under test.
pub fn vec<S: Float>(a: [f64; 3]) -> Vec3<S> {
    Vec3::new(S::round(a[0]), S::round(a[1]), S::round(a[2]))
}

/// The exact `f64` value of a vector of the type under test.
pub fn exact<S: Float>(v: Vec3<S>) -> [f64; 3] {
    [v.x.into(), v.y.into(), v.z.into()]
}

/// A ray and interval in the type under test, built from `f64` values.
pub struct Case<S> {
    pub ray: Ray<S>,
    pub interval: Interval<S>,
}

impl<S: Float> Case<S> {
    pub fn new(origin: [f64; 3], direction: [f64; 3], t_min: f64, t_max: f64) -> Self {
        Self {
            ray: Ray::new(vec(origin), vec(direction)),
            interval: Interval::new(S::round(t_min), S::round(t_max)),
        }
    }

    /// The same query for the oracle, converted exactly.
    pub fn query(&self) -> Query {
        Query::from((self.ray, self.interval))
    }
}

/// A random interval for a ray whose interesting hits lie near `t = t_hit`: mostly the whole
/// forward half-line, sometimes finite ends around the hit, sometimes a negative `t_min`.
pub fn interval_near(rng: &mut Rng, t_hit: f64) -> (f64, f64) {
    match rng.next_u64() % 10 {
        0..=5 => (0.0, f64::INFINITY),
        6 | 7 => (t_hit * rng.range(0.0, 1.2), t_hit * rng.range(0.8, 2.5)),
        8 => (-t_hit * rng.range(0.0, 3.0), t_hit * rng.range(0.0, 3.0)),
        _ => (t_hit * rng.range(0.0, 1e-3), f64::INFINITY),
    }
}

/// Checks answers against the oracle and keeps the worst errors.
pub struct Tally {
    label: String,
    bound: ErrorBound,
    epsilon: f64,
    pub cases: usize,
    pub hits: usize,
    pub band: usize,
    pub max_t: f64,
    pub max_normal: f64,
    pub max_weight: f64,
    /// The largest margin at which hit or miss disagreed (inside the band): how wide the band
    /// needs to be.
    pub widest_disagreement: f64,
    /// The largest share of cases the distribution may put in the band.
    max_band_share: f64,
}

impl Tally {
    /// Lets a distribution aimed at boundaries put up to `share` of its cases in the band.
    pub fn allow_band(mut self, share: f64) -> Self {
        self.max_band_share = share;
        self
    }

    pub fn new<S: Float>(routine: &str, distribution: &str, bound: ErrorBound) -> Self {
        Self {
            label: format!("{routine} {} {distribution}", S::NAME),
            bound,
            epsilon: S::EPSILON,
            cases: 0,
            hits: 0,
            band: 0,
            max_t: 0.0,
            max_normal: 0.0,
            max_weight: 0.0,
            widest_disagreement: 0.0,
            max_band_share: 0.05,
        }
    }

    /// Checks one answer against the oracle's `outcome`; `shape` tells what the error
    /// measures need of the shape.
    pub fn check<S: Float>(
        &mut self,
        case: &Case<S>,
        closest: Option<Hit<S>>,
        any: bool,
        outcome: &Outcome,
        shape: Measures,
        describe: &dyn Fn() -> String,
    ) -> Result<(), String> {
        self.cases += 1;
        self.hits += usize::from(closest.is_some());
        let answer = Answer {
            ray: case.ray,
            interval: case.interval,
            closest,
            any,
        };
        let verdict = check(&answer, outcome, shape, &self.bound).map_err(|what| {
            format!(
                "{}: {what}\n  case: {}\n  got: {closest:?}\n  reference: {outcome:?}",
                self.label,
                describe()
            )
        })?;
        if verdict.in_band {
            self.band += 1;
            if verdict.disagreed {
                self.widest_disagreement = self.widest_disagreement.max(verdict.margin);
            }
        }
        if let Some(e) = verdict.errors {
            self.max_t = self.max_t.max(e.t);
            self.max_normal = self.max_normal.max(e.normal);
            self.max_weight = self.max_weight.max(e.weights);
        }
        Ok(())
    }

    /// Prints the figures and checks the distribution did its job: it must produce hits and
    /// misses, and most of its cases must lie outside the band.
    pub fn finish(&self) {
        let eps = self.epsilon;
        println!(
            "{:<34} cases {:>6}  hits {:>6}  band {:>5} ({:.2}%, widest disagreement {:.1e})  t {:.2e} ({:.1} eps)  normal {:.2e} ({:.1} eps)  weights {:.2e} ({:.1} eps)",
            self.label,
            self.cases,
            self.hits,
            self.band,
            100.0 * self.band as f64 / self.cases as f64,
            self.widest_disagreement,
            self.max_t,
            self.max_t / eps,
            self.max_normal,
            self.max_normal / eps,
            self.max_weight,
            self.max_weight / eps,
        );
        assert!(self.hits >= self.cases / 20, "{}: too few hits", self.label);
        assert!(
            self.hits <= self.cases - self.cases / 20,
            "{}: too few misses",
            self.label
        );
        let share = self.band as f64 / self.cases as f64;
        let limit = self.max_band_share;
        assert!(
            share <= limit,
            "{}: band holds {share} > {limit} of the cases",
            self.label
        );
    }
}

/// A shape's differential tests, one `#[test]` per line `name: type, distribution, seed;`,
/// each calling the file's `run` with the shape's measured bound in that type.
#[allow(unused_macros)] // not every test file has shape tests
macro_rules! shape_tests {
    ($shape:ident; $($name:ident: $t:ty, $dist:ident, $seed:expr;)*) => {$(
        #[test]
        fn $name() {
            run::<$t>(Distribution::$dist, $seed, $shape::<$t>::ERROR_BOUND);
        }
    )*};
}
#[allow(unused_imports)] // not every test file has shape tests
pub(crate) use shape_tests;

/// One differential distribution of a shape: [`CASES`] cases drawn by `generate`, each shape's
/// answers checked against the oracle's `outcome` with `measures`, and the figures printed;
/// `share` is the largest part of the cases the distribution may put in the band.
pub fn differential<S: Float, K: Shape<S> + Debug>(
    (routine, distribution): (&str, &str),
    (seed, share): (u64, f64),
    bound: ErrorBound,
    mut generate: impl FnMut(&mut Rng) -> (K, Case<S>),
    outcome: impl Fn(&K, &Query) -> Outcome,
    measures: impl Fn(&K) -> Measures,
) {
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>(routine, distribution, bound).allow_band(share);
    for _ in 0..CASES {
        let (shape, case) = generate(&mut rng);
        let outcome = outcome(&shape, &case.query());
        let closest = shape.closest_hit(&case.ray, case.interval);
        let any = shape.any_hit(&case.ray, case.interval);
        let describe = || format!("{shape:?} {:?} {:?}", case.ray, case.interval);
        if let Err(e) = tally.check(&case, closest, any, &outcome, measures(&shape), &describe) {
            panic!("{e}");
        }
    }
    tally.finish();
}

/// A triangle kernel as the tests run it: its measured bound ([`Measured`]) and its two
/// answers for a triangle and a case. A kernel or type without a bound does not compile.
pub trait TriangleKernel<S: Float>: Measured<S> {
    fn answer(tri: &Triangle<S>, ray: &Ray<S>, interval: Interval<S>) -> (Option<Hit<S>>, bool);
}

macro_rules! triangle_tests {
    ($($test:ty),*) => {$(
        impl<S: Float> TriangleKernel<S> for $test
        where
            $test: Measured<S>,
        {
            fn answer(
                tri: &Triangle<S>,
                ray: &Ray<S>,
                interval: Interval<S>,
            ) -> (Option<Hit<S>>, bool) {
                (
                    tri.closest_hit_with::<$test>(ray, interval),
                    tri.any_hit_with::<$test>(ray, interval),
                )
            }
        }
    )*};
}

triangle_tests!(Cramer, MollerTrumbore, Projection, Watertight);

impl<S: Float> TriangleKernel<S> for PreparedTriangle<S>
where
    PreparedTriangle<S>: Measured<S>,
{
    fn answer(tri: &Triangle<S>, ray: &Ray<S>, interval: Interval<S>) -> (Option<Hit<S>>, bool) {
        let prepared = PreparedTriangle::from(*tri);
        (
            prepared.closest_hit(ray, interval),
            prepared.any_hit(ray, interval),
        )
    }
}
