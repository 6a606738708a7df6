"""Type stubs for airbrush (the native module airbrush._native)."""
from os import PathLike
from typing import Any, Literal, Sequence, TypedDict, overload

from typing_extensions import Unpack

import numpy as np
import numpy.typing as npt

from . import envmap as envmap

__version__: str  # the project's one version, as `airbrush --version` prints it

Vec3 = Sequence[float]
StrPath = str | PathLike[str]

Globs = str | Sequence[str]  # "joint-*,helper-*" or ["joint-*", "helper-*"]

class RenderOptions(TypedDict, total=False):
    """Renderer.render's keywords beside `linear`, as `airbrush render`'s options."""
    view_dir: Vec3 | None
    eye: Vec3 | None
    target: Vec3 | None
    up: Vec3 | None
    ortho: bool
    fov: float | None
    margin: float | None
    framing: Literal["fit", "sphere"] | None
    light: Vec3 | None
    parts: Globs | None
    hide: Globs | None
    matcap: StrPath | npt.ArrayLike | None
    background: str | None
    line_method: Literal["strokes", "cpu", "stencil", "geometry"] | None
    lines: bool
    blur: bool

class Part(TypedDict):
    name: str
    material: str
    first_face: int
    face_count: int

class Mesh:
    """A triangle mesh as airbrush draws it: a figure of named parts, each welded by exact position,
    degenerate faces dropped, each component oriented consistently."""

    def __init__(self, V: npt.ArrayLike | None = None, F: npt.ArrayLike | None = None, *,
                 vertices: npt.ArrayLike | None = None, faces: npt.ArrayLike | None = None) -> None:
        """From an (N, 3) array of positions and an (M, 3) array of integer vertex indices, checked
        (ValueError for a wrong shape or dtype, a non-finite position or an index out of range): Mesh(V, F)
        or, with trimesh's names, Mesh(vertices=V, faces=F)."""
    @property
    def input_face_index(self) -> npt.NDArray[np.uint32]:
        """(#F,) for each face, its row in the F it was made from (a file's: its triangles grouped by part)."""
    @property
    def input_vertex_index(self) -> npt.NDArray[np.uint32]:
        """(#V,) for each vertex, a row of the V it was made from at its position (the first)."""
    @staticmethod
    def load(path: StrPath | Sequence[StrPath], *, parts: Globs | None = None, hide: Globs | None = None,
             keep_orientation: bool = False) -> Mesh:
        """A mesh file (OBJ, PLY, OFF, STL, glTF/GLB, optionally .gz) or builtin:NAME[:RES], or a list of
        them as one figure (each file's parts under its name). parts/hide: keep only / drop the parts a
        glob matches by name or material (ValueError for a glob that matches none). FileNotFoundError for a
        missing file, ValueError for a bad one."""
    @property
    def parts(self) -> list[Part]:
        """The parts in order, each a run of faces."""
    @property
    def vertices(self) -> npt.NDArray[np.float32]:
        """(#V, 3) positions, read-only, no copy."""
    @property
    def faces(self) -> npt.NDArray[np.uint32]:
        """(#F, 3) vertex indices, read-only, no copy."""
    def info(self) -> dict[str, Any]:
        """The same keys and values as `airbrush info --json`."""

class Look:
    """A look: shading source and map, key light, line styles and strokes, blur, background. Its fields
    (as in its JSON file: background, blur_pixels, light, lines, shading, parts) read and write as
    attributes; nested ones as live dicts and lists (look.lines["ridge"]["width"] = 5 changes the look).
    Every value is checked as in a look file.
    `version` reads only: a look is always the current version (older files are read with their meaning)."""

    @staticmethod
    def default() -> Look: ...
    @staticmethod
    def load(path: StrPath) -> Look: ...
    @staticmethod
    def from_dict(d: dict[str, Any]) -> Look: ...
    def save(self, path: StrPath) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    def __getattr__(self, name: str) -> Any: ...
    def __setattr__(self, name: str, value: Any) -> None: ...

class Lines(TypedDict):
    edges: dict[str, npt.NDArray[np.uint32]]
    counts: dict[str, int]

def lines(
    mesh: Mesh, width: int = 1024, height: int = 1280, look: Look | StrPath | dict[str, Any] | None = None, *,
    view_dir: Vec3 | None = None, eye: Vec3 | None = None, target: Vec3 | None = None, up: Vec3 | None = None,
    ortho: bool = False, fov: float | None = None, margin: float | None = None,
    framing: Literal["fit", "sphere"] | None = None, light: Vec3 | None = None, parts: Globs | None = None,
    hide: Globs | None = None, crease: float | None = None,
) -> Lines:
    """The feature edges of the view render frames for the same keywords, by kind (contour_warm,
    contour_cool, boundary, nonmanifold, ridge, valley), as (N, 2) vertex index arrays into mesh.vertices, as
    `airbrush lines --json --edges`. A misspelt keyword is a one-line TypeError."""

class Stroke(TypedDict):
    kind: str
    part: str
    closed: bool
    visible: bool
    points: npt.NDArray[np.float32]  # (N, 4): x, y (pixels, y down), eye depth, warm weight; (N, 5) with u

class TrackedStroke(Stroke):
    id: int  # kept from frame to frame while the stroke persists

class StrokeFrame(TypedDict):
    frame: int
    strokes: list[TrackedStroke]

@overload
def strokes(
    mesh: Mesh, width: int = 1024, height: int = 1280, look: Look | StrPath | dict[str, Any] | None = None, *,
    view_dir: Vec3 | None = None, eye: Vec3 | None = None, target: Vec3 | None = None, up: Vec3 | None = None,
    ortho: bool = False, fov: float | None = None, margin: float | None = None,
    framing: Literal["fit", "sphere"] | None = None, light: Vec3 | None = None, parts: Globs | None = None,
    hide: Globs | None = None, hidden: bool = False,
) -> list[Stroke]: ...
@overload
def strokes(
    mesh: Mesh | None, width: int = 1024, height: int = 1280,
    look: Look | StrPath | dict[str, Any] | None = None, *,
    view_dir: Vec3 | None = None, eye: Vec3 | None = None, target: Vec3 | None = None, up: Vec3 | None = None,
    ortho: bool = False, fov: float | None = None, margin: float | None = None,
    framing: Literal["fit", "sphere"] | None = None, light: Vec3 | None = None, parts: Globs | None = None,
    hide: Globs | None = None, hidden: bool = False, turntable: int | None = None,
    camera_path: StrPath | dict[str, Any] | None = None, fps: int = 24, sequence: list[Mesh] | None = None,
    frames: tuple[int, int] | None = None, animate: bool = False,
) -> list[StrokeFrame]:
    """The visible strokes of the view as the look draws them (its parts and their settings), framed as
    render frames it; with hidden=True the hidden parts too ("visible": False). With turntable, camera_path
    or sequence (mesh=None) or animate=True (a glTF mesh's first animation), a list of frames whose strokes
    are tracked: an "id" each, u fifth per point."""

class Renderer:
    """Headless renders of width x height (OpenGL through EGL); reusable across many frames and meshes."""

    def __init__(self, width: int, height: int) -> None: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def gl(self) -> str: ...
    @overload
    def render(
        self, mesh: Mesh, look: Look | StrPath | dict[str, Any] | None = None, *, linear: Literal[False] = False,
        **options: Unpack[RenderOptions],
    ) -> npt.NDArray[np.uint8]: ...
    @overload
    def render(
        self, mesh: Mesh, look: Look | StrPath | dict[str, Any] | None = None, *, linear: Literal[True],
        **options: Unpack[RenderOptions],
    ) -> npt.NDArray[np.float32]: ...
    def export(self, mesh: Mesh, path: StrPath, look: Look | StrPath | dict[str, Any] | None = None,
               **options: Any) -> None:
        """Writes the SVG or PDF drawing `airbrush render -o PATH` writes at this size: render()'s keywords and
        vector_shading, vector_strokes, vector_hidden, vector_merge."""
    def camera(self, mesh: Mesh, look: Look | StrPath | dict[str, Any] | None = None, **view: Any) -> Camera:
        """airbrush.camera at this renderer's size: the view and projection its render(mesh, **view) uses."""


class Camera(TypedDict):
    view: npt.NDArray[np.float64]
    projection: npt.NDArray[np.float64]
    viewport: tuple[int, int, int, int]
    orthographic: bool
    eye: tuple[float, float, float]


def camera(mesh: Mesh, width: int = 1024, height: int = 1280, look: Look | StrPath | dict[str, Any] | None = None,
           **view: Any) -> Camera:
    """The camera a render or strokes() with the same keywords frames: view and projection (4x4 float64,
    OpenGL's conventions), the viewport, orthographic and the eye point."""


def project(points: npt.ArrayLike, camera: Camera) -> npt.NDArray[np.float64]:
    """(N, 3) mesh points to (N, 3) (x, y, depth): pixels with y down, eye-space depth, as strokes() gives
    them; NaN behind the eye."""
