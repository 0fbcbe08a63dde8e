"""analyze and the planner equal the command's output for the same input."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, List, Tuple

import numpy as np
import pytest
from conftest import ROOT, run

import forceclosure as fc

L_SHAPE = ROOT / "examples" / "l-shape.json"
GRASP = [[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, -1.0, -1.0], [-1.0, 1.0, 1.0, -1.0]]


def _flags(contacts: list, mu: float) -> list:  # type: ignore[type-arg]
    out = ["--mu", repr(mu)]
    for c in contacts:
        out += ["--contact", ",".join(repr(float(x)) for x in c)]
    return out


def test_analyze_equals_explain_and_plot(cli: str, tmp_path: Path) -> None:
    cases = [
        (GRASP, 0.3),
        (GRASP, 0.0),
        ([[1.0, 0.0, -1.0, 0.0], [-1.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, -1.0]], 0.5),
        ([[0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0], [0.5, 1.0, 0.0, -1.0], [0.5, -1.0, 0.0, 1.0]], 0.2),
    ]
    for contacts, mu in cases:
        a = fc.analyze(contacts, mu)
        expected = json.loads(run(cli, "explain", *_flags(contacts, mu), "--json"))
        assert a.as_dict() == expected
        assert a.force_closure == expected["force_closure"] == fc.is_force_closure(contacts, mu)
        assert a.condition == expected["condition"]
        fig = tmp_path / "fig.svg"
        run(cli, "plot", *_flags(contacts, mu), "-o", str(fig))
        assert a._repr_svg_() == fig.read_text().strip() or a._repr_svg_() == fig.read_text()


def test_plan_equals_the_command(cli: str) -> None:
    vertices = json.loads(L_SHAPE.read_text())["vertices"]
    shape = fc.Polygon(vertices)
    assert len(shape) == 6 and shape.counter_clockwise
    for edges in ([0, 2, 4], [0, 0], [1, 4, 5], [0, 3]):
        ours = fc.plan(shape, edges, 0.3, bits=8)
        theirs = json.loads(
            run(cli, "plan", str(L_SHAPE), "--mu", "0.3", "--bits", "8", "--edges", ",".join(map(str, edges)))
        )
        assert ours == theirs
    ranked = fc.plan_polygon(shape, 3, 0.3, bits=6)
    theirs = [json.loads(line) for line in run(cli, "plan", str(L_SHAPE), "--mu", "0.3", "--bits", "6", "--rank").splitlines()]
    assert ranked == theirs
    assert fc.plan_polygon(shape, 3, 0.3, bits=6, threads=1) == ranked
    # The first rows without planning every tuple: the same rows as the ranking's, and
    # the command's `--top`.
    for k in (0, 1, 4, 60):
        top = fc.plan_polygon(shape, 3, 0.3, bits=6, top=k)
        assert top == ranked[:k]
    top_cli = run(cli, "plan", str(L_SHAPE), "--mu", "0.3", "--bits", "6", "--top", "4")
    assert [json.loads(line) for line in top_cli.splitlines()] == ranked[:4]
    with pytest.raises(ValueError, match="top"):
        fc.plan_polygon(shape, 3, 0.3, top=-1)
    # Friction per finger, and a clockwise copy.
    per = fc.plan(shape, [0, 2, 4], [0.1, 0.3, 0.8], bits=8)
    assert per == json.loads(run(cli, "plan", str(L_SHAPE), "--mu", "0.1,0.3,0.8", "--bits", "8", "--edges", "0,2,4"))
    clockwise = fc.Polygon(np.array(vertices)[::-1])
    assert not clockwise.counter_clockwise
    assert fc.plan(clockwise, [4, 2, 0], 0.3, bits=8)["width"] == fc.plan(shape, [0, 2, 4], 0.3, bits=8)["width"]


L_VERTICES = [[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]]


def _plans(p: fc.Polygon) -> List[Dict[str, Any]]:
    return [fc.plan(p, edges, 0.5, bits=6) for edges in ([0, 2, 4], [1, 3, 5], [0, 0, 3])]


def test_outlines_as_opencv_and_closed_rings_give_the_plan_of_the_polygon() -> None:
    expected = _plans(fc.Polygon(L_VERTICES))
    # findContours' layout: int32, shape (n, 1, 2).
    contour = np.array(L_VERTICES, dtype=np.int32).reshape(-1, 1, 2)
    assert _plans(fc.Polygon(contour)) == expected
    # A closed ring with a straight run along the bottom edge, as GIS tools write it.
    ring = [[0, 0], [2, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4], [0, 0]]
    p = fc.Polygon(ring)
    assert _plans(p) == expected
    assert p.source_vertices == [0, 2, 3, 4, 5, 6]
    assert p.changes == [
        "vertex 7 closes the ring (it repeats vertex 0): dropped",
        "vertex 1 lies on the straight edge between its neighbours: merged",
    ]
    assert fc.Polygon(L_VERTICES).changes == []


class _Ring:
    def __init__(self, coords: List[Tuple[float, float]]) -> None:
        self.coords = coords


class _ShapelyLike:
    """What the package reads of a shapely Polygon: ``exterior.coords`` and
    ``interiors`` (shapely itself in the test when it is installed)."""

    def __init__(
        self, exterior: List[Tuple[float, float]], interiors: List[List[Tuple[float, float]]]
    ) -> None:
        self.exterior = _Ring(exterior)
        self.interiors = [_Ring(r) for r in interiors]


def test_a_shapely_polygon_is_read_by_its_exterior_and_holes_are_refused() -> None:
    expected = _plans(fc.Polygon(L_VERTICES))
    closed = [(float(x), float(y)) for x, y in L_VERTICES + L_VERTICES[:1]]
    try:
        import shapely.geometry  # type: ignore[import-untyped]

        shape: object = shapely.geometry.Polygon(L_VERTICES)
        holed: object = shapely.geometry.Polygon(
            [[0, 0], [4, 0], [4, 4], [0, 4]], [[[1, 1], [2, 1], [2, 2]]]
        )
    except ImportError:
        shape = _ShapelyLike(closed, [])
        holed = _ShapelyLike(closed, [[(1.0, 1.0), (2.0, 1.0), (2.0, 2.0), (1.0, 1.0)]])
    assert _plans(fc.Polygon(shape)) == expected
    with pytest.raises(fc.InvalidPolygonError, match="1 hole"):
        fc.Polygon(holed)
    # Errors name the given vertex numbers, after a dropped repeat.
    with pytest.raises(fc.InvalidPolygonError, match="edges 0 and 3 intersect"):
        fc.Polygon([[0, 0], [0, 0], [1, 1], [1, 0], [0, 1], [0, 0]])


def test_simplify_plans_on_the_polygon_it_keeps() -> None:
    """``Polygon(..., simplify=tol)``: a traced square's wobble removed, the corners kept
    with their given numbers, the same plan as the corners' polygon; a bad tolerance is
    refused."""
    ring = []
    for a, b in (([0, 0], [4, 0]), ([4, 0], [4, 4]), ([4, 4], [0, 4]), ([0, 4], [0, 0])):
        for k in range(20):
            t = k / 20
            wobble = 0.01 if k % 2 else 0.0
            dx, dy = b[0] - a[0], b[1] - a[1]
            ring.append([a[0] + t * dx - wobble * dy / 4, a[1] + t * dy + wobble * dx / 4])
    p = fc.Polygon(ring, simplify=0.05)
    assert p.source_vertices == [0, 20, 40, 60]
    assert sum("removed" in c for c in p.changes) == 76
    corners = fc.Polygon([ring[i] for i in p.source_vertices])
    assert fc.plan_polygon(p, 3, 0.5, bits=5, top=3) == fc.plan_polygon(corners, 3, 0.5, bits=5, top=3)
    assert len(fc.Polygon(ring)) == 80
    with pytest.raises(fc.InvalidPolygonError, match="simplify -1: the simplification tolerance"):
        fc.Polygon(ring, simplify=-1.0)
