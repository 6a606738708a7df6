#!/usr/bin/env python3
"""Renderer.render of the demo head at 1024x1280 against the C++ render of the same frame, in the same run.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_render.py [build/bin/airbrush]

The C++ figure is `airbrush render --stats --repeat N`'s frame_ms_median: the render and its read back into
a linear float image. The Python figures are the medians of N calls returning that image as a float32 array
(linear=True), and as the default uint8 sRGB array (which adds the encoding a PNG write does).

Threads: the same sRGB frame from a thread other than the one that made the renderer, against frames on
the renderer's own thread, alternated in pairs (ratio_other_thread: the median of the pairs' ratios; each
call makes the context current on its thread and releases it after, whichever thread it is).
"""
import concurrent.futures
import json
import statistics
import subprocess
import sys
import time

import airbrush

N = 15


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else "build/bin/airbrush"
    r = airbrush.Renderer(1024, 1280)
    head = airbrush.Mesh.load("builtin:head")
    r.render(head)  # warm-up: shaders, uploads, the map
    times = {}
    for name, linear in (("python_linear_ms", True), ("python_srgb8_ms", False)):
        t = []
        for _ in range(N):
            t0 = time.perf_counter()
            r.render(head, linear=linear)
            t.append((time.perf_counter() - t0) * 1e3)
        times[name] = statistics.median(t)
    with concurrent.futures.ThreadPoolExecutor(1) as other:
        other.submit(r.render, head).result()  # warm-up on that thread
        ratios = []
        for _ in range(N):
            t0 = time.perf_counter()
            r.render(head)
            t1 = time.perf_counter()
            other.submit(r.render, head).result()
            ratios.append((time.perf_counter() - t1) / (t1 - t0))
    times["ratio_other_thread"] = statistics.median(ratios)
    out = subprocess.run([cli, "render", "--size", "1024x1280", "--stats", "--repeat", str(N), "-o", "-"],
                         capture_output=True, text=True, check=True)
    times["cpp_ms"] = json.loads(out.stdout)["frame_ms_median"]
    times["ratio_linear"] = times["python_linear_ms"] / times["cpp_ms"]
    times["ratio_srgb8"] = times["python_srgb8_ms"] / times["cpp_ms"]
    times["gl"] = r.gl
    print(json.dumps(times, indent=2))


if __name__ == "__main__":
    main()
