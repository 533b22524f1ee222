// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSketchDocumentReader.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>

#include "sketch/document/document.h"
#include "sketch_curve_data.h"

vtkStandardNewMacro(vtkSketchDocumentReader);

vtkSketchDocumentReader::vtkSketchDocumentReader() {
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkSketchDocumentReader::~vtkSketchDocumentReader() {
  this->SetFileName(nullptr);
}

int vtkSketchDocumentReader::CanReadFile(const char* name) {
  std::ifstream in(name ? name : "");
  char head[4096] = {};
  in.read(head, sizeof head - 1);
  return std::string(head).find("\"sketch3d\"") != std::string::npos ? 1 : 0;
}

namespace {

/// Half size of unbounded planes: half the diagonal of the curves (1 without curves).
double automatic_plane_size(vtkPolyData* curves) {
  if (curves->GetNumberOfPoints() == 0) return 1.0;
  double b[6];
  curves->GetBounds(b);
  const double d = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                             (b[5] - b[4]) * (b[5] - b[4]));
  return d > 0 ? d / 2 : 1.0;
}

void planes_to_poly_data(const sketch::Document& doc, double size, vtkPolyData* out) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkIntArray> index;
  index->SetName("plane");
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("normal");
  normals->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < doc.planes.size(); ++i) {
    const sketch::DrawingPlane& p = doc.planes[i].plane;
    sketch::Vec3d u, v;
    p.axes(u, v);
    const double hw = p.bounded() ? p.half_width : size;
    const double hh = p.bounded() ? p.half_height : size;
    const sketch::Vec3d n = sketch::normalize(p.normal);
    vtkIdType ids[4];
    const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      const sketch::Vec3d q = p.point + u * (corners[k][0] * hw) + v * (corners[k][1] * hh);
      ids[k] = points->InsertNextPoint(q.x, q.y, q.z);
      normals->InsertNextTuple3(n.x, n.y, n.z);
    }
    quads->InsertNextCell(4, ids);
    index->InsertNextValue(static_cast<int>(doc.meshes.size() + i));  // surface number
  }
  out->SetPoints(points);
  out->SetPolys(quads);
  out->GetCellData()->AddArray(index);
  out->GetPointData()->SetNormals(normals);
}

}  // namespace

int vtkSketchDocumentReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                                vtkInformationVector* out) {
  // Every piece executes (else the pipeline leaves pieces above 0 without arrays).
  for (int i = 0; i < out->GetNumberOfInformationObjects(); ++i)
    out->GetInformationObject(i)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkSketchDocumentReader::RequestData(vtkInformation*, vtkInformationVector**,
                                         vtkInformationVector* out) {
  vtkPolyData* curves = vtkPolyData::GetData(out, 0);
  vtkPolyData* planes = vtkPolyData::GetData(out, 1);
  vtkInformation* info = out->GetInformationObject(0);
  // The whole document is piece 0; the other pieces have the same arrays, empty.
  const bool other_piece = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
                           info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0;
  sketch::Document doc;
  if (!other_piece) {
    if (!this->FileName || !*this->FileName) {
      vtkErrorMacro("no FileName");
      return 0;
    }
    try {
      doc = sketch::load_document(this->FileName);
    } catch (const std::exception& e) {
      vtkErrorMacro(<< e.what());
      return 0;
    }
  }
  sketchpv::CurveBuilder builder;
  vtkNew<vtkStringArray> cell_label, labels;
  cell_label->SetName("label");
  labels->SetName("label");
  vtkNew<vtkDoubleArray> cell_color, colors, lengths;
  cell_color->SetName("color");
  cell_color->SetNumberOfComponents(3);
  colors->SetName("color");
  colors->SetNumberOfComponents(3);
  lengths->SetName("length");
  for (std::size_t k = 0; k < doc.strokes.size(); ++k) {
    const sketch::DrawnStroke& s = doc.strokes[k];
    const auto pieces =
        sketch::evaluate_curve(s.curve, s.projection, s.width, this->SamplesPerSegment);
    builder.add(pieces, static_cast<int>(k));
    for (const auto& piece : pieces) {
      if (piece.empty()) continue;
      cell_label->InsertNextValue(s.info.label);
      cell_color->InsertNextTuple3(s.color.r, s.color.g, s.color.b);
    }
    labels->InsertNextValue(s.info.label);
    colors->InsertNextTuple3(s.color.r, s.color.g, s.color.b);
    lengths->InsertNextValue(s.length());
  }
  builder.finish(curves);
  curves->GetCellData()->AddArray(cell_label);
  curves->GetCellData()->AddArray(cell_color);
  curves->GetFieldData()->AddArray(labels);
  curves->GetFieldData()->AddArray(colors);
  curves->GetFieldData()->AddArray(lengths);
  planes_to_poly_data(doc, this->PlaneSize > 0 ? this->PlaneSize : automatic_plane_size(curves),
                      planes);
  return 1;
}

void vtkSketchDocumentReader::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SamplesPerSegment: " << this->SamplesPerSegment << "\n";
  os << indent << "PlaneSize: " << this->PlaneSize << "\n";
}
