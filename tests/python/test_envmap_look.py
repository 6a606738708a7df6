"""Shading models and looks, against the CLI."""
import json
import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import airbrush
from conftest import run_cli


def srgb8(linear):
    linear = np.clip(linear, 0.0, 1.0)
    s = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * np.power(linear, 1 / 2.4) - 0.055)
    return np.round(s * 255).astype(int)


def cli_map(out, *args):
    png = out / "cli_map.png"
    run_cli("envmap", *args, "-o", png)
    return np.asarray(Image.open(png).convert("RGBA")).astype(int)


def test_palette_equals_the_cli(out):
    m = airbrush.envmap.palette(preset="monk-6", rim="soft", size=128)
    assert m.shape == (128, 128, 4) and m.dtype == np.float32
    assert not m.flags.owndata, "the map's own pixels, handed over without a copy"
    cli = cli_map(out, "palette", "--preset", "monk-6", "--rim", "soft", "--size", 128)
    assert np.abs(srgb8(m[..., :3]) - cli[..., :3]).max() <= 1
    three = airbrush.envmap.palette(cool="#30204a", mid="#b07060", warm="#ffe0c0", size=64, param="equal-area")
    cli = cli_map(out, "palette", "--cool", "#30204a", "--mid", "#b07060", "--warm", "#ffe0c0", "--size", 64,
                  "--param", "equal-area")
    assert np.abs(srgb8(three[..., :3]) - cli[..., :3]).max() <= 1
    with pytest.raises(ValueError, match="^preset:"):
        airbrush.envmap.palette(preset="monk-11")
    with pytest.raises(ValueError, match="cool, mid and warm go together"):
        airbrush.envmap.palette(cool="#000000")
    for bad in (float("inf"), float("nan")):
        with pytest.raises(ValueError, match="^rotate:"):
            airbrush.envmap.palette(preset="monk-3", rotate=bad)


def test_non_finite_values_are_refused_as_the_cli_refuses_them():
    look = airbrush.Look.default()
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match=r"^look\.blur_pixels: expected finite numbers"):
            look.blur_pixels = bad
        with pytest.raises(ValueError, match=r"^look\.lines: expected finite numbers"):
            look.lines = {"ridge": {"width": bad}}
        for key in ("blur", "rotate", "shininess"):
            with pytest.raises(ValueError, match=f"^{key}: expected a finite number$"):
                airbrush.envmap.palette(preset="monk-3", **{key: bad})


def test_a_looks_version_reads_only_and_says_why():
    look = airbrush.Look.default()
    assert look.version == 3
    with pytest.raises(AttributeError, match="read-only"):
        look.version = 2


def _nested(depth):
    deep = {}
    for _ in range(depth):
        deep = {"x": deep}
    return deep


def test_json_nested_a_hundred_thousand_deep_is_a_value_error_through_every_door(out):
    with pytest.raises(ValueError, match="nested deeper than 64 levels"):
        airbrush.Look.from_dict(_nested(100000))
    with pytest.raises(ValueError, match="nested deeper than 64 levels"):
        airbrush.envmap.regions(_nested(100000))
    path = out / "deep.json"
    path.write_text('{"lines": ' + "[" * 100000 + "]" * 100000 + "}")
    with pytest.raises(ValueError, match=r"deep\.json: .*nested deeper than 64 levels"):
        airbrush.Look.load(path)
    with pytest.raises(ValueError, match="nested deeper than 64 levels"):
        airbrush.Renderer(8, 8).render(airbrush.Mesh.load("builtin:cube"), look=path)


def test_a_missing_painting_names_the_look_and_the_key_that_named_it(out):
    look = out / "look.json"
    look.write_text('{"version": 3, "parts": [{"match": "*", "shading": {"source": "image", '
                    '"image": {"path": "no_such_matcap.png"}}}]}')
    head = airbrush.Mesh.load("builtin:head")
    with pytest.raises(FileNotFoundError, match=r"look\.json: parts\[0\]\.shading\.image\.path: .*no_such_matcap\.png: no such file$"):
        airbrush.Renderer(16, 20).render(head, look=look)
    with pytest.raises(FileNotFoundError, match=r"^look: shading\.image\.path: .*nope\.png: no such file$"):
        airbrush.Renderer(16, 20).render(head, look={"shading": {"source": "image", "image": {"path": "nope.png"}}})


def test_sphere_accepts_a_path_or_an_array_and_convert_round_trips(out, shared):
    jade = shared / "matcaps" / "blender" / "jade.png"
    from_path = airbrush.envmap.sphere(str(jade), size=128)
    from_array = airbrush.envmap.sphere(np.asarray(Image.open(jade).convert("RGB")), size=128)
    np.testing.assert_allclose(from_path, from_array, atol=1e-5)
    cli = cli_map(out, "sphere", jade, "--size", 128)
    assert np.abs(srgb8(from_path[..., :3]) - cli[..., :3]).max() <= 1
    there = airbrush.envmap.convert(from_path, "equal-area")
    back = airbrush.envmap.convert(there, "orthographic", from_="equal-area")
    inner = np.hypot(*np.mgrid[-1:1:128j, -1:1:128j]) < 0.8
    assert np.abs(back - from_path)[inner].mean() < 0.01


def test_regions_from_a_spec_file(out):
    spec = Path(__file__).resolve().parents[2] / "docs" / "examples" / "vermeer_regions.json"
    try:
        m = airbrush.envmap.regions(spec, size=64)
    except FileNotFoundError as e:
        pytest.skip(f"the example's painting is absent: {e}")
    assert m.shape == (64, 64, 4)
    with pytest.raises(FileNotFoundError):
        airbrush.envmap.regions("/nonexistent/spec.json")


def test_looks_round_trip_with_attribute_access(out):
    look = airbrush.Look.default()
    d = look.to_dict()
    assert d == json.loads(json.dumps(run_cli("look", "--default")))
    assert look.blur_pixels == pytest.approx(d["blur_pixels"])
    look.blur_pixels = 1.5
    look.light = [0.2, 0.9, 0.4]
    lines = look.lines
    lines["ridge"]["width"] = 3.5
    look.lines = lines
    look.save(out / "look.json")
    again = airbrush.Look.load(out / "look.json")
    assert again == look and again.blur_pixels == 1.5 and again.lines["ridge"]["width"] == 3.5
    run_cli("look", "--check", out / "look.json")
    with pytest.raises(ValueError, match="blur_pixels"):
        look.blur_pixels = -1
    with pytest.raises(AttributeError):
        look.no_such_field
    with pytest.raises(FileNotFoundError, match="no such file"):
        airbrush.Look.load("/nonexistent/look.json")
    with pytest.raises(FileNotFoundError, match=r"^/nonexistent/dir/look\.json: folder /nonexistent/dir does not exist"):
        look.save("/nonexistent/dir/look.json")
    (out / "readonly").mkdir(exist_ok=True)
    (out / "readonly").chmod(0o500)
    try:
        if not os.access(out / "readonly", os.W_OK):  # root writes anywhere
            with pytest.raises(OSError, match="cannot"):
                look.save(out / "readonly" / "look.json")
    finally:
        (out / "readonly").chmod(0o700)


def test_nested_look_fields_are_live_and_checked():
    look = airbrush.Look.default()
    look.lines["ridge"]["width"] = 5
    assert look.lines["ridge"]["width"] == 5 and look.to_dict()["lines"]["ridge"]["width"] == 5
    ridge = look.lines["ridge"]
    ridge["width"] = 2
    assert look.lines["ridge"]["width"] == 2
    with pytest.raises(ValueError, match=r"lines\.ridge\.width: must be from"):
        ridge["width"] = -3
    assert ridge["width"] == 2 and look.lines["ridge"]["width"] == 2  # refused: nothing changed
    look.shading["palette"]["stops"][0]["color"] = "#112233"
    assert look.to_dict()["shading"]["palette"]["stops"][0]["color"] == "#112233"
    look.parts.append({"match": "eye*", "lines": {"ridge": {"width": 0.5}}})
    parts = look.parts
    parts += [{"match": "hair"}]
    assert [p["match"] for p in look.parts] == ["eye*", "hair"]
    with pytest.raises(ValueError, match=r"parts\[2\]\.match"):
        look.parts.append({"match": 3})
    del look.parts[0]
    assert [p["match"] for p in look.parts] == ["hair"]
    look.light[0] = 0.5
    assert look.light[0] == pytest.approx(0.5)
