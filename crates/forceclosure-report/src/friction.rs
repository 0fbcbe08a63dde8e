//! Which minimal-friction question a grasp asks, and how its answer is written.

use forceclosure::friction::{min_friction, min_friction_scale, MinFriction, NoFrictionSuffices};
use forceclosure::{Contact, FrictionCone};

/// The question minimal friction answers for these cones: with one coefficient shared by
/// every contact, the shared `mu*` (`false`); with coefficients that differ, the smallest
/// scale `lambda*` of all of them at once (`true`).
///
/// ```
/// use forceclosure::{Contact, Friction, FrictionCone, Point};
/// let contact = |x: f64| Contact::new(Point::new(x, 0.0), Point::new(-x, 0.0)).unwrap();
/// let cones = [
///     FrictionCone::new(contact(1.0), Friction::new(0.5).unwrap()),
///     FrictionCone::new(contact(-1.0), Friction::new(0.25).unwrap()),
/// ];
/// let (_, scale) = forceclosure_report::friction::minimal_friction(&cones);
/// assert!(scale, "the coefficients differ, so the question is their common scale");
/// ```
pub fn minimal_friction(cones: &[FrictionCone]) -> (MinFriction, bool) {
    let shared = cones.windows(2).all(|w| w[0].mu() == w[1].mu());
    if shared {
        let contacts: Vec<Contact> = cones.iter().map(|k| *k.contact()).collect();
        (min_friction(&contacts), false)
    } else {
        (min_friction_scale(cones), true)
    }
}

/// `(lower, upper, note)` columns for a minimal friction coefficient: the two adjacent
/// `f64` values of the bracket as Rust prints them (shortest round trip), or a note.
///
/// ```
/// use forceclosure::friction::MinFriction;
/// let (lower, upper, note) = forceclosure_report::friction::min_mu_columns(
///     &MinFriction::Frictionless,
/// );
/// assert_eq!((lower.as_str(), upper.as_str(), note), ("", "0.0", "force closure without friction"));
/// ```
pub fn min_mu_columns(m: &MinFriction) -> (String, String, &'static str) {
    match m {
        MinFriction::Bracket { lower, upper } => (format!("{lower:?}"), format!("{upper:?}"), ""),
        MinFriction::Frictionless => (
            String::new(),
            "0.0".to_string(),
            "force closure without friction",
        ),
        MinFriction::Never(NoFrictionSuffices::BeyondF64) => (
            String::new(),
            String::new(),
            "no finite mu suffices: it would exceed the largest f64",
        ),
        MinFriction::Never(_) => (
            String::new(),
            String::new(),
            "no finite mu suffices: even half-plane friction cones leave a wrench unresisted",
        ),
        _ => (String::new(), String::new(), ""),
    }
}
