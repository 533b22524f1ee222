// SPDX-License-Identifier: GPL-3.0-or-later
// The Landmark, Line and Angle tools. A press on a placed point (of a shown, unlocked category)
// drags it: it slides on its own surface, and the whole drag is one undo step. Elsewhere, the
// Landmark tool places the active template's next landmark ("3 of 12: nasion"), or a landmark
// of its own when no template is active or the template is done; the Line tool makes a line of
// two clicks and the Angle tool an angle of three. Points land where a stroke's sample would
// (the placement and active plane of the toolbar and plane panel).
#pragma once

#include <QObject>
#include <QString>

#include <optional>
#include <vector>

#include "sketch/annotations/landmark_template.h"
#include "sketch/annotations/markup_pointer.h"

namespace sketch::gui {

class Session;
class SketchView;

class LandmarkTool : public QObject {
  Q_OBJECT
 public:
  LandmarkTool(Session& session, SketchView& view, QObject* parent);

  void press(double x, double y);
  void move(double x, double y);
  void release();
  /// Forgets the Line or Angle points clicked so far (the tool changed).
  void cancel();

  /// Reads a template file and adds its landmarks markup (one undo step), making it the
  /// active template; false, with a message naming the file and what is wrong, when it cannot.
  bool load_template(const QString& path);
  /// The template the Landmark tool walks through: a landmarks markup's id, or 0 for none.
  int active_template() const;
  void set_active_template(int id);
  /// The active template's markup, or nullptr (also when it was deleted or undone).
  const Markup* template_markup() const;
  /// "3 of 12: nasion", "12 landmarks: 11 placed, 1 skipped", or "" with no template.
  QString prompt() const;
  /// The template point placed next, if any.
  std::optional<std::size_t> next_point() const;
  /// Skips the template's next landmark (undoable); false when there is none.
  bool skip();
  /// Makes template point `index` the next to place, clearing it (undoable).
  void place_again(std::size_t index);
  /// Moves template point `from` to `to` (undoable).
  void reorder(std::size_t from, std::size_t to);
  /// Line and Angle points clicked so far.
  std::size_t pending_points() const { return pending_.size(); }

 signals:
  void message(const QString& text);
  /// The template, its next point or its points changed.
  void template_changed();

 private:
  void place(double x, double y);
  void push(const Markup& after, const QString& what);

  Session& session_;
  SketchView& view_;
  int template_id_ = 0;
  TemplateWalk walk_;
  std::vector<SurfaceHit> pending_;
  std::optional<MarkupPoint> dragging_;
  int drag_id_ = 0;  ///< the markup's id being dragged
  int drag_serial_ = 0;
};

}  // namespace sketch::gui
