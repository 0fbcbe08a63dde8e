//! The spatial L1 epsilon by brute force, to hold the library's hull to.
//!
//! The wrenches are the library's definition (`forceclosure::spatial::quality`), written
//! out again here in plain `f64` from the contacts' numbers: per unit normal force, the
//! rays `n / |n| + mu t_j / |n|`, given forces as given, the torsion torques
//! `+- g n / |n|`, each force `f` with the torque `(p - r) x f / L`.
//!
//! The measure is then the definition itself, on those `f64` wrenches taken exactly: every
//! six wrenches that span a hyperplane (their generalised cross product of differences is
//! not zero, in `num_bigint` integers) and have every other wrench on one side of it,
//! exactly, support a facet of the hull; the epsilon is the least distance from the origin
//! to those hyperplanes, and `0` when the origin is on or beyond one of them, when every
//! wrench lies on one hyperplane (a flat hull), or when no six wrenches span one. `O(m^7)` for `m` wrenches: a reference for a dozen or two.

use crate::spatial::{cross5, dot};
use crate::Exact;
use num_bigint::BigInt;
use num_traits::{Signed, ToPrimitive, Zero};

/// The unit-normal-force wrenches of the contacts, in the library's order (rays or given
/// forces, then the torsion pair), about `reference` (default the centroid of the
/// contact points) with torques over `length` (default the largest distance from the
/// reference to a contact, or 1).
pub fn quality_wrenches(
    contacts: &[forceclosure::spatial::SpatialContact],
    reference: Option<[f64; 3]>,
    length: Option<f64>,
) -> Vec<[f64; 6]> {
    use forceclosure::spatial::ContactForces;
    let count = contacts.len().max(1) as f64;
    let r = reference.unwrap_or_else(|| {
        let mut s = [0.0; 3];
        for c in contacts {
            for (k, x) in c.point().iter().enumerate() {
                s[k] += x / count;
            }
        }
        s
    });
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let rel = |p: [f64; 3]| [p[0] - r[0], p[1] - r[1], p[2] - r[2]];
    let l = length.unwrap_or_else(|| {
        let l = contacts
            .iter()
            .map(|c| norm(rel(c.point())))
            .fold(0.0, f64::max);
        if l > 0.0 {
            l
        } else {
            1.0
        }
    });
    let mut out = Vec::new();
    for c in contacts {
        let n = c.normal();
        let len = norm(n);
        let unit = n.map(|x| x / len);
        let d = rel(c.point());
        let mut push = |f: [f64; 3]| {
            let t = [
                d[1] * f[2] - d[2] * f[1],
                d[2] * f[0] - d[0] * f[2],
                d[0] * f[1] - d[1] * f[0],
            ];
            out.push([f[0], f[1], f[2], t[0] / l, t[1] / l, t[2] / l]);
        };
        match c.forces() {
            ContactForces::Pyramid { mu, tangents } => {
                for t in tangents {
                    push([0, 1, 2].map(|k| unit[k] + mu * (t[k] / len)));
                }
            }
            ContactForces::Given(forces) => forces.iter().for_each(|f| push(*f)),
            other => unreachable!("a contact the reference does not know: {other:?}"),
        }
        if c.torsion() > 0.0 {
            for s in [1.0, -1.0] {
                let t = unit.map(|u| s * (c.torsion() * u) / l);
                out.push([0.0, 0.0, 0.0, t[0], t[1], t[2]]);
            }
        }
    }
    out
}

/// The wrenches as integers, all scaled by one power of two, and that power: the wrenches
/// are the integers times `2^low`.
fn integers(w: &[[f64; 6]]) -> (Vec<[BigInt; 6]>, i64) {
    let exact: Vec<[Exact; 6]> = w.iter().map(|v| v.map(Exact::from_f64)).collect();
    let low = exact
        .iter()
        .flatten()
        .filter(|x| !x.mantissa.is_zero())
        .map(|x| x.exponent)
        .min()
        .unwrap_or(0);
    let ints = exact
        .into_iter()
        .map(|v| v.map(|x| x.mantissa << usize::try_from(x.exponent - low).unwrap_or(0)))
        .collect();
    (ints, low)
}

/// `2^scale a / sqrt(b)` for integers `a >= 0`, `b > 0` of any size, to about 2^-60
/// relative.
fn ratio_over_root(a: &BigInt, b: &BigInt, scale: i64) -> f64 {
    let top = |x: &BigInt, keep: u64| -> (f64, i64) {
        let bits = x.bits();
        let shift = bits.saturating_sub(keep);
        ((x >> shift).to_f64().unwrap_or(f64::INFINITY), shift as i64)
    };
    let (x, sa) = top(a, 62);
    let (y, mut sb) = top(b, 124);
    let mut y = y;
    if sb % 2 == 1 {
        y *= 2.0;
        sb -= 1;
    }
    let e = i32::try_from(sa - sb / 2 + scale).unwrap_or(i32::MAX);
    x / y.sqrt() * 2f64.powi(e / 2) * 2f64.powi(e - e / 2)
}

/// The L1 epsilon of the wrenches' hull by brute force (see the module docs), in the
/// units of the wrenches.
pub fn epsilon_l1(wrenches: &[[f64; 6]]) -> f64 {
    let (w, low) = integers(wrenches);
    let m = w.len();
    let mut least = f64::INFINITY;
    let mut idx = [0usize, 1, 2, 3, 4, 5];
    if m < 7 {
        return 0.0;
    }
    loop {
        let base = &w[idx[0]];
        let d: Vec<[BigInt; 6]> = idx[1..]
            .iter()
            .map(|&i| std::array::from_fn(|k| &w[i][k] - &base[k]))
            .collect();
        let n = cross5(&[&d[0], &d[1], &d[2], &d[3], &d[4]]);
        if n.iter().any(|x| !x.is_zero()) {
            let sides: Vec<BigInt> = w
                .iter()
                .map(|p| dot(&n, &std::array::from_fn(|k| &p[k] - &base[k])))
                .collect();
            if sides.iter().all(Zero::is_zero) {
                return 0.0; // every wrench on one hyperplane: a flat hull
            }
            let below = sides.iter().all(|s| !s.is_positive());
            let above = sides.iter().all(|s| !s.is_negative());
            if below || above {
                // The outward normal, and the origin's offset `N . (0 - base)` against it.
                let n = if below { n } else { n.map(|x| -x) };
                let h = dot(&n, base);
                if !h.is_positive() {
                    return 0.0; // the origin is on or beyond a facet's hyperplane
                }
                let squares = dot(&n, &n);
                // The scale of the integers cancels in the direction; `h` carries it once.
                least = least.min(ratio_over_root(&h, &squares, low));
            }
        }
        // The next six-subset in lexicographic order.
        let mut i = 6;
        loop {
            if i == 0 {
                return if least.is_finite() { least } else { 0.0 };
            }
            i -= 1;
            if idx[i] < m - 6 + i {
                idx[i] += 1;
                for j in i + 1..6 {
                    idx[j] = idx[j - 1] + 1;
                }
                break;
            }
        }
    }
}
