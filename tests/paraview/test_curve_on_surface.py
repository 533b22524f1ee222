# SPDX-License-Identifier: GPL-3.0-or-later
"""SketchCurveOnSurface, serial: a 3D polyline near the dragon (sketch3d-cli's curve, moved off
the surface) projected to the nearest surface points and along a direction. Nearest points are
checked against VTK's vtkCellLocator; direction hits must lie on the surface along the ray.
Writes curve_serial.json for the MPI test."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkCellLocator

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("curve_on_surface")
mesh = PLYReader(FileNames=[c.MESH])
surface = sm.Fetch(mesh)
locator = vtkCellLocator()
locator.SetDataSet(surface)
locator.BuildLocator()


def nearest(p):
    q, cell, sub, d2 = [0.0, 0.0, 0.0], reference(0), reference(0), reference(0.0)
    locator.FindClosestPoint(list(p), q, cell, sub, d2)
    return q, int(cell), float(d2) ** 0.5


# The input: the cli's fitted curve, moved off the surface.
vtp = sm.Fetch(XMLPolyDataReader(FileName=[os.path.join(out, "ref.vtp")]))
offset = (0.0004, 0.003, 0.001)
longest = max((vtp.GetCell(k) for k in range(vtp.GetNumberOfCells())),
              key=lambda cell: cell.GetNumberOfPoints())
ids = [longest.GetPointId(j) for j in range(longest.GetNumberOfPoints())]
line = [tuple(a + b for a, b in zip(vtp.GetPoint(i), offset)) for i in ids]
polyline = PolyLineSource(Points=[v for p in line for v in p])
reference_dump = {"input": line}

# Nearest points, against vtkCellLocator (distances within 1e-9, the same triangles).
onto = SketchCurveOnSurface(Input=mesh, Curves=polyline, Mode=0)
hits = c.plugin_hits(sm.Fetch(onto, idx=1))
curve = sm.Fetch(onto, idx=0)
checks.check(len(hits) == len(line), "every point lands (%d of %d)" % (len(hits), len(line)))
same_triangle = 0
for i, p in enumerate(line):
    q, cell, d = nearest(p)
    h = hits[i]
    checks.check(abs(c.distance(h[0], p) - d) <= 1e-9, "point %d: distance %.12g, locator %.12g"
                 % (i, c.distance(h[0], p), d))
    # A point nearest to a shared edge or vertex is as near to each triangle there: the
    # locator and the BVH may name different ones, at the same point.
    same_triangle += h[2] == cell
    checks.check(h[2] == cell or c.distance(h[0], q) <= 1e-9,
                 "point %d: triangle %d, locator %d at another point" % (i, h[2], cell))
checks.check(curve.GetNumberOfLines() >= 1 and curve.GetNumberOfPoints() > 1, "a fitted curve")
worst = max(nearest(curve.GetPoint(i))[2] for i in range(curve.GetNumberOfPoints()))
# The landed points are on the surface; the straight chords between them (what the fit sees)
# cut corners by up to `chord`; the fitted curve must stay as close as that.
landed = [hits[i][0] for i in sorted(hits)]
chord = max(nearest([(a + b) / 2 for a, b in zip(p, q)])[2] for p, q in zip(landed, landed[1:]))
print("nearest: %d points, %d same triangles, curve off the surface by at most %.3g (chords %.3g)"
      % (len(line), same_triangle, worst, chord))
checks.check(worst <= 1.5 * chord + 1e-4, "the fitted curve stays on the surface (%.3g)" % worst)
reference_dump["mode0"] = {"hits": {str(k): v for k, v in hits.items()},
                           "curve": c.curve_summary(curve)}

# Along a direction: each hit is on the surface, straight below its point.
down = SketchCurveOnSurface(Input=mesh, Curves=polyline, Mode=1, Direction=[0.0, -1.0, 0.0])
hits = c.plugin_hits(sm.Fetch(down, idx=1))
curve = sm.Fetch(down, idx=0)
checks.check(len(hits) > 0.5 * len(line), "most points land (%d of %d)" % (len(hits), len(line)))
for i, h in hits.items():
    p = line[i]
    checks.check(abs(h[0][0] - p[0]) < 1e-6 and abs(h[0][2] - p[2]) < 1e-6,
                 "point %d moved along y only" % i)
    checks.check(nearest(h[0])[2] < 1e-6, "point %d lies on the surface" % i)
checks.check(curve.GetNumberOfLines() >= 1, "a fitted curve along the direction")
reference_dump["mode1"] = {"hits": {str(k): v for k, v in hits.items()},
                           "curve": c.curve_summary(curve)}

with open(os.path.join(out, "curve_serial.json"), "w") as f:
    json.dump(reference_dump, f)
checks.finish()
