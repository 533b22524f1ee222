// SPDX-License-Identifier: GPL-3.0-or-later
// Markups drawn in the view: landmarks as small spheres with their names beside them, lines and
// angles as polylines through their points (with a small sphere at each). Colours: the
// category's, else the markup's own. Points without a position (skipped landmarks) are not
// drawn.
#pragma once

#include <QObject>

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "sketch/document/document.h"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkProp;
class vtkRenderer;

namespace sketch::gui {

class Session;
class SketchView;

class MarkupActors : public QObject {
  Q_OBJECT
 public:
  /// Follows the session's document (markups come with it), drawing into the view's renderer.
  MarkupActors(Session& session, SketchView& view, QObject* parent);
  ~MarkupActors() override;

  void refresh();

  /// What is drawn now: one sphere per placed point, the lines and angles as polylines, and
  /// the landmarks' names.
  std::size_t sphere_count() const { return spheres_; }
  std::size_t polyline_count() const { return polylines_; }
  const std::vector<std::string>& labels() const { return label_texts_; }
  const std::vector<vtkSmartPointer<vtkActor>>& actors() const { return actors_; }

 private:
  void clear();

  Session& session_;
  SketchView& view_;
  vtkSmartPointer<vtkRenderer> renderer_;  ///< held: the view may be destroyed first
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels_;
  std::vector<std::string> label_texts_;
  std::size_t spheres_ = 0, polylines_ = 0;
};

}  // namespace sketch::gui
