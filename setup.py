"""Builds airbrush's Python module with CMake for `pip install . --no-build-isolation`.

Debian 12 packages setuptools and pip but not scikit-build, so this build_ext drives CMake itself. It
configures a Release build of the module and the CLI (no tests, benchmarks or studio) in build-pip/cmake,
for the python running pip, and puts the module and the CLI program into the package (the CLI as
airbrush/_bin/airbrush, run by the `airbrush` command). With AIRBRUSH_CMAKE_BUILD_DIR=DIR it builds those
two targets in an existing CMake build folder instead (scripts/build's `build`, say), which is then a
no-op when that folder is up to date. AIRBRUSH_JOBS sets the build's parallelism.
"""

import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

# Not resolved: a tree of symlinks builds from where it is.
SOURCE_DIR = Path(os.path.abspath(os.path.dirname(__file__)))
PIP_BUILD_DIR = Path("build-pip")  # under the source tree and ignored by git, as build/ is


def project_version():
    """The version in CMakeLists.txt's project(), the one the CLI and the module report."""
    text = (SOURCE_DIR / "CMakeLists.txt").read_text()
    found = re.search(r"project\(airbrush VERSION ([0-9][0-9.]*)", text)
    if not found:
        sys.exit("airbrush: CMakeLists.txt: no project(airbrush VERSION ...) to take the version from")
    return found.group(1)


def fail(reason):
    """Stops the build with one line, as the CLI reports bad input."""
    sys.exit(f"airbrush: pip build: {reason}")


def cache_value(cache_file, key):
    """The value of KEY:TYPE=VALUE in a CMakeCache.txt, or None."""
    for line in cache_file.read_text().splitlines():
        if line.startswith(key + ":"):
            return line.split("=", 1)[1]
    return None


class CMakeBuild(build_ext):
    """Builds the module and the CLI with CMake and copies them into the package being built."""

    def build_extension(self, ext):
        if self.inplace:
            fail("editable installs are not supported: use PYTHONPATH=build/python with scripts/build's tree")
        build_dir = self.cmake_build_dir()
        jobs = os.environ.get("AIRBRUSH_JOBS", str(os.cpu_count() or 2))
        self.run_step(["cmake", "--build", str(build_dir), "-j", jobs, "--target", "airbrush_python", "airbrush"])
        module = build_dir / "python" / "airbrush" / ("_native" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not module.is_file():
            fail(f"{build_dir}: no {module.name}: that folder builds the module for another python than "
                 f"{sys.executable}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(module, target)
        program = target.parent / "_bin" / "airbrush"
        program.parent.mkdir(exist_ok=True)
        shutil.copy2(build_dir / "bin" / "airbrush", program)

    def cmake_build_dir(self):
        """The folder to build in: AIRBRUSH_CMAKE_BUILD_DIR as configured, or build-pip/cmake, configured here."""
        given = os.environ.get("AIRBRUSH_CMAKE_BUILD_DIR")
        if given:
            build_dir = Path(given).absolute()
            cache = build_dir / "CMakeCache.txt"
            if not cache.is_file():
                fail(f"AIRBRUSH_CMAKE_BUILD_DIR={given}: not a CMake build folder (no CMakeCache.txt); "
                     "run scripts/build first, or unset it to build here")
            if cache_value(cache, "AIRBRUSH_BUILD_PYTHON") not in ("ON", "TRUE", "1"):
                fail(f"AIRBRUSH_CMAKE_BUILD_DIR={given}: that build has the Python module turned off")
            return build_dir
        build_dir = (PIP_BUILD_DIR / "cmake").absolute()
        generator = ["-G", "Ninja"] if shutil.which("ninja") and not (build_dir / "CMakeCache.txt").exists() else []
        self.run_step(["cmake", "-S", str(SOURCE_DIR), "-B", str(build_dir), *generator,
                       "-DCMAKE_BUILD_TYPE=Release", "-DAIRBRUSH_BUILD_TESTS=OFF", "-DAIRBRUSH_BUILD_BENCH=OFF",
                       "-DAIRBRUSH_BUILD_STUDIO=OFF", f"-DPython_EXECUTABLE={sys.executable}"])
        return build_dir

    def run_step(self, command):
        print("airbrush:", " ".join(command), flush=True)
        if shutil.which(command[0]) is None:
            fail(f"{command[0]}: not found (scripts/setup installs what the build needs)")
        if subprocess.call(command) != 0:
            fail(f"{' '.join(command[:2])} failed (its output is above; pip shows it with -v)")


setup(
    version=project_version(),
    ext_modules=[Extension("airbrush._native", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own build and metadata folders, out of the source tree's way (build/ is CMake's).
    options={"build": {"build_base": str(PIP_BUILD_DIR / "setuptools")},
             "egg_info": {"egg_base": str(PIP_BUILD_DIR)}},
)
