//! The minimal friction of a spatial grasp with pyramids: where the verdict changes as the
//! coefficient of every contact with tangents grows, as two adjacent `f64` values, each
//! side decided exactly by [`super::is_force_closure`].
//!
//! The contract is the planar one (`crate::friction`): the rule of
//! [`crate::friction::minimal_friction`] picks the question (one coefficient shared by
//! every pyramid, or the scale `lambda` of coefficients that differ, each product
//! `lambda mu_i` rounded to `f64`), and the answer is a [`MinFriction`]. Contacts given by
//! their forces do not take part.
//!
//! That the bracket is the *smallest* coefficient rests on more friction never losing
//! force closure, which holds when each pyramid contains its normal for every `mu`: the
//! ray `n + mu t` at `mu` is then a positive combination of `n` and the ray at a larger
//! `mu'`. It does when the origin is in the convex hull of the tangents, as it is (up to
//! the rounding of the tangents, which tilts it by about `1e-16`) for pyramids of `sides`
//! sides. The bracket itself, not force closure at `lower` and force closure at `upper`,
//! is exact for any tangents.

use super::{is_force_closure, ContactForces, SpatialContact};
use crate::friction::{FrictionQuestion, MinFriction, NoFrictionSuffices};

/// The grasp with each pyramid's coefficient `lambda w_i` (rounded to `f64`), or `None`
/// when a product overflows.
fn at(contacts: &[SpatialContact], weights: &[f64], lambda: f64) -> Option<Vec<SpatialContact>> {
    contacts
        .iter()
        .zip(weights)
        .map(|(c, &w)| match c.forces() {
            ContactForces::Pyramid { tangents, .. } => {
                let mu = lambda * w;
                let pyramid =
                    SpatialContact::pyramid(c.point(), c.normal(), mu, tangents.clone()).ok()?;
                if c.torsion() > 0.0 {
                    pyramid.with_torsion(c.torsion()).ok()
                } else {
                    Some(pyramid)
                }
            }
            ContactForces::Given(_) => Some(c.clone()),
        })
        .collect()
}

fn holds(contacts: &[SpatialContact], weights: &[f64], lambda: f64) -> Option<bool> {
    at(contacts, weights, lambda).map(|g| is_force_closure(&g))
}

/// [`holds`] for a search: the last proofs either way checked first, the exact simplex
/// starting where the search's last one ended ([`super::SearchHints`]).
fn holds_from(
    contacts: &[SpatialContact],
    weights: &[f64],
    lambda: f64,
    hints: &mut super::SearchHints,
) -> Option<bool> {
    at(contacts, weights, lambda).map(|g| super::is_force_closure_from(&g, hints))
}

/// The verdict at `lambda` when the floating-point stage certifies it (`None`: it does
/// not). A coefficient that overflows counts as not force closure.
fn certified(contacts: &[SpatialContact], weights: &[f64], lambda: f64) -> Option<bool> {
    match at(contacts, weights, lambda) {
        None => Some(false),
        Some(g) => super::fast::find(&g).certified(),
    }
}

/// [`certified`] for a search: the basis of a certified "force closure" goes into the
/// hints, where the exact decision at the search's end (force closure with no margin
/// left for the stage's bound, usually on the same basis) checks it first.
fn certified_keeping(
    contacts: &[SpatialContact],
    weights: &[f64],
    lambda: f64,
    hints: &std::cell::RefCell<super::SearchHints>,
) -> Option<bool> {
    let Some(grasp) = at(contacts, weights, lambda) else {
        return Some(false);
    };
    let (finding, basis) = super::fast::find_with_basis(&grasp);
    if let Some(basis) = basis {
        hints.borrow_mut().stage_held(basis);
    }
    finding.certified()
}

/// The adjacent bit patterns `(lower, upper)` of `lambda` in `lo..=hi` with the grasp not
/// force closure at `lower` and force closure at `upper`, each exactly, given those
/// verdicts at `lo` and `hi`.
///
/// A bisection on the exact verdict spends its last thirty or so steps within about
/// `1e-5` of the critical friction, where the floating-point stage usually still
/// certifies "not force closure" (the twist of five tight wrenches is exact up to the
/// boundary) but no longer "force closure" (Krawczyk's bound needs a margin), and the
/// exact simplex decides, about a millisecond each. So near the boundary the bisection
/// goes by the stage alone, taking "not certified not force closure" for force closure,
/// and the exact simplex decides the one end that this guessed. When the guess was wrong
/// (the stage could not certify a grasp below the critical friction either), the exact
/// verdict gallops up from there (1, 2, 4, ... steps) and bisects what it has bracketed;
/// its steps start from each other's final basis ([`holds_from`]). The guess is made only
/// near a "not" the stage certified; where the stage certifies neither side far from
/// one (a critical friction at the rounding level), the floating-point phase on wrenches
/// with accurate moments estimates the boundary once ([`estimated_ends`]), and the exact
/// verdict bisects from what that confirmed. Either way both ends are decided exactly: the guesses
/// change the time, not the bracket's exactness (nor, more friction never losing force
/// closure, the bracket).
fn bracket(contacts: &[SpatialContact], weights: &[f64], mut lo: u64, mut hi: u64) -> (u64, u64) {
    let hints = std::cell::RefCell::new(super::SearchHints::default());
    let exactly = |bits: u64| {
        holds_from(
            contacts,
            weights,
            f64::from_bits(bits),
            &mut hints.borrow_mut(),
        ) == Some(true)
    };
    // A first "not" where the filter's leaves are in range: below it, the exact simplex
    // would steer (about the first dozen probes of a bisection on the bits are there).
    let small = 2f64.powi(-30).to_bits();
    if lo < small && small < hi {
        match certified(contacts, weights, f64::from_bits(small)) {
            Some(false) => lo = small,
            Some(true) => hi = small,
            None => {}
        }
    }
    // Below that the stage rarely certifies, and the exact simplex's integers widen with
    // the spread of exponents (about 500 bits more at a coefficient of 1e-150): one exact
    // decision at 2^-64 keeps the search's exact steps above it when it can.
    let tiny = 2f64.powi(-64).to_bits();
    if lo < tiny && tiny < hi {
        if exactly(tiny) {
            hi = tiny;
        } else {
            lo = tiny;
        }
    }
    let (mut guessed, mut up) = (hi, hi);
    // Whether `lo` is a "not" the stage certified (the boundary is then near where it
    // stops certifying), and whether the estimate on accurate wrenches has been tried.
    let (mut near, mut estimated) = (lo == small, false);
    while up - lo > 1 {
        let mid = lo + (up - lo) / 2;
        match certified_keeping(contacts, weights, f64::from_bits(mid), &hints) {
            Some(false) => (lo, near) = (mid, true),
            Some(true) => (up, hi) = (mid, mid),
            // Near a certified "not" (within 2^-8 relative, 2^44 units in the last place),
            // the boundary; elsewhere (a coefficient so small that the filter's leaves
            // leave its range, say) the exact simplex steers.
            None if near && up - lo < 1 << 44 => (up, guessed) = (mid, mid),
            None if !estimated => {
                estimated = true;
                let ends = estimated_ends(contacts, weights, lo, up, &exactly);
                if ends.1 != up {
                    hi = ends.1;
                }
                (lo, up) = ends;
            }
            None if exactly(mid) => (up, hi) = (mid, mid),
            None => lo = mid,
        }
    }
    if up == hi {
        return (lo, hi);
    }
    // `up == guessed`: not certified either way.
    if exactly(guessed) {
        return (lo, guessed);
    }
    lo = guessed;
    let mut step = 1u64;
    while hi - lo > step {
        if exactly(lo + step) {
            hi = lo + step;
            break;
        }
        lo += step;
        step *= 2;
    }
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if exactly(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (lo, hi)
}

/// Where the stage certifies neither side of `lo..up` (not force closure at `lo`, force
/// closure at `up`, both exactly), the ends moved towards the boundary that the
/// floating-point phase on accurate wrenches estimates ([`super::fast::estimate`]): a
/// bisection on that estimate, then an exact decision `2^10` units beyond each end of it,
/// and `2^18`, `2^26`, ... while those say the estimate was wrong on that side. An end
/// moves only where a decision says so, so both stay exact; a wrong estimate costs
/// decisions, not the bracket.
fn estimated_ends(
    contacts: &[SpatialContact],
    weights: &[f64],
    mut lo: u64,
    mut up: u64,
    exactly: &impl Fn(u64) -> bool,
) -> (u64, u64) {
    let (mut below, mut above) = (lo, up);
    while above - below > 1 {
        let mid = below + (above - below) / 2;
        let guess = match at(contacts, weights, f64::from_bits(mid)) {
            None => Some(false),
            Some(g) => super::fast::estimate(&g),
        };
        // A phase that does not end is taken for force closure: a guess like the others.
        if guess == Some(false) {
            below = mid;
        } else {
            above = mid;
        }
    }
    // Each side confirmed by an exact decision 2^10 units beyond the estimate, then 2^18,
    // 2^26, ... while the decisions say the estimate was wrong on that side.
    let mut margin = 1u64 << 10;
    while above < up && margin < up - above {
        if exactly(above + margin) {
            up = above + margin;
            break;
        }
        lo = above + margin;
        margin = margin.saturating_mul(1 << 8);
    }
    let mut margin = 1u64 << 10;
    while below > lo && margin < below - lo {
        if !exactly(below - margin) {
            lo = below - margin;
            break;
        }
        up = below - margin;
        margin = margin.saturating_mul(1 << 8);
    }
    (lo, up)
}

/// The limit of every coefficient: each pyramid replaced by the forces `n` and `t_j`
/// (the cone every pyramid of those tangents lies in).
fn limit_holds(contacts: &[SpatialContact]) -> bool {
    let limit: Option<Vec<SpatialContact>> = contacts
        .iter()
        .map(|c| match c.forces() {
            ContactForces::Pyramid { tangents, .. } => {
                let forces = std::iter::once(c.normal())
                    .chain(tangents.iter().copied())
                    .collect();
                let given = SpatialContact::with_forces(c.point(), forces).ok()?;
                if c.torsion() > 0.0 {
                    given.with_torsion(c.torsion()).ok()
                } else {
                    Some(given)
                }
            }
            ContactForces::Given(_) => Some(c.clone()),
        })
        .collect();
    limit.is_some_and(|g| is_force_closure(&g))
}

/// Which question the grasp asks and its answer: with every pyramid's coefficient equal
/// (or one pyramid, or none), the shared `mu*`; else the scale `lambda*` of the
/// coefficients as given.
///
/// ```
/// use forceclosure::friction::{FrictionQuestion, MinFriction};
/// use forceclosure::spatial::{minimal_friction, SpatialContact};
/// // Two soft fingers at (0, 0, 0) and (r, 0, 1) along z: mu* = r exactly.
/// let r = 0.3;
/// let t = vec![[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]];
/// let finger = |p: [f64; 3], nz: f64| {
///     SpatialContact::pyramid(p, [0.0, 0.0, nz], 0.5, t.clone())?.with_torsion(0.25)
/// };
/// let pair = [finger([0.0; 3], 1.0)?, finger([r, 0.0, 1.0], -1.0)?];
/// let (question, answer) = minimal_friction(&pair);
/// assert_eq!(question, FrictionQuestion::SharedMu);
/// assert_eq!(answer, MinFriction::Bracket { lower: r, upper: r.next_up() });
/// # Ok::<(), forceclosure::spatial::SpatialInputError>(())
/// ```
pub fn minimal_friction(contacts: &[SpatialContact]) -> (FrictionQuestion, MinFriction) {
    let mus: Vec<f64> = contacts
        .iter()
        .filter_map(|c| match c.forces() {
            ContactForces::Pyramid { mu, .. } => Some(*mu),
            ContactForces::Given(_) => None,
        })
        .collect();
    let shared = mus.windows(2).all(|w| w[0] == w[1]);
    let weights: Vec<f64> = contacts
        .iter()
        .map(|c| match c.forces() {
            ContactForces::Pyramid { mu, .. } if !shared => *mu,
            _ => 1.0,
        })
        .collect();
    let question = if shared {
        FrictionQuestion::SharedMu
    } else {
        FrictionQuestion::ScaleOfEachContactsMu
    };
    if holds(contacts, &weights, 0.0) == Some(true) {
        return (question, MinFriction::Frictionless);
    }
    // The largest scale whose products are all finite.
    let heaviest = weights.iter().copied().fold(0.0f64, f64::max);
    let mut top = if heaviest > 0.0 {
        f64::MAX / heaviest
    } else {
        f64::MAX
    };
    while top > 0.0 && weights.iter().any(|&w| !(top * w).is_finite()) {
        top = top.next_down();
    }
    // Force closure at a coefficient of moderate size, certified by the floating-point
    // stage, is an upper end already; else the largest coefficient decides whether there
    // is one (exactly, on numbers so large that it is the exact simplex, milliseconds).
    let moderate = 2f64.powi(30);
    if moderate < top && certified(contacts, &weights, moderate) == Some(true) {
        top = moderate;
    } else if holds(contacts, &weights, top) != Some(true) {
        let never = if !limit_holds(contacts) {
            NoFrictionSuffices::HalfPlanesInsufficient
        } else if shared {
            NoFrictionSuffices::BeyondF64
        } else {
            let contact = weights.iter().position(|&w| w == heaviest).unwrap_or(0);
            NoFrictionSuffices::ScaleBeyondF64 { contact }
        };
        return (question, MinFriction::Never(never));
    }
    // On the bit patterns (ordered as the non-negative values they encode): not force
    // closure at `0`, force closure at `top`.
    let (lo, hi) = bracket(contacts, &weights, 0, top.to_bits());
    (
        question,
        MinFriction::Bracket {
            lower: f64::from_bits(lo),
            upper: f64::from_bits(hi),
        },
    )
}
