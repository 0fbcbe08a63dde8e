"""The Dask and Ray pipelines of examples/ on real local clusters (two worker processes,
two CPUs), on a grasp file split into parts and on one file: their output equals
`forceclosure check` row for row."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

from conftest import FIXTURES, PUBLIC, ROOT, check_columns

sys.path.insert(0, str(ROOT / "crates" / "forceclosure-py" / "examples"))

import dask_pipeline  # noqa: E402
import ray_pipeline  # noqa: E402


def _rows(sources: list) -> tuple:  # type: ignore[type-arg]
    rows = []
    header: list = []  # type: ignore[type-arg]
    for source in sources:
        with open(source, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            rows += list(reader)
    return header, rows


def _expected(cli: str, sources: list) -> dict:  # type: ignore[type-arg]
    expected = {}
    for source in sources:
        for i, r in check_columns(cli, source).items():
            expected[i] = r["force_closure"]
    return expected


def _labels(paths: list) -> dict:  # type: ignore[type-arg]
    ours = {}
    for path in sorted(paths):
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                assert r["id"] not in ours, r["id"]
                ours[r["id"]] = r["force_closure"]
    return ours


def test_the_ray_pipeline_equals_check_row_for_row(cli: str, tmp_path: Path) -> None:
    sources = [FIXTURES] + ([PUBLIC] if PUBLIC.exists() else [])
    header, rows = _rows(sources)
    # Numeric-looking ids must stay text, as check writes them.
    rows.append(["7", *rows[0][1:]])
    source = tmp_path / "all.csv"
    with open(source, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
    out = tmp_path / "out"
    ray_pipeline.run(str(source), str(out), cpus=2)
    ours = _labels(list(out.glob("*.csv")))
    expected = _expected(cli, [source])
    assert len(ours) == len(rows) == len(expected)
    assert ours == expected
    assert {"true", "false", "error"} <= set(ours.values())


def test_the_dask_pipeline_equals_check_row_for_row(cli: str, tmp_path: Path) -> None:
    sources = [FIXTURES] + ([PUBLIC] if PUBLIC.exists() else [])
    parts = tmp_path / "parts"
    parts.mkdir()
    header, rows = _rows(sources)
    chunk = (len(rows) + 4) // 5
    for k in range(5):
        with open(parts / f"part-{k}.csv", "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(header)
            w.writerows(rows[k * chunk : (k + 1) * chunk])
    out = tmp_path / "out"
    partitions = dask_pipeline.run(str(parts / "*.csv"), str(out), workers=2)
    assert partitions >= 5
    ours = _labels(list(out.glob("part-*.csv")))
    expected = _expected(cli, sources)
    assert len(ours) == len(rows) == len(expected)
    assert ours == expected
    assert {"true", "false", "error"} <= set(ours.values())


def _spatial_source(cli: str, tmp_path: Path) -> Path:
    """Spatial CSV: `sample --spatial` rows with sides and torsion, and bad rows (a zero
    normal, a non-integer and a too small number of sides, an infinity)."""
    sampled = tmp_path / "sampled.csv"
    import subprocess

    subprocess.run([cli, "sample", "--spatial", "--grasps", "600", "--seed", "8", "-o", str(sampled)], check=True)
    with open(sampled, newline="") as f:
        reader = csv.reader(f)
        header = next(reader) + ["sides", "torsion"]
        rows = [r + [str(4 + k % 3), ["0", "0.05"][k % 2]] for k, r in enumerate(reader)]
    rows[3][5] = rows[3][6] = rows[3][7] = "0"
    rows[10][-2] = "4.5"
    rows[11][-2] = "2"
    rows[12][4] = "inf"
    source = tmp_path / "spatial.csv"
    with open(source, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
    return source


def test_both_pipelines_label_spatial_files_as_check(cli: str, tmp_path: Path) -> None:
    source = _spatial_source(cli, tmp_path)
    expected = _expected(cli, [source])
    assert {"true", "false", "error"} <= set(expected.values())
    dask_pipeline.run(str(source), str(tmp_path / "dask"), workers=2)
    assert _labels(list((tmp_path / "dask").glob("part-*.csv"))) == expected
    ray_pipeline.run(str(source), str(tmp_path / "ray"), cpus=2)
    assert _labels(list((tmp_path / "ray").glob("*.csv"))) == expected


def _columns(paths: list, names: list) -> dict:  # type: ignore[type-arg]
    ours = {}
    for path in sorted(paths):
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                assert r["id"] not in ours, r["id"]
                ours[r["id"]] = [r[n] for n in names]
    return ours


def _same_labels(ours: dict, cli: str, source: Path, names: list, quality: str = "--quality") -> None:  # type: ignore[type-arg]
    """Every label of every row equal to `check --min-mu --quality`'s (or the `quality`
    flag given): the verdict as text, the numbers bit for bit (both empty, or the same
    float64)."""
    expected = check_columns(cli, source, "--min-mu", quality)
    assert len(ours) == len(expected)
    filled = 0
    for i, row in expected.items():
        assert ours[i][0] == row["force_closure"], i
        for name, got in zip(names[1:], ours[i][1:]):
            want = row[name]
            assert (got == "") == (want == ""), (i, name, got, want)
            if want:
                assert float(got) == float(want) or (float(got) != float(got) and float(want) != float(want)), (
                    i,
                    name,
                    got,
                    want,
                )
                filled += 1
    assert filled > len(expected), filled


def test_both_pipelines_label_min_mu_and_quality_as_check(cli: str, tmp_path: Path) -> None:
    # Spatial rows (with their bad rows), fewer: their quality and minimal friction take
    # milliseconds each. Then the planar fixtures.
    full = _spatial_source(cli, tmp_path)
    lines = full.read_text().splitlines(keepends=True)
    spatial = tmp_path / "labels.csv"
    spatial.write_text("".join(lines[:121]))
    names = dask_pipeline.label_columns(True, True)[1:]
    for source in (spatial, FIXTURES):
        out = tmp_path / f"dask-{source.stem}"
        dask_pipeline.run(str(source), str(out), workers=2, min_mu=True, quality=True)
        _same_labels(_columns(list(out.glob("part-*.csv")), names), cli, source, names)
        out = tmp_path / f"ray-{source.stem}"
        ray_pipeline.run(str(source), str(out), cpus=2, min_mu=True, quality=True)
        _same_labels(_columns(list(out.glob("*.csv")), names), cli, source, names)


def test_the_epsilon_alone_labels_as_check_quality_epsilon_l1(cli: str, tmp_path: Path) -> None:
    # The label a data set wants, L1 epsilon and minimal friction, on Dask: the columns of
    # `check --min-mu --quality=epsilon-l1` and its numbers, spatial and planar rows.
    full = _spatial_source(cli, tmp_path)
    lines = full.read_text().splitlines(keepends=True)
    spatial = tmp_path / "epsilon.csv"
    spatial.write_text("".join(lines[:61]))
    names = dask_pipeline.label_columns(True, "epsilon-l1")[1:]
    assert names[-2:] == ["mu_scale_upper", "epsilon_l1"]
    for source in (spatial, FIXTURES):
        out = tmp_path / f"dask-epsilon-{source.stem}"
        dask_pipeline.run(str(source), str(out), workers=2, min_mu=True, quality="epsilon-l1")
        parts = list(out.glob("part-*.csv"))
        with open(parts[0], newline="") as f:
            assert next(csv.reader(f)) == ["id"] + names
        _same_labels(_columns(parts, names), cli, source, names, "--quality=epsilon-l1")
    try:
        dask_pipeline.quality_columns("volume")
    except ValueError as e:
        assert "epsilon-l1" in str(e)
    else:
        raise AssertionError("an unknown measure passed")
