"""The map benchmark on a dask LocalCluster of 2 worker processes (run by bench/map.sh).
A file, not stdin: spawned worker processes re-import the main module."""

import time

import cablerank
from dask.distributed import Client, LocalCluster


def main() -> None:
    robot = cablerank.Robot.load("examples/merlet2015-8cable.toml")
    grid = cablerank.Grid(x=(-6, 6, 121), y=(-4, 4, 81), z=2)
    t0 = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        t1 = time.perf_counter()
        m = cablerank.map(robot, grid, executor=client, chunk_size=500)
        t2 = time.perf_counter()
    print(
        "| `cablerank.map(robot, grid, executor=Client(LocalCluster(n_workers=2, threads_per_worker=1)), chunk_size=500)`, "
        f"RAYON_NUM_THREADS=1 in each worker | {t2 - t1:.1f} s (+ {t1 - t0:.1f} s to start the cluster) | {m.counts()['ok']} ok |"
    )


if __name__ == "__main__":
    main()
