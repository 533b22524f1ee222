// SPDX-License-Identifier: GPL-3.0-or-later
#include "landmark_tool.h"

#include "annotation_commands.h"
#include "session.h"
#include "sketch/io/parse_error.h"
#include "sketch/strokes/active_plane.h"
#include "sketch_view.h"

namespace sketch::gui {
namespace {

/// How near (display pixels) a press must be to a point to drag it.
constexpr double kGrabPx = 10;

}  // namespace

LandmarkTool::LandmarkTool(Session& session, SketchView& view, QObject* parent)
    : QObject(parent), session_(session), view_(view) {
  connect(&session_, &Session::strokes_changed, this, &LandmarkTool::template_changed);
}

const Markup* LandmarkTool::template_markup() const {
  const auto i = session_.markup_index(template_id_);
  if (!i) return nullptr;
  const Markup& m = session_.document().markups[*i];
  return m.kind == MarkupKind::landmarks ? &m : nullptr;
}

int LandmarkTool::active_template() const {
  return template_markup() ? template_id_ : 0;
}

void LandmarkTool::set_active_template(int id) {
  template_id_ = id;
  walk_ = TemplateWalk{};
  emit template_changed();
}

QString LandmarkTool::prompt() const {
  const Markup* m = template_markup();
  return m ? QString::fromStdString(walk_.prompt(*m)) : QString();
}

std::optional<std::size_t> LandmarkTool::next_point() const {
  const Markup* m = template_markup();
  return m ? walk_.current(*m) : std::nullopt;
}

bool LandmarkTool::load_template(const QString& path) {
  try {
    const LandmarkTemplate t = load_landmark_template(path.toStdString());
    auto* command =
        new MarkupCommand(session_, 0, sketch::template_markup(t),
                          tr("Load template \"%1\"").arg(QString::fromStdString(t.name)));
    const int id = command->markup_id();
    session_.undo_stack()->push(command);
    set_active_template(id);
    emit message(tr("Template \"%1\": %2").arg(QString::fromStdString(t.name), prompt()));
    return true;
  } catch (const ParseError& e) {
    emit message(QString::fromStdString(e.what()));
    return false;
  }
}

void LandmarkTool::push(const Markup& after, const QString& what) {
  session_.undo_stack()->push(new MarkupCommand(session_, after.info.id, after, what));
}

bool LandmarkTool::skip() {
  const Markup* m = template_markup();
  if (!m) return false;
  Markup after = *m;
  const auto i = walk_.current(after);
  if (!i || !walk_.skip(after)) return false;
  push(after, tr("Skip %1").arg(QString::fromStdString(after.points[*i].name)));
  return true;
}

void LandmarkTool::place_again(std::size_t index) {
  const Markup* m = template_markup();
  if (!m || index >= m->points.size()) return;
  Markup after = *m;
  walk_.redo(after, index);
  push(after, tr("Place %1 again").arg(QString::fromStdString(after.points[index].name)));
}

void LandmarkTool::reorder(std::size_t from, std::size_t to) {
  const Markup* m = template_markup();
  if (!m || from >= m->points.size() || to >= m->points.size() || from == to) return;
  Markup after = *m;
  move_point(after, from, to);
  push(after, tr("Reorder %1").arg(QString::fromStdString(after.points[to].name)));
}

void LandmarkTool::cancel() {
  pending_.clear();
  dragging_.reset();
}

void LandmarkTool::press(double x, double y) {
  const Document& doc = session_.document();
  dragging_ = point_under_pointer(doc.markups, view_.camera(), x, y, kGrabPx,
                                  [&](const Markup& m) { return doc.shown(m.info); });
  if (dragging_ && doc.locked(doc.markups[dragging_->markup].info)) {
    dragging_.reset();
    emit message(tr("That point's category is locked"));
    return;  // not a new point on top of it either
  }
  if (dragging_) {
    drag_id_ = doc.markups[dragging_->markup].info.id;
    ++drag_serial_;
    return;
  }
  place(x, y);
}

void LandmarkTool::move(double x, double y) {
  if (!dragging_) return;
  const auto i = session_.markup_index(drag_id_);
  if (!i) return;
  const Markup& m = session_.document().markups[*i];
  if (dragging_->point >= m.points.size() || !m.points[dragging_->point].position) return;
  const int surface = m.points[dragging_->point].position->surface;
  const auto hit = slide_point(session_.scene(), view_.camera(), x, y, surface);
  if (!hit) return;  // off its surface: the point waits where it was
  Markup after = m;
  after.points[dragging_->point].position = *hit;
  session_.undo_stack()->push(
      new MarkupCommand(session_, drag_id_, after, tr("Move point"), drag_serial_));
}

void LandmarkTool::release() {
  dragging_.reset();
}

void LandmarkTool::place(double x, double y) {
  const ToolMode mode = view_.mode();
  const StrokeSettings settings =
      on_active_plane(session_.settings, session_.scene(), session_.active_plane);
  const auto hit = place_point(session_.scene(), view_.camera(), x, y, settings);
  if (!hit) {
    emit message(tr("Nothing to place a point on there"));
    return;
  }
  if (mode == ToolMode::landmark) {
    if (const Markup* t = template_markup(); t && walk_.current(*t)) {
      Markup after = *t;
      const std::size_t i = *walk_.current(after);
      walk_.place(after, *hit);
      push(after, tr("Place %1").arg(QString::fromStdString(after.points[i].name)));
      return;
    }
    Markup m;
    m.kind = MarkupKind::landmarks;
    m.color = session_.color;
    const std::string name = "L" + std::to_string(session_.document().next_id);
    m.info.label = name;
    m.points.push_back({name, *hit, false});
    push(m, tr("Add landmark"));
    return;
  }
  const std::size_t need = mode == ToolMode::line ? 2 : 3;
  pending_.push_back(*hit);
  if (pending_.size() < need) {
    emit message(mode == ToolMode::line ? tr("Line: click its other end")
                                        : tr("Angle: point %1 of 3").arg(pending_.size() + 1));
    return;
  }
  Markup m;
  m.kind = mode == ToolMode::line ? MarkupKind::line : MarkupKind::angle;
  m.color = session_.color;
  for (const SurfaceHit& h : pending_)
    m.points.push_back({"", h, false});
  pending_.clear();
  push(m, mode == ToolMode::line ? tr("Add line") : tr("Add angle"));
}

}  // namespace sketch::gui
