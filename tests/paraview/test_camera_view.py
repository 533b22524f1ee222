# SPDX-License-Identifier: GPL-3.0-or-later
"""The camera taken from a render view (the SketchCameraFromView macro, run as ParaView runs a
macro) gives the same projection as sketch3d-cli with camera.json, and every hit maps back to
its sample's display coordinates through the view's own renderer. Needs an X display
(xvfb-run -a)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *
from paraview import servermanager as sm

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("camera_from_view")
cam = c.read_camera()
want, count = c.read_cli_hits(os.path.join(out, "ref.csv"))

mesh = PLYReader(FileNames=[c.MESH])
view = CreateRenderView()
view.ViewSize = cam["viewport"]
Show(mesh, view)
Render(view)
camera = view.GetActiveCamera()
camera.SetPosition(cam["position"])
camera.SetFocalPoint(cam["focal_point"])
camera.SetViewUp(cam["view_up"])
camera.SetViewAngle(cam["view_angle"])
Render(view)

proj = SketchStrokeProjection(Input=mesh, StrokeFileName=c.STROKE)
SetActiveSource(proj)
SetActiveView(view)
macro = os.path.join(c.ROOT, "plugins", "paraview", "macros", "SketchCameraFromView.py")
with open(macro) as f:
    exec(compile(f.read(), macro, "exec"), {"__name__": "__main__"})
checks.check(list(proj.ViewportSize) == [float(v) for v in cam["viewport"]], "viewport from view")
checks.check(c.close(proj.CameraPosition, cam["position"], 1e-12), "position from view")
got = c.plugin_hits(sm.Fetch(proj, idx=1))
c.compare_hits(checks, got, want, count, "camera from view")

# Each hit, through the renderer's world-to-display transform, lands on its sample.
renderer = view.GetRenderer()
stroke = c.read_stroke()
worst = 0.0
for i, h in got.items():
    renderer.SetWorldPoint(h[0][0], h[0][1], h[0][2], 1.0)
    renderer.WorldToDisplay()
    x, y, _ = renderer.GetDisplayPoint()
    worst = max(worst, abs(x - stroke[i][0]), abs(y - stroke[i][1]))
print("camera from view: hits land within %.3g px of their samples" % worst)
checks.check(worst < 1e-3, "hits map back to their samples (%.3g px)" % worst)
checks.finish()
