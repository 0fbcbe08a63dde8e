//! Contacts, friction coefficients and friction cones: the validated input.
//!
//! A contact is a point `c = (x, y)` on the object and an inward normal `n` of any nonzero
//! length. With a friction coefficient `mu >= 0` the friction cone is spanned by the two
//! *edges* `e+ = n + mu perp(n)` and `e- = n - mu perp(n)`, `perp(n) = (-ny, nx)`. Scaling
//! `n` does not change the cone, so nothing is normalised and nothing is rounded: the
//! predicates see the numbers exactly as given.

use crate::error::{validate_finite, Field, InputError, Location};

/// A point (or a vector) of the plane.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Point {
    /// Abscissa.
    pub x: f64,
    /// Ordinate.
    pub y: f64,
}

impl Point {
    /// The point `(x, y)`.
    pub const fn new(x: f64, y: f64) -> Point {
        Point { x, y }
    }

    /// The origin.
    pub const ORIGIN: Point = Point { x: 0.0, y: 0.0 };
}

impl From<[f64; 2]> for Point {
    fn from([x, y]: [f64; 2]) -> Point {
        Point { x, y }
    }
}

/// A fingertip contact: a point and the inward normal there.
///
/// ```
/// use forceclosure::Contact;
/// let c = Contact::new([1.0, 0.0], [-2.0, 0.0])?; // normals need not be unit length
/// assert_eq!(c.normal().x, -2.0);
/// assert!(Contact::new([0.0, 0.0], [0.0, -0.0]).is_err()); // zero normal
/// # Ok::<(), forceclosure::InputError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    point: Point,
    normal: Point,
}

impl Contact {
    /// A contact at `point` with inward `normal`.
    ///
    /// # Errors
    /// [`InputError::NotANumber`] or [`InputError::Infinite`] for a non-finite number,
    /// [`InputError::ZeroNormal`] when both normal components are zero. The error's
    /// contact number is `None`; [`Grasp::new`] fills it in.
    pub fn new(point: impl Into<Point>, normal: impl Into<Point>) -> Result<Contact, InputError> {
        let (p, n) = (point.into(), normal.into());
        let at = |field| Location {
            contact: None,
            field,
        };
        validate_finite(p.x, at(Field::PointX))?;
        validate_finite(p.y, at(Field::PointY))?;
        validate_finite(n.x, at(Field::NormalX))?;
        validate_finite(n.y, at(Field::NormalY))?;
        if n.x == 0.0 && n.y == 0.0 {
            return Err(InputError::ZeroNormal {
                contact: None,
                nx: n.x,
                ny: n.y,
            });
        }
        Ok(Contact {
            point: p,
            normal: n,
        })
    }

    /// The contact point.
    pub fn point(&self) -> Point {
        self.point
    }

    /// The inward normal, as given (not normalised).
    pub fn normal(&self) -> Point {
        self.normal
    }

    /// The contact at the same point with another normal, which the caller guarantees is
    /// finite and nonzero (a normal of a valid contact turned or negated, say).
    pub(crate) fn with_normal(self, normal: Point) -> Contact {
        Contact {
            point: self.point,
            normal,
        }
    }
}

/// A Coulomb friction coefficient `mu >= 0`, finite. `-0.0` is accepted and means zero.
///
/// ```
/// use forceclosure::Friction;
/// assert_eq!(Friction::new(-0.0)?.mu().to_bits(), 0.0f64.to_bits());
/// assert!(Friction::new(-0.25).is_err());
/// assert!(Friction::new(f64::NAN).is_err());
/// # Ok::<(), forceclosure::InputError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Friction(f64);

impl Friction {
    /// Validates `mu`.
    ///
    /// # Errors
    /// [`InputError::NotANumber`], [`InputError::Infinite`], or
    /// [`InputError::NegativeFriction`] for `mu < 0`.
    #[inline]
    pub fn new(mu: f64) -> Result<Friction, InputError> {
        let at = Location {
            contact: None,
            field: Field::Mu,
        };
        validate_finite(mu, at)?;
        if mu < 0.0 {
            return Err(InputError::NegativeFriction { at, value: mu });
        }
        // Adding +0.0 turns -0.0 into +0.0 and leaves every other value alone.
        Ok(Friction(mu + 0.0))
    }

    /// A coefficient the caller knows to be finite and non-negative.
    pub(crate) fn from_valid(mu: f64) -> Friction {
        debug_assert!(mu.is_finite() && mu >= 0.0);
        Friction(mu + 0.0)
    }

    /// The coefficient.
    pub fn mu(self) -> f64 {
        self.0
    }
}

/// Which boundary edge of a friction cone: `e+ = n + mu perp(n)` (counter-clockwise of the
/// normal) or `e- = n - mu perp(n)` (clockwise of it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Side {
    /// `e+ = n + mu perp(n)`.
    Plus,
    /// `e- = n - mu perp(n)`.
    Minus,
}

impl Side {
    /// Both sides, `Plus` first.
    pub const BOTH: [Side; 2] = [Side::Plus, Side::Minus];

    /// `"+"` or `"-"`.
    pub fn symbol(self) -> &'static str {
        match self {
            Side::Plus => "+",
            Side::Minus => "-",
        }
    }
}

/// The friction cone at a contact: the contact with its friction coefficient.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionCone {
    contact: Contact,
    mu: f64,
}

impl FrictionCone {
    /// The cone of `contact` under friction `mu`.
    #[inline]
    pub fn new(contact: Contact, friction: Friction) -> FrictionCone {
        FrictionCone {
            contact,
            mu: friction.mu(),
        }
    }

    /// The contact.
    pub fn contact(&self) -> &Contact {
        &self.contact
    }

    /// The friction coefficient.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// The edge direction `n +- mu perp(n)` rounded to `f64` (for display: the predicates
    /// never use this rounded value).
    pub fn approximate_edge(&self, side: Side) -> Point {
        let n = self.contact.normal;
        let (px, py) = (-n.y * self.mu, n.x * self.mu);
        match side {
            Side::Plus => Point::new(n.x + px, n.y + py),
            Side::Minus => Point::new(n.x - px, n.y - py),
        }
    }
}

/// Friction cones from raw numbers, validated, for any number of contacts: `contacts`
/// holds `[x, y, nx, ny]` per contact, and `mu` either one coefficient shared by all
/// contacts or one per contact. The collection is yours to choose (a `Vec`, a small
/// vector).
///
/// # Errors
/// The first invalid value, contact by contact (its point and normal, then its friction
/// coefficient), with the 1-based contact number; a shared `mu` is reported without one.
/// [`InputError::FrictionCount`] when `mu` holds neither one value nor one per contact.
///
/// ```
/// use forceclosure::{cones_from_values, FrictionCone};
/// let square: Vec<FrictionCone> = cones_from_values(
///     &[[0.5, -1.0, 0.0, 1.0], [-0.5, 1.0, 0.0, -1.0], [-1.0, 0.5, 1.0, 0.0], [1.0, -0.5, -1.0, 0.0]],
///     &[0.0],
/// )?;
/// assert!(forceclosure::is_force_closure_cones(&square));
/// let e = cones_from_values::<Vec<_>>(&[[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0]], &[0.5, 0.5]).unwrap_err();
/// assert_eq!(e.to_string(), "contact 2: the normal is zero (nx = 0.0, ny = 0.0); give the inward normal direction");
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn cones_from_values<C: FromIterator<FrictionCone>>(
    contacts: &[[f64; 4]],
    mu: &[f64],
) -> Result<C, InputError> {
    let shared = match mu.len() {
        1 => Some(Friction::new(mu[0])),
        n if n == contacts.len() => None,
        got => {
            return Err(InputError::FrictionCount {
                contacts: contacts.len(),
                got,
            })
        }
    };
    contacts
        .iter()
        .enumerate()
        .map(|(i, &[x, y, nx, ny])| {
            let contact = Contact::new([x, y], [nx, ny]).map_err(|e| e.for_contact(i + 1))?;
            let friction = match &shared {
                Some(f) => f.clone()?,
                None => Friction::new(mu[i]).map_err(|e| e.for_contact(i + 1))?,
            };
            Ok(FrictionCone::new(contact, friction))
        })
        .collect()
}

/// The cone of `[x, y, nx, ny]` under `mu`, for values the caller has checked as
/// [`Contact::new`] and [`Friction::new`] check them (a batch that validates many grasps in
/// one pass, and asks [`cones_from_values`] which value is wrong only when one is).
#[inline]
pub(crate) fn cone_from_valid([x, y, nx, ny]: [f64; 4], mu: f64) -> FrictionCone {
    FrictionCone {
        contact: Contact {
            point: Point { x, y },
            normal: Point { x: nx, y: ny },
        },
        // As `Friction::new`: -0.0 becomes +0.0.
        mu: mu + 0.0,
    }
}

/// The largest absolute coordinate of the contact points (0 for none): the grasp's size
/// for choosing scales.
pub(crate) fn extent(cones: &[FrictionCone]) -> f64 {
    cones.iter().fold(0.0f64, |m, k| {
        let c = k.contact.point;
        m.max(c.x.abs()).max(c.y.abs())
    })
}

/// The centroid of the contact points (the origin for none).
pub(crate) fn centroid(cones: &[FrictionCone]) -> Point {
    let n = cones.len().max(1) as f64;
    cones.iter().fold(Point::ORIGIN, |acc, k| {
        let c = k.contact.point;
        Point::new(acc.x + c.x / n, acc.y + c.y / n)
    })
}

/// A three-finger grasp: three contacts sharing one friction coefficient.
///
/// ```
/// use forceclosure::{Contact, Friction, Grasp};
/// // Three fingers 120 degrees apart on a unit disc, pointing at its centre.
/// let s = 3f64.sqrt() / 2.0;
/// let grasp = Grasp::new(
///     [
///         Contact::new([1.0, 0.0], [-1.0, 0.0])?,
///         Contact::new([-0.5, s], [0.5, -s])?,
///         Contact::new([-0.5, -s], [0.5, s])?,
///     ],
///     Friction::new(0.3)?,
/// );
/// assert!(forceclosure::is_force_closure(&grasp));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grasp {
    cones: [FrictionCone; 3],
}

impl Grasp {
    /// The grasp of three validated contacts under one friction coefficient.
    pub fn new(contacts: [Contact; 3], friction: Friction) -> Grasp {
        Grasp {
            cones: contacts.map(|c| FrictionCone::new(c, friction)),
        }
    }

    /// Validates raw numbers: `mu` and, per contact, `[x, y, nx, ny]`.
    ///
    /// # Errors
    /// The first invalid value, with its 1-based contact number and field, checking the
    /// contacts in order and then `mu`.
    ///
    /// ```
    /// use forceclosure::Grasp;
    /// let e = Grasp::from_values(0.5, [[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, -1.0]])
    ///     .unwrap_err();
    /// assert_eq!(e.to_string(), "contact 2: the normal is zero (nx = 0.0, ny = 0.0); give the inward normal direction");
    /// ```
    pub fn from_values(mu: f64, contacts: [[f64; 4]; 3]) -> Result<Grasp, InputError> {
        let mut out = [Contact {
            point: Point::ORIGIN,
            normal: Point::ORIGIN,
        }; 3];
        for (i, [x, y, nx, ny]) in contacts.into_iter().enumerate() {
            out[i] = Contact::new([x, y], [nx, ny]).map_err(|e| e.for_contact(i + 1))?;
        }
        Ok(Grasp::new(out, Friction::new(mu)?))
    }

    /// The three friction cones.
    pub fn cones(&self) -> &[FrictionCone; 3] {
        &self.cones
    }

    /// The shared friction coefficient.
    pub fn mu(&self) -> f64 {
        self.cones[0].mu
    }
}

impl AsRef<[FrictionCone]> for Grasp {
    /// The three friction cones, as the slice the d-finger functions and [`crate::batch`]
    /// take.
    fn as_ref(&self) -> &[FrictionCone] {
        &self.cones
    }
}
