#!/usr/bin/env python3
"""airbrush against Blender, frame for frame, on this machine, in one run.

The same mesh (the Lee Perry-Smith head and the Stanford dragon of ../shared/data), the same view (airbrush's
camera, given to Blender as its camera), the same size and the same matcap are rendered:

- matcap only: `airbrush render --no-lines --matcap M` against Blender's Workbench engine with that matcap
  (its studio light, installed for the run) and its default anti-aliasing;
- with lines: airbrush's default look (strokes) against Workbench with Freestyle (its default line set:
  silhouettes, borders and creases).

Each side is timed per frame after a warm-up frame, in the same process that holds the scene (airbrush:
`--stats --repeat N`, the median frame; Blender: `bpy.ops.render.render()` around each frame in a
`blender -b` script, the median), so neither side pays for start-up or for loading the mesh, and neither
writes a file. Prints one JSON object; with --check, exits 1 unless the ratios reach the issue's bounds (25x
matcap only, 100x with lines).

Skips (exit 0, with a message) where Blender is not installed. Needs the airbrush Python module (the build's
python/ folder, or a pip-installed copy) for the camera and the mesh, and the CLI.

    /usr/bin/python3 bench/blender_side_by_side.py --build build [--size 1920x1080] [--frames 3] [--check]
"""
import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "shared", "data")
MESHES = {"head": "meshes/human/leeperrysmith_head.glb", "dragon": "meshes/classic/stanford_dragon_vrip.ply.gz"}
MATCAP = "matcaps/blender/skin.png"

# Runs inside `blender -b --python-expr`: builds the scene from the arrays airbrush saved and times frames.
BLENDER_SCRIPT = r"""
import json, math, sys, time
import bpy, numpy as np
args = json.loads(sys.argv[sys.argv.index("--") + 1])
data = np.load(args["arrays"])
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
mesh = bpy.data.meshes.new("mesh")
v, f = data["vertices"].astype(np.float32), data["faces"].astype(np.int32)
mesh.vertices.add(len(v)); mesh.vertices.foreach_set("co", v.ravel())
mesh.loops.add(f.size); mesh.loops.foreach_set("vertex_index", f.ravel())
mesh.polygons.add(len(f))
mesh.polygons.foreach_set("loop_start", np.arange(0, f.size, 3, dtype=np.int32))
mesh.polygons.foreach_set("loop_total", np.full(len(f), 3, dtype=np.int32))
mesh.polygons.foreach_set("use_smooth", np.ones(len(f), dtype=bool))
mesh.update(); mesh.validate()
scene.collection.objects.link(bpy.data.objects.new("mesh", mesh))
camera = bpy.data.cameras.new("camera")
camera.sensor_fit = "VERTICAL"
camera.angle_y = args["fov_y"]
camera.clip_start, camera.clip_end = args["near"], args["far"]
cam = bpy.data.objects.new("camera", camera)
from mathutils import Matrix
cam.matrix_world = Matrix(np.linalg.inv(data["view"]).tolist())  # GL's eye space is Blender's camera space
scene.collection.objects.link(cam)
scene.camera = cam
scene.render.engine = "BLENDER_WORKBENCH"
scene.render.resolution_x, scene.render.resolution_y = args["width"], args["height"]
scene.render.resolution_percentage = 100
shading = scene.display.shading
shading.light = "MATCAP"
try:
    bpy.ops.preferences.studiolight_install(files=[{"name": args["matcap_name"]}],
                                            directory=args["matcap_dir"], type="MATCAP")
    shading.studio_light = args["matcap_name"]
    matcap = args["matcap_name"]
except Exception as e:  # the timing does not depend on which matcap
    matcap = shading.studio_light
scene.render.use_freestyle = args["lines"]
if args["lines"]:
    layer = bpy.context.view_layer
    layer.use_freestyle = True
    fs = layer.freestyle_settings
    lines = fs.linesets[0] if len(fs.linesets) else fs.linesets.new("lines")
    if lines.linestyle is None:  # an empty file has a line set but no line style
        lines.linestyle = bpy.data.linestyles.new("lines")
    lines.select_silhouette = lines.select_border = lines.select_crease = True
times = []
for i in range(args["frames"] + 1):
    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=False)
    if i: times.append(time.perf_counter() - t0)
if args["save"]:
    scene.render.filepath = args["save"]
    bpy.ops.render.render(write_still=True)
print("AIRBRUSH-BENCH " + json.dumps({"frame_s": times, "matcap": matcap, "version": bpy.app.version_string}))
"""


def airbrush_frame_ms(cli, mesh, size, frames, options):
    out = subprocess.run([cli, "render", mesh, "--size", size, "--stats", "--repeat", str(frames), "-o", "-",
                          *options], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["frame_ms_median"]


def blender_frame_ms(blender, arrays, camera, size, frames, lines, matcap, save):
    width, height = (int(v) for v in size.split("x"))
    p = camera["projection"]
    near = p[2][3] / (p[2][2] - 1.0)
    far = p[2][3] / (p[2][2] + 1.0)
    args = {"arrays": arrays, "fov_y": 2.0 * math.atan(1.0 / p[1][1]), "near": near, "far": far,
            "width": width, "height": height, "frames": frames, "lines": lines,
            "matcap_dir": os.path.dirname(matcap), "matcap_name": os.path.basename(matcap), "save": save}
    run = subprocess.run([blender, "-b", "--factory-startup", "--python-expr", BLENDER_SCRIPT, "--", json.dumps(args)],
                         capture_output=True, text=True, timeout=3600)
    for line in run.stdout.splitlines():
        if line.startswith("AIRBRUSH-BENCH "):
            result = json.loads(line[len("AIRBRUSH-BENCH "):])
            return 1e3 * statistics.median(result["frame_s"]), result
    raise RuntimeError("Blender did not finish its frames:\n" + run.stdout[-2000:] + run.stderr[-2000:])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(HERE, "..", "build"), help="the airbrush build folder")
    parser.add_argument("--size", default="1920x1080")
    parser.add_argument("--frames", type=int, default=3, help="timed frames per side and case (after a warm-up)")
    parser.add_argument("--meshes", default="head,dragon")
    parser.add_argument("--check", action="store_true", help="exit 1 unless 25x (matcap) and 100x (lines)")
    parser.add_argument("--save", help="a folder for one picture of each side and case, to compare the views")
    a = parser.parse_args()
    blender = shutil.which("blender")
    if not blender:
        print("blender_side_by_side: skipped: Blender is not installed (Debian: apt-get install blender)")
        return 0
    if not os.path.isdir(SHARED):
        print("blender_side_by_side: skipped: ../shared/data is absent")
        return 0
    sys.path.insert(0, os.path.join(os.path.abspath(a.build), "python"))
    import airbrush
    import numpy as np
    cli = os.path.join(os.path.abspath(a.build), "bin", "airbrush")
    matcap = os.path.join(SHARED, MATCAP)
    width, height = (int(v) for v in a.size.split("x"))
    report = {"size": a.size, "frames": a.frames, "machine": os.cpu_count(), "cases": []}
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.meshes.split(","):
            path = os.path.join(SHARED, MESHES[name])
            mesh = airbrush.Mesh.load(path)
            camera = airbrush.camera(mesh, width, height)
            arrays = os.path.join(tmp, name + ".npz")
            np.savez(arrays, vertices=mesh.vertices, faces=mesh.faces, view=camera["view"])
            camera = {"projection": camera["projection"].tolist()}
            for lines in (False, True):
                options = ["--matcap", matcap] + ([] if lines else ["--no-lines"])
                ours = airbrush_frame_ms(cli, path, a.size, a.frames, options)
                save = None
                if a.save:
                    os.makedirs(a.save, exist_ok=True)
                    case = name + ("_lines" if lines else "_matcap")
                    save = os.path.join(os.path.abspath(a.save), case + "_blender.png")
                    subprocess.run([cli, "render", path, "--size", a.size, *options, "-o",
                                    os.path.join(a.save, case + "_airbrush.png")], check=True, capture_output=True)
                theirs, info = blender_frame_ms(blender, arrays, camera, a.size, a.frames, lines, matcap, save)
                report["blender"] = info["version"]
                report["cases"].append({"mesh": name, "triangles": int(len(mesh.faces)),
                                        "case": "matcap and lines" if lines else "matcap only",
                                        "airbrush_ms": round(ours, 1), "blender_ms": round(theirs, 1),
                                        "ratio": round(theirs / ours, 1), "blender_matcap": info["matcap"]})
                print(json.dumps(report["cases"][-1]), file=sys.stderr)
    print(json.dumps(report, indent=2))
    if a.check:
        bad = [c for c in report["cases"] if c["ratio"] < (100 if c["case"] == "matcap and lines" else 25)]
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
