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
    /// the exact point).
    pub fn approximate_point(&self) -> Point {
        let (a, b, s) = (self.start, self.end, self.s);
        Point::new(a.x + s * (b.x - a.x), a.y + s * (b.y - a.y))
    }
}
