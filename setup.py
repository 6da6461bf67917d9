"""The build step of pyproject.toml: the package is what the project's CMake builds and installs, never a
second build description. build_py configures BUILD_DIR (build/pip, or $BLOCKSIM_CMAKE_BUILD_DIR) for the
interpreter that runs pip, builds the target blocksim_python ($BLOCKSIM_CMAKE_JOBS jobs, default 2), runs
`cmake --install BUILD_DIR --component python` into a temporary prefix and copies its blocksim/ (the
extension, the Python files, the stubs, the robot files) into the wheel."""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_py):
    def run(self):
        build_dir = os.environ.get("BLOCKSIM_CMAKE_BUILD_DIR", os.path.join(ROOT, "build", "pip"))
        jobs = os.environ.get("BLOCKSIM_CMAKE_JOBS", "2")
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                               "-DBLOCKSIM_TESTS=OFF", "-DBLOCKSIM_PYTHON=ON",
                               "-DPython_EXECUTABLE=" + sys.executable])
        if subprocess.call(["cmake", "--build", build_dir, "-j", jobs, "--target", "blocksim_python"]) != 0:
            sys.exit("blocksim: the CMake build of the Python module failed (is pybind11-dev installed? "
                     "see the configure output above)")
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.check_call(["cmake", "--install", build_dir, "--component", "python", "--prefix", prefix])
            found = glob.glob(os.path.join(prefix, "lib", "python*", "site-packages", "blocksim"))
            if len(found) != 1:
                sys.exit("blocksim: cmake --install put no single blocksim/ under %s" % prefix)
            dest = os.path.join(self.build_lib, "blocksim")
            shutil.rmtree(dest, ignore_errors=True)
            shutil.copytree(found[0], dest)


class BinaryDistribution(Distribution):
    """The wheel holds a compiled extension: tagged for this interpreter and platform, not pure Python."""

    def has_ext_modules(self):
        return True


# setuptools' own scratch (build/lib, build/bdist.*, blocksim.egg-info) goes below build/pip, not into a build/
# that may be the user's CMake build or the source tree.
setup(cmdclass={"build_py": CMakeBuild}, distclass=BinaryDistribution, packages=["blocksim"],
      package_dir={"blocksim": "python/blocksim"},
      options={"build": {"build_base": os.path.join("build", "pip", "setuptools")},
               "egg_info": {"egg_base": os.path.join("build", "pip")}})
