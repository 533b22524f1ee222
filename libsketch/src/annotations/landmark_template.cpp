// SPDX-License-Identifier: BSD-3-Clause
// Reading landmark templates (plain text or JSON) and walking a template's markup.
#include "sketch/annotations/landmark_template.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "document/import_stage.h"
#include "document/json_reading.h"
#include "sketch/io/parse_error.h"

namespace sketch {
namespace {

using namespace json_reading;

constexpr std::size_t kMaxName = 256;

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\f\v");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\f\v") - first + 1);
}

/// Collects names, refusing empty, over-long and repeated ones; `where` says where a name
/// came from in the messages ("line 4", "landmarks[3]").
class NameList {
 public:
  explicit NameList(std::string file) : file_(std::move(file)) {}

  void add(const std::string& name, const std::string& where, std::size_t line) {
    auto error = [&](const std::string& what) {
      return line ? ParseError::at_line(file_, line, what)
                  : ParseError::at_json(file_, where, what);
    };
    if (name.empty()) throw error("an empty landmark name");
    if (name.size() > kMaxName)
      throw error("a landmark name of " + std::to_string(name.size()) + " bytes; the limit is " +
                  std::to_string(kMaxName));
    const auto [it, added] = seen_.emplace(name, where);
    if (!added) throw error("\"" + name + "\" is named twice (first at " + it->second + ")");
    if (names_.size() == kMaxTemplateLandmarks)
      throw error("more than " + std::to_string(kMaxTemplateLandmarks) + " landmarks");
    names_.push_back(name);
  }

  std::vector<std::string> take() {
    if (names_.empty()) throw ParseError(file_, "the template names no landmarks");
    return std::move(names_);
  }

 private:
  std::string file_;
  std::vector<std::string> names_;
  std::map<std::string, std::string> seen_;
};

LandmarkTemplate from_plain_text(const std::string& text, const std::string& file) {
  NameList names(file);
  std::size_t line_no = 0, start = 0;
  while (start <= text.size()) {
    const auto end = std::min(text.find('\n', start), text.size());
    ++line_no;
    const std::string line = trimmed(text.substr(start, end - start));
    if (!line.empty() && line[0] != '#')
      names.add(line, "line " + std::to_string(line_no), line_no);
    start = end + 1;
  }
  return {"", names.take()};
}

LandmarkTemplate from_json(const std::string& text, const std::string& file) {
  try {
    const Json j = parse_limited(text, 16);
    LandmarkTemplate t;
    const Json* list = &j;
    std::string place;
    if (j.is_object()) {
      if (const Json* n = optional_member(j, "name")) t.name = string(*n, "name", kMaxName);
      list = &member(j, "landmarks", "");
      place = "landmarks";
    }
    const Json& a = array(*list, place, kMaxTemplateLandmarks + 1);
    NameList names(file);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = at(place, i);
      const Json& e = a[i];
      const Json& n = e.is_object() ? member(e, "name", p) : e;
      const std::string np = e.is_object() ? dot(p, "name") : p;
      names.add(string(n, np, 1 << 16), np, 0);
    }
    t.names = names.take();
    return t;
  } catch (const ShapeError& e) {
    throw parse_error(file, e);
  }
}

}  // namespace

LandmarkTemplate landmark_template_from_text(const std::string& text, const std::string& file) {
  const auto first = text.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string::npos) throw ParseError(file, "the template names no landmarks");
  if (text[first] == '[' || text[first] == '{') return from_json(text, file);
  return from_plain_text(text, file);
}

LandmarkTemplate load_landmark_template(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParseError(path.string(), "is a directory");
  LandmarkTemplate t =
      landmark_template_from_text(interop::read_import_file(path.string()), path.string());
  if (t.name.empty()) {
    std::filesystem::path stem = path.filename();
    while (stem.has_extension() && (stem.extension() == ".json" || stem.extension() == ".txt"))
      stem = stem.stem();
    t.name = stem.string();
  }
  return t;
}

Markup template_markup(const LandmarkTemplate& tmpl) {
  Markup m;
  m.kind = MarkupKind::landmarks;
  m.info.label = tmpl.name;
  for (const std::string& name : tmpl.names)
    m.points.push_back({name, std::nullopt, false});
  return m;
}

namespace {

bool to_place(const ControlPoint& p) {
  return !p.position && !p.skipped;
}

}  // namespace

std::optional<std::size_t> TemplateWalk::current(const Markup& markup) const {
  if (chosen_ && *chosen_ < markup.points.size() && to_place(markup.points[*chosen_]))
    return chosen_;
  for (std::size_t i = 0; i < markup.points.size(); ++i)
    if (to_place(markup.points[i])) return i;
  return std::nullopt;
}

std::string TemplateWalk::prompt(const Markup& markup) const {
  const std::size_t n = markup.points.size();
  if (const auto i = current(markup)) {
    const std::string& name = markup.points[*i].name;
    return std::to_string(*i + 1) + " of " + std::to_string(n) + (name.empty() ? "" : ": " + name);
  }
  const auto skipped = std::count_if(markup.points.begin(), markup.points.end(),
                                     [](const ControlPoint& p) { return p.skipped; });
  const auto placed = std::count_if(markup.points.begin(), markup.points.end(),
                                    [](const ControlPoint& p) { return p.position.has_value(); });
  return std::to_string(n) + (n == 1 ? " landmark: " : " landmarks: ") + std::to_string(placed) +
         " placed, " + std::to_string(skipped) + " skipped";
}

bool TemplateWalk::place(Markup& markup, const SurfaceHit& hit) {
  const auto i = current(markup);
  if (!i) return false;
  markup.points[*i].position = hit;
  markup.points[*i].skipped = false;
  chosen_.reset();
  return true;
}

bool TemplateWalk::skip(Markup& markup) {
  const auto i = current(markup);
  if (!i) return false;
  markup.points[*i].skipped = true;
  chosen_.reset();
  return true;
}

void TemplateWalk::redo(Markup& markup, std::size_t index) {
  ControlPoint& p = markup.points.at(index);
  p.position.reset();
  p.skipped = false;
  chosen_ = index;
}

void move_point(Markup& markup, std::size_t from, std::size_t to) {
  auto& points = markup.points;
  if (from >= points.size() || to >= points.size())
    throw std::out_of_range("point " + std::to_string(std::max(from, to) + 1) +
                            " of a markup with " + std::to_string(points.size()) + " points");
  ControlPoint p = std::move(points[from]);
  points.erase(points.begin() + static_cast<long>(from));
  points.insert(points.begin() + static_cast<long>(to), std::move(p));
}

}  // namespace sketch
