//! # forceclosure
//!
//! Exact planar force-closure tests for frictional fingertip grasps, built on the
//! dual-plane method of *Geometric Reformulation of 3-Fingered Force-Closure Condition*.
//!
//! A grasp is **force closure** when its contacts can resist every external wrench: the
//! conic hull of the primitive wrenches `(ex, ey, c x e)` of the friction-cone edges
//! `e = n +- mu perp(n)` is all of `R^3`.
//!
//! ```
//! use forceclosure::{analyze, is_force_closure, Grasp};
//! // mu, then x, y, nx, ny per contact: three fingers on a triangle's edges.
//! let g = Grasp::from_values(0.3, [[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, -1.0, -1.0], [-1.0, 1.0, 1.0, -1.0]])?;
//! assert!(is_force_closure(&g));
//! println!("{:?}", analyze(&g).condition); // Holds
//! # Ok::<(), forceclosure::InputError>(())
//! ```
//!
//! ## The exactness contract
//!
//! Inputs are `f64` values; the verdict is the one exact real arithmetic gives on those
//! exact values. No epsilon or tolerance enters any decision. Every sign is that of a
//! polynomial in the inputs (degree 3 to 10, see [`predicates`]), evaluated in floating
//! point with a proven error bound and, when the bound cannot certify it, in `f64` that
//! proves it did not round or else in exact dyadic arithmetic. Subnormal, huge and exactly degenerate inputs all get exact verdicts.
//! NaN, infinities, zero normals and negative `mu` are rejected by the constructors with an
//! [`InputError`] naming the contact and the field; nothing panics.
//!
//! Force closure is the *strict* (non-marginal) case: a grasp whose only equilibria use
//! forces on cone edges, or whose force lines meet only at a segment endpoint, is not
//! force closure.
//!
//! ## The paper, part by part
//!
//! | paper | here |
//! |---|---|
//! | Definition 4, dual point of a line | [`dual::DualPoint`] |
//! | Lemma 2, a cone as a dual segment | [`dual::DualSegment::of_cone`] |
//! | Lemma 3, concurrent positively spanning forces | [`analysis::Equilibrium`] (the witness is such a triple) |
//! | Proposition 3, the test | [`analyze`], [`analysis::Method::Proposition3`] |
//! | Section IV-C, polygon against segment | [`is_force_closure`]: the signs of the twenty wrench determinants, read line by line, and Proposition 3's four to twelve orientations when the fast kernel declines; for any number of fingers [`is_force_closure_cones`] (monotone-chain hulls and rotating calipers, `O(d log d)`) |
//! | Section V, moving the origin | [`origin::section_v`], [`origin::SectionV`] |
//!
//! Past the paper: cones containing the origin, wide cones (`atan(mu) >= pi/6`), edge
//! lines through the origin, `mu = 0` and every degenerate placement are decided by the
//! sign-split generalisation of the design notes (section 5), which is also what the fast
//! [`is_force_closure`] runs. The `forceclosure-reference` crate is an independent exact
//! brute-force check (Salisbury-Roth) that the tests hold every verdict and witness to.
//!
//! ## Past three fingers
//!
//! * [`is_force_closure_cones`] and [`analyze_cones`] take any number of
//!   [`FrictionCone`]s, each with its own `mu` (the sign-split statement holds for any
//!   number of edge wrenches), decided in `O(d log d)` predicates: monotone-chain hulls of
//!   the two signs' dual points and rotating calipers over their edges.
//! * [`friction::min_friction`]: the infimum of the friction coefficients that give force
//!   closure, as two adjacent `f64` values both checked exactly.
//! * [`quality::quality`]: the Ferrari-Canny epsilon measures (L1 and L-infinity) and the
//!   volume of the L1 wrench hull.
//! * [`batch`]: slices and streams of grasps, in order, optionally on all cores; the
//!   three-finger kernel runs on two grasps at once there (one per vector lane), about a
//!   faster a grasp than one [`is_force_closure`] call at a time (figures in the
//!   repository's `bench/README.md`).
//!
//! ## References
//!
//! * *Geometric Reformulation of 3-Fingered Force-Closure Condition*: Definition 4,
//!   Lemmas 2 and 3, Proposition 3, Section V.
//! * The design notes, `docs/dual-plane-notes.md` in the repository ("the notes" in these
//!   docs): the exact semantics, the sign-split statement and its proof.
//! * J. K. Salisbury and B. Roth, *Kinematic and force analysis of articulated hands*, 1983.
//! * J. R. Shewchuk, *Adaptive Precision Floating-Point Arithmetic and Fast Robust
//!   Geometric Predicates*, 1997; N. J. Higham, *Accuracy and Stability of Numerical
//!   Algorithms*, 2002 (the filter's error bound).
//! * V.-D. Nguyen, *Constructing force-closure grasps*, 1988; J. Ponce and B. Faverjon,
//!   1995; J.-W. Li, H. Liu and H.-G. Cai, 2003.
#![deny(missing_docs)]

pub mod analysis;
pub mod batch;
mod closure;
pub mod contact;
pub mod dual;
pub mod edge_contact;
pub mod error;
pub mod friction;
pub mod origin;
mod portable;
pub mod predicates;
pub mod quality;
#[cfg(feature = "sampling")]
pub mod sampling;
pub mod spatial;
pub mod synthesis;
#[cfg(test)]
mod test_support;
mod three_fingers;

pub use analysis::{
    analyze, analyze_cones, is_force_closure, is_force_closure_about, is_force_closure_cones,
    Analysis, Condition, Method, Witness,
};
pub use contact::{cones_from_values, Contact, Friction, FrictionCone, Grasp, Point, Side};
pub use dual::{DualPoint, DualSegment};
pub use edge_contact::EdgeContact;
pub use error::{validate_finite, Field, InputError, Location};
pub use origin::SectionV;
pub use predicates::{Dyadic, EdgeId, Sign};

/// The README's Rust example, compiled and run as a doctest so that it stays true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
