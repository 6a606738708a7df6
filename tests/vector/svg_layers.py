#!/usr/bin/env python3
"""Reads an SVG written by `airbrush render -o X.svg` with a real XML parser and prints, as JSON, its size
and its Inkscape layers: label, number of paths, whether dashed, whether it holds an image, and each path's
first and last point and closed flag (for the pen-travel checks of the tests), its number of points, and
its near-reversals (turns of more than 165 degrees) and repeated points as printed, its rings (subpaths)
and how many of them close, its fill and stroke; and the number of images in the whole file."""
import json
import math
import re
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
INKSCAPE = "{http://www.inkscape.org/namespaces/inkscape}"


def path_points(d):
    numbers = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?", d)]
    return list(zip(numbers[0::2], numbers[1::2])), d.rstrip().endswith("Z")


def reversals_and_repeats(points, closed):
    """Turns of more than 165 degrees, and points the same as the one before (closed: round the seam)."""
    n = len(points)
    repeats = sum(1 for i in range(1, n) if points[i] == points[i - 1])
    reversals = 0
    for i in (range(n) if closed else range(1, n - 1)):
        a, b, c = points[(i - 1) % n], points[i], points[(i + 1) % n]
        u, v = (b[0] - a[0], b[1] - a[1]), (c[0] - b[0], c[1] - b[1])
        lu, lv = math.hypot(*u), math.hypot(*v)
        if lu > 0 and lv > 0 and (u[0] * v[0] + u[1] * v[1]) < math.cos(math.radians(165)) * lu * lv:
            reversals += 1
    return reversals, repeats


def main(path):
    root = ET.parse(path).getroot()
    layers = []
    for g in root.findall(SVG + "g"):
        if g.get(INKSCAPE + "groupmode") != "layer":
            continue
        paths = []
        for p in g.findall(SVG + "path"):
            points, closed = path_points(p.get("d", ""))
            reversals, repeats = reversals_and_repeats(points, closed)
            rings = [r for r in re.split(r"(?=M)", p.get("d", "")) if r.strip()]
            paths.append({"first": points[0], "last": points[-1], "closed": closed, "points": len(points),
                          "reversals": reversals, "repeats": repeats, "rings": len(rings),
                          "rings_closed": sum(1 for r in rings if r.rstrip().endswith("Z")),
                          "fill": p.get("fill"), "stroke": p.get("stroke")})
        layers.append({
            "label": g.get(INKSCAPE + "label"),
            "id": g.get("id"),
            "dashed": g.get("stroke-dasharray") is not None,
            "images": len(g.findall(SVG + "image")),
            "filter": g.get("filter"),
            "paths": paths,
        })
    print(json.dumps({"width": root.get("width"), "height": root.get("height"),
                      "images": len(list(root.iter(SVG + "image"))),
                      "viewBox": root.get("viewBox"), "layers": layers}))


if __name__ == "__main__":
    main(sys.argv[1])
