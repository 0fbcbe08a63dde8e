//! The spatial polynomials, over a [`Ring`]: a primitive wrench's six entries from its
//! leaves (degree 2 for a ray's force, 3 for its moment), and the cofactors of five
//! wrenches (the generalised cross product), from which every 6x6 determinant of wrenches
//! the spatial test signs is a dot product: `det[w_1 .. w_5, v] = c . v`, degree 15 in
//! the inputs for six rays. The spatial module evaluates them in [`super::filter::Bounded`]
//! and leaves whatever the bound cannot certify to its exact integer path.

use super::vocabulary::Ring;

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
                (Some(s), true) => s.add(&term),
                (Some(s), false) => s.sub(&term),
            });
            t += 1;
        }
        if let Some(total) = total {
            *slot = total;
        }
    }
    next
}

/// Cramer's numerators of `B x = b`: `det B[i := b]` for each column `i`, and `det B`.
///
/// Each `det B[i := b]` is `(-1)^(5 - i)` times the determinant of the columns of `B`
/// without column `i`, then `b`; the minors of the columns before `i` are shared, so the
/// six take 672 products where six cofactor sets would take 1,116 (and `det B` six more).
pub(crate) fn cramer_numerators<T: Ring + Clone>(b_cols: [&[T; 6]; 6], b: &[T; 6]) -> ([T; 6], T) {
    // prefix[k]: the minors of the first k columns of B.
    let mut prefix: Vec<Level<T>> = Vec::with_capacity(7);
    let mut start: Level<T> = std::array::from_fn(|_| T::leaf(0.0));
    start[0] = T::leaf(1.0);
    prefix.push(start);
    for (k, col) in b_cols.iter().enumerate() {
        let next = add_column(&prefix[k], k, col);
        prefix.push(next);
    }
    let det = prefix[6][0].clone();
    let numerators = std::array::from_fn(|i| {
        let mut minors = prefix[i].clone();
        let rest = b_cols.iter().skip(i + 1).copied().chain(std::iter::once(b));
        for (k, col) in (i..).zip(rest) {
            minors = add_column(&minors, k, col);
        }
        let value = minors[0].clone();
        if (5 - i) % 2 == 0 {
            value
        } else {
            value.neg()
        }
    });
    (numerators, det)
}

/// `c . v`, summed as a tree (two levels of two, then the pairs: five additions, depth
/// three).
#[inline]
pub(crate) fn dot6<T: Ring>(c: &[T; 6], v: &[T; 6]) -> T {
    let p: [T; 6] = std::array::from_fn(|i| c[i].mul(&v[i]));
    p[0].add(&p[1]).add(&p[2].add(&p[3])).add(&p[4].add(&p[5]))
}

/// The sum of wrenches, entry by entry, as a balanced tree (depth `ceil(log2 n)`).
pub(crate) fn sum_wrenches<T: Ring + Clone>(ws: &[[T; 6]]) -> [T; 6] {
    match ws {
        [] => std::array::from_fn(|_| T::leaf(0.0)),
        [one] => one.clone(),
        _ => {
            let (a, b) = ws.split_at(ws.len() / 2);
            let (a, b) = (sum_wrenches(a), sum_wrenches(b));
            std::array::from_fn(|i| a[i].add(&b[i]))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::Dyadic;
    use rand::{Rng, SeedableRng};

    /// Cramer's numerators from shared minors equal the cofactor expansion of each
    /// determinant, exactly (dyadic arithmetic), and `det B` too.
    #[test]
    fn cramer_numerators_are_the_determinants_with_a_column_replaced() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        for _ in 0..200 {
            let mut column = || -> [Dyadic; 6] {
                std::array::from_fn(|_| {
                    Dyadic::from_f64(f64::from(rng.random_range(-3i32..=3))).unwrap()
                })
            };
            let cols: Vec<[Dyadic; 6]> = (0..6).map(|_| column()).collect();
            let b = column();
            let refs: [&[Dyadic; 6]; 6] = std::array::from_fn(|i| &cols[i]);
            let (numerators, det) = cramer_numerators(refs, &b);
            let det_with = |replace: Option<usize>| {
                let c: [&[Dyadic; 6]; 6] =
                    std::array::from_fn(|k| if Some(k) == replace { &b } else { &cols[k] });
                dot6(&cofactors([c[0], c[1], c[2], c[3], c[4]]), c[5])
            };
            assert_eq!(det, det_with(None));
            for (i, n) in numerators.iter().enumerate() {
                assert_eq!(
                    (n - &det_with(Some(i))).sign(),
                    crate::predicates::Sign::Zero
                );
            }
        }
    }
}
