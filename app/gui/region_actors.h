// SPDX-License-Identifier: GPL-3.0-or-later
// Regions drawn on the mesh: each closed stroke or curve on a mesh shows the patch it encloses,
// filled in its category's colour (or its own colour, lightened). The patch is the inside of
// cut_region()'s cut mesh, cut once per annotation and path (a cache keyed by the annotation's id
// and a hash of its path, side and mesh), and drawn slightly towards the viewer so that it never
// fights the mesh for the depth buffer.
#pragma once

#include <QObject>
#include <QString>

#include <vtkSmartPointer.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>

#include "sketch/annotations/region.h"
#include "sketch/document/document.h"
#include "sketch/geometry/vec.h"

class vtkActor;
class vtkCallbackCommand;
class vtkObject;
class vtkPolyData;
class vtkRenderer;

namespace sketch::gui {

class Session;
class SketchView;

/// The closed annotations of a document that may bound a region: strokes and curves that are
/// closed, with a closed path on a mesh.
struct RegionSource {
  int id = 0;
  const SurfacePath* path = nullptr;
  RegionSide side;
  Color color;  ///< the fill colour
};
/// Of shown categories only, unless `hidden_too`.
std::vector<RegionSource> region_sources(const Document& document, const Scene& scene,
                                         bool hidden_too = false);

/// The fill colour of an annotation: its category's colour, else its own colour lightened.
Color region_color(const Document& document, const AnnotationInfo& info, const Color& own);

/// The inside faces of a cut mesh as polydata, points relative to `origin` (double points, so
/// that areas measured on it are the region's).
vtkSmartPointer<vtkPolyData> inside_polydata(const CutMesh& cut, const Vec3d& origin);

class RegionActors : public QObject {
  Q_OBJECT
 public:
  /// Follows the session's strokes and meshes, drawing into the view's renderer.
  RegionActors(Session& session, SketchView& view, QObject* parent);
  ~RegionActors() override;

  /// Brings the actors up to date with the document: cuts regions not in the cache.
  void refresh();

  /// The actor and polydata of the region of annotation `id`, or nullptr (none drawn). A region
  /// whose annotation left the document (deleted, undone) stays cut a while, not drawn, in
  /// case an undo or redo brings it back.
  vtkActor* actor(int id) const;
  vtkPolyData* polydata(int id) const;
  /// Regions drawn now.
  std::size_t count() const;
  /// How many times cut_region() ran since the start (the cache saves the others).
  std::size_t cuts() const { return cuts_; }

 signals:
  /// A region that cannot be cut: said once for each annotation and path.
  void message(const QString& text);

 private:
  struct Entry {
    std::uint64_t key = 0;
    vtkSmartPointer<vtkPolyData> polydata;  ///< null when the region cannot be cut
    vtkSmartPointer<vtkActor> actor;
    Vec3d origin;
    double offset = 0;   ///< how far towards the viewer it is drawn (world units)
    bool shown = false;  ///< in the renderer (its annotation is in the document)
  };
  /// Before each frame: every region moves `offset` towards the camera.
  static void on_render_start(vtkObject* caller, unsigned long, void* self, void*);
  void place_towards_camera();

  Session& session_;
  SketchView& view_;
  vtkSmartPointer<vtkRenderer> renderer_;  ///< held: the view may be destroyed first
  std::map<int, Entry> entries_;
  std::size_t cuts_ = 0;
  vtkSmartPointer<vtkCallbackCommand> observer_;
  unsigned long observer_tag_ = 0;
};

/// A hash of what the region of a path depends on: its points and bindings, the side and the
/// mesh it lies on (its address and triangle count).
std::uint64_t region_key(const SurfacePath& path, const RegionSide& side, const Scene& scene);

}  // namespace sketch::gui
