"""The native part of forceclosure (Rust, pyo3): arrays already checked and flattened by
the package's Python layer."""

from typing import List, Optional, Tuple

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "NativeInvalidGrasp",
    "NativeInvalidPolygon",
    "_rust_batch_ns",
    "_rust_spatial_batch_ns",
    "analyze",
    "gait",
    "is_force_closure",
    "min_friction_batch",
    "outline",
    "plan_all",
    "plan_edges",
    "quality_batch",
    "spatial_circular_force_closure",
    "spatial_circular_min_friction",
    "spatial_epsilon_l1_batch",
    "spatial_is_force_closure",
    "spatial_min_friction_batch",
    "spatial_quality_batch",
    "__version__",
]
__version__: str

class NativeInvalidGrasp(ValueError): ...
class NativeInvalidPolygon(ValueError): ...

def is_force_closure(
    contacts: NDArray[np.float64], mu: NDArray[np.float64], threads: Optional[int] = None
) -> NDArray[np.bool_]: ...
def _rust_batch_ns(
    contacts: NDArray[np.float64], mu: NDArray[np.float64], threads: Optional[int] = None
) -> float: ...
def spatial_is_force_closure(
    contacts: NDArray[np.float64],
    mu: NDArray[np.float64],
    torsion: NDArray[np.float64],
    sides: int,
    tangents: Optional[NDArray[np.float64]] = None,
    threads: Optional[int] = None,
) -> NDArray[np.bool_]: ...
def spatial_circular_force_closure(
    contacts: NDArray[np.float64],
    mu: NDArray[np.float64],
    torsion: NDArray[np.float64],
    threads: Optional[int] = None,
) -> NDArray[np.int8]: ...
def spatial_circular_min_friction(
    contacts: NDArray[np.float64],
    mu: NDArray[np.float64],
    torsion: NDArray[np.float64],
    bits: int,
    threads: Optional[int] = None,
) -> Tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.uint8]]: ...
def spatial_quality_batch(
    contacts: NDArray[np.float64],
    mu: NDArray[np.float64],
    torsion: NDArray[np.float64],
    sides: int,
    tangents: Optional[NDArray[np.float64]] = None,
    threads: Optional[int] = None,
) -> Tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
def spatial_epsilon_l1_batch(
    contacts: NDArray[np.float64],
    mu: NDArray[np.float64],
    torsion: NDArray[np.float64],
    sides: int,
    tangents: Optional[NDArray[np.float64]] = None,
    threads: Optional[int] = None,
) -> NDArray[np.float64]: ...
def spatial_min_friction_batch(
    contacts: NDArray[np.float64],
    mu: NDArray[np.float64],
    torsion: NDArray[np.float64],
    sides: int,
    tangents: Optional[NDArray[np.float64]] = None,
    threads: Optional[int] = None,
) -> Tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.uint8], NDArray[np.bool_]]: ...
def _rust_spatial_batch_ns(
    contacts: NDArray[np.float64],
    mu: NDArray[np.float64],
    torsion: NDArray[np.float64],
    sides: int,
    threads: Optional[int] = None,
) -> float: ...
def min_friction_batch(
    contacts: NDArray[np.float64],
    mu: Optional[NDArray[np.float64]] = None,
    threads: Optional[int] = None,
) -> Tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.uint8], NDArray[np.bool_]]: ...
def quality_batch(
    contacts: NDArray[np.float64], mu: NDArray[np.float64], threads: Optional[int] = None
) -> Tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
def analyze(contacts: NDArray[np.float64], mu: NDArray[np.float64]) -> Tuple[str, str]: ...
def outline(
    vertices: List[List[float]], simplify: Optional[float] = None
) -> Tuple[List[List[float]], List[int], List[str], bool]: ...
def plan_edges(
    vertices: List[List[float]], edges: List[int], mu: List[float], bits: int
) -> str: ...
def plan_all(
    vertices: List[List[float]],
    fingers: int,
    mu: List[float],
    bits: int,
    threads: Optional[int] = None,
    top: Optional[int] = None,
) -> str: ...
def gait(
    vertices: List[List[float]],
    mu: float,
    hold: int,
    start: List[Tuple[int, float]],
    goal: List[Tuple[int, float]],
    bits: int,
    tolerance: int,
    spare_finger: bool,
    max_explored: int,
) -> Tuple[str, Optional[str]]: ...
