"""The module's runs equal the library's own (hevsim_py_reference: io::load_vehicle,
build_vehicle, simulate() without a recorder) for every vehicle file on the
UDDS, bit for bit."""

import json
import math
import os
import pickle
import subprocess

import numpy as np
import pytest

import hevsim
from conftest import DATA_DIR


def _reference(program, cycle_args, vehicle_files):
    out = subprocess.run([program, *cycle_args, *vehicle_files], check=True, capture_output=True, text=True)
    records = json.loads(out.stdout)
    assert len(records) == len(vehicle_files)
    return dict(zip(vehicle_files, records))


@pytest.fixture(scope="module")
def udds_reference(reference_program, vehicle_files):
    return _reference(reference_program, [os.path.join(DATA_DIR, "cycles", "udds.csv")], vehicle_files)


def _same(a, b):
    # nlohmann::json writes an infinite or NaN double as null.
    if b is None:
        return a is None or not math.isfinite(a)
    return a == b


def _architecture(path):
    with open(path) as f:
        return json.load(f)["architecture"]


def _check_against_reference(results, files, reference):
    for path, r in zip(files, results):
        ref = reference[path]
        where = (os.path.basename(path), r.cycle)
        assert r.vehicle == ref["id"] and r.architecture == ref["architecture"], where
        # The run's own numbers: the same bits.
        for name in ("distance_m", "fuel_J", "fuel_L", "balance_residual"):
            assert _same(getattr(r, name), ref[name]), (where, name, getattr(r, name), ref[name])
        assert r.ledger == ref["ledger_J"], where
        assert r.limits == ref["limits"], where
        assert r.balance_residual < 1e-9, where
        # The figures, computed by hand in the reference from their definitions.
        want = ref["by_hand"]
        if want["mpge"] is None:
            assert not math.isfinite(r.mpge), (where, "mpge")
        else:
            assert r.mpge == pytest.approx(want["mpge"], rel=1e-12), (where, "mpge", r.mpge, want["mpge"])
        if "kWh_per_mi" in want:
            assert r.kWh_per_mi == pytest.approx(want["kWh_per_mi"], rel=1e-12), (where, "kWh_per_mi")
        else:
            assert r.kWh_per_mi is None, (where, "kWh_per_mi")
        if "delta_soc" in want:
            assert r.delta_soc == pytest.approx(want["delta_soc"], rel=1e-12, abs=1e-15), (where, "delta_soc")
        else:
            assert r.delta_soc is None, (where, "delta_soc")


def test_every_vehicle_file_matches_cpp_on_udds(vehicle_files, udds_reference):
    results = hevsim.sweep(vehicle_files, ["udds"], threads=2)
    assert len(results) == len(vehicle_files)
    _check_against_reference(results, vehicle_files, udds_reference)


def test_cold_start_ftp75_by_name_matches_cpp(reference_program, vehicle_files):
    # "ftp75" by name: its key-on file and a cold start, as the reference is told by hand.
    by_arch = {}
    for p in vehicle_files:
        by_arch.setdefault(_architecture(p), p)
    files = [by_arch[a] for a in ("conventional", "power_split", "battery_electric")]
    cycles = os.path.join(DATA_DIR, "cycles")
    reference = _reference(reference_program,
                           ["--name", "ftp75", "--key-on", os.path.join(cycles, "ftp75_key_on.csv"), "--cold-start",
                            os.path.join(cycles, "ftp75.csv")], files)
    assert all(ref["cold_start"] for ref in reference.values())
    results = hevsim.sweep(files, ["ftp75"], threads=2)
    assert [r.cycle for r in results] == ["ftp75"] * 3
    _check_against_reference(results, files, reference)


def test_simulate_equals_sweep_and_record(vehicle_files):
    v = hevsim.load_vehicle(vehicle_files[0])
    one = hevsim.simulate(v, "udds")
    assert one == hevsim.sweep([v], ["udds"], threads=1)[0]
    rec = one.record()
    assert rec["fuel_J"] == one.fuel_J and rec["figures"]["mpge"] == one.mpge
    assert rec["architecture"] == v.architecture


def test_names_paths_dicts_and_cycles_agree(vehicle_files):
    path = vehicle_files[0]
    name = os.path.splitext(os.path.basename(path))[0]
    with open(path) as f:
        spec = json.load(f)
    cycle_path = os.path.join(DATA_DIR, "cycles", "hwfet.csv")
    runs = [hevsim.simulate(path, "hwfet"), hevsim.simulate(name, cycle_path),
            hevsim.simulate(spec, hevsim.load_cycle("hwfet"))]
    assert [r.fuel_J for r in runs] == [runs[0].fuel_J] * 3
    assert "hwfet" in hevsim.cycle_names()


def test_trace(vehicle_files):
    cycle = hevsim.load_cycle("udds")
    r = hevsim.simulate(vehicle_files[0], cycle, trace=True)
    t = r.trace
    assert t["time_s"].dtype == np.float64 and len(t["time_s"]) == len(cycle)
    np.testing.assert_array_equal(t["speed_mps"], cycle.speed_mps)
    assert t["time_s"][-1] == cycle.duration_s
    assert any(k.startswith("source_fuel") for k in t)
    # Σ fuel power · dt is the run's fuel energy.
    assert np.sum(t["source_fuel_W"]) * cycle.dt_s == pytest.approx(r.fuel_J, rel=1e-12)
    df = r.trace_frame()
    assert list(df.columns) == list(t) and len(df) == len(cycle)
    assert hevsim.simulate(vehicle_files[0], cycle).trace is None
    assert r == hevsim.simulate(vehicle_files[0], cycle)  # tracing changes no number


def test_pickle_round_trips(vehicle_files):
    v = hevsim.load_vehicle(vehicle_files[1])
    r = hevsim.simulate(v, "udds", trace=True)
    r2 = pickle.loads(pickle.dumps(r))
    assert r2 == r and r2.ledger == r.ledger and r2.limits == r.limits and r2.mpge == r.mpge
    assert r2.trace.keys() == r.trace.keys()
    v2 = pickle.loads(pickle.dumps(v))
    assert v2.id == v.id and v2.json == v.json
    assert hevsim.simulate(v2, "udds") == hevsim.simulate(v, "udds")
    c = hevsim.load_cycle("ftp75")
    c2 = pickle.loads(pickle.dumps(c))
    assert c2.name == "ftp75" and c2.cold_start and c2.key_on == c.key_on
    np.testing.assert_array_equal(c2.speed_mps, c.speed_mps)


def test_grid_changes_the_field(vehicle_files):
    points = hevsim.grid(vehicle_files[0], ["test_mass_kg=1200:1800:3"])
    assert [p["test_mass_kg"] for p in points] == [1200.0, 1500.0, 1800.0]
    fuel = [r.fuel_J for r in hevsim.sweep(points, ["udds"])]
    assert fuel[0] < fuel[1] < fuel[2]


def test_cycle_from_arrays():
    c = hevsim.Cycle("ramp", np.concatenate([np.linspace(0, 20, 21), np.linspace(20, 0, 21)]), dt_s=1.0)
    assert len(c) == 42 and c.name == "ramp"
    r = hevsim.simulate(os.path.join(DATA_DIR, "vehicles", "2016_toyota_corolla_4cyl_2wd.json"), c)
    assert r.cycle == "ramp" and r.distance_m > 0
