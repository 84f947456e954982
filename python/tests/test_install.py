"""`pip install --no-build-isolation .` into a venv made with --system-site-packages, offline
(--no-index), packaging the module of the build tree under test, named by BOIDLOOP_BUILD_DIR or
found as the checkout's build/release: the installed package imports without PYTHONPATH and
gives the bits of the build tree's."""

import os
import pathlib
import shutil
import subprocess

import pytest

import boidloop

ROOT = pathlib.Path(__file__).resolve().parents[2]
# What setup.py and pyproject.toml read; copied so that the build leaves nothing in the checkout.
PACKAGE_FILES = ["setup.py", "pyproject.toml", "docs/python.md"]

CHECK = """
import boidloop
sim = boidloop.Simulation(boidloop.Params(n_boids=40, n_nodes=50), seed=9, threads=1)
sim.step(20)
print(boidloop.__file__)
print(sim.state_hash())
"""


def build_dir():
    value = os.environ.get("BOIDLOOP_BUILD_DIR")
    if not value:
        pytest.fail("BOIDLOOP_BUILD_DIR is not set: run through ctest (python_module)")
    return value


def copy_sources(dest):
    for name in PACKAGE_FILES:
        (dest / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(ROOT / name, dest / name)
    shutil.copytree(ROOT / "python" / "boidloop", dest / "python" / "boidloop",
                    ignore=shutil.ignore_patterns("__pycache__"))


@pytest.mark.parametrize("found_by", ["BOIDLOOP_BUILD_DIR", "build/release"])
def test_pip_install_into_a_system_site_packages_venv(tmp_path, found_by):
    src = tmp_path / "src"
    copy_sources(src)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "BOIDLOOP_BUILD_DIR")}
    env.update(PIP_DISABLE_PIP_VERSION_CHECK="1")
    tree = pathlib.Path(build_dir()).resolve()
    if found_by == "BOIDLOOP_BUILD_DIR":
        env["BOIDLOOP_BUILD_DIR"] = str(tree)
    else:
        # A built checkout: its build/release is the tree under test.
        (src / "build").mkdir()
        (src / "build" / "release").symlink_to(tree)
    venv = tmp_path / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(venv)],
                   check=True, timeout=120)
    python = str(venv / "bin" / "python")
    subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index",
                    "--no-cache-dir", "--quiet", str(src)], env=env, cwd=tmp_path, check=True,
                   timeout=300)
    # The tree's module itself, byte for byte, and no tree of setup.py's own configured.
    (built,) = (tree / "python" / "boidloop").glob("_boidloop*.so")
    (installed,) = (venv / "lib").glob(f"python*/site-packages/boidloop/{built.name}")
    assert installed.read_bytes() == built.read_bytes()
    assert not list(src.glob("build/temp*/cmake"))
    done = subprocess.run([python, "-c", CHECK], env=env, cwd=tmp_path, check=True,
                          capture_output=True, text=True, timeout=60)
    where, digest = done.stdout.split()
    assert pathlib.Path(where).is_relative_to(venv)
    here = boidloop.Simulation(boidloop.Params(n_boids=40, n_nodes=50), seed=9, threads=1)
    here.step(20)
    assert int(digest) == here.state_hash()
