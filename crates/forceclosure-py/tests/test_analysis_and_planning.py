"""analyze and the planner equal the command's output for the same input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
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
    # Friction per finger, and a clockwise copy.
    per = fc.plan(shape, [0, 2, 4], [0.1, 0.3, 0.8], bits=8)
    assert per == json.loads(run(cli, "plan", str(L_SHAPE), "--mu", "0.1,0.3,0.8", "--bits", "8", "--edges", "0,2,4"))
    clockwise = fc.Polygon(np.array(vertices)[::-1])
    assert not clockwise.counter_clockwise
    assert fc.plan(clockwise, [4, 2, 0], 0.3, bits=8)["width"] == fc.plan(shape, [0, 2, 4], 0.3, bits=8)["width"]
