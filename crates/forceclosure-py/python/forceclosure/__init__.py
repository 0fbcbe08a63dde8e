"""Exact planar force-closure tests on NumPy arrays.

Every decision is the Rust library ``forceclosure``'s: exact on the exact ``float64``
inputs (no tolerance anywhere), the GIL released, on all cores by default.

A grasp is an array of shape ``(d, 4)``: ``x, y, nx, ny`` per contact (point and inward
normal of any nonzero length). Batches have any leading shape ``(..., d, 4)``; ``mu`` is a
scalar, one value per grasp (shape ``(...)``) or one per contact (shape ``(..., d)``).

>>> import forceclosure
>>> triangle = [[0, -1, 0, 1], [1, 1, -1, -1], [-1, 1, 1, -1]]
>>> forceclosure.is_force_closure(triangle, 0.3)
True
>>> forceclosure.is_force_closure(triangle, 0.0)
False
"""

from __future__ import annotations

import json
from typing import Any, Callable, Dict, List, NamedTuple, Optional, Sequence, Tuple, TypeVar, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _native

__version__: str = _native.__version__

__all__ = [
    "InvalidGraspError",
    "InvalidPolygonError",
    "is_force_closure",
    "min_friction",
    "MinFriction",
    "quality",
    "Quality",
    "analyze",
    "Analysis",
    "Polygon",
    "plan",
    "plan_polygon",
    "gait",
    "Gait",
]


class InvalidGraspError(ValueError):
    """A grasp the library refuses, and where: ``index`` (the batch index, a tuple, or
    ``None`` for a single grasp and when the whole input is wrong), ``contact`` (0-based) and ``field`` (``"px"``,
    ``"py"``, ``"nx"``, ``"ny"``, ``"mu"``, or ``"contacts"`` / ``"mu"`` for a wrong shape
    or dtype) when known."""

    def __init__(
        self,
        message: str,
        index: Optional[Tuple[int, ...]] = None,
        contact: Optional[int] = None,
        field: Optional[str] = None,
    ) -> None:
        super().__init__(message)
        self.index = index
        self.contact = contact
        self.field = field


class InvalidPolygonError(ValueError):
    """A vertex list that is not a simple polygon; the message names the vertex or the
    edges."""


def _float64(a: ArrayLike, field: str) -> NDArray[np.float64]:
    """``a`` as float64, exactly: floats and integers that float64 holds exactly; bools,
    complex numbers, strings and objects refused."""
    try:
        arr = np.asarray(a)
    except (ValueError, TypeError) as e:
        raise InvalidGraspError(f"{field}: not a rectangular array of numbers ({e})", field=field) from None
    kind = arr.dtype.kind
    if kind == "f":
        # No copy for float64 already: contiguous input is then read where it lies.
        out = arr.astype(np.float64, copy=False)
        if arr.dtype.itemsize > 8:
            same = (out == arr) | (np.isnan(out) & np.isnan(arr))
            if not np.all(same):
                raise InvalidGraspError(
                    f"{field}: {arr.dtype} values that float64 does not hold exactly", field=field
                )
        return out
    if kind in "iu":
        out = arr.astype(np.float64)
        # float64 holds every integer up to 2^53; beyond, only some.
        big = np.abs(arr.astype(np.float64)) >= 2.0**53
        if np.any(big):
            back = out[big]
            exact = (back < 2.0**63) & (back.astype(arr.dtype) == arr[big])
            if not np.all(exact):
                raise InvalidGraspError(
                    f"{field}: integers that float64 does not hold exactly", field=field
                )
        return out
    raise InvalidGraspError(
        f"{field}: dtype {arr.dtype} is not a real number type (floats and integers only)",
        field=field,
    )


class _Prepared(NamedTuple):
    contacts: NDArray[np.float64]  # (n, d, 4), C-contiguous
    mu: Optional[NDArray[np.float64]]  # (1 or n, 1 or d), C-contiguous
    batch: Tuple[int, ...]


def _contacts(
    contacts: ArrayLike, holding: Tuple[str, ...]
) -> Tuple[NDArray[np.float64], Tuple[int, ...], int, int]:
    """``contacts`` of shape ``(..., d, len(holding))`` as a C-contiguous ``(n, d, k)``
    float64 array, with the batch shape, ``n`` and ``d``."""
    c = _float64(contacts, "contacts")
    k = len(holding)
    if c.ndim < 2 or c.shape[-1] != k:
        raise InvalidGraspError(
            f"contacts: expected shape (..., d, {k}) holding {', '.join(holding)} per contact,"
            f" got {c.shape}",
            field="contacts",
        )
    d = c.shape[-2]
    if d < 1:
        raise InvalidGraspError("contacts: a grasp needs at least one contact", field="contacts")
    batch = tuple(c.shape[:-2])
    n = int(np.prod(batch, dtype=np.int64)) if batch else 1
    return np.ascontiguousarray(c.reshape(n, d, k)), batch, n, d


def _per_contact(
    value: Any, batch: Tuple[int, ...], n: int, d: int, field: str
) -> NDArray[np.float64]:
    """A scalar, one value a grasp (shape ``batch``) or one a contact (``batch + (d,)``),
    as the native ``(1 or n, 1 or d)`` layout (anything else, ``None`` too, refused)."""
    m = _float64(value, field)
    if m.ndim == 0:
        m2 = m.reshape(1, 1)
    elif m.shape == batch:
        m2 = m.reshape(n, 1)
    elif m.shape == batch + (d,):
        m2 = m.reshape(n, d)
    else:
        raise InvalidGraspError(
            f"{field}: expected a scalar, shape {batch} (one per grasp) or {batch + (d,)} (one"
            f" per contact), got {m.shape}",
            field=field,
        )
    return np.ascontiguousarray(m2)


def _prepare(contacts: ArrayLike, mu: Optional[ArrayLike], with_mu: bool = True) -> _Prepared:
    flat, batch, n, d = _contacts(contacts, ("x", "y", "nx", "ny"))
    if not with_mu:
        return _Prepared(flat, None, batch)
    return _Prepared(flat, _per_contact(mu, batch, n, d, "mu"), batch)


def _raise_from(e: Exception, batch: Tuple[int, ...]) -> None:
    message, flat, contact, field = e.args
    index: Optional[Tuple[int, ...]] = None
    if flat is not None:
        # One grasp (no batch axes) has no index to give: None, not an empty tuple.
        index = tuple(int(i) for i in np.unravel_index(flat, batch)) if batch else None
    where = f"grasp {index}: " if index else ""
    raise InvalidGraspError(where + message, index, contact, field) from None


_R = TypeVar("_R")


def _native_call(batch: Tuple[int, ...], function: Callable[..., _R], *args: Any) -> _R:
    """``function(*args)``, a native batch function, with its invalid-grasp error raised as
    :class:`InvalidGraspError` naming the grasp's index in ``batch``: the one home of
    that translation for every front of the package."""
    try:
        return function(*args)
    except _native.NativeInvalidGrasp as e:
        _raise_from(e, batch)
        raise


def _shaped(batch: Tuple[int, ...], *arrays: Any) -> Tuple[Any, ...]:
    """Each flat array of a batch's results in the batch's shape, or, for one grasp (no
    batch axes), its one element as a Python scalar (``bool``, ``float``, ``str``)."""
    if not batch:
        return tuple(a[0].item() for a in arrays)
    return tuple(a.reshape(batch) for a in arrays)


def is_force_closure(
    contacts: ArrayLike, mu: ArrayLike, *, threads: Optional[int] = None
) -> Union[bool, NDArray[np.bool_]]:
    """Whether each grasp is force closure, exactly.

    ``contacts``: shape ``(..., d, 4)``; ``mu``: a scalar, shape ``(...)`` or ``(..., d)``.
    Returns a ``bool`` array of shape ``(...)``, or a Python ``bool`` for one grasp of shape
    ``(d, 4)``. ``threads``: all cores when ``None``.

    Raises :class:`InvalidGraspError` for a wrong shape or dtype, NaN, infinities, zero
    normals or a negative ``mu``, with the grasp's index.
    """
    p = _prepare(contacts, mu)
    assert p.mu is not None
    out = _native_call(p.batch, _native.is_force_closure, p.contacts, p.mu, threads)
    verdicts: Union[bool, NDArray[np.bool_]] = _shaped(p.batch, out)[0]
    return verdicts


class MinFriction(NamedTuple):
    """The certified minimal friction: force closure at ``upper``, not at ``lower``
    (adjacent float64 values) when ``outcome`` is ``"bracket"``; ``"frictionless"``
    (``upper`` 0, ``lower`` NaN): force closure without friction; ``"never_beyond_f64"``
    and ``"never_half_planes"``: no finite value suffices (it, or the largest
    coefficient's product ``lambda * mu_i``, would exceed the largest float64; even
    half-plane cones leave a wrench unresisted), both NaN. ``question``: ``"shared_mu"``
    when the numbers are the shared coefficient ``mu*``, ``"scale_of_each_contacts_mu"``
    when they are the scale ``lambda*`` of coefficients that differ. Arrays of the batch's
    shape, or scalars for one grasp."""

    lower: Any
    upper: Any
    outcome: Any
    question: Any


_OUTCOMES = np.array(["bracket", "frictionless", "never_beyond_f64", "never_half_planes"])
_QUESTIONS = np.array(["shared_mu", "scale_of_each_contacts_mu"])


def min_friction(
    contacts: ArrayLike, mu: Optional[ArrayLike] = None, *, threads: Optional[int] = None
) -> MinFriction:
    """The minimal friction of each grasp, certified: the same values as ``forceclosure
    check --min-mu``, bit for bit, and the same question, decided by the library's rule.

    Without ``mu``, or with coefficients all equal for a grasp (a scalar, one per grasp,
    or equal per contact), the smallest shared coefficient ``mu*``. With coefficients that
    differ (shape ``(..., d)``), the scale instead: the smallest ``lambda`` with force
    closure at ``lambda * mu_i`` (each product rounded to float64), as ``check --min-mu``
    answers it in ``mu_scale_lower`` and ``mu_scale_upper``.

    >>> import forceclosure as fc
    >>> squeeze = [[-1.0, 0.0, 1.0, 1.0], [1.0, 0.0, -1.0, -1.0]]
    >>> fc.min_friction(squeeze)
    MinFriction(lower=1.0, upper=1.0000000000000002, outcome='bracket', question='shared_mu')
    >>> fc.min_friction(squeeze, [0.3, 0.3]) == fc.min_friction(squeeze, 0.3) == fc.min_friction(squeeze)
    True
    >>> fc.min_friction(squeeze, [2.0, 4.0])
    MinFriction(lower=0.5, upper=0.5000000000000001, outcome='bracket', question='scale_of_each_contacts_mu')
    """
    if mu is None:
        p = _prepare(contacts, None, with_mu=False)
        native_mu = None
    else:
        p = _prepare(contacts, mu)
        native_mu = p.mu
    lower, upper, code, scale = _native_call(p.batch, _native.min_friction_batch, p.contacts, native_mu, threads)
    return MinFriction(*_shaped(p.batch, lower, upper, _OUTCOMES[code], _QUESTIONS[scale.astype(np.intp)]))


class Quality(NamedTuple):
    """The Ferrari-Canny epsilon measures (L1 and Linf) and the L1 volume, in the library's
    default frame (floating point, as documented there)."""

    epsilon_l1: Any
    epsilon_linf: Any
    l1_volume: Any


def quality(contacts: ArrayLike, mu: ArrayLike, *, threads: Optional[int] = None) -> Quality:
    """Quality measures of each grasp: arrays of the batch's shape (floats for one grasp)."""
    p = _prepare(contacts, mu)
    assert p.mu is not None
    return Quality(*_shaped(p.batch, *_native_call(p.batch, _native.quality_batch, p.contacts, p.mu, threads)))


class Analysis:
    """Why one grasp is, or is not, force closure, in the paper's terms: the fields of
    ``forceclosure explain --format json`` as attributes (``force_closure``, ``origin``,
    ``section_v``, ``method``, ``dual_points``, ``segments``, ``condition``, ``witness``),
    the whole of it as :meth:`as_dict`, and the figure of ``forceclosure plot`` (shown by
    Jupyter)."""

    def __init__(self, data: Dict[str, Any], svg: str) -> None:
        self._data = data
        self._svg = svg

    def __getattr__(self, name: str) -> Any:
        try:
            return self.__dict__["_data"][name]
        except KeyError:
            raise AttributeError(name) from None

    @property
    def force_closure(self) -> bool:
        return bool(self._data["force_closure"])

    def as_dict(self) -> Dict[str, Any]:
        return dict(self._data)

    @property
    def svg(self) -> str:
        return self._svg

    def _repr_svg_(self) -> str:
        return self._svg

    def __repr__(self) -> str:
        return f"Analysis(force_closure={self.force_closure}, condition={self._data.get('condition')!r})"


def analyze(contacts: ArrayLike, mu: ArrayLike) -> Analysis:
    """The analysis of one grasp (shape ``(d, 4)``; ``mu`` a scalar or one per contact)."""
    p = _prepare(contacts, mu)
    if p.batch:
        raise InvalidGraspError(
            f"contacts: analyze takes one grasp of shape (d, 4), got {np.shape(contacts)}",
            field="contacts",
        )
    assert p.mu is not None
    data, svg = _native_call(p.batch, _native.analyze, p.contacts[0], np.ascontiguousarray(p.mu[0]))
    return Analysis(json.loads(data), svg)


class Polygon:
    """A simple polygon (either orientation, convex or not), checked exactly; edge ``i``
    runs from vertex ``i`` to vertex ``i + 1``.

    ``vertices``: an ``(n, 2)`` array of numbers, an OpenCV contour as ``findContours``
    gives it (``(n, 1, 2)``), or a shapely ``Polygon`` (its exterior; holes are refused).
    Numbers convert exactly to float64. As drawing and GIS tools write outlines, a ring's
    closing vertex, repeated vertices and straight runs are removed: ``vertices`` holds
    the polygon planned on, ``source_vertices`` the given number of each of its vertices,
    and ``changes`` says what was removed. ``simplify``: a tolerance for Douglas-Peucker
    simplification first (no removed vertex farther than it from the result; the user's
    choice for traced contours), its removals among the ``changes``.

    >>> import forceclosure as fc
    >>> ring = [[0, 0], [2, 0], [4, 0], [4, 1], [0, 1], [0, 0]]
    >>> p = fc.Polygon(ring)
    >>> len(p), p.source_vertices
    (4, [0, 2, 3, 4])
    >>> p.changes[0]
    'vertex 5 closes the ring (it repeats vertex 0): dropped'
    """

    def __init__(self, vertices: Any, *, simplify: Optional[float] = None) -> None:
        exterior = getattr(vertices, "exterior", None)
        if exterior is not None:
            holes = list(getattr(vertices, "interiors", []))
            if holes:
                raise InvalidPolygonError(
                    f"vertices: the polygon has {len(holes)} hole(s); holes are not supported:"
                    " give the outer ring alone"
                )
            vertices = np.asarray(exterior.coords)[:, :2]
        v = np.asarray(vertices)
        if v.ndim == 3 and v.shape[1:] == (1, 2):
            v = v.reshape(-1, 2)  # OpenCV's contours
        if v.dtype.kind not in "fiu" or v.ndim != 2 or v.shape[1] != 2:
            raise InvalidPolygonError(
                "vertices: expected an (n, 2) or (n, 1, 2) array of numbers or a shapely"
                f" Polygon, got shape {v.shape} of {v.dtype}"
            )
        given = _float64(v, "vertices")
        try:
            kept, source, changes, ccw = _native.outline(
                given.tolist(), None if simplify is None else float(simplify)
            )
        except _native.NativeInvalidPolygon as e:
            raise InvalidPolygonError(e.args[0]) from None
        self.vertices: NDArray[np.float64] = np.array(kept, dtype=np.float64).reshape(-1, 2)
        self._list: List[List[float]] = self.vertices.tolist()
        self.source_vertices: List[int] = list(source)
        self.changes: List[str] = list(changes)
        self.counter_clockwise: bool = ccw

    def __len__(self) -> int:
        return len(self._list)

    def __repr__(self) -> str:
        return f"Polygon({self._list!r})"


def _mu_list(mu: Union[float, Sequence[float]]) -> List[float]:
    m = _float64(mu, "mu")
    return [float(x) for x in np.atleast_1d(m).ravel()]


def plan(
    polygon: Polygon, edges: Sequence[int], mu: Union[float, Sequence[float]], *, bits: int = 10
) -> Dict[str, Any]:
    """One tuple of edges: whether a force-closure grasp exists there (exact, a witness or
    the proof), the widest certified region on the grid ``m / 2**bits`` and its centre's
    quality, as the JSON object of ``forceclosure plan`` (keys ``edges``, ``possible``,
    ``proof``, ``witness``, ``icr`` {``lower``, ``upper``}, ``width``, ``points``,
    ``quality``)."""
    if not 1 <= bits <= 30:
        raise ValueError(f"bits: expected 1 to 30, got {bits}")
    out: Dict[str, Any] = json.loads(
        _native.plan_edges(polygon._list, [int(e) for e in edges], _mu_list(mu), bits)
    )
    return out


def plan_polygon(
    polygon: Polygon,
    fingers: int,
    mu: Union[float, Sequence[float]],
    *,
    bits: int = 10,
    threads: Optional[int] = None,
    top: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """Every tuple of ``fingers`` edges (repetition allowed), planned as :func:`plan` does,
    widest region first; the GIL released, on all cores or ``threads``. With ``top``, only
    the first ``top`` of those rows, the same rows, found without planning every tuple (a
    bound on each tuple's width, largest first: ``plan --top``), so a contour of a thousand
    edges answers in a moment."""
    if not 1 <= bits <= 30:
        raise ValueError(f"bits: expected 1 to 30, got {bits}")
    if fingers < 1:
        raise ValueError(f"fingers: expected at least 1, got {fingers}")
    if top is not None and top < 0:
        raise ValueError(f"top: expected a count of rows, got {top}")
    out: List[Dict[str, Any]] = json.loads(
        _native.plan_all(polygon._list, fingers, _mu_list(mu), bits, threads, top)
    )
    return out


class Gait(Dict[str, Any]):
    """A finger gait, the JSON object of ``forceclosure gait`` as a dict: ``found``; then
    ``steps`` (each ``{"step": "place" | "lift" | "slide", "finger", ..., "text"}``, the
    finger numbered from 1 and the step in words), ``grasps`` (per finger ``{"edge", "s",
    "point"}`` or ``None`` while free; the start first), ``explored`` and ``summary``; or ``reason`` (``"start_not_force_closure"``, ``"goal_not_force_closure"``,
    ``"start_not_certified"``, ``"goal_not_certified"``, ``"not_connected"``,
    ``"search_limit"``) and ``message``. Jupyter shows the storyboard."""

    svg: Optional[str]

    def _repr_svg_(self) -> Optional[str]:
        return self.svg


def gait(
    polygon: Polygon,
    mu: float,
    start: Sequence[Tuple[int, float]],
    goal: Sequence[Tuple[int, float]],
    *,
    hold: Optional[int] = None,
    bits: int = 4,
    tolerance: int = 0,
    spare_finger: bool = True,
    max_explored: int = 2_000_000,
) -> Gait:
    """The fewest steps (place the spare finger, lift one, or slide one along its edge)
    from the grasp ``start`` to ``goal``, each a list of ``(edge, s)`` with ``s`` on the
    grid ``m / 2**bits``, every grasp held on the way force closure everywhere within
    ``tolerance`` grid steps of its contacts (certified exactly). ``hold`` defaults to
    ``len(start)``. Bad input raises ``ValueError``; a gait that does not exist comes back
    with ``found`` false and the reason. The GIL is released during the search."""
    hold = len(start) if hold is None else hold

    def pairs(g: Sequence[Tuple[int, float]]) -> List[Tuple[int, float]]:
        return [(int(e), float(s)) for e, s in g]

    text, svg = _native.gait(
        polygon._list, float(mu), hold, pairs(start), pairs(goal),
        bits, tolerance, spare_finger, max_explored,
    )
    out = Gait(json.loads(text))
    out.svg = svg
    return out
