// SPDX-License-Identifier: GPL-3.0-or-later
#include "knot_tool.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <vector>

#include "document_commands.h"
#include "session.h"
#include "sketch/annotations/markup_pointer.h"
#include "sketch/editing/knot_editing.h"
#include "sketch_view.h"

namespace sketch::gui {
namespace {

/// How near (display pixels) a press must be to a knot to grab it.
constexpr double kGrabPx = 8.0;

vtkActor* overlay_actor(vtkPolyData* data, double r, double g, double b) {
  auto* mapper = vtkPolyDataMapper::New();
  mapper->SetInputData(data);
  auto* actor = vtkActor::New();
  actor->SetMapper(mapper);
  mapper->Delete();
  actor->PickableOff();
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(r, g, b);
  actor->VisibilityOff();
  return actor;
}

}  // namespace

KnotTool::KnotTool(Session& session, SketchView& view,
                   std::function<std::optional<std::size_t>()> selected, QObject* parent)
    : QObject(parent),
      session_(session),
      view_(view),
      selected_(std::move(selected)),
      knots_(vtkPolyData::New()),
      handles_(vtkPolyData::New()) {
  knots_actor_ = overlay_actor(knots_, 1.0, 1.0, 1.0);
  knots_actor_->GetProperty()->SetPointSize(11);
  knots_actor_->GetProperty()->SetRenderPointsAsSpheres(true);
  handles_actor_ = overlay_actor(handles_, 0.35, 0.8, 1.0);
  handles_actor_->GetProperty()->SetLineWidth(2);
  handles_actor_->GetProperty()->SetPointSize(7);
  handles_actor_->GetProperty()->SetRenderPointsAsSpheres(true);
  view_.renderer()->AddActor(handles_actor_);
  view_.renderer()->AddActor(knots_actor_);
  connect(&session_, &Session::strokes_changed, this, [this] { show(on_); });
}

KnotTool::~KnotTool() {
  view_.renderer()->RemoveActor(knots_actor_);
  view_.renderer()->RemoveActor(handles_actor_);
  knots_actor_->Delete();
  handles_actor_->Delete();
  knots_->Delete();
  handles_->Delete();
}

void KnotTool::show(bool on) {
  on_ = on;
  const auto index = selected_();
  const auto& strokes = session_.document().strokes;
  knots_shown_ = 0;
  if (!on || !index || *index >= strokes.size()) {
    knots_actor_->VisibilityOff();
    handles_actor_->VisibilityOff();
    view_.request_render();
    return;
  }
  const DrawnStroke& s = strokes[*index];
  // Knots as points; each handle a line from its knot to its end, with a dot there.
  vtkNew<vtkPoints> knot_points, handle_points;
  vtkNew<vtkCellArray> knot_cells, handle_lines, handle_dots;
  for (const Knot& k : knots(s)) {
    const vtkIdType id = knot_points->InsertNextPoint(k.position.x, k.position.y, k.position.z);
    knot_cells->InsertNextCell(1, &id);
  }
  for (const FittedSegment& seg : s.curve.segments)
    for (const auto& [from, to] : {std::pair{0, 1}, std::pair{3, 2}}) {
      const Vec3d& a = seg.curve.p[static_cast<std::size_t>(from)];
      const Vec3d& b = seg.curve.p[static_cast<std::size_t>(to)];
      const vtkIdType ids[2] = {handle_points->InsertNextPoint(a.x, a.y, a.z),
                                handle_points->InsertNextPoint(b.x, b.y, b.z)};
      handle_lines->InsertNextCell(2, ids);
      handle_dots->InsertNextCell(1, &ids[1]);
    }
  knots_->Initialize();
  knots_->SetPoints(knot_points);
  knots_->SetVerts(knot_cells);
  handles_->Initialize();
  handles_->SetPoints(handle_points);
  handles_->SetLines(handle_lines);
  handles_->SetVerts(handle_dots);
  knots_shown_ = static_cast<std::size_t>(knot_points->GetNumberOfPoints());
  knots_actor_->SetVisibility(knots_shown_ > 0);
  handles_actor_->SetVisibility(knots_shown_ > 0);
  view_.request_render();
}

void KnotTool::press(double x, double y) {
  dragging_.reset();
  const Camera cam = view_.camera();
  const Document& doc = session_.document();
  if (const auto index = selected_(); index && *index < doc.strokes.size()) {
    if (const auto k = knot_under_pointer(doc.strokes[*index], cam, x, y, kGrabPx)) {
      if (doc.locked(doc.strokes[*index].info)) {
        emit message(tr("That stroke's category is locked"));
        return;
      }
      dragging_ = Drag{*index, *k, ++drag_serial_};
      return;
    }
  }
  emit stroke_picked(session_.stroke_at(cam, x, y, kGrabPx));
}

void KnotTool::move(double x, double y) {
  if (!dragging_) return;
  const auto& strokes = session_.document().strokes;
  if (dragging_->stroke >= strokes.size()) return;
  DrawnStroke after = strokes[dragging_->stroke];
  const std::vector<Knot> all = knots(after);
  if (dragging_->knot >= all.size() || all[dragging_->knot].piece >= after.paths.size() ||
      after.paths[all[dragging_->knot].piece].points.empty())
    return;
  const int surface = after.paths[all[dragging_->knot].piece].points.front().surface;
  const auto hit = slide_point(session_.scene(), view_.camera(), x, y, surface);
  if (!hit) return;  // off its surface: the knot waits where it was
  try {
    move_knot(after, session_.scene(), dragging_->knot, *hit);
  } catch (const EditError& e) {
    emit message(tr("Cannot move the knot: %1").arg(e.what()));
    return;
  }
  session_.undo_stack()->push(new EditStrokeCommand(session_, dragging_->stroke, std::move(after),
                                                    tr("Move knot"), dragging_->serial));
}

void KnotTool::release() {
  dragging_.reset();
}

}  // namespace sketch::gui
