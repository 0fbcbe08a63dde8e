//! The public predicates, each the sign of one polynomial of [`super::polynomials`],
//! decided in stages that stop at the first one that can prove it (the module docs of
//! [`super`]).

use super::filter::Bounded;
use super::polynomials::{
    dual_coordinate_difference, dual_turn_numerator, edge_cross, edge_cross_direction, moment,
    wrench_det_about_first,
};
use super::vocabulary::{Axis, ConeEdge, Sign};
use crate::contact::{Point, Side};
use std::cell::Cell;

thread_local! {
    pub(super) static EXACT_EVALUATIONS: Cell<u64> = const { Cell::new(0) };
    pub(super) static FILTER_MISSES: Cell<u64> = const { Cell::new(0) };
    /// Which wide filter to try first (see `exact_sign!`).
    pub(super) static UNROUNDED_FIRST: Cell<bool> = const { Cell::new(false) };
    /// Which stage for inputs in range to try first (see `exact_sign!`).
    pub(super) static DOUBLE_FIRST: Cell<bool> = const { Cell::new(false) };
}

/// Two exact stages, either of which may decline: `first` unless `second_first` says the
/// second decided last on this thread, then the other when the one tried declines, the
/// flag remembering which decided. Either order is exact; the order saves the stage that
/// would decline (see `exact_sign!`).
#[inline(always)]
pub(super) fn in_the_order_that_decided_last(
    second_first: &'static std::thread::LocalKey<Cell<bool>>,
    first: impl FnOnce() -> Option<Sign>,
    second: impl FnOnce() -> Option<Sign>,
) -> Option<Sign> {
    if second_first.with(Cell::get) {
        second().or_else(|| {
            let s = first();
            second_first.with(|c| c.set(s.is_none()));
            s
        })
    } else {
        first().or_else(|| {
            let s = second();
            second_first.with(|c| c.set(s.is_some()));
            s
        })
    }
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
/// the filter's range, the same two filters by powers of `2^128` (the `by_powers` module); big
/// integers last.
macro_rules! exact_sign {
    ($poly:ident ( $($arg:expr),* )) => {{
        let filtered = $poly::<$crate::predicates::filter::Bounded>($($arg),*);
        match filtered.certified_sign() {
            Some(s) => s,
            None => {
                $crate::predicates::signs::FILTER_MISSES.with(|c| c.set(c.get() + 1));
                let decided = if filtered.is_poisoned() {
                    // Whichever of the two decided last on this thread goes first: the
                    // signs of one grasp tend to be alike (all cancelled zeros on integer
                    // contacts, all plain signs on others), and either order is exact.
                    let bounded = || $poly::<$crate::predicates::by_powers::ByPowers<$crate::predicates::filter::Bounded>>($($arg),*).sign();
                    let unrounded = || $poly::<$crate::predicates::by_powers::ByPowers<$crate::predicates::filter::Unrounded>>($($arg),*).sign();
                    $crate::predicates::signs::in_the_order_that_decided_last(
                        &$crate::predicates::signs::UNROUNDED_FIRST,
                        bounded,
                        unrounded,
                    )
                } else {
                    // The same idea for the two stages of inputs in range: the check that
                    // nothing rounded decides the zeros of integer contacts, the
                    // double-double stage the near-zero signs of float ones (a grasp near
                    // a change of verdict, as minimal friction asks about); whichever
                    // decided last goes first, and either order is exact.
                    let unrounded = || $poly::<$crate::predicates::filter::Unrounded>($($arg),*).exact_sign();
                    let double = || $poly::<$crate::predicates::double::DoubleDouble>($($arg),*).certified_sign();
                    $crate::predicates::signs::in_the_order_that_decided_last(
                        &$crate::predicates::signs::DOUBLE_FIRST,
                        unrounded,
                        double,
                    )
                };
                decided.unwrap_or_else(|| {
                    $crate::predicates::signs::EXACT_EVALUATIONS.with(|c| c.set(c.get() + 1));
                    $poly::<$crate::predicates::Dyadic>($($arg),*).sign()
                })
            }
        }
    }};
}
pub(super) use exact_sign;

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

/// [`wrench_orientation`] for a determinant the caller expects to be tiny (one the
/// kernel's filter could not certify, at a change of verdict): the double-double stage
/// first, which decides such signs of float contacts where the `f64` filter cannot, then
/// the stages in their usual order. The double-double stage is sound on any finite
/// inputs (it declines out of its range), so the order changes the cost, never the sign.
///
/// With the sign, the double-double value when that stage decided it: an estimate of the
/// determinant good to about 106 bits of its terms, certified by nothing, for a caller
/// that wants to know how far from its zero the inputs are (minimal friction's search).
pub(crate) fn wrench_orientation_of_a_small_determinant(
    a: ConeEdge<'_>,
    b: ConeEdge<'_>,
    c: ConeEdge<'_>,
) -> (Sign, Option<f64>) {
    let paired = a.cone == b.cone || b.cone == c.cone || a.cone == c.cone;
    if !paired {
        let double = wrench_det_about_first::<super::double::DoubleDouble>(a, b, c);
        if let Some(sign) = double.certified_sign() {
            return (sign, Some(double.approximation()));
        }
    }
    (wrench_orientation(a, b, c), None)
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

/// `f64` approximation of the moment about `origin`, for display.
pub fn approximate_moment(edge: ConeEdge<'_>, origin: Point) -> f64 {
    moment::<Bounded>(edge, origin).value()
}
