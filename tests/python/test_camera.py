"""airbrush.camera and airbrush.project: a unit sphere's silhouette, found analytically and projected, lies
under the strokes of the same view (within half a pixel), orthographic and perspective; the renderer's camera
is the module's at its size."""
import numpy as np
import pytest

import airbrush


def _silhouette_circle(camera, view_dir):
    """Points of the unit sphere's silhouette as seen by `camera` (analytic, 4000 of them)."""
    t = np.linspace(0.0, 2.0 * np.pi, 4000, endpoint=False)
    if camera["orthographic"]:
        axis, centre, radius = -np.asarray(view_dir, float), np.zeros(3), 1.0
    else:
        eye = np.asarray(camera["eye"])
        distance = np.linalg.norm(eye)
        axis, centre, radius = eye / distance, eye / distance**2, np.sqrt(1.0 - 1.0 / distance**2)
    axis = axis / np.linalg.norm(axis)
    u = np.cross(axis, [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    w = np.cross(axis, u)
    return centre + radius * (np.outer(np.cos(t), u) + np.outer(np.sin(t), w))


@pytest.mark.parametrize("ortho", [True, False])
def test_the_projected_silhouette_lies_under_the_strokes(ortho):
    sphere = airbrush.Mesh.load("builtin:sphere")
    view = {"ortho": ortho, "view_dir": (0.3, -0.2, -1.0)}
    camera = airbrush.camera(sphere, 200, 240, **view)
    assert camera["view"].shape == (4, 4) and camera["view"].dtype == np.float64
    assert camera["viewport"] == (0, 0, 200, 240) and camera["orthographic"] == ortho
    strokes = airbrush.strokes(sphere, 200, 240, **view)
    drawn = np.concatenate([s["points"][:, :2] for s in strokes if s["kind"] in ("contour", "silhouette")])
    projected = airbrush.project(_silhouette_circle(camera, view["view_dir"]), camera)
    gaps = np.sqrt(((drawn[:, None, :] - projected[None, :, :2]) ** 2).sum(-1)).min(axis=1)
    assert gaps.max() < 0.5, gaps.max()
    # The circle's size on the picture is the strokes' (the whole silhouette, not a piece of it).
    assert np.ptp(drawn[:, 0]) == pytest.approx(np.ptp(projected[:, 0]), abs=1.0)
    # Depth as the strokes give it: eye-space distance, positive in front.
    assert (projected[:, 2] > 0).all()


def test_the_renderers_camera_is_the_modules_at_its_size_and_points_behind_are_nan():
    head = airbrush.Mesh.load("builtin:head:24")
    renderer = airbrush.Renderer(64, 80)
    mine, module = renderer.camera(head, fov=40), airbrush.camera(head, 64, 80, fov=40)
    for key in ("view", "projection"):
        assert np.array_equal(mine[key], module[key])
    behind = np.asarray(module["eye"]) * 2.0  # beyond the eye, seen from the target
    out = airbrush.project(np.array([behind, [0.0, 0.0, 0.0]]), module)
    assert np.isnan(out[0]).all() and np.isfinite(out[1]).all()
    with pytest.raises(ValueError, match=r"^points: expected an \(N, 3\) array"):
        airbrush.project(np.zeros((3, 2)), module)
    with pytest.raises(TypeError, match=r"^camera\(\): unexpected keyword 'fvo' \(did you mean 'fov'\?\)$"):
        airbrush.camera(head, fvo=40)
