"""Figures of parts from Python, and one request with one meaning: the same view, parts and look give the
same strokes in Python as `airbrush lines --strokes`, and the drawing's centerlines lie on them."""
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import airbrush
from conftest import run_cli


def sphere_and_plane(path, z=0.3, bands=48):
    """A unit sphere (group "sphere") crossing a 3 x 3 square at height z (group "plane")."""
    v, f = [(0, 0, 1)], []
    m = 2 * bands
    for i in range(1, bands):
        th = math.pi * i / bands
        v += [(math.sin(th) * math.cos(2 * math.pi * j / m), math.sin(th) * math.sin(2 * math.pi * j / m),
               math.cos(th)) for j in range(m)]
    v.append((0, 0, -1))
    ring = lambda i, j: 2 + (i - 1) * m + j % m
    f += [(1, ring(1, j), ring(1, j + 1)) for j in range(m)]
    for i in range(1, bands - 1):
        for j in range(m):
            f += [(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)), (ring(i, j), ring(i + 1, j + 1), ring(i, j + 1))]
    south = len(v)
    f += [(ring(bands - 1, j), south, ring(bands - 1, j + 1)) for j in range(m)]
    base, g = len(v), 20
    v += [(-1.5 + 3 * a / g, -1.5 + 3 * b / g, z) for a in range(g + 1) for b in range(g + 1)]
    plane = []
    for a in range(g):
        for b in range(g):
            i0 = base + 1 + a * (g + 1) + b
            plane += [(i0, i0 + g + 1, i0 + g + 2), (i0, i0 + g + 2, i0 + 1)]
    with open(path, "w") as out:
        out.writelines("v %f %f %f\n" % p for p in v)
        out.write("g sphere\nusemtl Skin\n")
        out.writelines("f %d %d %d\n" % t for t in f)
        out.write("g plane\nusemtl Floor\n")
        out.writelines("f %d %d %d\n" % t for t in plane)
    return path


def test_parts_load_choose_and_render(out):
    path = sphere_and_plane(out / "sp.obj")
    mesh = airbrush.Mesh.load(path)
    assert [(p["name"], p["material"]) for p in mesh.parts] == [("sphere", "Skin"), ("plane", "Floor")]
    assert mesh.parts[1]["first_face"] == mesh.parts[0]["face_count"]
    sphere = airbrush.Mesh.load(path, hide="Floor")  # by material
    assert [p["name"] for p in sphere.parts] == ["sphere"]
    assert airbrush.Mesh.load([path, "builtin:cube"]).parts[-1]["name"] == "cube"
    with pytest.raises(ValueError, match="^hide: 'flor' matches no part$"):
        airbrush.Mesh.load(path, hide="flor")
    r = airbrush.Renderer(128, 128)
    both = r.render(mesh, background="transparent", lines=False, margin=0)
    alone = r.render(mesh, background="transparent", lines=False, parts="sphere", margin=0)
    assert (alone[..., 3] > 0).sum() < (both[..., 3] > 0).sum()
    assert alone[0, 0, 3] == 0 and both[0, 0, 3] == 255, "the plane filled the corners"


def test_intersection_strokes_carry_their_part(out):
    mesh = airbrush.Mesh.load(sphere_and_plane(out / "sp.obj"))
    look = {"version": 3, "lines": {"intersection": {"enabled": True}}}
    strokes = airbrush.strokes(mesh, 512, 512, look, view_dir=(0, 0, -1), ortho=True, margin=0.0)
    crossing = [s for s in strokes if s["kind"] == "intersection"]
    assert len(crossing) == 1 and crossing[0]["closed"] and crossing[0]["part"] == "sphere"
    p = crossing[0]["points"]
    r = np.hypot(p[:, 0] - 256, p[:, 1] - 256)
    assert np.abs(r - math.sqrt(1 - 0.09) / 1.5 * 256).max() < 0.5
    assert all(s["part"] in ("sphere", "plane") for s in strokes)


def test_keywords_misspelt_or_of_the_wrong_type_are_one_line_errors(out):
    mesh = airbrush.Mesh.load("builtin:sphere:16")
    r = airbrush.Renderer(32, 32)
    with pytest.raises(TypeError, match=r"^render\(\): unexpected keyword 'backgroud' \(did you mean 'background'\?\)$"):
        r.render(mesh, backgroud="#ffffff")
    with pytest.raises(TypeError, match=r"^strokes\(\): unexpected keyword 'zzz'$"):
        airbrush.strokes(mesh, zzz=1)
    with pytest.raises(TypeError, match=r"^render\(\): fov: expected a number, not str$"):
        r.render(mesh, fov="wide")
    with pytest.raises(TypeError, match=r"^render\(\): ortho: expected True or False, not int$"):
        r.render(mesh, ortho=1)
    with pytest.raises(ValueError, match=r"^fov: expected a finite number$"):
        r.render(mesh, fov=float("nan"))
    with pytest.raises(ValueError, match=r"^framing: unknown framing 'tight'"):
        r.render(mesh, framing="tight")
    with pytest.raises(TypeError, match="^look: expected a Look, a path to a look file or a dict, not int$"):
        r.render(mesh, 3)
    with pytest.raises(TypeError, match=r"^Mesh.load\(\): path: expected a path or a list of paths, not int$"):
        airbrush.Mesh.load(3)
    with pytest.raises(TypeError, match=r"^Renderer\(\): width: expected a whole number of pixels, not str$"):
        airbrush.Renderer("wide", 32)
    with pytest.raises(TypeError, match=r"^Renderer\(\): height: expected a whole number of pixels, not bool$"):
        airbrush.Renderer(32, True)
    with pytest.raises(ValueError, match=r"^size: "):
        airbrush.Renderer(10**12, 32)


# Every request the CLI and Python must read alike: the CLI's options and Python's keywords.
REQUESTS = [
    ([], {}),
    (["--view-dir", "0.3,-0.2,-1"], {"view_dir": (0.3, -0.2, -1)}),
    (["--eye", "0.5,0.4,3"], {"eye": (0.5, 0.4, 3)}),
    (["--eye", "0.5,0.4,3", "--target", "0,0.1,0"], {"eye": (0.5, 0.4, 3), "target": (0, 0.1, 0)}),
    (["--up", "0.2,1,0"], {"up": (0.2, 1, 0)}),
    (["--ortho"], {"ortho": True}),
    (["--fov", "50"], {"fov": 50}),
    (["--margin", "0.4"], {"margin": 0.4}),
    (["--framing", "sphere"], {"framing": "sphere"}),
    (["--light", "1,0,0.2"], {"light": (1, 0, 0.2)}),
]


@pytest.mark.parametrize("options,keywords", REQUESTS)
def test_the_cli_and_python_give_the_same_strokes(options, keywords):
    cli = run_cli("lines", "builtin:head", "--size", "300x360", *options, "--strokes", "--json")
    ours = airbrush.strokes(airbrush.Mesh.load("builtin:head"), 300, 360, **keywords)
    assert len(ours) == len(cli["strokes"])
    for a, b in zip(ours, cli["strokes"]):
        assert a["kind"] == b["kind"] and a["closed"] == b["closed"] and a["part"] == b["part"]
        np.testing.assert_allclose(a["points"], np.array(b["points"], dtype=np.float32), rtol=1e-6, atol=1e-4)


def centerline_points(svg_path):
    """The points of every path of every stroke layer of an SVG drawing (centerlines: M x y L x y ...)."""
    ns = {"svg": "http://www.w3.org/2000/svg"}
    points = []
    for path in ET.parse(svg_path).getroot().iter("{http://www.w3.org/2000/svg}path"):
        numbers = [float(t) for t in path.get("d").replace("M", " ").replace("L", " ").replace("Z", " ").split()]
        points += list(zip(numbers[0::2], numbers[1::2]))
    return np.array(points)


@pytest.mark.parametrize("options,keywords", [REQUESTS[0], REQUESTS[2], REQUESTS[5], REQUESTS[9]])
def test_the_renderers_strokes_are_the_same_strokes(out, options, keywords):
    # The renderer's strokes, as exported to SVG centerlines (unmerged), lie on the strokes of the same
    # request found on the CPU: their depth comes from the GPU, their geometry from the same pipeline.
    svg = out / "drawing.svg"
    run_cli("render", "builtin:head", "--size", "300x360", *options, "--vector-strokes", "centerline",
            "--vector-merge", "0", "--vector-shading", "none", "-o", svg)
    drawn = centerline_points(svg)
    ours = airbrush.strokes(airbrush.Mesh.load("builtin:head"), 300, 360, **keywords)
    found = np.concatenate([s["points"][:, :2] for s in ours])
    assert len(drawn) > 100
    nearest = np.sqrt(((drawn[:, None, :] - found[None, :, :]) ** 2).sum(-1)).min(1)
    # Centerlines are cut where a stroke turns from cool to warm (a point between two of the stroke's) and
    # written to 1/100 px; visibility found against the GPU's depth moves a cut by a pixel at most.
    assert np.median(nearest) < 0.05
    assert (nearest < 1.5).mean() > 0.98
