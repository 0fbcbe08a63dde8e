"""Verdicts, minimal friction and quality against the Rust library (through the command,
another path to the same answers) and the reference's labels; batch shapes and layouts."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import FIXTURES, PUBLIC, check_columns, grasp_of, read_rows

import forceclosure as fc


def _verdicts_match(cli: str, path: Path) -> int:
    rows = read_rows(path)
    expected = check_columns(cli, path)
    valid = [r for r in rows if expected[r["id"]]["force_closure"] != "error"]
    contacts = np.array([grasp_of(r)[0] for r in valid])
    mu = np.array([grasp_of(r)[1] for r in valid])
    ours = fc.is_force_closure(contacts, mu)
    theirs = np.array([expected[r["id"]]["force_closure"] == "true" for r in valid])
    assert isinstance(ours, np.ndarray) and ours.shape == (len(valid),)
    assert np.array_equal(ours, theirs)
    if "expected" in rows[0]:
        labels = np.array([r["expected"] == "true" for r in valid])
        assert np.array_equal(ours, labels)
    # Every invalid row raises, at its own index, inside a batch of valid ones.
    bad = [r for r in rows if expected[r["id"]]["force_closure"] == "error"]
    if "expected" in rows[0]:
        assert {r["id"] for r in bad} == {r["id"] for r in rows if r["expected"] == "error"}
    for r in bad:
        c, m = grasp_of(r)
        batch = [valid[0], r, valid[1]]
        cs = [grasp_of(x)[0] for x in batch]
        ms = [grasp_of(x)[1] for x in batch]
        with pytest.raises(fc.InvalidGraspError) as e:
            fc.is_force_closure(cs, ms)
        assert e.value.index == (1,), (r["id"], e.value)
        assert isinstance(e.value, ValueError)
        # The same words as the command's, which names the line where Python names the
        # grasp.
        words = expected[r["id"]]["message"].split(": ", 1)[1]
        assert str(e.value) == f"grasp (1,): {words}", (r["id"], e.value)
    return len(valid)


def test_fixture_corpus_verdicts_equal_the_library(cli: str) -> None:
    assert _verdicts_match(cli, FIXTURES) == 3000  # and 100 invalid rows


def test_public_data_set_verdicts_equal_the_library(cli: str) -> None:
    if not PUBLIC.exists():
        pytest.skip(f"{PUBLIC} is not present (it exists only beside the project's CI)")
    assert _verdicts_match(cli, PUBLIC) > 19000


def _bits(x: str) -> float:
    return float(x) if x else float("nan")


def test_min_friction_equals_check_min_mu_bit_for_bit(cli: str) -> None:
    for path in [FIXTURES] + ([PUBLIC] if PUBLIC.exists() else []):
        rows = read_rows(path)
        expected = check_columns(cli, path, "--min-mu")
        valid = [r for r in rows if expected[r["id"]]["force_closure"] != "error"]
        result = fc.min_friction(np.array([grasp_of(r)[0] for r in valid]))
        for k, r in enumerate(valid):
            e = expected[r["id"]]
            lo, hi = _bits(e["mu_star_lower"]), _bits(e["mu_star_upper"])
            assert np.array_equal(result.lower[k], lo, equal_nan=True), r["id"]
            assert np.array_equal(result.upper[k], hi, equal_nan=True), r["id"]
            if result.outcome[k] == "bracket":
                assert np.nextafter(lo, np.inf) == hi
            assert (result.outcome[k] == "frictionless") == (hi == 0.0 and np.isnan(lo))
        assert {"bracket"} <= set(result.outcome.tolist())


def test_quality_equals_check_quality(cli: str) -> None:
    rows = read_rows(FIXTURES)[:500]
    expected = check_columns(cli, FIXTURES, "--quality")
    q = fc.quality(np.array([grasp_of(r)[0] for r in rows]), np.array([grasp_of(r)[1] for r in rows]))
    for k, r in enumerate(rows):
        e = expected[r["id"]]
        for name, ours in (("epsilon_l1", q.epsilon_l1), ("epsilon_linf", q.epsilon_linf), ("l1_volume", q.l1_volume)):
            assert np.array_equal(ours[k], _bits(e[name]), equal_nan=True), (r["id"], name)


def test_batch_shapes_layouts_and_dtypes() -> None:
    rows = read_rows(FIXTURES)[:24]
    c = np.array([grasp_of(r)[0] for r in rows])
    mu = np.array([grasp_of(r)[1] for r in rows])
    flat = fc.is_force_closure(c, mu)
    assert isinstance(flat, np.ndarray)
    # Any leading shape; one grasp gives a Python bool.
    shaped = fc.is_force_closure(c.reshape(2, 3, 4, 3, 4), mu.reshape(2, 3, 4))
    assert isinstance(shaped, np.ndarray) and shaped.shape == (2, 3, 4)
    assert np.array_equal(shaped.ravel(), flat)
    one = fc.is_force_closure(c[0], mu[0])
    assert type(one) is bool and one == flat[0]
    # Fortran order and strided views read the same numbers.
    assert np.array_equal(fc.is_force_closure(np.asfortranarray(c), mu), flat)
    doubled = np.repeat(c, 2, axis=0)[::2]
    assert not doubled.flags.c_contiguous
    assert np.array_equal(fc.is_force_closure(doubled, mu), flat)
    # mu per contact, equal values: the same verdicts.
    assert np.array_equal(fc.is_force_closure(c, np.repeat(mu[:, None], 3, axis=1)), flat)
    # Empty batches.
    empty = fc.is_force_closure(np.zeros((0, 3, 4)), 0.5)
    assert isinstance(empty, np.ndarray) and empty.shape == (0,)
    empty2 = fc.is_force_closure(np.zeros((2, 0, 3, 4)), 0.5)
    assert isinstance(empty2, np.ndarray) and empty2.shape == (2, 0)
    # Integers and float32 convert exactly.
    ints = np.array([[0, -1, 0, 1], [1, 1, -1, -1], [-1, 1, 1, -1]], dtype=np.int32)
    assert fc.is_force_closure(ints, 0.25) is True
    assert fc.is_force_closure(ints.astype(np.float32), np.float32(0.25)) is True
    assert fc.is_force_closure(ints.astype(np.int64) * 2**40, 0.25) is True
    # Threads do not change answers.
    assert np.array_equal(fc.is_force_closure(c, mu, threads=1), flat)
    assert np.array_equal(fc.is_force_closure(c, mu, threads=2), flat)


def test_more_fingers_equal_the_command(cli: str, tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    n, d = 400, 5
    c = rng.uniform(-2, 2, (n, d, 4))
    mu = rng.uniform(0, 1, (n, d))
    path = tmp_path / "d5.csv"
    head = ["id"] + [f"mu{i}" for i in range(1, d + 1)]
    head += [f"{k}{i}{a}" for i in range(1, d + 1) for k, a in (("p", "x"), ("p", "y"), ("n", "x"), ("n", "y"))]
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for g in range(n):
            vals = [repr(float(x)) for x in mu[g]] + [repr(float(x)) for x in c[g].ravel()]
            f.write(f"g{g}," + ",".join(vals) + "\n")
    expected = check_columns(cli, path)
    ours = fc.is_force_closure(c, mu)
    assert isinstance(ours, np.ndarray)
    assert [expected[f"g{g}"]["force_closure"] == "true" for g in range(n)] == ours.tolist()
    assert 0 < ours.sum() < n


def test_min_friction_scale_equals_check_mu_scale_bit_for_bit(cli: str, tmp_path: Path) -> None:
    rng = np.random.default_rng(5)
    n = 1500
    c = np.concatenate([rng.uniform(-2, 2, (n, 3, 2)), rng.uniform(-1, 1, (n, 3, 2))], axis=-1)
    mu = rng.choice([0.0, 0.25, 0.5, 1.0, 1.7], size=(n, 3))
    mu[:, 0] = rng.uniform(0.05, 2.0, n)  # the coefficients differ: the scale question
    path = tmp_path / "own.csv"
    head = ["id", "mu1", "mu2", "mu3"] + [f"{k}{i}{a}" for i in (1, 2, 3) for k, a in (("p", "x"), ("p", "y"), ("n", "x"), ("n", "y"))]
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for g in range(n):
            f.write(f"g{g}," + ",".join(repr(float(x)) for x in [*mu[g], *c[g].ravel()]) + "\n")
    expected = check_columns(cli, path, "--min-mu")
    result = fc.min_friction(c, mu)
    brackets = 0
    for g in range(n):
        e = expected[f"g{g}"]
        assert (e["mu_star_lower"], e["mu_star_upper"]) == ("", "")
        lo, hi = _bits(e["mu_scale_lower"]), _bits(e["mu_scale_upper"])
        assert np.array_equal(result.lower[g], lo, equal_nan=True), g
        assert np.array_equal(result.upper[g], hi, equal_nan=True), g
        brackets += int(result.outcome[g] == "bracket")
    assert brackets > n // 4
    assert (result.question == "scale_of_each_contacts_mu").all()


def test_equal_coefficients_ask_the_shared_question_as_check_does(cli: str, tmp_path: Path) -> None:
    # The library's rule: equal coefficients, however passed, ask for the shared mu*. Before,
    # an array of equal values answered the scale bracket and a scalar was refused.
    rng = np.random.default_rng(8)
    n = 400
    c = np.concatenate([rng.uniform(-2, 2, (n, 3, 2)), rng.uniform(-1, 1, (n, 3, 2))], axis=-1)
    path = tmp_path / "equal.csv"
    head = ["id", "mu1", "mu2", "mu3"] + [f"{k}{i}{a}" for i in (1, 2, 3) for k, a in (("p", "x"), ("p", "y"), ("n", "x"), ("n", "y"))]
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for g in range(n):
            f.write(f"g{g},0.3,0.3,0.3," + ",".join(repr(float(x)) for x in c[g].ravel()) + "\n")
    expected = check_columns(cli, path, "--min-mu")
    per_contact = fc.min_friction(c, np.full((n, 3), 0.3))
    for result in (per_contact, fc.min_friction(c, 0.3), fc.min_friction(c)):
        assert (result.question == "shared_mu").all()
        for g in range(n):
            e = expected[f"g{g}"]
            assert (e["mu_scale_lower"], e["mu_scale_upper"]) == ("", "")
            assert np.array_equal(result.lower[g], _bits(e["mu_star_lower"]), equal_nan=True), g
            assert np.array_equal(result.upper[g], _bits(e["mu_star_upper"]), equal_nan=True), g
    one = fc.min_friction(c[0], 0.3)  # one grasp and a scalar: refused before
    assert one.question == "shared_mu"
    assert np.array_equal([one.lower, one.upper], [per_contact.lower[0], per_contact.upper[0]], equal_nan=True)
