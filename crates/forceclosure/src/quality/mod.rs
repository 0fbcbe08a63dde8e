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
//!   each (`O(d^3)`), which the tests keep as the oracle.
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

fn norm(a: &W) -> f64 {
    a[0].hypot(a[1]).hypot(a[2])
}

/// The binary exponent `e` of a positive finite `x` (`x / 2^e` in `[1, 2)`), subnormals
/// included; 0 for zero or a non-finite `x`.
fn binary_exponent(x: f64) -> i32 {
    if x == 0.0 || !x.is_finite() {
        return 0;
    }
    let bits = x.abs().to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // Subnormal: the leading one's position in the fraction.
        -1011 - (bits & ((1u64 << 52) - 1)).leading_zeros() as i32
    } else {
        biased - 1023
    }
}

/// `x * 2^k`, in two steps so that neither factor leaves the range of `f64`: exact unless
/// the result underflows.
fn times_power_of_two(x: f64, k: i32) -> f64 {
    x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2)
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
                .map(|c| (c.x - r.x).hypot(c.y - r.y))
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
            let l = ux.hypot(uy);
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
            // The support of the outward normal is attained on the facet's own points.
            let v = cross(&sub(pb, pa), &sub(pc, pa));
            let len = norm(&v);
            if len > 0.0 && len.is_finite() {
                let h = dot(&v, pa).max(dot(&v, pb)).max(dot(&v, pc));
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

/// `h(v) = sum_i max(0, v . w+_i, v . w-_i)`, the support function of the Minkowski sum.
fn support_of_sum(w: &[[W; 2]], v: &W) -> f64 {
    w.iter()
        .map(|[p, m]| 0.0f64.max(dot(v, p)).max(dot(v, m)))
        .sum()
}

/// How many of the directions a sweep ranks lowest get the full support function: the
/// sweep's running sums drift by a few units in the last place per update, so the true
/// minimum is among them unless more than this many directions tie to within that drift,
/// and then any of them is as good.
const SWEEP_FINALISTS: usize = 64;

/// The L-infinity measure over the Minkowski sum of `conv{0, w+, w-}` (see the module
/// docs): face normals of the summands with the full support function, and the great
/// circle of each summand edge swept in angular order.
fn epsilon_of_sum(w: &[[W; 2]]) -> f64 {
    let mut best = f64::INFINITY;
    let consider = |v: &W, best: &mut f64| {
        let len = norm(v);
        if len > 0.0 && len.is_finite() {
            *best = best.min(support_of_sum(w, v) / len);
        }
    };
    for [p, m] in w {
        let v = cross(p, m);
        consider(&v, &mut best);
        consider(&v.map(|x| -x), &mut best);
    }
    // Edges of each summand: w+, w-, w+ - w- (a segment when mu = 0).
    let edges: Vec<[W; 3]> = w.iter().map(|[p, m]| [*p, *m, sub(p, m)]).collect();
    // The finalists over all circles: (approximate value, direction), largest first. The
    // order is total (ties broken by the direction), so the finalists are the same set
    // however the circles are split between threads.
    let circles: Vec<&W> = edges.iter().flatten().collect();
    let sweep_some = |circles: &[&W]| {
        let mut finalists = Finalists::default();
        let mut sweep = Sweep::default();
        for a in circles {
            sweep.run(w, &edges, a, &mut |approx, v| {
                finalists.offer(Finalist(approx, v))
            });
        }
        finalists
    };
    #[cfg(feature = "parallel")]
    let finalists = {
        use rayon::prelude::*;
        circles
            .par_chunks(32)
            .map(sweep_some)
            .reduce(Finalists::default, Finalists::merge)
    };
    #[cfg(not(feature = "parallel"))]
    let finalists = sweep_some(&circles);
    for Finalist(_, v) in finalists.0 {
        consider(&v, &mut best);
    }
    if best.is_finite() {
        best.max(0.0)
    } else {
        0.0
    }
}

/// A direction the sweep ranked, ordered by its approximate value, then by the direction.
struct Finalist(f64, W);

impl Finalist {
    fn key(&self) -> impl Iterator<Item = f64> + '_ {
        std::iter::once(self.0).chain(self.1)
    }
}

impl PartialEq for Finalist {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o).is_eq()
    }
}
impl Eq for Finalist {}
impl PartialOrd for Finalist {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Finalist {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.key()
            .zip(o.key())
            .map(|(a, b)| a.total_cmp(&b))
            .find(|c| c.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    }
}

/// The [`SWEEP_FINALISTS`] lowest directions offered, largest on top.
#[derive(Default)]
struct Finalists(std::collections::BinaryHeap<Finalist>);

impl Finalists {
    fn offer(&mut self, f: Finalist) {
        if self.0.len() < SWEEP_FINALISTS {
            self.0.push(f);
        } else if self.0.peek().is_some_and(|top| f < *top) {
            self.0.pop();
            self.0.push(f);
        }
    }

    #[cfg_attr(not(feature = "parallel"), allow(dead_code))]
    fn merge(mut self, other: Finalists) -> Finalists {
        for f in other.0 {
            self.offer(f);
        }
        self
    }
}

/// One great circle's sweep, with buffers reused from circle to circle.
#[derive(Default)]
struct Sweep {
    /// Per event: its direction `v`, the unit vector of its in-plane coordinates, its
    /// length and its summand.
    directions: Vec<W>,
    planar: Vec<[f64; 2]>,
    length: Vec<f64>,
    summand: Vec<usize>,
    /// `(pseudo-angle, event)`, sorted: small, so that sorting moves little.
    order: Vec<(f64, u32)>,
    /// Which vertex attains each summand's support on the current arc: 0, `w+` or `w-`.
    choice: Vec<u8>,
}

/// An angle's monotone stand-in in `[0, 4)`, counter-clockwise from `(1, 0)`.
fn pseudo_angle([x, y]: [f64; 2]) -> f64 {
    let t = x / (x.abs() + y.abs());
    if y >= 0.0 {
        1.0 - t
    } else {
        3.0 + t
    }
}

/// Which of `0`, `p`, `m` maximises `d . x`, and that vertex.
fn attaining([p, m]: &[W; 2], d: &W) -> (u8, W) {
    let (sp, sm) = (dot(d, p), dot(d, m));
    if sp >= sm && sp > 0.0 {
        (1, *p)
    } else if sm > sp && sm > 0.0 {
        (2, *m)
    } else {
        (0, [0.0; 3])
    }
}

impl Sweep {
    /// Sweeps the great circle orthogonal to edge `a`, reporting each event direction
    /// `v` (unnormalised, `a x b` for an edge `b`) with its approximate `h(v) / |v|`.
    fn run(&mut self, w: &[[W; 2]], edges: &[[W; 3]], a: &W, report: &mut impl FnMut(f64, W)) {
        let la = norm(a);
        if la == 0.0 || !la.is_finite() {
            return;
        }
        // An orthonormal basis of the plane orthogonal to a.
        let axis = (0..3)
            .min_by(|&i, &j| a[i].abs().total_cmp(&a[j].abs()))
            .unwrap_or(0);
        let mut unit = [0.0; 3];
        unit[axis] = 1.0;
        let e1 = cross(a, &unit);
        let e1 = e1.map(|x| x / norm(&e1));
        let e2 = cross(a, &e1).map(|x| x / la);
        self.directions.clear();
        self.planar.clear();
        self.length.clear();
        self.summand.clear();
        self.order.clear();
        for (j, edges_j) in edges.iter().enumerate() {
            for b in edges_j {
                let v = cross(a, b);
                // v lies in the plane of e1 and e2, so its length is that of (x, y).
                let xy = [dot(&v, &e1), dot(&v, &e2)];
                let l = (xy[0] * xy[0] + xy[1] * xy[1]).sqrt();
                if l == 0.0 || !l.is_finite() {
                    continue;
                }
                let u = [xy[0] / l, xy[1] / l];
                for (v, u) in [(v, u), (v.map(|x| -x), [-u[0], -u[1]])] {
                    self.order
                        .push((pseudo_angle(u), self.directions.len() as u32));
                    self.directions.push(v);
                    self.planar.push(u);
                    self.length.push(l);
                    self.summand.push(j);
                }
            }
        }
        let count = self.order.len();
        if count == 0 {
            return;
        }
        self.order.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
        let (order, planar) = (&self.order, &self.planar);
        let in_space = |xy: [f64; 2]| [0, 1, 2].map(|k| xy[0] * e1[k] + xy[1] * e2[k]);
        // A direction strictly inside the arc after sorted event k, up to the next event
        // at another angle.
        let arc_after = |k: usize| -> W {
            let here = planar[order[k].1 as usize];
            let next = (1..=count)
                .map(|s| order[(k + s) % count])
                .find(|e| e.0 != order[k].0)
                .map_or([-here[1], here[0]], |e| planar[e.1 as usize]);
            let mid = [here[0] + next[0], here[1] + next[1]];
            // Antipodal neighbours: the arc between them is a half circle.
            if mid[0] * mid[0] + mid[1] * mid[1] < 1e-18 {
                in_space([-here[1], here[0]])
            } else {
                in_space(mid)
            }
        };
        // The state on the arc before the first event (after the last one).
        let start = arc_after(count - 1);
        self.choice.clear();
        let mut sum = [0.0; 3];
        for summand in w {
            let (c, x) = attaining(summand, &start);
            self.choice.push(c);
            sum = [0, 1, 2].map(|k| sum[k] + x[k]);
        }
        for (k, &(_, e)) in order.iter().enumerate() {
            let e = e as usize;
            let (v, j) = (self.directions[e], self.summand[e]);
            report(dot(&v, &sum) / self.length[e], v);
            let (c, x) = attaining(&w[j], &arc_after(k));
            if c != self.choice[j] {
                let old = match self.choice[j] {
                    1 => w[j][0],
                    2 => w[j][1],
                    _ => [0.0; 3],
                };
                sum = [0, 1, 2].map(|i| sum[i] - old[i] + x[i]);
                self.choice[j] = c;
            }
        }
    }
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
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The hull volume by the new hull and by the brute-force oracle, held to each other.
    fn volume_both_ways(points: &[W]) -> f64 {
        let (fast, slow) = (l1_measures(points, false).1, brute::hull_volume(points));
        assert!(
            (fast - slow).abs() <= 1e-12 * slow.abs().max(1e-300),
            "hull {fast} against brute force {slow}"
        );
        fast
    }

    fn cube() -> Vec<W> {
        (0..8)
            .map(|b| [(b & 1) as f64, ((b >> 1) & 1) as f64, ((b >> 2) & 1) as f64])
            .collect()
    }

    #[test]
    fn volumes_of_known_solids() {
        assert_eq!(volume_both_ways(&cube()), 1.0);
        let tetra = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        assert!((volume_both_ways(&tetra) - 1.0 / 6.0).abs() < 1e-15);
        let octa: Vec<W> = (0..3)
            .flat_map(|k| {
                [1.0, -1.0].map(|s| {
                    let mut p = [0.0; 3];
                    p[k] = s;
                    p
                })
            })
            .collect();
        assert!((volume_both_ways(&octa) - 4.0 / 3.0).abs() < 1e-15);
        // Flat sets span no volume.
        let square: Vec<W> = cube().into_iter().filter(|p| p[2] == 0.0).collect();
        assert_eq!(volume_both_ways(&square), 0.0);
        assert_eq!(volume_both_ways(&tetra[..3]), 0.0);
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
            (volume_both_ways(&pts) - 1.0).abs() < 1e-15,
            "{}",
            volume_both_ways(&pts)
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
            let v = volume_both_ways(&pts);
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
            let w = volume_both_ways(&pts);
            assert!((v - w).abs() <= 1e-12 * v, "{v} vs {w}");
            // Halving every coordinate divides the volume by 8, exactly in the facets.
            let half: Vec<W> = pts.iter().map(|p| p.map(|x| x / 2.0)).collect();
            assert!((volume_both_ways(&half) * 8.0 - w).abs() <= 1e-12 * w);
        }
    }

    /// Random grasps of 2 to 9 contacts from the stress families: all three measures equal
    /// the brute-force oracle's within 1e-12 relative (the same formulas on the same
    /// candidate directions and facets, so only rounding may differ).
    #[test]
    fn the_fast_measures_equal_the_brute_force_ones_on_small_grasps() {
        use crate::sampling::stress;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        let (mut closure, mut compared) = (0, 0);
        for round in 0..1500 {
            let d = 2 + round % 8;
            let (_, (mu, cs)) = stress::any_grasp(&mut rng, d);
            let Ok(cones) = crate::contact::cones_from_values::<Vec<_>>(&cs, &[mu]) else {
                continue;
            };
            let (w, _) = unit_wrenches(&cones, QualityFrame::default());
            let points: Vec<W> = w.iter().flat_map(|pair| pair.iter().copied()).collect();
            if !points.iter().flatten().all(|x| x.is_finite()) {
                continue;
            }
            let fc = is_force_closure_cones(&cones);
            let (l1, volume) = l1_measures(&points, fc);
            // Within 1e-12 relative, or within the rounding of a facet plane's offset (the
            // points have components below 2 here): a grasp barely force closure has an
            // epsilon of order 1e-17 that is rounding noise in either method.
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()) + 1e-14;
            let volume_slow = brute::hull_volume(&points);
            assert!(
                close(volume, volume_slow),
                "volume {volume} against {volume_slow}: {cones:?}"
            );
            if fc {
                closure += 1;
                let (l1_slow, linf, linf_slow) = (
                    brute::epsilon_of_points(&points),
                    epsilon_of_sum(&w),
                    brute::epsilon_of_sum(&w),
                );
                assert!(close(l1, l1_slow), "L1 {l1} against {l1_slow}: {cones:?}");
                assert!(
                    close(linf, linf_slow),
                    "Linf {linf} against {linf_slow}: {cones:?}"
                );
            }
            compared += 1;
        }
        assert!(compared > 1200 && closure > 300, "{compared} {closure}");
    }

    /// Contacts near `f64::MAX` are scaled first: finite measures, consistent with each
    /// other (a positive epsilon beside a positive volume), and equal to those of the same
    /// grasp at unit scale.
    #[test]
    fn huge_coordinates_give_the_measures_of_the_same_grasp_at_unit_scale() {
        let cone = |x: f64, y: f64, nx: f64, ny: f64| {
            FrictionCone::new(
                crate::Contact::new([x, y], [nx, ny]).unwrap(),
                crate::Friction::new(0.3).unwrap(),
            )
        };
        let unit = [
            cone(0.0, -1.0, 0.0, 1.0),
            cone(1.0, 1.0, -1.0, -1.0),
            cone(-1.0, 1.0, 1.0, -1.0),
        ];
        let big = 2f64.powi(1020);
        let huge = unit.map(|k| {
            let (c, n) = (k.contact().point(), k.contact().normal());
            cone(c.x * big, c.y * big, n.x, n.y)
        });
        let (a, b) = (
            quality(&unit, QualityFrame::default()),
            quality(&huge, QualityFrame::default()),
        );
        assert!(a.epsilon_l1 > 0.0 && a.l1_volume > 0.0);
        assert_eq!(a, b);
    }

    /// 400 contacts on a circle: the hull has every wrench as a vertex, and the measures
    /// stay what the sampled definition gives (no direction has a smaller support).
    #[test]
    fn many_contacts_are_measured_by_the_hulls() {
        let d = 400;
        let cones: Vec<FrictionCone> = (0..d)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / d as f64 + 0.1;
                FrictionCone::new(
                    crate::Contact::new([t.cos(), t.sin()], [-t.cos(), -t.sin() + 0.2]).unwrap(),
                    crate::Friction::new(0.4).unwrap(),
                )
            })
            .collect();
        let q = quality(&cones, QualityFrame::default());
        assert!(q.epsilon_l1 > 0.0 && q.epsilon_linf > q.epsilon_l1 && q.l1_volume > 0.0);
        // Random unit directions never see less than the measure (it is a minimum).
        let (w, _) = unit_wrenches(&cones, QualityFrame::default());
        let points: Vec<W> = w.iter().flat_map(|pair| pair.iter().copied()).collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for _ in 0..2000 {
            let v: W = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
            let l = norm(&v);
            let h1 = points
                .iter()
                .map(|p| dot(&v, p))
                .fold(f64::NEG_INFINITY, f64::max)
                / l;
            assert!(
                h1 >= q.epsilon_l1 * (1.0 - 1e-12),
                "{h1} < {}",
                q.epsilon_l1
            );
            assert!(support_of_sum(&w, &v) / l >= q.epsilon_linf * (1.0 - 1e-12));
        }
    }

    /// Friction far beyond 1: the wrenches grow with `mu`, so the epsilons grow in
    /// proportion, and a volume past the largest `f64` is infinite, never 0 beside a
    /// finite epsilon.
    #[test]
    fn huge_friction_scales_the_measures_and_overflows_only_the_volume() {
        let at = |mu: f64| {
            let cone = |x: f64, y: f64, nx: f64, ny: f64| {
                FrictionCone::new(
                    crate::Contact::new([x, y], [nx, ny]).unwrap(),
                    crate::Friction::new(mu).unwrap(),
                )
            };
            let g = [
                cone(0.0, -1.0, 0.0, 1.0),
                cone(1.0, 1.0, -1.0, -1.0),
                cone(-1.0, 1.0, 1.0, -1.0),
            ];
            quality(&g, QualityFrame::default())
        };
        let (a, b) = (at(1e100), at(1e300));
        assert!(a.l1_volume.is_finite() && a.l1_volume > 0.0);
        assert_eq!(b.l1_volume, f64::INFINITY);
        for (x, y) in [
            (a.epsilon_l1, b.epsilon_l1),
            (a.epsilon_linf, b.epsilon_linf),
        ] {
            assert!(
                y.is_finite() && (y / x / 1e200 - 1.0).abs() < 1e-12,
                "{x} {y}"
            );
        }
    }
}
