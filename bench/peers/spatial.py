#!/usr/bin/env python3
"""Spatial force closure: scipy's qhull (6D ConvexHull) against `forceclosure check`, on
the same float wrenches.

Grasps of 4 contacts x 8 tangents: points uniform on the unit sphere, inward normals of
length in [0.5, 2], mu uniform in [0.2, 1] (the distribution of `forceclosure bench`'s
spatial line), the tangents written out in the JSON Lines so that both sides use the same
rays. Times per grasp:
  * qhull: scipy.spatial.ConvexHull of the 32 primitive wrenches (computed in float64, as
    users do), force closure iff every facet offset is negative (the origin strictly
    inside); a QhullError (flat input) counts as "not force closure" and is counted;
  * forceclosure: `forceclosure check --threads 1` on the JSON Lines, end to end (process
    start and parsing included);
and counts the grasps where qhull disagrees with the exact verdict.
Run by hand (not by CI):  python3 bench/peers/spatial.py [--grasps N] [--bin PATH]
It makes its own virtualenv with numpy and scipy under bench/peers/.venv on first use.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
VENV = os.path.join(HERE, ".venv")


def ensure_venv():
    py = os.path.join(VENV, "bin", "python")
    if sys.prefix == VENV:
        return
    try:
        import numpy  # noqa: F401
        import scipy  # noqa: F401
        return
    except ImportError:
        pass
    if not os.path.exists(py):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
        subprocess.check_call([py, "-m", "pip", "install", "-q", "numpy", "scipy"])
    os.execv(py, [py] + sys.argv)


def grasps(n, seed, contacts=4, sides=8):
    import numpy as np

    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        mu = float(rng.uniform(0.2, 1.0))
        cs = []
        for _ in range(contacts):
            while True:
                v = rng.uniform(-1.0, 1.0, 3)
                r2 = float(v @ v)
                if 1e-4 < r2 <= 1.0:
                    break
            p = v / np.sqrt(r2)
            n_ = -p * rng.uniform(0.5, 2.0)
            a = np.zeros(3)
            a[int(np.argmin(np.abs(n_)))] = 1.0
            u = np.cross(n_, a)
            u = u * (np.linalg.norm(n_) / np.linalg.norm(u))
            w = np.cross(n_, u) / np.linalg.norm(u)
            ang = 2 * np.pi * np.arange(sides) / sides
            t = np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * w
            cs.append((p.tolist(), n_.tolist(), t.tolist()))
        out.append((mu, cs))
    return out


def wrenches(mu, cs):
    import numpy as np

    rows = []
    for p, n_, ts in cs:
        p, n_ = np.array(p), np.array(n_)
        for t in ts:
            e = n_ + mu * np.array(t)
            rows.append(np.concatenate([e, np.cross(p, e)]))
    return np.array(rows)


def qhull_fc(w):
    from scipy.spatial import ConvexHull, QhullError

    try:
        h = ConvexHull(w)
    except QhullError:
        return None
    return bool((h.equations[:, -1] < 0).all())


def main():
    ensure_venv()
    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=2000)
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "forceclosure"))
    a = ap.parse_args()
    gs = grasps(a.grasps, 1)
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
        for i, (mu, cs) in enumerate(gs):
            f.write(json.dumps({"id": f"s{i}", "mu": mu, "contacts": [
                {"p": p, "n": n_, "tangents": t} for p, n_, t in cs]}) + "\n")
        path = f.name
    t0 = time.perf_counter()
    out = subprocess.run([a.bin, "check", path, "--threads", "1", "--format", "csv"],
                         capture_output=True, text=True, check=True).stdout
    ours_s = time.perf_counter() - t0
    exact = [line.split(",")[1] == "true" for line in out.splitlines()[1:]]
    t0 = time.perf_counter()
    hull = [qhull_fc(wrenches(mu, cs)) for mu, cs in gs]
    qhull_s = time.perf_counter() - t0
    os.unlink(path)
    failed = sum(h is None for h in hull)
    wrong = sum((h is not None) and (h != e) for h, e in zip(hull, exact))
    print(f"{a.grasps} grasps of 4 contacts x 8 tangents, {sum(exact)} force closure (exact)")
    print(f"  qhull (scipy ConvexHull, 6D)   {qhull_s / a.grasps * 1e6:10.1f} us a grasp; "
          f"wrong {wrong}, failed {failed}")
    print(f"  forceclosure check --threads 1 {ours_s / a.grasps * 1e6:10.1f} us a grasp "
          f"(process start and parsing included)")
    print(f"  qhull / forceclosure           {qhull_s / ours_s:10.1f}x")


if __name__ == "__main__":
    main()
