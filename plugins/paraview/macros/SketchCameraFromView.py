# SPDX-License-Identifier: GPL-3.0-or-later
"""sketch3d macro: copy the active view's camera into the active Sketch Stroke Projection.

Add it once with Macros > Import new macro... (ParaView copies it into its macros folder); then
select a Sketch Stroke Projection in the Pipeline Browser, click into the render view the
stroke was drawn in, and run the macro from the Macros toolbar. It sets CameraPosition,
CameraFocalPoint, CameraViewUp, CameraViewAngle, CameraParallelProjection, CameraParallelScale
and ViewportSize (the view's size in pixels: display coordinates of the stroke are pixels of
that view, origin bottom-left) and clears CameraFileName. In pvpython, exec() this file after
SetActiveSource()/SetActiveView(), or call camera_from_view(proxy, view).
"""
from paraview.simple import GetActiveSource, GetActiveView


def camera_from_view(proxy, view):
    """Sets the camera properties of a SketchStrokeProjection proxy from a render view."""
    camera = view.GetActiveCamera()
    proxy.CameraFileName = ""
    proxy.CameraPosition = list(camera.GetPosition())
    proxy.CameraFocalPoint = list(camera.GetFocalPoint())
    proxy.CameraViewUp = list(camera.GetViewUp())
    proxy.CameraViewAngle = camera.GetViewAngle()
    proxy.CameraParallelProjection = 1 if camera.GetParallelProjection() else 0
    proxy.CameraParallelScale = camera.GetParallelScale()
    proxy.ViewportSize = [float(v) for v in view.ViewSize]


def _run():
    source, view = GetActiveSource(), GetActiveView()
    if source is None or not hasattr(source, "CameraViewAngle"):
        raise RuntimeError("select a Sketch Stroke Projection in the Pipeline Browser first")
    if view is None or not hasattr(view, "GetActiveCamera"):
        raise RuntimeError("make the render view the stroke was drawn in active first")
    camera_from_view(source, view)


_run()
