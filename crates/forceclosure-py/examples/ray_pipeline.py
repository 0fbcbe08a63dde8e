"""Label a grasp file with force closure on a Ray cluster (Ray Data).

    python ray_pipeline.py IN.csv OUT_DIR [--address ray://HOST:10001] [--cpus 2]
                           [--min-mu] [--quality[=epsilon-l1]]

``ray.data.read_csv`` reads the data-set layout (pyarrow parses float64 exactly),
``map_batches`` hands pandas batches to the same ``label`` as the Dask pipeline, and
``write_csv`` writes ``id,force_closure`` (and with ``--min-mu``, ``--quality`` the
same further labels, see ``dask_pipeline``) per block (ids read as strings, as ``check``
reads them). Without ``--address`` Ray starts on this machine with ``--cpus`` CPUs (all of
them when not given); with it, the same script runs on a multi-machine cluster (``ray
start --head`` on one machine, ``ray start --address HOST:6379`` on the others, each with
``pip install forceclosure``). CI runs it on a local Ray of two CPUs against ``check``
(``tests/test_cluster.py``); it needs ``pip install "ray[data]"``.
"""

from __future__ import annotations

import argparse
from typing import Optional

import ray  # type: ignore[import-not-found, unused-ignore]

import dask_pipeline
from dask_pipeline import label


def run(
    source: str,
    out_dir: str,
    address: Optional[str] = None,
    cpus: Optional[int] = None,
    min_mu: bool = False,
    quality: dask_pipeline.Quality = False,
) -> None:
    """Labels `source` into CSV files under `out_dir`."""
    import pyarrow as pa  # type: ignore[import-untyped, unused-ignore]
    import pyarrow.csv as pacsv  # type: ignore[import-untyped, unused-ignore]

    # `label` lives in dask_pipeline: ship that module to the workers (on other machines
    # too), which do not share this script's import path.
    ray.init(
        address=address,
        num_cpus=None if address else cpus,
        include_dashboard=False,
        runtime_env={"py_modules": [dask_pipeline]},
    )
    try:
        # Ids stay text (a numeric-looking id must not become 7.0); "nan" stays NaN, so
        # that the library reports it.
        convert = pacsv.ConvertOptions(column_types={"id": pa.string()})
        data = ray.data.read_csv(source, convert_options=convert)
        if min_mu or quality:
            # Milliseconds a row: blocks of about 500 rows, so that a file of a few
            # thousand spreads over the CPUs (a file is read as one block).
            data = data.repartition(max(2, data.count() // 500))
        # (Ray's stub types a batch as any of its formats; `label` takes the pandas one.)
        labelled = data.map_batches(
            label,  # type: ignore[arg-type, unused-ignore]
            batch_format="pandas",
            fn_kwargs={"min_mu": min_mu, "quality": quality},
        )
        labelled.write_csv(out_dir)
    finally:
        ray.shutdown()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("source")
    ap.add_argument("out_dir")
    ap.add_argument("--address")
    ap.add_argument("--cpus", type=int)
    ap.add_argument("--min-mu", action="store_true", help="also the certified minimal friction")
    ap.add_argument("--quality", nargs="?", const="all", choices=list(dask_pipeline.QUALITY_MEASURES),
                    help="also the quality measures (=epsilon-l1: the L1 epsilon alone)")
    a = ap.parse_args()
    run(a.source, a.out_dir, a.address, a.cpus, a.min_mu, a.quality)


if __name__ == "__main__":
    main()
