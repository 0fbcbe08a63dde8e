//! A spatial contact: a point, an inward normal, and the primitive forces it can apply (the
//! rays of a friction pyramid, or forces given outright), with a soft finger's torsion.

use thiserror::Error;

/// Which value of a spatial contact an error is about: the names of the JSON Lines
/// schema of "Grasps in space" (`p`, `n`, `mu`, `tangents`, `sides`, `edges`, `torsion`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SpatialField {
    /// The contact point `p`.
    Point,
    /// The inward normal `n`.
    Normal,
    /// The friction coefficient `mu`.
    Mu,
    /// A tangent `t_j` of the friction pyramid.
    Tangent,
    /// The number of the pyramid's sides.
    Sides,
    /// An explicitly given primitive force.
    Edge,
    /// The soft finger's torsion `g`.
    Torsion,
}

impl SpatialField {
    /// The field's name in the JSON Lines schema.
    pub fn name(self) -> &'static str {
        match self {
            SpatialField::Point => "p",
            SpatialField::Normal => "n",
            SpatialField::Mu => "mu",
            SpatialField::Tangent => "tangents",
            SpatialField::Sides => "sides",
            SpatialField::Edge => "edges",
            SpatialField::Torsion => "torsion",
        }
    }
}

/// Why values do not describe a spatial contact. `contact` is the 1-based contact number
/// once a caller that knows it has set it ([`SpatialInputError::for_contact`]).
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum SpatialInputError {
    /// NaN or an infinity.
    #[error("{}{}: {value} is not a finite number", contact_prefix(*contact), place(*field, *index))]
    NotFinite {
        /// The contact, 1-based, when known.
        contact: Option<usize>,
        /// The value's field.
        field: SpatialField,
        /// For a list (tangents, edges), the 0-based entry; for a vector, its component.
        index: Option<usize>,
        /// The value.
        value: f64,
    },
    /// A zero normal or a zero primitive force: no direction.
    #[error("{}{} is the zero vector", contact_prefix(*contact), place(*field, *index))]
    ZeroVector {
        /// The contact, 1-based, when known.
        contact: Option<usize>,
        /// [`SpatialField::Normal`] or [`SpatialField::Edge`].
        field: SpatialField,
        /// For an edge, which one (0-based).
        index: Option<usize>,
    },
    /// A negative friction coefficient or torsion.
    #[error("{}{}: {value} is negative", contact_prefix(*contact), place(*field, None))]
    Negative {
        /// The contact, 1-based, when known.
        contact: Option<usize>,
        /// [`SpatialField::Mu`] or [`SpatialField::Torsion`].
        field: SpatialField,
        /// The value.
        value: f64,
    },
    /// A pyramid of fewer than three sides, or an empty list of tangents or forces.
    #[error("{}{}: {what}", contact_prefix(*contact), place(*field, None))]
    TooFew {
        /// The contact, 1-based, when known.
        contact: Option<usize>,
        /// [`SpatialField::Sides`], [`SpatialField::Tangent`] or [`SpatialField::Edge`].
        field: SpatialField,
        /// What is expected.
        what: &'static str,
    },
}

fn contact_prefix(contact: Option<usize>) -> String {
    contact
        .map(|c| format!("contact {c}, "))
        .unwrap_or_default()
}

fn place(field: SpatialField, index: Option<usize>) -> String {
    match (field, index) {
        (SpatialField::Tangent | SpatialField::Edge, Some(i)) => format!("{} {i}", field.name()),
        (_, Some(i)) => format!("{}[{i}]", field.name()),
        (_, None) => field.name().to_string(),
    }
}

impl SpatialInputError {
    /// The same error, about contact `number` (1-based).
    pub fn for_contact(mut self, number: usize) -> SpatialInputError {
        match &mut self {
            SpatialInputError::NotFinite { contact, .. }
            | SpatialInputError::ZeroVector { contact, .. }
            | SpatialInputError::Negative { contact, .. }
            | SpatialInputError::TooFew { contact, .. } => *contact = Some(number),
        }
        self
    }

    /// The field the error is about.
    pub fn field(&self) -> SpatialField {
        match self {
            SpatialInputError::NotFinite { field, .. }
            | SpatialInputError::ZeroVector { field, .. }
            | SpatialInputError::Negative { field, .. }
            | SpatialInputError::TooFew { field, .. } => *field,
        }
    }

    /// The contact (1-based), when set.
    pub fn contact(&self) -> Option<usize> {
        match self {
            SpatialInputError::NotFinite { contact, .. }
            | SpatialInputError::ZeroVector { contact, .. }
            | SpatialInputError::Negative { contact, .. }
            | SpatialInputError::TooFew { contact, .. } => *contact,
        }
    }
}

/// The primitive forces of a contact.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ContactForces {
    /// The friction pyramid spanned by the rays `n + mu t_j`.
    Pyramid {
        /// The friction coefficient.
        mu: f64,
        /// The tangents `t_j`.
        tangents: Vec<[f64; 3]>,
    },
    /// Primitive forces given outright (`mu` does not apply).
    Given(Vec<[f64; 3]>),
}

/// A contact of a spatial grasp: its point, inward normal and primitive forces, and the
/// torsion `g >= 0` of a soft finger (the pure torques `(0, +g n)` and `(0, -g n)`).
///
/// ```
/// use forceclosure::spatial::SpatialContact;
/// let c = SpatialContact::with_sides([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0.5, 4)?;
/// assert_eq!(c.tangents().len(), 4);
/// assert!(SpatialContact::with_sides([0.0; 3], [0.0; 3], 0.5, 4).is_err());
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialContact {
    point: [f64; 3],
    normal: [f64; 3],
    forces: ContactForces,
    torsion: f64,
}

pub(super) fn check_vector(
    v: [f64; 3],
    field: SpatialField,
    list: Option<usize>,
) -> Result<(), SpatialInputError> {
    for (k, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(SpatialInputError::NotFinite {
                contact: None,
                field,
                index: list.or(Some(k)),
                value: x,
            });
        }
    }
    if v == [0.0; 3] && matches!(field, SpatialField::Normal | SpatialField::Edge) {
        return Err(SpatialInputError::ZeroVector {
            contact: None,
            field,
            index: list,
        });
    }
    Ok(())
}

pub(super) fn check_scalar(x: f64, field: SpatialField) -> Result<(), SpatialInputError> {
    if !x.is_finite() {
        return Err(SpatialInputError::NotFinite {
            contact: None,
            field,
            index: None,
            value: x,
        });
    }
    if x < 0.0 {
        return Err(SpatialInputError::Negative {
            contact: None,
            field,
            value: x,
        });
    }
    Ok(())
}

impl SpatialContact {
    /// A contact whose friction pyramid is spanned by `n + mu t_j` for the given tangents
    /// (any lengths and directions: the pyramid is whatever they span; at least one).
    ///
    /// # Errors
    /// A non-finite value, a zero normal, a negative `mu`, no tangents.
    pub fn pyramid(
        point: [f64; 3],
        normal: [f64; 3],
        mu: f64,
        tangents: Vec<[f64; 3]>,
    ) -> Result<SpatialContact, SpatialInputError> {
        check_vector(point, SpatialField::Point, None)?;
        check_vector(normal, SpatialField::Normal, None)?;
        check_scalar(mu, SpatialField::Mu)?;
        if tangents.is_empty() {
            return Err(SpatialInputError::TooFew {
                contact: None,
                field: SpatialField::Tangent,
                what: "at least one tangent is needed",
            });
        }
        for (j, t) in tangents.iter().enumerate() {
            check_vector(*t, SpatialField::Tangent, Some(j))?;
        }
        Ok(SpatialContact {
            point,
            normal,
            forces: ContactForces::Pyramid { mu, tangents },
            torsion: 0.0,
        })
    }

    /// A contact whose pyramid has `sides >= 3` tangents computed from the normal by
    /// [`pyramid_tangents`].
    ///
    /// # Errors
    /// As [`SpatialContact::pyramid`], and fewer than three sides.
    pub fn with_sides(
        point: [f64; 3],
        normal: [f64; 3],
        mu: f64,
        sides: usize,
    ) -> Result<SpatialContact, SpatialInputError> {
        check_vector(normal, SpatialField::Normal, None)?;
        if sides < 3 {
            return Err(SpatialInputError::TooFew {
                contact: None,
                field: SpatialField::Sides,
                what: "a pyramid needs at least 3 sides",
            });
        }
        SpatialContact::pyramid(point, normal, mu, pyramid_tangents(normal, sides))
    }

    /// A contact that applies the given primitive forces at `point` (their conic hull),
    /// with no friction coefficient; the normal is the first force, for reporting.
    ///
    /// # Errors
    /// A non-finite value, a zero force, no forces.
    pub fn with_forces(
        point: [f64; 3],
        forces: Vec<[f64; 3]>,
    ) -> Result<SpatialContact, SpatialInputError> {
        check_vector(point, SpatialField::Point, None)?;
        let Some(&first) = forces.first() else {
            return Err(SpatialInputError::TooFew {
                contact: None,
                field: SpatialField::Edge,
                what: "at least one force is needed",
            });
        };
        for (j, f) in forces.iter().enumerate() {
            check_vector(*f, SpatialField::Edge, Some(j))?;
        }
        Ok(SpatialContact {
            point,
            normal: first,
            forces: ContactForces::Given(forces),
            torsion: 0.0,
        })
    }

    /// The same contact as a soft finger of torsion `g` (0 for a hard finger).
    ///
    /// # Errors
    /// A non-finite or negative `g`.
    pub fn with_torsion(mut self, g: f64) -> Result<SpatialContact, SpatialInputError> {
        check_scalar(g, SpatialField::Torsion)?;
        self.torsion = g;
        Ok(self)
    }

    /// The contact point.
    pub fn point(&self) -> [f64; 3] {
        self.point
    }

    /// The inward normal (for given forces, the first of them).
    pub fn normal(&self) -> [f64; 3] {
        self.normal
    }

    /// The primitive forces.
    pub fn forces(&self) -> &ContactForces {
        &self.forces
    }

    /// The pyramid's tangents (empty for given forces).
    pub fn tangents(&self) -> &[[f64; 3]] {
        match &self.forces {
            ContactForces::Pyramid { tangents, .. } => tangents,
            ContactForces::Given(_) => &[],
        }
    }

    /// The soft finger's torsion `g` (0 for a hard finger).
    pub fn torsion(&self) -> f64 {
        self.torsion
    }
}

/// The `k` tangents of a friction pyramid about the normal `n`, the same bits on every
/// target (`libm`'s portable `cos` and `sin`, IEEE `sqrt` and division; no platform
/// math library):
///
/// * `u = n x a` for the coordinate axis `a` of `n`'s smallest component (the first of
///   equals): exactly orthogonal to `n` (its entries are entries of `n`), `|u| >= |n|
///   sqrt(2/3)`;
/// * `v = (n x u) / |u|` and `u' = u (|n| / |u|)`: both about `|n|` long, about orthogonal;
/// * `t_j = cos(2 pi j / k) u' + sin(2 pi j / k) v'`, `j = 0 .. k - 1`.
///
/// A normal of any length is first scaled by powers of two (exact) so that its largest
/// entry lies in `[2^-500, 2^500]`, and the tangents scaled back (exact unless they fall
/// below the normal range). Rounded: the pyramid is the one the rounded tangents span,
/// and the exact test decides on those. `n` must be finite and nonzero (else the tangents
/// are not finite).
///
/// ```
/// use forceclosure::spatial::pyramid_tangents;
/// let t = pyramid_tangents([0.0, 0.0, 2.0], 4);
/// assert_eq!(t[0], [0.0, 2.0, 0.0]);
/// assert!(t.iter().all(|t| (t[0].hypot(t[1]) - 2.0).abs() < 1e-15 && t[2] == 0.0));
/// ```
pub fn pyramid_tangents(n: [f64; 3], k: usize) -> Vec<[f64; 3]> {
    match turns(k) {
        Some(table) => tangents_at_turns(n, table),
        None => tangents_at_turns(n, &(0..k).map(|j| turn(j, k)).collect::<Vec<_>>()),
    }
}

/// The tangents `c u' + s v'` about `n` for the given `(c, s)` pairs, with the frame
/// `u'`, `v'` of [`pyramid_tangents`] and its scaling by powers of two (so a pair
/// `(cos, sin)` scaled by a factor gives a tangent that much longer, a pair `(1, 0)` the
/// frame's `u'`).
pub(super) fn tangents_at_turns(n: [f64; 3], turns: &[(f64, f64)]) -> Vec<[f64; 3]> {
    // A normal of any length: scaled by powers of two (exact) into a range where the
    // squares neither overflow nor underflow, the tangents computed there and scaled back.
    let largest = n.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (up, down) = (2f64.powi(500), 2f64.powi(-500));
    let mut steps = 0i32;
    let mut m = largest;
    while m > 0.0 && m < down && steps < 4 {
        m *= up;
        steps += 1;
    }
    while m > up && steps > -4 {
        m *= down;
        steps -= 1;
    }
    let scale = |v: [f64; 3], by: f64, times: i32| (0..times).fold(v, |v, _| v.map(|x| x * by));
    let scaled = if steps >= 0 {
        scale(n, up, steps)
    } else {
        scale(n, down, -steps)
    };
    let tangents = unit_range_tangents(scaled, turns);
    if steps == 0 {
        return tangents;
    }
    tangents
        .into_iter()
        .map(|t| {
            if steps >= 0 {
                scale(t, down, steps)
            } else {
                scale(t, up, -steps)
            }
        })
        .collect()
}

/// Pyramids of at most this many sides keep their `(cos, sin)` table.
const KEPT_TURNS: usize = 64;

/// The `(cos, sin)` of `2 pi j / k` for `j = 0 .. k - 1`, computed once per `k` up to
/// [`KEPT_TURNS`] (the same values as computed in place: the same expression; 64 calls
/// of `libm` for a contact of 8 sides were a sixth of checking a spatial CSV row).
fn turns(k: usize) -> Option<&'static [(f64, f64)]> {
    type Table = std::sync::OnceLock<Box<[(f64, f64)]>>;
    static TABLES: [Table; KEPT_TURNS + 1] = [const { Table::new() }; KEPT_TURNS + 1];
    let table = TABLES
        .get(k)?
        .get_or_init(|| (0..k).map(|j| turn(j, k)).collect());
    Some(table)
}

/// `(cos, sin)` of `2 pi j / k`, by `libm`.
fn turn(j: usize, k: usize) -> (f64, f64) {
    let angle = 2.0 * std::f64::consts::PI * j as f64 / k as f64;
    (libm::cos(angle), libm::sin(angle))
}

/// [`tangents_at_turns`] for a normal whose largest entry is in `[2^-500, 2^500]`.
fn unit_range_tangents(n: [f64; 3], turns: &[(f64, f64)]) -> Vec<[f64; 3]> {
    let smallest = (0..3)
        .min_by(|&i, &j| n[i].abs().total_cmp(&n[j].abs()))
        .unwrap_or(0);
    let mut a = [0.0; 3];
    a[smallest] = 1.0;
    let cross = |x: [f64; 3], y: [f64; 3]| {
        [
            x[1] * y[2] - x[2] * y[1],
            x[2] * y[0] - x[0] * y[2],
            x[0] * y[1] - x[1] * y[0],
        ]
    };
    let norm = |x: [f64; 3]| (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    let u = cross(n, a);
    let (nu, nn) = (norm(u), norm(n));
    let v = cross(n, u).map(|x| x / nu);
    let u = u.map(|x| x * (nn / nu));
    let tangent = |(c, s): (f64, f64)| {
        [
            c * u[0] + s * v[0],
            c * u[1] + s * v[1],
            c * u[2] + s * v[2],
        ]
    };
    turns.iter().map(|&cs| tangent(cs)).collect()
}
