"""Builds boidloop._boidloop with the project's CMake build (same flags, so the same bits as the
`boidloop` command) and packages it with python/boidloop. See docs/python.md.

The build tree it uses, first found:
  BOIDLOOP_BUILD_DIR=<a configured build tree>   that tree (an error if it is not one);
  build/release of this checkout                 when configured (`cmake --preset release`) for
                                                 this Python: a built checkout installs in seconds;
  a tree of its own under build/temp.*           configured and built here (minutes).
The tree is brought up to date with `cmake --build --target _boidloop` (nothing to do when built)."""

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


def module_name():
    # The name carries the ABI (_boidloop.cpython-311-x86_64-linux-gnu.so): a module built for
    # another Python is not found rather than installed.
    return "_boidloop" + sysconfig.get_config_var("EXT_SUFFIX")


def cache_value(build_dir, key):
    """The value of `key` in build_dir/CMakeCache.txt, or None."""
    for line in (build_dir / "CMakeCache.txt").read_text(errors="replace").splitlines():
        name, sep, value = line.partition("=")
        if sep and name.split(":")[0] == key:
            return value
    return None


def same_python(executable):
    """True when `executable` is this interpreter (a venv's python is a link to it)."""
    try:
        return pathlib.Path(executable).resolve() == pathlib.Path(sys.executable).resolve()
    except OSError:
        return False


def checkout_build():
    """build/release of this checkout when it is configured with the module for this Python."""
    build_dir = ROOT / "build" / "release"
    if not (build_dir / "CMakeCache.txt").is_file():
        return None
    if cache_value(build_dir, "BOIDLOOP_PYTHON_MODULE") not in ("ON", "TRUE", "1"):
        return None
    python = cache_value(build_dir, "Python_EXECUTABLE")
    return build_dir if python and same_python(python) else None


def built_module(build_dir):
    """The one _boidloop*.so of a build tree, after building the target."""
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
    subprocess.run(["cmake", "--build", str(build_dir), "--target", "_boidloop", "-j", jobs],
                   check=True)
    module = build_dir / "python" / "boidloop" / module_name()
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
            build_dir = checkout_build()
            if build_dir is None:
                build_dir = pathlib.Path(self.build_temp).resolve() / "cmake"
                configure(build_dir)
        print(f"boidloop: the module of {build_dir}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built_module(build_dir), target)


setup(ext_modules=[CMakeExtension("boidloop._boidloop")], cmdclass={"build_ext": CMakeBuild})
