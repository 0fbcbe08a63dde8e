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
//! grids), then `double::DoubleDouble`, the polynomial in double-double arithmetic with
//! its own error bound (values next to zero but not zero: grasps one `f64` step from a
//! change of verdict), or, if a leaf was out of the filter's range, both of these on the coefficients
//! of powers of `2^128` (the `by_powers` module: tiny friction, far-scaled contacts); last,
//! exact dyadic arithmetic ([`Dyadic`]) on the exact input values. [`filter_misses`] and
//! [`exact_evaluations`] count the second and the last. Rounding the wrenches
//! first and calling an exact orientation predicate on them would *not* be exact on the
//! inputs; evaluating the whole polynomial is.
//!
//! Orientation conventions, fixed here once: `a x b = ax*by - ay*bx`; a positive
//! [`wrench_orientation`] means `det[w_a; w_b; w_c] > 0` with the wrenches as rows.

//!
//! # Layout
//!
//! * `vocabulary`: [`Sign`], [`ConeEdge`], [`EdgeId`], [`Axis`] and the `Ring` the
//!   polynomials are written in;
//! * `polynomials`: each polynomial once, generic over the ring, with the rounding counts
//!   of the hand-written filters beside them;
//! * `signs`: the public predicates and the staged evaluation behind them;
//! * the rings: `filter` (`Bounded`, `Unrounded`, and the pieces the hand-written filters
//!   share), `double` (`DoubleDouble`, about 106 bits with an error bound), `by_powers`
//!   (the first two on coefficients of powers of `2^128`) and `dyadic` ([`Dyadic`], exact);
//! * `edge_signs`: `EdgeSigns`, every sign of one dual plane, filtered once per grasp and
//!   always answered;
//! * `hyperplane`: the side of a point of `R^6` against the hyperplane through six others
//!   (degree 6; the filter, then dyadic), for the spatial quality's convex hull, on rounded
//!   wrenches as that hull's contract says.
//!
//! The three-finger kernel, a filter of its own over all twenty determinants of a grasp,
//! lives with the decision it serves (`three_fingers`).

mod by_powers;
pub(crate) mod double;
mod dyadic;
mod edge_signs;
pub(crate) mod filter;
pub(crate) mod hyperplane;
pub mod on_edges;
pub mod plane;
pub(crate) mod polynomials;
mod signs;
pub(crate) mod spatial;
mod vocabulary;

pub use dyadic::Dyadic;
pub(crate) use dyadic::{cross3, det3, dot3, wrench};
pub(crate) use edge_signs::EdgeSigns;
pub(crate) use signs::wrench_orientation_of_a_small_determinant;
pub use signs::{
    approximate_moment, direction_side, dual_coordinate_order, dual_turn, edge_cross_sign,
    exact_evaluations, filter_misses, moment_sign, wrench_orientation,
};
pub use vocabulary::{Axis, ConeEdge, EdgeId, Sign};

#[cfg(test)]
mod tests;
