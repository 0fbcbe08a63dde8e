//! True Coulomb friction: circular cones `|f_t| <= mu f_n` at each contact, no pyramid,
//! decided by certificates that are checked exactly, or left undecided, never guessed.
//!
//! A contact at `p` with inward normal `n` (any length), friction `mu >= 0` and torsion
//! `g >= 0` can apply any force `f` of its cone `K = {f : f . n >= 0, |f_t| <= mu f_n}`
//! (`f_t` the part orthogonal to `n`), and for `g > 0` any torque `s n` besides (the
//! soft finger of the pyramids' model, whose torsion wrenches `(0, +-g n)` span that
//! line). With `G` the map from the contacts' forces and torques to the wrench
//! `sum (f_i, p_i x f_i) + (0, s_i n_i)`, the grasp is **force closure** when `G` maps
//! them onto `R^6`. Strictly, as everywhere in this crate: the two answers have exact
//! certificates, and a grasp at exactly its critical friction is not force closure.
//!
//! * **Force closure** iff some forces in the relative interior of every cone (for
//!   `mu = 0`, a positive multiple of `n`) and torques have `G (f, s) = 0`, and `G` has
//!   rank 6 (then `G` maps a neighbourhood of that point in the cones onto a neighbourhood
//!   of the origin, and by positive homogeneity everything; conversely such a point is
//!   `f_0` plus a preimage of `-G f_0`). Rank 6 is shown by six columns of `G`
//!   ([`GraspColumn`]) with a nonzero determinant; the set of interior solutions is
//!   relatively open in a rational subspace, so rational (here dyadic) ones exist
//!   whenever the grasp is force closure: [`CoulombForces`].
//! * **Not force closure** iff a twist `c = (v, w) != 0` has `c . x >= 0` on every wrench
//!   the contacts can apply: `g_i = v + w x p_i` in the dual cone of every contact
//!   (`|g_t| <= g_n / mu`, checked on squares, degree 4) and `w . n_i = 0` at every soft
//!   finger. Such a twist exists in rationals when the cone of them has a rational
//!   direction (generically it has interior); at exactly critical friction it may be a
//!   single irrational ray, and then neither certificate exists: the third answer,
//!   [`CoulombAnswer::Undecided`].
//!
//! The certificates are searched with the exact pyramid engine ([`super::explain`]) on
//! two pyramids per contact, on the same set of directions: one **inscribed** in the
//! circle (its rays `n + mu (1 - 2^-40) t(theta)`, `t(theta) = cos theta u + sin theta v`
//! the tangent frame of [`super::pyramid_tangents`]) and one **circumscribed** (each ray
//! longer by `1 / cos(gap / 2)` for the wider angular gap beside it, and `2^-40` more).
//! The inscribed pyramid's weights give forces inside the circles; either pyramid's
//! separating twist is tried on the circles. Neither being a proof yet, the directions
//! where the last twist is most violated on each circle (`theta` against the tangential
//! part of `g_i`) join the set, and the round repeats: column generation, up to
//! [`MAX_RAYS`] directions a contact. Every certificate returned has passed the exact
//! checks ([`check_forces`], [`check_twist`]); the rounding in the directions only
//! decides which certificates are tried.
//!
//! ```
//! use forceclosure::spatial::coulomb::{decide, CoulombAnswer, CoulombContact};
//! // Two soft fingers whose connecting line makes the angle alpha = atan(0.5) with both
//! // normals: force closure iff tan(alpha) < mu.
//! let pair = |mu: f64| -> Result<Vec<CoulombContact>, _> {
//!     Ok::<_, forceclosure::spatial::SpatialInputError>(vec![
//!         CoulombContact::new([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], mu)?.with_torsion(0.1)?,
//!         CoulombContact::new([0.5, 0.0, 1.0], [0.0, 0.0, -1.0], mu)?.with_torsion(0.1)?,
//!     ])
//! };
//! assert!(matches!(decide(&pair(0.6)?), CoulombAnswer::ForceClosure(_)));
//! assert!(matches!(decide(&pair(0.4)?), CoulombAnswer::NotForceClosure(_)));
//! // At exactly mu = tan(alpha) the grasp is marginal: the search finds no certificate
//! // and says so (with how close it came) rather than guess.
//! assert!(matches!(decide(&pair(0.5)?), CoulombAnswer::Undecided(_)));
//! # Ok::<(), forceclosure::spatial::SpatialInputError>(())
//! ```

use super::contact::{check_scalar, check_vector, tangents_at_turns};
use super::WrenchSource;
use super::{explain, SpatialCertificate, SpatialContact, SpatialField, SpatialInputError};
use crate::predicates::spatial::{
    in_dual_circular_cone, independent_columns, strictly_inside_circular_cone,
};
use crate::predicates::{cross3, dot3, Dyadic, Sign};

/// Directions a contact may reach before the search gives up ([`CoulombAnswer::Undecided`]).
pub const MAX_RAYS: usize = 1024;
/// Directions each contact starts with.
const START_RAYS: usize = 8;
/// Rounds of the search at most.
const MAX_ROUNDS: usize = 64;
/// The search stops undecided once the circles of `mu (1 - CLOSE)` are known not to be
/// force closure and those of `mu (1 + CLOSE)` known to be, about (the inscribed rays sit
/// `2^-40` inside the circle, so the sides come no closer).
const CLOSE: f64 = 1e-11;
/// A twist's direction this close to a contact's direction is not added: the inscribed
/// pyramid there is already within `APART^2 / 2 < CLOSE` of the circle, and rays packed
/// closer would only cost balancing rays ([`Directions::balance`]).
const APART: f64 = 4e-6;

/// A contact with a circular friction cone: point, inward normal (nonzero, any length),
/// friction `mu >= 0` and the torsion `g >= 0` of a soft finger.
///
/// ```
/// use forceclosure::spatial::coulomb::CoulombContact;
/// let c = CoulombContact::new([0.0; 3], [0.0, 0.0, 2.0], 0.5)?.with_torsion(0.1)?;
/// assert_eq!((c.mu(), c.torsion()), (0.5, 0.1));
/// assert!(CoulombContact::new([0.0; 3], [0.0; 3], 0.5).is_err());
/// assert!(CoulombContact::new([0.0; 3], [0.0, 0.0, 1.0], -1.0).is_err());
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct CoulombContact {
    point: [f64; 3],
    normal: [f64; 3],
    mu: f64,
    torsion: f64,
}

impl CoulombContact {
    /// A hard contact.
    ///
    /// # Errors
    /// A non-finite value, a zero normal, a negative `mu`.
    pub fn new(point: [f64; 3], normal: [f64; 3], mu: f64) -> Result<Self, SpatialInputError> {
        check_vector(point, SpatialField::Point, None)?;
        check_vector(normal, SpatialField::Normal, None)?;
        check_scalar(mu, SpatialField::Mu)?;
        Ok(CoulombContact {
            point,
            normal,
            mu,
            torsion: 0.0,
        })
    }

    /// The same contact as a soft finger of torsion `g` (0 for a hard finger).
    ///
    /// # Errors
    /// A non-finite or negative `g`.
    pub fn with_torsion(mut self, g: f64) -> Result<Self, SpatialInputError> {
        check_scalar(g, SpatialField::Torsion)?;
        self.torsion = g;
        Ok(self)
    }

    /// The same contact with friction `mu`.
    ///
    /// # Errors
    /// A non-finite or negative `mu`.
    pub fn with_mu(mut self, mu: f64) -> Result<Self, SpatialInputError> {
        check_scalar(mu, SpatialField::Mu)?;
        self.mu = mu;
        Ok(self)
    }

    /// The contact point.
    pub fn point(&self) -> [f64; 3] {
        self.point
    }

    /// The inward normal.
    pub fn normal(&self) -> [f64; 3] {
        self.normal
    }

    /// The friction coefficient.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// The torsion (0 for a hard finger).
    pub fn torsion(&self) -> f64 {
        self.torsion
    }
}

/// A column of the grasp map `G`: a direction of force or torque one contact can apply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum GraspColumn {
    /// A unit force along coordinate `axis` (0, 1, 2) at a contact with `mu > 0`:
    /// `(e_axis, p x e_axis)`.
    Force {
        /// The contact (0-based).
        contact: usize,
        /// The coordinate axis.
        axis: usize,
    },
    /// The normal force `(n, p x n)` of a frictionless contact.
    Normal {
        /// The contact (0-based).
        contact: usize,
    },
    /// The torsion `(0, n)` of a soft finger.
    Torsion {
        /// The contact (0-based).
        contact: usize,
    },
}

/// The certificate of force closure: forces in the relative interior of every cone and
/// torques `s_i n_i` in equilibrium, and six independent columns of `G`.
#[derive(Clone, Debug, PartialEq)]
pub struct CoulombForces {
    /// The force at each contact, in order.
    pub forces: Vec<[Dyadic; 3]>,
    /// The torque at each contact as a multiple `s_i` of its normal (zero at a hard
    /// finger).
    pub torsions: Vec<Dyadic>,
    /// Six columns of `G` with a nonzero determinant: `G` has rank 6.
    pub spanning: [GraspColumn; 6],
}

/// How close an undecided grasp is to its critical friction, certified: the same grasp
/// with every `mu` times `1 + within` is force closure and with every `mu` times
/// `1 - within` is not, each decided with its certificate by [`decide`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closeness {
    /// The most directions any contact reached.
    pub rays: usize,
    /// The least of `2^-30`, `2^-20`, `2^-10`, `2^-4` for which both sides were
    /// certified; `None` when none was (far from marginal, the search ran out instead).
    pub within: Option<f64>,
}

/// The verdict on circular cones, with its certificate.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum CoulombAnswer {
    /// Force closure, certified.
    ForceClosure(CoulombForces),
    /// Not force closure: a twist `c != 0` with `c . x >= 0` on every wrench the contacts
    /// can apply, certified.
    NotForceClosure([Dyadic; 6]),
    /// Neither certificate found: the grasp is at (or extremely near) its critical
    /// friction, or the search ran out of directions.
    Undecided(Closeness),
}

impl CoulombAnswer {
    /// `Some(verdict)` when certified, `None` when undecided.
    pub fn verdict(&self) -> Option<bool> {
        match self {
            CoulombAnswer::ForceClosure(_) => Some(true),
            CoulombAnswer::NotForceClosure(_) => Some(false),
            CoulombAnswer::Undecided(_) => None,
        }
    }
}

/// Whether the grasp is force closure on circular cones: `Some` when certified (every
/// answer of [`decide`] but the third), `None` when undecided.
///
/// ```
/// use forceclosure::spatial::coulomb::{is_force_closure, CoulombContact};
/// // Two hard contacts: never force closure (the rotation about the line through them).
/// let hard = [
///     CoulombContact::new([0.0; 3], [0.0, 0.0, 1.0], 1.0)?,
///     CoulombContact::new([0.0, 0.0, 1.0], [0.0, 0.0, -1.0], 1.0)?,
/// ];
/// assert_eq!(is_force_closure(&hard), Some(false));
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
pub fn is_force_closure(contacts: &[CoulombContact]) -> Option<bool> {
    decide(contacts).verdict()
}

fn exact(x: f64) -> Dyadic {
    Dyadic::from_f64(x).unwrap_or(Dyadic::ZERO)
}

/// The twist `c = (v, w)` split into `v` and `w`.
fn twist_parts(c: &[Dyadic; 6]) -> ([Dyadic; 3], [Dyadic; 3]) {
    (
        [c[0].clone(), c[1].clone(), c[2].clone()],
        [c[3].clone(), c[4].clone(), c[5].clone()],
    )
}

/// `g = v + w x p`: what the twist `(v, w)` pairs each force at `p` with (`c . (f,
/// p x f) = g . f`).
fn twist_at(v: &[Dyadic; 3], w: &[Dyadic; 3], p: [f64; 3]) -> [Dyadic; 3] {
    let turn = cross3(w, &p.map(exact));
    std::array::from_fn(|i| &v[i] + &turn[i])
}

/// The six entries of a column of `G`, exactly; `None` when the contact has no such
/// column (a force column at a frictionless contact, a torsion column at a hard one).
pub fn grasp_column(contacts: &[CoulombContact], column: GraspColumn) -> Option<[Dyadic; 6]> {
    let wrench = |force: [Dyadic; 3], p: [f64; 3]| {
        let [tx, ty, tz] = cross3(&p.map(exact), &force);
        let [fx, fy, fz] = force;
        [fx, fy, fz, tx, ty, tz]
    };
    match column {
        GraspColumn::Force { contact, axis } => {
            let c = contacts.get(contact)?;
            if c.mu == 0.0 || axis > 2 {
                return None;
            }
            let mut e = [Dyadic::ZERO, Dyadic::ZERO, Dyadic::ZERO];
            e[axis] = exact(1.0);
            Some(wrench(e, c.point))
        }
        GraspColumn::Normal { contact } => {
            let c = contacts.get(contact)?;
            (c.mu == 0.0).then(|| wrench(c.normal.map(exact), c.point))
        }
        GraspColumn::Torsion { contact } => {
            let c = contacts.get(contact)?;
            (c.torsion > 0.0).then(|| {
                let [x, y, z] = c.normal.map(exact);
                [Dyadic::ZERO, Dyadic::ZERO, Dyadic::ZERO, x, y, z]
            })
        }
    }
}

/// Every column of `G`, contact by contact.
fn all_columns(contacts: &[CoulombContact]) -> Vec<GraspColumn> {
    let mut out = Vec::new();
    for (contact, c) in contacts.iter().enumerate() {
        if c.mu > 0.0 {
            out.extend((0..3).map(|axis| GraspColumn::Force { contact, axis }));
        } else {
            out.push(GraspColumn::Normal { contact });
        }
        if c.torsion > 0.0 {
            out.push(GraspColumn::Torsion { contact });
        }
    }
    out
}

/// Whether `certificate` proves force closure, exactly: one force and one torsion a
/// contact, each force in the relative interior of its cone, torsion only at soft
/// fingers, `sum (f_i, p_i x f_i) + (0, s_i n_i) = 0`, and the six columns of `G`
/// admissible and independent.
pub fn check_forces(contacts: &[CoulombContact], certificate: &CoulombForces) -> bool {
    let d = contacts.len();
    if certificate.forces.len() != d || certificate.torsions.len() != d {
        return false;
    }
    let mut total: [Dyadic; 6] = std::array::from_fn(|_| Dyadic::ZERO);
    for ((c, f), s) in contacts
        .iter()
        .zip(&certificate.forces)
        .zip(&certificate.torsions)
    {
        let n = c.normal.map(exact);
        if !strictly_inside_circular_cone(f, &n, &exact(c.mu)) {
            return false;
        }
        if c.torsion == 0.0 && s.sign() != Sign::Zero {
            return false;
        }
        let moment = cross3(&c.point.map(exact), f);
        for i in 0..3 {
            total[i] = &total[i] + &f[i];
            total[3 + i] = &(&total[3 + i] + &moment[i]) + &(s * &n[i]);
        }
    }
    if total.iter().any(|x| x.sign() != Sign::Zero) {
        return false;
    }
    let columns: Option<Vec<[Dyadic; 6]>> = certificate
        .spanning
        .iter()
        .map(|&col| grasp_column(contacts, col))
        .collect();
    columns.is_some_and(|c| independent_columns(&c).len() == 6)
}

/// Whether the twist `c = (v, w)` proves the grasp is not force closure, exactly:
/// `c != 0`, `v + w x p_i` in the dual cone of every contact, `w . n_i = 0` at every
/// soft finger.
pub fn check_twist(contacts: &[CoulombContact], c: &[Dyadic; 6]) -> bool {
    if c.iter().all(|x| x.sign() == Sign::Zero) {
        return false;
    }
    let (v, w) = twist_parts(c);
    contacts.iter().all(|k| {
        let n = k.normal.map(exact);
        let g = twist_at(&v, &w, k.point);
        let twisting = dot3(&w, &n).sign() == Sign::Zero;
        in_dual_circular_cone(&g, &n, &exact(k.mu)) && (k.torsion == 0.0 || twisting)
    })
}

/// The directions of each contact's pyramids (angles in `[0, 2 pi)`, ascending), empty
/// for a frictionless contact.
struct Directions(Vec<Vec<f64>>);

const TAU: f64 = 2.0 * std::f64::consts::PI;

impl Directions {
    fn start(contacts: &[CoulombContact]) -> Directions {
        Directions(
            contacts
                .iter()
                .map(|c| {
                    if c.mu > 0.0 {
                        (0..START_RAYS)
                            .map(|j| TAU * j as f64 / START_RAYS as f64)
                            .collect()
                    } else {
                        Vec::new()
                    }
                })
                .collect(),
        )
    }

    fn most(&self) -> usize {
        self.0.iter().map(Vec::len).max().unwrap_or(0)
    }

    /// The angular gap after each direction (to the next, around the circle).
    fn gaps(angles: &[f64]) -> Vec<f64> {
        (0..angles.len())
            .map(|j| {
                let next = angles.get(j + 1).copied().unwrap_or(angles[0] + TAU);
                next - angles[j]
            })
            .collect()
    }

    /// Adds `theta` to contact `k` unless a direction is already within `1e-15` of it.
    fn add(&mut self, k: usize, theta: f64) -> bool {
        self.add_apart(k, theta, 1e-15)
    }

    /// Adds `theta` to contact `k` unless a direction is already within `apart` of it.
    fn add_apart(&mut self, k: usize, theta: f64, apart: f64) -> bool {
        let angles = &mut self.0[k];
        if angles.len() >= MAX_RAYS {
            return false;
        }
        let theta = theta.rem_euclid(TAU);
        let near = |a: f64| {
            let d = (a - theta).abs();
            d.min(TAU - d) < apart
        };
        if angles.iter().any(|&a| near(a)) {
            return false;
        }
        let at = angles.partition_point(|&a| a < theta);
        angles.insert(at, theta);
        true
    }

    /// Halves every gap of every contact (while under [`MAX_RAYS`]).
    fn refine_everywhere(&mut self) -> bool {
        let mut added = false;
        for k in 0..self.0.len() {
            let angles = self.0[k].clone();
            if angles.is_empty() || 2 * angles.len() > MAX_RAYS {
                continue;
            }
            for (a, gap) in angles.iter().zip(Self::gaps(&angles)) {
                added |= self.add(k, a + gap / 2.0);
            }
        }
        added
    }

    /// Splits every gap more than twice as wide as a gap beside it, until none is: the
    /// circumscribed ray after a gap `a` and before a gap `b` stands out by
    /// `1 / cos(max(a, b) / 2)`, which a twist tight at a direction `D` away sees as
    /// `cos D / cos(max(a, b) / 2)`; with neighbouring gaps within a factor two that is
    /// at most `1` wherever `D` is at least the nearer gap, so the pyramid comes as close
    /// to the circle as the rays at the twist's direction do (a direction added right
    /// beside a wide gap would otherwise leave a ray standing far out just beside it).
    fn balance(&mut self) {
        for k in 0..self.0.len() {
            loop {
                let angles = self.0[k].clone();
                let count = angles.len();
                if count == 0 || count >= MAX_RAYS {
                    break;
                }
                let gaps = Self::gaps(&angles);
                let mut split = false;
                for j in 0..count {
                    let (before, after) = (gaps[(j + count - 1) % count], gaps[(j + 1) % count]);
                    if gaps[j] > 2.0 * before.min(after) {
                        split |= self.add(k, angles[j] + gaps[j] / 2.0);
                    }
                }
                if !split {
                    break;
                }
            }
        }
    }

    /// The direction nearest `theta` on contact `k` and the circumscribed radius there.
    fn nearest(&self, k: usize, theta: f64) -> (usize, f64) {
        let angles = &self.0[k];
        let distance = |a: f64| {
            let d = (a - theta.rem_euclid(TAU)).abs();
            d.min(TAU - d)
        };
        let j = (0..angles.len())
            .min_by(|&a, &b| distance(angles[a]).total_cmp(&distance(angles[b])))
            .unwrap_or(0);
        let gaps = Self::gaps(angles);
        let before = (j + angles.len() - 1) % angles.len();
        (j, outer_radius(gaps[before], gaps[j]))
    }

    /// Halves the two gaps beside the direction nearest each contact's `theta`: where
    /// the circumscribed pyramid is widest around the forces the twists point at.
    fn refine_near(&mut self, active: &[Option<f64>]) -> bool {
        let mut added = false;
        for (k, theta) in active.iter().enumerate() {
            let (Some(theta), false) = (theta, self.0[k].is_empty()) else {
                continue;
            };
            let angles = self.0[k].clone();
            let (j, _) = self.nearest(k, *theta);
            let gaps = Self::gaps(&angles);
            let before = (j + angles.len() - 1) % angles.len();
            added |= self.add(k, angles[j] + gaps[j] / 2.0);
            added |= self.add(k, angles[before] + gaps[before] / 2.0);
        }
        added
    }
}

/// The radius of the circumscribed pyramid's ray after a gap `before` and before a gap
/// `after`, against the circle's: its edges on both sides then lie outside the circle.
fn outer_radius(before: f64, after: f64) -> f64 {
    (1.0 + 2f64.powi(-40)) / libm::cos(before.max(after) / 2.0)
}

/// The inscribed (`outer = false`) or circumscribed pyramids on the directions.
fn pyramids(
    contacts: &[CoulombContact],
    directions: &Directions,
    outer: bool,
) -> Option<Vec<SpatialContact>> {
    let inner_radius = 1.0 - 2f64.powi(-40);
    contacts
        .iter()
        .zip(&directions.0)
        .map(|(c, angles)| {
            let contact = if angles.is_empty() {
                SpatialContact::with_forces(c.point, vec![c.normal]).ok()?
            } else {
                let gaps = Directions::gaps(angles);
                let turns: Vec<(f64, f64)> = (0..angles.len())
                    .map(|j| {
                        let radius = if outer {
                            outer_radius(gaps[(j + gaps.len() - 1) % gaps.len()], gaps[j])
                        } else {
                            inner_radius
                        };
                        (radius * libm::cos(angles[j]), radius * libm::sin(angles[j]))
                    })
                    .collect();
                SpatialContact::pyramid(
                    c.point,
                    c.normal,
                    c.mu,
                    tangents_at_turns(c.normal, &turns),
                )
                .ok()?
            };
            if c.torsion > 0.0 {
                contact.with_torsion(c.torsion).ok()
            } else {
                Some(contact)
            }
        })
        .collect()
}

/// The forces of the inscribed pyramids' weights, contact by contact: `sum lambda_j e_j`
/// over each contact's rays, and `s = (lambda_+ - lambda_-) g` from its torsion pair.
fn forces_of(
    contacts: &[CoulombContact],
    explanation: &super::SpatialExplanation,
    weights: &[Dyadic],
) -> (Vec<[Dyadic; 3]>, Vec<Dyadic>) {
    let zero3 = || [Dyadic::ZERO, Dyadic::ZERO, Dyadic::ZERO];
    let mut forces: Vec<[Dyadic; 3]> = contacts.iter().map(|_| zero3()).collect();
    let mut torsions: Vec<Dyadic> = contacts.iter().map(|_| Dyadic::ZERO).collect();
    for (w, lambda) in explanation.wrenches.iter().zip(weights) {
        let k = w.contact;
        match w.source {
            WrenchSource::TorsionPositive | WrenchSource::TorsionNegative => {
                let g = exact(contacts[k].torsion);
                let s = &(lambda * &g);
                torsions[k] = if w.source == WrenchSource::TorsionPositive {
                    &torsions[k] + s
                } else {
                    &torsions[k] - s
                };
            }
            _ => {
                for (f, e) in forces[k].iter_mut().zip(&w.wrench) {
                    *f = &*f + &(lambda * e);
                }
            }
        }
    }
    (forces, torsions)
}

/// Adds, on each contact whose circle the twist may not hold, the direction where
/// `g_i . f` is least on the circle; marks in `active` each contact where the
/// circumscribed pyramid's ray nearest that direction is not held (where the pyramid
/// must come closer to the circle for the twist, or one near it, to separate); whether a
/// direction was added.
fn add_violated(
    contacts: &[CoulombContact],
    directions: &mut Directions,
    active: &mut [Option<f64>],
    c: &[Dyadic; 6],
) -> bool {
    let top = c
        .iter()
        .filter_map(Dyadic::binary_exponent)
        .max()
        .unwrap_or(0);
    let c: [f64; 6] = std::array::from_fn(|i| c[i].times_power_of_two(-top).to_f64());
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut added = false;
    for (k, contact) in contacts.iter().enumerate() {
        if directions.0[k].is_empty() {
            continue;
        }
        let p = contact.point;
        let w = [c[3], c[4], c[5]];
        let turn = [
            w[1] * p[2] - w[2] * p[1],
            w[2] * p[0] - w[0] * p[2],
            w[0] * p[1] - w[1] * p[0],
        ];
        let g = [c[0] + turn[0], c[1] + turn[1], c[2] + turn[2]];
        let frame = tangents_at_turns(contact.normal, &[(1.0, 0.0), (0.0, 1.0)]);
        let (a, b) = (dot(&g, &frame[0]), dot(&g, &frame[1]));
        if a == 0.0 && b == 0.0 {
            continue;
        }
        // On the circle, g . (n + mu t(theta)) = g . n + mu (a cos + b sin), least at
        // the direction opposite to (a, b).
        let theta = libm::atan2(-b, -a);
        let (along, side) = (dot(&g, &contact.normal), contact.mu * a.hypot(b));
        if along - side <= 1e-9 * (along.abs() + side) {
            added |= directions.add_apart(k, theta, APART);
        }
        let (_, radius) = directions.nearest(k, theta);
        if along - radius * side <= 0.0 {
            active[k] = Some(theta);
        }
    }
    added
}

/// The verdict on circular cones with its certificate, or [`CoulombAnswer::Undecided`]
/// with how close the grasp is to its critical friction (module docs: the search, the
/// checks).
pub fn decide(contacts: &[CoulombContact]) -> CoulombAnswer {
    let rays = match search(contacts) {
        Ok(answer) => return answer,
        Err(rays) => rays,
    };
    let scaled = |factor: f64| -> Option<Vec<CoulombContact>> {
        contacts
            .iter()
            .map(|c| c.clone().with_mu(c.mu * factor).ok())
            .collect()
    };
    let certified = |factor: f64, verdict: bool| {
        scaled(factor).is_some_and(|g| search(&g).ok().and_then(|a| a.verdict()) == Some(verdict))
    };
    let within = [-30, -20, -10, -4]
        .map(|k| 2f64.powi(k))
        .into_iter()
        .find(|&d| certified(1.0 + d, true) && certified(1.0 - d, false));
    CoulombAnswer::Undecided(Closeness { rays, within })
}

/// The search of the module docs: a certified answer, or `Err` with the most directions
/// a contact reached.
fn search(contacts: &[CoulombContact]) -> Result<CoulombAnswer, usize> {
    let mut directions = Directions::start(contacts);
    let spanning = || -> Option<[GraspColumn; 6]> {
        let columns = all_columns(contacts);
        let entries: Option<Vec<[Dyadic; 6]>> =
            columns.iter().map(|&c| grasp_column(contacts, c)).collect();
        let chosen = independent_columns(&entries?);
        (chosen.len() == 6).then(|| std::array::from_fn(|i| columns[chosen[i]]))
    };
    for _ in 0..MAX_ROUNDS {
        let mut active: Vec<Option<f64>> = vec![None; contacts.len()];
        let Some(inner) = pyramids(contacts, &directions, false) else {
            break;
        };
        let mut added = false;
        let e = explain(&inner);
        match &e.certificate {
            SpatialCertificate::Weights(weights) => {
                let (forces, torsions) = forces_of(contacts, &e, weights);
                if let Some(spanning) = spanning() {
                    let certificate = CoulombForces {
                        forces,
                        torsions,
                        spanning,
                    };
                    if check_forces(contacts, &certificate) {
                        return Ok(CoulombAnswer::ForceClosure(certificate));
                    }
                }
                // Unreachable with inscribed rays; refined below all the same.
            }
            SpatialCertificate::Twist(c) => {
                if check_twist(contacts, c) {
                    return Ok(CoulombAnswer::NotForceClosure(c.clone()));
                }
                added |= add_violated(contacts, &mut directions, &mut active, c);
            }
        }
        if let Some(outer) = pyramids(contacts, &directions, true) {
            if !super::is_force_closure(&outer) {
                if let SpatialCertificate::Twist(c) = explain(&outer).certificate {
                    if check_twist(contacts, &c) {
                        return Ok(CoulombAnswer::NotForceClosure(c));
                    }
                    added |= add_violated(contacts, &mut directions, &mut active, &c);
                }
            }
        }
        let settled = active.iter().enumerate().all(|(k, theta)| {
            theta.is_none_or(|t| {
                directions.0[k].is_empty() || directions.nearest(k, t).1 - 1.0 < CLOSE
            })
        });
        if settled && active.iter().any(Option::is_some) {
            // The circumscribed rays where the twists point are as close to the circles
            // as the inscribed ones (`2^-40` inside): more directions cannot help.
            break;
        }
        let refined = directions.refine_near(&active);
        if !added && !refined {
            // The twists point nowhere new and no contact is marked: the circumscribed
            // pyramids stand out too far somewhere else. Halve every gap.
            if !directions.refine_everywhere() {
                break;
            }
        }
        directions.balance();
    }
    Err(directions.most())
}

/// The minimal friction of circular cones shared by every contact, certified at both ends.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
#[allow(
    clippy::large_enum_variant,
    reason = "one value per call, read once: boxing would only add an indirection"
)]
pub enum CoulombFriction {
    /// Force closure without friction (`mu = 0` at every contact), certified.
    Frictionless(CoulombForces),
    /// `mu*` lies in `(lower, upper]`: not force closure at `lower`, force closure at
    /// `upper`, each with its certificate. `upper - lower <= 2^-bits` unless the grasp's
    /// critical friction could only be bracketed more coarsely (its [`Closeness`]).
    Interval {
        /// A friction at which the grasp is not force closure.
        lower: f64,
        /// A friction at which it is.
        upper: f64,
        /// The twist at `lower`.
        not_at_lower: [Dyadic; 6],
        /// The forces at `upper`.
        at_upper: CoulombForces,
    },
    /// Not force closure at any friction: a twist whose `g_i` lies along every normal
    /// (in every dual cone, whatever `mu`).
    NoFrictionSuffices([Dyadic; 6]),
    /// Not force closure up to `mu = 2^64` with no twist found that holds for every
    /// `mu`, or a bracket end not certified.
    Unknown,
}

/// The grasp with every contact's friction `mu`.
fn with_shared_mu(contacts: &[CoulombContact], mu: f64) -> Option<Vec<CoulombContact>> {
    contacts
        .iter()
        .map(|c| c.clone().with_mu(mu).ok())
        .collect()
}

/// Whether the twist holds at every friction: `g_i` a non-negative multiple of `n_i` at
/// every contact (its tangential part exactly zero), torsion as [`check_twist`].
fn holds_for_every_mu(contacts: &[CoulombContact], c: &[Dyadic; 6]) -> bool {
    // The dual cone of `mu` shrinks to the normal's ray as `mu` grows; being in it for
    // every `mu` is being on that ray, which `check_twist` at a `mu` whose square
    // overflows no exact arithmetic cannot tell apart: test the tangential part itself.
    let (v, w) = twist_parts(c);
    check_twist(contacts, c)
        && contacts.iter().all(|k| {
            cross3(&twist_at(&v, &w, k.point), &k.normal.map(exact))
                .iter()
                .all(|x| x.sign() == Sign::Zero)
        })
}

/// The minimal friction `mu*` shared by every contact on circular cones, as an interval
/// of width at most `2^-bits` (`bits` up to 40) certified at both ends: bisection on the
/// certified answers of [`decide`], after the ends `0` and a power of two that holds.
///
/// ```
/// use forceclosure::spatial::coulomb::{minimal_friction, CoulombContact, CoulombFriction};
/// // Two soft fingers at (0, 0, 0) and (0.3, 0, 1) along z: mu* = tan(alpha) = 0.3.
/// let pair = [
///     CoulombContact::new([0.0; 3], [0.0, 0.0, 1.0], 1.0)?.with_torsion(0.1)?,
///     CoulombContact::new([0.3, 0.0, 1.0], [0.0, 0.0, -1.0], 1.0)?.with_torsion(0.1)?,
/// ];
/// let CoulombFriction::Interval { lower, upper, .. } = minimal_friction(&pair, 20) else {
///     panic!("an interval");
/// };
/// assert!(lower < 0.3 && 0.3 <= upper && upper - lower <= 2f64.powi(-20));
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
pub fn minimal_friction(contacts: &[CoulombContact], bits: u32) -> CoulombFriction {
    let bits = bits.min(40);
    let at = |mu: f64| with_shared_mu(contacts, mu).map(|g| decide(&g));
    let (mut lower, mut not_at_lower) = match at(0.0) {
        Some(CoulombAnswer::ForceClosure(f)) => return CoulombFriction::Frictionless(f),
        Some(CoulombAnswer::NotForceClosure(c)) => (0.0, c),
        _ => return CoulombFriction::Unknown,
    };
    let mut upper = 1.0f64;
    let mut at_upper = loop {
        match at(upper) {
            Some(CoulombAnswer::ForceClosure(f)) => break f,
            Some(CoulombAnswer::NotForceClosure(c)) => {
                if holds_for_every_mu(contacts, &c) {
                    return CoulombFriction::NoFrictionSuffices(c);
                }
                (lower, not_at_lower) = (upper, c);
                if upper >= 2f64.powi(64) {
                    return CoulombFriction::Unknown;
                }
                upper *= 2.0;
            }
            // Exactly at the critical friction: any more holds.
            Some(CoulombAnswer::Undecided(_)) if upper < 2f64.powi(64) => upper *= 2.0,
            _ => return CoulombFriction::Unknown,
        }
    };
    let width = 2f64.powi(-(bits as i32));
    while upper - lower > width {
        let mid = lower + (upper - lower) / 2.0;
        if mid <= lower || mid >= upper {
            break;
        }
        match at(mid) {
            Some(CoulombAnswer::ForceClosure(f)) => (upper, at_upper) = (mid, f),
            Some(CoulombAnswer::NotForceClosure(c)) => (lower, not_at_lower) = (mid, c),
            Some(CoulombAnswer::Undecided(Closeness {
                within: Some(d), ..
            })) => {
                // The critical friction is within `d` of `mid`: both sides certified there.
                let (below, above) = (mid * (1.0 - d), mid * (1.0 + d));
                if let (
                    Some(CoulombAnswer::NotForceClosure(c)),
                    Some(CoulombAnswer::ForceClosure(f)),
                ) = (
                    at(below).filter(|_| below > lower),
                    at(above).filter(|_| above < upper),
                ) {
                    (lower, not_at_lower, upper, at_upper) = (below, c, above, f);
                }
                break;
            }
            _ => break,
        }
    }
    CoulombFriction::Interval {
        lower,
        upper,
        not_at_lower,
        at_upper,
    }
}
