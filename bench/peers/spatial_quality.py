#!/usr/bin/env python3
"""Spatial L1 quality: `forceclosure check --quality` (one thread, parsing included)
against scipy's qhull (6D ConvexHull) on the same float wrenches, by hand (not by CI).

Random grasps of `--contacts` contacts with `--sides` tangents given explicitly (so that
both sides use the same rays), drawn as `spatial.py` draws its grasps: the wrenches are built as the library documents them
(`forceclosure::spatial::quality`: per unit normal force `n/|n| + mu t/|n|`, moments about
the contacts' centroid over the largest distance from it to a contact). qhull's epsilon is
the least `-offset` over its facets (scipy's unit normals), 0 when the origin is outside;
its volume scipy's. Prints the time a grasp of each and their ratio (medians of
`--repeat` runs of the same grasps), the largest relative difference of the epsilons and
volumes, and the grasps where qhull fails or disagrees in force closure (epsilon > 0).

  python3 bench/peers/spatial_quality.py [--grasps 500] [--contacts 4] [--sides 8]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peers import ensure_venv, HERE  # noqa: E402
from spatial import grasps  # noqa: E402


def wrenches(mu, cs):
    import numpy as np

    pts = np.array([c[0] for c in cs])
    r = pts.mean(axis=0)
    length = max(np.linalg.norm(p - r) for p in pts) or 1.0
    out = []
    for p, n, ts in cs:
        ln = np.linalg.norm(n)
        for t in ts:
            f = n / ln + mu * (np.array(t) / ln)
            out.append(np.concatenate([f, np.cross(p - r, f) / length]))
    return np.array(out)


def qhull_quality(w):
    from scipy.spatial import ConvexHull, QhullError

    try:
        h = ConvexHull(w)
    except (QhullError, ValueError) as e:
        return None, None, str(e).splitlines()[0] if str(e) else type(e).__name__
    eps = float(-h.equations[:, -1].max())
    return max(eps, 0.0), float(h.volume), None


def main():
    ensure_venv()
    import numpy as np

    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=500)
    ap.add_argument("--contacts", type=int, default=4)
    ap.add_argument("--sides", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "forceclosure"))
    a = ap.parse_args()
    gs = grasps(a.grasps, a.seed, a.contacts, a.sides)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "q.jsonl")
        with open(path, "w") as f:
            for i, (mu, cs) in enumerate(gs):
                row = {"id": f"q{i}", "mu": mu, "contacts": [
                    {"p": list(map(float, p)), "n": list(map(float, n)), "tangents": t}
                    for p, n, t in cs]}
                f.write(json.dumps(row) + "\n")
        ours_s, qhull_s = [], []
        for _ in range(a.repeat):
            t = time.perf_counter()
            out = subprocess.run([a.bin, "check", path, "--quality", "--threads", "1",
                                  "--format", "jsonl"], check=True, capture_output=True,
                                 text=True).stdout
            ours_s.append(time.perf_counter() - t)
            t = time.perf_counter()
            theirs = [qhull_quality(wrenches(mu, cs)) for mu, cs in gs]
            qhull_s.append(time.perf_counter() - t)
    rows = [json.loads(line) for line in out.splitlines()]
    ours_t = float(np.median(ours_s)) / a.grasps
    qhull_t = float(np.median(qhull_s)) / a.grasps
    print(f"{a.grasps} random grasps of {a.contacts} contacts x {a.sides} tangents, one thread, "
          f"median of {a.repeat} runs")
    print(f"  forceclosure check --quality  {ours_t * 1e3:9.3f} ms a grasp (parsing included)")
    print(f"  scipy ConvexHull (qhull, 6D)  {qhull_t * 1e3:9.3f} ms a grasp (wrenches and hull)")
    print(f"  ratio (qhull / forceclosure)  {qhull_t / ours_t:9.2f}x")
    worst_eps, worst_vol, fails, verdicts = 0.0, 0.0, [], []
    for row, (e, v, err) in zip(rows, theirs):
        if err is not None:
            fails.append((row["id"], err))
            continue
        ours_e, ours_v = row["epsilon_l1"], row["l1_volume"]
        if (ours_e > 0) != (e > 1e-12):
            verdicts.append((row["id"], row["force_closure"], ours_e, e))
            continue
        if ours_e > 0:
            worst_eps = max(worst_eps, abs(ours_e - e) / ours_e)
        worst_vol = max(worst_vol, abs(ours_v - v) / max(ours_v, 1e-300))
    fc = sum(1 for r in rows if r["force_closure"])
    print(f"  force closure (exact): {fc} of {len(rows)}")
    print(f"  largest relative difference: epsilon {worst_eps:.2e}, volume {worst_vol:.2e}")
    print(f"  qhull failed on {len(fails)}; its epsilon > 0 disagrees with the exact verdict on "
          f"{len(verdicts)}")
    for f in fails[:10]:
        print("    failed:", *f)
    for v in verdicts[:10]:
        print("    disagrees:", *v)


if __name__ == "__main__":
    main()
