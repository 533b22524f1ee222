// SPDX-License-Identifier: BSD-3-Clause
// 3D Slicer markups JSON (.mrk.json, schema v1.0.3), one markup per annotation: Fiducial, Line,
// Angle, Curve, ClosedCurve. Slicer has no field for our ids, categories, tags or bindings to a
// mesh: they go into a "sketch3d" object on each markup (and one on the root for the unit and
// the categories). The schema allows additional properties on the root and on every markup,
// and Slicer ignores keys it does not know, so the file stays valid for Slicer and reads back
// losslessly into sketch3d (markups_import.cpp). docs/interop.md describes the mapping.
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "document_parts.h"
#include "interop_support.h"
#include "sketch/document/exports.h"

namespace sketch {
namespace {

using Json = nlohmann::json;
using interop::Item;

Json vec(const Vec3d& v) {
  return Json::array({v.x, v.y, v.z});
}
Json attachment(const SurfaceHit& h) {
  return Json::array({h.surface, h.triangle, h.b1, h.b2});
}

const char* slicer_type(const Item& item) {
  if (!item.markup) return item.closed ? "ClosedCurve" : "Curve";
  switch (item.markup->kind) {
    case MarkupKind::landmarks:
      return "Fiducial";
    case MarkupKind::line:
      return "Line";
    case MarkupKind::angle:
      return "Angle";
  }
  return "Fiducial";
}

std::string kind_name(const Item& item) {
  return item.markup ? markup_kind_name(item.markup->kind) : "curve";
}

/// The markup's name in Slicer: the label, or the kind and id.
std::string display_name(const Item& item) {
  std::string name =
      item.info->label.empty() ? kind_name(item) + " " + std::to_string(item.id) : item.info->label;
  if (item.piece >= 0) name += " (" + std::to_string(item.piece + 1) + ")";
  return name;
}

Json control_point(std::size_t i, const std::string& label, const std::optional<Vec3d>& p) {
  Json j = {{"id", std::to_string(i + 1)},
            {"label", label},
            {"description", ""},
            {"associatedNodeID", ""},
            {"orientation", {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}},
            {"selected", true},
            {"locked", false},
            {"visibility", true},
            {"positionStatus", p ? "defined" : "undefined"}};
  // Slicer writes "position": "" for an undefined point, which its own schema does not allow
  // (position is an array of 3 numbers); leaving it out is valid and Slicer reads it the same.
  if (p) j["position"] = vec(*p);
  return j;
}

Json measurement(const char* name, double value, const std::string& units, const char* format) {
  Json j = {{"name", name}, {"enabled", true}, {"value", value}, {"printFormat", format}};
  if (!units.empty()) j["units"] = units;
  return j;
}

double angle_deg(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d u = a - b, v = c - b;
  return std::atan2(length(cross(u, v)), dot(u, v)) * 180 / std::numbers::pi;
}

Json display(const Color& c) {
  const Json color = {c.r, c.g, c.b};
  return {{"visibility", true},
          {"opacity", 1.0},
          {"color", color},
          {"selectedColor", color},
          {"propertiesLabelVisibility", false},
          {"pointLabelsVisibility", false},
          {"textScale", 3.0},
          {"glyphType", "Sphere3D"},
          {"glyphScale", 1.0},
          {"glyphSize", 5.0},
          {"useGlyphScale", true},
          {"sliceProjection", false},
          {"lineThickness", 0.2}};
}

Json region_value(const RegionSide& side) {
  if (!side.seed) return {{"side", "smaller"}};
  return {{"seed", vec(side.seed->point)},
          {"seed_attachment", attachment(*side.seed)},
          {"seed_normal", vec(side.seed->normal)}};
}

/// Our extension: everything Slicer has no place for.
Json extension(const Document& document, const Item& item,
               const std::vector<const SurfaceHit*>& hits) {
  Json j = {{"id", item.id},
            {"kind", kind_name(item)},
            {"label", item.info->label},
            {"category", item.info->category},
            {"description", item.info->description},
            {"tags", item.info->tags},
            {"unit", document.unit}};
  if (!item.markup) j["origin"] = item.origin;
  if (item.piece >= 0) j["piece"] = item.piece;
  Json attachments = Json::array(), normals = Json::array(), hashes = Json::object();
  auto note_mesh = [&](const SurfaceHit& h) {
    if (h.surface < 0 || h.surface >= static_cast<int>(document.meshes.size())) return;
    const std::string& hash = document.meshes[static_cast<std::size_t>(h.surface)].hash;
    if (!hash.empty()) hashes[std::to_string(h.surface)] = hash;
  };
  for (const SurfaceHit* h : hits) {
    attachments.push_back(h ? attachment(*h) : Json(nullptr));
    normals.push_back(h ? vec(h->normal) : Json(nullptr));
    if (h) note_mesh(*h);
  }
  if (item.region && *item.region && item.closed) {
    j["region"] = region_value(**item.region);
    if ((*item.region)->seed) note_mesh(*(*item.region)->seed);
  }
  if (item.markup) {
    Json skipped = Json::array();
    for (std::size_t i = 0; i < item.markup->points.size(); ++i)
      if (item.markup->points[i].skipped) skipped.push_back(i);
    if (!skipped.empty()) j["skipped"] = std::move(skipped);
  }
  j["mesh_hashes"] = std::move(hashes);
  j["attachments"] = std::move(attachments);
  j["normals"] = std::move(normals);
  return j;
}

Json markup_json(const Document& document, const Item& item, const std::string& system) {
  const std::string name = display_name(item);
  const std::string& unit = document.unit;
  Json points = Json::array(), measurements = Json::array();
  std::vector<const SurfaceHit*> hits;
  if (item.markup) {
    const std::vector<ControlPoint>& cps = item.markup->points;
    for (std::size_t i = 0; i < cps.size(); ++i) {
      const SurfaceHit* h = cps[i].position ? &*cps[i].position : nullptr;
      hits.push_back(h);
      points.push_back(
          control_point(i, cps[i].name, h ? std::optional<Vec3d>(h->point) : std::nullopt));
    }
    const bool all = hits.size() >= 2 &&
                     std::all_of(hits.begin(), hits.end(), [](const SurfaceHit* h) { return h; });
    if (all && item.markup->kind == MarkupKind::line && hits.size() == 2)
      measurements.push_back(
          measurement("length", length(hits[1]->point - hits[0]->point), unit, "%-#4.4g%s"));
    if (all && item.markup->kind == MarkupKind::angle && hits.size() == 3)
      measurements.push_back(measurement(
          "angle", angle_deg(hits[0]->point, hits[1]->point, hits[2]->point), "deg", "%3.1f%s"));
  } else {
    double total = 0;
    for (std::size_t i = 0; i < item.points.size(); ++i) {
      hits.push_back(&item.points[i]);
      points.push_back(control_point(i, name + "-" + std::to_string(i + 1), item.points[i].point));
      if (i > 0) total += length(item.points[i].point - item.points[i - 1].point);
    }
    if (item.closed && item.points.size() > 1)
      total += length(item.points.front().point - item.points.back().point);
    // A closed curve's area is not written: Slicer's "area" is that of a surface spanned by the
    // curve, not of the patch of the scan it encloses (our measurement, which needs the mesh).
    measurements.push_back(measurement("length", total, unit, "%-#4.4g%s"));
  }
  const std::size_t count = hits.size();
  return {{"type", slicer_type(item)},
          {"name", name},
          {"coordinateSystem", system},
          // Slicer's schema allows "mm" and "um"; another unit is written as "mm" and the true
          // one kept in the extension.
          {"coordinateUnits", unit == "um" ? "um" : "mm"},
          {"locked", false},
          {"fixedNumberOfControlPoints", false},
          {"labelFormat", "%N-%d"},
          {"lastUsedControlPointNumber", count},
          {"controlPoints", std::move(points)},
          {"measurements", std::move(measurements)},
          {"display", display(item.color)},
          {interop::kExtension, extension(document, item, hits)}};
}

}  // namespace

void write_markups(const Document& document, std::ostream& out, const ExportOptions& options) {
  const std::string& system = options.markups_coordinate_system;
  interop::check_system(system);
  Json markups = Json::array();
  for (const Item& item : interop::export_items(document, options))
    markups.push_back(markup_json(document, item, system));
  Json categories = Json::array();
  for (const Category& c : document.categories)
    categories.push_back(document_parts::category_value(c));
  const Json doc = {{"@schema",
                     "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/"
                     "Markups/Resources/Schema/markups-schema-v1.0.3.json#"},
                    {"markups", std::move(markups)},
                    {interop::kExtension,
                     {{"version", interop::kExtensionVersion},
                      {"unit", document.unit},
                      {"categories", std::move(categories)}}}};
  out << doc.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
}

}  // namespace sketch
