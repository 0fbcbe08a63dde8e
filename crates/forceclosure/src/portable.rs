//! Floating-point helpers that give the same bits on every target.
//!
//! The verdicts never depend on rounding, but the rounded values the library reports
//! (quality measures, region widths, Section V's moved origin and with it every dual
//! point) should not change between the command, Python and the browser. Platform libm
//! functions (`hypot`, `log2`) are not correctly rounded and differ between glibc and the
//! WebAssembly build, so these use only IEEE operations (`+ - * /`, `sqrt`) and exponent
//! arithmetic, which round the same everywhere.

/// `sqrt(x^2 + y^2)` from IEEE operations alone (`sqrt` rounds correctly on every target),
/// so that a distance is the same bits natively and in WebAssembly: `f64::hypot` is the
/// platform's libm (glibc natively, Rust's port of musl's in the browser) and the two differ
/// in the last bit. Scaled by a power of two when the squares would overflow or underflow;
/// within about an ulp of the true value, like `hypot`.
pub(crate) fn hypot(x: f64, y: f64) -> f64 {
    let m = x.abs().max(y.abs());
    if m.is_nan() || m == 0.0 || m.is_infinite() {
        // Zero, infinite or NaN: what `hypot` gives.
        return x.abs() + y.abs();
    }
    let e = if !(2f64.powi(-500)..=2f64.powi(500)).contains(&m) {
        -binary_exponent(m)
    } else {
        0
    };
    let (a, b) = (times_power_of_two(x, e), times_power_of_two(y, e));
    times_power_of_two((a * a + b * b).sqrt(), -e)
}

/// The binary exponent `e` of a positive finite `x` (`x / 2^e` in `[1, 2)`), subnormals
/// included; 0 for zero or a non-finite `x`.
pub(crate) fn binary_exponent(x: f64) -> i32 {
    if x == 0.0 || !x.is_finite() {
        return 0;
    }
    let bits = x.abs().to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // Subnormal: the leading one's position in the fraction.
        -1011 - (bits & ((1u64 << 52) - 1)).leading_zeros() as i32
    } else {
        biased - 1023
    }
}

/// `x * 2^k`, in two steps so that neither factor leaves the range of `f64`: exact unless
/// the result underflows.
pub(crate) fn times_power_of_two(x: f64, k: i32) -> f64 {
    x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2)
}

/// `floor(log2(x))` for a positive finite `x`, exactly (the binary exponent; subnormals
/// included): what `x.log2().floor()` means, without a libm `log2` that can round a value
/// just below a power of two up to it.
pub(crate) fn floor_log2(x: f64) -> i32 {
    binary_exponent(x)
}

/// `ceil(log2(x))` for a positive finite `x`, exactly.
pub(crate) fn ceil_log2(x: f64) -> i32 {
    let e = binary_exponent(x);
    if times_power_of_two(1.0, e) == x {
        e
    } else {
        e + 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hypot_is_within_an_ulp_of_libm_and_survives_extremes() {
        for &(x, y) in &[
            (3.0, 4.0),
            (1e-300, 1e-300),
            (1e300, 1e300),
            (f64::MAX / 2.0, f64::MAX / 4.0),
            (5e-324, 0.0),
            (0.1, 0.2),
        ] {
            let (h, libm) = (hypot(x, y), f64::hypot(x, y));
            assert!(h.is_finite() || libm.is_infinite(), "{x}, {y}");
            assert!(
                (h - libm).abs() <= 2.0 * f64::EPSILON * libm,
                "{x}, {y}: {h} against {libm}"
            );
        }
        assert_eq!(hypot(3.0, 4.0), 5.0);
        assert_eq!(hypot(0.0, -0.0), 0.0);
        assert!(hypot(f64::NAN, 1.0).is_nan());
        assert_eq!(hypot(f64::INFINITY, 1.0), f64::INFINITY);
    }

    #[test]
    fn logarithms_are_exact_next_to_powers_of_two() {
        let below = f64::from_bits(8f64.to_bits() - 1);
        assert_eq!((floor_log2(below), ceil_log2(below)), (2, 3));
        assert_eq!((floor_log2(8.0), ceil_log2(8.0)), (3, 3));
        assert_eq!((floor_log2(5e-324), ceil_log2(5e-324)), (-1074, -1074));
        assert_eq!((floor_log2(f64::MAX), ceil_log2(f64::MAX)), (1023, 1024));
        assert_eq!((floor_log2(81.0), ceil_log2(81.0)), (6, 7));
    }
}
