//! The floating-point stage in front of the exact simplex: the same phase 1 (`W mu = -W 1`,
//! `mu >= 0`, module docs of `exact.rs`) in `f64` on the rounded wrenches, whose final
//! tableau is only a candidate; the verdict comes from signs and bounds that
//! [`crate::predicates::filter::Bounded`] certifies on the exact wrenches:
//!
//! * **force closure**, when the phase ends feasible on six wrenches `B`: `B` nonsingular
//!   (so the wrenches span `R^6`) and `y = B^-1 b_N > 0` for `b_N` minus the sum of the
//!   other wrenches; then weight `1` on every other wrench and `y_i` on the basis' is
//!   strictly positive with `W lambda = 0`, statement 2 of the notes. The phase ends with
//!   `y = 1 + x`, `x >= 0` its solution, so the margin is about one; Krawczyk's bound from
//!   the tableau's inverse certifies it
//!   ([`crate::predicates::spatial::certify_positive_solution`]).
//! * **not force closure**, when the phase ends infeasible: its optimal duals are a twist
//!   `c` with `c . w >= 0` for every wrench, those of the basis tight. Moved off them
//!   along the direction the basis inverse gives (`d . w = 1` on the basis' wrenches) by
//!   less than any other wrench's margin allows, it has `c . w > 0` for every wrench when
//!   the wrenches' cone is pointed (the generic case), and the filter certifies those
//!   signs. When it cannot (a cone holding a line: two hard contacts, the torsion pairs),
//!   five wrenches tight at a vertex of the cone of twists give the exact twist
//!   `c = cofactors(B_5)`, with `c . w = det[B_5, w]`: statement 3, its exact zeros
//!   recognised structurally or evaluated in dyadic arithmetic.
//!
//! Anything else (an uncertain sign, a leaf out of the filter's range, a basis of another
//! shape, too many pivots) returns `None`, and the exact simplex decides. So the stage
//! changes the time, never the verdict.

use crate::predicates::double::DoubleDouble;
use crate::predicates::filter::Bounded;
use crate::predicates::spatial::{
    bounded_wrench, certify_nonnegative_products, certify_positive_products,
    certify_positive_solution, cofactors, dot6, negated_sum, rounded_wrench, wrench_cofactors,
    wrench_entries, wrench_magnitudes, WrenchLeaves,
};
use crate::predicates::{Dyadic, Sign};

/// A wrench whose product with a twist is below this, relative to both lengths, is taken
/// as orthogonal to it (a choice of candidate only).
const TIGHT: f64 = 1e-9;
/// Near the boundary of force closure the reduced costs that still improve the phase are
/// about as small as the grasp's margin: when nothing was certified, the phase goes on
/// with this entering threshold (and [`POLISH_FLOOR`]) and the certificates are tried
/// once more (choices only).
const POLISH_ENTERING: f64 = 1e-15;
/// The phase's optimum below which the polished phase calls the grasp infeasible (the
/// first phase: `-1e-9`).
const POLISH_FLOOR: f64 = -1e-13;
/// Pivots the floating-point phase may take before it gives the grasp to the exact path.
const MAX_PIVOTS: usize = 200;
/// A reduced cost below minus this enters the basis (scaled units; a choice only).
const ENTERING: f64 = 1e-11;

/// What the floating-point stage found about a grasp.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Finding {
    /// The verdict, certified: exact.
    Certified(bool),
    /// No certificate (a grasp near the boundary of force closure, typically, or a phase
    /// that did not end within its pivots), but the basis the floating-point phase ended on (wrench columns, or `m + i` for the
    /// artificial column of row `i`): where the exact simplex may start instead of at
    /// the artificial basis.
    Candidate([usize; 6]),
    /// No tableau (a wrench entry not finite, every wrench zero).
    Nothing,
}

impl Finding {
    /// The verdict when it is certified.
    pub(super) fn certified(self) -> Option<bool> {
        match self {
            Finding::Certified(v) => Some(v),
            _ => None,
        }
    }
}

/// The verdict, when the floating-point stage can certify it.
pub(super) fn decide(contacts: &[super::SpatialContact]) -> Option<bool> {
    find(contacts).certified()
}

/// The stage's [`Finding`] on a grasp.
pub(super) fn find(contacts: &[super::SpatialContact]) -> Finding {
    find_with_basis(contacts).0
}

/// [`find`], with the basis of a certified "force closure" (six wrench columns, whose
/// exact feasibility Krawczyk's bound proved): on a nearby grasp the same basis is often
/// exactly feasible too, which the exact stage checks for a small part of a simplex.
pub(super) fn find_with_basis(contacts: &[super::SpatialContact]) -> (Finding, Option<[usize; 6]>) {
    // The thread's buffers, taken for the call and given back after it: a grasp of 32
    // wrenches allocated (and zeroed) about five kilobytes each time.
    type Buffers = (Vec<WrenchLeaves>, Vec<[f64; 6]>, Vec<f64>);
    thread_local! {
        static BUFFERS: std::cell::Cell<Buffers> =
            const { std::cell::Cell::new((Vec::new(), Vec::new(), Vec::new())) };
    }
    let (mut leaves, mut rounded, table) = BUFFERS.with(|b| b.take());
    super::wrench_leaves_into(contacts, &mut leaves);
    let (finding, basis, table) = if leaves.len() < 7 {
        // Fewer than seven vectors never positively span R^6.
        (Finding::Certified(false), None, table)
    } else {
        let in_range = contacts.iter().all(leaves_in_range);
        decide_with(&leaves, in_range, &mut rounded, table)
    };
    BUFFERS.with(|b| b.set((leaves, rounded, table)));
    (finding, basis)
}

/// The floating-point phase's verdict alone, uncertified, on wrenches whose moments are
/// accurate to a few units in their last place ([`accurate_wrench`]): a hint for a
/// search, never a verdict. Where the rounded wrenches' moments are rounding only (every
/// normal through one point and a coefficient at the rounding level, about `1e-17`: the
/// moments `p x n` are then the rounding of the normals), the stage certifies neither
/// side, and this still sees where the verdict changes. `None` when the phase does not
/// end within its pivots.
pub(super) fn estimate(contacts: &[super::SpatialContact]) -> Option<bool> {
    let mut leaves = Vec::new();
    super::wrench_leaves_into(contacts, &mut leaves);
    if leaves.len() < 7 {
        return Some(false);
    }
    let w: Vec<[f64; 6]> = leaves.iter().map(accurate_wrench).collect();
    let mut tableau = Tableau::new(&w, row_scales(&w)?, Vec::new())?;
    // The first phase alone: the polished one's floor is below the objective's rounding
    // here (about 1e-12), where the first's jumps by ten across the boundary.
    tableau.phase_one(ENTERING, -1e-9)
}

/// A wrench with its moment computed as `p x n + mu (p x t)` for a ray, each cross
/// product's entries by Kahan's difference of products (`ab - cd` within about one unit
/// in the last place, with two fused multiply-adds): when `p x n` is far below `|p| |n|`
/// the rounded wrench's moment is noise, this one is not.
fn accurate_wrench(w: &WrenchLeaves) -> [f64; 6] {
    let difference = |a: f64, b: f64, c: f64, d: f64| {
        let cd = c * d;
        let error = (-c).mul_add(d, cd);
        a.mul_add(b, -cd) + error
    };
    let cross = |p: &[f64; 3], e: &[f64; 3]| {
        [
            difference(p[1], e[2], p[2], e[1]),
            difference(p[2], e[0], p[0], e[2]),
            difference(p[0], e[1], p[1], e[0]),
        ]
    };
    match w {
        WrenchLeaves::Ray { p, n, mu, t } => {
            let (pn, pt) = (cross(p, n), cross(p, t));
            let f: [f64; 3] = std::array::from_fn(|i| mu.mul_add(t[i], n[i]));
            let m: [f64; 3] = std::array::from_fn(|i| mu.mul_add(pt[i], pn[i]));
            [f[0], f[1], f[2], m[0], m[1], m[2]]
        }
        WrenchLeaves::Force { p, f } => {
            let m = cross(p, f);
            [f[0], f[1], f[2], m[0], m[1], m[2]]
        }
        WrenchLeaves::Torsion { .. } => rounded_wrench(w),
    }
}

/// Whether every number of a contact is zero or in the filter's range: checked once a
/// contact instead of once a wrench, for the certificate in plain `f64`.
fn leaves_in_range(c: &super::SpatialContact) -> bool {
    use crate::predicates::filter::in_range;
    let three = |v: &[f64; 3]| v.iter().all(|&x| in_range(x));
    three(&c.point())
        && three(&c.normal())
        && in_range(c.torsion())
        && match c.forces() {
            super::ContactForces::Pyramid { mu, tangents } => {
                in_range(*mu) && tangents.iter().all(three)
            }
            super::ContactForces::Given(forces) => forces.iter().all(three),
        }
}

/// [`find_with_basis`] on the caller's buffers, which it gives back.
fn decide_with(
    leaves: &[WrenchLeaves],
    in_range: bool,
    rounded: &mut Vec<[f64; 6]>,
    table: Vec<f64>,
) -> (Finding, Option<[usize; 6]>, Vec<f64>) {
    // The rounded wrenches for the tableau; the bounded ones where a certificate needs
    // them (for force closure, those of the basis and of a few more).
    rounded.clear();
    rounded.extend(leaves.iter().map(rounded_wrench));
    let Some(scales) = row_scales(rounded) else {
        return (Finding::Nothing, None, table);
    };
    let Some(mut tableau) = Tableau::new(rounded, scales, table) else {
        return (Finding::Nothing, None, Vec::new());
    };
    let certify = |tableau: &Tableau, feasible: bool| {
        if feasible {
            tableau.certify_closure(leaves)
        } else {
            certify_separation(leaves, in_range, rounded, tableau)
        }
    };
    let finding = match tableau.phase_one(ENTERING, -1e-9) {
        None => Finding::Candidate(tableau.basis),
        Some(feasible) if certify(&tableau, feasible) => Finding::Certified(feasible),
        Some(_) => match tableau.phase_one(POLISH_ENTERING, POLISH_FLOOR) {
            Some(feasible) if certify(&tableau, feasible) => Finding::Certified(feasible),
            _ => Finding::Candidate(tableau.basis),
        },
    };
    let basis = (finding == Finding::Certified(true)).then_some(tableau.basis);
    (finding, basis, tableau.t)
}

/// Whether a twist the infeasible phase's duals give is certified to separate: `c . w > 0`
/// for every wrench (from the rounded values, then the filter's), or the exact twist of
/// five tight wrenches.
fn certify_separation(
    leaves: &[WrenchLeaves],
    in_range: bool,
    rounded: &[[f64; 6]],
    tableau: &Tableau,
) -> bool {
    let interior = tableau.interior_twist(rounded);
    if in_range {
        if let Some(c) = &interior {
            if certify_positive_products(c, rounded, leaves.iter().map(wrench_magnitudes)) {
                return true;
            }
        }
    }
    let w: Vec<[Bounded; 6]> = leaves.iter().map(bounded_wrench).collect();
    if interior.is_some_and(|c| certify_nonnegative_products(&c, &w)) {
        return true;
    }
    // Near the boundary of force closure many wrenches are nearly tight and the ray
    // shooting may stop at five that are not a face; the phase's final basis, when it
    // holds five wrenches, is the optimum's own face.
    let in_basis: arrayvec::ArrayVec<usize, 6> = tableau
        .basis
        .iter()
        .copied()
        .filter(|&j| j < tableau.m)
        .collect();
    if let Ok(five) = <[usize; 5]>::try_from(in_basis.as_slice()) {
        if certify_twist(leaves, &w, &five) {
            return true;
        }
    }
    tight_five(rounded, &tableau.twist()).is_some_and(|five| certify_twist(leaves, &w, &five))
}

/// The largest magnitude of each coordinate (a row of the tableau), `None` when an entry
/// is not finite. Two branch-free passes that vectorise: the maxima by comparison (which
/// a NaN never wins, hence the second pass), and finiteness as `0 * x`, which is zero
/// for every finite `x` and NaN for an infinity or a NaN.
fn row_scales(w: &[[f64; 6]]) -> Option<[f64; 6]> {
    let mut top = [0.0f64; 6];
    let mut poison = [0.0f64; 6];
    for v in w {
        for i in 0..6 {
            let x = v[i].abs();
            top[i] = if x > top[i] { x } else { top[i] };
            poison[i] += 0.0 * x;
        }
    }
    poison.iter().all(|&p| p == 0.0).then_some(top)
}

/// The phase-1 tableau in `f64`: six constraint rows `S D W` (rows flipped by `S` so that
/// the right-hand side is `>= 0`, each divided by its largest entry: `D`), the artificial
/// columns (whose entries become the basis inverse), the right-hand side, and the row of
/// reduced costs. Scaling the rows is a change of coordinates of `R^6`, which positive
/// spanning does not see; it keeps the torque rows, small beside the force rows when the
/// friction is (every normal through one point: only friction makes torques), from
/// falling below the phase's thresholds.
struct Tableau {
    /// Wrench columns.
    m: usize,
    /// Entries a row: `m` wrenches, six artificial columns, the right-hand side, zeros
    /// up to a multiple of four.
    width: usize,
    /// Seven rows of `width`, the reduced costs last.
    t: Vec<f64>,
    /// The column basic in each row.
    basis: [usize; 6],
    /// Rows negated (`-1`) or not (`1`).
    flips: [f64; 6],
    /// The largest entry of each row, which the row is divided by (`1` for a zero row).
    scales: [f64; 6],
}

impl Tableau {
    /// The tableau of `w`, in `t` (a buffer of any contents: every entry is written).
    fn new(w: &[[f64; 6]], scales: [f64; 6], mut t: Vec<f64>) -> Option<Tableau> {
        let m = w.len();
        // Padded with zeros to whole groups of four, so that a pivot's loops have no
        // scalar remainder (the padding is never read: no column of it can enter).
        let width = (m + 7).next_multiple_of(4);
        if scales.iter().all(|&s| s == 0.0) {
            return None;
        }
        let scales = scales.map(|s| if s == 0.0 { 1.0 } else { s });
        t.resize(7 * width, 0.0);
        let (rows, objective) = t.split_at_mut(6 * width);
        objective.fill(0.0);
        let mut flips = [1.0; 6];
        for (i, row) in rows.chunks_exact_mut(width).enumerate() {
            let b: f64 = -w.iter().map(|c| c[i]).sum::<f64>();
            flips[i] = if b < 0.0 { -1.0 } else { 1.0 };
            let s = flips[i] / scales[i];
            let (wrenches, rest) = row.split_at_mut(m);
            for (x, c) in wrenches.iter_mut().zip(w) {
                *x = s * c[i];
            }
            rest.fill(0.0);
            rest[i] = 1.0;
            rest[6] = s * b;
            // The reduced costs: minus the sum of the rows, zero on the artificial columns.
            for (o, x) in objective[..m].iter_mut().zip(wrenches.iter()) {
                *o -= x;
            }
            objective[m + 6] -= rest[6];
        }
        Some(Tableau {
            m,
            width,
            t,
            basis: std::array::from_fn(|i| m + i),
            flips,
            scales,
        })
    }

    /// Dantzig's rule over the wrench columns (an artificial column that left never comes
    /// back), ties to the lowest index. `Some(true)`: feasible with six wrenches in the
    /// basis; `Some(false)`: infeasible; `None`: neither within the pivots allowed.
    fn phase_one(&mut self, threshold: f64, floor: f64) -> Option<bool> {
        let (m, width) = (self.m, self.width);
        for _ in 0..MAX_PIVOTS {
            let objective = &self.t[6 * width..6 * width + m];
            // The least reduced cost first, then its first column: two branch-free scans
            // instead of one whose branch mispredicts.
            let least = objective
                .iter()
                .fold(f64::INFINITY, |a, &r| if r < a { r } else { a });
            if least >= -threshold {
                return self.finish(floor);
            }
            let Some(s) = objective.iter().position(|&r| r == least) else {
                return self.finish(floor);
            };
            let mut leave: Option<(usize, f64)> = None;
            for (i, row) in self.t.chunks_exact(width).take(6).enumerate() {
                let a = row[s];
                if a > ENTERING {
                    let ratio = row[m + 6] / a;
                    if leave.is_none_or(|(_, r)| ratio < r) {
                        leave = Some((i, ratio));
                    }
                }
            }
            self.pivot(leave?.0, s);
        }
        None
    }

    /// At the optimum: infeasible, or feasible once every artificial column still basic
    /// (at level zero) is pivoted out for a wrench of its row.
    fn finish(&mut self, floor: f64) -> Option<bool> {
        let (m, width) = (self.m, self.width);
        if self.t[6 * width + m + 6] < floor {
            return Some(false);
        }
        for r in 0..6 {
            if self.basis[r] < m {
                continue;
            }
            let row = &self.t[r * width..r * width + m];
            let (s, a) = row.iter().enumerate().fold((0, 0.0f64), |(s, a), (j, x)| {
                if x.abs() > a {
                    (j, x.abs())
                } else {
                    (s, a)
                }
            });
            if a <= 1e-9 {
                return None;
            }
            self.pivot(r, s);
        }
        Some(true)
    }

    fn pivot(&mut self, r: usize, s: usize) {
        let width = self.width;
        let (before, rest) = self.t.split_at_mut(r * width);
        let (pivot_row, after) = rest.split_at_mut(width);
        let inverse = 1.0 / pivot_row[s];
        for x in pivot_row.iter_mut() {
            *x *= inverse;
        }
        pivot_row[s] = 1.0;
        for row in before
            .chunks_exact_mut(width)
            .chain(after.chunks_exact_mut(width))
        {
            let f = row[s];
            if f != 0.0 {
                for (x, p) in row.iter_mut().zip(pivot_row.iter()) {
                    *x -= f * p;
                }
                row[s] = 0.0;
            }
        }
        self.basis[r] = s;
    }

    /// Row `r` of the basis inverse (artificial columns), in the wrenches' coordinates:
    /// `B^-1 = B_t^-1 S D`.
    fn inverse_row(&self, r: usize) -> [f64; 6] {
        let start = r * self.width + self.m;
        std::array::from_fn(|i| self.t[start + i] * self.flips[i] / self.scales[i])
    }

    /// The Krawczyk certificate of the module docs, on the basis the phase ended on: first
    /// with the few other wrenches [`Tableau::few_others`] finds, then with all of them.
    fn certify_closure(&self, leaves: &[WrenchLeaves]) -> bool {
        let r: [[f64; 6]; 6] = std::array::from_fn(|row| self.inverse_row(row));
        // (Filled in place: `array::map` over 144-byte results copied each of them twice.)
        let mut basis = [[Bounded::poisoned(); 6]; 6];
        for (column, &j) in basis.iter_mut().zip(&self.basis) {
            *column = bounded_wrench(&leaves[j]);
        }
        let columns: [&[Bounded; 6]; 6] = std::array::from_fn(|k| &basis[k]);
        if let Some((others, y)) = self.few_others() {
            let b = negated_sum(others.iter().map(|&j| bounded_wrench(&leaves[j])));
            if certify_positive_solution(columns, &b, &r, &y) {
                return true;
            }
        }
        let y: [f64; 6] = std::array::from_fn(|row| self.t[row * self.width + self.m + 6] + 1.0);
        let others = (0..self.m).filter(|j| !self.basis.contains(j));
        let b = negated_sum(others.map(|j| bounded_wrench(&leaves[j])));
        certify_positive_solution(columns, &b, &r, &y)
    }

    /// A few wrenches `E` off the basis whose negated sum lies well inside the cone of the
    /// basis, by the tableau (its column `j` is `B^-1 w_j`): `y = -sum_E B^-1 w_e` with
    /// every entry above a hundredth of the largest. Then the weights `1` on `E` and `y` on
    /// the basis certify force closure alone (a spanning subset that positively spans
    /// `R^6` is enough), and the certificate needs the bounded values of those wrenches
    /// only. Greedy: the most negative entry in the row of the smallest `y_i`, at most
    /// twelve wrenches; `None` when that does not get there.
    fn few_others(&self) -> Option<(arrayvec::ArrayVec<usize, 12>, [f64; 6])> {
        let (m, width) = (self.m, self.width);
        let mut y = [0.0f64; 6];
        let mut others = arrayvec::ArrayVec::<usize, 12>::new();
        for _ in 0..12 {
            let (worst, low) =
                (0..6)
                    .map(|i| (i, y[i]))
                    .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            let top = y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            if top > 0.0 && low > 0.01 * top {
                return Some((others, y));
            }
            let row = &self.t[worst * width..worst * width + m];
            let (j, entry) = row
                .iter()
                .enumerate()
                .filter(|(j, _)| !self.basis.contains(j) && !others.contains(j))
                .fold(
                    (usize::MAX, 0.0f64),
                    |a, (j, &x)| if x < a.1 { (j, x) } else { a },
                );
            if j == usize::MAX || entry >= 0.0 {
                return None;
            }
            for (i, yi) in y.iter_mut().enumerate() {
                *yi -= self.t[i * width + j];
            }
            others.push(j);
        }
        None
    }

    /// The optimal duals as a twist `c` (`c . w_j` is column `j`'s reduced cost): `y_i =
    /// 1 - r(a_i)` for the artificial column `a_i`, `c_i = -s_i y_i / d_i`.
    fn twist(&self) -> [f64; 6] {
        let objective = 6 * self.width + self.m;
        std::array::from_fn(|i| -self.flips[i] * (1.0 - self.t[objective + i]) / self.scales[i])
    }

    /// The twist moved off the wrenches of the basis into the interior of the cone of
    /// separating twists, when the floating-point margins say it can be: `c + eps d` with
    /// `d` the sum of the basis inverse's rows of wrench columns (`d . w = 1` on each
    /// of them) and `eps` half the largest step every other margin allows.
    fn interior_twist(&self, w: &[[f64; 6]]) -> Option<[f64; 6]> {
        let c = self.twist();
        let mut d = [0.0; 6];
        for r in (0..6).filter(|&r| self.basis[r] < self.m) {
            for (x, y) in d.iter_mut().zip(self.inverse_row(r)) {
                *x += y;
            }
        }
        let dot = |a: &[f64; 6], v: &[f64; 6]| a.iter().zip(v).map(|(x, y)| x * y).sum::<f64>();
        let (mut upper, mut lower) = (f64::INFINITY, 0.0f64);
        for v in w {
            let (mc, md) = (dot(&c, v), dot(&d, v));
            if md < 0.0 {
                if mc <= 0.0 {
                    return None;
                }
                upper = upper.min(mc / -md);
            } else if mc < 0.0 {
                lower = lower.max(-mc / md);
            }
        }
        let length = |v: &[f64; 6]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let eps = (upper / 2.0).min(length(&c) / length(&d));
        (eps > 2.0 * lower && eps.is_finite()).then(|| std::array::from_fn(|i| c[i] + eps * d[i]))
    }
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

/// The certified signs of the twist certificate of the module docs; a product the bound
/// cannot certify (an exact zero, typically: every wrench at a point on the axis of the
/// twist's rotation) is evaluated exactly, in dyadic arithmetic, which is still far
/// cheaper than the exact simplex.
fn certify_twist(leaves: &[WrenchLeaves], w: &[[Bounded; 6]], five: &[usize; 5]) -> bool {
    // (A leaf out of the filter's range poisons every value it enters: no sign is then
    // certified, and the exact evaluation decides it.)
    let c = cofactors(five.map(|j| &w[j]));
    let mut double: Option<[DoubleDouble; 6]> = None;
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
        // The filter, then double-double arithmetic (near the boundary of force closure a
        // wrench is nearly tight: the minimal friction's search asks there), then exact.
        let sign = dot6(&c, wj)
            .certified_sign()
            .or_else(|| {
                let c = double.get_or_insert_with(|| wrench_cofactors(five.map(|k| &leaves[k])));
                dot6(c, &wrench_entries::<DoubleDouble>(&leaves[j])).certified_sign()
            })
            .unwrap_or_else(|| {
                let c = exact.get_or_insert_with(|| wrench_cofactors(five.map(|k| &leaves[k])));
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
    use super::super::{explain, SpatialContact};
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
            if let Some(fast) = super::decide(&contacts) {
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
