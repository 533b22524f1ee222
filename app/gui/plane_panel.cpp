// SPDX-License-Identifier: GPL-3.0-or-later
#include "plane_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "document_commands.h"
#include "session.h"
#include "sketch/geometry/plane_construction.h"
#include "sketch/strokes/stroke_plane.h"

namespace sketch::gui {

PlanePanel::PlanePanel(Session& session, std::function<Camera()> view_camera,
                       std::function<std::optional<std::size_t>()> selected_stroke, QWidget* parent)
    : QDockWidget(tr("Drawing planes"), parent),
      session_(session),
      view_camera_(std::move(view_camera)),
      selected_stroke_(std::move(selected_stroke)),
      planes_(new QComboBox) {
  setObjectName("plane_panel");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->addWidget(planes_);
  auto* grid = new QGridLayout;
  const char* names[6] = {"x", "y", "z", "nx", "ny", "nz"};
  for (int i = 0; i < 6; ++i) {
    numbers_[i] = new QDoubleSpinBox;
    numbers_[i]->setRange(-1e9, 1e9);
    numbers_[i]->setDecimals(5);
    numbers_[i]->setSingleStep(i < 3 ? 0.001 : 0.05);
    grid->addWidget(new QLabel(names[i]), i / 3 * 2, i % 3);
    grid->addWidget(numbers_[i], i / 3 * 2 + 1, i % 3);
    connect(numbers_[i], &QDoubleSpinBox::editingFinished, this, &PlanePanel::apply_numbers);
  }
  layout->addLayout(grid);
  auto* buttons = new QGridLayout;
  auto button = [&](const QString& text, int row, int col, auto fn) {
    auto* b = new QPushButton(text);
    connect(b, &QPushButton::clicked, this, fn);
    buttons->addWidget(b, row, col);
  };
  button(tr("Front"), 0, 0, [this] { preset({0, 0, 1}, tr("Front")); });
  button(tr("Side"), 0, 1, [this] { preset({1, 0, 0}, tr("Side")); });
  button(tr("Top"), 0, 2, [this] { preset({0, 1, 0}, tr("Top")); });
  button(tr("Facing view"), 1, 0, [this] { facing_view(); });
  button(tr("Through picked"), 1, 1, [this] { through_picked_point(); });
  button(tr("Along normal"), 1, 2, [this] { along_picked_normal(); });
  button(tr("Fit to stroke"), 2, 0, [this] { fit_to_selected_stroke(); });
  button(tr("Add"), 2, 1, [this] { add_plane(); });
  button(tr("Remove"), 2, 2, [this] { remove_plane(); });
  layout->addLayout(buttons);
  layout->addStretch();
  setWidget(body);

  connect(planes_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (refreshing_ || i < 0) return;
    session_.active_plane = i;
    emit session_.planes_changed();
  });
  connect(&session_, &Session::planes_changed, this, &PlanePanel::refresh);
  refresh();
}

void PlanePanel::refresh() {
  refreshing_ = true;
  const auto& planes = session_.document().planes;
  planes_->clear();
  for (std::size_t i = 0; i < planes.size(); ++i)
    planes_->addItem(tr("Plane %1").arg(i + 1));
  planes_->setCurrentIndex(session_.active_plane);
  const bool has = session_.active_plane < static_cast<int>(planes.size()) && !planes.empty();
  for (int i = 0; i < 6; ++i) {
    numbers_[i]->setEnabled(has);
    if (!has) continue;
    const DrawingPlane& p = planes[session_.active_plane].plane;
    const Vec3d n = normalize(p.normal);
    numbers_[i]->setValue(i < 3 ? p.point[i] : n[i - 3]);
  }
  refreshing_ = false;
}

void PlanePanel::set_active(const DrawingPlane& plane, const QString& what) {
  std::vector<DocumentPlane> planes = session_.document().planes;
  if (planes.empty()) {
    planes.push_back({});
    session_.active_plane = 0;
  }
  planes[session_.active_plane].plane = plane;
  session_.undo_stack()->push(new SetPlanesCommand(session_, std::move(planes), what));
}

void PlanePanel::apply_numbers() {
  if (refreshing_ || session_.document().planes.empty()) return;
  DrawingPlane p = session_.document().planes[session_.active_plane].plane;
  const Vec3d n{numbers_[3]->value(), numbers_[4]->value(), numbers_[5]->value()};
  if (length(n) == 0) {
    emit message(tr("A plane's normal cannot be zero"));
    refresh();
    return;
  }
  p.point = {numbers_[0]->value(), numbers_[1]->value(), numbers_[2]->value()};
  p.normal = n;
  if (p == session_.document().planes[session_.active_plane].plane) return;
  set_active(p, tr("Move plane"));
}

DrawingPlane PlanePanel::active_or_new() const {
  const auto& planes = session_.document().planes;
  if (!planes.empty()) return planes[session_.active_plane].plane;
  DrawingPlane p;
  p.point = new_plane_point(session_.bounds());
  return p;
}

void PlanePanel::preset(const Vec3d& normal, const QString& name) {
  set_active(with_normal(active_or_new(), normal), tr("%1 plane").arg(name));
}

void PlanePanel::facing_view() {
  const Camera c = view_camera_();
  preset(-normalize(c.focal_point - c.position), tr("Facing view"));
}

void PlanePanel::through_picked_point() {
  if (!picked_) return emit message(tr("Pick a surface point first (Select mode, click)"));
  set_active(through_point(active_or_new(), picked_->point), tr("Plane through picked point"));
}

void PlanePanel::along_picked_normal() {
  if (!picked_) return emit message(tr("Pick a surface point first (Select mode, click)"));
  const Camera c = view_camera_();
  set_active(along_surface_normal(picked_->point, picked_->normal, c.focal_point - c.position,
                                  c.frame().u),
             tr("Plane along surface normal"));
}

void PlanePanel::fit_to_selected_stroke() {
  const auto sel = selected_stroke_();
  if (!sel) return emit message(tr("Select a stroke first"));
  try {
    set_active(fit_plane_to_stroke(session_.document().strokes[*sel].projection),
               tr("Fit plane to stroke"));
  } catch (const std::exception& e) {
    emit message(tr("Cannot fit a plane: %1").arg(e.what()));
  }
}

void PlanePanel::add_plane() {
  std::vector<DocumentPlane> planes = session_.document().planes;
  DocumentPlane p;
  const Camera c = view_camera_();
  p.plane = sketch::facing_view(new_plane_point(session_.bounds()), c.focal_point - c.position);
  planes.push_back(p);
  session_.active_plane = static_cast<int>(planes.size()) - 1;
  session_.undo_stack()->push(new SetPlanesCommand(session_, std::move(planes), tr("Add plane")));
}

void PlanePanel::remove_plane() {
  std::vector<DocumentPlane> planes = session_.document().planes;
  if (planes.empty()) return;
  planes.erase(planes.begin() + session_.active_plane);
  session_.undo_stack()->push(
      new SetPlanesCommand(session_, std::move(planes), tr("Remove plane")));
}

}  // namespace sketch::gui
