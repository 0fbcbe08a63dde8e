//! Regions of edge parameters for one tuple of edges: whether any grasp on them holds
//! (exactly, with a proof when none does), and independent contact regions on the grid of
//! parameters `m / 2^k`, strictly inside the edges: the widest, and one grown greedily
//! around a seed.

use super::search::Grid;
use super::tuple::{EdgeTuple, Standing};
use crate::edge_contact::EdgeContact;
use crate::predicates::on_edges::crossing_order_sign;
use crate::predicates::Sign;

/// Whether a tuple of edges carries a force-closure grasp.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Feasibility {
    /// This grasp is force closure: its parameters, strictly inside the edges unless the
    /// region is too thin there for `f64` (then on the boundary of `[0, 1]^d`).
    Possible(Vec<f64>),
    /// No grasp on these edges, at any parameters in `[0, 1]`, is force closure.
    Impossible(Impossibility),
    /// Force-closure grasps exist (the exact order of two circuits' zeros on an edge of
    /// the parameter box proves it), but they lie strictly between two adjacent `f64`
    /// parameters there, so none can be written down.
    PossibleBetweenFloats,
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
    /// `D` and `U` together cover the parameter box, though neither does alone: on every
    /// edge of the box `[0, 1]^d` the last parameter in `D` comes at or after the first in
    /// `U` (module docs of [`super`]; `docs/planning-notes.md`, section 5). Frictionless
    /// fingers on three sides of a triangle, for one.
    EveryGraspTurnsOneWayOrTheOther,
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

/// Whether some grasp on the edges of `edges` (their parameters are ignored) is force
/// closure, decided exactly for any number of fingers and any friction:
///
/// * the forces do not span the plane, or the top corner `(1, ..)` is in `D`, or the
///   bottom corner in `U`: impossible, each its own proof;
/// * else the force-closure set, open, meets the parameter box iff it meets one of the
///   box's edges (the image of the box under two circuit values is a zonogon, whose
///   boundary comes from the box's edges). Along an edge of the box every circuit value
///   is affine and nondecreasing, so `D` is an initial stretch `[0, t_D]` and `U` a final
///   one `[t_U, 1]`: with `t_D` the first zero of the circuits positive at the edge's top
///   and `t_U` the last zero of those negative at its bottom, the edge holds force-closure
///   grasps iff `t_D < t_U`, the exact order of two zeros
///   (`crossing_order_sign`, degree 16, in [`crate::predicates::on_edges`]). No edge of the box
///   does: impossible, [`Impossibility::EveryGraspTurnsOneWayOrTheOther`].
///
/// A force-closure grasp found is moved inside the box (the set is open) and returned.
///
/// ```
/// use forceclosure::synthesis::{feasibility, Feasibility, Impossibility, Polygon};
/// use forceclosure::Friction;
/// let triangle = Polygon::new(&[[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]])?;
/// let on = |mu: f64, edges: &[usize]| -> Vec<_> {
///     edges.iter().map(|&e| triangle.edge_contact(e, 0.5, Friction::new(mu).unwrap()).unwrap()).collect()
/// };
/// assert!(matches!(feasibility(&on(0.3, &[0, 1, 2])), Feasibility::Possible(_)));
/// // Two fingers on one side push the same way.
/// assert_eq!(feasibility(&on(0.3, &[0, 0])), Feasibility::Impossible(Impossibility::ForcesDoNotSpan));
/// // Three frictionless fingers give three wrenches: never enough.
/// assert_eq!(
///     feasibility(&on(0.0, &[0, 1, 2])),
///     Feasibility::Impossible(Impossibility::EveryGraspTurnsOneWayOrTheOther)
/// );
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn feasibility(edges: &[EdgeContact]) -> Feasibility {
    let tuple = EdgeTuple::new(edges);
    let d = edges.len();
    if !tuple.spans() {
        return Feasibility::Impossible(Impossibility::ForcesDoNotSpan);
    }
    if !tuple.escapes(&tuple.at(&vec![1.0; d]), Sign::Positive) {
        return Feasibility::Impossible(Impossibility::EveryGraspTurnsOneWay);
    }
    if !tuple.escapes(&tuple.at(&vec![0.0; d]), Sign::Negative) {
        return Feasibility::Impossible(Impossibility::EveryGraspTurnsTheOtherWay);
    }
    let centre = vec![0.5; d];
    if tuple.holds(&centre) {
        return Feasibility::Possible(centre);
    }
    let vertex = |mask: usize| -> Vec<f64> { (0..d).map(|i| (mask >> i & 1) as f64).collect() };
    let grasps: Vec<Vec<EdgeContact>> = (0..1usize << d).map(|v| tuple.at(&vertex(v))).collect();
    let signs: Vec<Vec<Sign>> = grasps
        .iter()
        .map(|g| tuple.circuits().iter().map(|c| c.sign_at(g)).collect())
        .collect();
    for (v, signs) in signs.iter().enumerate() {
        if signs.contains(&Sign::Positive) && signs.contains(&Sign::Negative) {
            return inside(&tuple, vertex(v));
        }
    }
    // No vertex holds, so each end of an edge is in D or in U. A bottom in U puts the whole
    // edge in U (no circuit is negative there, though one positive at the top may be
    // positive at the bottom too): `falling` is empty and nothing is compared; a top in D
    // likewise empties `rising`. Otherwise the bottom is in D and the top in U, and every
    // circuit positive at the top, or negative at the bottom, crosses zero along the edge.
    let circuits = tuple.circuits();
    for i in 0..d {
        for low in (0..1usize << d).filter(|v| v >> i & 1 == 0) {
            let high = low | 1 << i;
            let (p, r) = (&grasps[low], &grasps[high]);
            let earlier = |a: usize, b: usize| {
                crossing_order_sign(&circuits[a], [p, r], &circuits[b], [p, r]) == Sign::Positive
            };
            let rising = (0..circuits.len()).filter(|&c| signs[high][c] == Sign::Positive);
            let first = rising.reduce(|best, c| if earlier(c, best) { c } else { best });
            let falling = (0..circuits.len()).filter(|&c| signs[low][c] == Sign::Negative);
            let last = falling.reduce(|best, c| if earlier(best, c) { c } else { best });
            if let (Some(first), Some(last)) = (first, last) {
                if earlier(first, last) {
                    return along(&tuple, &vertex(low), i);
                }
            }
        }
    }
    Feasibility::Impossible(Impossibility::EveryGraspTurnsOneWayOrTheOther)
}

/// A force-closure grasp on the box edge from `low` along parameter `i`, known to hold
/// one: bisection, since `D` is an initial stretch of the edge and `U` a final one.
fn along(tuple: &EdgeTuple<'_>, low: &[f64], i: usize) -> Feasibility {
    let (mut below, mut above) = (0.0f64, 1.0f64);
    let mut s = low.to_vec();
    loop {
        let mid = below + (above - below) / 2.0;
        if mid <= below || mid >= above {
            return Feasibility::PossibleBetweenFloats;
        }
        s[i] = mid;
        match tuple.standing(&s) {
            Standing::ForceClosure => return inside(tuple, s),
            Standing::Stuck { in_d: true, .. } => below = mid,
            _ => above = mid,
        }
    }
}

/// The force-closure grasp `s` moved toward the centre of the box, as far as still holds
/// within 52 halvings, so that every parameter is strictly inside its edge (`s` itself if
/// none of the moved points is).
fn inside(tuple: &EdgeTuple<'_>, s: Vec<f64>) -> Feasibility {
    for k in 1..=52 {
        let scale = 0.5f64.powi(k);
        let moved: Vec<f64> = s.iter().map(|&x| x + (0.5 - x) * scale).collect();
        if moved.iter().all(|&x| 0.0 < x && x < 1.0) && tuple.holds(&moved) {
            return Feasibility::Possible(moved);
        }
    }
    Feasibility::Possible(s)
}

/// The independent contact region on the grid `m / 2^bits` (`1 <= m < 2^bits`: strictly
/// inside the edges) whose smallest width, measured as length along its edge, is largest:
/// optimal on that grid, compared exactly. `None` when no grid point is force closure
/// (on spanning edges: when the force-closure region, if any, misses the grid).
///
/// The search ([`feasibility`]'s structure, on the grid): a box is certified by its two
/// corners, its lower corner outside `D` and its upper one outside `U`; a greedy box
/// gives a first width, and each round looks, by an exact branch and bound over lower
/// corners, for a certified box strictly wider along every edge, until the round that
/// finds none proves the last optimal. `bits` is capped at 52.
///
/// ```
/// use forceclosure::synthesis::{optimal_icr, box_is_force_closure, Polygon};
/// use forceclosure::Friction;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let f = Friction::new(0.3)?;
/// let pinch: Vec<_> = [0, 2].iter().map(|&e| square.edge_contact(e, 0.5, f).unwrap()).collect();
/// let icr = optimal_icr(&pinch, 6).expect("the pinch holds");
/// assert_eq!(box_is_force_closure(&pinch, &icr.lower, &icr.upper), Ok(true));
/// // Opposite sides of a square 2 wide: the pinch holds while the fingers' abscissas
/// // differ by less than 2 mu = 0.6 (the line between them inside both cones), so the
/// // two stretches add up to less than 0.6: 19 steps of 2/64 each.
/// assert_eq!(icr.width, 19.0 * 2.0 / 64.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn optimal_icr(edges: &[EdgeContact], bits: u32) -> Option<Icr> {
    let tuple = EdgeTuple::new(edges);
    if !tuple.spans() {
        return None;
    }
    let mut grid = Grid::new(&tuple, bits);
    let (lower, upper) = grid.widest()?;
    Some(Icr {
        width: grid.width(&lower, &upper),
        lower: grid.parameters(&lower),
        upper: grid.parameters(&upper),
    })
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
/// step loses the certificate. (Not the widest region on the grid: [`optimal_icr`] finds that.)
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
    let tuple = EdgeTuple::new(edges);
    let bits = bits.clamp(1, 52);
    let scale = (1u64 << bits) as f64;
    let top = (1u64 << bits) - 1;
    let mut m = Vec::with_capacity(seed.len());
    for (i, &s) in seed.iter().enumerate() {
        let k = s * scale;
        if !(k.fract() == 0.0 && k >= 1.0 && k <= top as f64) {
            return Err(IcrError::OffGrid {
                finger: i + 1,
                bits,
            });
        }
        m.push(k as u64);
    }
    if !tuple.spans() {
        return Err(IcrError::NotForceClosure);
    }
    let mut grid = Grid::new(&tuple, bits);
    if !grid.holds(&m) {
        return Err(IcrError::NotForceClosure);
    }
    let m = super::search::GridPoint::from_vec(m);
    let (lower, upper) = grid.grow(m.clone(), m);
    Ok(Icr {
        width: grid.width(&lower, &upper),
        lower: grid.parameters(&lower),
        upper: grid.parameters(&upper),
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
    classify_box_of(&EdgeTuple::new(edges), lower, upper)
}

fn classify_box_of(tuple: &EdgeTuple<'_>, lower: &[f64], upper: &[f64]) -> BoxClass {
    assert!(lower.len() == tuple.len() && upper.len() == tuple.len());
    let (low, high) = (tuple.standing(lower), tuple.standing(upper));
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
    let mid = tuple.standing(&centre);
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

/// One cell of [`pave`]: its lower and upper corners and what it holds.
pub type PavingCell = (Vec<f64>, Vec<f64>, BoxClass);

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
pub fn pave(edges: &[EdgeContact], depth: u32) -> Vec<PavingCell> {
    let d = edges.len();
    let tuple = EdgeTuple::new(edges);
    let mut out = Vec::new();
    let mut stack = vec![(vec![0.0; d], vec![1.0; d], 0u32)];
    while let Some((lower, upper, level)) = stack.pop() {
        let class = classify_box_of(&tuple, &lower, &upper);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthesis::{edge_tuples, Polygon};
    use crate::Friction;

    /// Section 6 of the planning notes, as corrected by the second review: with no vertex
    /// force closure, a box edge whose bottom is in `U` can carry a circuit positive at both
    /// ends (so "every circuit positive at the top crosses zero" fails there), and the search
    /// compares nothing on it, since no circuit is negative at its bottom. On the edges it
    /// does compare (bottom in `D`, top in `U`) every circuit positive at the top, and every
    /// one negative at the bottom, changes sign along the edge.
    #[test]
    fn circuits_positive_at_both_ends_occur_only_where_nothing_is_compared() {
        let (mut positive_at_both_ends, mut compared) = (0, 0);
        for n in [3usize, 4, 5, 6] {
            let vertices: Vec<[f64; 2]> = (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    [a.cos(), a.sin()]
                })
                .collect();
            let polygon = Polygon::new(&vertices).unwrap();
            for mu in [0.1, 0.4, 0.9] {
                let f = Friction::new(mu).unwrap();
                for edges in edge_tuples(n, 3) {
                    let contacts: Vec<EdgeContact> = edges
                        .iter()
                        .map(|&e| polygon.edge_contact(e, 0.5, f).unwrap())
                        .collect();
                    let tuple = EdgeTuple::new(&contacts);
                    if !tuple.spans() {
                        continue;
                    }
                    let d = contacts.len();
                    let signs: Vec<Vec<Sign>> = (0..1usize << d)
                        .map(|v| {
                            let s: Vec<f64> = (0..d).map(|i| (v >> i & 1) as f64).collect();
                            let g = tuple.at(&s);
                            tuple.circuits().iter().map(|c| c.sign_at(&g)).collect()
                        })
                        .collect();
                    let holds = |v: usize| {
                        signs[v].contains(&Sign::Positive) && signs[v].contains(&Sign::Negative)
                    };
                    if (0..1usize << d).any(holds) {
                        continue;
                    }
                    for i in 0..d {
                        for low in (0..1usize << d).filter(|v| v >> i & 1 == 0) {
                            let high = low | 1 << i;
                            let both =
                                |c: usize, s: Sign| signs[low][c] == s && signs[high][c] == s;
                            let circuits = 0..tuple.circuits().len();
                            let bottom_in_u = !signs[low].contains(&Sign::Negative);
                            let top_in_d = !signs[high].contains(&Sign::Positive);
                            if bottom_in_u || top_in_d {
                                positive_at_both_ends +=
                                    circuits.filter(|&c| both(c, Sign::Positive)).count();
                                continue;
                            }
                            compared += 1;
                            assert!(
                                !circuits
                                    .clone()
                                    .any(|c| both(c, Sign::Positive) || both(c, Sign::Negative)),
                                "{edges:?}, mu {mu}: a compared circuit keeps its sign"
                            );
                        }
                    }
                }
            }
        }
        eprintln!(
            "{positive_at_both_ends} circuits positive at both ends, {compared} edges compared"
        );
        assert!(
            positive_at_both_ends > 0,
            "the corrected case never occurred"
        );
        assert!(compared > 0, "no edge was compared");
    }
}
