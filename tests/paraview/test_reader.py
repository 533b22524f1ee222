# SPDX-License-Identifier: GPL-3.0-or-later
"""SketchDocumentReader: a document written by sketch3d-cli (one stroke on the dragon, one
drawing plane) read in pvbatch, against the cli's own VTP export of the same document."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sketch_test_common as c
from paraview.simple import *
from paraview import servermanager as sm

LoadPlugin(c.PLUGIN, ns=globals())
out = c.out_dir()
checks = c.Checks("reader")
doc_path = os.path.join(out, "doc.sketch.json")
with open(doc_path) as f:
    doc = json.load(f)

reader = SketchDocumentReader(FileName=doc_path, SamplesPerSegment=8)
reader.UpdatePipeline()
curves = sm.Fetch(reader, idx=0)
planes = sm.Fetch(reader, idx=1)
vtp = XMLPolyDataReader(FileName=[os.path.join(out, "doc.vtp")])
c.compare_curve_with_vtp(checks, c.curve_summary(curves), sm.Fetch(vtp), "reader")

labels = curves.GetFieldData().GetAbstractArray("label")
checks.check(labels is not None and labels.GetNumberOfValues() == 1 and
             labels.GetValue(0) == "ridge", "field data label is 'ridge'")
cell_labels = curves.GetCellData().GetAbstractArray("label")
checks.check(cell_labels is not None and cell_labels.GetNumberOfValues() == curves.GetNumberOfLines(),
             "one label per polyline")
length = curves.GetFieldData().GetArray("length").GetTuple1(0)
checks.check(abs(length - doc["annotations"][0]["length"]) <= 1e-9 * max(1.0, length),
             "length %r matches the document's %r" % (length, doc["annotations"][0]["length"]))
strokes = set(c.point_array(curves, "stroke"))
checks.check(strokes == {0}, "stroke index array")
for name in ("width", "pressure", "arc_length", "surface", "triangle_id", "piece"):
    checks.check(curves.GetPointData().GetArray(name) is not None, "point array %s" % name)
checks.check(planes.GetNumberOfCells() == 1 and planes.GetNumberOfPoints() == 4,
             "one drawing plane as a quad")
plane_index = planes.GetCellData().GetArray("plane").GetTuple1(0)
checks.check(plane_index == 1, "plane is surface 1 (after the mesh)")
zs = set(round(planes.GetPoint(i)[2], 12) for i in range(4))
checks.check(zs == {0.0}, "plane quad lies in z = 0")

# Fine sampling: 16 steps per segment by default, same curve (ends coincide).
fine = SketchDocumentReader(FileName=doc_path)
data = sm.Fetch(fine, idx=0)
checks.check(data.GetNumberOfPoints() > curves.GetNumberOfPoints(), "default samples finer")
checks.check(c.close(data.GetPoint(0), curves.GetPoint(0), 1e-12), "same start point")
checks.finish()
