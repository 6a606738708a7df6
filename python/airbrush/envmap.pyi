"""Lit-sphere (matcap) shading models as (H, W, 4) float32 arrays in linear light."""
from os import PathLike
from typing import Any, Sequence

import numpy as np
import numpy.typing as npt

Map = npt.NDArray[np.float32]
Source = str | PathLike[str] | npt.ArrayLike

def palette(
    *, cool: str | None = None, mid: str | None = None, warm: str | None = None,
    stops: Sequence[tuple[str, float]] | None = None, preset: str | None = None, highlight: str | None = None,
    shininess: float | None = None, size: int = 512, param: str = "orthographic",
    light: Sequence[float] | None = None, rim: str = "none", blur: float = 0.0, rotate: float = 0.0,
    recolor: str | None = None,
) -> Map:
    """A multi-color Gooch cool-to-warm map, as `airbrush envmap palette` (preset: monk-1 .. monk-10)."""

def sphere(
    image: Source, circle: tuple[float, float, float] | None = None, *, size: int = 512,
    param: str = "orthographic", light: Sequence[float] | None = None, rim: str = "none", blur: float = 0.0,
    rotate: float = 0.0, recolor: str | None = None,
) -> Map:
    """A map from a painted lit sphere (a path, or an array: float linear or uint8 sRGB)."""

def regions(spec: str | PathLike[str] | dict[str, Any], *, size: int | None = None, param: str | None = None) -> Map:
    """A map from triangles of an artwork placed on the sphere (a regions spec file or dict)."""

def convert(map: Source, to: str, *, from_: str = "orthographic") -> Map:
    """A map converted between parameterizations: orthographic, equal-angle, equal-area."""
