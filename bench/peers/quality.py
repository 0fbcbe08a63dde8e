#!/usr/bin/env python3
"""Check `forceclosure check --quality` against scipy's qhull, by hand (not by CI).

For the valid rows of the classes random, polygon, origin_in_cone and wide_cone of the
public data set, builds the wrenches exactly as the library documents (reference point the
contacts' centroid, length the largest distance from it to a contact, unit normals, unit
normal force), takes the distance from the origin to the nearest facet plane of qhull's
hull (L1: the six edge wrenches; L-infinity: the 27 sums of one of {0, w+, w-} per contact)
and reports the largest relative difference; the same for the volume of the L1 hull.
  python3 bench/peers/quality.py [--data ../shared/data/grasps-public.csv] [--bin PATH]
"""
import argparse
import csv
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peers import ensure_venv, HERE  # noqa: E402


def wrenches(mu, contacts):
    import numpy as np

    pts = np.array([c[:2] for c in contacts])
    r = pts.mean(axis=0)
    length = max(np.hypot(*(p - r)) for p in pts) or 1.0
    out = []
    for x, y, nx, ny in contacts:
        s = max(abs(nx), abs(ny))
        ux, uy = nx / s, ny / s
        l = np.hypot(ux, uy)
        ux, uy = ux / l, uy / l
        pair = []
        for sign in (1.0, -1.0):
            fx, fy = ux - sign * mu * uy, uy + sign * mu * ux
            pair.append([fx, fy, ((x - r[0]) * fy - (y - r[1]) * fx) / length])
        out.append(pair)
    return out


def hull(points):
    import numpy as np
    from scipy.spatial import ConvexHull

    return ConvexHull(np.array(points))


def epsilon(points):
    import numpy as np

    return float(np.min(-hull(points).equations[:, 3]))


def main():
    ensure_venv()
    import itertools

    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default=os.path.join(HERE, "..", "..", "..", "shared", "data", "grasps-public.csv"))
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "forceclosure"))
    a = ap.parse_args()
    classes = {"random", "polygon", "origin_in_cone", "wide_cone"}
    out = subprocess.run([a.bin, "check", a.data, "--quality"], capture_output=True, text=True, check=True).stdout
    ours = {r["id"]: r for r in csv.DictReader(out.splitlines())}
    worst = {"l1": 0.0, "linf": 0.0, "volume": 0.0}
    compared = 0
    for row in csv.DictReader(open(a.data)):
        if row["class"] not in classes or row["expected"] != "true":
            continue
        mu = float(row["mu"])
        contacts = [[float(row[f"{k}{i}{c}"]) for k, c in (("p", "x"), ("p", "y"), ("n", "x"), ("n", "y"))] for i in (1, 2, 3)]
        w = wrenches(mu, contacts)
        l1 = epsilon([p for pair in w for p in pair])
        sums = [[sum(v[k] for v in choice) for k in range(3)] for choice in itertools.product(*[[[0, 0, 0], p, m] for p, m in w])]
        linf = epsilon(sums)
        got = ours[row["id"]]
        for key, ref in (("l1", l1), ("linf", linf)):
            mine = float(got[f"epsilon_{key}"])
            worst[key] = max(worst[key], abs(mine - ref) / ref)
        volume = hull([p for pair in w for p in pair]).volume
        worst["volume"] = max(worst["volume"], abs(float(got["l1_volume"]) - volume) / volume)
        compared += 1
    print(f"{compared} force-closure rows of {sorted(classes)}")
    print(f"  largest relative difference from qhull: epsilon_l1 {worst['l1']:.3e}, epsilon_linf {worst['linf']:.3e}, l1_volume {worst['volume']:.3e}")
    ok = max(worst.values()) <= 1e-9
    print("  within 1e-9" if ok else "  NOT within 1e-9")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
