//! The planner over a whole polygon: for tuples of its edges, whether they hold a
//! force-closure grasp and their widest certified region, in the edges' parameters as the
//! vertices were given, with the quality of the region's centre; ranked.

use super::polygon::Polygon;
use super::region::{feasibility, optimal_icr, Feasibility, Icr};
use crate::contact::{Friction, FrictionCone};
use crate::edge_contact::EdgeContact;
use crate::quality::{quality, QualityFrame};

/// What the planner says about one tuple of edges.
#[derive(Clone, Debug, PartialEq)]
pub struct TuplePlan {
    /// The edges, 0-based as given: edge `i` runs from vertex `i` to vertex `i + 1`.
    pub edges: Vec<usize>,
    /// Whether some grasp on the edges is force closure: a witness (parameters as given,
    /// checked there by the exact test) or the proof that none is.
    pub feasibility: Feasibility,
    /// The widest certified region on the grid, in the parameters as given (`lower <=
    /// upper`); `None` when impossible or when no grid point holds.
    pub icr: Option<Icr>,
    /// The Ferrari-Canny epsilon (L1, [`QualityFrame::default`]) of the grasp at the
    /// region's centre, its points rounded to `f64` (quality is floating point); `None`
    /// without a region, or when the rounded centre grasp is not a valid grasp (an edge
    /// so short that its rounded normal vanishes).
    pub quality: Option<f64>,
}

/// Why a tuple could not be planned.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// No edges.
    #[error("a grasp needs at least one finger")]
    NoFingers,
    /// An edge number is not an edge of the polygon.
    #[error("finger {finger}: edge {edge} does not exist (the polygon has {edges} edges, 0 to {last})", last = edges - 1)]
    NoSuchEdge {
        /// The 1-based finger.
        finger: usize,
        /// The edge asked for.
        edge: usize,
        /// How many edges the polygon has.
        edges: usize,
    },
    /// Neither one friction coefficient nor one per finger.
    #[error("expected one friction coefficient or one per finger ({fingers}), got {got}")]
    FrictionCount {
        /// Fingers.
        fingers: usize,
        /// Coefficients given.
        got: usize,
    },
}

/// The coefficient of finger `finger` (0-based) in a friction list that holds one
/// coefficient for every finger or one per finger, as every planner entry point takes it.
///
/// ```
/// use forceclosure::synthesis::finger_friction;
/// use forceclosure::Friction;
/// let (a, b) = (Friction::new(0.25)?, Friction::new(0.5)?);
/// assert_eq!(finger_friction(&[a], 2), a);
/// assert_eq!(finger_friction(&[a, b], 1), b);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
///
/// # Panics
/// When `friction` is empty.
pub fn finger_friction(friction: &[Friction], finger: usize) -> Friction {
    friction[finger.min(friction.len() - 1)]
}

/// Whether `given` friction coefficients fit `fingers` fingers: one for every finger, or
/// one per finger. The count check every planner entry point and front makes.
///
/// ```
/// use forceclosure::synthesis::{friction_count, PlanError};
/// assert_eq!(friction_count(1, 3), Ok(()));
/// assert_eq!(friction_count(3, 3), Ok(()));
/// assert_eq!(friction_count(2, 3), Err(PlanError::FrictionCount { fingers: 3, got: 2 }));
/// ```
///
/// # Errors
/// [`PlanError::FrictionCount`] otherwise.
pub fn friction_count(given: usize, fingers: usize) -> Result<(), PlanError> {
    if given == 1 || given == fingers {
        Ok(())
    } else {
        Err(PlanError::FrictionCount {
            fingers,
            got: given,
        })
    }
}

/// The exact contacts of `edges` (at the edges' midpoints; a tuple's tests set their own
/// parameters), after the checks every planner entry point makes: at least one finger,
/// one coefficient or one per finger, every edge on the polygon.
fn tuple_contacts(
    polygon: &Polygon,
    edges: &[usize],
    friction: &[Friction],
) -> Result<Vec<EdgeContact>, PlanError> {
    let d = edges.len();
    if d == 0 {
        return Err(PlanError::NoFingers);
    }
    friction_count(friction.len(), d)?;
    edges
        .iter()
        .enumerate()
        .map(|(finger, &edge)| {
            polygon
                .edge_contact(edge, 0.5, finger_friction(friction, finger))
                .map_err(|_| PlanError::NoSuchEdge {
                    finger: finger + 1,
                    edge,
                    edges: polygon.len(),
                })
        })
        .collect()
}

/// [`pave`](super::pave) for fingers on edges of `polygon`: the cells in the parameters
/// as given (on a clockwise polygon too), each `lower <= upper`.
///
/// # Errors
/// [`PlanError`], as for [`plan_tuple`].
///
/// ```
/// use forceclosure::synthesis::{pave_edges, BoxClass, Polygon};
/// use forceclosure::Friction;
/// // A clockwise square: the pinch across it holds where the fingers face each other.
/// let square = Polygon::new(&[[0.0, 0.0], [0.0, 2.0], [2.0, 2.0], [2.0, 0.0]])?;
/// let cells = pave_edges(&square, &[0, 2], &[Friction::new(0.3)?], 5)?;
/// let holds = |s: [f64; 2]| cells.iter().any(|(l, u, c)| {
///     *c == BoxClass::AllForceClosure && (0..2).all(|i| l[i] <= s[i] && s[i] <= u[i])
/// });
/// // Edge 0 runs up x = 0, edge 2 down x = 2: s and 1 - s face each other.
/// assert!(holds([0.25, 0.75]) && !holds([0.25, 0.25]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn pave_edges(
    polygon: &Polygon,
    edges: &[usize],
    friction: &[Friction],
    depth: u32,
) -> Result<Vec<super::PavingCell>, PlanError> {
    let contacts = tuple_contacts(polygon, edges, friction)?;
    Ok(super::pave(&contacts, depth)
        .into_iter()
        .map(|(l, u, class)| {
            let (l, u) = polygon.turned_box(l, u);
            (l, u, class)
        })
        .collect())
}

/// Plans one tuple of edges of `polygon`: exact [`feasibility`], the widest region on
/// the grid `m / 2^bits` ([`optimal_icr`]) and its centre's quality. `friction` holds one
/// coefficient for every finger or one per finger.
///
/// # Errors
/// [`PlanError`] for no edges, an edge out of range, or a friction list of the wrong
/// length.
///
/// ```
/// use forceclosure::synthesis::{plan_tuple, Feasibility, Polygon};
/// use forceclosure::Friction;
/// // The same triangle, clockwise: parameters run along the edges as given.
/// let triangle = Polygon::new(&[[0.0, 0.0], [0.0, 3.0], [4.0, 0.0]])?;
/// let plan = plan_tuple(&triangle, &[0, 1, 2], &[Friction::new(0.3)?], 8)?;
/// assert!(matches!(plan.feasibility, Feasibility::Possible(_)));
/// let icr = plan.icr.expect("a region");
/// assert!(icr.lower.iter().zip(&icr.upper).all(|(l, u)| l < u));
/// assert!(plan.quality.unwrap() > 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan_tuple(
    polygon: &Polygon,
    edges: &[usize],
    friction: &[Friction],
    bits: u32,
) -> Result<TuplePlan, PlanError> {
    let contacts = tuple_contacts(polygon, edges, friction)?;
    let mut feasibility = feasibility(&contacts);
    if let Feasibility::Possible(witness) = &feasibility {
        // The witness in the parameters as given, checked there: a user passes them to
        // `Polygon::edge_contact`, which flips a clockwise polygon's edges by `1 - s`.
        let holds_as_given = |given: &[f64]| -> bool {
            let grasp: Option<Vec<EdgeContact>> = edges
                .iter()
                .zip(given)
                .enumerate()
                .map(|(finger, (&e, &s))| {
                    polygon
                        .edge_contact(e, s, finger_friction(friction, finger))
                        .ok()
                })
                .collect();
            grasp.is_some_and(|g| super::is_force_closure_on_edges(&g))
        };
        let direct: Vec<f64> = witness.iter().map(|&s| polygon.turned(s)).collect();
        // A turn that rounds moves the point: then a point of the 2^-53 grid toward the
        // centre, whose turn is exact, if it still holds.
        let snapped: Vec<f64> = witness
            .iter()
            .map(|&s| {
                let s = if polygon.turns_exactly(s) {
                    s
                } else {
                    (s * 2f64.powi(53)).ceil() / 2f64.powi(53)
                };
                polygon.turned(s)
            })
            .collect();
        feasibility = if holds_as_given(&direct) {
            Feasibility::Possible(direct)
        } else if holds_as_given(&snapped) {
            Feasibility::Possible(snapped)
        } else {
            // The region is thinner than f64 can follow there once the edge is turned.
            Feasibility::PossibleBetweenFloats
        };
    }
    let icr = match feasibility {
        Feasibility::Impossible(_) => None,
        _ => optimal_icr(&contacts, bits),
    };
    let icr = icr.map(|icr| {
        let (lower, upper) = polygon.turned_box(icr.lower, icr.upper);
        Icr {
            lower,
            upper,
            width: icr.width,
        }
    });
    let quality = icr.as_ref().and_then(|icr| {
        let centre: Vec<FrictionCone> = edges
            .iter()
            .zip(icr.lower.iter().zip(&icr.upper))
            .enumerate()
            .map(|(finger, (&e, (&l, &u)))| {
                let contact = polygon.approximate_contact(e, (l + u) / 2.0).ok()?;
                Some(FrictionCone::new(
                    contact,
                    finger_friction(friction, finger),
                ))
            })
            .collect::<Option<_>>()?;
        Some(quality(&centre, QualityFrame::default()).epsilon_l1)
    });
    Ok(TuplePlan {
        edges: edges.to_vec(),
        feasibility,
        icr,
        quality,
    })
}

/// The tuples of `d` edges out of `n`, repetition allowed, in lexicographic order
/// (nondecreasing edge numbers): `C(n + d - 1, d)` of them.
///
/// ```
/// use forceclosure::synthesis::edge_tuples;
/// assert_eq!(edge_tuples(3, 2).count(), 6);
/// assert_eq!(edge_tuples(100, 3).count(), 171_700);
/// ```
pub fn edge_tuples(n: usize, d: usize) -> impl Iterator<Item = Vec<usize>> {
    let mut next = (n > 0 && d > 0).then(|| vec![0usize; d]);
    std::iter::from_fn(move || {
        let t = next.take()?;
        // The rightmost entry that can still grow; everything after it restarts there.
        if let Some(k) = (0..d).rev().find(|&k| t[k] + 1 < n) {
            let mut u = t.clone();
            let v = t[k] + 1;
            for x in &mut u[k..] {
                *x = v;
            }
            next = Some(u);
        }
        Some(t)
    })
}

/// Every tuple of `fingers` edges of `polygon` (repetition allowed), planned as
/// [`plan_tuple`] does, ranked: widest region first (widths rounded to `f64`; ties, and
/// the tuples without a region after them, in the order of [`edge_tuples`]). On all cores
/// with the `parallel` feature.
///
/// # Errors
/// [`PlanError`] for no fingers or a friction list of the wrong length.
///
/// ```
/// use forceclosure::synthesis::{plan_polygon, Polygon};
/// use forceclosure::Friction;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
/// let plans = plan_polygon(&square, 2, &[Friction::new(0.3)?], 6)?;
/// assert_eq!(plans.len(), 10);
/// // Only opposite sides pinch with two fingers: bottom-top and left-right.
/// let held: Vec<_> = plans.iter().filter(|p| p.icr.is_some()).map(|p| p.edges.clone()).collect();
/// assert_eq!(held, [vec![0, 2], vec![1, 3]]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan_polygon(
    polygon: &Polygon,
    fingers: usize,
    friction: &[Friction],
    bits: u32,
) -> Result<Vec<TuplePlan>, PlanError> {
    let tuples: Vec<Vec<usize>> = edge_tuples(polygon.len(), fingers).collect();
    if fingers == 0 {
        return Err(PlanError::NoFingers);
    }
    let one = |edges: &Vec<usize>| plan_tuple(polygon, edges, friction, bits);
    #[cfg(feature = "parallel")]
    let plans: Result<Vec<TuplePlan>, PlanError> = {
        use rayon::prelude::*;
        tuples.par_iter().map(one).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let plans: Result<Vec<TuplePlan>, PlanError> = tuples.iter().map(one).collect();
    let mut plans = plans?;
    let width = |p: &TuplePlan| p.icr.as_ref().map_or(-1.0, |r| r.width);
    plans.sort_by(|a, b| width(b).total_cmp(&width(a)));
    Ok(plans)
}

/// The first `k` rows of [`plan_polygon`]'s ranking (widest region first; equal widths,
/// then the tuples without a region, in the order of [`edge_tuples`]), without planning
/// every tuple: the same rows, planned by [`plan_tuple`], in the same order.
///
/// Branch and bound on the region's width. Every region's lower corner is at least one
/// grid step `2^-bits` into its edge and its upper corner at most one step before the
/// end, so along edge `i` a region spans at most `(2^bits - 2) / 2^bits` of the edge:
/// its width is at most `b_i`, that fraction of the edge's length rounded as
/// [`Icr::width`] is (rounding is monotone), and a tuple's at most its smallest `b_i`. The
/// tuples are visited by that bound, largest first (one level per value, each in tuple
/// order), and the search stops at the first tuple that cannot enter the first `k`: its
/// bound below the `k`-th width found, or equal to it and the tuple after the `k`-th in
/// tuple order (every later tuple of its level comes after it, every later level is
/// lower). The bound is exact arithmetic's question only in the order it is met: a
/// tuple is skipped only when no region of it could rank among the first `k`.
///
/// On a polygon whose longest edges hold wide regions the search plans a few levels of
/// tuples; on one whose edges are all of one length and hold regions that reach the bound
/// (a regular polygon with enough friction), the first `k` such tuples in tuple order. It
/// plans every tuple when fewer than `k` tuples hold a region. Chunks of tuples on all
/// cores with the `parallel` feature.
///
/// # Errors
/// [`PlanError`] for no fingers or a friction list of the wrong length.
///
/// ```
/// use forceclosure::synthesis::{plan_polygon, plan_top, Polygon};
/// use forceclosure::Friction;
/// let hexagon = Polygon::new(&[
///     [2.0, 0.0], [1.0, 1.7], [-1.0, 1.7], [-2.0, 0.0], [-1.0, -1.7], [1.0, -1.7],
/// ])?;
/// let mu = [Friction::new(0.4)?];
/// let top = plan_top(&hexagon, 3, &mu, 6, 4)?;
/// assert_eq!(top, plan_polygon(&hexagon, 3, &mu, 6)?[..4]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan_top(
    polygon: &Polygon,
    fingers: usize,
    friction: &[Friction],
    bits: u32,
    k: usize,
) -> Result<Vec<TuplePlan>, PlanError> {
    plan_top_reporting(polygon, fingers, friction, bits, k, |_| {})
}

/// [`plan_top`], calling `progress` with the number of tuples planned so far after each
/// chunk of them.
///
/// # Errors
/// As [`plan_top`].
pub fn plan_top_reporting(
    polygon: &Polygon,
    fingers: usize,
    friction: &[Friction],
    bits: u32,
    k: usize,
    mut progress: impl FnMut(u64),
) -> Result<Vec<TuplePlan>, PlanError> {
    if fingers == 0 {
        return Err(PlanError::NoFingers);
    }
    friction_count(friction.len(), fingers)?;
    let mut top = Top::new(k);
    if k == 0 || polygon.is_empty() {
        return Ok(Vec::new());
    }
    let bounds = width_bounds(polygon, bits);
    let mut levels: Vec<f64> = bounds.clone();
    levels.sort_by(|a, b| b.total_cmp(a));
    levels.dedup_by(|a, b| a.total_cmp(b).is_eq());
    let mut chunk: Vec<Vec<usize>> = Vec::with_capacity(CHUNK);
    let mut planned = 0u64;
    let mut flush = |chunk: &mut Vec<Vec<usize>>, top: &mut Top| -> Result<(), PlanError> {
        let one = |edges: &Vec<usize>| plan_tuple(polygon, edges, friction, bits);
        #[cfg(feature = "parallel")]
        let plans: Result<Vec<TuplePlan>, PlanError> = {
            use rayon::prelude::*;
            chunk.par_iter().map(one).collect()
        };
        #[cfg(not(feature = "parallel"))]
        let plans: Result<Vec<TuplePlan>, PlanError> = chunk.iter().map(one).collect();
        planned += chunk.len() as u64;
        chunk.clear();
        for plan in plans? {
            top.offer(plan);
        }
        progress(planned);
        Ok(())
    };
    for &level in &levels {
        if top.excludes(level, None) {
            break;
        }
        let allowed: Vec<usize> = (0..bounds.len())
            .filter(|&e| bounds[e].total_cmp(&level).is_ge())
            .collect();
        let here: Vec<usize> = allowed
            .iter()
            .copied()
            .filter(|&e| bounds[e].total_cmp(&level).is_eq())
            .collect();
        let mut stopped = false;
        let mut failure = None;
        level_tuples(&allowed, &here, fingers, &mut |edges: &[usize]| {
            if top.excludes(level, Some(edges)) {
                // Only the tuples planned so far can have made it so: plan the chunk
                // first, then look again.
                if let Err(e) = flush(&mut chunk, &mut top) {
                    failure = Some(e);
                    return std::ops::ControlFlow::Break(());
                }
                if top.excludes(level, Some(edges)) {
                    stopped = true;
                    return std::ops::ControlFlow::Break(());
                }
            }
            chunk.push(edges.to_vec());
            if chunk.len() == CHUNK {
                if let Err(e) = flush(&mut chunk, &mut top) {
                    failure = Some(e);
                    return std::ops::ControlFlow::Break(());
                }
            }
            std::ops::ControlFlow::Continue(())
        });
        if let Some(e) = failure {
            return Err(e);
        }
        flush(&mut chunk, &mut top)?;
        if stopped {
            break;
        }
    }
    Ok(top.into_rows())
}

/// Tuples [`plan_top`] plans at a time (on all cores with the `parallel` feature).
const CHUNK: usize = 64;

/// Each edge's bound on the width of a region along it: `(2^bits - 2) / 2^bits` of its
/// length, rounded as [`Icr::width`] rounds (the grid of [`optimal_icr`]: `bits` in
/// `1..=52`, corners one step inside the edge at least).
fn width_bounds(polygon: &Polygon, bits: u32) -> Vec<f64> {
    let bits = bits.clamp(1, 52);
    let scale = (1u64 << bits) as f64;
    let most = ((1u64 << bits) - 2) as f64 / scale;
    (0..polygon.len())
        .map(|i| {
            let (a, b) = polygon.edge(i);
            crate::edge_contact::scaled_length(most, a, b)
        })
        .collect()
}

/// Calls `visit` on every nondecreasing tuple of `d` edges of `allowed` (ascending) that
/// holds at least one edge of `here` (ascending, a subset), in tuple order, until it
/// breaks.
fn level_tuples(
    allowed: &[usize],
    here: &[usize],
    d: usize,
    visit: &mut dyn FnMut(&[usize]) -> std::ops::ControlFlow<()>,
) {
    fn extend(
        prefix: &mut Vec<usize>,
        allowed: &[usize],
        here: &[usize],
        d: usize,
        has_here: bool,
        visit: &mut dyn FnMut(&[usize]) -> std::ops::ControlFlow<()>,
    ) -> std::ops::ControlFlow<()> {
        if prefix.len() == d {
            return visit(prefix);
        }
        let from = prefix.last().copied().unwrap_or(0);
        // The last place must take an edge of `here` if none came before.
        let last = prefix.len() + 1 == d && !has_here;
        let choices = if last { here } else { allowed };
        let start = choices.partition_point(|&e| e < from);
        for &e in &choices[start..] {
            // No edge of `here` at or after `e`: nothing below completes the tuple.
            if !has_here && here.last().is_none_or(|&h| h < e) {
                break;
            }
            prefix.push(e);
            let inside = has_here || here.binary_search(&e).is_ok();
            let flow = extend(prefix, allowed, here, d, inside, visit);
            prefix.pop();
            flow?;
        }
        std::ops::ControlFlow::Continue(())
    }
    let _ = extend(&mut Vec::with_capacity(d), allowed, here, d, false, visit);
}

/// The first `k` plans of the ranking so far: regions by width (widest first, equals in
/// tuple order), and apart from them the first `k` tuples without a region in tuple
/// order, which follow the regions when fewer than `k` tuples hold one.
struct Top {
    k: usize,
    regions: Vec<TuplePlan>,
    empty: Vec<TuplePlan>,
}

impl Top {
    fn new(k: usize) -> Top {
        Top {
            k,
            regions: Vec::new(),
            empty: Vec::new(),
        }
    }

    /// Whether `a` ranks before `b` (both with a region).
    fn before(a: &TuplePlan, b: &TuplePlan) -> bool {
        let width = |p: &TuplePlan| p.icr.as_ref().map_or(-1.0, |r| r.width);
        match width(a).total_cmp(&width(b)) {
            std::cmp::Ordering::Greater => true,
            std::cmp::Ordering::Less => false,
            std::cmp::Ordering::Equal => a.edges < b.edges,
        }
    }

    fn offer(&mut self, plan: TuplePlan) {
        let list = if plan.icr.is_some() {
            &mut self.regions
        } else {
            &mut self.empty
        };
        let at = list.partition_point(|p| Top::before(p, &plan));
        if at < self.k {
            list.insert(at, plan);
            list.truncate(self.k);
        }
    }

    /// Whether no tuple of bound `bound` (and, when given, these edges or after them in
    /// tuple order) can rank among the first `k`: there are `k` regions already, and the
    /// `k`-th is wider than the bound, or as wide and before the tuple.
    fn excludes(&self, bound: f64, edges: Option<&[usize]>) -> bool {
        let Some(last) = self.regions.get(self.k.saturating_sub(1)) else {
            return false;
        };
        let width = last.icr.as_ref().map_or(-1.0, |r| r.width);
        match width.total_cmp(&bound) {
            std::cmp::Ordering::Greater => true,
            std::cmp::Ordering::Less => false,
            std::cmp::Ordering::Equal => edges.is_some_and(|e| last.edges.as_slice() < e),
        }
    }

    fn into_rows(self) -> Vec<TuplePlan> {
        let mut rows = self.regions;
        let room = self.k - rows.len();
        rows.extend(self.empty.into_iter().take(room));
        rows
    }
}
