//! The L-infinity measure: by enumerating candidate facet normals with a full support
//! function each (`O(d^3)`, fastest up to about fifty contacts), or by great-circle
//! sweeps (`O(d^2 log d)`, see the module docs of [`super`]); both take the same
//! directions.

use super::{cross, dot, norm, sub, W};

/// `h(v) = sum_i max(0, v . w+_i, v . w-_i)`, the support function of the Minkowski sum.
pub(super) fn support_of_sum(w: &[[W; 2]], v: &W) -> f64 {
    w.iter()
        .map(|[p, m]| 0.0f64.max(dot(v, p)).max(dot(v, m)))
        .sum()
}

/// How many of the directions a sweep ranks lowest get the full support function: the
/// sweep's running sums drift by a few units in the last place per update, so the true
/// minimum is among them unless more than this many directions tie to within that drift,
/// and then any of them is as good.
const SWEEP_FINALISTS: usize = 64;

/// Up to this many contacts the enumeration is faster than the sweep (measured: 280 µs
/// against 720 at 24 contacts, 4.2 ms against 2.8 at 64).
const ENUMERATION_CONTACTS: usize = 48;

/// The L-infinity measure over the Minkowski sum of `conv{0, w+, w-}`: by enumeration for
/// a few contacts, by sweeps beyond.
pub(super) fn epsilon_of_sum(w: &[[W; 2]]) -> f64 {
    if w.len() <= ENUMERATION_CONTACTS {
        epsilon_by_enumeration(w)
    } else {
        epsilon_by_sweep(w)
    }
}

/// The L-infinity measure by enumeration: the summands' face normals and the cross products of
/// every two edges of different summands, each with the full support function.
pub(super) fn epsilon_by_enumeration(w: &[[W; 2]]) -> f64 {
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

/// Below this many circles the sweep runs on the calling thread.
#[cfg(feature = "parallel")]
const PARALLEL_CIRCLES: usize = 96;

/// The L-infinity measure over the Minkowski sum of `conv{0, w+, w-}` (see the module
/// docs): face normals of the summands with the full support function, and the great
/// circle of each summand edge swept in angular order.
pub(super) fn epsilon_by_sweep(w: &[[W; 2]]) -> f64 {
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
    // Threads pay for themselves only on many circles (a thousand contacts: 3,000).
    #[cfg(feature = "parallel")]
    let finalists = if circles.len() > PARALLEL_CIRCLES {
        use rayon::prelude::*;
        circles
            .par_chunks(32)
            .map(sweep_some)
            .reduce(Finalists::default, Finalists::merge)
    } else {
        sweep_some(&circles)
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
        let (order, planar, summand) = (&self.order, &self.planar, &self.summand);
        let in_space = |xy: [f64; 2]| [0, 1, 2].map(|k| xy[0] * e1[k] + xy[1] * e2[k]);
        // A summand's maximiser changes only at its own events, so after its event k it is
        // read at a direction halfway to its next event at another angle. Halfway to the
        // next event of any summand would do in exact arithmetic, but two summands' events
        // can be an ulp apart, and in so thin an arc the rounding of the dot products
        // decides, wrongly for the rest of the sweep.
        let next_own: Vec<usize> = {
            let mut next = vec![usize::MAX; count];
            let mut first_of: Vec<usize> = vec![usize::MAX; w.len()];
            let mut last_of: Vec<usize> = vec![usize::MAX; w.len()];
            for k in 0..count {
                let j = summand[order[k].1 as usize];
                if last_of[j] == usize::MAX {
                    first_of[j] = k;
                } else {
                    next[last_of[j]] = k;
                }
                last_of[j] = k;
            }
            for j in 0..w.len() {
                if last_of[j] != usize::MAX {
                    next[last_of[j]] = first_of[j];
                }
            }
            next
        };
        let arc_after = |k: usize| -> W {
            let here = planar[order[k].1 as usize];
            // The summand's next event at another angle (cyclically).
            let mut n = next_own[k];
            let mut guard = 0;
            while order[n].0 == order[k].0 && n != k && guard < count {
                n = next_own[n];
                guard += 1;
            }
            let next = if order[n].0 == order[k].0 {
                [-here[1], here[0]]
            } else {
                planar[order[n].1 as usize]
            };
            let mid = [here[0] + next[0], here[1] + next[1]];
            // Antipodal neighbours: the arc between them is a half circle.
            if mid[0] * mid[0] + mid[1] * mid[1] < 1e-18 {
                in_space([-here[1], here[0]])
            } else {
                in_space(mid)
            }
        };
        // The state on the arc before the first event: each summand's maximiser on the arc
        // from its last event round to its first.
        self.choice.clear();
        let mut sum = [0.0; 3];
        let mut last_event = vec![usize::MAX; w.len()];
        for k in 0..count {
            last_event[summand[order[k].1 as usize]] = k;
        }
        for (j, s) in w.iter().enumerate() {
            let (c, x) = if last_event[j] == usize::MAX {
                // No event: one vertex (or none) wins all round; any direction tells.
                attaining(s, &in_space(planar[order[0].1 as usize]))
            } else {
                attaining(s, &arc_after(last_event[j]))
            };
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
