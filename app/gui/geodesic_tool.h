// SPDX-License-Identifier: GPL-3.0-or-later
// The Geodesic tool: click points on a mesh and get the shortest path over its surface through
// them. At each click the path shows at once as the edge path pulled straight (often exact
// already), while the exact path (CGAL, on a window of the scan) is solved in the background
// and replaces it. A press on a placed point drags it over its mesh: the preview follows at
// every move, and the exact path is solved again as soon as the last solve is done. Return adds the
// path to the document as a curve (one undo step), Backspace takes back the last point, choosing
// another tool drops the path.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "sketch/annotations/surface_path.h"
#include "sketch/geodesics/edge_graph.h"

namespace sketch::geodesic {
class MovingStop;
}

class vtkActor;
class vtkPolyData;

namespace sketch::gui {

class Session;
class SketchView;

class GeodesicTool : public QObject {
  Q_OBJECT
 public:
  GeodesicTool(Session& session, SketchView& view, QObject* parent);
  ~GeodesicTool() override;

  /// On a placed point: starts dragging it. Elsewhere: adds a point where the click lands on
  /// a mesh (all points on one mesh).
  void press(double x, double y);
  /// While dragging: the point slides over its mesh to (x, y), the preview follows.
  void move(double x, double y);
  void release();
  /// Takes back the last point.
  void remove_last();
  /// Forgets the points and the path.
  void cancel();
  /// Adds the path as a curve (origin "geodesic"), one undo step; false, with a message, when
  /// there are fewer than two points or the exact path is not there yet or failed.
  bool finish();

  std::size_t stop_count() const { return stops_.size(); }
  const SurfacePath& path() const { return path_; }
  /// The path shown is the exact one (not the preview).
  bool exact() const { return exact_; }
  /// Waits for the exact path being solved (tests; the app never blocks on it).
  void wait();

 signals:
  void message(const QString& text);
  /// The points or the path shown changed.
  void path_changed();

 private:
  struct Solve;
  void solve();
  /// The exact solve of the current points, unless one is running (it then starts again when
  /// that one is done).
  void start_exact();
  void show_path();
  std::shared_ptr<const EdgeGraph> graph(int surface);

  Session& session_;
  SketchView& view_;
  std::vector<SurfaceHit> stops_;
  SurfacePath path_;
  bool exact_ = false;
  int generation_ = 0;
  std::optional<std::size_t> dragging_;  ///< the point being dragged
  /// While dragging: the kept sequence trees that give the exact path at each move, built on a
  /// worker thread when the drag starts (and again around the point when it leaves them).
  struct DragTrees;
  void build_trees();
  std::shared_ptr<DragTrees> trees_;
  QFutureWatcher<std::shared_ptr<DragTrees>>* trees_watcher_;
  int drag_serial_ = 0;
  bool exact_wanted_ = false;  ///< the points changed while a solve was running
  bool solving_ = false;       ///< a solve started whose result is not in yet
  QString failure_;            ///< why the exact path failed, for finish()
  QFutureWatcher<std::shared_ptr<Solve>>* watcher_;
  /// Each mesh's edge graph, by the mesh it was built from, holding that mesh (so no other mesh
  /// can come to live at that address while the entry is kept).
  std::map<const TriangleMesh*,
           std::pair<std::shared_ptr<const TriangleMesh>, std::shared_ptr<const EdgeGraph>>>
      graphs_;
  vtkActor* actor_;
  vtkPolyData* line_;
};

}  // namespace sketch::gui
