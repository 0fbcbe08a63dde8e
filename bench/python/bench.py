#!/usr/bin/env python3
"""The Python package against the Rust batch API and scipy's qhull, in the same run.

1,000,000 random three-finger grasps (the public data set's `random` distribution) in one
NumPy array, decided by ``forceclosure.is_force_closure`` on one thread and on all cores,
in rounds alternating with the Rust batch API on the same grasps built beforehand (timed
inside the extension, as ``forceclosure bench`` times it), so that a busy spell of the
machine weighs on both; the ratios are the medians of the rounds' own ratios.
``forceclosure bench --json`` (its own grasps of the same distribution, another process)
is printed beside them as a check. scipy's ConvexHull test runs on the first 5,000.

Then the same for spatial grasps (``forceclosure.spatial.is_force_closure`` against
``spatial::is_force_closure_all`` / ``par_is_force_closure_all``): ``--spatial`` grasps
(100,000) of 4 contacts x 8 sides from ``forceclosure sample --spatial``, the package
building the contacts (and their tangents) from the array inside the timing, the Rust
batch on contacts built beforehand.

Run by hand (not by CI), with the package and scipy installed:
    pip install ./crates/forceclosure-py scipy
    python bench/python/bench.py [--grasps 1000000] [--bin target/release/forceclosure]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

import forceclosure as fc

HERE = os.path.dirname(os.path.abspath(__file__))
# The public data set's `random` distribution, as the peers script draws it.
sys.path.insert(0, os.path.join(HERE, "..", "peers"))
from peers import grasps as random_grasps  # noqa: E402
from peers import qhull_fc, wrenches  # noqa: E402


def median_ns(rounds: int, n: int, f: Callable[[], object]) -> float:
    times: List[float] = []
    for _ in range(rounds):
        t = time.perf_counter()
        f()
        times.append((time.perf_counter() - t) / n * 1e9)
    return statistics.median(times)


Medians = Tuple[float, float, float]


def alternating(
    count: int, package: Callable[[Optional[int]], float], rust: Callable[[Optional[int]], float]
) -> Tuple[Medians, Medians]:
    """``count`` rounds of the package against the Rust batch, one thread then all cores:
    the medians of the package's ns, the batch's and the rounds' own ratios, per kind."""
    rounds: Dict[Optional[int], Tuple[List[float], List[float], List[float]]] = {
        1: ([], [], []),
        None: ([], [], []),
    }
    for k in range(count):
        for threads, (ours, rusts, ratios) in rounds.items():
            # Each timing after a short call of its own kind, and the two in turn first
            # (a timing right after a one-thread round finds the other core cold: the
            # round's first timing would pay for it every time).
            if k % 2 == 0:
                o = package(threads)
                r = rust(threads)
            else:
                r = rust(threads)
                o = package(threads)
            ours.append(o)
            rusts.append(r)
            ratios.append(o / r)

    def medians(t: Optional[int]) -> Medians:
        ours, rusts, ratios = rounds[t]
        return statistics.median(ours), statistics.median(rusts), statistics.median(ratios)

    return medians(1), medians(None)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=1_000_000)
    ap.add_argument("--spatial", type=int, default=100_000)
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "forceclosure"))
    a = ap.parse_args()
    mu, p, n = random_grasps(a.grasps, 1)
    c = np.concatenate([p, n], axis=-1)
    from forceclosure import _native

    mu2 = np.ascontiguousarray(np.asarray(mu, dtype=np.float64).reshape(-1, 1))
    warm = min(a.grasps, 20_000)

    def package(threads: Optional[int]) -> float:
        fc.is_force_closure(c[:warm], mu[:warm], threads=threads)
        return median_ns(1, a.grasps, lambda: fc.is_force_closure(c, mu, threads=threads))

    def rust(threads: Optional[int]) -> float:
        _native._rust_batch_ns(c[:warm], mu2[:warm], threads)
        return float(_native._rust_batch_ns(c, mu2, threads))

    (one, in_one, ratio_one), (every, in_every, ratio_every) = alternating(7, package, rust)
    rust = json.loads(subprocess.run([a.bin, "bench", "--grasps", str(a.grasps), "--json"],
                                     capture_output=True, text=True, check=True).stdout)
    sub = 5000
    verdicts = fc.is_force_closure(c[:sub], mu[:sub])
    t = time.perf_counter()
    hull = [qhull_fc(wrenches(float(mu[i]), p[i], n[i])) for i in range(sub)]
    qhull_ns = (time.perf_counter() - t) / sub * 1e9
    agree = int(sum(h == v for h, v in zip(hull, np.asarray(verdicts).tolist())))
    batch_ns, par_ns = rust["batch_ns"], rust["batch_parallel_ns"]
    print(f"{a.grasps} random three-finger grasps from one NumPy array, ns per grasp (medians of 7 alternating rounds)")
    print(f"  forceclosure.is_force_closure, threads=1   {one:8.1f}   Rust batch API, one thread {in_one:8.1f}   ratio {ratio_one:5.2f}x   (forceclosure bench: {batch_ns:.1f})")
    print(f"  forceclosure.is_force_closure, all cores   {every:8.1f}   Rust batch API, all cores  {in_every:8.1f}   ratio {ratio_every:5.2f}x   (forceclosure bench: {par_ns:.1f})")
    print(f"  scipy ConvexHull (qhull), first {sub}      {qhull_ns:8.0f}   qhull / package (all cores) {qhull_ns / every:7.0f}x, one thread {qhull_ns / one:7.0f}x; agree on {agree} of {sub}")
    if a.spatial > 0:
        spatial(a)


def spatial(a: argparse.Namespace) -> None:
    import tempfile

    import forceclosure.spatial as fs
    from forceclosure import _native

    path = tempfile.mktemp(suffix=".csv")
    subprocess.run([a.bin, "sample", "--spatial", "--grasps", str(a.spatial), "--seed", "2",
                    "-o", path], check=True)
    table = np.loadtxt(path, delimiter=",", skiprows=1, usecols=range(1, 26))
    os.unlink(path)
    mu = np.ascontiguousarray(table[:, 0])
    c = np.ascontiguousarray(table[:, 1:].reshape(-1, 4, 6))
    mu2 = np.ascontiguousarray(mu.reshape(-1, 1))
    g2 = np.zeros((1, 1))
    warm = min(a.spatial, 2_000)

    def package(threads: Optional[int]) -> float:
        fs.is_force_closure(c[:warm], mu[:warm], threads=threads)
        return median_ns(1, a.spatial, lambda: fs.is_force_closure(c, mu, threads=threads))

    def rust(threads: Optional[int]) -> float:
        _native._rust_spatial_batch_ns(c[:warm], mu2[:warm], g2, 8, threads)
        return float(_native._rust_spatial_batch_ns(c, mu2, g2, 8, threads))

    (one, in_one, ratio_one), (every, in_every, ratio_every) = alternating(5, package, rust)
    print(f"{a.spatial} random spatial grasps (4 contacts x 8 sides) from one NumPy array, ns per grasp (medians of 5 alternating rounds)")
    print(f"  forceclosure.spatial.is_force_closure, threads=1   {one:9.1f}   Rust batch API, one thread {in_one:9.1f}   ratio {ratio_one:5.2f}x")
    print(f"  forceclosure.spatial.is_force_closure, all cores   {every:9.1f}   Rust batch API, all cores  {in_every:9.1f}   ratio {ratio_every:5.2f}x")


if __name__ == "__main__":
    main()
