//! The measures as they were first computed, kept as the tests' oracle on small grasps:
//! every triple of points for the L1 facets (`O(n^4)`) and every triple's plane tested
//! against every point for the volume. (The L-infinity enumeration is still the product's
//! method for a few contacts: `linf::epsilon_by_enumeration`.)

use super::{cross, dot, norm, sub, W};

/// The L1 measure: `min over candidate normals v of max_p (v . p) / |v|`.
pub(super) fn epsilon_of_points(points: &[W]) -> f64 {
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

/// The volume of the convex hull of `points`; 0 when they span no volume.
pub(super) fn hull_volume(points: &[W]) -> f64 {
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
                // Project along an axis the plane is not parallel to (one to one on it):
                // one where i, j, k stay non-collinear, decided exactly. (The rounded
                // normal's largest component can be a zero one for a nearly collinear
                // triple, and the projection then flattens the facet.)
                let drop = (0..3)
                    .find(|&d| {
                        let (u, v) = ((d + 1) % 3, (d + 2) % 3);
                        let flat = |m: usize| Coord {
                            x: points[m][u],
                            y: points[m][v],
                        };
                        orient2d(flat(i), flat(j), flat(k)) != 0.0
                    })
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
