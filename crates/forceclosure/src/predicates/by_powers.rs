//! The filter again, for inputs whose exponents lie far apart.
//!
//! A friction coefficient of `2.5e-323` beside normals of length one is valid input, but
//! the filter of the `filter` module refuses it (a leaf below `2^-64`), and `f64` rounds
//! the edge `n + mu perp(n)` to `n`, so every sign used to need big integers spanning
//! 1,100 bits. Yet such a polynomial is a short sum of *well-scaled* parts: write each leaf
//! as `r * B^-j` with `B = 2^128` and `r` in `[2^-64, 2^64)` (an exact power-of-two
//! scaling), and the polynomial becomes `sum_j P_j B^-j`, where each coefficient `P_j` is a
//! polynomial in the scaled leaves `r` alone. [`ByPowers`] evaluates the coefficients in any
//! ring of the filter (each one is an ordinary filtered evaluation, with the filter's own
//! error analysis), and [`ByPowers::sign`] decides the sum when its first coefficient that is
//! not exactly zero outweighs everything after it: the later coefficients are scaled down
//! by at least `2^-128` each, so this holds except when the leading coefficient itself
//! nearly cancels.
//!
//! Exactly degenerate grasps with tiny friction (integer contacts, `mu = 2^-1070`) are the
//! case this is for: the `mu`-free coefficient cancels to an exact zero, which
//! `ByPowers<Unrounded>` proves, and the next one decides. When a coefficient does not fit
//! ([`MAX_TERMS`] different powers of `B`) or cannot be certified, the evaluation says so
//! and big integers decide.

use super::filter::{Bounded, Unrounded};
use super::vocabulary::{Ring, Sign};
use arrayvec::ArrayVec;

/// Most distinct powers of `B = 2^128` one value may hold. A degree-10 polynomial of
/// leaves in two scales (normals and a tiny `mu`) needs five.
pub(crate) const MAX_TERMS: usize = 5;
/// `log2 B`.
const BLOCK_BITS: i32 = 128;

/// A coefficient ring `ByPowers` can decide a sign from: it must tell a proven zero, a proven
/// sign with a lower bound on the exact magnitude, and an upper bound on the magnitude.
pub(crate) trait Coefficient: Ring + Copy {
    /// `false` when the evaluation lost its guarantee (a leaf out of range, an underflow,
    /// a rounding where none is allowed).
    fn usable(&self) -> bool;
    /// The exact value is zero.
    fn is_zero(&self) -> bool;
    /// The exact value's sign and a positive lower bound on its magnitude, if provable.
    fn sign_and_lower_bound(&self) -> Option<(Sign, f64)>;
    /// An upper bound on the exact value's magnitude.
    fn upper_bound(&self) -> f64;
}

impl Coefficient for Bounded {
    fn usable(&self) -> bool {
        self.is_certifiable()
    }
    fn is_zero(&self) -> bool {
        self.magnitude() == 0.0
    }
    fn sign_and_lower_bound(&self) -> Option<(Sign, f64)> {
        let s = self.certified_sign().filter(|&s| s != Sign::Zero)?;
        // The certified bound doubled: |exact - value| is below it with room to spare,
        // and |value| <= magnitude, so this rounds to a true lower bound.
        let low = self.value().abs() - 2.0 * self.error_bound();
        (low > 0.0).then_some((s, low))
    }
    fn upper_bound(&self) -> f64 {
        // |exact| <= exact magnitude <= computed magnitude / (1 - u)^k.
        2.0 * self.magnitude()
    }
}

impl Coefficient for Unrounded {
    fn usable(&self) -> bool {
        self.exact_sign().is_some()
    }
    fn is_zero(&self) -> bool {
        self.value() == 0.0
    }
    fn sign_and_lower_bound(&self) -> Option<(Sign, f64)> {
        let s = self.exact_sign().filter(|&s| s != Sign::Zero)?;
        Some((s, self.value().abs()))
    }
    fn upper_bound(&self) -> f64 {
        self.value().abs()
    }
}

/// `sum_j c_j 2^(-128 p_j)` over its terms `(p_j, c_j)`, by increasing power (decreasing
/// scale); see the module docs. The terms live inline (`arrayvec`), so a value costs no
/// allocation and an empty slot costs nothing to make.
#[derive(Clone, Debug)]
pub(crate) struct ByPowers<R> {
    terms: ArrayVec<(i32, R), MAX_TERMS>,
    /// A leaf was not finite or a result needed more than [`MAX_TERMS`] powers.
    failed: bool,
}

/// `2^k` for `|k| <= 1022`, from its bits.
#[inline]
fn pow2(k: i32) -> f64 {
    debug_assert!(k.abs() <= 1022);
    f64::from_bits(((1023 + k) as u64) << 52)
}

/// `floor(log2 |x|)` for a finite nonzero `x`, subnormals included.
#[inline]
fn exponent(x: f64) -> i32 {
    let bits = x.to_bits() & !(1u64 << 63);
    let biased = (bits >> 52) as i32;
    if biased == 0 {
        -1011 - bits.leading_zeros() as i32 // -1074 + (63 - leading zeros)
    } else {
        biased - 1023
    }
}

impl<R: Coefficient> ByPowers<R> {
    #[inline]
    fn zero() -> Self {
        ByPowers {
            terms: ArrayVec::new(),
            failed: false,
        }
    }

    /// One term: the common case of leaves in the plain filter's range.
    #[inline]
    fn single(power: i32, c: R) -> Self {
        let mut w = Self::zero();
        w.terms.push((power, c));
        w
    }

    /// The power of a lone term, if this is one.
    #[inline]
    fn lone_power(&self) -> Option<i32> {
        match (self.terms.as_slice(), self.failed) {
            ([(p, _)], false) => Some(*p),
            _ => None,
        }
    }

    fn failed() -> Self {
        ByPowers {
            failed: true,
            ..Self::zero()
        }
    }

    /// Appends a term of a higher power than any so far; fails when full.
    #[inline]
    fn push(&mut self, power: i32, c: R) {
        self.failed |= self.terms.try_push((power, c)).is_err();
    }

    /// The merge of two sorted term lists, combining equal powers with `op`.
    #[inline]
    fn merge(&self, o: &Self, op: impl Fn(&R, &R) -> R, negate: impl Fn(&R) -> R) -> Self {
        match (self.lone_power(), o.lone_power()) {
            (Some(p), Some(q)) if p == q => {
                return Self::single(p, op(&self.terms[0].1, &o.terms[0].1));
            }
            _ if self.failed || o.failed => return Self::failed(),
            _ => {}
        }
        let (a, b) = (self.terms.as_slice(), o.terms.as_slice());
        let (mut i, mut k) = (0, 0);
        let mut out = Self::zero();
        while i < a.len() || k < b.len() {
            if k == b.len() || (i < a.len() && a[i].0 < b[k].0) {
                out.push(a[i].0, a[i].1);
                i += 1;
            } else if i == a.len() || b[k].0 < a[i].0 {
                out.push(b[k].0, negate(&b[k].1));
                k += 1;
            } else {
                out.push(a[i].0, op(&a[i].1, &b[k].1));
                i += 1;
                k += 1;
            }
        }
        out
    }

    /// The sign of the exact value, when the leading coefficient that is not exactly zero
    /// provably outweighs all later ones; `None` leaves it to big integers.
    pub(crate) fn sign(&self) -> Option<Sign> {
        if self.failed || !self.terms.iter().all(|(_, c)| c.usable()) {
            return None;
        }
        let mut rest = self.terms.iter().skip_while(|(_, c)| c.is_zero());
        let Some(&(lead_power, lead)) = rest.next() else {
            return Some(Sign::Zero);
        };
        let (sign, low) = lead.sign_and_lower_bound()?;
        let mut tail = 0.0;
        for (power, c) in rest {
            tail += scaled_upper_bound(c.upper_bound(), BLOCK_BITS * (power - lead_power));
        }
        // The factor 2 covers the few roundings of `tail` (each term is already an upper
        // bound; a sum of at most four rounds by far less than a factor 2).
        (low > 2.0 * tail).then_some(sign)
    }
}

/// An upper bound on `x * 2^-k` for `x >= 0`, `k > 0`, safe from underflow.
fn scaled_upper_bound(mut x: f64, mut k: i32) -> f64 {
    while k > 0 {
        let step = k.min(1000);
        x *= pow2(-step);
        k -= step;
    }
    // Each step is exact unless the result is subnormal, and then off by less than
    // 2^-1074; the later steps only shrink that error.
    x + f64::MIN_POSITIVE
}

impl<R: Coefficient> Ring for ByPowers<R> {
    #[inline]
    fn leaf(x: f64) -> Self {
        if x == 0.0 {
            return Self::zero();
        }
        if !x.is_finite() {
            return Self::failed();
        }
        if super::filter::in_range(x) {
            return Self::single(0, R::leaf(x));
        }
        let power = (63 - exponent(x)).div_euclid(BLOCK_BITS);
        // Two exact power-of-two scalings (`2^(128 power)` alone may be out of range).
        let half = pow2(64 * power);
        let r = x * half * half;
        Self::single(power, R::leaf(r))
    }

    #[inline]
    fn add(&self, o: &Self) -> Self {
        self.merge(o, R::add, |c| *c)
    }

    #[inline]
    fn sub(&self, o: &Self) -> Self {
        self.merge(o, R::sub, R::neg)
    }

    fn neg(&self) -> Self {
        let mut out = self.clone();
        for t in &mut out.terms {
            t.1 = t.1.neg();
        }
        out
    }

    #[inline]
    fn mul(&self, o: &Self) -> Self {
        if let (Some(p), Some(q)) = (self.lone_power(), o.lone_power()) {
            return Self::single(p + q, self.terms[0].1.mul(&o.terms[0].1));
        }
        if self.failed || o.failed {
            return Self::failed();
        }
        // One term times many: the powers shift, their order stays.
        let scale = |one: &Self, many: &Self| {
            let (p, c) = one.terms[0];
            let mut out = Self::zero();
            for &(q, d) in &many.terms {
                out.terms.push((p + q, c.mul(&d)));
            }
            out
        };
        match (self.terms.len(), o.terms.len()) {
            (0, _) | (_, 0) => return Self::zero(),
            (1, _) => return scale(self, o),
            (_, 1) => return scale(o, self),
            _ => {}
        }
        let mut out = Self::zero();
        for &(pa, a) in &self.terms {
            for &(pb, b) in &o.terms {
                let (power, c) = (pa + pb, a.mul(&b));
                let at = out.terms.partition_point(|t| t.0 < power);
                if at < out.terms.len() && out.terms[at].0 == power {
                    out.terms[at].1 = out.terms[at].1.add(&c);
                } else if out.terms.is_full() {
                    return Self::failed();
                } else {
                    out.terms.insert(at, (power, c));
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::Dyadic;
    use proptest::prelude::*;

    #[test]
    fn leaves_split_exactly() {
        for x in [
            1.0,
            -3.5,
            2.5e-323,
            5e-324,
            -1e-300,
            1e300,
            f64::MAX,
            2f64.powi(-64),
        ] {
            let w = ByPowers::<Unrounded>::leaf(x);
            assert_eq!(w.terms.len(), 1, "one term for {x}");
            let (power, c) = w.terms[0];
            let r = c.value();
            assert!(
                (2f64.powi(-64)..2f64.powi(64)).contains(&r.abs()),
                "{x} -> {r}"
            );
            let back = Dyadic::from_f64(r).unwrap();
            let exact = Dyadic::from_f64(x).unwrap();
            assert_eq!(back.mantissa(), exact.mantissa());
            assert_eq!(back.exponent() - 128 * i64::from(power), exact.exponent());
        }
        assert_eq!(exponent(5e-324), -1074);
        assert_eq!(exponent(f64::MIN_POSITIVE), -1022);
        assert_eq!(exponent(-3.0), 1);
    }

    #[test]
    fn tiny_friction_against_an_exact_zero() {
        // (1 + mu)(1 - mu) - 1 = -mu^2 with mu = 2^-1070: f64 computes exactly zero.
        fn poly<T: Ring>() -> T {
            let (one, mu) = (T::leaf(1.0), T::leaf(2f64.powi(-1070)));
            one.add(&mu).mul(&one.sub(&mu)).sub(&one)
        }
        assert_eq!(poly::<ByPowers<Unrounded>>().sign(), Some(Sign::Negative));
        assert_eq!(poly::<ByPowers<Bounded>>().sign(), None); // the cancelled zero needs proof
        assert_eq!(poly::<Dyadic>().sign(), Sign::Negative);
    }

    /// A random expression tree over leaves of wildly different exponents, evaluated in
    /// any ring.
    #[derive(Clone, Debug)]
    enum Tree {
        Leaf(f64),
        Add(Box<Tree>, Box<Tree>),
        Sub(Box<Tree>, Box<Tree>),
        Mul(Box<Tree>, Box<Tree>),
    }

    impl Tree {
        fn eval<T: Ring>(&self) -> T {
            match self {
                Tree::Leaf(x) => T::leaf(*x),
                Tree::Add(a, b) => a.eval::<T>().add(&b.eval()),
                Tree::Sub(a, b) => a.eval::<T>().sub(&b.eval()),
                Tree::Mul(a, b) => a.eval::<T>().mul(&b.eval()),
            }
        }
    }

    /// `m 2^e` for any `e` down to `-1074`, by two in-range scalings.
    fn scaled(m: i32, e: i32) -> f64 {
        f64::from(m) * pow2(e / 2) * pow2(e - e / 2)
    }

    fn leaf() -> impl Strategy<Value = f64> {
        let exponents = vec![-1074, -1070, -1030, -600, -130, -64, 0, 70, 500];
        prop_oneof![
            (-8i32..8).prop_map(f64::from),
            (-8i32..8, prop::sample::select(exponents)).prop_map(|(m, e)| scaled(m, e)),
            any::<f64>().prop_filter("finite", |x| x.is_finite() && x.abs() < 1e30),
        ]
    }

    fn tree() -> impl Strategy<Value = Tree> {
        leaf()
            .prop_map(Tree::Leaf)
            .prop_recursive(6, 40, 2, |inner| {
                prop_oneof![
                    (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Add(a.into(), b.into())),
                    (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Sub(a.into(), b.into())),
                    (inner.clone(), inner).prop_map(|(a, b)| Tree::Mul(a.into(), b.into())),
                ]
            })
    }

    /// Whenever a wide evaluation decides, it agrees with big integers; and it decides a
    /// good share of the trees the plain filter gives up on for their leaves' range.
    #[test]
    fn decided_signs_are_exact() {
        use proptest::strategy::ValueTree;
        use proptest::test_runner::{Config, TestRunner};
        let mut runner = TestRunner::new(Config::default());
        let (mut poisoned, mut decided) = (0, 0);
        for _ in 0..20_000 {
            let t = tree().new_tree(&mut runner).unwrap().current();
            let exact = t.eval::<Dyadic>().sign();
            let plain = t.eval::<Bounded>();
            if let Some(s) = plain.certified_sign() {
                assert_eq!(s, exact, "{t:?}");
            }
            let wide = [
                t.eval::<ByPowers<Bounded>>().sign(),
                t.eval::<ByPowers<Unrounded>>().sign(),
            ];
            for s in wide.into_iter().flatten() {
                assert_eq!(s, exact, "{t:?}");
            }
            if plain.is_poisoned() {
                poisoned += 1;
                decided += usize::from(wide.iter().any(Option::is_some));
            }
        }
        assert!(
            poisoned > 2_000 && decided * 2 > poisoned,
            "{decided} of {poisoned}"
        );
    }
}
