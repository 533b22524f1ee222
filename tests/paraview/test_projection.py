# SPDX-License-Identifier: GPL-3.0-or-later
"""SketchStrokeProjection, serial: the dragon stroke projected in pvbatch matches
`sketch3d-cli project` on the same mesh file (hits, points, triangle ids, barycentrics, and the
fitted curve of its .vtp). Writes serial.json for the MPI test."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *
from paraview import servermanager as sm

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("projection")
want, count = c.read_cli_hits(os.path.join(out, "ref.csv"))
cam = c.read_camera()
mesh = PLYReader(FileNames=[c.MESH])

# 1. The stroke from its CSV file, the camera through the properties.
proj = SketchStrokeProjection(Input=mesh, StrokeFileName=c.STROKE)
c.set_camera(proj, cam)
proj.UpdatePipeline()
hits = sm.Fetch(proj, idx=1)
curve = sm.Fetch(proj, idx=0)
got = c.plugin_hits(hits)
c.compare_hits(checks, got, want, count, "csv stroke")
summary = c.curve_summary(curve)
c.compare_curve_with_vtp(checks, summary,
                         sm.Fetch(XMLPolyDataReader(FileName=[os.path.join(out, "ref.vtp")])),
                         "csv stroke curve")
checks.check(hits.GetFieldData().GetArray("samples").GetTuple1(0) == count, "sample count")

# 2. The camera from camera.json: the same answer.
proj2 = SketchStrokeProjection(Input=mesh, StrokeFileName=c.STROKE, CameraFileName=c.CAMERA)
c.compare_hits(checks, c.plugin_hits(sm.Fetch(proj2, idx=1)), want, count, "camera file")

# 3. The stroke as a polyline of display coordinates (no pressure: hits are the same).
stroke = c.read_stroke()
line = PolyLineSource(Points=[v for x, y, _ in stroke for v in (x, y, 0.0)])
proj3 = SketchStrokeProjection(Input=mesh, Stroke=line)
c.set_camera(proj3, cam)
c.compare_hits(checks, c.plugin_hits(sm.Fetch(proj3, idx=1)), want, count, "polyline stroke")

# 4. An unstructured-grid surface (any dataset): the same triangles, the same answer.
grid = AppendDatasets(Input=mesh)
proj4 = SketchStrokeProjection(Input=grid, StrokeFileName=c.STROKE, CameraFileName=c.CAMERA)
c.compare_hits(checks, c.plugin_hits(sm.Fetch(proj4, idx=1)), want, count, "unstructured grid")

with open(os.path.join(out, "serial.json"), "w") as f:
    json.dump({"hits": {str(k): v for k, v in got.items()}, "curve": summary}, f)
checks.finish()
