//! Many grasps at once: in order, streamed, or on all cores.
//!
//! Each verdict is [`crate::is_force_closure`]'s, so batch results are exact and identical
//! whatever the thread count.

use crate::contact::Grasp;

/// The verdicts for a slice of grasps, in order.
///
/// ```
/// use forceclosure::{batch, Grasp};
/// let g = Grasp::from_values(0.3, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// let slippery = Grasp::from_values(0.0, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// assert_eq!(batch::is_force_closure_all(&[g, slippery]), vec![true, false]);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn is_force_closure_all(grasps: &[Grasp]) -> Vec<bool> {
    verdicts(grasps.iter()).collect()
}

/// The verdicts of a stream of grasps, lazily and in order.
pub fn verdicts<'a>(grasps: impl IntoIterator<Item = &'a Grasp>) -> impl Iterator<Item = bool> {
    grasps.into_iter().map(crate::is_force_closure)
}

/// [`is_force_closure_all`] on all cores (rayon's global pool), results in input order.
///
/// ```
/// use forceclosure::{batch, Grasp};
/// let g = Grasp::from_values(0.3, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// let many = vec![g; 1000];
/// assert_eq!(batch::par_is_force_closure_all(&many), batch::is_force_closure_all(&many));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
#[cfg(feature = "parallel")]
pub fn par_is_force_closure_all(grasps: &[Grasp]) -> Vec<bool> {
    use rayon::prelude::*;
    grasps
        .par_iter()
        .with_min_len(1024)
        .map(crate::is_force_closure)
        .collect()
}
