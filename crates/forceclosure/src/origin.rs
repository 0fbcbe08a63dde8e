//! Choosing the reference origin: the paper's Section V, and the exact fallback that
//! needs no friction limit.
//!
//! Moving the origin to `o` replaces every moment `c x f` by `(c - o) x f`, a unimodular
//! linear map of wrench space, so it never changes whether a grasp is force closure
//! (notes, section 3). Lemma 2 needs an origin outside every closed double-sided cone;
//! the generalisation of the notes (section 5) needs only an origin on no edge line.

use crate::contact::{centroid, extent, FrictionCone, Point, Side};
use crate::dual::double_cone_contains;
use crate::predicates::{self, ConeEdge, Sign};

/// What Section V did.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum SectionV {
    /// No closed double-sided cone contains the coordinate origin: Lemma 2 applies as is.
    NotNeeded,
    /// The origin was moved as the paper describes: along a line of a free orientation
    /// through a cone's apex, to a point outside every cone, verified exactly.
    Moved {
        /// 0-based contacts whose closed double-sided cones contain the coordinate origin.
        containing: Vec<usize>,
        /// The free orientation: a direction outside every cone's orientation interval.
        direction: Point,
        /// The 0-based contact whose apex the line passes through.
        apex: usize,
        /// The new origin.
        origin: Point,
    },
    /// The paper's limit: the cones' orientation intervals cover every direction (possible
    /// only when some half-angle `atan(mu)` is at least `pi/6`), so Section V has no line to
    /// use. Decided exactly.
    OrientationsCoverAllDirections {
        /// 0-based contacts whose closed double-sided cones contain the coordinate origin.
        containing: Vec<usize>,
    },
    /// A free orientation exists, but no `f64` point built from it passed the exact check
    /// (the free gap is thinner than `f64` resolves). Not met in practice; reported rather
    /// than hidden.
    Unrepresentable {
        /// 0-based contacts whose closed double-sided cones contain the coordinate origin.
        containing: Vec<usize>,
    },
}

/// 0-based contacts whose closed double-sided cone contains `origin`.
pub fn cones_containing(cones: &[FrictionCone], origin: Point) -> Vec<usize> {
    (0..cones.len())
        .filter(|&i| double_cone_contains(&cones[i], origin))
        .collect()
}

/// Whether the direction just counter-clockwise of edge `a` lies in the closed orientation
/// interval of `cone`: `a` lies in `[e-, e+)` taken modulo `pi`.
fn covers_just_after(a: ConeEdge<'_>, cone: &FrictionCone) -> bool {
    let to_plus = predicates::edge_cross_sign(a, ConeEdge::new(cone, Side::Plus)); // a x e+
    if to_plus == Sign::Zero {
        return false;
    }
    // e- x a, as a x e- flipped.
    let from_minus = predicates::edge_cross_sign(a, ConeEdge::new(cone, Side::Minus)).flip();
    // a is inside the double interval iff e- x a and a x e+ are not of opposite signs.
    from_minus.times(to_plus) != Sign::Negative
}

/// Whether direction `v` lies strictly outside every cone's double-sided orientation
/// interval: `e- x v` and `e+ x v` of one strict sign for each cone.
pub fn is_free_direction(cones: &[FrictionCone], v: Point) -> bool {
    cones.iter().all(|k| {
        let m = predicates::direction_side(ConeEdge::new(k, Side::Minus), v);
        let p = predicates::direction_side(ConeEdge::new(k, Side::Plus), v);
        m == p && m != Sign::Zero
    })
}

/// Whether `o` lies strictly outside every closed double-sided cone.
pub fn outside_all_cones(cones: &[FrictionCone], o: Point) -> bool {
    cones.iter().all(|k| !double_cone_contains(k, o))
}

fn unit(p: Point) -> Point {
    // Scale first so the norm neither overflows nor underflows.
    let s = p.x.abs().max(p.y.abs());
    let (x, y) = (p.x / s, p.y / s);
    let n = crate::portable::hypot(x, y);
    Point::new(x / n, y / n)
}

/// An `f64` direction strictly inside the free arc that starts just after edge `start`,
/// or `None` when no free arc starts there.
fn free_direction_after(cones: &[FrictionCone], start: ConeEdge<'_>) -> Option<Point> {
    if cones.iter().any(|k| covers_just_after(start, k)) {
        return None;
    }
    // The arc ends at the first edge line counter-clockwise of `start` (modulo pi). Each
    // edge line has a representative w with start x w > 0; the first is the one with no
    // other representative before it.
    let mut first: Option<(ConeEdge<'_>, bool)> = None; // (edge, flipped)
    for k in cones {
        for side in Side::BOTH {
            let e = ConeEdge::new(k, side);
            let s = predicates::edge_cross_sign(start, e);
            if s == Sign::Zero {
                continue;
            }
            let flipped = s == Sign::Negative;
            first = Some(match first {
                None => (e, flipped),
                Some((f, ff)) => {
                    // e comes before f iff e x f > 0 (both representatives in the open
                    // half-turn after start).
                    let mut c = predicates::edge_cross_sign(e, f);
                    if flipped != ff {
                        c = c.flip();
                    }
                    if c == Sign::Positive {
                        (e, flipped)
                    } else {
                        (f, ff)
                    }
                }
            });
        }
    }
    let a = unit(start.cone.approximate_edge(start.side));
    let v = match first {
        None => Point::new(-a.y, a.x),
        Some((e, flipped)) => {
            let mut w = unit(e.cone.approximate_edge(e.side));
            if flipped {
                w = Point::new(-w.x, -w.y);
            }
            // The bisector of the arc from a to w: a + w, or perp(a - w) when the arc is
            // wider than a right angle and a + w would cancel.
            if a.x * w.x + a.y * w.y >= 0.0 {
                Point::new(a.x + w.x, a.y + w.y)
            } else {
                Point::new(w.y - a.y, a.x - w.x)
            }
        }
    };
    Some(v)
}

/// Section V, as the paper describes it, made exact: detect the cones containing the
/// origin, find an orientation outside every cone's interval, take the line of that
/// orientation through a cone's apex, and pick a point of it outside the pieces the other
/// cones cover. Every candidate is verified with the exact predicates, so a returned
/// origin lies strictly outside every closed double-sided cone.
///
/// ```
/// use forceclosure::{origin::{section_v, SectionV}, Grasp};
/// // Every cone's axis passes through the coordinate origin.
/// let g = Grasp::from_values(0.2, [[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, -1.0, -1.0], [-1.0, 1.0, 1.0, -1.0]])?;
/// match section_v(g.cones()) {
///     SectionV::Moved { containing, origin, .. } => {
///         assert_eq!(containing, vec![0, 1, 2]);
///         assert!(forceclosure::origin::outside_all_cones(g.cones(), origin));
///     }
///     other => panic!("{other:?}"),
/// }
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn section_v(cones: &[FrictionCone]) -> SectionV {
    let containing = cones_containing(cones, Point::ORIGIN);
    if containing.is_empty() {
        return SectionV::NotNeeded;
    }
    // A free arc, if any, starts just after some e+ edge. Try each: a hair-thin arc may not
    // be representable while a wide one is.
    let mut free_arc = false;
    for k in cones {
        let Some(direction) = free_direction_after(cones, ConeEdge::new(k, Side::Plus)) else {
            continue;
        };
        free_arc = true;
        let finite = direction.x.is_finite() && direction.y.is_finite();
        if !finite || !is_free_direction(cones, direction) {
            continue;
        }
        for apex in 0..cones.len() {
            if let Some(origin) = point_outside_on_line(cones, apex, direction) {
                return SectionV::Moved {
                    containing,
                    direction,
                    apex,
                    origin,
                };
            }
        }
    }
    if free_arc {
        SectionV::Unrepresentable { containing }
    } else {
        SectionV::OrientationsCoverAllDirections { containing }
    }
}

/// On the line through the apex of `cones[apex]` with free direction `v`, a point outside
/// every cone, verified exactly.
fn point_outside_on_line(cones: &[FrictionCone], apex: usize, v: Point) -> Option<Point> {
    let c0 = cones[apex].contact().point();
    // The line meets each other cone in a bounded piece between its two boundary lines
    // (the direction is free), and the apex's own cone only at the apex (t = 0).
    let mut ts = vec![0.0f64];
    for (j, k) in cones.iter().enumerate() {
        if j == apex {
            continue;
        }
        let cj = k.contact().point();
        for side in Side::BOTH {
            let e = k.approximate_edge(side);
            let num = e.x * (cj.y - c0.y) - e.y * (cj.x - c0.x);
            let den = e.x * v.y - e.y * v.x;
            let t = num / den;
            if t.is_finite() {
                ts.push(t);
            }
        }
    }
    ts.sort_by(f64::total_cmp);
    let (lo, hi) = (ts[0], ts[ts.len() - 1]);
    let pad = (hi - lo).max(extent(cones)).max(f64::MIN_POSITIVE);
    let mut candidates: Vec<f64> = Vec::new();
    // Gaps between consecutive covered pieces first: they keep the origin near the grasp.
    for w in ts.windows(2) {
        if w[1] > w[0] {
            candidates.push(w[0] + (w[1] - w[0]) / 2.0);
        }
    }
    for k in 0..6 {
        let far = pad * f64::powi(2.0, k);
        candidates.push(hi + far);
        candidates.push(lo - far);
    }
    // Of the verified points, prefer one about the grasp's size away from every contact
    // and not much farther from the grasp: the dual plane then stays readable (any of them
    // is correct).
    let centre = centroid(cones);
    let distance = |a: Point, b: Point| crate::portable::hypot(a.x - b.x, a.y - b.y);
    let size = cones
        .iter()
        .map(|k| distance(k.contact().point(), centre))
        .fold(0.0f64, f64::max);
    let size = if size > 0.0 { size } else { 1.0 };
    let score = |o: Point| {
        let near = cones
            .iter()
            .map(|k| distance(k.contact().point(), o))
            .fold(f64::INFINITY, f64::min);
        near.min(size) - 0.5 * (distance(o, centre) - size).max(0.0)
    };
    candidates
        .into_iter()
        .map(|t| Point::new(c0.x + t * v.x, c0.y + t * v.y))
        .filter(|o| o.x.is_finite() && o.y.is_finite() && outside_all_cones(cones, *o))
        .max_by(|a, b| score(*a).total_cmp(&score(*b)))
}

/// A reference origin on none of the edge lines, for the generalised test (notes,
/// section 5): the coordinate origin when it qualifies, otherwise the first of the points
/// `2^s (t, t^2)`, `t = 1, 2, ...`, that does.
///
/// Those points lie on a parabola, and a line meets a parabola in at most two points, so
/// among `2m + 1` candidates (the coordinate origin included) one misses all `m` edge
/// lines: the search always ends, and its answer is checked exactly. `2^s` is the
/// grasp's size rounded to a power of two, so the candidates are exact and nearby.
///
/// ```
/// use forceclosure::{origin::origin_off_edge_lines, Point, Grasp};
/// // An edge line passes through the coordinate origin (mu = 0, normal along the contact).
/// let g = Grasp::from_values(0.0, [[1.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, -1.0], [1.0, 1.0, -1.0, -1.0]])?;
/// assert_ne!(origin_off_edge_lines(g.cones()), Point::ORIGIN);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn origin_off_edge_lines(cones: &[FrictionCone]) -> Point {
    let misses_all = |o: Point| {
        cones.iter().all(|k| {
            Side::BOTH
                .iter()
                .all(|&side| predicates::moment_sign(ConeEdge::new(k, side), o) != Sign::Zero)
        })
    };
    if misses_all(Point::ORIGIN) {
        return Point::ORIGIN;
    }
    let size = extent(cones);
    let lines = 2 * cones.len();
    // 2^s with t^2 2^s finite for every t used.
    let headroom = crate::portable::ceil_log2(((2 * lines + 1) as f64).powi(2));
    let s = if size > 0.0 {
        crate::portable::floor_log2(size).clamp(-1074, 1023 - headroom)
    } else {
        0
    };
    let scale = |t: f64| {
        // t * 2^s, exactly, in two steps to reach subnormal scales.
        let half = s / 2;
        t * f64::powi(2.0, half) * f64::powi(2.0, s - half)
    };
    for t in 1..=(2 * lines) {
        let t = t as f64;
        let o = Point::new(scale(t), scale(t * t));
        if misses_all(o) {
            return o;
        }
    }
    // Unreachable by the parabola argument (and tested as such); the unit-scale parabola
    // obeys the same bound, so this keeps the function total without a loop that could
    // run away.
    (1..=2 * lines + 1)
        .map(|t| Point::new(t as f64, (t * t) as f64))
        .find(|&o| misses_all(o))
        .unwrap_or(Point::ORIGIN)
}
