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

/// How the friction coefficients of a [`ValueBatch`] are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrictionLayout {
    /// A row of coefficients for each grasp (else one row for all).
    pub per_grasp: bool,
    /// A coefficient for each contact of a row (else one for the row's contacts).
    pub per_contact: bool,
}

/// A batch whose numbers do not describe whole grasps: the lengths, and what was expected.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct BatchShapeError(String);

/// The grasp of a batch that is not valid: its index and the library's error for it (the
/// first invalid value, as [`crate::cones_from_values`] reports it).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("grasp {index}: {error}")]
pub struct InvalidGrasp {
    /// The grasp's index in the batch.
    pub index: usize,
    /// What is wrong with it.
    pub error: crate::InputError,
}

/// Many grasps as raw numbers, the layout of a NumPy array or of a file's parsed columns:
/// `contacts` holds `x, y, nx, ny` for each contact, `d` contacts a grasp, and the friction
/// coefficients are laid out as [`FrictionLayout`] says.
///
/// Validation is [`crate::cones_from_values`]'s, grasp by grasp, with the same errors; the
/// verdicts ([`ValueBatch::is_force_closure_into`]) check a run of three-finger grasps in
/// one straight-line pass over the numbers and build their cones without the error
/// machinery, which [`crate::cones_from_values`] enters only for a run that holds an
/// invalid value.
///
/// ```
/// use forceclosure::batch::{FrictionLayout, ValueBatch};
/// // Two three-finger grasps, the second frictionless; one coefficient per grasp.
/// let g = [10.0, 2.0, 0.0, 1.0, 11.0, 4.0, -1.0, -1.0, 9.0, 4.0, 1.0, -1.0];
/// let contacts = [g, g].concat();
/// let layout = FrictionLayout { per_grasp: true, per_contact: false };
/// let batch = ValueBatch::new(&contacts, 3, &[0.3, 0.0], layout)?;
/// let mut verdicts = [false; 2];
/// batch.is_force_closure_into(0, &mut verdicts)?;
/// assert_eq!(verdicts, [true, false]);
///
/// let bad = ValueBatch::new(&contacts, 3, &[0.3, -1.0], layout)?;
/// let e = bad.is_force_closure_into(0, &mut verdicts).unwrap_err();
/// assert_eq!(e.index, 1);
/// assert_eq!(e.error.to_string(), "friction coefficient mu (mu): is negative (-1.0); friction coefficients must be >= 0");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ValueBatch<'a> {
    contacts: &'a [f64],
    d: usize,
    n: usize,
    mu: &'a [f64],
    layout: FrictionLayout,
}

/// Grasps validated and decided in one run of [`ValueBatch::is_force_closure_into`]: the
/// cones of a run stay in the first level of cache.
const RUN: usize = 256;

impl<'a> ValueBatch<'a> {
    /// A batch of `contacts.len() / (4 d)` grasps of `d` contacts.
    ///
    /// # Errors
    /// [`BatchShapeError`] when `d` is zero, `contacts` is not whole grasps, or `mu` does not
    /// hold the number of coefficients `layout` implies.
    pub fn new(
        contacts: &'a [f64],
        d: usize,
        mu: &'a [f64],
        layout: FrictionLayout,
    ) -> Result<ValueBatch<'a>, BatchShapeError> {
        if d == 0 {
            return Err(BatchShapeError("a grasp needs at least one contact".into()));
        }
        if !contacts.len().is_multiple_of(4 * d) {
            return Err(BatchShapeError(format!(
                "{} contact values are not whole grasps of {d} contacts of 4 values",
                contacts.len()
            )));
        }
        let n = contacts.len() / (4 * d);
        let rows = if layout.per_grasp { n } else { 1 };
        let cols = if layout.per_contact { d } else { 1 };
        if mu.len() != rows * cols {
            return Err(BatchShapeError(format!(
                "expected {} friction coefficients ({rows} row(s) of {cols}) for {n} grasps of {d} contacts, got {}",
                rows * cols,
                mu.len()
            )));
        }
        Ok(ValueBatch {
            contacts,
            d,
            n,
            mu,
            layout,
        })
    }

    /// How many grasps.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Contacts a grasp.
    pub fn contacts_per_grasp(&self) -> usize {
        self.d
    }

    /// The `x, y, nx, ny` of each contact of grasp `i`.
    pub fn values(&self, i: usize) -> impl Iterator<Item = [f64; 4]> + 'a {
        self.contacts[i * self.d * 4..(i + 1) * self.d * 4]
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
    }

    /// The friction coefficients of grasp `i`: one for all its contacts, or one each.
    pub fn mu(&self, i: usize) -> &'a [f64] {
        self.mu_rows(i, 1)
    }

    /// The coefficients of the `len` grasps from `start`: their rows, or the one row.
    fn mu_rows(&self, start: usize, len: usize) -> &'a [f64] {
        let cols = if self.layout.per_contact { self.d } else { 1 };
        if self.layout.per_grasp {
            &self.mu[start * cols..(start + len) * cols]
        } else {
            self.mu
        }
    }

    /// The validated cones of grasp `i` ([`crate::cones_from_values`]).
    ///
    /// # Errors
    /// The first invalid value of the grasp, with the grasp's index.
    pub fn cones<C: FromIterator<FrictionCone>>(&self, i: usize) -> Result<C, InvalidGrasp> {
        let values: Vec<[f64; 4]> = self.values(i).collect();
        crate::cones_from_values(&values, self.mu(i))
            .map_err(|error| InvalidGrasp { index: i, error })
    }

    /// The contacts of grasp `i`, validated without their friction.
    ///
    /// # Errors
    /// The first invalid point or normal, with the grasp's index and the contact number.
    pub fn contacts(&self, i: usize) -> Result<Vec<crate::Contact>, InvalidGrasp> {
        self.values(i)
            .enumerate()
            .map(|(k, [x, y, nx, ny])| {
                crate::Contact::new([x, y], [nx, ny]).map_err(|e| InvalidGrasp {
                    index: i,
                    error: e.for_contact(k + 1),
                })
            })
            .collect()
    }

    /// The verdicts of grasps `first .. first + out.len()` into `out`, in order; each is
    /// [`crate::is_force_closure_cones`]'s.
    ///
    /// # Errors
    /// The invalid grasp of lowest index in the range (then `out` holds nothing useful).
    ///
    /// # Panics
    /// When the range goes past the batch's end.
    pub fn is_force_closure_into(
        &self,
        first: usize,
        out: &mut [bool],
    ) -> Result<(), InvalidGrasp> {
        assert!(first + out.len() <= self.n, "grasps past the batch's end");
        if self.d != 3 {
            for (k, slot) in out.iter_mut().enumerate() {
                let cones: Vec<FrictionCone> = self.cones(first + k)?;
                *slot = is_force_closure_cones(&cones);
            }
            return Ok(());
        }
        let mut run: Vec<[FrictionCone; 3]> = Vec::with_capacity(RUN);
        let finite = |x: f64| x.abs() <= f64::MAX;
        for (k, part) in out.chunks_mut(RUN).enumerate() {
            let start = first + k * RUN;
            let values = &self.contacts[12 * start..12 * (start + part.len())];
            // One pass over the run's numbers, without a branch a value: every one finite,
            // every normal nonzero, every coefficient finite and >= 0.
            let mut valid = values.iter().fold(true, |ok, &x| ok & finite(x));
            valid &= values
                .chunks_exact(4)
                .fold(true, |ok, c| ok & ((c[2] != 0.0) | (c[3] != 0.0)));
            let mus = self.mu_rows(start, part.len());
            valid &= mus.iter().fold(true, |ok, &m| ok & finite(m) & (m >= 0.0));
            if !valid {
                // Which grasp, and what is wrong with it: the library's own validation (the
                // pass checks what it checks, so one grasp here is refused).
                for i in start..start + part.len() {
                    self.cones::<Vec<FrictionCone>>(i)?;
                }
            }
            run.clear();
            let per_contact = self.layout.per_contact;
            let per_grasp = self.layout.per_grasp;
            for (g, v) in values.chunks_exact(12).enumerate() {
                let row = if per_grasp { g } else { 0 };
                let cone = |c: usize| {
                    let mu = mus[if per_contact { 3 * row + c } else { row }];
                    crate::contact::cone_from_valid(
                        [v[4 * c], v[4 * c + 1], v[4 * c + 2], v[4 * c + 3]],
                        mu,
                    )
                };
                run.push([cone(0), cone(1), cone(2)]);
            }
            decide_into(&run, part);
        }
        Ok(())
    }
}
