// SPDX-License-Identifier: GPL-3.0-or-later
// Edit › Pressure curve: one libsketch PressureCurve for every pen (Qt tablet events and raw HID
// tablets), edited as a Bézier with two handles, as tablet drivers' curve editors do: drag the
// handles or type their numbers. Kept in QSettings (`input/pressure_curve`, the curve's text
// form, e.g. "bezier 0.25 0.6 0.5 0.95") and loaded at start-up.
#pragma once

#include <QDialog>
#include <QString>
#include <QWidget>

#include <array>

#include "sketch/tablet/pressure_curve.h"

class QDoubleSpinBox;

namespace sketch::gui {

/// The saved curve; the identity when none is saved, or when the saved text cannot be read
/// (then `error`, if given, says why).
tablet::PressureCurve saved_pressure_curve(QString* error = nullptr);
void save_pressure_curve(const tablet::PressureCurve& curve);

/// Draws a Bézier pressure curve (input pressure right, output up) with its two handles, which
/// the mouse drags.
class PressureCurveEditor : public QWidget {
  Q_OBJECT
 public:
  explicit PressureCurveEditor(QWidget* parent = nullptr);

  /// {x1, y1, x2, y2}, each 0..1.
  const std::array<double, 4>& points() const { return points_; }
  void set_points(const std::array<double, 4>& points);
  /// Where curve point (pressure, output) is drawn, in widget coordinates.
  Q_INVOKABLE QPointF widget_point(double pressure, double output) const;

  QSize sizeHint() const override { return {260, 260}; }

 signals:
  /// A handle was dragged.
  void points_edited(const std::array<double, 4>& points);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  QRectF plot() const;
  int dragged_ = -1;  ///< the handle being dragged (0 or 1), or -1
  std::array<double, 4> points_{1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3};
};

class PressureCurveDialog : public QDialog {
  Q_OBJECT
 public:
  /// Starts from `curve`'s handles (a straight line for the identity or a gamma curve).
  explicit PressureCurveDialog(const tablet::PressureCurve& curve, QWidget* parent = nullptr);

  /// The curve as the handles and fields now say.
  tablet::PressureCurve curve() const;

 private:
  void show_points(const std::array<double, 4>& points);

  PressureCurveEditor* editor_;
  std::array<QDoubleSpinBox*, 4> fields_{};
};

}  // namespace sketch::gui
