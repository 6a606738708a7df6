"""strokes() over a sequence: the CLI's `lines --strokes` sequences, frame for frame, ids and u included."""
import json
import subprocess

import numpy as np
import pytest

import airbrush
from conftest import CLI


def cli_frames(*args):
    if not CLI:
        pytest.skip("AIRBRUSH_CLI is not set (run through ctest)")
    r = subprocess.run([CLI, "lines", *map(str, args), "--strokes", "--json"], capture_output=True, text=True,
                       timeout=300, check=True)
    return [json.loads(line) for line in r.stdout.splitlines()]


def assert_same_frames(ours, cli):
    assert [f["frame"] for f in ours] == [f["frame"] for f in cli]
    for a, b in zip(ours, cli):
        assert [s["id"] for s in a["strokes"]] == [s["id"] for s in b["strokes"]]
        for s, t in zip(a["strokes"], b["strokes"]):
            assert s["points"].shape[1] == 5
            np.testing.assert_allclose(s["points"], np.array(t["points"], dtype=np.float32), rtol=1e-5, atol=1e-3)


def test_a_turntable_is_the_clis_frame_for_frame():
    head = airbrush.Mesh.load("builtin:head")
    ours = airbrush.strokes(head, 200, 240, turntable=90, frames=(2, 5))
    assert_same_frames(ours, cli_frames("builtin:head", "--size", "200x240", "--turntable", 90, "--frames", "2:5"))
    assert len({s["id"] for s in ours[0]["strokes"]} & {s["id"] for s in ours[1]["strokes"]}) > 0


def test_a_camera_path_from_a_dict_or_a_file(tmp_path):
    path = {"keys": [{"time": 0, "eye": [0, 0.2, 6]}, {"time": 0.25, "eye": [2, 0.4, 5]}]}
    (tmp_path / "path.json").write_text(json.dumps(path))
    sphere = airbrush.Mesh.load("builtin:sphere:48")
    ours = airbrush.strokes(sphere, 120, 120, camera_path=path, fps=8)
    assert len(ours) == 3
    assert_same_frames(ours, cli_frames("builtin:sphere:48", "--size", "120x120", "--camera-path",
                                        tmp_path / "path.json", "--fps", 8))
    assert len({s["id"] for f in ours for s in f["strokes"]}) == 1, "the sphere's one contour, one id"


def test_a_mesh_sequence_follows_the_vertices_and_checks_the_topology():
    base = airbrush.Mesh.load("builtin:sphere:32")
    V, F = np.array(base.vertices), np.array(base.faces)
    frames = [airbrush.Mesh(V + [0.01 * i, 0, 0], F) for i in range(4)]
    ours = airbrush.strokes(None, 160, 160, sequence=frames)
    assert [len(f["strokes"]) for f in ours] == [1] * 4
    assert len({f["strokes"][0]["id"] for f in ours}) == 1
    with pytest.raises(ValueError, match=r"^sequence\[1\]: has another topology than sequence\[0\]$"):
        airbrush.strokes(None, 160, 160, sequence=[frames[0], airbrush.Mesh.load("builtin:sphere:16")])
    with pytest.raises(ValueError, match="^mesh: is given by sequence"):
        airbrush.strokes(base, 160, 160, sequence=frames)


@pytest.mark.parametrize("keywords,message", [
    ({"turntable": 0}, "^turntable: must be from 1"),
    ({"turntable": 4, "frames": (2, 9)}, r"^frames: must be \(first, last\)"),
    ({"frames": (0, 1)}, "^frames: is for a sequence"),
    ({"turntable": 4, "camera_path": {"keys": [{"time": 0, "eye": [0, 0, 5]}]}}, "^camera_path: one sequence"),
    ({"camera_path": {"keys": [{"time": 0}, {"time": 1, "eye": [0, 0, 5]}]}}, "eye"),
])
def test_bad_sequences_are_one_line_errors(keywords, message):
    with pytest.raises(ValueError, match=message):
        airbrush.strokes(airbrush.Mesh.load("builtin:sphere:16"), 64, 64, **keywords)
    with pytest.raises(TypeError, match="^strokes\\(\\): frames"):
        airbrush.strokes(airbrush.Mesh.load("builtin:sphere:16"), 64, 64, turntable=4, frames="0:1")


def test_sequences_from_several_threads_agree_with_the_main_thread():
    import threading

    head = airbrush.Mesh.load("builtin:head")
    main = airbrush.strokes(head, 120, 150, turntable=36, frames=(0, 3))
    out = {}

    def run(k):
        out[k] = airbrush.strokes(head, 120, 150, turntable=36, frames=(0, 3))

    threads = [threading.Thread(target=run, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(out) == 3
    for frames in out.values():
        assert [[s["id"] for s in f["strokes"]] for f in frames] == [[s["id"] for s in f["strokes"]] for f in main]
        for a, b in zip(frames, main):
            for s, t in zip(a["strokes"], b["strokes"]):
                np.testing.assert_array_equal(s["points"], t["points"])


def skinned_strip(path):
    """A strip up the y axis skinned to two joints, the upper turning 90 degrees about z over a second (as the
    C++ tests' tests/geometry/animated_gltf.h writes it)."""
    import base64
    import struct

    blobs, views, accessors = b"", [], []

    def add(fmt, values, component, kind, count):
        nonlocal blobs
        blobs += b"\0" * (-len(blobs) % 4)
        data = struct.pack("<" + fmt * len(values), *values)
        views.append({"buffer": 0, "byteOffset": len(blobs), "byteLength": len(data)})
        accessors.append({"bufferView": len(views) - 1, "componentType": component, "type": kind, "count": count})
        blobs += data
        return len(accessors) - 1

    pos = add("f", [-0.5, 0, 0, 0.5, 0, 0, -0.5, 1, 0, 0.5, 1, 0, -0.5, 2, 0, 0.5, 2, 0], 5126, "VEC3", 6)
    accessors[pos].update({"min": [-0.5, 0, 0], "max": [0.5, 2, 0]})
    idx = add("H", [0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4], 5123, "SCALAR", 12)
    jnt = add("B", [0, 0, 0, 0] * 2 + [0, 1, 0, 0] * 2 + [1, 0, 0, 0] * 2, 5121, "VEC4", 6)
    wgt = add("f", [1, 0, 0, 0] * 2 + [0.5, 0.5, 0, 0] * 2 + [1, 0, 0, 0] * 2, 5126, "VEC4", 6)
    ibm = add("f", [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1],
              5126, "MAT4", 2)
    t = add("f", [0, 1], 5126, "SCALAR", 2)
    accessors[t].update({"min": [0], "max": [1]})
    s = 0.5 ** 0.5
    rot = add("f", [0, 0, 0, 1, 0, 0, s, s], 5126, "VEC4", 2)
    gltf = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
            "nodes": [{"name": "strip", "mesh": 0, "skin": 0}, {"name": "root", "children": [2]},
                      {"name": "elbow", "translation": [0, 1, 0]}],
            "meshes": [{"name": "strip", "primitives": [
                {"attributes": {"POSITION": pos, "JOINTS_0": jnt, "WEIGHTS_0": wgt}, "indices": idx}]}],
            "skins": [{"joints": [1, 2], "inverseBindMatrices": ibm}],
            "animations": [{"name": "bend", "samplers": [{"input": t, "output": rot}],
                            "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}]}],
            "buffers": [{"byteLength": len(blobs),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(blobs).decode()}],
            "bufferViews": views, "accessors": accessors}
    path.write_text(json.dumps(gltf))
    return path


def test_a_gltf_animation_plays_as_the_cli_plays_it(tmp_path):
    strip = skinned_strip(tmp_path / "strip.gltf")
    mesh = airbrush.Mesh.load(str(strip))
    ours = airbrush.strokes(mesh, 120, 160, animate=True, fps=4)
    assert len(ours) == 5
    assert_same_frames(ours, cli_frames(strip, "--size", "120x160", "--animate", "--fps", 4))
    assert ours[0]["strokes"][0]["points"].tolist() != ours[4]["strokes"][0]["points"].tolist(), "it bends"
    with pytest.raises(ValueError, match="^animate: one sequence at a time"):
        airbrush.strokes(mesh, 64, 64, animate=True, turntable=3)
    with pytest.raises(ValueError, match="holds no animation|glTF or GLB"):
        airbrush.strokes(airbrush.Mesh.load("builtin:sphere:16"), 64, 64, animate=True)
