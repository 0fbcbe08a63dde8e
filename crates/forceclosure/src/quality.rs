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
//! * `l1_volume`: the volume of that L1 hull, for every grasp (a flat hull has volume 0).
//!
//! Both epsilons are exactly 0 when the grasp is not force closure (decided by the exact
//! test, not by the sign of a rounded hull). Otherwise they are computed in `f64` from support
//! functions: for a polytope `P` containing the origin, `h(v) = max_{x in P} v . x` and the
//! distance to the boundary is the minimum of `h(v) / |v|` over the facet normals `v`, and
//! no other direction gives less. For the hull of points the candidate normals are the
//! cross products spanned by every triple of points; for the Minkowski sum, the facet
//! normals of each summand and the cross products of edges of two different summands. No
//! hull is built, and the result is not a decision, so floating point is appropriate.
//!
//! The volume needs the facets themselves: a plane through three points is a facet plane
//! when every point lies on one closed side of it, and its facet is the set of points on
//! it; both are decided by Shewchuk's exact `orient3d` on the rounded wrenches (the
//! `robust` crate), so every facet is found once, whatever the coplanarities. Each facet's
//! polygon (a monotone chain in a coordinate plane it projects onto one to one) is
//! fanned into triangles, and the tetrahedra from an interior point (the centroid of the
//! points) to those triangles tile the hull.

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

/// The volume of the convex hull of `points`; 0 when they span no volume.
fn hull_volume(points: &[W]) -> f64 {
    use robust::{orient2d, orient3d, Coord, Coord3D};
    use std::collections::HashSet;
    let at = |i: usize| Coord3D {
        x: points[i][0],
        y: points[i][1],
        z: points[i][2],
    };
    let n = points.len();
    let inner = points
        .iter()
        .fold([0.0; 3], |s, p| [0, 1, 2].map(|k| s[k] + p[k] / n as f64));
    let mut facets: HashSet<Vec<usize>> = HashSet::new();
    let mut volume = 0.0;
    let mut side = Vec::with_capacity(n);
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                side.clear();
                // The triple's own points lie on its plane; asking would send the exact
                // predicate down its slowest (zero) path.
                side.extend((0..n).map(|m| {
                    if m == i || m == j || m == k {
                        0.0
                    } else {
                        orient3d(at(i), at(j), at(k), at(m))
                    }
                }));
                let (above, below) = (side.iter().any(|&s| s > 0.0), side.iter().any(|&s| s < 0.0));
                // Both: not a supporting plane. Neither: i, j, k collinear, or all points
                // in one plane.
                if above == below {
                    continue;
                }
                let on: Vec<usize> = (0..n).filter(|&m| side[m] == 0.0).collect();
                if !facets.insert(on.clone()) {
                    continue;
                }
                // Project along the normal's largest component: one to one on the plane.
                let normal = cross(&sub(&points[j], &points[i]), &sub(&points[k], &points[i]));
                let drop = (0..3)
                    .max_by(|&a, &b| normal[a].abs().total_cmp(&normal[b].abs()))
                    .unwrap_or(2);
                let (u, v) = ((drop + 1) % 3, (drop + 2) % 3);
                let flat = |m: usize| Coord {
                    x: points[m][u],
                    y: points[m][v],
                };
                let key = |m: usize| (points[m][u], points[m][v]);
                let mut sorted = on;
                sorted.sort_by(|&a, &b| {
                    let ((ax, ay), (bx, by)) = (key(a), key(b));
                    ax.total_cmp(&bx).then(ay.total_cmp(&by))
                });
                sorted.dedup_by(|a, b| key(*a) == key(*b));
                let polygon = crate::closure::hulls::monotone_chain(&sorted, |a, b, c| {
                    orient2d(flat(a), flat(b), flat(c)) > 0.0
                });
                for t in 1..polygon.len().saturating_sub(1) {
                    let (a, b, c) = (polygon[0], polygon[t], polygon[t + 1]);
                    let d = dot(
                        &sub(&points[a], &inner),
                        &cross(&sub(&points[b], &inner), &sub(&points[c], &inner)),
                    );
                    volume += d.abs() / 6.0;
                }
            }
        }
    }
    volume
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
    let w = unit_wrenches(cones, frame);
    let points: Vec<W> = w.iter().flat_map(|pair| pair.iter().copied()).collect();
    let l1_volume = hull_volume(&points);
    if !is_force_closure_cones(cones) {
        return Quality {
            epsilon_l1: 0.0,
            epsilon_linf: 0.0,
            l1_volume,
        };
    }
    Quality {
        epsilon_l1: epsilon_of_points(&points),
        epsilon_linf: epsilon_of_sum(&w),
        l1_volume,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn cube() -> Vec<W> {
        (0..8)
            .map(|b| [(b & 1) as f64, ((b >> 1) & 1) as f64, ((b >> 2) & 1) as f64])
            .collect()
    }

    #[test]
    fn volumes_of_known_solids() {
        assert_eq!(hull_volume(&cube()), 1.0);
        let tetra = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        assert!((hull_volume(&tetra) - 1.0 / 6.0).abs() < 1e-15);
        let octa: Vec<W> = (0..3)
            .flat_map(|k| {
                [1.0, -1.0].map(|s| {
                    let mut p = [0.0; 3];
                    p[k] = s;
                    p
                })
            })
            .collect();
        assert!((hull_volume(&octa) - 4.0 / 3.0).abs() < 1e-15);
        // Flat sets span no volume.
        let square: Vec<W> = cube().into_iter().filter(|p| p[2] == 0.0).collect();
        assert_eq!(hull_volume(&square), 0.0);
        assert_eq!(hull_volume(&tetra[..3]), 0.0);
    }

    #[test]
    fn repeated_coplanar_and_interior_points_change_nothing() {
        let mut pts = cube();
        // Repeats, points in the middle of faces and edges, and interior points: every
        // face then holds many coplanar points, each face must still count once.
        pts.extend(cube());
        pts.extend([
            [0.5, 0.5, 0.0],
            [0.5, 0.0, 0.5],
            [1.0, 0.5, 0.5],
            [0.5, 0.5, 0.5],
        ]);
        pts.extend([[0.25, 0.0, 0.0], [1.0, 1.0, 0.75], [0.3, 0.6, 0.2]]);
        assert!(
            (hull_volume(&pts) - 1.0).abs() < 1e-15,
            "{}",
            hull_volume(&pts)
        );
    }

    #[test]
    fn random_hulls_ignore_convex_combinations_and_order() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..200 {
            let n = rng.random_range(4..12);
            let mut pts: Vec<W> = (0..n)
                .map(|_| [0, 1, 2].map(|_| rng.random_range(-1.0..1.0)))
                .collect();
            let v = hull_volume(&pts);
            assert!(v > 0.0);
            // Midpoints lie inside; a permutation is the same set.
            let extra: Vec<W> = (0..5)
                .map(|_| {
                    let (a, b) = (rng.random_range(0..n), rng.random_range(0..n));
                    [0, 1, 2].map(|k| (pts[a][k] + pts[b][k]) / 2.0)
                })
                .collect();
            pts.extend(extra);
            pts.reverse();
            let w = hull_volume(&pts);
            assert!((v - w).abs() <= 1e-12 * v, "{v} vs {w}");
            // Halving every coordinate divides the volume by 8, exactly in the facets.
            let half: Vec<W> = pts.iter().map(|p| p.map(|x| x / 2.0)).collect();
            assert!((hull_volume(&half) * 8.0 - w).abs() <= 1e-12 * w);
        }
    }
}
