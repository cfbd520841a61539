"""Vehicle-cycles per second of hevsim.dask.sweep on a local cluster of 1 and
2 worker processes (one thread each), with the local hevsim.sweep on 1 and 2
threads beside it.

    PYTHONPATH=build/<dir>/python /usr/bin/python3 python/bench/dask_bench.py [DESIGNS] [REPEATS]

The designs are a grid over one vehicle file's test mass (hevsim.grid, sent
to the workers as spec dicts and built there), each run on the UDDS, HWFET,
US06 and LA92. Each figure is the best of REPEATS timed sweeps (the cluster
is started and warmed up before timing).
"""

import os
import sys
import time

import distributed

import hevsim
import hevsim.dask

DESIGNS = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
CYCLES = ["udds", "hwfet", "us06", "la92"]


def best_rate(run, runs_per_sweep):
    best = float("inf")
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        out = run()
        best = min(best, time.perf_counter() - t0)
        assert len(out) == runs_per_sweep
    return runs_per_sweep / best, best


def main():
    designs = hevsim.grid("2016_toyota_corolla_4cyl_2wd", [f"test_mass_kg=1100:1700:{DESIGNS}"])
    n_runs = len(designs) * len(CYCLES)
    print(f"{len(designs)} designs x {len(CYCLES)} cycles = {n_runs} vehicle-cycles; "
          f"{os.cpu_count()} cores; best of {REPEATS}")
    local = None
    for threads in (1, 2):
        rate, s = best_rate(lambda: hevsim.sweep(designs, CYCLES, threads=threads), n_runs)
        print(f"local hevsim.sweep, {threads} thread(s): {rate:8.0f} vehicle-cycles/s ({s:.2f} s)")
        local = local or hevsim.sweep(designs[:50], CYCLES, threads=1)
    for workers in (1, 2):
        with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                      dashboard_address=None, silence_logs=50) as cluster, \
                distributed.Client(cluster) as client:
            assert hevsim.dask.sweep(client, designs[:50], CYCLES) == local  # warm-up, and exact
            rate, s = best_rate(lambda: hevsim.dask.sweep(client, designs, CYCLES), n_runs)
            print(f"hevsim.dask.sweep, {workers} worker(s): {rate:8.0f} vehicle-cycles/s ({s:.2f} s)")


if __name__ == "__main__":
    main()
