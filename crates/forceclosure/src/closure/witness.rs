//! The certificates read off a decision, exactly: the external wrench a grasp that is not
//! force closure cannot resist, and the balanced strictly positive combination of edge
//! wrenches that proves force closure.

use super::{Decision, DualConfiguration};
use crate::contact::Point;
use crate::predicates::{cross3, det3, wrench, Dyadic, Sign};

/// The external wrench the grasp cannot resist, exactly: a nonzero `c` with `c . w >= 0`
/// for every primitive wrench `w` (about the coordinate origin), read off a decision that
/// is not force closure.
pub(crate) fn unresisted_wrench(
    cfg: &mut DualConfiguration<'_>,
    decision: Decision,
    origin: Point,
) -> Option<[Dyadic; 3]> {
    let w = |cfg: &DualConfiguration<'_>, i: usize| wrench(cfg.edge(i));
    match decision {
        Decision::ForceClosure => None,
        Decision::AllSameSign(s) => {
            // Every moment about o has sign s: c = s (oy, -ox, 1), since
            // c . w = s ((c - o) x f) in the original frame.
            let d = |x: f64| Dyadic::from_f64(x).unwrap_or(Dyadic::ZERO);
            let c = [d(origin.y), d(-origin.x), d(1.0)];
            Some(if s == Sign::Negative {
                c.map(|v| v.neg())
            } else {
                c
            })
        }
        Decision::Separated {
            p,
            q,
            positive_left,
        } => {
            // c = sigma (w_p x w_q), c . w_k = sigma det[w_p; w_q; w_k] (notes, section 3:
            // the cross product is frame independent because the origin map is unimodular).
            let sigma = cfg.moment(p).times(cfg.moment(q));
            let sigma = if positive_left { sigma } else { sigma.flip() };
            let c = cross3(&w(cfg, p), &w(cfg, q));
            Some(if sigma == Sign::Negative {
                c.map(|v| v.neg())
            } else {
                c
            })
        }
        Decision::Collinear => {
            // Every wrench lies in one plane through 0: its normal has c . w = 0 for all.
            let n = cfg.len();
            let ws: Vec<[Dyadic; 3]> = (0..n).map(|i| w(cfg, i)).collect();
            for i in 0..n {
                for j in i + 1..n {
                    let c = cross3(&ws[i], &ws[j]);
                    if c.iter().any(|v| v.sign() != Sign::Zero) {
                        return Some(c);
                    }
                }
            }
            // All wrenches parallel: any vector orthogonal to the first.
            let unit = |k: usize| {
                let mut e = [Dyadic::ZERO, Dyadic::ZERO, Dyadic::ZERO];
                e[k] = Dyadic::from_f64(1.0).unwrap_or(Dyadic::ZERO);
                e
            };
            (0..3)
                .map(|k| cross3(&ws[0], &unit(k)))
                .find(|c| c.iter().any(|v| v.sign() != Sign::Zero))
        }
    }
}

/// Strictly positive weights `lambda` with `sum lambda_k w_k = 0`, exactly, for a
/// configuration that is force closure, and three edges whose wrenches have a nonzero
/// determinant: together the certificate (the balanced combination makes the conic hull
/// a linear subspace, and the three independent wrenches make that subspace `R^3`).
///
/// For each edge `j`, `-w_j` lies in the cone of the other wrenches (force closure), hence
/// (Caratheodory) in the cone of three linearly independent ones; Cramer's rule, scaled by
/// `|det|`, gives nonnegative dyadic weights with weight `|det| > 0` on `w_j`. The sum over
/// all `j` is strictly positive everywhere. The triples are found with the cached signs;
/// only the chosen ones are evaluated exactly.
pub(crate) fn equilibrium_weights(
    cfg: &mut DualConfiguration<'_>,
) -> Option<(Vec<Dyadic>, [usize; 3])> {
    let n = cfg.len();
    let ws: Vec<[Dyadic; 3]> = (0..n).map(|i| wrench(cfg.edge(i))).collect();
    cfg.remember_all_dets();
    let mut lambda = vec![Dyadic::ZERO; n];
    let mut spanning = None;
    for j in 0..n {
        let others: Vec<usize> = (0..n).filter(|&i| i != j).collect();
        let mut found = None;
        'search: for (x, &a) in others.iter().enumerate() {
            for (y, &b) in others.iter().enumerate().skip(x + 1) {
                for &c in others.iter().skip(y + 1) {
                    let d = cfg.det_sign(a, b, c);
                    if d == Sign::Zero {
                        continue;
                    }
                    // Cramer: -w_j = alpha w_a + beta w_b + gamma w_c with
                    // alpha = -det[w_j; w_b; w_c] / D, and so on.
                    let ok = [
                        cfg.det_sign(j, b, c),
                        cfg.det_sign(a, j, c),
                        cfg.det_sign(a, b, j),
                    ]
                    .iter()
                    .all(|s| s.times(d) != Sign::Positive);
                    if ok {
                        found = Some((a, b, c, d));
                        break 'search;
                    }
                }
            }
        }
        let (a, b, c, d) = found?;
        spanning.get_or_insert([a, b, c]);
        let flip = |v: Dyadic| if d == Sign::Negative { v } else { v.neg() };
        let det_abc = det3(&ws[a], &ws[b], &ws[c]);
        let abs_d = if d == Sign::Negative {
            det_abc.neg()
        } else {
            det_abc
        };
        let alpha = flip(det3(&ws[j], &ws[b], &ws[c]));
        let beta = flip(det3(&ws[a], &ws[j], &ws[c]));
        let gamma = flip(det3(&ws[a], &ws[b], &ws[j]));
        lambda[j] = &lambda[j] + &abs_d;
        lambda[a] = &lambda[a] + &alpha;
        lambda[b] = &lambda[b] + &beta;
        lambda[c] = &lambda[c] + &gamma;
    }
    Some((lambda, spanning?))
}
