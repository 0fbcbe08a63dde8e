//! The third filter stage: the polynomial in double-double arithmetic (about 106 bits)
//! with an error bound, for values too close to zero for [`super::filter::Bounded`] but
//! far from an exact zero: the grasps next to a change of verdict that minimal friction
//! asks about, where a sign would otherwise need big integers.
//!
//! # The bound
//!
//! A value is an unevaluated sum `hi + lo` with `|lo| <= u |hi|` (`u = 2^-53`), kept so by
//! ending every operation with TwoSum. With Veltkamp's split and Dekker's product (exact
//! for factors below `2^996` in magnitude, no underflow) and TwoSum (exact):
//!
//! * a sum `a + b`: TwoSum of the high parts is exact; the low parts' sum and its addition
//!   to TwoSum's error term round twice, each by `u` times at most `u (|a| + |b|)(1 + u)`;
//!   the error is at most `3.01 u^2 (|a| + |b|)`;
//! * a product `a b`: the high parts' product is exact; the two cross terms, their sum and
//!   its addition round four times, each by `u` times at most `2 u |a||b|(1 + u)`, and the
//!   dropped `lo_a lo_b` is at most `u^2 |a||b|`: the error is at most `7.01 u^2 |a||b|`.
//!
//! So every operation errs by at most `delta = 8 u^2 = 2^-103` times the magnitude of its
//! operands (`|a| + |b|` or `|a||b|`), and the argument of [`super::filter`] (Higham's
//! Lemma 3.1 on the expression tree, the same rounding count `k`) gives
//! `|v_computed - v_exact| <= gamma_k(delta) m_exact` with `m` the magnitude tree. A
//! computed `|hi| > 2 (k + 1) delta m + 2^-1050` certifies the sign: the factor 2 covers
//! `lo`, the magnitude's own `f64` rounding and `(1 - k delta)`; the constant covers low
//! parts that fall below the normal range (each such rounding errs by at most `2^-1075`,
//! and an evaluation has far fewer than `2^24` operations).
//!
//! It runs only where [`super::filter::Bounded`] was not poisoned: leaves zero or in
//! `[2^-64, 2^64)`, every product above the smallest normal number, so every high part is
//! far below `2^996` (degree 16 at most: `2^1024 / 2^28` would already be out of range for
//! the magnitude, which is checked).

use super::filter::threshold_rounding_count;
use super::vocabulary::{Ring, Sign};

/// `2^-103`: the per-operation error factor (module docs).
const DELTA: f64 = 1.0 / (1u128 << 103) as f64;
/// Absolute slack for low parts below the normal range.
const SUBNORMAL_SLACK: f64 = f64::MIN_POSITIVE / (1u64 << 28) as f64;
/// Above this magnitude Dekker's split could overflow.
const MAGNITUDE_LIMIT: f64 = 1.0e290;

#[derive(Clone, Copy, Debug)]
pub(crate) struct DoubleDouble {
    hi: f64,
    lo: f64,
    magnitude: f64,
    roundings: u32,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

impl DoubleDouble {
    /// The sign, if the bound of the module docs certifies it (an exact zero of every
    /// monomial included).
    #[inline]
    pub(crate) fn certified_sign(self) -> Option<Sign> {
        // (A NaN magnitude fails the first test too.)
        let in_range = self.magnitude < MAGNITUDE_LIMIT;
        if !in_range || !threshold_rounding_count(self.roundings) {
            return None;
        }
        let bound =
            2.0 * (f64::from(self.roundings) + 1.0) * DELTA * self.magnitude + SUBNORMAL_SLACK;
        if self.hi > bound {
            Some(Sign::Positive)
        } else if self.hi < -bound {
            Some(Sign::Negative)
        } else if self.magnitude == 0.0 {
            Some(Sign::Zero)
        } else {
            None
        }
    }
}

impl Ring for DoubleDouble {
    #[inline]
    fn leaf(x: f64) -> Self {
        DoubleDouble {
            hi: x,
            lo: 0.0,
            magnitude: x.abs(),
            roundings: 0,
        }
    }

    #[inline]
    fn add(&self, o: &Self) -> Self {
        let (s, e) = two_sum(self.hi, o.hi);
        let (hi, lo) = two_sum(s, e + (self.lo + o.lo));
        DoubleDouble {
            hi,
            lo,
            magnitude: self.magnitude + o.magnitude,
            roundings: self.roundings.max(o.roundings).saturating_add(1),
        }
    }

    #[inline]
    fn sub(&self, o: &Self) -> Self {
        self.add(&o.neg())
    }

    #[inline]
    fn neg(&self) -> Self {
        DoubleDouble {
            hi: -self.hi,
            lo: -self.lo,
            ..*self
        }
    }

    #[inline]
    fn mul(&self, o: &Self) -> Self {
        let (p, e) = two_product(self.hi, o.hi);
        let cross = self.hi * o.lo + self.lo * o.hi;
        let (hi, lo) = two_sum(p, e + cross);
        DoubleDouble {
            hi,
            lo,
            magnitude: self.magnitude * o.magnitude,
            roundings: self.roundings.saturating_add(o.roundings).saturating_add(1),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::Dyadic;
    use rand::{Rng, SeedableRng};

    /// Sums of products that cancel to near zero (a product minus a rounded copy of it,
    /// plus a tiny term): every certified sign is the exact one, and most are certified
    /// where the plain bound gives up.
    #[test]
    fn certified_signs_are_exact_and_reach_past_the_f64_filter() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let (mut certified, mut f64_certified, mut total) = (0, 0, 0);
        for _ in 0..20_000 {
            let (a, b): (f64, f64) = (rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0));
            let (c, d): (f64, f64) = (rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0));
            let p = a * b; // rounded: a b - p is the tiny rounding error of the product
            let tiny =
                f64::from(rng.random_range(-3i8..=3)) * 2f64.powi(rng.random_range(-120..-50));
            // a b - p + tiny + c d - c d: degree 2, cancelling to near zero.
            let leaves = [a, b, p, tiny, c, d];
            fn eval<T: Ring>(l: &[f64; 6]) -> T {
                let [a, b, p, tiny, c, d] = l.map(T::leaf);
                a.mul(&b).sub(&p).add(&tiny).add(&c.mul(&d)).sub(&c.mul(&d))
            }
            let exact = eval::<Dyadic>(&leaves).sign();
            if let Some(s) = eval::<DoubleDouble>(&leaves).certified_sign() {
                assert_eq!(s, exact, "{leaves:?}");
                certified += 1;
            }
            f64_certified += usize::from(
                eval::<crate::predicates::filter::Bounded>(&leaves)
                    .certified_sign()
                    .is_some(),
            );
            total += 1;
        }
        assert!(certified > total * 3 / 4, "{certified} of {total}");
        assert!(f64_certified < total / 4, "{f64_certified} of {total}");
    }
}
