//! Regions of edge parameters for one tuple of edges: whether any grasp on them holds
//! (with an exact proof when none does), and independent contact regions grown greedily
//! on the grid of parameters `m / 2^k`, strictly inside the edges.

use super::{classify, Standing};
use crate::edge_contact::EdgeContact;

/// Whether a tuple of edges carries a force-closure grasp.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Feasibility {
    /// This grasp is force closure: its parameters, on the grid.
    Possible(Vec<f64>),
    /// No grasp on these edges, at any parameters in `[0, 1]`, is force closure.
    Impossible(Impossibility),
    /// The grid points searched hold no force-closure grasp, and no proof says there is
    /// none between them.
    NotFound,
}

/// Why no grasp on a tuple of edges is force closure: each is an exact proof.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Impossibility {
    /// The edges' friction cones do not positively span the plane, whatever the
    /// parameters.
    ForcesDoNotSpan,
    /// The parameters `(1, ..., 1)` lie in the down-set `D`, so every parameter vector
    /// does: some point has no force turning counter-clockwise about it.
    EveryGraspTurnsOneWay,
    /// The parameters `(0, ..., 0)` lie in the up-set `U`, so every parameter vector does.
    EveryGraspTurnsTheOtherWay,
}

/// An independent contact region: every grasp with parameters in `[lower, upper]` is force
/// closure.
#[derive(Clone, Debug, PartialEq)]
pub struct Icr {
    /// The lower corner's parameters, one per finger.
    pub lower: Vec<f64>,
    /// The upper corner's parameters.
    pub upper: Vec<f64>,
    /// The smallest width, as length along its edge: `min_i (upper_i - lower_i) |b_i - a_i|`
    /// (rounded).
    pub width: f64,
}

/// At most this many grid points are tried when looking for a force-closure grasp.
const SEARCH_POINTS: usize = 4096;

/// Whether some grasp on the edges of `edges` (their parameters are ignored) is force
/// closure: first the exact proofs that none is (module docs of [`super`]: the forces do
/// not span, the top corner is in `D`, the bottom corner in `U`), then grid points
/// `m / 2^level`, strictly inside the edges, level by level up to `bits`, at most 4,096 of
/// them.
///
/// ```
/// use forceclosure::synthesis::{feasibility, Feasibility, Impossibility, Polygon};
/// use forceclosure::Friction;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let f = Friction::new(0.3)?;
/// let on = |edges: &[usize]| -> Vec<_> { edges.iter().map(|&e| square.edge_contact(e, 0.5, f).unwrap()).collect() };
/// assert!(matches!(feasibility(&on(&[0, 1, 2]), 8), Feasibility::Possible(_)));
/// // Two fingers on one side push the same way.
/// assert_eq!(feasibility(&on(&[0, 0]), 8), Feasibility::Impossible(Impossibility::ForcesDoNotSpan));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn feasibility(edges: &[EdgeContact], bits: u32) -> Feasibility {
    let at = |s: f64| -> Vec<EdgeContact> { edges.iter().map(|c| c.at(s)).collect() };
    match classify(&at(1.0), false) {
        Standing::NotSpanning => return Feasibility::Impossible(Impossibility::ForcesDoNotSpan),
        Standing::Stuck { in_d: true, .. } => {
            return Feasibility::Impossible(Impossibility::EveryGraspTurnsOneWay)
        }
        _ => {}
    }
    if let Standing::Stuck { in_u: true, .. } = classify(&at(0.0), false) {
        return Feasibility::Impossible(Impossibility::EveryGraspTurnsTheOtherWay);
    }
    let d = edges.len();
    let mut tried = 0;
    for level in 1..=bits.min(52) {
        let steps = (1u64 << level) - 1;
        // Only the points new at this level (some coordinate odd), while the budget lasts.
        let count = steps.checked_pow(d as u32).unwrap_or(u64::MAX);
        if count > SEARCH_POINTS as u64 {
            break;
        }
        for index in 0..count {
            let mut rest = index;
            let m: Vec<u64> = (0..d)
                .map(|_| {
                    let m = rest % steps + 1;
                    rest /= steps;
                    m
                })
                .collect();
            if level > 1 && m.iter().all(|&m| m % 2 == 0) {
                continue;
            }
            tried += 1;
            if tried > SEARCH_POINTS {
                return Feasibility::NotFound;
            }
            let s: Vec<f64> = m
                .iter()
                .map(|&m| m as f64 / (1u64 << level) as f64)
                .collect();
            let grasp: Vec<EdgeContact> = edges.iter().zip(&s).map(|(c, &s)| c.at(s)).collect();
            if classify(&grasp, true) == Standing::ForceClosure {
                return Feasibility::Possible(s);
            }
        }
    }
    Feasibility::NotFound
}

/// Why no region could be grown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum IcrError {
    /// The seed does not have one parameter per edge.
    #[error("the seed has {seed} parameters for {edges} edges")]
    Dimensions {
        /// Parameters given.
        seed: usize,
        /// Edges.
        edges: usize,
    },
    /// A seed parameter is not a grid point strictly inside its edge.
    #[error("seed parameter {finger} is not m / 2^{bits} with 0 < m < 2^{bits}")]
    OffGrid {
        /// The 1-based finger.
        finger: usize,
        /// The grid's bits.
        bits: u32,
    },
    /// The seed grasp is not force closure.
    #[error("the seed grasp is not force closure")]
    NotForceClosure,
}

/// An independent contact region grown around `seed` on the grid `m / 2^bits` (strictly
/// inside the edges): starting from the seed alone, the narrowest finger's region grows,
/// down if the lower corner stays force closure, else up if the upper one does (by steps
/// that double while they succeed), until no finger's can grow by one grid step. Every box on the way is certified by its two corners
/// (module docs of [`super`]), and the result is maximal: moving any face outward by one
/// step loses the certificate. (Not the widest region on the grid: a greedy search.)
///
/// # Errors
/// [`IcrError`] for a seed of the wrong length, off the grid, or not force closure.
///
/// ```
/// use forceclosure::synthesis::{greedy_icr, box_is_force_closure, Polygon};
/// use forceclosure::Friction;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let f = Friction::new(0.3)?;
/// let edges: Vec<_> = [0, 1, 2].iter().map(|&e| square.edge_contact(e, 0.5, f).unwrap()).collect();
/// let icr = greedy_icr(&edges, &[0.5, 0.5, 0.5], 6)?;
/// assert!(icr.width > 0.0);
/// assert_eq!(box_is_force_closure(&edges, &icr.lower, &icr.upper), Ok(true));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn greedy_icr(edges: &[EdgeContact], seed: &[f64], bits: u32) -> Result<Icr, IcrError> {
    if seed.len() != edges.len() {
        return Err(IcrError::Dimensions {
            seed: seed.len(),
            edges: edges.len(),
        });
    }
    let bits = bits.min(52);
    let scale = (1u64 << bits) as f64;
    let top = (1u64 << bits) - 1;
    let mut lower = Vec::with_capacity(seed.len());
    for (i, &s) in seed.iter().enumerate() {
        let m = s * scale;
        if !(m.fract() == 0.0 && m >= 1.0 && m <= top as f64) {
            return Err(IcrError::OffGrid {
                finger: i + 1,
                bits,
            });
        }
        lower.push(m as u64);
    }
    let mut upper = lower.clone();
    let holds = |m: &[u64]| {
        let grasp: Vec<EdgeContact> = edges
            .iter()
            .zip(m)
            .map(|(c, &m)| c.at(m as f64 / scale))
            .collect();
        classify(&grasp, true) == Standing::ForceClosure
    };
    if !holds(&lower) {
        return Err(IcrError::NotForceClosure);
    }
    let lengths: Vec<f64> = edges
        .iter()
        .map(|c| {
            let (a, b) = (c.start(), c.end());
            (b.x - a.x).hypot(b.y - a.y)
        })
        .collect();
    let width =
        |lower: &[u64], upper: &[u64], i: usize| (upper[i] - lower[i]) as f64 / scale * lengths[i];
    let mut stuck = vec![false; edges.len()];
    // The narrowest finger that can still grow (ties: the first).
    let narrowest = |lower: &[u64], upper: &[u64], stuck: &[bool]| {
        (0..edges.len())
            .filter(|&i| !stuck[i])
            .min_by(|&a, &b| width(lower, upper, a).total_cmp(&width(lower, upper, b)))
    };
    // Each face moves by a step that doubles after a success and halves after a failure
    // (a gallop: a few exact tests for a long stretch); a finger is stuck once a single
    // step fails on both faces, so the result is maximal face by face.
    let mut step = vec![[1u64; 2]; edges.len()];
    while let Some(i) = narrowest(&lower, &upper, &stuck) {
        let down = step[i][0].min(lower[i] - 1);
        if down > 0 {
            lower[i] -= down;
            if holds(&lower) {
                step[i][0] = down * 2;
                continue;
            }
            lower[i] += down;
            if down > 1 {
                step[i][0] = down / 2;
                continue;
            }
        }
        let up = step[i][1].min(top - upper[i]);
        if up > 0 {
            upper[i] += up;
            if holds(&upper) {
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
    let smallest = (0..edges.len())
        .map(|i| width(&lower, &upper, i))
        .fold(f64::INFINITY, f64::min);
    Ok(Icr {
        lower: lower.iter().map(|&m| m as f64 / scale).collect(),
        upper: upper.iter().map(|&m| m as f64 / scale).collect(),
        width: smallest,
    })
}

/// What a box of edge parameters holds, each answer with its proof.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum BoxClass {
    /// Every grasp in the box is force closure: its two corners are.
    AllForceClosure,
    /// No grasp in the box is force closure, for this reason.
    NoForceClosure(Impossibility),
    /// Some grasps in the box hold and some do not: one of each.
    Mixed {
        /// Parameters of a force-closure grasp in the box.
        holds: Vec<f64>,
        /// Parameters of one in the box that is not.
        fails: Vec<f64>,
    },
    /// None of the proofs above applies to this box (its corners and centre agree, yet
    /// the two-corner certificate fails): split it to learn more.
    Undecided,
}

/// Classifies the box `[lower, upper]` on the edges of `edges` (their parameters are
/// ignored), exactly: all force closure (the two corners), none (the forces do not span,
/// the upper corner is in `D`, or the lower one in `U`: a down-set and an up-set), or mixed
/// (a corner or the centre holds and another fails); else undecided.
///
/// # Panics
/// When `lower` and `upper` do not have one parameter per edge in `[0, 1]`, `lower <=
/// upper` (use [`super::box_is_force_closure`] for a checked call).
///
/// ```
/// use forceclosure::synthesis::{classify_box, BoxClass, Polygon};
/// use forceclosure::Friction;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let f = Friction::new(0.3)?;
/// let pinch: Vec<_> = [0, 2].iter().map(|&e| square.edge_contact(e, 0.5, f).unwrap()).collect();
/// // Bottom and top, opposite each other: the pinch holds near x-aligned positions only.
/// assert_eq!(classify_box(&pinch, &[0.45, 0.45], &[0.55, 0.55]), BoxClass::AllForceClosure);
/// assert!(matches!(classify_box(&pinch, &[0.0, 0.0], &[1.0, 1.0]), BoxClass::Mixed { .. }));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn classify_box(edges: &[EdgeContact], lower: &[f64], upper: &[f64]) -> BoxClass {
    assert!(lower.len() == edges.len() && upper.len() == edges.len());
    let at =
        |s: &[f64]| -> Vec<EdgeContact> { edges.iter().zip(s).map(|(c, &s)| c.at(s)).collect() };
    let (low, high) = (classify(&at(lower), false), classify(&at(upper), false));
    if low == Standing::NotSpanning {
        return BoxClass::NoForceClosure(Impossibility::ForcesDoNotSpan);
    }
    if let Standing::Stuck { in_d: true, .. } = high {
        return BoxClass::NoForceClosure(Impossibility::EveryGraspTurnsOneWay);
    }
    if let Standing::Stuck { in_u: true, .. } = low {
        return BoxClass::NoForceClosure(Impossibility::EveryGraspTurnsTheOtherWay);
    }
    if low == Standing::ForceClosure && high == Standing::ForceClosure {
        return BoxClass::AllForceClosure;
    }
    let centre: Vec<f64> = lower
        .iter()
        .zip(upper)
        .map(|(l, u)| (l + u) / 2.0)
        .collect();
    let mid = classify(&at(&centre), true);
    let samples = [(lower, low), (upper, high), (centre.as_slice(), mid)];
    let holds = samples.iter().find(|(_, s)| *s == Standing::ForceClosure);
    let fails = samples.iter().find(|(_, s)| *s != Standing::ForceClosure);
    match (holds, fails) {
        (Some((h, _)), Some((f, _))) => BoxClass::Mixed {
            holds: h.to_vec(),
            fails: f.to_vec(),
        },
        _ => BoxClass::Undecided,
    }
}

/// An exact paving of the parameter box `[0, 1]^d` of `edges`: boxes classified by
/// [`classify_box`], split in half along every parameter while mixed or undecided, down to
/// boxes of side `2^-depth`, which are returned mixed or undecided as they are. Every box
/// is disjoint from the others but for its boundary, and together they cover the box.
/// (Meant for two fingers, `4^depth` boxes at most; it works for any number.)
///
/// ```
/// use forceclosure::synthesis::{pave, BoxClass, Polygon};
/// use forceclosure::Friction;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let f = Friction::new(0.3)?;
/// let pinch: Vec<_> = [0, 2].iter().map(|&e| square.edge_contact(e, 0.5, f).unwrap()).collect();
/// let cells = pave(&pinch, 5);
/// let area: f64 = cells.iter().map(|(l, u, _)| (u[0] - l[0]) * (u[1] - l[1])).sum();
/// assert_eq!(area, 1.0);
/// assert!(cells.iter().any(|(_, _, c)| *c == BoxClass::AllForceClosure));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn pave(edges: &[EdgeContact], depth: u32) -> Vec<(Vec<f64>, Vec<f64>, BoxClass)> {
    let d = edges.len();
    let mut out = Vec::new();
    let mut stack = vec![(vec![0.0; d], vec![1.0; d], 0u32)];
    while let Some((lower, upper, level)) = stack.pop() {
        let class = classify_box(edges, &lower, &upper);
        let settled = matches!(
            class,
            BoxClass::AllForceClosure | BoxClass::NoForceClosure(_)
        );
        if settled || level >= depth || d == 0 {
            out.push((lower, upper, class));
            continue;
        }
        for corner in 0..1usize << d {
            let (mut l, mut u) = (lower.clone(), upper.clone());
            for i in 0..d {
                let mid = (lower[i] + upper[i]) / 2.0;
                if corner >> i & 1 == 0 {
                    u[i] = mid;
                } else {
                    l[i] = mid;
                }
            }
            stack.push((l, u, level + 1));
        }
    }
    out
}
