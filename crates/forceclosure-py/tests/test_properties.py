"""Invariances as properties (hypothesis): permuting contacts, scaling by powers of two,
and monotonicity in mu."""

from __future__ import annotations

import random
from typing import List, Tuple

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import forceclosure as fc

coordinate = st.floats(min_value=-10, max_value=10, allow_nan=False, allow_infinity=False)
normal = st.floats(min_value=-3, max_value=3, allow_nan=False).filter(lambda x: abs(x) > 1e-3)
contact = st.tuples(coordinate, coordinate, normal, normal)
grasp = st.lists(contact, min_size=2, max_size=6)
mu = st.floats(min_value=0, max_value=3, allow_nan=False)
Grasp = List[Tuple[float, float, float, float]]


@settings(max_examples=300, deadline=None)
@given(grasp, mu, st.randoms(use_true_random=False))
def test_permuting_contacts_keeps_the_verdict(g: Grasp, m: float, rnd: random.Random) -> None:
    order = list(range(len(g)))
    rnd.shuffle(order)
    assert fc.is_force_closure(g, m) == fc.is_force_closure([g[i] for i in order], m)


@settings(max_examples=300, deadline=None)
@given(grasp, mu, st.integers(min_value=-60, max_value=60), st.integers(min_value=-60, max_value=60))
def test_scaling_by_powers_of_two_keeps_the_verdict(g: Grasp, m: float, k: int, j: int) -> None:
    a = np.array(g)
    scaled = a * np.array([2.0**k, 2.0**k, 2.0**j, 2.0**j])
    assert fc.is_force_closure(a, m) == fc.is_force_closure(scaled, m)


@settings(max_examples=300, deadline=None)
@given(grasp, mu, mu)
def test_more_friction_never_loses_force_closure(g: Grasp, a: float, b: float) -> None:
    lo, hi = sorted((a, b))
    if fc.is_force_closure(g, lo):
        assert fc.is_force_closure(g, hi)


@settings(max_examples=200, deadline=None)
@given(st.lists(contact, min_size=3, max_size=3))
def test_min_friction_is_where_force_closure_starts(g: Grasp) -> None:
    r = fc.min_friction(g)
    if r.outcome == "bracket":
        assert not fc.is_force_closure(g, r.lower)
        assert fc.is_force_closure(g, r.upper)
    elif r.outcome == "frictionless":
        assert fc.is_force_closure(g, 0.0)
    else:
        assert not fc.is_force_closure(g, 1e300)
