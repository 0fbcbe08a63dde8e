"""Label a grasp file with force closure on a Dask cluster.

    python dask_pipeline.py 'parts/*.csv' OUT_DIR [--scheduler tcp://HOST:8786] [--workers 2]
                            [--min-mu] [--quality[=epsilon-l1]]

The input is CSV in the public data set's layout (``id,mu,p1x,...,n3y``; other columns
are ignored), or spatial CSV as ``forceclosure check`` reads it (``id,mu,p1x,p1y,p1z,
n1x,n1y,n1z,...`` for any number of contacts, optional ``sides`` and ``torsion``
columns), one file or a glob of parts; numbers are parsed with round-trip precision
(pandas' default from version 3 on; ``float_precision="round_trip"`` before), so every
float64 comes back exactly. Each partition is
decided by ``forceclosure.is_force_closure`` (``forceclosure.spatial.is_force_closure``
for spatial rows) (one thread per worker; the workers are the
parallelism) and written as ``OUT_DIR/part-*.csv`` with ``id,force_closure``, where
``force_closure`` is ``true``, ``false`` or ``error`` (an invalid row, reported and
passed over, as ``forceclosure check`` does). With ``--min-mu`` and ``--quality`` the
labels a data set wants in the same pass, in ``check``'s columns and with its values bit
for bit (empty where ``check`` leaves them empty): ``mu_star_lower, mu_star_upper,
mu_scale_lower, mu_scale_upper`` (the certified minimal friction, ``forceclosure.
min_friction`` / ``forceclosure.spatial.min_friction``) and ``epsilon_l1, epsilon_linf,
l1_volume`` (``forceclosure.quality`` / ``forceclosure.spatial.quality``); with
``--quality=epsilon-l1`` the column ``epsilon_l1`` alone, as ``check
--quality=epsilon-l1`` (``forceclosure.spatial.epsilon_l1``: a data set's quality label,
about 20 times cheaper a spatial row). Spatial quality costs milliseconds a grasp, minimal
friction milliseconds too (more for grasps whose critical friction is at the rounding
level): the cluster is for those.

Without ``--scheduler`` it starts ``LocalCluster(processes=True)`` with ``--workers``
worker processes on this machine. To run on many machines, start ``dask scheduler`` on
one, ``dask worker tcp://HOST:8786`` on each of the others (each with ``pip install
forceclosure`` and the input path readable, e.g. on shared storage), and pass
``--scheduler tcp://HOST:8786``: the script is the same.
"""

from __future__ import annotations

import argparse
import glob
from functools import partial
from typing import Any, Callable, Dict, List, Optional, Union

import numpy as np
import pandas as pd

import forceclosure as fc
import forceclosure.spatial as fs

COLUMNS = [f"{k}{i}{a}" for i in (1, 2, 3) for k, a in (("p", "x"), ("p", "y"), ("n", "x"), ("n", "y"))]


def spatial_columns(names: List[str]) -> List[str]:
    """The contact columns of a spatial header: ``p{i}x .. n{i}z`` while ``p{i}z`` is there."""
    out = []
    i = 1
    while f"p{i}z" in names:
        out += [f"{k}{i}{a}" for k in "pn" for a in "xyz"]
        i += 1
    return out


def decide(ok: "np.ndarray[Any, Any]", verdict: "np.ndarray[Any, Any]",
           call: "Callable[[np.ndarray[Any, Any]], Any]") -> None:
    """Verdicts of the rows still ``ok``, in one call; an invalid row is marked ``error``
    (left out) and the call repeated on the rest."""
    while True:
        rows = np.flatnonzero(ok)
        if len(rows) == 0:
            return
        try:
            result = call(rows)
        except fc.InvalidGraspError as e:
            assert e.index is not None
            ok[rows[e.index[0]]] = False
            continue
        verdict[rows] = np.where(np.asarray(result), "true", "false")
        return


MIN_MU = ["mu_star_lower", "mu_star_upper", "mu_scale_lower", "mu_scale_upper"]
QUALITY = ["epsilon_l1", "epsilon_linf", "l1_volume"]
#: ``check --quality[=MEASURES]``'s choices and the columns each writes.
QUALITY_MEASURES = {"all": QUALITY, "epsilon-l1": QUALITY[:1]}
Quality = Union[bool, str, None]


def quality_columns(quality: Quality) -> List[str]:
    """The quality columns asked for: none (``False``, ``None``), the three (``True``,
    ``"all"``) or the L1 epsilon alone (``"epsilon-l1"``), as ``check --quality``,
    ``--quality=epsilon-l1``."""
    if quality is None or quality is False:
        return []
    if quality is True:
        return QUALITY
    if quality not in QUALITY_MEASURES:
        raise ValueError(f"quality: {quality!r} is not one of {', '.join(QUALITY_MEASURES)}")
    return QUALITY_MEASURES[quality]


def label_columns(min_mu: bool = False, quality: Quality = False) -> List[str]:
    """The columns ``label`` writes, in ``check``'s order."""
    return ["id", "force_closure"] + (MIN_MU if min_mu else []) + quality_columns(quality)


def _put_min_mu(extra: Dict[str, Any], rows: "np.ndarray[Any, Any]", r: Any) -> None:
    """A ``MinFriction`` batch into the columns ``check --min-mu`` uses for its question."""
    scale = np.asarray(r.question) == "scale_of_each_contacts_mu"
    for which, names in ((~scale, MIN_MU[:2]), (scale, MIN_MU[2:])):
        extra[names[0]][rows[which]] = np.asarray(r.lower)[which]
        extra[names[1]][rows[which]] = np.asarray(r.upper)[which]


def _put_quality(extra: Dict[str, Any], rows: "np.ndarray[Any, Any]", q: Dict[str, Any]) -> None:
    """The measures of ``q`` (name to batch) that are columns of ``extra``."""
    for name, values in q.items():
        if name in extra:
            extra[name][rows] = np.asarray(values)


def label(frame: pd.DataFrame, min_mu: bool = False, quality: Quality = False) -> pd.DataFrame:
    """``label_columns(min_mu, quality)`` for one partition; invalid rows are marked
    ``error`` (their other labels empty) and the rest decided in one call a label (one
    per number of sides, for spatial rows)."""
    epsilon_alone = quality_columns(quality) == QUALITY[:1]
    verdict = np.full(len(frame), "error", dtype=object)
    extra = {name: np.full(len(frame), np.nan) for name in label_columns(min_mu, quality)[2:]}
    names = list(frame.columns)
    if "p1z" in names:
        cols = spatial_columns(names)
        contacts = frame[cols].to_numpy(dtype=np.float64).reshape(len(frame), -1, 6)
        d = contacts.shape[1]
        own = [f"mu{i}" for i in range(1, d + 1)]
        mu = (frame[own] if all(m in names for m in own) and "mu" not in names
              else frame[["mu"]]).to_numpy(dtype=np.float64)
        torsion = (frame["torsion"].to_numpy(dtype=np.float64) if "torsion" in names
                   else np.zeros(len(frame)))
        sides = (frame["sides"].to_numpy(dtype=np.float64) if "sides" in names
                 else np.full(len(frame), 8.0))
        # A number of sides that is not a whole number is an error of its row.
        whole = np.isfinite(sides) & (sides == np.floor(sides)) & (sides >= 0) & (sides <= 65536)
        for k in np.unique(sides[whole]):
            ok = whole & (sides == k)

            def args(rows: "np.ndarray[Any, Any]", k: float = float(k)) -> Dict[str, Any]:
                m = mu[rows] if mu.shape[1] > 1 else mu[rows, 0]
                return dict(contacts=contacts[rows], mu=m, sides=int(k), torsion=torsion[rows], threads=1)

            decide(ok, verdict, lambda rows: fs.is_force_closure(**args(rows)))
            rows = np.flatnonzero(ok)
            if min_mu and len(rows):
                _put_min_mu(extra, rows, fs.min_friction(**args(rows)))
            if epsilon_alone and len(rows):
                _put_quality(extra, rows, {"epsilon_l1": fs.epsilon_l1(**args(rows))})
            elif quality and len(rows):
                _put_quality(extra, rows, fs.quality(**args(rows))._asdict())
        return pd.DataFrame({"id": frame["id"].to_numpy(), "force_closure": verdict, **extra})
    planar = frame[COLUMNS].to_numpy(dtype=np.float64).reshape(-1, 3, 4)
    shared = frame["mu"].to_numpy(dtype=np.float64)
    ok = np.ones(len(frame), dtype=bool)
    decide(ok, verdict, lambda rows: fc.is_force_closure(planar[rows], shared[rows], threads=1))
    rows = np.flatnonzero(ok)
    if min_mu and len(rows):
        _put_min_mu(extra, rows, fc.min_friction(planar[rows], shared[rows], threads=1))
    if quality and len(rows):
        # (Microseconds a grasp for the three: the epsilon alone is the same call.)
        _put_quality(extra, rows, fc.quality(planar[rows], shared[rows], threads=1)._asdict())
    return pd.DataFrame({"id": frame["id"].to_numpy(), "force_closure": verdict, **extra})


def run(
    source: str,
    out_dir: str,
    scheduler: Optional[str] = None,
    workers: int = 2,
    min_mu: bool = False,
    quality: Quality = False,
) -> int:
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
        # "nan" is NaN in the number columns (the library reports it), text in the ids.
        first = sorted(glob.glob(source))[0]
        with open(first) as f:
            header = [c.strip() for c in f.readline().rstrip("\r\n").split(",")]
        # Minimal friction and quality take milliseconds a row: partitions of about 500
        # rows then, so that a file of a few thousand spreads over the workers (Dask's
        # 64 MB blocks would be one partition).
        blocksize = "256kB" if min_mu or quality else "64MB"
        frame = dd.read_csv(source, dtype={"id": str}, keep_default_na=False, assume_missing=True,
                            na_values={c: ["nan"] for c in header if c != "id"}, blocksize=blocksize,
                            **exact)
        meta = pd.DataFrame(
            {
                "id": pd.Series(dtype=str),
                "force_closure": pd.Series(dtype=object),
                **{name: pd.Series(dtype=np.float64) for name in label_columns(min_mu, quality)[2:]},
            }
        )
        labelled = frame.map_partitions(partial(label, min_mu=min_mu, quality=quality), meta=meta)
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
    ap.add_argument("--min-mu", action="store_true", help="also the certified minimal friction")
    ap.add_argument("--quality", nargs="?", const="all", choices=list(QUALITY_MEASURES),
                    help="also the quality measures (=epsilon-l1: the L1 epsilon alone)")
    a = ap.parse_args()
    parts = run(a.source, a.out_dir, a.scheduler, a.workers, a.min_mu, a.quality)
    print(f"{parts} partitions labelled into {a.out_dir}")


if __name__ == "__main__":
    main()
