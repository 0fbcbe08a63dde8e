#!/usr/bin/env python3
"""Spatial force closure: scipy's qhull (6D ConvexHull), HiGHS (`scipy.optimize.linprog`)
and a Dex-Net-style min-norm QP (cvxopt) against `forceclosure check`, on the same float
wrenches.

Grasps of 4 contacts x 8 tangents: points uniform on the unit sphere, inward normals of
length in [0.5, 2], mu uniform in [0.2, 1] (the distribution of `forceclosure bench`'s
spatial line), the tangents written out in the JSON Lines so that both sides use the same
rays. Times per grasp:
  * qhull: scipy.spatial.ConvexHull of the 32 primitive wrenches (computed in float64, as
    users do), force closure iff every facet offset is negative (the origin strictly
    inside); a QhullError (flat input) counts as "not force closure" and is counted;
  * forceclosure: `forceclosure check --threads 1` on the JSON Lines, end to end (process
    start and parsing included);
  * forceclosure on spatial CSV: `forceclosure check --threads 1` on `--rows` rows (default
    100,000) of `forceclosure sample --spatial` (the same distribution, tangents computed
    from 8 sides), end to end;
and counts the grasps where each peer disagrees with the exact verdict. With
`../shared/data/spatial-public.jsonl` beside the project (or `--public PATH`), the peers'
errors per family of the public set against its exact labels (`--table`):
  * HiGHS: the LP `W lambda = 0`, `lambda >= 1` (feasible iff a strictly positive
    equilibrium exists) and numpy's `matrix_rank(W) == 6` (default tolerance);
  * QP (Dex-Net's test): min `|W lambda|^2` over `lambda >= 0`, `sum lambda = 1` (cvxopt),
    force closure when the minimum is below `1e-3`.
Run by hand (not by CI):  python3 bench/peers/spatial.py [--grasps N] [--rows N] [--table]
It makes its own virtualenv with numpy, scipy and cvxopt under bench/peers/.venv on first use.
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
        import cvxopt  # noqa: F401
        return
    except ImportError:
        pass
    if not os.path.exists(py):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
    subprocess.check_call([py, "-m", "pip", "install", "-q", "numpy", "scipy", "cvxopt"])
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
            cs.append((p.tolist(), n_.tolist(), tangents(n_, sides).tolist()))
        out.append((mu, cs))
    return out


def tangents(n_, sides):
    """`sides` tangents about the normal `n_`, each of its length, evenly spaced."""
    import numpy as np

    a = np.zeros(3)
    a[int(np.argmin(np.abs(n_)))] = 1.0
    u = np.cross(n_, a)
    u = u * (np.linalg.norm(n_) / np.linalg.norm(u))
    w = np.cross(n_, u) / np.linalg.norm(u)
    ang = 2 * np.pi * np.arange(sides) / sides
    return np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * w


def wrenches(mu, cs):
    import numpy as np

    rows = []
    for p, n_, ts in cs:
        p, n_ = np.array(p), np.array(n_)
        for t in ts:
            e = n_ + mu * np.array(t)
            rows.append(np.concatenate([e, np.cross(p, e)]))
    return np.array(rows)


def public_wrenches(g):
    """The float wrenches of a grasp of the public set's schema (own mu, edges, torsion)."""
    import numpy as np

    rows = []
    for c in g["contacts"]:
        p = np.array(c["p"], dtype=float)
        if "edges" in c:
            forces = [np.array(e, dtype=float) for e in c["edges"]]
        else:
            mu = c.get("mu", g.get("mu"))
            n_ = np.array(c["n"], dtype=float)
            forces = [n_ + mu * np.array(t, dtype=float) for t in c["tangents"]]
        for e in forces:
            rows.append(np.concatenate([e, np.cross(p, e)]))
        g_ = c.get("torsion", 0.0)
        if g_ > 0:
            n_ = np.array(c["n"], dtype=float)
            for s_ in (1.0, -1.0):
                rows.append(np.concatenate([np.zeros(3), s_ * g_ * n_]))
    return np.array(rows)


def highs_fc(w):
    """HiGHS: a strictly positive equilibrium (lambda >= 1 after scaling) and rank 6."""
    import numpy as np
    from scipy.optimize import linprog

    try:
        if np.linalg.matrix_rank(w) < 6:
            return False
        r = linprog(np.zeros(len(w)), A_eq=w.T, b_eq=np.zeros(6),
                    bounds=[(1.0, None)] * len(w), method="highs")
    except Exception:  # noqa: BLE001  (a failure of the peer is counted)
        return None
    if r.status == 0:
        return True
    if r.status == 2:
        return False
    return None


def qp_fc(w, threshold=1e-3):
    """Dex-Net's test: the min-norm point of the wrenches' convex hull below 1e-3."""
    import numpy as np
    import cvxopt

    cvxopt.solvers.options["show_progress"] = False
    m = len(w)
    try:
        P = cvxopt.matrix(w @ w.T + 1e-12 * np.eye(m))
        q = cvxopt.matrix(np.zeros(m))
        G = cvxopt.matrix(-np.eye(m))
        h = cvxopt.matrix(np.zeros(m))
        A = cvxopt.matrix(np.ones((1, m)))
        b = cvxopt.matrix(np.ones(1))
        sol = cvxopt.solvers.qp(P, q, G, h, A, b)
    except Exception:  # noqa: BLE001
        return None
    if sol["status"] != "optimal":
        return None
    lam = np.array(sol["x"]).ravel()
    return bool(np.linalg.norm(w.T @ lam) ** 2 < threshold)


def qhull_fc(w):
    from scipy.spatial import ConvexHull, QhullError

    try:
        h = ConvexHull(w)
    except QhullError:
        return None
    return bool((h.equations[:, -1] < 0).all())


def timed(f, items):
    t0 = time.perf_counter()
    out = [f(x) for x in items]
    return out, time.perf_counter() - t0


def tally(name, got, exact):
    wrong = sum((g is not None) and (g != e) for g, e in zip(got, exact))
    failed = sum(g is None for g in got)
    return wrong, failed


def error_table(path, labels_path, bin_):
    """The peers' wrong and failed verdicts per family of the public set."""
    import numpy as np  # noqa: F401

    rows = [json.loads(line) for line in open(path) if line.strip()]
    labels = {}
    for line in open(labels_path).read().splitlines()[1:]:
        i, v = line.split(",")
        labels[i] = v == "true"
    out = subprocess.run([bin_, "check", path, "--format", "csv"],
                         capture_output=True, text=True, check=True).stdout
    ours = {l.split(",")[0]: l.split(",")[1] for l in out.splitlines()[1:]}
    families = {}
    for g in rows:
        families.setdefault(g["id"].split("-")[1], []).append(g)
    print("| family | grasps | qhull wrong / failed | HiGHS wrong / failed | QP wrong / failed | forceclosure wrong |")
    print("|---|---|---|---|---|---|")
    totals = [0] * 8
    for fam in sorted(families):
        gs = families[fam]
        exact = [labels[g["id"]] for g in gs]
        ws = [public_wrenches(g) for g in gs]
        q = [qhull_fc(w) for w in ws]
        h = [highs_fc(w) for w in ws]
        d = [qp_fc(w) for w in ws]
        mine = sum((ours[g["id"]] == "true") != e for g, e in zip(gs, exact))
        cells = [tally("q", q, exact), tally("h", h, exact), tally("d", d, exact)]
        print(f"| {fam} | {len(gs)} | " + " | ".join(f"{a} / {b}" for a, b in cells) + f" | {mine} |")
        totals[0] += len(gs)
        for k, (a, b) in enumerate(cells):
            totals[1 + 2 * k] += a
            totals[2 + 2 * k] += b
        totals[-1] += mine
    print(f"| all | {totals[0]} | {totals[1]} / {totals[2]} | {totals[3]} / {totals[4]} | "
          f"{totals[5]} / {totals[6]} | {totals[-1]} |")


def main():
    ensure_venv()
    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=2000)
    ap.add_argument("--rows", type=int, default=100000)
    ap.add_argument("--table", action="store_true")
    ap.add_argument("--public", default=os.path.join(HERE, "..", "..", "..", "shared", "data",
                                                     "spatial-public.jsonl"))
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
    ws = [wrenches(mu, cs) for mu, cs in gs]
    hull, qhull_s = timed(qhull_fc, ws)
    few = ws[: max(1, a.grasps // 10)]
    lp, highs_s = timed(highs_fc, few)
    qp, qp_s = timed(qp_fc, few)
    os.unlink(path)
    csv_path = tempfile.mktemp(suffix=".csv")
    subprocess.run([a.bin, "sample", "--spatial", "--grasps", str(a.rows), "--seed", "2",
                    "-o", csv_path], check=True)
    t0 = time.perf_counter()
    subprocess.run([a.bin, "check", csv_path, "--threads", "1", "--format", "csv", "-o",
                    os.devnull], check=True, capture_output=True)
    csv_s = time.perf_counter() - t0
    os.unlink(csv_path)
    qhull_us = qhull_s / a.grasps * 1e6
    print(f"{a.grasps} grasps of 4 contacts x 8 tangents, {sum(exact)} force closure (exact)")
    for name, got, secs, n in [("qhull (scipy ConvexHull, 6D)", hull, qhull_s, a.grasps),
                               ("HiGHS (linprog) + rank", lp, highs_s, len(few)),
                               ("QP (cvxopt, Dex-Net 1e-3)", qp, qp_s, len(few))]:
        wrong, failed = tally(name, got, exact)
        print(f"  {name:32} {secs / n * 1e6:10.1f} us a grasp; wrong {wrong}, failed {failed}"
              f" (of {n})")
    per_json = ours_s / a.grasps * 1e6
    per_csv = csv_s / a.rows * 1e6
    print(f"  forceclosure check, JSON Lines  {per_json:10.1f} us a grasp "
          f"({a.grasps} rows with their 32 tangents; process start and parsing included)")
    print(f"  forceclosure check, spatial CSV {per_csv:10.1f} us a grasp "
          f"({a.rows} rows of `sample --spatial`, sides 8; end to end)")
    print(f"  qhull / check (JSON Lines)      {qhull_us / per_json:10.1f}x")
    print(f"  qhull / check (spatial CSV)     {qhull_us / per_csv:10.1f}x")
    labels = a.public.replace("spatial-public.jsonl", "spatial-public-labels.csv")
    if a.table:
        if os.path.exists(a.public) and os.path.exists(labels):
            error_table(a.public, labels, a.bin)
        else:
            print(f"SKIPPED the error table: {a.public} is not present")


if __name__ == "__main__":
    main()
