//! The polynomials, written once over a [`Ring`]: every sign the predicates take is the
//! sign of one of these, evaluated in the stages of [`super::signs`]. The rounding counts
//! of the hand-written filters live here too, beside the trees they count (a test holds
//! them to these polynomials' own counts).

use super::vocabulary::{Axis, ConeEdge, Ring};
use crate::contact::{Point, Side};

/// Edge `n +- mu perp(n)`: degree 2.
#[inline]
pub(crate) fn edge_direction<T: Ring>(e: ConeEdge<'_>) -> [T; 2] {
    let n = e.cone.contact().normal();
    let (nx, ny, mu) = (T::leaf(n.x), T::leaf(n.y), T::leaf(e.cone.mu()));
    let (mny, mnx) = (mu.mul(&ny), mu.mul(&nx));
    match e.side {
        Side::Plus => [nx.sub(&mny), ny.add(&mnx)],
        Side::Minus => [nx.add(&mny), ny.sub(&mnx)],
    }
}

/// `a x b` for planar vectors.
#[inline]
pub(crate) fn cross2<T: Ring>(a: &[T; 2], b: &[T; 2]) -> T {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

/// Primitive wrench `(ex, ey, c x e)` about the coordinate origin: degrees (2, 2, 3).
#[inline]
pub(crate) fn wrench<T: Ring>(e: ConeEdge<'_>) -> [T; 3] {
    let c = e.cone.contact().point();
    let [ex, ey] = edge_direction::<T>(e);
    let tau = T::leaf(c.x).mul(&ey).sub(&T::leaf(c.y).mul(&ex));
    [ex, ey, tau]
}

/// Moment `(c - o) x e` of an edge about the point `o`: degree 3 in `c, n, mu`.
#[inline]
pub(crate) fn moment<T: Ring>(e: ConeEdge<'_>, o: Point) -> T {
    moment_of_edge(e, &edge_direction::<T>(e), o)
}

/// [`moment`] with the edge's direction already evaluated.
#[inline]
pub(crate) fn moment_of_edge<T: Ring>(e: ConeEdge<'_>, direction: &[T; 2], o: Point) -> T {
    let c = e.cone.contact().point();
    let r = [
        T::leaf(c.x).sub(&T::leaf(o.x)),
        T::leaf(c.y).sub(&T::leaf(o.y)),
    ];
    cross2(&r, direction)
}

#[inline]
pub(crate) fn edge_cross<T: Ring>(a: ConeEdge<'_>, b: ConeEdge<'_>) -> T {
    cross2(&edge_direction::<T>(a), &edge_direction::<T>(b))
}

#[inline]
pub(crate) fn edge_cross_direction<T: Ring>(a: ConeEdge<'_>, v: Point) -> T {
    cross2(&edge_direction::<T>(a), &[T::leaf(v.x), T::leaf(v.y)])
}

/// `det[a; b; c]` by cofactors along the first row.
#[inline]
pub(crate) fn det3<T: Ring>(a: &[T; 3], b: &[T; 3], c: &[T; 3]) -> T {
    let m0 = b[1].mul(&c[2]).sub(&b[2].mul(&c[1]));
    let m1 = b[0].mul(&c[2]).sub(&b[2].mul(&c[0]));
    let m2 = b[0].mul(&c[1]).sub(&b[1].mul(&c[0]));
    a[0].mul(&m0).sub(&a[1].mul(&m1)).add(&a[2].mul(&m2))
}

/// Primitive wrench `(ex, ey, (c - o) x e)` with its moment about `o`: degrees (2, 2, 3).
#[inline]
pub(crate) fn wrench_about<T: Ring>(e: ConeEdge<'_>, o: Point) -> [T; 3] {
    let direction = edge_direction::<T>(e);
    let tau = moment_of_edge(e, &direction, o);
    let [ex, ey] = direction;
    [ex, ey, tau]
}

/// `det[w_a; w_b; w_c]` of wrenches about the coordinate origin, by cofactors: the
/// polynomial as the notes write it, and the form the kernel's hand-written filter
/// evaluates (`three_finger_det_signs`). The tests hold the predicates to it.
#[cfg(test)]
pub(crate) fn wrench_det<T: Ring>(a: ConeEdge<'_>, b: ConeEdge<'_>, c: ConeEdge<'_>) -> T {
    det3(&wrench::<T>(a), &wrench::<T>(b), &wrench::<T>(c))
}

/// The same determinant with the moments taken about `a`'s contact point, where `a`'s own
/// moment vanishes: `tau_c (e_a x e_b) - tau_b (e_a x e_c)`, degree 7. Moving the origin is
/// unimodular, so the value is identical; but the contacts enter only through differences
/// `c_b - c_a`, which are exact zeros for coincident contacts and small for nearby ones
/// far from the coordinate origin (the data set's `scale` class).
#[inline]
pub(crate) fn wrench_det_about_first<T: Ring>(
    a: ConeEdge<'_>,
    b: ConeEdge<'_>,
    c: ConeEdge<'_>,
) -> T {
    let o = a.cone.contact().point();
    let [ea, eb, ec] = [a, b, c].map(edge_direction::<T>);
    let (tb, tc) = (moment_of_edge(b, &eb, o), moment_of_edge(c, &ec, o));
    tc.mul(&cross2(&ea, &eb)).sub(&tb.mul(&cross2(&ea, &ec)))
}

/// The dual point of `e` about `o` is `(ey, -ex) / tau`; this is the numerator of the
/// difference of one coordinate of two dual points: degree 5.
#[inline]
pub(crate) fn dual_coordinate_difference<T: Ring>(
    a: ConeEdge<'_>,
    b: ConeEdge<'_>,
    o: Point,
    axis: Axis,
) -> T {
    let (ta, tb) = (moment::<T>(a, o), moment::<T>(b, o));
    let (ea, eb) = (edge_direction::<T>(a), edge_direction::<T>(b));
    match axis {
        Axis::X => ea[1].mul(&tb).sub(&eb[1].mul(&ta)),
        Axis::Y => eb[0].mul(&ta).sub(&ea[0].mul(&tb)),
    }
}

/// `orient(d1, d2, d4) - orient(d1, d2, d3)` of dual points about `o`, times
/// `tau_1 tau_2 tau_3 tau_4`: degree 10.
#[inline]
pub(crate) fn dual_turn_numerator<T: Ring>(e: [ConeEdge<'_>; 4], o: Point) -> T {
    // Wrenches about `o`: the determinants do not change, and the moments are shared.
    let w = e.map(|e| wrench_about::<T>(e, o));
    let d124 = det3(&w[0], &w[1], &w[3]);
    let d123 = det3(&w[0], &w[1], &w[2]);
    d124.mul(&w[2][2]).sub(&d123.mul(&w[3][2]))
}

/// Rounding count of a moment about the coordinate origin, `x ey - y ex`.
pub(crate) const MOMENT_ROUNDINGS: u32 = 4;
/// Rounding count of a moment about another point, `(x - ox) ey - (y - oy) ex`.
pub(crate) const MOMENT_ABOUT_ROUNDINGS: u32 = 5;
/// Rounding count of a wrench determinant by cofactors.
pub(crate) const DET_ROUNDINGS: u32 = 13;

/// Rounding counts of the d-finger filter, whose moments are taken about a reference
/// origin (`(x - ox) ey - (y - oy) ex`, 5 roundings with the difference as a leaf):
/// a wrench determinant on those entries, a dual coordinate difference, a dual turn.
pub(crate) const ABOUT_DET_ROUNDINGS: u32 = 14;
pub(crate) const ABOUT_ORDER_ROUNDINGS: u32 = 9;
pub(crate) const ABOUT_TURN_ROUNDINGS: u32 = 21;
