//! The spatial L1 and L-infinity epsilons by brute force, to hold the library's hulls to.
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
//!
//! The L-infinity epsilon ([`epsilon_linf`]) is the distance from the origin to the
//! boundary of the Minkowski sum `S` of the contacts' sets `P_i = conv{0, w_i1, ..}`,
//! computed without building `S`: it is `min h(u) / |u|` over the directions `u`, with
//! `h(u) = sum_i max_{v in P_i} u . v` the sum's support function (every direction gives
//! at least the distance; a facet's normal gives it). A facet of `S` is a sum of faces of
//! the `P_i`, so its direction space is spanned by differences of points of one contact's
//! set each: from every contact a subset of its points (the origin among them) or none,
//! the differences of each subset from its first point, five in all; every such choice
//! with a nonzero cross product gives a direction, both signs tried, and the least
//! `h(u) / |u|` over them is the epsilon; `0` when some `h(u)` is `0` or when no choice
//! spans a hyperplane. [`linf_directions`] counts the choices: a few contacts of three
//! or four rays. A float filter with a bound on its rounding skips the directions
//! certainly above the least so far, and the rest are taken exactly.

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
    quality_wrench_groups(contacts, reference, length).concat()
}

/// [`quality_wrenches`] contact by contact: each contact's wrenches, in order.
pub fn quality_wrench_groups(
    contacts: &[forceclosure::spatial::SpatialContact],
    reference: Option<[f64; 3]>,
    length: Option<f64>,
) -> Vec<Vec<[f64; 6]>> {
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
    let mut groups = Vec::new();
    for c in contacts {
        let mut out = Vec::new();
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
        groups.push(out);
    }
    groups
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

/// How many directions [`epsilon_linf`] tries on `groups`: the ways to pick, contact by
/// contact, `s_i` of its `k_i + 1` points (its wrenches and the origin), `s_i = 0` or
/// `s_i >= 2`, with `sum (s_i - 1) = 5`. For choosing what is small enough to run.
pub fn linf_directions(groups: &[Vec<[f64; 6]>]) -> u64 {
    let choose = |n: u64, k: u64| (0..k).fold(1u64, |a, i| a * (n - i) / (i + 1));
    let mut ways = [1u64, 0, 0, 0, 0, 0]; // ways[d]: the choices so far spanning d dimensions
    for w in groups {
        let points = w.len() as u64 + 1;
        let before = ways;
        for (d, &b) in before.iter().enumerate() {
            for s in 2..=points.min(6 - d as u64) {
                ways[d + s as usize - 1] += b * choose(points, s);
            }
        }
    }
    ways[5]
}

/// The L-infinity epsilon of the contacts' wrench sets `groups` (each contact's wrenches)
/// by brute force (see the module docs), in the units of the wrenches.
///
/// # Panics
/// For a contact of more than 23 wrenches (its subsets are enumerated).
pub fn epsilon_linf(groups: &[Vec<[f64; 6]>]) -> f64 {
    let (w, low) = integers(&groups.concat());
    let zero = || std::array::from_fn::<BigInt, 6, _>(|_| BigInt::zero());
    let mut rest = w.into_iter();
    let sets: Vec<Vec<[BigInt; 6]>> = groups
        .iter()
        .map(|g| {
            std::iter::once(zero())
                .chain(rest.by_ref().take(g.len()))
                .collect()
        })
        .collect();
    // `h(n)` and `h(-n)` at once: each set's largest and least `n . v` (0 among them).
    let supports = |n: &[BigInt; 6]| -> (BigInt, BigInt) {
        let (mut up, mut down) = (BigInt::zero(), BigInt::zero());
        for set in &sets {
            let dots = set.iter().map(|v| dot(n, v));
            let (hi, lo) = dots.fold((BigInt::zero(), BigInt::zero()), |(hi, lo), d| {
                (
                    if d > hi { d.clone() } else { hi },
                    if d < lo { d } else { lo },
                )
            });
            up += hi;
            down -= lo;
        }
        (up, down)
    };
    let filter = Filter::new(&sets);
    // The least so far, in the wrenches' units and in the filter's.
    let (mut least, mut least_top) = (f64::INFINITY, f64::INFINITY);
    let mut on_boundary = false;
    each_choice(&sets, 0, &mut Vec::new(), &mut |rows| {
        if on_boundary {
            return; // the answer is 0 already
        }
        let n = cross5(&[rows[0], rows[1], rows[2], rows[3], rows[4]]);
        if n.iter().all(Zero::is_zero) || filter.beyond(&n, least_top) {
            return;
        }
        let (up, down) = supports(&n);
        if up.is_zero() || down.is_zero() {
            on_boundary = true; // the origin on the sum's boundary
            return;
        }
        let squares = dot(&n, &n);
        for h in [&up, &down] {
            let r = ratio_over_root(h, &squares, low);
            if r < least {
                least = r;
                least_top = ratio_over_root(h, &squares, -filter.shift);
            }
        }
    });
    if on_boundary || !least.is_finite() {
        0.0
    } else {
        least
    }
}

/// Every choice, contact by contact from `from`, of a subset of each set (or none) whose
/// differences from the subset's first point number five in all, passed to `each`.
fn each_choice<'a>(
    sets: &'a [Vec<[BigInt; 6]>],
    from: usize,
    rows: &mut Vec<[BigInt; 6]>,
    each: &mut dyn FnMut(&[&[BigInt; 6]]),
) {
    if rows.len() == 5 {
        let refs: Vec<&[BigInt; 6]> = rows.iter().collect();
        each(&refs);
        return;
    }
    let Some(set) = sets.get(from) else {
        return;
    };
    each_choice(sets, from + 1, rows, each); // nothing of this contact
    assert!(
        set.len() <= 24,
        "the brute force is for contacts of a few wrenches, not {}",
        set.len() - 1
    );
    let left = 5 - rows.len();
    // Subsets by their bit masks: at least two points, at most `left + 1`.
    for mask in 1u32..(1 << set.len()) {
        let size = mask.count_ones() as usize;
        if size < 2 || size > left + 1 {
            continue;
        }
        let mut points = (0..set.len()).filter(|i| mask & (1 << i) != 0);
        let first = &set[points.next().unwrap_or(0)];
        let before = rows.len();
        rows.extend(points.map(|i| std::array::from_fn(|k| &set[i][k] - &first[k])));
        each_choice(sets, from + 1, rows, each);
        rows.truncate(before);
    }
}

/// A float filter that skips a direction whose `h(u) / |u|` (both signs) is certainly above
/// the least so far, with a bound on every rounding, so that the least is unchanged (up
/// to the `2^-60` to which [`ratio_over_root`] gives the least so far).
/// The points are the integers' top 60 bits (the largest component's), `2^-shift` times
/// the integers up to truncation.
struct Filter {
    sets: Vec<Vec<[f64; 6]>>,
    shift: i64,
    /// The largest component of the points, in the filter's units.
    largest: f64,
}

impl Filter {
    fn new(sets: &[Vec<[BigInt; 6]>]) -> Filter {
        let bits = sets
            .iter()
            .flatten()
            .flatten()
            .map(|x| x.bits())
            .max()
            .unwrap_or(0);
        let shift = bits.saturating_sub(60) as i64;
        let sets: Vec<Vec<[f64; 6]>> = sets
            .iter()
            .map(|set| {
                set.iter()
                    .map(|v| v.clone().map(|x| top(&x, shift)))
                    .collect()
            })
            .collect();
        let largest = sets
            .iter()
            .flatten()
            .flatten()
            .fold(0.0f64, |a, x| a.max(x.abs()));
        Filter {
            sets,
            shift,
            largest,
        }
    }

    /// Whether the direction `n`'s `h(n) / |n|` and `h(-n) / |n|` both certainly exceed
    /// `least` (in the filter's units).
    fn beyond(&self, n: &[BigInt; 6], least: f64) -> bool {
        if !least.is_finite() {
            return false;
        }
        let bits = n.iter().map(|x| x.bits()).max().unwrap_or(0);
        let u: [f64; 6] = std::array::from_fn(|k| top(&n[k], bits.saturating_sub(60) as i64));
        let umax = u.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        // Each dot product within `1e-13 * umax * 6 * largest` of the exact one of the
        // filter's numbers (truncating `n` and the points to 60 bits moves each term by
        // `2^-59` of `umax * largest`; six products and five sums by `6 * 2^-53` more).
        let err = 1e-13 * umax * 6.0 * self.largest;
        let (mut up, mut down) = (0.0f64, 0.0f64);
        for set in &self.sets {
            let (mut hi, mut lo) = (0.0f64, 0.0f64);
            for v in set {
                let d: f64 = (0..6).map(|k| u[k] * v[k]).sum();
                hi = hi.max(d);
                lo = lo.min(d);
            }
            up += (hi - err).max(0.0);
            down += (-lo - err).max(0.0);
        }
        let length = u.iter().map(|x| x * x).sum::<f64>().sqrt() * (1.0 + 1e-13);
        up.min(down) / length * (1.0 - 1e-13) > least
    }
}

/// `x / 2^shift` truncated, as an `f64` (exact below 2^53, rounded above).
fn top(x: &BigInt, shift: i64) -> f64 {
    (x >> usize::try_from(shift).unwrap_or(0))
        .to_f64()
        .unwrap_or(0.0)
}
