// SPDX-License-Identifier: BSD-3-Clause
// W3C Web Annotation (https://www.w3.org/TR/annotation-model/) as JSON-LD (.wadm.jsonld): one
// AnnotationCollection, its one AnnotationPage embedded, one Annotation per annotation. The
// model has no selector for points on a 3D model, so the target's selector is our own
// "sketch3d:PointSelector" (the prefix is declared in the @context; docs/interop.md), holding
// the points in the coordinates of the source scan file, their names and the unit.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

#include "interop_support.h"
#include "sketch/document/interop.h"

namespace sketch {
namespace {

using Json = nlohmann::json;
using interop::Item;

/// An IRI reference for a file name: bytes outside the unreserved and sub-delimiter
/// characters percent-encoded.
std::string iri_of(const std::string& name) {
  static const char* ok =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-._~!$&'()*+,;=:@/";
  std::string out;
  for (unsigned char c : name) {
    if (std::char_traits<char>::find(ok, std::char_traits<char>::length(ok),
                                     static_cast<char>(c))) {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

Json textual(const std::string& value, const char* purpose) {
  return {
      {"type", "TextualBody"}, {"value", value}, {"format", "text/plain"}, {"purpose", purpose}};
}

const char* shape_of(const Item& item) {
  if (item.markup) return markup_kind_name(item.markup->kind);
  return item.closed ? "closedCurve" : "curve";
}

/// One piece's target: the scan, and the points on it.
Json target(const Document& document, const Item& item) {
  const int mesh = interop::first_mesh(document, item);
  Json source = Json::object();
  AffineTransform to_file;
  if (mesh >= 0) {
    const DocumentMesh& m = document.meshes[static_cast<std::size_t>(mesh)];
    source["id"] = iri_of(interop::mesh_file_name(document, mesh));
    source["type"] = "Dataset";
    if (!m.hash.empty()) source["sketch3d:contentHash"] = m.hash;
    if (!m.transform.is_identity()) to_file = m.transform.inverse();
  } else {
    source["id"] = "urn:sketch3d:world";  // points on planes or on no surface
  }
  auto in_file = [&](const Vec3d& p) {
    const Vec3d q = to_file.is_identity() ? p : to_file.apply_point(p);
    return Json::array({q.x, q.y, q.z});
  };
  Json points = Json::array(), names = Json::array();
  if (item.markup) {
    for (const ControlPoint& p : item.markup->points) {
      points.push_back(p.position ? in_file(p.position->point) : Json(nullptr));
      names.push_back(p.name);
    }
  } else {
    for (const SurfaceHit& h : item.points)
      points.push_back(in_file(h.point));
  }
  Json selector = {{"type", "sketch3d:PointSelector"},
                   {"sketch3d:shape", shape_of(item)},
                   {"sketch3d:unit", document.unit},
                   {"sketch3d:points", std::move(points)}};
  if (item.markup) selector["sketch3d:names"] = std::move(names);
  return {{"type", "SpecificResource"},
          {"source", std::move(source)},
          {"selector", std::move(selector)}};
}

}  // namespace

void write_web_annotations(const Document& document, std::ostream& out,
                           const ExportOptions& options) {
  const std::string& base = options.web_annotation_base;
  const std::vector<Item> items = interop::export_items(document, options);
  Json annotations = Json::array();
  for (std::size_t i = 0; i < items.size();) {
    const Item& first = items[i];
    Json targets = Json::array();
    for (; i < items.size() && items[i].id == first.id; ++i)  // the pieces of one stroke
      targets.push_back(target(document, items[i]));
    const AnnotationInfo& info = *first.info;
    Json body = Json::array();
    if (!info.label.empty()) body.push_back(textual(info.label, "identifying"));
    if (!info.description.empty()) body.push_back(textual(info.description, "describing"));
    if (!info.category.empty()) body.push_back(textual(info.category, "classifying"));
    for (const std::string& tag : info.tags)
      body.push_back(textual(tag, "tagging"));
    Json a = {{"id", base + "annotation-" + std::to_string(first.id)},
              {"type", "Annotation"},
              {"motivation", info.description.empty() ? "identifying" : "describing"},
              {"target", targets.size() == 1 ? targets[0] : targets}};
    if (!body.empty()) a["body"] = std::move(body);
    annotations.push_back(std::move(a));
  }
  // The context: the Web Annotation vocabulary, and ours for the point selector. The points
  // are JSON literals (@json, JSON-LD 1.1): lists of [x, y, z] with null for a skipped point.
  const Json context =
      Json::array({"http://www.w3.org/ns/anno.jsonld",
                   {{"@version", 1.1},
                    {"sketch3d", "urn:sketch3d:vocab:"},
                    {"sketch3d:points", {{"@id", "sketch3d:points"}, {"@type", "@json"}}},
                    {"sketch3d:names", {{"@id", "sketch3d:names"}, {"@container", "@list"}}}}});
  const std::size_t total = annotations.size();
  const Json collection = {{"@context", context},
                           {"id", base + "collection"},
                           {"type", "AnnotationCollection"},
                           {"label", "sketch3d annotations"},
                           {"total", total},
                           {"first",
                            {{"id", base + "page-1"},
                             {"type", "AnnotationPage"},
                             {"startIndex", 0},
                             {"items", std::move(annotations)}}}};
  out << collection.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
}

}  // namespace sketch
