//! The convex hull of points in `R^6`, by incremental construction with a conflict graph
//! (Clarkson and Shor) in quickhull's order of points, the 6D form of the planar quality's 3D hull: every
//! side test is the exact `predicates::hyperplane` predicate on the given `f64` points, so
//! the hull's combinatorics are exact for the points as given, whatever their
//! coplanarities and repeats. The points here are rounded wrenches: the hull is exact for
//! them, and the quality measures built on it are floating point, as documented.
//!
//! Facets are simplices (six vertices) oriented so that the side of every point outside
//! the facet's hyperplane is `Positive`. A point is added when it sees some facet strictly;
//! the facets it sees strictly are removed, and each ridge between one of them and a
//! facet it does not see (the horizon) is joined to the point. A new facet is the removed
//! facet with the point in the place of the vertex across the horizon ridge: the
//! orientation determinant alternates, so the new facet is oriented outward like the old
//! one, with no test (see `predicates::hyperplane`). Points coplanar with a facet they do
//! not see strictly leave it in place: a flat face of the hull is then several coplanar
//! facets, which changes neither its distance from the origin nor the volume.

use crate::predicates::hyperplane::{Hyperplane, Point6};
use crate::predicates::Sign;
use rustc_hash::FxHashMap;

/// A facet of the hull: six vertices (indices into the points) and their hyperplane,
/// outward positive.
pub(super) struct Facet {
    pub(super) v: [usize; 6],
    pub(super) plane: Hyperplane,
}

/// The boundary of the convex hull of `points` as simplicial facets; `None` when the
/// points do not span `R^6` (a flat hull: no facets, no volume).
pub(super) fn hull_facets(points: &[Point6]) -> Option<Vec<Facet>> {
    let simplex = first_simplex(points)?;
    let mut hull = Hull::new(points, simplex);
    hull.finish();
    Some(
        hull.faces
            .into_iter()
            .filter(|f| f.alive)
            .map(|f| Facet {
                v: f.v,
                plane: f.plane,
            })
            .collect(),
    )
}

/// An interval `(estimate, low, high)` around a facet's signed offset from the origin.
pub(super) type Bracket = (f64, f64, f64);

/// The hull grown only towards the origin (the expanding polytope of GJK's EPA, here on
/// the conflict graph): while some face whose bracket could hold the least offset still
/// has points beyond it, the farthest of those is added. The faces returned are then
/// conflict-free, so each lies on a facet of the whole hull, and they hold the least
/// offset of the grown hull, which is at most the whole hull's (the grown hull is inside
/// it) and at least it (a conflict-free face bounds the whole hull): the least offset of
/// the whole hull is among them. A face with the origin beyond or on it always has points
/// beyond it when the origin is inside the whole hull, so the growth never stops before
/// the origin is inside. `None` when the points do not span `R^6`.
pub(super) fn nearest_facets(
    points: &[Point6],
    bracket: impl Fn(&Hyperplane) -> Bracket,
) -> Option<Vec<Facet>> {
    let simplex = first_simplex(points)?;
    let hull = Hull::new(points, simplex);
    let (_, facets) = grow_towards_origin(hull, bracket, |hull, near| {
        match near.iter().find(|&&f| !hull.faces[f].conflicts.is_empty()) {
            Some(&f) => {
                let p = hull.farthest(f);
                hull.add_point(p);
                true
            }
            None => false,
        }
    });
    Some(facets)
}

/// The hull of a convex polytope `M` given by its support points, grown towards the
/// origin only (GJK's EPA with exact side tests): from the hull of `start` (points of
/// `M` that span `R^6`), while some face whose bracket could hold the least offset has not
/// been checked against `M`, the support point of `M` in the direction of its normal,
/// `support(normal)`, is added if it lies strictly beyond the face (exactly), and the
/// face is checked otherwise. The direction is the precise one (`Hyperplane::direction`):
/// a sliver's filter normal can point anywhere, and a support point in a wrong direction
/// would pass the face as checked with `M` beyond it. When every such face is checked, each lies on a supporting
/// hyperplane of `M` up to the rounding of the support points, and they hold the least
/// offset of the grown hull, which is inside `M` up to that rounding: the least offset of
/// `M`. The points (the start's, then those added) and the faces; `None` when `start`
/// does not span `R^6`.
pub(super) fn nearest_facets_by_support(
    start: &[Point6],
    support: impl Fn(&[f64; 6]) -> Point6,
    bracket: impl Fn(&Hyperplane) -> Bracket,
) -> Option<(Vec<Point6>, Vec<Facet>)> {
    let simplex = first_simplex(start)?;
    let mut hull = Hull::new(start, simplex);
    hull.finish();
    let mut checked: Vec<bool> = Vec::new();
    Some(grow_towards_origin(hull, bracket, |hull, near| {
        checked.resize(hull.faces.len(), false);
        // Checked one after another, nearest first, until one's support point is added.
        for &f in near {
            if checked[f] {
                continue;
            }
            let face = &mut hull.faces[f];
            let Some(normal) = face.plane.direction(vertices(&hull.points, &face.v)) else {
                checked[f] = true;
                continue;
            };
            // A support point already among the hull's (the sum's vertices recur from
            // face to face) is inside or on it, so beyond no face: no side tests.
            let q = support(&normal);
            if !hull.points.contains(&q) && hull.add_new_point(q, f) {
                return true;
            }
            checked[f] = true;
        }
        false
    }))
}

/// The growth both of the above share: every face bracketed once (and refined once from
/// its precise normal while its bracket is wide and could hold the least: a sliver, the
/// filter's normal barely determined), then `grow` given the faces whose brackets could
/// hold the least, nearest first, until it adds nothing. The points and those faces.
fn grow_towards_origin(
    mut hull: Hull,
    bracket: impl Fn(&Hyperplane) -> Bracket,
    mut grow: impl FnMut(&mut Hull, &[usize]) -> bool,
) -> (Vec<Point6>, Vec<Facet>) {
    let mut brackets: Vec<Bracket> = Vec::new();
    let mut refined: Vec<bool> = Vec::new();
    // The faces alive, kept as a list: most of the faces ever made are dead.
    let mut alive: Vec<usize> = Vec::new();
    let tight = |b: &Bracket| b.1.is_finite() && b.2 - b.1 <= 1e-12 * b.2.abs();
    loop {
        alive.retain(|&f| hull.faces[f].alive);
        while brackets.len() < hull.faces.len() {
            let f = brackets.len();
            if hull.faces[f].alive {
                alive.push(f);
            }
            brackets.push(bracket(&hull.faces[f].plane));
            refined.push(false);
        }
        let ceiling = alive
            .iter()
            .map(|&f| brackets[f].2)
            .fold(f64::INFINITY, f64::min);
        let mut any_refined = false;
        for &f in &alive {
            if brackets[f].1 <= ceiling && !refined[f] && !tight(&brackets[f]) {
                let face = &mut hull.faces[f];
                brackets[f] = match face.plane.precise_offset(vertices(&hull.points, &face.v)) {
                    // Within 2^-50 relative (`Hyperplane::precise_offset`).
                    Some(d) => (d, d - 1e-14 * d.abs(), d + 1e-14 * d.abs()),
                    None => (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY),
                };
                refined[f] = true;
                any_refined = true;
            }
        }
        if any_refined {
            continue;
        }
        let mut near: Vec<usize> = alive
            .iter()
            .copied()
            .filter(|&f| brackets[f].1 <= ceiling)
            .collect();
        near.sort_by(|&a, &b| brackets[a].0.total_cmp(&brackets[b].0));
        if grow(&mut hull, &near) {
            continue;
        }
        let points = std::mem::take(&mut hull.points);
        let mut faces: Vec<Option<Face>> = hull.faces.into_iter().map(Some).collect();
        let kept = near
            .into_iter()
            .filter_map(|f| {
                let face = faces[f].take()?;
                Some(Facet {
                    v: face.v,
                    plane: face.plane,
                })
            })
            .collect();
        return (points, kept);
    }
}

/// The six points of a facet, in its order.
pub(super) fn vertices<'a>(points: &'a [Point6], v: &[usize; 6]) -> [&'a Point6; 6] {
    v.map(|i| &points[i])
}

struct Face {
    v: [usize; 6],
    plane: Hyperplane,
    /// `nbr[k]`: the face across the ridge without vertex `v[k]`.
    nbr: [usize; 6],
    alive: bool,
    /// The points still to come strictly outside this face's hyperplane.
    conflicts: Vec<usize>,
}

struct Hull {
    /// The points, the ones added later by [`Hull::add_new_point`] included.
    points: Vec<Point6>,
    faces: Vec<Face>,
    /// Per point, the faces it sees strictly (some dead by now).
    sees: Vec<Vec<usize>>,
    done: Vec<bool>,
    /// Marks for the current insertion: faces seen, points already tested.
    face_mark: Vec<usize>,
    point_mark: Vec<usize>,
}

impl Hull {
    fn new(points: &[Point6], s: [usize; 7]) -> Hull {
        let n = points.len();
        let mut hull = Hull {
            points: points.to_vec(),
            faces: Vec::new(),
            sees: vec![Vec::new(); n],
            done: vec![false; n],
            face_mark: Vec::new(),
            point_mark: vec![usize::MAX; n],
        };
        for &i in &s {
            hull.done[i] = true;
        }
        // Face i holds every simplex vertex but s[i], in order; it is oriented so that
        // s[i] (inside) is on its negative side.
        for i in 0..7 {
            let mut v = [0usize; 6];
            let mut slot = 0;
            for (j, &x) in s.iter().enumerate() {
                if j != i {
                    v[slot] = x;
                    slot += 1;
                }
            }
            let mut plane = Hyperplane::through(vertices(points, &v));
            if plane.side(vertices(points, &v), &points[s[i]]) == Sign::Positive {
                v.swap(0, 1);
                plane = Hyperplane::through(vertices(points, &v));
            }
            hull.faces.push(Face {
                v,
                plane,
                nbr: [0; 6],
                alive: true,
                conflicts: Vec::new(),
            });
            hull.face_mark.push(usize::MAX);
        }
        // Faces i and j share every vertex but s[i] and s[j]: in face i the slot of s[j]
        // faces j.
        for i in 0..7 {
            for k in 0..6 {
                let x = hull.faces[i].v[k];
                let j = s.iter().position(|&y| y == x).unwrap_or(i);
                hull.faces[i].nbr[k] = j;
            }
        }
        for q in 0..n {
            for f in 0..7 {
                hull.test(f, q);
            }
        }
        hull
    }

    /// Records that point `q` sees face `f` strictly, if it does and is still to come.
    fn test(&mut self, f: usize, q: usize) {
        if self.done[q] {
            return;
        }
        let face = &mut self.faces[f];
        if face
            .plane
            .side(vertices(&self.points, &face.v), &self.points[q])
            == Sign::Positive
        {
            face.conflicts.push(q);
            self.sees[q].push(f);
        }
    }

    /// Adds the points in quickhull's order: the faces in the order they were made, each
    /// still alive with points beyond it taking the farthest of them (by the rounded
    /// normal; any order gives the same hull, this one builds far fewer faces that die
    /// again than a random one, and never adds a point that ends up inside). A face once
    /// passed gains no points later (points are given only to new faces, which come after
    /// it), so one pass adds every point outside the hull.
    fn finish(&mut self) {
        let mut f = 0;
        while f < self.faces.len() {
            if self.faces[f].alive && !self.faces[f].conflicts.is_empty() {
                let p = self.farthest(f);
                self.add_point(p);
            }
            f += 1;
        }
    }

    /// The point beyond face `f` farthest from its hyperplane, as rounded.
    fn farthest(&self, f: usize) -> usize {
        let face = &self.faces[f];
        let (n, _) = face.plane.rounded_normal();
        let b = face.plane.base();
        let height = |q: usize| -> f64 {
            let x = &self.points[q];
            (0..6).map(|k| n[k] * (x[k] - b[k])).sum()
        };
        let mut best = face.conflicts[0];
        let mut top = height(best);
        for &q in &face.conflicts[1..] {
            let h = height(q);
            if h > top {
                (best, top) = (q, h);
            }
        }
        best
    }

    /// Adds `q`, a point not among the hull's, if it sees face `f` (alive) strictly: the
    /// faces it sees strictly form a connected region of the boundary, found from `f`
    /// across the faces' neighbours with the exact side test, and `q` is then joined to
    /// its horizon as by [`Hull::add_point`]. `false` (and nothing changed) when it does
    /// not see `f` strictly.
    fn add_new_point(&mut self, q: Point6, f: usize) -> bool {
        let mut tested: rustc_hash::FxHashSet<usize> = Default::default();
        let mut stack = vec![f];
        tested.insert(f);
        let mut visible = Vec::new();
        while let Some(g) = stack.pop() {
            let face = &mut self.faces[g];
            if !face.alive || face.plane.side(vertices(&self.points, &face.v), &q) != Sign::Positive
            {
                continue;
            }
            visible.push(g);
            for &h in &self.faces[g].nbr {
                if tested.insert(h) {
                    stack.push(h);
                }
            }
        }
        if visible.is_empty() {
            return false;
        }
        let p = self.points.len();
        self.points.push(q);
        self.sees.push(visible);
        self.done.push(false);
        self.point_mark.push(usize::MAX);
        self.add_point(p);
        true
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
            self.face_mark[f] = p;
        }
        let mut horizon = Vec::new();
        for &f in &visible {
            for k in 0..6 {
                let g = self.faces[f].nbr[k];
                if self.face_mark[g] != p {
                    horizon.push((f, k, g));
                }
            }
        }
        let mut open: FxHashMap<[usize; 5], (usize, usize)> = FxHashMap::default();
        for (f, k, g) in horizon {
            let mut v = self.faces[f].v;
            v[k] = p;
            let nf = self.faces.len();
            let plane = Hyperplane::through(vertices(&self.points, &v));
            let mut nbr = [usize::MAX; 6];
            nbr[k] = g;
            if let Some(slot) = self.faces[g].nbr.iter().position(|&x| x == f) {
                self.faces[g].nbr[slot] = nf;
            }
            self.faces.push(Face {
                v,
                plane,
                nbr,
                alive: true,
                conflicts: Vec::new(),
            });
            self.face_mark.push(usize::MAX);
            // The other ridges hold the new point: each is shared with one other new face.
            for m in (0..6).filter(|&m| m != k) {
                let mut key = [0usize; 5];
                let mut slot = 0;
                for (j, &x) in v.iter().enumerate() {
                    if j != m {
                        key[slot] = x;
                        slot += 1;
                    }
                }
                key.sort_unstable();
                if let Some((other, om)) = open.remove(&key) {
                    self.faces[nf].nbr[m] = other;
                    self.faces[other].nbr[om] = nf;
                } else {
                    open.insert(key, (nf, m));
                }
            }
            // A point that sees the new face saw one of the two it came between.
            let candidates: Vec<usize> = self.faces[f]
                .conflicts
                .iter()
                .chain(&self.faces[g].conflicts)
                .copied()
                .collect();
            for q in candidates {
                if self.point_mark[q] != nf {
                    self.point_mark[q] = nf;
                    self.test(nf, q);
                }
            }
        }
        debug_assert!(open.is_empty(), "the horizon is not closed");
        for &f in &visible {
            self.faces[f].alive = false;
            self.faces[f].conflicts = Vec::new();
        }
    }
}

/// Seven affinely independent points, chosen greedily in floating point (each the farthest
/// from the affine hull of those before) and confirmed exactly; when rounding misleads the
/// greedy choice, an exact elimination chooses. `None` when the points do not span `R^6`.
fn first_simplex(points: &[Point6]) -> Option<[usize; 7]> {
    if let Some(s) = greedy_simplex(points) {
        let v = vertices(points, &[s[0], s[1], s[2], s[3], s[4], s[5]]);
        if Hyperplane::through(v).side(v, &points[s[6]]) != Sign::Zero {
            return Some(s);
        }
    }
    exact_simplex(points)
}

fn greedy_simplex(points: &[Point6]) -> Option<[usize; 7]> {
    let a0 = *points.first()?;
    let mut chosen = [0usize; 7];
    let mut basis: Vec<[f64; 6]> = Vec::new();
    for slot in chosen.iter_mut().skip(1) {
        let mut best = (0.0f64, None);
        for (i, p) in points.iter().enumerate() {
            let mut r: [f64; 6] = std::array::from_fn(|k| p[k] - a0[k]);
            for b in &basis {
                let t: f64 = (0..6).map(|k| r[k] * b[k]).sum();
                for k in 0..6 {
                    r[k] -= t * b[k];
                }
            }
            let len: f64 = r.iter().map(|x| x * x).sum();
            if len > best.0 {
                best = (len, Some((i, r)));
            }
        }
        let (i, r) = best.1?;
        let len = best.0.sqrt();
        basis.push(r.map(|x| x / len));
        *slot = i;
    }
    Some(chosen)
}

/// Fraction-free elimination on the differences from the first point, in dyadic
/// arithmetic: the first six points that each raise the rank.
fn exact_simplex(points: &[Point6]) -> Option<[usize; 7]> {
    use crate::predicates::Dyadic;
    let exact = |x: f64| Dyadic::from_f64(x).unwrap_or(Dyadic::ZERO);
    let a0 = points.first()?.map(exact);
    let mut rows: Vec<([Dyadic; 6], usize)> = Vec::new();
    let mut chosen = [0usize; 7];
    for (i, p) in points.iter().enumerate().skip(1) {
        let mut r: [Dyadic; 6] = std::array::from_fn(|k| &exact(p[k]) - &a0[k]);
        for (row, pivot) in &rows {
            if r[*pivot].sign() != Sign::Zero {
                let (a, b) = (row[*pivot].clone(), r[*pivot].clone());
                r = std::array::from_fn(|k| &(&a * &r[k]) - &(&b * &row[k]));
            }
        }
        if let Some(pivot) = r.iter().position(|x| x.sign() != Sign::Zero) {
            rows.push((r, pivot));
            chosen[rows.len()] = i;
            if rows.len() == 6 {
                return Some(chosen);
            }
        }
    }
    None
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// Every ridge is shared by exactly two facets, and every point is on the inner side
    /// (or on the hyperplane) of every facet: a closed convex surface around the points.
    pub(crate) fn assert_closed_and_convex(points: &[Point6], facets: &mut [Facet]) {
        let mut ridges: std::collections::HashMap<[usize; 5], usize> = Default::default();
        for f in facets.iter() {
            for m in 0..6 {
                let mut key: Vec<usize> = f.v.to_vec();
                key.remove(m);
                key.sort_unstable();
                *ridges.entry(key.try_into().unwrap()).or_default() += 1;
            }
        }
        assert!(
            ridges.values().all(|&c| c == 2),
            "a ridge not shared by two"
        );
        for f in facets.iter_mut() {
            let v = vertices(points, &f.v);
            for q in points {
                assert_ne!(
                    f.plane.side(v, q),
                    Sign::Positive,
                    "a point outside {:?}",
                    f.v
                );
            }
        }
    }

    #[test]
    fn the_cross_polytope() {
        // +-e_k: 64 facets, one per orthant.
        let points: Vec<Point6> = (0..12)
            .map(|i| {
                std::array::from_fn(|k| {
                    if k == i / 2 {
                        1.0 - 2.0 * (i % 2) as f64
                    } else {
                        0.0
                    }
                })
            })
            .collect();
        let mut f = hull_facets(&points).unwrap();
        assert_eq!(f.len(), 64);
        assert_closed_and_convex(&points, &mut f);
    }

    #[test]
    fn flat_sets_have_no_hull() {
        let points: Vec<Point6> = (0..20)
            .map(|i| {
                [
                    f64::from(i),
                    f64::from(i * i % 7),
                    1.0,
                    2.0,
                    f64::from(i % 3),
                    0.0,
                ]
            })
            .collect();
        assert!(hull_facets(&points).is_none());
    }

    #[test]
    fn random_and_degenerate_clouds_give_closed_convex_hulls() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        for round in 0..120 {
            let n = rng.random_range(7..40);
            let grid = round % 2 == 0;
            let mut pts: Vec<Point6> = (0..n)
                .map(|_| {
                    std::array::from_fn(|_| {
                        if grid {
                            f64::from(rng.random_range(-1i8..=1))
                        } else {
                            rng.random_range(-1.0..1.0)
                        }
                    })
                })
                .collect();
            let copy = pts.clone();
            pts.extend(copy.iter().take(4));
            if let Some(mut f) = hull_facets(&pts) {
                assert_closed_and_convex(&pts, &mut f);
            }
        }
    }
}
