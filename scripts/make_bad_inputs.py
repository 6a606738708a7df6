#!/usr/bin/env python3
"""Writes the bad-input corpus in tests/bad_inputs/: hostile files of every format and class (crashes, hangs,
blow-ups, wrong messages, garbage that used to be accepted), and MANIFEST.tsv, one row a case:

    FILE <tab> COMMAND <tab> EXIT <tab> MESSAGE

COMMAND is an airbrush command line in which {} stands for the file; EXIT is the exit code expected and
MESSAGE a piece of the one-line error expected. tests/cli/bad_input_corpus_test.cpp runs every row.
Regenerate on purpose: python3 scripts/make_bad_inputs.py (the files are small and committed).
"""
import gzip
import json
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "bad_inputs")
rows = []


def case(name, data, command, message, exit_code=2):
    path = os.path.join(ROOT, name)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("latin-1"))
    rows.append((name, command, str(exit_code), message))


def glb(json_obj, declared_chunk=None, bin_chunk=b""):
    j = json.dumps(json_obj).encode()
    j += b" " * (-len(j) % 4)
    chunk = struct.pack("<II", declared_chunk if declared_chunk is not None else len(j), 0x4E4F534A) + j
    if bin_chunk:
        chunk += struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunk)) + chunk


def png_chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def png(width, height, idat=b""):
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", idat) + png_chunk(b"IEND", b"")


INFO = "info {}"
PLY_HEAD = "ply\nformat ascii 1.0\nelement vertex {v}\nproperty float x\nproperty float y\nproperty float z\n"

# --- meshes: OBJ
case("empty.obj", b"", INFO, "file is empty")
case("garbage.obj", b"\x00\x01\x02\xff\xfe garbage \x1b[31m\n", INFO, "")
case("obj_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", INFO, "out-of-range")
case("obj_nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", INFO, "non-finite")
case("obj_inf.obj", "v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", INFO, "non-finite")
case("obj_no_faces.obj", "v 0 0 0\nv 1 0 0\n", INFO, "no triangles")
case("obj_long_token.obj", "v " + "9" * 200000 + " 0 0\n", INFO, "")
case("obj_zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", INFO, "")
# --- meshes: PLY
case("ply_nan_count.ply", PLY_HEAD.format(v="nan") + "end_header\n", INFO, "impossible count")
case("ply_inf_count.ply", PLY_HEAD.format(v="inf") + "end_header\n", INFO, "impossible count")
case("ply_negative_count.ply", PLY_HEAD.format(v="-3") + "end_header\n", INFO, "impossible count")
case("ply_fraction_count.ply", PLY_HEAD.format(v="2.5") + "end_header\n", INFO, "impossible count")
case("ply_huge_count.ply", PLY_HEAD.format(v="4000000000") + "end_header\n", INFO, "impossible count")
case("ply_truncated_ascii.ply", PLY_HEAD.format(v="3") + "end_header\n0 0 0\n1 0\n", INFO, "truncated")
case("ply_bad_list_count.ply", PLY_HEAD.format(v="3") + "element face 1\nproperty list uchar int vertex_indices\n"
     "end_header\n0 0 0\n1 0 0\n0 1 0\n1e300 0 1 2\n", INFO, "bad vertex count")
case("ply_nan_list_count.ply", PLY_HEAD.format(v="3") + "element face 1\nproperty list uchar int vertex_indices\n"
     "end_header\n0 0 0\n1 0 0\n0 1 0\nnan 0 1 2\n", INFO, "bad vertex count")
case("ply_bad_index.ply", PLY_HEAD.format(v="3") + "element face 1\nproperty list uchar int vertex_indices\n"
     "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", INFO, "out-of-range")
case("ply_no_header_end.ply", PLY_HEAD.format(v="3"), INFO, "")
case("ply_binary_truncated.ply", (PLY_HEAD.format(v="100").replace("ascii", "binary_little_endian") +
     "end_header\n").encode() + b"\x00" * 10, INFO, "truncated")
case("ply_binary_be_garbage.ply", (PLY_HEAD.format(v="1").replace("ascii", "binary_big_endian") +
     "element face 1\nproperty list uchar int vertex_indices\nend_header\n").encode() +
     struct.pack(">fff", 0, 0, 0) + b"\xff" + b"\x7f" * 40, INFO, "")
case("ply_not_ply.ply", "plyx\n", INFO, "")
# --- meshes: OFF
case("off_nan_counts.off", "OFF\nnan nan 0\n", INFO, "impossible vertex or face count")
case("off_inf_counts.off", "OFF\ninf 1 0\n", INFO, "impossible vertex or face count")
case("off_negative.off", "OFF\n-1 1 0\n", INFO, "impossible vertex or face count")
case("off_truncated.off", "OFF\n2000000 2000000 0\n0 0 0\n", INFO, "truncated")
case("off_nan_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 nan 2\n", INFO, "out-of-range")
case("off_bad_face_count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1 2\n", INFO, "bad vertex count")
case("off_nan_coordinate.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", INFO, "non-finite")
case("off_garbage.off", "OFF\n3 1 0\n\x01\x02\xff garbage\n", INFO, "")
# --- meshes: STL
case("stl_binary_short.stl", b"\x00" * 80 + struct.pack("<I", 1000000), INFO, "")
case("stl_ascii_garbage.stl", "solid x\nfacet normal q r s\nouter loop\nvertex a b c\n", INFO, "")
case("stl_zero_triangles.stl", b"\x00" * 80 + struct.pack("<I", 0), INFO, "")
# --- meshes: glTF and GLB
deep = {"asset": {"version": "2.0"}, "nodes": [{"children": [i + 1]} for i in range(19999)] + [{}]}
case("gltf_nodes_20000_deep.gltf", json.dumps(deep), INFO, "nodes nest deeper than")
case("gltf_node_cycle.gltf", json.dumps({"asset": {"version": "2.0"}, "nodes": [{"children": [1]}, {"children": [0]}]}),
     INFO, "cycle")
case("gltf_child_out_of_range.gltf", json.dumps({"asset": {"version": "2.0"}, "nodes": [{"children": [5]}]}), INFO,
     "out of range")
case("gltf_two_parents.gltf", json.dumps({"asset": {"version": "2.0"}, "nodes": [{"children": [2]}, {"children": [2]}, {}]}),
     INFO, "more than one parent")
case("gltf_json_too_deep.gltf", "[" * 5000 + "]" * 5000, INFO, "nested deeper than")
case("gltf_huge_accessor.gltf", json.dumps({"asset": {"version": "2.0"}, "accessors": [{"count": 10**12}]}), INFO,
     "out of range")
case("gltf_not_json.gltf", "{ this is not json", INFO, "not valid JSON")
case("glb_bogus_chunk_length.glb", glb({"asset": {"version": "2.0"}}, declared_chunk=0x7FFFFFF0), INFO,
     "past the end of the file")
case("glb_bad_magic.glb", b"glTX" + b"\x00" * 40, INFO, "not a GLB file")
case("glb_header_too_long.glb", struct.pack("<III", 0x46546C67, 2, 10**9) + b"\x00" * 16, INFO, "GLB header claims")
case("glb_version_1.glb", struct.pack("<III", 0x46546C67, 1, 28) + b"\x00" * 16, INFO, "GLB version")
# --- meshes: gzip
case("gz_truncated.ply.gz", gzip.compress((PLY_HEAD.format(v="3") + "end_header\n0 0 0\n").encode(), mtime=0)[:-12], INFO,
     "gzip")
case("gz_corrupt.off.gz", b"\x1f\x8b\x08\x00" + b"\xff" * 60, INFO, "gzip")
case("gz_empty.obj.gz", gzip.compress(b"", mtime=0), INFO, "empty")
case("unknown_extension.xyz", "v 0 0 0\n", INFO, "unsupported mesh format")
# --- images and paintings
SPHERE = "envmap sphere {} -o {out}/m.png"
case("image_garbage.png", b"\x89PNG garbage" + b"\x00" * 50, SPHERE, "")
case("image_empty.png", b"", SPHERE, "file is empty")
case("image_huge_header.png", png(100000, 100000), SPHERE, "over the limit")
case("image_zero_size.png", png(0, 10), SPHERE, "")
case("image_truncated.jpg", b"\xff\xd8\xff\xe0\x00\x10JFIF\x00" + b"\x00" * 20, SPHERE, "")
case("image_not_exr.exr", b"\x76\x2f\x31\x01" + b"\x02" * 60, SPHERE, "")
case("image_text.jpg", "just some text, not a picture", SPHERE, "")


def exr_header(channels, width, height):
    """An OpenEXR scanline header of half channels, with nothing after it (no offsets, no pixels)."""
    def attr(name, kind, body):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(body)) + body
    chlist = b"".join(c.encode() + b"\0" + struct.pack("<iBBBBii", 1, 0, 0, 0, 0, 1, 1) for c in channels) + b"\0"
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    return (b"\x76\x2f\x31\x01" + struct.pack("<i", 2) + attr("channels", "chlist", chlist) +
            attr("compression", "compression", b"\0") + attr("dataWindow", "box2i", box) +
            attr("displayWindow", "box2i", box) + attr("lineOrder", "lineOrder", b"\0") +
            attr("pixelAspectRatio", "float", struct.pack("<f", 1.0)) +
            attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0)) +
            attr("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0")


LAYERS = ["diffuse.B", "diffuse.G", "diffuse.R", "specular.B", "specular.G", "specular.R"]
CONVERT = "envmap convert {} --to equal-area -o {out}/m.exr"
case("exr_layers_truncated.exr", exr_header(LAYERS, 64, 64) + b"\0" * 40, CONVERT, "")
case("exr_layers_huge.exr", exr_header(LAYERS, 200000, 200000), CONVERT, "")
case("exr_diffuse_only.exr", exr_header(LAYERS[:3], 8, 8) + b"\0" * 64, SPHERE, "")
# --- looks
CHECK = "look --check {}"
case("look_one_stop.json", json.dumps({"version": 1, "shading": {"palette": {"stops": [{"color": "#ffffff", "t": 0.5}]}}}),
     CHECK, "look_one_stop.json: shading.palette.stops: needs at least two color stops")
case("look_stops_decrease.json", json.dumps({"version": 1, "shading": {"palette": {"stops": [
    {"color": "#ffffff", "t": 0.8}, {"color": "#000000", "t": 0.2}]}}}), CHECK, "must increase")
case("look_light_1e39.json", '{"version": 1, "shading": {"palette": {"light": [1e39, 0, 0]}}}', CHECK,
     "shading.palette.light")
case("look_rotate_1e39.json", '{"version": 1, "shading": {"rotate_degrees": 1e39}}', CHECK, "shading.rotate_degrees")
case("look_size_wraps.json", '{"version": 1, "shading": {"size": 4294967304}}', CHECK, "shading.size")
case("look_negative_width.json", json.dumps({"version": 1, "lines": {"ridge": {"width": -2}}}), CHECK, "lines.ridge.width")
case("look_unknown_key.json", json.dumps({"version": 1, "lines": {"ridge": {"colour": "#ffffff"}}}), CHECK,
     "lines.ridge.colour: unknown key")
case("look_bad_version.json", json.dumps({"version": 99}), CHECK, "version")
case("look_missing_image.json", json.dumps({"version": 1, "shading": {"source": "image", "image": {"path": "nope.png"}}}),
     CHECK, "look_missing_image.json: shading.image.path: ")
case("look_part_missing_image.json", json.dumps({"version": 3, "parts": [{"match": "eye*"}, {"match": "skin", "shading": {
    "source": "image", "image": {"path": "no_such_matcap.png"}}}]}), CHECK,
     "look_part_missing_image.json: parts[1].shading.image.path: ")
case("look_missing_spec.json", json.dumps({"version": 3, "shading": {"source": "regions", "regions": {"spec": "nope.json"}}}),
     CHECK, "look_missing_spec.json: shading.regions.spec: ")
case("look_missing_texture.json", json.dumps({"version": 3, "lines": {"texture": "nope.png"}}),
     CHECK, "look_missing_texture.json: lines.texture: ")
case("look_part_bad_texture.json", json.dumps({"version": 3, "parts": [{"match": "eye*", "lines": {"texture": "look_part_bad_texture.json"}}]}),
     CHECK, "look_part_bad_texture.json: parts[0].lines.texture: ")
case("look_fractional_persist.json", json.dumps({"version": 3, "lines": {"persist_frames": 2.5}}), CHECK,
     "lines.persist_frames")
case("look_texture_period_zero.json", json.dumps({"version": 3, "lines": {"texture": "dashes", "texture_period_pixels": 0}}),
     CHECK, "lines.texture_period_pixels")
case("look_not_json.json", "{\"version\": 1,,}", CHECK, "not valid JSON: syntax error at line 1")
case("look_deep.json", "[" * 100000 + "]" * 100000, CHECK, "nested deeper than")
case("look_binary.json", b"\x00\xff\xfe\x01\x1b[2J", CHECK, "")
case("look_number_overflow.json", '{"version": 1, "shading": {"rotate_degrees": 1e77777777777777777777777}}', CHECK,
     "a number too large")  # found by fuzz_json_formats: nlohmann's out_of_range escaped as an internal error
case("look_bad_color.json", json.dumps({"version": 1, "background": "#zzzzzz"}), CHECK, "background")
# --- region specs
REGIONS = "envmap regions {} -o {out}/m.png"
case("regions_not_json.json", "{", REGIONS, "not valid JSON")
case("regions_missing_art.json", json.dumps({"version": 1, "art": "nope.png", "regions": []}), REGIONS, "")
case("regions_nan_point.json", '{"version": 1, "art": "a.png", "regions": [{"source": [[0,0],[1,0],[0,1]], '
     '"target": [[NaN,0,1],[0,1,0],[1,0,0]]}]}', REGIONS, "not valid JSON")
case("regions_huge_size.json", json.dumps({"version": 1, "art": "a.png", "size": 4294967304, "regions": []}), REGIONS, "")
# --- jobs files
BATCH = "batch {}"
case("jobs_not_json.jsonl", "{not json\n", BATCH, ":1: not JSON")
case("jobs_unknown_key.jsonl", json.dumps({"mesh": "builtin:cube", "sise": "8x8", "out": "x.png"}) + "\n", BATCH,
     ":1: sise: unknown key")
case("jobs_number_overflow.jsonl", '{"mesh": "builtin:cube", "fov": 1e99999, "out": "x.png"}\n', BATCH,
     ":1: not JSON: a number too large")
case("jobs_missing_mesh.jsonl", json.dumps({"out": "x.png"}) + "\n", BATCH, ":1: mesh: missing")
case("jobs_nan_fov.jsonl", json.dumps({"mesh": "builtin:cube", "fov": "nan", "out": "x.png"}) + "\n", BATCH,
     ":1: fov: expected a finite number")
case("jobs_nan_margin.jsonl", json.dumps({"mesh": "builtin:cube", "margin": "NaN", "out": "x.png"}) + "\n", BATCH,
     ":1: margin: expected a finite number")
case("jobs_nan_vector_merge.jsonl", json.dumps({"mesh": "builtin:cube", "vector_merge": "nan", "out": "x.svg"}) + "\n",
     BATCH, ":1: vector_merge: expected a finite number")
case("jobs_out_is_jobs_file.svg", json.dumps({"mesh": "builtin:cube", "out": "jobs_out_is_jobs_file.svg"}) + "\n", BATCH,
     "would write over its own jobs file")
case("jobs_out_is_its_matcap.jsonl", json.dumps({"mesh": "builtin:cube", "matcap": "image_empty.png",
                                                 "out": "image_empty.png"}) + "\n", BATCH,
     "would write over a file it reads")
case("jobs_deep.jsonl", '{"mesh": "builtin:cube", "out": "x.png", "x": ' + "[" * 100000 + "]" * 100000 + "}\n", BATCH,
     ":1: nested deeper than 64 levels")

with open(os.path.join(ROOT, "MANIFEST.tsv"), "w") as f:
    f.write("# file\tcommand\texit\tmessage (generated by scripts/make_bad_inputs.py)\n")
    for r in rows:
        f.write("\t".join(r) + "\n")
print(f"wrote {len(rows)} cases to {ROOT}")
