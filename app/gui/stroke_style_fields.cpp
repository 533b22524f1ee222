// SPDX-License-Identifier: GPL-3.0-or-later
#include "stroke_style_fields.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>

#include "document_commands.h"
#include "session.h"

namespace sketch::gui {
namespace {

QColor to_qcolor(const Color& c) {
  return QColor::fromRgbF(c.r, c.g, c.b);
}

}  // namespace

StrokeStyleFields::StrokeStyleFields(Session& session, QWidget* parent)
    : QWidget(parent), session_(session), width_(new QDoubleSpinBox), colour_(new QPushButton) {
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  width_->setDecimals(6);
  width_->setRange(0, 1e9);
  width_->setSingleStep(0.0005);
  width_->setKeyboardTracking(false);  // a typed width is one change, when it is entered
  width_->setToolTip(tr("The stroke's width at full pen pressure, in world units"));
  form->addRow(tr("Width"), width_);
  colour_->setToolTip(tr("The stroke's colour"));
  form->addRow(tr("Colour"), colour_);
  connect(width_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &StrokeStyleFields::edit_width);
  connect(colour_, &QPushButton::clicked, this, &StrokeStyleFields::edit_colour);
  show_stroke(std::nullopt, false);
}

void StrokeStyleFields::show_stroke(std::optional<std::size_t> index, bool locked) {
  showing_ = true;
  const auto& strokes = session_.document().strokes;
  stroke_ = index && *index < strokes.size() ? index : std::nullopt;
  width_->setEnabled(stroke_ && !locked);
  colour_->setEnabled(stroke_ && !locked);
  if (stroke_) {
    width_->setValue(strokes[*stroke_].width);
    colour_->setStyleSheet(
        QString("background-color: %1").arg(to_qcolor(strokes[*stroke_].color).name()));
  } else {
    width_->setValue(0);
    colour_->setStyleSheet({});
  }
  showing_ = false;
}

void StrokeStyleFields::edit_width(double value) {
  if (!stroke_ || showing_) return;
  DrawnStroke s = session_.document().strokes[*stroke_];
  if (s.width == value) return;
  s.width = value;
  session_.undo_stack()->push(new EditStrokeCommand(session_, *stroke_, std::move(s), tr("Width")));
}

void StrokeStyleFields::edit_colour() {
  if (!stroke_) return;
  DrawnStroke s = session_.document().strokes[*stroke_];
  const QColor c = QColorDialog::getColor(to_qcolor(s.color), this, tr("Stroke colour"));
  if (!c.isValid()) return;
  s.color = {c.redF(), c.greenF(), c.blueF()};
  session_.undo_stack()->push(
      new EditStrokeCommand(session_, *stroke_, std::move(s), tr("Colour")));
}

}  // namespace sketch::gui
