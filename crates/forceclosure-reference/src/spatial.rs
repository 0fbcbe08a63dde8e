//! Spatial grasps by brute force: whether primitive wrenches in `R^6` positively span it,
//! exactly, and exact checks of the two certificates a spatial test can give.
//!
//! Force closure holds iff no twist `c != 0` has `c . w >= 0` for every primitive wrench
//! `w` (Gordan). If the wrenches span `R^6` the cone of such twists is pointed, so it is
//! not `{0}` iff it has an extreme ray, and an extreme ray is orthogonal to five linearly
//! independent wrenches: the generalised cross product of those five (its entries the
//! signed 5x5 minors). Hence, for wrenches of rank 6, force closure iff for every five of
//! rank 5 their cross product `c` has products `c . w` of both signs; for rank below 6, a
//! twist orthogonal to the span is the certificate. `O(m^6)` for `m` wrenches: a
//! reference for a few dozen wrenches, not the product.
//!
//! The numbers are the exact values of the `f64` inputs: a ray `n + mu t` is computed
//! exactly (`mu t` is a product of two dyadics), its moment `p x e` too, and every
//! wrench is scaled by a power of two to integers before the determinants, which are
//! fraction-free (Bareiss) over `num_bigint`. The library's spatial code shares none of
//! this.

use crate::Exact;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};

/// A wrench `(f, p x f)` (or a pure torque), exact.
pub type Wrench = [Exact; 6];

fn q(x: f64) -> Exact {
    Exact::from_f64(x)
}

fn cross3(a: &[Exact; 3], b: &[Exact; 3]) -> [Exact; 3] {
    [
        &(&a[1] * &b[2]) - &(&a[2] * &b[1]),
        &(&a[2] * &b[0]) - &(&a[0] * &b[2]),
        &(&a[0] * &b[1]) - &(&a[1] * &b[0]),
    ]
}

/// The wrench of the force `e` (exact) at the point `p`.
pub fn force_wrench(p: [f64; 3], e: [Exact; 3]) -> Wrench {
    let [tx, ty, tz] = cross3(&p.map(q), &e);
    let [fx, fy, fz] = e;
    [fx, fy, fz, tx, ty, tz]
}

/// The wrenches of a contact at `p` whose friction pyramid is spanned by the rays
/// `n + mu t_j`, each computed exactly from the `f64` values.
pub fn pyramid_wrenches(p: [f64; 3], n: [f64; 3], mu: f64, tangents: &[[f64; 3]]) -> Vec<Wrench> {
    let (n, mu) = (n.map(q), q(mu));
    tangents
        .iter()
        .map(|t| {
            let e = [0, 1, 2].map(|k| &n[k] + &(&mu * &q(t[k])));
            force_wrench(p, e)
        })
        .collect()
}

/// The wrenches of explicitly given primitive forces at `p`.
pub fn force_wrenches(p: [f64; 3], forces: &[[f64; 3]]) -> Vec<Wrench> {
    forces.iter().map(|f| force_wrench(p, f.map(q))).collect()
}

/// Every primitive wrench of the library's validated contacts, computed here from their
/// numbers, in the library's order (each contact's rays or given forces, then its two
/// torsion torques when `g > 0`).
pub fn contact_wrenches(contacts: &[forceclosure::spatial::SpatialContact]) -> Vec<Wrench> {
    use forceclosure::spatial::ContactForces;
    let mut out = Vec::new();
    for c in contacts {
        match c.forces() {
            ContactForces::Pyramid { mu, tangents } => {
                out.extend(pyramid_wrenches(c.point(), c.normal(), *mu, tangents));
            }
            ContactForces::Given(forces) => out.extend(force_wrenches(c.point(), forces)),
            other => unreachable!("a contact the reference does not know: {other:?}"),
        }
        if c.torsion() > 0.0 {
            out.extend(torsion_wrenches(c.normal(), c.torsion()));
        }
    }
    out
}

/// A soft finger's torsion: the pure torques `(0, +g n)` and `(0, -g n)`.
pub fn torsion_wrenches(n: [f64; 3], g: f64) -> [Wrench; 2] {
    let g = q(g);
    let torque = n.map(|x| &g * &q(x));
    let zero = || Exact::from_f64(0.0);
    let minus = torque.clone().map(|t| -&t);
    let [a, b, c] = torque;
    let [d, e, f] = minus;
    [
        [zero(), zero(), zero(), a, b, c],
        [zero(), zero(), zero(), d, e, f],
    ]
}

/// The verdict of [`positively_span`], with its certificate when it is no.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Spanning {
    /// The wrenches positively span `R^6`: force closure.
    Spans,
    /// A twist `c != 0` with `c . w >= 0` for every wrench: not force closure (the grasp
    /// cannot resist the wrench `-c`).
    Blocked(Box<Wrench>),
}

/// `w` scaled by a power of two to integers (a positive factor: no sign changes).
fn integers(w: &Wrench) -> [BigInt; 6] {
    let low = w
        .iter()
        .filter(|x| !x.mantissa.is_zero())
        .map(|x| x.exponent)
        .min()
        .unwrap_or(0);
    w.clone()
        .map(|x| x.mantissa << usize::try_from(x.exponent - low).unwrap_or(0))
}

/// The rank of integer rows, by fraction-free elimination (Bareiss): every division is
/// exact.
fn rank(rows: &[[BigInt; 6]]) -> usize {
    let mut m: Vec<Vec<BigInt>> = rows.iter().map(|r| r.to_vec()).collect();
    let (mut r, mut prev) = (0usize, BigInt::from(1));
    for col in 0..6 {
        let Some(p) = (r..m.len()).find(|&i| !m[i][col].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        for i in r + 1..m.len() {
            for j in col + 1..6 {
                let v = &m[r][col] * &m[i][j] - &m[i][col] * &m[r][j];
                m[i][j] = v / &prev;
            }
            m[i][col] = BigInt::zero();
        }
        prev = m[r][col].clone();
        r += 1;
        if r == m.len() {
            break;
        }
    }
    r
}

/// The determinant of a square integer matrix (Bareiss).
pub(crate) fn det(mut m: Vec<Vec<BigInt>>) -> BigInt {
    let n = m.len();
    let (mut sign, mut prev) = (1i32, BigInt::from(1));
    for k in 0..n {
        let Some(p) = (k..n).find(|&i| !m[i][k].is_zero()) else {
            return BigInt::zero();
        };
        if p != k {
            m.swap(p, k);
            sign = -sign;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let v = &m[k][k] * &m[i][j] - &m[i][k] * &m[k][j];
                m[i][j] = v / &prev;
            }
        }
        prev = m[k][k].clone();
    }
    if sign < 0 {
        -prev
    } else {
        prev
    }
}

/// The generalised cross product of five rows of `R^6`: `c_k = (-1)^k` times the minor
/// without column `k`, so that `c . w = det[rows; w]`.
pub(crate) fn cross5(rows: &[&[BigInt; 6]; 5]) -> [BigInt; 6] {
    std::array::from_fn(|k| {
        let minor: Vec<Vec<BigInt>> = rows
            .iter()
            .map(|r| (0..6).filter(|&j| j != k).map(|j| r[j].clone()).collect())
            .collect();
        let d = det(minor);
        // Expanding det[rows; w] along its last row: the sign of w_k's cofactor.
        if (k + 5) % 2 == 0 {
            d
        } else {
            -d
        }
    })
}

pub(crate) fn dot(a: &[BigInt; 6], b: &[BigInt; 6]) -> BigInt {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn exact_twist(c: [BigInt; 6]) -> Wrench {
    c.map(|mantissa| Exact {
        mantissa,
        exponent: 0,
    })
}

/// Whether `wrenches` positively span `R^6`, by the brute force of the module docs, with
/// a separating twist when they do not.
pub fn positively_span(wrenches: &[Wrench]) -> Spanning {
    let rows: Vec<[BigInt; 6]> = wrenches.iter().map(integers).collect();
    let r = rank(&rows);
    if r < 6 {
        // A basis of the span, completed by unit vectors to five independent rows: their
        // cross product is orthogonal to every wrench.
        let mut basis: Vec<[BigInt; 6]> = Vec::new();
        for row in &rows {
            let mut with = basis.clone();
            with.push(row.clone());
            if rank(&with) > basis.len() {
                basis = with;
            }
        }
        for k in 0..6 {
            if basis.len() == 5 {
                break;
            }
            let unit: [BigInt; 6] = std::array::from_fn(|j| BigInt::from(i32::from(j == k)));
            let mut with = basis.clone();
            with.push(unit);
            if rank(&with) > basis.len() {
                basis = with;
            }
        }
        let five = [&basis[0], &basis[1], &basis[2], &basis[3], &basis[4]];
        return Spanning::Blocked(Box::new(exact_twist(cross5(&five))));
    }
    let m = rows.len();
    let mut idx = [0usize, 1, 2, 3, 4];
    loop {
        let five = idx.map(|i| &rows[i]);
        let c = cross5(&five);
        if c.iter().any(|x| !x.is_zero()) {
            let (mut pos, mut neg) = (false, false);
            for w in &rows {
                let d = dot(&c, w);
                pos |= d.is_positive();
                neg |= d.is_negative();
            }
            if !neg {
                return Spanning::Blocked(Box::new(exact_twist(c)));
            }
            if !pos {
                return Spanning::Blocked(Box::new(exact_twist(c.map(|x| -x))));
            }
        }
        // The next five indices in lexicographic order.
        let mut k = 4;
        loop {
            if idx[k] < m - 5 + k {
                idx[k] += 1;
                for j in k + 1..5 {
                    idx[j] = idx[j - 1] + 1;
                }
                break;
            }
            if k == 0 {
                return Spanning::Spans;
            }
            k -= 1;
        }
    }
}

/// Whether `c` certifies that `wrenches` are not force closure: `c != 0` and
/// `c . w >= 0` for every wrench, exactly.
pub fn is_separating_twist(wrenches: &[Wrench], c: &Wrench) -> bool {
    let nonzero = c.iter().any(|x| x.signum() != 0);
    let dot = |w: &Wrench| {
        w.iter()
            .zip(c)
            .fold(Exact::from_f64(0.0), |s, (a, b)| &s + &(a * b))
    };
    nonzero && wrenches.iter().all(|w| dot(w).signum() >= 0)
}

/// Whether `weights` certify that `wrenches` are force closure: every weight strictly
/// positive, `sum weights_i wrenches_i = 0` exactly, and the wrenches span `R^6`.
pub fn is_positive_dependence(wrenches: &[Wrench], weights: &[Exact]) -> bool {
    if wrenches.len() != weights.len() || weights.iter().any(|l| l.signum() <= 0) {
        return false;
    }
    let zero = (0..6).all(|k| {
        wrenches
            .iter()
            .zip(weights)
            .fold(Exact::from_f64(0.0), |s, (w, l)| &s + &(&w[k] * l))
            .signum()
            == 0
    });
    let rows: Vec<[BigInt; 6]> = wrenches.iter().map(integers).collect();
    zero && rank(&rows) == 6
}

/// Whether the library's certificate of force closure on circular cones holds, computed
/// here from the contacts' numbers: every force `f_i` strictly inside its cone (for
/// `mu > 0`: `f . n > 0` and `|f x n|^2 < mu^2 (f . n)^2`, Lagrange's identity written
/// with a cross product rather than the library's `|f|^2 |n|^2 - (f . n)^2`; for
/// `mu = 0`: `f x n = 0` and `f . n > 0`), torques only at soft fingers, the wrenches in
/// equilibrium, and the six columns of the grasp map admissible and of rank 6.
pub fn is_coulomb_force_closure_certificate(
    contacts: &[forceclosure::spatial::coulomb::CoulombContact],
    certificate: &forceclosure::spatial::coulomb::CoulombForces,
) -> bool {
    use forceclosure::spatial::coulomb::GraspColumn;
    if certificate.forces.len() != contacts.len() || certificate.torsions.len() != contacts.len() {
        return false;
    }
    let mut total: Vec<Exact> = (0..6).map(|_| q(0.0)).collect();
    for ((c, f), s) in contacts
        .iter()
        .zip(&certificate.forces)
        .zip(&certificate.torsions)
    {
        let f = f.clone().map(|x| Exact::from_dyadic(&x));
        let s = Exact::from_dyadic(s);
        let (n, p, mu) = (c.normal().map(q), c.point().map(q), q(c.mu()));
        let along = crate::dot(&f, &n);
        let side = cross3(&f, &n);
        let inside = if mu.signum() == 0 {
            side.iter().all(|x| x.signum() == 0) && along.signum() > 0
        } else {
            along.signum() > 0
                && (&(&(&mu * &mu) * &(&along * &along)) - &crate::dot(&side, &side)).signum() > 0
        };
        if !inside || (c.torsion() == 0.0 && s.signum() != 0) {
            return false;
        }
        let moment = cross3(&p, &f);
        for i in 0..3 {
            total[i] = &total[i] + &f[i];
            total[3 + i] = &(&total[3 + i] + &moment[i]) + &(&s * &n[i]);
        }
    }
    if total.iter().any(|x| x.signum() != 0) {
        return false;
    }
    let mut rows = Vec::new();
    for column in &certificate.spanning {
        let wrench = match *column {
            GraspColumn::Force { contact, axis } => {
                let Some(c) = contacts.get(contact).filter(|c| c.mu() > 0.0 && axis < 3) else {
                    return false;
                };
                let mut e = [q(0.0), q(0.0), q(0.0)];
                e[axis] = q(1.0);
                force_wrench(c.point(), e)
            }
            GraspColumn::Normal { contact } => {
                let Some(c) = contacts.get(contact).filter(|c| c.mu() == 0.0) else {
                    return false;
                };
                force_wrench(c.point(), c.normal().map(q))
            }
            GraspColumn::Torsion { contact } => {
                let Some(c) = contacts.get(contact).filter(|c| c.torsion() > 0.0) else {
                    return false;
                };
                let [x, y, z] = c.normal().map(q);
                [q(0.0), q(0.0), q(0.0), x, y, z]
            }
            _ => return false,
        };
        rows.push(integers(&wrench));
    }
    rank(&rows) == 6
}

/// Whether the twist `c = (v, w) != 0` proves, here, that the contacts' circular cones are
/// not force closure: `g = v + w x p` has `g . n >= 0` and `mu^2 |g x n|^2 <= (g . n)^2`
/// at every contact, and `w . n = 0` at every soft finger.
pub fn is_coulomb_separating_twist(
    contacts: &[forceclosure::spatial::coulomb::CoulombContact],
    c: &[forceclosure::predicates::Dyadic; 6],
) -> bool {
    let c = c.clone().map(|x| Exact::from_dyadic(&x));
    if c.iter().all(|x| x.signum() == 0) {
        return false;
    }
    let v = [c[0].clone(), c[1].clone(), c[2].clone()];
    let w = [c[3].clone(), c[4].clone(), c[5].clone()];
    contacts.iter().all(|k| {
        let (n, p, mu) = (k.normal().map(q), k.point().map(q), q(k.mu()));
        let turn = cross3(&w, &p);
        let g = [0, 1, 2].map(|i| &v[i] + &turn[i]);
        let along = crate::dot(&g, &n);
        let side = cross3(&g, &n);
        let held = along.signum() >= 0
            && (&(&along * &along) - &(&(&mu * &mu) * &crate::dot(&side, &side))).signum() >= 0;
        held && (k.torsion() == 0.0 || crate::dot(&w, &n).signum() == 0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four tangents `(+-1, 0, 0)`, `(0, +-1, 0)` about a normal along z.
    const SQUARE: [[f64; 3]; 4] = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
    ];

    fn verdict(w: &[Wrench]) -> bool {
        match positively_span(w) {
            Spanning::Spans => true,
            Spanning::Blocked(c) => {
                assert!(is_separating_twist(w, &c), "the twist certifies nothing");
                false
            }
        }
    }

    /// Two soft fingers at `(0, 0, 0)` and `(r, 0, 1)`, squeezing along z.
    fn offset_pair(r: f64, mu: f64, g: f64) -> Vec<Wrench> {
        let mut w = pyramid_wrenches([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], mu, &SQUARE);
        w.extend(pyramid_wrenches(
            [r, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            mu,
            &SQUARE,
        ));
        w.extend(torsion_wrenches([0.0, 0.0, 1.0], g));
        w.extend(torsion_wrenches([0.0, 0.0, -1.0], g));
        w
    }

    #[test]
    fn two_hard_contacts_are_never_force_closure() {
        for (mu, p2) in [
            (0.5, [0.0, 0.0, 1.0]),
            (3.0, [0.3, -0.2, 2.0]),
            (100.0, [1.0, 1.0, 1.0]),
        ] {
            let mut w = pyramid_wrenches([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], mu, &SQUARE);
            w.extend(pyramid_wrenches(p2, [0.0, 0.0, -1.0], mu, &SQUARE));
            assert!(!verdict(&w));
        }
    }

    #[test]
    fn antipodal_soft_fingers_are_force_closure() {
        assert!(verdict(&offset_pair(0.0, 0.5, 0.1)));
        // Without torsion, or without friction, they are not.
        assert!(!verdict(&offset_pair(0.0, 0.5, 0.0)));
        assert!(!verdict(&offset_pair(0.0, 0.0, 0.1)));
    }

    #[test]
    fn coplanar_frictionless_fingers_with_concurrent_normals_are_not() {
        let s = 3f64.sqrt() / 2.0;
        let mut w = Vec::new();
        for (p, n) in [
            ([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
            ([-0.5, s, 0.0], [0.5, -s, 0.0]),
            ([-0.5, -s, 0.0], [0.5, s, 0.0]),
        ] {
            w.extend(pyramid_wrenches(p, n, 0.0, &SQUARE));
        }
        assert!(!verdict(&w));
    }

    /// The line between the contacts leans by `atan(r)` from both normals: force closure
    /// iff `mu > r`, marginal (not force closure) at `mu = r` exactly.
    #[test]
    fn offset_soft_fingers_need_mu_above_the_lean() {
        for r in [0.5, 0.25, 0.75] {
            assert!(!verdict(&offset_pair(r, r, 0.1)), "r = {r}");
            assert!(verdict(&offset_pair(r, r.next_up(), 0.1)), "r = {r}");
            assert!(!verdict(&offset_pair(r, r.next_down(), 0.1)), "r = {r}");
        }
    }

    #[test]
    fn certificates_are_checked_exactly() {
        let w = offset_pair(0.0, 0.5, 0.1);
        // Equal weights on the pyramid rays and the torsion pairs: each contact's rays sum
        // to 4 n, the two contacts' to zero; the torsions cancel in pairs.
        let ones = vec![Exact::from_f64(1.0); w.len()];
        assert!(is_positive_dependence(&w, &ones));
        let mut zero_weight = ones.clone();
        zero_weight[0] = Exact::from_f64(0.0);
        assert!(!is_positive_dependence(&w, &zero_weight));
        let mut unbalanced = ones;
        unbalanced[0] = Exact::from_f64(2.0);
        assert!(!is_positive_dependence(&w, &unbalanced));
        // A twist that some wrench opposes certifies nothing, nor does zero.
        let mut c: Wrench = std::array::from_fn(|_| Exact::from_f64(0.0));
        assert!(!is_separating_twist(&w, &c));
        c[2] = Exact::from_f64(1.0); // pushing along +z: the upper finger resists it
        assert!(!is_separating_twist(&w, &c));
    }
}
