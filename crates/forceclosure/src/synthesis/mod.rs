//! Grasp synthesis on polygons, exact: which contact positions along given edges hold.
//! The exact test for contacts on edges, the certificate for boxes of edge parameters,
//! whether a tuple of edges holds any grasp ([`feasibility`], with a proof when none
//! does), the widest certified box on a grid ([`optimal_icr`]) or one grown around a seed
//! ([`greedy_icr`]), and exact pavings ([`pave`]); see `docs/planning-notes.md`.
//!
//! # The structure (`docs/planning-notes.md`, sections 1 to 4)
//!
//! Put contact `i` on the edge from `a_i` to `b_i` at parameter `s_i`, with `t_i = b_i -
//! a_i`: point `c_i(s) = a_i + s_i t_i`, inward normal `perp(t_i)`, cone edges
//! `e = perp(t_i) -+ mu_i t_i`. Since `t_i x e = |t_i|^2` for both, the moments are
//! `tau(s) = a_i x e + s_i |t_i|^2`: along an edge the wrenches only slide along the
//! torque axis, and the force directions do not depend on `s`.
//!
//! The wrenches positively span `R^3` unless some `(f, v) != 0` has `f . e + v tau <= 0`
//! for every cone edge. With `v = 0` that says the force directions do not positively span
//! the plane, whatever `s`. With `v > 0` (scaled to 1, `f = (q_y, -q_x)`) it says
//! `(c(s) - q) x e <= 0` for every edge: no force turns counter-clockwise about some point
//! `q`; the set `D` of such `s` is a **down-set**, since each inequality only gets harder as
//! an `s_i` grows, and convex (a projection of a polyhedron in `(s, q)`). With `v < 0` the
//! mirror set `U` is a convex **up-set**. So, on edges whose forces span the plane,
//! `s` is force closure exactly when `s` is in neither `D` nor `U`.
//!
//! `s` is outside `D` exactly when the half-planes `{q : m_k . q >= tau_k(s)}`, `m_k =
//! (e_y, -e_x)`, have no common point; by Farkas' lemma, when some `lambda >= 0` has
//! `sum lambda_k m_k = 0` and `A(s) = sum lambda_k tau_k(s) > 0`, and it suffices to look at
//! the extreme such `lambda`, supported on two antiparallel `m` or on three positively
//! spanning ones (in the plane, every minimal dependency has at most three vectors). The
//! same with `A(s) < 0` puts `s` outside `U`. Those signs are the parametric predicates of
//! [`crate::predicates::on_edges`], exact on the exact contact points.
//!
//! # Boxes
//!
//! For parameters in a box `[l, u]`: some point of the box is in `D` iff `l` is (a
//! down-set), and some point is in `U` iff `u` is. So **every** grasp of the box is force
//! closure iff the grasps at the two corners `l` and `u` are ([`box_is_force_closure`]).
//! The other diagonal proves nothing: its corners can hold while the inside does not (the
//! tests show such a box).

mod gait;
mod outline;
mod plan;
mod polygon;
mod region;
mod search;
mod tuple;

pub use gait::{
    plan_gait, plan_gait_reporting, FingerAt, Gait, GaitError, GaitOptions, GaitStep,
    GAIT_PROGRESS_EVERY, MAX_GAIT_FINGERS,
};
pub use outline::{Outline, OutlineChange};
pub use plan::{
    edge_tuples, finger_friction, friction_count, pave_edges, plan_polygon, plan_top,
    plan_top_reporting, plan_tuple, PlanError, TuplePlan,
};
pub use polygon::{Polygon, PolygonError};
pub use region::{
    classify_box, feasibility, greedy_icr, optimal_icr, pave, BoxClass, Feasibility, Icr, IcrError,
    Impossibility, PavingCell,
};

use crate::edge_contact::EdgeContact;
use tuple::{EdgeTuple, Standing};

/// Whether contacts on polygon edges are force closure, exactly: the force directions
/// positively span the plane, some circuit certifies `A(s) > 0` and some `A(s) < 0` (see
/// the module docs). `O(d^3)` parametric predicates of degree 4 and 8.
///
/// ```
/// use forceclosure::{synthesis::is_force_closure_on_edges, EdgeContact, Friction};
/// let f = Friction::new(0.3)?;
/// // A triangle (0,0), (4,0), (0,4), counter-clockwise, a finger in each edge's middle.
/// let grasp = [
///     EdgeContact::new([0.0, 0.0], [4.0, 0.0], 0.5, f)?,
///     EdgeContact::new([4.0, 0.0], [0.0, 4.0], 0.5, f)?,
///     EdgeContact::new([0.0, 4.0], [0.0, 0.0], 0.5, f)?,
/// ];
/// assert!(is_force_closure_on_edges(&grasp));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn is_force_closure_on_edges(contacts: &[EdgeContact]) -> bool {
    EdgeTuple::new(contacts).standing_of(contacts) == Standing::ForceClosure
}

/// Why a box of edge parameters could not be tested.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum BoxError {
    /// The corners do not have one parameter per contact.
    #[error("the box has {lower} lower and {upper} upper parameters for {contacts} contacts")]
    Dimensions {
        /// How many contacts.
        contacts: usize,
        /// How many lower parameters.
        lower: usize,
        /// How many upper parameters.
        upper: usize,
    },
    /// A corner parameter is not in `[0, 1]`, or a lower one exceeds its upper one.
    #[error("contact {contact}: the parameters must satisfy 0 <= lower <= upper <= 1")]
    Bounds {
        /// The 1-based contact.
        contact: usize,
    },
}

/// Whether **every** grasp with parameters in the box `[lower, upper]` on the edges of
/// `contacts` is force closure, exactly: the grasps at the two corners `lower` and `upper`
/// are (module docs: the non-force-closure sets are a down-set and an up-set). The
/// parameters of `contacts` themselves are ignored.
///
/// # Errors
/// [`BoxError`] when the corners do not match the contacts or are not a box in `[0, 1]^d`.
///
/// ```
/// use forceclosure::{synthesis::box_is_force_closure, EdgeContact, Friction};
/// let f = Friction::new(0.3)?;
/// let edges = [
///     EdgeContact::new([0.0, 0.0], [4.0, 0.0], 0.5, f)?,
///     EdgeContact::new([4.0, 0.0], [0.0, 4.0], 0.5, f)?,
///     EdgeContact::new([0.0, 4.0], [0.0, 0.0], 0.5, f)?,
/// ];
/// assert_eq!(box_is_force_closure(&edges, &[0.45; 3], &[0.55; 3]), Ok(true));
/// // A wider box holds grasps that slip (all three fingers at 0.4, for one).
/// assert_eq!(box_is_force_closure(&edges, &[0.4; 3], &[0.6; 3]), Ok(false));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn box_is_force_closure(
    contacts: &[EdgeContact],
    lower: &[f64],
    upper: &[f64],
) -> Result<bool, BoxError> {
    if lower.len() != contacts.len() || upper.len() != contacts.len() {
        return Err(BoxError::Dimensions {
            contacts: contacts.len(),
            lower: lower.len(),
            upper: upper.len(),
        });
    }
    for (i, (&l, &u)) in lower.iter().zip(upper).enumerate() {
        if !(0.0 <= l && l <= u && u <= 1.0) {
            return Err(BoxError::Bounds { contact: i + 1 });
        }
    }
    let tuple = EdgeTuple::new(contacts);
    Ok(tuple.holds(lower) && tuple.holds(upper))
}
