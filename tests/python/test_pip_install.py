"""`pip install .` (pyproject.toml, setup.py): offline, with Debian's setuptools, into a
fresh virtual environment made with --system-site-packages; the installed module runs a
Mitsuba 3 script from another directory. HAZE_BUILD_DIR points setup.py at this build, so
the install copies the module built for these tests instead of building it again."""
import os
import pathlib
import subprocess
import sys
import venv

import pytest

from conftest import BINARY, SOURCE


def test_pip_installs_the_module_into_a_fresh_venv(tmp_path, fog_box_file):
    env_dir = tmp_path / "venv"
    venv.create(env_dir, system_site_packages=True, with_pip=False)
    python = env_dir / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["HAZE_BUILD_DIR"] = str(pathlib.Path(BINARY).resolve().parent)
    # Debian's pip, run by the environment's interpreter (the venv has no pip of its own).
    r = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-deps",
                        "--no-index", "--quiet", str(SOURCE)],
                       env=env, capture_output=True, text=True, cwd=tmp_path)
    if r.returncode != 0 and "No module named pip" in r.stderr:
        pytest.skip("no pip for this interpreter (Debian's python3-pip)")
    assert r.returncode == 0, r.stdout + r.stderr
    script = ("import haze as mi\n"
              "mi.set_variant('scalar_rgb')\n"
              "scene = mi.load_file(%r, res=8)\n"
              "img = mi.render(scene, spp=2)\n"
              "print(mi.__file__, img.shape)\n" % str(fog_box_file))
    r = subprocess.run([str(python), "-c", script], env=env, capture_output=True, text=True,
                       cwd=tmp_path, check=True)
    location, shape = r.stdout.split(" ", 1)
    assert location.startswith(str(env_dir)), location
    assert shape.strip() == "(8, 8, 3)"
