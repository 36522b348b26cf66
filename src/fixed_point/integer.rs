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

/// `a · b`, exactly.
#[inline]
pub(crate) fn mul_32(a: i32, b: i32) -> i64 {
    #[cfg(all(target_arch = "arm", not(target_feature = "thumb2")))]
    {
        // Thumb-1 has no long multiply: the unsigned product from 16-bit halves, then the
        // two's-complement correction of its high word.
        let (ua, ub) = (a as u32, b as u32);
        let (a0, a1) = (ua & 0xffff, ua >> 16);
        let (b0, b1) = (ub & 0xffff, ub >> 16);
        let low = u64::from(a0 * b0);
        let middle = u64::from(a0 * b1) + u64::from(a1 * b0);
        let high = a1 * b1;
        let mut high = high.wrapping_add((middle >> 16) as u32);
        let low = low + ((middle & 0xffff) << 16);
        high = high.wrapping_add((low >> 32) as u32);
        if a < 0 {
            high = high.wrapping_sub(ub);
        }
        if b < 0 {
            high = high.wrapping_sub(ua);
        }
        ((u64::from(high) << 32) | (low & 0xffff_ffff)) as i64
    }
    #[cfg(not(all(target_arch = "arm", not(target_feature = "thumb2"))))]
    {
        i64::from(a) * i64::from(b)
    }
}

/// `a · b` for `a ≥ 0` below 2³², exactly.
#[inline]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))] // tested on every target
fn mul_u32_i32(a: u32, b: i32) -> i64 {
    // a·b = (a − 2³¹)·b + 2³¹·b, both products of two i32 values.
    let shifted = (a ^ 0x8000_0000) as i32;
    mul_32(shifted, b) + (i64::from(b) << 31)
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

/// Number of significant bits of `x` (0 for 0).
#[inline]
fn bits(x: u128) -> u32 {
    128 - x.leading_zeros()
}

/// `round(num · 2^shift / den)` to nearest (ties away from zero), or `None` if `den` is not
/// positive or the quotient does not fit an `i32` other than `i32::MIN`.
///
/// Exact while `den < 2⁶³` and `|num| · 2^(shift+1) < 2¹²⁷`; beyond, both are shifted right by
/// the same amount first, which changes the quotient by less than 2⁻⁶¹ of itself before
/// rounding.
#[inline]
pub(crate) fn div_round(num: i128, den: i128, shift: u32) -> Option<i32> {
    div_round_bits(num, den, shift, 31).map(|q| q as i32)
}

/// [`div_round`] for a quotient of up to `bits` bits and a sign (`bits ≤ 63`).
#[inline]
pub(crate) fn div_round_bits(num: i128, den: i128, shift: u32, bits: u32) -> Option<i64> {
    if den <= 0 {
        return None;
    }
    let negative = num < 0;
    let mut n = num.unsigned_abs();
    let mut d = den as u128;
    // Room for the shift and the rounding bit: `n·2^(shift+1)` must fit. Beyond, both lose
    // the same low bits, which keeps their ratio.
    let shift = shift + 1;
    let drop = shift.saturating_sub(127 - self::bits(n).min(127));
    if drop > 0 {
        n >>= drop;
        d >>= drop;
        if d == 0 {
            return None;
        }
    }
    // Keep the divisor below 2⁶³, so that twice it fits the 64-bit remainder.
    let excess = self::bits(d).saturating_sub(63);
    let (n, d) = ((n << shift) >> excess, d >> excess);
    // round(num·2^s/den) = floor((2n·2^s + d) / 2d).
    let (n, d2) = (n + d, d << 1);
    quotient(n, d2 as u64, bits).map(|q| if negative { -(q as i64) } else { q as i64 })
}

/// `floor(n / d)` if it is below `2^bits`, for `0 < d < 2⁶⁴` and `bits ≤ 63`.
#[inline]
fn quotient(n: u128, d: u64, bits: u32) -> Option<u64> {
    if d == 0 {
        return None;
    }
    // The quotient fits exactly when n < d·2^bits.
    let top = n >> bits;
    if top >= u128::from(d) {
        return None;
    }
    // `top < d < 2⁶⁴`: long division of the low bits, remainder below 2d < 2⁶⁵.
    let mut rem = top as u64;
    let low = n as u64;
    let mut q = 0u64;
    let mut bit = bits;
    while bit > 0 {
        bit -= 1;
        let carry = rem >> 63;
        rem = (rem << 1) | ((low >> bit) & 1);
        q <<= 1;
        if carry != 0 || rem >= d {
            rem = rem.wrapping_sub(d);
            q |= 1;
        }
    }
    Some(q)
}

/// `floor(√x)`.
#[inline]
pub(crate) fn isqrt_64(x: u64) -> u32 {
    let mut rem = x;
    let mut root = 0u64;
    let mut place = 1u64 << 62;
    while place > rem {
        place >>= 2;
    }
    while place != 0 {
        if rem >= root + place {
            rem -= root + place;
            root = (root >> 1) + place;
        } else {
            root >>= 1;
        }
        place >>= 2;
    }
    root as u32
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
/// The components are shifted to 30 bits, their length taken by [`isqrt_64`], and each
/// multiplied by one reciprocal of 31 bits: within one step of the exact unit vector.
#[inline]
pub(crate) fn unit(v: [i128; 3], frac: u32) -> Option<[i32; 3]> {
    let largest = v.iter().fold(0u128, |m, x| m.max(x.unsigned_abs()));
    if largest == 0 {
        return None;
    }
    let size = bits(largest);
    let scaled = v.map(|x| {
        if size > 30 {
            (x >> (size - 30)) as i32
        } else {
            (x << (30 - size)) as i32
        }
    });
    let [x, y, z] = scaled;
    let len2 = mul_32(x, x) as u64 + mul_32(y, y) as u64 + mul_32(z, z) as u64;
    let len = isqrt_64(len2);
    // len ∈ [2²⁹, 2³¹): the reciprocal 2⁶⁰/len ∈ (2²⁹, 2³¹].
    let inverse = quotient(1u128 << 60, u64::from(len), 31).unwrap_or(i32::MAX as u64) as i32;
    let shift = 60 - frac;
    let half = 1i64 << (shift - 1);
    Some(scaled.map(|c| ((mul_32(c, inverse) + half) >> shift) as i32))
}

#[cfg(test)]
mod tests {
    use super::*;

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
            let a64 = (next() as i64) >> (next() % 63);
            assert_eq!(mul_64_32(a64, b), i128::from(a64) * i128::from(b));
            assert_eq!(mul_u32_i32(a as u32, b), i64::from(a as u32) * i64::from(b));
            let b64 = (next() as i64) >> (next() % 63);
            assert_eq!(mul_64(a64, b64), i128::from(a64) * i128::from(b64));
            let a128 = ((i128::from(next() as i64) << 64) | i128::from(next())) >> 33;
            assert_eq!(mul_128_32(a128, b), a128 * i128::from(b));
        }
        assert_eq!(mul_64(i64::MIN, i64::MIN), 1i128 << 126);
        assert_eq!(mul_64_32(i64::MIN, i32::MIN), 1i128 << 94);
    }

    /// Round to nearest, ties away from zero, in exact rational arithmetic.
    fn reference_round(num: i128, den: i128, shift: u32) -> Option<i32> {
        let n = num.checked_mul(1i128 << shift)?;
        let q = (2 * n.abs() + den) / (2 * den);
        let q = if n < 0 { -q } else { q };
        (q > i128::from(i32::MIN) && q <= i128::from(i32::MAX)).then_some(q as i32)
    }

    #[test]
    fn division_rounds_to_nearest() {
        let mut next = stream(0x0bad_cafe_f00d_d00d);
        for k in 0..200_000 {
            let den = ((next() >> (next() % 64)) as i128 + 1) << (next() % 30);
            let den = den.min(1i128 << 61);
            let q = (next() as i64 >> (24 + next() % 40)) as i128;
            let num = q * den + (next() as i128 % den);
            let shift = [0, 8, 16][k % 3];
            let num = num >> shift;
            assert_eq!(
                div_round(num, den, shift),
                reference_round(num, den, shift),
                "{num} {den} {shift}"
            );
        }
        assert_eq!(div_round(3, 2, 0), Some(2));
        assert_eq!(div_round(-3, 2, 0), Some(-2));
        assert_eq!(div_round(1, 3, 16), Some(21845));
        assert_eq!(div_round(1, 0, 16), None);
        assert_eq!(div_round(1, -1, 16), None);
        assert_eq!(div_round(1 << 15, 1, 16), None); // 2³¹ does not fit
        assert_eq!(div_round(-(1 << 15), 1, 16), None); // −2³¹ is the invalid pattern
    }

    #[test]
    fn division_of_wide_operands_is_within_its_stated_error() {
        let mut next = stream(0x5151_a5a5_0f0f_3c3c);
        for _ in 0..100_000 {
            let fine = (next() >> 20) as i128;
            let den = (next() >> (next() % 64)) as i128 + 1;
            let got = div_round_bits(fine * den + den / 3, den, 0, 45);
            assert_eq!(got, Some(fine as i64), "{fine} {den}");
            let den = ((i128::from(next() >> 1)) << (next() % 50)) + 1;
            let t = (next() >> 40) as i128;
            let num = (den >> 16) * t;
            let got = div_round(num, den, 16).unwrap();
            let exact = num as f64 * 65536.0 / den as f64;
            assert!((f64::from(got) - exact).abs() <= 0.5 + 1e-6, "{num} {den}");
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
        assert_eq!(unit([0, 0, 5], 16), Some([0, 0, 65536]));
        assert_eq!(unit([0, -3, 4], 8), Some([0, -154, 205]));
        assert_eq!(unit([0; 3], 16), None);
    }
}
