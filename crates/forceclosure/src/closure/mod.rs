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
//! The six points of three fingers try every pair ([`DualOracle::separating_line`]'s
//! default, cheapest at that size). From seven points on, the exact configuration takes
//! the lines through hull edges only, found by rotating calipers (the [`hulls`] module):
//! `O(d log d)` predicates in all, adding a degree-5 coordinate order and a degree-10
//! comparison of two points against one line to the orientations.

pub(crate) mod hulls;

use crate::contact::{FrictionCone, Point, Side};
use crate::predicates::{self, Axis, ConeEdge, Dyadic, Sign};
use std::cmp::Ordering;
use std::collections::HashMap;

/// What the decision needs to know about the dual points: their signs of moment and the
/// signs of wrench determinants. The exact configuration always answers
/// (`Uncertain = Infallible`); the filtered one may not, and then the exact path decides.
pub(crate) trait DualOracle {
    /// Why a sign could not be given.
    type Uncertain;
    /// Number of dual points (cone edges).
    fn len(&self) -> usize;
    /// Sign of moment of edge `i` about the reference origin (never zero here).
    fn moment(&self, i: usize) -> Sign;
    /// `sign(det[w_i; w_j; w_k])` for distinct sorted `i < j < k`.
    fn sorted_det(&mut self, i: usize, j: usize, k: usize) -> Result<Sign, Self::Uncertain>;

    /// `sign(det[w_i; w_j; w_k])` for any indices.
    fn det(&mut self, i: usize, j: usize, k: usize) -> Result<Sign, Self::Uncertain> {
        if i == j || j == k || i == k {
            return Ok(Sign::Zero);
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
        let s = self.sorted_det(a, b, c)?;
        Ok(if odd { s.flip() } else { s })
    }

    /// Orientation of the dual points `i, j, k` (positive: counter-clockwise):
    /// `sign(det[w_i; w_j; w_k]) * sign(tau_i tau_j tau_k)` (notes, section 3).
    fn orient(&mut self, i: usize, j: usize, k: usize) -> Result<Sign, Self::Uncertain> {
        Ok(self
            .det(i, j, k)?
            .times(self.moment(i))
            .times(self.moment(j))
            .times(self.moment(k)))
    }

    /// A line through two points of one set that weakly and properly separates the sets
    /// `a` and `b` of dual points, if there is one: `(p, q, p_and_q_in_a)`, the set of `p`
    /// and `q` on the closed left of `p -> q` and the other on the closed right. Such a
    /// line exists exactly when `relint conv a` and `relint conv b` are disjoint and
    /// `a u b` is not collinear (see the module docs). This default tries every pair of
    /// points, `O(n^3)` orientations: the right thing for the six points of three fingers.
    fn separating_line(
        &mut self,
        a: &[usize],
        b: &[usize],
    ) -> Result<Option<(usize, usize, bool)>, Self::Uncertain>
    where
        Self: Sized,
    {
        pair_search(self, a, b)
    }

    /// Whether every dual point lies on one line: the wrenches have rank below 3.
    fn collinear(&mut self) -> Result<bool, Self::Uncertain> {
        let n = self.len();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    if self.sorted_det(i, j, k)? != Sign::Zero {
                        return Ok(false);
                    }
                }
            }
        }
        Ok(true)
    }
}

/// The cone edges of a grasp with their exact signs of moment about a reference origin.
/// Each sign is asked of the precomputed filter first, then of the exact predicate.
pub(crate) struct DualConfiguration<'a> {
    edges: Vec<ConeEdge<'a>>,
    origin: Point,
    moments: Vec<Sign>,
    filtered: Option<predicates::FilteredEdges>,
    /// Determinant signs already decided, for the pair search of up to
    /// [`PAIR_SEARCH_POINTS`] points (it asks for each one from both ends of a line, and an
    /// exact one can cost microseconds); empty beyond, where the hulls ask about once.
    dets: Vec<Option<Sign>>,
}

/// Up to this many dual points the exact configuration searches pairs (see
/// `separating_line` below).
const PAIR_SEARCH_POINTS: usize = 6;

impl<'a> DualConfiguration<'a> {
    /// Edge `2 i` is `e+` of contact `i`, edge `2 i + 1` its `e-`.
    pub(crate) fn new(cones: &'a [FrictionCone], origin: Point) -> Self {
        let edges: Vec<ConeEdge<'a>> = cones
            .iter()
            .flat_map(|cone| Side::BOTH.map(|side| ConeEdge { cone, side }))
            .collect();
        let filtered = predicates::FilteredEdges::new(cones, origin);
        let moments = edges
            .iter()
            .enumerate()
            .map(|(i, &e)| {
                filtered
                    .as_ref()
                    .and_then(|f| f.moment_sign(i))
                    .unwrap_or_else(|| predicates::moment_sign(e, origin))
            })
            .collect();
        let n = edges.len();
        let dets = if n <= PAIR_SEARCH_POINTS {
            vec![None; n * n * n]
        } else {
            Vec::new()
        };
        DualConfiguration {
            edges,
            origin,
            moments,
            filtered,
            dets,
        }
    }

    pub(crate) fn edge(&self, i: usize) -> ConeEdge<'a> {
        self.edges[i]
    }

    /// The exact determinant sign (the oracle never fails).
    pub(crate) fn det_sign(&mut self, i: usize, j: usize, k: usize) -> Sign {
        let Ok(s) = self.det(i, j, k);
        s
    }

    /// The exact orientation of dual points `i, j, k`.
    pub(crate) fn orientation(&mut self, i: usize, j: usize, k: usize) -> Sign {
        let Ok(s) = self.orient(i, j, k);
        s
    }

    /// The lexicographic order of dual points `i` and `j` (first coordinate, then second):
    /// [`predicates::dual_coordinate_order`] times both signs of moment.
    pub(crate) fn lexicographic(&self, i: usize, j: usize) -> Ordering {
        let sign = self.moments[i].times(self.moments[j]);
        let coordinate = |axis| {
            self.filtered
                .as_ref()
                .and_then(|f| f.coordinate_order(i, j, axis))
                .unwrap_or_else(|| {
                    predicates::dual_coordinate_order(
                        self.edges[i],
                        self.edges[j],
                        self.origin,
                        axis,
                    )
                })
                .times(sign)
        };
        match coordinate(Axis::X) {
            Sign::Zero => coordinate(Axis::Y),
            s => s,
        }
        .as_i8()
        .cmp(&0)
    }

    /// Dual point `i` rounded to `f64`: a guess at the order, never a decision.
    pub(crate) fn approximate_point(&self, i: usize) -> [f64; 2] {
        let e = self.edges[i];
        let f = e.cone.edge(e.side);
        let tau = predicates::approximate_moment(e, self.origin);
        [f.y / tau, -f.x / tau]
    }

    /// `sign((d_2 - d_1) x (d_4 - d_3))` for dual points `d`: positive when `d_4` lies
    /// further left of the directed line `d_1 d_2` than `d_3`.
    pub(crate) fn turn(&self, d: [usize; 4]) -> Sign {
        let sign = d
            .iter()
            .fold(Sign::Positive, |s, &i| s.times(self.moments[i]));
        self.filtered
            .as_ref()
            .and_then(|f| f.turn(d))
            .unwrap_or_else(|| predicates::dual_turn(d.map(|i| self.edges[i]), self.origin))
            .times(sign)
    }
}

impl DualOracle for DualConfiguration<'_> {
    type Uncertain = std::convert::Infallible;

    fn len(&self) -> usize {
        self.edges.len()
    }

    fn moment(&self, i: usize) -> Sign {
        self.moments[i]
    }

    fn sorted_det(&mut self, a: usize, b: usize, c: usize) -> Result<Sign, Self::Uncertain> {
        let n = self.edges.len();
        let slot = (a * n + b) * n + c;
        if let Some(&Some(s)) = self.dets.get(slot) {
            return Ok(s);
        }
        let e = &self.edges;
        let s = self
            .filtered
            .as_ref()
            .and_then(|f| f.det_sign(a, b, c))
            .unwrap_or_else(|| predicates::wrench_orientation(e[a], e[b], e[c]));
        if let Some(cached) = self.dets.get_mut(slot) {
            *cached = Some(s);
        }
        Ok(s)
    }

    /// The convex hulls of both sets and rotating calipers over their edges:
    /// `O(n log n)` predicates (see [`hulls`]). Up to the six points of three fingers the
    /// pairs are tried instead: sorting and hull building cost more than they save there
    /// (measured: `min_friction`, whose bisection runs this exact path near the critical
    /// coefficient, takes about 290 us a grasp that way and 640 us with hulls).
    fn separating_line(
        &mut self,
        a: &[usize],
        b: &[usize],
    ) -> Result<Option<(usize, usize, bool)>, Self::Uncertain> {
        if a.len() + b.len() <= PAIR_SEARCH_POINTS {
            return pair_search(self, a, b);
        }
        Ok(hulls::separating_edge(self, a, b))
    }

    /// `O(n)`: a second dual point distinct from the first, then every other point on
    /// their line.
    fn collinear(&mut self) -> Result<bool, Self::Uncertain> {
        let n = self.len();
        let Some(q) = (1..n).find(|&j| self.lexicographic(0, j) != Ordering::Equal) else {
            return Ok(true);
        };
        Ok((1..n).all(|k| k == q || self.det_sign(0, q, k) == Sign::Zero))
    }
}

/// The exact configuration remembering the determinant signs it was asked for: the
/// witness search asks for the same ones again and again.
struct RememberedDets<'c, 'a> {
    cfg: &'c mut DualConfiguration<'a>,
    dets: HashMap<[usize; 3], Sign>,
}

impl RememberedDets<'_, '_> {
    fn det_sign(&mut self, i: usize, j: usize, k: usize) -> Sign {
        let Ok(s) = self.det(i, j, k);
        s
    }
}

impl DualOracle for RememberedDets<'_, '_> {
    type Uncertain = std::convert::Infallible;

    fn len(&self) -> usize {
        self.cfg.len()
    }

    fn moment(&self, i: usize) -> Sign {
        self.cfg.moment(i)
    }

    fn sorted_det(&mut self, a: usize, b: usize, c: usize) -> Result<Sign, Self::Uncertain> {
        let cfg = &mut *self.cfg;
        Ok(*self
            .dets
            .entry([a, b, c])
            .or_insert_with(|| cfg.det_sign(a, b, c)))
    }
}

/// The three-finger configuration about the coordinate origin in floating point, every
/// sign certified by the filter or reported uncertain.
struct FilteredDual {
    wrenches: predicates::FilteredWrenches,
    moments: [Sign; 6],
    dets: [Option<Sign>; 216],
}

impl DualOracle for FilteredDual {
    type Uncertain = ();

    fn len(&self) -> usize {
        6
    }

    fn moment(&self, i: usize) -> Sign {
        self.moments[i]
    }

    fn sorted_det(&mut self, a: usize, b: usize, c: usize) -> Result<Sign, ()> {
        let slot = (a * 6 + b) * 6 + c;
        match self.dets[slot] {
            Some(s) => Ok(s),
            None => {
                let s = self.wrenches.det_sign(a, b, c).ok_or(())?;
                self.dets[slot] = Some(s);
                Ok(s)
            }
        }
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
fn line_separates<O: DualOracle>(
    o: &mut O,
    p: usize,
    q: usize,
    own: &[usize],
    other: &[usize],
) -> Result<bool, O::Uncertain> {
    let mut strict = false;
    for &x in own {
        if x == p || x == q {
            continue;
        }
        match o.orient(p, q, x)? {
            Sign::Negative => return Ok(false),
            Sign::Positive => strict = true,
            Sign::Zero => {}
        }
    }
    for &y in other {
        match o.orient(p, q, y)? {
            Sign::Positive => return Ok(false),
            Sign::Negative => strict = true,
            Sign::Zero => {}
        }
    }
    Ok(strict)
}

/// [`DualOracle::separating_line`] by trying every ordered pair of points of each set.
fn pair_search<O: DualOracle>(
    o: &mut O,
    a: &[usize],
    b: &[usize],
) -> Result<Option<(usize, usize, bool)>, O::Uncertain> {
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
                if p != q && line_separates(o, p, q, own, other)? {
                    return Ok(Some((p, q, own_is_a)));
                }
            }
        }
    }
    Ok(None)
}

/// The decision on a configuration whose origin lies on no edge line.
pub(crate) fn decide<O: DualOracle>(o: &mut O) -> Result<Decision, O::Uncertain> {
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
        return Ok(Decision::AllSameSign(Sign::Negative));
    }
    if negative.is_empty() {
        return Ok(Decision::AllSameSign(Sign::Positive));
    }
    if let Some((p, q, in_positive)) = o.separating_line(positive, negative)? {
        return Ok(Decision::Separated {
            p,
            q,
            positive_left: in_positive,
        });
    }
    if o.collinear()? {
        return Ok(Decision::Collinear);
    }
    Ok(Decision::ForceClosure)
}

/// The exact decision.
pub(crate) fn decide_exactly(cfg: &mut DualConfiguration<'_>) -> Decision {
    let Ok(d) = decide(cfg);
    d
}

/// The external wrench the grasp cannot resist, exactly: a nonzero `c` with `c . w >= 0`
/// for every primitive wrench `w` (about the coordinate origin), read off a decision that
/// is not force closure.
pub(crate) fn unresisted_wrench(
    cfg: &mut DualConfiguration<'_>,
    decision: Decision,
    origin: Point,
) -> Option<[Dyadic; 3]> {
    let w = |cfg: &DualConfiguration<'_>, i: usize| predicates::exact_wrench(cfg.edge(i));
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
            let c = predicates::exact_cross3(&w(cfg, p), &w(cfg, q));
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
                    let c = predicates::exact_cross3(&ws[i], &ws[j]);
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
                .map(|k| predicates::exact_cross3(&ws[0], &unit(k)))
                .find(|c| c.iter().any(|v| v.sign() != Sign::Zero))
        }
    }
}

/// Strictly positive weights `lambda` with `sum lambda_k w_k = 0`, exactly, for a
/// configuration that is force closure.
///
/// For each edge `j`, `-w_j` lies in the cone of the other wrenches (force closure), hence
/// (Caratheodory) in the cone of three linearly independent ones; Cramer's rule, scaled by
/// `|det|`, gives nonnegative dyadic weights with weight `|det| > 0` on `w_j`. The sum over
/// all `j` is strictly positive everywhere. The triples are found with the cached signs;
/// only the chosen ones are evaluated exactly.
pub(crate) fn equilibrium_weights(cfg: &mut DualConfiguration<'_>) -> Option<Vec<Dyadic>> {
    let n = cfg.len();
    let ws: Vec<[Dyadic; 3]> = (0..n)
        .map(|i| predicates::exact_wrench(cfg.edge(i)))
        .collect();
    let mut cfg = RememberedDets {
        cfg,
        dets: HashMap::new(),
    };
    let mut lambda = vec![Dyadic::ZERO; n];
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
        let flip = |v: Dyadic| if d == Sign::Negative { v } else { v.neg() };
        let det_abc = predicates::exact_det3(&ws[a], &ws[b], &ws[c]);
        let abs_d = if d == Sign::Negative {
            det_abc.neg()
        } else {
            det_abc
        };
        let alpha = flip(predicates::exact_det3(&ws[j], &ws[b], &ws[c]));
        let beta = flip(predicates::exact_det3(&ws[a], &ws[j], &ws[c]));
        let gamma = flip(predicates::exact_det3(&ws[a], &ws[b], &ws[j]));
        lambda[j] = &lambda[j] + &abs_d;
        lambda[a] = &lambda[a] + &alpha;
        lambda[b] = &lambda[b] + &beta;
        lambda[c] = &lambda[c] + &gamma;
    }
    Some(lambda)
}

/// The three-finger decision in floating point alone, when every sign it needs is
/// certified by the filter; `None` sends the grasp to the exact path.
///
/// Almost every grasp is decided by the straight-line kernel: the signs of the twenty
/// wrench determinants under static bounds ([`predicates::three_finger_det_signs`]), read
/// by the sign-split test on the fifteen lines ([`every_line_has_both_sides`]). The rest
/// (a frictionless contact, an input out of the filter's range, a determinant small next
/// to the grasp's scale) go on to [`three_fingers_beyond_the_kernel`]: the twenty signs
/// under bounds of their own, then Proposition 3 on the dual segments, with Section V's
/// moved origin when a cone holds the coordinate origin.
///
/// Any zero or uncertain sign (degenerate or near-degenerate input) returns `None`: the
/// general exact path then decides.
#[inline(always)]
pub(crate) fn three_fingers_filtered(cones: &[FrictionCone; 3]) -> Option<bool> {
    if let Some(positive) = predicates::three_finger_det_signs(cones) {
        return Some(every_line_has_both_sides(positive));
    }
    three_fingers_beyond_the_kernel(cones)
}

/// [`three_fingers_filtered`] of two grasps at once, for the batch API: the same verdicts,
/// with the kernel's signs of both from one pass (`predicates::pair`).
#[inline]
pub(crate) fn three_fingers_filtered_pair(
    first: &[FrictionCone; 3],
    second: &[FrictionCone; 3],
) -> [Option<bool>; 2] {
    let [a, b] = predicates::three_finger_det_signs_pair(first, second);
    let verdict = |cones, signs: Option<u32>| match signs {
        Some(positive) => Some(every_line_has_both_sides(positive)),
        None => three_fingers_filtered_alone(cones),
    };
    [verdict(first, a), verdict(second, b)]
}

/// [`three_fingers_filtered`] out of line, for the pair's rare grasps the kernel could not
/// certify (it is inlined into [`crate::is_force_closure_cones`], the common case).
#[cold]
#[inline(never)]
fn three_fingers_filtered_alone(cones: &[FrictionCone; 3]) -> Option<bool> {
    three_fingers_filtered(cones)
}

/// [`three_fingers_filtered`] once the straight-line kernel could not certify every sign:
/// rare, and kept out of line so that the kernel's caller stays small.
#[cold]
#[inline(never)]
fn three_fingers_beyond_the_kernel(cones: &[FrictionCone; 3]) -> Option<bool> {
    if cones.iter().all(|k| k.mu() == 0.0) {
        // Three frictionless contacts give three wrenches, and three vectors never
        // positively span R^3. (The kernel declines every frictionless contact.)
        return Some(false);
    }
    let w = predicates::FilteredWrenches::new(cones)?;
    if let Some(positive) = twenty_signs_one_by_one(&w, cones) {
        return Some(every_line_has_both_sides(positive));
    }
    let mut moments = [Sign::Zero; 6];
    for (i, s) in moments.iter_mut().enumerate() {
        *s = w.moment_sign(i)?;
    }
    if let Some(sign) = segment_signs(&moments) {
        return proposition_3_filtered(&w, sign);
    }
    // A cone contains the origin (or an edge line passes through it). Section V's idea,
    // cheaply: a point just beside an apex, along the contact's tangent, lies outside that
    // cone and, unless the apex is inside another cone, outside all of them. Any origin
    // is correct (the verdict does not depend on it); these are merely likely ones.
    for o in w.apex_side_points() {
        let mut about = [Sign::Zero; 6];
        let mut certified = true;
        for (i, s) in about.iter_mut().enumerate() {
            match w.moment_sign_about(i, o) {
                Some(v) => *s = v,
                None => {
                    certified = false;
                    break;
                }
            }
        }
        if let Some(sign) = certified.then(|| segment_signs(&about)).flatten() {
            return proposition_3_filtered(&w, sign);
        }
    }
    if moments.contains(&Sign::Zero) {
        // An edge line through the origin and no nearby origin certified: exact path.
        return None;
    }
    // The sign split about the coordinate origin, still in floating point.
    let mut o = FilteredDual {
        wrenches: w,
        moments,
        dets: [None; 216],
    };
    decide(&mut o).ok().map(|d| d == Decision::ForceClosure)
}

/// The twenty signs of [`predicates::three_finger_det_signs`] with a bound of its own for
/// each: the kernel bounds them by the grasp's largest magnitudes, which declines
/// determinants that are small only next to the grasp's scale. The paired determinants
/// are again the moments about the contact point (`det[w_c+; w_c-; w_k] = -2 mu_c |n_c|^2
/// m_k(c)`, so they need friction at `c`); `None` unless all twenty are certified nonzero.
fn twenty_signs_one_by_one(
    w: &predicates::FilteredWrenches,
    cones: &[FrictionCone; 3],
) -> Option<u32> {
    if cones.iter().any(|k| k.mu() == 0.0) {
        return None;
    }
    let mut positive = 0;
    for i in 0..6 {
        for j in i + 1..6 {
            for k in j + 1..6 {
                let sign = if i / 2 == j / 2 {
                    w.moment_sign_about(k, w.point(i / 2))?.flip()
                } else if j / 2 == k / 2 {
                    w.moment_sign_about(i, w.point(j / 2))?.flip()
                } else {
                    w.det_sign(i, j, k)?
                };
                match sign {
                    Sign::Positive => positive |= 1 << predicates::triple_bit(i, j, k),
                    Sign::Negative => {}
                    Sign::Zero => return None,
                }
            }
        }
    }
    Some(positive)
}

/// For each pair `i < j` of the six edges: the bits of the four triples holding both, and
/// of those among them whose sorted order `(i, k, j)` is an odd permutation of
/// `(i, j, k)` (the determinant's sign flips there).
const LINES: [(u32, u32); 15] = {
    let mut lines = [(0, 0); 15];
    let (mut i, mut n) = (0, 0);
    while i < 6 {
        let mut j = i + 1;
        while j < 6 {
            let (mut support, mut odd) = (0u32, 0u32);
            let mut k = 0;
            while k < 6 {
                if k != i && k != j {
                    let bit = if k < i {
                        1 << predicates::triple_bit(k, i, j)
                    } else if k < j {
                        1 << predicates::triple_bit(i, k, j)
                    } else {
                        1 << predicates::triple_bit(i, j, k)
                    };
                    support |= bit;
                    if i < k && k < j {
                        odd |= bit;
                    }
                }
                k += 1;
            }
            lines[n] = (support, odd);
            n += 1;
            j += 1;
        }
        i += 1;
    }
    lines
};

/// The sign-split test of the notes (section 5) when all twenty wrench determinants are
/// nonzero, read off their signs (`positive`, see [`predicates::triple_bit`]) without a
/// branch.
///
/// A line through two dual points `d_i`, `d_j` separates `P` from `N` when every other
/// dual point of `P` is on one side and every one of `N` on the other. Point `k`'s side,
/// with `N` counted reversed, is `orient(i, j, k) * s_k = det[w_i; w_j; w_k] * s_i * s_j`
/// (notes, section 3): the signs of moment leave only the common factor `s_i s_j`, which
/// cannot make one-sided points two-sided. So no origin is needed, Section V included, and
/// the grasp is force closure exactly when, for each of the fifteen lines, the four
/// determinants `det[w_i; w_j; w_k]` take both signs. (With every determinant nonzero the
/// dual points are in general position, so testing lines through points of different
/// signs as well as the same sign changes nothing, and no line holds every point.)
///
/// The fifteen lines are tested four at a time in the lanes of a vector (a test holds the
/// result to the lines one by one on all 2^20 sign patterns).
#[inline]
fn every_line_has_both_sides(positive: u32) -> bool {
    use wide::u32x4;
    let p = u32x4::splat(positive);
    let mut one_sided = u32x4::ZERO;
    for (support, odd) in LINE_LANES.0.iter().zip(&LINE_LANES.1) {
        let support = u32x4::new(*support);
        let side = (p ^ u32x4::new(*odd)) & support;
        one_sided |= side.simd_eq(u32x4::ZERO) | side.simd_eq(support);
    }
    one_sided.to_bitmask() == 0
}

/// [`LINES`] in four vectors of four lanes. The sixteenth lane is a line no sign pattern
/// makes one-sided: its support is bits 30 and 31, never set in `positive`, with bit 30
/// reversed, so its side is always bit 30 alone.
const LINE_LANES: ([[u32; 4]; 4], [[u32; 4]; 4]) = {
    let (mut support, mut odd) = ([[0; 4]; 4], [[0; 4]; 4]);
    support[3][3] = 3 << 30;
    odd[3][3] = 1 << 30;
    let mut n = 0;
    while n < 15 {
        support[n / 4][n % 4] = LINES[n].0;
        odd[n / 4][n % 4] = LINES[n].1;
        n += 1;
    }
    (support, odd)
};

/// The sign of each contact's dual segment when Lemma 2 applies: both edge moments of one
/// strict sign for every contact.
fn segment_signs(moments: &[Sign; 6]) -> Option<[Sign; 3]> {
    let sign = [moments[0], moments[2], moments[4]];
    let paired = moments[0] == moments[1] && moments[2] == moments[3] && moments[4] == moments[5];
    (paired && !sign.contains(&Sign::Zero)).then_some(sign)
}

/// Proposition 3 in floating point for segment signs `sign`; `None` when a sign is zero
/// or uncertain.
///
/// This is Proposition 3 specialised so that it touches as few determinants as possible.
/// With the same-sign segments `S_k`, `S_l` (points `A`) and the other segment
/// `S_m = [p, q]`:
///
/// 1. the sides of the four points of `A` relative to the line `pq` (4 orientations): all on
///    one side, and the line separates (condition (b) fails);
/// 2. otherwise `A` is two-dimensional, the line cuts it in a chord, and the chord is the
///    hull of the crossings of the segments `xy` with `x` left and `y` right of `pq`. The
///    crossing of `xy` lies beyond `p` iff `orient(x, y, p) < 0` and before `q` iff
///    `orient(x, y, q) > 0`; the open chord meets the open segment `(p, q)` iff some
///    crossing is beyond `p` and some crossing is before `q` (at most 8 more orientations,
///    usually two or three).
fn proposition_3_filtered(w: &predicates::FilteredWrenches, sign: [Sign; 3]) -> Option<bool> {
    // Condition (a): the signs must differ. m is the contact with the lone sign.
    let m = if sign[0] == sign[1] {
        if sign[1] == sign[2] {
            return Some(false);
        }
        2
    } else if sign[0] == sign[2] {
        1
    } else {
        0
    };
    let sigma = sign[(m + 1) % 3];
    let (p, q) = (2 * m, 2 * m + 1);
    let a = [
        2 * ((m + 1) % 3),
        2 * ((m + 1) % 3) + 1,
        2 * ((m + 2) % 3),
        2 * ((m + 2) % 3) + 1,
    ];
    // Orientation of dual points = det * product of the three signs of moment.
    // (p, q, x): signs -sigma, -sigma, sigma -> det * sigma.
    let mut left = [false; 4];
    for (l, &x) in left.iter_mut().zip(&a) {
        match w.det_sign(p, q, x)?.times(sigma) {
            Sign::Zero => return None,
            s => *l = s == Sign::Positive,
        }
    }
    if left.iter().all(|&l| l) || left.iter().all(|&l| !l) {
        return Some(false);
    }
    // (x, y, p) with x, y in A: signs sigma, sigma, -sigma -> det * -sigma.
    let minus_sigma = sigma.flip();
    let (mut beyond_p, mut before_q) = (false, false);
    for (i, &x) in a.iter().enumerate() {
        if !left[i] {
            continue;
        }
        for (j, &y) in a.iter().enumerate() {
            if left[j] {
                continue;
            }
            if !beyond_p {
                match w.det_sign(x, y, p)?.times(minus_sigma) {
                    Sign::Zero => return None,
                    s => beyond_p = s == Sign::Negative,
                }
            }
            if !before_q {
                match w.det_sign(x, y, q)?.times(minus_sigma) {
                    Sign::Zero => return None,
                    s => before_q = s == Sign::Positive,
                }
            }
            if beyond_p && before_q {
                return Some(true);
            }
        }
    }
    Some(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The notes' test as written: each of the fifteen lines in turn.
    fn every_line_one_by_one(positive: u32) -> bool {
        LINES.iter().all(|&(support, odd)| {
            let side = (positive ^ odd) & support;
            side != 0 && side != support
        })
    }

    #[test]
    fn the_lines_in_vector_lanes_decide_every_sign_pattern_as_one_by_one() {
        let mut verdicts = [0u32; 2];
        for positive in 0..1u32 << 20 {
            let v = every_line_has_both_sides(positive);
            assert_eq!(v, every_line_one_by_one(positive), "{positive:#07x}");
            verdicts[usize::from(v)] += 1;
        }
        assert!(verdicts[0] > 0 && verdicts[1] > 0, "{verdicts:?}");
    }

    /// Grasps with a contact just off another contact's edge line, where the kernel's
    /// shared bound is coarse: the signs certified one by one must be exact, and must
    /// include grasps the kernel declined.
    #[test]
    fn signs_one_by_one_are_exact_and_go_past_the_kernel() {
        use crate::predicates::tests::{assert_signs_are_exact, grasp_near_an_edge_line};
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let (mut past_the_kernel, mut certified) = (0, 0);
        for _ in 0..3000 {
            let cones = grasp_near_an_edge_line(&mut rng, 30..60);
            let w = predicates::FilteredWrenches::new(&cones).expect("in range");
            if let Some(mask) = twenty_signs_one_by_one(&w, &cones) {
                certified += 1;
                assert_signs_are_exact(&cones, mask);
                if predicates::three_finger_det_signs(&cones).is_none() {
                    past_the_kernel += 1;
                }
            }
        }
        assert!(
            certified > 1000 && past_the_kernel > 20,
            "{certified} {past_the_kernel}"
        );
    }
}
