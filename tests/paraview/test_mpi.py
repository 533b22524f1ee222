# SPDX-License-Identifier: GPL-3.0-or-later
"""SketchStrokeProjection (and SketchCurveOnSurface) under `mpiexec -n 2 pvbatch`: the dragon
is redistributed across the ranks, each rank casts on its piece, the hits are gathered, and the
result must equal the serial one (serial.json from test_projection.py, curve_serial.json from
test_curve_on_surface.py) exactly, and sketch3d-cli's. Every rank's own output is valid
polydata with every array (rank 0 the result, the others no points), and a property change
does not build the surface's BVH again."""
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



# What each rank's own output is, as a one-point polydata per rank: sm.Fetch appends the ranks'
# outputs with vtkAppendPolyData, which leaves out empty ones and so cannot show their arrays.
RANK_SUMMARY = """
import json
from vtkmodules.vtkCommonCore import vtkPoints, vtkStringArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController
data = self.GetInputDataObject(0, 0)
names = lambda a: sorted(a.GetArrayName(i) for i in range(a.GetNumberOfArrays())) if a else []
summary = {
    "rank": vtkMultiProcessController.GetGlobalController().GetLocalProcessId(),
    "class": data.GetClassName() if data else None,
    "points": data.GetNumberOfPoints() if data else -1,
    "point": names(data.GetPointData()) if data else [],
    "cell": names(data.GetCellData()) if data else [],
    "field": names(data.GetFieldData()) if data else [],
}
out = self.GetPolyDataOutput()
points = vtkPoints()
points.InsertNextPoint(0, 0, 0)
out.SetPoints(points)
text = vtkStringArray()
text.SetName("summary")
text.InsertNextValue(json.dumps(summary))
out.GetPointData().AddArray(text)
"""


def rank_outputs(proxy, idx):
    """{rank: summary} of output `idx` of `proxy` on every rank."""
    probe = ProgrammableFilter(Input=OutputPort(proxy, idx), OutputDataSetType="vtkPolyData",
                               Script=RANK_SUMMARY)
    data = sm.Fetch(probe)
    text = data.GetPointData().GetAbstractArray("summary")
    summaries = [json.loads(text.GetValue(i)) for i in range(text.GetNumberOfValues())]
    Delete(probe)
    return {s["rank"]: s for s in summaries}


# (output, point arrays, cell arrays, field arrays) of the curve filters.
CURVE_OUTPUTS = ((0, c.CURVE_POINT_ARRAYS, c.CURVE_CELL_ARRAYS, ()),
                 (1, c.HIT_POINT_ARRAYS, (), ()))


def check_ranks(proxy, label, outputs=CURVE_OUTPUTS):
    """Each rank's outputs: polydata with every array named in `outputs`; points on rank 0
    only."""
    for idx, point, cell, field in outputs:
        per_rank = rank_outputs(proxy, idx)
        checks.check(sorted(per_rank) == list(range(ranks)),
                     "%s output %d: every rank answers (%r)" % (label, idx, sorted(per_rank)))
        for r, s in sorted(per_rank.items()):
            what = "%s rank %d output %d" % (label, r, idx)
            checks.check(s["class"] == "vtkPolyData", "%s is polydata (%s)" % (what, s["class"]))
            missing = set(point) - set(s["point"])
            missing |= set(cell) - set(s["cell"])
            missing |= set(field) - set(s["field"])
            checks.check(not missing, "%s has every array (missing %s)" % (what, sorted(missing)))
            checks.check(s["points"] > 0 if r == 0 else s["points"] == 0,
                         "%s: %d points" % (what, s["points"]))


check_ranks(proj, "stroke projection",
            ((0, c.CURVE_POINT_ARRAYS, c.CURVE_CELL_ARRAYS,
              ("length", "tolerance", "pixel", "segments")),
             (1, c.HIT_POINT_ARRAYS, (), ("samples",))))
proj.WidthPx = 2 * proj.WidthPx
proj.UpdatePipeline()
checks.check(c.surface_builds(proj) == 1,
             "a property change builds no BVH (rank 0: %d builds)" % c.surface_builds(proj))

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
        check_ranks(onto, "curve on surface " + key)
else:
    checks.check(False, "curve_serial.json missing (run test_curve_on_surface.py first)")

# The reader: the document on rank 0, the same arrays (empty) on the other ranks.
reader = SketchDocumentReader(FileName=os.path.join(out, "doc.sketch.json"))
check_ranks(reader, "reader",
            ((0, c.CURVE_POINT_ARRAYS, c.CURVE_CELL_ARRAYS + ("label", "color"),
              ("label", "color", "length")),
             (1, ("normal",), ("plane",), ())))
checks.finish()
