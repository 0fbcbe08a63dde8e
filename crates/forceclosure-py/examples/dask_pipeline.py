"""Label a grasp file with force closure on a Dask cluster.

    python dask_pipeline.py 'parts/*.csv' OUT_DIR [--scheduler tcp://HOST:8786] [--workers 2]

The input is CSV in the public data set's layout (``id,mu,p1x,...,n3y``; other columns
are ignored), one file or a glob of parts; numbers are parsed with round-trip precision
(pandas' default from version 3 on; ``float_precision="round_trip"`` before), so every
float64 comes back exactly. Each partition is
decided by ``forceclosure.is_force_closure`` (one thread per worker; the workers are the
parallelism) and written as ``OUT_DIR/part-*.csv`` with ``id,force_closure``, where
``force_closure`` is ``true``, ``false`` or ``error`` (an invalid row, reported and
passed over, as ``forceclosure check`` does).

Without ``--scheduler`` it starts ``LocalCluster(processes=True)`` with ``--workers``
worker processes on this machine. To run on many machines, start ``dask scheduler`` on
one, ``dask worker tcp://HOST:8786`` on each of the others (each with ``pip install
forceclosure`` and the input path readable, e.g. on shared storage), and pass
``--scheduler tcp://HOST:8786``: the script is the same.
"""

from __future__ import annotations

import argparse
from typing import Optional

import numpy as np
import pandas as pd

import forceclosure as fc

COLUMNS = [f"{k}{i}{a}" for i in (1, 2, 3) for k, a in (("p", "x"), ("p", "y"), ("n", "x"), ("n", "y"))]


def label(frame: pd.DataFrame) -> pd.DataFrame:
    """``id,force_closure`` for one partition; invalid rows are marked ``error`` and the
    rest decided in one call."""
    contacts = frame[COLUMNS].to_numpy(dtype=np.float64).reshape(-1, 3, 4)
    mu = frame["mu"].to_numpy(dtype=np.float64)
    verdict = np.full(len(frame), "error", dtype=object)
    ok = np.ones(len(frame), dtype=bool)
    while True:
        rows = np.flatnonzero(ok)
        try:
            result = fc.is_force_closure(contacts[rows], mu[rows], threads=1)
        except fc.InvalidGraspError as e:
            assert e.index is not None
            ok[rows[e.index[0]]] = False
            continue
        verdict[rows] = np.where(np.asarray(result), "true", "false")
        break
    return pd.DataFrame({"id": frame["id"].to_numpy(), "force_closure": verdict})


def run(source: str, out_dir: str, scheduler: Optional[str] = None, workers: int = 2) -> int:
    """Labels `source` into `out_dir` on a cluster; returns the number of partitions."""
    import dask.dataframe as dd
    from dask.distributed import Client, LocalCluster

    cluster = (
        None
        if scheduler
        else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True)  # type: ignore[no-untyped-call]
    )
    with Client(scheduler or cluster) as client:  # type: ignore[no-untyped-call]
        # pandas 3 parses round trip by default and deprecates the argument.
        exact = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
        frame = dd.read_csv(source, dtype={"id": str}, keep_default_na=False,
                            na_values={c: ["nan"] for c in ["mu", *COLUMNS]}, **exact)
        meta = pd.DataFrame({"id": pd.Series(dtype=str), "force_closure": pd.Series(dtype=object)})
        labelled = frame.map_partitions(label, meta=meta)
        labelled.to_csv(f"{out_dir}/part-*.csv", index=False)
        parts: int = frame.npartitions
        assert len(client.scheduler_info()["workers"]) >= (1 if scheduler else workers)
    if cluster is not None:
        cluster.close()
    return parts


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("source")
    ap.add_argument("out_dir")
    ap.add_argument("--scheduler")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    parts = run(a.source, a.out_dir, a.scheduler, a.workers)
    print(f"{parts} partitions labelled into {a.out_dir}")


if __name__ == "__main__":
    main()
