//! Hyperplanes through six points of `R^6`: the one predicate a 6D convex hull needs (on
//! which side of the hyperplane a seventh point lies), and the distance from the origin.
//!
//! For points `v_0 .. v_5` the side of `q` is the sign of the degree-6 polynomial
//!
//! ```text
//! det[v_1 - v_0, .., v_5 - v_0, q - v_0] = N . (q - v_0),
//! ```
//!
//! `N` the cofactors of the first five columns (Laplace's expansion along the last, the
//! shared `cofactors`). The determinant is the homogeneous `7 x 7` one of the seven points,
//! up to a fixed sign, so it alternates in them: replacing `v_k` by `q` and `q` by `v_k`
//! flips it, which is how a hull keeps its facets oriented without a further test.
//!
//! `N` is evaluated once per hyperplane in the filter (`Bounded`: differences, then the
//! minors; 25 roundings on the deepest path of `N . (q - v_0)`, well inside the filter's
//! proof), and each side test is one more dot product under the same bound; where every
//! point is in the filter's range both are written out on plain `f64`s (the same trees,
//! bit for bit: `filtered_cofactors_of_differences`, `Hyperplane::filtered_side`), the
//! hulls' two most frequent evaluations. What the bound
//! cannot certify (exact zeros: coplanar wrenches, repeated points) is decided on `N` in
//! dyadic arithmetic, computed once per hyperplane when first needed. The points must be
//! zero or of magnitude in `[2^-64, 2^64)` in every coordinate for the filter to apply;
//! outside that every test is exact, and slow.

use super::double::DoubleDouble;
use super::filter::{leaf_in_range, product_underflows, Bounded};
use super::spatial::{cofactors, dot6, filtered_cofactors_of_differences};
use super::vocabulary::{Ring, Sign};
use super::Dyadic;
use dashu_int::IBig;

/// A point of `R^6`.
pub(crate) type Point6 = [f64; 6];

/// The hyperplane through six points, with the orientation `det[v_1 - v_0, ..,
/// v_5 - v_0, q - v_0]` (see the module docs).
#[derive(Clone, Debug)]
pub(crate) struct Hyperplane {
    base: Point6,
    normal: [Bounded; 6],
    /// The normal came from `filtered_cofactors_of_differences`: every component has the
    /// rounding count 20 and every point it was built from is in the filter's range.
    uniform: bool,
    double: Option<Box<[DoubleDouble; 6]>>,
    exact: Option<Box<[Dyadic; 6]>>,
}

fn bounded_difference(a: &Point6, b: &Point6) -> [Bounded; 6] {
    std::array::from_fn(|i| Bounded::leaf(a[i]).sub(&Bounded::leaf(b[i])))
}

fn double_difference(a: &Point6, b: &Point6) -> [DoubleDouble; 6] {
    std::array::from_fn(|i| DoubleDouble::leaf(a[i]).sub(&DoubleDouble::leaf(b[i])))
}

fn exact_difference(a: &Point6, b: &Point6) -> [Dyadic; 6] {
    std::array::from_fn(|i| Dyadic::leaf(a[i]).sub(&Dyadic::leaf(b[i])))
}

fn sign_of(x: &Dyadic) -> Sign {
    x.sign()
}

/// An integer, for the cofactors of [`Hyperplane::exact_normal`]: a ring whose only leaves
/// are the cofactors' `0` and `1`.
#[derive(Clone)]
struct Integer(IBig);

impl Ring for Integer {
    fn leaf(x: f64) -> Self {
        debug_assert!(x == 0.0 || x == 1.0, "{x}");
        Integer(IBig::from(u8::from(x == 1.0)))
    }
    fn add(&self, o: &Self) -> Self {
        Integer(&self.0 + &o.0)
    }
    fn sub(&self, o: &Self) -> Self {
        Integer(&self.0 - &o.0)
    }
    fn mul(&self, o: &Self) -> Self {
        Integer(&self.0 * &o.0)
    }
    fn neg(&self) -> Self {
        Integer(-&self.0)
    }
    fn add_owned(mut self, o: &Self) -> Self {
        self.0 += &o.0;
        self
    }
    fn sub_owned(mut self, o: &Self) -> Self {
        self.0 -= &o.0;
        self
    }
}

/// Whether every component of a normal is within `2^-bits` of the largest of its true
/// values: `value` as computed, `error` bounds on each component's error (infinite where
/// there is none).
fn known_to(value: &[f64; 6], error: &[f64; 6], bits: i32) -> bool {
    let top = value.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    top > 0.0 && error.iter().all(|&e| e <= top * 2f64.powi(-bits))
}

/// A double-double normal's high parts and the bounds on their errors (infinite where the
/// stage gives none).
fn double_parts(n: &[DoubleDouble; 6]) -> ([f64; 6], [f64; 6]) {
    (
        n.map(|x| x.approximation()),
        n.map(|x| x.error_bound().unwrap_or(f64::INFINITY)),
    )
}

impl Hyperplane {
    /// Through `v[0] .. v[5]` (possibly dependent: then every side is `Zero`).
    pub(crate) fn through(v: [&Point6; 6]) -> Hyperplane {
        let filtered = filtered_cofactors_of_differences(v);
        let uniform = filtered.is_some();
        let normal = filtered.unwrap_or_else(|| {
            let d: [[Bounded; 6]; 5] = std::array::from_fn(|k| bounded_difference(v[k + 1], v[0]));
            cofactors([&d[0], &d[1], &d[2], &d[3], &d[4]])
        });
        Hyperplane {
            base: *v[0],
            normal,
            uniform,
            double: None,
            exact: None,
        }
    }

    /// The normal in dyadic arithmetic (computed once): the exact `N`. Built from the
    /// base and the filter's inputs again, so it needs the six points.
    fn exact_normal(&mut self, v: [&Point6; 6]) -> &[Dyadic; 6] {
        self.exact.get_or_insert_with(|| {
            // The thirty differences as integers times one power of two `2^e` (the least
            // exponent among them): the cofactors are then integer polynomials times
            // `2^(5 e)`, with no exponents to align at each of their 186 sums.
            let d: [[Dyadic; 6]; 5] = std::array::from_fn(|k| exact_difference(v[k + 1], v[0]));
            let e = d
                .iter()
                .flatten()
                .filter(|x| x.sign() != Sign::Zero)
                .map(Dyadic::exponent)
                .min()
                .unwrap_or(0);
            let int = |x: &Dyadic| Integer(x.mantissa() << (x.exponent() - e) as usize);
            let m: [[Integer; 6]; 5] =
                std::array::from_fn(|k| std::array::from_fn(|r| int(&d[k][r])));
            let n = cofactors([&m[0], &m[1], &m[2], &m[3], &m[4]]);
            Box::new(n.map(|x| Dyadic::from_parts(x.0, 5 * e)))
        })
    }

    /// The normal in double-double arithmetic (computed once), or `None` where that stage
    /// does not apply (a leaf out of the filter's range).
    fn double_normal(&mut self, v: [&Point6; 6]) -> Option<&[DoubleDouble; 6]> {
        if self.normal.iter().any(|x| x.is_poisoned()) {
            return None;
        }
        Some(self.double.get_or_insert_with(|| {
            let d: [[DoubleDouble; 6]; 5] =
                std::array::from_fn(|k| double_difference(v[k + 1], v[0]));
            Box::new(cofactors([&d[0], &d[1], &d[2], &d[3], &d[4]]))
        }))
    }

    /// The sign of `det[v_1 - v_0, .., v_5 - v_0, q - v_0]`, exactly; `v` are the points
    /// the hyperplane was built through (in the same order).
    pub(crate) fn side(&mut self, v: [&Point6; 6], q: &Point6) -> Sign {
        let filtered = if self.uniform {
            self.filtered_side(q)
        } else {
            dot6(&self.normal, &bounded_difference(q, &self.base))
        };
        if let Some(s) = filtered.certified_sign() {
            return s;
        }
        // Points on a facet's hyperplane up to rounding (the rays of one pyramid lie on a
        // plane of wrench space, and a facet through three of them holds the rest but for
        // the rounding of the rays): double-double certifies those, the exact stage is
        // left the true zeros.
        let base = self.base;
        if let Some(n) = self.double_normal(v) {
            if let Some(s) = dot6(n, &double_difference(q, &base)).certified_sign() {
                return s;
            }
        }
        let n = self.exact_normal(v);
        sign_of(&dot6(n, &exact_difference(q, &base)))
    }

    /// `dot6(N, q - v_0)` in the filter for a `uniform` normal, the same tree on plain
    /// `f64`s: its value and magnitude bit for bit, and its rounding count, which is 25
    /// (`20 + 2` for each product, three sums) unless a coordinate of `q` is out of the
    /// filter's range or a product underflows, when the evaluation is poisoned (the base
    /// is in range: the normal was built from it). The hulls' most frequent evaluation.
    #[inline]
    fn filtered_side(&self, q: &Point6) -> Bounded {
        let (n, b) = (&self.normal, &self.base);
        let mut fine = true;
        let mut value = [0.0f64; 6];
        let mut magnitude = [0.0f64; 6];
        for k in 0..6 {
            let (x, y) = (q[k], b[k]);
            let (d, nv) = (x - y, n[k].value());
            let p = nv * d;
            fine &= leaf_in_range(x) & !product_underflows(p, nv, d);
            value[k] = p;
            magnitude[k] = n[k].magnitude() * (x.abs() + y.abs());
        }
        let tree = |t: &[f64; 6]| ((t[0] + t[1]) + (t[2] + t[3])) + (t[4] + t[5]);
        if fine {
            Bounded::from_parts(tree(&value), tree(&magnitude), 25)
        } else {
            Bounded::poisoned()
        }
    }

    /// The normal as computed in `f64`, and a bound on each component's error.
    pub(crate) fn rounded_normal(&self) -> ([f64; 6], [f64; 6]) {
        let value = self.normal.map(|x| x.value());
        let error = self.normal.map(|x| {
            if x.is_certifiable() {
                x.error_bound()
            } else {
                f64::INFINITY
            }
        });
        (value, error)
    }

    /// The normal's direction, each component within `2^-40` of the largest of their true
    /// values: the filter's normal when its bound allows, else the double-double one's
    /// when its bound does, else the exact one's, scaled by a power of two and rounded.
    /// For a sliver (six points all but on a lower-dimensional plane) the filter's normal
    /// can point anywhere; a search along the normal needs this one. `None` for a
    /// degenerate hyperplane (`N = 0`).
    pub(crate) fn direction(&mut self, v: [&Point6; 6]) -> Option<[f64; 6]> {
        let (value, error) = self.rounded_normal();
        if known_to(&value, &error, 40) {
            return Some(value);
        }
        if let Some(n) = self.double_normal(v) {
            let (value, error) = double_parts(n);
            if known_to(&value, &error, 40) {
                return Some(value);
            }
        }
        Some(self.scaled_exact_normal(v)?.map(|x| x.to_f64()))
    }

    /// The exact normal times a power of two that makes its largest component about 1 (the
    /// direction unchanged, and sums of its squares and products within `f64`); `None`
    /// for `N = 0`.
    fn scaled_exact_normal(&mut self, v: [&Point6; 6]) -> Option<[Dyadic; 6]> {
        let n = self.exact_normal(v);
        let top = n.iter().filter_map(Dyadic::binary_exponent).max()?;
        Some(std::array::from_fn(|i| n[i].times_power_of_two(-top)))
    }

    /// The point the hyperplane was built from first, `v_0`.
    pub(crate) fn base(&self) -> &Point6 {
        &self.base
    }

    /// `(N . v_0) / |N|` from a normal known to far more than `f64` precision, rounded a
    /// few times (relative error below `2^-50`): the signed distance from the origin to the
    /// hyperplane, positive when the origin is on the negative side. The double-double
    /// normal when its bound puts every component within `2^-80` of the largest, else the
    /// exact one. `None` for a degenerate hyperplane (`N = 0`).
    pub(crate) fn precise_offset(&mut self, v: [&Point6; 6]) -> Option<f64> {
        let base = self.base;
        if let Some(n) = self.double_normal(v) {
            let (hi, error) = double_parts(n);
            if known_to(&hi, &error, 80) {
                let top = hi.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                // Every component within 2^-80 of the largest of its true value: the
                // direction to about 2^-80, so that an offset far smaller than the points'
                // size is still found to f64 precision. Scaled by a power of two (exact),
                // then the offset and the squares in double-double; only the final
                // division and root round.
                let scale = DoubleDouble::leaf(2f64.powi(-crate::portable::binary_exponent(top)));
                let m: [DoubleDouble; 6] = std::array::from_fn(|i| n[i].mul(&scale));
                let h = dot6(&m, &base.map(DoubleDouble::leaf)).approximation();
                let squares = dot6(&m, &m).approximation();
                return Some(h / squares.sqrt());
            }
        }
        // Scaled so that the ratio is unchanged and neither the sum of squares nor the dot
        // product leaves f64.
        let n = self.scaled_exact_normal(v)?;
        let h = dot6(&n, &base.map(Dyadic::leaf));
        let squares = dot6(&n, &n);
        Some(h.to_f64() / squares.to_f64().sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(k: usize) -> Point6 {
        std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 })
    }

    #[test]
    fn sides_of_the_unit_simplex_facet() {
        let v: Vec<Point6> = (0..6).map(unit).collect();
        let refs = [&v[0], &v[1], &v[2], &v[3], &v[4], &v[5]];
        let mut h = Hyperplane::through(refs);
        let origin = [0.0; 6];
        let beyond = [1.0; 6];
        let on = [0.5, 0.5, 0.0, 0.0, 0.0, 0.0];
        let s0 = h.side(refs, &origin);
        let s1 = h.side(refs, &beyond);
        assert_ne!(s0, Sign::Zero);
        assert_eq!(s1, s0.flip());
        assert_eq!(h.side(refs, &on), Sign::Zero);
        // The plane sum x = 1 is 1/sqrt(6) from the origin, on the side opposite to N.
        let d = h.precise_offset(refs).unwrap();
        let expected = 1.0 / 6f64.sqrt();
        let d = if s0 == Sign::Negative { d } else { -d };
        assert!((d - expected).abs() < 1e-15, "{d}");
    }

    #[test]
    fn exact_zeros_the_filter_cannot_certify() {
        // Six points on the hyperplane x0 = 1 with large other coordinates: the side of a
        // seventh point on it is an exact zero the bound cannot tell from rounding, and
        // one ulp off it a sign far below the bound.
        let v: [Point6; 6] = std::array::from_fn(|k| {
            std::array::from_fn(|i| {
                if i == 0 {
                    1.0
                } else {
                    1e10 * ((3 * k + 5 * i) % 7) as f64 + if i == k { 1e11 } else { 0.0 }
                }
            })
        });
        let refs = [&v[0], &v[1], &v[2], &v[3], &v[4], &v[5]];
        let mut h = Hyperplane::through(refs);
        let on = [1.0, 7e11, -3e11, 2e10, 1e12, 123.25];
        assert_eq!(h.side(refs, &on), Sign::Zero);
        let mut off = on;
        off[0] = 1.0 + f64::EPSILON;
        let mut below = on;
        below[0] = 1.0 - f64::EPSILON;
        let (a, b) = (h.side(refs, &off), h.side(refs, &below));
        assert_ne!(a, Sign::Zero);
        assert_eq!(b, a.flip());
    }

    /// The exact normal from integers times one power of two is the cofactors evaluated
    /// in dyadics directly (exponents aligned at every sum), on points whose coordinates
    /// mix zeros, subnormals, ordinary values and huge ones: compared exactly, by the sign
    /// of their difference.
    #[test]
    fn the_integer_normal_is_the_dyadic_one() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut nonzero = 0;
        for round in 0..300 {
            let coordinate = |rng: &mut rand_chacha::ChaCha8Rng| -> f64 {
                let x: f64 = rng.random_range(-1.0..1.0);
                match rng.random_range(0..8) {
                    0 => 0.0,
                    1 => x * 2f64.powi(-1070),
                    2 => x * 2f64.powi(900),
                    3 => (x * 8.0).round(),
                    _ => x * 2f64.powi(rng.random_range(-80..80)),
                }
            };
            let mut v: Vec<Point6> = (0..6)
                .map(|_| std::array::from_fn(|_| coordinate(&mut rng)))
                .collect();
            if round % 5 == 0 {
                // Dependent points: the normal is exactly zero.
                v[5] = v[4];
            }
            let refs = [&v[0], &v[1], &v[2], &v[3], &v[4], &v[5]];
            let mut h = Hyperplane::through(refs);
            let d: [[Dyadic; 6]; 5] = std::array::from_fn(|k| exact_difference(&v[k + 1], &v[0]));
            let direct: [Dyadic; 6] = cofactors([&d[0], &d[1], &d[2], &d[3], &d[4]]);
            let ours = h.exact_normal(refs);
            for (a, b) in ours.iter().zip(&direct) {
                assert_eq!(a.sub(b).sign(), Sign::Zero, "round {round}");
                nonzero += usize::from(b.sign() != Sign::Zero);
            }
        }
        assert!(nonzero > 1000, "{nonzero}");
    }

    /// The side test written out for a uniform normal is the generic tree's: value,
    /// magnitude and rounding count bit for bit where it is not poisoned, poisoned where
    /// the generic one is (a coordinate of the point out of range).
    #[test]
    fn the_filtered_side_is_the_generic_tree() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        let (mut compared, mut poisoned) = (0, 0);
        for round in 0..2000 {
            let pick = |rng: &mut rand_chacha::ChaCha8Rng, wide: bool| -> f64 {
                let x: f64 = rng.random_range(-1.0..1.0);
                match rng.random_range(0..10) {
                    0 => 0.0,
                    1 => f64::from(rng.random_range(-3i32..=3)),
                    2 if wide => x * 2f64.powi(-80),
                    _ => x * 2f64.powi(rng.random_range(-30..30)),
                }
            };
            let v: Vec<Point6> = (0..6)
                .map(|_| std::array::from_fn(|_| pick(&mut rng, false)))
                .collect();
            let refs = [&v[0], &v[1], &v[2], &v[3], &v[4], &v[5]];
            let h = Hyperplane::through(refs);
            assert!(h.uniform, "round {round}");
            let mut q: Point6 = std::array::from_fn(|_| pick(&mut rng, round % 4 == 0));
            if round % 5 == 0 {
                q = v[round % 6];
            }
            let ours = h.filtered_side(&q);
            let generic = dot6(&h.normal, &bounded_difference(&q, &h.base));
            if generic.is_poisoned() {
                poisoned += 1;
                assert!(ours.is_poisoned(), "round {round}");
            } else {
                compared += 1;
                assert_eq!(
                    (
                        ours.value().to_bits(),
                        ours.magnitude().to_bits(),
                        ours.roundings()
                    ),
                    (
                        generic.value().to_bits(),
                        generic.magnitude().to_bits(),
                        generic.roundings()
                    ),
                    "round {round}"
                );
            }
        }
        assert!(compared > 1000 && poisoned > 50, "{compared} {poisoned}");
    }
}
