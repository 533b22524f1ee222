// SPDX-License-Identifier: GPL-3.0-or-later
#include "strokes_panel.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "document_commands.h"
#include "session.h"

namespace sketch::gui {
namespace {

QColor to_qcolor(const Color& c) {
  return QColor::fromRgbF(c.r, c.g, c.b);
}

}  // namespace

StrokesPanel::StrokesPanel(Session& session, QWidget* parent)
    : QDockWidget(tr("Strokes"), parent),
      session_(session),
      list_(new QListWidget),
      label_(new QLineEdit),
      width_(new QDoubleSpinBox),
      color_(new QPushButton),
      delete_(new QPushButton(tr("Delete"))) {
  setObjectName("strokes_panel");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->addWidget(list_);
  auto* form = new QFormLayout;
  form->addRow(tr("Label"), label_);
  width_->setDecimals(6);
  width_->setRange(0, 1e9);
  width_->setSingleStep(0.0005);
  form->addRow(tr("Width"), width_);
  form->addRow(tr("Colour"), color_);
  layout->addLayout(form);
  layout->addWidget(delete_);
  setWidget(body);

  connect(list_, &QListWidget::currentRowChanged, this, [this] {
    if (refreshing_) return;
    refresh();
    emit selection_changed();
  });
  connect(label_, &QLineEdit::editingFinished, this, &StrokesPanel::edit_label);
  connect(width_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &StrokesPanel::edit_width);
  connect(color_, &QPushButton::clicked, this, &StrokesPanel::edit_color);
  connect(delete_, &QPushButton::clicked, this, &StrokesPanel::delete_selected);
  connect(&session_, &Session::strokes_changed, this, &StrokesPanel::refresh);
  refresh();
}

std::optional<std::size_t> StrokesPanel::selected() const {
  const int row = list_->currentRow();
  if (row < 0 || row >= static_cast<int>(session_.document().strokes.size())) return std::nullopt;
  return static_cast<std::size_t>(row);
}

void StrokesPanel::select(std::optional<std::size_t> index) {
  list_->setCurrentRow(index ? static_cast<int>(*index) : -1);
}

void StrokesPanel::refresh() {
  refreshing_ = true;
  const auto& strokes = session_.document().strokes;
  const int row = list_->currentRow();
  while (list_->count() > static_cast<int>(strokes.size()))
    delete list_->takeItem(list_->count() - 1);
  while (list_->count() < static_cast<int>(strokes.size()))
    list_->addItem(QString());
  for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
    const DrawnStroke& s = strokes[i];
    const QString name =
        s.info.label.empty() ? tr("Stroke %1").arg(i + 1) : QString::fromStdString(s.info.label);
    const QString unit = QString::fromStdString(session_.document().unit);
    list_->item(i)->setText(tr("%1 — length %2%3")
                                .arg(name)
                                .arg(s.length(), 0, 'g', 4)
                                .arg(unit.isEmpty() ? QString() : " " + unit));
    list_->item(i)->setForeground(to_qcolor(s.color));
  }
  list_->setCurrentRow(std::min(row, list_->count() - 1));
  const auto sel = selected();
  for (QWidget* w : {static_cast<QWidget*>(label_), static_cast<QWidget*>(width_),
                     static_cast<QWidget*>(color_), static_cast<QWidget*>(delete_)})
    w->setEnabled(sel.has_value());
  if (sel) {
    const DrawnStroke& s = strokes[*sel];
    label_->setText(QString::fromStdString(s.info.label));
    width_->setValue(s.width);
    color_->setStyleSheet(QString("background-color: %1").arg(to_qcolor(s.color).name()));
  }
  refreshing_ = false;
}

void StrokesPanel::edit_label() {
  const auto sel = selected();
  if (!sel || refreshing_) return;
  DrawnStroke s = session_.document().strokes[*sel];
  if (s.info.label == label_->text().toStdString()) return;
  s.info.label = label_->text().toStdString();
  session_.undo_stack()->push(new EditStrokeCommand(session_, *sel, std::move(s), tr("Label")));
}

void StrokesPanel::edit_width(double value) {
  const auto sel = selected();
  if (!sel || refreshing_) return;
  DrawnStroke s = session_.document().strokes[*sel];
  if (s.width == value) return;
  s.width = value;
  session_.undo_stack()->push(new EditStrokeCommand(session_, *sel, std::move(s), tr("Width")));
}

void StrokesPanel::edit_color() {
  const auto sel = selected();
  if (!sel) return;
  DrawnStroke s = session_.document().strokes[*sel];
  const QColor c = QColorDialog::getColor(to_qcolor(s.color), this, tr("Stroke colour"));
  if (!c.isValid()) return;
  s.color = {c.redF(), c.greenF(), c.blueF()};
  session_.undo_stack()->push(new EditStrokeCommand(session_, *sel, std::move(s), tr("Colour")));
}

void StrokesPanel::delete_selected() {
  if (const auto sel = selected())
    session_.undo_stack()->push(new DeleteStrokeCommand(session_, *sel));
}

}  // namespace sketch::gui
