# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers shared by the sketch3d pvbatch tests: reading the sketch3d-cli reference files and
turning fetched vtkPolyData into plain Python lists. No ParaView proxies here."""
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
MESH = os.path.join(ROOT, "resources", "sample", "dragon.ply")
CAMERA = os.path.join(ROOT, "tests", "data", "strokes", "dragon_camera.json")
STROKE = os.path.join(ROOT, "tests", "data", "strokes", "dragon_stroke.csv")
PLUGIN = os.environ.get("SKETCH_PLUGIN", "")


def out_dir():
    return sys.argv[1] if len(sys.argv) > 1 else os.getcwd()


def read_camera(path=CAMERA):
    with open(path) as f:
        return json.load(f)


def read_stroke(path=STROKE):
    with open(path) as f:
        return [(float(r["x"]), float(r["y"]), float(r["pressure"])) for r in csv.DictReader(f)]


def read_cli_hits(path):
    """sketch3d-cli project --out X.csv: {index: (point, surface, triangle, b1, b2)} of the hits,
    and the number of samples."""
    hits, count = {}, 0
    with open(path) as f:
        for row in csv.DictReader(f):
            count += 1
            if row["hit"] == "1":
                hits[int(row["index"])] = (
                    (float(row["x"]), float(row["y"]), float(row["z"])),
                    int(row["surface"]), int(row["triangle"]),
                    float(row["b1"]), float(row["b2"]))
    return hits, count


def set_camera(proxy, cam):
    proxy.CameraPosition = cam["position"]
    proxy.CameraFocalPoint = cam["focal_point"]
    proxy.CameraViewUp = cam["view_up"]
    proxy.CameraViewAngle = cam["view_angle"]
    proxy.CameraParallelProjection = 1 if cam["parallel_projection"] else 0
    proxy.CameraParallelScale = cam["parallel_scale"]
    proxy.ViewportSize = cam["viewport"]


def point_array(data, name):
    a = data.GetPointData().GetArray(name)
    assert a is not None, "no point array %s" % name
    n = a.GetNumberOfComponents()
    return [a.GetTuple(i) if n > 1 else a.GetTuple1(i) for i in range(a.GetNumberOfTuples())]


# The arrays of the filters' outputs (docs/paraview.md), on every rank, even without points.
CURVE_POINT_ARRAYS = ("width", "pressure", "arc_length", "surface", "triangle_id", "piece",
                      "stroke")
CURVE_CELL_ARRAYS = ("piece", "stroke")
HIT_POINT_ARRAYS = ("sample", "piece", "surface", "triangle_id", "barycentric", "t", "normal",
                    "pressure")


def array_names(attributes):
    """The names of the arrays of a vtkPointData, vtkCellData or vtkFieldData."""
    return {attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays())}


def surface_builds(proxy):
    """The filter's SurfaceBuilds: how many times it built its surface's mesh and BVH."""
    proxy.SMProxy.UpdatePropertyInformation()
    return proxy.SMProxy.GetProperty("SurfaceBuilds").GetElement(0)


def points_of(data):
    return [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]


def plugin_hits(data):
    """Projected-points output -> {sample: (point, surface, triangle, b1, b2)}."""
    samples = point_array(data, "sample")
    surface = point_array(data, "surface")
    tri = point_array(data, "triangle_id")
    bary = point_array(data, "barycentric")
    pts = points_of(data)
    return {int(samples[i]): (pts[i], int(surface[i]), int(tri[i]), bary[i][0], bary[i][1])
            for i in range(len(samples))}


def curve_summary(data):
    """Curve output -> plain lists, for exact comparisons and JSON dumps."""
    return {
        "points": points_of(data),
        "width": point_array(data, "width"),
        "pressure": point_array(data, "pressure"),
        "arc_length": point_array(data, "arc_length"),
        "triangle_id": [int(t) for t in point_array(data, "triangle_id")],
        "lines": data.GetNumberOfLines(),
    }


def close(a, b, rel=1e-6):
    scale = max(1.0, max(abs(x) for x in a), max(abs(x) for x in b))
    return all(abs(x - y) <= rel * scale for x, y in zip(a, b))


class Checks:
    """Collects failed checks; exits non-zero at the end when any failed."""

    def __init__(self, name):
        self.name, self.failures, self.count = name, [], 0

    def check(self, ok, what):
        self.count += 1
        if not ok:
            self.failures.append(what)
            print("FAIL %s: %s" % (self.name, what))

    def finish(self):
        print("%s: %d checks, %d failed" % (self.name, self.count, len(self.failures)))
        sys.stdout.flush()
        if self.failures:
            sys.exit(1)


def compare_hits(checks, got, want, count, label):
    checks.check(sorted(got) == sorted(want), "%s: same samples hit (%d vs %d of %d)"
                 % (label, len(got), len(want), count))
    worst = 0.0
    for i, w in want.items():
        g = got.get(i)
        if g is None:
            continue
        checks.check(g[2] == w[2], "%s: sample %d triangle %d, cli %d" % (label, i, g[2], w[2]))
        checks.check(g[1] == w[1], "%s: sample %d surface %d, cli %d" % (label, i, g[1], w[1]))
        checks.check(close(g[0], w[0]), "%s: sample %d point %r, cli %r" % (label, i, g[0], w[0]))
        checks.check(close(g[3:5], w[3:5]), "%s: sample %d barycentrics" % (label, i))
        worst = max(worst, max(abs(x - y) for x, y in zip(g[0], w[0])))
    print("%s: %d hits of %d samples, worst point difference %.3g" % (label, len(want), count, worst))


def compare_curve_with_vtp(checks, got, vtp, label):
    """The curve output against sketch3d-cli's .vtp of the same stroke (8 steps per segment)."""
    want = curve_summary(vtp)
    checks.check(got["lines"] == want["lines"], "%s: %d pieces, cli %d"
                 % (label, got["lines"], want["lines"]))
    checks.check(len(got["points"]) == len(want["points"]), "%s: %d curve points, cli %d"
                 % (label, len(got["points"]), len(want["points"])))
    for k in ("points",):
        ok = all(close(a, b) for a, b in zip(got[k], want[k]))
        checks.check(ok, "%s: curve %s match the cli's" % (label, k))
    for k in ("width", "pressure", "arc_length"):
        ok = all(close([a], [b]) for a, b in zip(got[k], want[k]))
        checks.check(ok, "%s: curve %s match the cli's" % (label, k))
    checks.check(got["triangle_id"] == want["triangle_id"], "%s: curve triangle ids" % label)


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
