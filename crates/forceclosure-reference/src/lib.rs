//! # forceclosure-reference
//!
//! An independent exact reference for the `forceclosure` crate: the Salisbury-Roth test
//! by brute force, and an exact check of the certificates its analysis returns. The
//! library's tests, fuzz targets and benchmarks check it against this crate; the library
//! itself never calls it.
//!
//! Force closure holds iff the primitive wrenches positively span `R^3` (Salisbury and
//! Roth, 1983: the origin strictly inside their convex hull). This module decides that
//! with no dual plane, no filter and no shared arithmetic: every number is an exact
//! [`Exact`] dyadic over `num_bigint`, a different big-number crate from the one the
//! library's predicates fall back to, with its own code. Only the input types and the
//! [`Analysis`] it checks come from the library.
//!
//! If the wrenches have rank 3 their dual cone `D = {c : c . w >= 0 for all w}` is pointed,
//! so `D != {0}` iff it has an extreme ray, and every extreme ray is parallel to
//! `w_i x w_j` for some pair with `w_i x w_j != 0`. Hence force closure iff rank 3 and, for
//! every such pair, `c = w_i x w_j` has dot products `c . w_k` of both signs. This costs
//! `O(m^3)` for `m` wrenches: a reference, not the product.

pub mod spatial;
pub mod spatial_quality;

use forceclosure::analysis::{Analysis, Witness};
use forceclosure::predicates::Dyadic;
use forceclosure::FrictionCone;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

/// An exact number of the reference: `mantissa * 2^exponent` over `num_bigint`, written
/// separately from the predicates' [`forceclosure::predicates::Dyadic`] so that the two share no
/// arithmetic code.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Exact {
    /// The integer mantissa.
    pub mantissa: BigInt,
    /// The power-of-two exponent.
    pub exponent: i64,
}

impl Exact {
    /// The same number as the library's `Dyadic` (its mantissa read through its decimal
    /// digits, so that no big-number code is shared): for comparing the library's exact
    /// values and certificates with the reference's.
    ///
    /// ```
    /// use forceclosure::predicates::Dyadic;
    /// use forceclosure_reference::Exact;
    /// let x = Dyadic::from_f64(-0.375).unwrap();
    /// assert_eq!((&Exact::from_dyadic(&x) - &Exact::from_f64(-0.375)).signum(), 0);
    /// ```
    pub fn from_dyadic(x: &forceclosure::predicates::Dyadic) -> Exact {
        Exact {
            mantissa: x
                .mantissa()
                .to_string()
                .parse::<BigInt>()
                .expect("an integer's decimal digits"),
            exponent: x.exponent(),
        }
    }

    /// The exact value of a finite `f64` (zero for a non-finite one, which validated input
    /// never holds).
    pub fn from_f64(x: f64) -> Exact {
        if !x.is_finite() || x == 0.0 {
            return Exact::zero_value();
        }
        // frexp by hand: x = m * 2^e with |m| < 2^53.
        let bits = x.to_bits();
        let exp_bits = ((bits >> 52) & 0x7ff) as i64;
        let frac = (bits & ((1u64 << 52) - 1)) as i64;
        let (m, e) = if exp_bits == 0 {
            (frac, -1074)
        } else {
            (frac | (1i64 << 52), exp_bits - 1075)
        };
        let m = if x < 0.0 { -m } else { m };
        Exact {
            mantissa: BigInt::from(m),
            exponent: e,
        }
    }

    fn zero_value() -> Exact {
        Exact {
            mantissa: BigInt::zero(),
            exponent: 0,
        }
    }

    /// `-1`, `0` or `1`.
    pub fn signum(&self) -> i32 {
        if self.mantissa.is_positive() {
            1
        } else if self.mantissa.is_negative() {
            -1
        } else {
            0
        }
    }
}

impl Add for &Exact {
    type Output = Exact;
    fn add(self, o: &Exact) -> Exact {
        if self.mantissa.is_zero() {
            return o.clone();
        }
        if o.mantissa.is_zero() {
            return self.clone();
        }
        let (a, b, e) = match self.exponent.cmp(&o.exponent) {
            Ordering::Greater => (
                &self.mantissa << (self.exponent - o.exponent) as usize,
                o.mantissa.clone(),
                o.exponent,
            ),
            Ordering::Less => (
                self.mantissa.clone(),
                &o.mantissa << (o.exponent - self.exponent) as usize,
                self.exponent,
            ),
            Ordering::Equal => (self.mantissa.clone(), o.mantissa.clone(), self.exponent),
        };
        Exact {
            mantissa: a + b,
            exponent: e,
        }
    }
}

impl Neg for &Exact {
    type Output = Exact;
    fn neg(self) -> Exact {
        Exact {
            mantissa: -&self.mantissa,
            exponent: self.exponent,
        }
    }
}

impl Sub for &Exact {
    type Output = Exact;
    fn sub(self, o: &Exact) -> Exact {
        self + &(-o)
    }
}

impl Mul for &Exact {
    type Output = Exact;
    fn mul(self, o: &Exact) -> Exact {
        Exact {
            mantissa: &self.mantissa * &o.mantissa,
            exponent: self.exponent + o.exponent,
        }
    }
}

type Vec3 = [Exact; 3];

fn q(x: f64) -> Exact {
    Exact::from_f64(x)
}

/// The primitive wrenches `(ex, ey, c x e)` of every edge, exactly, in the order `e+`, `e-`
/// per contact.
pub fn wrenches(cones: &[FrictionCone]) -> Vec<[Exact; 3]> {
    let mut out = Vec::with_capacity(2 * cones.len());
    for k in cones {
        let (c, n, mu) = (k.contact().point(), k.contact().normal(), q(k.mu()));
        let (nx, ny, x, y) = (q(n.x), q(n.y), q(c.x), q(c.y));
        for s in [1i32, -1] {
            // e = n + s mu perp(n), perp(n) = (-ny, nx).
            let (mny, mnx) = (&mu * &ny, &mu * &nx);
            let (ex, ey) = if s > 0 {
                (&nx - &mny, &ny + &mnx)
            } else {
                (&nx + &mny, &ny - &mnx)
            };
            let tau = &(&x * &ey) - &(&y * &ex);
            out.push([ex, ey, tau]);
        }
    }
    out
}

fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    [
        &(&a[1] * &b[2]) - &(&a[2] * &b[1]),
        &(&a[2] * &b[0]) - &(&a[0] * &b[2]),
        &(&a[0] * &b[1]) - &(&a[1] * &b[0]),
    ]
}

/// The dot product.
pub fn dot(a: &Vec3, b: &Vec3) -> Exact {
    &(&(&a[0] * &b[0]) + &(&a[1] * &b[1])) + &(&a[2] * &b[2])
}

/// Whether the wrenches `ws` positively span `R^3`, by the brute force above.
pub fn positively_span(ws: &[[Exact; 3]]) -> bool {
    let mut rank3 = false;
    for i in 0..ws.len() {
        for j in i + 1..ws.len() {
            let c = cross(&ws[i], &ws[j]);
            if c.iter().all(|v| v.signum() == 0) {
                continue;
            }
            let (mut pos, mut neg) = (false, false);
            for w in ws {
                match dot(&c, w).signum() {
                    1 => pos = true,
                    -1 => neg = true,
                    _ => {}
                }
                if pos && neg {
                    break;
                }
            }
            if !(pos && neg) {
                return false;
            }
            rank3 = true;
        }
    }
    // Every nonzero cross product had both signs, so some w_k is off the plane of w_i, w_j:
    // rank 3 whenever a nonzero cross product exists.
    rank3
}

/// The Salisbury-Roth verdict for friction cones: exact, independent of the dual-plane
/// code, and slow (use [`forceclosure::is_force_closure`] for speed).
///
/// ```
/// use forceclosure::Grasp;
/// use forceclosure_reference as reference;
/// let g = Grasp::from_values(0.5, [[1.0, 0.0, -1.0, 0.0], [-1.0, 1.0, 1.0, -1.0], [-1.0, -1.0, 1.0, 1.0]])?;
/// assert_eq!(reference::salisbury_roth(g.cones()), forceclosure::is_force_closure(&g));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn salisbury_roth(cones: &[FrictionCone]) -> bool {
    positively_span(&wrenches(cones))
}

impl From<&Dyadic> for Exact {
    /// The same exact value in the reference's number type.
    fn from(d: &Dyadic) -> Exact {
        Exact {
            mantissa: d
                .mantissa()
                .to_string()
                .parse()
                .unwrap_or_else(|_| BigInt::zero()),
            exponent: d.exponent(),
        }
    }
}

/// Checks the witness of an [`Analysis`] exactly, in this crate's arithmetic and against
/// its own wrenches: for a force-closure verdict, strictly positive weights whose
/// weighted wrench sum is exactly zero and three edges with independent wrenches (see
/// [`check_equilibrium`]); otherwise a nonzero `c` with `c . w >= 0` for every primitive
/// wrench.
///
/// # Errors
/// A description of what fails; an `Ok` is a proof of the verdict.
///
/// ```
/// use forceclosure::{analyze, Grasp};
/// use forceclosure_reference as reference;
/// let g = Grasp::from_values(0.3, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// assert_eq!(reference::check_witness(g.cones(), &analyze(&g)), Ok(()));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn check_witness(cones: &[FrictionCone], a: &Analysis) -> Result<(), String> {
    let ws = wrenches(cones);
    match &a.witness {
        Witness::Equilibrium(eq) => {
            if !a.force_closure {
                return Err("an equilibrium witness for a grasp that is not force closure".into());
            }
            let weights: Vec<Exact> = eq.exact_weights().iter().map(Exact::from).collect();
            let spanning = eq.spanning_edges().map(|e| e.index());
            check_equilibrium(&ws, &weights, spanning)
        }
        Witness::Unresisted(u) => {
            if a.force_closure {
                return Err("an unresisted wrench for a force-closure grasp".into());
            }
            let c = [0, 1, 2].map(|i| Exact::from(&u.exact()[i]));
            if c.iter().all(|v| v.signum() == 0) {
                return Err("the unresisted wrench is zero".into());
            }
            match ws.iter().position(|w| dot(&c, w).signum() < 0) {
                Some(k) => Err(format!("c . w_{k} < 0")),
                None => Ok(()),
            }
        }
        _ => Err("a kind of witness this checker does not know".into()),
    }
}

/// Checks a certificate of force closure for the wrenches `ws`: `weights`, one per
/// wrench, all strictly positive, with `sum weights_k w_k = 0` exactly, and three wrenches
/// `spanning` with `det[w_a; w_b; w_c] != 0`.
///
/// Both halves are needed. The balanced positive combination puts `-w_k` in the cone of
/// the others for every `k`, so the conic hull of the wrenches equals their linear span;
/// the nonzero determinant makes that span `R^3`. Without it, two opposed frictionless
/// fingers (wrenches `w` and `-w`, weights `1, 1`) would pass.
///
/// # Errors
/// A description of the first part that fails.
///
/// ```
/// use forceclosure_reference::{check_equilibrium, Exact};
/// let w = |x: f64, y: f64, t: f64| [x, y, t].map(Exact::from_f64);
/// let one = || Exact::from_f64(1.0);
/// // A pinch without friction balances, but spans a line only.
/// let pinch = [w(1.0, 0.0, 0.0), w(-1.0, 0.0, 0.0)];
/// assert!(check_equilibrium(&pinch, &[one(), one()], [0, 1, 1]).is_err());
/// // The six wrenches +-e_x, +-e_y, +-e_t balance and span.
/// let six = [w(1.0, 0.0, 0.0), w(-1.0, 0.0, 0.0), w(0.0, 1.0, 0.0), w(0.0, -1.0, 0.0), w(0.0, 0.0, 1.0), w(0.0, 0.0, -1.0)];
/// let weights: Vec<Exact> = (0..6).map(|_| one()).collect();
/// assert_eq!(check_equilibrium(&six, &weights, [0, 2, 4]), Ok(()));
/// ```
pub fn check_equilibrium(
    ws: &[[Exact; 3]],
    weights: &[Exact],
    spanning: [usize; 3],
) -> Result<(), String> {
    if weights.len() != ws.len() {
        return Err(format!(
            "{} weights for {} wrenches",
            weights.len(),
            ws.len()
        ));
    }
    if let Some(i) = weights.iter().position(|x| x.signum() <= 0) {
        return Err(format!("weight {i} is not strictly positive"));
    }
    for axis in 0..3 {
        let s = weights
            .iter()
            .zip(ws)
            .fold(Exact::zero_value(), |acc, (x, w)| &acc + &(x * &w[axis]));
        if s.signum() != 0 {
            return Err(format!(
                "the weighted wrench sum has a nonzero component {axis}"
            ));
        }
    }
    let [a, b, c] = spanning;
    if [a, b, c].iter().any(|&i| i >= ws.len()) {
        return Err(format!(
            "spanning edges {spanning:?} out of range for {} wrenches",
            ws.len()
        ));
    }
    if dot(&cross(&ws[a], &ws[b]), &ws[c]).signum() == 0 {
        return Err(format!(
            "the wrenches of edges {spanning:?} are linearly dependent: the balanced weights \
             alone do not prove that the wrenches span R^3"
        ));
    }
    Ok(())
}
