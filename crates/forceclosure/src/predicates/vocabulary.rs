//! The shared vocabulary of the predicates: the [`Sign`] every predicate answers, the
//! [`ConeEdge`] and [`EdgeId`] it asks about, the dual plane's [`Axis`], and the [`Ring`]
//! the polynomials are written in.

use crate::contact::{FrictionCone, Side};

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

impl<'a> ConeEdge<'a> {
    /// Edge `side` of `cone`.
    pub fn new(cone: &'a FrictionCone, side: Side) -> ConeEdge<'a> {
        ConeEdge { cone, side }
    }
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
    /// `self + o`, free to reuse `self`'s storage (the big integers' sums in place).
    fn add_owned(self, o: &Self) -> Self {
        self.add(o)
    }
    /// `self - o`, free to reuse `self`'s storage.
    fn sub_owned(self, o: &Self) -> Self {
        self.sub(o)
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

/// The number of a cone edge among the `2d` edges of a grasp: `e+` of contact `c` is
/// `2c`, its `e-` is `2c + 1`. The order of the dual points, the wrenches and the
/// equilibrium weights everywhere in the library.
///
/// ```
/// use forceclosure::{predicates::EdgeId, Side};
/// let e = EdgeId::new(2, Side::Minus);
/// assert_eq!((e.index(), e.contact(), e.side()), (5, 2, Side::Minus));
/// assert_eq!(EdgeId::from_index(4), EdgeId::new(2, Side::Plus));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct EdgeId(usize);

impl EdgeId {
    /// Edge `side` of contact `contact` (0-based).
    #[inline]
    pub const fn new(contact: usize, side: Side) -> EdgeId {
        EdgeId(2 * contact + side as usize)
    }

    /// The edge with this position in the `e+`, `e-` per contact order.
    #[inline]
    pub const fn from_index(index: usize) -> EdgeId {
        EdgeId(index)
    }

    /// The position in the `e+`, `e-` per contact order.
    #[inline]
    pub const fn index(self) -> usize {
        self.0
    }

    /// The contact (0-based) whose cone this edge bounds.
    #[inline]
    pub const fn contact(self) -> usize {
        self.0 / 2
    }

    /// Which of the cone's two edges.
    #[inline]
    pub const fn side(self) -> Side {
        Side::BOTH[self.0 % 2]
    }

    /// The edge itself, of the cone it numbers in `cones`.
    #[inline]
    pub fn of(self, cones: &[FrictionCone]) -> ConeEdge<'_> {
        ConeEdge::new(&cones[self.contact()], self.side())
    }
}
