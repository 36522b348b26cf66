//! The integer arithmetic under the fixed-point kernels: widening products, a rounded
//! division and an integer square root, in the few instructions each target offers.
//!
//! # Method
//!
//! Products widen by at most one step of 32 bits at a time: `i32 × i32 → i64` is the one
//! multiplication a 32-bit core has (Cortex-M0: only `MULS`, 32 × 32 → 32, so the product is
//! built from four 16 × 16 partial products, as in Hacker's Delight, Warren, 2nd ed., §8-2),
//! and wider products are sums of such partial products, never a general 128 × 128-bit
//! multiplication. On 64-bit hosts the compiler's native products are used instead.
//!
//! Division is schoolbook long division, one quotient bit per step (Knuth, *TAOCP* vol. 2,
//! §4.3.1), on a 64-bit remainder: a Cortex-M0 has no divide instruction, and the callers
//! need only a 32-bit quotient. Dividends and divisors wider than that are first shifted
//! right together, which keeps the quotient's relative error below 2⁻⁶¹ (see
//! [`div_round`]). The square root is the bit-by-bit method of the same section's exercises
//! (also Warren §11-1), on the top 64 bits of its argument.

/// Whether this target lacks a 32 × 32 → 64-bit multiply (Thumb-1: Cortex-M0, M0+, M1).
macro_rules! thumb1 {
    ($($item:item)*) => {$(
        #[cfg(all(target_arch = "arm", not(target_feature = "thumb2")))]
        $item
    )*};
}

macro_rules! not_thumb1 {
    ($($item:item)*) => {$(
        #[cfg(not(all(target_arch = "arm", not(target_feature = "thumb2"))))]
        $item
    )*};
}

/// `a · b` from 16-bit halves, for a core whose only multiply is 32 × 32 → 32: signed high
/// halves and unsigned low halves, so each partial product fits 32 bits without correction.
#[inline]
#[cfg_attr(
    not(all(target_arch = "arm", not(target_feature = "thumb2"))),
    allow(dead_code)
)]
fn mul_32_by_halves(a: i32, b: i32) -> i64 {
    let (a1, a0) = (a >> 16, a & 0xffff);
    let (b1, b0) = (b >> 16, b & 0xffff);
    let low = i64::from((a0 as u32) * (b0 as u32));
    let middle = i64::from(a1 * b0) + i64::from(a0 * b1);
    let high = i64::from(a1 * b1);
    (high << 32) + (middle << 16) + low
}

/// `round(2¹⁵ / D)` for `D` at the middle of `[i/128, (i+1)/128)`, `i = 64..128`: the start of
/// [`Reciprocal`]'s iterations.
const RECIPROCALS: [u16; 64] = {
    let mut table = [0u16; 64];
    let mut i = 0;
    while i < 64 {
        // 2¹⁵ / ((64 + i + ½) / 128) = 2²³ / (129 + 2i), rounded.
        let d = 129 + 2 * i as u32;
        table[i] = (2 * (1 << 23) / d).div_ceil(2) as u16;
        i += 1;
    }
    table
};

/// `a · b` for unsigned `a` and `b`, from 16-bit halves like [`mul_32_by_halves`] (every
/// partial product unsigned, below 2³²: no sign correction).
#[inline]
#[cfg_attr(
    not(all(target_arch = "arm", not(target_feature = "thumb2"))),
    allow(dead_code)
)]
fn mul_u32_by_halves(a: u32, b: u32) -> u64 {
    let (a1, a0, b1, b0) = (a >> 16, a & 0xffff, b >> 16, b & 0xffff);
    let middle = u64::from(a1 * b0) + u64::from(a0 * b1);
    (u64::from(a1 * b1) << 32) + (middle << 16) + u64::from(a0 * b0)
}

/// `a · b` for an unsigned `a`, from 16-bit halves like [`mul_32_by_halves`].
#[inline]
#[cfg_attr(
    not(all(target_arch = "arm", not(target_feature = "thumb2"))),
    allow(dead_code)
)]
fn mul_u32_i32_by_halves(a: u32, b: i32) -> i64 {
    let (a1, a0) = ((a >> 16) as i32, (a & 0xffff) as i32);
    let (b1, b0) = (b >> 16, b & 0xffff);
    let low = i64::from((a0 as u32) * (b0 as u32));
    let middle = i64::from((a1 as u32) * (b0 as u32)) + i64::from(a0 * b1);
    let high = i64::from(a1 * b1);
    (high << 32) + (middle << 16) + low
}

thumb1! {
    /// `a · b`, exactly.
    #[inline]
    pub(crate) fn mul_32(a: i32, b: i32) -> i64 {
        mul_32_by_halves(a, b)
    }

    /// `a · b`, both unsigned, exactly ([`mul_u32_by_halves`]): the compiler turns the plain
    /// unsigned one into a call of its 64-bit multiplication (37 instructions instead of 14).
    #[inline]
    fn mul_u32(a: u32, b: u32) -> u64 {
        mul_u32_by_halves(a, b)
    }

    /// `a · b` for `a ≥ 0` below 2³², exactly.
    #[inline]
    fn mul_u32_i32(a: u32, b: i32) -> i64 {
        mul_u32_i32_by_halves(a, b)
    }

    /// [`mul_u32`] as the signed product of `a − 2³¹` and `b − 2³¹`, corrected: where only
    /// the low 64 bits are used, LLVM can recognise the unsigned halves as one 64-bit product
    /// and call its library multiplication (37 instructions) for it, but not these.
    #[inline]
    fn mul_u32_opaque(a: u32, b: u32) -> u64 {
        let signed = mul_32_by_halves((a ^ 0x8000_0000) as i32, (b ^ 0x8000_0000) as i32);
        (signed as u64)
            .wrapping_add((u64::from(a) + u64::from(b)) << 31)
            .wrapping_sub(1 << 62)
    }
}

not_thumb1! {
    /// `a · b`, exactly.
    #[inline]
    pub(crate) fn mul_32(a: i32, b: i32) -> i64 {
        i64::from(a) * i64::from(b)
    }

    /// `a · b`, both unsigned, exactly.
    #[inline]
    fn mul_u32(a: u32, b: u32) -> u64 {
        u64::from(a) * u64::from(b)
    }

    /// `a · b` for `a ≥ 0` below 2³², exactly.
    #[inline]
    #[cfg_attr(target_pointer_width = "64", allow(dead_code))] // tested on every target
    fn mul_u32_i32(a: u32, b: i32) -> i64 {
        i64::from(a) * i64::from(b)
    }

    /// [`mul_u32`].
    #[inline]
    fn mul_u32_opaque(a: u32, b: u32) -> u64 {
        mul_u32(a, b)
    }
}

/// `a · b`, exactly (|result| < 2⁹⁵).
#[inline]
pub(crate) fn mul_64_32(a: i64, b: i32) -> i128 {
    #[cfg(target_pointer_width = "64")]
    {
        i128::from(a) * i128::from(b)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        let high = mul_32((a >> 32) as i32, b);
        let low = mul_u32_i32(a as u32, b);
        (i128::from(high) << 32) + i128::from(low)
    }
}

/// `a · b`, exactly.
#[inline]
pub(crate) fn mul_64(a: i64, b: i64) -> i128 {
    #[cfg(target_pointer_width = "64")]
    {
        i128::from(a) * i128::from(b)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        // b = high·2³² + low with the low word unsigned: a·low = a·(low − 2³¹) + a·2³¹.
        let high = mul_64_32(a, (b >> 32) as i32);
        let low = mul_64_32(a, ((b as u32) ^ 0x8000_0000) as i32) + (i128::from(a) << 31);
        (high << 32) + low
    }
}

/// `a₀b₀ + a₁b₁ + a₂b₂`, exactly, for `|aᵢ| ≤ 2⁶²` and `|bᵢ| ≤ 2³⁰`: each `aᵢ` split at bit
/// 31, the three high and the three low partial products summed in 64 bits, then combined
/// once (one 128-bit addition instead of five).
#[inline]
pub(crate) fn dot_64_32(a: [i64; 3], b: [i32; 3]) -> i128 {
    #[cfg(target_pointer_width = "64")]
    {
        i128::from(a[0]) * i128::from(b[0])
            + i128::from(a[1]) * i128::from(b[1])
            + i128::from(a[2]) * i128::from(b[2])
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        // |aᵢ >> 31| ≤ 2³¹ and |bᵢ| ≤ 2³⁰: each high product ≤ 2⁶¹, their sum < 2⁶³; each
        // low part is below 2³¹, its product below 2⁶¹.
        let high = |k: usize| mul_32((a[k] >> 31) as i32, b[k]);
        let low = |k: usize| mul_32((a[k] & 0x7fff_ffff) as i32, b[k]);
        let h = high(0) + high(1) + high(2);
        let l = low(0) + low(1) + low(2);
        (i128::from(h) << 31) + i128::from(l)
    }
}

/// `a · b` for `|a| < 2⁹⁵`, exactly (the caller keeps `|a · b| < 2¹²⁷`).
#[inline]
pub(crate) fn mul_128_32(a: i128, b: i32) -> i128 {
    #[cfg(target_pointer_width = "64")]
    {
        a * i128::from(b)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        let high = mul_64_32((a >> 64) as i64, b);
        let middle = mul_u32_i32((a >> 32) as u32, b);
        let low = mul_u32_i32(a as u32, b);
        (high << 64) + (i128::from(middle) << 32) + i128::from(low)
    }
}

/// Whether `num / den`, rounded to the nearest step as [`div_round_by`] reports it (ties away
/// from zero), lies in `[min, max]`, for `den > 0`, with `num` and `den` of one degree and the
/// ends `min`, `max` with `frac` fractional bits: exact, so that a hit at `T` is a hit on
/// every interval containing `T`. In steps, with `x = num·2^frac / den`: `T ≥ min` is
/// `2x ≥ 2·min − 1` for `x ≥ 0` (`>` for `x < 0`, whose ties round down), `T ≤ max` is
/// `2x < 2·max + 1` for `x ≥ 0` (`≤` for `x < 0`). An end of zero, or one on the other side of
/// zero than `num`, needs no product; `max = i32::MAX` (the fixed-point infinity) only shifts.
#[inline]
pub(crate) fn ratio_within(num: i128, den: i128, min: i32, max: i32, frac: u32) -> bool {
    ratio_within_by(num, min, max, frac, |end| mul_128_32(den, end), den)
}

/// [`ratio_within`] for a 64-bit numerator and divisor (one product narrower).
#[inline]
pub(crate) fn ratio_within_64(num: i64, den: i64, min: i32, max: i32, frac: u32) -> bool {
    ratio_within_by(
        i128::from(num),
        min,
        max,
        frac,
        |end| mul_64_32(den, end),
        i128::from(den),
    )
}

/// The shared body: `times(end)` is `den·end`; products and shifts only where a sign does
/// not decide, and one product site per end (each is a few hundred bytes inline).
#[inline]
fn ratio_within_by(
    num: i128,
    min: i32,
    max: i32,
    frac: u32,
    times: impl Fn(i32) -> i128,
    den: i128,
) -> bool {
    let negative = num < 0;
    // 2x·den, and 2·den·end for an end that is not zero.
    let twice = || num << (frac + 1);
    let twice_times = |end: i32| if end == 0 { 0 } else { times(end) << 1 };
    // T ≥ min: impossible when T ≤ 0 < min, or T < 0 ≤ min, sure from `num ≤ −den`
    // (a quotient of −1 or less); sure when T ≥ 0 ≥ min.
    if negative && min >= 0 && (min > 0 || num <= -den) {
        return false;
    }
    if negative || min > 0 {
        let (twice, low) = (twice(), twice_times(min) - den);
        if twice < low || (negative && twice == low) {
            return false;
        }
    }
    // T ≤ max: sure when T ≤ 0 ≤ max, impossible when T ≥ 0 > max.
    if negative {
        if max >= 0 {
            return true;
        }
    } else if max == i32::MAX {
        // A quotient below 2^(30 − frac), half the range, is sure from one shift; otherwise
        // 2·den·(2³¹ − 1) + den, written without the product, which the compiler would form
        // again (below 2¹²⁷ for den < 2⁹⁵).
        return (num >> (30 - frac)) < den || twice() + den < den << 32;
    } else if max < 0 {
        return false;
    }
    let (twice, high) = (twice(), twice_times(max) + den);
    twice < high || (negative && twice == high)
}

/// `a·m + b` with `3·frac` fractional bits, exactly: the slope (halved) of
/// `g(t) = a t² + 2b t + c` at `m`, for `a`, `b` of degree two (`2·frac` fractional bits) and
/// `m` with `frac`; below 2⁹¹ for `|a|, |b| < 2⁶⁰`.
#[inline]
pub(crate) fn slope_at(a: i64, b: i64, m: i32, frac: u32) -> i128 {
    mul_64_32(a, m) + (i128::from(b) << frac)
}

/// `g(m)` with `4·frac` fractional bits from the [`slope_at`] `m`, exactly, by Horner's rule:
/// `(a·m + 2b)·m + c`, below 2¹²³. Out of line: the sphere forms it at up to four points,
/// and one copy of the 128-bit product serves them all.
#[inline(never)]
pub(crate) fn quadratic_at(slope: i128, b: i64, c: i64, m: i32, frac: u32) -> i128 {
    mul_128_32(slope + (i128::from(b) << frac), m) + (i128::from(c) << (2 * frac))
}

/// Whether a root of `g(t) = a t² + 2b t + c` (`a > 0`, real roots `t₁ ≤ t₂`; the exit `t₂`
/// if `exit`) lies at or after a point `p`, from `2s(p)` and `4g(p)` ([`half_step`]; `g`
/// formed only if the slope leaves it open; at `−½` step, [`signs_below_zero`] reads the same
/// signs without products): `t₁ ≥ p ⟺ g(p) ≥ 0 ∧
/// s(p) ≤ 0`, `t₂ ≥ p ⟺ g(p) ≤ 0 ∨ s(p) ≤ 0`, for the halved slope `s(t) = a t + b`.
#[inline]
pub(crate) fn root_after(slope: i128, value: impl FnOnce() -> i128, exit: bool) -> bool {
    if exit {
        slope <= 0 || value() <= 0
    } else {
        slope <= 0 && value() >= 0
    }
}

/// `2s(p)` and `4g(p)` (lazily) at `p = m + half/2` steps, `half` being `−1` or `1`, from the
/// [`slope_at`] `m` and the [`quadratic_at`] `m`, exactly (Taylor's formula ends at the
/// square): `2s(m ± ½) = 2s(m) ± a` and `4g(m ± ½) = 4g(m) ± 4s(m) + a`, in the units of
/// `s(m)` and `g(m)` (below 2¹²⁵).
#[inline]
pub(crate) fn half_step(
    a: i64,
    slope: i128,
    value: impl Fn() -> i128 + Copy,
    half: i32,
) -> (i128, impl Fn() -> i128 + Copy) {
    let a = i128::from(a);
    // ±s(m) and ±a for the side of m.
    let (step, turn) = if half < 0 { (-slope, -a) } else { (slope, a) };
    ((slope << 1) + turn, move || {
        (value() << 2) + (step << 2) + a
    })
}

/// [`root_after`] at `m + half/2` steps (`half` being `−1` or `1`), from `a`, `b`, `c` with
/// `2·frac` fractional bits: [`slope_at`], [`quadratic_at`] and [`half_step`]. Out of line: the
/// sphere asks it only where the tests at whole steps leave a root within a step of an
/// interval end or of a tie, and one copy of its products serves every such place.
#[inline(never)]
pub(crate) fn root_after_half(
    a: i64,
    b: i64,
    c: i64,
    m: i32,
    half: i32,
    exit: bool,
    frac: u32,
) -> bool {
    let s = slope_at(a, b, m, frac);
    let (s, g) = half_step(a, s, || quadratic_at(s, b, c, m, frac), half);
    root_after(s, g, exit)
}

/// The signs at `p = −½` step that [`root_after`] reads, in 64 bits and without products:
/// `(s ≤ 0, g ≥ 0, g ≤ 0)` from `2s(−½) = 2b·2^frac − a` and `4g(−½) = X·2^(frac+2) + a`,
/// `X = c·2^frac − b`, for `a > 0`, `b`, `c` with `2·frac` fractional bits (`|a|, |b| < 2⁶⁰`):
/// for integers `n` and `k`, `n·2^k ≤ m ⟺ n ≤ ⌊m/2^k⌋`, so each sign is one comparison of a
/// shifted operand.
#[inline]
pub(crate) fn signs_below_zero(a: i64, b: i64, c: i64, frac: u32) -> (bool, bool, bool) {
    let k = frac + 2;
    // X·2^k + a ≥ 0 ⟺ X ≥ −⌊a/2^k⌋ ⟺ c·2^frac ≥ b − ⌊a/2^k⌋ = y ⟺ c ≥ ⌈y/2^frac⌉.
    let y = b - (a >> k);
    // X·2^k + a ≤ 0 ⟺ X ≤ ⌊−a/2^k⌋ ⟺ c·2^frac ≤ b + ⌊−a/2^k⌋ = z ⟺ c ≤ ⌊z/2^frac⌋.
    let z = b + ((-a) >> k);
    (b <= a >> (frac + 1), c >= -((-y) >> frac), c <= z >> frac)
}

/// Whether `|num / den · d| < 2^bound` (in units of `d`'s last place) is sure from the bit
/// lengths alone, for `den > 0`: `|num| < 2^bn` and `den ≥ 2^(bd − 1)` give
/// `|num / den| < 2^(bn − bd + 1)`. `false` when unsure.
#[inline]
pub(crate) fn ratio_times_below(num: i64, den: i64, d: [i32; 3], bound: u32) -> bool {
    let largest = d[0].unsigned_abs() | d[1].unsigned_abs() | d[2].unsigned_abs();
    let bn = bits(u128::from(num.unsigned_abs()));
    let bd = bits(u128::from(den.unsigned_abs()));
    bn + 1 + bits_32(largest) <= bound + bd
}

/// `|v| ≤ r` for `r ≥ 0`: the squares of all four shifted to 62 bits (by the same amount,
/// rounding down), in 128 bits; the shift's truncation moves each by at most one unit of
/// 2⁻⁶¹ of the largest.
#[inline]
pub(crate) fn within(v: [i128; 3], r: i128) -> bool {
    let largest =
        v[0].unsigned_abs() | v[1].unsigned_abs() | v[2].unsigned_abs() | r.unsigned_abs();
    let shift = bits(largest).saturating_sub(62);
    // Each below 2^62 in magnitude after the shift: their squares sum below 2^126.
    let [x, y, z, r] = [v[0], v[1], v[2], r].map(|x| (x >> shift) as i64);
    mul_64(x, x) + mul_64(y, y) + mul_64(z, z) <= mul_64(r, r)
}

/// Number of significant bits of `x` (0 for 0), by halving: a Cortex-M0 has no count of
/// leading zeros, and the library's is a call per 32-bit word.
pub(crate) fn bits(x: u128) -> u32 {
    let (word, base) = if x >> 64 != 0 {
        ((x >> 64) as u64, 64)
    } else {
        (x as u64, 0)
    };
    if word >> 32 != 0 {
        base + 32 + bits_32((word >> 32) as u32)
    } else {
        base + bits_32(word as u32)
    }
}

/// [`bits`] of a 32-bit word, by halving, spelled out (a loop stays a loop at `opt-level = "s"`).
#[inline]
fn bits_32(mut w: u32) -> u32 {
    if w == 0 {
        return 0;
    }
    let mut n = 1;
    if w >> 16 != 0 {
        w >>= 16;
        n += 16;
    }
    if w >> 8 != 0 {
        w >>= 8;
        n += 8;
    }
    if w >> 4 != 0 {
        w >>= 4;
        n += 4;
    }
    if w >> 2 != 0 {
        w >>= 2;
        n += 2;
    }
    if w >> 1 != 0 {
        n += 1;
    }
    n
}

/// The reciprocal of a positive fixed-point divisor ([`Scalar::Inverse`](crate::Scalar::Inverse)
/// of [`Q16`](super::Q16) and [`Q24`](super::Q24)), for quotients by multiplication: `x ≈ 2⁶²/top`,
/// `top` the 32 leading bits of the divisor and `k` its bit count. Quotients by it are
/// corrected by their exact remainder, so they are correctly rounded.
///
/// ```
/// use isect::fixed_point::{Cubic, Q16};
/// use isect::Scalar;
///
/// let det = Cubic::<16>::from_bits(3 << 48); // 3
/// let inverse = Q16::inverse3(det);
/// let t = Q16::ratio3_by(Cubic::from_bits(1 << 48), det, inverse);
/// assert_eq!(t, Q16::from_bits(21845)); // 1/3, rounded
/// ```
///
/// `x` comes from Newton–Raphson iterations on `1/D`, `D = top/2³² ∈ [½, 1)` (Ercegovac and
/// Lang, *Digital Arithmetic*, 2004, §7.2), started from a 64-entry table of `1/D` at the
/// middle of each 1/128-wide step (relative error below 2⁻⁷); each iteration, two 32-bit
/// products, squares the error, so two leave it at the products' own rounding: 4.47·10⁻⁹ at
/// worst over 10⁶ divisors (`reciprocal_error_is_below_its_bound`).
#[derive(Clone, Copy, Debug)]
pub struct Reciprocal {
    x: u32,
    k: u32,
}

impl Reciprocal {
    #[inline]
    pub(crate) fn new(d: u128) -> Self {
        let k = bits(d).max(1);
        if d >> 64 == 0 {
            return Self::new_64(d as u64);
        }
        let top = (d >> (k - 32)) as u32;
        Self {
            x: Self::of_top(top),
            k,
        }
    }

    /// The reciprocal of a positive `d < 2⁶⁴`, without 128-bit arithmetic.
    #[inline]
    pub(crate) fn new_64(d: u64) -> Self {
        let k = bits(u128::from(d)).max(1);
        // The 32 leading bits, by 32-bit shifts (a 64-bit one is a library call on the M0).
        let (high, low) = ((d >> 32) as u32, d as u32);
        let top = match k {
            33..=63 => (high << (64 - k)) | (low >> (k - 32)),
            64 => high,
            _ => low << (32 - k),
        };
        Self {
            x: Self::of_top(top),
            k,
        }
    }

    /// `≈ 2⁶²/top` for `top ∈ [2³¹, 2³²)`.
    #[inline]
    fn of_top(top: u32) -> u32 {
        // top ∈ [2³¹, 2³²): its bits 25..31 are 64 + the index, so the mask is the index (and
        // proves it in bounds: no panic path).
        let mut x = u32::from(RECIPROCALS[(top >> 25) as usize & 63]) << 15;
        for _ in 0..2 {
            // e = 2⁶² − top·x, small; x += x·e/2⁶².
            let e = (1u64 << 62).wrapping_sub(mul_u32_opaque(top, x)) as i64;
            let step = mul_32(x.min(i32::MAX as u32) as i32, (e >> 31) as i32) >> 31;
            x = (i64::from(x) + step) as u32;
        }
        x
    }

    /// An estimate of `floor(n / d)` for `n < d · 2³⁴`, within `3 + 4.5·10⁻⁹·floor(n / d)` of it.
    #[inline]
    fn estimate(self, n: u128) -> u64 {
        // n / d ≈ (n >> (k − 1)) · x / 2³¹, with n >> (k − 1) below 2³⁵.
        let high = (n >> (self.k - 1)) as u64;
        // In 64-bit words: the top word of `high` is below 2³, its product below 2³⁵.
        let top = mul_u32((high >> 32) as u32, self.x);
        (mul_u32(high as u32, self.x) >> 31) + (top << 1)
    }
}

/// `(floor(n / d), n mod d)` if the quotient is below 2³², with `d`'s reciprocal given: an
/// estimate by multiplication, then corrected by the exact remainder. `0 < d < 2⁹⁵`.
#[inline]
fn floor_div(n: u128, d: u128, inverse: Reciprocal) -> Option<(u32, u128)> {
    if n >> 32 >= d {
        return None;
    }
    let q = inverse.estimate(n).min(u64::from(u32::MAX)) as u32;
    let rem = n as i128 - mul_128_u32(d as i128, q);
    Some(corrected(q, rem, d as i128))
}

/// [`floor_div`] for `0 < d < 2⁵⁸`: the remainder, within `±32·d` of zero, in 64-bit words
/// (`n − q·d` modulo 2⁶⁴, exact since it is that small), and corrected in them.
#[inline]
fn floor_div_64(n: u128, d: u64, inverse: Reciprocal) -> Option<(u32, u128)> {
    if n >> 32 >= u128::from(d) {
        return None;
    }
    let q = inverse.estimate(n).min(u64::from(u32::MAX)) as u32;
    let product = mul_u32(d as u32, q).wrapping_add(mul_u32((d >> 32) as u32, q) << 32);
    let (q, rem) = corrected_64(q, (n as u64).wrapping_sub(product) as i64, d as i64);
    Some((q, u128::from(rem)))
}

/// `(q + k, rem − k·d)` for the `k` that brings the remainder `rem` of an estimate `q` into
/// `[0, d)`. [`Reciprocal::estimate`] is within `3 + 4.5·10⁻⁹·q` of the quotient, so below
/// 2³² within ±23: a shift of 32 for a negative remainder, then five binary steps of 16 down
/// to 1, cover errors from −32 to +31. Steps rather than a loop: the compiler turns a
/// subtracting loop into a division, which it expands into a library-calling routine on
/// 32-bit targets. One body for 128-bit remainders and for 64-bit ones (`d < 2⁵⁸`).
macro_rules! corrected {
    ($name:ident, $int:ty, $uint:ty) => {
        #[inline]
        fn $name(q: u32, rem: $int, d: $int) -> (u32, $uint) {
            // Most estimates are exact or one off.
            if rem >= 0 {
                if rem < d {
                    return (q, rem as $uint);
                }
                if rem < d << 1 {
                    return (q.wrapping_add(1), (rem - d) as $uint);
                }
            } else if rem >= -d {
                return (q.wrapping_sub(1), (rem + d) as $uint);
            }
            let (mut q, mut rem) = (q, rem);
            if rem < 0 {
                q = q.wrapping_sub(32);
                rem += d << 5;
            }
            // Spelled out: an array of steps stays a loop through the stack at `opt-level = "s"`.
            if rem >= d << 4 {
                q = q.wrapping_add(16);
                rem -= d << 4;
            }
            if rem >= d << 3 {
                q = q.wrapping_add(8);
                rem -= d << 3;
            }
            if rem >= d << 2 {
                q = q.wrapping_add(4);
                rem -= d << 2;
            }
            if rem >= d << 1 {
                q = q.wrapping_add(2);
                rem -= d << 1;
            }
            if rem >= d {
                q = q.wrapping_add(1);
                rem -= d;
            }
            (q, rem as $uint)
        }
    };
}

corrected!(corrected, i128, u128);
corrected!(corrected_64, i64, u64);

/// `a · b` for `|a| < 2⁹⁵` and an unsigned `b`, exactly (within `i128`).
#[inline]
fn mul_128_u32(a: i128, b: u32) -> i128 {
    mul_128_32(a, (b ^ 0x8000_0000) as i32) + (a << 31)
}

/// `round(num · 2^shift / den)` like [`div_round`], with the divisor's reciprocal given, and
/// exact: `0 < den < 2⁹⁵`, `|num| · 2^(shift+2) < 2¹²⁷`.
#[inline]
pub(crate) fn div_round_by(num: i128, den: i128, shift: u32, inverse: Reciprocal) -> Option<i32> {
    if den <= 0 {
        return None;
    }
    let d = den as u128;
    // round(n/d) = floor((2n + d) / 2d) = floor(floor((2n + d)/d) / 2).
    let n2 = (num.unsigned_abs() << (shift + 1)) + d;
    let (q, _) = if d >> 58 == 0 {
        floor_div_64(n2, d as u64, inverse)?
    } else {
        floor_div(n2, d, inverse)?
    };
    let q = (q >> 1) as i32;
    Some(if num < 0 { -q } else { q })
}

/// `num · 2^(2·shift) / den`, a quotient of up to `31 + shift` bits, within two units of its
/// last place: its high part exactly by [`floor_div`], its low part estimated from the
/// remainder (it only refines below the reported step). `0 < den < 2⁹⁵`.
#[inline]
pub(crate) fn div_round_fine_by(
    num: i128,
    den: i128,
    shift: u32,
    inverse: Reciprocal,
) -> Option<i64> {
    if den <= 0 {
        return None;
    }
    let d = den as u128;
    let n = num.unsigned_abs() << shift;
    let (high, rem) = if d >> 58 == 0 {
        floor_div_64(n, d as u64, inverse)?
    } else {
        floor_div(n, d, inverse)?
    };
    if high >> 31 != 0 {
        return None;
    }
    // rem < d, so its share of one high unit is at most 2^shift.
    let low = ratio_by(rem as i128, shift, inverse);
    let q = (i64::from(high) << shift) + i64::from(low);
    Some(if num < 0 { -q } else { q })
}

/// `round(num · 2^shift / den)` for `0 ≤ num ≤ den`, from `den`'s reciprocal alone: the
/// dividend keeps 32 bits more than [`Reciprocal::estimate`]'s, so the result is within
/// `0.5 + 4.5·10⁻⁹·2^shift` of the quotient (correctly rounded unless the quotient is that
/// close to a tie): a barycentric weight, with no correction step.
#[inline]
pub(crate) fn ratio_by(num: i128, shift: u32, inverse: Reciprocal) -> i32 {
    // num·2^shift / d ≈ (num·2^shift / 2^(k−32)) · x / 2⁶², the shifted dividend (one shift)
    // below 2^(shift + 32) as num ≤ d < 2^k.
    let (num, k) = (num.max(0) as u128, inverse.k);
    let top = if k >= 32 + shift {
        num >> (k - 32 - shift)
    } else {
        num << (32 + shift - k)
    } as u64;
    // (top·x) / 2⁶² in 64-bit words; the low word's low half only refines below 2⁻³⁰.
    let high = mul_u32((top >> 32) as u32, inverse.x);
    let low = mul_u32(top as u32, inverse.x);
    let sum = high + (low >> 32);
    ((sum + (1 << 29)) >> 30).min(1 << shift) as i32
}

/// `2³⁰ / √L` for `L = l / 2⁶²` and `l ∈ [2⁶⁰, 2⁶²)`: Newton–Raphson iterations
/// `y ← y·(3 − L·y²)/2` for `1/√L` (multiplications only; Ercegovac and Lang, §7.3) from a
/// 48-entry table (relative error below 2⁻⁶; each iteration takes `ε` to about `1.5ε²`).
/// `ITERATIONS = 3` reaches the 32-bit products' own rounding (within `2⁻²⁹`), for the
/// integer square root; 2 leave a relative error below `2⁻²²`, for unit vectors.
#[inline]
fn inverse_sqrt_62<const ITERATIONS: usize>(l: u64) -> u32 {
    // l ∈ [2⁶⁰, 2⁶²): bits 56..61 are the index (16..64); masked, it is provably in bounds.
    let mut y = u32::from(INVERSE_SQRTS[(l >> 56) as usize & 63]) << 15;
    let half = (l >> 31) as u32;
    for _ in 0..ITERATIONS {
        // L·y²·2⁶⁰ ≈ 2⁶⁰; y ← y·(3·2⁶⁰ − L·y²·2⁶⁰)/2⁶¹.
        let y2 = (mul_u32(y, y) >> 31) as u32;
        let e = (3u64 << 60).saturating_sub(mul_u32(half, y2));
        y = (mul_u32(y, (e >> 30) as u32) >> 31).min(u64::from(u32::MAX)) as u32;
    }
    y
}

/// `round(2¹⁵ / √L)` for `L` at the middle of `[i/64, (i+1)/64)`, `i = 16..64`: the start of
/// [`inverse_sqrt_62`]'s iterations (entries below 16 are never read; they repeat entry 16).
const INVERSE_SQRTS: [u16; 64] = {
    let mut table = [0u16; 64];
    let mut i = 0;
    while i < 64 {
        // 2¹⁵ / √((i + ½)/64) = √(2³⁷ / (2i + 1)).
        let j = if i < 16 { 16 } else { i as u64 };
        table[i] = const_isqrt((1u64 << 37) / (2 * j + 1) + 1) as u16;
        i += 1;
    }
    table
};

/// `floor(√x)` at compile time, for the table.
const fn const_isqrt(x: u64) -> u64 {
    let mut r = 0u64;
    let mut bit = 1u64 << 31;
    while bit > 0 {
        if (r + bit) * (r + bit) <= x {
            r += bit;
        }
        bit >>= 1;
    }
    r
}

/// `floor(√x)`: an estimate `l·(1/√l)` from [`inverse_sqrt_62`] on `x` shifted by an even
/// amount into `[2⁶⁰, 2⁶²)`, corrected by its exact square.
#[inline]
pub(crate) fn isqrt_64(x: u64) -> u32 {
    if x == 0 {
        return 0;
    }
    // x·4^k ∈ [2⁶⁰, 2⁶²), k ≤ 30, or x/4 for the top two bits (the correction restores the
    // bit this loses).
    let size = bits(u128::from(x));
    let (l, up, down) = if size > 62 {
        (x >> 2, 1, 0)
    } else {
        let k = (62 - size) / 2;
        (x << (2 * k), 0, k)
    };
    // √l = l·y/2⁶¹ with y = inverse_sqrt_62(l); then √x = √l·2^up / 2^down.
    let root = ((mul_u32((l >> 31) as u32, inverse_sqrt_62::<3>(l)) >> 30) << up) >> down;
    let mut r = root.min(u64::from(u32::MAX)) as u32;
    while r > 0 && mul_u32(r, r) > x {
        r -= 1;
    }
    while r < u32::MAX && mul_u32(r + 1, r + 1) <= x {
        r += 1;
    }
    r
}

/// `(q·2^k, k)` for `q = −(b + sign(b)·√disc)` (the sign of `b = 0` taken as positive) and a
/// small `0 ≤ disc < 2⁶⁰`: the root of `disc·4^k ∈ [2⁶⁰, 2⁶²)` keeps 31 bits where `√disc`
/// itself would keep few.
#[inline]
pub(crate) fn scaled_root(b: i64, disc: i128) -> (i128, u32) {
    let disc = disc.max(0) as u64;
    let k = if disc == 0 {
        0
    } else {
        (62 - bits(u128::from(disc))) / 2
    };
    let root = i128::from(isqrt_64(disc << (2 * k)));
    let b = i128::from(b) << k;
    (if b >= 0 { -(b + root) } else { root - b }, k)
}

/// `x₀² + x₁² + x₂² ≥ z²`, exactly, for `|xᵢ|, |z| < 2⁹⁶` (a cone's discriminant, of degree
/// six, is `|x|² − z²`): first on the values cut to 62 bits, which decides unless the cut
/// squares' bounds overlap, then in 256 bits (pairs of `u128`), on that path only.
#[inline]
pub(crate) fn squares_cover(x: [i128; 3], z: i128) -> bool {
    let largest =
        x[0].unsigned_abs() | x[1].unsigned_abs() | x[2].unsigned_abs() | z.unsigned_abs();
    let s = bits(largest).saturating_sub(62);
    let cut = |v: i128| (v.unsigned_abs() >> s) as i64;
    let square = |v: i64| mul_64(v, v);
    let (below, z_cut) = (x.map(cut), cut(z));
    let low = square(below[0]) + square(below[1]) + square(below[2]);
    if s == 0 {
        return low >= square(z_cut);
    }
    // The values lie in [cut, cut + 1)·2^s.
    let high = square(below[0] + 1) + square(below[1] + 1) + square(below[2] + 1);
    if low >= square(z_cut + 1) {
        return true;
    }
    if high <= square(z_cut) {
        return false;
    }
    squares_excess(x, z).is_some()
}

/// `v²` as `(high, low)` 128-bit words, for `v < 2⁹⁶`.
#[inline]
fn square_wide(v: u128) -> (u128, u128) {
    let (high, low) = ((v >> 64) as u64, v as u64);
    let low2 = u128::from(low) * u128::from(low);
    // Below 2⁹⁷.
    let cross = (u128::from(high) * u128::from(low)) << 1;
    let (sum, carry) = low2.overflowing_add(cross << 64);
    (
        u128::from(high) * u128::from(high) + (cross >> 64) + u128::from(carry),
        sum,
    )
}

/// `|x|² − z²` in 256 bits, `(high, low)`, or `None` where it is negative, for
/// `|xᵢ|, |z| < 2⁹⁶`.
#[inline(never)]
fn squares_excess(x: [i128; 3], z: i128) -> Option<(u128, u128)> {
    let [a, b, c] = x.map(|v| square_wide(v.unsigned_abs()));
    let (low, carry_ab) = a.1.overflowing_add(b.1);
    let (low, carry_c) = low.overflowing_add(c.1);
    let high = a.0 + b.0 + c.0 + u128::from(carry_ab) + u128::from(carry_c);
    let z2 = square_wide(z.unsigned_abs());
    if (high, low) < z2 {
        return None;
    }
    let (low, borrow) = low.overflowing_sub(z2.1);
    Some((high - z2.0 - u128::from(borrow), low))
}

/// `√x` for a 256-bit `x = (high, low)` below 2¹⁹²: `(r, k)` with `r·2^k` within
/// `2⁻⁶¹·√x` of it, `r < 2⁶³` (`(0, 0)` for zero). `x` shifted by an even amount `−2k`
/// into `[2¹²⁴, 2¹²⁶)`, its root to 31 bits ([`isqrt_128`]) and one Newton–Raphson step,
/// which squares its relative error.
#[inline]
fn sqrt_wide((high, low): (u128, u128)) -> (u64, i32) {
    let size = if high != 0 {
        128 + bits(high)
    } else {
        bits(low)
    };
    if size == 0 {
        return (0, 0);
    }
    let (top, k) = if size > 126 {
        let k = (size - 126).div_ceil(2);
        let s = 2 * k;
        let top = if s < 128 {
            (low >> s) | (high << (128 - s))
        } else {
            high >> (s - 128)
        };
        (top, k as i32)
    } else {
        let j = (126 - size) / 2;
        (low << (2 * j), -(j as i32))
    };
    let (r, j) = isqrt_128(top);
    // (r0 + top/r0)/2 from r0 = r·2^j within 2⁻³⁰ of √top: within 2⁻⁶¹ (and below 2⁶³). As
    // r0 ≤ √top, it is r0 + ⌊e/(2r0)⌋ with e = top − r0² ≥ 0 exactly, a quotient below
    // 2³² + 2: by a reciprocal (the library's 128-bit division is a long routine on a 32-bit
    // core), in two parts where it is 2³² or more.
    let r0 = u128::from(r) << j;
    let e = top - (u128::from(mul_u32(r, r)) << (2 * j));
    let (twice, inverse) = (r0 << 1, Reciprocal::new(r0 << 1));
    let step = match floor_div(e, twice, inverse) {
        Some((c, _)) => u128::from(c),
        None => {
            let rest = floor_div(e - (twice << 32), twice, inverse).map_or(0, |(c, _)| c);
            (1 << 32) + u128::from(rest)
        }
    };
    ((r0 + step).min(u128::from(u64::MAX >> 1)) as u64, k)
}

/// A root of a cone's quadratic `a t² + 2b t + c` with `frac` fractional bits, rounded to the
/// nearest step: the entry (where `a t + b = −√disc`) or with `exit` the exit (`+√disc`),
/// `disc = b² − ac = height²·(|x|² − z²)` (zero where that is negative). `|x|² − z²` is formed
/// exactly in 256 bits and its root within `2⁻⁶¹` of itself ([`sqrt_wide`]); the root is
/// `q/a` or `c/q`, `q = −(b + sign(b)·√disc)`, whichever does not cancel, divided on the
/// divisor's 93 leading bits: within `0.5 + 2⁻³¹` steps of the exact root, reported with that
/// quotient `(num, den)`, `den > 0`, for the hit's normal ([`cone_normal`]). `None` where it
/// is not below 2³¹ steps. `|xᵢ|, |z| < 2⁹⁶`, `0 ≤ height < 2³¹`, `|a|, |b|, |c| < 2¹²³` and
/// `height·√(|x|² − z²) < 2¹²³`.
#[inline(never)]
pub(crate) fn cone_root(
    x: [i128; 3],
    z: i128,
    height: i32,
    quadratic: [i128; 3],
    exit: bool,
    frac: u32,
) -> Option<(i32, i128, i128)> {
    let (num, den) = cone_quotient(x, z, height, quadratic, exit, frac)?;
    let t = div_round_by(num, den, frac, Reciprocal::new(den as u128))?;
    Some((t, num, den))
}

/// [`cone_root`]'s quotient `(num, den)` before it is divided: `den > 0`, cut so that the
/// divisor is below 2⁹⁴ and the dividend below 2^(124 − frac) (`(0, 1)` for the double root
/// at zero).
#[inline(never)]
pub(crate) fn cone_quotient(
    x: [i128; 3],
    z: i128,
    height: i32,
    [a, b, c]: [i128; 3],
    exit: bool,
    frac: u32,
) -> Option<(i128, i128)> {
    let (root, k) = sqrt_wide(squares_excess(x, z).unwrap_or((0, 0)));
    // `height·root·2^k` is `√disc` in the coefficients' units. All four are scaled by one
    // power of two to 122 bits, so that a small root keeps its fraction: the quotients
    // `q/a` and `c/q` do not change.
    let root = mul_64(i64::from(height), root as i64);
    let largest = a.unsigned_abs() | b.unsigned_abs() | c.unsigned_abs();
    let size = (bits(largest) as i32).max(bits(root as u128) as i32 + k);
    let extra = (122 - size).max(0);
    let root = match k + extra {
        s if s >= 0 => root << s,
        s => root >> (-s).min(127),
    };
    let (a, b, c) = (a << extra, b << extra, c << extra);
    let q = if b >= 0 { -(b + root) } else { root - b };
    if q == 0 {
        // b = 0 and a double root: t = 0 (a = 0 too: no root).
        return (a != 0).then_some((0, 1));
    }
    let (num, den) = if (b >= 0) != exit { (q, a) } else { (c, q) };
    let (num, den) = if den < 0 { (-num, -den) } else { (num, den) };
    // Both cut so that the divisor is below 2⁹⁴ and the dividend below 2^(124 − frac): a
    // quotient below 2³¹ keeps the divisor's 93 leading bits.
    let shift = (bits(den as u128).saturating_sub(94))
        .max((bits(num.unsigned_abs()) + frac).saturating_sub(124));
    let den = den >> shift;
    if den <= 0 {
        return None;
    }
    let magnitude = (num.unsigned_abs() >> shift) as i128;
    Some((if num < 0 { -magnitude } else { magnitude }, den))
}

/// The unit normal of a cone's side at the root `t = num/den` (`den > 0`) of the ray from
/// `f = O − C` along `d`, with `frac` fractional bits: the gradient `(H²·(f' + t·d'), r²·a)`,
/// `a = h − f_k − t·d_k` the depth below the apex, formed as `(H²·(f'·den + d'·num),
/// r²·(a·den))` from `num` and `den` cut to 62 bits (which moves the point along the ray by
/// `2⁻⁶¹` of `t`): exact where the point rounded to the step would leave no digit of a normal
/// near the apex or along a long direction. `None` at the apex itself.
#[inline(never)]
pub(crate) fn cone_normal(
    f: [i32; 3],
    d: [i32; 3],
    axis: usize,
    (h, r): (i32, i32),
    (num, den): (i128, i128),
    frac: u32,
) -> Option<[i32; 3]> {
    let shift = bits(num.unsigned_abs() | den.unsigned_abs()).saturating_sub(62);
    let magnitude = (num.unsigned_abs() >> shift) as i64;
    let num = if num < 0 { -magnitude } else { magnitude };
    let den = (den >> shift) as i64;
    let mut v = [0; 3].map(|_| 0i128);
    for k in 0..3 {
        let along = mul_64_32(num, d[k]);
        v[k] = if k == axis {
            mul_64_32(den, h - f[k]) - along
        } else {
            mul_64_32(den, f[k]) + along
        };
    }
    let height = i64::from(h) << 1;
    let mut w = [height * height; 3];
    if axis < 3 {
        w[axis] = mul_32(r, r);
    }
    unit_weighted(v, w, frac)
}

/// The unit vector along `(vᵢ·wᵢ)` with `frac` fractional bits (a cone's gradient, `v` the
/// offset and depth at the hit, `w` the weights `H²` and `r²`): the weights cut by one shift
/// to 31 bits, which turns the vector by less than 2⁻³⁰, then [`unit`]. `|vᵢ| < 2⁹⁵`,
/// `0 ≤ wᵢ < 2⁶³`.
#[inline]
pub(crate) fn unit_weighted(v: [i128; 3], w: [i64; 3], frac: u32) -> Option<[i32; 3]> {
    let largest = w[0].unsigned_abs() | w[1].unsigned_abs() | w[2].unsigned_abs();
    let s = bits(u128::from(largest)).saturating_sub(31);
    let product = |k: usize| mul_128_32(v[k], (w[k] >> s) as i32);
    unit([product(0), product(1), product(2)], frac)
}

/// `√x` to 31 significant bits: `(r, k)` with `r · 2^k ≤ √x < (r + 1) · 2^k`, `r < 2³²`.
#[inline]
pub(crate) fn isqrt_128(x: u128) -> (u32, u32) {
    let k = bits(x).saturating_sub(63).div_ceil(2);
    (isqrt_64((x >> (2 * k)) as u64), k)
}

/// The unit vector along `v` with `frac` fractional bits, each component rounded to nearest;
/// `None` for the zero vector.
///
/// The components are shifted to 30 bits and multiplied by the inverse of their length from
/// [`inverse_sqrt_62`]: no square root and no division, within one step of the exact unit
/// vector.
#[inline]
pub(crate) fn unit(v: [i128; 3], frac: u32) -> Option<[i32; 3]> {
    // The OR has the largest component's bit length.
    let largest = v[0].unsigned_abs() | v[1].unsigned_abs() | v[2].unsigned_abs();
    unit_sized(v, bits(largest), frac, word_at, |x| x as i32)
}

/// [`unit`] for components of up to 64 bits (in 64-bit words: through `i128` costs about a
/// hundred instructions more on a Cortex-M0).
#[inline]
pub(crate) fn unit_64(v: [i64; 3], frac: u32) -> Option<[i32; 3]> {
    let largest = v[0].unsigned_abs() | v[1].unsigned_abs() | v[2].unsigned_abs();
    unit_sized(v, bits(u128::from(largest)), frac, shift_right_to_32, |x| {
        x as i32
    })
}

/// The components, whose largest has `size` bits, brought to 30 bits (`word(x, s)`: the 32
/// bits of `x` from bit `s` on; `low(x)`: its low word), then [`unit_of_30`]; `None` for zero.
#[inline(always)]
fn unit_sized<T: Copy>(
    v: [T; 3],
    size: u32,
    frac: u32,
    word: impl Fn(T, u32) -> u32,
    low: impl Fn(T) -> i32,
) -> Option<[i32; 3]> {
    if size == 0 {
        return None;
    }
    let scaled = v.map(|x| {
        if size > 30 {
            word(x, size - 30) as i32
        } else {
            low(x) << (30 - size)
        }
    });
    Some(unit_of_30(scaled, frac))
}

/// The unit vector along components whose largest magnitude is in `[2²⁹, 2³⁰]`.
#[inline]
fn unit_of_30(scaled: [i32; 3], frac: u32) -> [i32; 3] {
    let [x, y, z] = scaled;
    // len² ∈ [2⁵⁸, 3·2⁶⁰], brought into [2⁶⁰, 2⁶²) by 4^k, k ≤ 1.
    let len2 = mul_32(x, x) as u64 + mul_32(y, y) as u64 + mul_32(z, z) as u64;
    let k = u32::from(len2 < 1 << 60);
    // 1/len = y·2^k/2⁶¹.
    let inverse = inverse_sqrt_62::<2>(len2 << (2 * k)).min(i32::MAX as u32) as i32;
    // A shift of 32 or more (frac ≤ 28): the high word, shifted within 32 bits.
    let shift = 61 - frac - k;
    let half = 1i64 << (shift - 1);
    scaled.map(|c| (((mul_32(c, inverse) + half) >> 32) as i32) >> (shift - 32))
}

/// The 32 bits of `x` from bit `s` on (`0 < s < 127`), from its 32-bit words: a variable
/// 128-bit shift is long on a 32-bit core.
#[inline]
fn word_at(x: i128, s: u32) -> u32 {
    let (low, high) = match s / 32 {
        0 => (x as u32, (x >> 32) as u32),
        1 => ((x >> 32) as u32, (x >> 64) as u32),
        2 => ((x >> 64) as u32, (x >> 96) as u32),
        _ => ((x >> 96) as u32, (x >> 127) as u32),
    };
    let r = s % 32;
    if r == 0 {
        low
    } else {
        (low >> r) | (high << (32 - r))
    }
}

/// The low word of `x >> s` for `0 < s < 64`, from 32-bit shifts: a variable 64-bit shift is a
/// library call on a Cortex-M0.
#[inline]
fn shift_right_to_32(x: i64, s: u32) -> u32 {
    let (high, low) = ((x >> 32) as i32, x as u32);
    if s >= 32 {
        (high >> (s - 32)) as u32
    } else {
        (low >> s) | ((high as u32) << (32 - s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_times_below_is_sure_only_when_true() {
        // 3/4 · 8 = 6 < 2³ (and < 2⁴) but the bit lengths only prove < 2⁴: 2 bits, 3, 4.
        assert!(ratio_times_below(3, 4, [8, -1, 0], 5));
        assert!(!ratio_times_below(3, 4, [8, -1, 0], 3));
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..100_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let num = (seed as i64) >> (seed % 50);
            let den = ((seed >> 8) as i64 >> (8 + (seed >> 3) % 50)).max(1);
            let d = [(seed >> 16) as i32 >> ((seed >> 40) % 31), 0, 0];
            let bound = (seed >> 58) as u32 % 64 + 20;
            if ratio_times_below(num, den, d, bound) {
                let exact = i128::from(num).unsigned_abs() * u128::from(d[0].unsigned_abs());
                assert!(
                    exact < u128::from(den.unsigned_abs()) << bound,
                    "{num} {den} {d:?}"
                );
            }
        }
    }

    /// A xorshift stream, enough for operand patterns.
    fn stream(mut seed: u64) -> impl FnMut() -> u64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        }
    }

    const EDGES_32: [i32; 8] = [
        0,
        1,
        -1,
        i32::MAX,
        i32::MIN,
        i32::MIN + 1,
        1 << 30,
        -(1 << 16),
    ];

    #[test]
    fn products_are_exact() {
        let mut next = stream(0x1234_5678_9abc_def1);
        for k in 0..200_000 {
            let pick32 = |r: u64| {
                if r % 5 == 0 {
                    EDGES_32[(r >> 8) as usize % 8]
                } else {
                    (r >> 16) as i32 >> (r % 31)
                }
            };
            let (a, b) = (pick32(next()), pick32(next()));
            assert_eq!(mul_32(a, b), i64::from(a) * i64::from(b), "{k}: {a} {b}");
            assert_eq!(
                mul_32_by_halves(a, b),
                i64::from(a) * i64::from(b),
                "{a} {b}"
            );
            let ua = a as u32;
            assert_eq!(
                mul_u32_i32_by_halves(ua, b),
                i64::from(ua) * i64::from(b),
                "{a} {b}"
            );
            let ub = b as u32;
            assert_eq!(mul_u32(ua, ub), u64::from(ua) * u64::from(ub), "{a} {b}");
            assert_eq!(
                mul_u32_opaque(ua, ub),
                u64::from(ua) * u64::from(ub),
                "{a} {b}"
            );
            assert_eq!(
                mul_u32_by_halves(ua, ub),
                u64::from(ua) * u64::from(ub),
                "{a} {b}"
            );
            let a64 = (next() as i64) >> (next() % 63);
            assert_eq!(mul_64_32(a64, b), i128::from(a64) * i128::from(b));
            assert_eq!(mul_u32_i32(a as u32, b), i64::from(a as u32) * i64::from(b));
            let b64 = (next() as i64) >> (next() % 63);
            assert_eq!(mul_64(a64, b64), i128::from(a64) * i128::from(b64));
            let a3 = [0; 3].map(|_| (next() as i64) >> (1 + next() % 63));
            let b3 = [0; 3].map(|_| (next() as i32) >> (1 + next() % 31));
            let want: i128 = (0..3).map(|k| i128::from(a3[k]) * i128::from(b3[k])).sum();
            assert_eq!(dot_64_32(a3, b3), want, "{a3:?} {b3:?}");
            let a128 = ((i128::from(next() as i64) << 64) | i128::from(next())) >> 33;
            assert_eq!(mul_128_32(a128, b), a128 * i128::from(b));
        }
        assert_eq!(mul_64(i64::MIN, i64::MIN), 1i128 << 126);
        assert_eq!(mul_64_32(i64::MIN, i32::MIN), 1i128 << 94);
    }

    /// Round to nearest, ties away from zero, in exact rational arithmetic.
    fn reference_round(num: i128, den: i128, shift: u32) -> Option<i32> {
        let n = num.checked_mul(1i128 << shift)?;
        n.checked_mul(2)?.checked_add(den)?;
        let q = (2 * n.abs() + den) / (2 * den);
        let q = if n < 0 { -q } else { q };
        (q > i128::from(i32::MIN) && q <= i128::from(i32::MAX)).then_some(q as i32)
    }

    #[test]
    fn reciprocals_give_correctly_rounded_quotients() {
        let mut next = stream(0x3141_5926_5358_9793);
        for k in 0..300_000 {
            let den = ((next() >> (next() % 64)) as i128 + 1) << (next() % 32);
            let q = (next() as i64 >> (32 + next() % 32)) as i128;
            let num = q * den + (next() as i128 % den) - den / 2;
            let shift = [0, 8, 16][k % 3];
            let num = num >> shift;
            let inverse = Reciprocal::new(den as u128);
            let got = div_round_by(num, den, shift, inverse);
            if num.unsigned_abs() < 1 << (124 - shift) {
                assert_eq!(got, reference_round(num, den, shift), "{num} {den} {shift}");
            }
            if shift > 0 && num.unsigned_abs() < 1 << (100 - shift) {
                // The fine quotient against exact rational rounding at twice the shift.
                let n = num << (2 * shift);
                let q = (2 * n.abs() + den) / (2 * den);
                let q = if n < 0 { -q } else { q };
                let fits = q.unsigned_abs() < 1u128 << (31 + shift);
                let got = div_round_fine_by(num, den, shift, inverse);
                if fits && (q.unsigned_abs() >> shift) < (1 << 31) - 1 {
                    let got = got.expect("fits");
                    assert!((i128::from(got) - q).abs() <= 2, "{num} {den}: {got} {q}");
                } else if !fits {
                    assert_eq!(got, None, "{num} {den}");
                }
            }
            let w = (next() as i128 % den).abs();
            let exact = w as f64 * 65536.0 / den as f64;
            let got = ratio_by(w, 16, inverse);
            assert!(
                (f64::from(got) - exact).abs() <= 1.0,
                "{w} {den}: {got} {exact}"
            );
        }
        for d in [
            1u128,
            2,
            3,
            (1 << 31) - 1,
            1 << 31,
            u64::MAX as u128,
            (1 << 94) + 12345,
        ] {
            let inverse = Reciprocal::new(d);
            let exact = (1u128 << 62) as f64 / (d >> (inverse.k.max(32) - 32)) as f64;
            let exact = if inverse.k < 32 {
                exact / 2f64.powi(32 - inverse.k as i32)
            } else {
                exact
            };
            assert!((f64::from(inverse.x) / exact - 1.0).abs() < 4e-9, "{d}");
        }
    }

    /// The reciprocal's relative error over every leading-bits pattern class, which bounds the
    /// estimate's error and so the correction's range.
    #[test]
    fn reciprocal_error_is_below_its_bound() {
        let mut next = stream(0xdead_beef_cafe_f00d);
        let mut worst = 0.0f64;
        for k in 0..1_000_000u64 {
            let top = if k < 65_536 {
                (1u32 << 31) + (k as u32) * 32_768
            } else {
                (next() as u32) | (1 << 31)
            };
            let x = Reciprocal::new(u128::from(top)).x;
            let exact = (1u128 << 62) as f64 / f64::from(top);
            worst = worst.max((f64::from(x) / exact - 1.0).abs());
        }
        // Measured: 4.47e-9 (2^-27.7).
        assert!(worst < 4.5e-9, "{worst:e}");
    }

    #[test]
    fn bit_counts() {
        for x in [
            0u128,
            1,
            2,
            3,
            255,
            256,
            u32::MAX as u128,
            1 << 32,
            u64::MAX as u128,
            1 << 64,
            u128::MAX,
        ] {
            assert_eq!(bits(x), 128 - x.leading_zeros(), "{x}");
        }
    }

    #[test]
    fn interval_tests_are_exact() {
        let mut next = stream(0x7777_1234_abcd_0001);
        let ends = [0, 1, -1, i32::MAX, -i32::MAX, 1 << 16, -(5 << 16), 3];
        for _ in 0..200_000 {
            let den = ((next() >> (next() % 64)) as i128 + 1) << (next() % 30);
            let num = (next() as i64 >> (next() % 64)) as i128 * (1 + (next() % 5) as i128);
            let pick = |r: u64| {
                if r % 3 == 0 {
                    ends[(r >> 8) as usize % 8]
                } else {
                    (r >> 20) as i32
                }
            };
            let (min, max) = (pick(next()), pick(next()));
            for frac in [8, 16] {
                // The reported t: round(num·2^frac/den), ties away from zero, by division.
                let magnitude = ((num.abs() << (frac + 1)) / den + 1) >> 1;
                let t = if num < 0 { -magnitude } else { magnitude };
                let want = t >= i128::from(min) && t <= i128::from(max);
                assert_eq!(
                    ratio_within(num, den, min, max, frac),
                    want,
                    "{num} {den} {min} {max}"
                );
            }
        }
    }

    #[test]
    fn square_roots_are_floors() {
        let mut next = stream(0xfeed_beef_1357_9bdf);
        for x in (0..10_000u64).chain([u64::MAX, u64::MAX - 1, 1 << 62, (1 << 62) - 1]) {
            let r = u64::from(isqrt_64(x));
            assert!(
                r * r <= x && (r + 1).checked_mul(r + 1).is_none_or(|s| s > x),
                "{x}"
            );
        }
        for _ in 0..100_000 {
            let x = next() >> (next() % 64);
            let r = u128::from(isqrt_64(x));
            assert!(
                r * r <= u128::from(x) && (r + 1) * (r + 1) > u128::from(x),
                "{x}"
            );
            let wide = (u128::from(next()) << 64 | u128::from(next())) >> (next() % 128);
            let (r, k) = isqrt_128(wide);
            let exact = (wide as f64).sqrt();
            let low = f64::from(r) * 2f64.powi(k as i32);
            let high = (f64::from(r) + 1.0) * 2f64.powi(k as i32);
            assert!(
                low <= exact * (1.0 + 1e-15) && exact <= high * (1.0 + 1e-15),
                "{wide}"
            );
        }
    }

    #[test]
    fn unit_vectors_are_within_a_step() {
        let mut next = stream(0x2468_ace0_1357_9bdf);
        for _ in 0..100_000 {
            let v = [0; 3].map(|_| i128::from(next() as i64) << (next() % 64) >> (next() % 64));
            let Some(u) = unit(v, 16) else {
                assert_eq!(v, [0; 3]);
                continue;
            };
            let len = v.iter().map(|&x| (x as f64).powi(2)).sum::<f64>().sqrt();
            for (c, x) in u.iter().zip(v) {
                let exact = x as f64 / len * 65536.0;
                assert!((f64::from(*c) - exact).abs() <= 1.0, "{v:?} {u:?}");
            }
        }
        // The 64-bit form shares the arithmetic: the same bound, and so a length within √3
        // steps of one, for every non-zero input of either.
        for _ in 0..100_000 {
            let v = [0; 3].map(|_| (next() as i64) >> (next() % 64));
            let Some(u) = unit_64(v, 16) else {
                assert_eq!(v, [0; 3]);
                continue;
            };
            let len = v.iter().map(|&x| (x as f64).powi(2)).sum::<f64>().sqrt();
            let mut length2 = 0.0;
            for (c, x) in u.iter().zip(v) {
                let exact = x as f64 / len * 65536.0;
                assert!((f64::from(*c) - exact).abs() <= 1.0, "{v:?} {u:?}");
                length2 += (f64::from(*c) / 65536.0).powi(2);
            }
            assert!(
                (length2.sqrt() - 1.0).abs() <= 3f64.sqrt() / 65536.0,
                "{v:?} {u:?}"
            );
        }
        assert_eq!(unit([0, 0, 5], 16), Some([0, 0, 65536]));
        assert_eq!(unit([0, -3, 4], 8), Some([0, -154, 205]));
        assert_eq!(unit([0; 3], 16), None);
        assert_eq!(unit_64([0; 3], 16), None);
    }

    /// `|x|² ≥ z²` on Pythagorean triples scaled to the top of the range, exactly on the
    /// boundary and a unit either side (where 62-bit cuts cannot decide), and on multiples
    /// of 2⁴⁰ whose squares an `i128` holds.
    #[test]
    fn squares_cover_decides_exactly_at_every_size() {
        for m in [
            1i128,
            7,
            1 << 30,
            (1 << 60) + 3,
            (1 << 90) + 12345,
            (1 << 93) - 1,
        ] {
            let (x, z) = ([3 * m, 4 * m, 0], 5 * m);
            assert!(squares_cover(x, z), "m = {m}");
            assert!(squares_cover(x, z - 1), "m = {m}");
            assert!(!squares_cover(x, z + 1), "m = {m}");
            assert!(squares_cover([3 * m, -4 * m, 1], -5 * m), "m = {m}");
            assert!(!squares_cover([3 * m, 4 * m - 1, 0], 5 * m), "m = {m}");
        }
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..20_000 {
            let k = |v: u64| i128::from((v >> 10) as i64 >> 1);
            let (a, b, c) = (k(next()), k(next()), k(next()));
            let z = k(next()) / 2 + a;
            let exact = a * a + b * b + c * c >= z * z;
            assert_eq!(squares_cover([a << 40, b << 40, c << 40], z << 40), exact);
            assert_eq!(squares_cover([a, b, c], z), exact);
        }
    }

    /// The cone's root: `(t − 1)(t − 2) = t² − 3t + 2` in Q16 (4F = 64 fractional bits) with
    /// The 256-bit square root's Newton step by reciprocal is the division's, bit for bit, over
    /// arguments of every size (and it is within 2⁻⁶¹ of the root).
    #[test]
    fn sqrt_wide_steps_as_the_division_would() {
        let mut next = stream(0x9e37_79b9_7f4a_7c15);
        for case in 0..200_000 {
            let size = (next() % 192) as u32 + 1;
            let (a, b) = (
                u128::from(next()) << 64 | u128::from(next()),
                u128::from(next()),
            );
            let (high, low) = match (case, size) {
                // Just below (r + 1)²·2⁶⁴ for r = 2³¹ − 1, whose step is 2³² or more.
                (0, _) => (0, (1 << 126) - 1),
                (_, 0..=128) => (0, a >> (128 - size)),
                _ => (
                    (a >> (256 - size)) | 1 << (size - 129),
                    b << 64 | u128::from(next()),
                ),
            };
            if (high, low) == (0, 0) {
                continue;
            }
            let (root, k) = sqrt_wide((high, low));
            // The old step: (r0 + top/r0)/2 with the library's division.
            let total = if high != 0 {
                128 + bits(high)
            } else {
                bits(low)
            };
            let top = if total > 126 {
                let s = 2 * (total - 126).div_ceil(2);
                if s < 128 {
                    (low >> s) | (high << (128 - s))
                } else {
                    high >> (s - 128)
                }
            } else {
                low << (2 * ((126 - total) / 2))
            };
            let (r, j) = isqrt_128(top);
            let r0 = u128::from(r) << j;
            let old = ((r0 + top / r0) >> 1).min(u128::from(u64::MAX >> 1)) as u64;
            assert_eq!(root, old, "{high:x} {low:x}");
            let exact = ((high as f64) * 2f64.powi(128) + low as f64).sqrt();
            let got = root as f64 * 2f64.powi(k);
            assert!((got - exact).abs() <= 1e-15 * exact, "{high:x} {low:x}");
        }
    }

    /// `disc = 1/4 = 1·(x² − z²)`, its negation (the exit the smaller root), one whose exit
    /// is `c/q`, and the normal from the quotient where the rounded point would lose it.
    #[test]
    fn cone_root_is_within_half_a_step_and_labels_by_slope() {
        let one = 1i128 << 64;
        let (a, b, c) = (one, -3 * one / 2, 2 * one);
        // x, z of degree three (48 fractional bits): x = 1/2, z = 0; height 1 (16 bits).
        let (x, z, h) = ([1i128 << 47, 0, 0], 0, 1 << 16);
        let t = |quadratic, exit| cone_root(x, z, h, quadratic, exit, 16).map(|r| r.0);
        assert_eq!(t([a, b, c], false), Some(1 << 16));
        assert_eq!(t([a, b, c], true), Some(2 << 16));
        assert_eq!(t([-a, -b, -c], true), Some(1 << 16));
        assert_eq!(t([-a, -b, -c], false), Some(2 << 16));
        // (t − 2⁻¹⁰)(t + 2048): b = 1024 − 2⁻¹¹, c = −2, b² − ac = (1024 + 2⁻¹¹)². The exit,
        // 2⁻¹⁰, is `c/q` (b > 0): no cancellation.
        let (b, c) = (1024 * one - (one >> 11), -2 * one);
        let x = [(1024i128 << 48) + (1 << 37), 0, 0];
        let t = |exit| cone_root(x, 0, 1 << 16, [one, b, c], exit, 16).map(|r| r.0);
        assert_eq!((t(true), t(false)), (Some(64), Some(-2048 << 16)));
        // A double root at zero, and no root of 0·t² + 0·t + 1.
        let double = cone_root([0; 3], 0, 1 << 16, [one, 0, 0], false, 16);
        assert_eq!(double, Some((0, 0, 1)));
        assert_eq!(cone_root([0; 3], 0, 1 << 16, [0, 0, one], false, 16), None);
    }

    /// The normal at `t = num/den` on the cone of apex z = 1, base radius 1 at z = −1 (Q16):
    /// level with the centre, `(−2, 0, 1)/√5`; a step off the axis straight down, two steps
    /// below the apex, `(2, 0, 1)/√5` (from the point rounded to the step near the apex, a
    /// normal would keep no digit); at the apex itself, none.
    #[test]
    fn cone_normal_comes_from_the_quotient() {
        let q = |x: i32| x << 16;
        let unit = |x: f64, z: f64| [x, 0.0, z].map(|v| (v / 5f64.sqrt() * 65536.0).round() as i32);
        let (f, d) = ([q(-3), 0, 0], [q(1), 0, 0]);
        assert_eq!(
            cone_normal(f, d, 2, (q(1), q(1)), (5, 2), 16),
            Some(unit(-2.0, 1.0))
        );
        let (f, d) = ([1, 0, q(5)], [0, 0, -q(1)]);
        let root = (i128::from(q(4) + 2), 1 << 16);
        assert_eq!(
            cone_normal(f, d, 2, (q(1), q(1)), root, 16),
            Some(unit(2.0, 1.0))
        );
        let apex = ([0, 0, q(5)], d);
        assert_eq!(
            cone_normal(apex.0, apex.1, 2, (q(1), q(1)), (4, 1), 16),
            None
        );
    }
}
