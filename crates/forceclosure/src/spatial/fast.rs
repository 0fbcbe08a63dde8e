//! The floating-point stage in front of the exact simplex: the same phase 1 (`W mu = -W 1`,
//! `mu >= 0`, module docs of `exact.rs`) in `f64` on the rounded wrenches, whose final
//! basis is only a candidate; the verdict comes from signs the error bound of
//! [`crate::predicates::filter::Bounded`] certifies, on the exact wrenches:
//!
//! * **force closure**, when the phase ends feasible on six wrenches `B`: `det B != 0`
//!   (so the wrenches span `R^6`) and `x = B^-1 b >= 0` for `b = -sum_j w_j`, read by
//!   Cramer's rule as the signs of `det B` and of `det B[i := b] = c^(i) . b` (the
//!   cofactors of the other five). Then `lambda = 1` off the basis and `1 + x_i >= 1` on
//!   it is strictly positive with `W lambda = 0`: statement 2 of the notes.
//! * **not force closure**, when the phase ends infeasible with five wrenches in the basis:
//!   their cofactors `c` (the generalised cross product) have `c . w = det[B_5, w]`, and if
//!   every one is `>= 0` (those of the five are exact zeros), some `> 0`, or every one
//!   `<= 0`, some `< 0`, then `c` or `-c` separates: statement 3.
//!
//! Anything else (an uncertain sign, an exact zero the bound cannot certify, a leaf out
//! of the filter's range, a basis of another shape, too many pivots) returns `None`, and
//! the exact simplex decides. So the stage changes the time, never the verdict.

use crate::predicates::filter::Bounded;
use crate::predicates::spatial::{
    cofactors, cramer_numerators, dot6, sum_wrenches, wrench_entries, WrenchLeaves,
};
use crate::predicates::{Dyadic, Ring, Sign};

/// A wrench whose product with a twist is below this, relative to both lengths, is taken
/// as orthogonal to it (a choice of candidate only).
const TIGHT: f64 = 1e-9;
/// Pivots the floating-point phase may take before it gives the grasp to the exact path.
const MAX_PIVOTS: usize = 200;

/// The verdict, when the floating-point stage can certify it.
pub(super) fn decide(leaves: &[WrenchLeaves]) -> Option<bool> {
    let m = leaves.len();
    if m < 7 {
        // Fewer than seven vectors never positively span R^6.
        return Some(false);
    }
    // The wrenches once, with their error bounds; their values are the rounded wrenches.
    let w: Vec<[Bounded; 6]> = leaves.iter().map(wrench_entries::<Bounded>).collect();
    let rounded: Vec<[f64; 6]> = w.iter().map(|w| w.map(Bounded::value)).collect();
    if rounded.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    match phase_one(&rounded)? {
        Candidate::Feasible(basis) => certify_closure(&w, &basis).then_some(true),
        Candidate::Infeasible(five) => certify_twist(leaves, &w, &five).then_some(false),
    }
}

enum Candidate {
    /// The phase ended feasible on these six wrench columns.
    Feasible([usize; 6]),
    /// It ended infeasible: five wrenches that the phase's separating twist (its optimal
    /// duals) leaves tight and that are independent in floating point.
    Infeasible([usize; 5]),
}

/// Phase 1 in `f64` (Dantzig's rule, ties to the lowest index); tolerances choose the
/// candidate only.
fn phase_one(w: &[[f64; 6]]) -> Option<Candidate> {
    let m = w.len();
    let width = m + 7;
    let rhs = m + 6;
    let mut t = vec![0.0f64; 7 * width];
    let scale = w.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    if scale == 0.0 {
        return None;
    }
    let mut flips = [false; 6];
    for i in 0..6 {
        let b: f64 = -w.iter().map(|c| c[i]).sum::<f64>();
        flips[i] = b < 0.0;
        let s = if b < 0.0 { -1.0 } else { 1.0 };
        for (j, c) in w.iter().enumerate() {
            t[i * width + j] = s * c[i] / scale;
        }
        t[i * width + m + i] = 1.0;
        t[i * width + rhs] = s * b / scale;
    }
    for j in (0..m).chain([rhs]) {
        t[6 * width + j] = -(0..6).map(|i| t[i * width + j]).sum::<f64>();
    }
    let mut basis: [usize; 6] = std::array::from_fn(|i| m + i);
    let tolerance = 1e-11;
    for _ in 0..MAX_PIVOTS {
        let (mut s, mut best) = (None, -tolerance);
        for j in 0..m + 6 {
            if t[6 * width + j] < best {
                (s, best) = (Some(j), t[6 * width + j]);
            }
        }
        let Some(s) = s else {
            let infeasible = t[6 * width + rhs] < -1e-9;
            let wrench_columns = basis.iter().filter(|&&v| v < m).count();
            if !infeasible {
                return (wrench_columns == 6).then_some(Candidate::Feasible(basis));
            }
            // The duals y_i = 1 - r(a_i), the twist c_i = -s_i y_i (rows' flips s_i).
            let twist: [f64; 6] = std::array::from_fn(|i| {
                let y = 1.0 - t[6 * width + m + i];
                if flips[i] {
                    y
                } else {
                    -y
                }
            });
            return tight_five(w, &twist).map(Candidate::Infeasible);
        };
        let mut leave: Option<(usize, f64)> = None;
        for i in 0..6 {
            let a = t[i * width + s];
            if a > tolerance {
                let ratio = t[i * width + rhs] / a;
                if leave.is_none_or(|(_, r)| ratio < r) {
                    leave = Some((i, ratio));
                }
            }
        }
        let (r, _) = leave?;
        let pivot = t[r * width + s];
        for j in 0..width {
            t[r * width + j] /= pivot;
        }
        for i in (0..7).filter(|&i| i != r) {
            let f = t[i * width + s];
            if f != 0.0 {
                for j in 0..width {
                    t[i * width + j] -= f * t[r * width + j];
                }
            }
        }
        basis[r] = s;
    }
    None
}

/// Five wrenches, independent in floating point, orthogonal to a twist of the cone of
/// separating twists reached from `twist` (the phase's optimal duals): an extreme ray of
/// that cone, orthogonal to five independent wrenches, as its exact certificate needs.
///
/// The wrenches `twist` leaves tight (relative margin below `1e-9`) stay tight while the
/// twist moves along a direction orthogonal to them and to itself, away from the least
/// margin among the others, until one more is tight: at most five steps (ray shooting in
/// the cone). Floating point throughout; the exact signs decide afterwards.
fn tight_five(w: &[[f64; 6]], twist: &[f64; 6]) -> Option<[usize; 5]> {
    let dot = |a: &[f64; 6], b: &[f64; 6]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let norm = |v: &[f64; 6]| dot(v, v).sqrt();
    let lengths: Vec<f64> = w.iter().map(norm).collect();
    let mut c = *twist;
    let mut chosen: Vec<usize> = Vec::new();
    // An orthonormal basis of the chosen wrenches' span.
    let mut q: Vec<[f64; 6]> = Vec::new();
    let orthogonal_part = |v: &[f64; 6], q: &[[f64; 6]]| {
        let mut v = *v;
        for u in q {
            let d = dot(&v, u);
            for (x, y) in v.iter_mut().zip(u) {
                *x -= d * y;
            }
        }
        v
    };
    for _ in 0..24 {
        let nc = norm(&c);
        if nc.is_nan() || nc <= 0.0 {
            return None;
        }
        // Take every newly tight wrench that is independent of those chosen.
        for (j, v) in w.iter().enumerate() {
            if chosen.len() == 5 || chosen.contains(&j) || lengths[j] == 0.0 {
                continue;
            }
            if (dot(&c, v) / (nc * lengths[j])).abs() < TIGHT {
                let r = orthogonal_part(v, &q);
                let nr = norm(&r);
                if nr > 1e-7 * lengths[j] {
                    q.push(r.map(|x| x / nr));
                    chosen.push(j);
                }
            }
        }
        if chosen.len() == 5 {
            return Some(std::array::from_fn(|k| chosen[k]));
        }
        // The direction away from the other wrench of least relative margin, orthogonal
        // to the chosen span and to c (the next one when that wrench lies in their span).
        let mut others: Vec<(usize, f64)> = w
            .iter()
            .enumerate()
            .filter(|&(j, _)| !chosen.contains(&j) && lengths[j] > 0.0)
            .map(|(j, v)| (j, dot(&c, v) / lengths[j]))
            .filter(|&(_, margin)| margin > 0.0)
            .collect();
        others.sort_by(|a, b| a.1.total_cmp(&b.1));
        let mut with_c = q.clone();
        with_c.push(c.map(|x| x / nc));
        let d = others.iter().find_map(|&(k, _)| {
            let p = orthogonal_part(&w[k], &with_c);
            (norm(&p) > 1e-9 * lengths[k]).then(|| p.map(|x| -x))
        });
        let d = d?;
        // The longest step that keeps every margin >= 0.
        let step = w
            .iter()
            .enumerate()
            .filter(|&(j, v)| {
                !chosen.contains(&j) && (dot(&c, v) / (nc * lengths[j])).abs() >= TIGHT
            })
            .filter_map(|(_, v)| {
                let slope = dot(&d, v);
                (slope < 0.0).then(|| dot(&c, v) / -slope)
            })
            .fold(f64::INFINITY, f64::min);
        if !step.is_finite() {
            return None;
        }
        for (x, y) in c.iter_mut().zip(&d) {
            *x += step * y;
        }
    }
    None
}

/// The certified signs of the force-closure certificate of the module docs.
fn certify_closure(w: &[[Bounded; 6]], basis: &[usize; 6]) -> bool {
    // (A leaf out of the filter's range poisons every value it enters: no sign is then
    // certified, and the exact path decides.)
    let b = sum_wrenches(w).map(|x| Ring::neg(&x));
    let columns: [&[Bounded; 6]; 6] = basis.map(|j| &w[j]);
    let (numerators, det) = cramer_numerators(columns, &b);
    let Some(d) = det.certified_sign().filter(|&d| d != Sign::Zero) else {
        return false;
    };
    // x_i = det B[i := b] / det B >= 0 for every i.
    numerators.iter().all(|n| match n.certified_sign() {
        Some(s) => s == Sign::Zero || s == d,
        None => false,
    })
}

/// The certified signs of the twist certificate of the module docs; a product the bound
/// cannot certify (an exact zero, typically: every wrench at a point on the axis of the
/// twist's rotation) is evaluated exactly, in dyadic arithmetic, which is still far
/// cheaper than the exact simplex.
fn certify_twist(leaves: &[WrenchLeaves], w: &[[Bounded; 6]], five: &[usize; 5]) -> bool {
    // (A leaf out of the filter's range poisons every value it enters: no sign is then
    // certified, and the exact evaluation decides it.)
    let c = cofactors(five.map(|j| &w[j]));
    let mut exact: Option<[Dyadic; 6]> = None;
    let (mut positive, mut negative) = (false, false);
    // Exact zeros known without arithmetic. The forces at one point form a space of
    // dimension 3 (`f -> (f, p x f)` is linear): three of the five at a point `B` span
    // every force there (or the five are dependent and `c = 0`), so `c` is orthogonal to
    // every force at `B`. If two more act at a point `A`, the rotation about the line
    // `AB` is orthogonal to all five, so it is `c` up to a factor (the five, if
    // independent, leave one direction): orthogonal to every force at `A` too. Either
    // way `det[B_5, w] = 0` exactly for every force at those points.
    let at = |p: [f64; 3]| {
        five.iter()
            .filter(|&&k| leaves[k].point() == Some(p))
            .count()
    };
    let points = || five.iter().filter_map(|&k| leaves[k].point());
    let spans_a_point = points().any(|p| at(p) >= 3);
    let spanned: Vec<[f64; 3]> = points()
        .filter(|&p| at(p) >= 3 || (spans_a_point && at(p) >= 2))
        .collect();
    for (j, wj) in w.iter().enumerate() {
        if five.contains(&j) {
            continue; // det[B_5, w] with w among them: an exact zero.
        }
        if leaves[j].point().is_some_and(|p| spanned.contains(&p)) {
            continue; // A force at a point where three of the five span the forces.
        }
        let sign = dot6(&c, wj).certified_sign().unwrap_or_else(|| {
            let c = exact.get_or_insert_with(|| {
                let five: [[Dyadic; 6]; 5] = five.map(|k| wrench_entries::<Dyadic>(&leaves[k]));
                cofactors(std::array::from_fn(|k| &five[k]))
            });
            dot6(c, &wrench_entries::<Dyadic>(&leaves[j])).sign()
        });
        match sign {
            Sign::Positive => positive = true,
            Sign::Negative => negative = true,
            Sign::Zero => {}
        }
        if positive && negative {
            return false;
        }
    }
    positive || negative
}

#[cfg(test)]
mod tests {
    use super::super::{explain, wrench_leaves, SpatialContact};
    use rand::{Rng, SeedableRng};

    /// The stage decides almost every random grasp of three to five contacts, and always
    /// as the exact simplex does. (Two hard contacts, whose wrenches never span, go to the
    /// exact path: the stage certifies no twist orthogonal to every wrench.)
    #[test]
    fn the_stage_decides_random_grasps_as_the_exact_simplex() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let (mut decided, mut holding, total) = (0, 0, 300);
        for k in 0..total {
            let contacts: Vec<SpatialContact> = (0..3 + k % 3)
                .map(|_| {
                    let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
                    let c = SpatialContact::with_sides(
                        v,
                        v.map(|x| -x),
                        rng.random_range(0.1..1.0),
                        4 + k % 5,
                    )
                    .unwrap();
                    if rng.random_bool(0.3) {
                        c.with_torsion(0.2).unwrap()
                    } else {
                        c
                    }
                })
                .collect();
            let exact = explain(&contacts).force_closure;
            if let Some(fast) = super::decide(&wrench_leaves(&contacts)) {
                assert_eq!(fast, exact, "{contacts:?}");
                decided += 1;
                holding += usize::from(fast);
            }
        }
        eprintln!("{decided} of {total} decided, {holding} force closure");
        assert!(decided >= total * 9 / 10, "{decided} of {total} decided");
        assert!(
            holding > 30 && decided - holding > 30,
            "{holding} of {decided}"
        );
    }
}
