//! [`DualConfiguration`]: the cone edges of a grasp as dual points about one reference
//! origin, with every sign the decision asks for, exact, and the determinant signs it
//! has already decided.

use super::{hulls, pair_search};
use crate::contact::{FrictionCone, Point};
use crate::predicates::{Axis, ConeEdge, EdgeSigns, Sign};
use rustc_hash::FxHashMap as HashMap;
use std::cmp::Ordering;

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
            self.map = Some(HashMap::default());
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
    pub(super) fn separating_line(
        &mut self,
        a: &[usize],
        b: &[usize],
    ) -> Option<(usize, usize, bool)> {
        if a.len() + b.len() <= PAIR_SEARCH_POINTS {
            return pair_search(self, a, b);
        }
        hulls::separating_edge(self, a, b)
    }

    /// Whether every dual point lies on one line (the wrenches have rank below 3), in
    /// `O(n)`: a second dual point distinct from the first, then every other point on
    /// their line.
    pub(super) fn collinear(&mut self) -> bool {
        let n = self.len();
        let Some(q) = (1..n).find(|&j| self.lexicographic(0, j) != Ordering::Equal) else {
            return true;
        };
        (1..n).all(|k| k == q || self.det_sign(0, q, k) == Sign::Zero)
    }
}
