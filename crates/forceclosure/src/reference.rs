//! An independent exact reference: the Salisbury-Roth test by brute force.
//!
//! Force closure holds iff the primitive wrenches positively span `R^3` (Salisbury and
//! Roth, 1983: the origin strictly inside their convex hull). This module decides that
//! with no dual plane, no filter and no shared arithmetic: every number is an exact
//! [`num_rational::BigRational`] built from the `f64` inputs, a different big-number crate
//! from the one the predicates fall back to.
//!
//! If the wrenches have rank 3 their dual cone `D = {c : c . w >= 0 for all w}` is pointed,
//! so `D != {0}` iff it has an extreme ray, and every extreme ray is parallel to
//! `w_i x w_j` for some pair with `w_i x w_j != 0`. Hence force closure iff rank 3 and, for
//! every such pair, `c = w_i x w_j` has dot products `c . w_k` of both signs. This costs
//! `O(m^3)` for `m` wrenches: a reference, not the product.

use crate::contact::FrictionCone;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

type Q = BigRational;
type Vec3 = [Q; 3];

fn q(x: f64) -> Q {
    // Validated inputs are finite, so the conversion is exact and total.
    BigRational::from_float(x).unwrap_or_else(|| Q::from_integer(BigInt::zero()))
}

/// The primitive wrenches `(ex, ey, c x e)` of every edge, exactly, in the order `e+`, `e-`
/// per contact.
pub fn wrenches(cones: &[FrictionCone]) -> Vec<Vec3> {
    let mut out = Vec::with_capacity(2 * cones.len());
    for k in cones {
        let (c, n, mu) = (k.contact().point(), k.contact().normal(), q(k.mu()));
        let (nx, ny, x, y) = (q(n.x), q(n.y), q(c.x), q(c.y));
        for s in [1i32, -1] {
            let s = Q::from_integer(BigInt::from(s));
            // e = n + s mu perp(n), perp(n) = (-ny, nx).
            let ex = &nx - &s * &mu * &ny;
            let ey = &ny + &s * &mu * &nx;
            let tau = &x * &ey - &y * &ex;
            out.push([ex, ey, tau]);
        }
    }
    out
}

fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

fn dot(a: &Vec3, b: &Vec3) -> Q {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// Whether the wrenches `ws` positively span `R^3`, by the brute force above.
pub fn positively_span(ws: &[Vec3]) -> bool {
    let mut rank3 = false;
    for i in 0..ws.len() {
        for j in i + 1..ws.len() {
            let c = cross(&ws[i], &ws[j]);
            if c.iter().all(Zero::is_zero) {
                continue;
            }
            let (mut pos, mut neg) = (false, false);
            for w in ws {
                let d = dot(&c, w);
                pos |= d.is_positive();
                neg |= d.is_negative();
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
/// code, and slow (use [`crate::is_force_closure`] for speed).
///
/// ```
/// use forceclosure::{reference, Grasp};
/// let g = Grasp::from_values(0.5, [[1.0, 0.0, -1.0, 0.0], [-1.0, 1.0, 1.0, -1.0], [-1.0, -1.0, 1.0, 1.0]])?;
/// assert_eq!(reference::salisbury_roth(g.cones()), forceclosure::is_force_closure(&g));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn salisbury_roth(cones: &[FrictionCone]) -> bool {
    positively_span(&wrenches(cones))
}
