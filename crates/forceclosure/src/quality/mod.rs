//! Grasp quality: the Ferrari-Canny epsilon measures, defined so anyone can recompute them.
//!
//! With a reference point `r` (the centre of mass, say; default the centroid of the contact
//! points) and a characteristic length `L` (default the largest distance from `r` to a
//! contact, or 1 if every contact is at `r`), each contact has the unit normal
//! `u = n / |n|`, the edges of unit normal force `f = u +- mu perp(u)` and the wrenches
//! `(fx, fy, ((c - r) x f) / L)`.
//!
//! * `epsilon_l1`: the distance from the origin to the boundary of the convex hull of all
//!   these wrenches (total normal force at most 1).
//! * `epsilon_linf`: the same for the Minkowski sum over the contacts of
//!   `conv{0, w+, w-}` (every normal force at most 1). Without the `0` a grasp whose unit
//!   normal forces sum to a constant (all normals parallel) would give a flat set; with it
//!   the set is full-dimensional whenever the grasp is force closure.
//! * `l1_volume`: the volume of that L1 hull, for every grasp (a flat hull has volume 0).
//!
//! Both epsilons are exactly 0 when the grasp is not force closure (decided by the exact
//! test, not by the sign of a rounded hull). Otherwise they are computed in `f64`, which is
//! appropriate: the numbers are measures, not decisions. For a polytope `P` containing the
//! origin, with support function `h(v) = max_{x in P} v . x`, the distance to the boundary
//! is the minimum of `h(v) / |v|` over the facet normals `v`, and no direction gives less.
//!
//! * **L1 and the volume**: the hull of the `2d` wrenches, built once in `O(d log d)`
//!   expected exact `orient3d` tests on the rounded wrenches (the `hull` module). The
//!   distance is the least over its triangles of `(v . a) / |v|`, the volume the sum of
//!   the tetrahedra from the points' centroid to its triangles.
//! * **L-infinity**: every facet normal of a Minkowski sum of polygons in `R^3` is a face
//!   normal of a summand or the cross product `a x b` of edges `a`, `b` of two summands.
//!   The directions `a x b` for one edge `a` lie on the great circle orthogonal to `a`,
//!   and they are exactly where some summand's support changes which of its vertices
//!   (`0`, `w+`, `w-`) attains it. So the circle is swept in angular order with the sum of
//!   the attaining vertices kept up to date (`O(d log d)` per edge, `O(d^2 log d)` in
//!   all), and the candidates it ranks lowest get the full support function. This is the
//!   same set of directions as trying every pair of edges with a full support function
//!   each (`O(d^3)`), which is faster up to about fifty contacts and is used there; the
//!   tests hold the sweep to it.
//!
//! Contact points far from 1 (up to `f64::MAX`) are scaled by a power of two first, which
//! changes no measure (torques are divided by `L`, which scales alike) and keeps every
//! difference finite; in the normal range the scaling is exact, so the values are those of
//! the unscaled formula.

use crate::analysis::is_force_closure_cones;
use crate::contact::{FrictionCone, Point};

#[cfg(test)]
mod brute;
mod hull;
mod linf;

use linf::epsilon_of_sum;

/// Where moments are taken and how torques are scaled to forces.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct QualityFrame {
    /// The reference point `r`; `None` for the centroid of the contact points.
    pub reference: Option<Point>,
    /// The characteristic length `L`; `None` for the largest distance from `r` to a
    /// contact.
    pub length: Option<f64>,
}

/// Both epsilon measures of a grasp, and the volume. Each is `f64::INFINITY` when it
/// exceeds the largest `f64` (the volume with `mu` beyond about `1e102`, say), and finite
/// otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quality {
    /// Distance from the origin to the boundary of the hull of the unit-normal-force edge
    /// wrenches.
    pub epsilon_l1: f64,
    /// The same for the Minkowski sum of the contacts' wrench sets.
    pub epsilon_linf: f64,
    /// The volume of the L1 hull (of the unit-normal-force edge wrenches), force closure or
    /// not.
    pub l1_volume: f64,
}

type W = [f64; 3];

fn cross(a: &W, b: &W) -> W {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: &W, b: &W) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: &W, b: &W) -> W {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

use crate::portable::{binary_exponent, hypot, times_power_of_two};

// The portable `hypot`, so that the measures are the same bits natively and in
// WebAssembly (libm's differs between them in the last bit).
fn norm(a: &W) -> f64 {
    hypot(hypot(a[0], a[1]), a[2])
}

/// The scaled edge wrenches `[w+, w-]` per contact, and the power of two `2^e` by which
/// they are the true wrenches scaled (the true measures are these over `2^e`, the volume
/// over `2^(3e)`).
///
/// Two exact rescalings keep every value finite and every hull predicate exact:
///
/// * the contact points (and a given reference point and length) are brought to about 1,
///   which changes no wrench (the torque `(c - r) x f` is divided by `L`, which scales
///   alike) and keeps every difference finite up to `f64::MAX`;
/// * the wrenches are then brought to a largest component in `[1, 2)`, and components
///   below `2^-200` of that set to zero: Shewchuk's `orient3d`, on which the hull rests,
///   is exact only while no product underflows, which this guarantees, and the change is
///   far below the measures' own rounding. Friction above `2^500` is scaled down before
///   the forces are formed, so that they stay finite.
///
/// In the normal range every scaling is by a power of two and exact, so the measures are
/// bit for bit those of the unscaled formulas.
fn unit_wrenches(cones: &[FrictionCone], frame: QualityFrame) -> (Vec<[W; 2]>, i32) {
    let extent = cones
        .iter()
        .map(|k| k.contact().point())
        .chain(frame.reference)
        .fold(0.0f64, |m, c| m.max(c.x.abs()).max(c.y.abs()));
    let e = -binary_exponent(extent);
    let scaled = |c: Point| Point::new(times_power_of_two(c.x, e), times_power_of_two(c.y, e));
    let points: Vec<Point> = cones.iter().map(|k| scaled(k.contact().point())).collect();
    let r = frame.reference.map_or_else(
        || {
            let n = points.len().max(1) as f64;
            points.iter().fold(Point::ORIGIN, |acc, c| {
                Point::new(acc.x + c.x / n, acc.y + c.y / n)
            })
        },
        scaled,
    );
    let length = frame.length.map_or_else(
        || {
            let l = points
                .iter()
                .map(|c| hypot(c.x - r.x, c.y - r.y))
                .fold(0.0f64, f64::max);
            if l > 0.0 {
                l
            } else {
                1.0
            }
        },
        |l| times_power_of_two(l, e),
    );
    let largest_mu = cones.iter().map(FrictionCone::mu).fold(0.0f64, f64::max);
    let force_exponent = if largest_mu > 2f64.powi(500) {
        -binary_exponent(largest_mu)
    } else {
        0
    };
    let wrenches: Vec<[W; 2]> = cones
        .iter()
        .zip(&points)
        .map(|(k, c)| {
            let nn = k.contact().normal();
            let mu = times_power_of_two(k.mu(), force_exponent);
            let m = nn.x.abs().max(nn.y.abs());
            let (ux, uy) = (nn.x / m, nn.y / m);
            let l = hypot(ux, uy);
            let (ux, uy) = (ux / l, uy / l);
            // The force `u +- mu perp(u)` times 2^force_exponent: the normal part scaled,
            // the coefficient of the tangential part scaled, the tangent itself not.
            let (sx, sy) = (
                times_power_of_two(ux, force_exponent),
                times_power_of_two(uy, force_exponent),
            );
            let (rx, ry) = (c.x - r.x, c.y - r.y);
            [1.0, -1.0].map(|sign| {
                let (fx, fy) = (sx - sign * mu * uy, sy + sign * mu * ux);
                [fx, fy, (rx * fy - ry * fx) / length]
            })
        })
        .collect();
    let largest = wrenches
        .iter()
        .flatten()
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let to_unit = -binary_exponent(largest);
    let floor = 2f64.powi(-200);
    let conditioned = wrenches
        .iter()
        .map(|pair| {
            pair.map(|w| {
                w.map(|x| {
                    let y = times_power_of_two(x, to_unit);
                    if y.abs() < floor {
                        0.0
                    } else {
                        y
                    }
                })
            })
        })
        .collect();
    (conditioned, force_exponent + to_unit)
}

/// The L1 measure and the volume of the hull of `points`: `(epsilon, volume)`, the
/// epsilon only when `force_closure` (else 0). A flat or empty hull has both 0.
fn l1_measures(points: &[W], force_closure: bool) -> (f64, f64) {
    let Some(triangles) = hull::hull_triangles(points) else {
        return (0.0, 0.0);
    };
    let n = points.len() as f64;
    let inner = points
        .iter()
        .fold([0.0; 3], |s, p| [0, 1, 2].map(|k| s[k] + p[k] / n));
    let mut volume = 0.0;
    let mut epsilon = f64::INFINITY;
    for &[a, b, c] in &triangles {
        let (pa, pb, pc) = (&points[a], &points[b], &points[c]);
        let d = dot(&sub(pa, &inner), &cross(&sub(pb, &inner), &sub(pc, &inner)));
        volume += d.abs() / 6.0;
        if force_closure {
            let (ab, ac) = (sub(pb, pa), sub(pc, pa));
            let v = cross(&ab, &ac);
            let len = norm(&v);
            if len > 0.0 && len.is_finite() {
                // The support of the outward normal is attained on the facet's own points,
                // when the normal is the facet's. A sliver (a coplanar facet split into
                // triangles can leave nearly collinear ones) has a rounded normal tilted by
                // about an ulp over the sine of its angle, and the tilted plane through its
                // points can pass much nearer the origin than the facet: there the support
                // is taken over every point, which no tilt can bring below the measure.
                let sine = len / (norm(&ab) * norm(&ac));
                let h = if sine > 1e-4 {
                    dot(&v, pa).max(dot(&v, pb)).max(dot(&v, pc))
                } else {
                    points
                        .iter()
                        .map(|p| dot(&v, p))
                        .fold(f64::NEG_INFINITY, f64::max)
                };
                epsilon = epsilon.min(h / len);
            }
        }
    }
    let epsilon = if force_closure && epsilon.is_finite() {
        epsilon.max(0.0)
    } else {
        0.0
    };
    (epsilon, volume)
}

/// The Ferrari-Canny measures of a grasp (any number of contacts), in the default frame
/// or a given one.
///
/// ```
/// use forceclosure::{quality::{quality, QualityFrame}, Grasp};
/// let g = Grasp::from_values(0.3, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// let q = quality(g.cones(), QualityFrame::default());
/// assert!(q.epsilon_l1 > 0.0 && q.epsilon_linf >= q.epsilon_l1);
/// let slippery = Grasp::from_values(0.0, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// assert_eq!(quality(slippery.cones(), QualityFrame::default()).epsilon_l1, 0.0);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn quality(cones: &[FrictionCone], frame: QualityFrame) -> Quality {
    let (w, e) = unit_wrenches(cones, frame);
    let points: Vec<W> = w.iter().flat_map(|pair| pair.iter().copied()).collect();
    let force_closure = is_force_closure_cones(cones);
    let (epsilon_l1, l1_volume) = l1_measures(&points, force_closure);
    let epsilon_linf = if force_closure {
        epsilon_of_sum(&w)
    } else {
        0.0
    };
    // Undo the wrenches' scaling: a measure beyond f64 is infinite, never a finite value
    // beside a contradicting one.
    Quality {
        epsilon_l1: times_power_of_two(epsilon_l1, -e),
        epsilon_linf: times_power_of_two(epsilon_linf, -e),
        l1_volume: times_power_of_two(l1_volume, -3 * e),
    }
}

#[cfg(test)]
mod tests;
