#!/usr/bin/env python3
"""Time what users write today against `forceclosure check`, on the same grasps.

Generates grasps with the public data set's `random` distribution, then times per grasp:
  * qhull: scipy.spatial.ConvexHull of the six primitive wrenches, origin strictly inside;
  * highs: an LP with scipy's HiGHS (rank 3 and W lambda = 0 with every lambda >= 1);
  * forceclosure: `forceclosure check --threads 1` on the same grasps as CSV, end to end
    (process start and CSV parsing included);
  * and, in the same run, `forceclosure bench` (1,000,000 grasps of the same
    distribution): the test itself per grasp, one call at a time and through the batch
    API (one thread and all cores).
Run by hand (not by CI):  python3 bench/peers/peers.py [--grasps N] [--bin PATH]
It makes its own virtualenv with numpy and scipy under bench/peers/.venv on first use.
"""
import argparse
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
VENV = os.path.join(HERE, ".venv")


def ensure_venv():
    py = os.path.join(VENV, "bin", "python")
    if sys.prefix == VENV:
        return
    if not os.path.exists(py):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
        subprocess.check_call([py, "-m", "pip", "install", "-q", "numpy", "scipy"])
    os.execv(py, [py] + sys.argv)


def grasps(n, seed):
    import numpy as np

    rng = np.random.default_rng(seed)
    span = np.where(rng.random(n) < 0.5, 1.0, 10.0)
    mu = np.exp(rng.uniform(np.log(0.05), np.log(2.0), n))
    p = rng.uniform(-1, 1, (n, 3, 2)) * span[:, None, None]
    ang = rng.uniform(0, 2 * np.pi, (n, 3))
    ln = rng.uniform(0.1, 3.0, (n, 3))
    nrm = np.stack([ln * np.cos(ang), ln * np.sin(ang)], axis=-1)
    return mu, p, nrm


def wrenches(mu, p, n):
    import numpy as np

    perp = np.stack([-n[:, 1], n[:, 0]], axis=-1)
    out = []
    for s in (1.0, -1.0):
        e = n + s * mu * perp
        tau = p[:, 0] * e[:, 1] - p[:, 1] * e[:, 0]
        out.append(np.column_stack([e, tau]))
    return np.vstack(out)


def qhull_fc(w):
    import numpy as np
    from scipy.spatial import ConvexHull, QhullError

    try:
        h = ConvexHull(w)
    except (QhullError, ValueError):
        return False
    return bool(np.all(h.equations[:, 3] < -1e-12))


def lp_fc(w):
    from scipy.optimize import linprog

    if np.linalg.matrix_rank(w) < 3:
        return False
    r = linprog(np.zeros(len(w)), A_eq=w.T, b_eq=np.zeros(3), bounds=(1, None), method="highs")
    return r.status == 0


def main():
    ensure_venv()
    global np
    import numpy as np

    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "forceclosure"))
    a = ap.parse_args()
    mu, p, n = grasps(a.grasps, a.seed)
    ws = [wrenches(mu[i], p[i], n[i]) for i in range(a.grasps)]

    t = time.perf_counter()
    q = [qhull_fc(w) for w in ws]
    qhull_us = (time.perf_counter() - t) / a.grasps * 1e6
    t = time.perf_counter()
    l = [lp_fc(w) for w in ws]
    lp_us = (time.perf_counter() - t) / a.grasps * 1e6

    csv_path = os.path.join(HERE, ".grasps.csv")
    with open(csv_path, "w") as f:
        f.write("id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y\n")
        for i in range(a.grasps):
            vals = [repr(float(mu[i]))]
            for k in range(3):
                vals += [repr(float(p[i, k, 0])), repr(float(p[i, k, 1])), repr(float(n[i, k, 0])), repr(float(n[i, k, 1]))]
            f.write(f"g{i}," + ",".join(vals) + "\n")
    t = time.perf_counter()
    out = subprocess.run([a.bin, "check", csv_path, "--threads", "1"], capture_output=True, text=True, check=True).stdout
    ours_us = (time.perf_counter() - t) / a.grasps * 1e6
    ours = [line.split(",")[1] == "true" for line in out.splitlines()[1:]]

    print(f"{a.grasps} random grasps, seed {a.seed}")
    print(f"  scipy ConvexHull (qhull) {qhull_us:10.2f} us/grasp   agrees with forceclosure on {sum(x == y for x, y in zip(q, ours))}")
    print(f"  scipy linprog (HiGHS)    {lp_us:10.2f} us/grasp   agrees with forceclosure on {sum(x == y for x, y in zip(l, ours))}")
    print(f"  forceclosure check       {ours_us:10.3f} us/grasp   (one thread, process start and CSV parsing included)")
    print(f"  qhull / forceclosure     {qhull_us / ours_us:10.0f}x")
    print(f"  HiGHS / forceclosure     {lp_us / ours_us:10.0f}x")
    # The text report: its `batch` line (the one-thread batch API) has no --json key.
    report = subprocess.run([a.bin, "bench"], capture_output=True, text=True, check=True).stdout
    figures = {}
    for line in report.splitlines():
        words = line.split()
        # `batch / floor` shares its first word with `batch`: take only figures.
        if len(words) >= 2 and words[0] in ("dual_plane", "batch", "batch_parallel") and words[1] != "/":
            figures[words[0]] = float(words[1])
    for name, key in (
        ("dual_plane (one thread)", "dual_plane"),
        ("batch (one thread)", "batch"),
        ("batch_parallel (all cores)", "batch_parallel"),
    ):
        ns = figures[key]
        print(f"  {name:26} {ns:8.1f} ns/grasp: qhull {qhull_us * 1e3 / ns:8.0f}x, HiGHS {lp_us * 1e3 / ns:8.0f}x")

if __name__ == "__main__":
    main()
