"""Builds boidloop._boidloop with the project's CMake build (same flags, so the same bits as the
`boidloop` command) and packages it with python/boidloop. See docs/python.md.

BOIDLOOP_BUILD_DIR=<a configured build tree> (e.g. build/release) packages the module of that
tree, brought up to date with `cmake --build`, instead of configuring a build of its own."""

import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


def configure(build_dir):
    command = [
        "cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
        "-DBOIDLOOP_TESTS=OFF", "-DBOIDLOOP_BENCH=OFF", "-DBOIDLOOP_PYTHON_MODULE=ON",
        f"-DPython_EXECUTABLE={sys.executable}",
    ]
    if shutil.which("ninja"):
        command += ["-G", "Ninja"]
    subprocess.run(command, check=True)


def built_module(build_dir):
    """The one _boidloop*.so of a build tree, after building the target."""
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
    subprocess.run(["cmake", "--build", str(build_dir), "--target", "_boidloop", "-j", jobs],
                   check=True)
    # The name carries the ABI (_boidloop.cpython-311-x86_64-linux-gnu.so): a module built for
    # another Python is not found rather than installed.
    name = "_boidloop" + sysconfig.get_config_var("EXT_SUFFIX")
    module = build_dir / "python" / "boidloop" / name
    if not module.is_file():
        raise RuntimeError(f"{module}: not built; is {build_dir} configured with "
                           f"-DPython_EXECUTABLE={sys.executable}?")
    return module


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        given = os.environ.get("BOIDLOOP_BUILD_DIR")
        if given:
            build_dir = pathlib.Path(given).resolve()
            if not (build_dir / "CMakeCache.txt").is_file():
                raise RuntimeError(f"BOIDLOOP_BUILD_DIR = {given}: not a configured CMake build "
                                   "tree (no CMakeCache.txt)")
        else:
            build_dir = pathlib.Path(self.build_temp).resolve() / "cmake"
            configure(build_dir)
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built_module(build_dir), target)


setup(ext_modules=[CMakeExtension("boidloop._boidloop")], cmdclass={"build_ext": CMakeBuild})
