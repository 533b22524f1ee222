// SPDX-License-Identifier: BSD-3-Clause
#include "interop_support.h"

#include <algorithm>
#include <stdexcept>

#include "sketch/strokes/curve.h"

namespace sketch::interop {

std::vector<Item> export_items(const Document& document_in, const ExportOptions& options) {
  // Ids as number_annotations() would give them (the caller's document stays unchanged).
  std::vector<int> stroke_ids, curve_ids, markup_ids;
  int next = document_in.next_id;
  auto id_of = [&next](const AnnotationInfo& info) { return info.id ? info.id : next++; };
  for (const DrawnStroke& s : document_in.strokes)
    stroke_ids.push_back(id_of(s.info));
  for (const SurfaceCurve& c : document_in.curves)
    curve_ids.push_back(id_of(c.info));
  for (const Markup& m : document_in.markups)
    markup_ids.push_back(id_of(m.info));

  std::vector<Item> items;
  for (std::size_t s = 0; s < document_in.strokes.size(); ++s) {
    const DrawnStroke& stroke = document_in.strokes[s];
    const std::size_t pieces = std::max(stroke.paths.size(), stroke.projection.pieces.size());
    const bool all_traced = std::all_of(stroke.paths.begin(), stroke.paths.end(),
                                        [](const SurfacePath& p) { return !p.points.empty(); }) &&
                            stroke.paths.size() == pieces;
    std::vector<std::vector<CurvePoint>> evaluated;
    if (!all_traced)
      evaluated =
          evaluate_curve(stroke.curve, stroke.projection, stroke.width, options.points_per_segment);
    for (std::size_t k = 0; k < pieces; ++k) {
      Item item;
      item.id = stroke_ids[s];
      item.info = &stroke.info;
      item.color = stroke.color;
      item.origin = "drawn";
      item.region = &stroke.region;
      item.piece = pieces > 1 ? static_cast<int>(k) : -1;
      if (k < stroke.paths.size() && !stroke.paths[k].points.empty()) {
        item.points = stroke.paths[k].points;
        item.closed = stroke.paths[k].closed || (stroke.closed && k == 0);
      } else if (k < evaluated.size()) {
        for (const CurvePoint& p : evaluated[k]) {
          SurfaceHit h;  // unbound: the evaluated curve has no barycentrics
          h.point = p.position;
          item.points.push_back(h);
        }
        item.closed = stroke.closed && k == 0;
      } else {
        continue;  // a piece with neither a polyline nor a curve
      }
      for (SurfaceHit& h : item.points)
        h.t = 0;
      items.push_back(std::move(item));
    }
  }
  for (std::size_t c = 0; c < document_in.curves.size(); ++c) {
    const SurfaceCurve& curve = document_in.curves[c];
    Item item;
    item.id = curve_ids[c];
    item.info = &curve.info;
    item.color = curve.color;
    item.origin = curve.origin;
    item.closed = curve.path.closed;
    item.points = curve.path.points;
    item.region = &curve.region;
    items.push_back(std::move(item));
  }
  for (std::size_t m = 0; m < document_in.markups.size(); ++m) {
    Item item;
    item.id = markup_ids[m];
    item.info = &document_in.markups[m].info;
    item.color = document_in.markups[m].color;
    item.markup = &document_in.markups[m];
    items.push_back(std::move(item));
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.id < b.id; });
  return items;
}

std::optional<double> unit_in_mm(const std::string& unit) {
  if (unit == "um") return 1e-3;
  if (unit == "mm") return 1.0;
  if (unit == "cm") return 10.0;
  if (unit == "m") return 1000.0;
  if (unit == "in") return 25.4;
  return std::nullopt;
}

Vec3d convert_system(const Vec3d& p, const std::string& from, const std::string& to) {
  return from == to ? p : Vec3d{-p.x, -p.y, p.z};
}

void check_system(const std::string& system) {
  if (system != "LPS" && system != "RAS")
    throw std::invalid_argument("markups coordinate system must be LPS or RAS, not '" + system +
                                "'");
}

std::string mesh_file_name(const Document& document, int surface) {
  if (surface < 0 || surface >= static_cast<int>(document.meshes.size())) return "";
  return document.meshes[static_cast<std::size_t>(surface)].path.filename().string();
}

int first_mesh(const Document& document, const Item& item) {
  const int meshes = static_cast<int>(document.meshes.size());
  auto on_mesh = [meshes](const SurfaceHit& h) { return h.surface >= 0 && h.surface < meshes; };
  if (item.markup) {
    for (const ControlPoint& p : item.markup->points)
      if (p.position && on_mesh(*p.position)) return p.position->surface;
  } else {
    for (const SurfaceHit& h : item.points)
      if (on_mesh(h)) return h.surface;
  }
  return -1;
}

}  // namespace sketch::interop
