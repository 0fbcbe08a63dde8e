//! The convex hull of points in `R^3`, by randomized incremental construction with a
//! conflict graph (Clarkson and Shor): `O(n log n)` expected orientation tests, each
//! Shewchuk's exact `orient3d` on the given `f64` points (the `robust` crate), so the hull's
//! combinatorics are exact for the points as given, whatever their coplanarities and
//! repeats. The points here are rounded wrenches: the hull is exact for them, and the
//! quality measures built on it are floating point, as documented.
//!
//! A point is added when it sees some face strictly (it lies strictly outside that face's
//! plane); the faces it sees strictly form one connected region whose boundary, the
//! horizon, is joined to the point. Points on the hull's boundary but outside no face's
//! plane change neither its volume nor its facet planes, and are left out.

use robust::{orient3d, Coord3D};
use std::collections::HashMap;

type P = [f64; 3];

/// The triangles of the boundary of the convex hull of `points`, each `[a, b, c]`
/// counter-clockwise seen from outside (the outward normal is `(b - a) x (c - a)`), with
/// coplanar facets split into triangles; `None` when the points span no volume.
pub(super) fn hull_triangles(points: &[P]) -> Option<Vec<[usize; 3]>> {
    Hull::new(points)?.finish()
}

fn at(p: &P) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

struct Face {
    v: [usize; 3],
    alive: bool,
    /// The unprocessed points strictly outside this face's plane.
    conflicts: Vec<usize>,
}

struct Hull<'a> {
    points: &'a [P],
    faces: Vec<Face>,
    /// The face holding each directed edge `(u, v)` of the boundary.
    edges: HashMap<(usize, usize), usize>,
    /// Per point, the faces it sees (some of them dead by now).
    sees: Vec<Vec<usize>>,
    done: Vec<bool>,
}

impl<'a> Hull<'a> {
    /// The first tetrahedron and the conflicts of every other point; `None` when all
    /// points lie in one plane.
    fn new(points: &'a [P]) -> Option<Hull<'a>> {
        let n = points.len();
        let a = 0;
        let b = (1..n).find(|&i| points[i] != points[a])?;
        let c = (1..n).find(|&i| !collinear(&points[a], &points[b], &points[i]))?;
        let d = (1..n).find(|&i| orient(points, a, b, c, i) != 0.0)?;
        // Shewchuk's orient3d(a, b, c, d) is positive when d lies below the plane of
        // a, b, c seen counter-clockwise from above: then (a, b, c) faces away from d.
        let (b, c) = if orient(points, a, b, c, d) > 0.0 {
            (b, c)
        } else {
            (c, b)
        };
        let mut hull = Hull {
            points,
            faces: Vec::new(),
            edges: HashMap::new(),
            sees: vec![Vec::new(); n],
            done: vec![false; n],
        };
        for i in [a, b, c, d] {
            hull.done[i] = true;
        }
        for v in [[a, b, c], [a, d, b], [b, d, c], [c, d, a]] {
            let f = hull.add_face(v);
            for q in 0..n {
                hull.test(f, q);
            }
        }
        Some(hull)
    }

    /// Adds every point in a fixed pseudo-random order (a deterministic shuffle keeps
    /// the expected `O(n log n)` and the output reproducible).
    fn finish(mut self) -> Option<Vec<[usize; 3]>> {
        let mut order: Vec<usize> = (0..self.points.len()).filter(|&i| !self.done[i]).collect();
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for i in (1..order.len()).rev() {
            // xorshift64*: any fixed permutation works; this one mixes well.
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            let r = state.wrapping_mul(0x2545_f491_4f6c_dd1d);
            order.swap(i, (r % (i as u64 + 1)) as usize);
        }
        for p in order {
            self.add_point(p);
        }
        Some(
            self.faces
                .into_iter()
                .filter(|f| f.alive)
                .map(|f| f.v)
                .collect(),
        )
    }

    fn add_face(&mut self, v: [usize; 3]) -> usize {
        let f = self.faces.len();
        for k in 0..3 {
            self.edges.insert((v[k], v[(k + 1) % 3]), f);
        }
        self.faces.push(Face {
            v,
            alive: true,
            conflicts: Vec::new(),
        });
        f
    }

    /// Records that point `q` sees face `f`, if it does and is still to come.
    fn test(&mut self, f: usize, q: usize) {
        if self.done[q] {
            return;
        }
        let [a, b, c] = self.faces[f].v;
        if orient(self.points, a, b, c, q) < 0.0 {
            self.faces[f].conflicts.push(q);
            self.sees[q].push(f);
        }
    }

    fn add_point(&mut self, p: usize) {
        self.done[p] = true;
        let visible: Vec<usize> = std::mem::take(&mut self.sees[p])
            .into_iter()
            .filter(|&f| self.faces[f].alive)
            .collect();
        if visible.is_empty() {
            return; // inside, or on the boundary
        }
        for &f in &visible {
            self.faces[f].alive = false;
        }
        // The horizon: edges of visible faces whose other face is hidden.
        let mut horizon = Vec::new();
        for &f in &visible {
            let v = self.faces[f].v;
            for k in 0..3 {
                let (u, w) = (v[k], v[(k + 1) % 3]);
                if let Some(&g) = self.edges.get(&(w, u)) {
                    if self.faces[g].alive {
                        horizon.push((u, w, f, g));
                    }
                }
            }
        }
        for &f in &visible {
            let v = self.faces[f].v;
            for k in 0..3 {
                let e = (v[k], v[(k + 1) % 3]);
                if self.edges.get(&e) == Some(&f) {
                    self.edges.remove(&e);
                }
            }
        }
        for (u, w, f, g) in horizon {
            // The edge keeps its direction, so the new face is counter-clockwise from
            // outside like the visible face it replaces.
            let new = self.add_face([u, w, p]);
            let mut candidates = self.faces[f].conflicts.clone();
            candidates.extend_from_slice(&self.faces[g].conflicts);
            candidates.sort_unstable();
            candidates.dedup();
            for q in candidates {
                self.test(new, q);
            }
        }
        for &f in &visible {
            self.faces[f].conflicts = Vec::new();
        }
    }
}

/// `orient3d` of the face `a, b, c` and the point `d`: negative when `d` is strictly
/// outside a face that is counter-clockwise from outside.
fn orient(points: &[P], a: usize, b: usize, c: usize, d: usize) -> f64 {
    orient3d(
        at(&points[a]),
        at(&points[b]),
        at(&points[c]),
        at(&points[d]),
    )
}

/// Whether three points lie on one line: every coordinate projection is degenerate.
fn collinear(a: &P, b: &P, c: &P) -> bool {
    use robust::{orient2d, Coord};
    [(0, 1), (1, 2), (2, 0)].iter().all(|&(x, y)| {
        let flat = |p: &P| Coord { x: p[x], y: p[y] };
        orient2d(flat(a), flat(b), flat(c)) == 0.0
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// Every directed edge has its twin, and every point is on the inner side (or on the
    /// plane) of every triangle: a closed convex surface around all the points.
    pub(crate) fn assert_closed_and_convex(points: &[P], triangles: &[[usize; 3]]) {
        let mut edges = std::collections::HashSet::new();
        for t in triangles {
            for k in 0..3 {
                assert!(edges.insert((t[k], t[(k + 1) % 3])), "edge twice: {t:?}");
            }
        }
        for &(u, v) in &edges {
            assert!(edges.contains(&(v, u)), "edge ({u}, {v}) has no twin");
        }
        for t in triangles {
            for q in 0..points.len() {
                assert!(
                    orient(points, t[0], t[1], t[2], q) >= 0.0,
                    "point {q} outside {t:?}"
                );
            }
        }
    }

    #[test]
    fn orientation_convention() {
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        // (0, 1, 2) is counter-clockwise seen from +z, where point 3 lies: outside.
        assert!(orient(&p, 0, 1, 2, 3) < 0.0);
        let t = hull_triangles(&p).unwrap();
        assert_eq!(t.len(), 4);
        assert_closed_and_convex(&p, &t);
    }

    #[test]
    fn random_and_degenerate_clouds_give_closed_convex_hulls() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
        for round in 0..300 {
            let n = rng.random_range(4..60);
            let grid = round % 2 == 0;
            let mut pts: Vec<P> = (0..n)
                .map(|_| {
                    [0, 1, 2].map(|_| {
                        if grid {
                            f64::from(rng.random_range(-2i8..=2))
                        } else {
                            rng.random_range(-1.0..1.0)
                        }
                    })
                })
                .collect();
            let copy = pts.clone();
            pts.extend(copy.iter().take(5));
            if let Some(t) = hull_triangles(&pts) {
                assert_closed_and_convex(&pts, &t);
            }
        }
    }
}
