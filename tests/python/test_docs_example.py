"""The worked example of docs/python.md runs as written."""
import os
import re
from pathlib import Path

import numpy as np


def test_the_worked_example_runs(out):
    doc = (Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    code = re.search(r"## A worked example.*?```python\n(.*?)```", doc, re.S).group(1)
    here = os.getcwd()
    os.chdir(out)
    try:
        scope = {}
        exec(compile(code, "docs/python.md", "exec"), scope)
    finally:
        os.chdir(here)
    assert scope["frames"].shape == (12, 320, 256, 4)
    assert (out / "spin_0011.png").is_file()
    # The turntable turns: the first and a quarter-turn frame differ.
    assert np.abs(scope["frames"][0].astype(int) - scope["frames"][3]).mean() > 1


def test_the_processes_example_runs_as_a_script(out):
    """spawn needs a script its workers can import: the example is run as one, as a user would."""
    import subprocess
    import sys

    doc = (Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    code = re.search(r"## Processes: fork and multiprocessing.*?```python\n(.*?)```", doc, re.S).group(1)
    script = out / "frames.py"
    script.write_text(code + "        print(len(frames), frames[0].shape, frames[0].dtype)\n")
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120, cwd=out,
                         env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == ["3", "(320,", "256,", "4)", "uint8"]


def test_the_threads_example_runs_as_written():
    doc = (Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    code = re.search(r"## Threads.*?```python\n(.*?)```", doc, re.S).group(1)
    scope = {}
    exec(compile(code, "docs/python.md", "exec"), scope)
    frames = scope["frames"]
    assert len(frames) == 3 and frames[0].shape == (320, 256, 4)
    assert np.abs(frames[0].astype(int) - frames[2]).mean() > 1  # three views, not one


def test_the_camera_example_runs_as_written():
    doc = (Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    code = re.search(r"## Camera and projection.*?```python\n(.*?)```", doc, re.S).group(1)
    scope = {}
    exec(compile(code, "docs/python.md", "exec"), scope)
    x, y = scope["x"], scope["y"]
    assert 0 <= x < 256 and 0 <= y < 320
    assert scope["picture"][int(y), int(x), 3] == 255  # on the head, not the background
