// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a .sketch.json document (document_from_json). Loading
// either succeeds or throws DocumentError (any other exception, a crash or a sanitizer report
// is a finding). A document that loads satisfies what docs/strokes.md promises (finite numbers,
// valid cameras, consistent counts, attachments naming surfaces that exist, ordered pieces,
// the item and sample limits); saving it (document_to_json) gives text that loads back to an
// equal document and saves again to the same bytes; and every key of the input, known or not,
// survives the save, the unknown ones with their values (the preserved-JSON merge).
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "camera_check.h"
#include "sketch/document/document.h"

namespace {

using Json = nlohmann::json;
using namespace sketch;

// Mesh paths resolve against this folder; absolute, so that no current directory is involved.
const std::filesystem::path kFolder = "/fuzz/documents";

bool finite(double v) {
  return std::isfinite(v);
}

void check_settings(const StrokeSettings& s, int surfaces) {
  FUZZ_CHECK(finite(s.tolerance_px) && s.tolerance_px > 0);
  FUZZ_CHECK(finite(s.spacing_px) && s.spacing_px > 0);
  FUZZ_CHECK(finite(s.depth_jump_px) && s.depth_jump_px > 0);
  FUZZ_CHECK(finite(s.width_px) && s.width_px >= 0);
  FUZZ_CHECK(finite(s.corner_angle_deg) && finite(s.display_offset_px));
  FUZZ_CHECK(s.smoothing_passes >= 0 && s.smoothing_passes <= 1000);
  for (int i : s.surfaces)
    FUZZ_CHECK(i >= 0 && i < surfaces);
}

void check_stroke(const DrawnStroke& d, int meshes, int surfaces) {
  check_camera(d.stroke.camera);
  check_settings(d.stroke.settings, surfaces);
  FUZZ_CHECK(finite(d.width) && d.width >= 0);
  for (double c : {d.color.r, d.color.g, d.color.b})
    FUZZ_CHECK(c >= 0 && c <= 1);
  const auto& samples = d.stroke.samples;
  FUZZ_CHECK(samples.size() <= kMaxStrokeSamples);
  for (const PenSample& s : samples)
    FUZZ_CHECK(finite(s.x) && finite(s.y) && finite(s.pressure) && finite(s.tilt_x) &&
               finite(s.tilt_y) && finite(s.time));
  const auto& points = d.projection.points;
  FUZZ_CHECK(points.size() == samples.size());
  for (const auto& p : points) {
    if (!p) continue;
    FUZZ_CHECK(is_finite(p->point) && is_finite(p->normal) && finite(p->b1) && finite(p->b2));
    FUZZ_CHECK(p->surface >= kViewPlane && p->surface < surfaces);
    if (p->surface >= 0 && p->surface < meshes)
      FUZZ_CHECK(p->triangle >= 0 && p->triangle <= 0xffffffffLL);
    else
      FUZZ_CHECK(p->triangle == -1);
  }
  std::size_t next_free = 0;
  for (const StrokePiece& piece : d.projection.pieces) {
    FUZZ_CHECK(piece.first >= next_free && piece.first <= piece.last);
    FUZZ_CHECK(piece.last < samples.size());
    for (std::size_t i = piece.first; i <= piece.last; ++i)
      FUZZ_CHECK(points[i].has_value());
    next_free = piece.last + 1;
  }
  const Curve3D& c = d.curve;
  std::size_t total = 0;
  for (std::size_t n : c.piece_segments) {
    FUZZ_CHECK(n >= 1);
    total += n;
  }
  FUZZ_CHECK(total == c.segments.size());
  FUZZ_CHECK(c.piece_segments.size() <= d.projection.pieces.size());
  for (const FittedSegment& s : c.segments) {
    for (const Vec3d& p : s.curve.p)
      FUZZ_CHECK(is_finite(p));
    for (double w : s.pressure)
      FUZZ_CHECK(finite(w));
  }
  FUZZ_CHECK(finite(c.tolerance) && finite(c.spacing) && finite(c.pixel));
}

/// Ids positive and unique across kinds, all below next_id.
void check_ids(const Document& doc) {
  std::set<int> ids;
  auto add = [&](const AnnotationInfo& info) {
    FUZZ_CHECK(info.id >= 1 && info.id < doc.next_id);
    FUZZ_CHECK(ids.insert(info.id).second);
    FUZZ_CHECK(info.category.empty() || doc.category(info.category) != nullptr);
  };
  for (const DrawnStroke& s : doc.strokes)
    add(s.info);
  for (const SurfaceCurve& c : doc.curves)
    add(c.info);
  for (const Markup& m : doc.markups) {
    add(m.info);
    if (m.kind == MarkupKind::line) FUZZ_CHECK(m.points.size() == 2);
    if (m.kind == MarkupKind::angle) FUZZ_CHECK(m.points.size() == 3);
  }
}

void check_document(const Document& doc) {
  check_ids(doc);
  FUZZ_CHECK(doc.meshes.size() <= kMaxDocumentItems);
  FUZZ_CHECK(doc.planes.size() <= kMaxDocumentItems);
  FUZZ_CHECK(doc.strokes.size() <= kMaxDocumentItems);
  for (const DocumentMesh& m : doc.meshes) {
    FUZZ_CHECK(!m.path.empty() && m.path.is_absolute());
    for (double v : m.transform.m)
      FUZZ_CHECK(finite(v));
    FUZZ_CHECK(m.hash.size() <= 256);
  }
  for (const DocumentPlane& p : doc.planes) {
    FUZZ_CHECK(is_finite(p.plane.point) && is_finite(p.plane.normal) && is_finite(p.plane.u_axis));
    FUZZ_CHECK(!(p.plane.normal == Vec3d{0, 0, 0}));
    FUZZ_CHECK(finite(p.plane.half_width) && finite(p.plane.half_height));
  }
  for (const DrawnStroke& s : doc.strokes)
    check_stroke(s, static_cast<int>(doc.meshes.size()), doc.surface_count());
}

bool same_hit(const std::optional<SurfaceHit>& a, const std::optional<SurfaceHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->surface == b->surface && a->triangle == b->triangle && a->b1 == b->b1 &&
         a->b2 == b->b2 && a->point == b->point && a->normal == b->normal;
}

void check_same(const Document& a, const Document& b) {
  FUZZ_CHECK(a.meshes.size() == b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    FUZZ_CHECK(a.meshes[i].path == b.meshes[i].path);
    FUZZ_CHECK(a.meshes[i].transform == b.meshes[i].transform);
    FUZZ_CHECK(a.meshes[i].hash == b.meshes[i].hash);
  }
  FUZZ_CHECK(a.planes.size() == b.planes.size());
  for (std::size_t i = 0; i < a.planes.size(); ++i)
    FUZZ_CHECK(a.planes[i].plane == b.planes[i].plane);
  FUZZ_CHECK(a.strokes.size() == b.strokes.size());
  for (std::size_t i = 0; i < a.strokes.size(); ++i) {
    const DrawnStroke &s = a.strokes[i], &t = b.strokes[i];
    FUZZ_CHECK(s.info.label == t.info.label && s.color == t.color && s.width == t.width);
    FUZZ_CHECK(same_camera(s.stroke.camera, t.stroke.camera));
    FUZZ_CHECK(s.stroke.settings == t.stroke.settings);
    FUZZ_CHECK(s.stroke.samples == t.stroke.samples);
    FUZZ_CHECK(s.projection.points.size() == t.projection.points.size());
    for (std::size_t k = 0; k < s.projection.points.size(); ++k)
      FUZZ_CHECK(same_hit(s.projection.points[k], t.projection.points[k]));
    FUZZ_CHECK(s.projection.pieces == t.projection.pieces);
    FUZZ_CHECK(s.curve == t.curve);
    FUZZ_CHECK(s.info == t.info && s.closed == t.closed && s.region == t.region);
    FUZZ_CHECK(s.paths == t.paths);
  }
  // Version 2: the other kinds, the categories, the unit and the id sequence.
  FUZZ_CHECK(a.curves.size() == b.curves.size() && a.markups.size() == b.markups.size());
  for (std::size_t i = 0; i < a.curves.size(); ++i)
    FUZZ_CHECK(a.curves[i].info == b.curves[i].info && a.curves[i].path == b.curves[i].path &&
               a.curves[i].region == b.curves[i].region &&
               a.curves[i].origin == b.curves[i].origin);
  for (std::size_t i = 0; i < a.markups.size(); ++i)
    FUZZ_CHECK(a.markups[i].info == b.markups[i].info && a.markups[i].kind == b.markups[i].kind &&
               a.markups[i].points == b.markups[i].points);
  FUZZ_CHECK(a.categories == b.categories && a.unit == b.unit && a.next_id == b.next_id);
}

/// Every key of `in` is in `out`, in objects nested inside as well (where both sides are
/// objects: a known key's value may be rewritten as another type, e.g. a stroke's "length").
/// Keys that are not in `known` keep their value exactly.
void check_kept(const Json& in, const Json& out, const std::set<std::string>& known) {
  FUZZ_CHECK(out.is_object());
  for (auto it = in.begin(); it != in.end(); ++it) {
    const auto found = out.find(it.key());
    FUZZ_CHECK(found != out.end());
    if (!known.count(it.key())) FUZZ_CHECK(*found == it.value());
    if (it.value().is_object() && found->is_object()) check_kept(it.value(), *found, {});
  }
}

const std::set<std::string> kStrokeKeys = {"label",       "color",    "width",   "length",
                                           "camera",      "settings", "samples", "points",
                                           "attachments", "normals",  "pieces",  "curve"};

void check_preserved(const std::string& input, const std::string& saved) {
  const Json in = Json::parse(input), out = Json::parse(saved);
  const bool version2 = out.at("version") == 2;
  check_kept(in, out,
             {"format", "version", "meshes", "planes", "strokes", "annotations", "categories",
              "unit", "next_id"});
  std::vector<std::pair<const char*, std::set<std::string>>> lists = {
      {"meshes", {"path", "transform", "hash"}},
      {"planes", {"point", "normal", "u_axis", "half_width", "half_height"}}};
  if (!version2) lists.emplace_back("strokes", kStrokeKeys);
  for (const auto& [key, known] : lists) {
    const auto list = in.find(key);
    if (list == in.end()) continue;
    const Json& written = out.at(key);
    FUZZ_CHECK(written.size() == list->size());
    for (std::size_t i = 0; i < list->size(); ++i)
      check_kept((*list)[i], written[i], known);
  }
  if (!version2 || !in.contains("annotations")) return;
  // Annotations are written in id order: match them by id.
  std::set<std::string> known = kStrokeKeys;
  known.insert({"id", "kind", "category", "description", "tags", "closed", "region", "paths",
                "surface_length", "origin", "path", "points"});
  const Json& written = out.at("annotations");
  FUZZ_CHECK(written.size() == in.at("annotations").size());
  for (const Json& a : in.at("annotations")) {
    const Json* match = nullptr;
    for (const Json& w : written)
      if (w.at("id") == a.at("id")) match = &w;
    FUZZ_CHECK(match != nullptr);
    check_kept(a, *match, known);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Document doc;
  try {
    doc = document_from_json(text, "fuzz.sketch.json", kFolder);
  } catch (const DocumentError&) {
    return 0;
  }
  check_document(doc);

  const std::string saved = document_to_json(doc, kFolder);
  Document again;
  try {
    again = document_from_json(saved, "saved.sketch.json", kFolder);
  } catch (const DocumentError& e) {
    std::fprintf(stderr, "a saved document does not load: %s\n%s", e.what(), saved.c_str());
    FUZZ_CHECK(!"saved document loads");
  }
  check_document(again);
  check_same(doc, again);
  // docs/strokes.md: save -> load -> save is byte-identical.
  FUZZ_CHECK(document_to_json(again, kFolder) == saved);
  check_preserved(text, saved);
  return 0;
}
