// SPDX-License-Identifier: BSD-3-Clause
// Measurements of a document's annotations: lengths along the surface, chords, enclosed areas
// and perimeters, distances and angles; as a table and as CSV.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sketch/annotations/region_cache.h"
#include "sketch/document/document.h"

namespace sketch {

/// One row of the measurements table. Fields that do not apply to the kind are empty.
struct Measurement {
  int id = 0;
  std::string kind;  ///< "curve", "closed", "landmark", "line", "angle"
  std::string label;
  std::string category;
  std::optional<double> length;  ///< curves: along the bound polyline; lines: distance
  /// Lines and open curves whose ends are on one mesh: the shortest way along the surface
  /// between the ends (the geodesic), beside the straight chord.
  std::optional<double> surface_length;
  std::optional<double> chord;      ///< straight distance between the first and last point
  std::optional<double> area;       ///< closed curves on a mesh: the enclosed patch
  std::optional<double> perimeter;  ///< closed curves: the polyline's length
  std::optional<double> angle_deg;  ///< angles: at the second point, 0..180
  /// Markups: the placed points in order, world coordinates; curves: none (see point_count).
  std::vector<Vec3d> positions;
  std::vector<Vec3d> normals;   ///< landmarks: the surface normal at each placed point
  std::size_t point_count = 0;  ///< curves: points of the bound polyline; markups: placed points
  /// Why a field is empty although it could apply ("the curve does not separate the surface").
  std::string note;
};

/// The shortest distance along the surface between two points on the same mesh (world
/// units), or nothing when no path joins them. libsketch has no exact one of its own: the CLI
/// and the app pass app/geodesic's (CGAL's exact polyhedral geodesics).
/// A NaN answer means "not known yet" (the app solves it in the background and measures again):
/// the row's surface_length stays empty, with a note saying it is being solved.
using SurfaceDistance =
    std::function<std::optional<double>(const SurfaceHit& from, const SurfaceHit& to)>;

/// The note of a row whose surface length is not known yet.
inline constexpr const char* kSurfaceLengthPending = "surface length being solved";

/// Measures every annotation, in id order. With a scene (the document's meshes and planes,
/// as make_scene() builds it), closed curves on meshes get their region's area, and strokes
/// whose bound polylines are not stored (version-1 documents) get them traced first. Without
/// a scene, areas stay empty with a note. With a cache, regions cut before (same mesh, placement,
/// path and side) are not cut again. With `surface_distance`, lines and open curves whose two
/// ends lie on one mesh get their surface_length (a note says when there is no path).
std::vector<Measurement> measure_document(const Document& document, const Scene* scene = nullptr,
                                          RegionCache* cache = nullptr,
                                          const SurfaceDistance& surface_distance = {});

/// CSV with the header id,kind,label,category,length,surface_length,chord,area,perimeter,angle,
/// points. Numbers with 17 significant digits; `points` holds a markup's positions as
/// "x y z" triples joined by ";" and a curve's polyline point count.
void write_measurements_csv(const std::vector<Measurement>& rows, std::ostream& out);

}  // namespace sketch
