# SPDX-License-Identifier: GPL-3.0-or-later
"""The projection filters build their surface's mesh and BVH once per change of the surface
input: changing a filter property re-executes the filter (the output changes) without building
them again (SurfaceBuilds stays 1); modifying the input (a Transform upstream) builds them once
more (2)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *
from paraview import servermanager as sm

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("surface_cache")
mesh = PLYReader(FileNames=[c.MESH])
moved = Transform(Input=mesh)
moved.Transform.Translate = [0.0, 0.0, 0.0]


def widths(proxy):
    return c.point_array(sm.Fetch(proxy, idx=0), "width")


def landed(proxy):
    return sm.Fetch(proxy, idx=1).GetNumberOfPoints()


def check_builds(proxy, want, what):
    proxy.UpdatePipeline()
    got = c.surface_builds(proxy)
    checks.check(got == want, "%s: %s (%d builds, want %d)" % (proxy.GetXMLName(), what, got, want))


def move_input(z):
    moved.Transform.Translate = [0.0, 0.0, z]


# Stroke Projection: two property changes, then the input moves.
proj = SketchStrokeProjection(Input=moved, StrokeFileName=c.STROKE, CameraFileName=c.CAMERA)
first = widths(proj)
checks.check(len(first) > 0, "a curve (%d points)" % len(first))
check_builds(proj, 1, "built once")
proj.WidthPx = 2 * proj.WidthPx
wider = widths(proj)
checks.check(len(wider) == len(first) and all(abs(b - 2 * a) <= 1e-9 * max(1.0, abs(b))
                                              for a, b in zip(first, wider)),
             "projection: WidthPx re-executes the filter (the widths double)")
proj.TolerancePx = 2 * proj.TolerancePx
checks.check(len(widths(proj)) != len(wider), "projection: TolerancePx re-executes the filter")
check_builds(proj, 1, "not rebuilt by two property changes")
move_input(0.001)
check_builds(proj, 2, "rebuilt once after the input moved")
check_builds(proj, 2, "an update alone builds nothing")

# Curve On Surface: the projection's curve as the polylines, beside the surface.
curve = sm.Fetch(proj, idx=0)
line = PolyLineSource(Points=[v for i in range(curve.GetNumberOfPoints())
                              for v in (a + d for a, d in zip(curve.GetPoint(i),
                                                              (0.0004, 0.003, 0.0)))])
onto = SketchCurveOnSurface(Input=moved, Curves=line, Mode=0)
all_points = landed(onto)
checks.check(all_points > 0, "curve on surface: %d points land" % all_points)
onto.MaxDistance = 0.0015
checks.check(landed(onto) < all_points, "curve on surface: MaxDistance re-executes the filter")
onto.Mode = 1
onto.Direction = [0.0, -1.0, 0.0]
check_builds(onto, 1, "not rebuilt by three property changes")
move_input(0.002)
check_builds(onto, 2, "rebuilt once after the input moved")
checks.finish()
