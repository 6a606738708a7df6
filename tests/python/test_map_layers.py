"""Maps that take a color, from Python: two-layer maps as (2, S, S, 4) arrays or pairs, colors applied to
maps and given to render(), as the CLI does them."""
import numpy as np
import pytest
from PIL import Image

import airbrush
from conftest import run_cli


def test_a_two_layer_palette_is_a_pair_that_sums_to_the_one_layer_map():
    one = airbrush.envmap.palette(preset="monk-5", size=64)
    two = airbrush.envmap.palette(preset="monk-5", size=64, layers="two")
    assert two.shape == (2, 64, 64, 4)
    inside = one[..., 3] > 0.99
    assert np.abs(two[0, ..., :3] + two[1, ..., :3] - one[..., :3])[inside].max() < 1e-5
    with pytest.raises(ValueError, match="^layers:"):
        airbrush.envmap.palette(preset="monk-5", layers="three")


def test_colors_and_layers_match_the_cli(out):
    two = airbrush.envmap.palette(preset="monk-5", size=64, layers="two")
    path = out / "two.exr"
    airbrush.envmap.write(two, path)
    run_cli("envmap", "convert", path, "--to", "orthographic", "--color", "monk-8", "-o", out / "cli.png")
    cli = np.asarray(Image.open(out / "cli.png").convert("RGBA")).astype(int)
    tinted = airbrush.envmap.color(path, "monk-8")
    assert tinted.shape == (64, 64, 4), "a color applied: one layer"
    s = np.clip(tinted[..., :3], 0, 1)
    s = np.where(s <= 0.0031308, 12.92 * s, 1.055 * np.power(s, 1 / 2.4) - 0.055)
    assert np.abs(np.round(s * 255) - cli[..., :3]).max() <= 1
    assert np.allclose(airbrush.envmap.convert(path, "orthographic"), two, atol=2e-3), "read back with its layers"
    assert np.allclose(airbrush.envmap.color((two[0], two[1]), "monk-8"), tinted, atol=2e-3), "a pair is a map too"
    with pytest.raises(ValueError, match="mesh's own"):
        airbrush.envmap.color(two, "vertex")


def test_render_takes_a_two_layer_matcap_and_a_color():
    mesh = airbrush.Mesh.load("builtin:sphere:24")
    r = airbrush.Renderer(64, 64)
    two = airbrush.envmap.palette(preset="monk-3", size=128, layers="two")
    plain = r.render(mesh, matcap=two, lines=False, linear=True)
    flat = r.render(mesh, matcap=two[0] + two[1] * [1, 1, 1, 0], lines=False, linear=True)
    assert np.abs(plain - flat).max() < 2 / 255, "layers without a color: diffuse + specular"
    blue = r.render(mesh, matcap=two, color="#2040a0", lines=False, linear=True)
    assert blue[32, 32, 2] > blue[32, 32, 0], "the color shows"
    with pytest.raises(ValueError, match="^color:"):
        r.render(mesh, color="teal")
    with pytest.raises(ValueError, match="no vertex colors"):
        r.render(mesh, color="vertex")


def test_colors_apply_from_other_threads_as_on_the_main_one():
    import threading
    two = airbrush.envmap.palette(preset="monk-5", size=64, layers="two")
    want = airbrush.envmap.color(two, "monk-8")
    got = [None] * 4

    def work(i):
        got[i] = airbrush.envmap.color(two, "monk-8")

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(g is not None and np.array_equal(g, want) for g in got)
