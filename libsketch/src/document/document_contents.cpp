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

namespace {

/// Calls f on the info of every annotation, in document order (strokes, curves, markups).
template <class D, class F>
void each_info(D& document, F f) {
  for (auto& s : document.strokes)
    f(s.info);
  for (auto& c : document.curves)
    f(c.info);
  for (auto& m : document.markups)
    f(m.info);
}

/// The info with that id in a document or a const one, or nullptr.
template <class D>
auto find_info(D& document, int id) -> decltype(&document.strokes.front().info) {
  decltype(&document.strokes.front().info) found = nullptr;
  each_info(document, [&](auto& info) {
    if (!found && info.id == id) found = &info;
  });
  return found;
}

}  // namespace

const AnnotationInfo* Document::annotation(int id) const {
  return find_info(*this, id);
}

AnnotationInfo* Document::annotation(int id) {
  return find_info(*this, id);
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
  each_info(document, [&](AnnotationInfo& info) {
    if (info.category == from) info.category = to;
  });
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
    if (!plain(s.info) || s.closed || s.region || s.edited) return 2;
    // Version 1 numbers strokes by their place; any other numbering needs version 2.
    if (s.info.id != 0 && s.info.id != expected) return 2;
    ++expected;
  }
  return next_id > expected ? 2 : 1;
}

void number_annotations(Document& document) {
  each_info(document, [&](AnnotationInfo& info) {
    if (info.id == 0) info.id = document.take_id();
  });
}

}  // namespace sketch
