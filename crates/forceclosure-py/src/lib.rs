//! The native part of the Python package `forceclosure` (`forceclosure._native`): batches
//! of grasps held in NumPy arrays, decided by the Rust library with the GIL released, in
//! chunks between which Ctrl-C is answered. Every decision is the library's; this crate
//! only reads arrays, splits the work and reports where an input is invalid. The Python
//! layer (`python/forceclosure/__init__.py`) checks shapes and dtypes and broadcasts
//! `mu`.

use forceclosure::batch::{FrictionLayout, InvalidGrasp, ValueBatch};
use forceclosure::friction::{
    min_friction, minimal_friction, FrictionQuestion, MinFriction, NoFrictionSuffices,
};
use forceclosure::quality::{quality, QualityFrame};
use forceclosure::spatial::coulomb::CoulombContact;
use forceclosure::spatial::{SpatialContact, SpatialInputError};
use forceclosure::synthesis::{plan_polygon, plan_top, plan_tuple, Polygon};
use forceclosure::{analyze_cones, cones_from_values, Friction, FrictionCone, InputError};
use numpy::{
    IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3, PyReadonlyArray4,
    PyUntypedArrayMethods,
};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;

create_exception!(
    _native,
    NativeInvalidGrasp,
    PyValueError,
    "An invalid grasp: args are (message, flat batch index or None, 0-based contact or None, field or None)."
);
create_exception!(
    _native,
    NativeInvalidPolygon,
    PyValueError,
    "An invalid polygon: args are (message,)."
);

/// Grasps decided between two checks for Ctrl-C (and two releases of the GIL): about 5 ms
/// of verdicts on one thread.
const CHUNK: usize = 1 << 16;
/// The same for the slow per-grasp functions (minimal friction, quality): tens of ms.
const SLOW_CHUNK: usize = 1 << 10;
/// The same for spatial grasps (a few microseconds each): about 25 ms on one thread, in
/// eight slices for the threads.
const SPATIAL_CHUNK: usize = 1 << 13;
/// Circular cones take milliseconds a grasp (a search of pyramids): fewer between checks.
const CIRCULAR_CHUNK: usize = 256;
/// Grasps a thread takes at a time.
const SLICE: usize = 1024;

/// The batch of `contacts` (shape `(n, d, 4)`) with `mu` of shape `(1 or n, 1 or d)`,
/// in the library's layout of raw values; without `mu`, a batch whose coefficients are
/// never read (one shared zero), for functions that take the contacts only.
fn batch<'a>(
    contacts: &'a PyReadonlyArray3<'_, f64>,
    mu: Option<&'a PyReadonlyArray2<'_, f64>>,
) -> PyResult<ValueBatch<'a>> {
    let shape = contacts.shape();
    if shape[2] != 4 {
        return Err(PyValueError::new_err(
            "contacts: the last axis must hold x, y, nx, ny",
        ));
    }
    let slice = contacts
        .as_slice()
        .map_err(|_| PyValueError::new_err("contacts: a C-contiguous float64 array is required"))?;
    let (n, d) = (shape[0], shape[1]);
    let shared = FrictionLayout {
        per_grasp: false,
        per_contact: false,
    };
    let (mu, layout) = match mu {
        None => (&[0.0][..], shared),
        Some(mu) => {
            let s = mu.shape();
            let ok = (s[0] == 1 || s[0] == n) && (s[1] == 1 || s[1] == d);
            let m = mu.as_slice().map_err(|_| {
                PyValueError::new_err("mu: a C-contiguous float64 array is required")
            })?;
            if !ok {
                return Err(PyValueError::new_err(format!(
                    "mu: shape {s:?} does not fit {n} grasps of {d} contacts"
                )));
            }
            let layout = FrictionLayout {
                per_grasp: s[0] == n && n != 1,
                per_contact: s[1] == d && d != 1,
            };
            (m, layout)
        }
    };
    ValueBatch::new(slice, d, mu, layout).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The Python error for a failure: the message, the flat index, the 0-based contact and
/// the field (`px`, `py`, `nx`, `ny`, `mu`, or `normal` for a zero normal).
fn invalid(InvalidGrasp { index, error: e }: InvalidGrasp) -> PyErr {
    let contact = e.contact().map(|c| c - 1);
    let field = match (&e, e.location()) {
        (_, Some(at)) => Some(at.field.name()),
        (InputError::ZeroNormal { .. }, None) => Some("normal"),
        _ => None,
    };
    NativeInvalidGrasp::new_err((e.to_string(), Some(index), contact, field))
}

/// An error a batch's worker returns: turned into the Python exception on the caller's
/// thread.
trait BatchError: Send {
    fn into_py(self) -> PyErr;
}

impl BatchError for InvalidGrasp {
    fn into_py(self) -> PyErr {
        invalid(self)
    }
}

/// The spatial grasp of a batch that is not valid: its index and the library's error.
struct InvalidSpatialGrasp {
    index: usize,
    error: SpatialInputError,
}

impl BatchError for InvalidSpatialGrasp {
    /// The message, the flat index, the 0-based contact and the field (`p`, `n`, `mu`,
    /// `tangents`, `sides`, `torsion`).
    fn into_py(self) -> PyErr {
        let e = self.error;
        NativeInvalidGrasp::new_err((
            e.to_string(),
            Some(self.index),
            e.contact().map(|c| c - 1),
            Some(e.field().name()),
        ))
    }
}

/// Runs `fill` over the batch's grasps in chunks of `chunk`, each with the GIL released
/// and split into slices on the threads (all cores for `None`, a pool of `threads`
/// otherwise, none for one), checking for Ctrl-C between chunks; the first invalid grasp
/// (lowest index) is the error.
fn run_batch<T, E, F>(
    py: Python<'_>,
    n: usize,
    threads: Option<usize>,
    chunk: usize,
    fill: F,
) -> PyResult<Vec<T>>
where
    T: Send + Clone + Default,
    E: BatchError,
    F: Fn(usize, &mut [T]) -> Result<(), E> + Sync,
{
    let pool = match threads {
        Some(0) => return Err(PyValueError::new_err("threads: must be at least 1")),
        Some(t) if t > 1 => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .map_err(|e| PyValueError::new_err(format!("threads: {e}")))?,
        ),
        _ => None,
    };
    let one_thread = threads == Some(1);
    let mut out = vec![T::default(); n];
    for (k, part) in out.chunks_mut(chunk).enumerate() {
        let start = k * chunk;
        let result = py.detach(|| {
            let run = |chunk: &mut [T]| -> Result<(), E> {
                if one_thread {
                    return fill(start, chunk);
                }
                // Slices of at most SLICE grasps, and at least four a thread: a chunk of
                // slow grasps (SLOW_CHUNK, CIRCULAR_CHUNK) would otherwise be one slice,
                // on one thread.
                let slice = chunk
                    .len()
                    .div_ceil(4 * rayon::current_num_threads())
                    .clamp(1, SLICE);
                let results: Vec<Result<(), E>> = chunk
                    .par_chunks_mut(slice)
                    .enumerate()
                    .map(|(j, part)| fill(start + j * slice, part))
                    .collect();
                results.into_iter().collect()
            };
            match &pool {
                Some(pool) => pool.install(|| run(part)),
                None => run(part),
            }
        });
        result.map_err(E::into_py)?;
        py.check_signals()?;
    }
    Ok(out)
}

/// Verdicts of `n` grasps, `contacts` of shape `(n, d, 4)` and `mu` of shape `(1 or n, 1
/// or d)`.
#[pyfunction]
#[pyo3(signature = (contacts, mu, threads=None))]
fn is_force_closure<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let b = batch(&contacts, Some(&mu))?;
    let out = run_batch(py, b.len(), threads, CHUNK, |start, out: &mut [bool]| {
        b.is_force_closure_into(start, out)
    })?;
    Ok(out.into_pyarray(py))
}

/// For `bench/python/bench.py`: the Rust batch API's time a grasp, in ns, on the batch's
/// grasps built beforehand (as `forceclosure bench` times it: `batch::is_force_closure_all`
/// on one thread, `batch::par_is_force_closure_all` on all cores), so that the package
/// and its baseline run in alternating rounds of one process. Not part of the API.
#[pyfunction]
#[pyo3(signature = (contacts, mu, threads=None))]
fn _rust_batch_ns(
    py: Python<'_>,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: PyReadonlyArray2<'_, f64>,
    threads: Option<usize>,
) -> PyResult<f64> {
    let b = batch(&contacts, Some(&mu))?;
    let grasps: Vec<[FrictionCone; 3]> = (0..b.len())
        .map(|i| {
            let cones: Vec<FrictionCone> = b.cones(i).map_err(invalid)?;
            <[FrictionCone; 3]>::try_from(cones)
                .map_err(|_| PyValueError::new_err("three contacts a grasp"))
        })
        .collect::<PyResult<_>>()?;
    let ns = py.detach(|| {
        let t = std::time::Instant::now();
        let v = if threads == Some(1) {
            forceclosure::batch::is_force_closure_all(std::hint::black_box(&grasps))
        } else {
            forceclosure::batch::par_is_force_closure_all(std::hint::black_box(&grasps))
        };
        std::hint::black_box(v);
        t.elapsed().as_secs_f64() * 1e9 / grasps.len().max(1) as f64
    });
    Ok(ns)
}

/// A `(1 or n, 1 or d)` array of per-grasp, per-contact values, broadcast.
struct PerContact<'a> {
    values: &'a [f64],
    rows: usize,
    cols: usize,
}

impl<'a> PerContact<'a> {
    fn new(a: &'a PyReadonlyArray2<'_, f64>, n: usize, d: usize, what: &str) -> PyResult<Self> {
        let s = a.shape();
        if !((s[0] == 1 || s[0] == n) && (s[1] == 1 || s[1] == d)) {
            return Err(PyValueError::new_err(format!(
                "{what}: shape {s:?} does not fit {n} grasps of {d} contacts"
            )));
        }
        let values = a.as_slice().map_err(|_| {
            PyValueError::new_err(format!("{what}: a C-contiguous float64 array is required"))
        })?;
        Ok(PerContact {
            values,
            rows: s[0],
            cols: s[1],
        })
    }

    fn get(&self, grasp: usize, contact: usize) -> f64 {
        let i = if self.rows == 1 { 0 } else { grasp };
        let j = if self.cols == 1 { 0 } else { contact };
        self.values[i * self.cols + j]
    }
}

/// The spatial grasps of a batch: `contacts` `(n, d, 6)` (x, y, z, nx, ny, nz), `mu` and
/// `torsion` `(1 or n, 1 or d)`, pyramids of `sides` sides or the given `tangents`
/// `(n, d, k, 3)`.
struct SpatialBatch<'a> {
    contacts: &'a [f64],
    n: usize,
    d: usize,
    mu: PerContact<'a>,
    torsion: PerContact<'a>,
    sides: usize,
    tangents: Option<(&'a [f64], usize)>,
}

impl<'a> SpatialBatch<'a> {
    fn new(
        contacts: &'a PyReadonlyArray3<'_, f64>,
        mu: &'a PyReadonlyArray2<'_, f64>,
        torsion: &'a PyReadonlyArray2<'_, f64>,
        sides: usize,
        tangents: Option<&'a PyReadonlyArray4<'_, f64>>,
    ) -> PyResult<Self> {
        let shape = contacts.shape();
        if shape[2] != 6 {
            return Err(PyValueError::new_err(
                "contacts: the last axis must hold x, y, z, nx, ny, nz",
            ));
        }
        let (n, d) = (shape[0], shape[1]);
        let slice = contacts.as_slice().map_err(|_| {
            PyValueError::new_err("contacts: a C-contiguous float64 array is required")
        })?;
        let tangents = match tangents {
            None => None,
            Some(t) => {
                let s = t.shape();
                if s[0] != n || s[1] != d || s[3] != 3 {
                    return Err(PyValueError::new_err(format!(
                        "tangents: shape {s:?} does not fit {n} grasps of {d} contacts (expected ({n}, {d}, k, 3))"
                    )));
                }
                let v = t.as_slice().map_err(|_| {
                    PyValueError::new_err("tangents: a C-contiguous float64 array is required")
                })?;
                Some((v, s[2]))
            }
        };
        Ok(SpatialBatch {
            contacts: slice,
            n,
            d,
            mu: PerContact::new(mu, n, d, "mu")?,
            torsion: PerContact::new(torsion, n, d, "torsion")?,
            sides,
            tangents,
        })
    }

    /// Contact `j` of grasp `i`: its point and normal.
    fn point_normal(&self, i: usize, j: usize) -> ([f64; 3], [f64; 3]) {
        let start = (i * self.d + j) * 6;
        let v = &self.contacts[start..start + 6];
        ([v[0], v[1], v[2]], [v[3], v[4], v[5]])
    }

    /// Grasp `i`'s contacts as circular cones (`sides` and tangents unused), validated by
    /// the library.
    fn circular_grasp(&self, i: usize) -> Result<Vec<CoulombContact>, InvalidSpatialGrasp> {
        (0..self.d)
            .map(|j| {
                let (p, n) = self.point_normal(i, j);
                CoulombContact::new(p, n, self.mu.get(i, j))
                    .and_then(|c| c.with_torsion(self.torsion.get(i, j)))
                    .map_err(|e| InvalidSpatialGrasp {
                        index: i,
                        error: e.for_contact(j + 1),
                    })
            })
            .collect()
    }

    /// Grasp `i`'s contacts, validated by the library.
    fn grasp(&self, i: usize) -> Result<Vec<SpatialContact>, InvalidSpatialGrasp> {
        let d = self.d;
        let mut out = Vec::with_capacity(d);
        for j in 0..d {
            let (p, n) = self.point_normal(i, j);
            let mu = self.mu.get(i, j);
            let contact = match self.tangents {
                None => SpatialContact::with_sides(p, n, mu, self.sides),
                Some((t, k)) => {
                    let start = (i * d + j) * k * 3;
                    let ts = t[start..start + 3 * k]
                        .chunks_exact(3)
                        .map(|c| [c[0], c[1], c[2]])
                        .collect();
                    SpatialContact::pyramid(p, n, mu, ts)
                }
            };
            let g = self.torsion.get(i, j);
            let contact = contact.and_then(|c| if g == 0.0 { Ok(c) } else { c.with_torsion(g) });
            out.push(contact.map_err(|e| InvalidSpatialGrasp {
                index: i,
                error: e.for_contact(j + 1),
            })?);
        }
        Ok(out)
    }

    /// `f` of each pyramid grasp ([`SpatialBatch::grasp`]), in order, on the batch's
    /// threads with the GIL released; the first invalid grasp's error.
    fn each<T: Send + Clone + Default>(
        &self,
        py: Python<'_>,
        threads: Option<usize>,
        chunk: usize,
        f: impl Fn(&[SpatialContact]) -> T + Sync,
    ) -> PyResult<Vec<T>> {
        run_batch(py, self.n, threads, chunk, |start, out: &mut [T]| {
            for (k, slot) in out.iter_mut().enumerate() {
                *slot = f(&self.grasp(start + k)?);
            }
            Ok::<(), InvalidSpatialGrasp>(())
        })
    }

    /// [`SpatialBatch::each`] on the grasps as circular cones ([`SpatialBatch::circular_grasp`]).
    fn each_circular<T: Send + Clone + Default>(
        &self,
        py: Python<'_>,
        threads: Option<usize>,
        f: impl Fn(&[CoulombContact]) -> T + Sync,
    ) -> PyResult<Vec<T>> {
        run_batch(
            py,
            self.n,
            threads,
            CIRCULAR_CHUNK,
            |start, out: &mut [T]| {
                for (k, slot) in out.iter_mut().enumerate() {
                    *slot = f(&self.circular_grasp(start + k)?);
                }
                Ok::<(), InvalidSpatialGrasp>(())
            },
        )
    }
}

/// Verdicts of `n` spatial grasps (`forceclosure::spatial::is_force_closure`), from
/// `contacts` `(n, d, 6)`, `mu` and `torsion` `(1 or n, 1 or d)`, `sides` or `tangents`
/// `(n, d, k, 3)`.
#[pyfunction]
#[pyo3(signature = (contacts, mu, torsion, sides, tangents=None, threads=None))]
fn spatial_is_force_closure<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    torsion: PyReadonlyArray2<'py, f64>,
    sides: usize,
    tangents: Option<PyReadonlyArray4<'py, f64>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let b = SpatialBatch::new(&contacts, &mu, &torsion, sides, tangents.as_ref())?;
    let out = b.each(
        py,
        threads,
        SPATIAL_CHUNK,
        forceclosure::spatial::is_force_closure,
    )?;
    Ok(out.into_pyarray(py))
}

/// Spatial quality of `n` grasps (`forceclosure::spatial::quality::quality`, default
/// frame): the L1 epsilon, the L-infinity epsilon and the L1 hull's volume, as three
/// arrays. Arguments as
/// `spatial_is_force_closure`.
#[pyfunction]
#[pyo3(signature = (contacts, mu, torsion, sides, tangents=None, threads=None))]
#[allow(clippy::type_complexity)]
fn spatial_quality_batch<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    torsion: PyReadonlyArray2<'py, f64>,
    sides: usize,
    tangents: Option<PyReadonlyArray4<'py, f64>>,
    threads: Option<usize>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    use forceclosure::spatial::quality::{quality, SpatialQualityFrame};
    let b = SpatialBatch::new(&contacts, &mu, &torsion, sides, tangents.as_ref())?;
    let frame = SpatialQualityFrame::default();
    let out = b.each(py, threads, SLOW_CHUNK, |g| {
        let q = quality(g, &frame);
        (q.epsilon_l1, q.epsilon_linf, q.l1_volume)
    })?;
    let column = |f: fn(&(f64, f64, f64)) -> f64| out.iter().map(f).collect::<Vec<f64>>();
    Ok((
        column(|q| q.0).into_pyarray(py),
        column(|q| q.1).into_pyarray(py),
        column(|q| q.2).into_pyarray(py),
    ))
}

/// The spatial L1 epsilon alone of `n` grasps (`forceclosure::spatial::quality::
/// epsilon_l1`, default frame, as `check --quality=epsilon-l1`): the hull grown towards
/// the origin only, about 20 times cheaper than the three measures. Arguments as
/// `spatial_is_force_closure`.
#[pyfunction]
#[pyo3(signature = (contacts, mu, torsion, sides, tangents=None, threads=None))]
fn spatial_epsilon_l1_batch<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    torsion: PyReadonlyArray2<'py, f64>,
    sides: usize,
    tangents: Option<PyReadonlyArray4<'py, f64>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    use forceclosure::spatial::quality::{epsilon_l1, SpatialQualityFrame};
    let b = SpatialBatch::new(&contacts, &mu, &torsion, sides, tangents.as_ref())?;
    let frame = SpatialQualityFrame::default();
    let out = b.each(py, threads, SLOW_CHUNK, |g| epsilon_l1(g, &frame))?;
    Ok(out.into_pyarray(py))
}

/// Minimal friction of `n` spatial grasps (`forceclosure::spatial::minimal_friction`, as
/// `check --min-mu`): arrays as `min_friction_batch`. Arguments as
/// `spatial_is_force_closure` (the coefficients only say which question: equal, the
/// shared `mu*`; different, the scale).
#[pyfunction]
#[pyo3(signature = (contacts, mu, torsion, sides, tangents=None, threads=None))]
fn spatial_min_friction_batch<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    torsion: PyReadonlyArray2<'py, f64>,
    sides: usize,
    tangents: Option<PyReadonlyArray4<'py, f64>>,
    threads: Option<usize>,
) -> PyResult<FrictionArrays<'py>> {
    let b = SpatialBatch::new(&contacts, &mu, &torsion, sides, tangents.as_ref())?;
    let out = b.each(py, threads, SLOW_CHUNK, |g| {
        let (question, m) = forceclosure::spatial::minimal_friction(g);
        friction_row(question, m)
    })?;
    Ok(friction_arrays(py, &out))
}

/// Verdicts of `n` spatial grasps on true circular cones
/// (`forceclosure::spatial::coulomb::decide`): `1` force closure, `0` not, `-1` undecided
/// (no certificate either way: a grasp at its critical friction). `contacts` `(n, d, 6)`,
/// `mu` and `torsion` `(1 or n, 1 or d)`.
#[pyfunction]
#[pyo3(signature = (contacts, mu, torsion, threads=None))]
fn spatial_circular_force_closure<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    torsion: PyReadonlyArray2<'py, f64>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    // Circles have no sides: any valid count, unused by `circular_grasp`.
    let b = SpatialBatch::new(&contacts, &mu, &torsion, 3, None)?;
    let out =
        b.each_circular(
            py,
            threads,
            |g| match forceclosure::spatial::coulomb::is_force_closure(g) {
                Some(true) => 1i8,
                Some(false) => 0,
                None => -1,
            },
        )?;
    Ok(out.into_pyarray(py))
}

/// The minimal friction shared by every contact on circular cones
/// (`forceclosure::spatial::coulomb::minimal_friction`) of `n` grasps, as `check
/// --circular --min-mu --mu-bits bits`: `(lower, upper, outcome)`, outcome `0` an
/// interval of width at most `2^-bits` (not force closure at `lower`, force closure at
/// `upper`, both certified), `1` force closure without friction (`upper` 0), `2` no
/// finite friction suffices (certified), `3` not certified (both ends NaN for 2 and 3).
/// `mu` only passes validation: the friction is the unknown.
#[pyfunction]
#[pyo3(signature = (contacts, mu, torsion, bits, threads=None))]
#[allow(clippy::type_complexity)]
fn spatial_circular_min_friction<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    torsion: PyReadonlyArray2<'py, f64>,
    bits: u32,
    threads: Option<usize>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<u8>>,
)> {
    use forceclosure::spatial::coulomb::{minimal_friction, CoulombFriction};
    if !(1..=40).contains(&bits) {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "bits: {bits} is not a whole number from 1 to 40"
        )));
    }
    let b = SpatialBatch::new(&contacts, &mu, &torsion, 3, None)?;
    let out = b.each_circular(py, threads, |g| match minimal_friction(g, bits) {
        CoulombFriction::Interval { lower, upper, .. } => (lower, upper, 0u8),
        CoulombFriction::Frictionless(_) => (f64::NAN, 0.0, 1),
        CoulombFriction::NoFrictionSuffices(_) => (f64::NAN, f64::NAN, 2),
        _ => (f64::NAN, f64::NAN, 3),
    })?;
    let lower: Vec<f64> = out.iter().map(|o| o.0).collect();
    let upper: Vec<f64> = out.iter().map(|o| o.1).collect();
    let outcome: Vec<u8> = out.iter().map(|o| o.2).collect();
    Ok((
        lower.into_pyarray(py),
        upper.into_pyarray(py),
        outcome.into_pyarray(py),
    ))
}

/// For `bench/python/bench.py`: the Rust spatial batch API's time a grasp, in ns, on the
/// batch's grasps built beforehand (`spatial::is_force_closure_all` on one thread,
/// `spatial::par_is_force_closure_all` on all cores). Not part of the API.
#[pyfunction]
#[pyo3(signature = (contacts, mu, torsion, sides, threads=None))]
fn _rust_spatial_batch_ns(
    py: Python<'_>,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: PyReadonlyArray2<'_, f64>,
    torsion: PyReadonlyArray2<'_, f64>,
    sides: usize,
    threads: Option<usize>,
) -> PyResult<f64> {
    let b = SpatialBatch::new(&contacts, &mu, &torsion, sides, None)?;
    let grasps: Vec<Vec<SpatialContact>> = (0..b.n)
        .map(|i| b.grasp(i))
        .collect::<Result<_, _>>()
        .map_err(BatchError::into_py)?;
    let ns = py.detach(|| {
        let t = std::time::Instant::now();
        let v = if threads == Some(1) {
            forceclosure::spatial::is_force_closure_all(std::hint::black_box(&grasps))
        } else {
            forceclosure::spatial::par_is_force_closure_all(std::hint::black_box(&grasps))
        };
        std::hint::black_box(v);
        t.elapsed().as_secs_f64() * 1e9 / grasps.len().max(1) as f64
    });
    Ok(ns)
}

/// The certified minimal friction of each grasp: `(lower, upper, outcome, scale)`,
/// outcome 0 a bracket `(lower, upper]`, 1 frictionless (`upper = 0`), 2 no finite value
/// (it, or the largest coefficient's product `lambda mu_i`, would exceed the largest
/// `f64`), 3 no finite value (half-plane cones leave a wrench unresisted); `lower`,
/// `upper` NaN where there is none. The question is the library's rule
/// (`forceclosure::friction::minimal_friction`): without `mu`, or with coefficients all
/// equal, the shared `mu*` (`scale` false); with coefficients that differ, the scale
/// `lambda*` of those (`scale` true).
#[pyfunction]
#[pyo3(signature = (contacts, mu=None, threads=None))]
#[allow(clippy::type_complexity)]
fn min_friction_batch<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: Option<PyReadonlyArray2<'py, f64>>,
    threads: Option<usize>,
) -> PyResult<FrictionArrays<'py>> {
    let b = batch(&contacts, mu.as_ref())?;
    let given = mu.is_some();
    let out = run_batch(
        py,
        b.len(),
        threads,
        SLOW_CHUNK,
        |start, out: &mut [FrictionRow]| {
            for (k, slot) in out.iter_mut().enumerate() {
                let i = start + k;
                let (question, m) = if given {
                    let cones: Vec<FrictionCone> = b.cones(i)?;
                    minimal_friction(&cones)
                } else {
                    (FrictionQuestion::SharedMu, min_friction(&b.contacts(i)?))
                };
                *slot = friction_row(question, m);
            }
            Ok::<(), InvalidGrasp>(())
        },
    )?;
    Ok(friction_arrays(py, &out))
}

/// One answer of the minimal friction as the Python side reads it: `lower`, `upper`, the
/// outcome's code (0 bracket, 1 frictionless, 2 beyond `f64`, 3 no friction suffices) and
/// whether the question is the scale.
type FrictionRow = (f64, f64, u8, bool);

fn friction_row(question: FrictionQuestion, m: MinFriction) -> FrictionRow {
    let scale = question == FrictionQuestion::ScaleOfEachContactsMu;
    let (lower, upper, code) = match m {
        MinFriction::Bracket { lower, upper } => (lower, upper, 0),
        MinFriction::Frictionless => (f64::NAN, 0.0, 1),
        MinFriction::Never(
            NoFrictionSuffices::BeyondF64 | NoFrictionSuffices::ScaleBeyondF64 { .. },
        ) => (f64::NAN, f64::NAN, 2),
        MinFriction::Never(_) => (f64::NAN, f64::NAN, 3),
        _ => (f64::NAN, f64::NAN, 255),
    };
    (lower, upper, code, scale)
}

type FrictionArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<u8>>,
    Bound<'py, PyArray1<bool>>,
);

fn friction_arrays<'py>(py: Python<'py>, out: &[FrictionRow]) -> FrictionArrays<'py> {
    let lower: Vec<f64> = out.iter().map(|o| o.0).collect();
    let upper: Vec<f64> = out.iter().map(|o| o.1).collect();
    let outcome: Vec<u8> = out.iter().map(|o| o.2).collect();
    let scale: Vec<bool> = out.iter().map(|o| o.3).collect();
    (
        lower.into_pyarray(py),
        upper.into_pyarray(py),
        outcome.into_pyarray(py),
        scale.into_pyarray(py),
    )
}

/// Epsilon L1, epsilon Linf and the L1 volume of each grasp (the library's default frame).
#[pyfunction]
#[pyo3(signature = (contacts, mu, threads=None))]
#[allow(clippy::type_complexity)]
fn quality_batch<'py>(
    py: Python<'py>,
    contacts: PyReadonlyArray3<'py, f64>,
    mu: PyReadonlyArray2<'py, f64>,
    threads: Option<usize>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let b = batch(&contacts, Some(&mu))?;
    let out = run_batch(
        py,
        b.len(),
        threads,
        SLOW_CHUNK,
        |start, out: &mut [(f64, f64, f64)]| {
            for (k, slot) in out.iter_mut().enumerate() {
                let cones: Vec<FrictionCone> = b.cones(start + k)?;
                let q = quality(&cones, QualityFrame::default());
                *slot = (q.epsilon_l1, q.epsilon_linf, q.l1_volume);
            }
            Ok::<(), InvalidGrasp>(())
        },
    )?;
    let pick = |f: fn(&(f64, f64, f64)) -> f64| -> Vec<f64> { out.iter().map(f).collect() };
    Ok((
        pick(|q| q.0).into_pyarray(py),
        pick(|q| q.1).into_pyarray(py),
        pick(|q| q.2).into_pyarray(py),
    ))
}

/// One grasp's analysis as the JSON of `forceclosure explain --format json`, and the SVG
/// of `forceclosure plot`.
#[pyfunction]
fn analyze(
    contacts: PyReadonlyArray2<'_, f64>,
    mu: PyReadonlyArray1<'_, f64>,
) -> PyResult<(String, String)> {
    let values: Vec<[f64; 4]> = contacts
        .as_array()
        .rows()
        .into_iter()
        .map(|r| [r[0], r[1], r[2], r[3]])
        .collect();
    let mu: Vec<f64> = mu.as_array().iter().copied().collect();
    let cones: Vec<FrictionCone> = cones_from_values(&values, &mu)
        .map_err(|e| invalid(InvalidGrasp { index: 0, error: e }))?;
    let a = analyze_cones(&cones);
    let json = forceclosure_report::explain::json(None, &cones, &a).to_string();
    let svg = forceclosure_report::plot::figure(&cones, &a).to_string();
    Ok((json, svg))
}

fn polygon_of(vertices: &[[f64; 2]]) -> PyResult<Polygon> {
    Polygon::new(vertices).map_err(|e| NativeInvalidPolygon::new_err((e.to_string(),)))
}

fn frictions(mu: &[f64]) -> PyResult<Vec<Friction>> {
    mu.iter()
        .map(|&m| Friction::new(m).map_err(|e| PyValueError::new_err(format!("mu: {e}"))))
        .collect()
}

/// An outline made into the planner's polygon (`forceclosure::synthesis::Outline`): its
/// vertices, the outline's number of each, what was removed (in words), and the
/// orientation (`true`: counter-clockwise).
#[pyfunction]
#[pyo3(signature = (vertices, simplify=None))]
#[allow(clippy::type_complexity)]
fn outline(
    vertices: Vec<[f64; 2]>,
    simplify: Option<f64>,
) -> PyResult<(Vec<[f64; 2]>, Vec<usize>, Vec<String>, bool)> {
    let invalid =
        |e: forceclosure::synthesis::PolygonError| NativeInvalidPolygon::new_err((e.to_string(),));
    let mut outline = forceclosure::synthesis::Outline::new(&vertices).map_err(invalid)?;
    if let Some(tolerance) = simplify {
        outline = outline
            .simplified(tolerance)
            .map_err(|e| NativeInvalidPolygon::new_err((format!("simplify {tolerance}: {e}"),)))?;
    }
    let polygon = outline.polygon();
    let kept = polygon.vertices().iter().map(|p| [p.x, p.y]).collect();
    let changes = outline.changes().iter().map(ToString::to_string).collect();
    Ok((
        kept,
        outline.source_vertices().to_vec(),
        changes,
        polygon.is_counter_clockwise(),
    ))
}

/// One tuple's plan, as the JSON object of `forceclosure plan`.
#[pyfunction]
fn plan_edges(
    vertices: Vec<[f64; 2]>,
    edges: Vec<usize>,
    mu: Vec<f64>,
    bits: u32,
) -> PyResult<String> {
    let polygon = polygon_of(&vertices)?;
    let plan = plan_tuple(&polygon, &edges, &frictions(&mu)?, bits)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(forceclosure_report::plan::plan_json(&polygon, &plan).to_string())
}

/// Every tuple of `fingers` edges, ranked widest first, as a JSON array of `plan`'s
/// objects, or its first `top` rows (`plan_top`); the GIL released, on all cores or
/// `threads`.
#[pyfunction]
#[pyo3(signature = (vertices, fingers, mu, bits, threads=None, top=None))]
fn plan_all(
    py: Python<'_>,
    vertices: Vec<[f64; 2]>,
    fingers: usize,
    mu: Vec<f64>,
    bits: u32,
    threads: Option<usize>,
    top: Option<usize>,
) -> PyResult<String> {
    let polygon = polygon_of(&vertices)?;
    let friction = frictions(&mu)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| PyValueError::new_err(format!("threads: {e}")))?;
    let plans = py
        .detach(|| {
            pool.install(|| match top {
                Some(k) => plan_top(&polygon, fingers, &friction, bits, k),
                None => plan_polygon(&polygon, fingers, &friction, bits),
            })
        })
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let rows: Vec<serde_json::Value> = plans
        .iter()
        .map(|p| forceclosure_report::plan::plan_json(&polygon, p))
        .collect();
    Ok(serde_json::Value::Array(rows).to_string())
}

/// A finger gait as the JSON of `forceclosure gait` (`found`, `steps`, `grasps`, or
/// `reason`), and its storyboard's SVG when one was found; bad input raises `ValueError`.
/// The GIL is released during the search.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (vertices, mu, hold, start, goal, bits, tolerance, spare_finger, max_explored))]
fn gait(
    py: Python<'_>,
    vertices: Vec<[f64; 2]>,
    mu: f64,
    hold: usize,
    start: Vec<(usize, f64)>,
    goal: Vec<(usize, f64)>,
    bits: u32,
    tolerance: u32,
    spare_finger: bool,
    max_explored: usize,
) -> PyResult<(String, Option<String>)> {
    use forceclosure::synthesis::{plan_gait, FingerAt, GaitOptions};
    let polygon = polygon_of(&vertices)?;
    let friction = Friction::new(mu).map_err(|e| PyValueError::new_err(format!("mu: {e}")))?;
    let at = |v: &[(usize, f64)]| -> Vec<FingerAt> {
        v.iter().map(|&(edge, s)| FingerAt { edge, s }).collect()
    };
    let (start, goal) = (at(&start), at(&goal));
    let options = GaitOptions {
        tolerance,
        spare_finger,
        max_explored,
        ..GaitOptions::new(hold, bits)
    };
    let result = py.detach(|| plan_gait(&polygon, friction, options, &start, &goal));
    if let Err(e) = &result {
        if forceclosure_report::gait::reason_name(e).is_none() {
            return Err(PyValueError::new_err(e.to_string()));
        }
    }
    let json = forceclosure_report::gait::gait_json(&polygon, &result).to_string();
    let svg = result
        .as_ref()
        .ok()
        .map(|g| forceclosure_report::plot::gait_figure(&polygon, g, mu).to_string());
    Ok((json, svg))
}

/// The module `forceclosure._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(is_force_closure, m)?)?;
    m.add_function(wrap_pyfunction!(_rust_batch_ns, m)?)?;
    m.add_function(wrap_pyfunction!(spatial_is_force_closure, m)?)?;
    m.add_function(wrap_pyfunction!(spatial_circular_force_closure, m)?)?;
    m.add_function(wrap_pyfunction!(spatial_circular_min_friction, m)?)?;
    m.add_function(wrap_pyfunction!(spatial_quality_batch, m)?)?;
    m.add_function(wrap_pyfunction!(spatial_epsilon_l1_batch, m)?)?;
    m.add_function(wrap_pyfunction!(spatial_min_friction_batch, m)?)?;
    m.add_function(wrap_pyfunction!(_rust_spatial_batch_ns, m)?)?;
    m.add_function(wrap_pyfunction!(min_friction_batch, m)?)?;
    m.add_function(wrap_pyfunction!(quality_batch, m)?)?;
    m.add_function(wrap_pyfunction!(analyze, m)?)?;
    m.add_function(wrap_pyfunction!(outline, m)?)?;
    m.add_function(wrap_pyfunction!(plan_edges, m)?)?;
    m.add_function(wrap_pyfunction!(plan_all, m)?)?;
    m.add_function(wrap_pyfunction!(gait, m)?)?;
    m.add(
        "NativeInvalidGrasp",
        m.py().get_type::<NativeInvalidGrasp>(),
    )?;
    m.add(
        "NativeInvalidPolygon",
        m.py().get_type::<NativeInvalidPolygon>(),
    )?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
