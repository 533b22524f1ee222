// SPDX-License-Identifier: BSD-3-Clause
// The JSON of a drawn stroke: its samples, camera and settings, its points on the surfaces, its
// pieces and its fitted curve (the keys of version 1, kept in version 2).
#include <limits>

#include "camera/camera_json_value.h"
#include "document_parts.h"
#include "preserved_json.h"

namespace sketch::document_parts {

using namespace json_reading;

namespace {

Json settings_value(const StrokeSettings& s) {
  Json j = Json::object();
  j["placement"] = placement_name(s.placement);
  j["on_miss"] = on_miss_name(s.on_miss);
  j["surfaces"] = s.surfaces;
  j["tolerance_px"] = s.tolerance_px;
  j["depth_jump_px"] = s.depth_jump_px;
  j["spacing_px"] = s.spacing_px;
  j["smoothing_passes"] = s.smoothing_passes;
  j["corner_angle_deg"] = s.corner_angle_deg;
  j["width_px"] = s.width_px;
  j["display_offset_px"] = s.display_offset_px;
  j["close_px"] = s.close_px;
  return j;
}

StrokeSettings settings_from(const Json& j, const std::string& place) {
  object(j, place);
  StrokeSettings s;
  auto num = [&](const char* key, double& out) {
    if (const Json* v = optional_member(j, key)) out = number(*v, dot(place, key));
  };
  try {
    if (const Json* v = optional_member(j, "placement"))
      s.placement = parse_placement(string(*v, dot(place, "placement")));
    if (const Json* v = optional_member(j, "on_miss"))
      s.on_miss = parse_on_miss(string(*v, dot(place, "on_miss")));
  } catch (const std::invalid_argument& e) {
    fail(place, e.what());
  }
  if (const Json* v = optional_member(j, "surfaces")) {
    const std::string p = dot(place, "surfaces");
    array(*v, p, kMaxDocumentItems);
    for (std::size_t i = 0; i < v->size(); ++i)
      s.surfaces.push_back(static_cast<int>(integer((*v)[i], at(p, i), 0, 1 << 30)));
  }
  num("tolerance_px", s.tolerance_px);
  num("depth_jump_px", s.depth_jump_px);
  num("spacing_px", s.spacing_px);
  num("corner_angle_deg", s.corner_angle_deg);
  num("width_px", s.width_px);
  num("display_offset_px", s.display_offset_px);
  num("close_px", s.close_px);
  if (const Json* v = optional_member(j, "smoothing_passes"))
    s.smoothing_passes = static_cast<int>(integer(*v, dot(place, "smoothing_passes"), 0, 1000));
  if (!(s.tolerance_px > 0)) fail(dot(place, "tolerance_px"), "must be positive");
  if (!(s.spacing_px > 0)) fail(dot(place, "spacing_px"), "must be positive");
  if (!(s.depth_jump_px > 0)) fail(dot(place, "depth_jump_px"), "must be positive");
  if (s.width_px < 0) fail(dot(place, "width_px"), "must not be negative");
  if (s.close_px < 0) fail(dot(place, "close_px"), "must not be negative");
  return s;
}

}  // namespace

Json bezier_value(const Curve3D& c, const char* type) {
  Json segments = Json::array(), pressure = Json::array();
  for (const FittedSegment& s : c.segments) {
    segments.push_back(Json::array({to_json(s.curve.p[0]), to_json(s.curve.p[1]),
                                    to_json(s.curve.p[2]), to_json(s.curve.p[3])}));
    pressure.push_back(s.pressure);
  }
  Json j = Json::object();
  j["type"] = type;
  j["segments"] = std::move(segments);
  j["pressure"] = std::move(pressure);
  j["pieces"] = c.piece_segments;
  j["tolerance"] = c.tolerance;
  j["spacing"] = c.spacing;
  j["pixel"] = c.pixel;
  return j;
}

Curve3D bezier_from(const Json& j, const std::string& place, const char* type) {
  object(j, place);
  const std::string got = string(member(j, "type", place), dot(place, "type"), 64);
  if (got != type)
    fail(dot(place, "type"), std::string("must be \"") + type + "\", not \"" + got + "\"");
  Curve3D c;
  const std::string sp = dot(place, "segments");
  const Json& segments = array(member(j, "segments", place), sp, kMaxDocumentItems);
  c.segments.resize(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Json& seg = array(segments[i], at(sp, i), 4, 4);
    for (std::size_t k = 0; k < 4; ++k)
      c.segments[i].curve.p[k] = vec3(seg[k], at(at(sp, i), k));
  }
  if (const Json* pr = optional_member(j, "pressure")) {
    const std::string pp = dot(place, "pressure");
    array(*pr, pp, segments.size(), segments.size() ? segments.size() : 0);
    if (pr->size() != segments.size()) fail(pp, "needs one entry per segment");
    for (std::size_t i = 0; i < pr->size(); ++i) {
      const Json& w = array((*pr)[i], at(pp, i), 4, 4);
      for (std::size_t k = 0; k < 4; ++k)
        c.segments[i].pressure[k] = number(w[k], at(at(pp, i), k));
    }
  }
  if (const Json* pieces = optional_member(j, "pieces")) {
    const std::string pp = dot(place, "pieces");
    array(*pieces, pp, kMaxDocumentItems);
    std::size_t total = 0;
    for (std::size_t i = 0; i < pieces->size(); ++i) {
      const auto n = static_cast<std::size_t>(
          integer((*pieces)[i], at(pp, i), 1, static_cast<long long>(kMaxDocumentItems)));
      c.piece_segments.push_back(n);
      total += n;
    }
    if (total != c.segments.size())
      fail(pp, "the pieces count " + std::to_string(total) + " segments, the curve has " +
                   std::to_string(c.segments.size()));
  } else if (!c.segments.empty()) {
    c.piece_segments.push_back(c.segments.size());
  }
  auto num = [&](const char* key, double& out) {
    if (const Json* v = optional_member(j, key)) out = number(*v, dot(place, key));
  };
  num("tolerance", c.tolerance);
  num("spacing", c.spacing);
  num("pixel", c.pixel);
  return c;
}

Json stroke_value(const DrawnStroke& d) {
  Json samples = Json::array(), points = Json::array(), attachments = Json::array(),
       normals = Json::array(), pieces = Json::array();
  for (const PenSample& s : d.stroke.samples)
    samples.push_back(Json::array({s.x, s.y, s.pressure, s.tilt_x, s.tilt_y, s.time}));
  for (const auto& p : d.projection.points) {
    if (!p) {
      points.push_back(nullptr);
      attachments.push_back(nullptr);
      normals.push_back(nullptr);
      continue;
    }
    points.push_back(to_json(p->point));
    attachments.push_back(Json::array({p->surface, p->triangle, p->b1, p->b2}));
    normals.push_back(to_json(p->normal));
  }
  for (const StrokePiece& p : d.projection.pieces)
    pieces.push_back(Json::array({p.first, p.last}));
  Json j = Json::object();
  j["label"] = d.info.label;
  j["color"] = color_value(d.color);
  j["width"] = d.width;
  j["length"] = d.length();
  j["camera"] = camera_to_value(d.stroke.camera);
  j["settings"] = settings_value(d.stroke.settings);
  j["samples"] = std::move(samples);
  j["points"] = std::move(points);
  j["attachments"] = std::move(attachments);
  j["normals"] = std::move(normals);
  j["pieces"] = std::move(pieces);
  j["curve"] = bezier_value(d.curve, "bezier");
  return j;
}

DrawnStroke stroke_from(const Json& j, const std::string& place, SurfaceCount count) {
  const int surfaces = count.surfaces;
  object(j, place);
  DrawnStroke d;
  d.preserved = preserve(j);
  if (const Json* v = optional_member(j, "label")) d.info.label = string(*v, dot(place, "label"));
  if (const Json* v = optional_member(j, "color")) d.color = color_from(*v, dot(place, "color"));
  if (const Json* v = optional_member(j, "width")) {
    d.width = number(*v, dot(place, "width"));
    if (d.width < 0) fail(dot(place, "width"), "must not be negative");
  }
  d.stroke.camera = camera_from_value(member(j, "camera", place), dot(place, "camera"));
  if (const Json* v = optional_member(j, "settings"))
    d.stroke.settings = settings_from(*v, dot(place, "settings"));
  for (int s : d.stroke.settings.surfaces)
    if (s >= surfaces)
      fail(dot(place, "settings.surfaces"), "names surface " + std::to_string(s) +
                                                " but the document has " +
                                                std::to_string(surfaces));

  const std::string sp = dot(place, "samples");
  const Json& samples = member(j, "samples", place);
  if (samples.is_array() && samples.size() > kMaxStrokeSamples)
    fail(sp, stroke_sample_limit_message());
  array(samples, sp, kMaxStrokeSamples);
  const std::size_t n = samples.size();
  d.stroke.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string p = at(sp, i);
    const Json& s = array(samples[i], p, 6, 6);
    PenSample& out = d.stroke.samples[i];
    out.x = number(s[0], at(p, 0));
    out.y = number(s[1], at(p, 1));
    out.pressure = number(s[2], at(p, 2));
    out.tilt_x = number(s[3], at(p, 3));
    out.tilt_y = number(s[4], at(p, 4));
    out.time = number(s[5], at(p, 5));
  }

  // Points, attachments and normals: one entry per sample each, null together.
  const std::string pp = dot(place, "points"), ap = dot(place, "attachments"),
                    np = dot(place, "normals");
  const Json& points = array(member(j, "points", place), pp, kMaxStrokeSamples);
  const Json& attachments = array(member(j, "attachments", place), ap, kMaxStrokeSamples);
  const Json* normals = optional_member(j, "normals");
  if (normals) array(*normals, np, kMaxStrokeSamples);
  for (const auto& [arr, p] : {std::pair{&points, pp}, std::pair{&attachments, ap}})
    if (arr->size() != n)
      fail(p,
           "has " + std::to_string(arr->size()) + " entries for " + std::to_string(n) + " samples");
  if (normals && normals->size() != n)
    fail(np, "has " + std::to_string(normals->size()) + " entries for " + std::to_string(n) +
                 " samples");
  d.projection.points.resize(n);
  const CameraRays rays(d.stroke.camera);
  for (std::size_t i = 0; i < n; ++i) {
    if (points[i].is_null() != attachments[i].is_null() ||
        (normals && (*normals)[i].is_null() != points[i].is_null()))
      fail(at(pp, i), "points, attachments and normals must be null for the same samples");
    if (points[i].is_null()) continue;
    SurfaceHit h = bound_point_from(points[i], attachments[i], normals ? &(*normals)[i] : nullptr,
                                    at(pp, i), at(ap, i), at(np, i), count);
    const RayD ray = rays.ray(d.stroke.samples[i].x, d.stroke.samples[i].y);
    h.t = length(h.point - ray.origin);
    d.projection.points[i] = h;
  }

  const std::string pcp = dot(place, "pieces");
  const Json& pieces = array(member(j, "pieces", place), pcp, kMaxStrokeSamples);
  std::size_t next_free = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const std::string p = at(pcp, k);
    const Json& pair = array(pieces[k], p, 2, 2);
    const auto hi = static_cast<long long>(n) - 1;
    StrokePiece piece{static_cast<std::size_t>(integer(pair[0], at(p, 0), 0, hi)),
                      static_cast<std::size_t>(integer(pair[1], at(p, 1), 0, hi))};
    if (piece.first > piece.last || piece.first < next_free)
      fail(p, "pieces must be ordered, non-empty and must not overlap");
    for (std::size_t i = piece.first; i <= piece.last; ++i)
      if (!d.projection.points[i]) fail(p, "sample " + std::to_string(i) + " has no point");
    next_free = piece.last + 1;
    d.projection.pieces.push_back(piece);
  }
  d.curve = bezier_from(member(j, "curve", place), dot(place, "curve"), "bezier");
  if (d.curve.piece_segments.size() > d.projection.pieces.size())
    fail(dot(place, "curve.pieces"), "the curve has more pieces than the stroke");
  return d;
}

}  // namespace sketch::document_parts
