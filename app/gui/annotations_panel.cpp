// SPDX-License-Identifier: GPL-3.0-or-later
#include "annotations_panel.h"

#include <QColorDialog>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "annotation_commands.h"
#include "region_files.h"
#include "session.h"
#include "stroke_style_fields.h"

namespace sketch::gui {
namespace {

constexpr int kIdRole = Qt::UserRole;            ///< an annotation row: its id
constexpr int kCategoryRole = Qt::UserRole + 1;  ///< a category row: its name

struct Row {
  int id;
  QString kind, label;
  const AnnotationInfo* info;
  std::optional<double> length;  ///< strokes and curves
};

/// Every annotation of the document, in id order.
std::vector<Row> rows_of(const Document& doc) {
  std::vector<Row> rows;
  for (const DrawnStroke& s : doc.strokes)
    rows.push_back({s.info.id, s.closed ? "closed stroke" : "stroke", {}, &s.info, s.length()});
  for (const SurfaceCurve& c : doc.curves)
    rows.push_back(
        {c.info.id, c.path.closed ? "closed curve" : "curve", {}, &c.info, c.path.length()});
  for (const Markup& m : doc.markups)
    rows.push_back({m.info.id, markup_kind_name(m.kind), {}, &m.info, std::nullopt});
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  for (Row& r : rows)
    r.label = QString::fromStdString(r.info->label);
  return rows;
}

QString tags_text(const std::vector<std::string>& tags) {
  QStringList list;
  for (const std::string& t : tags)
    list << QString::fromStdString(t);
  return list.join(", ");
}

std::vector<std::string> tags_of(const std::string& text) {
  std::vector<std::string> tags;
  for (const QString& t : QString::fromStdString(text).split(',', Qt::SkipEmptyParts))
    if (!t.trimmed().isEmpty()) tags.push_back(t.trimmed().toStdString());
  return tags;
}

}  // namespace

AnnotationsPanel::AnnotationsPanel(Session& session, QWidget* parent)
    : QDockWidget(tr("Annotations"), parent),
      session_(session),
      filter_(new QLineEdit),
      tree_(new QTreeWidget),
      label_(new QLineEdit),
      description_(new QLineEdit),
      tags_(new QLineEdit),
      category_(new QComboBox),
      add_(new QPushButton(tr("Add category…"))),
      rename_(new QPushButton(tr("Rename…"))),
      colour_(new QPushButton(tr("Colour…"))),
      export_region_(new QPushButton(tr("Export region…"))),
      style_(new StrokeStyleFields(session)) {
  setObjectName("annotations_panel");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  filter_->setPlaceholderText(tr("Filter by label, kind, tag or id"));
  filter_->setClearButtonEnabled(true);
  layout->addWidget(filter_);
  tree_->setColumnCount(3);
  tree_->setHeaderLabels({tr("Annotation"), tr("Shown"), tr("Locked")});
  tree_->header()->setSectionResizeMode(name_column, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(shown_column, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(locked_column, QHeaderView::ResizeToContents);
  tree_->header()->setStretchLastSection(false);
  tree_->setMinimumHeight(120);
  layout->addWidget(tree_, 1);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {add_, rename_, colour_})
    buttons->addWidget(b);
  layout->addLayout(buttons);
  auto* form = new QFormLayout;
  form->addRow(tr("Label"), label_);
  form->addRow(tr("Category"), category_);
  form->addRow(tr("Description"), description_);
  tags_->setPlaceholderText(tr("comma, separated"));
  form->addRow(tr("Tags"), tags_);
  layout->addLayout(form);
  layout->addWidget(style_);
  export_region_->setToolTip(
      tr("Write the patch the selected closed curve bounds as a mesh (PLY, VTP or OBJ)"));
  layout->addWidget(export_region_);
  setWidget(body);

  connect(filter_, &QLineEdit::textChanged, this, &AnnotationsPanel::refresh);
  connect(tree_, &QTreeWidget::itemChanged, this, &AnnotationsPanel::on_item_changed);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this] {
    if (refreshing_) return;
    show_selection();
    emit selection_changed();
  });
  for (QLineEdit* e : {label_, description_, tags_})
    connect(e, &QLineEdit::editingFinished, this, &AnnotationsPanel::apply_fields);
  connect(category_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
    if (const int id = selected_id())
      set_annotation_category(id, i <= 0 ? std::string() : category_->itemText(i).toStdString());
  });
  connect(add_, &QPushButton::clicked, this, [this] {
    bool ok = false;
    const QString name =
        QInputDialog::getText(this, tr("Add category"), tr("Name"), QLineEdit::Normal, {}, &ok);
    if (ok) add_category(name.trimmed().toStdString());
  });
  connect(rename_, &QPushButton::clicked, this, [this] {
    const std::string from = selected_category();
    if (from.empty()) return;
    bool ok = false;
    const QString to = QInputDialog::getText(this, tr("Rename category"), tr("Name"),
                                             QLineEdit::Normal, QString::fromStdString(from), &ok);
    if (ok) rename_category(from, to.trimmed().toStdString());
  });
  connect(colour_, &QPushButton::clicked, this, [this] {
    const std::string name = selected_category();
    const Category* c = session_.document().category(name);
    if (!c) return;
    const QColor q = QColorDialog::getColor(QColor::fromRgbF(c->color.r, c->color.g, c->color.b),
                                            this, tr("Category colour"));
    if (!q.isValid()) return;
    std::vector<Category> after = session_.document().categories;
    for (Category& k : after)
      if (k.name == name) k.color = {q.redF(), q.greenF(), q.blueF()};
    session_.undo_stack()->push(new CategoriesCommand(
        session_, after, tr("Colour of category \"%1\"").arg(QString::fromStdString(name))));
  });
  connect(export_region_, &QPushButton::clicked, this, &AnnotationsPanel::export_region_dialog);
  connect(&session_, &Session::strokes_changed, this, &AnnotationsPanel::refresh);
  refresh();
}

void AnnotationsPanel::export_region_dialog() {
  const int id = selected_id();
  if (!id) return;
  const QString path = qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS")
                           ? qEnvironmentVariable("SKETCH3D_REGION_OUT")
                           : QFileDialog::getSaveFileName(
                                 this, tr("Export region"), QString("region_%1.ply").arg(id),
                                 tr("PLY (*.ply);;VTK PolyData (*.vtp);;Wavefront OBJ "
                                    "(*.obj)"));
  if (path.isEmpty()) return;
  QString text;
  export_region_of(session_, id, path, &text);
  emit message(text);
}

void AnnotationsPanel::refresh() {
  if (in_item_change_) {
    // Qt is still inside the item's setData: clearing the tree now would delete the item under
    // it. Rebuild once control is back in the event loop.
    if (!refresh_queued_)
      QMetaObject::invokeMethod(this, &AnnotationsPanel::refresh, Qt::QueuedConnection);
    refresh_queued_ = true;
    return;
  }
  refresh_queued_ = false;
  refreshing_ = true;
  const int keep_id = selected_id();
  const std::string keep_category = keep_id ? std::string() : selected_category();
  const Document& doc = session_.document();
  tree_->clear();
  const QString filter = filter_->text().trimmed();
  const QString unit = QString::fromStdString(doc.unit);
  std::map<std::string, QTreeWidgetItem*> groups;
  auto group = [&](const std::string& name) {
    auto it = groups.find(name);
    if (it != groups.end()) return it->second;
    auto* item = new QTreeWidgetItem(tree_);
    item->setData(name_column, kCategoryRole, QString::fromStdString(name));
    if (const Category* c = doc.category(name)) {
      item->setText(name_column, QString::fromStdString(name));
      item->setToolTip(name_column, QString::fromStdString(c->description));
      item->setForeground(name_column, QColor::fromRgbF(c->color.r, c->color.g, c->color.b));
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(shown_column, c->visible ? Qt::Checked : Qt::Unchecked);
      item->setCheckState(locked_column, c->locked ? Qt::Checked : Qt::Unchecked);
    } else {
      item->setText(name_column, tr("(no category)"));
    }
    item->setExpanded(true);
    groups[name] = item;
    return item;
  };
  for (const Category& c : doc.categories)
    group(c.name);
  for (const Row& r : rows_of(doc)) {
    const QString what = tr("%1 #%2").arg(r.kind).arg(r.id);
    QString text = r.label.isEmpty() ? what : tr("%1 · %2").arg(r.label, what);
    if (r.length)
      text +=
          tr(" — %1%2").arg(*r.length, 0, 'g', 4).arg(doc.unit.empty() ? QString() : " " + unit);
    const QString tags = tags_text(r.info->tags);
    if (!filter.isEmpty() && !text.contains(filter, Qt::CaseInsensitive) &&
        !tags.contains(filter, Qt::CaseInsensitive))
      continue;
    auto* item = new QTreeWidgetItem(group(r.info->category));
    item->setText(name_column, text);
    item->setToolTip(name_column, text);  // the whole of it, when the panel is narrow
    item->setData(name_column, kIdRole, r.id);
    if (!doc.shown(*r.info)) item->setForeground(name_column, Qt::gray);
  }
  category_->clear();
  category_->addItem(tr("(none)"));
  for (const Category& c : doc.categories)
    category_->addItem(QString::fromStdString(c.name));
  refreshing_ = false;
  if (keep_id)
    select_id(keep_id);
  else if (!keep_category.empty())
    for (const auto& [name, item] : groups)
      if (name == keep_category) tree_->setCurrentItem(item);
  show_selection();
}

int AnnotationsPanel::selected_id() const {
  const QTreeWidgetItem* item = tree_->currentItem();
  return item ? item->data(name_column, kIdRole).toInt() : 0;
}

void AnnotationsPanel::select_id(int id) {
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if ((*it)->data(name_column, kIdRole).toInt() == id && id > 0) {
      tree_->setCurrentItem(*it);
      return;
    }
}

std::optional<std::size_t> AnnotationsPanel::selected_stroke() const {
  const int id = selected_id();
  const auto& strokes = session_.document().strokes;
  for (std::size_t i = 0; id > 0 && i < strokes.size(); ++i)
    if (strokes[i].info.id == id) return i;
  return std::nullopt;
}

void AnnotationsPanel::select_stroke(std::optional<std::size_t> index) {
  const auto& strokes = session_.document().strokes;
  if (index && *index < strokes.size())
    select_id(strokes[*index].info.id);
  else
    tree_->setCurrentItem(nullptr);
}

std::string AnnotationsPanel::selected_category() const {
  const QTreeWidgetItem* item = tree_->currentItem();
  if (!item) return {};
  if (item->parent()) item = item->parent();
  return item->data(name_column, kCategoryRole).toString().toStdString();
}

void AnnotationsPanel::show_selection() {
  const bool was = refreshing_;
  refreshing_ = true;
  const AnnotationInfo* info = session_.document().annotation(selected_id());
  for (QWidget* w : std::initializer_list<QWidget*>{label_, description_, tags_, category_})
    w->setEnabled(info && !locked_id(info->id));
  label_->setText(info ? QString::fromStdString(info->label) : QString());
  description_->setText(info ? QString::fromStdString(info->description) : QString());
  tags_->setText(info ? tags_text(info->tags) : QString());
  category_->setCurrentIndex(
      std::max(0, category_->findText(info ? QString::fromStdString(info->category) : "")));
  if (info && info->category.empty()) category_->setCurrentIndex(0);
  const bool category = session_.document().category(selected_category()) != nullptr;
  rename_->setEnabled(category);
  colour_->setEnabled(category);
  style_->show_stroke(selected_stroke(), info && locked_id(info->id));
  refreshing_ = was;
}

bool AnnotationsPanel::locked_id(int id) const {
  const AnnotationInfo* info = session_.document().annotation(id);
  return info && session_.document().locked(*info);
}

void AnnotationsPanel::on_item_changed(QTreeWidgetItem* item, int column) {
  if (refreshing_ || item->parent()) return;
  const std::string name = item->data(name_column, kCategoryRole).toString().toStdString();
  const bool on = item->checkState(column) == Qt::Checked;
  in_item_change_ = true;
  if (column == shown_column) set_category_shown(name, on);
  if (column == locked_column) set_category_locked(name, on);
  in_item_change_ = false;
}

void AnnotationsPanel::apply_fields() {
  if (refreshing_) return;
  if (const int id = selected_id())
    set_annotation_text(id, label_->text().toStdString(), description_->text().toStdString(),
                        tags_->text().toStdString());
}

bool AnnotationsPanel::add_category(const std::string& name) {
  if (name.empty() || session_.document().category(name)) {
    emit message(name.empty()
                     ? tr("A category needs a name")
                     : tr("There is a category \"%1\" already").arg(QString::fromStdString(name)));
    return false;
  }
  std::vector<Category> after = session_.document().categories;
  Category c;
  c.name = name;
  // A colour of its own: hues a golden angle apart.
  const double hue = std::fmod(0.12 + 0.381966 * static_cast<double>(after.size()), 1.0);
  const QColor q = QColor::fromHsvF(hue, 0.75, 0.95);
  c.color = {q.redF(), q.greenF(), q.blueF()};
  after.push_back(c);
  session_.undo_stack()->push(new CategoriesCommand(
      session_, after, tr("Add category \"%1\"").arg(QString::fromStdString(name))));
  return true;
}

bool AnnotationsPanel::rename_category(const std::string& from, const std::string& to) {
  if (from == to) return true;
  Document probe;
  probe.categories = session_.document().categories;
  try {
    sketch::rename_category(probe, from, to);  // the rules, checked before the change
  } catch (const std::invalid_argument& e) {
    emit message(tr("Cannot rename: %1").arg(e.what()));
    return false;
  }
  session_.undo_stack()->push(new RenameCategoryCommand(session_, from, to));
  return true;
}

bool AnnotationsPanel::set_category_flag(const std::string& name, bool Category::*flag, bool value,
                                         const QString& what) {
  std::vector<Category> after = session_.document().categories;
  for (Category& c : after)
    if (c.name == name) {
      if (c.*flag == value) return true;
      c.*flag = value;
      session_.undo_stack()->push(
          new CategoriesCommand(session_, after, what.arg(QString::fromStdString(name))));
      return true;
    }
  return false;
}

bool AnnotationsPanel::set_category_shown(const std::string& name, bool shown) {
  return set_category_flag(name, &Category::visible, shown,
                           shown ? tr("Show \"%1\"") : tr("Hide \"%1\""));
}

bool AnnotationsPanel::set_category_locked(const std::string& name, bool locked) {
  return set_category_flag(name, &Category::locked, locked,
                           locked ? tr("Lock \"%1\"") : tr("Unlock \"%1\""));
}

bool AnnotationsPanel::set_annotation_category(int id, const std::string& category) {
  const AnnotationInfo* info = session_.document().annotation(id);
  if (!info || (!category.empty() && !session_.document().category(category))) return false;
  if (locked_id(id) || (!category.empty() && session_.document().category(category)->locked)) {
    emit message(tr("That category is locked"));
    return false;
  }
  if (info->category == category) return true;
  AnnotationInfo after = *info;
  after.category = category;
  session_.undo_stack()->push(new InfoCommand(session_, after, tr("Category of #%1").arg(id)));
  return true;
}

bool AnnotationsPanel::set_annotation_text(int id, const std::string& label,
                                           const std::string& description,
                                           const std::string& tags) {
  const AnnotationInfo* info = session_.document().annotation(id);
  if (!info) return false;
  if (locked_id(id)) {
    emit message(tr("That annotation's category is locked"));
    return false;
  }
  AnnotationInfo after = *info;
  after.label = label;
  after.description = description;
  after.tags = tags_of(tags);
  if (after == *info) return true;
  session_.undo_stack()->push(new InfoCommand(session_, after, tr("Text of #%1").arg(id)));
  return true;
}

}  // namespace sketch::gui
