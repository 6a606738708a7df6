"""Calls that do not fit a signature raise one-line TypeErrors naming the argument and the type given, for
every function and method of the module; and fork() after a render: the child computes strokes, refuses to
render with a RuntimeError saying what works instead, and exits normally; multiprocessing's spawn renders the
parent's picture."""
import multiprocessing
import os
import subprocess
import sys
import time

import numpy as np
import pytest

import airbrush


def _public_callables():
    """(name, callable) for every function of the module and method of its classes."""
    found = [(n, getattr(airbrush, n)) for n in ("lines", "strokes", "camera", "project")]
    found += [(f"envmap.{n}", getattr(airbrush.envmap, n)) for n in dir(airbrush.envmap) if not n.startswith("_")]
    mesh, renderer, look = airbrush.Mesh.load("builtin:cube"), airbrush.Renderer(8, 8), airbrush.Look.default()
    for obj in (mesh, renderer, look):
        for n in dir(obj):
            attr = getattr(obj, n)
            if not n.startswith("_") and callable(attr):
                found.append((f"{type(obj).__name__}.{n}", attr))
    found += [("Mesh", airbrush.Mesh), ("Renderer", airbrush.Renderer)]
    return found


def test_every_call_that_misfits_is_one_line_naming_the_function():
    class Odd:
        pass

    callables = _public_callables()
    assert len(callables) >= 15
    for name, fn in callables:
        for args, kwargs in [((Odd(),), {}), ((Odd(), Odd()), {}), ((1, 2, 3, 4, 5, 6, 7, 8), {}), ((), {"zzz_bogus": 1})]:
            try:
                fn(*args, **kwargs)
            except (TypeError, ValueError, RuntimeError, FileNotFoundError) as e:
                text = str(e)
                assert "\n" not in text, f"{name}{args}: {text}"
                assert "incompatible" not in text and "Invoked with" not in text, f"{name}: {text}"
                short = name.rsplit(".", 1)[-1]
                assert short in text or not isinstance(e, TypeError), f"{name}: {text}"


def test_type_errors_name_the_argument_and_the_type_given():
    mesh, renderer = airbrush.Mesh.load("builtin:cube"), airbrush.Renderer(8, 8)
    cases = [
        (lambda: renderer.render("head.obj"), r"^Renderer\.render\(\): mesh: expected airbrush\.Mesh, not str$"),
        (lambda: renderer.render(), r"^Renderer\.render\(\): missing the argument 'mesh'$"),
        (lambda: airbrush.lines(mesh, "wide"), r"^lines\(\): width: expected int, not str$"),
        (lambda: airbrush.envmap.palette(size="x"), r"^palette\(\): size: expected int, not str$"),
        (lambda: airbrush.envmap.palette(sise=3), r"^palette\(\): unexpected keyword 'sise' \(did you mean 'size'\?\)$"),
        (lambda: airbrush.envmap.palette(stops=[("#ffffff", "x")]),
         r"^palette\(\): stops: expected a list of \(str, float\) or None, not list$"),
        (lambda: airbrush.envmap.palette(1), r"^palette\(\): takes keyword arguments only \(1 positional given\)$"),
        (lambda: airbrush.Look.load(3), r"^Look\.load\(\): path: expected a path, not int$"),
        (lambda: airbrush.Look.from_dict(), r"^Look\.from_dict\(\): missing the argument 'd'$"),
        (lambda: airbrush.Mesh(np.zeros((3, 3))), r"^Mesh\(\): missing the argument 'F' \(or faces=\)$"),
        (lambda: mesh.info(3), r"^Mesh\.info\(\): takes no arguments \(1 given\)$"),
        (lambda: airbrush.envmap.palette(size=2**40), r"^palette\(\): size: 1099511627776 is out of range$"),
        (lambda: airbrush.strokes(mesh, 8, 8, None, 1, 2), r"^strokes\(\): takes at most 4 positional arguments \(6 given\)$"),
    ]
    for call, message in cases:
        with pytest.raises(TypeError, match=message):
            call()
    # A TypeError from inside a call that fits is left alone.
    with pytest.raises(TypeError, match=r"^render\(\): fov: expected a number, not str$"):
        renderer.render(mesh, fov="wide")


def _wait(pid, seconds=60):
    deadline = time.time() + seconds
    while time.time() < deadline:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return os.waitstatus_to_exitcode(status)
        time.sleep(0.02)
    os.kill(pid, 9)
    os.waitpid(pid, 0)
    pytest.fail("the forked child hangs")


@pytest.mark.skipif(not hasattr(os, "fork"), reason="no fork() here")
def test_a_child_forked_after_a_render_draws_strokes_refuses_to_render_and_exits(tmp_path):
    mesh = airbrush.Mesh.load("builtin:head")
    renderer = airbrush.Renderer(64, 80)
    picture = renderer.render(mesh)
    strokes = airbrush.strokes(mesh, 64, 80)
    report = tmp_path / "child.txt"
    pid = os.fork()
    if pid == 0:  # the child: never returns into pytest
        code = 0
        try:
            lines = []
            again = airbrush.strokes(mesh, 64, 80)  # the parallel passes start afresh in the child
            lines.append(f"strokes same: {len(again) == len(strokes)}")
            for make in (lambda: renderer.render(mesh), lambda: airbrush.Renderer(8, 8)):
                try:
                    make()
                    lines.append("rendered")
                except RuntimeError as e:
                    lines.append(str(e))
            report.write_text("\n".join(lines))
        except BaseException as e:  # noqa: BLE001 (reported to the parent)
            report.write_text(f"failed: {e!r}")
            code = 3
        sys.stdout.flush()
        os._exit(code)
    assert _wait(pid) == 0, report.read_text() if report.exists() else "no report"
    got = report.read_text().splitlines()
    assert got[0] == "strokes same: True"
    assert got[1].startswith("Renderer.render(): this process was forked after OpenGL started"), got[1]
    assert "'spawn'" in got[1] and "\n" not in got[1]
    assert got[2].startswith("Renderer(): this process was forked"), got[2]
    # A script's child that ends as scripts do (interpreter shutdown, every destructor and exit handler):
    # exits 0, not in a crash.
    script = tmp_path / "fork_and_exit.py"
    script.write_text(
        "import os, sys, airbrush\n"
        "mesh = airbrush.Mesh.load('builtin:head')\n"
        "renderer = airbrush.Renderer(32, 40)\n"
        "renderer.render(mesh)\n"
        "pid = os.fork()\n"
        "if pid == 0:\n"
        "    airbrush.strokes(mesh, 32, 40)\n"
        "    sys.exit(0)\n"
        "print(os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]))\n")
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120,
                         env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert run.returncode == 0 and run.stdout.strip() == "0", (run.stdout, run.stderr)
    # The parent renders on, as before.
    assert np.array_equal(renderer.render(mesh), picture)


def _render_in_spawned_worker(mesh, look, size):
    import airbrush as ab

    return ab.Renderer(*size).render(mesh, look=look)


def test_multiprocessing_spawn_renders_the_parents_picture_of_the_mesh_and_look_it_sends():
    mesh, look = airbrush.Mesh.load("builtin:head"), airbrush.Look.default()
    look.blur_pixels = 2.0
    expected = airbrush.Renderer(48, 60).render(mesh, look=look)
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        for picture in pool.starmap(_render_in_spawned_worker, [(mesh, look, (48, 60))] * 2, chunksize=1):
            assert np.array_equal(picture, expected)


def test_a_mesh_whose_constructor_raised_can_still_be_shown():
    # pytest shows a failed call's arguments, self included; showing one must not crash the interpreter.
    mesh = airbrush.Mesh.__new__(airbrush.Mesh)
    with pytest.raises(TypeError):
        mesh.__init__("builtin:sphere")
    assert repr(mesh) == "<airbrush.Mesh, not made>"
