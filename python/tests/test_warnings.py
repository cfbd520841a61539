"""Implausible inputs (vehicle/plausibility.hpp) arrive as hevsim.InputWarning when a
vehicle or cycle is loaded, and in every Result's .warnings; impossible ones
as DataError. The bounds are the library's; the values here are chosen by
hand to sit beyond them."""

import json
import os
import pickle
import warnings

import numpy as np
import pytest

import hevsim
from conftest import DATA_DIR

CAR = os.path.join(DATA_DIR, "vehicles", "2016_toyota_corolla_4cyl_2wd.json")


def _watts_spec():
    with open(CAR) as f:
        spec = json.load(f)
    spec["engine"]["rated_power_kW"] = 100000.0  # 100 kW written in W
    return spec


def _udds_times(factor):
    udds = hevsim.load_cycle("udds")
    return hevsim.Cycle(f"udds_x{factor}", np.asarray(udds.speed_mps) * factor, dt_s=udds.dt_s)


def test_input_warning_is_a_user_warning():
    assert issubclass(hevsim.InputWarning, UserWarning)


def test_watts_in_a_kw_field_warns_on_load_and_in_the_result():
    with pytest.warns(hevsim.InputWarning,
                      match=r"<dict 2016_toyota_corolla_4cyl_2wd>: field 'engine.rated_power_kW': "
                            r"100000 kW is above 1500 kW .*W in a kW field"):
        car = hevsim.vehicle_from_dict(_watts_spec())
    assert len(car.warnings) == 1
    r = hevsim.simulate(car, "udds")
    assert r.warnings == car.warnings
    assert r.record()["warnings"] == car.warnings
    assert pickle.loads(pickle.dumps(r)).warnings == car.warnings


def test_a_cycle_in_kmh_warns_and_ten_times_it_is_refused():
    # The UDDS peaks at 25.3 m/s (91.2 km/h): as km/h in an m/s column it
    # reads 91.2 m/s, above the 70 m/s bound; times 36 it is 912 m/s, above
    # the 150 m/s no road vehicle reaches.
    with pytest.warns(hevsim.InputWarning, match="km/h or mph in an m/s column") as made:
        kmh = _udds_times(3.6)
    assert made[0].filename == __file__  # attributed to the caller, not to hevsim's own code
    assert len(kmh.warnings) == 1
    assert "column speed_mps" in kmh.warnings[0] and "km/h or mph in an m/s column" in kmh.warnings[0]
    with pytest.raises(hevsim.DataError, match=r"udds_x36\.0: column speed_mps .* above 150 m/s"):
        _udds_times(36.0)
    # A run carries the vehicle's warnings, then the cycle's.
    with pytest.warns(hevsim.InputWarning):
        car = hevsim.vehicle_from_dict(_watts_spec())
    r = hevsim.simulate(car, kmh)
    assert r.warnings == car.warnings + kmh.warnings


def test_sweep_results_carry_their_own_warnings():
    with pytest.warns(hevsim.InputWarning):
        rs = hevsim.sweep([_watts_spec(), CAR], ["udds", "hwfet"], threads=2)
    assert [len(r.warnings) for r in rs] == [1, 1, 0, 0]


def test_no_vehicle_file_in_data_warns(vehicle_files):
    with warnings.catch_warnings():
        warnings.simplefilter("error", hevsim.InputWarning)
        for f in vehicle_files:
            assert hevsim.load_vehicle(f).warnings == [], f
        for name in ("udds", "hwfet", "us06", "ftp75"):
            assert hevsim.load_cycle(name).warnings == [], name


def test_warnings_point_at_the_callers_line():
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always", hevsim.InputWarning)
        hevsim.simulate(_watts_spec(), "udds")      # through load_vehicle and vehicle_from_dict
        hevsim.sweep([_watts_spec()], ["udds"])     # through _sweep
    assert len(seen) == 2
    assert all(w.filename == __file__ for w in seen), [w.filename for w in seen]


def test_a_result_pickled_by_an_older_version_is_refused():
    # Version 3 (the parts' counters carry their kind, a component's counters
    # are its part's) cannot read the layouts of versions 1 and 2.
    r = hevsim.simulate(CAR, "udds")
    state = r.__getstate__()
    assert state[0] == 3 and len(state) == 9
    old = hevsim.Result.__new__(hevsim.Result)
    for version, items in ((1, state[1:8]), (2, state[1:9])):
        with pytest.raises(RuntimeError, match="unknown pickle state"):
            old.__setstate__((version,) + tuple(items))
    again = hevsim.Result.__new__(hevsim.Result)
    again.__setstate__(state)
    assert again == r