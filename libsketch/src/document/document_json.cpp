// SPDX-License-Identifier: BSD-3-Clause
// The .sketch.json text of a document (see docs/strokes.md and docs/sketch.schema.json).
#include <cmath>
#include <limits>

#include "camera/camera_json_value.h"
#include "json_reading.h"
#include "preserved_json.h"
#include "sketch/document/document.h"

namespace sketch {

using namespace json_reading;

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
  return j;
}

Json curve_value(const Curve3D& c) {
  Json segments = Json::array(), pressure = Json::array();
  for (const FittedSegment& s : c.segments) {
    segments.push_back(Json::array({to_json(s.curve.p[0]), to_json(s.curve.p[1]),
                                    to_json(s.curve.p[2]), to_json(s.curve.p[3])}));
    pressure.push_back(s.pressure);
  }
  Json j = Json::object();
  j["type"] = "bezier";
  j["segments"] = std::move(segments);
  j["pressure"] = std::move(pressure);
  j["pieces"] = c.piece_segments;
  j["tolerance"] = c.tolerance;
  j["spacing"] = c.spacing;
  j["pixel"] = c.pixel;
  return j;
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
  j["label"] = d.label;
  j["color"] = Json::array({d.color.r, d.color.g, d.color.b});
  j["width"] = d.width;
  j["length"] = d.length();
  j["camera"] = camera_to_value(d.stroke.camera);
  j["settings"] = settings_value(d.stroke.settings);
  j["samples"] = std::move(samples);
  j["points"] = std::move(points);
  j["attachments"] = std::move(attachments);
  j["normals"] = std::move(normals);
  j["pieces"] = std::move(pieces);
  j["curve"] = curve_value(d.curve);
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
  if (const Json* v = optional_member(j, "smoothing_passes"))
    s.smoothing_passes = static_cast<int>(integer(*v, dot(place, "smoothing_passes"), 0, 1000));
  if (!(s.tolerance_px > 0)) fail(dot(place, "tolerance_px"), "must be positive");
  if (!(s.spacing_px > 0)) fail(dot(place, "spacing_px"), "must be positive");
  if (!(s.depth_jump_px > 0)) fail(dot(place, "depth_jump_px"), "must be positive");
  if (s.width_px < 0) fail(dot(place, "width_px"), "must not be negative");
  return s;
}

Curve3D curve_from(const Json& j, const std::string& place) {
  object(j, place);
  const Json& type = member(j, "type", place);
  if (string(type, dot(place, "type")) != "bezier")
    fail(dot(place, "type"), "only \"bezier\" curves are known");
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

DrawnStroke stroke_from(const Json& j, const std::string& place, int meshes, int surfaces) {
  object(j, place);
  DrawnStroke d;
  d.preserved = preserve(j);
  if (const Json* v = optional_member(j, "label")) d.label = string(*v, dot(place, "label"));
  if (const Json* v = optional_member(j, "color")) {
    const std::string cp = dot(place, "color");
    array(*v, cp, 3, 3);
    double rgb[3];
    for (std::size_t i = 0; i < 3; ++i) {
      rgb[i] = number((*v)[i], at(cp, i));
      if (rgb[i] < 0 || rgb[i] > 1) fail(at(cp, i), "colour components are 0..1");
    }
    d.color = {rgb[0], rgb[1], rgb[2]};
  }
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
    SurfaceHit h;
    h.point = vec3(points[i], at(pp, i));
    const std::string a = at(ap, i);
    const Json& att = array(attachments[i], a, 4, 4);
    h.surface = static_cast<int>(integer(att[0], at(a, 0), kViewPlane, surfaces - 1));
    h.triangle = integer(att[1], at(a, 1), -1, std::numeric_limits<std::uint32_t>::max());
    h.b1 = number(att[2], at(a, 2));
    h.b2 = number(att[3], at(a, 3));
    const bool on_mesh = h.surface >= 0 && h.surface < meshes;
    if (on_mesh && h.triangle < 0) fail(at(a, 1), "a point on a mesh needs its triangle");
    if (!on_mesh && h.triangle != -1) fail(at(a, 1), "only points on meshes have triangles");
    if (normals) h.normal = vec3((*normals)[i], at(np, i));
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
  d.curve = curve_from(member(j, "curve", place), dot(place, "curve"));
  if (d.curve.piece_segments.size() > d.projection.pieces.size())
    fail(dot(place, "curve.pieces"), "the curve has more pieces than the stroke");
  return d;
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

}  // namespace

std::string document_to_json(const Document& doc, const std::filesystem::path& folder) {
  Json meshes = Json::array(), planes = Json::array(), strokes = Json::array();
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
  for (const DrawnStroke& s : doc.strokes)
    strokes.push_back(merged(s.preserved, stroke_value(s)));
  Json j = Json::object();
  j["format"] = "sketch3d";
  j["version"] = kDocumentVersion;
  j["meshes"] = std::move(meshes);
  j["planes"] = std::move(planes);
  j["strokes"] = std::move(strokes);
  return merged(doc.preserved, std::move(j)).dump(2, ' ', false, Json::error_handler_t::replace) +
         "\n";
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
    const Json empty = Json::array();
    auto list = [&](const char* key) -> const Json& {
      const Json* v = optional_member(j, key);
      return v ? array(*v, key, kMaxDocumentItems) : empty;
    };
    const Json& meshes = list("meshes");
    const Json& planes = list("planes");
    const Json& strokes = list("strokes");
    for (std::size_t i = 0; i < meshes.size(); ++i)
      doc.meshes.push_back(mesh_from(meshes[i], at("meshes", i), folder));
    for (std::size_t i = 0; i < planes.size(); ++i)
      doc.planes.push_back(plane_from(planes[i], at("planes", i)));
    for (std::size_t i = 0; i < strokes.size(); ++i)
      doc.strokes.push_back(stroke_from(strokes[i], at("strokes", i),
                                        static_cast<int>(doc.meshes.size()), doc.surface_count()));
    return doc;
  } catch (const ShapeError& e) {
    throw parse_error(name, e);
  } catch (const Json::exception& e) {
    throw ParseError(name, e.what());
  }
}

}  // namespace sketch
