//! Spatial grasps: contacts in `R^3` with friction pyramids (or primitive forces given
//! outright) and soft-finger torsion, force closure in wrench space `R^6`, decided
//! exactly on the `f64` values, with a certificate either way.
//!
//! A contact at `p` with primitive forces `e` (the rays `n + mu t_j` of its pyramid, each
//! computed exactly: `mu t_j` is a product of two `f64` values) gives the primitive
//! wrenches `(e, p x e)`; a soft finger of torsion `g` adds `(0, +g n)` and `(0, -g n)`.
//! The grasp is **force closure** when those wrenches positively span `R^6`, strictly, as
//! in the plane (a grasp whose only equilibria use forces on the pyramids' edges or
//! facets is not). The design notes (`spatial-notes.md`) give the three equivalent
//! statements; the certificates are the second and the third:
//!
//! * force closure: the wrenches span `R^6` and strictly positive weights `lambda` have
//!   `sum lambda_j w_j = 0` exactly ([`SpatialCertificate::Weights`]);
//! * not force closure: a twist `c != 0` with `c . w >= 0` for every primitive wrench,
//!   exactly ([`SpatialCertificate::Twist`]); the external wrench `-c` (read as a wrench)
//!   is one the grasp cannot resist.
//!
//! [`is_force_closure`] runs a floating-point phase 1 of the simplex method and certifies
//! what it ends on with the planar predicates' error bound (`spatial/fast.rs`: Krawczyk's
//! bound for the weights, a twist moved into the interior of the separating cone for the
//! rest; the few products it cannot certify, exact zeros mostly, in dyadic arithmetic);
//! whatever it cannot certify, and [`explain`] always, goes to the exact phase 1,
//! fraction-free in integers (`spatial/exact.rs`), which also gives the certificate.
//! About 3.4 us at the median for a random grasp of four contacts of eight rays, against
//! about 2 ms for the exact path alone (`forceclosure bench`, spatial line).
//! The `forceclosure-reference` crate holds an independent brute force and exact checkers
//! of both certificates, which the tests hold this module to.
//!
//! ```
//! use forceclosure::spatial::{is_force_closure, SpatialContact};
//! // Two soft fingers squeezing along z: force closure with friction and torsion...
//! let finger = |z: f64, nz: f64, g: f64| {
//!     SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], 0.5, 4)?.with_torsion(g)
//! };
//! let soft = [finger(0.0, 1.0, 0.1)?, finger(1.0, -1.0, 0.1)?];
//! assert!(is_force_closure(&soft));
//! // ...never with two hard ones (the rotation about the line through them).
//! let hard = [finger(0.0, 1.0, 0.0)?, finger(1.0, -1.0, 0.0)?];
//! assert!(!is_force_closure(&hard));
//! # Ok::<(), forceclosure::spatial::SpatialInputError>(())
//! ```

mod contact;
pub mod coulomb;
mod exact;
mod fast;
mod friction;
mod hull;
pub mod quality;

pub use contact::{
    pyramid_tangents, ContactForces, SpatialContact, SpatialField, SpatialInputError,
};
pub use friction::minimal_friction;

use crate::predicates::spatial::WrenchLeaves;
use crate::predicates::Dyadic;
use dashu_int::IBig;

/// Where a primitive wrench comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum WrenchSource {
    /// The ray `n + mu t_j` of the contact's pyramid (`j` 0-based).
    Ray(usize),
    /// The contact's `j`-th given force.
    Force(usize),
    /// The torque `(0, +g n)`.
    TorsionPositive,
    /// The torque `(0, -g n)`.
    TorsionNegative,
}

/// A primitive wrench, exact: `(f, p x f)` or a pure torque.
#[derive(Clone, Debug, PartialEq)]
pub struct PrimitiveWrench {
    /// The contact (0-based).
    pub contact: usize,
    /// Which of the contact's wrenches.
    pub source: WrenchSource,
    /// The force and the moment about the coordinate origin, `(fx, fy, fz, tx, ty, tz)`.
    pub wrench: [Dyadic; 6],
}

/// The certificate of a verdict, exact.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum SpatialCertificate {
    /// Force closure: one strictly positive weight per primitive wrench (in the order of
    /// [`SpatialExplanation::wrenches`]) with `sum weights_j w_j = 0`, the wrenches
    /// spanning `R^6`.
    Weights(Vec<Dyadic>),
    /// Not force closure: a twist `c != 0` with `c . w >= 0` for every primitive wrench.
    Twist([Dyadic; 6]),
}

/// The verdict, the wrenches it was decided on, and its certificate.
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialExplanation {
    /// Whether the grasp is force closure.
    pub force_closure: bool,
    /// Every primitive wrench, contact by contact.
    pub wrenches: Vec<PrimitiveWrench>,
    /// Why.
    pub certificate: SpatialCertificate,
}

/// The exact primitive wrenches of the contacts, contact by contact: the rays (or given
/// forces) in order, then the two torsion torques of a soft finger (`g > 0`).
pub fn primitive_wrenches(contacts: &[SpatialContact]) -> Vec<PrimitiveWrench> {
    let exact = |x: f64| Dyadic::from_f64(x).unwrap_or(Dyadic::ZERO);
    let mut out = Vec::new();
    for (k, c) in contacts.iter().enumerate() {
        let p = c.point().map(exact);
        let n = c.normal().map(exact);
        let force = |e: [Dyadic; 3], source| {
            let moment = [
                &(&p[1] * &e[2]) - &(&p[2] * &e[1]),
                &(&p[2] * &e[0]) - &(&p[0] * &e[2]),
                &(&p[0] * &e[1]) - &(&p[1] * &e[0]),
            ];
            let [fx, fy, fz] = e;
            let [tx, ty, tz] = moment;
            PrimitiveWrench {
                contact: k,
                source,
                wrench: [fx, fy, fz, tx, ty, tz],
            }
        };
        match c.forces() {
            ContactForces::Pyramid { mu, tangents } => {
                let mu = exact(*mu);
                for (j, t) in tangents.iter().enumerate() {
                    let e = std::array::from_fn(|i| &n[i] + &(&mu * &exact(t[i])));
                    out.push(force(e, WrenchSource::Ray(j)));
                }
            }
            ContactForces::Given(forces) => {
                for (j, f) in forces.iter().enumerate() {
                    out.push(force(f.map(exact), WrenchSource::Force(j)));
                }
            }
        }
        if c.torsion() > 0.0 {
            let g = exact(c.torsion());
            for (sign, source) in [
                (Dyadic::from_f64(1.0), WrenchSource::TorsionPositive),
                (Dyadic::from_f64(-1.0), WrenchSource::TorsionNegative),
            ] {
                let s = sign.unwrap_or(Dyadic::ZERO);
                let torque: [Dyadic; 3] = std::array::from_fn(|i| &(&s * &g) * &n[i]);
                let [tx, ty, tz] = torque;
                out.push(PrimitiveWrench {
                    contact: k,
                    source,
                    wrench: [Dyadic::ZERO, Dyadic::ZERO, Dyadic::ZERO, tx, ty, tz],
                });
            }
        }
    }
    out
}

/// The wrenches as integer columns ([`crate::predicates::spatial::integer_columns`]).
fn integer_columns(wrenches: &[PrimitiveWrench]) -> Vec<[IBig; 6]> {
    crate::predicates::spatial::integer_columns(wrenches.iter().map(|w| &w.wrench))
}

/// Whether the contacts are force closure in `R^6`, exactly, with the wrenches and the
/// certificate ([`SpatialCertificate`]).
///
/// ```
/// use forceclosure::spatial::{explain, SpatialCertificate, SpatialContact};
/// let c = [SpatialContact::with_forces([0.0; 3], vec![[1.0, 0.0, 0.0]])?];
/// let e = explain(&c);
/// assert!(!e.force_closure);
/// assert!(matches!(e.certificate, SpatialCertificate::Twist(_)));
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
pub fn explain(contacts: &[SpatialContact]) -> SpatialExplanation {
    let wrenches = primitive_wrenches(contacts);
    let columns = integer_columns(&wrenches);
    let integer = |x: IBig| Dyadic::from_parts(x, 0);
    let (force_closure, certificate) = match exact::decide(&columns) {
        exact::Decision::Weights(w) => (
            true,
            SpatialCertificate::Weights(w.into_iter().map(integer).collect()),
        ),
        exact::Decision::Twist(c) => (false, SpatialCertificate::Twist(c.map(integer))),
    };
    SpatialExplanation {
        force_closure,
        wrenches,
        certificate,
    }
}

/// Whether the contacts are force closure in `R^6`, exactly ([`explain`] for why, and the
/// certificate).
///
/// A floating-point phase 1 proposes a basis and the error bound of the planar
/// predicates' filter certifies what makes it a proof (Krawczyk's bound on `B^-1 b > 0`
/// for force closure, the signs of `c . w` for a separating twist `c`); whatever it
/// cannot certify, the exact simplex decides, as [`explain`] does.
pub fn is_force_closure(contacts: &[SpatialContact]) -> bool {
    is_force_closure_from(contacts, &mut SearchHints::default())
}

/// The final bases of a search's exact decisions (the minimal friction's, over nearby
/// grasps): the last one that proved force closure, the last one that proved the
/// opposite, and which came last.
#[derive(Default)]
pub(super) struct SearchHints {
    holds: Vec<usize>,
    fails: Vec<usize>,
    last_held: bool,
}

impl SearchHints {
    /// A basis the floating-point stage certified feasible on a nearby grasp: the next
    /// exact decision checks it first.
    pub(super) fn stage_held(&mut self, basis: [usize; 6]) {
        self.holds.clear();
        self.holds.extend(basis);
    }
}

/// [`is_force_closure`], for a search over nearby grasps: each of the hints' two bases
/// checked alone first (a proof here too, the usual case between two nearby grasps:
/// near the boundary a bisection's verdicts alternate, and the basis of the other verdict
/// is the one from two steps back), then the exact simplex (when it is needed) from the
/// latest final basis (else the stage's), a few pivots instead of a dozen from the
/// artificial basis; its final basis goes into the hints.
fn is_force_closure_from(contacts: &[SpatialContact], hints: &mut SearchHints) -> bool {
    let candidate = match fast::find(contacts) {
        fast::Finding::Certified(verdict) => return verdict,
        fast::Finding::Candidate(basis) => Some(basis),
        fast::Finding::Nothing => None,
    };
    let columns = integer_columns(&primitive_wrenches(contacts));
    // The verdict a kept basis proves here, if it does: the latest one first.
    let proof = |held: bool| match held {
        true => exact::feasible_basis(&columns, &hints.holds).then_some(true),
        false => exact::separating_five(&columns, &hints.fails).then_some(false),
    };
    if let Some(verdict) = proof(hints.last_held).or_else(|| proof(!hints.last_held)) {
        return verdict;
    }
    let mut start = if hints.last_held {
        hints.holds.clone()
    } else {
        hints.fails.clone()
    };
    if let Some(basis) = candidate {
        // The stage's basis checked alone first: when it is feasible, exactly, that is the
        // proof of force closure, for a small part of the simplex's work.
        if exact::feasible_basis(&columns, &basis) {
            return true;
        }
        if start.is_empty() {
            start.extend(basis);
        }
    }
    let holds = matches!(
        exact::decide_from(&columns, &mut start),
        exact::Decision::Weights(_)
    );
    if holds {
        hints.holds = start;
    } else {
        hints.fails = start;
    }
    hints.last_held = holds;
    holds
}

/// [`is_force_closure`] of each grasp, in order, on this thread.
///
/// ```
/// use forceclosure::spatial::{is_force_closure, is_force_closure_all};
/// let grasps = forceclosure::sampling::random_spatial_grasps(50, 4, 8, 1);
/// let verdicts = is_force_closure_all(&grasps);
/// assert!(verdicts.iter().zip(&grasps).all(|(&v, g)| v == is_force_closure(g)));
/// ```
pub fn is_force_closure_all<G: AsRef<[SpatialContact]>>(grasps: &[G]) -> Vec<bool> {
    grasps
        .iter()
        .map(|g| is_force_closure(g.as_ref()))
        .collect()
}

/// [`is_force_closure_all`] on all cores (rayon's global pool), results in input order.
///
/// ```
/// use forceclosure::spatial::{is_force_closure_all, par_is_force_closure_all};
/// let grasps = forceclosure::sampling::random_spatial_grasps(200, 4, 8, 2);
/// assert_eq!(par_is_force_closure_all(&grasps), is_force_closure_all(&grasps));
/// ```
#[cfg(feature = "parallel")]
pub fn par_is_force_closure_all<G: AsRef<[SpatialContact]> + Sync>(grasps: &[G]) -> Vec<bool> {
    use rayon::prelude::*;
    grasps
        .par_iter()
        .with_min_len(256)
        .map(|g| is_force_closure(g.as_ref()))
        .collect()
}

/// The verdict of [`is_force_closure`]'s floating-point stage alone, when it certifies
/// one (`None`: the exact simplex decides): exact like every verdict here, for a benchmark
/// that counts how often the stage declines.
///
/// ```
/// use forceclosure::spatial::{decide_in_floating_point, is_force_closure};
/// for g in forceclosure::sampling::random_spatial_grasps(20, 4, 8, 3) {
///     if let Some(v) = decide_in_floating_point(&g) {
///         assert_eq!(v, is_force_closure(&g));
///     }
/// }
/// ```
pub fn decide_in_floating_point(contacts: &[SpatialContact]) -> Option<bool> {
    fast::decide(contacts)
}

/// The leaves of every primitive wrench, in the order of [`primitive_wrenches`], in `out`
/// (cleared first).
fn wrench_leaves_into(contacts: &[SpatialContact], out: &mut Vec<WrenchLeaves>) {
    out.clear();
    for c in contacts {
        let (p, n) = (c.point(), c.normal());
        match c.forces() {
            ContactForces::Pyramid { mu, tangents } => {
                out.extend(
                    tangents
                        .iter()
                        .map(|&t| WrenchLeaves::Ray { p, n, mu: *mu, t }),
                );
            }
            ContactForces::Given(forces) => {
                out.extend(forces.iter().map(|&f| WrenchLeaves::Force { p, f }));
            }
        }
        if c.torsion() > 0.0 {
            let g = c.torsion();
            out.push(WrenchLeaves::Torsion {
                n,
                g,
                negative: false,
            });
            out.push(WrenchLeaves::Torsion {
                n,
                g,
                negative: true,
            });
        }
    }
}
