//! Searches on the grid of parameters `m / 2^k`, strictly inside the edges (`1 <= m <=
//! 2^k - 1`), for boxes certified by their two corners (module docs of [`super`]).
//!
//! A box `[l, u]` on spanning edges is force closure iff `l` is outside the down-set `D`
//! and `u` outside the up-set `U`. Call the grid points outside `D` *raised* (an up-set)
//! and those outside `U` *lowered* (a down-set). Everything here is exact: each answer is
//! a circuit sign ([`super::tuple::EdgeTuple::escapes`]), and widths along different edges
//! are compared as exact lengths (the crate-private predicate `scaled_length_order`, degree 2).

use super::tuple::EdgeTuple;
use crate::edge_contact::scaled_length;
use crate::predicates::on_edges::{crossing_order_sign, Circuit};
use crate::predicates::plane::scaled_length_order;
use crate::predicates::Sign;
use rustc_hash::FxHashMap as HashMap;
use smallvec::SmallVec;

/// A point of the grid, one index a finger: inline for up to four fingers (the memo
/// tables' keys and the search's corners were a heap allocation each).
pub(crate) type GridPoint = SmallVec<[u64; 4]>;
use std::cmp::Ordering;

/// The grid of one tuple, with the answers already known.
pub(crate) struct Grid<'t, 'a> {
    tuple: &'t EdgeTuple<'a>,
    scale: f64,
    /// The largest grid index strictly inside an edge, `2^k - 1`.
    top: u64,
    raised: HashMap<GridPoint, bool>,
    lowered: HashMap<GridPoint, bool>,
    signs: HashMap<GridPoint, SmallVec<[Sign; 8]>>,
}

impl<'t, 'a> Grid<'t, 'a> {
    /// The grid `m / 2^bits` on `tuple`'s edges, whose forces must span the plane; `bits`
    /// is capped at 52 (every grid point is then an exact `f64`).
    pub(crate) fn new(tuple: &'t EdgeTuple<'a>, bits: u32) -> Grid<'t, 'a> {
        debug_assert!(tuple.spans());
        let bits = bits.clamp(1, 52);
        Grid {
            tuple,
            scale: (1u64 << bits) as f64,
            top: (1u64 << bits) - 1,
            raised: HashMap::default(),
            lowered: HashMap::default(),
            signs: HashMap::default(),
        }
    }

    pub(crate) fn parameters(&self, m: &[u64]) -> Vec<f64> {
        m.iter().map(|&m| m as f64 / self.scale).collect()
    }

    fn escapes(&mut self, m: &[u64], want: Sign) -> bool {
        let memo = if want == Sign::Positive {
            &mut self.raised
        } else {
            &mut self.lowered
        };
        if let Some(&known) = memo.get(m) {
            return known;
        }
        let s: Vec<f64> = m.iter().map(|&m| m as f64 / self.scale).collect();
        let answer = self.tuple.escapes(&self.tuple.at(&s), want);
        memo.insert(GridPoint::from_slice(m), answer);
        answer
    }

    /// Whether the grid point `m` is outside `D`.
    pub(crate) fn raised(&mut self, m: &[u64]) -> bool {
        self.escapes(m, Sign::Positive)
    }

    /// Whether the grid point `m` is outside `U`.
    pub(crate) fn lowered(&mut self, m: &[u64]) -> bool {
        self.escapes(m, Sign::Negative)
    }

    /// Whether the grid point `m` is force closure.
    pub(crate) fn holds(&mut self, m: &[u64]) -> bool {
        self.raised(m) && self.lowered(m)
    }

    /// The sign of every circuit at the grid point `m`.
    fn signs(&mut self, m: &[u64]) -> SmallVec<[Sign; 8]> {
        if let Some(known) = self.signs.get(m) {
            return known.clone();
        }
        let grasp = self.tuple.at(&self.parameters(m));
        let signs: SmallVec<[Sign; 8]> = self
            .tuple
            .circuits()
            .iter()
            .map(|c| c.sign_at(&grasp))
            .collect();
        self.signs.insert(GridPoint::from_slice(m), signs.clone());
        signs
    }

    /// Whether some real `x` in the box `[lo, hi]` (no corner of which is an answer) has
    /// `x` outside `D` and `x + n` outside `U`: exactly [`super::feasibility`]'s test on
    /// the box's edges, with the circuits that must turn positive read at `x` and those
    /// that must turn negative at `x + n`.
    fn box_meets(&mut self, lo: &[u64], hi: &[u64], n: &[u64]) -> Option<[Circuit; 2]> {
        let d = lo.len();
        let circuits = self.tuple.circuits().to_vec();
        let shift = |x: &[u64]| -> GridPoint { x.iter().zip(n).map(|(x, n)| x + n).collect() };
        let corner = |mask: usize| -> GridPoint {
            (0..d)
                .map(|i| if mask >> i & 1 == 1 { hi[i] } else { lo[i] })
                .collect()
        };
        for i in (0..d).filter(|&i| lo[i] < hi[i]) {
            for low in (0..1usize << d).filter(|v| v >> i & 1 == 0) {
                let (v, w) = (corner(low), corner(low | 1 << i));
                let (vn, wn) = (shift(&v), shift(&w));
                let (at_w, at_vn) = (self.signs(&w), self.signs(&vn));
                let rising = (0..circuits.len()).filter(|&c| at_w[c] == Sign::Positive);
                let falling = (0..circuits.len()).filter(|&c| at_vn[c] == Sign::Negative);
                let (rising, falling): (Vec<usize>, Vec<usize>) =
                    (rising.collect(), falling.collect());
                if rising.is_empty() || falling.is_empty() {
                    continue;
                }
                let grasps = [&v, &w, &vn, &wn].map(|m| self.tuple.at(&self.parameters(m)));
                let (raised, lowered) =
                    ([&grasps[0][..], &grasps[1]], [&grasps[2][..], &grasps[3]]);
                let earlier = |a: usize, along_a, b: usize, along_b| {
                    crossing_order_sign(&circuits[a], along_a, &circuits[b], along_b)
                        == Sign::Positive
                };
                let first = rising.iter().copied().reduce(|best, c| {
                    if earlier(c, raised, best, raised) {
                        c
                    } else {
                        best
                    }
                });
                let last = falling.iter().copied().reduce(|best, c| {
                    if earlier(best, lowered, c, lowered) {
                        c
                    } else {
                        best
                    }
                });
                if let (Some(first), Some(last)) = (first, last) {
                    if earlier(first, raised, last, lowered) {
                        return Some([circuits[first], circuits[last]]);
                    }
                }
            }
        }
        None
    }

    /// A lower corner `x` of a certified box `[x, x + n]` on the grid, if any exists, by
    /// branch and bound over boxes of lower corners `[lo, hi]`: a corner may be an answer;
    /// else the box is dropped when no real point of it is one ([`Self::box_meets`], exact)
    /// and halved otherwise. Complete: `None` proves that no grid box of these widths is
    /// certified.
    pub(crate) fn find_lower_corner(&mut self, n: &[u64]) -> Option<GridPoint> {
        let d = n.len();
        if n.iter().any(|&n| n >= self.top) {
            return None;
        }
        let shifted = |x: &[u64]| -> GridPoint { x.iter().zip(n).map(|(x, n)| x + n).collect() };
        let mut stack: Vec<(GridPoint, GridPoint)> = vec![(
            smallvec::smallvec![1u64; d],
            n.iter().map(|n| self.top - n).collect(),
        )];
        while let Some((lo, hi)) = stack.pop() {
            // Cheap first: the whole box in D, or its upper corners all in U.
            if !self.raised(&hi) || !self.lowered(&shifted(&lo)) {
                continue;
            }
            for mask in 0..1usize << d {
                let v: GridPoint = (0..d)
                    .map(|i| if mask >> i & 1 == 1 { hi[i] } else { lo[i] })
                    .collect();
                if self.raised(&v) && self.lowered(&shifted(&v)) {
                    return Some(v);
                }
            }
            let Some(pair) = self.box_meets(&lo, &hi, n) else {
                continue;
            };
            // Not a single point (its corner would have answered): halve the longest side
            // among the fingers of the two circuits that meet (the others do not move
            // their values, so halving them would only copy the sliver they leave).
            let moved = |i: usize| pair.iter().any(|c| c.moves(i));
            let longest = |among: &dyn Fn(usize) -> bool| {
                (0..d)
                    .filter(|&i| among(i) && hi[i] > lo[i])
                    .max_by_key(|&i| hi[i] - lo[i])
            };
            let i = longest(&moved).or_else(|| longest(&|_| true)).unwrap_or(0);
            let mid = lo[i] + (hi[i] - lo[i]) / 2;
            let (mut low_hi, mut high_lo) = (hi.clone(), lo.clone());
            low_hi[i] = mid;
            high_lo[i] = mid + 1;
            stack.push((lo, low_hi));
            stack.push((high_lo, hi));
        }
        None
    }

    /// Grows the certified box `[lower, upper]` face by face until no face can move out by
    /// one grid step: the narrowest finger's box first, down if the lower corner stays
    /// raised, else up if the upper one stays lowered, by steps that double while they
    /// succeed and halve when they fail.
    pub(crate) fn grow(
        &mut self,
        mut lower: GridPoint,
        mut upper: GridPoint,
    ) -> (GridPoint, GridPoint) {
        let d = lower.len();
        let mut stuck = vec![false; d];
        let mut step = vec![[1u64; 2]; d];
        loop {
            let free: Vec<usize> = (0..d).filter(|&i| !stuck[i]).collect();
            let Some(i) = self.narrowest_of(&lower, &upper, &free) else {
                return (lower, upper);
            };
            let down = step[i][0].min(lower[i] - 1);
            if down > 0 {
                lower[i] -= down;
                if self.raised(&lower) {
                    step[i][0] = down * 2;
                    continue;
                }
                lower[i] += down;
                if down > 1 {
                    step[i][0] = down / 2;
                    continue;
                }
            }
            let up = step[i][1].min(self.top - upper[i]);
            if up > 0 {
                upper[i] += up;
                if self.lowered(&upper) {
                    step[i][1] = up * 2;
                    continue;
                }
                upper[i] -= up;
                if up > 1 {
                    step[i][1] = up / 2;
                    continue;
                }
            }
            stuck[i] = true;
        }
    }

    /// How `m` grid steps along edge `i` compare with `n` along edge `j`, as lengths.
    fn order(&self, m: u64, i: usize, n: u64, j: usize) -> Ordering {
        let (e, f) = (&self.tuple.edges()[i], &self.tuple.edges()[j]);
        scaled_length_order(m, e.start(), e.end(), n, f.start(), f.end())
    }

    /// Among the fingers `among`, the one whose box is narrowest as a length (the first of
    /// equals), exactly.
    fn narrowest_of(&self, lower: &[u64], upper: &[u64], among: &[usize]) -> Option<usize> {
        among.iter().copied().reduce(|best, i| {
            let w = |k: usize| upper[k] - lower[k];
            if self.order(w(i), i, w(best), best) == Ordering::Less {
                i
            } else {
                best
            }
        })
    }

    /// The narrowest finger of a box, exactly.
    pub(crate) fn narrowest(&self, lower: &[u64], upper: &[u64]) -> usize {
        let all: Vec<usize> = (0..lower.len()).collect();
        self.narrowest_of(lower, upper, &all).unwrap_or(0)
    }

    /// The smallest widths, in grid steps, whose lengths along every edge all exceed `w`
    /// steps along edge `j`; `None` when one of them leaves no room on its edge.
    fn widths_exceeding(&self, w: u64, j: usize) -> Option<GridPoint> {
        let edges = self.tuple.edges();
        let length = |i: usize| scaled_length(0.5, edges[i].start(), edges[i].end());
        (0..edges.len())
            .map(|i| {
                // A floating-point guess, then exact corrections (a step or two at most).
                let guess = (w as f64 * length(j) / length(i)).floor();
                let mut n = if guess.is_finite() && guess >= 0.0 {
                    (guess as u64).min(self.top)
                } else {
                    self.top
                };
                while n > 0 && self.order(n - 1, i, w, j) == Ordering::Greater {
                    n -= 1;
                }
                while self.order(n, i, w, j) != Ordering::Greater {
                    n += 1;
                    if n >= self.top {
                        return None;
                    }
                }
                (n < self.top).then_some(n)
            })
            .collect()
    }

    /// The certified box on the grid whose smallest width (as length along its edge) is
    /// largest, or `None` when no grid point is force closure. Starting from a greedy box,
    /// each round asks [`Self::find_lower_corner`] for a box strictly wider than the best
    /// so far (grown greedily when found); the round that finds none proves the best
    /// optimal.
    pub(crate) fn widest(&mut self) -> Option<(GridPoint, GridPoint)> {
        let d = self.tuple.len();
        let seed = self.find_lower_corner(&vec![0; d])?;
        let (mut lower, mut upper) = self.grow(seed.clone(), seed);
        loop {
            let j = self.narrowest(&lower, &upper);
            let Some(n) = self.widths_exceeding(upper[j] - lower[j], j) else {
                return Some((lower, upper));
            };
            let Some(x) = self.find_lower_corner(&n) else {
                return Some((lower, upper));
            };
            let y: GridPoint = x.iter().zip(&n).map(|(x, n)| x + n).collect();
            (lower, upper) = self.grow(x, y);
        }
    }

    /// The smallest width of a box, as a length (rounded).
    pub(crate) fn width(&self, lower: &[u64], upper: &[u64]) -> f64 {
        self.tuple
            .edges()
            .iter()
            .zip(lower.iter().zip(upper))
            .map(|(c, (&l, &u))| scaled_length((u - l) as f64 / self.scale, c.start(), c.end()))
            .fold(f64::INFINITY, f64::min)
    }
}
