//! The third filter stage: the polynomial in double-double arithmetic (about 106 bits)
//! with an error bound, for values too close to zero for [`super::filter::Bounded`] but
//! far from an exact zero: the grasps next to a change of verdict that minimal friction
//! asks about, where a sign would otherwise need big integers.
//!
//! # The bound
//!
//! A value is an unevaluated sum `hi + lo` with `|lo| <= u |hi|` (`u = 2^-53`), kept so by
//! ending every operation with TwoSum (exact on any finite operands, and `hi = 0` only when
//! `lo = 0`). Each operation's error is bounded relative to its computed operands `a`, `b`:
//!
//! * a sum `a + b`: TwoSum of the high parts is exact; the low parts' sum and its addition
//!   to TwoSum's error term round twice, each by at most `u` times `u (|a| + |b|)(1 + 2u)`
//!   (a sum that falls below the normal range is exact: both operands are multiples of
//!   `2^-1074`); the error is at most `3 u^2 (1 + 2u)(|a| + |b|)`.
//! * a product `a b`: Dekker's product gives `hi_a hi_b` exactly (split by Veltkamp), the
//!   two cross terms `hi_a lo_b`, `lo_a hi_b` (each at most `u |hi_a hi_b|`) round once
//!   each and once more in their sum, that sum and the error term (together at most
//!   `3 u (1 + 2u) |hi_a hi_b|`) once more, and the dropped `lo_a lo_b` is at most
//!   `u^2 |hi_a hi_b|`: `u^2 + u^2 + 2 u^2 + 3 u^2 + u^2`, so the error is at most
//!   `8 u^2 (1 + 3u) |a||b|` (the last factor also turns `|hi|` into `|hi + lo|`).
//!
//! That product bound needs three things the stage checks at every product, declining the
//! whole evaluation when one fails (a guard at the root alone is not enough: an inner
//! loss is multiplied by every later factor):
//!
//! * `|hi_a|, |hi_b| <= 2^995` and `|fl(hi_a hi_b)| < 2^1021`: Veltkamp's split and
//!   Dekker's partial products do not overflow;
//! * `fl(hi_a hi_b)` is an exact zero from a zero factor, or `|fl(hi_a hi_b)| > 2^-969`:
//!   then the exact product exceeds `2^-969` too (rounding is monotone), the condition
//!   under which Dekker's error term is exact with underflow allowed (S. Boldo, *Pitfalls
//!   of a Full Floating-Point Proof: Example on the Formal Proof of the Veltkamp/Dekker
//!   Algorithms*, IJCAR 2006), and a cross term that falls below the normal range errs by
//!   at most `2^-1075 < u^2 |hi_a hi_b|`, inside its share of the bound;
//! * the magnitude's product is zero or above the smallest normal number, so the
//!   magnitude tree obeys the plain rounding model (its sums are of non-negative terms).
//!
//! With every operation within `delta' = 8 u^2 (1 + 3u)` of its operands' magnitude
//! (`|a| + |b|` or `|a||b|`), the argument of [`super::filter`] (Higham's Lemma 3.1 on the
//! expression tree, the same rounding count `k`) gives
//! `|v_computed - v_exact| <= gamma_k(delta') m_exact` with `m` the magnitude tree and
//! `m_exact <= m_computed / (1 - u)^k`. So a computed `|hi| > 2 (k + 1) delta m` with
//! `delta = 8 u^2 = 2^-103` certifies the sign: `|hi + lo| >= (1 - u) |hi|`, the bound's
//! own product rounds by at most `(1 - u)`, and
//! `2 (k + 1)(1 - u)^(k + 2)(1 - k delta') >= k (1 + 3u)` for every `k` up to the
//! filter's limit of 64 roundings, with room to spare (the factor 2 absorbs the `3u` the
//! earlier `7.01 u^2` statement of the product bound missed). No absolute slack remains:
//! nothing rounds outside the relative model once the product guard holds.
//!
//! The stage is sound on any finite leaves, in any polynomial of `+`, `-` and `*`; it runs
//! only where [`super::filter::Bounded`] was not poisoned, which keeps the guard's
//! declines rare (leaves in `[2^-64, 2^64)`): today's predicates (degree 10 at most) never
//! meet it, since every product of theirs has an exact magnitude of at least `2^-640`
//! unless a factor cancels.

use super::filter::threshold_rounding_count;
use super::vocabulary::{Ring, Sign};

/// `2^-103`: the per-operation error factor (module docs).
const DELTA: f64 = power_of_two(-103);
/// `2^e` for `e` in the normal range, as a constant.
const fn power_of_two(e: i32) -> f64 {
    f64::from_bits(((1023 + e) as u64) << 52)
}

/// `2^-969`: a nonzero product of high parts at or below this may lose bits of Dekker's
/// error term to underflow (module docs).
const PRODUCT_MIN: f64 = power_of_two(-969);
/// `2^1021`: the product of high parts stays below it (Boldo's overflow condition).
const PRODUCT_MAX: f64 = power_of_two(1021);
/// `2^995`: a factor's high part above this could overflow Veltkamp's split.
const FACTOR_MAX: f64 = power_of_two(995);
/// Rounding count of an evaluation the stage declines (far above any certified count).
const DECLINED: u32 = 1 << 20;
/// Above this root magnitude the bound is not worth computing (and stays far from overflow).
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
        let bound = 2.0 * (f64::from(self.roundings) + 1.0) * DELTA * self.magnitude;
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

impl DoubleDouble {
    /// The bound of the module docs on `|value - exact|`, when the stage applies.
    #[inline]
    pub(crate) fn error_bound(self) -> Option<f64> {
        let in_range = self.magnitude < MAGNITUDE_LIMIT;
        (in_range && threshold_rounding_count(self.roundings))
            .then(|| 2.0 * (f64::from(self.roundings) + 1.0) * DELTA * self.magnitude)
    }

    /// The value's high part: an estimate, certified by nothing (minimal friction's
    /// search uses it to place its next exact test).
    #[inline]
    pub(crate) fn approximation(self) -> f64 {
        self.hi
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
        let magnitude = self.magnitude * o.magnitude;
        // The product guard of the module docs: each comparison is false on NaN, so a
        // garbage operand declines too.
        let zero_factor = self.hi == 0.0 || o.hi == 0.0;
        let factors_fit = self.hi.abs() <= FACTOR_MAX && o.hi.abs() <= FACTOR_MAX;
        let product_fits = zero_factor || (p.abs() > PRODUCT_MIN && p.abs() < PRODUCT_MAX);
        let magnitude_fits =
            magnitude > f64::MIN_POSITIVE || self.magnitude == 0.0 || o.magnitude == 0.0;
        DoubleDouble {
            hi,
            lo,
            magnitude,
            roundings: if factors_fit && product_fits && magnitude_fits {
                self.roundings.saturating_add(o.roundings).saturating_add(1)
            } else {
                DECLINED
            },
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

    /// `((X y) z - X w) S + X (t S)` with `X` a product of sixteen leaves near `2^-62.5`,
    /// `w = y z` exactly, `z = 2^60`, `S = 2^126`, `t = 2^-64`: every leaf in the filter's
    /// range, every product of `Bounded` above the smallest normal number, the exact value
    /// `X 2^62 > 0`. `X y` lands in `(2^-1022, 2^-969)`, where Dekker's error term loses
    /// bits below `2^-1074`, and `z S = 2^186` magnifies that loss far past the root's bound.
    fn underflowing_inner_product<T: Ring>(l: &[f64; 22]) -> T {
        let x = l[..16]
            .iter()
            .map(|&v| T::leaf(v))
            .reduce(|a, b| a.mul(&b))
            .unwrap_or_else(|| T::leaf(1.0));
        let [y, z, w, s1, s2, t] = [l[16], l[17], l[18], l[19], l[20], l[21]].map(T::leaf);
        let s = s1.mul(&s2);
        x.mul(&y)
            .mul(&z)
            .sub(&x.mul(&w))
            .mul(&s)
            .add(&x.mul(&t.mul(&s)))
    }

    fn underflowing_leaves(rng: &mut impl Rng) -> [f64; 22] {
        let mut l = [0.0; 22];
        for v in &mut l[..16] {
            *v = rng.random_range(2f64.powi(-63)..2f64.powi(-62));
        }
        let y = rng.random_range(2f64.powi(-12)..2f64.powi(-11));
        let z = 2f64.powi(60);
        l[16..].copy_from_slice(&[y, z, y * z, 2f64.powi(63), 2f64.powi(63), 2f64.powi(-64)]);
        l
    }

    /// The review's counterexample shape: an underflow loss inside an inner product,
    /// multiplied by every later factor. Before the product guard the stage certified
    /// `Negative` on about half of these (the exact value is positive); now it declines
    /// every one, in the cascade's own conditions (`Bounded` neither poisoned nor certain,
    /// `Unrounded` declining).
    #[test]
    fn an_underflow_inside_an_inner_product_is_declined_not_certified() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(969);
        let mut dangerous = 0;
        for _ in 0..2_000 {
            let l = underflowing_leaves(&mut rng);
            let bounded = underflowing_inner_product::<crate::predicates::filter::Bounded>(&l);
            assert!(
                !bounded.is_poisoned() && bounded.certified_sign().is_none(),
                "{l:?}"
            );
            let unrounded = underflowing_inner_product::<crate::predicates::filter::Unrounded>(&l);
            assert_eq!(unrounded.exact_sign(), None, "{l:?}");
            assert_eq!(
                underflowing_inner_product::<Dyadic>(&l).sign(),
                Sign::Positive
            );
            let x_y = l[..17].iter().product::<f64>();
            dangerous += usize::from(x_y.abs() < PRODUCT_MIN);
            assert_eq!(
                underflowing_inner_product::<DoubleDouble>(&l).certified_sign(),
                None,
                "{l:?}"
            );
        }
        assert!(
            dangerous > 1_900,
            "{dangerous} of 2000 reach the underflow range"
        );
    }

    #[test]
    fn the_guard_constants_are_the_powers_of_two_the_docs_name() {
        assert_eq!(PRODUCT_MIN, 2f64.powi(-969));
        assert_eq!(PRODUCT_MAX, 2f64.powi(1021));
        assert_eq!(FACTOR_MAX, 2f64.powi(995));
        assert_eq!(DELTA, 2f64.powi(-103));
    }

    /// One node of a random expression tree: a leaf, or an operation on earlier nodes.
    #[derive(Clone, Copy, Debug)]
    enum Node {
        Leaf(usize),
        Add(usize, usize),
        Sub(usize, usize),
        Mul(usize, usize),
    }

    fn evaluate<T: Ring>(nodes: &[Node], leaves: &[f64], magnitude: bool) -> Vec<T> {
        let mut out: Vec<T> = Vec::with_capacity(nodes.len());
        for node in nodes {
            let v = match *node {
                Node::Leaf(i) if magnitude => T::leaf(leaves[i].abs()),
                Node::Leaf(i) => T::leaf(leaves[i]),
                Node::Add(a, b) => out[a].add(&out[b]),
                Node::Sub(a, b) if magnitude => out[a].add(&out[b]),
                Node::Sub(a, b) => out[a].sub(&out[b]),
                Node::Mul(a, b) => out[a].mul(&out[b]),
            };
            out.push(v);
        }
        out
    }

    /// Leaves that stress the stage: plain values, powers of two across the whole range
    /// (subnormals, the guard's thresholds and their square roots, near overflow), full
    /// significands at every scale, and rounded sums and products of earlier leaves (so
    /// that differences cancel to their rounding errors).
    fn adversarial_leaves(rng: &mut impl Rng, n: usize) -> Vec<f64> {
        let mut l: Vec<f64> = Vec::with_capacity(n);
        while l.len() < n {
            let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            let v = match rng.random_range(0..7) {
                0 => rng.random_range(-4.0..4.0),
                1 => {
                    let e = *[
                        -1074, -1060, -1022, -969, -520, -485, -484, 0, 497, 510, 995,
                    ]
                    .get(rng.random_range(0..11))
                    .unwrap_or(&0);
                    sign * 2f64.powi(e + rng.random_range(-3..=3))
                }
                2 => sign * rng.random_range(1.0..2.0) * 2f64.powi(rng.random_range(-540..540)),
                3 => sign * rng.random_range(1.0..2.0) * 2f64.powi(rng.random_range(-30..30)),
                4 => f64::from_bits(rng.random_range(1..(1u64 << 52))) * sign,
                5 if l.len() >= 2 => {
                    let (a, b) = (
                        l[rng.random_range(0..l.len())],
                        l[rng.random_range(0..l.len())],
                    );
                    a * b
                }
                _ if !l.is_empty() => {
                    let (a, b) = (
                        l[rng.random_range(0..l.len())],
                        l[rng.random_range(0..l.len())],
                    );
                    a + b
                }
                _ => 1.0,
            };
            if v.is_finite() {
                l.push(v);
            }
        }
        l
    }

    /// The bound of the module docs, node by node against exact values: wherever the stage
    /// has not declined, `|hi + lo - exact| <= gamma_k(delta') m_exact` and
    /// `m_exact <= m_computed / (1 - u)^k`, and every certified sign is the exact one; on
    /// random trees of depth up to 12 over adversarial leaves.
    #[test]
    fn the_error_bound_holds_at_every_node_of_random_trees() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(103);
        let deepest = 12;
        let (mut checked_at_depth, mut declined) = (vec![0usize; deepest + 1], 0usize);
        let gamma_slack = Dyadic::leaf(1.0 + 2f64.powi(-40));
        for _ in 0..3_000 {
            let leaves = adversarial_leaves(&mut rng, 8);
            let mut nodes: Vec<Node> = (0..leaves.len()).map(Node::Leaf).collect();
            let mut depth = vec![0usize; leaves.len()];
            while nodes.len() < 48 {
                // Lean on recent nodes so that trees grow deep.
                let pick = |rng: &mut rand_chacha::ChaCha8Rng, n: usize| {
                    n - 1 - rng.random_range(0..n).min(rng.random_range(0..n))
                };
                let (a, b) = (pick(&mut rng, nodes.len()), pick(&mut rng, nodes.len()));
                let d = depth[a].max(depth[b]) + 1;
                if d > deepest {
                    continue;
                }
                nodes.push(match rng.random_range(0..3) {
                    0 => Node::Add(a, b),
                    1 => Node::Sub(a, b),
                    _ => Node::Mul(a, b),
                });
                depth.push(d);
            }
            let dd = evaluate::<DoubleDouble>(&nodes, &leaves, false);
            let exact = evaluate::<Dyadic>(&nodes, &leaves, false);
            let magnitude = evaluate::<Dyadic>(&nodes, &leaves, true);
            for (i, v) in dd.iter().enumerate() {
                if !threshold_rounding_count(v.roundings) {
                    declined += 1;
                    continue;
                }
                if !v.magnitude.is_finite() {
                    continue;
                }
                let k = f64::from(v.roundings);
                let gamma = Dyadic::leaf(k * DELTA).mul(&gamma_slack);
                let computed = Dyadic::leaf(v.hi).add(&Dyadic::leaf(v.lo));
                let error = computed.sub(&exact[i]);
                let bound = gamma.mul(&magnitude[i]);
                assert!(
                    bound.sub(&error).sign() != Sign::Negative
                        && bound.add(&error).sign() != Sign::Negative,
                    "node {i} ({:?}, depth {}, k {}): error {error} over {bound}\n{leaves:?}\n{nodes:?}",
                    nodes[i],
                    depth[i],
                    v.roundings
                );
                let m_computed = Dyadic::leaf(v.magnitude).mul(&gamma_slack);
                assert_ne!(
                    m_computed.sub(&magnitude[i]).sign(),
                    Sign::Negative,
                    "node {i}"
                );
                if let Some(s) = v.certified_sign() {
                    assert_eq!(s, exact[i].sign(), "node {i}: {leaves:?} {nodes:?}");
                }
                checked_at_depth[depth[i]] += 1;
            }
        }
        for (d, &n) in checked_at_depth.iter().enumerate() {
            assert!(
                n > 50,
                "only {n} nodes checked at depth {d}: {checked_at_depth:?}"
            );
        }
        assert!(declined > 1_000, "the guard declined only {declined} nodes");
    }
}
