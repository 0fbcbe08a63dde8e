//! Exact dyadic arithmetic: the fallback that decides when the filter cannot.
//!
//! Every finite `f64` is an integer times a power of two, so sums, differences and
//! products of `f64` inputs are *dyadic rationals* `m * 2^e` with an integer `m` and an
//! integer `e`. Storing the mantissa as a big integer and aligning exponents only when
//! adding makes every polynomial in the inputs exact, whatever the exponents
//! (subnormals and values near `f64::MAX` included). This is the representation
//! `shared/design/crates.md` measured as the fastest here for degree-9 signs.

use super::polynomials;
use super::vocabulary::{ConeEdge, Ring, Sign};
use dashu_int::IBig;
use std::cmp::Ordering;
use std::fmt;

/// An exact dyadic rational `mantissa * 2^exponent`.
///
/// Witnesses carry their exact values in this type so that anyone can check them without
/// rounding. Convert with [`Dyadic::to_f64`] for display.
///
/// ```
/// use forceclosure::predicates::Dyadic;
/// let third_of_a_bit = Dyadic::from_f64(0.1).unwrap();
/// // 0.1 as an f64 is exactly 3602879701896397 / 2^55.
/// assert_eq!(third_of_a_bit.mantissa().to_string(), "3602879701896397");
/// assert_eq!(third_of_a_bit.exponent(), -55);
/// assert_eq!(third_of_a_bit.to_f64(), 0.1);
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Dyadic {
    mantissa: IBig,
    exponent: i64,
}

impl Dyadic {
    /// Zero.
    pub const ZERO: Dyadic = Dyadic {
        mantissa: IBig::ZERO,
        exponent: 0,
    };

    /// The exact value of a finite `f64` (`-0.0` gives zero); `None` for NaN or infinity.
    pub fn from_f64(x: f64) -> Option<Dyadic> {
        if !x.is_finite() {
            return None;
        }
        if x == 0.0 {
            return Some(Dyadic::ZERO);
        }
        let bits = x.to_bits();
        let negative = bits >> 63 == 1;
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let fraction = bits & ((1u64 << 52) - 1);
        let (m, e) = if biased == 0 {
            (fraction, -1074)
        } else {
            (fraction | (1u64 << 52), biased - 1075)
        };
        // Strip trailing zero bits so that equal values share one representation.
        let tz = m.trailing_zeros();
        let m = IBig::from(m >> tz);
        Some(Dyadic {
            mantissa: if negative { -m } else { m },
            exponent: e + i64::from(tz),
        })
    }

    /// `mantissa * 2^exponent`.
    pub(crate) fn from_parts(mantissa: IBig, exponent: i64) -> Dyadic {
        Dyadic { mantissa, exponent }
    }

    /// The integer mantissa `m` of `m * 2^e`.
    pub fn mantissa(&self) -> &IBig {
        &self.mantissa
    }

    /// The power-of-two exponent `e` of `m * 2^e`.
    pub fn exponent(&self) -> i64 {
        self.exponent
    }

    /// The sign of the exact value.
    pub fn sign(&self) -> Sign {
        match self.mantissa.cmp(&IBig::ZERO) {
            Ordering::Less => Sign::Negative,
            Ordering::Equal => Sign::Zero,
            Ordering::Greater => Sign::Positive,
        }
    }

    /// The value negated.
    pub fn neg(&self) -> Dyadic {
        Dyadic {
            mantissa: -&self.mantissa,
            exponent: self.exponent,
        }
    }

    /// `floor(log2 |x|)`, or `None` for zero: the scale of the value, for showing values
    /// of any size side by side ([`Dyadic::times_power_of_two`]).
    ///
    /// ```
    /// use forceclosure::predicates::Dyadic;
    /// let x = Dyadic::from_f64(-12.0).unwrap();
    /// assert_eq!(x.binary_exponent(), Some(3));
    /// assert_eq!(x.times_power_of_two(-3).to_f64(), -1.5);
    /// ```
    pub fn binary_exponent(&self) -> Option<i64> {
        (self.mantissa != IBig::ZERO).then(|| bit_len(&self.mantissa) as i64 - 1 + self.exponent)
    }

    /// `x 2^k`, exactly.
    pub fn times_power_of_two(&self, k: i64) -> Dyadic {
        Dyadic {
            mantissa: self.mantissa.clone(),
            exponent: self.exponent + k,
        }
    }

    /// The value rounded to the nearest `f64` (overflowing to an infinity, underflowing to
    /// zero): for display only, never for a decision.
    pub fn to_f64(&self) -> f64 {
        if self.mantissa == IBig::ZERO {
            return 0.0;
        }
        // Keep the top 64 bits so the final scaling rounds only once in the common range.
        let bits = bit_len(&self.mantissa) as i64;
        let shift = (bits - 64).max(0);
        let top = if shift > 0 {
            &self.mantissa >> shift as usize
        } else {
            self.mantissa.clone()
        };
        let top = top.to_f64().value();
        scale_by_power_of_two(top, self.exponent + shift)
    }

    fn align(&self, other: &Dyadic) -> (IBig, IBig, i64) {
        match self.exponent.cmp(&other.exponent) {
            Ordering::Equal => (self.mantissa.clone(), other.mantissa.clone(), self.exponent),
            Ordering::Greater => (
                &self.mantissa << (self.exponent - other.exponent) as usize,
                other.mantissa.clone(),
                other.exponent,
            ),
            Ordering::Less => (
                self.mantissa.clone(),
                &other.mantissa << (other.exponent - self.exponent) as usize,
                self.exponent,
            ),
        }
    }
}

fn bit_len(m: &IBig) -> usize {
    use dashu_int::ops::{BitTest, UnsignedAbs};
    m.unsigned_abs().bit_len()
}

/// `x * 2^e`, scaling in steps that stay exact until the result leaves the normal range
/// (display only: a result in the subnormal range may be rounded twice).
fn scale_by_power_of_two(mut x: f64, mut e: i64) -> f64 {
    while e > 0 && x.is_finite() {
        let step = e.min(1000);
        x *= 2f64.powi(step as i32);
        e -= step;
    }
    while e < 0 && x != 0.0 {
        let step = (-e).min(1000);
        x *= 2f64.powi(-step as i32);
        e += step;
    }
    x
}

impl Ring for Dyadic {
    #[inline]
    fn leaf(x: f64) -> Self {
        // Callers validate inputs before any predicate runs; a non-finite leaf here is a
        // bug in this crate, and zero keeps the arithmetic total rather than panicking.
        debug_assert!(x.is_finite());
        Dyadic::from_f64(x).unwrap_or(Dyadic::ZERO)
    }

    fn add(&self, other: &Self) -> Self {
        if self.mantissa == IBig::ZERO {
            return other.clone();
        }
        if other.mantissa == IBig::ZERO {
            return self.clone();
        }
        let (a, b, e) = self.align(other);
        Dyadic {
            mantissa: a + b,
            exponent: e,
        }
    }

    fn sub(&self, other: &Self) -> Self {
        self.add(&other.neg())
    }

    fn neg(&self) -> Self {
        Dyadic::neg(self)
    }

    fn mul(&self, other: &Self) -> Self {
        if self.mantissa == IBig::ZERO || other.mantissa == IBig::ZERO {
            return Dyadic::ZERO;
        }
        Dyadic {
            mantissa: &self.mantissa * &other.mantissa,
            exponent: self.exponent + other.exponent,
        }
    }
}

impl std::ops::Add for &Dyadic {
    type Output = Dyadic;
    fn add(self, other: &Dyadic) -> Dyadic {
        Ring::add(self, other)
    }
}

impl std::ops::Sub for &Dyadic {
    type Output = Dyadic;
    fn sub(self, other: &Dyadic) -> Dyadic {
        Ring::sub(self, other)
    }
}

impl std::ops::Mul for &Dyadic {
    type Output = Dyadic;
    fn mul(self, other: &Dyadic) -> Dyadic {
        Ring::mul(self, other)
    }
}

impl fmt::Debug for Dyadic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}*2^{}", self.mantissa, self.exponent)
    }
}

impl fmt::Display for Dyadic {
    /// Exact: `m*2^e`, or the plain integer when `e = 0`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.exponent == 0 {
            write!(f, "{}", self.mantissa)
        } else {
            write!(f, "{}*2^{}", self.mantissa, self.exponent)
        }
    }
}

// ----- Exact vectors: the witnesses are built from these. ---------------------------

/// The primitive wrench of an edge about the coordinate origin, exactly.
pub fn wrench(edge: ConeEdge<'_>) -> [Dyadic; 3] {
    polynomials::wrench::<Dyadic>(edge)
}

/// `det[a; b; c]` of exact 3-vectors.
pub fn det3(a: &[Dyadic; 3], b: &[Dyadic; 3], c: &[Dyadic; 3]) -> Dyadic {
    polynomials::det3(a, b, c)
}

/// The dot product `a . b` of exact 3-vectors.
pub fn dot3(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> Dyadic {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

/// The cross product `a x b` of exact 3-vectors.
pub fn cross3(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> [Dyadic; 3] {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_f64_is_exact_on_extremes() {
        for x in [
            5e-324,
            -5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            -f64::MAX,
            1.0,
            0.1,
            -3.75,
            2.225_073_858_507_201e-308,
        ] {
            let d = Dyadic::from_f64(x).unwrap();
            assert_eq!(d.to_f64(), x, "round trip of {x:e}");
        }
        assert_eq!(Dyadic::from_f64(-0.0).unwrap(), Dyadic::ZERO);
        assert!(Dyadic::from_f64(f64::NAN).is_none());
        assert!(Dyadic::from_f64(f64::INFINITY).is_none());
    }

    #[test]
    fn arithmetic_does_not_round() {
        // (2^-1074 + 2^1023) - 2^1023 is exactly 2^-1074, which f64 loses.
        let tiny = Dyadic::leaf(5e-324);
        let huge = Dyadic::leaf(2f64.powi(1023));
        let back = tiny.add(&huge).sub(&huge);
        assert_eq!(back, tiny);
        assert_eq!(back.sign(), Sign::Positive);
        // 0.1 * 0.1 - 0.01 is not zero exactly.
        let p = Dyadic::leaf(0.1)
            .mul(&Dyadic::leaf(0.1))
            .sub(&Dyadic::leaf(0.01));
        assert_ne!(p.sign(), Sign::Zero);
    }
}
