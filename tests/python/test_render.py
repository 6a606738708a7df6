"""Renders as NumPy arrays: against the CLI's PNG, the sphere round trip, memory over many frames, and
threads."""
import resource
import threading
import time

import numpy as np
import pytest
from PIL import Image

import airbrush
from conftest import run_cli


def test_a_render_equals_the_cli_png(out, head):
    r = airbrush.Renderer(320, 400)
    cases = [
        ([], {}),
        (["--view-dir", "0.4,-0.2,-1", "--light", "0.3,0.8,0.5", "--fov", "40"],
         {"view_dir": (0.4, -0.2, -1), "light": (0.3, 0.8, 0.5), "fov": 40}),
        (["--ortho", "--margin", "0.4", "--no-lines"], {"ortho": True, "margin": 0.4, "lines": False}),
    ]
    for args, kwargs in cases:
        png = out / f"cli_{len(args)}.png"
        run_cli("render", "builtin:head", "--size", "320x400", *args, "-o", png)
        cli = np.asarray(Image.open(png).convert("RGBA")).astype(int)
        ours = r.render(head, **kwargs)
        assert ours.shape == (400, 320, 4) and ours.dtype == np.uint8
        assert np.abs(ours.astype(int) - cli).max() <= 1, (args, "within 1/255 of the CLI's picture")


def test_a_look_and_a_matcap_path_as_the_cli_takes_them(out, head, shared):
    look = airbrush.Look.default()
    look.blur_pixels = 0.0
    look.save(out / "look.json")
    matcap = shared / "matcaps" / "blender" / "jade.png"
    png = out / "cli.png"
    run_cli("render", "builtin:head", "--size", "200x250", "--look", out / "look.json", "--matcap", matcap, "-o", png)
    cli = np.asarray(Image.open(png).convert("RGBA")).astype(int)
    ours = airbrush.Renderer(200, 250).render(head, airbrush.Look.load(out / "look.json"), matcap=str(matcap))
    assert np.abs(ours.astype(int) - cli).max() <= 1


def srgb(linear):
    linear = np.clip(linear, 0.0, 1.0)
    return np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * np.power(linear, 1 / 2.4) - 0.055)


def test_a_sphere_rendered_with_map_m_gives_m_back():
    size = 256
    y, x = np.mgrid[0:size, 0:size]
    nx, ny = (x + 0.5) / size * 2 - 1, 1 - (y + 0.5) / size * 2
    nz = np.sqrt(np.clip(1 - nx * nx - ny * ny, 0, 1))
    M = np.stack([0.5 + 0.5 * nx, 0.5 + 0.5 * ny, 0.25 + 0.75 * nz * nz, np.ones_like(nx)], -1).astype(np.float32)
    look = airbrush.Look.default()
    look.blur_pixels = 0.0
    look.background = "#000000"
    shading = look.shading
    shading["rim"] = None
    look.shading = shading
    sphere = airbrush.Mesh.load("builtin:sphere:160")
    img = airbrush.Renderer(size, size).render(sphere, look, ortho=True, margin=0.0, matcap=M, lines=False,
                                               linear=True)
    assert img.dtype == np.float32 and img.shape == (size, size, 4)
    inside = nz > 0.12  # the outermost texels blend with the background
    err = np.abs(srgb(img[..., :3]) - srgb(M[..., :3]))[inside].mean()
    assert err <= 2.0 / 255.0


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])


def test_a_thousand_frames_keep_memory_flat():
    r = airbrush.Renderer(96, 120)
    mesh = airbrush.Mesh.load("builtin:sphere:24")
    for _ in range(100):  # warm up: the context, shaders, caches
        r.render(mesh)
    before = rss_kib()
    for i in range(1000):
        img = r.render(mesh, view_dir=(np.sin(i * 0.01), 0, -np.cos(i * 0.01)))
    after = rss_kib()
    assert img.shape == (120, 96, 4)
    assert after <= before * 1.05, f"resident memory {before} KiB -> {after} KiB"


def test_a_render_in_a_thread_lets_python_run():
    r = airbrush.Renderer(1024, 1280)
    head = airbrush.Mesh.load("builtin:head")
    r.render(head)  # warm up
    done = threading.Event()
    result = {}

    def work():
        t0 = time.perf_counter()
        for _ in range(3):
            result["image"] = r.render(head)
        result["seconds"] = time.perf_counter() - t0
        done.set()

    t = threading.Thread(target=work)
    ticks = 0
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert result["image"].shape == (1280, 1024, 4)
    # With the GIL held through the renders this loop would barely run; released, it ticks throughout.
    expected = result["seconds"] / 0.0011
    assert ticks > 0.3 * expected, f"{ticks} ticks in {result['seconds']:.2f} s"


def test_bad_keywords_raise_value_errors(head):
    r = airbrush.Renderer(64, 64)
    with pytest.raises(ValueError, match="^eye: give an eye or a view direction, not both"):
        r.render(head, view_dir=(0, 0, -1), eye=(0, 0, 3))
    with pytest.raises(ValueError, match="^light: must not be zero"):
        r.render(head, light=(0, 0, 0))
    with pytest.raises(ValueError, match="^eye: expected three finite numbers"):
        r.render(head, eye=(0, 1))
    with pytest.raises(FileNotFoundError, match="^/nonexistent.png: no such file"):
        r.render(head, matcap="/nonexistent.png")
    with pytest.raises(ValueError, match="^size:"):
        airbrush.Renderer(0, 64)
