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
//!
//! Both are exactly 0 when the grasp is not force closure (decided by the exact test, not
//! by the sign of a rounded hull). Otherwise they are computed in `f64` from support
//! functions: for a polytope `P` containing the origin, `h(v) = max_{x in P} v . x` and the
//! distance to the boundary is the minimum of `h(v) / |v|` over the facet normals `v`, and
//! no other direction gives less. For the hull of points the candidate normals are the
//! cross products spanned by every triple of points; for the Minkowski sum, the facet
//! normals of each summand and the cross products of edges of two different summands. No
//! hull is built, and the result is not a decision, so floating point is appropriate.

use crate::analysis::is_force_closure_cones;
use crate::contact::{centroid, FrictionCone, Point};

/// Where moments are taken and how torques are scaled to forces.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct QualityFrame {
    /// The reference point `r`; `None` for the centroid of the contact points.
    pub reference: Option<Point>,
    /// The characteristic length `L`; `None` for the largest distance from `r` to a
    /// contact.
    pub length: Option<f64>,
}

/// Both epsilon measures of a grasp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quality {
    /// Distance from the origin to the boundary of the hull of the unit-normal-force edge
    /// wrenches.
    pub epsilon_l1: f64,
    /// The same for the Minkowski sum of the contacts' wrench sets.
    pub epsilon_linf: f64,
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

fn norm(a: &W) -> f64 {
    a[0].hypot(a[1]).hypot(a[2])
}

/// The scaled edge wrenches `[w+, w-]` per contact.
fn unit_wrenches(cones: &[FrictionCone], frame: QualityFrame) -> Vec<[W; 2]> {
    let r = frame.reference.unwrap_or_else(|| centroid(cones));
    let length = frame.length.unwrap_or_else(|| {
        let l = cones
            .iter()
            .map(|k| {
                let c = k.contact().point();
                (c.x - r.x).hypot(c.y - r.y)
            })
            .fold(0.0f64, f64::max);
        if l > 0.0 {
            l
        } else {
            1.0
        }
    });
    cones
        .iter()
        .map(|k| {
            let (c, nn, mu) = (k.contact().point(), k.contact().normal(), k.mu());
            let s = nn.x.abs().max(nn.y.abs());
            let (ux, uy) = (nn.x / s, nn.y / s);
            let l = ux.hypot(uy);
            let (ux, uy) = (ux / l, uy / l);
            let (rx, ry) = (c.x - r.x, c.y - r.y);
            [1.0, -1.0].map(|sign| {
                let (fx, fy) = (ux - sign * mu * uy, uy + sign * mu * ux);
                [fx, fy, (rx * fy - ry * fx) / length]
            })
        })
        .collect()
}

/// The L1 measure: `min over candidate normals v of max_p (v . p) / |v|`.
fn epsilon_of_points(points: &[W]) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..points.len() {
        for j in i + 1..points.len() {
            let a = sub(&points[j], &points[i]);
            for k in j + 1..points.len() {
                let v = cross(&a, &sub(&points[k], &points[i]));
                let len = norm(&v);
                if len == 0.0 || !len.is_finite() {
                    continue;
                }
                for v in [v, [-v[0], -v[1], -v[2]]] {
                    let h = points
                        .iter()
                        .map(|p| dot(&v, p))
                        .fold(f64::NEG_INFINITY, f64::max);
                    best = best.min(h / len);
                }
            }
        }
    }
    best.max(0.0)
}

/// The L-infinity measure over the Minkowski sum of `conv{0, w+, w-}`.
fn epsilon_of_sum(w: &[[W; 2]]) -> f64 {
    let support = |v: &W| -> f64 {
        w.iter()
            .map(|[p, m]| 0.0f64.max(dot(v, p)).max(dot(v, m)))
            .sum()
    };
    // Edges of each summand: w+, w-, w+ - w- (a segment when mu = 0).
    let edges: Vec<Vec<W>> = w.iter().map(|[p, m]| vec![*p, *m, sub(p, m)]).collect();
    let mut candidates: Vec<W> = w.iter().map(|[p, m]| cross(p, m)).collect();
    for i in 0..edges.len() {
        for j in i + 1..edges.len() {
            for a in &edges[i] {
                for b in &edges[j] {
                    candidates.push(cross(a, b));
                }
            }
        }
    }
    let mut best = f64::INFINITY;
    for v in candidates {
        let len = norm(&v);
        if len == 0.0 || !len.is_finite() {
            continue;
        }
        for v in [v, [-v[0], -v[1], -v[2]]] {
            best = best.min(support(&v) / len);
        }
    }
    best.max(0.0)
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
    if !is_force_closure_cones(cones) {
        return Quality {
            epsilon_l1: 0.0,
            epsilon_linf: 0.0,
        };
    }
    let w = unit_wrenches(cones, frame);
    let points: Vec<W> = w.iter().flat_map(|pair| pair.iter().copied()).collect();
    Quality {
        epsilon_l1: epsilon_of_points(&points),
        epsilon_linf: epsilon_of_sum(&w),
    }
}
