# SPDX-License-Identifier: GPL-3.0-or-later
"""The defaults of a new stroke are libsketch's: the plugin's properties start at the settings
sketch3d-cli writes into a document when given no option (sketch::StrokeSettings). Sketch.xml's
default_values are generated from libsketch at configure time; this fails if they diverge."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("defaults")
with open(os.path.join(out, "doc.sketch.json")) as f:
    settings = json.load(f)["annotations"][0]["settings"]
print("libsketch (through sketch3d-cli):", settings)

mesh = PLYReader(FileNames=[c.MESH])
proj = SketchStrokeProjection(Input=mesh)
onto = SketchCurveOnSurface(Input=mesh, Curves=mesh)
expected = {
    # Enumerations read back as their text, which is the document's name of the value.
    (proj, "Placement"): settings["placement"],
    (proj, "OnMiss"): settings["on_miss"],
    (proj, "TolerancePx"): settings["tolerance_px"],
    (proj, "SpacingPx"): settings["spacing_px"],
    (proj, "SmoothingPasses"): settings["smoothing_passes"],
    (proj, "CornerAngle"): settings["corner_angle_deg"],
    (proj, "DepthJumpPx"): settings["depth_jump_px"],
    (proj, "WidthPx"): settings["width_px"],
    (onto, "SmoothingPasses"): settings["smoothing_passes"],
    (onto, "CornerAngle"): settings["corner_angle_deg"],
}
for (proxy, name), want in expected.items():
    got = proxy.GetPropertyValue(name)
    label = "%s.%s" % (proxy.GetXMLName(), name)
    checks.check(got == want, "%s is %r, libsketch %r" % (label, got, want))
checks.finish()
