// SPDX-License-Identifier: BSD-3-Clause
// What a document holds: finding annotations and categories, numbering new annotations, and
// which file version its contents need.
#include "sketch/document/document.h"

#include <stdexcept>

namespace sketch {

const Category* Document::category(const std::string& name) const {
  for (const Category& c : categories)
    if (c.name == name) return &c;
  return nullptr;
}

const AnnotationInfo* Document::annotation(int id) const {
  for (const DrawnStroke& s : strokes)
    if (s.info.id == id) return &s.info;
  for (const SurfaceCurve& c : curves)
    if (c.info.id == id) return &c.info;
  for (const Markup& m : markups)
    if (m.info.id == id) return &m.info;
  return nullptr;
}

bool Document::shown(const AnnotationInfo& info) const {
  const Category* c = info.category.empty() ? nullptr : category(info.category);
  return !c || c->visible;
}

bool Document::locked(const AnnotationInfo& info) const {
  const Category* c = info.category.empty() ? nullptr : category(info.category);
  return c && c->locked;
}

void rename_category(Document& document, const std::string& from, const std::string& to) {
  if (!document.category(from))
    throw std::invalid_argument("there is no category \"" + from + "\"");
  if (to.empty()) throw std::invalid_argument("a category needs a name");
  if (to == from) return;
  if (document.category(to))
    throw std::invalid_argument("there is a category \"" + to + "\" already");
  for (Category& c : document.categories)
    if (c.name == from) c.name = to;
  auto move = [&](AnnotationInfo& info) {
    if (info.category == from) info.category = to;
  };
  for (DrawnStroke& s : document.strokes)
    move(s.info);
  for (SurfaceCurve& c : document.curves)
    move(c.info);
  for (Markup& m : document.markups)
    move(m.info);
}

namespace {

bool plain(const AnnotationInfo& info) {
  return info.category.empty() && info.description.empty() && info.tags.empty();
}

}  // namespace

int Document::file_version() const {
  if (loaded_version >= 2) return 2;
  if (!curves.empty() || !markups.empty() || !categories.empty() || unit != "mm") return 2;
  int expected = 1;
  for (const DrawnStroke& s : strokes) {
    if (!plain(s.info) || s.closed || s.region) return 2;
    // Version 1 numbers strokes by their place; any other numbering needs version 2.
    if (s.info.id != 0 && s.info.id != expected) return 2;
    ++expected;
  }
  return next_id > expected ? 2 : 1;
}

void number_annotations(Document& document) {
  auto number = [&](AnnotationInfo& info) {
    if (info.id == 0) info.id = document.take_id();
  };
  for (DrawnStroke& s : document.strokes)
    number(s.info);
  for (SurfaceCurve& c : document.curves)
    number(c.info);
  for (Markup& m : document.markups)
    number(m.info);
}

}  // namespace sketch
