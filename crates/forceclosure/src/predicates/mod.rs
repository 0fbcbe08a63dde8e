//! Exact predicates: every sign the method needs, as a polynomial in the raw inputs.
//!
//! This module is the only place that knows about floating-point error. Everything else
//! asks it for signs and reads like the paper.
//!
//! Each predicate is the sign of one polynomial in the input numbers `x, y, nx, ny, mu`
//! (and the coordinates of a reference origin or direction where one is involved):
//!
//! | predicate | polynomial | degree |
//! |---|---|---|
//! | [`moment_sign`] | `tau = (c - o) x e`, `e = n +- mu perp(n)` | 3 |
//! | [`edge_cross_sign`] | `e_a x e_b` | 4 |
//! | [`direction_side`] | `e x v` for a given direction `v` | 3 |
//! | [`wrench_orientation`] | `det[w_a; w_b; w_c]`, `w = (ex, ey, c x e)`; a moment (3) when two edges share a cone | 7 |
//! | [`dual_coordinate_order`] | `X_a tau_b - X_b tau_a`, `X = ey` or `-ex`, `tau` about `o` | 5 |
//! | [`dual_turn`] | `det[w_1; w_2; w_4] tau_3 - det[w_1; w_2; w_3] tau_4`, `tau` about `o` | 10 |
//!
//! The polynomials are written once, generically over a `Ring`, and evaluated in stages
//! that stop at the first one that can prove the sign: `filter::Bounded`, an `f64`
//! evaluation carrying a proven error bound (see the `filter` module docs); when it misses,
//! `filter::Unrounded`, `f64` that proves it did not round (the cancelled zeros of integer
//! grids), or, if a leaf was out of the filter's range, both of these on the coefficients
//! of powers of `2^128` (the `wide` module: tiny friction, far-scaled contacts); last,
//! exact dyadic arithmetic ([`Dyadic`]) on the exact input values. [`filter_misses`] and
//! [`exact_evaluations`] count the second and the last. Rounding the wrenches
//! first and calling an exact orientation predicate on them would *not* be exact on the
//! inputs; evaluating the whole polynomial is.
//!
//! Orientation conventions, fixed here once: `a x b = ax*by - ay*bx`; a positive
//! [`wrench_orientation`] means `det[w_a; w_b; w_c] > 0` with the wrenches as rows.

mod exact;
pub(crate) mod filter;
mod pair;
mod wide;

pub use exact::Dyadic;

use crate::contact::{FrictionCone, Point, Side};
use ::wide::f64x2;
use filter::Bounded;
use std::cell::Cell;
use wide::Wide;

pub(crate) use pair::three_finger_det_signs_pair;

/// The sign of an exact real number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    /// Strictly below zero.
    Negative,
    /// Exactly zero.
    Zero,
    /// Strictly above zero.
    Positive,
}

impl Sign {
    /// `-1`, `0` or `1`.
    pub fn as_i8(self) -> i8 {
        match self {
            Sign::Negative => -1,
            Sign::Zero => 0,
            Sign::Positive => 1,
        }
    }

    /// The sign of the product.
    #[must_use]
    pub fn times(self, other: Sign) -> Sign {
        match self.as_i8() * other.as_i8() {
            1 => Sign::Positive,
            -1 => Sign::Negative,
            _ => Sign::Zero,
        }
    }

    /// The opposite sign.
    #[must_use]
    pub fn flip(self) -> Sign {
        self.times(Sign::Negative)
    }
}

/// One edge of one friction cone: the argument of most predicates.
#[derive(Clone, Copy, Debug)]
pub struct ConeEdge<'a> {
    /// The cone.
    pub cone: &'a FrictionCone,
    /// Which of its two edges.
    pub side: Side,
}

/// Arithmetic the predicate polynomials are written in: `f64` with an error bound, or
/// exact dyadic rationals.
pub(crate) trait Ring: Sized {
    fn leaf(x: f64) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    /// `-self`; exact in every ring here, so each overrides the subtraction from zero.
    fn neg(&self) -> Self {
        Self::leaf(0.0).sub(self)
    }
}

thread_local! {
    static EXACT_EVALUATIONS: Cell<u64> = const { Cell::new(0) };
    static FILTER_MISSES: Cell<u64> = const { Cell::new(0) };
    /// Which wide filter to try first (see `exact_sign!`).
    static UNROUNDED_FIRST: Cell<bool> = const { Cell::new(false) };
}

/// How many predicate evaluations on this thread the error-bounded `f64` filter could not
/// decide, since the thread started: each went on to the exact stages (the check that `f64`
/// did not round, the filter by powers of `2^128` for inputs far out of range, big
/// integers). [`exact_evaluations`] counts the last stage alone.
///
/// ```
/// use forceclosure::{predicates, Grasp};
/// // The edge (2, 1) of the first contact passes through the second contact (2, 1): its
/// // moment about that point is (-2)(1) - (-1)(2), a cancelled zero no error bound can
/// // certify.
/// let g = Grasp::from_values(0.5, [[0.0, 0.0, 2.0, 0.0], [2.0, 1.0, -1.0, 0.0], [1.0, -2.0, 0.0, 1.0]])?;
/// let before = predicates::filter_misses();
/// forceclosure::is_force_closure(&g);
/// assert!(predicates::filter_misses() > before);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn filter_misses() -> u64 {
    FILTER_MISSES.with(Cell::get)
}

/// How many predicate evaluations on this thread needed big-integer arithmetic (neither
/// the error-bounded filter nor the check that `f64` did not round could decide), since the
/// thread started. Read it before and after a call to see
/// whether that call needed the exact path.
///
/// ```
/// use forceclosure::{predicates, Grasp};
/// let g = Grasp::from_values(0.5, [[1.0, 0.0, -1.0, 0.0], [-1.0, 1.0, 1.0, -1.0], [-1.0, -1.0, 1.0, 1.0]])?;
/// let before = predicates::exact_evaluations();
/// forceclosure::is_force_closure(&g);
/// assert_eq!(predicates::exact_evaluations(), before); // small integers: the filter decides
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn exact_evaluations() -> u64 {
    EXACT_EVALUATIONS.with(Cell::get)
}

/// Sign of `poly` evaluated exactly: the error-bounded filter first; when it misses, `f64`
/// that proves it did not round (exact zeros from cancellation), or, when a leaf was out of
/// the filter's range, the same two filters by powers of `2^128` (the `wide` module); big
/// integers last.
macro_rules! exact_sign {
    ($poly:ident ( $($arg:expr),* )) => {{
        let filtered = $poly::<Bounded>($($arg),*);
        match filtered.certified_sign() {
            Some(s) => s,
            None => {
                FILTER_MISSES.with(|c| c.set(c.get() + 1));
                let decided = if filtered.is_poisoned() {
                    // Whichever of the two decided last on this thread goes first: the
                    // signs of one grasp tend to be alike (all cancelled zeros on integer
                    // contacts, all plain signs on others), and either order is exact.
                    let bounded = || $poly::<Wide<Bounded>>($($arg),*).sign();
                    let unrounded = || $poly::<Wide<filter::Unrounded>>($($arg),*).sign();
                    if UNROUNDED_FIRST.with(Cell::get) {
                        unrounded().or_else(|| {
                            let s = bounded();
                            UNROUNDED_FIRST.with(|c| c.set(s.is_none()));
                            s
                        })
                    } else {
                        bounded().or_else(|| {
                            let s = unrounded();
                            UNROUNDED_FIRST.with(|c| c.set(s.is_some()));
                            s
                        })
                    }
                } else {
                    $poly::<filter::Unrounded>($($arg),*).exact_sign()
                };
                decided.unwrap_or_else(|| {
                    EXACT_EVALUATIONS.with(|c| c.set(c.get() + 1));
                    $poly::<Dyadic>($($arg),*).sign()
                })
            }
        }
    }};
}

// ----- The polynomials, written once. -------------------------------------------------

/// Edge `n +- mu perp(n)`: degree 2.
#[inline]
fn edge<T: Ring>(e: ConeEdge<'_>) -> [T; 2] {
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
fn cross2<T: Ring>(a: &[T; 2], b: &[T; 2]) -> T {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

/// Primitive wrench `(ex, ey, c x e)` about the coordinate origin: degrees (2, 2, 3).
#[inline]
fn wrench<T: Ring>(e: ConeEdge<'_>) -> [T; 3] {
    let c = e.cone.contact().point();
    let [ex, ey] = edge::<T>(e);
    let tau = T::leaf(c.x).mul(&ey).sub(&T::leaf(c.y).mul(&ex));
    [ex, ey, tau]
}

/// Moment `(c - o) x e` of an edge about the point `o`: degree 3 in `c, n, mu`.
#[inline]
fn moment<T: Ring>(e: ConeEdge<'_>, o: Point) -> T {
    moment_of_edge(e, &edge::<T>(e), o)
}

/// [`moment`] with the edge's direction already evaluated.
#[inline]
fn moment_of_edge<T: Ring>(e: ConeEdge<'_>, direction: &[T; 2], o: Point) -> T {
    let c = e.cone.contact().point();
    let r = [
        T::leaf(c.x).sub(&T::leaf(o.x)),
        T::leaf(c.y).sub(&T::leaf(o.y)),
    ];
    cross2(&r, direction)
}

#[inline]
fn edge_cross<T: Ring>(a: ConeEdge<'_>, b: ConeEdge<'_>) -> T {
    cross2(&edge::<T>(a), &edge::<T>(b))
}

#[inline]
fn edge_cross_direction<T: Ring>(a: ConeEdge<'_>, v: Point) -> T {
    cross2(&edge::<T>(a), &[T::leaf(v.x), T::leaf(v.y)])
}

/// `det[a; b; c]` by cofactors along the first row.
#[inline]
fn det3<T: Ring>(a: &[T; 3], b: &[T; 3], c: &[T; 3]) -> T {
    let m0 = b[1].mul(&c[2]).sub(&b[2].mul(&c[1]));
    let m1 = b[0].mul(&c[2]).sub(&b[2].mul(&c[0]));
    let m2 = b[0].mul(&c[1]).sub(&b[1].mul(&c[0]));
    a[0].mul(&m0).sub(&a[1].mul(&m1)).add(&a[2].mul(&m2))
}

/// Primitive wrench `(ex, ey, (c - o) x e)` with its moment about `o`: degrees (2, 2, 3).
#[inline]
fn wrench_about<T: Ring>(e: ConeEdge<'_>, o: Point) -> [T; 3] {
    let direction = edge::<T>(e);
    let tau = moment_of_edge(e, &direction, o);
    let [ex, ey] = direction;
    [ex, ey, tau]
}

/// `det[w_a; w_b; w_c]` of wrenches about the coordinate origin, by cofactors: the
/// polynomial as the notes write it, and the form the kernel's hand-written filter
/// evaluates (`three_finger_det_signs`). The tests hold the predicates to it.
#[cfg(test)]
fn wrench_det<T: Ring>(a: ConeEdge<'_>, b: ConeEdge<'_>, c: ConeEdge<'_>) -> T {
    det3(&wrench::<T>(a), &wrench::<T>(b), &wrench::<T>(c))
}

/// The same determinant with the moments taken about `a`'s contact point, where `a`'s own
/// moment vanishes: `tau_c (e_a x e_b) - tau_b (e_a x e_c)`, degree 7. Moving the origin is
/// unimodular, so the value is identical; but the contacts enter only through differences
/// `c_b - c_a`, which are exact zeros for coincident contacts and small for nearby ones
/// far from the coordinate origin (the data set's `scale` class).
#[inline]
fn wrench_det_about_first<T: Ring>(a: ConeEdge<'_>, b: ConeEdge<'_>, c: ConeEdge<'_>) -> T {
    let o = a.cone.contact().point();
    let [ea, eb, ec] = [a, b, c].map(edge::<T>);
    let (tb, tc) = (moment_of_edge(b, &eb, o), moment_of_edge(c, &ec, o));
    tc.mul(&cross2(&ea, &eb)).sub(&tb.mul(&cross2(&ea, &ec)))
}

/// The dual point of `e` about `o` is `(ey, -ex) / tau`; this is the numerator of the
/// difference of one coordinate of two dual points: degree 5.
#[inline]
fn dual_coordinate_difference<T: Ring>(
    a: ConeEdge<'_>,
    b: ConeEdge<'_>,
    o: Point,
    axis: Axis,
) -> T {
    let (ta, tb) = (moment::<T>(a, o), moment::<T>(b, o));
    let (ea, eb) = (edge::<T>(a), edge::<T>(b));
    match axis {
        Axis::X => ea[1].mul(&tb).sub(&eb[1].mul(&ta)),
        Axis::Y => eb[0].mul(&ta).sub(&ea[0].mul(&tb)),
    }
}

/// `orient(d1, d2, d4) - orient(d1, d2, d3)` of dual points about `o`, times
/// `tau_1 tau_2 tau_3 tau_4`: degree 10.
#[inline]
fn dual_turn_numerator<T: Ring>(e: [ConeEdge<'_>; 4], o: Point) -> T {
    // Wrenches about `o`: the determinants do not change, and the moments are shared.
    let w = e.map(|e| wrench_about::<T>(e, o));
    let d124 = det3(&w[0], &w[1], &w[3]);
    let d123 = det3(&w[0], &w[1], &w[2]);
    d124.mul(&w[2][2]).sub(&d123.mul(&w[3][2]))
}

// ----- The predicates. -----------------------------------------------------------------

/// Sign of the moment of an edge about `origin`: `tau = (c - o) x e` (degree 3).
///
/// This is the paper's *sign of moment* (Section IV): positive when the force turns
/// counter-clockwise about `o`. Zero exactly when the edge's line of action passes through
/// `o`, the case Lemma 2 excludes.
///
/// ```
/// use forceclosure::{predicates::{moment_sign, ConeEdge, Sign}, Contact, Friction, FrictionCone, Point, Side};
/// let cone = FrictionCone::new(Contact::new([1.0, 0.0], [0.0, 1.0])?, Friction::new(0.5)?);
/// let e = ConeEdge { cone: &cone, side: Side::Plus };
/// assert_eq!(moment_sign(e, Point::ORIGIN), Sign::Positive);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn moment_sign(edge: ConeEdge<'_>, origin: Point) -> Sign {
    exact_sign!(moment(edge, origin))
}

/// Sign of `e_a x e_b` for two cone edges (degree 4): the order of their directions.
pub fn edge_cross_sign(a: ConeEdge<'_>, b: ConeEdge<'_>) -> Sign {
    exact_sign!(edge_cross(a, b))
}

/// Sign of `e x v` for a cone edge and a given direction `v` (degree 3).
pub fn direction_side(edge: ConeEdge<'_>, v: Point) -> Sign {
    exact_sign!(edge_cross_direction(edge, v))
}

/// Sign of `det[w_a; w_b; w_c]` for three primitive edge wrenches (degree 7).
///
/// The determinant does not depend on the reference origin (moving the origin is a
/// unimodular map of wrench space, notes section 3), so this predicate takes none. The
/// orientation of the three *dual points* about an origin `o` is this sign times the three
/// signs of moment about `o`.
///
/// When two of the edges bound one cone the determinant factors (notes section 3, the
/// paired determinants): `det[w+; w-; w] = -2 mu |n|^2 * ((c' - c) x e)`, the moment of the
/// third edge about the shared contact point `c`. The wrenches of the pair are forces at `c`,
/// so moving the moment origin to `c` (a unimodular shear) zeroes their moments, and
/// `e+ x e- = -2 mu |n|^2`. The sign is then that of a degree-3 moment, which stays cheap
/// where the degree-7 polynomial would need big integers: with a tiny `mu`, every term of
/// the polynomial carries `mu`, and its `mu`-free part only cancels to zero.
pub fn wrench_orientation(a: ConeEdge<'_>, b: ConeEdge<'_>, c: ConeEdge<'_>) -> Sign {
    // det is alternating: bring the pair to the front, counting the transposition.
    let pair = if a.cone == b.cone {
        Some((a, b, c, Sign::Positive))
    } else if b.cone == c.cone {
        Some((b, c, a, Sign::Positive))
    } else if a.cone == c.cone {
        Some((a, c, b, Sign::Negative))
    } else {
        None
    };
    match pair {
        Some((p, q, r, parity)) => paired_orientation(p, q, r).times(parity),
        None => exact_sign!(wrench_det_about_first(a, b, c)),
    }
}

/// `sign det[w_p; w_q; w_r]` for two edges `p`, `q` of one cone, by the factorisation above.
fn paired_orientation(p: ConeEdge<'_>, q: ConeEdge<'_>, r: ConeEdge<'_>) -> Sign {
    if p.side == q.side || p.cone.mu() == 0.0 {
        return Sign::Zero; // two equal rows
    }
    let about_pair = moment_sign(r, p.cone.contact().point()).flip();
    match p.side {
        Side::Plus => about_pair,
        Side::Minus => about_pair.flip(),
    }
}

/// A coordinate axis of the dual plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// The first coordinate, `ey / tau`.
    X,
    /// The second coordinate, `-ex / tau`.
    Y,
}

/// Sign of `X_a tau_b - X_b tau_a` for two cone edges, their moments `tau` about `origin`
/// and their dual coordinate numerators `X` along `axis` (`ey` for [`Axis::X`], `-ex` for
/// [`Axis::Y`]): degree 5.
///
/// The dual point of an edge about `o` is `(ey, -ex) / tau` (Definition 4), so its
/// coordinate along `axis` compares as `sign(x_a - x_b) = this * sign(tau_a) * sign(tau_b)`:
/// the order the convex hulls of the d-finger test sort by.
///
/// ```
/// use forceclosure::predicates::{dual_coordinate_order, Axis, ConeEdge, Sign};
/// use forceclosure::{Contact, Friction, FrictionCone, Point, Side};
/// let cone = |x: f64| FrictionCone::new(Contact::new([x, -1.0], [0.0, 1.0]).unwrap(), Friction::new(0.0).unwrap());
/// let (near, far) = (cone(1.0), cone(2.0));
/// let e = |k| ConeEdge { cone: k, side: Side::Plus };
/// // Dual points (1/x, 0): the nearer contact has the larger first coordinate.
/// let s = dual_coordinate_order(e(&near), e(&far), Point::ORIGIN, Axis::X);
/// assert_eq!(s, Sign::Positive); // both moments positive, so 1/1 > 1/2
/// assert_eq!(dual_coordinate_order(e(&near), e(&far), Point::ORIGIN, Axis::Y), Sign::Zero);
/// ```
pub fn dual_coordinate_order(a: ConeEdge<'_>, b: ConeEdge<'_>, origin: Point, axis: Axis) -> Sign {
    exact_sign!(dual_coordinate_difference(a, b, origin, axis))
}

/// Sign of `det[w_1; w_2; w_4] tau_3 - det[w_1; w_2; w_3] tau_4` for four cone edges, the
/// moments `tau` about `origin`: degree 10.
///
/// For the dual points `d_i` about `origin` this is `sign((d_2 - d_1) x (d_4 - d_3))` times
/// the four signs of moment, since `orient(d_1, d_2, d) = det[w_1; w_2; w] /
/// (tau_1 tau_2 tau)` (notes, section 3) and `(d_2 - d_1) x (d_4 - d_3) = orient(d_1, d_2,
/// d_4) - orient(d_1, d_2, d_3)`. Positive means `d_4` lies further left of the directed
/// line `d_1 d_2` than `d_3` does: the comparison that walks the rotating calipers of the
/// d-finger test.
pub fn dual_turn(edges: [ConeEdge<'_>; 4], origin: Point) -> Sign {
    exact_sign!(dual_turn_numerator(edges, origin))
}

/// A 3x3 determinant by cofactors along the first row, in `f64`, with the same tree on the
/// magnitudes: the filter's value and magnitude for rows `v` of magnitudes `m`.
#[inline]
fn det_and_magnitude(v: [&[f64; 3]; 3], m: [&[f64; 3]; 3]) -> (f64, f64) {
    let [a, b, c] = v;
    let value = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0]);
    let [a, b, c] = m;
    let magnitude = a[0] * (b[1] * c[2] + b[2] * c[1])
        + a[1] * (b[0] * c[2] + b[2] * c[0])
        + a[2] * (b[0] * c[1] + b[1] * c[0]);
    (value, magnitude)
}

/// Rounding count of a moment about the coordinate origin, `x ey - y ex`.
const MOMENT_ROUNDINGS: u32 = 4;
/// Rounding count of a moment about another point, `(x - ox) ey - (y - oy) ex`.
const MOMENT_ABOUT_ROUNDINGS: u32 = 5;
/// Rounding count of a wrench determinant by cofactors.
const DET_ROUNDINGS: u32 = 13;

/// The six primitive wrenches of a three-finger grasp about the coordinate origin, in `f64`
/// with the magnitudes of their expression trees: the filter's inputs, computed once per
/// grasp so that each determinant costs only its own cofactor expansion.
///
/// The trees are exactly those of [`moment_sign`] and [`wrench_orientation`] (shared
/// subexpressions evaluated once give the same rounded values), so the same error bounds
/// hold: [`MOMENT_ROUNDINGS`] for a moment, [`DET_ROUNDINGS`] for a determinant (rounding
/// counts, see the `filter` module docs; a test holds them to the generic polynomials'
/// own counts). `None` from a sign means "not
/// certified": ask the exact predicate.
pub(crate) struct FilteredWrenches {
    value: [[f64; 3]; 6],
    magnitude: [[f64; 3]; 6],
    /// The scaled contact points and normals, for moments about other origins.
    points: [[f64; 2]; 3],
    normals: [[f64; 2]; 3],
}

impl FilteredWrenches {
    /// The filtered wrenches, or `None` when an input lies outside the filter's range.
    ///
    /// Every sign here is invariant under scaling all contact points by one positive
    /// factor and each normal by its own (the moments and determinants scale by positive
    /// factors), so when an input is out of the filter's range the points and normals are
    /// scaled by powers of two to magnitude about 1. Such a scaling is exact whenever the
    /// result is a normal number, which the range check then guarantees; it lets grasps at
    /// `1e150` or `1e-20` use the filter.
    #[inline]
    pub(crate) fn new(cones: &[FrictionCone; 3]) -> Option<FilteredWrenches> {
        let scaled = scaled_inputs(cones)?;
        let mut value = [[0.0; 3]; 6];
        let mut magnitude = [[0.0; 3]; 6];
        for (i, c) in scaled.iter().enumerate() {
            let (edges, m) = scaled_wrenches(c);
            value[2 * i..2 * i + 2].copy_from_slice(&edges);
            magnitude[2 * i] = m;
            magnitude[2 * i + 1] = m;
        }
        Some(FilteredWrenches {
            value,
            magnitude,
            points: scaled.map(|c| [c[0], c[1]]),
            normals: scaled.map(|c| [c[2], c[3]]),
        })
    }

    /// Points beside each apex, along its tangent `+-perp(n)`, at a sixteenth of the
    /// grasp's spread: likely origins outside every cone (in the scaled coordinates).
    pub(crate) fn apex_side_points(&self) -> impl Iterator<Item = [f64; 2]> + '_ {
        let p = &self.points;
        let spread = (0..3)
            .flat_map(|i| (i + 1..3).map(move |j| (i, j)))
            .map(|(i, j)| (p[i][0] - p[j][0]).abs().max((p[i][1] - p[j][1]).abs()))
            .fold(0.0f64, f64::max);
        let step = spread / 16.0;
        (0..6).filter_map(move |k| {
            let (i, side) = (k / 2, if k % 2 == 0 { 1.0 } else { -1.0 });
            let [nx, ny] = self.normals[i];
            // The offset is `step |n|` long: a guess at a nearby origin, nothing more.
            let o = [p[i][0] - side * step * ny, p[i][1] + side * step * nx];
            (step > 0.0 && filter::in_range(o[0]) && filter::in_range(o[1])).then_some(o)
        })
    }

    /// Certified sign of the moment of edge `i` about the point `o` (scaled coordinates):
    /// `(c - o) x e`, with [`MOMENT_ABOUT_ROUNDINGS`] like [`moment_sign`] about `o`. The
    /// magnitude takes `|x - ox|` for the difference: two inputs subtracted with one
    /// rounding are the exact difference times `(1 + d)`, a leaf carrying one rounding.
    #[inline]
    pub(crate) fn moment_sign_about(&self, i: usize, o: [f64; 2]) -> Option<Sign> {
        let [x, y] = self.points[i / 2];
        let (rx, ry) = (x - o[0], y - o[1]);
        let [ex, ey, _] = self.value[i];
        let [mx, my, _] = self.magnitude[i];
        filter::sign_if_certified(
            rx * ey - ry * ex,
            rx.abs() * my + ry.abs() * mx,
            filter::threshold(MOMENT_ABOUT_ROUNDINGS),
        )
    }

    /// Contact `c`'s point, in the scaled coordinates of [`Self::moment_sign_about`].
    #[inline]
    pub(crate) fn point(&self, c: usize) -> [f64; 2] {
        self.points[c]
    }

    /// Certified sign of the moment of edge `i` about the coordinate origin.
    #[inline]
    pub(crate) fn moment_sign(&self, i: usize) -> Option<Sign> {
        filter::sign_if_certified(
            self.value[i][2],
            self.magnitude[i][2],
            filter::threshold(MOMENT_ROUNDINGS),
        )
    }

    /// Certified sign of `det[w_i; w_j; w_k]`.
    #[inline]
    pub(crate) fn det_sign(&self, i: usize, j: usize, k: usize) -> Option<Sign> {
        let (v, m) = det_and_magnitude(
            [&self.value[i], &self.value[j], &self.value[k]],
            [&self.magnitude[i], &self.magnitude[j], &self.magnitude[k]],
        );
        filter::sign_if_certified(v, m, filter::threshold(DET_ROUNDINGS))
    }
}

/// The inputs of a three-finger grasp as `[x, y, nx, ny, mu]` per contact, as given when
/// every value is in the filter's range, else with the points scaled by one power of two
/// and each normal by its own so that the largest coordinate lies in `[1, 2)`; `None` when
/// a value is out of range even so (see [`FilteredWrenches::new`]).
#[inline(always)]
fn scaled_inputs(cones: &[FrictionCone; 3]) -> Option<[[f64; 5]; 3]> {
    let raw = kernel_inputs(cones);
    if all_in_range(&raw) {
        Some(raw)
    } else {
        rescaled_inputs(cones, raw)
    }
}

/// Whether the inputs of [`three_finger_det_signs`] can be used as given: every value in
/// the filter's range and every contact with friction (a frictionless contact's two
/// edges coincide, and four determinants vanish). The friction coefficients are tested
/// without zero, so that frictionless contacts share the out-of-range branch instead of
/// taking one of their own.
#[inline(always)]
fn usable_as_given(raw: &[[f64; 5]; 3]) -> bool {
    let mut usable = true;
    for c in raw {
        for &v in &c[..4] {
            usable &= filter::in_range(v);
        }
        usable &= filter::nonzero_in_range(c[4]);
    }
    usable
}

/// The inputs `[x, y, nx, ny, mu]` of a three-finger grasp's contacts, as given.
#[inline(always)]
fn kernel_inputs(cones: &[FrictionCone; 3]) -> [[f64; 5]; 3] {
    cones.each_ref().map(|k| {
        let (c, n) = (k.contact().point(), k.contact().normal());
        [c.x, c.y, n.x, n.y, k.mu()]
    })
}

/// [`scaled_inputs`] for inputs out of the filter's range: rare, kept out of line.
#[cold]
#[inline(never)]
fn rescaled_inputs(cones: &[FrictionCone; 3], raw: [[f64; 5]; 3]) -> Option<[[f64; 5]; 3]> {
    let point_scale = filter::inverse_power_of_two(crate::contact::extent(cones))?;
    let mut out = raw;
    for c in &mut out {
        let normal_scale = filter::inverse_power_of_two(c[2].abs().max(c[3].abs()))?;
        c[0] *= point_scale;
        c[1] *= point_scale;
        c[2] *= normal_scale;
        c[3] *= normal_scale;
    }
    all_in_range(&out).then_some(out)
}

/// Whether every value is in the filter's range; all checked, without short-circuit (a
/// branch per value costs more than the check).
#[inline]
fn all_in_range(values: &[[f64; 5]; 3]) -> bool {
    let mut in_range = true;
    for c in values {
        for &v in c {
            in_range &= filter::in_range(v);
        }
    }
    in_range
}

/// The two edge wrenches `(ex, ey, x ey - y ex)` of a scaled contact and their common
/// magnitudes: the expression trees of [`moment_sign`] and [`wrench_orientation`].
#[inline]
fn scaled_wrenches(&[x, y, nx, ny, mu]: &[f64; 5]) -> ([[f64; 3]; 2], [f64; 3]) {
    let (t1, t2) = (mu * ny, mu * nx);
    let (mx, my) = (nx.abs() + t1.abs(), ny.abs() + t2.abs());
    let wrench = |ex: f64, ey: f64| [ex, ey, x * ey - y * ex];
    (
        [wrench(nx - t1, ny + t2), wrench(nx + t1, ny - t2)],
        [mx, my, x.abs() * my + y.abs() * mx],
    )
}

/// The signs of all twenty determinants `det[w_i; w_j; w_k]`, `i < j < k`, of the six edge
/// wrenches of a three-finger grasp, in one straight-line pass: bit `t` of the result is
/// set when triple number `t` (see [`triple_bit`]) is positive. `None` unless every one of
/// them is certified nonzero (or an input is outside the filter's range).
///
/// Twelve of the twenty hold both edges of one contact `c`, and for those the wrench
/// geometry gives a shorter polynomial: the wrenches of forces through `c` are the plane
/// `(y_c, -x_c, 1) . w = 0`, so `w_c+ x w_c- = (e_c+ x e_c-) (y_c, -x_c, 1)` and
///
/// ```text
/// det[w_c+; w_c-; w_k] = (e_c+ x e_c-) ((c_k - c) x e_k) = -2 mu_c |n_c|^2 m_k(c),
/// ```
///
/// `m_k(c)` being the moment of edge `k` about the contact point `c` (degree 3, the
/// filter of [`moment_sign`] about `c`, [`MOMENT_ABOUT_ROUNDINGS`]): its sign, flipped, is
/// the determinant's, when `mu_c > 0`. The twelve share one bound: the per-moment bound
/// of [`FilteredWrenches::moment_sign_about`], `gamma (|x - ox| M_y + |y - oy| M_x)`, with
/// each factor replaced by its largest over the grasp (the spread `max x - min x` of the
/// contacts' coordinates, and the largest computed edge magnitudes `X`, `Y`). Rounding to
/// nearest is monotone, so each computed operation on larger operands gives a result at
/// least as large, and the shared bound is at least every moment's own: a moment above it
/// is above its own bound. (`max x - min x` is one of the differences the moments take,
/// so it stays in the filter's range.) Per-moment bounds cost 30 instructions a grasp.
///
/// The other eight take one edge of each contact and are full determinants, under one
/// bound (a *static* filter in Shewchuk's sense): with `X`, `Y`, `T` the largest computed
/// magnitudes of the three wrench components, the exact magnitude of such a determinant
/// is at most `6 X Y T / (1 - u)^8` (six products of one entry from each column; the
/// entries' magnitudes carry 2, 2 and 4 roundings), and its error at most `gamma_13` times
/// that ([`DET_ROUNDINGS`]), below `78.1 u X Y T`. `80 u X Y T`, rounded in three products,
/// stays above it.
/// Determinants that are small next to the grasp's scale fail this test and are left to
/// the per-determinant bound of [`FilteredWrenches::det_sign`].
///
/// Layout: each contact's two edges are the two lanes of an `f64x2`, so every vector the
/// kernel computes holds two determinants of one kind and its sign bits (`movmskpd`)
/// are two consecutive bits of the result. The kernel is inlined into both branches of
/// the range test rather than run once on their merged inputs: the merged inputs went
/// through memory, and the whole call measured about 6 ns slower (42.7-44.4 against
/// 36.6-38.2 ns).
#[inline(never)]
pub(crate) fn three_finger_det_signs(cones: &[FrictionCone; 3]) -> Option<u32> {
    let raw = kernel_inputs(cones);
    if all_nonzero_in_range(&raw) || usable_as_given(&raw) {
        signs_of_scaled(&raw)
    } else {
        signs_of_rescaled(cones)
    }
}

/// Whether every input's magnitude is in `[LEAF_MIN, LEAF_BOUND)`, zero excluded: the
/// common case of [`usable_as_given`] (which also admits zero coordinates), by the
/// smallest and largest magnitudes, two vector operations a pair of values.
#[inline(always)]
fn all_nonzero_in_range(raw: &[[f64; 5]; 3]) -> bool {
    let pairs = [
        [raw[0][0], raw[0][1]],
        [raw[0][2], raw[0][3]],
        [raw[1][0], raw[1][1]],
        [raw[1][2], raw[1][3]],
        [raw[2][0], raw[2][1]],
        [raw[2][2], raw[2][3]],
        [raw[0][4], raw[1][4]],
        [raw[2][4], raw[2][4]],
    ];
    let (mut smallest, mut largest) = (f64x2::splat(f64::MAX), f64x2::ZERO);
    for p in pairs {
        let m = f64x2::new(p).abs();
        smallest = smallest.fast_min(m);
        largest = largest.fast_max(m);
    }
    (smallest.simd_ge(f64x2::splat(filter::LEAF_MIN))
        & largest.simd_lt(f64x2::splat(filter::LEAF_BOUND)))
    .to_bitmask()
        == 0b11
}

/// [`three_finger_det_signs`] for inputs out of the filter's range or with a
/// frictionless contact: rare, kept out of line.
#[cold]
#[inline(never)]
fn signs_of_rescaled(cones: &[FrictionCone; 3]) -> Option<u32> {
    // The inputs are read again rather than passed: kept alive across the kernel, they
    // would take registers from it.
    let raw = kernel_inputs(cones);
    if raw.iter().any(|c| c[4] == 0.0) {
        return None;
    }
    signs_of_scaled(&rescaled_inputs(cones, raw)?)
}

/// The kernel of [`three_finger_det_signs`] on inputs in the filter's range.
#[inline(always)]
fn signs_of_scaled(scaled: &[[f64; 5]; 3]) -> Option<u32> {
    // Each contact's two edges side by side in the lanes of a vector: the operations
    // below are those of the expression trees above, so they round the same way. (Lane
    // 0 is the edge `n + mu n'`, lane 1 `n - mu n'`, with `n' = (-ny, nx)`; `x ^ -0.0`
    // negates exactly.)
    let (negate_first, negate_second) = (f64x2::new([-0.0, 0.0]), f64x2::new([0.0, -0.0]));
    let point = scaled.map(|[x, y, ..]| f64x2::new([x, y]));
    let (mut ex, mut ey, mut et) = ([f64x2::ZERO; 3], [f64x2::ZERO; 3], [f64x2::ZERO; 3]);
    let (mut m_xy, mut m_t) = ([f64x2::ZERO; 3], [0.0; 3]);
    for (i, &[x, y, nx, ny, mu]) in scaled.iter().enumerate() {
        let t = f64x2::splat(mu) * f64x2::new([ny, nx]);
        let [t1, t2] = t.to_array();
        ex[i] = f64x2::splat(nx) + (f64x2::splat(t1) ^ negate_first);
        ey[i] = f64x2::splat(ny) + (f64x2::splat(t2) ^ negate_second);
        et[i] = f64x2::splat(x) * ey[i] - f64x2::splat(y) * ex[i];
        m_xy[i] = f64x2::new([nx, ny]).abs() + t.abs();
        let [mx, my] = m_xy[i].to_array();
        m_t[i] = x.abs() * my + y.abs() * mx;
    }
    // Plain comparisons: every magnitude is finite here, so `f64::max`'s NaN handling
    // would only cost instructions.
    let max = |a: f64, b: f64| if a > b { a } else { b };
    let [largest_x, largest_y] = m_xy[0].fast_max(m_xy[1]).fast_max(m_xy[2]).to_array();
    let largest_t = max(max(m_t[0], m_t[1]), m_t[2]);
    let static_bound =
        f64x2::splat(80.0 * filter::threshold(0) * largest_x * largest_y * largest_t);
    let [spread_x, spread_y] = (point[0].fast_max(point[1]).fast_max(point[2])
        - point[0].fast_min(point[1]).fast_min(point[2]))
    .to_array();
    let paired_bound = f64x2::splat(
        filter::threshold(MOMENT_ABOUT_ROUNDINGS) * (spread_x * largest_y + spread_y * largest_x),
    );
    // Sign bits (`movmskpd`) of every vector at its lanes' bits (see [`triple_bit`]); a
    // certified value is nonzero, so its sign bit is clear exactly when it is positive.
    // `certain` is a comparison mask (all bits set in a lane: true).
    let (mut sign_bits, mut certain) = (0u32, f64x2::splat(f64::from_bits(u64::MAX)));
    let mut record = |v: f64x2, bit: usize, bound: f64x2| {
        sign_bits |= v.to_bitmask() << bit;
        certain &= v.abs().simd_gt(bound);
    };

    // The eight mixed determinants a . (b x c): lanes are the two edges c of the third
    // contact, for each edge b of the second and a of the first.
    let lane = |v: f64x2, s: usize| f64x2::splat(v.to_array()[s]);
    for b in 0..2 {
        let (bx, by, bt) = (lane(ex[1], b), lane(ey[1], b), lane(et[1], b));
        let m0 = by * et[2] - bt * ey[2];
        let m1 = bt * ex[2] - bx * et[2];
        let m2 = bx * ey[2] - by * ex[2];
        for a in 0..2 {
            let det = lane(ex[0], a) * m0 + lane(ey[0], a) * m1 + lane(et[0], a) * m2;
            record(det, 4 * a + 2 * b, static_bound);
        }
    }

    // The twelve paired ones, as moments: for contacts d and e, `v` is minus the moment
    // of d's two edges about e's point, whose sign is the paired determinant's (see
    // above). The same expression for e's edges about d's point takes `e - d`; `u` takes
    // `d - e` instead, and since negation is exact and rounding symmetric, `u` is exactly
    // its negation: those determinants' positive bits are `u`'s sign bits.
    let mut negated_bits = 0u32;
    for (d, e) in [(0, 1), (1, 2), (2, 0)] {
        let [rx, ry] = (point[d] - point[e]).to_array();
        let (rx, ry) = (f64x2::splat(rx), f64x2::splat(ry));
        let v = ry * ex[d] - rx * ey[d];
        record(v, 8 + 4 * d, paired_bound);
        let u = ry * ex[e] - rx * ey[e];
        negated_bits |= 0b11 << (8 + 4 * e + 2);
        record(u, 8 + 4 * e + 2, paired_bound);
    }
    (certain.to_bitmask() == 0b11).then_some(sign_bits ^ ((1 << 20) - 1) ^ negated_bits)
}

/// The bit of triple `i < j < k` of six edges (`2c`, `2c + 1` of contact `c`) in
/// [`three_finger_det_signs`]: the kernel's lane order, so that the two lanes of each of
/// its vectors fill two consecutive bits. Bits `0..8` are the mixed triples,
/// `4 (i mod 2) + 2 (j mod 2) + (k mod 2)`; bits `8..20` the paired ones, `{2c, 2c + 1, e}`
/// with `e` an edge of contact `d`, at `8 + 4 d + 2 [c = d + 2 mod 3] + (e mod 2)`.
pub(crate) const fn triple_bit(i: usize, j: usize, k: usize) -> u32 {
    let (ci, cj, ck) = (i / 2, j / 2, k / 2);
    if ci != cj && cj != ck {
        return (4 * (i % 2) + 2 * (j % 2) + k % 2) as u32;
    }
    let (c, e) = if ci == cj { (ci, k) } else { (cj, i) };
    let d = e / 2;
    (8 + 4 * d + 2 * (c == (d + 2) % 3) as usize + e % 2) as u32
}

/// Rounding counts of the d-finger filter, whose moments are taken about a reference
/// origin (`(x - ox) ey - (y - oy) ex`, 5 roundings with the difference as a leaf):
/// a wrench determinant on those entries, a dual coordinate difference, a dual turn.
const ABOUT_DET_ROUNDINGS: u32 = 14;
const ABOUT_ORDER_ROUNDINGS: u32 = 9;
const ABOUT_TURN_ROUNDINGS: u32 = 21;

/// The edge wrenches of any number of cones about a reference origin `o`, in `f64` with
/// their magnitudes: computed once, so that each sign the d-finger test asks for costs
/// only its own few products. The wrench about `o` is the wrench about the coordinate
/// origin mapped by a unimodular matrix (notes, section 3), so its determinants are the
/// same real numbers as [`wrench_orientation`]'s. `None` from a sign means "not
/// certified": ask the exact predicate.
pub(crate) struct FilteredEdges {
    value: Vec<[f64; 3]>,
    magnitude: Vec<[f64; 3]>,
}

impl FilteredEdges {
    /// The filtered edges (`e+` then `e-` per cone), or `None` when an input or the origin
    /// lies outside the filter's range.
    pub(crate) fn new(cones: &[FrictionCone], o: Point) -> Option<FilteredEdges> {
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
            let (edges, [mx, my, _]) = scaled_wrenches(&[rx, ry, n.x, n.y, k.mu()]);
            let m = [mx, my, rx.abs() * my + ry.abs() * mx];
            value.extend(edges);
            magnitude.extend([m, m]);
        }
        Some(FilteredEdges { value, magnitude })
    }

    /// Certified sign of the moment of edge `i` about `o`.
    pub(crate) fn moment_sign(&self, i: usize) -> Option<Sign> {
        filter::sign_if_certified(
            self.value[i][2],
            self.magnitude[i][2],
            filter::threshold(MOMENT_ABOUT_ROUNDINGS),
        )
    }

    /// `det[w_i; w_j; w_k]` and its magnitude.
    fn det(&self, i: usize, j: usize, k: usize) -> (f64, f64) {
        det_and_magnitude(
            [&self.value[i], &self.value[j], &self.value[k]],
            [&self.magnitude[i], &self.magnitude[j], &self.magnitude[k]],
        )
    }

    /// Certified sign of `det[w_i; w_j; w_k]` ([`wrench_orientation`]).
    pub(crate) fn det_sign(&self, i: usize, j: usize, k: usize) -> Option<Sign> {
        let (v, m) = self.det(i, j, k);
        filter::sign_if_certified(v, m, filter::threshold(ABOUT_DET_ROUNDINGS))
    }

    /// Certified [`dual_coordinate_order`] of edges `a` and `b`.
    pub(crate) fn coordinate_order(&self, a: usize, b: usize, axis: Axis) -> Option<Sign> {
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
    pub(crate) fn turn(&self, e: [usize; 4]) -> Option<Sign> {
        let (d124, m124) = self.det(e[0], e[1], e[3]);
        let (d123, m123) = self.det(e[0], e[1], e[2]);
        let (t3, t4) = (self.value[e[2]][2], self.value[e[3]][2]);
        let (p, q) = (d124 * t3, d123 * t4);
        let underflow =
            |x: f64, a: f64, b: f64| x.abs() < f64::MIN_POSITIVE && a != 0.0 && b != 0.0;
        if underflow(p, d124, t3) || underflow(q, d123, t4) {
            return None;
        }
        let m = m124 * self.magnitude[e[2]][2] + m123 * self.magnitude[e[3]][2];
        filter::sign_if_certified(p - q, m, filter::threshold(ABOUT_TURN_ROUNDINGS))
    }
}

/// The primitive wrench of an edge about the coordinate origin, exactly.
pub fn exact_wrench(edge: ConeEdge<'_>) -> [Dyadic; 3] {
    wrench::<Dyadic>(edge)
}

/// `det[a; b; c]` of exact 3-vectors.
pub fn exact_det3(a: &[Dyadic; 3], b: &[Dyadic; 3], c: &[Dyadic; 3]) -> Dyadic {
    det3(a, b, c)
}

/// The cross product `a x b` of exact 3-vectors.
pub fn exact_cross3(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> [Dyadic; 3] {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

/// `f64` approximation of the moment about `origin`, for display.
pub fn approximate_moment(edge: ConeEdge<'_>, origin: Point) -> f64 {
    moment::<Bounded>(edge, origin).value()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::contact::{Contact, Friction};

    pub(crate) fn cone(x: f64, y: f64, nx: f64, ny: f64, mu: f64) -> FrictionCone {
        FrictionCone::new(
            Contact::new([x, y], [nx, ny]).unwrap(),
            Friction::new(mu).unwrap(),
        )
    }

    #[test]
    fn moment_is_exact_where_float_cancels() {
        // c = (1e-30 + 1, 1), n = (1, 1), mu = 0: tau = cx - cy = 1e-30-ish, but
        // 1 + 1e-30 rounds to 1 in f64: the f64 input is exactly (1, 1), tau exactly 0.
        let k = cone(1.0 + 1e-30, 1.0, 1.0, 1.0, 0.0);
        let e = ConeEdge {
            cone: &k,
            side: Side::Plus,
        };
        assert_eq!(moment_sign(e, Point::ORIGIN), Sign::Zero);
        // The next float above 1 gives a positive moment of 2^-52, certified.
        let k = cone(1.0 + f64::EPSILON, 1.0, 1.0, 1.0, 0.0);
        let e = ConeEdge {
            cone: &k,
            side: Side::Plus,
        };
        assert_eq!(moment_sign(e, Point::ORIGIN), Sign::Positive);
    }

    #[test]
    fn subnormal_and_huge_inputs_take_the_wide_filter_or_big_integers() {
        let moment_of = |k: &FrictionCone| {
            let before = exact_evaluations();
            let e = ConeEdge {
                cone: k,
                side: Side::Plus,
            };
            let s = moment_sign(e, Point::ORIGIN);
            assert_eq!(s, moment::<Dyadic>(e, Point::ORIGIN).sign());
            (s, exact_evaluations() - before)
        };
        // The largest subnormal (52 significant bits) times 1e300: out of the plain
        // filter's range and rounded, but one well-scaled product for the wide filter.
        let k = cone(f64::from_bits(0x000f_ffff_ffff_ffff), 0.0, 0.0, 1e300, 0.0);
        assert_eq!(moment_of(&k), (Sign::Positive, 0));
        // 5e-324 * 1e300 does not round at all.
        assert_eq!(
            moment_of(&cone(5e-324, 0.0, 0.0, 1e300, 0.0)),
            (Sign::Positive, 0)
        );
        // (1 + 2^-52)(1 - 2^-52) 2^-600 - 2^-600 = -2^-704: the wide filter's one
        // coefficient cancels and rounds, so only big integers can say.
        let (a, b) = (1.0 + f64::EPSILON, 1.0 - f64::EPSILON);
        let k = cone(a * 2f64.powi(-600), 2f64.powi(-600), 1.0, b, 0.0);
        assert_eq!(moment_of(&k), (Sign::Negative, 1));
    }

    #[test]
    fn hand_written_filters_use_the_generic_polynomials_rounding_counts() {
        let k = cone(1.5, -2.0, 0.3, 1.0, 0.7);
        let e = |side| ConeEdge { cone: &k, side };
        let (p, m) = (e(Side::Plus), e(Side::Minus));
        assert_eq!(wrench::<Bounded>(p)[2].roundings(), MOMENT_ROUNDINGS);
        let o = Point::new(0.25, 3.0);
        assert_eq!(moment::<Bounded>(p, o).roundings(), MOMENT_ABOUT_ROUNDINGS);
        assert_eq!(wrench_det::<Bounded>(p, m, p).roundings(), DET_ROUNDINGS);
        assert_eq!(
            dual_turn_numerator::<Bounded>([p, m, p, m], o).roundings(),
            ABOUT_TURN_ROUNDINGS
        );
        assert_eq!(
            det3(
                &wrench_about::<Bounded>(p, o),
                &wrench_about(m, o),
                &wrench_about(p, o)
            )
            .roundings(),
            ABOUT_DET_ROUNDINGS
        );
        assert_eq!(
            dual_coordinate_difference::<Bounded>(p, m, o, Axis::X).roundings(),
            9
        );
    }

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

    /// `wrench_orientation` factors paired determinants and moves the origin to a contact;
    /// the cofactor expansion about the coordinate origin, in big integers, is the
    /// reference.
    #[test]
    fn orientation_agrees_with_the_cofactor_determinant() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
        let mut signs = [0usize; 3];
        for round in 0..3000 {
            // Integer grids make edges pass through contacts often; far-off coincident
            // contacts (the data set's `scale` class) make whole determinants vanish.
            let grid = round % 3 == 0;
            let mut r = |s: f64| {
                let x: f64 = rng.random_range(-3.0..3.0);
                if grid {
                    x.round() * s
                } else {
                    x * s
                }
            };
            let mu = [0.0, 0.5, 2f64.powi(-1070), 1.25][round % 4];
            let far = if round % 3 == 1 { 1e158 } else { 1.0 };
            let (x, y) = (r(far), r(far));
            let cones = [
                cone(x, y, r(1.0) + 7.0, r(1.0), mu),
                cone(r(1.0), r(1.0), r(1.0), r(1.0) + 7.0, mu),
                cone(x, y, r(1e-150), r(1e-150) - 4e-150, 0.25),
            ];
            let edges = [0, 1, 2].map(|k| {
                Side::BOTH.map(|side| ConeEdge {
                    cone: &cones[k],
                    side,
                })
            });
            let e = |i: usize| edges[i / 2][i % 2];
            for order in [
                [0, 1, 2],
                [1, 0, 3],
                [2, 0, 1],
                [0, 3, 1],
                [1, 1, 2],
                [0, 0, 0],
                [0, 2, 4],
                [5, 1, 3],
                [4, 0, 5],
            ] {
                let [a, b, c] = order.map(e);
                let exact = wrench_det::<Dyadic>(a, b, c).sign();
                assert_eq!(wrench_orientation(a, b, c), exact, "{cones:?} {order:?}");
                signs[exact as usize] += 1;
            }
        }
        assert!(signs.iter().all(|&n| n > 2000), "{signs:?}");
    }

    #[test]
    fn triple_bits_number_the_twenty_triples_once() {
        let mut seen = 0u32;
        for i in 0..6 {
            for j in i + 1..6 {
                for k in j + 1..6 {
                    let b = triple_bit(i, j, k);
                    assert!(b < 20 && seen & (1 << b) == 0);
                    seen |= 1 << b;
                }
            }
        }
        assert_eq!(seen, (1 << 20) - 1);
        assert_eq!((triple_bit(0, 2, 4), triple_bit(1, 3, 5)), (0, 7));
    }

    #[test]
    fn all_twenty_det_signs_agree_with_the_exact_predicate() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let mut certified = 0;
        for _ in 0..2000 {
            let mut r = || rng.random_range(-3.0..3.0);
            let cones = [(); 3].map(|_| cone(r(), r(), r(), r(), r().abs()));
            let Some(mask) = three_finger_det_signs(&cones) else {
                continue;
            };
            certified += 1;
            assert_signs_are_exact(&cones, mask);
        }
        assert!(certified > 1800, "{certified}");
    }

    /// The kernel's quick range test is [`usable_as_given`] without zeros, on values at
    /// and beside the range's ends.
    #[test]
    fn the_quick_range_test_is_the_full_one_without_zeros() {
        use rand::{Rng, SeedableRng};
        let (lo, hi) = (filter::LEAF_MIN, filter::LEAF_BOUND);
        let values = [
            0.0,
            -0.0,
            lo,
            -lo,
            lo.next_down(),
            hi.next_down(),
            -hi.next_down(),
            hi,
            1.0,
            -3.5,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
        ];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let (mut quick, mut full_only) = (0, 0);
        for _ in 0..20_000 {
            let mut raw = [[1.0; 5]; 3];
            // Mostly ordinary values, so that every outcome occurs.
            for v in raw.iter_mut().flatten() {
                if rng.random_range(0..8) == 0 {
                    *v = values[rng.random_range(0..values.len())];
                }
            }
            let no_zero = raw.iter().flatten().all(|&v| v != 0.0);
            let full = usable_as_given(&raw);
            assert_eq!(all_nonzero_in_range(&raw), full && no_zero, "{raw:?}");
            quick += usize::from(full && no_zero);
            full_only += usize::from(full && !no_zero);
        }
        assert!(quick > 1000 && full_only > 1000, "{quick} {full_only}");
    }

    /// The kernel's shared bound for the twelve paired determinants, where it matters:
    /// a contact placed just off the line of another contact's edge, so that the moment
    /// of that edge about it is small, from far above the bound to far below it. Every
    /// sign the kernel certifies must be exact, and the offsets must reach both sides of
    /// the bound (signs certified and grasps declined).
    #[test]
    fn paired_signs_near_the_shared_bound_are_exact_or_declined() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(10);
        let (mut certified, mut declined) = (0, 0);
        for _ in 0..3000 {
            let cones = grasp_near_an_edge_line(&mut rng, 20..70);
            match three_finger_det_signs(&cones) {
                Some(mask) => {
                    certified += 1;
                    assert_signs_are_exact(&cones, mask);
                }
                None => declined += 1,
            }
        }
        assert!(certified > 300 && declined > 300, "{certified} {declined}");
    }

    /// A random grasp whose second contact lies `2^-k` (`k` drawn from `exponents`) off
    /// the line of the first contact's edge `n + mu n'`, so that the moment of that edge
    /// about it is small.
    pub(crate) fn grasp_near_an_edge_line(
        rng: &mut impl rand::Rng,
        exponents: std::ops::Range<i32>,
    ) -> [FrictionCone; 3] {
        let offset = 2f64.powi(-rng.random_range(exponents));
        let mut r = || -> f64 { rng.random_range(-3.0..3.0) };
        let (x, y, nx, ny, mu) = (r(), r(), r(), r(), r().abs() + 0.01);
        let (ex, ey) = (nx - mu * ny, ny + mu * nx);
        let t = r();
        let near = cone(
            x + t * ex - offset * ey,
            y + t * ey + offset * ex,
            r(),
            r(),
            0.5,
        );
        [cone(x, y, nx, ny, mu), near, cone(r(), r(), r(), r(), 0.5)]
    }

    /// Each of the twenty bits of a kernel's `mask` (see [`triple_bit`]) against the exact
    /// predicate: set exactly when the determinant is positive, and none of them zero.
    pub(crate) fn assert_signs_are_exact(cones: &[FrictionCone; 3], mask: u32) {
        for i in 0..6 {
            for j in i + 1..6 {
                for k in j + 1..6 {
                    let e = |x: usize| ConeEdge {
                        cone: &cones[x / 2],
                        side: Side::BOTH[x % 2],
                    };
                    let exact = wrench_orientation(e(i), e(j), e(k));
                    let bit = mask & (1 << triple_bit(i, j, k)) != 0;
                    let sign = if bit { Sign::Positive } else { Sign::Negative };
                    assert_eq!(exact, sign, "triple {i} {j} {k}: {cones:?}");
                }
            }
        }
    }

    #[test]
    fn cancelled_zeros_on_integer_grids_need_no_big_integers() {
        // Two edges through (1, 2) and (2, 4) along (1, 2): both lines pass through the
        // origin, a zero the error bound cannot certify (1 * 2 - 2 * 1 cancels).
        let k = cone(1.0, 2.0, 1.0, 2.0, 0.0);
        let e = ConeEdge {
            cone: &k,
            side: Side::Plus,
        };
        let before = exact_evaluations();
        assert_eq!(moment_sign(e, Point::ORIGIN), Sign::Zero);
        assert_eq!(exact_evaluations(), before);
    }
}
