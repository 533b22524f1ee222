// SPDX-License-Identifier: GPL-3.0-or-later
#include "distance_view.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <QCoreApplication>
#include <QtConcurrent/QtConcurrentRun>

#include <chrono>
#include <cmath>
#include <limits>

#include "geodesic/distance_field.h"
#include "session.h"
#include "sketch_view.h"

namespace sketch::gui {

double iso_line_spacing(double max) {
  if (!(max > 0) || !std::isfinite(max)) return 0;
  const double raw = max / 10;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double step : {1.0, 2.0, 5.0})
    if (step * power >= raw) return step * power;
  return 10 * power;
}

/// One field, computed on a worker thread: the scan's precomputation first if it has none yet.
struct DistanceView::Job {
  std::shared_ptr<const TriangleMesh> mesh;  ///< kept alive while the job runs
  std::shared_ptr<geodesic::DistanceField> field;
  bool precomputed_here = false;
  double precompute_ms = 0, solve_ms = 0;
  std::vector<MeshPoint> sources;
  int surface = 0;
  int id = 0;
  int generation = 0;
  std::vector<double> distances;
  QString error;
};

namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

/// The annotation's points on a mesh, all on the mesh of the first one.
std::vector<SurfaceHit> points_of(const Document& doc, int id) {
  std::vector<SurfaceHit> all;
  for (const Markup& m : doc.markups)
    if (m.info.id == id)
      for (const ControlPoint& p : m.points)
        if (p.position) all.push_back(*p.position);
  for (const SurfaceCurve& c : doc.curves)
    if (c.info.id == id) all = c.path.points;
  for (const DrawnStroke& s : doc.strokes)
    if (s.info.id == id)
      for (const SurfacePath& p : s.paths)
        all.insert(all.end(), p.points.begin(), p.points.end());
  std::vector<SurfaceHit> out;
  for (const SurfaceHit& h : all)
    if (h.triangle >= 0 && (out.empty() || h.surface == out.front().surface)) out.push_back(h);
  return out;
}

}  // namespace

DistanceView::DistanceView(Session& session, SketchView& view, QObject* parent)
    : QObject(parent),
      session_(session),
      view_(view),
      watcher_(new QFutureWatcher<std::shared_ptr<Job>>(this)),
      colours_(vtkActor::New()),
      lines_(vtkActor::New()) {
  for (vtkActor* a : {colours_, lines_}) {
    a->PickableOff();
    a->VisibilityOff();
    view_.renderer()->AddActor(a);
  }
  connect(&view_, &SketchView::camera_moved, this, [this] {
    if (shown()) place_towards_camera();
  });
  connect(watcher_, &QFutureWatcher<std::shared_ptr<Job>>::finished, this, [this] {
    const std::shared_ptr<Job> job = watcher_->result();
    if (!job || job->generation != generation_) return;
    if (job->field) fields_[job->mesh.get()] = {job->mesh, job->field};
    if (!job->error.isEmpty()) {
      emit message(tr("No distance field from #%1: %2").arg(job->id).arg(job->error));
      return;
    }
    distances_ = job->distances;
    draw(job->surface);
    double max = 0;
    for (double d : distances_)
      if (std::isfinite(d)) max = std::max(max, d);
    const std::string& unit = session_.document().unit;
    emit message(
        tr("Distance from #%1: up to %2 %3, iso-lines every %4 (%5 ms%6)")
            .arg(job->id)
            .arg(max, 0, 'g', 4)
            .arg(QString::fromStdString(unit))
            .arg(spacing_, 0, 'g', 4)
            .arg(job->solve_ms, 0, 'f', 0)
            .arg(job->precomputed_here
                     ? tr("; %1 ms to prepare this scan, once").arg(job->precompute_ms, 0, 'f', 0)
                     : QString()));
    emit field_shown();
  });
}

DistanceView::~DistanceView() {
  watcher_->waitForFinished();
  view_.renderer()->RemoveActor(colours_);
  view_.renderer()->RemoveActor(lines_);
  colours_->Delete();
  lines_->Delete();
}

bool DistanceView::show_from(int id) {
  if (watcher_->isRunning()) {
    emit message(tr("A distance field is being computed; try again when it shows"));
    return false;
  }
  const std::vector<SurfaceHit> points = points_of(session_.document(), id);
  if (points.empty()) {
    emit message(id ? tr("#%1 has no point on a mesh to measure distances from").arg(id)
                    : tr("Select a landmark, line or curve on a mesh"));
    return false;
  }
  const int surface = points.front().surface;
  const auto& scans = session_.scans();
  if (surface < 0 || static_cast<std::size_t>(surface) >= scans.size()) return false;
  auto job = std::make_shared<Job>();
  job->mesh = scans[static_cast<std::size_t>(surface)].mesh;
  if (const auto it = fields_.find(job->mesh.get()); it != fields_.end())
    job->field = it->second.field;
  for (const SurfaceHit& h : points)
    job->sources.push_back(mesh_point_of(h));
  job->surface = surface;
  job->id = id;
  job->generation = ++generation_;
  if (!job->field)
    emit message(tr("Preparing the distance field for this scan (once for the session)…"));
  watcher_->setFuture(QtConcurrent::run([job] {
    try {
      if (!job->field) {
        const auto start = std::chrono::steady_clock::now();
        job->field = std::make_shared<geodesic::DistanceField>(*job->mesh);
        job->precomputed_here = true;
        job->precompute_ms = ms_since(start);
      }
      const auto start = std::chrono::steady_clock::now();
      job->distances = job->field->distances_from(job->sources);
      job->solve_ms = ms_since(start);
    } catch (const std::exception& e) {
      job->error = QString::fromUtf8(e.what());
    }
    return job;
  }));
  return true;
}

void DistanceView::draw(int surface) {
  const auto& scans = session_.scans();
  vtkPolyData* base = scans[static_cast<std::size_t>(surface)].surface;
  double max = 0;
  for (double d : distances_)
    if (std::isfinite(d)) max = std::max(max, d);
  spacing_ = iso_line_spacing(max);
  vtkNew<vtkPolyData> field;
  field->ShallowCopy(base);
  vtkNew<vtkDoubleArray> values;
  values->SetName("geodesic_distance");
  values->SetNumberOfTuples(static_cast<vtkIdType>(distances_.size()));
  for (std::size_t i = 0; i < distances_.size(); ++i)  // no distance: below every iso-line
    values->SetValue(static_cast<vtkIdType>(i), std::isfinite(distances_[i]) ? distances_[i] : -1);
  field->GetPointData()->AddArray(values);
  field->GetPointData()->SetActiveScalars("geodesic_distance");

  vtkNew<vtkMatrix4x4> matrix;
  const AffineTransform& placement = session_.scene().placement(surface);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      matrix->SetElement(r, c, placement.m[static_cast<std::size_t>(4 * r + c)]);

  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.667, 0.0);  // near: blue, far: red
  table->SetSaturationRange(0.75, 0.75);
  table->SetValueRange(1.0, 1.0);
  table->SetTableRange(0, max > 0 ? max : 1);
  table->SetBelowRangeColor(0.6, 0.6, 0.6, 1);
  table->UseBelowRangeColorOn();
  table->Build();
  vtkNew<vtkPolyDataMapper> colour_mapper;
  colour_mapper->SetInputData(field);
  colour_mapper->SetLookupTable(table);
  colour_mapper->SetScalarRange(0, max > 0 ? max : 1);
  colour_mapper->ScalarVisibilityOn();
  colours_->SetMapper(colour_mapper);
  colours_->SetUserMatrix(matrix);
  colours_->VisibilityOn();

  vtkNew<vtkContourFilter> contours;
  contours->SetInputData(field);
  const int levels = spacing_ > 0 ? static_cast<int>(std::floor(max / spacing_)) : 0;
  contours->SetNumberOfContours(levels);
  for (int k = 1; k <= levels; ++k)
    contours->SetValue(k - 1, k * spacing_);
  contours->ComputeScalarsOff();
  contours->Update();
  vtkNew<vtkPolyDataMapper> line_mapper;
  line_mapper->SetInputData(contours->GetOutput());
  line_mapper->ScalarVisibilityOff();
  lines_->SetMapper(line_mapper);
  lines_->SetUserMatrix(matrix);
  lines_->GetProperty()->SetColor(0.1, 0.1, 0.12);
  lines_->GetProperty()->SetLineWidth(1.5);
  lines_->GetProperty()->LightingOff();
  lines_->VisibilityOn();
  lift_ = 1e-3 * length(session_.bounds().diagonal());
  place_towards_camera();
  view_.request_render();
}

void DistanceView::place_towards_camera() {
  // The colours lie on the mesh: drawn a little nearer the eye they win the depth test, and
  // the iso-lines a little nearer still (a translation changes nothing else).
  double d[3];
  view_.renderer()->GetActiveCamera()->GetDirectionOfProjection(d);
  colours_->SetPosition(-d[0] * lift_, -d[1] * lift_, -d[2] * lift_);
  lines_->SetPosition(-2 * d[0] * lift_, -2 * d[1] * lift_, -2 * d[2] * lift_);
}

void DistanceView::hide() {
  ++generation_;  // a field still being computed is not shown
  distances_.clear();
  spacing_ = 0;
  colours_->VisibilityOff();
  lines_->VisibilityOff();
  view_.request_render();
}

void DistanceView::wait() {
  watcher_->waitForFinished();
  QCoreApplication::processEvents();
}

bool DistanceView::shown() const {
  return colours_->GetVisibility() != 0;
}

std::size_t DistanceView::iso_line_cells() const {
  auto* mapper = vtkPolyDataMapper::SafeDownCast(lines_->GetMapper());
  if (!mapper || !lines_->GetVisibility()) return 0;
  auto* data = vtkPolyData::SafeDownCast(mapper->GetInput());
  return data ? static_cast<std::size_t>(data->GetNumberOfLines()) : 0;
}

}  // namespace sketch::gui
