//! Verdicts that explain themselves: [`analyze`] and its parts.

use crate::closure::{self, Decision, DualConfiguration};
use crate::contact::{FrictionCone, Grasp, Point, Side};
use crate::dual::{DualPoint, DualSegment};
use crate::origin::{self, SectionV};
use crate::predicates::{Dyadic, EdgeId, Sign};
use crate::three_fingers;

/// How the verdict was reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Method {
    /// Lemma 2 held at the reference origin (no double-sided cone contains it), and
    /// Proposition 3 decided on the three dual segments.
    Proposition3,
    /// Some cone contains every usable origin Section V could offer, so the generalisation
    /// of the notes (section 5) decided: the edge dual points split by sign of moment.
    SignSplit,
}

/// Which condition of Proposition 3 (or its generalisation) held or failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Condition {
    /// (a) and (b) hold: the relative interiors of the two hulls meet.
    Holds,
    /// (a) fails: every dual point has this sign of moment, so every contact wrench turns
    /// the same way about the reference origin.
    AllSameSign(Sign),
    /// Every dual point lies on one line: the primitive wrenches span at most a plane.
    Collinear,
    /// (b) fails: the line through these two dual points (contact 0-based, edge) has the
    /// positive points on one closed side and the negative points on the other.
    Separated {
        /// The two dual points spanning the separating line.
        through: [(usize, Side); 2],
    },
}

/// A strictly positive combination of the primitive edge wrenches that sums to zero: the
/// certificate of force closure.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    exact: Vec<Dyadic>,
    spanning: [EdgeId; 3],
    /// The weights `lambda_k > 0` of the edges (`e+`, `e-` per contact), rounded, for
    /// display. Their scale is arbitrary.
    pub weights: Vec<f64>,
    /// Per contact, the force `lambda+ e+ + lambda- e-`, rounded: strictly inside its
    /// friction cone when `mu > 0`.
    pub forces: Vec<Point>,
    /// Where the lines of action of the three forces meet (they are concurrent or all
    /// parallel, since the forces balance); `None` if parallel or not three contacts.
    pub meeting_point: Option<Point>,
    /// The dual-plane point where the relative interiors meet: the dual point of the last
    /// force whose line misses the reference origin, rounded.
    pub dual_point: Option<Point>,
}

impl Equilibrium {
    /// The exact weights, in the order of [`Equilibrium::weights`].
    pub fn exact_weights(&self) -> &[Dyadic] {
        &self.exact
    }

    /// Three edges whose primitive wrenches have a nonzero determinant: the other half of
    /// the certificate. Balanced strictly positive weights alone only show that the conic
    /// hull of the wrenches is a linear subspace (two opposed frictionless fingers have
    /// them); three independent wrenches in it make that subspace all of `R^3`.
    pub fn spanning_edges(&self) -> [EdgeId; 3] {
        self.spanning
    }
}

/// A wrench `c` with `c . w >= 0` for every primitive wrench `w` (about the coordinate
/// origin): the certificate that the grasp is not force closure. The external wrench `c`
/// cannot be resisted, since contact wrenches can never have a negative component along it.
#[derive(Clone, Debug, PartialEq)]
pub struct UnresistedWrench {
    exact: [Dyadic; 3],
    /// `(fx, fy, torque)`, rounded for display.
    pub wrench: [f64; 3],
}

impl UnresistedWrench {
    /// The exact wrench.
    pub fn exact(&self) -> &[Dyadic; 3] {
        &self.exact
    }
}

/// The certificate behind a verdict.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Witness {
    /// Force closure: a balanced strictly positive combination of edge wrenches.
    Equilibrium(Equilibrium),
    /// Not force closure: an external wrench no contact force can resist.
    Unresisted(UnresistedWrench),
}

/// Why a grasp is, or is not, force closure, in the terms of the paper.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The verdict.
    pub force_closure: bool,
    /// What Section V did about cones containing the coordinate origin.
    pub section_v: SectionV,
    /// The reference origin the dual plane was built about.
    pub origin: Point,
    /// Proposition 3 or its generalisation.
    pub method: Method,
    /// The dual points of the edges about [`Analysis::origin`], `e+` then `e-` per contact.
    pub dual_points: Vec<DualPoint>,
    /// The dual segments of Lemma 2, when it applies at the origin used.
    pub segments: Option<Vec<DualSegment>>,
    /// The condition that decided.
    pub condition: Condition,
    /// The certificate.
    pub witness: Witness,
}

/// Whether a three-finger grasp is force closure, exactly: the one obvious call.
///
/// The conic hull of the six primitive wrenches is all of `R^3`, decided in exact
/// arithmetic on the exact `f64` inputs (floating point filters, big integers decide
/// what it cannot). Uses the sign-split test of the notes (section 5) about the coordinate
/// origin, or about a nearby exact point when an edge line passes through it.
///
/// ```
/// use forceclosure::{is_force_closure, Grasp};
/// // A triangle held at its edge midpoints, normals inward.
/// let g = Grasp::from_values(0.3, [[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, -1.0, -1.0], [-1.0, 1.0, 1.0, -1.0]])?;
/// assert!(is_force_closure(&g));
/// let slippery = Grasp::from_values(0.0, [[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, -1.0, -1.0], [-1.0, 1.0, 1.0, -1.0]])?;
/// assert!(!is_force_closure(&slippery)); // three frictionless fingers never suffice
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn is_force_closure(grasp: &Grasp) -> bool {
    is_force_closure_cones(grasp.cones())
}

/// [`is_force_closure`] for any number of friction cones, each with its own `mu`.
///
/// Three cones take the straight-line three-finger kernel first. Any other number (and
/// three when the kernel's filter cannot certify every sign) runs the sign-split test of
/// the notes (section 5) about an origin on no edge line: the convex hulls of the two
/// signs' dual points by monotone chain, then rotating calipers over their edges, in
/// `O(d log d)` exact predicates. (Finding that origin is `O(d)` when the coordinate origin
/// qualifies, as it does unless an edge line passes through it; each further candidate
/// costs `O(d)` more, and at most `4d` are needed.) Two contacts reduce to Nguyen's
/// condition: the segment between them strictly inside both cones.
///
/// ```
/// use forceclosure::{is_force_closure_cones, Contact, Friction, FrictionCone};
/// let cone = |p: [f64; 2], n: [f64; 2], mu: f64| -> Result<FrictionCone, forceclosure::InputError> {
///     Ok(FrictionCone::new(Contact::new(p, n)?, Friction::new(mu)?))
/// };
/// // A pinch: two opposed fingers along their common normal hold with any friction.
/// let pinch = [cone([-1.0, 0.0], [1.0, 0.0], 0.2)?, cone([1.0, 0.0], [-1.0, 0.0], 0.2)?];
/// assert!(is_force_closure_cones(&pinch));
/// // Four frictionless fingers on a square's sides, off-centre like a pinwheel, hold;
/// // three frictionless fingers never do.
/// let square = [
///     cone([0.5, -1.0], [0.0, 1.0], 0.0)?,
///     cone([-0.5, 1.0], [0.0, -1.0], 0.0)?,
///     cone([-1.0, 0.5], [1.0, 0.0], 0.0)?,
///     cone([1.0, -0.5], [-1.0, 0.0], 0.0)?,
/// ];
/// assert!(is_force_closure_cones(&square));
/// assert!(!is_force_closure_cones(&square[..3]));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn is_force_closure_cones(cones: &[FrictionCone]) -> bool {
    if let Ok(three) = <&[FrictionCone; 3]>::try_from(cones) {
        if let Some(v) = three_fingers::three_fingers_filtered(three) {
            return v;
        }
    }
    exact_sign_split(cones)
}

/// The sign-split test about an origin off every edge line, all signs exact.
pub(crate) fn exact_sign_split(cones: &[FrictionCone]) -> bool {
    // The coordinate origin almost always qualifies, and the moments about it are then
    // the configuration's: compute them once.
    let mut cfg = DualConfiguration::new(cones, Point::ORIGIN);
    if cfg.origin_on_an_edge_line() {
        cfg = DualConfiguration::new(cones, origin::origin_off_edge_lines(cones));
    }
    closure::decide(&mut cfg) == Decision::ForceClosure
}

/// The generalised test about a chosen reference origin, or `None` when `origin` lies on
/// an edge line (some moment is exactly zero, so some edge has no dual point).
///
/// The verdict never depends on the origin (moving it is a unimodular map of wrench
/// space); this entry point exists to check that, and to draw the dual plane about a
/// point of the user's choice.
///
/// ```
/// use forceclosure::{is_force_closure_about, Grasp, Point};
/// let g = Grasp::from_values(0.3, [[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, -1.0, -1.0], [-1.0, 1.0, 1.0, -1.0]])?;
/// assert_eq!(is_force_closure_about(g.cones(), Point::new(7.0, -3.0)), Some(true));
/// // (-0.3, 0) = c1 + e1+ lies on the first contact's e+ edge line.
/// assert_eq!(is_force_closure_about(g.cones(), Point::new(-0.3, 0.0)), None);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn is_force_closure_about(cones: &[FrictionCone], origin: Point) -> Option<bool> {
    if !(origin.x.is_finite() && origin.y.is_finite()) {
        return None;
    }
    let mut cfg = DualConfiguration::new(cones, origin);
    if cfg.origin_on_an_edge_line() {
        return None;
    }
    Some(closure::decide(&mut cfg) == Decision::ForceClosure)
}

/// The verdict with its explanation: the paper's pipeline, step by step.
///
/// 1. Section V: if a closed double-sided cone contains the coordinate origin, move the
///    origin as the paper describes ([`origin::section_v`]).
/// 2. Lemma 2: each cone becomes a dual segment with one sign of moment.
/// 3. Proposition 3, strictly: (a) the signs differ, (b) the hull of the two same-sign
///    segments meets the third segment in the relative interiors.
///
/// When Section V meets its limit (the orientation intervals cover every direction) the
/// generalisation decides instead, about an origin on no edge line. Either way the result
/// carries a witness that can be checked exactly.
///
/// ```
/// use forceclosure::{analyze, analysis::{Condition, Method, Witness}, Grasp};
/// let g = Grasp::from_values(0.3, [[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, -1.0, -1.0], [-1.0, 1.0, 1.0, -1.0]])?;
/// let a = analyze(&g);
/// assert!(a.force_closure);
/// assert_eq!(a.condition, Condition::Holds);
/// let Witness::Equilibrium(eq) = &a.witness else { unreachable!() };
/// assert!(eq.weights.iter().all(|&w| w > 0.0));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn analyze(grasp: &Grasp) -> Analysis {
    analyze_cones(grasp.cones())
}

/// [`analyze`] for any number of friction cones.
pub fn analyze_cones(cones: &[FrictionCone]) -> Analysis {
    let section_v = origin::section_v(cones);
    let (origin, method) = match &section_v {
        SectionV::NotNeeded => (Point::ORIGIN, Method::Proposition3),
        SectionV::Moved { origin, .. } => (*origin, Method::Proposition3),
        _ => (origin::origin_off_edge_lines(cones), Method::SignSplit),
    };
    let mut cfg = DualConfiguration::new(cones, origin);
    let decision = closure::decide(&mut cfg);
    let dual_points: Vec<DualPoint> = cones
        .iter()
        .enumerate()
        .flat_map(|(i, k)| Side::BOTH.map(|s| DualPoint::of_edge(k, i, s, origin)))
        .collect();
    let segments = (method == Method::Proposition3).then(|| {
        cones
            .iter()
            .enumerate()
            .filter_map(|(i, k)| DualSegment::of_cone(k, i, origin))
            .collect()
    });
    let edge_id = |e: usize| {
        let e = EdgeId::from_index(e);
        (e.contact(), e.side())
    };
    let condition = match decision {
        Decision::ForceClosure => Condition::Holds,
        Decision::AllSameSign(s) => Condition::AllSameSign(s),
        Decision::Collinear => Condition::Collinear,
        Decision::Separated { p, q, .. } => Condition::Separated {
            through: [edge_id(p), edge_id(q)],
        },
    };
    let witness = if decision == Decision::ForceClosure {
        // A force-closure decision always has one (the tests check every witness against
        // the reference); the empty fallback would fail that check, never pass it.
        let (exact, spanning) =
            closure::equilibrium_weights(&mut cfg).unwrap_or_else(|| (Vec::new(), [0, 1, 2]));
        Witness::Equilibrium(equilibrium(
            cones,
            exact,
            spanning.map(EdgeId::from_index),
            origin,
        ))
    } else {
        let exact = closure::unresisted_wrench(&mut cfg, decision, origin).unwrap_or([
            Dyadic::ZERO,
            Dyadic::ZERO,
            Dyadic::ZERO,
        ]);
        Witness::Unresisted(UnresistedWrench {
            wrench: [0, 1, 2].map(|i| exact[i].to_f64()),
            exact,
        })
    };
    Analysis {
        force_closure: decision == Decision::ForceClosure,
        section_v,
        origin,
        method,
        dual_points,
        segments,
        condition,
        witness,
    }
}

fn equilibrium(
    cones: &[FrictionCone],
    exact: Vec<Dyadic>,
    spanning: [EdgeId; 3],
    origin: Point,
) -> Equilibrium {
    // Normalise the display weights so the largest is 1; the exact ones keep their scale.
    let raw: Vec<f64> = exact.iter().map(Dyadic::to_f64).collect();
    let top = raw.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    let weights: Vec<f64> = raw
        .iter()
        .map(|w| {
            if top > 0.0 && top.is_finite() {
                w / top
            } else {
                *w
            }
        })
        .collect();
    let forces: Vec<Point> = cones
        .iter()
        .enumerate()
        .map(|(i, k)| {
            let (p, m) = (
                k.approximate_edge(Side::Plus),
                k.approximate_edge(Side::Minus),
            );
            let (a, b) = (
                weights.get(2 * i).copied().unwrap_or(0.0),
                weights.get(2 * i + 1).copied().unwrap_or(0.0),
            );
            Point::new(a * p.x + b * m.x, a * p.y + b * m.y)
        })
        .collect();
    let meeting_point = if cones.len() == 3 {
        let (c1, c2) = (cones[0].contact().point(), cones[1].contact().point());
        let (f1, f2) = (forces[0], forces[1]);
        let den = f1.x * f2.y - f1.y * f2.x;
        let t = ((c2.x - c1.x) * f2.y - (c2.y - c1.y) * f2.x) / den;
        let p = Point::new(c1.x + t * f1.x, c1.y + t * f1.y);
        (den != 0.0 && p.x.is_finite() && p.y.is_finite()).then_some(p)
    } else {
        None
    };
    let dual_point = cones.iter().zip(&forces).rev().find_map(|(k, f)| {
        let c = k.contact().point();
        let tau = (c.x - origin.x) * f.y - (c.y - origin.y) * f.x;
        (tau != 0.0).then(|| Point::new(f.y / tau, -f.x / tau))
    });
    Equilibrium {
        exact,
        spanning,
        weights,
        forces,
        meeting_point,
        dual_point,
    }
}
