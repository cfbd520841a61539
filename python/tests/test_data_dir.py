"""Where the package finds data/: the build tree's package the source tree's
(an absolute path CMake writes into hevsim/_paths.py); the installed one only
its installed share/hevsim; $HEVSIM_DATA_DIR before either. A Vehicle is
rebuilt from the data folder it was built with, or not at all."""

import os
import pickle
import shutil
import subprocess
import sys

import pytest

import hevsim
from conftest import DATA_DIR


def test_build_tree_package_uses_the_source_tree(monkeypatch):
    monkeypatch.delenv("HEVSIM_DATA_DIR", raising=False)
    assert hevsim._paths.DATA_DIR_IS_RELATIVE is False
    assert os.path.samefile(hevsim.data_dir(), DATA_DIR)


def _data_dir_of_installed(site, env_data=None):
    env = {k: v for k, v in os.environ.items() if k != "HEVSIM_DATA_DIR"}
    env["PYTHONPATH"] = site
    if env_data:
        env["HEVSIM_DATA_DIR"] = env_data
    code = ("import hevsim, sys\n"
            "try:\n    print(hevsim.__file__); print(hevsim.data_dir())\n"
            "except hevsim.DataError as e:\n    print('DataError:', e); sys.exit(3)\n")
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd="/")


def test_installed_package_uses_only_its_own_data(tmp_path):
    build, cmake = os.environ.get("HEVSIM_BUILD_DIR"), os.environ.get("HEVSIM_CMAKE")
    if not build or not cmake:
        pytest.fail("run through ctest, which sets HEVSIM_BUILD_DIR and HEVSIM_CMAKE")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], check=True, capture_output=True)
    site = str(prefix / os.environ.get("HEVSIM_PYTHON_INSTALL_DIR", "lib/python3/dist-packages"))
    share = prefix / "share" / "hevsim"
    out = _data_dir_of_installed(site)
    assert out.returncode == 0, out.stdout + out.stderr
    module_file, found = out.stdout.split()
    assert module_file.startswith(site)
    assert os.path.samefile(found, share)
    # Without it: an error naming the folder, not the source tree's data/.
    shutil.move(str(share), str(prefix / "share" / "moved"))
    out = _data_dir_of_installed(site)
    assert out.returncode == 3, out.stdout + out.stderr
    assert f"looked in: {share}/cycles (the installed one)" in out.stdout
    assert DATA_DIR not in out.stdout
    out = _data_dir_of_installed(site, env_data=DATA_DIR)
    assert out.returncode == 0 and out.stdout.split()[1] == DATA_DIR


def test_unpickled_vehicle_needs_the_data_folder_it_was_built_with(tmp_path):
    link = tmp_path / "data"
    os.symlink(DATA_DIR, link)
    v = hevsim.load_vehicle("2016_toyota_corolla_4cyl_2wd", data_dir=link)
    assert v.data_dir == str(link)
    state = pickle.dumps(v)
    assert pickle.loads(state).data_dir == str(link)
    os.remove(link)
    with pytest.raises(hevsim.DataError, match=rf"built with, {link}, has no cycles/ \(this process's data folder: "):
        pickle.loads(state)
