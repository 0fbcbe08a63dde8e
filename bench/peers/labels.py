#!/usr/bin/env python3
"""Labels a spatial grasp data set wants (force closure, the minimal friction, the L1
quality), per second: `forceclosure check` on one thread and on all cores, the Dask and
Ray pipelines of crates/forceclosure-py/examples on local two-worker clusters, and the
field's way (Dex-Net / graspnetAPI): qhull's epsilon plus a friction sweep of six
min-norm QP force-closure tests (cvxopt, threshold 1e-3) at mu = 0.2, 0.4, ..., 1.2.

The grasps are `forceclosure sample --spatial` rows (4 contacts x 8 sides, seed
`--seed`); the peers use rays about the same normals (`spatial.py`'s tangent formula,
not the library's: the same cones up to a rotation about each normal, which changes
neither the peers' time nor anything compared here). Times are end to end, process and
cluster start included, one run each; the pipelines' own time is also printed without
their start (a second run on a warm cluster is not attempted: each run starts its own).

With `--verdict-only` every front labels force closure alone (the peers: qhull's verdict
on the first 1,000 grasps), for runs of a million rows; either way each pipeline's output
is compared with `check`'s row for row and the mismatches counted.

Run by hand, in an environment with the package's test extra (forceclosure, dask, ray,
pandas) and scipy, cvxopt:
  python3 bench/peers/labels.py [--grasps 300] [--seed 9] [--verdict-only]
                                [--quality {all,epsilon-l1}] [--peer-sample K]
                                [--no-one-thread]

`--quality epsilon-l1` labels the quality with the L1 epsilon alone (`check
--quality=epsilon-l1`, the pipelines' `quality="epsilon-l1"`) instead of the three
measures; the peers compute qhull's epsilon either way. `--peer-sample K` times the
peers on the first K grasps only and scales their time to all of them (the friction-bin
comparison then covers those K): for runs of many rows. `--no-one-thread` skips the three
one-thread `check` runs (an hour on a million rows); the pipelines are then compared with
the all-cores run.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "crates", "forceclosure-py", "examples"))


def peer_contacts(r, sides=8):
    """A CSV row's contacts as `spatial.py`'s grasps hold them: `(p, n, tangents)`."""
    import numpy as np
    from spatial import tangents

    cs = []
    for i in range(1, 5):
        p = np.array([float(r[f"p{i}{a}"]) for a in "xyz"])
        n = np.array([float(r[f"n{i}{a}"]) for a in "xyz"])
        cs.append((p, n, tangents(n, sides)))
    return cs


def peer_labels(rows):
    """qhull's epsilon and a six-value QP friction sweep per grasp, graspnetAPI-style: the
    smallest mu of the grid that passes (or none)."""
    from spatial import qp_fc, wrenches
    from spatial_quality import qhull_quality, wrenches as unit_wrenches

    out = []
    for r in rows:
        cs = peer_contacts(r)
        eps, _, _ = qhull_quality(unit_wrenches(float(r["mu"]), cs))
        grid = next((m for m in (0.2, 0.4, 0.6, 0.8, 1.0, 1.2) if qp_fc(wrenches(m, cs))), None)
        out.append((eps, grid))
    return out


def peer_labels_qhull_only(rows):
    """qhull's force-closure verdict on the wrenches `spatial.py` builds."""
    from spatial import qhull_fc, wrenches

    for r in rows:
        qhull_fc(wrenches(float(r["mu"]), peer_contacts(r)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=300)
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--verdict-only", action="store_true")
    ap.add_argument("--quality", choices=["all", "epsilon-l1"], default="all")
    ap.add_argument("--peer-sample", type=int, default=0, help="peers on the first K grasps only, time scaled")
    ap.add_argument("--no-one-thread", action="store_true", help="skip the one-thread check runs")
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "forceclosure"))
    a = ap.parse_args()
    try:
        import dask_pipeline
        import ray_pipeline
        import scipy  # noqa: F401
        import cvxopt  # noqa: F401
    except ImportError as e:
        sys.exit(f"labels.py needs forceclosure, dask, ray, pandas, scipy and cvxopt importable: {e}")
    work = tempfile.mkdtemp()
    source = os.path.join(work, "grasps.csv")
    subprocess.run([a.bin, "sample", "--spatial", "--grasps", str(a.grasps), "--seed", str(a.seed),
                    "-o", source], check=True)
    n = a.grasps
    results = []

    def check(name, *flags):
        t0 = time.perf_counter()
        out = subprocess.run([a.bin, "check", source, "--format", "csv", *flags],
                             capture_output=True, text=True, check=True).stdout
        secs = time.perf_counter() - t0
        results.append((name, secs, None))
        return {r["id"]: r for r in csv.DictReader(out.splitlines())}

    extras = not a.verdict_only
    quality_flag = "--quality" if a.quality == "all" else f"--quality={a.quality}"
    quality = a.quality if extras else False
    flags = ["--min-mu", quality_flag] if extras else []
    what = "the three labels" if extras else "force closure"
    if not a.no_one_thread:
        ours = check("check --threads 1: force closure", "--threads", "1")
        if extras:
            check("check --threads 1: + --min-mu", "--threads", "1", "--min-mu")
            ours = check(f"check --threads 1: + --min-mu {quality_flag}", "--threads", "1", *flags)
    all_cores = check(f"check, all cores: {what}", *flags)
    if a.no_one_thread:
        ours = all_cores
    names = dask_pipeline.label_columns(extras, quality)
    mismatches = {}
    for name, run in (("Dask, 2 worker processes", lambda out: dask_pipeline.run(source, out, workers=2, min_mu=extras, quality=quality)),
                      ("Ray, 2 CPUs", lambda out: ray_pipeline.run(source, out, cpus=2, min_mu=extras, quality=quality))):
        out = os.path.join(work, name.split(",")[0])
        t0 = time.perf_counter()
        run(out)
        results.append((f"{name}: {what}", time.perf_counter() - t0, "cluster start included"))
        seen, bad = 0, 0
        for part in sorted(os.listdir(out)):
            with open(os.path.join(out, part), newline="") as f:
                for r in csv.DictReader(f):
                    seen += 1
                    want = ours[r["id"]]
                    for col in names[1:]:
                        got, exp = r[col], want[col]
                        if (got == "") != (exp == "") or (exp and col != "force_closure" and float(got) != float(exp)) \
                                or (col == "force_closure" and got != exp):
                            bad += 1
                            break
        mismatches[name] = (seen, bad)
    rows = list(csv.DictReader(open(source)))
    if extras:
        sample = rows[:a.peer_sample] if a.peer_sample else rows
        t0 = time.perf_counter()
        peers = peer_labels(sample)
        secs = (time.perf_counter() - t0) * n / len(sample)
        note = "one thread, Python" + (f"; first {len(sample):,}, scaled" if len(sample) < n else "")
        results.append(("qhull epsilon + 6 QP calls (mu 0.2..1.2)", secs, note))
    else:
        few = rows[:1000]
        t0 = time.perf_counter()
        peer_labels_qhull_only(few)
        secs = (time.perf_counter() - t0) * n / len(few)
        results.append(("qhull verdict alone (first 1,000, scaled)", secs, "one thread, Python"))
    print(f"{n} spatial grasps (4 x 8, `sample --spatial --seed {a.seed}`), labels per second:")
    for name, secs, note in results:
        print(f"  {name:46} {n / secs:10.1f} grasps/s  ({secs:.2f} s{'; ' + note if note else ''})")
    for name, (seen, bad) in mismatches.items():
        print(f"  {name}: {seen} rows written, {bad} differ from check's")
    if not extras:
        return
    # The field's friction label beside the exact one: the grid value the sweep reports
    # against the least grid value at or above the exact mu* (force closure at g iff
    # g >= mu_star_upper).
    grid = (0.2, 0.4, 0.6, 0.8, 1.0, 1.2)
    same = 0
    for p, r in zip(peers, rows):
        upper = ours[r["id"]]["mu_star_upper"]
        exact = next((g for g in grid if upper and g >= float(upper)), None)
        same += p[1] == exact
    failed = sum(p[0] is None for p in peers)
    print(f"  the sweep's friction bin equals the exact mu*'s on {same} of {len(peers)}; qhull failed on {failed}")

if __name__ == "__main__":
    main()
