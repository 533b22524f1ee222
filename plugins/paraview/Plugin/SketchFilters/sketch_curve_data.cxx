// SPDX-License-Identifier: GPL-3.0-or-later
#include "sketch_curve_data.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <numeric>

#include "sketch_vtk/mesh_adapter.h"

namespace sketchpv {

std::vector<sketch::PenSample> samples_from_polyline(vtkDataSet* stroke) {
  std::vector<sketch::PenSample> samples;
  if (!stroke || stroke->GetNumberOfPoints() == 0) return samples;
  std::vector<vtkIdType> order;
  auto* poly = vtkPolyData::SafeDownCast(stroke);
  if (poly && poly->GetNumberOfLines() > 0) {
    bool done = false;
    sketch_vtk::for_each_cell(poly->GetLines(), [&](vtkIdType n, const vtkIdType* p) {
      if (!done) order.assign(p, p + n);
      done = true;
    });
  } else {
    order.resize(static_cast<std::size_t>(stroke->GetNumberOfPoints()));
    std::iota(order.begin(), order.end(), vtkIdType{0});
  }
  vtkDataArray* pressure = stroke->GetPointData()->GetArray("pressure");
  vtkDataArray* time = stroke->GetPointData()->GetArray("time");
  for (std::size_t i = 0; i < order.size(); ++i) {
    double p[3];
    stroke->GetPoint(order[i], p);
    sketch::PenSample s;
    s.x = p[0];
    s.y = p[1];
    s.pressure = pressure ? pressure->GetTuple1(order[i]) : 1.0;
    s.time = time ? time->GetTuple1(order[i]) : static_cast<double>(i) / 200.0;
    samples.push_back(s);
  }
  return samples;
}

std::vector<std::vector<sketch::Vec3d>> polylines_of(vtkDataSet* input) {
  std::vector<std::vector<sketch::Vec3d>> lines;
  if (!input || input->GetNumberOfPoints() == 0) return lines;
  auto point = [&](vtkIdType id) {
    double p[3];
    input->GetPoint(id, p);
    return sketch::Vec3d{p[0], p[1], p[2]};
  };
  auto* poly = vtkPolyData::SafeDownCast(input);
  if (poly && poly->GetNumberOfLines() > 0) {
    sketch_vtk::for_each_cell(poly->GetLines(), [&](vtkIdType n, const vtkIdType* p) {
      std::vector<sketch::Vec3d> line;
      for (vtkIdType i = 0; i < n; ++i)
        line.push_back(point(p[i]));
      lines.push_back(std::move(line));
    });
  } else {
    lines.emplace_back();
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
      lines.back().push_back(point(i));
  }
  return lines;
}

namespace {

vtkSmartPointer<vtkDoubleArray> doubles(const char* name, int components = 1) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}
vtkSmartPointer<vtkIntArray> ints(const char* name) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}
vtkSmartPointer<vtkIdTypeArray> ids(const char* name) {
  auto a = vtkSmartPointer<vtkIdTypeArray>::New();
  a->SetName(name);
  return a;
}

}  // namespace

void hits_to_poly_data(const sketch::ProjectedStroke& projected,
                       const std::vector<sketch::PenSample>& samples, vtkPolyData* out) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  auto sample = ints("sample");
  auto piece = ints("piece");
  auto surface = ints("surface");
  auto triangle = ids("triangle_id");
  auto bary = doubles("barycentric", 2);
  auto t = doubles("t");
  auto normal = doubles("normal", 3);
  auto pressure = doubles("pressure");
  std::vector<int> piece_of(projected.points.size(), -1);
  for (std::size_t k = 0; k < projected.pieces.size(); ++k)
    for (std::size_t i = projected.pieces[k].first;
         i <= projected.pieces[k].last && i < piece_of.size(); ++i)
      piece_of[i] = static_cast<int>(k);
  for (std::size_t i = 0; i < projected.points.size(); ++i) {
    const auto& h = projected.points[i];
    if (!h) continue;
    const vtkIdType id = points->InsertNextPoint(h->point.x, h->point.y, h->point.z);
    verts->InsertNextCell(1, &id);
    sample->InsertNextValue(static_cast<int>(i));
    piece->InsertNextValue(piece_of[i]);
    surface->InsertNextValue(h->surface);
    triangle->InsertNextValue(static_cast<vtkIdType>(h->triangle));
    bary->InsertNextTuple2(h->b1, h->b2);
    t->InsertNextValue(h->t);
    normal->InsertNextTuple3(h->normal.x, h->normal.y, h->normal.z);
    pressure->InsertNextValue(i < samples.size() ? samples[i].pressure : 1.0);
  }
  out->SetPoints(points);
  out->SetVerts(verts);
  for (vtkDataArray* a : {static_cast<vtkDataArray*>(sample), static_cast<vtkDataArray*>(piece),
                          static_cast<vtkDataArray*>(surface), static_cast<vtkDataArray*>(triangle),
                          static_cast<vtkDataArray*>(bary), static_cast<vtkDataArray*>(t),
                          static_cast<vtkDataArray*>(normal), static_cast<vtkDataArray*>(pressure)})
    out->GetPointData()->AddArray(a);
}

struct CurveBuilder::Arrays {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkSmartPointer<vtkDoubleArray> width = doubles("width");
  vtkSmartPointer<vtkDoubleArray> pressure = doubles("pressure");
  vtkSmartPointer<vtkDoubleArray> arc = doubles("arc_length");
  vtkSmartPointer<vtkIntArray> surface = ints("surface");
  vtkSmartPointer<vtkIdTypeArray> triangle = ids("triangle_id");
  vtkSmartPointer<vtkIntArray> piece = ints("piece");
  vtkSmartPointer<vtkIntArray> stroke = ints("stroke");
  vtkSmartPointer<vtkIntArray> cell_piece = ints("piece");
  vtkSmartPointer<vtkIntArray> cell_stroke = ints("stroke");
};

CurveBuilder::CurveBuilder() : a_(std::make_unique<Arrays>()) {
  a_->points->SetDataTypeToDouble();
}
CurveBuilder::~CurveBuilder() = default;

void CurveBuilder::add(const std::vector<std::vector<sketch::CurvePoint>>& pieces, int stroke) {
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].empty()) continue;
    std::vector<vtkIdType> line;
    for (const sketch::CurvePoint& p : pieces[k]) {
      line.push_back(a_->points->InsertNextPoint(p.position.x, p.position.y, p.position.z));
      a_->width->InsertNextValue(p.width);
      a_->pressure->InsertNextValue(p.pressure);
      a_->arc->InsertNextValue(p.arc_length);
      a_->surface->InsertNextValue(p.surface);
      a_->triangle->InsertNextValue(static_cast<vtkIdType>(p.triangle));
      a_->piece->InsertNextValue(static_cast<int>(k));
      a_->stroke->InsertNextValue(stroke);
    }
    a_->lines->InsertNextCell(static_cast<vtkIdType>(line.size()), line.data());
    a_->cell_piece->InsertNextValue(static_cast<int>(k));
    a_->cell_stroke->InsertNextValue(stroke);
  }
}

void CurveBuilder::finish(vtkPolyData* out) {
  out->SetPoints(a_->points);
  out->SetLines(a_->lines);
  for (vtkDataArray* a :
       {static_cast<vtkDataArray*>(a_->width), static_cast<vtkDataArray*>(a_->pressure),
        static_cast<vtkDataArray*>(a_->arc), static_cast<vtkDataArray*>(a_->surface),
        static_cast<vtkDataArray*>(a_->triangle), static_cast<vtkDataArray*>(a_->piece),
        static_cast<vtkDataArray*>(a_->stroke)})
    out->GetPointData()->AddArray(a);
  out->GetCellData()->AddArray(a_->cell_piece);
  out->GetCellData()->AddArray(a_->cell_stroke);
  a_ = std::make_unique<Arrays>();
  a_->points->SetDataTypeToDouble();
}

void empty_curve_outputs(vtkPolyData* curves, vtkPolyData* hits) {
  CurveBuilder().finish(curves);
  hits_to_poly_data({}, {}, hits);
}

}  // namespace sketchpv
