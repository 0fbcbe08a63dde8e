"""Spatial grasps through Python: the verdicts of `forceclosure check` on the same grasps
(the library by another path), the public spatial set's labels, the layouts of mu, torsion
and tangents, and bad input named by grasp, contact and field."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any, Tuple

import numpy as np
import pytest
from conftest import ROOT, run

import forceclosure as fc
import forceclosure.spatial as fs

PUBLIC_SPATIAL = ROOT.parent / "shared" / "data" / "spatial-public.jsonl"


def _sampled(cli: str, tmp_path: Path, n: int) -> Tuple[Path, Any, Any]:
    path = tmp_path / "s.csv"
    run(cli, "sample", "--spatial", "--grasps", str(n), "--seed", "4", "-o", str(path))
    rows = list(csv.DictReader(open(path)))
    contacts = np.array(
        [
            [[float(r[f"{a}{i}{x}"]) for a in "pn" for x in "xyz"] for i in range(1, 5)]
            for r in rows
        ]
    )
    mu = np.array([float(r["mu"]) for r in rows])
    return path, contacts, mu


def _check(cli: str, path: Path) -> Any:
    out = run(cli, "check", str(path), "--format", "csv")
    return np.array([line.split(",")[1] == "true" for line in out.splitlines()[1:]])


def test_sampled_grasps_equal_the_command(cli: str, tmp_path: Path) -> None:
    path, contacts, mu = _sampled(cli, tmp_path, 2000)
    expected = _check(cli, path)
    ours = np.asarray(fs.is_force_closure(contacts, mu))
    assert ours.shape == (2000,) and 200 < expected.sum() < 1900
    assert np.array_equal(ours, expected)
    assert np.array_equal(fs.is_force_closure(contacts, mu, threads=1), expected)
    # Torsion, per contact, and sides: the same grasps as spatial CSV with those columns.
    g = np.where(np.arange(4) % 2 == 0, 0.05, 0.0)
    # (The CSV's torsion is one column for every contact: the shared case.)
    lines = ["id,mu,sides,torsion," + ",".join(
        f"p{i}x,p{i}y,p{i}z,n{i}x,n{i}y,n{i}z" for i in range(1, 5)
    )]
    for k in range(200):
        values = ",".join(repr(float(x)) for x in contacts[k].ravel())
        lines.append(f"s{k},{float(mu[k])!r},6,0.05,{values}")
    soft = tmp_path / "soft.csv"
    soft.write_text("\n".join(lines) + "\n")
    expected_soft = _check(cli, soft)
    assert 0 < expected_soft.sum() < 200
    assert np.array_equal(fs.is_force_closure(contacts[:200], mu[:200], sides=6, torsion=0.05), expected_soft)
    # Per-contact torsion: contact by contact the same as giving it grasp by grasp.
    per = np.asarray(fs.is_force_closure(contacts[:50], mu[:50], torsion=np.broadcast_to(g, (50, 4))))
    one = [fs.is_force_closure(contacts[k], mu[k], torsion=g) for k in range(50)]
    assert list(per) == one


def test_tangents_given_equal_sides_computed(cli: str, tmp_path: Path) -> None:
    # The JSON Lines of `bench/peers/spatial.py`: explicit tangents, read by the command.
    rng = np.random.default_rng(3)
    n, d, k = 300, 3, 5
    p = rng.uniform(-1, 1, (n, d, 3))
    nrm = -p * rng.uniform(0.5, 2.0, (n, d, 1))
    t = rng.uniform(-1, 1, (n, d, k, 3))
    mu = rng.uniform(0.2, 1.0, n)
    path = tmp_path / "t.jsonl"
    with open(path, "w") as f:
        for i in range(n):
            cs = [{"p": p[i, j].tolist(), "n": nrm[i, j].tolist(), "tangents": t[i, j].tolist()} for j in range(d)]
            f.write(json.dumps({"id": f"t{i}", "mu": float(mu[i]), "contacts": cs}) + "\n")
    expected = _check(cli, path)
    ours = fs.is_force_closure(np.concatenate([p, nrm], axis=2), mu, tangents=t)
    assert np.array_equal(ours, expected) and 0 < expected.sum() < n


def test_public_spatial_set_equals_its_labels() -> None:
    if not PUBLIC_SPATIAL.exists():
        pytest.skip(f"{PUBLIC_SPATIAL} is not present (it exists only beside the project's CI)")
    labels = {}
    for line in (PUBLIC_SPATIAL.parent / "spatial-public-labels.csv").read_text().splitlines()[1:]:
        i, v = line.split(",")
        labels[i] = v == "true"
    checked = 0
    for line in PUBLIC_SPATIAL.read_text().splitlines():
        g = json.loads(line)
        cs = g["contacts"]
        # Pyramids given by their tangents, all contacts with the same number of them.
        if any("edges" in c for c in cs) or len({len(c["tangents"]) for c in cs}) != 1:
            continue
        contacts = np.array([c["p"] + c["n"] for c in cs], dtype=float)
        mu = np.array([c.get("mu", g["mu"]) for c in cs], dtype=float)
        torsion = np.array([c.get("torsion", 0.0) for c in cs], dtype=float)
        tangents = np.array([c["tangents"] for c in cs], dtype=float)
        ours = fs.is_force_closure(contacts, mu, tangents=tangents, torsion=torsion)
        assert ours == labels[g["id"]], g["id"]
        checked += 1
    assert checked > 1000


def test_bad_spatial_input_names_grasp_contact_and_field() -> None:
    good = [[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, -1]]
    zero = [[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, 0]]
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure(np.array([good, zero, good], dtype=float), 0.5)
    assert (e.value.index, e.value.contact, e.value.field) == ((1,), 1, "n")
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure(np.array([good, good]), np.array([[0.5, 0.5], [0.5, -1.0]]))
    assert (e.value.index, e.value.contact, e.value.field) == ((1,), 1, "mu")
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure(good, 0.5, torsion=[0.0, float("nan")])
    assert (e.value.index, e.value.contact, e.value.field) == (None, 1, "torsion")
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure(good, 0.5, sides=2)
    assert e.value.field == "sides"
    for bad, field in [
        (np.zeros((2, 4)), "contacts"),
        (np.array([good], dtype=complex), "contacts"),
    ]:
        with pytest.raises(fc.InvalidGraspError) as e:
            fs.is_force_closure(bad, 0.5)
        assert e.value.field == field
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure(good, [0.5, 0.5, 0.5])
    assert e.value.field == "mu"
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure(good, 0.5, tangents=np.ones((3, 4, 3)))
    assert e.value.field == "tangents"


def test_circular_cones_equal_the_command(cli: str, tmp_path: Path) -> None:
    # The same grasps through `check --circular` (the library by another path), with
    # torsion on half of them; the marginal soft pair undecided in both.
    path, contacts, mu = _sampled(cli, tmp_path, 120)
    lines = ["id,mu,torsion," + ",".join(
        f"p{i}x,p{i}y,p{i}z,n{i}x,n{i}y,n{i}z" for i in range(1, 5)
    )]
    g = np.where(np.arange(120) % 2 == 0, 0.05, 0.0)
    for k in range(120):
        values = ",".join(repr(float(x)) for x in contacts[k].ravel())
        lines.append(f"s{k},{float(mu[k])!r},{float(g[k])!r},{values}")
    soft = tmp_path / "circular.csv"
    soft.write_text("\n".join(lines) + "\n")
    out = run(cli, "check", str(soft), "--circular", "--format", "csv")
    code = {"true": 1, "false": 0, "undecided": -1}
    expected = np.array([code[line.split(",")[1]] for line in out.splitlines()[1:]], dtype=np.int8)
    ours = fs.is_force_closure_circular(contacts, mu, torsion=g)
    assert isinstance(ours, np.ndarray) and ours.dtype == np.int8 and ours.shape == (120,)
    assert np.array_equal(ours, expected)
    assert 0 < (expected == 1).sum() < 120
    one_thread = fs.is_force_closure_circular(contacts, mu, torsion=g, threads=1)
    assert isinstance(one_thread, np.ndarray) and np.array_equal(one_thread, expected)
    # Pyramids inscribed in the circles: force closure there is force closure on them.
    inscribed = np.asarray(fs.is_force_closure(contacts, mu * 0.999, sides=8, torsion=g))
    assert np.all(ours[inscribed] == 1)
    pair = np.array([[0, 0, 0, 0, 0, 1], [0.5, 0, 1, 0, 0, -1]], dtype=float)
    assert fs.is_force_closure_circular(pair, 0.5, torsion=0.1) is None
    assert fs.is_force_closure_circular(pair, 0.5000001, torsion=0.1) is True
    assert fs.is_force_closure_circular(pair, 0.4999999, torsion=0.1) is False


def test_circular_min_friction_equals_the_command(cli: str, tmp_path: Path) -> None:
    # `check --circular --min-mu` on the same rows, bit for bit; the closed form of the
    # soft pair (mu* = tan(alpha)); the pyramids of 8 sides, inscribed in the circles and
    # circumscribed about them, bracket the circles' mu* (an independent method).
    path, contacts, mu = _sampled(cli, tmp_path, 6)
    out = run(cli, "check", str(path), "--circular", "--min-mu", "--format", "csv")
    rows = list(csv.DictReader(out.splitlines()))
    ours = fs.min_friction_circular(contacts)
    assert np.array_equal(ours.lower, [float(r["mu_star_lower"]) for r in rows])
    assert np.array_equal(ours.upper, [float(r["mu_star_upper"]) for r in rows])
    assert list(ours.outcome) == ["interval"] * 6
    assert list(ours.question) == ["shared_mu"] * 6
    assert np.all(np.asarray(ours.upper) - np.asarray(ours.lower) <= 2.0**-20)
    pyramids = fs.min_friction(contacts)
    assert np.all(np.asarray(ours.lower) < np.asarray(pyramids.upper))
    assert np.all(np.asarray(pyramids.upper) * np.cos(np.pi / 8) <= np.asarray(ours.upper))
    one = fs.min_friction_circular(contacts[2], threads=1, bits=20)
    assert (one.lower, one.upper) == (ours.lower[2], ours.upper[2])
    pair = np.array([[0, 0, 0, 0, 0, 1], [0.5, 0, 1, 0, 0, -1]], dtype=float)
    fine = fs.min_friction_circular(pair, torsion=0.1, bits=30)
    assert fine.outcome == "interval" and fine.lower < 0.5 <= fine.upper
    assert fine.upper - fine.lower <= 2.0**-30
    hard = fs.min_friction_circular(pair)
    assert hard.outcome == "never" and np.isnan(hard.upper)
    for bits in [0, 41, 2.5, True]:
        with pytest.raises(ValueError, match="bits"):
            fs.min_friction_circular(pair, bits=bits)  # type: ignore[arg-type]
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.min_friction_circular([[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, 0]])
    assert (e.value.contact, e.value.field) == (1, "n")


def test_bad_circular_input_names_grasp_contact_and_field() -> None:
    good = [[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, -1]]
    zero = [[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, 0]]
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure_circular(np.array([good, zero, good], dtype=float), 0.5)
    assert (e.value.index, e.value.contact, e.value.field) == ((1,), 1, "n")
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure_circular(good, 0.5, torsion=[0.0, -1.0])
    assert (e.value.index, e.value.contact, e.value.field) == (None, 1, "torsion")
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.is_force_closure_circular(good, float("inf"))
    assert e.value.field == "mu"


def test_spatial_quality_equals_the_command(cli: str, tmp_path: Path) -> None:
    # `check --quality` on the same rows (the library through the command's parser).
    path, contacts, mu = _sampled(cli, tmp_path, 60)
    out = run(cli, "check", str(path), "--quality", "--format", "csv")
    rows = list(csv.DictReader(out.splitlines()))
    expected_l1 = np.array([float(r["epsilon_l1"]) for r in rows])
    expected_volume = np.array([float(r["l1_volume"]) for r in rows])
    expected_linf = np.array([float(r["epsilon_linf"]) for r in rows])
    q = fs.quality(contacts, mu)
    assert np.asarray(q.epsilon_l1).shape == (60,)
    assert np.array_equal(q.epsilon_l1, expected_l1)
    assert np.array_equal(q.epsilon_linf, expected_linf)
    assert np.array_equal(q.l1_volume, expected_volume)
    # Zero exactly when not force closure, positive when it is; the sum holds the hull.
    closure = np.asarray(fs.is_force_closure(contacts, mu))
    assert np.array_equal(q.epsilon_l1 > 0, closure)
    assert np.array_equal(q.epsilon_linf > 0, closure)
    assert np.all(np.asarray(q.epsilon_linf) >= np.asarray(q.epsilon_l1) * (1 - 1e-12))
    one = fs.quality(contacts[3], mu[3], threads=1)
    assert tuple(one) == (expected_l1[3], expected_linf[3], expected_volume[3])


def test_spatial_epsilon_alone_equals_the_command_and_the_whole_hull(cli: str, tmp_path: Path) -> None:
    # `check --quality=epsilon-l1` (the hull grown towards the origin, through the
    # command) and `quality`'s first measure (the whole hull): one number three ways.
    path, contacts, mu = _sampled(cli, tmp_path, 60)
    out = run(cli, "check", str(path), "--quality=epsilon-l1", "--format", "csv")
    rows = list(csv.DictReader(out.splitlines()))
    assert list(rows[0]) == ["id", "force_closure", "message", "epsilon_l1"]
    expected = np.array([float(r["epsilon_l1"]) for r in rows])
    e = fs.epsilon_l1(contacts, mu)
    assert np.asarray(e).shape == (60,)
    assert np.array_equal(e, expected)
    assert np.array_equal(e, fs.quality(contacts, mu).epsilon_l1)
    assert np.array_equal(np.asarray(e) > 0, np.asarray(fs.is_force_closure(contacts, mu)))
    one = fs.epsilon_l1(contacts[5], mu[5], threads=1)
    assert isinstance(one, float) and one == expected[5]
    bad = np.array(contacts[:3])
    bad[2, 1, 3:] = 0.0
    with pytest.raises(fc.InvalidGraspError) as err:
        fs.epsilon_l1(bad, mu[:3])
    assert (err.value.index, err.value.contact, err.value.field) == ((2,), 1, "n")


def test_bad_spatial_quality_input_names_grasp_contact_and_field() -> None:
    good = np.array([[0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, -1]], dtype=float)
    bad = np.stack([good, good])
    bad[1, 0, 3:] = 0.0
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.quality(bad, 0.5)
    # (The index of a batch entry is its position in the batch's shape.)
    assert (e.value.index, e.value.contact, e.value.field) == ((1,), 0, "n")
    with pytest.raises(fc.InvalidGraspError) as e:
        fs.quality(good, -0.5)
    assert e.value.field == "mu"


def test_spatial_min_friction_equals_check_min_mu_bit_for_bit(cli: str, tmp_path: Path) -> None:
    # The shared question on sampled rows, then the scale on the same grasps with
    # coefficients of their own (`mu1..mu4` columns): both as `check --min-mu` answers.
    path, contacts, mu = _sampled(cli, tmp_path, 40)
    expected = list(csv.DictReader(run(cli, "check", str(path), "--min-mu", "--format", "csv").splitlines()))
    result = fs.min_friction(contacts)
    assert np.asarray(result.lower).shape == (40,)
    # Coefficients equal in a grasp ask the shared question too (they do not enter it).
    assert np.array_equal(fs.min_friction(contacts, mu).lower, result.lower)
    for k, e in enumerate(expected):
        lo, hi = float(e["mu_star_lower"] or "nan"), float(e["mu_star_upper"] or "nan")
        assert np.array_equal(result.lower[k], lo, equal_nan=True), k
        assert np.array_equal(result.upper[k], hi, equal_nan=True), k
        if result.outcome[k] == "bracket":
            assert np.nextafter(lo, np.inf) == hi
            # Not force closure at the lower end, force closure at the upper (the test).
            assert not fs.is_force_closure(contacts[k], lo) and fs.is_force_closure(contacts[k], hi)
    assert (result.outcome == "bracket").sum() >= 30 and (result.question == "shared_mu").all()
    own = np.random.default_rng(3).uniform(0.2, 1.0, (12, 4))
    lines = ["id,mu1,mu2,mu3,mu4," + ",".join(f"p{i}x,p{i}y,p{i}z,n{i}x,n{i}y,n{i}z" for i in range(1, 5))]
    for k in range(12):
        lines.append(f"g{k}," + ",".join(repr(float(x)) for x in [*own[k], *contacts[k].ravel()]))
    scaled = tmp_path / "own.csv"
    scaled.write_text("\n".join(lines) + "\n")
    rows = list(csv.DictReader(run(cli, "check", str(scaled), "--min-mu", "--format", "csv").splitlines()))
    ours = fs.min_friction(contacts[:12], own, threads=1)
    assert (ours.question == "scale_of_each_contacts_mu").all()
    for k, e in enumerate(rows):
        assert (e["mu_star_lower"], e["mu_star_upper"]) == ("", "")
        assert ours.lower[k] == float(e["mu_scale_lower"]) and ours.upper[k] == float(e["mu_scale_upper"])
    one = fs.min_friction(contacts[5], threads=1)
    assert (one.lower, one.upper) == (result.lower[5], result.upper[5]) and one.outcome == "bracket"
