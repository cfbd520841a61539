"""hevsim.dask.sweep on a local cluster of two worker processes equals the
local hevsim.sweep exactly."""

import json
import math
import os
import pickle
import struct

import pytest

import hevsim
import hevsim.dask
from conftest import DATA_DIR, VEHICLE_FILES

try:
    import distributed
except ImportError as e:  # scripts/deps installs it: a missing package is a failure, not a skip
    raise ImportError("the Dask test needs Debian's python3-distributed (scripts/deps installs it)") from e


NUMERIC_FIELDS = ("duration_s", "distance_m", "distance_km", "fuel_J", "fuel_L", "fuel_MJ", "L_per_100km", "mpge",
                  "mpg", "kWh_per_mi", "delta_soc", "initial_soc", "final_soc", "fuel_converter_J",
                  "machine_electrical_J", "balance_residual", "unserved_share")


def _bits(x):
    """`x` with every float as its 8 bytes (little-endian IEEE 754), so that
    == compares bit patterns (0.0 and -0.0 differ, a NaN equals the same NaN)."""
    if isinstance(x, float):
        return struct.pack("<d", x)
    if isinstance(x, dict):
        return {k: _bits(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_bits(v) for v in x]
    return x


def _every_number(r):
    """Every numeric field of a Result (and its ledger, limits and part lines), as bits."""
    out = {name: _bits(getattr(r, name)) for name in NUMERIC_FIELDS}
    for name in ("ledger", "limits", "part_ledger", "part_limits"):
        out[name] = _bits(getattr(r, name))
    return out


@pytest.fixture(scope="module")
def client():
    # Worker processes inherit the environment, PYTHONPATH included.
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=50)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_sweep_equals_local(client):
    with open(VEHICLE_FILES[2]) as f:
        spec = json.load(f)
    spec["id"] = "from_a_dict"
    vehicles = VEHICLE_FILES[:5] + [spec, hevsim.load_vehicle(VEHICLE_FILES[7])]
    cycles = ["udds", os.path.join(DATA_DIR, "cycles", "hwfet.csv"), hevsim.load_cycle("us06")]
    remote = hevsim.dask.sweep(client, vehicles, cycles, chunk_size=2)
    local = hevsim.sweep(vehicles, cycles)
    assert len(remote) == len(local) == len(vehicles) * len(cycles)
    for a, b in zip(remote, local):
        assert (a.vehicle, a.cycle) == (b.vehicle, b.cycle)
        assert a == b  # every field of the run
        assert _every_number(a) == _every_number(b), (a.vehicle, a.cycle)  # bit for bit
    # Ran on more than this process: the workers are other processes.
    pids = client.run(os.getpid)
    assert len(pids) == 2 and os.getpid() not in pids.values()


def test_dask_default_chunks_and_errors(client):
    remote = hevsim.dask.sweep(client, VEHICLE_FILES[:3], ["udds"])
    assert remote == hevsim.sweep(VEHICLE_FILES[:3], ["udds"])
    with pytest.raises(hevsim.DataError, match="no_such.json: cannot open file"):
        hevsim.dask.sweep(client, [os.path.join(DATA_DIR, "no_such.json")], ["udds"])
    # A file that does not load, in the third chunk: named by its index in the whole list.
    missing = os.path.join(DATA_DIR, "no_such.json")
    with pytest.raises(hevsim.DataError, match=r"sweep: vehicle 5 \(.*no_such\.json\): .*cannot open file"):
        hevsim.dask.sweep(client, VEHICLE_FILES[:5] + [missing], ["udds"], chunk_size=2)
    # A spec the loader rejects (an empty SoC window), in the third chunk.
    with open(os.path.join(DATA_DIR, "vehicles", "2016_ford_c_max_hev.json")) as f:
        spec = json.load(f)
    spec["id"] = "bad_window"
    spec["battery"]["soc_min"], spec["battery"]["soc_max"] = 0.6, 0.5
    with pytest.raises(hevsim.DataError, match=r"sweep: vehicle 4 \(<dict bad_window>\): .*soc"):
        hevsim.dask.sweep(client, VEHICLE_FILES[:4] + [spec], ["udds", "hwfet"], chunk_size=2)
    assert pickle.loads(pickle.dumps(remote[0])) == remote[0]
