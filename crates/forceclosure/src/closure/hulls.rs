//! The d-finger test in `O(d log d)`: convex hulls in the dual plane and a separating
//! edge between them (notes, section 5; Section IV-C of the paper, grown from a
//! quadrilateral against a segment to any two convex polygons).
//!
//! The relative interiors of `conv P` and `conv N` are disjoint, `P u N` not being
//! collinear, exactly when the line through some edge of one hull has the other hull on
//! its closed outer side (the module docs of [`super`]: the edges of `conv P - conv N` are
//! parallel to edges of the two hulls). So:
//!
//! 1. **Hulls.** Andrew's monotone chain on each set: a sort by
//!    [`DualConfiguration::lexicographic`] (degree 5) and orientation tests (degree 7),
//!    `O(n log n)` predicates. Only strict turns are kept, so each hull is a strictly convex
//!    polygon, a segment (two vertices) or a point.
//! 2. **Separation.** For each edge `p -> q` of one hull (counter-clockwise, the hull on its
//!    left) the vertex of the other hull furthest left of `p -> q`, by rotating calipers:
//!    as the edge turns counter-clockwise, that vertex moves counter-clockwise, so one
//!    pointer walks the other hull once. "Further left" compares two points against one
//!    directed line, [`DualConfiguration::turn`] (degree 10). The edge separates when that
//!    furthest vertex is not strictly left (one orientation). `O(n)` predicates.
//!
//! A hull with two vertices has two edges, `p -> q` and `q -> p`, and a turn of exactly
//! half a circle between them, which the calipers' monotonicity argument excludes; its two
//! lines are checked against every point of the other hull instead (still `O(n)`).

use super::DualConfiguration;
use crate::predicates::Sign;
use std::cmp::Ordering;

/// A separating line through an edge of either hull: `(p, q, p_and_q_in_a)`, with the
/// set of `p`, `q` on the closed left of `p -> q`, the other set on the closed right and
/// not every point on the line. `None` when there is none (the relative interiors meet, or
/// every point lies on one line).
pub(super) fn separating_edge(
    cfg: &mut DualConfiguration<'_>,
    a: &[usize],
    b: &[usize],
) -> Option<(usize, usize, bool)> {
    let hull_a = convex_hull(cfg, a);
    let hull_b = convex_hull(cfg, b);
    if let Some((p, q)) = outer_edge(cfg, &hull_a, &hull_b) {
        return Some((p, q, true));
    }
    outer_edge(cfg, &hull_b, &hull_a).map(|(p, q)| (p, q, false))
}

/// The vertices of `conv points`, counter-clockwise, without repeated or collinear points:
/// Andrew's monotone chain.
pub(super) fn convex_hull(cfg: &mut DualConfiguration<'_>, points: &[usize]) -> Vec<usize> {
    // Sorting by the rounded points first leaves the exact sort (adaptive: it finds the
    // sorted runs) about one comparison per point; its worst case stays O(n log n).
    let mut rounded: Vec<([f64; 2], usize)> = points
        .iter()
        .map(|&i| (cfg.approximate_point(i), i))
        .collect();
    rounded.sort_unstable_by(|(a, _), (b, _)| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut sorted: Vec<usize> = rounded.into_iter().map(|(_, i)| i).collect();
    sorted.sort_by(|&i, &j| cfg.lexicographic(i, j));
    sorted.dedup_by(|i, j| cfg.lexicographic(*i, *j) == Ordering::Equal);
    monotone_chain(&sorted, |a, b, c| {
        cfg.orientation(a, b, c) == Sign::Positive
    })
}

/// Andrew's monotone chain over points already sorted lexicographically and without
/// repeats: the hull's vertices counter-clockwise, keeping a vertex only where
/// `turns_left(a, b, c)` (strictly). Also used for the facets of the quality module's 3D
/// hull.
pub(crate) fn monotone_chain(
    sorted: &[usize],
    mut turns_left: impl FnMut(usize, usize, usize) -> bool,
) -> Vec<usize> {
    if sorted.len() <= 2 {
        return sorted.to_vec();
    }
    // The lower chain left to right, then the upper chain right to left, ending where the
    // lower one began.
    let mut hull: Vec<usize> = Vec::with_capacity(sorted.len() + 1);
    let mut extend = |hull: &mut Vec<usize>, floor: usize, p: usize| {
        while let [.., a, b] = hull[..] {
            if hull.len() < floor || turns_left(a, b, p) {
                break;
            }
            hull.pop();
        }
        hull.push(p);
    };
    for &p in sorted {
        extend(&mut hull, 2, p);
    }
    let floor = hull.len() + 1;
    for &p in sorted.iter().rev().skip(1) {
        extend(&mut hull, floor, p);
    }
    hull.pop();
    hull
}

/// An edge `p -> q` of `own` (counter-clockwise) with every vertex of `other` on its closed
/// right and some point off its line.
fn outer_edge(
    cfg: &mut DualConfiguration<'_>,
    own: &[usize],
    other: &[usize],
) -> Option<(usize, usize)> {
    match *own {
        [] | [_] => None,
        [p, q] => [(p, q), (q, p)].into_iter().find(|&(p, q)| {
            let sides: Vec<Sign> = other.iter().map(|&x| cfg.orientation(p, q, x)).collect();
            !sides.contains(&Sign::Positive) && sides.contains(&Sign::Negative)
        }),
        _ => calipers(cfg, own, other),
    }
}

/// [`outer_edge`] for a strictly convex `own` of at least three vertices (each turn between
/// consecutive edges less than half a circle).
fn calipers(
    cfg: &mut DualConfiguration<'_>,
    own: &[usize],
    other: &[usize],
) -> Option<(usize, usize)> {
    let (h, k) = (own.len(), other.len());
    if k == 0 {
        return Some((own[0], own[1]));
    }
    let further_left =
        |cfg: &DualConfiguration<'_>, p, q, x, y| cfg.turn([p, q, x, y]) == Sign::Positive;
    // The furthest-left vertex for the first edge, by a scan.
    let (p, q) = (own[0], own[1]);
    let mut j = 0;
    for t in 1..k {
        if further_left(cfg, p, q, other[j], other[t]) {
            j = t;
        }
    }
    for i in 0..h {
        let (p, q) = (own[i], own[(i + 1) % h]);
        // Walk on while the next vertex is further left. The sequence of distances from
        // the line is unimodal around a strictly convex polygon, and the previous edge's
        // maximum is never past this one's, so the walk ends on this edge's maximum; the
        // step bound only guards the loop.
        let mut steps = 0;
        while steps < k && further_left(cfg, p, q, other[j], other[(j + 1) % k]) {
            j = (j + 1) % k;
            steps += 1;
        }
        if cfg.orientation(p, q, other[j]) != Sign::Positive {
            return Some((p, q));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::super::pair_search;
    use super::*;
    use crate::contact::{Contact, Friction, FrictionCone};
    use crate::origin::origin_off_edge_lines;
    use rand::{Rng, SeedableRng};

    /// Grasps on a small integer grid with dyadic `mu` (including 0): repeated dual
    /// points, collinear triples, segments and single points as hulls.
    fn grid_cones(rng: &mut impl Rng, d: usize) -> Vec<FrictionCone> {
        let mu = [0.0, 0.25, 0.5, 1.0, 2.0][rng.random_range(0..5)];
        (0..d)
            .map(|_| loop {
                let p = [
                    rng.random_range(-2..=2) as f64,
                    rng.random_range(-2..=2) as f64,
                ];
                let n = [
                    rng.random_range(-2..=2) as f64,
                    rng.random_range(-2..=2) as f64,
                ];
                if let Ok(c) = Contact::new(p, n) {
                    break FrictionCone::new(c, Friction::new(mu).unwrap());
                }
            })
            .collect()
    }

    #[test]
    fn hulls_are_strictly_convex_and_hold_every_point() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for _ in 0..3000 {
            let d = rng.random_range(1..=8);
            let cones = grid_cones(&mut rng, d);
            let mut cfg = DualConfiguration::new(&cones, origin_off_edge_lines(&cones));
            let all: Vec<usize> = (0..cfg.len()).collect();
            let hull = convex_hull(&mut cfg, &all);
            let h = hull.len();
            assert!(h >= 1);
            for i in 0..h {
                let (p, q) = (hull[i], hull[(i + 1) % h]);
                if h >= 2 {
                    assert_ne!(cfg.lexicographic(p, q), Ordering::Equal);
                }
                if h >= 3 {
                    let r = hull[(i + 2) % h];
                    assert_eq!(
                        cfg.orientation(p, q, r),
                        Sign::Positive,
                        "not a strict turn"
                    );
                    for &x in &all {
                        assert_ne!(cfg.orientation(p, q, x), Sign::Negative, "point outside");
                    }
                } else if h == 2 {
                    for &x in &all {
                        assert_eq!(cfg.orientation(p, q, x), Sign::Zero, "segment hull");
                    }
                }
            }
            if h == 1 {
                for &x in &all {
                    assert_eq!(cfg.lexicographic(hull[0], x), Ordering::Equal);
                }
            }
        }
    }

    #[test]
    fn separating_edges_exist_exactly_when_some_pair_separates() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        let mut separated = 0;
        for _ in 0..3000 {
            let d = rng.random_range(1..=8);
            let cones = grid_cones(&mut rng, d);
            let mut cfg = DualConfiguration::new(&cones, origin_off_edge_lines(&cones));
            let (a, b): (Vec<usize>, Vec<usize>) =
                (0..cfg.len()).partition(|&i| cfg.moment(i) == Sign::Positive);
            if a.is_empty() || b.is_empty() {
                continue;
            }
            let by_hulls = separating_edge(&mut cfg, &a, &b);
            let by_pairs = pair_search(&mut cfg, &a, &b);
            assert_eq!(by_hulls.is_some(), by_pairs.is_some(), "{cones:?}");
            if let Some((p, q, in_a)) = by_hulls {
                separated += 1;
                let (own, other) = if in_a { (&a, &b) } else { (&b, &a) };
                assert!(own.contains(&p) && own.contains(&q));
                let mut off = false;
                for &x in own {
                    let s = cfg.orientation(p, q, x);
                    assert_ne!(s, Sign::Negative);
                    off |= s != Sign::Zero;
                }
                for &y in other {
                    let s = cfg.orientation(p, q, y);
                    assert_ne!(s, Sign::Positive);
                    off |= s != Sign::Zero;
                }
                assert!(off, "every point on the separating line");
            }
        }
        assert!(
            separated > 500 && separated < 2900,
            "{separated} separated of 3000"
        );
    }
}
