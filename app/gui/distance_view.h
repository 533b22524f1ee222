// SPDX-License-Identifier: GPL-3.0-or-later
// View › Distance from selection: the geodesic distance over the scan from the selected
// landmark(s) or curve, as a colour map with iso-lines (CGAL's heat method, app/geodesic). The
// heat method's precomputation is made once per scan for the session, on a worker thread; the
// field itself follows in a fraction of a second.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <vector>

#include "sketch/strokes/surface_hit.h"

class vtkActor;

namespace sketch {
struct TriangleMesh;
namespace geodesic {
class DistanceField;
}
}  // namespace sketch

namespace sketch::gui {

class Session;
class SketchView;

class DistanceView : public QObject {
  Q_OBJECT
 public:
  DistanceView(Session& session, SketchView& view, QObject* parent);
  ~DistanceView() override;

  /// Shows the distance from annotation `id` (its placed points: a landmark markup's, a line's,
  /// a curve's or stroke's bound points), on the mesh its first point is on; false, with a
  /// message, when it has none on a mesh.
  bool show_from(int id);
  void hide();
  /// Waits for the field being computed (tests; the app never blocks on it).
  void wait();

  bool shown() const;
  /// The field shown: one distance per vertex of the mesh (NaN where none), else empty.
  const std::vector<double>& distances() const { return distances_; }
  double spacing() const { return spacing_; }  ///< between iso-lines
  std::size_t iso_line_cells() const;          ///< line cells of the iso-lines drawn

 signals:
  void message(const QString& text);
  void field_shown();

 private:
  struct Job;
  void draw(int surface);
  void place_towards_camera();

  Session& session_;
  SketchView& view_;
  QFutureWatcher<std::shared_ptr<Job>>* watcher_;
  /// Each scan's precomputation, by its mesh, holding the mesh it refers to (so no other mesh
  /// can come to live at that address while the entry is kept).
  struct Prepared {
    std::shared_ptr<const TriangleMesh> mesh;
    std::shared_ptr<geodesic::DistanceField> field;
  };
  std::map<const TriangleMesh*, Prepared> fields_;
  std::vector<double> distances_;
  double spacing_ = 0;
  int generation_ = 0;
  double lift_ = 0;  ///< how far towards the eye the colours are drawn (world units)
  vtkActor* colours_;
  vtkActor* lines_;
};

/// A round spacing for about ten iso-lines up to `max`: 1, 2 or 5 times a power of ten.
double iso_line_spacing(double max);

}  // namespace sketch::gui
