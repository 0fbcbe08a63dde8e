//! The signs of the dual plane of any number of cones about one reference origin, as the
//! d-finger test asks for them: [`EdgeSigns`] answers every one, from a filter computed
//! once for the whole grasp when it can certify the sign, else from the exact predicate.
//! The deciding code never sees an uncertain sign.

use super::filter;
use super::polynomials::{
    ABOUT_DET_ROUNDINGS, ABOUT_ORDER_ROUNDINGS, ABOUT_TURN_ROUNDINGS, MOMENT_ABOUT_ROUNDINGS,
};
use super::signs::{dual_coordinate_order, dual_turn, moment_sign, wrench_orientation};
use super::vocabulary::{Axis, ConeEdge, EdgeId, Sign};
use crate::contact::{FrictionCone, Point};

/// Every sign the dual-plane decision takes about one reference origin, exact: the
/// moments of the edges, the wrench determinants, the dual coordinate orders and the dual
/// turns. Edges are numbered as [`EdgeId`]s.
pub(crate) struct EdgeSigns<'a> {
    cones: &'a [FrictionCone],
    origin: Point,
    filtered: Option<FilteredEdges>,
}

impl<'a> EdgeSigns<'a> {
    /// The signs of `cones`' edges about `origin`.
    pub(crate) fn new(cones: &'a [FrictionCone], origin: Point) -> Self {
        EdgeSigns {
            cones,
            origin,
            filtered: FilteredEdges::new(cones, origin),
        }
    }

    /// The number of edges, two per cone.
    pub(crate) fn len(&self) -> usize {
        2 * self.cones.len()
    }

    /// The reference origin.
    pub(crate) fn origin(&self) -> Point {
        self.origin
    }

    /// Edge `i`.
    #[inline]
    pub(crate) fn edge(&self, i: usize) -> ConeEdge<'a> {
        EdgeId::from_index(i).of(self.cones)
    }

    /// [`moment_sign`] of edge `i` about the origin.
    pub(crate) fn moment(&self, i: usize) -> Sign {
        self.filtered
            .as_ref()
            .and_then(|f| f.moment_sign(i))
            .unwrap_or_else(|| moment_sign(self.edge(i), self.origin))
    }

    /// [`wrench_orientation`] of edges `i`, `j`, `k`.
    pub(crate) fn det(&self, i: usize, j: usize, k: usize) -> Sign {
        self.filtered
            .as_ref()
            .and_then(|f| f.det_sign(i, j, k))
            .unwrap_or_else(|| wrench_orientation(self.edge(i), self.edge(j), self.edge(k)))
    }

    /// [`dual_coordinate_order`] of edges `a` and `b` about the origin.
    pub(crate) fn coordinate_order(&self, a: usize, b: usize, axis: Axis) -> Sign {
        self.filtered
            .as_ref()
            .and_then(|f| f.coordinate_order(a, b, axis))
            .unwrap_or_else(|| dual_coordinate_order(self.edge(a), self.edge(b), self.origin, axis))
    }

    /// [`dual_turn`] of four edges about the origin.
    pub(crate) fn turn(&self, e: [usize; 4]) -> Sign {
        self.filtered
            .as_ref()
            .and_then(|f| f.turn(e))
            .unwrap_or_else(|| dual_turn(e.map(|i| self.edge(i)), self.origin))
    }
}

/// The edge wrenches of any number of cones about a reference origin `o`, in `f64` with
/// their magnitudes: computed once, so that each sign the d-finger test asks for costs
/// only its own few products. The wrench about `o` is the wrench about the coordinate
/// origin mapped by a unimodular matrix (notes, section 3), so its determinants are the
/// same real numbers as [`wrench_orientation`]'s. `None` from a sign means "not
/// certified": ask the exact predicate.
struct FilteredEdges {
    value: Vec<[f64; 3]>,
    magnitude: Vec<[f64; 3]>,
}

impl FilteredEdges {
    /// The filtered edges (`e+` then `e-` per cone), or `None` when an input or the origin
    /// lies outside the filter's range.
    fn new(cones: &[FrictionCone], o: Point) -> Option<FilteredEdges> {
        if !(filter::in_range(o.x) && filter::in_range(o.y)) {
            return None;
        }
        let mut value = Vec::with_capacity(2 * cones.len());
        let mut magnitude = Vec::with_capacity(2 * cones.len());
        for k in cones {
            let (c, n) = (k.contact().point(), k.contact().normal());
            let inputs = [c.x, c.y, n.x, n.y, k.mu()];
            if !inputs.iter().all(|&v| filter::in_range(v)) {
                return None;
            }
            let (rx, ry) = (c.x - o.x, c.y - o.y);
            let (edges, [mx, my, _]) = filter::edge_wrenches(&[rx, ry, n.x, n.y, k.mu()]);
            let m = [mx, my, rx.abs() * my + ry.abs() * mx];
            value.extend(edges);
            magnitude.extend([m, m]);
        }
        Some(FilteredEdges { value, magnitude })
    }

    /// Certified sign of the moment of edge `i` about `o`.
    fn moment_sign(&self, i: usize) -> Option<Sign> {
        filter::sign_if_certified(
            self.value[i][2],
            self.magnitude[i][2],
            filter::threshold(MOMENT_ABOUT_ROUNDINGS),
        )
    }

    /// `det[w_i; w_j; w_k]` and its magnitude.
    fn det(&self, i: usize, j: usize, k: usize) -> (f64, f64) {
        filter::det3_with_magnitude(
            [&self.value[i], &self.value[j], &self.value[k]],
            [&self.magnitude[i], &self.magnitude[j], &self.magnitude[k]],
        )
    }

    /// Certified sign of `det[w_i; w_j; w_k]` ([`wrench_orientation`]).
    fn det_sign(&self, i: usize, j: usize, k: usize) -> Option<Sign> {
        let (v, m) = self.det(i, j, k);
        filter::sign_if_certified(v, m, filter::threshold(ABOUT_DET_ROUNDINGS))
    }

    /// Certified [`dual_coordinate_order`] of edges `a` and `b`.
    fn coordinate_order(&self, a: usize, b: usize, axis: Axis) -> Option<Sign> {
        let (va, vb, ma, mb) = (
            &self.value[a],
            &self.value[b],
            &self.magnitude[a],
            &self.magnitude[b],
        );
        let c = match axis {
            Axis::X => 1,
            Axis::Y => 0,
        };
        let v = va[c] * vb[2] - vb[c] * va[2];
        let v = if axis == Axis::X { v } else { -v };
        let m = ma[c] * mb[2] + mb[c] * ma[2];
        filter::sign_if_certified(v, m, filter::threshold(ABOUT_ORDER_ROUNDINGS))
    }

    /// Certified [`dual_turn`] of four edges: `det[w1; w2; w4] tau3 - det[w1; w2; w3] tau4`.
    /// Degree 10 can underflow from in-range leaves, so a product that does is refused.
    fn turn(&self, e: [usize; 4]) -> Option<Sign> {
        let (d124, m124) = self.det(e[0], e[1], e[3]);
        let (d123, m123) = self.det(e[0], e[1], e[2]);
        let (t3, t4) = (self.value[e[2]][2], self.value[e[3]][2]);
        let (p, q) = (d124 * t3, d123 * t4);
        let underflow =
            |x: f64, a: f64, b: f64| x.abs() <= f64::MIN_POSITIVE && a != 0.0 && b != 0.0;
        if underflow(p, d124, t3) || underflow(q, d123, t4) {
            return None;
        }
        let m = m124 * self.magnitude[e[2]][2] + m123 * self.magnitude[e[3]][2];
        filter::sign_if_certified(p - q, m, filter::threshold(ABOUT_TURN_ROUNDINGS))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::Side;
    use crate::test_support::cone;

    #[test]
    fn d_finger_filter_agrees_with_the_exact_predicates() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut certified = [0usize; 4];
        for round in 0..400 {
            // Random reals, and small integers for exact zeros (never certified, never wrong).
            let mut r = |grid: bool| {
                if grid {
                    f64::from(rng.random_range(-3i8..=3))
                } else {
                    rng.random_range(-3.0..3.0)
                }
            };
            let grid = round % 2 == 1;
            let cones: Vec<FrictionCone> = (0..4)
                .map(|_| cone(r(grid), r(grid), r(grid) + 0.5, r(grid), r(grid).abs()))
                .collect();
            let o = Point::new(r(grid) + 0.25, r(grid) - 0.25);
            let Some(f) = FilteredEdges::new(&cones, o) else {
                continue;
            };
            let e = |x: usize| ConeEdge {
                cone: &cones[x / 2],
                side: Side::BOTH[x % 2],
            };
            for i in 0..8 {
                if let Some(s) = f.moment_sign(i) {
                    assert_eq!(s, moment_sign(e(i), o));
                    certified[0] += 1;
                }
                for j in 0..8 {
                    for axis in [Axis::X, Axis::Y] {
                        if let Some(s) = f.coordinate_order(i, j, axis) {
                            assert_eq!(s, dual_coordinate_order(e(i), e(j), o, axis));
                            certified[1] += 1;
                        }
                    }
                    let k = (i + j + 3) % 8;
                    if let Some(s) = f.det_sign(i, j, k) {
                        assert_eq!(s, wrench_orientation(e(i), e(j), e(k)));
                        certified[2] += 1;
                    }
                    let l = (i * 3 + j) % 8;
                    if let Some(s) = f.turn([i, j, k, l]) {
                        assert_eq!(s, dual_turn([e(i), e(j), e(k), e(l)], o));
                        certified[3] += 1;
                    }
                }
            }
        }
        assert!(certified.iter().all(|&c| c > 1000), "{certified:?}");
    }
}
