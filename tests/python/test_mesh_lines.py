"""Meshes from files and arrays, their info, and lines, against the CLI's JSON."""
import numpy as np
import pytest

import airbrush
from conftest import CLI, run_cli


def test_arrays_round_trip_without_copies():
    sphere = airbrush.Mesh.load("builtin:sphere:16")
    V, F = sphere.vertices, sphere.faces
    assert V.shape[1] == 3 and V.dtype == np.float32 and F.dtype == np.uint32
    assert not V.flags.owndata and not V.flags.writeable, "a read-only view of the mesh, not a copy"
    assert np.shares_memory(V, sphere.vertices)
    again = airbrush.Mesh(V, F)
    np.testing.assert_array_equal(again.vertices, V)
    np.testing.assert_array_equal(again.faces, F)
    # From other dtypes: float64 positions, int64 indices.
    tri = airbrush.Mesh(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]]), np.array([[0, 1, 2]], dtype=np.int64))
    assert tri.info()["triangles"] == 1 and tri.info()["boundary_edges"] == 3


def test_bad_arrays_and_paths_raise_the_cli_messages():
    V = np.zeros((3, 3), dtype=np.float32)
    with pytest.raises(ValueError, match=r"^V: expected an \(N, 3\) array"):
        airbrush.Mesh(np.zeros((3, 2)), [[0, 1, 2]])
    with pytest.raises(ValueError, match=r"^F: expected integer indices"):
        airbrush.Mesh(V, np.array([[0.0, 1.0, 2.0]]))
    with pytest.raises(ValueError, match=r"^F: face 0 has index 7, out of range for 3 vertices"):
        airbrush.Mesh(V, np.array([[0, 1, 7]]))
    with pytest.raises(ValueError, match=r"not finite"):
        airbrush.Mesh(np.array([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]))
    with pytest.raises(ValueError, match="every face is degenerate"):
        airbrush.Mesh(V, np.array([[0, 1, 2]]))
    with pytest.raises(FileNotFoundError, match=r"^/nonexistent/head\.obj: no such file"):
        airbrush.Mesh.load("/nonexistent/head.obj")
    with pytest.raises(ValueError, match="builtin:teapot"):
        airbrush.Mesh.load("builtin:teapot")


def shared_meshes(shared):
    return [p for p in sorted((shared / "meshes" / "human").glob("*")) if p.suffix in (".obj", ".glb", ".off")][:3]


TIMES = ("load_ms", "topology_ms")


def test_info_agrees_with_the_cli(shared):
    for path in shared_meshes(shared):
        ours = airbrush.Mesh.load(str(path)).info()
        cli = run_cli("info", path, "--json")
        for key in TIMES:
            assert ours.pop(key) >= 0
            cli.pop(key)
        assert ours == cli, path


def test_lines_agree_with_the_cli(shared):
    for path in shared_meshes(shared):
        mesh = airbrush.Mesh.load(str(path))
        # Every option left at its default, then each view option given: the same view, light and crease.
        for view, keywords in (((), {}), (("--view-dir", "0,0,-1"), {"view_dir": (0, 0, -1)}),
                               (("--eye", "0.3,0.2,3"), {"eye": (0.3, 0.2, 3)}),
                               (("--view-dir", "1,0,-1", "--ortho"), {"view_dir": (1, 0, -1), "ortho": True}),
                               (("--light", "1,0,0", "--crease", "40"), {"light": (1, 0, 0), "crease": 40}),
                               (("--size", "300x200", "--fov", "50"), {"width": 300, "height": 200, "fov": 50})):
            ours = airbrush.lines(mesh, **keywords)
            cli = run_cli("lines", path, *view, "--json", "--edges")
            for kind, edges in ours["edges"].items():
                assert ours["counts"][kind] == cli[kind] == len(edges), (path, view, kind)
                assert edges.tolist() == cli["edge_lists"][kind], (path, view, kind)
    with pytest.raises(ValueError, match="^eye: give an eye or a view direction, not both"):
        airbrush.lines(mesh, eye=(0, 0, 3), view_dir=(0, 0, -1))
    with pytest.raises(ValueError, match="^crease: must be from 0 to 180"):
        airbrush.lines(mesh, crease=200)


def test_strokes_of_a_sphere_are_one_closed_circular_contour():
    sphere = airbrush.Mesh.load("builtin:sphere:96")
    strokes = airbrush.strokes(sphere, 200, 200, ortho=True, margin=0.0)
    contours = [s for s in strokes if s["kind"] == "contour"]
    assert len(contours) == 1 and contours[0]["closed"] and contours[0]["visible"]
    p = contours[0]["points"]
    assert p.shape[1] == 4 and p.dtype == np.float32
    r = np.hypot(p[:, 0] - 100.0, p[:, 1] - 100.0)
    assert abs(r.mean() - 100.0) < 1.0 and r.std() < 0.5, "the sphere touches the image sides"
    assert ((p[:, 3] >= 0) & (p[:, 3] <= 1)).all()
    with pytest.raises(ValueError, match="^size: expected 1x1 to 8192x8192 pixels, got 0x10"):
        airbrush.strokes(sphere, 0, 10)


def test_mesh_takes_trimeshs_names_and_the_module_has_the_projects_version():
    import re

    v, f = np.eye(3), np.array([[0, 1, 2]])
    assert np.array_equal(airbrush.Mesh(vertices=v, faces=f).faces, airbrush.Mesh(v, f).faces)
    assert np.array_equal(airbrush.Mesh(vertices=v, faces=f).vertices, v)
    with pytest.raises(TypeError, match=r"^Mesh\(\): give V or vertices, not both$"):
        airbrush.Mesh(v, f, vertices=v)
    with pytest.raises(TypeError, match=r"^Mesh\(\): missing the argument 'V' \(or vertices=\)$"):
        airbrush.Mesh(faces=f)
    assert re.fullmatch(r"\d+\.\d+\.\d+", airbrush.__version__)
    if CLI:
        import subprocess

        printed = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True).stdout
        assert printed.split() == ["airbrush", airbrush.__version__]


def test_a_look_pickles_and_deep_copies_to_an_equal_look():
    import copy
    import pickle

    look = airbrush.Look.default()
    look.blur_pixels = 2.5
    look.parts = [{"match": "eye*", "lines": {"ridge": {"width": 0.5}}}]
    for again in (pickle.loads(pickle.dumps(look)), copy.deepcopy(look)):
        assert again == look and again is not look
        assert again.blur_pixels == 2.5 and again.parts == look.parts


def _same_corners(mesh, V, F):
    """Whether each face of `mesh` has the corners of the input face it names (orientation aside)."""
    mine = np.sort(mesh.vertices[mesh.faces].reshape(len(mesh.faces), -1), axis=1)
    theirs = np.sort(V[F[mesh.input_face_index]].reshape(len(mesh.faces), -1), axis=1)
    return np.array_equal(mine, theirs)


def test_the_reordering_of_a_large_welded_mesh_maps_back_to_the_callers_indices():
    base = airbrush.Mesh.load("builtin:sphere:130")  # 67k faces: reordered along a space-filling curve
    V = np.concatenate([base.vertices, base.vertices])  # every position twice: welded into one
    F = base.faces[np.random.default_rng(7).permutation(len(base.faces))]
    F[::2] += len(base.vertices)
    mesh = airbrush.Mesh(V, F)
    assert len(mesh.faces) == len(F) >= 65536 and len(mesh.vertices) == len(base.vertices)
    assert np.array_equal(mesh.vertices, V[mesh.input_vertex_index])
    assert sorted(mesh.input_face_index) == list(range(len(F)))
    assert _same_corners(mesh, V, F)
    face_data = np.arange(len(F)) * 3  # per-face data of the caller's, joined to the mesh's faces
    assert np.array_equal(face_data[mesh.input_face_index], mesh.input_face_index * 3)


def test_a_file_of_several_parts_maps_back_to_its_triangles(out):
    path = out / "two.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 0 0\n"
                    "g a\nf 1 2 3\ng b\nf 2 4 3\ng a\nf 2 5 4\n")
    mesh = airbrush.Mesh.load(path)
    assert [p["name"] for p in mesh.parts] == ["a", "b"]
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [2, 0, 0]], np.float32)
    assert np.array_equal(mesh.vertices, V[mesh.input_vertex_index])
    assert len(mesh.input_face_index) == 3 and len(set(mesh.input_face_index)) == 3


def test_a_mesh_pickles_and_deep_copies_to_the_same_mesh(out):
    import copy
    import pickle

    path = out / "two.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 0 0\ng a\nf 1 2 3\ng b\nf 2 4 3\ng a\nf 2 5 4\n")
    base = airbrush.Mesh.load("builtin:sphere:130")
    V = np.concatenate([base.vertices, base.vertices])
    F = base.faces[np.random.default_rng(3).permutation(len(base.faces))]
    F[::2] += len(base.vertices)
    for mesh in (airbrush.Mesh.load("builtin:head"), airbrush.Mesh.load(path), airbrush.Mesh(V, F),
                 airbrush.Mesh.load(path, keep_orientation=True)):
        for again in (pickle.loads(pickle.dumps(mesh)), copy.deepcopy(mesh)):
            assert again is not mesh and again.parts == mesh.parts
            for field in ("vertices", "faces", "input_face_index", "input_vertex_index"):
                assert np.array_equal(getattr(again, field), getattr(mesh, field)), field
            assert again.info()["components"] == mesh.info()["components"]
