"""Bad input arrives as hevsim.DataError (a ValueError) with the loader's message."""

import json
import os

import pytest

import hevsim
from conftest import DATA_DIR

CAR = os.path.join(DATA_DIR, "vehicles", "2016_toyota_corolla_4cyl_2wd.json")


def _spec():
    with open(CAR) as f:
        return json.load(f)


def test_data_error_is_a_value_error():
    assert issubclass(hevsim.DataError, ValueError)


def test_missing_vehicle_file(tmp_path):
    missing = str(tmp_path / "no_such_car.json")
    with pytest.raises(hevsim.DataError, match="no_such_car.json: cannot open file"):
        hevsim.load_vehicle(missing)


def test_bad_field_value_names_the_field():
    spec = _spec()
    spec["test_mass_kg"] = -5
    with pytest.raises(hevsim.DataError, match=r"field 'test_mass_kg' must be > 0, is -5"):
        hevsim.vehicle_from_dict(spec)
    spec = _spec()
    spec["engine"]["rated_power_kW"] = "lots"
    with pytest.raises(ValueError, match=r"engine\.rated_power_kW"):
        hevsim.load_vehicle(spec)


def test_unknown_field_names_it():
    spec = _spec()
    spec["wheel_radius_mm"] = 310
    with pytest.raises(hevsim.DataError, match="unknown field 'wheel_radius_mm'"):
        hevsim.vehicle_from_dict(spec, name="my_car")


def test_bad_file_content(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{ not json")
    with pytest.raises(hevsim.DataError, match="bad.json: not valid JSON"):
        hevsim.load_vehicle(bad)


def test_unknown_cycle_lists_the_names():
    with pytest.raises(hevsim.DataError, match=r"no_such_cycle: no such cycle file.*udds"):
        hevsim.simulate(CAR, "no_such_cycle")


def test_bad_cycle_arrays():
    with pytest.raises(hevsim.DataError, match="speed at sample 1"):
        hevsim.Cycle("bad", [0.0, -1.0, 0.0])


def test_grid_bad_path():
    with pytest.raises(hevsim.DataError, match="no field 'test_mass_lb'"):
        hevsim.grid(CAR, ["test_mass_lb=1000:2000:3"])


def test_data_dir_env(monkeypatch, tmp_path):
    monkeypatch.setenv("HEVSIM_DATA_DIR", str(tmp_path / "nowhere"))
    with pytest.raises(hevsim.DataError, match="HEVSIM_DATA_DIR"):
        hevsim.load_cycle("udds")
    monkeypatch.setenv("HEVSIM_DATA_DIR", DATA_DIR)
    assert hevsim.data_dir() == DATA_DIR


def test_grid_same_field_twice():
    with pytest.raises(hevsim.DataError, match="--set test_mass_kg: given twice"):
        hevsim.grid(CAR, ["test_mass_kg=1000:2000:3", "test_mass_kg=1500"])
