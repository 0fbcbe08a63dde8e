//! The floating-point filter: an `f64` evaluation that knows its own error bound, and a
//! second one that knows whether it rounded at all.
//!
//! # The bound
//!
//! A polynomial is evaluated as an expression tree of `+`, `-` and `*` on the raw inputs.
//! Alongside the value `v` the filter evaluates the *magnitude* `m`: the same tree on the
//! absolute values of the leaves with every `-` replaced by `+`. If no operation
//! underflows or overflows, each operation rounds with a relative error of at most
//! `u = 2^-53`, and expanding the tree into monomials shows that each monomial picks up at
//! most `k` rounding factors, where `k` counts the rounded operations a monomial passes
//! through: a leaf has none, a sum or difference has one more than the larger count of its
//! operands (each monomial comes from one of them), and a product has one more than the
//! two counts *added* (each monomial is a product of one from each side, and brings the
//! factors of both). Hence (Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd
//! ed., Lemma 3.1 and section 3.1; the same argument as Shewchuk's static filters in
//! *Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates*,
//! 1997):
//!
//! ```text
//! |v_computed - v_exact| <= gamma_k * m_exact,   gamma_k = k u / (1 - k u),
//! m_exact <= m_computed / (1 - u)^k.
//! ```
//!
//! So `|v| > (k + 1) u m` (the product rounded too) certifies the sign, since
//! `(k + 1)(1 - u)(1 - k u)(1 - u)^k >= k` for every `k` up to far beyond the
//! [`MAX_CERTIFIED_ROUNDINGS`] accepted here, and `v = m = 0` certifies an exact zero (every
//! monomial is zero). Anything else is left to exact arithmetic. For the predicates here:
//! an edge component has `k = 2`, a moment `4` (`5` about an origin other than the
//! coordinate origin), a wrench determinant `13`, and [`super::dual_turn`] `21`.
//!
//! # Underflow and overflow
//!
//! The rounding model fails when a product underflows. The filter therefore accepts only
//! leaves that are zero or have magnitude in `[2^-64, 2^64]`: a nonzero float of magnitude
//! at least `2^-j` is a multiple of `2^-(j+52)`, so tracing the deepest predicate here (a
//! 3x3 determinant of wrenches, degree 7) shows every nonzero intermediate stays above
//! `2^-900`, and every magnitude below `2^450`. A leaf outside that range marks the whole
//! evaluation as uncertain and the exact path decides. Polynomials of higher degree (the
//! degree-10 [`super::dual_turn`]) can reach `2^-1160` that way, so a product that comes out
//! at or below the smallest normal number from nonzero factors also marks the evaluation
//! uncertain ("at": an exact product just below it rounds up to it, with a relative error
//! of `1 / (2^53 - 1)`, above `u`). (Sums and differences never lose accuracy to
//! underflow: a subnormal sum of floats is exact.) Magnitudes stay below `2^700` for
//! degree 10.
//!
//! # What each stage is proved for
//!
//! * [`Bounded`]: leaves zero or of magnitude in `[2^-64, 2^64)`, any tree of `+`, `-`, `*`
//!   with at most 64 roundings on a path (every predicate here has at most 21), every
//!   product's computed value above the smallest normal number or an exact zero, every
//!   magnitude finite. Outside that it declines (poisoned), whatever the degree.
//! * [`Unrounded`]: any finite leaves and any degree. A sum is exact when TwoSum's error
//!   term is zero (in the subnormal range too); a product when its factors' odd
//!   significands fit in 53 bits and its computed value is finite and above the smallest
//!   normal number (or a factor is an exact zero). Anything else declines.
//! * `DoubleDouble` (the `double` module): any finite leaves and any tree, with its own
//!   bound of `2 (k + 1) 2^-103 m`; it declines when a product of high parts falls at or
//!   below `2^-969` (where Dekker's error term can underflow) or a factor could overflow
//!   Veltkamp's split. Run only where `Bounded` was not poisoned; the proof is in that
//!   module.
//! * `ByPowers` (the `by_powers` module): any finite leaves, split into at most
//!   `MAX_TERMS` powers of `2^128` per value; each coefficient is one of the two stages
//!   above on leaves scaled into `[2^-64, 2^64)`, so their ranges apply to the scaled
//!   leaves.
//! * `Dyadic`: exact on every finite input; the stage that never declines.

//!
//! # Exact zeros
//!
//! The bound can never certify a zero that comes from cancellation (`1 * 1 - 1 * 1`), and
//! such zeros are what exactly degenerate grasps on integer grids are made of. So when the
//! bound cannot decide, [`Unrounded`] evaluates the polynomial once more in `f64`, checking
//! each operation for exactness: a sum by the error term of Knuth's TwoSum, a product by
//! the significant bits of its factors (at most 53 together, and a result above the
//! smallest normal number). If no
//! operation rounded, the computed value *is* the exact value and its sign is the answer.
//! Only when something rounded do the big integers decide.

use super::vocabulary::{Ring, Sign};

/// Largest exponent magnitude of a leaf the filter accepts.
const LEAF_EXPONENT_LIMIT: i32 = 64;
/// Rounding count marking an evaluation the filter must not decide.
const POISONED: u32 = 1 << 20;
/// Largest rounding count the filter certifies: well inside the proof above (and far above
/// the predicates' counts).
const MAX_CERTIFIED_ROUNDINGS: u32 = 64;
/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;

/// An `f64` value with its magnitude and the rounding count `k` of the tree that produced
/// it (see the module docs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bounded {
    value: f64,
    magnitude: f64,
    roundings: u32,
}

impl Bounded {
    /// A value, its magnitude and its rounding count, as computed elsewhere by the module's
    /// rules (a hand-written tree: the caller proves the count and the range).
    #[inline]
    pub(crate) fn from_parts(value: f64, magnitude: f64, roundings: u32) -> Bounded {
        Bounded {
            value,
            magnitude,
            roundings,
        }
    }

    /// An evaluation the filter does not cover (a leaf out of range).
    #[inline]
    pub(crate) fn poisoned() -> Bounded {
        Bounded {
            value: 0.0,
            magnitude: 0.0,
            roundings: POISONED,
        }
    }

    /// The sign of the exact value, if the error bound certifies it.
    #[inline]
    pub(crate) fn certified_sign(self) -> Option<Sign> {
        if !self.is_certifiable() {
            return None;
        }
        sign_if_certified(self.value, self.magnitude, threshold(self.roundings))
    }

    /// The computed value (rounded; meaningful only with its bound).
    #[inline]
    pub(crate) fn value(self) -> f64 {
        self.value
    }

    /// The computed magnitude: the tree on absolute values, every `-` a `+`.
    #[inline]
    pub(crate) fn magnitude(self) -> f64 {
        self.magnitude
    }

    /// `(k + 1) u m`: a certified value lies farther than this from zero.
    #[inline]
    pub(crate) fn error_bound(self) -> f64 {
        threshold(self.roundings) * self.magnitude
    }

    /// Whether the error analysis covers this evaluation at all (no leaf out of range, no
    /// underflow, a rounding count within the proof).
    #[inline]
    pub(crate) fn is_certifiable(self) -> bool {
        self.roundings <= MAX_CERTIFIED_ROUNDINGS && self.magnitude.is_finite()
    }

    /// A leaf out of range or an underflow, rather than cancellation, stopped the filter:
    /// the case `super::by_powers::ByPowers` is for.
    #[inline]
    pub(crate) fn is_poisoned(self) -> bool {
        self.roundings >= POISONED
    }

    /// The rounding count `k` of the evaluation.
    #[cfg(test)]
    pub(crate) fn roundings(self) -> u32 {
        self.roundings
    }
}

#[inline]
pub(crate) fn leaf_in_range(x: f64) -> bool {
    (x == 0.0) | nonzero_in_range(x)
}

/// [`in_range`] without zero: `|x|` in `[LEAF_MIN, LEAF_BOUND)`.
#[inline]
pub(crate) fn nonzero_in_range(x: f64) -> bool {
    // By the biased exponent: |x| in [2^-64, 2^64) is exponent field 1023-64 ..= 1023+63.
    // (A slightly smaller range than the analysis allows, and one comparison cheaper.)
    let biased = (x.to_bits() >> 52) & 0x7ff;
    biased.wrapping_sub(1023 - LEAF_EXPONENT_LIMIT as u64) < 2 * LEAF_EXPONENT_LIMIT as u64
}

/// Whether the computed product `p = a * b` may have lost accuracy to underflow, which
/// poisons a filtered evaluation (module docs). `<=`, not `<`: an exact product just below
/// the smallest normal number can round up to it, with a relative error above `u`; one
/// that rounds to more is normal and obeys the model (rounding is monotone).
#[inline]
pub(crate) fn product_underflows(p: f64, a: f64, b: f64) -> bool {
    (p.abs() <= f64::MIN_POSITIVE) & (a != 0.0) & (b != 0.0)
}

impl Ring for Bounded {
    #[inline]
    fn leaf(x: f64) -> Self {
        Bounded {
            value: x,
            magnitude: x.abs(),
            roundings: if leaf_in_range(x) { 0 } else { POISONED },
        }
    }

    #[inline]
    fn add(&self, o: &Self) -> Self {
        Bounded {
            value: self.value + o.value,
            magnitude: self.magnitude + o.magnitude,
            roundings: self.roundings.max(o.roundings).saturating_add(1),
        }
    }

    #[inline]
    fn sub(&self, o: &Self) -> Self {
        Bounded {
            value: self.value - o.value,
            magnitude: self.magnitude + o.magnitude,
            roundings: self.roundings.max(o.roundings).saturating_add(1),
        }
    }

    #[inline]
    fn neg(&self) -> Self {
        Bounded {
            value: -self.value,
            ..*self
        }
    }

    #[inline]
    fn mul(&self, o: &Self) -> Self {
        let value = self.value * o.value;
        let underflow = product_underflows(value, self.value, o.value);
        Bounded {
            value,
            magnitude: self.magnitude * o.magnitude,
            roundings: if underflow {
                POISONED
            } else {
                self.roundings.saturating_add(o.roundings).saturating_add(1)
            },
        }
    }
}

/// An `f64` evaluation that records whether any operation rounded (see the module docs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Unrounded {
    value: f64,
    exact: bool,
}

impl Unrounded {
    /// The sign of the value, if no operation rounded.
    #[inline]
    pub(crate) fn exact_sign(self) -> Option<Sign> {
        let sign = if self.value > 0.0 {
            Sign::Positive
        } else if self.value < 0.0 {
            Sign::Negative
        } else {
            Sign::Zero
        };
        self.exact.then_some(sign)
    }

    /// The computed value (exact when [`Unrounded::exact_sign`] is `Some`).
    #[inline]
    pub(crate) fn value(self) -> f64 {
        self.value
    }
}

/// The significand of a finite `x` with its trailing zeros removed (odd, or zero).
#[inline]
fn odd_significand(x: f64) -> u64 {
    let bits = x.to_bits();
    let fraction = bits & ((1u64 << 52) - 1);
    let m = if (bits >> 52) & 0x7ff == 0 {
        fraction
    } else {
        fraction | (1u64 << 52)
    };
    m >> m.trailing_zeros().min(63)
}

/// The number of bits from the highest to the lowest set bit of the significand.
#[cfg(test)]
fn significant_bits(x: f64) -> u32 {
    64 - odd_significand(x).leading_zeros()
}

/// Whether the exact product of the significands of `a` and `b` fits in 53 bits: the
/// product of their odd parts, in integers (a power of two multiplies exactly).
#[inline]
fn product_fits(a: f64, b: f64) -> bool {
    let p = u128::from(odd_significand(a)) * u128::from(odd_significand(b));
    p < (1u128 << 53)
}

/// Whether `a + b` rounded to `s` is exact: Knuth's TwoSum error term is zero.
#[inline]
fn sum_is_exact(a: f64, b: f64, s: f64) -> bool {
    let b_virtual = s - a;
    let a_virtual = s - b_virtual;
    s.is_finite() && (a - a_virtual) + (b - b_virtual) == 0.0
}

impl Ring for Unrounded {
    #[inline]
    fn leaf(x: f64) -> Self {
        Unrounded {
            value: x,
            exact: x.is_finite(),
        }
    }

    #[inline]
    fn add(&self, o: &Self) -> Self {
        let value = self.value + o.value;
        Unrounded {
            value,
            exact: self.exact && o.exact && sum_is_exact(self.value, o.value, value),
        }
    }

    #[inline]
    fn sub(&self, o: &Self) -> Self {
        let value = self.value - o.value;
        Unrounded {
            value,
            exact: self.exact && o.exact && sum_is_exact(self.value, -o.value, value),
        }
    }

    #[inline]
    fn neg(&self) -> Self {
        Unrounded {
            value: -self.value,
            exact: self.exact,
        }
    }

    #[inline]
    fn mul(&self, o: &Self) -> Self {
        // An exact zero times anything is an exact zero, however the other factor rounded
        // (coincident contacts: `(c - c) x e` with an edge that rounded).
        if (self.exact && self.value == 0.0) || (o.exact && o.value == 0.0) {
            return Unrounded {
                value: 0.0,
                exact: true,
            };
        }
        let value = self.value * o.value;
        // A product of odd significands that fits in 53 bits is held exactly when the
        // exact product is a finite normal number. A computed product above the smallest
        // normal number proves that (rounding is monotone); one equal to it does not, since
        // an exact product just below it can round up to it.
        let fits = product_fits(self.value, o.value)
            && value.is_finite()
            && value.abs() > f64::MIN_POSITIVE;
        Unrounded {
            value,
            exact: self.exact && o.exact && fits,
        }
    }
}

/// Whether the filter's error analysis covers a leaf (see the module docs).
#[inline]
pub(crate) fn in_range(x: f64) -> bool {
    leaf_in_range(x)
}

/// The nonzero leaves [`in_range`] accepts are those of magnitude in
/// `[LEAF_MIN, LEAF_BOUND)`.
pub(crate) const LEAF_MIN: f64 = f64::from_bits(((1023 - LEAF_EXPONENT_LIMIT) as u64) << 52);
/// See [`LEAF_MIN`].
pub(crate) const LEAF_BOUND: f64 = f64::from_bits(((1023 + LEAF_EXPONENT_LIMIT) as u64) << 52);

/// [`in_range`] in both lanes at once, as a comparison mask (all bits set: in range), by
/// four vector comparisons instead of the integer test on each value.
#[inline(always)]
pub(crate) fn in_range_lanes(v: ::wide::f64x2) -> ::wide::f64x2 {
    nonzero_in_range_lanes(v) | v.simd_eq(::wide::f64x2::ZERO)
}

/// [`nonzero_in_range`] in both lanes at once, as [`in_range_lanes`].
#[inline(always)]
pub(crate) fn nonzero_in_range_lanes(v: ::wide::f64x2) -> ::wide::f64x2 {
    use ::wide::f64x2;
    let m = v.abs();
    m.simd_ge(f64x2::splat(LEAF_MIN)) & m.simd_lt(f64x2::splat(LEAF_BOUND))
}

/// `2^-e` for the binary exponent `e` of a positive normal `x` (so `x * 2^-e` lies in
/// `[1, 2)`), `1` for zero, `None` for a subnormal or non-finite `x`.
#[inline]
pub(crate) fn inverse_power_of_two(x: f64) -> Option<f64> {
    if x == 0.0 {
        return Some(1.0);
    }
    let biased = ((x.to_bits() >> 52) & 0x7ff) as i64;
    if biased == 0 || biased == 0x7ff {
        return None;
    }
    // 2^-(biased - 1023), built from its bits; in range because 1 <= biased <= 2046.
    let e = 1023 - (biased - 1023);
    (1..=2046)
        .contains(&e)
        .then(|| f64::from_bits((e as u64) << 52))
}

/// Whether a rounding count lies within the proof (for the double-double stage too).
#[inline]
pub(crate) fn threshold_rounding_count(roundings: u32) -> bool {
    roundings <= MAX_CERTIFIED_ROUNDINGS
}

/// `(k + 1) u`: the certified-sign threshold factor for a tree of rounding count `k`.
#[inline]
pub(crate) const fn threshold(roundings: u32) -> f64 {
    (roundings as f64 + 1.0) * U
}

/// Sign of `value` if `|value| > factor * magnitude` certifies it (or both are zero).
#[inline]
pub(crate) fn sign_if_certified(value: f64, magnitude: f64, factor: f64) -> Option<Sign> {
    let bound = factor * magnitude;
    if value > bound {
        Some(Sign::Positive)
    } else if value < -bound {
        Some(Sign::Negative)
    } else if magnitude == 0.0 {
        Some(Sign::Zero)
    } else {
        None
    }
}

// ----- Pieces the hand-written filters share (`FilteredEdges`, the three-finger kernel). --

/// A 3x3 determinant by cofactors along the first row, in `f64`, with the same tree on the
/// magnitudes: the filter's value and magnitude for rows `v` of magnitudes `m`.
#[inline]
pub(crate) fn det3_with_magnitude(v: [&[f64; 3]; 3], m: [&[f64; 3]; 3]) -> (f64, f64) {
    let [a, b, c] = v;
    let value = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0]);
    let [a, b, c] = m;
    let magnitude = a[0] * (b[1] * c[2] + b[2] * c[1])
        + a[1] * (b[0] * c[2] + b[2] * c[0])
        + a[2] * (b[0] * c[1] + b[1] * c[0]);
    (value, magnitude)
}

/// The two edge wrenches `(ex, ey, x ey - y ex)` of a contact `[x, y, nx, ny, mu]` and their
/// common magnitudes: the expression trees of [`super::moment_sign`] and
/// [`super::wrench_orientation`] (`x`, `y` taken as leaves: coordinates, or differences of
/// them from an origin, each carrying its one rounding).
#[inline]
pub(crate) fn edge_wrenches(&[x, y, nx, ny, mu]: &[f64; 5]) -> ([[f64; 3]; 2], [f64; 3]) {
    let (t1, t2) = (mu * ny, mu * nx);
    let (mx, my) = (nx.abs() + t1.abs(), ny.abs() + t2.abs());
    let wrench = |ex: f64, ey: f64| [ex, ey, x * ey - y * ex];
    (
        [wrench(nx - t1, ny + t2), wrench(nx + t1, ny - t2)],
        [mx, my, x.abs() * my + y.abs() * mx],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `(2 - 2^-52) * 2^-1023`, exactly `(2^53 - 1) 2^-1075`: just below the smallest normal
    /// number, an odd multiple of half the subnormal spacing, so a tie that rounds to
    /// exactly `f64::MIN_POSITIVE`. Both factors' odd significands fit in 53 bits together.
    fn the_tie() -> (f64, f64) {
        let (a, b) = (2.0 - f64::EPSILON, 2f64.powi(-1023));
        assert_eq!(
            a * b,
            f64::MIN_POSITIVE,
            "the product rounds up to the smallest normal"
        );
        (a, b)
    }

    /// The tie must not pass as exact: if it did, subtracting `MIN_POSITIVE` would "prove"
    /// a zero that is really `-2^-1075`.
    #[test]
    fn unrounded_refuses_a_product_that_rounds_up_to_the_smallest_normal() {
        let (a, b) = the_tie();
        let p = Unrounded::leaf(a).mul(&Unrounded::leaf(b));
        assert_eq!(p.exact_sign(), None);
        let d = p.sub(&Unrounded::leaf(f64::MIN_POSITIVE));
        assert_eq!(d.exact_sign(), None);
        // Just above the boundary, a product of fitting significands is exact as before.
        let q = Unrounded::leaf(1.5).mul(&Unrounded::leaf(2f64.powi(-1021)));
        assert_eq!(
            (q.value(), q.exact_sign()),
            (1.5 * 2f64.powi(-1021), Some(Sign::Positive))
        );
    }

    /// The bounded filter reaches the same tie only through products of in-range leaves
    /// (degree 18 here): its underflow guard must poison it, since that rounding is a
    /// relative error of `1 / (2^53 - 1)`, above the `u` the analysis assumes.
    #[test]
    fn bounded_poisons_a_product_that_rounds_up_to_the_smallest_normal() {
        let product = |last: f64| {
            let mut factors = vec![2f64.powi(-63); 16];
            factors.extend([2.0 - f64::EPSILON, last]);
            assert!(factors.iter().all(|&x| in_range(x)));
            factors
                .iter()
                .fold(Bounded::leaf(1.0), |acc, &x| acc.mul(&Bounded::leaf(x)))
        };
        // Every partial product is normal until the last, the tie.
        let p = product(2f64.powi(-15));
        assert_eq!(p.value(), f64::MIN_POSITIVE);
        assert!(p.is_poisoned() && p.certified_sign().is_none());
        // With a last factor twice as large the exact product is normal: certified.
        let q = product(2f64.powi(-14));
        assert!(!q.is_poisoned() && q.certified_sign() == Some(Sign::Positive));
    }

    #[test]
    fn the_lane_range_tests_are_the_scalar_ones() {
        assert_eq!((LEAF_MIN, LEAF_BOUND), (2f64.powi(-64), 2f64.powi(64)));
        let values = [
            0.0,
            -0.0,
            LEAF_MIN,
            LEAF_MIN.next_down(),
            LEAF_BOUND,
            LEAF_BOUND.next_down(),
            -LEAF_BOUND.next_down(),
            1.0,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
        ];
        for &x in &values {
            for &y in &values {
                let lanes = in_range_lanes(::wide::f64x2::new([x, y])).to_bitmask();
                let one_by_one = u32::from(in_range(x)) | u32::from(in_range(y)) << 1;
                assert_eq!(lanes, one_by_one, "{x:e} {y:e}");
                let lanes = nonzero_in_range_lanes(::wide::f64x2::new([x, y])).to_bitmask();
                let one_by_one =
                    u32::from(nonzero_in_range(x)) | u32::from(nonzero_in_range(y)) << 1;
                assert_eq!(lanes, one_by_one, "{x:e} {y:e}");
                assert_eq!(nonzero_in_range(x), in_range(x) && x != 0.0, "{x:e}");
            }
        }
    }

    #[test]
    fn certifies_clear_signs_and_exact_zeros() {
        let a = Bounded::leaf(3.0)
            .mul(&Bounded::leaf(2.0))
            .sub(&Bounded::leaf(5.0));
        assert_eq!(a.certified_sign(), Some(Sign::Positive));
        let z = Bounded::leaf(0.0).mul(&Bounded::leaf(7.0));
        assert_eq!(z.certified_sign(), Some(Sign::Zero));
    }

    #[test]
    fn refuses_cancellation_it_cannot_bound() {
        // 0.1 * 0.1 - 0.01 is about 1.7e-19 exactly but computes as ~1.7e-18 or 0.
        let c = Bounded::leaf(0.1)
            .mul(&Bounded::leaf(0.1))
            .sub(&Bounded::leaf(0.01));
        assert_eq!(c.certified_sign(), None);
    }

    #[test]
    fn refuses_products_that_underflow() {
        // 2^-64 squared five times is 2^-2048 > 0, but value and magnitude both underflow
        // to zero: without the guard the filter would certify an exact zero.
        let mut p = Bounded::leaf(2f64.powi(-64));
        for _ in 0..5 {
            p = p.mul(&p);
        }
        assert_eq!(p.certified_sign(), None);
    }

    #[test]
    fn unrounded_certifies_cancelled_zeros_and_refuses_rounding() {
        let one = Unrounded::leaf(1.0);
        let zero = one.mul(&one).sub(&one.mul(&one));
        assert_eq!(zero.exact_sign(), Some(Sign::Zero));
        // 0.1 * 0.1 rounds (the exact product of 0.1 and 0.1 has 106 significant bits).
        let c = Unrounded::leaf(0.1)
            .mul(&Unrounded::leaf(0.1))
            .sub(&Unrounded::leaf(0.01));
        assert_eq!(c.exact_sign(), None);
        // 1 + 2^-60 rounds to 1, and the sum must say so.
        let s = Unrounded::leaf(1.0).add(&Unrounded::leaf(2f64.powi(-60)));
        assert_eq!(s.exact_sign(), None);
        // A product into the subnormal range may drop bits.
        let t = Unrounded::leaf(3.0 * 2f64.powi(-540)).mul(&Unrounded::leaf(2f64.powi(-540)));
        assert_eq!(t.exact_sign(), None);
        assert_eq!(significant_bits(5e-324), 1);
        assert_eq!(significant_bits(3.0), 2);
        // A full significand times a power of two, or times 3 when the product still fits.
        let full = 1.0 - f64::EPSILON / 2.0; // 53 ones
        let p = Unrounded::leaf(full).mul(&Unrounded::leaf(2f64.powi(400)));
        assert_eq!(p.exact_sign(), Some(Sign::Positive));
        let t = Unrounded::leaf(2f64.powi(-51) + 1.0).mul(&Unrounded::leaf(3.0));
        // (2^51 + 1) * 3 has 53 bits, though the factors have 52 and 2.
        assert_eq!(t.exact_sign(), Some(Sign::Positive));
        let r = Unrounded::leaf(full).mul(&Unrounded::leaf(3.0));
        assert_eq!(r.exact_sign(), None);
        // An exact zero absorbs a factor that rounded.
        let zero = Unrounded::leaf(0.1).sub(&Unrounded::leaf(0.1));
        assert_eq!(zero.mul(&c).exact_sign(), Some(Sign::Zero));
        assert_eq!(c.mul(&zero).exact_sign(), Some(Sign::Zero));
        assert_eq!(c.mul(&Unrounded::leaf(1.0)).exact_sign(), None);
    }

    #[test]
    fn refuses_leaves_out_of_range() {
        let t = Bounded::leaf(5e-324).mul(&Bounded::leaf(5e-324));
        assert_eq!(t.certified_sign(), None);
        let h = Bounded::leaf(1e300).mul(&Bounded::leaf(1.0));
        assert_eq!(h.certified_sign(), None);
    }
}
