"""Sweeps over a Dask cluster: the design list is cut into chunks and each
chunk runs as one C++ ``hevsim.sweep`` on a worker.

    from distributed import Client
    import hevsim.dask
    client = Client("tcp://scheduler:8786")     # or Client(LocalCluster(...))
    results = hevsim.dask.sweep(client, ["car_a.json", spec_dict, vehicle], ["udds", "hwfet"])

What travels to the workers is data: vehicle file paths or names (read on
the worker: the files must be there too), spec dicts, or Vehicles (pickled
as their spec and rebuilt on the worker from the data folder they were
built with, which must be there at the same path); cycle names, paths or
Cycles. Errors name the job or vehicle by its index in the whole list.
Results come back as hevsim.Result (picklable, exact) in input order.
Workers need hevsim importable (PYTHONPATH or installed) and a data/ folder
(HEVSIM_DATA_DIR, or the one the module finds by itself).
"""

import math
import os

__all__ = ["sweep"]


def _portable(item):
    """What is sent for one vehicle or cycle: a path string, a dict or a picklable object."""
    return os.fspath(item) if isinstance(item, os.PathLike) else item


def _run_chunk(vehicles, cycles, threads, first_vehicle):
    # Runs on the worker: one C++ sweep per chunk. first_vehicle: the index of
    # the chunk's first vehicle in the whole list, so that a failed job (or a
    # vehicle that does not load) is named by its index there.
    import hevsim
    return hevsim._sweep(vehicles, cycles, threads, None, first_vehicle)


def sweep(client, vehicles, cycles, chunk_size=None, threads=1):
    """Every vehicle on every cycle, on the workers of `client`
    (distributed.Client); a list of Results, vehicle-major as hevsim.sweep.

    chunk_size: vehicles per task (default: the vehicles spread over two tasks
    per worker thread, so that a slow chunk does not leave the others idle).
    threads: C++ threads per task (1: one task per Dask worker thread; more
    only with workers started with fewer threads than cores).
    """
    vehicles = [_portable(v) for v in vehicles]
    cycles = [_portable(c) for c in cycles]
    if not vehicles or not cycles:
        return []
    if chunk_size is None:
        slots = max(1, sum(client.nthreads().values()))
        chunk_size = math.ceil(len(vehicles) / (2 * slots))
    chunk_size = int(chunk_size)
    if chunk_size < 1:
        raise ValueError(f"hevsim.dask.sweep: chunk_size must be >= 1, is {chunk_size}")
    starts = list(range(0, len(vehicles), chunk_size))
    chunks = [vehicles[i:i + chunk_size] for i in starts]
    # Scattered first, so that the designs travel as data, not inside the task graph;
    # pure=False: identical chunks are still separate tasks, each with its own results.
    sent = client.scatter(chunks, hash=False)
    futures = [client.submit(_run_chunk, ch, cycles, threads, first, pure=False)
               for ch, first in zip(sent, starts)]
    out = []
    for part in client.gather(futures):
        out.extend(part)
    return out
