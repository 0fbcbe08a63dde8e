//! The spatial polynomials, over a [`Ring`]: a primitive wrench's six entries from its
//! leaves (degree 2 for a ray's force, 3 for its moment), and the cofactors of five
//! wrenches (the generalised cross product), from which every 6x6 determinant of wrenches
//! the spatial test signs is a dot product: `det[w_1 .. w_5, v] = c . v`, degree 15 in
//! the inputs for six rays. The spatial module evaluates them in [`super::filter::Bounded`]
//! and leaves whatever the bound cannot certify to its exact integer path.

use super::dyadic::{cross3, dot3, Dyadic};
use super::filter::{leaf_in_range, product_underflows, Bounded, LEAF_BOUND, LEAF_MIN};
use super::vocabulary::{Ring, Sign};
use dashu_int::IBig;

/// The inputs of one primitive wrench, as given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum WrenchLeaves {
    /// The ray `n + mu t` at `p`.
    Ray {
        p: [f64; 3],
        n: [f64; 3],
        mu: f64,
        t: [f64; 3],
    },
    /// The force `f` at `p`.
    Force { p: [f64; 3], f: [f64; 3] },
    /// The torque `(0, g n)`, negated when `negative`.
    Torsion { n: [f64; 3], g: f64, negative: bool },
}

impl WrenchLeaves {
    /// The point a force acts at (`None` for a pure torque).
    pub(crate) fn point(&self) -> Option<[f64; 3]> {
        match self {
            WrenchLeaves::Ray { p, .. } | WrenchLeaves::Force { p, .. } => Some(*p),
            WrenchLeaves::Torsion { .. } => None,
        }
    }
}

/// The wrench `(e, p x e)` (or the pure torque) of `w`.
#[inline]
pub(crate) fn wrench_entries<T: Ring>(w: &WrenchLeaves) -> [T; 6] {
    let force = |p: &[f64; 3], e: [T; 3]| -> [T; 6] {
        let p = p.map(T::leaf);
        let moment = [
            p[1].mul(&e[2]).sub(&p[2].mul(&e[1])),
            p[2].mul(&e[0]).sub(&p[0].mul(&e[2])),
            p[0].mul(&e[1]).sub(&p[1].mul(&e[0])),
        ];
        let [fx, fy, fz] = e;
        let [tx, ty, tz] = moment;
        [fx, fy, fz, tx, ty, tz]
    };
    match w {
        WrenchLeaves::Ray { p, n, mu, t } => {
            let mu = T::leaf(*mu);
            force(
                p,
                std::array::from_fn(|i| T::leaf(n[i]).add(&mu.mul(&T::leaf(t[i])))),
            )
        }
        WrenchLeaves::Force { p, f } => force(p, f.map(T::leaf)),
        WrenchLeaves::Torsion { n, g, negative } => {
            let g = if *negative { T::leaf(-*g) } else { T::leaf(*g) };
            let [tx, ty, tz] = n.map(|x| g.mul(&T::leaf(x)));
            [T::leaf(0.0), T::leaf(0.0), T::leaf(0.0), tx, ty, tz]
        }
    }
}

/// `cofactors` of five wrenches, from their leaves, in the ring `T` (a twist orthogonal
/// to all five: `c . w = det[w_1..w_5, w]`).
pub(crate) fn wrench_cofactors<T: Ring + Clone>(wrenches: [&WrenchLeaves; 5]) -> [T; 6] {
    let entries: [[T; 6]; 5] = wrenches.map(wrench_entries::<T>);
    cofactors(std::array::from_fn(|k| &entries[k]))
}

/// [`wrench_entries`] in plain rounded `f64` (the same trees, so the values of
/// [`bounded_wrench`]), written out for the spatial stage's tableau: a candidate only.
#[inline]
pub(crate) fn rounded_wrench(w: &WrenchLeaves) -> [f64; 6] {
    let with_moment = |p: &[f64; 3], e: [f64; 3]| {
        [
            e[0],
            e[1],
            e[2],
            p[1] * e[2] - p[2] * e[1],
            p[2] * e[0] - p[0] * e[2],
            p[0] * e[1] - p[1] * e[0],
        ]
    };
    match w {
        WrenchLeaves::Ray { p, n, mu, t } => {
            with_moment(p, [n[0] + mu * t[0], n[1] + mu * t[1], n[2] + mu * t[2]])
        }
        WrenchLeaves::Force { p, f } => with_moment(p, *f),
        WrenchLeaves::Torsion { n, g, negative } => {
            let g = if *negative { -*g } else { *g };
            [0.0, 0.0, 0.0, g * n[0], g * n[1], g * n[2]]
        }
    }
}

/// [`wrench_entries`] in [`Bounded`], the same trees with the filter's bookkeeping done
/// once a wrench instead of at every operation (a sixth of the instructions).
///
/// With every leaf zero or of magnitude in the filter's range `[2^-64, 2^64)`, no product
/// of these trees underflows: `mu t` and `g n` are at least `2^-128` when nonzero; a force
/// entry `n + mu t`, a sum of multiples of `2^-180`, is at least that when nonzero, so a
/// moment's products are at least `2^-244`. The rounding counts are then those of the
/// trees (a nonzero moment, a difference of two such products rounded, is at least
/// `2^-296`, a multiple of their last place): 2 for a ray's force (`n + mu t`), 0 for a given force, 4 for a moment
/// (`p_a e_b - p_b e_a` over entries of count 2), 2 for a given force's moment, 1 for a
/// torsion torque. A leaf out of range poisons the whole wrench.
pub(crate) fn bounded_wrench(w: &WrenchLeaves) -> [Bounded; 6] {
    let in_range = |v: &[f64]| v.iter().all(|&x| super::filter::in_range(x));
    let with_moment = |p: &[f64; 3], e: [f64; 3], me: [f64; 3], k: u32| -> [Bounded; 6] {
        let mp = p.map(f64::abs);
        let moment = |a: usize, b: usize| {
            // `p_a e_b` has count k + 1, their difference one more.
            Bounded::from_parts(
                p[a] * e[b] - p[b] * e[a],
                mp[a] * me[b] + mp[b] * me[a],
                k + 2,
            )
        };
        let [fx, fy, fz] = std::array::from_fn(|i| Bounded::from_parts(e[i], me[i], k));
        [fx, fy, fz, moment(1, 2), moment(2, 0), moment(0, 1)]
    };
    match w {
        WrenchLeaves::Ray { p, n, mu, t } => {
            if !(in_range(p) && in_range(n) && in_range(t) && in_range(&[*mu])) {
                return [Bounded::poisoned(); 6];
            }
            let e = std::array::from_fn(|i| n[i] + mu * t[i]);
            let me = std::array::from_fn(|i| n[i].abs() + mu.abs() * t[i].abs());
            with_moment(p, e, me, 2)
        }
        WrenchLeaves::Force { p, f } => {
            if !(in_range(p) && in_range(f)) {
                return [Bounded::poisoned(); 6];
            }
            with_moment(p, *f, f.map(f64::abs), 0)
        }
        WrenchLeaves::Torsion { n, g, negative } => {
            if !(in_range(n) && in_range(&[*g])) {
                return [Bounded::poisoned(); 6];
            }
            let g = if *negative { -*g } else { *g };
            let zero = Bounded::from_parts(0.0, 0.0, 0);
            let [tx, ty, tz] = n.map(|x| Bounded::from_parts(g * x, g.abs() * x.abs(), 1));
            [zero, zero, zero, tx, ty, tz]
        }
    }
}

/// The subsets of the six rows by size, as bit masks (`BY_SIZE[k][..COUNT[k]]`).
const BY_SIZE: [[u8; 20]; 7] = {
    let mut table = [[0u8; 20]; 7];
    let mut count = [0usize; 7];
    let mut mask = 0;
    while mask < 64 {
        let k = (mask as u8).count_ones() as usize;
        table[k][count[k]] = mask as u8;
        count[k] += 1;
        mask += 1;
    }
    table
};
/// How many subsets of each size: the binomial coefficients of 6.
const COUNT: [usize; 7] = [1, 6, 15, 20, 15, 6, 1];

/// The cofactors `c` of five columns: `det[cols_0 .. cols_4, v] = sum_r c_r v_r` for every
/// `v` (Laplace's expansion along the last column; the minors of the first `k` columns
/// on every set of `k` rows, built column by column: 186 products).
pub(crate) fn cofactors<T: Ring + Clone>(cols: [&[T; 6]; 5]) -> [T; 6] {
    let mut minors: Level<T> = std::array::from_fn(|_| T::leaf(0.0));
    minors[0] = T::leaf(1.0);
    for (k, col) in cols.iter().enumerate() {
        minors = add_column(&minors, k, col);
    }
    // det[cols, v] along its last column (index 5): sum_r (-1)^(r + 5) v_r M_r, with M_r
    // the minor of the five columns without row r.
    std::array::from_fn(|r| {
        let minor = &minors[usize::from(INDEX[63 & !(1 << r)])];
        if (r + 5) % 2 == 0 {
            minor.clone()
        } else {
            minor.neg()
        }
    })
}

/// [`cofactors`] in the filter of the differences `v_1 - v_0, .., v_5 - v_0` (each
/// `Bounded::leaf(v_k[r]).sub(&Bounded::leaf(v_0[r]))`), the same tree on plain `f64`s:
/// values and magnitudes bit for bit those of the generic evaluation, and its rounding
/// count, which on these leaves is the same for every minor of a size (`2, 5, 9, 14, 20`
/// for one to five columns). `None` where the generic evaluation would be poisoned for
/// some cofactor (a leaf out of the filter's range, a product underflowing): the caller
/// takes the generic one. The 6D hulls build a hyperplane for every face, so this is
/// their most frequent evaluation after the side test.
pub(crate) fn filtered_cofactors_of_differences(v: [&[f64; 6]; 6]) -> Option<[Bounded; 6]> {
    let mut value = [0.0f64; 32];
    let mut magnitude = [0.0f64; 32];
    let mut in_range = true;
    for k in 0..5 {
        for r in 0..6 {
            let (a, b) = (v[k + 1][r], v[0][r]);
            in_range &= leaf_in_range(a) & leaf_in_range(b);
            value[k * 6 + r] = a - b;
            magnitude[k * 6 + r] = a.abs() + b.abs();
        }
    }
    if !in_range {
        return None;
    }
    let mut minor = [0.0f64; 64];
    let mut minor_magnitude = [0.0f64; 64];
    (minor[0], minor_magnitude[0]) = (1.0, 1.0);
    let mut underflow = false;
    let (mut sum, mut sum_magnitude) = (0.0f64, 0.0f64);
    for step in &FILTERED_LAPLACE {
        let (entry, sub) = (usize::from(step.entry) & 31, usize::from(step.sub) & 63);
        let (a, b) = (value[entry], minor[sub]);
        let p = a * b;
        underflow |= product_underflows(p, a, b);
        let m = magnitude[entry] * minor_magnitude[sub];
        // `sum ± p` (a first term alone): the multiplications by 0, 1 and -1 are exact.
        (sum, sum_magnitude) = (
            sum * step.keep + step.sign * p,
            sum_magnitude * step.keep + m,
        );
        if step.last {
            let target = usize::from(step.target) & 63;
            (minor[target], minor_magnitude[target]) = (sum, sum_magnitude);
        }
    }
    if underflow {
        return None;
    }
    Some(std::array::from_fn(|r| {
        let mask = 63 & !(1 << r);
        let x = Bounded::from_parts(minor[mask], minor_magnitude[mask], 20);
        if (r + 5) % 2 == 0 {
            x
        } else {
            x.neg()
        }
    }))
}

/// One product of [`filtered_cofactors_of_differences`]: the minor on the rows `target`
/// (a mask) gains the entry `entry` (`6 k + row`, `k` its last column) times the minor on
/// the rows `sub` (the target's without `row`), as its first term or after those before,
/// with the sign of its place; `last` when the minor is then complete.
#[derive(Clone, Copy)]
struct FilteredStep {
    target: u8,
    entry: u8,
    sub: u8,
    last: bool,
    /// `0` for a minor's first term, else `1`.
    keep: f64,
    /// The sign of its place, `1` or `-1`.
    sign: f64,
}

/// The products of [`cofactors`] in its order (the row masks by size, each mask's rows
/// upwards; the `t`-th term of a minor of `k + 1` columns signed `(-1)^(t + k)`).
const FILTERED_LAPLACE: [FilteredStep; 186] = {
    let mut steps = [FilteredStep {
        target: 0,
        entry: 0,
        sub: 0,
        last: false,
        keep: 0.0,
        sign: 0.0,
    }; 186];
    let mut n = 0;
    let mut size = 1;
    while size <= 5 {
        let mut i = 0;
        while i < COUNT[size] {
            let mask = BY_SIZE[size][i];
            let mut t = 0;
            let mut row = 0;
            while row < 6 {
                if mask >> row & 1 == 1 {
                    steps[n] = FilteredStep {
                        target: mask,
                        entry: ((size - 1) * 6 + row) as u8,
                        sub: mask & !(1 << row),
                        last: t + 1 == size,
                        keep: if t == 0 { 0.0 } else { 1.0 },
                        sign: if (t + size - 1) % 2 == 0 { 1.0 } else { -1.0 },
                    };
                    n += 1;
                    t += 1;
                }
                row += 1;
            }
            i += 1;
        }
        size += 1;
    }
    assert!(n == 186);
    steps
};

/// The position of each row mask among the masks of its size (`BY_SIZE`).
const INDEX: [u8; 64] = {
    let mut index = [0u8; 64];
    let mut k = 0;
    while k < 7 {
        let mut i = 0;
        while i < COUNT[k] {
            index[BY_SIZE[k][i] as usize] = i as u8;
            i += 1;
        }
        k += 1;
    }
    index
};

/// The minors of one level, compact: `[i]` is that of the `i`-th row mask of the level's
/// size (`BY_SIZE`).
type Level<T> = [T; 20];

/// The minors after one more column: from those of the first `k` columns on every `k`
/// rows, those of the first `k + 1` on every `k + 1` rows, by Laplace's expansion along
/// the new column.
fn add_column<T: Ring + Clone>(minors: &Level<T>, k: usize, col: &[T; 6]) -> Level<T> {
    let mut next: Level<T> = std::array::from_fn(|_| T::leaf(0.0));
    for (slot, &mask) in next.iter_mut().zip(&BY_SIZE[k + 1][..COUNT[k + 1]]) {
        let mut bits = mask;
        let mut t = 0;
        let mut total: Option<T> = None;
        while bits != 0 {
            let row = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let sub = usize::from(INDEX[usize::from(mask & !(1 << row))]);
            let term = col[row].mul(&minors[sub]);
            total = Some(match (total, (t + k).is_multiple_of(2)) {
                (None, true) => term,
                (None, false) => term.neg(),
                (Some(s), true) => s.add_owned(&term),
                (Some(s), false) => s.sub_owned(&term),
            });
            t += 1;
        }
        if let Some(total) = total {
            *slot = total;
        }
    }
    next
}

/// A leaf of the filter from an `f64` the caller chose freely (an approximate inverse, an
/// approximate solution, a twist): one of magnitude below `2^-64` is replaced by zero, so
/// that it stays in the filter's range; the caller's value is then that, exactly.
#[inline]
fn chosen_leaf(x: f64) -> Bounded {
    Bounded::leaf(flushed(x))
}

/// `x`, or zero when its magnitude is below `2^-64` (a value the caller chose freely, kept
/// in the filter's range).
#[inline]
fn flushed(x: f64) -> f64 {
    if x.abs() < LEAF_MIN {
        0.0
    } else {
        x
    }
}

/// A twist the caller chose, scaled by a power of two so that its largest entry lies in
/// `[1, 2)`, entries then below `2^-64` flushed to zero; `None` for a zero or non-finite
/// twist. The twist the certificates below check is this one, exactly.
fn scaled_twist(c: &[f64; 6]) -> Option<[f64; 6]> {
    let largest = c.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let scale = super::filter::inverse_power_of_two(largest).filter(|_| largest > 0.0)?;
    let c = c.map(|x| flushed(x * scale));
    c.iter().all(|x| x.is_finite()).then_some(c)
}

/// An upper bound of `|v|` for the exact value `v` that `x` evaluates, or `None` when the
/// filter's analysis does not cover `x` (then nothing is certified).
#[inline]
fn magnitude_bound(x: Bounded) -> Option<f64> {
    x.is_certifiable()
        .then(|| x.value().abs() + x.error_bound())
}

/// Whether `B y = b` has a solution with every `y_i > 0`, `B` nonsingular: certified from
/// an approximate inverse `r` and an approximate solution `y` of the caller's choosing
/// (any `f64` values; only whether the certificate succeeds depends on them), for exact
/// `B` and `b` evaluated in [`Bounded`] (`b_cols` the columns of `B`).
///
/// The argument is Krawczyk's (Rump, "Verification methods", *Acta Numerica* 19, 2010,
/// section 10.1): with `C = I - R B` and `z = R (b - B y)`, both exact polynomials in the
/// inputs and in the chosen `R`, `y` (degree 1 in each), `||C|| < 1` makes `R B`, hence
/// `B`, nonsingular, and `(I - C)(y* - y) = z` for the exact solution `y*` gives
/// `||y* - y|| <= ||z|| / (1 - ||C||)` in the maximum norm.
///
/// `|C|` entrywise, as a matrix product in `f64` (the filter's bookkeeping at each of its
/// 216 products was most of the certificate's time): with `B^` the computed entries of `B`
/// and `E` their filter bounds (`|B - B^| <= E`), `C = (I - R B^) - R (B - B^)`, and the
/// computed `c = fl(I - R B^)` (an inner product of seven terms counting the identity's)
/// is within `gamma_7 (I + |R| |B^|)` of `I - R B^` (Higham, *Accuracy and Stability of
/// Numerical Algorithms*, section 3.1, when nothing underflows), so
/// `|C| <= |c| + gamma_7 I + |R| (gamma_7 |B^| + E)`, with `gamma_7 < 8 u = 2^-50`.
/// Nothing underflows: a nonzero `R` entry is at least `2^-64` (smaller ones are zeroed
/// first: `R` is the caller's choice) and below `2^64` (else `false`), and a nonzero
/// entry of `B^` or of its magnitudes is at least `2^-300` (checked; `bounded_wrench`'s
/// are at least `2^-296`), so every product exceeds `2^-420`. The residual `b - B y` is
/// evaluated in the filter, whose bound gives `|v| <= |v_computed| + bound`, and
/// `|z| <= |R| |b - B y|` entrywise (a nonzero residual's magnitude is at least
/// `2^-360`, its bound at least `2^-413`, so these products are above `2^-500`). The norms are sums of at most a few dozen nonnegative
/// terms computed in `f64`, below the exact sums by at most `(1 - u)^-40 < 2`, so the
/// computed norms are doubled. Asking `2 ||C|| <= 1/2` computed makes
/// `1 / (1 - ||C||) <= 2`, and `y_i > 4 max |z|` computed (again doubled) puts every
/// `y*_i` above zero. Overflow gives infinities, which fail the comparisons.
pub(crate) fn certify_positive_solution(
    b_cols: [&[Bounded; 6]; 6],
    b: &[Bounded; 6],
    r: &[[f64; 6]; 6],
    y: &[f64; 6],
) -> bool {
    const GAMMA_7: f64 = 8.0 * f64::EPSILON / 2.0;
    const TWO_TO_MINUS_300: f64 = f64::from_bits((1023 - 300) << 52);
    let r = r.map(|row| row.map(flushed));
    if r.iter()
        .flatten()
        .any(|x| !x.is_finite() || x.abs() >= LEAF_BOUND)
    {
        return false;
    }
    let tiny = |x: f64| x != 0.0 && x.abs() < TWO_TO_MINUS_300;
    if b_cols
        .iter()
        .flat_map(|c| c.iter())
        .any(|x| !x.is_certifiable() || tiny(x.value()) || tiny(x.magnitude()))
    {
        return false;
    }
    // Per column of B: its values, and gamma_7 |B^| + E.
    let mut values = [[0.0f64; 6]; 6];
    let mut slack = [[0.0f64; 6]; 6];
    for (k, col) in b_cols.iter().enumerate() {
        for (i, x) in col.iter().enumerate() {
            values[k][i] = x.value();
            slack[k][i] = GAMMA_7 * x.value().abs() + x.error_bound();
        }
    }
    let mut norm_c = 0.0f64;
    for (row, r_row) in r.iter().enumerate() {
        let mut sum = 0.0;
        for k in 0..6 {
            let (mut product, mut bound) = (0.0, 0.0);
            for i in 0..6 {
                product += r_row[i] * values[k][i];
                bound += r_row[i].abs() * slack[k][i];
            }
            let identity = if row == k { 1.0 } else { 0.0 };
            sum += (identity - product).abs() + GAMMA_7 * identity + bound;
        }
        // (A NaN, which the checks above exclude, would fail here rather than vanish.)
        if sum.is_nan() {
            return false;
        }
        norm_c = norm_c.max(sum);
    }
    if 2.0 * norm_c > 0.5 {
        return false;
    }
    let y = y.map(chosen_leaf);
    // The residual in the filter; then |z| <= |R| (|r^| + bound) entrywise, in f64 (the
    // products are above 2^-500: nothing underflows).
    let mut residual = [0.0f64; 6];
    for (i, slot) in residual.iter_mut().enumerate() {
        let r_i = b_cols
            .iter()
            .zip(&y)
            .fold(b[i], |s, (col, yk)| s.sub(&col[i].mul(yk)));
        let Some(m) = magnitude_bound(r_i) else {
            return false;
        };
        *slot = m;
    }
    let mut norm_z = 0.0f64;
    for r_row in &r {
        let z: f64 = (0..6).map(|i| r_row[i].abs() * residual[i]).sum();
        norm_z = norm_z.max(z);
    }
    let error = 4.0 * (2.0 * norm_z);
    y.iter().all(|yi| yi.value() > error)
}

/// Whether `c . w >= 0` for every wrench `w` of `ws`, every sign certified by the filter,
/// with `c` scaled by a power of two so that its largest entry lies in `[1, 2)` and entries
/// below `2^-64` after that replaced by zero (the twist certified is that one, exactly;
/// its direction is the caller's up to those entries). `false` when `c` is zero, a sign is
/// uncertain or negative.
pub(crate) fn certify_nonnegative_products(c: &[f64; 6], ws: &[[Bounded; 6]]) -> bool {
    let Some(c) = scaled_twist(c) else {
        return false;
    };
    let c = c.map(Bounded::leaf);
    ws.iter().all(|w| {
        matches!(
            dot6(&c, w).certified_sign(),
            Some(Sign::Positive | Sign::Zero)
        )
    })
}

/// The magnitudes of a wrench's trees as [`bounded_wrench`] evaluates them (the trees on
/// the leaves' absolute values, every `-` a `+`), without its range check: for
/// [`certify_positive_products`], whose caller has checked the leaves.
#[inline]
pub(crate) fn wrench_magnitudes(w: &WrenchLeaves) -> [f64; 6] {
    let with_moment = |p: &[f64; 3], me: [f64; 3]| {
        let mp = p.map(f64::abs);
        [
            me[0],
            me[1],
            me[2],
            mp[1] * me[2] + mp[2] * me[1],
            mp[2] * me[0] + mp[0] * me[2],
            mp[0] * me[1] + mp[1] * me[0],
        ]
    };
    match w {
        WrenchLeaves::Ray { p, n, mu, t } => with_moment(
            p,
            std::array::from_fn(|i| n[i].abs() + mu.abs() * t[i].abs()),
        ),
        WrenchLeaves::Force { p, f } => with_moment(p, f.map(f64::abs)),
        WrenchLeaves::Torsion { n, g, .. } => [
            0.0,
            0.0,
            0.0,
            g.abs() * n[0].abs(),
            g.abs() * n[1].abs(),
            g.abs() * n[2].abs(),
        ],
    }
}

/// Whether `c . w > 0` for every wrench, certified in plain `f64` from the wrenches'
/// computed values `values` ([`rounded_wrench`]) and `magnitudes` ([`wrench_magnitudes`]),
/// for wrenches whose leaves are all zero or in the filter's range (the caller checks);
/// `c` is scaled and flushed as in [`certify_nonnegative_products`].
///
/// The filter's bound on each entry is `|w^ - w| <= (k + 1) u m^` with `k <= 4`, and
/// `|w^| <= m^` (rounding is monotone), so with `D^ = fl(sum c_i w^_i)` (no product
/// underflows: `|c_i| >= 2^-64` or zero, a nonzero entry at least `2^-296`) Higham's
/// inner-product bound gives `|D^ - c . w| <= (gamma_6 + 5 u (1 + u)) sum |c_i| m^_i
/// < 12 u sum |c_i| m^_i`, and the sum computed in `f64` is below the exact one by at most
/// `(1 - u)^-11 < 2`: `D^ > 2^-48 M^` (`M^` the computed sum, `2^-48 = 32 u`) certifies
/// `c . w > 0`. A product the bound cannot certify (an exact zero among them) fails, and
/// the caller's exact path decides.
pub(crate) fn certify_positive_products(
    c: &[f64; 6],
    values: &[[f64; 6]],
    magnitudes: impl Iterator<Item = [f64; 6]>,
) -> bool {
    let Some(c) = scaled_twist(c) else {
        return false;
    };
    let a = c.map(f64::abs);
    const TWO_TO_MINUS_48: f64 = f64::from_bits((1023 - 48) << 52);
    values.iter().zip(magnitudes).all(|(w, m)| {
        let d = (0..6).fold(0.0, |s, i| s + c[i] * w[i]);
        let bound = (0..6).fold(0.0, |s, i| s + a[i] * m[i]);
        d > TWO_TO_MINUS_48 * bound
    })
}

/// Minus the sum of the wrenches, in [`Bounded`]: added in runs of sixteen and the runs'
/// sums in a balanced tree, so the rounding count grows with the logarithm of the number
/// of wrenches, not with their number.
pub(crate) fn negated_sum(ws: impl Iterator<Item = [Bounded; 6]>) -> [Bounded; 6] {
    let zero = [Bounded::leaf(0.0); 6];
    // Inline for up to 64 wrenches: the force-closure certificate sums a few.
    let mut runs: smallvec::SmallVec<[[Bounded; 6]; 4]> = smallvec::SmallVec::new();
    let (mut run, mut in_run) = (zero, 0);
    for w in ws {
        for (s, x) in run.iter_mut().zip(&w) {
            *s = s.sub(x);
        }
        in_run += 1;
        if in_run == 16 {
            runs.push(run);
            (run, in_run) = (zero, 0);
        }
    }
    if in_run > 0 || runs.is_empty() {
        runs.push(run);
    }
    while runs.len() > 1 {
        runs = runs
            .chunks(2)
            .map(|pair| match pair {
                [a, b] => std::array::from_fn(|i| a[i].add(&b[i])),
                [a] => *a,
                _ => zero,
            })
            .collect();
    }
    runs[0]
}

/// `c . v`, summed as a tree (two levels of two, then the pairs: five additions, depth
/// three).
#[inline]
pub(crate) fn dot6<T: Ring>(c: &[T; 6], v: &[T; 6]) -> T {
    let p: [T; 6] = std::array::from_fn(|i| c[i].mul(&v[i]));
    p[0].add(&p[1]).add(&p[2].add(&p[3])).add(&p[4].add(&p[5]))
}

/// For a vector `f` against the axis `n` (any length): `(f . n, (f . n)^2,
/// |f|^2 |n|^2 - (f . n)^2)`, the last `|f_t|^2 |n|^2` (Lagrange's identity) with `f_t`
/// the part of `f` orthogonal to `n`. The circular cone of `mu` and its dual compare the
/// last two (degree 4 in `f`, `n` and `mu` together, exact in dyadics).
fn circular_terms(f: &[Dyadic; 3], n: &[Dyadic; 3]) -> (Dyadic, Dyadic, Dyadic) {
    let along = dot3(f, n);
    let squared = &along * &along;
    let tangential = &(&dot3(f, f) * &dot3(n, n)) - &squared;
    (along, squared, tangential)
}

/// Whether `f` lies in the relative interior of the circular friction cone of `mu` about
/// `n`, exactly: for `mu > 0`, `f . n > 0` and `|f_t| < mu f_n` (on squares, degree 4);
/// for `mu = 0` (the cone is the ray of `n`), `f` a positive multiple of `n` (`f x n = 0`,
/// degree 2, and `f . n > 0`).
pub(crate) fn strictly_inside_circular_cone(f: &[Dyadic; 3], n: &[Dyadic; 3], mu: &Dyadic) -> bool {
    if mu.sign() == Sign::Zero {
        let parallel = cross3(f, n).iter().all(|x| x.sign() == Sign::Zero);
        return parallel && dot3(f, n).sign() == Sign::Positive;
    }
    // |f_t| < mu f_n, squared and times |n|^2: mu^2 (f . n)^2 - |f_t|^2 |n|^2 > 0.
    let (along, squared, tangential) = circular_terms(f, n);
    along.sign() == Sign::Positive
        && (&(&(mu * mu) * &squared) - &tangential).sign() == Sign::Positive
}

/// Whether `g . f >= 0` for every `f` of the circular friction cone of `mu` about `n`
/// (`g` in the dual cone `{|g_t| <= g_n / mu}`), exactly: `g . n >= 0` and
/// `(g . n)^2 - mu^2 (|g|^2 |n|^2 - (g . n)^2) >= 0` (degree 4; for `mu = 0` the second is
/// a square, the dual a half-space).
pub(crate) fn in_dual_circular_cone(g: &[Dyadic; 3], n: &[Dyadic; 3], mu: &Dyadic) -> bool {
    let (along, squared, tangential) = circular_terms(g, n);
    along.sign() != Sign::Negative
        && (&squared - &(&(mu * mu) * &tangential)).sign() != Sign::Negative
}

/// Exact columns as integers: every entry times one common power of two (positive, so
/// neither a rank, a weight's certificate nor a twist's changes).
pub(crate) fn integer_columns<'a>(
    columns: impl IntoIterator<Item = &'a [Dyadic; 6]> + Clone,
) -> Vec<[IBig; 6]> {
    let lowest = columns
        .clone()
        .into_iter()
        .flatten()
        .filter(|x| x.sign() != Sign::Zero)
        .map(Dyadic::exponent)
        .min()
        .unwrap_or(0);
    columns
        .into_iter()
        .map(|c| {
            std::array::from_fn(|i| {
                if c[i].sign() == Sign::Zero {
                    IBig::ZERO
                } else {
                    c[i].mantissa() << (c[i].exponent() - lowest) as usize
                }
            })
        })
        .collect()
}

/// The first linearly independent columns, greedily in order (a basis of their span,
/// its size the rank), exactly: the columns as integers ([`integer_columns`]), then
/// fraction-free (Bareiss) elimination, whose every division is exact.
pub(crate) fn independent_columns(columns: &[[Dyadic; 6]]) -> Vec<usize> {
    let integers = integer_columns(columns);
    // Rows are the six coordinates, one entry a column.
    let mut a: Vec<Vec<IBig>> = (0..6)
        .map(|i| integers.iter().map(|c| c[i].clone()).collect())
        .collect();
    let mut chosen = Vec::new();
    let mut previous = IBig::ONE;
    let mut row = 0;
    for j in 0..columns.len() {
        if row == 6 {
            break;
        }
        let Some(r) = (row..6).find(|&r| a[r][j] != IBig::ZERO) else {
            continue;
        };
        a.swap(row, r);
        let pivot = a[row][j].clone();
        let (top, below) = a.split_at_mut(row + 1);
        let pivot_row = &top[row];
        for r in below.iter_mut() {
            let factor = r[j].clone();
            for (x, y) in r.iter_mut().zip(pivot_row).skip(j) {
                *x = &(&(&pivot * &*x) - &(&factor * y)) / &previous;
            }
        }
        previous = pivot;
        chosen.push(j);
        row += 1;
    }
    chosen
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::Dyadic;
    use rand::{Rng, SeedableRng};

    /// The Krawczyk certificate agrees with exact arithmetic: on random small-integer
    /// systems it never certifies a solution with an entry `<= 0` or a singular `B`, and
    /// it certifies the well-conditioned ones with positive solutions.
    #[test]
    fn positive_solutions_are_certified_as_exact_arithmetic_finds_them() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let (mut certified, mut positive) = (0, 0);
        for round in 0..400 {
            let cols: [[f64; 6]; 6] = std::array::from_fn(|_| {
                std::array::from_fn(|_| f64::from(rng.random_range(-3i32..=3)))
            });
            // Some singular systems: a column repeated.
            let mut cols = cols;
            if round % 10 == 0 {
                cols[5] = cols[0];
            }
            // b = B y for an integer y, mostly positive: y is then the solution when B is
            // nonsingular.
            let y_true: [i32; 6] = std::array::from_fn(|_| {
                if rng.random_bool(0.9) {
                    rng.random_range(1..=4)
                } else {
                    rng.random_range(-1..=0)
                }
            });
            let b: [f64; 6] =
                std::array::from_fn(|i| (0..6).map(|k| cols[k][i] * f64::from(y_true[k])).sum());
            let exact_cols: Vec<[Dyadic; 6]> = cols
                .iter()
                .map(|v| v.map(|x| Dyadic::from_f64(x).unwrap()))
                .collect();
            let c: [&[Dyadic; 6]; 6] = std::array::from_fn(|k| &exact_cols[k]);
            let det = dot6(&cofactors([c[0], c[1], c[2], c[3], c[4]]), c[5]).sign();
            let truly_positive = det != Sign::Zero && y_true.iter().all(|&y| y > 0);
            // The caller's approximations: Gauss-Jordan in f64.
            let Some((r, y)) = approximate_inverse_and_solution(&cols, &b) else {
                continue;
            };
            let bounded: Vec<[Bounded; 6]> = cols.iter().map(|c| c.map(Bounded::leaf)).collect();
            let refs: [&[Bounded; 6]; 6] = std::array::from_fn(|k| &bounded[k]);
            let ok = certify_positive_solution(refs, &b.map(Bounded::leaf), &r, &y);
            assert!(
                !ok || truly_positive,
                "certified a wrong system {cols:?} {b:?}"
            );
            certified += usize::from(ok);
            positive += usize::from(truly_positive);
        }
        eprintln!("{certified} certified of {positive} positive");
        assert!(
            positive > 100 && certified * 10 >= positive * 9,
            "{certified} of {positive}"
        );
    }

    /// `R ~ B^-1` and `y ~ B^-1 b` by Gauss-Jordan with partial pivoting (the columns of
    /// `B` given), `None` when a pivot is zero.
    fn approximate_inverse_and_solution(
        cols: &[[f64; 6]; 6],
        b: &[f64; 6],
    ) -> Option<([[f64; 6]; 6], [f64; 6])> {
        let mut a: [[f64; 13]; 6] = std::array::from_fn(|i| {
            std::array::from_fn(|j| match j {
                0..6 => cols[j][i],
                6..12 => f64::from(u8::from(j - 6 == i)),
                _ => b[i],
            })
        });
        for k in 0..6 {
            let p = (k..6).max_by(|&x, &y| a[x][k].abs().total_cmp(&a[y][k].abs()))?;
            if a[p][k] == 0.0 {
                return None;
            }
            a.swap(k, p);
            let pivot = a[k][k];
            a[k] = a[k].map(|x| x / pivot);
            for i in (0..6).filter(|&i| i != k) {
                let f = a[i][k];
                let row_k = a[k];
                for (x, y) in a[i].iter_mut().zip(row_k) {
                    *x -= f * y;
                }
            }
        }
        Some((
            std::array::from_fn(|i| std::array::from_fn(|j| a[i][6 + j])),
            std::array::from_fn(|i| a[i][12]),
        ))
    }

    /// The dyadic cofactors expand the determinant: `sum_r c_r v_r` is the 6 x 6
    /// determinant by its 720 permutations, on columns mixing zeros, small integers, tiny
    /// and ordinary values, some with a column repeated.
    #[test]
    fn the_cofactors_expand_the_determinant() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let pick = |rng: &mut rand_chacha::ChaCha8Rng| -> f64 {
            let x: f64 = rng.random_range(-1.0..1.0);
            match rng.random_range(0..10) {
                0 => 0.0,
                1 => x * 2f64.powi(-70),
                2 => x * 2f64.powi(-500),
                3 => f64::from(rng.random_range(-3i32..=3)),
                _ => x * 2f64.powi(rng.random_range(-20..20)),
            }
        };
        let mut permutations: Vec<([usize; 6], bool)> = Vec::new();
        for n in 0..6usize.pow(6) {
            let p: [usize; 6] = std::array::from_fn(|k| n / 6usize.pow(k as u32) % 6);
            if (0..6).all(|x| p.contains(&x)) {
                let inversions = (0..6)
                    .flat_map(|i| (i + 1..6).map(move |j| (i, j)))
                    .filter(|&(i, j)| p[i] > p[j])
                    .count();
                permutations.push((p, inversions % 2 == 0));
            }
        }
        assert_eq!(permutations.len(), 720);
        let mut nonzero = 0;
        for round in 0..200 {
            let mut cols: [[f64; 6]; 6] =
                std::array::from_fn(|_| std::array::from_fn(|_| pick(&mut rng)));
            if round % 7 == 0 {
                cols[4] = cols[1];
            }
            let exact: Vec<[Dyadic; 6]> = cols
                .iter()
                .map(|c| c.map(|x| Dyadic::from_f64(x).unwrap()))
                .collect();
            let c: [&[Dyadic; 6]; 5] = std::array::from_fn(|k| &exact[k]);
            // Entry (row i, column k) is cols[k][i].
            let mut det = Dyadic::ZERO;
            for (p, even) in &permutations {
                let term = (0..6).fold(Dyadic::from_f64(1.0).unwrap(), |t, k| {
                    t.mul(&exact[k][p[k]])
                });
                det = if *even {
                    det.add(&term)
                } else {
                    det.sub(&term)
                };
            }
            assert_eq!(
                dot6(&cofactors(c), &exact[5]).sub(&det).sign(),
                Sign::Zero,
                "round {round}"
            );
            nonzero += usize::from(det.sign() != Sign::Zero);
        }
        assert!(nonzero > 100, "{nonzero}");
    }

    /// The filtered cofactors of differences written out are the generic tree's: values
    /// (but for the sign of a zero), magnitudes and rounding counts, and `None` exactly
    /// where the generic evaluation has a poisoned cofactor (leaves out of range, tiny
    /// products), on points mixing zeros, small integers and values of every size.
    #[test]
    fn the_filtered_cofactors_of_differences_are_the_generic_tree() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
        let (mut some, mut none) = (0, 0);
        for round in 0..3000 {
            let wide = round % 3 == 0;
            let pick = |rng: &mut rand_chacha::ChaCha8Rng| -> f64 {
                let x: f64 = rng.random_range(-1.0..1.0);
                match rng.random_range(0..12) {
                    0 => 0.0,
                    1 => f64::from(rng.random_range(-3i32..=3)),
                    2 if wide => x * 2f64.powi(-70),
                    3 if wide => x * 2f64.powi(70),
                    4 => x * 2f64.powi(-60),
                    _ => x * 2f64.powi(rng.random_range(-30..30)),
                }
            };
            let mut v: Vec<[f64; 6]> = (0..6)
                .map(|_| std::array::from_fn(|_| pick(&mut rng)))
                .collect();
            if round % 11 == 0 {
                v[3] = v[1];
            }
            let refs: [&[f64; 6]; 6] = std::array::from_fn(|k| &v[k]);
            let d: [[Bounded; 6]; 5] = std::array::from_fn(|k| {
                std::array::from_fn(|r| Bounded::leaf(v[k + 1][r]).sub(&Bounded::leaf(v[0][r])))
            });
            let generic = cofactors([&d[0], &d[1], &d[2], &d[3], &d[4]]);
            match filtered_cofactors_of_differences(refs) {
                Some(ours) => {
                    some += 1;
                    for (x, y) in ours.iter().zip(&generic) {
                        assert!(
                            x.value() == y.value()
                                && (x.value() == 0.0 || x.value().to_bits() == y.value().to_bits())
                                && x.magnitude().to_bits() == y.magnitude().to_bits()
                                && x.roundings() == y.roundings(),
                            "round {round}: {x:?} against {y:?}"
                        );
                    }
                }
                None => {
                    none += 1;
                    assert!(generic.iter().any(|y| y.is_poisoned()), "round {round}");
                }
            }
            if generic.iter().any(|y| y.is_poisoned()) {
                assert!(
                    filtered_cofactors_of_differences(refs).is_none(),
                    "round {round}"
                );
            }
        }
        assert!(some > 1000 && none > 100, "{some} {none}");
    }

    /// The hand-kept wrench is the generic tree's, bit for bit, wherever the generic one
    /// is certifiable, and poisoned wherever a leaf is out of range.
    #[test]
    fn the_bounded_wrench_is_the_generic_tree() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        let pick = |rng: &mut rand_chacha::ChaCha8Rng| -> f64 {
            match rng.random_range(0..8) {
                0 => 0.0,
                1 => 1e-30,
                2 => 3e25,
                _ => rng.random_range(-4.0..4.0),
            }
        };
        for k in 0..3000 {
            let v3 = |rng: &mut rand_chacha::ChaCha8Rng| -> [f64; 3] {
                std::array::from_fn(|_| pick(rng))
            };
            let (p, n, t, f) = (v3(&mut rng), v3(&mut rng), v3(&mut rng), v3(&mut rng));
            let mu = pick(&mut rng).abs();
            let leaves = match k % 3 {
                0 => WrenchLeaves::Ray { p, n, mu, t },
                1 => WrenchLeaves::Force { p, f },
                _ => WrenchLeaves::Torsion {
                    n,
                    g: mu,
                    negative: k % 2 == 0,
                },
            };
            let generic = wrench_entries::<Bounded>(&leaves);
            let kept = bounded_wrench(&leaves);
            let plain = rounded_wrench(&leaves);
            for (a, b) in generic.iter().zip(&plain) {
                assert_eq!(a.value().to_bits(), b.to_bits(), "{leaves:?}");
            }
            if generic.iter().all(|x| x.is_certifiable()) {
                for (a, b) in generic.iter().zip(&kept) {
                    assert_eq!(a.value().to_bits(), b.value().to_bits(), "{leaves:?}");
                    assert_eq!(a.magnitude().to_bits(), b.magnitude().to_bits());
                    assert_eq!(a.roundings(), b.roundings(), "{leaves:?}");
                }
            } else {
                assert!(kept.iter().all(|x| !x.is_certifiable()), "{leaves:?}");
            }
        }
    }

    /// The plain certificate of positive products: never a product that is not exactly
    /// positive, on integer wrenches (in range) and random twists.
    #[test]
    fn positive_products_are_certified_only_when_exactly_so() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
        let mut certified = 0;
        for _ in 0..3000 {
            let c: [f64; 6] = std::array::from_fn(|_| f64::from(rng.random_range(-3i32..=3)));
            let leaves: Vec<WrenchLeaves> = (0..3)
                .map(|_| {
                    let v = |rng: &mut rand_chacha::ChaCha8Rng| -> [f64; 3] {
                        std::array::from_fn(|_| f64::from(rng.random_range(-2i32..=2)))
                    };
                    WrenchLeaves::Ray {
                        p: v(&mut rng),
                        n: v(&mut rng),
                        mu: 0.5,
                        t: v(&mut rng),
                    }
                })
                .collect();
            let exact = leaves.iter().all(|w| {
                let e = wrench_entries::<Dyadic>(w);
                let cd = c.map(|x| Dyadic::from_f64(x).unwrap());
                dot6(&cd, &e).sign() == Sign::Positive
            });
            let values: Vec<[f64; 6]> = leaves.iter().map(rounded_wrench).collect();
            for w in &leaves {
                let (b, m) = (bounded_wrench(w), wrench_magnitudes(w));
                for (x, y) in b.iter().zip(&m) {
                    assert_eq!(x.magnitude().to_bits(), y.to_bits());
                }
            }
            let ok = certify_positive_products(&c, &values, leaves.iter().map(wrench_magnitudes));
            assert!(!ok || exact, "{c:?} {leaves:?}");
            certified += usize::from(ok);
        }
        assert!(certified > 20, "{certified}");
    }

    /// A twist certified against exact products: never a negative one.
    #[test]
    fn nonnegative_products_are_certified_only_when_exactly_so() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut certified = 0;
        for _ in 0..2000 {
            let c: [f64; 6] = std::array::from_fn(|_| f64::from(rng.random_range(-2i32..=2)));
            let ws: Vec<[f64; 6]> = (0..4)
                .map(|_| std::array::from_fn(|_| f64::from(rng.random_range(-2i32..=2))))
                .collect();
            let exact = ws.iter().all(|w| {
                let d: i64 = c.iter().zip(w).map(|(a, b)| (a * b) as i64).sum();
                d >= 0
            });
            let bounded: Vec<[Bounded; 6]> = ws.iter().map(|w| w.map(Bounded::leaf)).collect();
            let ok = certify_nonnegative_products(&c, &bounded);
            assert!(
                !ok || (exact && c.iter().any(|&x| x != 0.0)),
                "{c:?} {ws:?}"
            );
            certified += usize::from(ok);
        }
        assert!(certified > 20, "{certified}");
    }
}
