// SPDX-License-Identifier: BSD-3-Clause
// The version-2 JSON of annotations: their identity and meaning, bound surface paths, regions,
// curves without samples, landmarks, lines and angles, and categories (docs/annotations.md).
#include <limits>

#include "document_parts.h"
#include "preserved_json.h"
#include "sketch/annotations/smooth_form.h"

namespace sketch::document_parts {

using namespace json_reading;

namespace {

constexpr std::size_t kMaxText = 1 << 16;

Json attachment_value(const SurfaceHit& h) {
  return Json::array({h.surface, h.triangle, h.b1, h.b2});
}

void write_info(Json& j, const AnnotationInfo& info, const char* kind) {
  j["id"] = info.id;
  j["kind"] = kind;
  j["label"] = info.label;
  j["category"] = info.category;
  j["description"] = info.description;
  j["tags"] = info.tags;
}

AnnotationInfo info_from(const Json& j, const std::string& place) {
  AnnotationInfo info;
  info.id = static_cast<int>(
      integer(member(j, "id", place), dot(place, "id"), 1, std::numeric_limits<int>::max() - 1));
  auto text = [&](const char* key, std::string& out) {
    if (const Json* v = optional_member(j, key)) out = string(*v, dot(place, key), kMaxText);
  };
  text("label", info.label);
  text("category", info.category);
  text("description", info.description);
  if (const Json* v = optional_member(j, "tags")) {
    const std::string tp = dot(place, "tags");
    array(*v, tp, kMaxDocumentItems);
    for (std::size_t i = 0; i < v->size(); ++i)
      info.tags.push_back(string((*v)[i], at(tp, i), kMaxText));
  }
  return info;
}

Json path_value(const SurfacePath& path) {
  Json points = Json::array(), attachments = Json::array(), normals = Json::array();
  for (const SurfaceHit& h : path.points) {
    points.push_back(to_json(h.point));
    attachments.push_back(attachment_value(h));
    normals.push_back(to_json(h.normal));
  }
  Json j = Json::object();
  j["closed"] = path.closed;
  j["points"] = std::move(points);
  j["attachments"] = std::move(attachments);
  j["normals"] = std::move(normals);
  return j;
}

SurfacePath path_from(const Json& j, const std::string& place, SurfaceCount count) {
  object(j, place);
  SurfacePath path;
  if (const Json* c = optional_member(j, "closed")) path.closed = boolean(*c, dot(place, "closed"));
  const std::string pp = dot(place, "points"), ap = dot(place, "attachments"),
                    np = dot(place, "normals");
  const Json& points = array(member(j, "points", place), pp, kMaxDocumentItems);
  const Json& attachments = array(member(j, "attachments", place), ap, kMaxDocumentItems);
  const Json* normals = optional_member(j, "normals");
  if (normals) array(*normals, np, kMaxDocumentItems);
  if (attachments.size() != points.size() || (normals && normals->size() != points.size()))
    fail(place, "points, attachments and normals need one entry each per point");
  for (std::size_t i = 0; i < points.size(); ++i)
    path.points.push_back(bound_point_from(points[i], attachments[i],
                                           normals ? &(*normals)[i] : nullptr, at(pp, i), at(ap, i),
                                           at(np, i), count));
  return path;
}

Json region_value(const RegionSide& side) {
  Json j = Json::object();
  if (side.seed) {
    j["seed"] = to_json(side.seed->point);
    j["seed_attachment"] = attachment_value(*side.seed);
    j["seed_normal"] = to_json(side.seed->normal);
  } else {
    j["side"] = "smaller";
  }
  return j;
}

RegionSide region_from(const Json& j, const std::string& place, SurfaceCount count) {
  object(j, place);
  RegionSide side;
  const Json* seed = optional_member(j, "seed");
  const Json* at_seed = optional_member(j, "seed_attachment");
  if (seed || at_seed) {
    if (!seed || !at_seed) fail(place, "a region seed needs both \"seed\" and \"seed_attachment\"");
    side.seed =
        bound_point_from(*seed, *at_seed, optional_member(j, "seed_normal"), dot(place, "seed"),
                         dot(place, "seed_attachment"), dot(place, "seed_normal"), count);
  } else if (const Json* s = optional_member(j, "side")) {
    if (string(*s, dot(place, "side")) != "smaller")
      fail(dot(place, "side"), "the only side without a seed is \"smaller\"");
  }
  return side;
}

Json control_point_value(const ControlPoint& p) {
  Json j = Json::object();
  j["name"] = p.name;
  if (p.position) {
    j["point"] = to_json(p.position->point);
    j["attachment"] = attachment_value(*p.position);
    j["normal"] = to_json(p.position->normal);
  } else {
    j["point"] = nullptr;
    if (p.skipped) j["skipped"] = true;
  }
  return j;
}

ControlPoint control_point_from(const Json& j, const std::string& place, SurfaceCount count) {
  object(j, place);
  ControlPoint p;
  if (const Json* n = optional_member(j, "name")) p.name = string(*n, dot(place, "name"), kMaxText);
  const Json& point = member(j, "point", place);
  if (const Json* s = optional_member(j, "skipped")) p.skipped = boolean(*s, dot(place, "skipped"));
  if (point.is_null()) return p;  // not placed yet, or skipped
  if (p.skipped) fail(dot(place, "skipped"), "a skipped point has no position (\"point\": null)");
  p.position =
      bound_point_from(point, member(j, "attachment", place), optional_member(j, "normal"),
                       dot(place, "point"), dot(place, "attachment"), dot(place, "normal"), count);
  return p;
}

void check_region(const std::optional<RegionSide>& region, bool closed, const std::string& place) {
  if (region && !closed) fail(dot(place, "region"), "only a closed curve can bound a region");
}

}  // namespace

Json color_value(const Color& c) {
  return Json::array({c.r, c.g, c.b});
}

Color color_from(const Json& j, const std::string& place) {
  array(j, place, 3, 3);
  double rgb[3];
  for (std::size_t i = 0; i < 3; ++i) {
    rgb[i] = number(j[i], at(place, i));
    if (rgb[i] < 0 || rgb[i] > 1) fail(at(place, i), "colour components are 0..1");
  }
  return {rgb[0], rgb[1], rgb[2]};
}

SurfaceHit bound_point_from(const Json& point, const Json& attachment, const Json* normal,
                            const std::string& point_place, const std::string& attachment_place,
                            const std::string& normal_place, SurfaceCount count) {
  SurfaceHit h;
  h.point = vec3(point, point_place);
  const Json& a = array(attachment, attachment_place, 4, 4);
  h.surface =
      static_cast<int>(integer(a[0], at(attachment_place, 0), kViewPlane, count.surfaces - 1));
  h.triangle =
      integer(a[1], at(attachment_place, 1), -1, std::numeric_limits<std::uint32_t>::max());
  h.b1 = number(a[2], at(attachment_place, 2));
  h.b2 = number(a[3], at(attachment_place, 3));
  const bool on_mesh = h.surface >= 0 && h.surface < count.meshes;
  if (on_mesh && h.triangle < 0)
    fail(at(attachment_place, 1), "a point on a mesh needs its triangle");
  if (!on_mesh && h.triangle != -1)
    fail(at(attachment_place, 1), "only points on meshes have triangles");
  if (normal) h.normal = vec3(*normal, normal_place);
  return h;
}

Json stroke_annotation_value(const DrawnStroke& stroke) {
  Json j = stroke_value(stroke);
  write_info(j, stroke.info, "stroke");
  j["closed"] = stroke.closed;
  if (stroke.edited) j["edited"] = true;
  if (stroke.region) j["region"] = region_value(*stroke.region);
  Json paths = Json::array();
  for (const SurfacePath& p : stroke.paths)
    paths.push_back(path_value(p));
  j["paths"] = std::move(paths);
  j["surface_length"] = stroke.surface_length();
  return j;
}

Json curve_value(const SurfaceCurve& curve) {
  Json j = Json::object();
  write_info(j, curve.info, "curve");
  j["origin"] = curve.origin;
  j["color"] = color_value(curve.color);
  j["closed"] = curve.path.closed;
  if (curve.region) j["region"] = region_value(*curve.region);
  j["path"] = path_value(curve.path);
  j["length"] = curve.path.length();
  // The smooth form, for readers: made from the path on every save, checked on load.
  Json smooth = bezier_value(smooth_form(curve.path), "surface_path");
  smooth.erase("pressure");
  smooth.erase("spacing");
  smooth.erase("pixel");
  j["curve"] = std::move(smooth);
  return j;
}

Json markup_value(const Markup& markup) {
  Json j = Json::object();
  write_info(j, markup.info, markup_kind_name(markup.kind));
  j["color"] = color_value(markup.color);
  Json points = Json::array();
  for (const ControlPoint& p : markup.points)
    points.push_back(control_point_value(p));
  j["points"] = std::move(points);
  return j;
}

Json category_value(const Category& category) {
  Json j = Json::object();
  j["name"] = category.name;
  j["color"] = color_value(category.color);
  j["description"] = category.description;
  if (!category.visible) j["visible"] = false;
  if (category.locked) j["locked"] = true;
  return j;
}

Category category_from(const Json& j, const std::string& place) {
  object(j, place);
  Category c;
  c.name = string(member(j, "name", place), dot(place, "name"), kMaxText);
  if (c.name.empty()) fail(dot(place, "name"), "a category needs a name");
  if (const Json* v = optional_member(j, "color")) c.color = color_from(*v, dot(place, "color"));
  if (const Json* v = optional_member(j, "description"))
    c.description = string(*v, dot(place, "description"), kMaxText);
  if (const Json* v = optional_member(j, "visible")) c.visible = boolean(*v, dot(place, "visible"));
  if (const Json* v = optional_member(j, "locked")) c.locked = boolean(*v, dot(place, "locked"));
  return c;
}

void read_annotation(const Json& j, const std::string& place, SurfaceCount count, Document& doc) {
  object(j, place);
  const std::string kind = string(member(j, "kind", place), dot(place, "kind"), 64);
  AnnotationInfo info = info_from(j, place);
  if (!info.category.empty() && !doc.category(info.category))
    fail(dot(place, "category"), "names the category \"" + info.category +
                                     "\", which the document's \"categories\" do not define");
  if (kind == "stroke") {
    DrawnStroke s = stroke_from(j, place, count);
    s.info = std::move(info);
    if (const Json* c = optional_member(j, "closed")) s.closed = boolean(*c, dot(place, "closed"));
    if (const Json* e = optional_member(j, "edited")) s.edited = boolean(*e, dot(place, "edited"));
    if (const Json* r = optional_member(j, "region"))
      s.region = region_from(*r, dot(place, "region"), count);
    check_region(s.region, s.closed, place);
    if (const Json* p = optional_member(j, "paths")) {
      const std::string pp = dot(place, "paths");
      array(*p, pp, kMaxDocumentItems);
      // None (not traced yet: a stroke from a version-1 document) or one per piece.
      if (!p->empty() && p->size() != s.projection.pieces.size())
        fail(pp, "needs one path per piece (" + std::to_string(s.projection.pieces.size()) + ")");
      for (std::size_t i = 0; i < p->size(); ++i)
        s.paths.push_back(path_from((*p)[i], at(pp, i), count));
    }
    if (s.closed && (s.paths.size() != 1 || !s.paths[0].closed))
      fail(dot(place, "closed"), "a closed stroke has one piece, with a closed path");
    doc.strokes.push_back(std::move(s));
  } else if (kind == "curve") {
    SurfaceCurve c;
    c.preserved = preserve(j);
    c.info = std::move(info);
    c.path = path_from(member(j, "path", place), dot(place, "path"), count);
    if (const Json* v = optional_member(j, "closed")) {
      if (boolean(*v, dot(place, "closed")) != c.path.closed)
        fail(dot(place, "closed"), "differs from path.closed");
    }
    if (const Json* v = optional_member(j, "curve"))
      bezier_from(*v, dot(place, "curve"), "surface_path");  // derived from the path: checked
    if (const Json* v = optional_member(j, "origin"))
      c.origin = string(*v, dot(place, "origin"), kMaxText);
    if (const Json* v = optional_member(j, "color")) c.color = color_from(*v, dot(place, "color"));
    if (const Json* r = optional_member(j, "region"))
      c.region = region_from(*r, dot(place, "region"), count);
    check_region(c.region, c.path.closed, place);
    doc.curves.push_back(std::move(c));
  } else if (kind == "landmarks" || kind == "line" || kind == "angle") {
    Markup m;
    m.preserved = preserve(j);
    m.info = std::move(info);
    m.kind = parse_markup_kind(kind);
    if (const Json* v = optional_member(j, "color")) m.color = color_from(*v, dot(place, "color"));
    const std::string pp = dot(place, "points");
    const Json& points = array(member(j, "points", place), pp, kMaxDocumentItems);
    for (std::size_t i = 0; i < points.size(); ++i)
      m.points.push_back(control_point_from(points[i], at(pp, i), count));
    const std::size_t need = m.kind == MarkupKind::line ? 2 : m.kind == MarkupKind::angle ? 3 : 0;
    if (need && m.points.size() != need)
      fail(pp, "a " + kind + " has " + std::to_string(need) + " points, not " +
                   std::to_string(m.points.size()));
    doc.markups.push_back(std::move(m));
  } else {
    fail(dot(place, "kind"),
         "unknown kind \"" + kind + "\" (known: stroke, curve, landmarks, line, angle)");
  }
}

}  // namespace sketch::document_parts
