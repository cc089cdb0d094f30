"""`pip install .` for the haze Python module (pyproject.toml): CMake builds the extension
module (the target haze_python), which is installed with the package's Python files.

The build goes to build-pip/ with the interpreter pip runs; HAZE_BUILD_DIR=DIR takes an
existing CMake build directory instead (its module must have been configured for the
same Python), so that an installed copy of a developer's build takes seconds.
"""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = pathlib.Path(__file__).resolve().parent


class BuildWithCMake(build_py):
    def run(self):
        super().run()  # the package's .py files into build_lib/haze
        build = os.environ.get("HAZE_BUILD_DIR")
        if build:
            build = pathlib.Path(build).resolve()
        else:
            build = ROOT / "build-pip" / "cmake"
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), *generator,
                                   "-DCMAKE_BUILD_TYPE=Release",
                                   "-DHAZE_PYTHON_EXECUTABLE=" + sys.executable])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "haze_python", "-j",
                               str(os.cpu_count() or 2)])
        modules = list((build / "python" / "haze").glob("_haze*.so"))
        if not modules:
            sys.exit("setup.py: CMake built no module in %s" % (build / "python" / "haze"))
        for module in modules:
            shutil.copy2(module, pathlib.Path(self.build_lib) / "haze" / module.name)


class BinaryDistribution(Distribution):
    """A wheel for one platform and Python: it holds a compiled module."""

    def has_ext_modules(self):
        return True


os.makedirs(ROOT / "build-pip", exist_ok=True)  # egg_info writes its metadata there
setup(packages=["haze"], package_dir={"haze": "src/python/haze"},
      cmdclass={"build_py": BuildWithCMake}, distclass=BinaryDistribution,
      options={"build": {"build_base": "build-pip/setuptools"},
               "egg_info": {"egg_base": "build-pip"}})
