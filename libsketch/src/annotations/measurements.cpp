// SPDX-License-Identifier: BSD-3-Clause
// Measuring annotations: every kind's row of the measurements table, and its CSV.
#include "sketch/annotations/measurements.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "document/export_support.h"

namespace sketch {
namespace {

double distance(const Vec3d& a, const Vec3d& b) {
  return length(b - a);
}

/// The angle at b between a and c, degrees.
double angle_at(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d u = a - b, v = c - b;
  const double nu = length(u), nv = length(v);
  if (nu == 0 || nv == 0) return 0;
  return std::atan2(length(cross(u, v)), dot(u, v)) * 180 / std::numbers::pi;
}

bool on_one_mesh(const SurfaceHit& a, const SurfaceHit& b) {
  return a.surface >= 0 && a.surface == b.surface && a.triangle >= 0 && b.triangle >= 0;
}

/// surface_length from the two ends, when they lie on one mesh.
void measure_along_surface(const SurfaceDistance& surface_distance, const SurfaceHit& from,
                           const SurfaceHit& to, Measurement& row) {
  if (!surface_distance || !on_one_mesh(from, to)) return;
  row.surface_length = surface_distance(from, to);
  const bool pending = row.surface_length && std::isnan(*row.surface_length);
  if (pending) row.surface_length.reset();
  if (!row.surface_length) {
    if (!row.note.empty()) row.note += "; ";
    row.note += pending ? kSurfaceLengthPending : "no path along the surface joins the ends";
  }
}

/// Area and perimeter of a closed path on a mesh, into the row (a note when there is none).
void measure_region(const Scene* scene, RegionCache* cache, const SurfacePath& path,
                    const std::optional<RegionSide>& side, Measurement& row) {
  row.perimeter = path.length();
  if (!scene) {
    row.note = "no meshes loaded: the enclosed area needs the mesh";
    return;
  }
  if (path.points.empty() || path.points[0].surface < 0 ||
      path.points[0].surface >= scene->surface_count() ||
      scene->kind(path.points[0].surface) != SurfaceKind::mesh) {
    row.note = "not on a mesh: no enclosed surface";
    return;
  }
  try {
    const RegionSide chosen = side.value_or(RegionSide{});
    row.area = cache ? cache->area(*scene, path, chosen)
                     : cut_region(*scene, path, chosen, RegionDetail::area_only).area;
  } catch (const RegionError& e) {
    row.note = e.what();
  }
}

void measure_curve(const Scene* scene, RegionCache* cache, const SurfaceDistance& surface_distance,
                   const SurfacePath& path, const std::optional<RegionSide>& side,
                   Measurement& row) {
  row.kind = path.closed ? "closed" : "curve";
  row.length = path.length();
  row.point_count = path.points.size();
  if (!path.points.empty())
    row.chord = distance(path.points.front().point, path.points.back().point);
  if (path.points.size() >= 2 && !path.closed)
    measure_along_surface(surface_distance, path.points.front(), path.points.back(), row);
  if (path.closed) measure_region(scene, cache, path, side, row);
}

Measurement stroke_row(const DrawnStroke& s, const Scene* scene, RegionCache* cache,
                       const SurfaceDistance& surface_distance) {
  Measurement row;
  row.id = s.info.id;
  row.label = s.info.label;
  row.category = s.info.category;
  // Version-1 documents store no bound polylines: trace them, on a copy, when the scene is at
  // hand.
  std::optional<DrawnStroke> traced;
  if (s.paths.empty() && scene) trace_surface_paths(traced.emplace(s), *scene);
  const DrawnStroke& d = traced ? *traced : s;
  if (d.paths.size() == 1 && !d.paths[0].points.empty()) {
    measure_curve(scene, cache, surface_distance, d.paths[0], d.region, row);
    return row;
  }
  // Several pieces (or none traced): the length of every piece, the chord end to end.
  row.kind = d.closed ? "closed" : "curve";
  row.length = d.paths.empty() ? d.length() : d.surface_length();
  for (const SurfacePath& p : d.paths)
    row.point_count += p.points.size();
  if (!d.projection.pieces.empty()) {
    const auto& first = d.projection.points[d.projection.pieces.front().first];
    const auto& last = d.projection.points[d.projection.pieces.back().last];
    if (first && last) row.chord = distance(first->point, last->point);
  }
  return row;
}

Measurement markup_row(const Markup& m, const SurfaceDistance& surface_distance) {
  Measurement row;
  row.id = m.info.id;
  row.label = m.info.label;
  row.category = m.info.category;
  for (const ControlPoint& p : m.points)
    if (p.position) {
      row.positions.push_back(p.position->point);
      row.normals.push_back(p.position->normal);
    }
  row.point_count = row.positions.size();
  const bool complete = row.positions.size() == m.points.size();
  switch (m.kind) {
    case MarkupKind::landmarks:
      row.kind = "landmark";
      break;
    case MarkupKind::line:
      row.kind = "line";
      if (!complete) break;
      row.length = row.chord = distance(row.positions[0], row.positions[1]);
      measure_along_surface(surface_distance, *m.points[0].position, *m.points[1].position, row);
      break;
    case MarkupKind::angle:
      row.kind = "angle";
      if (complete) row.angle_deg = angle_at(row.positions[0], row.positions[1], row.positions[2]);
      break;
  }
  if (!complete && m.kind != MarkupKind::landmarks) row.note = "not every point is placed";
  return row;
}

void write_number(std::ostream& out, const std::optional<double>& v) {
  out << ',';
  if (v) out << number_text(*v);
}

}  // namespace

std::vector<Measurement> measure_document(const Document& document, const Scene* scene,
                                          RegionCache* cache,
                                          const SurfaceDistance& surface_distance) {
  std::vector<Measurement> rows;
  for (const DrawnStroke& s : document.strokes)
    rows.push_back(stroke_row(s, scene, cache, surface_distance));
  for (const SurfaceCurve& c : document.curves) {
    Measurement row;
    row.id = c.info.id;
    row.label = c.info.label;
    row.category = c.info.category;
    measure_curve(scene, cache, surface_distance, c.path, c.region, row);
    rows.push_back(std::move(row));
  }
  for (const Markup& m : document.markups)
    rows.push_back(markup_row(m, surface_distance));
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Measurement& a, const Measurement& b) { return a.id < b.id; });
  return rows;
}

void write_measurements_csv(const std::vector<Measurement>& rows, std::ostream& out) {
  out << "id,kind,label,category,length,surface_length,chord,area,perimeter,angle,points\n";
  for (const Measurement& r : rows) {
    out << r.id << ',' << r.kind << ',' << csv_quoted(r.label) << ',' << csv_quoted(r.category);
    write_number(out, r.length);
    write_number(out, r.surface_length);
    write_number(out, r.chord);
    write_number(out, r.area);
    write_number(out, r.perimeter);
    write_number(out, r.angle_deg);
    out << ',';
    if (r.kind == "landmark" || r.kind == "line" || r.kind == "angle") {
      std::string points;
      for (const Vec3d& p : r.positions) {
        if (!points.empty()) points += ';';
        points += number_text(p.x) + ' ' + number_text(p.y) + ' ' + number_text(p.z);
      }
      out << csv_quoted(points);
    } else {
      out << r.point_count;
    }
    out << '\n';
  }
}

}  // namespace sketch
