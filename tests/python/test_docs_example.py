"""The examples of docs/python.md run as written."""
import os
import re
from pathlib import Path

import numpy as np


def example(section):
    """The first Python block under `section`'s heading in docs/python.md."""
    doc = (Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    return re.search(r"## " + re.escape(section) + r".*?```python\n(.*?)```", doc, re.S).group(1)


def run_in(folder, code):
    """Runs `code` with `folder` as the working directory; its variables."""
    here = os.getcwd()
    os.chdir(folder)
    try:
        scope = {}
        exec(compile(code, "docs/python.md", "exec"), scope)
        return scope
    finally:
        os.chdir(here)


def test_the_worked_example_runs(out):
    scope = run_in(out, example("A worked example"))
    assert scope["frames"].shape == (12, 320, 256, 4)
    assert (out / "spin_0011.png").is_file()
    # The turntable turns: the first and a quarter-turn frame differ.
    assert np.abs(scope["frames"][0].astype(int) - scope["frames"][3]).mean() > 1


def test_the_processes_example_runs_as_a_script(out):
    """spawn needs a script its workers can import: the example is run as one, as a user would."""
    import subprocess
    import sys

    code = example("Processes: fork and multiprocessing")
    script = out / "frames.py"
    script.write_text(code + "        print(len(frames), frames[0].shape, frames[0].dtype)\n")
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120, cwd=out,
                         env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == ["3", "(320,", "256,", "4)", "uint8"]


def test_the_threads_example_runs_as_written():
    scope = run_in(Path.cwd(), example("Threads"))
    frames = scope["frames"]
    assert len(frames) == 3 and frames[0].shape == (320, 256, 4)
    assert np.abs(frames[0].astype(int) - frames[2]).mean() > 1  # three views, not one


def test_the_camera_example_runs_as_written():
    scope = run_in(Path.cwd(), example("Camera and projection"))
    x, y = scope["x"], scope["y"]
    assert 0 <= x < 256 and 0 <= y < 320
    assert scope["picture"][int(y), int(x), 3] == 255  # on the head, not the background


def test_the_export_example_runs_as_written(out):
    run_in(out, example("Drawings: SVG and PDF"))
    svg = (out / "head_lines.svg").read_text()
    assert svg.startswith("<?xml") and "<path" in svg and "<image" not in svg
