// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure_curve_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sketch::gui {

using tablet::PressureCurve;

namespace {

constexpr char kSettingsKey[] = "input/pressure_curve";
constexpr double kMargin = 14;  ///< pixels around the plot, so handles at the edges show
constexpr double kHandleRadius = 6;
constexpr double kPickRadius = 14;  ///< how near a press must be to take a handle

}  // namespace

PressureCurve saved_pressure_curve(QString* error) {
  const QString text = QSettings().value(kSettingsKey).toString();
  if (text.isEmpty()) return {};
  try {
    return PressureCurve::from_string(text.toStdString());
  } catch (const std::invalid_argument& e) {
    if (error) *error = QString::fromStdString(e.what());
    return {};
  }
}

void save_pressure_curve(const PressureCurve& curve) {
  QSettings().setValue(kSettingsKey, QString::fromStdString(curve.to_string()));
}

PressureCurveEditor::PressureCurveEditor(QWidget* parent) : QWidget(parent) {
  setObjectName("pressure_curve_editor");
  setMinimumSize(180, 180);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setCursor(Qt::CrossCursor);
}

void PressureCurveEditor::set_points(const std::array<double, 4>& points) {
  points_ = points;
  update();
}

QRectF PressureCurveEditor::plot() const {
  const double side = std::max(1.0, std::min(width(), height()) - 2 * kMargin);
  return {(width() - side) / 2, (height() - side) / 2, side, side};
}

QPointF PressureCurveEditor::widget_point(double pressure, double output) const {
  const QRectF r = plot();
  return {r.left() + pressure * r.width(), r.bottom() - output * r.height()};
}

void PressureCurveEditor::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF r = plot();
  p.fillRect(r, palette().base());
  p.setPen(QPen(palette().mid().color(), 1, Qt::DotLine));
  for (int i = 1; i < 4; ++i) {
    p.drawLine(widget_point(i / 4.0, 0), widget_point(i / 4.0, 1));
    p.drawLine(widget_point(0, i / 4.0), widget_point(1, i / 4.0));
  }
  p.drawLine(widget_point(0, 0), widget_point(1, 1));  // the straight line, for reference
  p.setPen(QPen(palette().text().color(), 1));
  p.drawRect(r);

  // Each handle hangs from its end of the curve, as in drivers' editors.
  const QPointF h1 = widget_point(points_[0], points_[1]),
                h2 = widget_point(points_[2], points_[3]);
  p.setPen(QPen(palette().mid().color(), 1));
  p.drawLine(widget_point(0, 0), h1);
  p.drawLine(widget_point(1, 1), h2);

  // The curve itself, through PressureCurve: what the pen will get.
  const PressureCurve curve = PressureCurve::bezier(points_[0], points_[1], points_[2], points_[3]);
  QPainterPath path(widget_point(0, curve(0)));
  for (int i = 1; i <= 128; ++i)
    path.lineTo(widget_point(i / 128.0, curve(i / 128.0)));
  p.setPen(QPen(palette().highlight().color(), 2));
  p.drawPath(path);

  p.setBrush(palette().highlight());
  p.setPen(QPen(palette().text().color(), 1));
  for (const QPointF& h : {h1, h2})
    p.drawEllipse(h, kHandleRadius, kHandleRadius);
}

void PressureCurveEditor::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const QPointF at = event->localPos();
  double best = kPickRadius;
  dragged_ = -1;
  for (int h = 0; h < 2; ++h) {
    const QPointF d = widget_point(points_[2 * h], points_[2 * h + 1]) - at;
    const double distance = std::hypot(d.x(), d.y());
    if (distance <= best) {
      best = distance;
      dragged_ = h;
    }
  }
}

void PressureCurveEditor::mouseMoveEvent(QMouseEvent* event) {
  if (dragged_ < 0) return;
  const QRectF r = plot();
  const QPointF at = event->localPos();
  const auto h = static_cast<std::size_t>(2 * dragged_);
  points_[h] = std::clamp((at.x() - r.left()) / r.width(), 0.0, 1.0);
  points_[h + 1] = std::clamp((r.bottom() - at.y()) / r.height(), 0.0, 1.0);
  update();
  emit points_edited(points_);
}

void PressureCurveEditor::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) dragged_ = -1;
}

PressureCurveDialog::PressureCurveDialog(const PressureCurve& curve, QWidget* parent)
    : QDialog(parent), editor_(new PressureCurveEditor) {
  setWindowTitle(tr("Pressure curve"));
  auto* fields = new QFormLayout;
  const char* names[] = {"x1", "y1", "x2", "y2"};
  const QString labels[] = {tr("Handle 1, pen pressure"), tr("Handle 1, stroke pressure"),
                            tr("Handle 2, pen pressure"), tr("Handle 2, stroke pressure")};
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    auto* box = new QDoubleSpinBox;
    box->setObjectName(names[i]);
    box->setRange(0, 1);
    box->setDecimals(3);
    box->setSingleStep(0.01);
    fields->addRow(labels[i], box);
    fields_[i] = box;
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
      editor_->set_points(
          {fields_[0]->value(), fields_[1]->value(), fields_[2]->value(), fields_[3]->value()});
    });
  }
  connect(editor_, &PressureCurveEditor::points_edited, this,
          [this](const std::array<double, 4>& p) { show_points(p); });

  auto* hint =
      new QLabel(tr("Drag the handles: above the straight line, a light touch draws "
                    "heavier; below it, lighter."));
  hint->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  QPushButton* linear = buttons->addButton(tr("Linear"), QDialogButtonBox::ResetRole);
  connect(linear, &QPushButton::clicked, this,
          [this] { show_points(PressureCurve().control_points()); });
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* row = new QHBoxLayout;
  row->addWidget(editor_, 1);
  row->addLayout(fields);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(hint);
  layout->addWidget(buttons);
  show_points(curve.control_points());
}

void PressureCurveDialog::show_points(const std::array<double, 4>& points) {
  // The fields hold the curve (rounded to their 3 decimals); the editor shows what they hold.
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const QSignalBlocker block(fields_[i]);
    fields_[i]->setValue(points[i]);
  }
  editor_->set_points(
      {fields_[0]->value(), fields_[1]->value(), fields_[2]->value(), fields_[3]->value()});
}

PressureCurve PressureCurveDialog::curve() const {
  return PressureCurve::bezier(fields_[0]->value(), fields_[1]->value(), fields_[2]->value(),
                               fields_[3]->value());
}

}  // namespace sketch::gui
