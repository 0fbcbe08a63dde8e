//! The force-closure tests: the paper's Proposition 3 and its generalisation.
//!
//! Both work on the dual points of the `2d` cone edges about a reference origin `o` that
//! lies on no edge line. Split them by sign of moment into `P` (counter-clockwise) and `N`
//! (clockwise). Then (notes, section 5)
//!
//! > force closure  <=>  `P` and `N` are non-empty, the dual points are not all collinear,
//! > and the relative interiors of `conv P` and `conv N` intersect.
//!
//! When no double-sided cone contains `o` (Lemma 2), each cone's two edges share a sign, so
//! `P` and `N` are unions of whole dual segments; with three fingers one side holds two
//! segments and the other one, and the statement is Proposition 3 read strictly (notes,
//! section 4): the signs differ (condition (a)), and the quadrilateral spanned by the two
//! same-sign segments meets the third segment in their relative interiors (condition (b);
//! Section IV-C: a convex polygon of at most four vertices against a segment).
//!
//! # Deciding the relative-interior intersection with orientations only
//!
//! `relint A` and `relint B` are disjoint iff `0` is not in `relint(A - B)`. When `A u B`
//! is not collinear, the Minkowski difference `A - B` is a polygon or a segment whose edges
//! are parallel to edges of `conv A` or `conv B` (a segment counting as an edge with both
//! normals), so the intersection is empty iff the line through some two points of one set
//! has that whole set on one closed side and the whole other set on the other closed side
//! (and not every point on the line). That needs nothing but the orientation of triples of
//! dual points, which is `sign(det[w_i; w_j; w_k]) * sign(tau_i tau_j tau_k)` (notes,
//! section 3): the degree-7 predicate [`crate::predicates::wrench_orientation`] and three signs of
//! moment.
//!
//! The six points of three fingers try every pair (cheapest at that size). From seven
//! points on, the exact configuration takes the lines through hull edges only, found by rotating calipers (the [`hulls`] module):
//! `O(d log d)` predicates in all, adding a degree-5 coordinate order and a degree-10
//! comparison of two points against one line to the orientations.
//!
//! Every sign comes from `EdgeSigns`, through [`DualConfiguration`], which always
//! answers (filter first, then the exact predicate), so the decision below reads like the
//! statement above. The
//! three-finger fast path, which may decline, is the `three_fingers` module; the
//! certificates read off a decision are in [`witness`].

mod configuration;
pub(crate) mod hulls;
mod witness;

pub(crate) use configuration::DualConfiguration;
pub(crate) use witness::{equilibrium_weights, unresisted_wrench};

use crate::predicates::Sign;

/// The outcome of the dual-plane decision, in the terms of Proposition 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Decision {
    /// Conditions (a) and (b) hold: force closure.
    ForceClosure,
    /// Condition (a) fails: every dual point has this sign of moment.
    AllSameSign(Sign),
    /// Every dual point on one line.
    Collinear,
    /// Condition (b) fails: the line through dual points `p`, `q` has the positive ones on
    /// its closed left side (`positive_left`) or right side, and the negative ones opposite.
    Separated {
        p: usize,
        q: usize,
        positive_left: bool,
    },
}

/// Whether the line through dual points `p`, `q` (both in `own`) has `own` on its closed
/// left side, `other` on its closed right side, and not every point on it.
fn line_separates(
    o: &mut DualConfiguration<'_>,
    p: usize,
    q: usize,
    own: &[usize],
    other: &[usize],
) -> bool {
    let mut strict = false;
    for &x in own {
        if x == p || x == q {
            continue;
        }
        match o.orientation(p, q, x) {
            Sign::Negative => return false,
            Sign::Positive => strict = true,
            Sign::Zero => {}
        }
    }
    for &y in other {
        match o.orientation(p, q, y) {
            Sign::Positive => return false,
            Sign::Negative => strict = true,
            Sign::Zero => {}
        }
    }
    strict
}

/// [`DualConfiguration::separating_line`] by trying every ordered pair of points of each set.
fn pair_search(
    o: &mut DualConfiguration<'_>,
    a: &[usize],
    b: &[usize],
) -> Option<(usize, usize, bool)> {
    // The smaller set first: for Proposition 3 that is the lone segment, whose line is the
    // most frequent separator.
    let order: [(&[usize], &[usize], bool); 2] = if a.len() <= b.len() {
        [(a, b, true), (b, a, false)]
    } else {
        [(b, a, false), (a, b, true)]
    };
    for (own, other, own_is_a) in order {
        for &p in own {
            for &q in own {
                if p != q && line_separates(o, p, q, own, other) {
                    return Some((p, q, own_is_a));
                }
            }
        }
    }
    None
}

/// The exact decision on a configuration whose origin lies on no edge line.
pub(crate) fn decide(o: &mut DualConfiguration<'_>) -> Decision {
    let n = o.len();
    // Positive indices first, then negative ones, without allocating for small grasps.
    let mut stack = [0usize; 16];
    let mut heap = Vec::new();
    let order: &mut [usize] = if n <= stack.len() {
        &mut stack[..n]
    } else {
        heap.resize(n, 0);
        &mut heap
    };
    let mut split = 0;
    for i in 0..n {
        if o.moment(i) == Sign::Positive {
            order[split] = i;
            split += 1;
        }
    }
    let mut next = split;
    for i in 0..n {
        if o.moment(i) != Sign::Positive {
            debug_assert_eq!(o.moment(i), Sign::Negative, "origin on an edge line");
            order[next] = i;
            next += 1;
        }
    }
    let (positive, negative) = order.split_at(split);
    if positive.is_empty() {
        return Decision::AllSameSign(Sign::Negative);
    }
    if negative.is_empty() {
        return Decision::AllSameSign(Sign::Positive);
    }
    if let Some((p, q, in_positive)) = o.separating_line(positive, negative) {
        return Decision::Separated {
            p,
            q,
            positive_left: in_positive,
        };
    }
    if o.collinear() {
        return Decision::Collinear;
    }
    Decision::ForceClosure
}
