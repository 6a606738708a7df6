"""Renderers from any thread: the same frame on the main thread, from a pool of 4 workers sharing one renderer,
from 4 threads with a renderer each, and from a renderer made in a thread that has exited, all identical,
many times over without an abort or a deadlock; and two threads that each make a renderer at once in a fresh
process (the set-up a lazy first use could deadlock in is done at import)."""
import concurrent.futures
import os
import subprocess
import sys
import threading

import numpy as np

import airbrush

SIZE = (40, 50)


def _on_a_thread(fn):
    """fn() on a new thread that then exits; its result."""
    out = {}
    t = threading.Thread(target=lambda: out.setdefault("value", fn()))
    t.start()
    t.join(60)
    assert not t.is_alive(), "a thread hangs"
    return out["value"]


def test_the_same_picture_from_every_thread_many_times():
    mesh = airbrush.Mesh.load("builtin:head:24")  # 8k triangles: a round of 11 frames in about 0.1 s
    shared = airbrush.Renderer(*SIZE)
    expected = shared.render(mesh)
    made_elsewhere = _on_a_thread(lambda: airbrush.Renderer(*SIZE))
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        own = list(pool.map(lambda _: airbrush.Renderer(*SIZE), range(4)))  # each made on a pool thread
        for _ in range(100):
            pictures = [shared.render(mesh), _on_a_thread(lambda: shared.render(mesh)),
                        made_elsewhere.render(mesh)]
            pictures += list(pool.map(lambda _: shared.render(mesh), range(4), timeout=60))
            pictures += list(pool.map(lambda r: r.render(mesh), own, timeout=60))  # 4 in parallel
            for picture in pictures:
                assert np.array_equal(picture, expected)


def test_two_threads_making_renderers_at_once_in_a_fresh_process(tmp_path):
    script = tmp_path / "two_threads.py"
    script.write_text(
        "import threading, airbrush\n"
        "mesh = airbrush.Mesh.load('builtin:cube')\n"
        "sums = []\n"
        "def draw():\n"
        "    sums.append(int(airbrush.Renderer(24, 24).render(mesh).sum()))\n"
        "threads = [threading.Thread(target=draw) for _ in range(2)]\n"
        "[t.start() for t in threads]\n"
        "[t.join() for t in threads]\n"
        "kept = []\n"
        "t = threading.Thread(target=lambda: kept.append(airbrush.Renderer(16, 16)))\n"
        "t.start(); t.join()\n"  # a renderer made in a worker thread, alive at interpreter exit
        "print(len(set(sums)), len(sums))\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    for _ in range(3):
        run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=60, env=env)
        assert run.returncode == 0, run.stderr
        assert run.stdout.split() == ["1", "2"]
