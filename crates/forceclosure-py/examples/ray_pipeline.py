"""Label a grasp file with force closure on a Ray cluster (Ray Data).

    python ray_pipeline.py IN.csv OUT_DIR [--address ray://HOST:10001]

``ray.data.read_csv`` reads the data-set layout (pyarrow parses float64 exactly),
``map_batches`` hands pandas batches to the same ``label`` as the Dask pipeline, and
``write_csv`` writes ``id,force_closure`` per block. Without ``--address`` Ray starts on
this machine; with it, the same script runs on a multi-machine cluster (``ray start
--head`` on one machine, ``ray start --address HOST:6379`` on the others, each with
``pip install forceclosure``). Not run in CI (the Dask pipeline is); needs ``pip install
"ray[data]"``.
"""

from __future__ import annotations

import argparse
from typing import Optional

import ray  # type: ignore[import-not-found, unused-ignore]

from dask_pipeline import label


def run(source: str, out_dir: str, address: Optional[str] = None) -> None:
    ray.init(address=address)
    data = ray.data.read_csv(source)
    data.map_batches(label, batch_format="pandas").write_csv(out_dir)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("source")
    ap.add_argument("out_dir")
    ap.add_argument("--address")
    a = ap.parse_args()
    run(a.source, a.out_dir, a.address)


if __name__ == "__main__":
    main()
