// SPDX-License-Identifier: GPL-3.0-or-later
// The VTP export, written by libsketch as plain text, read back by VTK's own reader.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "../../unit/strokes/curve_reference.h"
#include "sketch/document/exports.h"

namespace sketch {
namespace {

TEST(VtpExport, LoadsInVtkXmlPolyDataReader) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
  Scene scene;
  scene.add_mesh(mesh);
  Camera c;
  c.position = {0, 0, 4};
  c.viewport_width = 400;
  c.viewport_height = 300;
  Document doc;
  for (int k = 0; k < 2; ++k) {
    Stroke s;
    s.camera = c;
    for (int i = 0; i < 300; ++i)
      s.samples.push_back(
          {50.0 + i, 150 + 40 * std::sin(i * 0.03 + k), 0.2 + i / 400.0, 0, 0, 0.001 * i});
    DrawnStroke d = draw_stroke(scene, s);
    d.info.label = k ? "second <&> stroke" : "first";
    doc.strokes.push_back(std::move(d));
  }
  const auto path = std::filesystem::temp_directory_path() /
                    ("sketch3d-vtp-" + std::to_string(std::random_device{}()) + ".vtp");
  export_document(doc, path.string(), ExportFormat::vtp);

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  std::filesystem::remove(path);
  EXPECT_EQ(reader->GetErrorCode(), 0u);
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_NE(poly, nullptr);
  // The points and lines of the contract (docs/strokes.md: 8 steps per Bézier segment plus the
  // end of each piece), evaluated by the test from the control points.
  std::vector<std::vector<testing::ReferencePoint>> pieces;
  std::size_t expected_points = 0;
  for (const auto& s : doc.strokes) {
    for (auto& piece : testing::reference_curve_points(s.curve))
      pieces.push_back(std::move(piece));
    expected_points += testing::reference_point_count(s.curve);
  }
  EXPECT_EQ(static_cast<std::size_t>(poly->GetNumberOfPoints()), expected_points);
  ASSERT_EQ(static_cast<std::size_t>(poly->GetNumberOfLines()), pieces.size());
  for (const char* name : {"width", "pressure", "arc_length", "triangle_id", "surface", "stroke"})
    EXPECT_NE(poly->GetPointData()->GetArray(name), nullptr) << name;
  auto* labels = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray("label"));
  ASSERT_NE(labels, nullptr);
  ASSERT_EQ(labels->GetNumberOfValues(), 2);
  EXPECT_EQ(labels->GetValue(0), "first");
  EXPECT_EQ(labels->GetValue(1), "second <&> stroke");
  // Each line runs through its piece's points, in order, where the curve is.
  vtkDataArray* pressure = poly->GetPointData()->GetArray("pressure");
  ASSERT_NE(pressure, nullptr);
  vtkNew<vtkIdList> ids;
  poly->GetLines()->InitTraversal();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    ASSERT_TRUE(poly->GetLines()->GetNextCell(ids)) << "line " << k;
    ASSERT_EQ(static_cast<std::size_t>(ids->GetNumberOfIds()), pieces[k].size()) << "line " << k;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
      double p[3];
      poly->GetPoint(ids->GetId(i), p);
      const testing::ReferencePoint& want = pieces[k][static_cast<std::size_t>(i)];
      EXPECT_TRUE(testing::same_point({p[0], p[1], p[2]}, want.position))
          << "line " << k << " point " << i;
      EXPECT_NEAR(pressure->GetTuple1(ids->GetId(i)), want.pressure, 1e-12)
          << "line " << k << " point " << i;
    }
  }
  vtkDataArray* tri = poly->GetPointData()->GetArray("triangle_id");
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    const double t = tri->GetTuple1(i);
    EXPECT_TRUE(t == 0 || t == 1) << i;
  }
  EXPECT_NEAR(poly->GetPointData()->GetArray("width")->GetRange()[1], doc.strokes[1].width * 0.95,
              doc.strokes[1].width * 0.1);
}

}  // namespace
}  // namespace sketch
