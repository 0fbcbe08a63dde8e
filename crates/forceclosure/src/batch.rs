//! Many grasps at once: in order, streamed, or on all cores.
//!
//! A grasp here is anything that holds its friction cones as a slice
//! (`AsRef<[FrictionCone]>`): a [`Grasp`], a `Vec<FrictionCone>`, an array, a small
//! vector, or a reference to one, with any number of contacts. Each verdict is
//! [`crate::is_force_closure_cones`]'s, so batch results are exact and identical whatever
//! the thread count. Grasps are taken two at a time: the three-finger kernel on
//! two grasps side by side keeps every vector lane busy with useful work (see
//! `three_fingers::pair`), while one grasp alone spends part of its time moving values
//! between lanes.

use crate::analysis::{exact_sign_split, is_force_closure_cones};
use crate::contact::FrictionCone;
#[cfg(doc)]
use crate::contact::Grasp;
use crate::three_fingers;

/// The verdicts of two grasps: [`is_force_closure_cones`] of each, the two kernels in
/// one pass when both have three fingers.
#[inline]
fn verdict_pair(first: &[FrictionCone], second: &[FrictionCone]) -> [bool; 2] {
    let (Ok(a), Ok(b)) = (
        <&[FrictionCone; 3]>::try_from(first),
        <&[FrictionCone; 3]>::try_from(second),
    ) else {
        return [
            is_force_closure_cones(first),
            is_force_closure_cones(second),
        ];
    };
    let fast = three_fingers::three_fingers_filtered_pair(a, b);
    let verdict = |g: &[FrictionCone], v: Option<bool>| v.unwrap_or_else(|| exact_sign_split(g));
    [verdict(first, fast[0]), verdict(second, fast[1])]
}

/// The verdicts for a slice of grasps, in order.
///
/// ```
/// use forceclosure::{batch, Grasp};
/// let g = Grasp::from_values(0.3, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// let slippery = Grasp::from_values(0.0, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// assert_eq!(batch::is_force_closure_all(&[g, slippery]), vec![true, false]);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn is_force_closure_all<G: AsRef<[FrictionCone]>>(grasps: &[G]) -> Vec<bool> {
    let mut out = vec![false; grasps.len()];
    decide_into(grasps, &mut out);
    out
}

/// Writes the verdicts of `grasps` into `out`, of the same length.
fn decide_into<G: AsRef<[FrictionCone]>>(grasps: &[G], out: &mut [bool]) {
    debug_assert_eq!(grasps.len(), out.len());
    let pairs = grasps.chunks_exact(2);
    let last = pairs.remainder().first();
    let mut slots = out.chunks_exact_mut(2);
    for (pair, slot) in pairs.zip(&mut slots) {
        slot.copy_from_slice(&verdict_pair(pair[0].as_ref(), pair[1].as_ref()));
    }
    if let (Some(g), Some(slot)) = (last, slots.into_remainder().first_mut()) {
        *slot = is_force_closure_cones(g.as_ref());
    }
}

/// The verdicts of a stream of grasps, lazily and in order (it reads one grasp ahead, to
/// decide two at a time).
///
/// ```
/// use forceclosure::{batch, Grasp};
/// let g = Grasp::from_values(0.3, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// let slippery = Grasp::from_values(0.0, [[10.0, 2.0, 0.0, 1.0], [11.0, 4.0, -1.0, -1.0], [9.0, 4.0, 1.0, -1.0]])?;
/// let stream = [g, slippery, g];
/// assert_eq!(batch::verdicts(&stream).collect::<Vec<_>>(), vec![true, false, true]);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn verdicts<'a, G: AsRef<[FrictionCone]> + 'a>(
    grasps: impl IntoIterator<Item = &'a G>,
) -> impl Iterator<Item = bool> {
    let mut grasps = grasps.into_iter();
    let mut next = None;
    std::iter::from_fn(move || {
        if let Some(v) = next.take() {
            return Some(v);
        }
        let first = grasps.next()?;
        Some(match grasps.next() {
            Some(second) => {
                let [a, b] = verdict_pair(first.as_ref(), second.as_ref());
                next = Some(b);
                a
            }
            None => is_force_closure_cones(first.as_ref()),
        })
    })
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
pub fn par_is_force_closure_all<G: AsRef<[FrictionCone]> + Sync>(grasps: &[G]) -> Vec<bool> {
    use rayon::prelude::*;
    let mut out = vec![false; grasps.len()];
    out.par_chunks_mut(1024)
        .zip(grasps.par_chunks(1024))
        .for_each(|(out, grasps)| decide_into(grasps, out));
    out
}
