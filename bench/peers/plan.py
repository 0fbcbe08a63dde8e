#!/usr/bin/env python3
"""The usual floating-point planner against `forceclosure plan`, on the same polygons.

What people write today to find independent contact regions: sample the contact
parameters of each edge tuple on a grid, test every grasp of the grid with scipy's qhull
(origin strictly inside the hull of the primitive wrenches, a tolerance of 1e-12), and
report the largest box of grid points that all pass (widest smallest width, as length).
This script does that for random triples of edges on a few polygons, then:

  * times it per tuple, against `forceclosure plan` on every tuple of the same polygon
    (one thread, process start included), and
  * checks each of its boxes with the exact test: the box's corners and 200 random
    points inside it (real parameters, the points rounded to f64 as the float code would
    command them), through `forceclosure check`. A box with a rejected grasp is one the
    float approach calls an independent contact region that is not.

Run by hand (not by CI):  python3 bench/peers/plan.py [--bits 4] [--tuples 20] [--bin PATH]
It makes its own virtualenv with numpy and scipy under bench/peers/.venv on first use.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
# The same virtualenv as peers.py (numpy, scipy), made on first use.
sys.path.insert(0, HERE)
from peers import ensure_venv, wrenches  # noqa: E402
from peers import qhull_fc as peers_qhull_fc  # noqa: E402


def regular(n, r=10.0):
    return [[round(r * math.cos(2 * math.pi * i / n), 6), round(r * math.sin(2 * math.pi * i / n), 6)] for i in range(n)]


def star(rng, n):
    angles = sorted(rng.uniform(0, 2 * math.pi, n))
    return [[round(float(r * math.cos(a)), 3), round(float(r * math.sin(a)), 3)] for a, r in zip(angles, rng.uniform(3, 8, n))]


def contact(poly, e, s):
    """Point and inward normal of edge e at parameter s (counter-clockwise polygon)."""
    a, b = poly[e], poly[(e + 1) % len(poly)]
    t = (b[0] - a[0], b[1] - a[1])
    return (a[0] + s * t[0], a[1] + s * t[1]), (-t[1], t[0])


def qhull_fc(points, normals, mu):
    """peers.py's qhull test on the wrenches of these contacts."""
    return peers_qhull_fc(wrenches(mu, np.array(points), np.array(normals)))


def float_plan(poly, edges, mu, bits):
    """The grid of qhull verdicts and the widest all-pass box on it, in grid steps."""
    g = (1 << bits) - 1
    d = len(edges)
    passed = np.zeros((g,) * d, dtype=np.int64)
    for idx in np.ndindex(*passed.shape):
        pts, nrm = zip(*(contact(poly, e, (m + 1) / (1 << bits)) for e, m in zip(edges, idx)))
        passed[idx] = qhull_fc(pts, nrm, mu)
    # Prefix sums: the number of passing points in any box in O(2^d).
    pre = np.zeros(tuple(x + 1 for x in passed.shape), dtype=np.int64)
    pre[(slice(1, None),) * d] = passed
    for axis in range(d):
        pre = np.cumsum(pre, axis=axis)
    lengths = [math.dist(poly[e], poly[(e + 1) % len(poly)]) for e in edges]
    widths = sorted({k * lengths[i] / (1 << bits) for i in range(d) for k in range(g)}, reverse=True)
    for w in widths:
        n = [math.ceil(w * (1 << bits) / lengths[i] - 1e-9) for i in range(d)]
        if any(x >= g for x in n):
            continue
        # Boxes [x, x + n] for every lower corner x: inclusion-exclusion on the sums.
        shape = [g - x for x in n]
        total = np.zeros(shape, dtype=np.int64)
        for corner in range(1 << d):
            sl = []
            sign = 1
            for i in range(d):
                if corner >> i & 1:
                    sl.append(slice(n[i] + 1, n[i] + 1 + shape[i]))
                else:
                    sl.append(slice(0, shape[i]))
                    sign = -sign
            total += sign * pre[tuple(sl)]
        hit = np.argwhere(total == np.prod([x + 1 for x in n]))
        if len(hit):
            x = hit[0]
            return [(int(x[i]) + 1, int(x[i]) + 1 + n[i]) for i in range(d)], min(n[i] * lengths[i] for i in range(d)) / (1 << bits)
    return None, 0.0


def main():
    ensure_venv()
    global np
    import numpy as np

    ap = argparse.ArgumentParser()
    ap.add_argument("--bits", type=int, default=4)
    ap.add_argument("--tuples", type=int, default=20)
    ap.add_argument("--mu", type=float, default=0.3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "forceclosure"))
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    polygons = {"16-gon": regular(16), "star-9": star(rng, 9), "l-shape": [[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]]}
    tmp = tempfile.mkdtemp()
    print(f"float planner: qhull on the grid m/2^{a.bits} of each edge, largest all-pass box; mu = {a.mu}")
    for name, poly in polygons.items():
        path = os.path.join(tmp, name + ".json")
        with open(path, "w") as f:
            json.dump({"vertices": poly}, f)
        n = len(poly)
        t = time.perf_counter()
        out = subprocess.run([a.bin, "plan", path, "--mu", str(a.mu), "--fingers", "3", "--bits", str(a.bits)],
                             capture_output=True, text=True, check=True, env=dict(os.environ, RAYON_NUM_THREADS="1")).stdout
        exact_s = time.perf_counter() - t
        exact = {tuple(r["edges"]): r for r in map(json.loads, out.splitlines())}
        tuples = [tuple(sorted(rng.integers(0, n, 3).tolist())) for _ in range(a.tuples)]
        t = time.perf_counter()
        boxes = [(e, *float_plan(poly, e, a.mu, a.bits)) for e in tuples]
        float_s = (time.perf_counter() - t) / len(tuples)
        # The exact test on the corners and 200 random points of every float box.
        rows, owner = [], []
        for k, (e, box, _) in enumerate(boxes):
            if box is None:
                continue
            scale = 1 << a.bits
            samples = [[(lo if (c >> i) & 1 == 0 else hi) / scale for i, (lo, hi) in enumerate(box)] for c in range(8)]
            samples += [[rng.uniform(lo, hi) / scale for lo, hi in box] for _ in range(200)]
            for s in samples:
                vals = [repr(a.mu)]
                for edge, x in zip(e, s):
                    (px, py), (nx, ny) = contact(poly, edge, x)
                    vals += [repr(px), repr(py), repr(nx), repr(ny)]
                rows.append(f"r{len(rows)}," + ",".join(vals))
                owner.append(k)
        csv = os.path.join(tmp, name + ".csv")
        with open(csv, "w") as f:
            f.write("id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y\n" + "\n".join(rows) + "\n")
        verdicts = subprocess.run([a.bin, "check", csv], capture_output=True, text=True, check=True).stdout.splitlines()[1:]
        bad = {owner[i] for i, v in enumerate(verdicts) if v.split(",")[1] != "true"}
        with_box = sum(b is not None for _, b, _ in boxes)
        wider = sum(1 for k, (e, b, w) in enumerate(boxes) if b is not None and k not in bad and exact[e]["width"] is not None and w > exact[e]["width"] + 1e-12)
        narrower = sum(1 for e, b, w in boxes if b is not None and exact[e]["width"] is not None and w < exact[e]["width"] - 1e-12)
        no_exact = sum(1 for e, b, _ in boxes if b is not None and exact[e]["width"] is None)
        missed = sum(1 for e, b, _ in boxes if b is None and exact[e]["width"] is not None)
        print(f"{name}: {len(exact)} triples")
        print(f"  float (qhull grid)   {float_s * 1e3:10.1f} ms/tuple on {len(tuples)} random triples ({(1 << a.bits) - 1}^3 qhull calls each)")
        print(f"  forceclosure plan    {exact_s / len(exact) * 1e3:10.3f} ms/tuple on all {len(exact)} (one thread, process start included)")
        print(f"  float / exact        {float_s / (exact_s / len(exact)):10.0f}x")
        print(f"  float boxes: {with_box}; holding a grasp the exact test rejects: {len(bad)}; on tuples the exact planner finds no grid region on: {no_exact}; tuples with an exact region but no float box: {missed}; sound float boxes wider than the exact widest: {wider}, narrower: {narrower}")


if __name__ == "__main__":
    main()
