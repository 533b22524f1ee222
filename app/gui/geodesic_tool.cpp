// SPDX-License-Identifier: GPL-3.0-or-later
#include "geodesic_tool.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <QCoreApplication>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>

#include "annotation_commands.h"
#include "geodesic/windowed_path.h"
#include "scan_loading.h"
#include "scene_actors.h"
#include "session.h"
#include "sketch/annotations/markup_pointer.h"
#include "sketch/geodesics/path_shortening.h"
#include "sketch_view.h"

namespace sketch::gui {

/// The trees of one drag: a copy of the scene (keeping the mesh and its adjacency alive), the
/// edge graph, and the MovingStop built over them.
struct GeodesicTool::DragTrees {
  Scene scene;
  std::shared_ptr<const EdgeGraph> graph;
  std::unique_ptr<geodesic::MovingStop> stop;
  int serial = 0;
};

/// One exact solve, run on a worker thread: it holds a copy of the scene (which keeps the mesh,
/// its adjacency and edge graph alive) and its own copy of the points.
struct GeodesicTool::Solve {
  Scene scene;
  std::shared_ptr<const EdgeGraph> graph;
  std::vector<MeshPoint> stops;
  int surface = 0;
  int generation = 0;
  std::optional<SurfacePath> path;
  QString error;
};

GeodesicTool::GeodesicTool(Session& session, SketchView& view, QObject* parent)
    : QObject(parent),
      session_(session),
      view_(view),
      watcher_(new QFutureWatcher<std::shared_ptr<Solve>>(this)),
      trees_watcher_(new QFutureWatcher<std::shared_ptr<DragTrees>>(this)),
      actor_(vtkActor::New()),
      line_(vtkPolyData::New()) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(line_);
  actor_->SetMapper(mapper);
  actor_->PickableOff();
  actor_->GetProperty()->SetLineWidth(4.0);
  actor_->GetProperty()->LightingOff();
  actor_->VisibilityOff();
  view_.renderer()->AddActor(actor_);
  connect(trees_watcher_, &QFutureWatcher<std::shared_ptr<DragTrees>>::finished, this, [this] {
    const std::shared_ptr<DragTrees> done = trees_watcher_->result();
    if (done && done->stop && done->serial == drag_serial_ && dragging_) trees_ = done;
  });
  connect(watcher_, &QFutureWatcher<std::shared_ptr<Solve>>::finished, this, [this] {
    const std::shared_ptr<Solve> done = watcher_->result();
    solving_ = false;
    if (exact_wanted_) {  // the points changed since: solve them now
      start_exact();
      return;
    }
    if (!done || done->generation != generation_) return;
    if (done->path) {
      path_ = *done->path;
      exact_ = true;
      failure_.clear();
    } else {
      failure_ = done->error;
      emit message(tr("No exact path: %1").arg(done->error));
    }
    show_path();
  });
}

GeodesicTool::~GeodesicTool() {
  watcher_->waitForFinished();
  trees_watcher_->waitForFinished();
  view_.renderer()->RemoveActor(actor_);
  actor_->Delete();
  line_->Delete();
}

std::shared_ptr<const EdgeGraph> GeodesicTool::graph(int surface) {
  const std::shared_ptr<const TriangleMesh>& mesh =
      session_.scans().at(static_cast<std::size_t>(surface)).mesh;
  auto& [kept, g] = graphs_[mesh.get()];
  if (!g) {
    kept = mesh;
    g = std::make_shared<const EdgeGraph>(*mesh);
  }
  return g;
}

void GeodesicTool::press(double x, double y) {
  constexpr double grab_px = 10;
  dragging_.reset();
  double best = grab_px;
  for (std::size_t i = 0; i < stops_.size(); ++i) {
    const Vec3d d = view_.camera().to_display(stops_[i].point);
    const double distance = std::hypot(d.x - x, d.y - y);
    if (d.z > 0 && distance <= best) {
      best = distance;
      dragging_ = i;
    }
  }
  if (dragging_) {
    ++drag_serial_;
    build_trees();  // ready, with luck, before the first move
    return;
  }
  const Scene& scene = session_.scene();
  StrokeSettings settings = session_.settings;
  settings.placement = Placement::meshes;  // a geodesic runs over a mesh
  const auto hit = place_point(scene, view_.camera(), x, y, settings);
  if (!hit || hit->triangle < 0) {
    emit message(tr("A geodesic runs over a mesh: click on one"));
    return;
  }
  if (!stops_.empty() && hit->surface != stops_.front().surface) {
    emit message(tr("All the points of a geodesic are on one mesh"));
    return;
  }
  stops_.push_back(*hit);
  solve();
}

void GeodesicTool::build_trees() {
  if (trees_watcher_->isRunning() || !dragging_ || stops_.size() < 2) return;
  const int surface = stops_[*dragging_].surface;
  auto job = std::make_shared<DragTrees>();
  job->scene = session_.scene();
  job->graph = graph(surface);
  job->serial = drag_serial_;
  std::vector<MeshPoint> points;
  for (const SurfaceHit& h : stops_)
    points.push_back(mesh_point_of(h));
  const std::size_t moving = *dragging_;
  trees_watcher_->setFuture(QtConcurrent::run([job, points, moving, surface] {
    try {
      job->stop = std::make_unique<geodesic::MovingStop>(*job->graph, job->scene.adjacency(surface),
                                                         points, moving);
      job->stop->prepare(points[moving]);
    } catch (const std::exception&) {
      job->stop.reset();  // the drag goes on with the preview and the solves
    }
    return job;
  }));
}

void GeodesicTool::move(double x, double y) {
  if (!dragging_ || *dragging_ >= stops_.size()) return;
  const int surface = stops_[*dragging_].surface;
  const auto hit = slide_point(session_.scene(), view_.camera(), x, y, surface);
  if (!hit || hit->triangle < 0) return;  // off its mesh: the point waits where it was
  stops_[*dragging_] = *hit;
  // The exact path at once from the drag's trees when they hold it; otherwise the preview and
  // a solve in the background, and the trees built again around the point.
  if (trees_) {
    try {
      const Scene& scene = session_.scene();
      if (auto exact = trees_->stop->path_from_trees(mesh_point_of(*hit),
                                                     {scene.placement(surface), surface})) {
        ++generation_;  // a solve still running is for older points
        path_ = std::move(exact->path);
        exact_ = true;
        failure_.clear();
        show_path();
        return;
      }
    } catch (const std::exception&) {
    }
    trees_.reset();
  }
  solve();
  build_trees();
}

void GeodesicTool::release() {
  dragging_.reset();
  trees_.reset();
  ++drag_serial_;
}

void GeodesicTool::remove_last() {
  if (stops_.empty()) return;
  trees_.reset();
  stops_.pop_back();
  solve();
}

void GeodesicTool::cancel() {
  dragging_.reset();
  trees_.reset();
  stops_.clear();
  solve();
}

void GeodesicTool::solve() {
  ++generation_;
  exact_ = false;
  failure_.clear();
  path_ = {};
  if (stops_.size() == 1) path_.points = stops_;
  if (stops_.size() < 2) {
    show_path();
    return;
  }
  const Scene& scene = session_.scene();
  const int surface = stops_.front().surface;
  const TriangleMesh& mesh = scene.mesh(surface);
  const std::shared_ptr<const EdgeGraph> g = graph(surface);
  // The preview: each leg's edge path pulled straight (a few milliseconds).
  for (std::size_t i = 0; i + 1 < stops_.size(); ++i) {
    const auto edges = edge_graph_path(*g, mesh_point_of(stops_[i]), mesh_point_of(stops_[i + 1]));
    if (!edges && dragging_) {  // dragged onto another part: no path until it comes back
      path_ = {};
      show_path();
      return;
    }
    if (!edges) {
      emit message(tr("No path over the surface joins point %1 and point %2 (other parts of "
                      "the mesh)")
                       .arg(i + 1)
                       .arg(i + 2));
      stops_.pop_back();
      solve();
      return;
    }
    const MeshPath pulled = shorten_path(mesh, scene.adjacency(surface), *edges);
    for (std::size_t j = i == 0 ? 0 : 1; j < pulled.points.size(); ++j)
      path_.points.push_back(world_hit(mesh, pulled.points[j], scene.placement(surface), surface));
  }
  show_path();
  start_exact();
}

void GeodesicTool::start_exact() {
  if (watcher_->isRunning()) {
    exact_wanted_ = true;
    return;
  }
  exact_wanted_ = false;
  if (stops_.size() < 2) return;
  solving_ = true;
  const Scene& scene = session_.scene();
  const int surface = stops_.front().surface;
  auto job = std::make_shared<Solve>();
  job->scene = scene;
  job->graph = graph(surface);
  job->surface = surface;
  job->generation = generation_;
  for (const SurfaceHit& h : stops_)
    job->stops.push_back(mesh_point_of(h));
  watcher_->setFuture(QtConcurrent::run([job] {
    try {
      job->path = geodesic::windowed_shortest_path(
                      *job->graph, job->scene.adjacency(job->surface), job->stops,
                      {job->scene.placement(job->surface), job->surface})
                      .path;
    } catch (const std::exception& e) {
      job->error = QString::fromUtf8(e.what());
    }
    return job;
  }));
}

void GeodesicTool::wait() {
  trees_watcher_->waitForFinished();
  QCoreApplication::processEvents();
  while (solving_) {
    watcher_->waitForFinished();
    QCoreApplication::processEvents();  // delivers finished(), which may start the next solve
  }
}

void GeodesicTool::show_path() {
  std::vector<Vec3d> points;
  for (const SurfaceHit& h : path_.points)
    points.push_back(h.point);
  const Vec3d origin = display_origin(points);
  line_->ShallowCopy(polyline(points, {}, origin));
  actor_->SetPosition(origin.x, origin.y, origin.z);
  // Exact: the colour paths are drawn in; the preview: a paler one.
  const Color c = session_.color;
  const double fade = exact_ ? 1.0 : 0.45;
  actor_->GetProperty()->SetColor(1 - fade * (1 - c.r), 1 - fade * (1 - c.g), 1 - fade * (1 - c.b));
  actor_->SetVisibility(points.size() >= 2);
  view_.request_render();
  emit path_changed();
}

bool GeodesicTool::finish() {
  if (stops_.size() < 2) {
    emit message(tr("A geodesic needs two points or more: click on the mesh"));
    return false;
  }
  if (!exact_) {
    emit message(failure_.isEmpty() ? tr("The exact path is still being solved")
                                    : tr("No exact path: %1").arg(failure_));
    return false;
  }
  ImportedParts parts = session_.imported_parts();
  SurfaceCurve curve;
  curve.info.id = parts.next_id++;
  curve.path = path_;
  curve.origin = "geodesic";
  curve.color = session_.color;
  parts.curves.push_back(curve);
  session_.undo_stack()->push(new ImportCommand(session_, parts, tr("Geodesic path")));
  emit message(tr("Geodesic %1: length %2").arg(curve.info.id).arg(path_.length(), 0, 'g', 6));
  stops_.clear();
  solve();
  return true;
}

}  // namespace sketch::gui
