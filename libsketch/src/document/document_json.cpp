// SPDX-License-Identifier: BSD-3-Clause
// The .sketch.json text of a document (see docs/strokes.md and docs/sketch.schema.json).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "document_parts.h"
#include "preserved_json.h"
#include "sketch/document/document.h"

namespace sketch {

using namespace json_reading;
using namespace document_parts;

namespace {

// ---- writing ---------------------------------------------------------------------------------

std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& folder) {
  if (file.empty()) return {};
  const auto abs_file = std::filesystem::absolute(file).lexically_normal();
  const auto abs_folder =
      std::filesystem::absolute(folder.empty() ? "." : folder).lexically_normal();
  const auto rel = abs_file.lexically_relative(abs_folder);
  return (rel.empty() ? abs_file : rel).generic_string();
}

Json transform_value(const AffineTransform& t) {
  Json j = Json::array();
  for (double v : t.m)
    j.push_back(v);
  for (double v : {0.0, 0.0, 0.0, 1.0})
    j.push_back(v);
  return j;
}

// ---- reading ---------------------------------------------------------------------------------

AffineTransform transform_from(const Json& j, const std::string& place) {
  array(j, place, 16, 16);
  AffineTransform t;
  for (std::size_t i = 0; i < 12; ++i)
    t.m[i] = number(j[i], at(place, i));
  const double bottom[4] = {0, 0, 0, 1};
  for (std::size_t i = 12; i < 16; ++i)
    if (number(j[i], at(place, i)) != bottom[i - 12])
      fail(place, "the last row must be 0 0 0 1 (an affine transform)");
  try {
    (void)t.inverse();
  } catch (const std::invalid_argument& e) {
    fail(place, e.what());
  }
  return t;
}

DocumentMesh mesh_from(const Json& j, const std::string& place,
                       const std::filesystem::path& folder) {
  object(j, place);
  DocumentMesh m;
  m.preserved = preserve(j);
  const std::string path = string(member(j, "path", place), dot(place, "path"), 1 << 16);
  if (path.empty()) fail(dot(place, "path"), "empty mesh path");
  const std::filesystem::path p(path);
  m.path = p.is_absolute()
               ? p.lexically_normal()
               : (std::filesystem::absolute(folder.empty() ? "." : folder) / p).lexically_normal();
  if (const Json* t = optional_member(j, "transform"))
    m.transform = transform_from(*t, dot(place, "transform"));
  if (const Json* h = optional_member(j, "hash")) m.hash = string(*h, dot(place, "hash"), 256);
  return m;
}

DocumentPlane plane_from(const Json& j, const std::string& place) {
  object(j, place);
  DocumentPlane p;
  p.preserved = preserve(j);
  p.plane.point = vec3(member(j, "point", place), dot(place, "point"));
  p.plane.normal = vec3(member(j, "normal", place), dot(place, "normal"));
  if (dot(p.plane.normal, p.plane.normal) == 0) fail(dot(place, "normal"), "the normal is zero");
  if (const Json* u = optional_member(j, "u_axis")) p.plane.u_axis = vec3(*u, dot(place, "u_axis"));
  if (const Json* w = optional_member(j, "half_width"))
    p.plane.half_width = number(*w, dot(place, "half_width"));
  if (const Json* h = optional_member(j, "half_height"))
    p.plane.half_height = number(*h, dot(place, "half_height"));
  return p;
}

void read_version2(const Json& j, SurfaceCount count, Document& doc) {
  if (const Json* u = optional_member(j, "unit")) doc.unit = string(*u, "unit", 16);
  if (const Json* c = optional_member(j, "categories")) {
    array(*c, "categories", kMaxDocumentItems);
    for (std::size_t i = 0; i < c->size(); ++i) {
      Category category = category_from((*c)[i], at("categories", i));
      if (doc.category(category.name))
        fail(at("categories", i), "a second category named \"" + category.name + "\"");
      doc.categories.push_back(std::move(category));
    }
  }
  if (const Json* a = optional_member(j, "annotations")) {
    array(*a, "annotations", kMaxDocumentItems);
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string place = at("annotations", i);
      read_annotation((*a)[i], place, count, doc);
    }
  }
  // Ids: positive and unique; next_id beyond every one of them.
  std::vector<int> ids;
  for (const DrawnStroke& s : doc.strokes)
    ids.push_back(s.info.id);
  for (const SurfaceCurve& c : doc.curves)
    ids.push_back(c.info.id);
  for (const Markup& m : doc.markups)
    ids.push_back(m.info.id);
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 1; i < ids.size(); ++i)
    if (ids[i] == ids[i - 1])
      fail("annotations", "two annotations have the id " + std::to_string(ids[i]));
  const int after_last = ids.empty() ? 1 : ids.back() + 1;
  doc.next_id = after_last;
  if (const Json* n = optional_member(j, "next_id")) {
    doc.next_id = static_cast<int>(integer(*n, "next_id", 1, std::numeric_limits<int>::max()));
    if (doc.next_id < after_last)
      fail("next_id", "must be above every annotation id (" + std::to_string(after_last - 1) + ")");
  }
}

}  // namespace

std::string document_to_json(const Document& doc_in, const std::filesystem::path& folder) {
  // Ids are written as number_annotations() would give them; the caller's document is unchanged.
  const bool unnumbered =
      std::any_of(doc_in.strokes.begin(), doc_in.strokes.end(),
                  [](auto& a) { return !a.info.id; }) ||
      std::any_of(doc_in.curves.begin(), doc_in.curves.end(), [](auto& a) { return !a.info.id; }) ||
      std::any_of(doc_in.markups.begin(), doc_in.markups.end(), [](auto& a) { return !a.info.id; });
  std::optional<Document> numbered;
  if (unnumbered) number_annotations(numbered.emplace(doc_in));
  const Document& doc = numbered ? *numbered : doc_in;
  const int version = doc.file_version();

  Json meshes = Json::array(), planes = Json::array();
  for (const DocumentMesh& m : doc.meshes) {
    Json j = Json::object();
    j["path"] = relative_to(m.path, folder);
    j["transform"] = transform_value(m.transform);
    j["hash"] = m.hash;
    meshes.push_back(merged(m.preserved, std::move(j)));
  }
  for (const DocumentPlane& p : doc.planes) {
    Json j = Json::object();
    j["point"] = to_json(p.plane.point);
    j["normal"] = to_json(p.plane.normal);
    j["u_axis"] = to_json(p.plane.u_axis);
    j["half_width"] = p.plane.half_width;
    j["half_height"] = p.plane.half_height;
    planes.push_back(merged(p.preserved, std::move(j)));
  }
  Json j = Json::object();
  j["format"] = "sketch3d";
  j["version"] = version;
  j["meshes"] = std::move(meshes);
  j["planes"] = std::move(planes);
  if (version == 1) {
    Json strokes = Json::array();
    for (const DrawnStroke& s : doc.strokes)
      strokes.push_back(merged(s.preserved, stroke_value(s)));
    j["strokes"] = std::move(strokes);
    return merged(doc.preserved, std::move(j)).dump(2, ' ', false, Json::error_handler_t::replace) +
           "\n";
  }
  // Version 2: every annotation in one array, in id order.
  std::vector<std::pair<int, Json>> items;
  for (const DrawnStroke& s : doc.strokes)
    items.emplace_back(s.info.id, merged(s.preserved, stroke_annotation_value(s)));
  for (const SurfaceCurve& c : doc.curves)
    items.emplace_back(c.info.id, merged(c.preserved, curve_value(c)));
  for (const Markup& m : doc.markups)
    items.emplace_back(m.info.id, merged(m.preserved, markup_value(m)));
  std::stable_sort(items.begin(), items.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  Json annotations = Json::array(), categories = Json::array();
  for (auto& item : items)
    annotations.push_back(std::move(item.second));
  for (const Category& c : doc.categories)
    categories.push_back(category_value(c));
  j["unit"] = doc.unit;
  j["next_id"] = doc.next_id;
  j["categories"] = std::move(categories);
  j["annotations"] = std::move(annotations);
  Json top = merged(doc.preserved, std::move(j));
  top.erase("strokes");  // version 1's list, now in "annotations"
  return top.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Document document_from_json(const std::string& text, const std::string& name,
                            const std::filesystem::path& folder) {
  try {
    const Json j = parse_limited(text);
    if (!j.is_object()) fail("", "not a sketch3d document: the top level is " + kind_of(j));
    const Json* format = optional_member(j, "format");
    if (!format || !format->is_string() || format->get<std::string>() != "sketch3d")
      fail("", "not a sketch3d document: \"format\" must be \"sketch3d\"");
    const Json& version = member(j, "version", "");
    if (!version.is_number_integer())
      fail("version", "expected an integer, got " + kind_of(version));
    const long long v = integer(version, "version", std::numeric_limits<long long>::min(),
                                std::numeric_limits<long long>::max());
    if (v > kDocumentVersion)
      fail("", "written by a newer sketch3d (document version " + std::to_string(v) +
                   "; this build reads versions up to " + std::to_string(kDocumentVersion) +
                   "): open it with a newer sketch3d");
    if (v < 1) fail("version", "must be 1 or more, not " + std::to_string(v));

    Document doc;
    doc.preserved = preserve(j);
    doc.loaded_version = static_cast<int>(v);
    const Json empty = Json::array();
    auto list = [&](const char* key) -> const Json& {
      const Json* v = optional_member(j, key);
      return v ? array(*v, key, kMaxDocumentItems) : empty;
    };
    const Json& meshes = list("meshes");
    const Json& planes = list("planes");
    for (std::size_t i = 0; i < meshes.size(); ++i)
      doc.meshes.push_back(mesh_from(meshes[i], at("meshes", i), folder));
    for (std::size_t i = 0; i < planes.size(); ++i)
      doc.planes.push_back(plane_from(planes[i], at("planes", i)));
    const SurfaceCount count{static_cast<int>(doc.meshes.size()), doc.surface_count()};
    if (v == 1) {
      // Version 1: strokes only, numbered by their place.
      const Json& strokes = list("strokes");
      for (std::size_t i = 0; i < strokes.size(); ++i) {
        doc.strokes.push_back(stroke_from(strokes[i], at("strokes", i), count));
        doc.strokes.back().info.id = doc.take_id();
      }
      return doc;
    }
    if (optional_member(j, "strokes"))
      fail("strokes", "version 2 keeps strokes in \"annotations\"");
    read_version2(j, count, doc);
    return doc;
  } catch (const ShapeError& e) {
    throw parse_error(name, e);
  } catch (const Json::exception& e) {
    throw ParseError(name, e.what());
  }
}

}  // namespace sketch
