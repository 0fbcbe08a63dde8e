//! Errors for input that does not describe a grasp.

use std::fmt;

/// Which number of a contact (or of the grasp) an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Field {
    /// The x coordinate of the contact point.
    PointX,
    /// The y coordinate of the contact point.
    PointY,
    /// The x component of the inward normal.
    NormalX,
    /// The y component of the inward normal.
    NormalY,
    /// The friction coefficient.
    Mu,
    /// The x coordinate of the start of the edge a contact lies on.
    EdgeStartX,
    /// The y coordinate of the start of the edge.
    EdgeStartY,
    /// The x coordinate of the end of the edge.
    EdgeEndX,
    /// The y coordinate of the end of the edge.
    EdgeEndY,
    /// The contact's parameter `s` along its edge.
    EdgeParameter,
}

impl Field {
    /// The column suffix used in CSV files (`p1x` is [`Field::PointX`] of contact 1).
    pub fn name(self) -> &'static str {
        match self {
            Field::PointX => "px",
            Field::PointY => "py",
            Field::NormalX => "nx",
            Field::NormalY => "ny",
            Field::Mu => "mu",
            Field::EdgeStartX => "ax",
            Field::EdgeStartY => "ay",
            Field::EdgeEndX => "bx",
            Field::EdgeEndY => "by",
            Field::EdgeParameter => "s",
        }
    }

    /// The column name for contact `number` (1-based) in the data-set layout:
    /// `p2x`, `n3y`, or `mu`.
    pub fn column(self, number: Option<usize>) -> String {
        match (self, number) {
            (Field::Mu, None) => "mu".to_string(),
            (Field::Mu, Some(i)) => format!("mu{i}"),
            (f, Some(i)) => {
                let n = f.name();
                format!("{}{}{}", &n[..1], i, &n[1..])
            }
            (f, None) => f.name().to_string(),
        }
    }
}

impl fmt::Display for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Field::PointX => "point x",
            Field::PointY => "point y",
            Field::NormalX => "normal x",
            Field::NormalY => "normal y",
            Field::Mu => "friction coefficient mu",
            Field::EdgeStartX => "edge start x",
            Field::EdgeStartY => "edge start y",
            Field::EdgeEndX => "edge end x",
            Field::EdgeEndY => "edge end y",
            Field::EdgeParameter => "edge parameter s",
        })
    }
}

/// Where an error was found: a contact (1-based, as in the columns `p1x`, `p2x`, `p3x`)
/// or the grasp as a whole.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Location {
    /// The 1-based contact number, or `None` for a grasp-wide value such as a shared `mu`.
    pub contact: Option<usize>,
    /// The offending field.
    pub field: Field,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.contact {
            Some(i) => write!(
                f,
                "contact {i}, {} ({})",
                self.field,
                self.field.column(Some(i))
            ),
            None => write!(f, "{} ({})", self.field, self.field.column(None)),
        }
    }
}

/// Why a contact, friction coefficient or grasp was rejected.
///
/// Every variant names the contact and the field, so the input can be fixed. These are the
/// only ways the library rejects input: every value that passes validation gets an exact
/// verdict.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InputError {
    /// A number is NaN. Replace it by a finite value.
    #[error("{at}: is NaN")]
    NotANumber {
        /// Where.
        at: Location,
    },
    /// A number is `+inf` or `-inf`. Every finite `f64`, however large, is accepted.
    #[error("{at}: is infinite ({value})")]
    Infinite {
        /// Where.
        at: Location,
        /// The infinite value.
        value: f64,
    },
    /// Both components of a normal are zero (of either sign): the contact has no
    /// direction. A normal of any nonzero length is accepted.
    #[error("contact {}: the normal is zero (nx = {nx:?}, ny = {ny:?}); give the inward normal direction", .contact.map_or("?".to_string(), |c| c.to_string()))]
    ZeroNormal {
        /// The 1-based contact number, if known.
        contact: Option<usize>,
        /// The x component as given.
        nx: f64,
        /// The y component as given.
        ny: f64,
    },
    /// A friction coefficient is negative. Use `mu >= 0`; `-0.0` is accepted as zero.
    #[error("{at}: is negative ({value:?}); friction coefficients must be >= 0")]
    NegativeFriction {
        /// Where.
        at: Location,
        /// The negative value.
        value: f64,
    },
    /// The edge a contact lies on has coinciding ends, so it has no direction and no normal.
    #[error("contact {}: the edge has zero length (its start and end coincide)", .contact.map_or("?".to_string(), |c| c.to_string()))]
    DegenerateEdge {
        /// The 1-based contact number, if known.
        contact: Option<usize>,
    },
    /// A contact's parameter along its edge lies outside `[0, 1]`.
    #[error("{at}: is {value:?}; a contact's parameter along its edge must lie in [0, 1]")]
    ParameterOutOfRange {
        /// Where.
        at: Location,
        /// The parameter as given.
        value: f64,
    },
    /// A grasp's friction coefficients were neither one shared value nor one per contact.
    #[error("expected one friction coefficient or one per contact ({contacts}), got {got}")]
    FrictionCount {
        /// How many contacts were given.
        contacts: usize,
        /// How many friction coefficients were given.
        got: usize,
    },
    /// A grasp was given a number of contacts the called function does not take.
    #[error("expected {expected} contacts, got {got}")]
    ContactCount {
        /// What the function takes, in words (`"3"`, `"at least 2"`).
        expected: &'static str,
        /// How many were given.
        got: usize,
    },
}

impl InputError {
    /// The same error, attributed to contact `number` (1-based): for readers that validate
    /// one contact (or one per-contact `mu`) at a time.
    ///
    /// ```
    /// use forceclosure::{Friction, Contact};
    /// let e = Friction::new(-1.0).unwrap_err().for_contact(2);
    /// assert_eq!(e.to_string(), "contact 2, friction coefficient mu (mu2): is negative (-1.0); friction coefficients must be >= 0");
    /// let e = Contact::new([0.0, 0.0], [0.0, 0.0]).unwrap_err().for_contact(3);
    /// assert!(e.to_string().starts_with("contact 3: the normal is zero"));
    /// ```
    pub fn for_contact(self, number: usize) -> InputError {
        let relocate = |at: Location| Location {
            contact: Some(number),
            ..at
        };
        match self {
            InputError::NotANumber { at } => InputError::NotANumber { at: relocate(at) },
            InputError::Infinite { at, value } => InputError::Infinite {
                at: relocate(at),
                value,
            },
            InputError::ZeroNormal { nx, ny, .. } => InputError::ZeroNormal {
                contact: Some(number),
                nx,
                ny,
            },
            InputError::NegativeFriction { at, value } => InputError::NegativeFriction {
                at: relocate(at),
                value,
            },
            InputError::DegenerateEdge { .. } => InputError::DegenerateEdge {
                contact: Some(number),
            },
            InputError::ParameterOutOfRange { at, value } => InputError::ParameterOutOfRange {
                at: relocate(at),
                value,
            },
            other => other,
        }
    }

    /// The 1-based contact the error is about, when it is about one (a shared `mu` and
    /// the counts are not).
    ///
    /// ```
    /// use forceclosure::Contact;
    /// let e = Contact::new([0.0, 0.0], [0.0, 0.0]).unwrap_err().for_contact(3);
    /// assert_eq!(e.contact(), Some(3));
    /// ```
    pub fn contact(&self) -> Option<usize> {
        match self {
            InputError::ZeroNormal { contact, .. } | InputError::DegenerateEdge { contact } => {
                *contact
            }
            _ => self.location().and_then(|at| at.contact),
        }
    }

    /// The location of the error, when it is about one field.
    pub fn location(&self) -> Option<Location> {
        match self {
            InputError::NotANumber { at }
            | InputError::Infinite { at, .. }
            | InputError::NegativeFriction { at, .. }
            | InputError::ParameterOutOfRange { at, .. } => Some(*at),
            _ => None,
        }
    }
}

/// Checks that `value` is finite, naming `at` if it is not.
///
/// This is the check every constructor applies; it is public so that readers of other
/// formats can validate in the same words.
///
/// ```
/// use forceclosure::{validate_finite, Field, Location};
/// let at = Location { contact: Some(2), field: Field::NormalY };
/// assert!(validate_finite(1.5, at).is_ok());
/// let e = validate_finite(f64::NAN, at).unwrap_err();
/// assert_eq!(e.to_string(), "contact 2, normal y (n2y): is NaN");
/// ```
#[inline]
pub fn validate_finite(value: f64, at: Location) -> Result<f64, InputError> {
    if value.is_nan() {
        Err(InputError::NotANumber { at })
    } else if value.is_infinite() {
        Err(InputError::Infinite { at, value })
    } else {
        Ok(value)
    }
}
