"""The Dask pipeline of examples/ on a real local cluster (two worker processes), on a
grasp file split into parts: its output equals `forceclosure check` row for row."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

from conftest import FIXTURES, PUBLIC, ROOT, check_columns

sys.path.insert(0, str(ROOT / "crates" / "forceclosure-py" / "examples"))

import dask_pipeline  # noqa: E402


def test_the_dask_pipeline_equals_check_row_for_row(cli: str, tmp_path: Path) -> None:
    sources = [FIXTURES] + ([PUBLIC] if PUBLIC.exists() else [])
    parts = tmp_path / "parts"
    parts.mkdir()
    rows = []
    header: list = []  # type: ignore[type-arg]
    for source in sources:
        with open(source, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            rows += list(reader)
    chunk = (len(rows) + 4) // 5
    for k in range(5):
        with open(parts / f"part-{k}.csv", "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(header)
            w.writerows(rows[k * chunk : (k + 1) * chunk])
    out = tmp_path / "out"
    partitions = dask_pipeline.run(str(parts / "*.csv"), str(out), workers=2)
    assert partitions >= 5
    ours = {}
    for path in sorted(out.glob("part-*.csv")):
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                ours[r["id"]] = r["force_closure"]
    expected = {}
    for source in sources:
        for i, r in check_columns(cli, source).items():
            expected[i] = r["force_closure"]
    assert len(ours) == len(rows) == len(expected)
    assert ours == expected
    assert {"true", "false", "error"} <= set(ours.values())
