//! The dual plane of the paper (Section III): lines become points, cones become segments.
//!
//! A line `a x + b y = 1` has the dual point `(a, b)` (Definition 4). The line of action of
//! a force `f` through `c` misses the reference origin `o` exactly when its moment
//! `tau = (c - o) x f` is nonzero, and then its dual point is `(fy, -fx) / tau`, with the
//! *sign of moment* `sign(tau)` attached. Homogeneously the dual point is `(fy, -fx, tau)`:
//! the wrench `(fx, fy, tau)` with its force part turned by -90 degrees, so the dual plane
//! is wrench space seen from its origin (notes, section 3). That is why every predicate on
//! dual points is a sign of a polynomial in the inputs, and why the dual points are only
//! ever rounded for display here.

use crate::contact::{FrictionCone, Point, Side};
use crate::predicates::{self, ConeEdge, Sign};

/// Definition 4: the dual point of the line of action of one cone edge, with its sign of
/// moment about the reference origin.
///
/// ```
/// use forceclosure::{dual::DualPoint, predicates::Sign, Contact, Friction, FrictionCone, Point, Side};
/// // The vertical line x = 1 carrying an upward force: dual point (1, 0), counter-clockwise.
/// let cone = FrictionCone::new(Contact::new([1.0, 0.0], [0.0, 1.0])?, Friction::new(0.0)?);
/// let d = DualPoint::of_edge(&cone, 0, Side::Plus, Point::ORIGIN);
/// assert_eq!(d.sign, Sign::Positive);
/// assert_eq!(d.coordinates, Some(Point::new(1.0, 0.0)));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualPoint {
    /// The 0-based contact the edge belongs to.
    pub contact: usize,
    /// Which edge of its friction cone.
    pub side: Side,
    /// The exact sign of moment about the reference origin.
    pub sign: Sign,
    /// `(a, b)` rounded to `f64` for display; `None` when the line passes through the
    /// origin (sign [`Sign::Zero`]) and has no dual point.
    pub coordinates: Option<Point>,
}

impl DualPoint {
    /// The dual point of edge `side` of `cone` (contact number `contact`, 0-based) about
    /// `origin`.
    pub fn of_edge(cone: &FrictionCone, contact: usize, side: Side, origin: Point) -> DualPoint {
        let edge = ConeEdge { cone, side };
        let sign = predicates::moment_sign(edge, origin);
        DualPoint {
            contact,
            side,
            sign,
            coordinates: (sign != Sign::Zero).then(|| {
                let e = cone.approximate_edge(side);
                let tau = predicates::approximate_moment(edge, origin);
                Point::new(e.y / tau, -e.x / tau)
            }),
        }
    }

    /// A short label such as `"2+"` (1-based contact number and edge).
    pub fn label(&self) -> String {
        format!("{}{}", self.contact + 1, self.side.symbol())
    }
}

/// Lemma 2: a double-sided cone that does not contain the origin is a segment of the dual
/// plane, between the dual points of its two boundary lines, all of one sign of moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualSegment {
    /// The 0-based contact.
    pub contact: usize,
    /// The endpoints: the duals of the `e+` and `e-` lines.
    pub ends: [DualPoint; 2],
    /// The common sign of moment of every force in the cone.
    pub sign: Sign,
}

impl DualSegment {
    /// Lemma 2 applied to contact `contact`: the dual segment, or `None` when the closed
    /// double-sided cone contains `origin` (the two edge moments are not of one strict sign;
    /// Section V's case).
    pub fn of_cone(cone: &FrictionCone, contact: usize, origin: Point) -> Option<DualSegment> {
        let ends = Side::BOTH.map(|s| DualPoint::of_edge(cone, contact, s, origin));
        (ends[0].sign == ends[1].sign && ends[0].sign != Sign::Zero).then_some(DualSegment {
            contact,
            ends,
            sign: ends[0].sign,
        })
    }
}

/// Section V's containment test made exact: the closed double-sided friction cone at the
/// contact contains `origin` iff the moments of its two edges about `origin` are not of one
/// strict sign (`tau+ * tau- <= 0`).
///
/// The paper compares the half-angle with the angle between the cone axis and the line to
/// the apex; for edges `e-`, `e+` that comparison is the pair of orientation tests
/// `e- x (o - c) >= 0` and `(o - c) x e+ >= 0` up to a common sign, which are
/// `tau-` and `-tau+`. Degree 3.
///
/// ```
/// use forceclosure::{dual::double_cone_contains, Contact, Friction, FrictionCone, Point};
/// let cone = FrictionCone::new(Contact::new([0.0, -1.0], [0.0, 1.0])?, Friction::new(0.1)?);
/// assert!(double_cone_contains(&cone, Point::ORIGIN)); // the axis passes through it
/// assert!(!double_cone_contains(&cone, Point::new(5.0, 0.0)));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn double_cone_contains(cone: &FrictionCone, origin: Point) -> bool {
    let plus = predicates::moment_sign(
        ConeEdge {
            cone,
            side: Side::Plus,
        },
        origin,
    );
    let minus = predicates::moment_sign(
        ConeEdge {
            cone,
            side: Side::Minus,
        },
        origin,
    );
    plus.times(minus) != Sign::Positive
}
