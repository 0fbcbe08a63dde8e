//! The gait search: A* over grasps (fingers unlabelled), slides and places as intervals
//! found by binary search on the two halves of the box certificate, and the replay that
//! gives the fingers back their labels. The types it answers in are the parent module's.

use super::{FingerAt, Gait, GaitError, GaitOptions, GaitStep, MAX_GAIT_FINGERS};
use crate::contact::Friction;
use crate::edge_contact::EdgeContact;
use crate::synthesis::polygon::Polygon;
use crate::synthesis::tuple::{EdgeTuple, Standing};
use arrayvec::ArrayVec;
use rustc_hash::FxHashMap as HashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A held grasp: position codes `edge * 2^bits + m`, sorted.
type Held = ArrayVec<u64, MAX_GAIT_FINGERS>;

#[derive(Clone, Copy, Debug)]
enum Move {
    Slide { from: u64, to: u64 },
    Place { at: u64 },
    Lift { at: u64 },
}

struct Search<'p> {
    polygon: &'p Polygon,
    friction: Friction,
    scale: u64,
    bits: u32,
    r: u64,
    lowest: u64,
    highest: u64,
    tuples: HashMap<ArrayVec<usize, MAX_GAIT_FINGERS>, EdgeTuple<'static>>,
}

impl<'p> Search<'p> {
    fn edge(&self, code: u64) -> usize {
        (code / self.scale) as usize
    }

    fn index(&self, code: u64) -> u64 {
        code % self.scale
    }

    fn finger(&self, code: u64) -> FingerAt {
        FingerAt {
            edge: self.edge(code),
            s: self.index(code) as f64 / self.scale as f64,
        }
    }

    /// The standing of the grasp at one end of every finger's interval in `boxes`
    /// (`(edge, lowest index, highest index)`): the highest indices (`use_hi`) or the
    /// lowest, in the parameters the library's contacts use (a clockwise polygon's edges
    /// run from their end, at `1 - s`, exact on the grid).
    fn standing_at(&mut self, boxes: &[(usize, u64, u64)], use_hi: bool) -> Standing {
        let key: ArrayVec<usize, MAX_GAIT_FINGERS> = boxes.iter().map(|b| b.0).collect();
        let (polygon, friction) = (self.polygon, self.friction);
        let tuple = self.tuples.entry(key).or_insert_with_key(|key| {
            let contacts: Vec<EdgeContact> = key
                .iter()
                .map(|&e| {
                    polygon
                        .edge_contact(e, 0.5, friction)
                        .expect("edges are checked when the search starts")
                })
                .collect();
            EdgeTuple::owned(contacts)
        });
        if !tuple.spans() {
            return Standing::NotSpanning;
        }
        let scale = self.scale as f64;
        let s: ArrayVec<f64, MAX_GAIT_FINGERS> = boxes
            .iter()
            .map(|&(_, lo, hi)| {
                let m = if use_hi { hi } else { lo } as f64 / scale;
                self.polygon.turned(m)
            })
            .collect();
        tuple.standing(&s)
    }

    /// The half of the box certificate one end of the intervals decides: for the highest
    /// indices (`use_hi`), the library's upper corner outside `U`; for the lowest, its
    /// lower corner outside `D`. Flipped, the highest indices make the library's lower
    /// corner (`1 - hi`), so the sets swap. As one finger's index grows this is true then
    /// false for the highest, false then true for the lowest.
    fn clear(&mut self, boxes: &[(usize, u64, u64)], use_hi: bool) -> bool {
        let against_u = use_hi == self.polygon.is_counter_clockwise();
        match self.standing_at(boxes, use_hi) {
            Standing::ForceClosure => true,
            Standing::NotSpanning => false,
            Standing::Stuck { in_d, in_u } => !(if against_u { in_u } else { in_d }),
        }
    }

    fn upper_clear(&mut self, boxes: &[(usize, u64, u64)]) -> bool {
        self.clear(boxes, true)
    }

    fn lower_clear(&mut self, boxes: &[(usize, u64, u64)]) -> bool {
        self.clear(boxes, false)
    }

    /// Every grasp of the box is force closure: the lower corner outside `D`, the upper
    /// outside `U` (a box meets `D` iff its lower corner is in it, `U` iff its upper is).
    fn box_holds(&mut self, boxes: &[(usize, u64, u64)]) -> bool {
        self.lower_clear(boxes) && self.upper_clear(boxes)
    }

    fn boxes_of(&self, held: &[u64]) -> ArrayVec<(usize, u64, u64), MAX_GAIT_FINGERS> {
        held.iter()
            .map(|&c| {
                let m = self.index(c);
                (self.edge(c), m - self.r, m + self.r)
            })
            .collect()
    }

    fn holds(&mut self, held: &[u64]) -> bool {
        let b = self.boxes_of(held);
        self.box_holds(&b)
    }

    fn point_holds(&mut self, held: &[u64]) -> bool {
        let b: ArrayVec<(usize, u64, u64), MAX_GAIT_FINGERS> = held
            .iter()
            .map(|&c| (self.edge(c), self.index(c), self.index(c)))
            .collect();
        self.box_holds(&b)
    }

    /// The grasps one step from `held`, with the step.
    fn neighbours(&mut self, held: &Held, hold: usize, spare: bool, out: &mut Vec<(Held, Move)>) {
        out.clear();
        if held.len() == hold {
            for i in 0..held.len() {
                self.slides(held, i, out);
            }
            if spare {
                for e in 0..self.polygon.len() {
                    self.places(held, e, out);
                }
            }
        } else {
            for i in 0..held.len() {
                let mut rest = held.clone();
                let at = rest.remove(i);
                if self.holds(&rest) {
                    out.push((rest, Move::Lift { at }));
                }
            }
        }
    }

    /// Finger `i` sliding: up to the last index whose box's upper corner stays outside
    /// `U`, down to the first whose lower corner stays outside `D` (binary searches), never
    /// onto or past another finger on the edge.
    fn slides(&mut self, held: &Held, i: usize, out: &mut Vec<(Held, Move)>) {
        let code = held[i];
        let (e, m) = (self.edge(code), self.index(code));
        let same_edge = |j: usize| j != i && self.edge(held[j]) == e;
        let above = (0..held.len())
            .filter(|&j| same_edge(j) && held[j] > code)
            .map(|j| self.index(held[j]) - 1)
            .min()
            .unwrap_or(self.highest)
            .min(self.highest);
        let below = (0..held.len())
            .filter(|&j| same_edge(j) && held[j] < code)
            .map(|j| self.index(held[j]) + 1)
            .max()
            .unwrap_or(self.lowest)
            .max(self.lowest);
        let base = self.boxes_of(held);
        let r = self.r;
        let with = |lo: u64, hi: u64| {
            let mut b = base.clone();
            b[i].1 = lo;
            b[i].2 = hi;
            b
        };
        // The largest m' in (m, above] with the upper corner of [m - r, m' + r] clear.
        let top = last_true(m + 1, above, |t| self.upper_clear(&with(m - r, t + r)));
        // The smallest m' in [below, m) with the lower corner of [m' - r, m + r] clear.
        let bottom = first_true(below, m.saturating_sub(1), |t| {
            self.lower_clear(&with(t - r, m + r))
        });
        let targets = bottom
            .map(|b| b..m)
            .into_iter()
            .flatten()
            .chain(top.map(|t| m + 1..t + 1).into_iter().flatten());
        for t in targets {
            let to = e as u64 * self.scale + t;
            let mut next = held.clone();
            next[i] = to;
            out.push((next, Move::Slide { from: code, to }));
        }
    }

    /// The free finger onto edge `e`: the indices where the box of all `hold + 1` fingers
    /// holds form an interval (lower corner clear from some index on, upper corner clear
    /// up to some index), found by two binary searches.
    fn places(&mut self, held: &Held, e: usize, out: &mut Vec<(Held, Move)>) {
        let (lowest, highest, r) = (self.lowest, self.highest, self.r);
        let base = self.boxes_of(held);
        let insert = |m: u64| {
            let mut b = base.clone();
            let at = b.iter().position(|x| x.0 > e).unwrap_or(b.len());
            b.insert(at, (e, m - r, m + r));
            b
        };
        let Some(from) = first_true(lowest, highest, |m| self.lower_clear(&insert(m))) else {
            return;
        };
        let Some(to) = last_true(from, highest, |m| self.upper_clear(&insert(m))) else {
            return;
        };
        for m in from..=to {
            let at = e as u64 * self.scale + m;
            if held.contains(&at) {
                continue;
            }
            let mut next = held.clone();
            let pos = next.iter().position(|&c| c > at).unwrap_or(next.len());
            next.insert(pos, at);
            out.push((next, Move::Place { at }));
        }
    }
}

/// The smallest `t` in `[lo, hi]` with `pred(t)`, for a `pred` false then true.
fn first_true(lo: u64, hi: u64, mut pred: impl FnMut(u64) -> bool) -> Option<u64> {
    if lo > hi || !pred(hi) {
        return None;
    }
    let (mut a, mut b) = (lo, hi);
    while a < b {
        let mid = a + (b - a) / 2;
        if pred(mid) {
            b = mid;
        } else {
            a = mid + 1;
        }
    }
    Some(a)
}

/// The largest `t` in `[lo, hi]` with `pred(t)`, for a `pred` true then false.
fn last_true(lo: u64, hi: u64, mut pred: impl FnMut(u64) -> bool) -> Option<u64> {
    if lo > hi || !pred(lo) {
        return None;
    }
    let (mut a, mut b) = (lo, hi);
    while a < b {
        let mid = a + (b - a).div_ceil(2);
        if pred(mid) {
            a = mid;
        } else {
            b = mid - 1;
        }
    }
    Some(a)
}

/// A gait with the fewest steps from `start` to `goal` (each `options.hold` fingers on the
/// polygon's edges, at grid points), under friction `friction` at every finger, or why
/// there is none. The start and goal are checked before any search: first the exact test
/// at their points, then their boxes. The goal is reached when the fingers on the object
/// sit at the goal's points, whichever finger is where.
///
/// ```
/// use forceclosure::synthesis::{plan_gait, FingerAt, GaitOptions, GaitStep, Polygon};
/// use forceclosure::Friction;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let at = |edge, s| FingerAt { edge, s };
/// // Two fingers pinch bottom and top; end pinching left and right.
/// // Friction above 1, so two fingers on adjacent sides can hold too (near the corner).
/// let gait = plan_gait(&square, Friction::new(1.5)?, GaitOptions::new(2, 3),
///     &[at(0, 0.5), at(2, 0.5)], &[at(1, 0.5), at(3, 0.5)])?;
/// assert!(gait.steps.len() >= 4, "at least two places and two lifts");
/// assert!(matches!(gait.steps[0], GaitStep::Place { finger: 2, .. } | GaitStep::Slide { .. }));
/// assert_eq!(gait.grasps.len(), gait.steps.len() + 1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// A [`GaitError`]: the input named, a start or goal that does not hold, no gait at this
/// resolution, or the search limit.
pub fn plan_gait(
    polygon: &Polygon,
    friction: Friction,
    options: GaitOptions,
    start: &[FingerAt],
    goal: &[FingerAt],
) -> Result<Gait, GaitError> {
    plan_gait_reporting(polygon, friction, options, start, goal, |_| {})
}

/// How many grasps the search explores between two calls of a progress report.
pub const GAIT_PROGRESS_EVERY: usize = 4096;

/// [`plan_gait`], calling `progress` with the number of grasps explored so far every
/// [`GAIT_PROGRESS_EVERY`] of them (a search at a fine grid can take seconds).
///
/// ```
/// use forceclosure::synthesis::{plan_gait_reporting, FingerAt, GaitOptions, Polygon};
/// use forceclosure::Friction;
/// let l = Polygon::new(&[[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [1.0, 1.0], [1.0, 4.0], [0.0, 4.0]])?;
/// let at = |edge| FingerAt { edge, s: 0.5 };
/// let mut reports = Vec::new();
/// let gait = plan_gait_reporting(&l, Friction::new(0.5)?, GaitOptions::new(3, 6),
///     &[at(0), at(2), at(4)], &[at(1), at(3), at(5)], |n| reports.push(n))?;
/// assert_eq!(reports.len(), gait.explored / 4096);
/// assert!(reports.windows(2).all(|w| w[0] < w[1]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// As [`plan_gait`].
pub fn plan_gait_reporting(
    polygon: &Polygon,
    friction: Friction,
    options: GaitOptions,
    start: &[FingerAt],
    goal: &[FingerAt],
    mut progress: impl FnMut(usize),
) -> Result<Gait, GaitError> {
    let GaitOptions {
        hold,
        bits,
        tolerance,
        spare_finger,
        max_explored,
    } = options;
    let fingers = hold + usize::from(spare_finger);
    if hold < 2 || fingers > MAX_GAIT_FINGERS {
        return Err(GaitError::Hold { hold });
    }
    if !(1..=20).contains(&bits) {
        return Err(GaitError::Bits { bits });
    }
    let scale = 1u64 << bits;
    let r = u64::from(tolerance);
    let (lowest, highest) = (1 + r, (scale - 1).saturating_sub(r));
    if lowest > highest {
        return Err(GaitError::Tolerance { tolerance, bits });
    }
    let mut search = Search {
        polygon,
        friction,
        scale,
        bits,
        r,
        lowest,
        highest,
        tuples: HashMap::default(),
    };
    let start = search.read(start, "start", hold)?;
    let goal = search.read(goal, "goal", hold)?;
    if !search.point_holds(&start) {
        return Err(GaitError::StartNotForceClosure);
    }
    if !search.point_holds(&goal) {
        return Err(GaitError::GoalNotForceClosure);
    }
    if !search.holds(&start) {
        return Err(GaitError::StartNotCertified);
    }
    if !search.holds(&goal) {
        return Err(GaitError::GoalNotCertified);
    }
    // Finger i starts at start[i]; the search runs on sorted codes.
    let first: Vec<Option<u64>> = start.iter().map(|&c| Some(c)).collect();
    let (mut start, mut goal) = (start, goal);
    start.sort_unstable();
    goal.sort_unstable();
    // A* on steps, with a lower bound on the steps left. Every goal point not held needs
    // a finger to arrive: by a slide along its edge (one step), which needs a finger on
    // that edge that is not on a goal point (a finger leaving a goal point leaves one to
    // fill), or by a place (one step) that some lift must balance (one more: the grasp
    // ends with `hold` fingers, so lifts are places plus the extra finger now held). So
    // per edge, with `m` goal points missing and `f` fingers off the goal on it, at least
    // `min(m, f) + 2 (m - min(m, f))` steps, plus one for an extra finger held. A step
    // lowers the bound by at most one (a slide onto the goal: one point filled; a place
    // onto it: two less, one more for the extra finger; a place beside it: a slide made
    // possible, one more for the extra finger; a lift: the extra finger gone), so it is
    // consistent: the first time the goal leaves the queue its number of steps is the
    // fewest, as breadth-first search would find (the tests hold it to one). At the start
    // of a gait that moves every finger to another edge it is exact.
    let scale = search.scale;
    let estimate = |held: &Held| -> usize {
        let mut steps = usize::from(held.len() > hold);
        for (k, &g) in goal.iter().enumerate() {
            let e = g / scale;
            // Each edge once, at its first goal point.
            if held.contains(&g)
                || goal[..k]
                    .iter()
                    .any(|&h| h / scale == e && !held.contains(&h))
            {
                continue;
            }
            let missing = goal
                .iter()
                .filter(|&&h| h / scale == e && !held.contains(&h))
                .count();
            let off_goal = held
                .iter()
                .filter(|&&c| c / scale == e && !goal.contains(&c))
                .count();
            let slides = missing.min(off_goal);
            steps += slides + 2 * (missing - slides);
        }
        steps
    };
    // Per grasp: the fewest steps found so far, and the grasp and move it came from.
    let mut best: HashMap<Held, (usize, Option<(Held, Move)>)> = HashMap::default();
    best.insert(start.clone(), (0, None));
    // Smallest estimate of the total first; among equals the grasp farther along.
    let mut open: BinaryHeap<(Reverse<usize>, usize, Reverse<u64>, Held)> = BinaryHeap::new();
    let mut pushed = 0u64;
    open.push((Reverse(estimate(&start)), 0, Reverse(pushed), start.clone()));
    let mut explored = 0;
    let mut next = Vec::new();
    loop {
        let Some((_, steps, _, held)) = open.pop() else {
            return Err(GaitError::NotConnected { explored });
        };
        if best.get(&held).is_some_and(|&(g, _)| g < steps) {
            // Reached again later with fewer steps: this entry is stale.
            continue;
        }
        if held == goal {
            break;
        }
        explored += 1;
        if explored % GAIT_PROGRESS_EVERY == 0 {
            progress(explored);
        }
        if explored > max_explored {
            return Err(GaitError::SearchLimit {
                explored: explored - 1,
            });
        }
        search.neighbours(&held, hold, spare_finger, &mut next);
        for (grasp, step) in next.drain(..) {
            let g = steps + 1;
            if best.get(&grasp).is_some_and(|&(known, _)| known <= g) {
                continue;
            }
            best.insert(grasp.clone(), (g, Some((held.clone(), step))));
            pushed += 1;
            open.push((Reverse(g + estimate(&grasp)), g, Reverse(pushed), grasp));
        }
    }
    // The moves back from the goal, then replayed with finger labels.
    let mut moves = Vec::new();
    let mut at = goal;
    while let Some((before, step)) = best[&at].1.clone() {
        moves.push(step);
        at = before;
    }
    moves.reverse();
    Ok(replay(&search, first, fingers, &moves, explored))
}

fn replay(
    search: &Search<'_>,
    mut on: Vec<Option<u64>>,
    fingers: usize,
    moves: &[Move],
    explored: usize,
) -> Gait {
    on.resize(fingers, None);
    let view = |on: &[Option<u64>]| on.iter().map(|c| c.map(|c| search.finger(c))).collect();
    let mut grasps = vec![view(&on)];
    let mut steps = Vec::with_capacity(moves.len());
    for &m in moves {
        let label = |on: &[Option<u64>], code: Option<u64>| {
            on.iter()
                .position(|&c| c == code)
                .expect("a move's finger is in the grasp it leaves")
        };
        let step = match m {
            Move::Slide { from, to } => {
                let f = label(&on, Some(from));
                on[f] = Some(to);
                let (a, b) = (search.finger(from), search.finger(to));
                GaitStep::Slide {
                    finger: f,
                    edge: a.edge,
                    from: a.s,
                    to: b.s,
                }
            }
            Move::Place { at } => {
                let f = label(&on, None);
                on[f] = Some(at);
                let p = search.finger(at);
                GaitStep::Place {
                    finger: f,
                    edge: p.edge,
                    s: p.s,
                }
            }
            Move::Lift { at } => {
                let f = label(&on, Some(at));
                on[f] = None;
                GaitStep::Lift { finger: f }
            }
        };
        steps.push(step);
        grasps.push(view(&on));
    }
    Gait {
        steps,
        grasps,
        explored,
    }
}

impl Search<'_> {
    /// A grasp's codes in the order given, checked: count, edges, grid, distinct points.
    fn read(
        &self,
        grasp: &[FingerAt],
        which: &'static str,
        hold: usize,
    ) -> Result<Held, GaitError> {
        if grasp.len() != hold {
            return Err(GaitError::FingerCount {
                which,
                expected: hold,
                got: grasp.len(),
            });
        }
        let mut codes = Held::new();
        for (finger, f) in grasp.iter().enumerate() {
            if f.edge >= self.polygon.len() {
                return Err(GaitError::NoSuchEdge {
                    which,
                    finger,
                    edge: f.edge,
                    edges: self.polygon.len(),
                });
            }
            let m = f.s * self.scale as f64;
            let on_grid = m.fract() == 0.0 && m >= self.lowest as f64 && m <= self.highest as f64;
            if !on_grid {
                return Err(GaitError::OffGrid {
                    which,
                    finger,
                    s: f.s,
                    bits: self.bits,
                    lowest: self.lowest,
                    highest: self.highest,
                });
            }
            let code = f.edge as u64 * self.scale + m as u64;
            if let Some(first) = codes.iter().position(|&c| c == code) {
                return Err(GaitError::SamePoint {
                    which,
                    first,
                    second: finger,
                });
            }
            codes.push(code);
        }
        Ok(codes)
    }
}
