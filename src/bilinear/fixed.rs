//! The fixed-point patch: Reshetov's quadratic with exact coefficients, its roots' place in
//! `[0, 1]` decided exactly, `v` and `t` from the root carried to 60 fractional bits. See the
//! [module](super) documentation.

use super::{BilinearPatch, Differences};
use crate::aabb::Aabb;
use crate::fixed_point::integer::{
    Reciprocal, bits, cone_quotient, div_round_by, div_round_fine_by, dot_64_32, mul_32, mul_64,
    mul_64_32, squares_cover, unit,
};
use crate::fixed_point::{Q16, Q24};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::shape::Shape;
use crate::vec3::Vec3;

/// The fractional bits of the root `u` the ruling is formed at.
const ROOT: u32 = 60;

/// The fractional bits `u` and `v` are reported with before they are rounded to the step.
const FINE: u32 = 30;

/// `1` in [`FINE`] units.
const ONE: i32 = 1 << FINE;

/// The bits of a vector's components (values of degree one).
type Raw = [i32; 3];

/// The six [`Differences`] as raw bits, in their order.
struct Sides {
    q00: Raw,
    q10: Raw,
    e10: Raw,
    e11: Raw,
    e00: Raw,
    w: Raw,
}

/// A root that passed every test: `t` in the type's bits, `(u, v)` in [`FINE`] units and the
/// unnormalised normal `∂P/∂u × ∂P/∂v`.
struct Root {
    t: i32,
    uv: [i32; 2],
    normal: [i128; 3],
    /// `t` before rounding, `num·2^e/den` (`den > 0`): two roots within a step of each other
    /// are ordered on it.
    exact_t: (i128, i128, i32),
}

impl Root {
    /// Whether this root comes before `other`: on the rounded `t`, and on the quotients they
    /// were rounded from (cut to 62 bits each) where those are equal.
    fn before(&self, other: &Root) -> bool {
        if self.t != other.t {
            return self.t < other.t;
        }
        let ((n1, d1, e1), (n2, d2, e2)) = (self.exact_t, other.exact_t);
        if (n1 < 0) != (n2 < 0) || n1 == 0 || n2 == 0 {
            return n1 < n2;
        }
        // |n1|·d2·2^e1 against |n2|·d1·2^e2, each product of two 62-bit cuts.
        let top = |v: i128| {
            let s = bits(v.unsigned_abs()).saturating_sub(62);
            ((v.unsigned_abs() >> s) as u64, s as i32)
        };
        let product = |(a, sa): (u64, i32), (b, sb): (u64, i32)| {
            (mul_64(a as i64, b as i64) as u128, sa + sb)
        };
        let (x, kx) = product(top(n1), top(d2));
        let (y, ky) = product(top(n2), top(d1));
        let (kx, ky) = (kx + e1, ky + e2);
        // x·2^kx against y·2^ky: by their leading bits, else aligned (on the same leading
        // bit, the shifted one stays within the other's 124 bits).
        let (bx, by) = (bits(x) as i32 + kx, bits(y) as i32 + ky);
        let order = if bx != by {
            bx.cmp(&by)
        } else if kx >= ky {
            (x << (kx - ky)).cmp(&y)
        } else {
            x.cmp(&(y << (ky - kx)))
        };
        // Of two negative values the larger magnitude comes first.
        if n1 > 0 { order.is_lt() } else { order.is_gt() }
    }
}

/// `[f(a₀, b₀), f(a₁, b₁), f(a₂, b₂)]`, spelled out (an index the optimiser cannot see
/// through would leave a bounds check, a panic path, behind).
#[inline(always)]
fn zip<A: Copy, B: Copy, T>(a: [A; 3], b: [B; 3], f: impl Fn(A, B) -> T) -> [T; 3] {
    [f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2])]
}

/// `a × b` for `|aᵢ|, |bᵢ| < 2³¹` with `|a × b|` below 2⁶³ (the callers' bounds).
#[inline]
fn cross_32(a: Raw, b: Raw) -> [i64; 3] {
    let c = |i: usize, j: usize| mul_32(a[i], b[j]) - mul_32(a[j], b[i]);
    [c(1, 2), c(2, 0), c(0, 1)]
}

/// `d × p` for `|dᵢ| < 2³⁰` and `|pᵢ| < 2⁶²`.
#[inline]
fn cross_32_64(d: Raw, p: [i64; 3]) -> [i128; 3] {
    let c = |i: usize, j: usize| mul_64_32(p[j], d[i]) - mul_64_32(p[i], d[j]);
    [c(1, 2), c(2, 0), c(0, 1)]
}

/// `a × b` for `|aᵢ|, |bᵢ| < 2⁶²` and `|a × b|` below 2¹²⁶.
#[inline]
fn cross_64(a: [i64; 3], b: [i64; 3]) -> [i128; 3] {
    let c = |i: usize, j: usize| mul_64(a[i], b[j]) - mul_64(a[j], b[i]);
    [c(1, 2), c(2, 0), c(0, 1)]
}

/// The vectors shifted right by one amount so that their largest component is below 2⁶²,
/// and that amount: their products then sum within 3·2¹²⁴.
#[inline]
fn cut<const N: usize>(vectors: [[i128; 3]; N]) -> ([[i64; 3]; N], u32) {
    let mut largest = 0;
    for v in &vectors {
        largest |= v[0].unsigned_abs() | v[1].unsigned_abs() | v[2].unsigned_abs();
    }
    let s = bits(largest).saturating_sub(62);
    (vectors.map(|v| v.map(|c| (c >> s) as i64)), s)
}

/// `a · b` for components below 2⁶².
#[inline]
fn dot_62(a: [i64; 3], b: [i64; 3]) -> i128 {
    mul_64(a[0], b[0]) + mul_64(a[1], b[1]) + mul_64(a[2], b[2])
}

/// `round(num · 2^e / den)` for `den > 0`, if below 2³¹ in magnitude: `num` and `den` cut
/// to 57 bits first (a relative error below 2⁻⁵⁶; the divisor then takes 64-bit words).
#[inline]
fn quotient_pow2(num: i128, den: i128, e: i32) -> Option<i32> {
    if num == 0 {
        return Some(0);
    }
    let (i, j) = (
        bits(num.unsigned_abs()).saturating_sub(57),
        bits(den as u128).saturating_sub(57),
    );
    let (num, den, e) = (num >> i, den >> j, e + i as i32 - j as i32);
    let (size_num, size_den) = (bits(num.unsigned_abs()) as i32, bits(den as u128) as i32);
    let (num, den, e) = if e >= 0 {
        // A quotient of 2³² or more is out of range; below that the dividend's bits and `e`
        // stay within what `div_round_by` takes.
        if size_num + e > size_den + 32 {
            return None;
        }
        (num, den, e as u32)
    } else {
        // The divisor takes what it can of the negative power (up to 58 bits, for 64-bit
        // words), the dividend the rest, rounded.
        let j = (-e).min(58 - size_den);
        let r = -e - j;
        let num = if r == 0 {
            num
        } else if r >= 127 {
            0
        } else {
            (num + (1 << (r - 1))) >> r
        };
        (num, den << j, 0)
    };
    let t = div_round_by(num, den, e, Reciprocal::new(den as u128))?;
    (t != i32::MIN).then_some(t)
}

/// The ray against the ruling at `u` (in `[0, 1]`, [`ROOT`] fractional bits), as [the floats
/// do](super): `pa + v·pb = t·D` solved in the least-squares sense (`n = D × pb`,
/// `v = (n × pa)·D / |n|²`, `t = (n × pa)·pb / |n|²`), on `pa` and `pb` exact at that `u`
/// and cut to 61 bits together (which moves them by 2⁻³⁰ steps at most), and their cross
/// products cut to 62 bits. `v` in `[0, 1]` and `t` (the type's bits) in `[min, max]`, with
/// a nonzero normal.
#[inline(never)]
fn ruling(x: &Sides, d: Raw, u: i64, (min, max): (i32, i32), frac: u32) -> Option<Root> {
    let at = |base: Raw, slope: Raw| -> [i128; 3] {
        zip(base, slope, |b, s| {
            (i128::from(b) << ROOT) + mul_64_32(u, s)
        })
    };
    // Below 2³¹: the twist is a sum of four corners.
    let twist: Raw = zip(x.e11, x.e00, |a, b| a - b);
    // pa·2^60 below 2⁹¹, pb·2^60 below 3·2⁹⁰; both times 2^(60 − sab) after the cut.
    let (exact_a, exact_b) = (at(x.q00, x.e10), at(x.e00, twist));
    let mut largest = 0;
    for c in exact_a.iter().chain(&exact_b) {
        largest |= c.unsigned_abs();
    }
    let sab = bits(largest).saturating_sub(61);
    let narrow = |v: [i128; 3]| v.map(|c| (c >> sab) as i64);
    let (pa, pb) = (narrow(exact_a), narrow(exact_b));
    // n = D × pb, m = D × pa, both below 2⁹¹ and cut to 62 bits by s together.
    let ([n, m], s) = cut([cross_32_64(d, pb), cross_32_64(d, pa)]);
    let det = dot_62(n, n);
    // (n × pa)·D = n·(pa × D) = −n·m.
    let vn = -dot_62(n, m);
    if !(det > 0 && 0 <= vn && vn <= det) {
        return None;
    }
    let v = quotient_pow2(vn, det, FINE as i32)?.min(ONE);
    // (n × pa)·pb = n·(pa × pb): t = tn/det · 2^(sp − s)/2^(60 − sab), in steps 2^frac more.
    let ([p], sp) = cut([cross_64(pa, pb)]);
    let tn = dot_62(n, p);
    let e = sp as i32 - s as i32 - ROOT as i32 + sab as i32 + frac as i32;
    let t = quotient_pow2(tn, det, e)?;
    if !(min <= t && t <= max) {
        return None;
    }
    // ∂P/∂u = lerp(p10 − p00, p11 − p01, v) = e10·(1 − v) − w·v, ∂P/∂v = pb.
    let pu = zip(x.e10, x.w, |e, w| mul_32(e, ONE - v) - mul_32(w, v));
    let normal = cross_64(pu, pb);
    let u = ((u + (1 << (ROOT - FINE - 1))) >> (ROOT - FINE)) as i32;
    (normal != [0; 3]).then_some(Root {
        t,
        uv: [u, v],
        normal,
        exact_t: (tn, det, e),
    })
}

/// The roots of `f(u) = c u² + b u + a` in `[0, 1]` (exact coefficients), the nearer in the
/// interval first or, with `any`, the first found.
#[inline(never)]
fn roots(x: &Sides, d: Raw, interval: (i32, i32), any: bool, frac: u32) -> Option<Root> {
    let a = dot_64_32(cross_32(x.q00, d), x.e00);
    let c = dot_64_32(cross_32(x.e10, x.w), d);
    let b = dot_64_32(cross_32(x.q10, d), x.e11) - a - c;
    // Step 3: exactly as the floats, with the discriminant b² − 4ac = b² + (a − c)² − (a + c)²
    // a difference of squares (the cone's).
    let end = a + b + c;
    let same_sign = (a > 0 && end > 0) || (a < 0 && end < 0);
    let (bs, cs) = if a > 0 { (-b, c) } else { (b, -c) };
    let dips = cs > 0 && bs > 0 && bs < cs + cs;
    if !((!same_sign || dips) && squares_cover([b, a - c, 0], a + c)) {
        return None;
    }
    // Step 4: which roots lie in [0, 1], from the signs of g = sign(c)·f and g' at 0 and 1
    // (the smaller root r₁ ≥ 0 ⟺ g(0) ≥ 0 ∧ g'(0) ≤ 0, r₂ ≥ 0 ⟺ g(0) ≤ 0 ∨ g'(0) ≤ 0,
    // r₁ ≤ 1 ⟺ g(1) ≤ 0 ∨ g'(1) ≥ 0, r₂ ≤ 1 ⟺ g(1) ≥ 0 ∧ g'(1) ≥ 0), `(exit, in)` each: the
    // cone's root labels (the exit where f' = +√disc).
    let candidates = if c == 0 {
        // f = b u + a: the root −a/b (b = 0 leaves none, and no quotient).
        let sign = |v: i128| v.signum();
        let within = (a == 0 || sign(a) != sign(b)) && (end == 0 || sign(end) == sign(b));
        [(b > 0, within && b != 0), (false, false)]
    } else {
        let (g0, g1, s0, s1) = if c > 0 {
            (a, end, b, c + c + b)
        } else {
            (-a, -end, -b, -(c + c + b))
        };
        let first = g0 >= 0 && s0 <= 0 && (g1 <= 0 || s1 >= 0);
        let second = (g0 <= 0 || s0 <= 0) && g1 >= 0 && s1 >= 0;
        [(c < 0, first), (c > 0, second)]
    };
    let mut best: Option<Root> = None;
    for (exit, within) in candidates {
        if !within {
            continue;
        }
        // 2f = 2c u² + 2b u + 2a is the cone's A u² + 2B u + C with [A, B, C] = [2c, b, 2a],
        // whose quarter discriminant b² − 4ac is |x|² − z² for x = (b, a − c, 0), z = a + c.
        let quadratic = [c + c, b, a + a];
        let Some((num, den)) = cone_quotient([b, a - c, 0], a + c, 1, quadratic, exit, FINE) else {
            continue;
        };
        // u = num/den to 60 fractional bits (within two units of the last), both cut to 58
        // bits (a relative error below 2⁻⁵⁷) for 64-bit words.
        let s = bits(den as u128)
            .max(bits(num.unsigned_abs()))
            .saturating_sub(58);
        let (num, den) = (num >> s, den >> s);
        let Some(u) = div_round_fine_by(num, den, ROOT / 2, Reciprocal::new(den as u128)) else {
            continue;
        };
        let Some(root) = ruling(x, d, u.clamp(0, 1 << ROOT), interval, frac) else {
            continue;
        };
        if best.as_ref().is_none_or(|b| root.before(b)) {
            best = Some(root);
            if any {
                break;
            }
        }
    }
    best
}

/// The fixed-point kernels: `closest_hit_uv` and [`Shape`].
macro_rules! fixed_patch {
    ($($t:ident: $frac:expr),*) => {$(
        impl BilinearPatch<$t> {
            /// The nearest root in the interval (with `any`, the first found): its `(u, v)` in
            /// [`FINE`] units and its normal unnormalised.
            fn fixed_solve(&self, ray: &Ray<$t>, interval: Interval<$t>, any: bool) -> Option<Root> {
                let corners = [self.p00, self.p10, self.p01, self.p11];
                let outside = corners.iter().fold(ray.outside(interval), |m, c| m | c.outside_domain());
                let d = ray.direction;
                let raw = |v: Vec3<$t>| [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()];
                if !(outside == 0 && raw(d) != [0; 3]) {
                    return None;
                }
                let (d, range) = (raw(d), (interval.min.to_bits(), interval.max.to_bits()));
                let sides = |x: Differences<$t>| Sides {
                    q00: raw(x.q00),
                    q10: raw(x.q10),
                    e10: raw(x.e10),
                    e11: raw(x.e11),
                    e00: raw(x.e00),
                    w: raw(x.w),
                };
                let x = Differences::of(corners, ray.origin);
                // The family of rulings less parallel to the ray, as the floats choose it (on
                // the cross products cut to 30 bits: only a choice).
                let sum = |a: Vec3<$t>, b: Vec3<$t>| -> Raw {
                    let (a, b) = (raw(a), raw(b));
                    zip(a, b, |a, b| a + b)
                };
                let along_v = cross_32(d, sum(x.e00, x.e11));
                let along_u = cross_32(d, sum(x.e10, -x.w));
                let largest = along_v.iter().chain(&along_u).fold(0, |m, c| m | c.unsigned_abs());
                let s = bits(u128::from(largest)).saturating_sub(30);
                let length = |v: [i64; 3]| -> u64 {
                    v.iter().map(|&c| mul_32((c >> s) as i32, (c >> s) as i32) as u64).sum()
                };
                if !(length(along_u) > length(along_v)) {
                    return roots(&sides(x), d, range, any, $frac);
                }
                let root = roots(&sides(x.transposed()), d, range, any, $frac)?;
                let [u, v] = root.uv;
                Some(Root {
                    uv: [v, u],
                    normal: root.normal.map(|c| -c),
                    ..root
                })
            }

            /// The first hit in the interval with its `(u, v)`, rounded to the step.
            ///
            /// ```
            /// use isect::bilinear::BilinearPatch;
            #[doc = concat!("use isect::fixed_point::", stringify!($t), " as Q;")]
            /// use isect::{Interval, Ray, Vec3};
            ///
            /// let q = Q::from_int;
            /// let saddle = BilinearPatch::new(
            ///     Vec3::new(q(0), q(0), q(0)),
            ///     Vec3::new(q(1), q(0), q(1)),
            ///     Vec3::new(q(0), q(1), q(1)),
            ///     Vec3::new(q(1), q(1), q(0)),
            /// );
            /// // Down through the middle, where z = 1/2.
            /// let half = Q::from_f64(0.5).unwrap();
            /// let ray = Ray::new(Vec3::new(half, half, q(3)), Vec3::new(q(0), q(0), -q(1)));
            /// let (hit, uv) = saddle.closest_hit_uv(&ray, Interval::FORWARD).unwrap();
            /// assert_eq!((hit.t, uv), (Q::from_f64(2.5).unwrap(), [half, half]));
            /// ```
            #[must_use]
            pub fn closest_hit_uv(
                &self,
                ray: &Ray<$t>,
                interval: Interval<$t>,
            ) -> Option<(Hit<$t>, [$t; 2])> {
                let root = self.fixed_solve(ray, interval, false)?;
                let [x, y, z] = unit(root.normal, $frac)?;
                let normal = Vec3::new($t::from_bits(x), $t::from_bits(y), $t::from_bits(z));
                let t = $t::from_bits(root.t);
                // The sign of N·D from N cut to 62 bits (turned by less than 2⁻⁶⁰).
                let n = root.normal;
                let largest = n[0].unsigned_abs() | n[1].unsigned_abs() | n[2].unsigned_abs();
                let s = bits(largest).saturating_sub(62);
                let d = ray.direction;
                let facing = dot_64_32(n.map(|c| (c >> s) as i64), [d.x.to_bits(), d.y.to_bits(), d.z.to_bits()]);
                // From 30 fractional bits to the type's, to nearest.
                let step = |c: i32| $t::from_bits((c + (1 << (FINE - $frac - 1))) >> (FINE - $frac));
                let hit = Hit {
                    t,
                    point: ray.at_exact(t),
                    normal,
                    front_face: facing < 0,
                    barycentric: None,
                };
                Some((hit, root.uv.map(step)))
            }
        }

        patch_shape!($t, |patch, ray, interval| patch.fixed_solve(ray, interval, true).is_some());
    )*};
}

fixed_patch!(Q16: 16, Q24: 8);
