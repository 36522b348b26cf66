//! The `f32` square root, with a backend chosen by feature.
//!
//! # Backends
//!
//! | feature | method | error | where it pays |
//! |---------|--------|-------|---------------|
//! | `libm` (default) | `libm::sqrtf`: correctly rounded (on x86-64 it is the `sqrtss` instruction) | 0 ulp | everywhere |
//! | `micromath` | micromath's bit-trick reciprocal square root (about 5 % off), two Newton steps for `1/√x` and one for `√x`, no division | 1 ulp | rarely: see the instruction counts below |
//! | `hardware-sqrt` | the FPU's `VSQRT.F32` on 32-bit Arm hard-float targets (`eabihf`, e.g. Cortex-M4F, M7, M33); `libm` elsewhere | 0 ulp | Cortex-M4F, where `libm::sqrtf` is software |
//!
//! Executed instructions for one square root (`.ci/count-instructions`, QEMU): libm 80 on the
//! Cortex-M4F and 578 on the Cortex-M0; micromath 63 and 1,851; `VSQRT` 5 on the M4F. On the
//! M0 libm's integer loop beats the refinement's soft-float multiplications, so `micromath`
//! pays only on FPU targets without `hardware-sqrt`; on x86-64 libm is one instruction.
//!
//! With several enabled, `hardware-sqrt` wins where it applies, then `micromath`, then
//! `libm`. `f64` always uses `libm::sqrt`.
//!
//! The Newton steps are the standard ones (see e.g. Muller et al., *Handbook of Floating-Point
//! Arithmetic*, 2nd ed., §4.7): `y ← y(3 − x y²)/2` doubles the correct digits of `y ≈ 1/√x`,
//! so 5 % becomes 4e-3 and 2e-5 after two steps; `s = x y` and the correction
//! `s ← s + y(x − s²)/2`, which squares the error again (to about 2e-10), then leave the
//! last-bit error of the final roundings. Zero, `NaN`,
//! negative, infinite and subnormal inputs are handled before the bit trick, which works only
//! on normal numbers, and large inputs are scaled so that `s²` cannot overflow.
//!
//! # Error bound
//!
//! [`MAX_ERROR_ULPS`] for the active backend, measured by the tests below against the
//! correctly rounded root on every `f32` whose bits are a multiple of 61 (35 million values
//! over the whole range, subnormals included), and checked under each backend by CI. The
//! kernels' documented error bounds hold under every backend (CI runs the differential tests
//! with `--features micromath`; `hardware-sqrt` gives the same bits as `libm`).

/// The largest error of the active `f32` backend, in units in the last place.
///
/// ```
/// use isect::Arithmetic;
///
/// let root = <f32 as Arithmetic>::sqrt(2.0);
/// let ulps = root.to_bits().abs_diff(core::f32::consts::SQRT_2.to_bits());
/// assert!(ulps <= isect::sqrt::MAX_ERROR_ULPS);
/// ```
pub const MAX_ERROR_ULPS: u32 = if cfg!(all(
    feature = "micromath",
    not(all(
        feature = "hardware-sqrt",
        target_arch = "arm",
        target_abi = "eabihf"
    ))
)) {
    1
} else {
    0
};

/// `√x`, `NaN` for negative `x`, by the backend the features choose.
#[inline]
pub(crate) fn sqrt_f32(x: f32) -> f32 {
    #[cfg(all(feature = "hardware-sqrt", target_arch = "arm", target_abi = "eabihf"))]
    {
        vsqrt(x)
    }
    #[cfg(all(
        feature = "micromath",
        not(all(feature = "hardware-sqrt", target_arch = "arm", target_abi = "eabihf"))
    ))]
    {
        refined(x)
    }
    #[cfg(not(any(
        all(feature = "hardware-sqrt", target_arch = "arm", target_abi = "eabihf"),
        feature = "micromath"
    )))]
    {
        libm::sqrtf(x)
    }
}

/// The FPU's square root instruction, correctly rounded (IEEE 754).
#[cfg(all(feature = "hardware-sqrt", target_arch = "arm", target_abi = "eabihf"))]
#[inline]
#[allow(unsafe_code)]
fn vsqrt(x: f32) -> f32 {
    let root: u32;
    // SAFETY: the value goes through core registers (stable Rust cannot name the `vfp2`
    // feature that the `sreg` class needs) and `s0`, which is declared clobbered. VSQRT.F32
    // touches no memory, no stack and no flags other than the FPU's cumulative exception
    // bits, and every `eabihf` target has an FPU with it (VFPv2 and later).
    unsafe {
        core::arch::asm!(
            "vmov s0, {x}",
            "vsqrt.f32 s0, s0",
            "vmov {root}, s0",
            x = in(reg) x.to_bits(),
            root = lateout(reg) root,
            out("s0") _,
            options(pure, nomem, nostack, preserves_flags),
        );
    }
    f32::from_bits(root)
}

/// micromath's estimate, refined without division.
#[cfg(feature = "micromath")]
#[cfg_attr(
    all(feature = "hardware-sqrt", target_arch = "arm", target_abi = "eabihf"),
    allow(dead_code)
)]
fn refined(x: f32) -> f32 {
    use micromath::F32Ext;
    // Powers of two, so the scalings are exact: subnormal inputs go up by 2^48 (the root
    // comes back down by 2^24), inputs above 2^100 down by 2^64 (the root up by 2^32), which
    // keeps the bit trick on normal numbers and `s²` finite.
    const UP: f32 = 281_474_976_710_656.0; // 2^48
    const ROOT_DOWN: f32 = 5.960_464_5e-8; // 2^-24
    const LARGE: f32 = 1.267_650_6e30; // 2^100
    const DOWN: f32 = 5.421_011e-20; // 2^-64
    const ROOT_UP: f32 = 4_294_967_296.0; // 2^32
    if !(x > 0.0 && x < f32::INFINITY) {
        // 0 and -0 stay, +∞ stays, negative and NaN give NaN.
        return if x == 0.0 || x == f32::INFINITY {
            x
        } else {
            f32::NAN
        };
    }
    if x < f32::MIN_POSITIVE {
        return refined(x * UP) * ROOT_DOWN;
    }
    if x > LARGE {
        return refined(x * DOWN) * ROOT_UP;
    }
    let half = 0.5 * x;
    let mut y = x.invsqrt();
    for _ in 0..2 {
        y *= 1.5 - half * y * y;
    }
    let s = x * y;
    s + 0.5 * y * (x - s * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Units in the last place between `got` and the correctly rounded root of `x`.
    fn ulps(x: f32, got: f32) -> u32 {
        let exact = (f64::from(x)).sqrt() as f32;
        exact.to_bits().abs_diff(got.to_bits())
    }

    #[test]
    fn special_values() {
        assert_eq!(sqrt_f32(0.0).to_bits(), 0.0f32.to_bits());
        assert_eq!(sqrt_f32(-0.0).to_bits(), (-0.0f32).to_bits());
        assert_eq!(sqrt_f32(f32::INFINITY), f32::INFINITY);
        assert!(sqrt_f32(-1.0).is_nan());
        assert!(sqrt_f32(f32::NEG_INFINITY).is_nan());
        assert!(sqrt_f32(f32::NAN).is_nan());
        assert_eq!(sqrt_f32(4.0), 2.0);
        assert!(ulps(f32::MAX, sqrt_f32(f32::MAX)) <= MAX_ERROR_ULPS);
        assert!(ulps(1e-45, sqrt_f32(1e-45)) <= MAX_ERROR_ULPS);
    }

    #[test]
    fn the_whole_range_within_the_bound() {
        let mut worst = 0;
        for bits in (0..0x7f80_0000u32).step_by(61) {
            let x = f32::from_bits(bits);
            worst = worst.max(ulps(x, sqrt_f32(x)));
        }
        assert!(worst <= MAX_ERROR_ULPS, "{worst} ulps");
    }

    /// The micromath refinement on its own, whichever backend is active.
    #[cfg(feature = "micromath")]
    #[test]
    fn the_refinement_is_within_one_ulp_and_the_raw_estimate_is_not() {
        use micromath::F32Ext;
        let (mut refined_worst, mut raw_worst) = (0u32, 0f64);
        for bits in (0x0080_0000..0x7f80_0000u32).step_by(61) {
            let x = f32::from_bits(bits);
            refined_worst = refined_worst.max(ulps(x, refined(x)));
            let raw = f64::from(F32Ext::sqrt(x));
            raw_worst = raw_worst.max((raw / f64::from(x).sqrt() - 1.0).abs());
        }
        assert!(refined_worst <= 1, "{refined_worst} ulps");
        assert!(raw_worst > 0.01, "the raw estimate is {raw_worst} off");
    }
}
