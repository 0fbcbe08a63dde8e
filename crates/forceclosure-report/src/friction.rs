//! How a minimal-friction answer is written: its two numbers and its note. Which question
//! a grasp asks is the library's rule ([`forceclosure::friction::minimal_friction`]).

use crate::number::FloatText;
use forceclosure::friction::{MinFriction, NoFrictionSuffices};

/// The bracket's two adjacent `f64` values (`None` where the answer has none) and the
/// note that says why there is no bracket (empty for one).
///
/// ```
/// use forceclosure::friction::{MinFriction, NoFrictionSuffices};
/// use forceclosure_report::friction::min_mu_parts;
/// let (lower, upper, note) = min_mu_parts(&MinFriction::Frictionless);
/// assert_eq!((lower, upper, note.as_str()), (None, Some(0.0), "force closure without friction"));
/// let (_, _, note) = min_mu_parts(&MinFriction::Never(NoFrictionSuffices::ScaleBeyondF64 { contact: 1 }));
/// assert!(note.contains("lambda mu2"), "{note}");
/// ```
pub fn min_mu_parts(m: &MinFriction) -> (Option<f64>, Option<f64>, String) {
    match m {
        MinFriction::Bracket { lower, upper } => (Some(*lower), Some(*upper), String::new()),
        MinFriction::Frictionless => (None, Some(0.0), "force closure without friction".into()),
        MinFriction::Never(why) => (None, None, never_note(why)),
        _ => (None, None, String::new()),
    }
}

/// Why no finite coefficient suffices, in the fronts' words (contacts numbered from 1).
fn never_note(why: &NoFrictionSuffices) -> String {
    match why {
        NoFrictionSuffices::BeyondF64 => {
            "no finite mu suffices: it would exceed the largest f64".into()
        }
        NoFrictionSuffices::ScaleBeyondF64 { contact } => format!(
            "no finite scale suffices: the product lambda mu{n} (contact {n}'s coefficient, \
             the largest) would exceed the largest f64",
            n = contact + 1
        ),
        _ => {
            "no finite mu suffices: even half-plane friction cones leave a wrench unresisted".into()
        }
    }
}

/// `(lower, upper, note)` columns for a minimal friction coefficient: the two adjacent
/// `f64` values of the bracket as Rust's `{:?}` prints them (shortest round trip,
/// [`FloatText`]; empty where there is none), or a note.
///
/// ```
/// use forceclosure::friction::MinFriction;
/// let (lower, upper, note) = forceclosure_report::friction::min_mu_columns(
///     &MinFriction::Frictionless,
/// );
/// assert_eq!((lower.as_str(), upper.as_str(), note.as_str()), ("", "0.0", "force closure without friction"));
/// ```
pub fn min_mu_columns(m: &MinFriction) -> (FloatText, FloatText, String) {
    let (lower, upper, note) = min_mu_parts(m);
    let column = |x: Option<f64>| x.map(FloatText::new).unwrap_or_default();
    (column(lower), column(upper), note)
}
