//! Contacts on polygon edges, in exact parametric form: the point `a + s (b - a)` and the
//! inward normal `perp(b - a)` of a counter-clockwise polygon's edge from `a` to `b`, both
//! as exact reals of the `f64` inputs, never rounded.
//!
//! Along an edge both cone edges satisfy `t x e = |t|^2` (`t = b - a`), so each primitive
//! wrench slides along the torque axis as `s` moves: `w(s) = w(0) + s |t|^2 (0, 0, 1)`
//! (`docs/planning-notes.md`, section 1). The force-closure test on such contacts is in
//! [`crate::synthesis`]; its signs are the parametric predicates of
//! [`crate::predicates::on_edges`].

use crate::contact::{Friction, Point};
use crate::error::{validate_finite, Field, InputError, Location};

/// A fingertip contact at parameter `s` of the edge from `start` to `end`, with friction.
///
/// The edge's inward normal is `perp(end - start)`, inward for a counter-clockwise polygon.
///
/// ```
/// use forceclosure::{EdgeContact, Friction};
/// let c = EdgeContact::new([0.0, 0.0], [2.0, 0.0], 0.25, Friction::new(0.5)?)?;
/// assert_eq!((c.start().x, c.end().x, c.parameter(), c.mu()), (0.0, 2.0, 0.25, 0.5));
/// assert!(EdgeContact::new([1.0, 1.0], [1.0, 1.0], 0.5, Friction::new(0.5)?).is_err());
/// # Ok::<(), forceclosure::InputError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeContact {
    start: Point,
    end: Point,
    s: f64,
    mu: f64,
}

impl EdgeContact {
    /// The contact at parameter `s` (any `f64` in `[0, 1]`: every `f64` is a dyadic
    /// rational) of the edge from `start` to `end`.
    ///
    /// # Errors
    /// A non-finite coordinate or parameter, a parameter outside `[0, 1]`, or an edge
    /// whose ends coincide; the contact number is `None` (callers fill it in with
    /// [`InputError::for_contact`]).
    pub fn new(
        start: impl Into<Point>,
        end: impl Into<Point>,
        s: f64,
        friction: Friction,
    ) -> Result<EdgeContact, InputError> {
        let (a, b) = (start.into(), end.into());
        let at = |field| Location {
            contact: None,
            field,
        };
        validate_finite(a.x, at(Field::EdgeStartX))?;
        validate_finite(a.y, at(Field::EdgeStartY))?;
        validate_finite(b.x, at(Field::EdgeEndX))?;
        validate_finite(b.y, at(Field::EdgeEndY))?;
        validate_finite(s, at(Field::EdgeParameter))?;
        if !(0.0..=1.0).contains(&s) {
            return Err(InputError::ParameterOutOfRange {
                at: at(Field::EdgeParameter),
                value: s,
            });
        }
        if a == b {
            return Err(InputError::DegenerateEdge { contact: None });
        }
        Ok(EdgeContact {
            start: a,
            end: b,
            s,
            mu: friction.mu(),
        })
    }

    /// The same edge and friction at another parameter, which the caller guarantees lies
    /// in `[0, 1]`.
    pub(crate) fn at(self, s: f64) -> EdgeContact {
        debug_assert!((0.0..=1.0).contains(&s));
        EdgeContact { s, ..self }
    }

    /// The start `a` of the edge.
    pub fn start(&self) -> Point {
        self.start
    }

    /// The end `b` of the edge.
    pub fn end(&self) -> Point {
        self.end
    }

    /// The parameter `s`: the contact is at `a + s (b - a)`.
    pub fn parameter(&self) -> f64 {
        self.s
    }

    /// The friction coefficient.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// The contact point `a + s (b - a)` rounded to `f64`, for display (the predicates use
    /// the exact point). Finite for every edge: computed as `(1 - s) a + s b`.
    pub fn approximate_point(&self) -> Point {
        approximate_point(self.start, self.end, self.s)
    }
}

/// `a + s (b - a)` for `s` in `[0, 1]`, rounded, as `(1 - s) a + s b`: finite whenever `a`
/// and `b` are, even when `b - a` overflows.
pub(crate) fn approximate_point(a: Point, b: Point, s: f64) -> Point {
    Point::new((1.0 - s) * a.x + s * b.x, (1.0 - s) * a.y + s * b.y)
}

/// `k |b - a|` for `k` in `[0, 1]`, rounded, without overflow when `b - a` overflows but
/// the result does not.
pub(crate) fn scaled_length(k: f64, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if dx.is_finite() && dy.is_finite() {
        k * crate::portable::hypot(dx, dy)
    } else {
        // A quarter: each difference is then at most MAX / 2 and their hypotenuse finite.
        4.0 * (k * crate::portable::hypot(b.x / 4.0 - a.x / 4.0, b.y / 4.0 - a.y / 4.0))
    }
}

/// A direction of `b - a`, rounded, finite and nonzero for distinct finite `a`, `b` (halved
/// when the difference overflows).
pub(crate) fn approximate_direction(a: Point, b: Point) -> [f64; 2] {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if dx.is_finite() && dy.is_finite() {
        [dx, dy]
    } else {
        [b.x / 2.0 - a.x / 2.0, b.y / 2.0 - a.y / 2.0]
    }
}

#[cfg(test)]
mod overflow_tests {
    use super::*;

    /// Edges longer than `f64::MAX` between finite vertices: points, lengths and
    /// directions stay finite where the true values are.
    #[test]
    fn rounded_geometry_of_huge_edges_is_finite() {
        let (a, b) = (Point::new(1.7e308, -1.7e308), Point::new(0.0, 1.7e308));
        let small = (Point::new(1.7, -1.7), Point::new(0.0, 1.7));
        let k = 0.296875;
        let huge = scaled_length(k, a, b);
        let expected = scaled_length(k, small.0, small.1) * 1e308;
        assert!((huge / expected - 1.0).abs() < 1e-12, "{huge} {expected}");
        assert_eq!(scaled_length(1.0, a, b), f64::INFINITY);
        let p = approximate_point(a, b, 0.5);
        assert_eq!((p.x, p.y), (0.85e308, 0.0));
        let [dx, dy] = approximate_direction(a, b);
        assert!(dx.is_finite() && dy.is_finite() && dx < 0.0 && dy > 0.0);
    }
}
