"""The README's Python example runs as printed and ends on the checkpoint's round trip."""

import os
import pathlib
import subprocess
import sys

import boidloop

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def readme_example():
    """The first ```python block after the README's "## Python" heading."""
    text = README.read_text(encoding="utf-8")
    section = text[text.index("\n## Python\n"):]
    start = section.index("```python\n") + len("```python\n")
    return section[start:section.index("```", start)]


def test_readme_example_is_eleven_lines_and_runs(tmp_path):
    code = readme_example()
    assert len(code.strip().splitlines()) == 11
    # The boidloop under test, wherever the example's working directory is.
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(boidloop.__file__).parents[1]))
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, check=True,
                          capture_output=True, text=True, timeout=120)
    lines = done.stdout.split()
    assert lines[-1] == "True"  # the checkpoint loads the same bits
    assert (tmp_path / "c.bin").is_file()
    assert len(boidloop.Trajectory(str(tmp_path / "traj.gsd"))) == 5  # t = 10, 10.5, ..., 12
