"""Renderer.export writes the CLI's drawing for the same request, byte for byte (PDF too, with the same
SOURCE_DATE_EPOCH); its own keywords are checked as the CLI's options are."""

import pytest

import airbrush
from conftest import run_cli


@pytest.mark.parametrize("keywords, options", [
    ({}, []),
    ({"vector_strokes": "centerline", "vector_merge": 3, "vector_hidden": True, "view_dir": (0.3, 0.0, -1.0)},
     ["--vector-strokes", "centerline", "--vector-merge", "3", "--vector-hidden", "--view-dir", "0.3,0,-1"]),
    ({"vector_shading": "tones:6", "vector_soften": 1.5}, ["--vector-shading", "tones:6", "--vector-soften", "1.5"]),
    ({"vector_shading": "fills"}, ["--vector-shading", "fills"]),
])
def test_an_svg_export_is_the_clis_byte_for_byte(out, keywords, options):
    airbrush.Renderer(120, 150).export(airbrush.Mesh.load("builtin:head:24"), out / "py.svg", **keywords)
    run_cli("render", "builtin:head:24", "--size", "120x150", "-o", out / "cli.svg", *options)
    assert (out / "py.svg").read_bytes() == (out / "cli.svg").read_bytes()


def test_a_pdf_export_is_the_clis_byte_for_byte_with_source_date_epoch(out, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1766273400")  # the CLI inherits it
    airbrush.Renderer(120, 150).export(airbrush.Mesh.load("builtin:head:24"), out / "py.pdf", vector_shading="none")
    run_cli("render", "builtin:head:24", "--size", "120x150", "--vector-shading", "none", "-o", out / "cli.pdf")
    assert (out / "py.pdf").read_bytes() == (out / "cli.pdf").read_bytes()
    assert b"/CreationDate (20251220233000Z)" in (out / "py.pdf").read_bytes()
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "tomorrow")
    with pytest.raises(ValueError, match=r"^SOURCE_DATE_EPOCH: expected whole seconds since 1970"):
        airbrush.Renderer(32, 40).export(airbrush.Mesh.load("builtin:cube"), out / "bad.pdf")
    assert not (out / "bad.pdf").exists()


def test_export_checks_its_keywords_as_the_cli_does(out):
    renderer, head = airbrush.Renderer(32, 40), airbrush.Mesh.load("builtin:cube")
    for call, kind, message in [
        (lambda: renderer.export(head, out / "x.png"), ValueError, r"^path: expected an \.svg or \.pdf file"),
        (lambda: renderer.export(head, out / "x.svg", vector_merge=float("nan")), ValueError,
         r"^vector_merge: expected a finite number$"),
        (lambda: renderer.export(head, out / "x.svg", vector_merge=101), ValueError, r"^vector_merge: must be from"),
        (lambda: renderer.export(head, out / "x.svg", vector_merge=2), ValueError, r"^vector_merge: joins centerlines"),
        (lambda: renderer.export(head, out / "x.svg", vector_shading="tones:1"), ValueError,
         r"^vector_shading: tones:N takes 2 to 64"),
        (lambda: renderer.export(head, out / "x.svg", vector_shading="fills", vector_soften=1), ValueError,
         r"^vector_soften: blurs the tone bands"),
        (lambda: renderer.export(head, out / "x.pdf", vector_shading="tones", vector_soften=1), ValueError,
         r"^vector_soften: is an SVG filter"),
        (lambda: renderer.export(head, out / "x.svg", line_method="cpu"), ValueError, r"^line_method: an SVG or PDF"),
        (lambda: renderer.export(head, out / "x.svg", linear=True), TypeError, r"^export\(\): unexpected keyword"),
        (lambda: renderer.export(head, 3), TypeError, r"^export\(\): path: expected a path, not int$"),
    ]:
        with pytest.raises(kind, match=message):
            call()
    assert not any(out.iterdir()), "nothing written"
