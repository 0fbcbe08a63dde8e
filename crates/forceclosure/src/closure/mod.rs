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
//! section 3): the degree-7 predicate [`predicates::wrench_orientation`] and three signs of
//! moment.
//!
//! The six points of three fingers try every pair (cheapest at that size). From seven points on, the exact configuration takes
//! the lines through hull edges only, found by rotating calipers (the [`hulls`] module):
//! `O(d log d)` predicates in all, adding a degree-5 coordinate order and a degree-10
//! comparison of two points against one line to the orientations.
//!
//! Every sign comes from [`EdgeSigns`], which always answers (filter first, then the
//! exact predicate), so the decision below reads like the statement above. The
//! three-finger fast path, which may decline, is the `three_fingers` module; the
//! certificates read off a decision are in [`witness`].

pub(crate) mod hulls;
mod witness;

pub(crate) use witness::{equilibrium_weights, unresisted_wrench};

use crate::contact::{FrictionCone, Point};
use crate::predicates::{Axis, ConeEdge, EdgeSigns, Sign};
use std::cmp::Ordering;
use std::collections::HashMap;

/// Up to this many dual points the configuration searches pairs for a separating line
/// (see [`DualConfiguration::separating_line`]) and remembers every determinant sign.
const PAIR_SEARCH_POINTS: usize = 6;

/// Determinant signs already decided, by sorted triple: an exact one can cost
/// microseconds, and the pair search asks for each from both ends of a line. Every triple
/// has a slot up to [`PAIR_SEARCH_POINTS`] points; beyond, where the hulls ask for each
/// about once, nothing is kept until [`DetCache::remember_all`] (the witness search,
/// which asks for the same ones again and again).
struct DetCache {
    n: usize,
    slots: Vec<Option<Sign>>,
    map: Option<HashMap<[usize; 3], Sign>>,
}

impl DetCache {
    fn new(n: usize) -> DetCache {
        let slots = if n <= PAIR_SEARCH_POINTS {
            vec![None; n * n * n]
        } else {
            Vec::new()
        };
        DetCache {
            n,
            slots,
            map: None,
        }
    }

    fn remember_all(&mut self) {
        if self.slots.is_empty() && self.map.is_none() {
            self.map = Some(HashMap::new());
        }
    }

    /// The sign of sorted triple `t`, from the cache or else from `decide`.
    #[inline]
    fn get_or_decide(&mut self, t: [usize; 3], decide: impl FnOnce() -> Sign) -> Sign {
        let slot = (t[0] * self.n + t[1]) * self.n + t[2];
        if let Some(cached) = self.slots.get_mut(slot) {
            return *cached.get_or_insert_with(decide);
        }
        match &mut self.map {
            Some(map) => *map.entry(t).or_insert_with(decide),
            None => decide(),
        }
    }
}

/// The cone edges of a grasp as dual points about a reference origin, with every sign
/// the decision asks for: exact, from [`EdgeSigns`], the moments computed once.
pub(crate) struct DualConfiguration<'a> {
    signs: EdgeSigns<'a>,
    moments: Vec<Sign>,
    dets: DetCache,
}

impl<'a> DualConfiguration<'a> {
    /// Edge `2 i` is `e+` of contact `i`, edge `2 i + 1` its `e-` (see
    /// [`crate::predicates::EdgeId`]).
    pub(crate) fn new(cones: &'a [FrictionCone], origin: Point) -> Self {
        let signs = EdgeSigns::new(cones, origin);
        let moments = (0..signs.len()).map(|i| signs.moment(i)).collect();
        let dets = DetCache::new(signs.len());
        DualConfiguration {
            signs,
            moments,
            dets,
        }
    }

    /// Number of dual points (cone edges).
    pub(crate) fn len(&self) -> usize {
        self.moments.len()
    }

    pub(crate) fn edge(&self, i: usize) -> ConeEdge<'a> {
        self.signs.edge(i)
    }

    /// Sign of moment of edge `i` about the reference origin.
    pub(crate) fn moment(&self, i: usize) -> Sign {
        self.moments[i]
    }

    /// Whether some edge line passes through the reference origin (a moment is zero): the
    /// decision needs an origin off every edge line.
    pub(crate) fn origin_on_an_edge_line(&self) -> bool {
        self.moments.contains(&Sign::Zero)
    }

    /// From now on, remember every determinant sign decided.
    pub(crate) fn remember_all_dets(&mut self) {
        self.dets.remember_all();
    }

    /// `sign(det[w_i; w_j; w_k])` for any indices (zero when two coincide).
    pub(crate) fn det_sign(&mut self, i: usize, j: usize, k: usize) -> Sign {
        if i == j || j == k || i == k {
            return Sign::Zero;
        }
        // Sort the indices, tracking the parity of the permutation.
        let (mut a, mut b, mut c, mut odd) = (i, j, k, false);
        if a > b {
            std::mem::swap(&mut a, &mut b);
            odd = !odd;
        }
        if b > c {
            std::mem::swap(&mut b, &mut c);
            odd = !odd;
        }
        if a > b {
            std::mem::swap(&mut a, &mut b);
            odd = !odd;
        }
        let signs = &self.signs;
        let s = self.dets.get_or_decide([a, b, c], || signs.det(a, b, c));
        if odd {
            s.flip()
        } else {
            s
        }
    }

    /// Orientation of the dual points `i, j, k` (positive: counter-clockwise):
    /// `sign(det[w_i; w_j; w_k]) * sign(tau_i tau_j tau_k)` (notes, section 3).
    pub(crate) fn orientation(&mut self, i: usize, j: usize, k: usize) -> Sign {
        self.det_sign(i, j, k)
            .times(self.moments[i])
            .times(self.moments[j])
            .times(self.moments[k])
    }

    /// The lexicographic order of dual points `i` and `j` (first coordinate, then second):
    /// [`crate::predicates::dual_coordinate_order`] times both signs of moment.
    pub(crate) fn lexicographic(&self, i: usize, j: usize) -> Ordering {
        let sign = self.moments[i].times(self.moments[j]);
        let coordinate = |axis| self.signs.coordinate_order(i, j, axis).times(sign);
        match coordinate(Axis::X) {
            Sign::Zero => coordinate(Axis::Y),
            s => s,
        }
        .as_i8()
        .cmp(&0)
    }

    /// Dual point `i` rounded to `f64`: a guess at the order, never a decision.
    pub(crate) fn approximate_point(&self, i: usize) -> [f64; 2] {
        let e = self.edge(i);
        let f = e.cone.approximate_edge(e.side);
        let tau = crate::predicates::approximate_moment(e, self.signs.origin());
        [f.y / tau, -f.x / tau]
    }

    /// `sign((d_2 - d_1) x (d_4 - d_3))` for dual points `d`: positive when `d_4` lies
    /// further left of the directed line `d_1 d_2` than `d_3`.
    pub(crate) fn turn(&self, d: [usize; 4]) -> Sign {
        let sign = d
            .iter()
            .fold(Sign::Positive, |s, &i| s.times(self.moments[i]));
        self.signs.turn(d).times(sign)
    }

    /// A line through two points of one set that weakly and properly separates the sets
    /// `a` and `b` of dual points, if there is one: `(p, q, p_and_q_in_a)`, the set of `p`
    /// and `q` on the closed left of `p -> q` and the other on the closed right. Such a
    /// line exists exactly when `relint conv a` and `relint conv b` are disjoint and
    /// `a u b` is not collinear (see the module docs).
    ///
    /// The convex hulls of both sets and rotating calipers over their edges:
    /// `O(n log n)` predicates (see [`hulls`]). Up to the six points of three fingers every
    /// pair of points is tried instead (`O(n^3)` orientations): sorting and hull building
    /// cost more than they save there (see `bench/README.md`).
    fn separating_line(&mut self, a: &[usize], b: &[usize]) -> Option<(usize, usize, bool)> {
        if a.len() + b.len() <= PAIR_SEARCH_POINTS {
            return pair_search(self, a, b);
        }
        hulls::separating_edge(self, a, b)
    }

    /// Whether every dual point lies on one line (the wrenches have rank below 3), in
    /// `O(n)`: a second dual point distinct from the first, then every other point on
    /// their line.
    fn collinear(&mut self) -> bool {
        let n = self.len();
        let Some(q) = (1..n).find(|&j| self.lexicographic(0, j) != Ordering::Equal) else {
            return true;
        };
        (1..n).all(|k| k == q || self.det_sign(0, q, k) == Sign::Zero)
    }
}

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
