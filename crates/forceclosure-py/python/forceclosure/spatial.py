"""Spatial grasps: contacts in R^3 with friction pyramids and soft-finger torsion, force
closure in wrench space R^6, decided exactly by the Rust library
(``forceclosure::spatial``) with the GIL released.

>>> import numpy as np
>>> import forceclosure.spatial as fs
>>> squeeze = np.array([[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, -1]], dtype=float)
>>> bool(fs.is_force_closure(squeeze, 0.5, sides=4, torsion=0.1))
True
>>> bool(fs.is_force_closure(squeeze, 0.5, sides=4))
False
>>> q = fs.quality(squeeze, 0.5, sides=4, torsion=0.1)
>>> bool(q.epsilon_l1 > 0), float(fs.quality(squeeze, 0.5, sides=4).epsilon_l1)
(True, 0.0)
>>> offset = np.array([[0, 0, 0, 0, 0, 1], [0.5, 0, 1, 0, 0, -1]], dtype=float)
>>> fs.min_friction(offset, sides=4, torsion=0.1)
MinFriction(lower=0.5, upper=0.5000000000000001, outcome='bracket', question='shared_mu')
>>> [fs.is_force_closure_circular(offset, mu, torsion=0.1) for mu in (0.4, 0.5, 0.6)]
[False, None, True]
"""

from __future__ import annotations

from typing import NamedTuple, Optional, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import (
    _OUTCOMES,
    _QUESTIONS,
    InvalidGraspError,
    MinFriction,
    _contacts,
    _float64,
    _native,
    _native_call,
    _per_contact,
    _shaped,
)

__all__ = [
    "SpatialQuality",
    "epsilon_l1",
    "is_force_closure",
    "is_force_closure_circular",
    "min_friction",
    "min_friction_circular",
    "quality",
]


def _pyramids(
    contacts: ArrayLike,
    mu: ArrayLike,
    sides: int,
    tangents: Optional[ArrayLike],
    torsion: ArrayLike,
) -> Tuple[
    NDArray[np.float64],
    Tuple[int, ...],
    NDArray[np.float64],
    NDArray[np.float64],
    Optional[NDArray[np.float64]],
]:
    """The arrays the native pyramid batches take, checked: contacts, batch shape, mu,
    torsion, tangents."""
    flat, batch, n, d = _contacts(contacts, ("x", "y", "z", "nx", "ny", "nz"))
    m = _per_contact(mu, batch, n, d, "mu")
    g = _per_contact(torsion, batch, n, d, "torsion")
    if isinstance(sides, bool) or not isinstance(sides, (int, np.integer)) or sides < 0:
        raise InvalidGraspError(f"sides: expected a whole number, got {sides!r}", field="sides")
    t = None
    if tangents is not None:
        t = _float64(tangents, "tangents")
        if t.ndim < 2 or t.shape[-1] != 3:
            raise InvalidGraspError(
                f"tangents: expected shape (..., d, k, 3), got {t.shape}", field="tangents"
            )
        try:
            t = np.broadcast_to(t, batch + (d,) + t.shape[-2:])
        except ValueError:
            raise InvalidGraspError(
                f"tangents: shape {t.shape} does not fit contacts of shape {batch + (d, 6)}",
                field="tangents",
            ) from None
        t = np.ascontiguousarray(t.reshape(n, d, t.shape[-2], 3))
    return flat, batch, m, g, t


def is_force_closure(
    contacts: ArrayLike,
    mu: ArrayLike,
    *,
    sides: int = 8,
    tangents: Optional[ArrayLike] = None,
    torsion: ArrayLike = 0.0,
    threads: Optional[int] = None,
) -> Union[bool, NDArray[np.bool_]]:
    """Whether each spatial grasp is force closure, exactly.

    ``contacts``: shape ``(..., d, 6)``, each contact ``x, y, z, nx, ny, nz`` (the inward
    normal, any length). ``mu`` and ``torsion`` (a soft finger's ``g``; 0: a hard one): a
    scalar, shape ``(...)`` or ``(..., d)``. The pyramid of each contact has ``sides``
    rays ``n + mu t_j`` about the normal (the library's portable tangents, as
    ``forceclosure check`` computes them), or the given ``tangents`` of shape
    ``(..., d, k, 3)``. Returns a ``bool`` array of shape ``(...)``, or a Python ``bool``
    for one grasp of shape ``(d, 6)``. ``threads``: all cores when ``None``.

    Raises :class:`forceclosure.InvalidGraspError` for a wrong shape or dtype, NaN,
    infinities, a zero normal, a negative ``mu`` or ``torsion``, fewer than 3 sides, with
    the grasp's ``index``, the 0-based ``contact`` and the ``field`` (``"p"``, ``"n"``,
    ``"mu"``, ``"tangents"``, ``"sides"``, ``"torsion"``).
    """
    flat, batch, m, g, t = _pyramids(contacts, mu, sides, tangents, torsion)
    out = _native_call(batch, _native.spatial_is_force_closure, flat, m, g, int(sides), t, threads)
    verdicts: Union[bool, NDArray[np.bool_]] = _shaped(batch, out)[0]
    return verdicts


def is_force_closure_circular(
    contacts: ArrayLike,
    mu: ArrayLike,
    *,
    torsion: ArrayLike = 0.0,
    threads: Optional[int] = None,
) -> Union[Optional[bool], NDArray[np.int8]]:
    """Whether each spatial grasp is force closure with true circular friction cones
    ``|f_t| <= mu f_n`` (no pyramid), decided by exactly checked certificates
    (``forceclosure::spatial::coulomb``, as ``forceclosure check --circular``).

    ``contacts``: shape ``(..., d, 6)``, each contact ``x, y, z, nx, ny, nz``; ``mu`` and
    ``torsion``: a scalar, shape ``(...)`` or ``(..., d)``. Returns an ``int8`` array of
    shape ``(...)``: ``1`` force closure, ``0`` not, ``-1`` undecided (no certificate
    either way, as at exactly the critical friction: never guessed); for one grasp of
    shape ``(d, 6)``, ``True``, ``False`` or ``None``. Milliseconds a grasp (a search over
    pyramids), seconds near the critical friction. ``threads``: all cores when ``None``.

    Raises :class:`forceclosure.InvalidGraspError` as :func:`is_force_closure` does
    (fields ``"p"``, ``"n"``, ``"mu"``, ``"torsion"``).
    """
    flat, batch, n, d = _contacts(contacts, ("x", "y", "z", "nx", "ny", "nz"))
    m = _per_contact(mu, batch, n, d, "mu")
    g = _per_contact(torsion, batch, n, d, "torsion")
    out = _native_call(batch, _native.spatial_circular_force_closure, flat, m, g, threads)
    if not batch:
        return None if out[0] < 0 else bool(out[0])
    return out.reshape(batch)


_CIRCULAR_OUTCOMES = np.array(["interval", "frictionless", "never", "not_certified"])


def min_friction_circular(
    contacts: ArrayLike,
    *,
    torsion: ArrayLike = 0.0,
    bits: int = 20,
    threads: Optional[int] = None,
) -> MinFriction:
    """The minimal friction shared by every contact on true circular cones, certified
    (``forceclosure::spatial::coulomb::minimal_friction``, as ``forceclosure check
    --circular --min-mu --mu-bits bits``): not force closure at ``lower``, force closure
    at ``upper``, each end by an exactly checked certificate, ``upper - lower <=
    2**-bits`` (``bits`` from 1 to 40).

    ``contacts``: shape ``(..., d, 6)`` as :func:`is_force_closure_circular` (no ``mu``:
    it is the unknown); ``torsion`` a scalar, shape ``(...)`` or ``(..., d)``. Returns a
    :class:`forceclosure.MinFriction` whose ``outcome`` is ``"interval"``,
    ``"frictionless"`` (``upper`` 0, ``lower`` NaN), ``"never"`` (no finite friction
    suffices, certified; both NaN) or ``"not_certified"`` (both NaN), and whose
    ``question`` is ``"shared_mu"``. Milliseconds to seconds a grasp.

    Raises :class:`forceclosure.InvalidGraspError` as :func:`is_force_closure_circular`,
    and ``ValueError`` for ``bits`` out of range.
    """
    if isinstance(bits, bool) or not isinstance(bits, int) or not 1 <= bits <= 40:
        raise ValueError(f"bits: {bits!r} is not a whole number from 1 to 40")
    flat, batch, n, d = _contacts(contacts, ("x", "y", "z", "nx", "ny", "nz"))
    m = _per_contact(1.0, batch, n, d, "mu")
    g = _per_contact(torsion, batch, n, d, "torsion")
    lower, upper, code = _native_call(batch, _native.spatial_circular_min_friction, flat, m, g, bits, threads)
    outcome = _CIRCULAR_OUTCOMES[code]
    return MinFriction(*_shaped(batch, lower, upper, outcome, np.full(outcome.shape, "shared_mu")))


class SpatialQuality(NamedTuple):
    """The spatial quality measures, in the order of the planar :class:`forceclosure.Quality`:
    arrays of the batch's shape (floats for one grasp)."""

    epsilon_l1: Union[float, NDArray[np.float64]]
    epsilon_linf: Union[float, NDArray[np.float64]]
    l1_volume: Union[float, NDArray[np.float64]]


def quality(
    contacts: ArrayLike,
    mu: ArrayLike,
    *,
    sides: int = 8,
    tangents: Optional[ArrayLike] = None,
    torsion: ArrayLike = 0.0,
    threads: Optional[int] = None,
) -> SpatialQuality:
    """The Ferrari-Canny L1 and L-infinity epsilons in wrench space R^6 and the L1 hull's
    volume of each spatial grasp (``forceclosure::spatial::quality``, as ``forceclosure
    check --quality``): wrenches per unit normal force, moments about the contacts'
    centroid over the largest distance from it to a contact; the L1 hull of every
    wrench, the L-infinity Minkowski sum of each contact's ``conv{0, its wrenches}``;
    the epsilons exactly ``0`` when the grasp is not force closure (the exact test).
    Arguments and errors as :func:`is_force_closure`.
    """
    flat, batch, m, g, t = _pyramids(contacts, mu, sides, tangents, torsion)
    measures = _native_call(batch, _native.spatial_quality_batch, flat, m, g, int(sides), t, threads)
    return SpatialQuality(*_shaped(batch, *measures))


def epsilon_l1(
    contacts: ArrayLike,
    mu: ArrayLike,
    *,
    sides: int = 8,
    tangents: Optional[ArrayLike] = None,
    torsion: ArrayLike = 0.0,
    threads: Optional[int] = None,
) -> Union[float, NDArray[np.float64]]:
    """The L1 epsilon of :func:`quality` alone, bit for bit (``forceclosure::spatial::
    quality::epsilon_l1``, as ``forceclosure check --quality=epsilon-l1``): the hull of
    the wrenches grown towards the origin only, about 20 times cheaper than the three
    measures, for a data set's quality label. An array of the batch's shape (a float for
    one grasp); arguments and errors as :func:`is_force_closure`.

    >>> import forceclosure.spatial as fs
    >>> squeeze = [[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, -1]]
    >>> fs.epsilon_l1(squeeze, 0.5, sides=4, torsion=0.1) == fs.quality(squeeze, 0.5, sides=4, torsion=0.1).epsilon_l1
    True
    """
    flat, batch, m, g, t = _pyramids(contacts, mu, sides, tangents, torsion)
    l1 = _native_call(batch, _native.spatial_epsilon_l1_batch, flat, m, g, int(sides), t, threads)
    epsilons: Union[float, NDArray[np.float64]] = _shaped(batch, l1)[0]
    return epsilons


def min_friction(
    contacts: ArrayLike,
    mu: Optional[ArrayLike] = None,
    *,
    sides: int = 8,
    tangents: Optional[ArrayLike] = None,
    torsion: ArrayLike = 0.0,
    threads: Optional[int] = None,
) -> MinFriction:
    """The certified minimal friction of each spatial grasp with pyramids
    (``forceclosure::spatial::minimal_friction``, as ``forceclosure check --min-mu``, bit
    for bit): force closure at ``upper``, not at ``lower``, adjacent float64 values, each
    decided exactly; the outcomes and questions of :func:`forceclosure.min_friction`.

    Without ``mu``, or with coefficients equal for a grasp, the shared ``mu*``; with
    coefficients that differ per contact (shape ``(..., d)``), the smallest scale
    ``lambda`` of them. The pyramids' directions (``sides`` or ``tangents``) and
    ``torsion`` as :func:`is_force_closure`, whose errors it raises. Milliseconds a grasp
    typically; grasps whose critical friction the floating-point stage cannot approach
    (every normal through one point, ``mu*`` at the rounding level) take longer.
    """
    flat, batch, m, g, t = _pyramids(contacts, 1.0 if mu is None else mu, sides, tangents, torsion)
    lower, upper, code, scale = _native_call(batch, _native.spatial_min_friction_batch, flat, m, g, int(sides), t, threads)
    return MinFriction(*_shaped(batch, lower, upper, _OUTCOMES[code], _QUESTIONS[scale.astype(np.intp)]))
