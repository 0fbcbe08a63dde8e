//! The exact decision of positive spanning in `R^6`, with its certificate: integer
//! arithmetic only, fraction-free (every division exact), so that the certificate it
//! returns is exact and checkable with additions and multiplications.
//!
//! The wrenches `w_j` are the columns of `W` (6 x m), scaled by one power of two to
//! integers. Statement 2 of the spatial notes: force closure iff `W` has rank 6 and some
//! `lambda` with every entry positive has `W lambda = 0`; scaling, `lambda >= 1`. With
//! `lambda = 1 + mu`, that is the feasibility of `W mu = -W 1`, `mu >= 0`: phase 1 of the
//! simplex method (artificial variables, Bland's rule, so it terminates). Feasible: the
//! weights `1 + mu`. Infeasible: the phase's optimal duals `y` give a twist `c` with
//! `c . w_j >= 0` for every `j` and `sum_j c . w_j > 0` (Farkas), so `c != 0`. Rank below
//! 6: a twist orthogonal to every wrench, from the elimination that finds the rank.
//!
//! The tableau is kept fraction-free (Edmonds' integer pivoting): every entry is an
//! integer, the true values being the entries over the last pivot `d > 0`; a pivot on
//! `(r, s)` replaces `T_ij` by `(T_ij T_rs - T_is T_rj) / d`, an exact division (the
//! entries are minors of the initial tableau).

use dashu_int::IBig;

/// What the exact decision found, in the scaled integers.
pub(super) enum Decision {
    /// Positive integer weights, one per wrench, with `sum weights_j w_j = 0`; the
    /// wrenches span `R^6`.
    Weights(Vec<IBig>),
    /// A twist `c != 0` with `c . w_j >= 0` for every wrench.
    Twist([IBig; 6]),
}

/// Whether the columns positively span `R^6`, with the certificate.
pub(super) fn decide(columns: &[[IBig; 6]]) -> Decision {
    decide_from(columns, &mut Vec::new())
}

/// [`decide`], the simplex starting from the basis of the wrench columns in `start` (the
/// floating-point phase's final basis; other entries are ignored) when that basis is
/// nonsingular and feasible, exactly, and from the artificial basis otherwise. Where it
/// starts changes the pivots, never the verdict: near the boundary of force closure, where
/// the floating-point stage cannot certify, its basis is at or next to the optimum, and
/// the exact phase takes a few pivots instead of a few dozen. `start` is left holding the
/// final basis, where a decision on a nearby grasp may start.
pub(super) fn decide_from(columns: &[[IBig; 6]], start: &mut Vec<usize>) -> Decision {
    match phase_one(columns, start) {
        PhaseOne::Infeasible(twist) => Decision::Twist(twist),
        // Six wrenches in the final basis: a nonsingular 6 x 6 submatrix, rank 6.
        PhaseOne::Feasible {
            weights,
            spans: true,
        } => Decision::Weights(weights),
        PhaseOne::Feasible { weights, .. } => match left_null_vector(columns) {
            Some(twist) => Decision::Twist(twist),
            None => Decision::Weights(weights),
        },
    }
}

/// Whether the six wrench columns `basis` are a feasible basis of phase 1, exactly:
/// nonsingular, with `B x = -W 1` solved by `x >= 0`. Then the weights `1 + x` on the
/// basis and `1` elsewhere are strictly positive with `W lambda = 0`, and the basis spans
/// `R^6`: force closure. Gauss-Jordan on `[B | -W 1]` alone (fraction-free, as the
/// simplex pivots): six pivots on seven columns where the simplex carries every column.
/// `false` says only that this basis is no proof.
pub(super) fn feasible_basis(columns: &[[IBig; 6]], basis: &[usize]) -> bool {
    let m = columns.len();
    if basis.len() != 6 || basis.iter().any(|&j| j >= m) {
        return false;
    }
    let mut t: Vec<Vec<IBig>> = (0..6)
        .map(|i| {
            let mut row: Vec<IBig> = basis.iter().map(|&j| columns[j][i].clone()).collect();
            row.push(-columns.iter().map(|w| &w[i]).sum::<IBig>());
            row
        })
        .collect();
    let mut d = IBig::ONE;
    let mut row_of = [usize::MAX; 6];
    for k in 0..6 {
        let Some(r) = (0..6).find(|&i| !row_of.contains(&i) && t[i][k] != IBig::ZERO) else {
            return false; // Singular.
        };
        d = pivot(&mut t, r, k, &d);
        row_of[k] = r;
    }
    // Column k's value is `t[row_of[k]][6] / d`, the last pivot `d` being `det B` up to
    // sign.
    row_of.iter().all(|&r| {
        let x = &t[r][6];
        *x == IBig::ZERO || is_negative(x) == is_negative(&d)
    })
}

/// Whether the five wrench columns of `basis` (its sixth an artificial column) give a
/// twist that separates, exactly: `c = cofactors(B_5)`, nonzero, with `c . w_j =
/// det[B_5, w_j]` of one sign or zero for every column (statement 3: `c` or `-c`). The
/// final basis of an infeasible phase has that shape; near it, on a nearby grasp, this
/// costs 378 products where the simplex re-pivots every column. `false` says only that
/// these five are no proof.
pub(super) fn separating_five(columns: &[[IBig; 6]], basis: &[usize]) -> bool {
    use crate::predicates::spatial::{cofactors, dot6};
    use crate::predicates::{Dyadic, Sign};
    let m = columns.len();
    let five: Vec<usize> = basis.iter().copied().filter(|&j| j < m).collect();
    if five.len() != 5 {
        return false;
    }
    let exact = |j: usize| columns[j].clone().map(|x| Dyadic::from_parts(x, 0));
    let cols: [[Dyadic; 6]; 5] = std::array::from_fn(|k| exact(five[k]));
    let c = cofactors(std::array::from_fn(|k| &cols[k]));
    if c.iter().all(|x| x.sign() == Sign::Zero) {
        return false;
    }
    let (mut positive, mut negative) = (false, false);
    for j in (0..m).filter(|j| !five.contains(j)) {
        match dot6(&c, &exact(j)).sign() {
            Sign::Positive => positive = true,
            Sign::Negative => negative = true,
            Sign::Zero => {}
        }
        if positive && negative {
            return false;
        }
    }
    true
}

enum PhaseOne {
    /// With whether the final basis holds six wrench columns (then they span `R^6`).
    Feasible {
        weights: Vec<IBig>,
        spans: bool,
    },
    Infeasible([IBig; 6]),
}

/// Pivots by Dantzig's rule before Bland's takes over.
const DANTZIG_PIVOTS: usize = 64;

fn is_negative(x: &IBig) -> bool {
    *x < IBig::ZERO
}

fn is_positive(x: &IBig) -> bool {
    *x > IBig::ZERO
}

/// Phase 1 for `W mu = -W 1`, `mu >= 0` (module docs), from the basis `start` names when
/// it can ([`decide_from`]).
fn phase_one(columns: &[[IBig; 6]], start: &mut Vec<usize>) -> PhaseOne {
    let m = columns.len();
    // Rows flipped so that the right-hand side is non-negative.
    let b: Vec<IBig> = (0..6)
        .map(|i| -columns.iter().map(|w| &w[i]).sum::<IBig>())
        .collect();
    let flip: Vec<bool> = b.iter().map(is_negative).collect();
    let width = m + 6 + 1;
    let rhs = m + 6;
    let mut t: Vec<Vec<IBig>> = (0..7).map(|_| vec![IBig::ZERO; width]).collect();
    for i in 0..6 {
        let sign = |x: &IBig| if flip[i] { -x } else { x.clone() };
        for (j, w) in columns.iter().enumerate() {
            t[i][j] = sign(&w[i]);
        }
        t[i][m + i] = IBig::ONE;
        t[i][rhs] = sign(&b[i]);
    }
    // The phase's costs: 1 on each artificial; the reduced costs of the starting basis.
    for j in (0..m).chain([rhs]) {
        t[6][j] = -(0..6).map(|i| &t[i][j]).sum::<IBig>();
    }
    let mut basis: Vec<usize> = (m..m + 6).collect();
    let mut d = IBig::ONE;
    if !start.is_empty() {
        // Pivot the wanted columns in, each on a row still held by an artificial column
        // that `start` does not keep, whose entry is nonzero (Gauss-Jordan, fraction-free:
        // the entries stay the minors of the first tableau, as Edmonds' pivots keep them,
        // whatever the order).
        for &s in start.iter().filter(|&&s| s < m) {
            if basis.contains(&s) {
                continue;
            }
            let free = |i: usize| basis[i] >= m && !start.contains(&(m + i));
            let Some(r) = (0..6).find(|&i| free(i) && t[i][s] != IBig::ZERO) else {
                start.clear();
                return phase_one(columns, start);
            };
            d = pivot(&mut t, r, s, &d);
            basis[r] = s;
        }
        if is_negative(&d) {
            // The true values are the entries over `d`: both negated, they stay so.
            for x in t.iter_mut().flatten() {
                *x = -&*x;
            }
            d = -d;
        }
        if (0..6).any(|i| is_negative(&t[i][rhs])) {
            start.clear();
            return phase_one(columns, start);
        }
    }
    // Dantzig's rule (the most negative reduced cost enters: few pivots from a basis near
    // the optimum), then Bland's (the first negative one), which cannot cycle, so that the
    // phase terminates on degenerate tableaux too. (The reduced costs share the
    // denominator `d > 0`: their numerators order as they do.)
    for pivots in 0.. {
        let mut negative = (0..m + 6).filter(|&j| is_negative(&t[6][j]));
        let entering = if pivots < DANTZIG_PIVOTS {
            negative.min_by(|&a, &b| t[6][a].cmp(&t[6][b]))
        } else {
            negative.next()
        };
        let Some(s) = entering else { break };
        // The ratio test, ties to the smallest basic variable (Bland).
        let mut leave: Option<usize> = None;
        for i in 0..6 {
            if !is_positive(&t[i][s]) {
                continue;
            }
            leave = match leave {
                None => Some(i),
                Some(k) => {
                    let (ours, theirs) = (&t[i][rhs] * &t[k][s], &t[k][rhs] * &t[i][s]);
                    if ours < theirs || (ours == theirs && basis[i] < basis[k]) {
                        Some(i)
                    } else {
                        Some(k)
                    }
                }
            };
        }
        // Phase 1 is bounded below by 0, so some row limits the entering column.
        let Some(r) = leave else { break };
        d = pivot(&mut t, r, s, &d);
        basis[r] = s;
    }
    if is_negative(&t[6][rhs]) {
        // The optimum `-T[6][rhs] / d` is positive: the duals `y_i = 1 - r_(a_i)`, and the
        // twist `c_i = -s_i y_i` (`s_i` the row's flip), scaled by `d`.
        let twist = std::array::from_fn(|i| {
            let y = &d - &t[6][m + i];
            if flip[i] {
                y
            } else {
                -y
            }
        });
        *start = basis;
        return PhaseOne::Infeasible(twist);
    }
    // Feasible: `lambda = 1 + mu` times `d`.
    let mut weights = vec![d.clone(); m];
    for (i, &v) in basis.iter().enumerate() {
        if v < m {
            weights[v] = &d + &t[i][rhs];
        }
    }
    let spans = basis.iter().all(|&v| v < m);
    *start = basis;
    PhaseOne::Feasible { weights, spans }
}

/// The fraction-free pivot on `(r, s)` of the whole tableau, whose last pivot was `d`;
/// returns the new one.
fn pivot(t: &mut [Vec<IBig>], r: usize, s: usize, d: &IBig) -> IBig {
    let pivot_row = t[r].clone();
    for (i, row) in t.iter_mut().enumerate() {
        if i != r {
            pivot_on(row, &pivot_row, s, d);
        }
    }
    pivot_row[s].clone()
}

/// A twist orthogonal to every column when they do not span `R^6` (`None` when they do),
/// by fraction-free elimination (Bareiss) of the rows of `[W | I]`: a row whose `W` part
/// vanishes holds, in its `I` part, a nonzero combination of `W`'s rows that is zero.
fn left_null_vector(columns: &[[IBig; 6]]) -> Option<[IBig; 6]> {
    let m = columns.len();
    let mut rows: Vec<Vec<IBig>> = (0..6)
        .map(|i| {
            let mut row: Vec<IBig> = columns.iter().map(|w| w[i].clone()).collect();
            row.extend((0..6).map(|k| if k == i { IBig::ONE } else { IBig::ZERO }));
            row
        })
        .collect();
    let mut rank = 0;
    let mut previous = IBig::ONE;
    for col in 0..m {
        if rank == 6 {
            break;
        }
        let Some(p) = (rank..6).find(|&i| rows[i][col] != IBig::ZERO) else {
            continue;
        };
        rows.swap(rank, p);
        let pivot_row = rows[rank].clone();
        for row in &mut rows[rank + 1..] {
            pivot_on(row, &pivot_row, col, &previous);
        }
        previous = pivot_row[col].clone();
        rank += 1;
    }
    (rank < 6).then(|| std::array::from_fn(|k| rows[rank][m + k].clone()))
}

/// One row's fraction-free update for a pivot on column `s` of `pivot_row`:
/// `x_j <- (x_j p - x_s q_j) / d` with `p = q_s`, every division exact.
fn pivot_on(row: &mut [IBig], pivot_row: &[IBig], s: usize, d: &IBig) {
    let pivot = &pivot_row[s];
    let factor = row[s].clone();
    if factor == IBig::ZERO {
        for x in row.iter_mut() {
            *x = &*x * pivot / d;
        }
        return;
    }
    for (x, q) in row.iter_mut().zip(pivot_row) {
        *x = exact_quotient(&*x * pivot - &factor * q, d)
            .unwrap_or_else(|| (&*x * pivot - &factor * q) / d);
    }
}

/// `n / d` when `d` divides `n`, by Hensel's 2-adic division (dashu's `DivExact`, about
/// twice as fast as a general division: a fraction-free pivot's every division is exact);
/// zero for `n = 0` (which `DivExact` declines). `None` never happens on an exact
/// division; the caller then divides the general way.
fn exact_quotient(n: IBig, d: &IBig) -> Option<IBig> {
    if n == IBig::ZERO {
        return Some(n);
    }
    dashu_base::DivExact::div_exact(n, d.clone(), &())
}

#[cfg(test)]
mod tests {
    use super::super::{integer_columns, primitive_wrenches, SpatialContact};
    use super::{decide, decide_from, feasible_basis, separating_five, Decision};
    use rand::{Rng, SeedableRng};

    /// Hensel's exact quotient is the general division's on exact divisions of every
    /// sign and width, zero included (which dashu's `DivExact` declines).
    #[test]
    fn the_exact_quotient_is_the_quotient() {
        use super::exact_quotient;
        use dashu_int::IBig;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        let mut big = |words: usize| -> IBig {
            let mut x = IBig::from(rng.random_range(1u64..u64::MAX));
            for _ in 1..words {
                x = (x << 64) + IBig::from(rng.random::<u64>());
            }
            if rng.random_bool(0.5) {
                -x
            } else {
                x
            }
        };
        for (a, b) in [(1, 1), (1, 3), (2, 2), (4, 3), (5, 1), (3, 6)] {
            for _ in 0..50 {
                // Divisors with many factors of two too (Hensel's division strips them).
                let (q, d, shift) = (big(a), big(b), (a * 37 + b * 11) % 130);
                let d = d << shift;
                let n = &q * &d;
                assert_eq!(exact_quotient(n.clone(), &d), Some(&n / &d));
                assert_eq!(exact_quotient(n, &d), Some(q.clone()));
                assert_eq!(exact_quotient(IBig::ZERO, &d), Some(IBig::ZERO));
            }
        }
    }

    fn holds(d: &Decision) -> bool {
        matches!(d, Decision::Weights(_))
    }

    /// Wherever the simplex starts (the floating-point phase's basis, a singular or an
    /// infeasible one, duplicates, artificial columns), the verdict is the artificial
    /// basis's: on random grasps and on grasps one `f64` either side of their critical
    /// friction, where the warm start is used. And a final basis checked alone on the
    /// grasp it came from and on its neighbours (`feasible_basis`, `separating_five`)
    /// proves only that verdict.
    #[test]
    fn every_start_gives_the_verdict_of_the_artificial_basis() {
        use crate::friction::MinFriction;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(41);
        let (mut positive, mut negative, mut candidates) = (0, 0, 0);
        let (mut feasible, mut separating) = (0, 0);
        for _ in 0..16 {
            let mu = rng.random_range(0.2..1.0);
            let contacts: Vec<SpatialContact> = (0..4)
                .map(|_| {
                    let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
                    let p = v.map(|x| x / v.iter().map(|y| y * y).sum::<f64>().sqrt());
                    SpatialContact::with_sides(p, p.map(|x| -x), mu, 8).unwrap()
                })
                .collect();
            let mut grasps = vec![contacts.clone()];
            if let (_, MinFriction::Bracket { lower, upper }) =
                super::super::minimal_friction(&contacts)
            {
                for mu in [lower, upper] {
                    grasps.push(
                        contacts
                            .iter()
                            .map(|c| {
                                SpatialContact::pyramid(
                                    c.point(),
                                    c.normal(),
                                    mu,
                                    c.tangents().to_vec(),
                                )
                                .unwrap()
                            })
                            .collect(),
                    );
                }
            }
            let mut finals: Vec<Vec<usize>> = Vec::new();
            for g in &grasps {
                let columns = integer_columns(&primitive_wrenches(g));
                let m = columns.len();
                let cold = holds(&decide(&columns));
                let mut random: Vec<usize> = (0..m).collect();
                for i in 0..6 {
                    let j = rng.random_range(i..m);
                    random.swap(i, j);
                }
                let mut starts: Vec<Vec<usize>> = vec![
                    (0..6).collect(),
                    (m - 6..m).collect(),
                    vec![0, 0, 1, 1, 2, 2],
                    random[..6].to_vec(),
                    vec![1, m, m + 1, 2, m + 4, 3],
                ];
                if let super::super::fast::Finding::Candidate(basis) = super::super::fast::find(g) {
                    starts.push(basis.to_vec());
                    candidates += 1;
                }
                for start in &starts {
                    let from = holds(&decide_from(&columns, &mut start.clone()));
                    assert_eq!(from, cold, "{g:?} from {start:?}");
                }
                // The final basis, and the other grasps' final bases, checked alone: what
                // they prove is the verdict.
                let mut last = Vec::new();
                decide_from(&columns, &mut last);
                finals.push(last);
                for basis in &finals {
                    if feasible_basis(&columns, basis) {
                        assert!(cold, "{g:?}: {basis:?}");
                        feasible += 1;
                    }
                    if separating_five(&columns, basis) {
                        assert!(!cold, "{g:?}: {basis:?}");
                        separating += 1;
                    }
                }
                positive += usize::from(cold);
                negative += usize::from(!cold);
            }
        }
        assert!(positive > 10 && negative > 10, "{positive} / {negative}");
        assert!(
            candidates > 5,
            "{candidates} floating-point bases, {positive} / {negative}"
        );
        assert!(
            feasible > 10 && separating > 10,
            "{feasible} / {separating} bases proved"
        );
    }
}
