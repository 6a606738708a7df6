"""airbrush: meshes rendered as air-brushed portrait illustration, headless, with NumPy in and out.

    import airbrush
    head = airbrush.Mesh.load("builtin:head")
    image = airbrush.Renderer(512, 640).render(head)   # (640, 512, 4) uint8, sRGB

See docs/python.md for the whole API and a worked example.
"""
import sys as _sys

from . import _native
from ._native import Look, Mesh, Renderer, __version__, camera, envmap, lines, project, strokes

from . import _live_fields, _one_line_errors

# look.lines["ridge"]["width"] = 5 changes the look (checked), not a copy of its field.
_live_fields.install(Look)

# A call that does not fit a signature: one line naming the argument, not pybind11's list of signatures.
_one_line_errors.install(_native, [_native, envmap])
from ._native import camera, lines, project, strokes  # noqa: E402 (the wrapped functions)

# `import airbrush.envmap` as well as `airbrush.envmap`.
_sys.modules[__name__ + ".envmap"] = envmap

__all__ = ["Mesh", "Look", "Renderer", "envmap", "lines", "strokes", "camera", "project", "__version__"]
