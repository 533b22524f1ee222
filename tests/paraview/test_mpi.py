"""SketchStrokeProjection (and SketchCurveOnSurface) under `mpiexec -n 2 pvbatch`: the dragon
is redistributed across the ranks, each rank casts on its piece, the hits are gathered, and the
result must equal the serial one (serial.json from test_projection.py, curve_serial.json from
test_curve_on_surface.py) exactly, and sketch3d-cli's."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *
from paraview import servermanager as sm

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("mpi")
ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
checks.check(ranks == 2, "running on 2 ranks (got %d)" % ranks)

mesh = PLYReader(FileNames=[c.MESH])
numbered = SketchTriangleNumbering(Input=mesh)
parts = RedistributeDataSet(Input=numbered)
parts.UpdatePipeline()
total = parts.GetDataInformation().GetNumberOfCells()
per_rank = [sm.Fetch(parts, r).GetNumberOfCells() for r in range(ranks)]
print("mpi: %d cells, per rank %r (%s)" % (total, per_rank, sm.Fetch(parts, 0).GetClassName()))
checks.check(all(n > 0 for n in per_rank) and sum(per_rank) == total,
             "the surface is split over the ranks: %r of %d cells" % (per_rank, total))

proj = SketchStrokeProjection(Input=parts, StrokeFileName=c.STROKE, CameraFileName=c.CAMERA)
proj.UpdatePipeline()
got = c.plugin_hits(sm.Fetch(proj, idx=1))
curve = c.curve_summary(sm.Fetch(proj, idx=0))
want, count = c.read_cli_hits(os.path.join(out, "ref.csv"))
c.compare_hits(checks, got, want, count, "mpi vs cli")

with open(os.path.join(out, "serial.json")) as f:
    serial = json.load(f)
serial_hits = {int(k): (tuple(v[0]), v[1], v[2], v[3], v[4]) for k, v in serial["hits"].items()}
checks.check(got == serial_hits, "hits equal the serial ones exactly")
exact_curve = {k: ([tuple(p) for p in v] if k == "points" else v) for k, v in curve.items()}
serial_curve = {k: ([tuple(p) for p in v] if k == "points" else v)
                for k, v in serial["curve"].items()}
checks.check(exact_curve == serial_curve, "curve equals the serial one exactly")

curve_serial = os.path.join(out, "curve_serial.json")
if os.path.exists(curve_serial):
    with open(curve_serial) as f:
        reference = json.load(f)
    for mode, direction in ((0, None), (1, [0.0, -1.0, 0.0])):
        polyline = PolyLineSource(Points=[v for p in reference["input"] for v in p])
        onto = SketchCurveOnSurface(Input=parts, Curves=polyline, Mode=mode)
        if direction:
            onto.Direction = direction
        result = c.curve_summary(sm.Fetch(onto, idx=0))
        hits = c.plugin_hits(sm.Fetch(onto, idx=1))
        key = "mode%d" % mode
        want_hits = {int(k): (tuple(v[0]), v[1], v[2], v[3], v[4])
                     for k, v in reference[key]["hits"].items()}
        checks.check(hits == want_hits, "curve on surface %s: hits equal the serial ones" % key)
        result = {k: ([tuple(p) for p in v] if k == "points" else v) for k, v in result.items()}
        want_curve = {k: ([tuple(p) for p in v] if k == "points" else v)
                      for k, v in reference[key]["curve"].items()}
        checks.check(result == want_curve, "curve on surface %s: curve equals serial" % key)
else:
    checks.check(False, "curve_serial.json missing (run test_curve_on_surface.py first)")
checks.finish()
