// SPDX-License-Identifier: GPL-3.0-or-later
#include "landmarks_panel.h"

#include <QAction>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "landmark_tool.h"

namespace sketch::gui {

LandmarksPanel::LandmarksPanel(LandmarkTool& tool, QWidget* parent)
    : QDockWidget(tr("Landmarks"), parent),
      tool_(tool),
      prompt_(new QLabel),
      list_(new QListWidget),
      skip_(new QPushButton(tr("Skip"))),
      again_(new QPushButton(tr("Place again"))),
      up_(new QPushButton(tr("Up"))),
      down_(new QPushButton(tr("Down"))),
      stop_(new QPushButton(tr("Stop"))) {
  setObjectName("landmarks");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  auto* load = new QPushButton(tr("Load template…"));
  layout->addWidget(load);
  prompt_->setWordWrap(true);
  QFont bold = prompt_->font();
  bold.setBold(true);
  prompt_->setFont(bold);
  layout->addWidget(prompt_);
  layout->addWidget(list_);
  auto* walk = new QHBoxLayout;
  for (QPushButton* b : {skip_, again_, stop_})
    walk->addWidget(b);
  layout->addLayout(walk);
  auto* order = new QHBoxLayout;
  for (QPushButton* b : {up_, down_})
    order->addWidget(b);
  layout->addLayout(order);
  setWidget(body);
  skip_->setToolTip(tr("Leave the next landmark undefined and go on (N)"));
  // An action, not the button's shortcut: a focused list would take the key as a search.
  auto* skip = new QAction(tr("Skip landmark"), this);
  skip->setShortcut(QKeySequence(Qt::Key_N));
  addAction(skip);
  connect(skip, &QAction::triggered, this, [this] { tool_.skip(); });
  again_->setToolTip(tr("Place the selected landmark again"));
  stop_->setToolTip(tr("Stop the template: clicks add landmarks of their own"));

  connect(load, &QPushButton::clicked, this, &LandmarksPanel::load_dialog);
  connect(skip_, &QPushButton::clicked, this, [this] { tool_.skip(); });
  connect(again_, &QPushButton::clicked, this, [this] {
    if (list_->currentRow() >= 0) tool_.place_again(static_cast<std::size_t>(list_->currentRow()));
  });
  auto shift = [this](int by) {
    const int from = list_->currentRow(), to = from + by;
    if (from < 0 || to < 0 || to >= list_->count()) return;
    tool_.reorder(static_cast<std::size_t>(from), static_cast<std::size_t>(to));
    list_->setCurrentRow(to);
  };
  connect(up_, &QPushButton::clicked, this, [shift] { shift(-1); });
  connect(down_, &QPushButton::clicked, this, [shift] { shift(1); });
  connect(stop_, &QPushButton::clicked, this, [this] { tool_.set_active_template(0); });
  connect(&tool_, &LandmarkTool::template_changed, this, &LandmarksPanel::refresh);
  refresh();
}

void LandmarksPanel::load_dialog() {
  QString path;
  if (qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS"))
    path = qEnvironmentVariable("SKETCH3D_TEMPLATE");
  else
    path = QFileDialog::getOpenFileName(this, tr("Load landmark template"), {},
                                        tr("Landmark templates (*.txt *.json);;All files (*)"));
  if (!path.isEmpty()) tool_.load_template(path);
}

void LandmarksPanel::refresh() {
  const Markup* m = tool_.template_markup();
  const int row = list_->currentRow();
  list_->clear();
  for (QPushButton* b : {skip_, again_, up_, down_, stop_})
    b->setEnabled(m != nullptr);
  if (!m) {
    prompt_->setText(tr("No template: each click of the Landmark tool adds a landmark."));
    return;
  }
  const auto next = tool_.next_point();
  skip_->setEnabled(next.has_value());
  for (std::size_t i = 0; i < m->points.size(); ++i) {
    const ControlPoint& p = m->points[i];
    const QString name = QString::fromStdString(p.name);
    QString mark = p.position ? QStringLiteral("✓") : p.skipped ? QStringLiteral("–") : " ";
    if (next == i) mark = QStringLiteral("▶");
    list_->addItem(QStringLiteral("%1 %2. %3%4")
                       .arg(mark)
                       .arg(i + 1)
                       .arg(name, p.skipped ? tr(" (skipped)") : QString()));
  }
  if (row >= 0 && row < list_->count()) list_->setCurrentRow(row);
  prompt_->setText(
      QStringLiteral("%1 — %2").arg(QString::fromStdString(m->info.label), tool_.prompt()));
}

}  // namespace sketch::gui
