//! Spatial grasp quality: the Ferrari-Canny L1 epsilon in wrench space `R^6`, and the L1
//! hull's volume, defined so that anyone can recompute them.
//!
//! With a reference point `r` (default the centroid of the contact points) and a
//! characteristic length `L` (default the largest distance from `r` to a contact, or 1 if
//! every contact is at `r`), as in the planar measures (`crate::quality`), each contact
//! at `p` with inward normal `n` gives, per unit normal force:
//!
//! * for each ray of its pyramid, the force `f_j = n / |n| + mu t_j / |n|` (with tangents
//!   orthogonal to `n` and as long as it, the unit normal force plus a tangential force of
//!   `mu`);
//! * for each force given outright, that force as given (the user's own unit);
//! * at a soft finger of torsion `g`, the pure torques `+- g n / |n|`;
//!
//! and the wrenches `(f, (p - r) x f / L)` (torques, the torsion's included, divided by
//! `L`). Then:
//!
//! * `epsilon_l1` is the distance from the origin to the boundary of the convex hull of
//!   those wrenches (the largest ball about the origin the grasp can resist in every
//!   direction with a total normal force of 1): exactly `0` when the grasp is not force
//!   closure, decided by the exact test ([`super::is_force_closure`]), never negative
//!   (a grasp so near losing force closure that the rounded wrenches' hull misses the
//!   origin has 0 too);
//! * `l1_volume` is the hull's volume, for every grasp (a hull that spans no volume has 0);
//! * [`epsilon_linf`] is the same distance for the Minkowski sum over the contacts of
//!   `conv{0, w_1, .., w_k}` (every contact's normal force at most 1 at once), exactly `0`
//!   when not force closure, between the L1 epsilon and `d` times it otherwise.
//!
//! [`quality`] builds the whole hull (the volume needs it); [`epsilon_l1`] alone grows the
//! hull towards the origin only, and [`epsilon_linf`] grows the sum's hull from its
//! support points (it has up to `(k + 1)^d` vertices and is never written out).
//!
//! The hull (`spatial/hull.rs`) is built on exact side tests on the rounded wrenches, so
//! its facets are those of the wrenches as rounded, coplanar wrenches, repeats and zero
//! torsion included. The epsilon is the least over its facets of the distance from the
//! origin to the facet's hyperplane: bracketed for every facet from the filter's normal and
//! error bound, and the facets whose bracket could hold the least recomputed from the
//! exact normal, so that the value is that distance to within a few rounding errors however
//! thin the facets are. The volume is the sum of the facets' simplices from the wrenches'
//! centroid, in `f64`.
//!
//! Contact points, lengths, friction and forces of any size are scaled by powers of two
//! before the wrenches are formed, and the wrenches to a largest component in `[1, 2)`,
//! with components below `2^-60` of it set to zero (far below the measures' rounding;
//! the hull's filter needs every coordinate zero or above `2^-64`). In the normal range every
//! scaling is exact, and the measures are those of the unscaled formulas; a measure beyond
//! the largest `f64` is `inf`.
//!
//! ```
//! use forceclosure::spatial::{quality::{quality, SpatialQualityFrame}, SpatialContact};
//! // Two soft fingers squeezing a box along z, with friction and torsion.
//! let finger = |z: f64, nz: f64| {
//!     SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], 0.5, 4)?.with_torsion(0.1)
//! };
//! let grasp = [finger(-1.0, 1.0)?, finger(1.0, -1.0)?];
//! let q = quality(&grasp, &SpatialQualityFrame::default());
//! assert!(q.epsilon_l1 > 0.0 && q.l1_volume > 0.0);
//! // Without torsion the two fingers cannot resist a twist about their line.
//! let hard = [
//!     SpatialContact::with_sides([0.0, 0.0, -1.0], [0.0, 0.0, 1.0], 0.5, 4)?,
//!     SpatialContact::with_sides([0.0, 0.0, 1.0], [0.0, 0.0, -1.0], 0.5, 4)?,
//! ];
//! assert_eq!(quality(&hard, &SpatialQualityFrame::default()).epsilon_l1, 0.0);
//! # Ok::<(), forceclosure::spatial::SpatialInputError>(())
//! ```

use super::hull::{hull_facets, vertices, Facet};
use super::{ContactForces, SpatialContact};
use crate::portable::{binary_exponent, hypot, times_power_of_two};
use crate::predicates::hyperplane::Point6;
use thiserror::Error;

/// Where moments are taken and how torques are scaled to forces; validated.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SpatialQualityFrame {
    reference: Option<[f64; 3]>,
    length: Option<f64>,
}

/// Why values do not make a quality frame.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum FrameError {
    /// A reference coordinate that is NaN or infinite.
    #[error("reference point[{index}]: {value} is not a finite number")]
    Reference {
        /// The coordinate (0-based).
        index: usize,
        /// The value.
        value: f64,
    },
    /// A length that is not a positive finite number.
    #[error("length: {0} is not a positive finite number")]
    Length(f64),
}

impl SpatialQualityFrame {
    /// Moments about `reference` instead of the centroid of the contact points.
    ///
    /// # Errors
    /// A coordinate that is not finite.
    pub fn about(self, reference: [f64; 3]) -> Result<Self, FrameError> {
        if let Some((index, &value)) = reference.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(FrameError::Reference { index, value });
        }
        Ok(SpatialQualityFrame {
            reference: Some(reference),
            ..self
        })
    }

    /// Torques divided by `length` instead of the largest distance from the reference
    /// point to a contact.
    ///
    /// # Errors
    /// A length that is zero, negative or not finite.
    pub fn with_length(self, length: f64) -> Result<Self, FrameError> {
        if !(length.is_finite() && length > 0.0) {
            return Err(FrameError::Length(length));
        }
        Ok(SpatialQualityFrame {
            length: Some(length),
            ..self
        })
    }

    /// The reference point, if one was set.
    pub fn reference(&self) -> Option<[f64; 3]> {
        self.reference
    }

    /// The length, if one was set.
    pub fn length(&self) -> Option<f64> {
        self.length
    }
}

/// The L1 and L-infinity epsilons of a spatial grasp and its L1 hull's volume. Each is
/// `f64::INFINITY` when it exceeds the largest `f64`, and finite otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialQuality {
    /// Distance from the origin to the boundary of the hull of the unit-normal-force
    /// wrenches; 0 when not force closure.
    pub epsilon_l1: f64,
    /// The same for the Minkowski sum of the contacts' wrench sets ([`epsilon_linf`]); 0
    /// when not force closure.
    pub epsilon_linf: f64,
    /// The volume of that hull, force closure or not.
    pub l1_volume: f64,
}

/// A number `m 2^e` with `m` of moderate size: wrench components before the common scaling,
/// so that no intermediate leaves `f64` whatever the inputs' sizes.
#[derive(Clone, Copy, Debug)]
struct Scaled {
    m: f64,
    e: i32,
}

impl Scaled {
    /// `x` as `m 2^e`, `m` in `[1, 2)` in magnitude (or zero).
    fn of(x: f64) -> Scaled {
        let e = binary_exponent(x);
        Scaled {
            m: times_power_of_two(x, -e),
            e,
        }
    }

    fn value_at(self, e: i32) -> f64 {
        times_power_of_two(self.m, self.e.saturating_sub(e))
    }

    fn mul(self, o: Scaled) -> Scaled {
        Scaled {
            m: self.m * o.m,
            e: self.e + o.e,
        }
    }

    fn add(self, o: Scaled) -> Scaled {
        let e = self.e.max(o.e);
        Scaled {
            m: self.value_at(e) + o.value_at(e),
            e,
        }
    }
}

/// Three `Scaled` values at their largest exponent: `(v 2^-e, e)`.
fn common(v: [Scaled; 3]) -> ([f64; 3], i32) {
    let e = v
        .iter()
        .filter(|s| s.m != 0.0)
        .map(|s| s.e)
        .max()
        .unwrap_or(0);
    (v.map(|s| s.value_at(e)), e)
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm3(a: &[f64; 3]) -> f64 {
    hypot(hypot(a[0], a[1]), a[2])
}

/// The unit-normal-force wrenches of the grasp (see the module docs), scaled by one power
/// of two to a largest component in `[1, 2)`, tiny components flushed to zero; with that
/// power `2^s` (the true wrenches are these over `2^s`).
///
/// ```
/// use forceclosure::spatial::{quality::{quality_wrenches, SpatialQualityFrame}, SpatialContact};
/// let c = [
///     SpatialContact::with_sides([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 0.5, 4)?,
///     SpatialContact::with_sides([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.5, 4)?,
/// ];
/// let (w, s) = quality_wrenches(&c, &SpatialQualityFrame::default());
/// assert_eq!(w.len(), 8);
/// // The first ray of the first contact: the unit normal -x plus half its first tangent
/// // (0, 0, -1), and its moment about the centroid (the origin), over L = 1.
/// assert_eq!(w[0].map(|x| x / 2f64.powi(s)), [-1.0, 0.0, -0.5, 0.0, 0.5, 0.0]);
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
pub fn quality_wrenches(
    contacts: &[SpatialContact],
    frame: &SpatialQualityFrame,
) -> (Vec<[f64; 6]>, i32) {
    // Points (and a given reference and length) to about 1: exact, and every difference
    // stays finite.
    let extent = contacts
        .iter()
        .flat_map(|c| c.point())
        .chain(frame.reference.into_iter().flatten())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let shift = -binary_exponent(extent);
    let scaled = |p: [f64; 3]| p.map(|x| times_power_of_two(x, shift));
    let points: Vec<[f64; 3]> = contacts.iter().map(|c| scaled(c.point())).collect();
    let r = frame.reference.map(scaled).unwrap_or_else(|| {
        let n = points.len().max(1) as f64;
        points
            .iter()
            .fold([0.0; 3], |s, p| [0, 1, 2].map(|k| s[k] + p[k] / n))
    });
    let length = frame.length.map_or_else(
        || {
            let l = points
                .iter()
                .map(|p| norm3(&[p[0] - r[0], p[1] - r[1], p[2] - r[2]]))
                .fold(0.0f64, f64::max);
            Scaled::of(if l > 0.0 { l } else { 1.0 })
        },
        |l| Scaled {
            e: binary_exponent(l) + shift,
            ..Scaled::of(l)
        },
    );
    let mut raw: Vec<[Scaled; 6]> = Vec::new();
    for (c, p) in contacts.iter().zip(&points) {
        let n = c.normal();
        let bn = binary_exponent(n.iter().fold(0.0f64, |m, x| m.max(x.abs())));
        let ns = n.map(|x| times_power_of_two(x, -bn));
        let len = norm3(&ns);
        let unit = ns.map(|x| Scaled::of(x / len));
        // |n| = len 2^bn: t / |n| = (t 2^-bt / len) 2^(bt - bn).
        let per_normal = |v: [f64; 3]| -> [Scaled; 3] {
            let bt = binary_exponent(v.iter().fold(0.0f64, |m, x| m.max(x.abs())));
            v.map(|x| {
                let s = Scaled::of(times_power_of_two(x, -bt) / len);
                Scaled {
                    e: s.e + bt - bn,
                    ..s
                }
            })
        };
        let rel = [p[0] - r[0], p[1] - r[1], p[2] - r[2]];
        let mut wrench = |f: [Scaled; 3]| {
            let (fc, e) = common(f);
            let t = cross(&rel, &fc).map(|x| {
                let s = Scaled::of(x / length.m);
                Scaled {
                    e: s.e + e - length.e,
                    ..s
                }
            });
            raw.push([f[0], f[1], f[2], t[0], t[1], t[2]]);
        };
        match c.forces() {
            ContactForces::Pyramid { mu, tangents } => {
                let mu = Scaled::of(*mu);
                for t in tangents {
                    let s = per_normal(*t);
                    wrench(std::array::from_fn(|k| unit[k].add(mu.mul(s[k]))));
                }
            }
            ContactForces::Given(forces) => {
                for f in forces {
                    wrench(f.map(Scaled::of));
                }
            }
        }
        if c.torsion() > 0.0 {
            let g = Scaled::of(c.torsion());
            let zero = Scaled { m: 0.0, e: 0 };
            for sign in [1.0, -1.0] {
                let t = unit.map(|u| {
                    let s = g.mul(u);
                    let q = Scaled::of(sign * s.m / length.m);
                    // The length is in the scaled points' units, the torsion is not: the
                    // points' factor 2^shift, which the forces' torques carry, is put in.
                    Scaled {
                        e: q.e + s.e - length.e + shift,
                        ..q
                    }
                });
                raw.push([zero, zero, zero, t[0], t[1], t[2]]);
            }
        }
    }
    let top = raw
        .iter()
        .flatten()
        .filter(|s| s.m != 0.0)
        .map(|s| s.e + binary_exponent(s.m))
        .max()
        .unwrap_or(0);
    let floor = 2f64.powi(-60);
    let wrenches = raw
        .iter()
        .map(|w| {
            w.map(|s| {
                let y = s.value_at(top);
                if y.abs() < floor {
                    0.0
                } else {
                    y
                }
            })
        })
        .collect();
    (wrenches, -top)
}

/// The L1 epsilon and the volume of a spatial grasp, in the default frame or a given one.
/// See the module docs for the definitions.
pub fn quality(contacts: &[SpatialContact], frame: &SpatialQualityFrame) -> SpatialQuality {
    let (points, s) = quality_wrenches(contacts, frame);
    let Some(mut facets) = hull_facets(&points) else {
        return SpatialQuality {
            epsilon_l1: 0.0,
            epsilon_linf: 0.0,
            l1_volume: 0.0,
        };
    };
    let volume = volume(&points, &facets);
    let (epsilon, linf) = if super::is_force_closure(contacts) {
        (
            least_distance(&points, &mut facets),
            linf_of_force_closure(contacts, &points, s),
        )
    } else {
        (0.0, 0.0)
    };
    SpatialQuality {
        epsilon_l1: times_power_of_two(epsilon, -s),
        epsilon_linf: linf,
        l1_volume: times_power_of_two(volume, -6 * s),
    }
}

/// The L1 epsilon alone, without the volume: [`quality`]'s `epsilon_l1` (the same
/// definition, exact verdict and refinement of the nearest facets' offsets, so the same
/// value to a few rounding errors; where the origin lies within rounding of the rounded
/// hull's boundary, both are at the wrenches' rounding level and may differ there, the
/// two hulls' slivers differing). The hull is grown towards the origin only: faces are
/// added where they could be nearer the origin than every face so far (the expanding
/// polytope of GJK's EPA: on the exact conflict graph up to 48 wrenches, from the
/// wrenches' support points along the faces' normals above), so a grasp builds a
/// fraction of its hull: about a sixth of the whole hull's time for 4 contacts x 8 rays
/// (`forceclosure bench` prints both).
///
/// ```
/// use forceclosure::spatial::{quality::{epsilon_l1, quality, SpatialQualityFrame}, SpatialContact};
/// let finger = |z: f64, nz: f64| {
///     SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], 0.5, 4)?.with_torsion(0.1)
/// };
/// let grasp = [finger(-1.0, 1.0)?, finger(1.0, -1.0)?];
/// let frame = SpatialQualityFrame::default();
/// let alone = epsilon_l1(&grasp, &frame);
/// let both = quality(&grasp, &frame).epsilon_l1;
/// assert!(alone > 0.0 && (alone - both).abs() <= 1e-14 * both);
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
pub fn epsilon_l1(contacts: &[SpatialContact], frame: &SpatialQualityFrame) -> f64 {
    if !super::is_force_closure(contacts) {
        return 0.0;
    }
    let (points, s) = quality_wrenches(contacts, frame);
    let by_support = points.len() > SUPPORT_GROWTH_ABOVE;
    times_power_of_two(l1_grown(&points, by_support), -s)
}

/// Above this many wrenches [`epsilon_l1`] grows its hull from support points rather than
/// on the conflict graph. Measured (callgrind, random grasps of `k` contacts x 8 rays):
/// the conflict graph 2% fewer instructions at 4 x 8, even at 6 x 8, the support points
/// 33% fewer at 10 x 8 and 40% at 100 x 8 (the conflict graph tests every point beyond a
/// face against each face that replaces it; the support search tests one a face).
const SUPPORT_GROWTH_ABOVE: usize = 48;

/// The L1 epsilon of the wrenches `points` of a force-closure grasp (as scaled by
/// [`quality_wrenches`]): their hull grown towards the origin on the exact conflict graph
/// (`hull::nearest_facets`) or, `by_support`, from the support points of the wrenches
/// along the faces' normals (`hull::nearest_facets_by_support`, as for the L-infinity
/// measure), then the least offset refined. The same value either way to a few rounding
/// errors.
fn l1_grown(points: &[Point6], by_support: bool) -> f64 {
    if !by_support {
        return match super::hull::nearest_facets(points, signed_bracket) {
            Some(mut facets) => least_distance(points, &mut facets),
            None => 0.0,
        };
    }
    let support = |x: &[f64; 6]| -> Point6 {
        let dot = |w: &Point6| (0..6).map(|k| x[k] * w[k]).sum::<f64>();
        points
            .iter()
            .copied()
            .reduce(|best, w| if dot(&w) > dot(&best) { w } else { best })
            .unwrap_or([0.0; 6])
    };
    // The axes' support points may lie on one hyperplane: then all the wrenches.
    let grown =
        super::hull::nearest_facets_by_support(&axis_supports(support), support, signed_bracket)
            .or_else(|| super::hull::nearest_facets_by_support(points, support, signed_bracket));
    match grown {
        Some((vertices, mut facets)) => least_distance(&vertices, &mut facets),
        None => 0.0,
    }
}

/// The support points along the twelve signed axes, each once: where the grown hulls
/// start.
fn axis_supports(support: impl Fn(&[f64; 6]) -> Point6) -> Vec<Point6> {
    let mut start: Vec<Point6> = Vec::with_capacity(12);
    for i in 0..12 {
        let mut x = [0.0; 6];
        x[i / 2] = if i % 2 == 0 { 1.0 } else { -1.0 };
        let q = support(&x);
        if !start.contains(&q) {
            start.push(q);
        }
    }
    start
}

/// The L-infinity epsilon: the distance from the origin to the boundary of the Minkowski
/// sum over the contacts of `conv{0, w_1, .., w_k}`, each contact's unit-normal-force
/// wrenches (its rays or given forces and its torsion pair, as for
/// [`quality`]): every contact's normal force at most 1 at once, where the L1 measure
/// bounds their total. Exactly `0` when the grasp is not force closure (the exact test),
/// never below the L1 epsilon otherwise.
///
/// The sum has up to `(k + 1)^d` vertices; it is never built. Its support point in a
/// direction is the sum of each contact's best wrench (or nothing, when every wrench
/// points away), and a hull of such points is grown towards the origin only
/// (`hull::nearest_facets_by_support`, EPA on exact side tests) until the faces that could
/// be nearest lie on supporting hyperplanes; their offsets are then refined as for the L1
/// measure. The support points are rounded sums (components below `2^-60` of the
/// wrenches' scale set to zero), so the value is the measure to within a few rounding
/// errors of those sums.
///
/// ```
/// use forceclosure::spatial::{quality::{epsilon_l1, epsilon_linf, SpatialQualityFrame}, SpatialContact};
/// let finger = |z: f64, nz: f64| {
///     SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], 0.5, 4)?.with_torsion(0.1)
/// };
/// let grasp = [finger(-1.0, 1.0)?, finger(1.0, -1.0)?];
/// let frame = SpatialQualityFrame::default();
/// let (l1, linf) = (epsilon_l1(&grasp, &frame), epsilon_linf(&grasp, &frame));
/// assert!(l1 > 0.0 && linf >= l1);
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
pub fn epsilon_linf(contacts: &[SpatialContact], frame: &SpatialQualityFrame) -> f64 {
    if !super::is_force_closure(contacts) {
        return 0.0;
    }
    let (points, s) = quality_wrenches(contacts, frame);
    linf_of_force_closure(contacts, &points, s)
}

/// [`epsilon_linf`] of a force-closure grasp, from its [`quality_wrenches`] `points`
/// (scaled by `2^s`).
fn linf_of_force_closure(contacts: &[SpatialContact], points: &[Point6], s: i32) -> f64 {
    // Each contact's wrenches, in `quality_wrenches`' order.
    let mut groups: Vec<&[Point6]> = Vec::with_capacity(contacts.len());
    let mut from = 0;
    for c in contacts {
        let k = match c.forces() {
            ContactForces::Pyramid { tangents, .. } => tangents.len(),
            ContactForces::Given(forces) => forces.len(),
        } + if c.torsion() > 0.0 { 2 } else { 0 };
        groups.push(&points[from..from + k]);
        from += k;
    }
    let floor = 2f64.powi(-60);
    let support = |x: &[f64; 6]| -> Point6 {
        let dot = |w: &Point6| (0..6).map(|k| x[k] * w[k]).sum::<f64>();
        let mut sum = [0.0f64; 6];
        for group in &groups {
            let best = group
                .iter()
                .map(|w| (dot(w), w))
                .fold(
                    (0.0, None),
                    |a, (d, w)| if d > a.0 { (d, Some(w)) } else { a },
                );
            if let (_, Some(w)) = best {
                for k in 0..6 {
                    sum[k] += w[k];
                }
            }
        }
        sum.map(|y| if y.abs() < floor { 0.0 } else { y })
    };
    let axes = axis_supports(support);
    let grown =
        super::hull::nearest_facets_by_support(&axes, support, signed_bracket).or_else(|| {
            // The axes' support points may lie on one hyperplane: the wrenches' directions
            // and their opposites too.
            let mut start = axes.clone();
            for w in points {
                start.push(support(w));
                start.push(support(&w.map(|y| -y)));
            }
            super::hull::nearest_facets_by_support(&start, support, signed_bracket)
        });
    let Some((vertices, mut facets)) = grown else {
        return 0.0;
    };
    times_power_of_two(least_distance(&vertices, &mut facets), -s)
}

/// A facet's signed offset `N . v_0 / |N|` bracketed from the filter's normal and its
/// error bound (negative when the origin is beyond the facet).
fn signed_bracket(plane: &crate::predicates::hyperplane::Hyperplane) -> super::hull::Bracket {
    let (h, h_err, len, len_err) = offset_parts(plane);
    let estimate = h / len;
    if !(len > len_err && h_err.is_finite()) {
        return (estimate, f64::NEG_INFINITY, f64::INFINITY);
    }
    let (lo, hi) = (h - h_err, h + h_err);
    let (short, long) = (len - len_err, len + len_err);
    let low = lo / if lo >= 0.0 { long } else { short };
    let high = hi / if hi >= 0.0 { short } else { long };
    (estimate, low, high)
}

/// A facet's offset as `h / len` from the filter's normal `N`: `h = N . v_0` and `len =
/// |N|` as rounded, each with a bound on its error (`(h, h_err, len, len_err)`).
fn offset_parts(plane: &crate::predicates::hyperplane::Hyperplane) -> (f64, f64, f64, f64) {
    let (n, err) = plane.rounded_normal();
    let b = plane.base();
    let h: f64 = (0..6).map(|k| n[k] * b[k]).sum();
    let h_err: f64 = (0..6)
        .map(|k| err[k] * b[k].abs() + 8.0 * U * (n[k] * b[k]).abs())
        .sum();
    let len = hypot(
        hypot(hypot(n[0], n[1]), hypot(n[2], n[3])),
        hypot(n[4], n[5]),
    );
    let len_err = hypot(
        hypot(hypot(err[0], err[1]), hypot(err[2], err[3])),
        hypot(err[4], err[5]),
    ) + 8.0 * U * len;
    (h, h_err, len, len_err)
}

/// The hull's volume: the simplices from the points' centroid to its facets, `|N . (c -
/// v_0)| / 6!` each.
fn volume(points: &[Point6], facets: &[Facet]) -> f64 {
    let n = points.len() as f64;
    let c: Point6 = points
        .iter()
        .fold([0.0; 6], |s, p| std::array::from_fn(|k| s[k] + p[k] / n));
    facets
        .iter()
        .map(|f| {
            let (normal, _) = f.plane.rounded_normal();
            let b = f.plane.base();
            let d: f64 = (0..6).map(|k| normal[k] * (c[k] - b[k])).sum();
            d.abs() / 720.0
        })
        .sum()
}

const U: f64 = f64::EPSILON / 2.0;

/// The least distance from the origin (inside) to a facet's hyperplane: every facet's
/// distance bracketed from the filter's normal and its error bound, then the facets whose
/// bracket reaches below the least upper end recomputed from the exact normal, until the
/// least is known to a few rounding errors.
fn least_distance(points: &[Point6], facets: &mut [Facet]) -> f64 {
    // (estimate, low, high) per facet.
    let mut brackets: Vec<(f64, f64, f64)> = facets
        .iter()
        .map(|f| {
            let (h, h_err, len, len_err) = offset_parts(&f.plane);
            let estimate = h / len;
            let low = ((h - h_err) / (len + len_err)).max(0.0);
            let high = if len > len_err && h_err.is_finite() {
                (h + h_err) / (len - len_err)
            } else {
                f64::INFINITY
            };
            (estimate, low, high)
        })
        .collect();
    let mut exact = vec![false; facets.len()];
    loop {
        let ceiling = brackets.iter().map(|b| b.2).fold(f64::INFINITY, f64::min);
        let mut refined = false;
        for ((f, b), done) in facets.iter_mut().zip(brackets.iter_mut()).zip(&mut exact) {
            let tight = b.2.is_finite() && b.2 - b.1 <= 8.0 * U * b.2;
            if b.1 <= ceiling && !tight && !*done {
                // (A facet of the hull is never degenerate; were its normal zero, it
                // would bound nothing.)
                let d = f
                    .plane
                    .precise_offset(vertices(points, &f.v))
                    .unwrap_or(f64::INFINITY);
                *b = (d, d, d);
                *done = true;
                refined = true;
            }
        }
        if !refined {
            // Nothing refined: the brackets, and so the ceiling, are those of this pass.
            let least = brackets
                .iter()
                .filter(|b| b.1 <= ceiling)
                .map(|b| b.0)
                .fold(f64::INFINITY, f64::min);
            return if least.is_finite() {
                least.max(0.0)
            } else {
                0.0
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both growths of the L1 hull (the conflict graph, the support points) give the
    /// whole hull's least offset, whichever [`epsilon_l1`] would pick by size: on every
    /// family of "Grasps in space" (degenerate ones included) and random grasps of 4 to
    /// 12 contacts.
    #[test]
    fn both_growths_are_the_whole_hull() {
        use crate::sampling::spatial_families::{spatial_family_grasp, SPATIAL_FAMILIES};
        let frame = SpatialQualityFrame::default();
        let mut grasps: Vec<Vec<SpatialContact>> = Vec::new();
        for f in 0..SPATIAL_FAMILIES.len() {
            grasps.extend((0..8u64).map(|i| spatial_family_grasp(f, i)));
        }
        for contacts in [4, 8, 12] {
            grasps.extend(crate::sampling::random_spatial_grasps(6, contacts, 8, 13));
        }
        let mut positive = 0;
        for (i, g) in grasps.iter().enumerate() {
            if !super::super::is_force_closure(g) {
                continue;
            }
            let (points, s) = quality_wrenches(g, &frame);
            if points.len() > 120 {
                continue;
            }
            let whole = match hull_facets(&points) {
                Some(mut facets) => least_distance(&points, &mut facets),
                None => 0.0,
            };
            for by_support in [false, true] {
                let grown = l1_grown(&points, by_support);
                let apart = (grown - whole).abs();
                assert!(
                    apart <= 1e-14 * whole || apart <= 1e-14,
                    "grasp {i}, by support {by_support}: {grown:e} grown, {whole:e} whole (scale 2^{s})"
                );
            }
            positive += usize::from(whole > 0.0);
        }
        assert!(positive >= 30, "{positive}");
    }

    /// The L-infinity epsilon grown from support points against the whole hull of the
    /// Minkowski sum written out (every sum of one wrench or nothing per contact, the
    /// hull of all of them, its least facet offset): another construction of the same
    /// polytope, on random grasps of 3 contacts x 4 rays (125 sums) and 2 soft fingers.
    #[test]
    fn the_grown_sum_is_the_whole_sum() {
        let frame = SpatialQualityFrame::default();
        let mut grasps = crate::sampling::random_spatial_grasps(24, 3, 4, 21);
        for k in 0..4 {
            let r = 0.1 + 0.2 * f64::from(k);
            let finger = |p: [f64; 3], nz: f64| {
                SpatialContact::with_sides(p, [0.0, 0.0, nz], 0.9, 3)
                    .and_then(|c| c.with_torsion(0.2))
                    .unwrap()
            };
            grasps.push(vec![finger([0.0; 3], 1.0), finger([r, 0.0, 1.0], -1.0)]);
        }
        let mut positive = 0;
        for (i, g) in grasps.iter().enumerate() {
            let ours = epsilon_linf(g, &frame);
            let (w, s) = quality_wrenches(g, &frame);
            let per = w.len() / g.len();
            let mut sums: Vec<Point6> = vec![[0.0; 6]];
            for c in 0..g.len() {
                let mut next = Vec::new();
                for p in &sums {
                    next.push(*p);
                    for q in &w[c * per..(c + 1) * per] {
                        next.push(std::array::from_fn(|t| p[t] + q[t]));
                    }
                }
                sums = next;
            }
            let floor = 2f64.powi(-60);
            let sums: Vec<Point6> = sums
                .iter()
                .map(|p| p.map(|y| if y.abs() < floor { 0.0 } else { y }))
                .collect();
            let whole = if super::super::is_force_closure(g) {
                let mut facets = hull_facets(&sums).expect("a force-closure sum spans R^6");
                times_power_of_two(least_distance(&sums, &mut facets), -s)
            } else {
                0.0
            };
            let apart = (ours - whole).abs();
            assert!(
                apart <= 1e-13 * whole || apart <= 1e-14 * 2f64.powi(-s),
                "grasp {i}: {ours:e} grown, {whole:e} whole"
            );
            positive += usize::from(ours > 0.0);
        }
        assert!(positive >= 6, "{positive} force-closure grasps compared");
    }
}
