#!/usr/bin/env python3
"""Reads an SVG written by `airbrush render -o X.svg` with a real XML parser and prints, as JSON, its size
and its Inkscape layers: label, number of paths, whether dashed, whether it holds an image, and each path's
first and last point and closed flag (for the pen-travel checks of the tests)."""
import json
import re
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
INKSCAPE = "{http://www.inkscape.org/namespaces/inkscape}"


def path_points(d):
    numbers = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?", d)]
    return list(zip(numbers[0::2], numbers[1::2])), d.rstrip().endswith("Z")


def main(path):
    root = ET.parse(path).getroot()
    layers = []
    for g in root.findall(SVG + "g"):
        if g.get(INKSCAPE + "groupmode") != "layer":
            continue
        paths = []
        for p in g.findall(SVG + "path"):
            points, closed = path_points(p.get("d", ""))
            paths.append({"first": points[0], "last": points[-1], "closed": closed, "points": len(points)})
        layers.append({
            "label": g.get(INKSCAPE + "label"),
            "id": g.get("id"),
            "dashed": g.get("stroke-dasharray") is not None,
            "images": len(g.findall(SVG + "image")),
            "paths": paths,
        })
    print(json.dumps({"width": root.get("width"), "height": root.get("height"),
                      "viewBox": root.get("viewBox"), "layers": layers}))


if __name__ == "__main__":
    main(sys.argv[1])
