# SPDX-License-Identifier: GPL-3.0-or-later
"""The plugin on a georeferenced scan: the dragon moved to UTM-like coordinates (500000, 4000000,
100), stored with double-precision points, with the camera and curves moved with it. Stroke
Projection and Curve On Surface must give the original's answers plus the offset: the same
samples hit, the same triangles on at least 99.9% of them, points within 1e-6 of the dragon's
diagonal. With float points in world coordinates they are off by a quarter unit."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("georeferenced")
OFFSET = (500000.0, 4000000.0, 100.0)


def moved(p):
    return [a + b for a, b in zip(p, OFFSET)]


def write_double_vtp(name, xyz, polys=None, line=False):
    """A .vtp with double points (ParaView's sources and Transform filter keep floats)."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for p in xyz:
        points.InsertNextPoint(p)
    data = vtkPolyData()
    data.SetPoints(points)
    if polys is not None:
        data.SetPolys(polys)
    if line:
        cells = vtkCellArray()
        cells.InsertNextCell(len(xyz))
        for i in range(len(xyz)):
            cells.InsertCellPoint(i)
        data.SetLines(cells)
    path = os.path.join(out, name)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    checks.check(writer.Write() == 1, "wrote " + name)
    return XMLPolyDataReader(FileName=[path])


mesh = PLYReader(FileNames=[c.MESH])
original = sm.Fetch(mesh)
far_mesh = write_double_vtp(
    "dragon_utm.vtp", [moved(original.GetPoint(i)) for i in range(original.GetNumberOfPoints())],
    polys=original.GetPolys())
b = original.GetBounds()
diagonal = math.sqrt(sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)))
tolerance = 1e-6 * diagonal


def compare(near, far, label, ties=False):
    """ties: a point nearest to a shared edge or vertex is as near to each triangle there, so
    rounding may name another of them, at the same point."""
    checks.check(sorted(near) == sorted(far), "%s: the same samples land (%d vs %d)"
                 % (label, len(near), len(far)))
    same, worst = 0, 0.0
    for i, n in near.items():
        f = far.get(i)
        if f is None:
            continue
        off = c.distance([x - o for x, o in zip(f[0], OFFSET)], n[0])
        same += f[2] == n[2] or (ties and off <= tolerance)
        worst = max(worst, off)
    checks.check(len(near) > 50, "%s: %d points land" % (label, len(near)))
    checks.check(same >= 0.999 * len(near), "%s: %d of %d on the same triangle"
                 % (label, same, len(near)))
    checks.check(worst <= tolerance, "%s: points off by %.3g (at most %.3g)"
                 % (label, worst, tolerance))
    print("%s: %d points, %d on the same triangle, worst %.3g" % (label, len(near), same, worst))


# Stroke Projection: the camera moves with the scan.
cam = c.read_camera()
far_cam = dict(cam, position=moved(cam["position"]), focal_point=moved(cam["focal_point"]))
near_proj = SketchStrokeProjection(Input=mesh, StrokeFileName=c.STROKE)
c.set_camera(near_proj, cam)
far_proj = SketchStrokeProjection(Input=far_mesh, StrokeFileName=c.STROKE)
c.set_camera(far_proj, far_cam)
compare(c.plugin_hits(sm.Fetch(near_proj, idx=1)), c.plugin_hits(sm.Fetch(far_proj, idx=1)),
        "stroke projection")
near_curve, far_curve = sm.Fetch(near_proj, idx=0), sm.Fetch(far_proj, idx=0)
checks.check(near_curve.GetNumberOfPoints() == far_curve.GetNumberOfPoints(), "curve points")
worst = max(c.distance([x - o for x, o in zip(far_curve.GetPoint(i), OFFSET)],
                       near_curve.GetPoint(i)) for i in range(near_curve.GetNumberOfPoints()))
checks.check(worst <= tolerance, "the fitted curve is the original's plus the offset (%.3g)"
             % worst)

# Curve On Surface: a polyline beside the surface, nearest points and along a direction.
ref = sm.Fetch(near_proj, idx=0)
line = [tuple(a + d for a, d in zip(ref.GetPoint(i), (0.0004, 0.003, 0.001)))
        for i in range(ref.GetNumberOfPoints())]
near_line = write_double_vtp("line.vtp", line, line=True)
far_line = write_double_vtp("line_utm.vtp", [moved(p) for p in line], line=True)
for mode, label in ((0, "nearest points"), (1, "along -y")):
    near_on = SketchCurveOnSurface(Input=mesh, Curves=near_line, Mode=mode,
                                   Direction=[0.0, -1.0, 0.0])
    far_on = SketchCurveOnSurface(Input=far_mesh, Curves=far_line, Mode=mode,
                                  Direction=[0.0, -1.0, 0.0])
    compare(c.plugin_hits(sm.Fetch(near_on, idx=1)), c.plugin_hits(sm.Fetch(far_on, idx=1)), label,
            ties=mode == 0)
checks.finish()
