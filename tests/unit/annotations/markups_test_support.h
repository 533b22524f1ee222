// SPDX-License-Identifier: BSD-3-Clause
// For markups_test.cpp: a sphere scene with a document holding every kind of annotation, a
// scratch folder, and the facts of 3D Slicer's markups schema v1.0.3 checked by hand.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../test_meshes.h"
#include "sketch/annotations/surface_path.h"
#include "sketch/document/document.h"

namespace sketch::testing {

/// A folder removed at the end of the test.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("sketch_markups_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// A unit sphere centred at kCentre (mesh 0 of the scene and document), its file in `folder`.
/// Off the origin, so that points with x and y negated (RAS read as LPS) are off it.
inline constexpr Vec3d kCentre{0.5, 0.25, 0};

struct SphereWorld {
  std::shared_ptr<TriangleMesh> mesh;
  Scene scene;
  Document empty;  ///< the mesh, no annotations

  explicit SphereWorld(const ScratchFolder& folder)
      : mesh(std::make_shared<TriangleMesh>(uv_sphere(16, 32, 1.0f, Vec3f(kCentre)))) {
    scene.add_mesh(mesh);
    DocumentMesh m;
    m.path = folder.file("sphere.ply");
    m.hash = "fnv1a64:00000000deadbeef";
    empty.meshes.push_back(m);
  }

  /// The point of the sphere mesh nearest to `p`.
  SurfaceHit on(const Vec3d& p) const {
    SurfaceHit h = scene.snap(p)->hit;
    h.t = 0;
    return h;
  }

  /// The centroid of triangle k (exactly on the mesh), world coordinates.
  Vec3d centroid(std::size_t k) const {
    const auto& t = mesh->triangles[k];
    return (mesh->world_position(t[0]) + mesh->world_position(t[1]) + mesh->world_position(t[2])) /
           3.0;
  }

  /// A bound polyline through the points nearest to `through`, walked along the mesh.
  SurfacePath path_through(const std::vector<Vec3d>& through, bool closed) const {
    SurfacePath path;
    for (const Vec3d& p : through) {
      const SurfaceHit b = on(p);
      if (path.points.empty()) {
        path.points.push_back(b);
        continue;
      }
      const SurfaceHit a = path.points.back();
      const Vec3d n = cross(b.point - a.point, a.normal + b.normal);
      const std::vector<SurfaceHit> steps = walk_between(scene, a, b, a.point, n);
      path.points.insert(path.points.end(), steps.begin() + 1, steps.end());
    }
    if (closed) close_path(scene, path);
    return path;
  }

  /// Every kind: landmarks (one skipped), a line, an angle, an open and a closed curve, and a
  /// drawn stroke when `stroke` is given.
  Document annotated(const DrawnStroke* stroke) const {
    Document d = empty;
    d.categories = {{"bone", {0.1, 0.2, 0.3}, "skeletal landmarks"},
                    {"unused", {}, "", false, true}};
    if (stroke) d.strokes.push_back(*stroke);
    Markup lm;
    lm.info = {3, "skull", "bone", "three landmarks", {"template", "left"}};
    lm.points = {{"nasion", on(kCentre + Vec3d{0.2, 0.1, 0.97})},
                 {"skipped", std::nullopt, true},
                 {"gonion", on(kCentre + Vec3d{-0.5, 0.5, 0.7})}};
    lm.color = {0.5, 0.25, 1};
    Markup line;
    line.kind = MarkupKind::line;
    line.info = {5, "width", "", "", {}};
    line.points = {{"a", on({1, 0, 0})}, {"b", on({0, 1, 0.1})}};
    Markup angle;
    angle.kind = MarkupKind::angle;
    angle.info = {6, "", "bone", "", {}};
    angle.points = {{"p", on({1, 0, 0.2})}, {"apex", on({0, 0, 1})}, {"q", on({0, 1, 0.2})}};
    d.markups = {lm, line, angle};
    SurfaceCurve open;
    open.info = {7, "ridge", "bone", "along the ridge", {"ridge"}};
    open.origin = "geodesic";
    open.path = path_through({{0.9, -0.3, 0.3}, {0.6, 0.1, 0.8}, {0.1, 0.6, 0.8}}, false);
    SurfaceCurve ring;
    ring.info = {9, "rim", "", "", {}};
    ring.color = {0, 1, 0};
    ring.path = path_through({{1, 0, 0.3}, {0, 1, 0.3}, {-1, 0, 0.3}, {0, -1, 0.3}}, true);
    ring.region = RegionSide{on({0, 0, 1})};
    d.curves = {open, ring};
    d.next_id = 10;
    return d;
  }
};

/// What Slicer's markups schema v1.0.3 (Modules/Loadable/Markups/Resources/Schema/
/// markups-schema-v1.0.3.json) says of the keys we write, checked by hand. The schema allows
/// additional properties on the root, on each markup, control point, measurement and display
/// ("additionalProperties": true): our extension may sit on the root and on each markup.
/// Returns the problems found.
inline std::vector<std::string> slicer_schema_problems(const nlohmann::json& root) {
  using nlohmann::json;
  std::vector<std::string> problems;
  auto problem = [&](const std::string& where, const std::string& what) {
    problems.push_back(where + ": " + what);
  };
  auto in = [](const json& v, std::initializer_list<const char*> values) {
    return v.is_string() &&
           std::any_of(values.begin(), values.end(), [&](const char* s) { return v == s; });
  };
  auto numbers = [](const json& v, std::size_t n, double lo = -INFINITY, double hi = INFINITY) {
    if (!v.is_array() || v.size() != n) return false;
    return std::all_of(v.begin(), v.end(), [&](const json& x) {
      return x.is_number() && x.get<double>() >= lo && x.get<double>() <= hi;
    });
  };
  // Keys of the schema's properties we know and check; any other key must be our extension.
  auto only = [&](const json& o, const std::string& where, std::initializer_list<const char*> keys,
                  bool extension_allowed) {
    for (auto it = o.begin(); it != o.end(); ++it) {
      const bool known =
          std::any_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; });
      if (!known && !(extension_allowed && it.key() == "sketch3d"))
        problem(where, "unexpected key " + it.key());
    }
  };
  if (!root.is_object()) return {"root: not an object"};
  for (const char* k : {"@schema", "markups"})
    if (!root.contains(k)) problem("root", std::string("missing required ") + k);
  if (root.contains("@schema") && !root["@schema"].is_string()) problem("@schema", "not a string");
  only(root, "root", {"@schema", "markups"}, true);
  if (!root.contains("markups") || !root["markups"].is_array()) return problems;
  for (std::size_t i = 0; i < root["markups"].size(); ++i) {
    const json& m = root["markups"][i];
    const std::string w = "markups[" + std::to_string(i) + "]";
    if (!m.is_object()) {
      problem(w, "not an object");
      continue;
    }
    if (!in(m.value("type", json()),
            {"Fiducial", "Line", "Angle", "Curve", "ClosedCurve", "Plane", "ROI"}))
      problem(w, "type missing or not in the enum");
    only(m, w,
         {"type", "name", "coordinateSystem", "coordinateUnits", "locked",
          "fixedNumberOfControlPoints", "labelFormat", "lastUsedControlPointNumber",
          "controlPoints", "measurements", "display"},
         true);
    if (m.contains("name") && !m["name"].is_string()) problem(w, "name");
    if (m.contains("coordinateSystem") && !in(m["coordinateSystem"], {"LPS", "RAS"}))
      problem(w, "coordinateSystem");
    if (m.contains("coordinateUnits") && !in(m["coordinateUnits"], {"mm", "um"}))
      problem(w, "coordinateUnits");
    for (const char* k : {"locked", "fixedNumberOfControlPoints"})
      if (m.contains(k) && !m[k].is_boolean()) problem(w, k);
    if (m.contains("labelFormat") && !m["labelFormat"].is_string()) problem(w, "labelFormat");
    if (m.contains("lastUsedControlPointNumber") &&
        !m["lastUsedControlPointNumber"].is_number_integer())
      problem(w, "lastUsedControlPointNumber");
    const json cps = m.value("controlPoints", json::array());
    if (!cps.is_array()) problem(w, "controlPoints");
    for (std::size_t j = 0; cps.is_array() && j < cps.size(); ++j) {
      const json& p = cps[j];
      const std::string pw = w + ".controlPoints[" + std::to_string(j) + "]";
      only(p, pw,
           {"id", "label", "description", "associatedNodeID", "position", "orientation", "selected",
            "locked", "visibility", "positionStatus"},
           false);
      for (const char* k : {"id", "label", "description", "associatedNodeID"})
        if (p.contains(k) && !p[k].is_string()) problem(pw, k);
      if (p.contains("position") && !numbers(p["position"], 3)) problem(pw, "position");
      if (p.contains("orientation") && !numbers(p["orientation"], 9)) problem(pw, "orientation");
      for (const char* k : {"selected", "locked", "visibility"})
        if (p.contains(k) && !p[k].is_boolean()) problem(pw, k);
      if (p.contains("positionStatus") &&
          !in(p["positionStatus"], {"undefined", "preview", "defined"}))
        problem(pw, "positionStatus");
    }
    const json ms = m.value("measurements", json::array());
    for (std::size_t j = 0; ms.is_array() && j < ms.size(); ++j) {
      const json& x = ms[j];
      const std::string xw = w + ".measurements[" + std::to_string(j) + "]";
      only(x, xw, {"name", "enabled", "value", "units", "description", "printFormat"}, false);
      if (x.contains("name") && !x["name"].is_string()) problem(xw, "name");
      if (x.contains("enabled") && !x["enabled"].is_boolean()) problem(xw, "enabled");
      if (x.contains("value") && !x["value"].is_number()) problem(xw, "value");
      if (x.contains("units") && !x["units"].is_string() &&
          !(x["units"].is_array() && x["units"].size() == 3))
        problem(xw, "units");
      if (x.contains("printFormat") && !x["printFormat"].is_string()) problem(xw, "printFormat");
    }
    if (m.contains("display")) {
      const json& d = m["display"];
      const std::string dw = w + ".display";
      for (const char* k : {"color", "selectedColor"})
        if (d.contains(k) && !numbers(d[k], 3, 0, 1)) problem(dw, k);
      if (d.contains("opacity") && !numbers(json::array({d["opacity"]}), 1, 0, 1))
        problem(dw, "opacity");
      for (const char* k : {"textScale", "glyphScale", "glyphSize", "lineThickness"})
        if (d.contains(k) && !numbers(json::array({d[k]}), 1, 0)) problem(dw, k);
      if (d.contains("glyphType") &&
          !in(d["glyphType"], {"Vertex2D", "Dash2D", "Cross2D", "ThickCross2D", "Triangle2D",
                               "Square2D", "Circle2D", "Diamond2D", "Arrow2D", "ThickArrow2D",
                               "HookedArrow2D", "StarBurst2D", "Sphere3D", "Diamond3D"}))
        problem(dw, "glyphType");
    }
  }
  return problems;
}

}  // namespace sketch::testing
