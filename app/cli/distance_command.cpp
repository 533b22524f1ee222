// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli distance --mesh M --from "x y z" [--from "x y z"]... --out F.vtp [--spacing S]:
// the geodesic distance from points snapped onto a mesh to each of its vertices, through
// CGAL's heat method (app/geodesic/distance_field.h), as a VTK PolyData point array.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "geodesic/distance_field.h"
#include "sketch/document/exports.h"

namespace sketch::cli {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

/// Base64 of a UInt64 byte count followed by the bytes: VTK XML inline binary, uncompressed.
std::string vtk_base64(const void* data, std::size_t bytes) {
  std::string raw(8 + bytes, '\0');
  const std::uint64_t n = bytes;
  for (int i = 0; i < 8; ++i)
    raw[static_cast<std::size_t>(i)] = static_cast<char>((n >> (8 * i)) & 0xff);  // little end.
  std::memcpy(raw.data() + 8, data, bytes);
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((raw.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < raw.size(); i += 3) {
    const std::size_t left = raw.size() - i;
    const std::uint32_t b0 = static_cast<unsigned char>(raw[i]);
    const std::uint32_t b1 = left > 1 ? static_cast<unsigned char>(raw[i + 1]) : 0;
    const std::uint32_t b2 = left > 2 ? static_cast<unsigned char>(raw[i + 2]) : 0;
    const std::uint32_t w = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(w >> 18) & 63];
    out += kAlphabet[(w >> 12) & 63];
    out += left > 1 ? kAlphabet[(w >> 6) & 63] : '=';
    out += left > 2 ? kAlphabet[w & 63] : '=';
  }
  return out;
}

void append_format(std::string& out, const char* format, auto... values) {
  char buffer[160];
  const int n = std::snprintf(buffer, sizeof buffer, format, values...);
  if (n < static_cast<int>(sizeof buffer)) {
    out.append(buffer, static_cast<std::size_t>(n));
    return;
  }
  std::string longer(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(longer.data(), longer.size(), format, values...);
  out.append(longer.data(), static_cast<std::size_t>(n));
}

/// The whole mesh (world points, every triangle) with point data geodesic_distance: Float64,
/// inline binary so that NaN (no distance) survives; the rest ASCII.
std::string field_vtp(const TriangleMesh& mesh, const AffineTransform& placement,
                      const std::vector<double>& distance) {
  std::string out;
  out.reserve(mesh.positions.size() * 80 + mesh.triangles.size() * 40);
  append_format(out,
                "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
                "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PolyData>\n    <Piece "
                "NumberOfPoints=\"%zu\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
                "NumberOfStrips=\"0\" NumberOfPolys=\"%zu\">\n",
                mesh.positions.size(), mesh.triangles.size());
  out +=
      "      <PointData Scalars=\"geodesic_distance\">\n        <DataArray type=\"Float64\" "
      "Name=\"geodesic_distance\" format=\"binary\">\n          ";
  out += vtk_base64(distance.data(), distance.size() * sizeof(double));
  out +=
      "\n        </DataArray>\n      </PointData>\n      <Points>\n        <DataArray "
      "type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3f& p : mesh.positions) {
    const Vec3d w = placement.apply_point(Vec3d(p));
    append_format(out, "          %.17g %.17g %.17g\n", w.x, w.y, w.z);
  }
  out +=
      "        </DataArray>\n      </Points>\n      <Polys>\n        <DataArray "
      "type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : mesh.triangles)
    append_format(out, "          %u %u %u\n", t[0], t[1], t[2]);
  out +=
      "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
      "format=\"ascii\">\n";
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
    append_format(out, "          %zu\n", 3 * (k + 1));
  out += "        </DataArray>\n      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

struct IsoLines {
  std::vector<Vec3d> points;  ///< world
  std::vector<double> level;  ///< per point: the distance it lies at
  std::vector<std::array<std::uint32_t, 2>> segments;
  std::size_t levels = 0;
};

/// Marching triangles: where the field (linear over each triangle) crosses S, 2S, 3S, ...
/// Triangles with a corner without distance are skipped. A crossing on an edge is one point
/// shared by the segments of both triangles.
IsoLines iso_lines(const TriangleMesh& mesh, const AffineTransform& placement,
                   const std::vector<double>& d, double spacing, double max_distance) {
  IsoLines iso;
  iso.levels = static_cast<std::size_t>(std::floor(max_distance / spacing));
  struct Key {
    std::uint32_t a, b;
    long long k;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& key) const {
      return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(key.a) << 32 | key.b) ^
                                        static_cast<std::uint64_t>(key.k) * 0x9E3779B97F4A7C15ull);
    }
  };
  std::unordered_map<Key, std::uint32_t, KeyHash> crossing;  // (edge, level) -> point
  const auto point_on = [&](std::uint32_t a, std::uint32_t b, long long k) {
    if (a > b) std::swap(a, b);
    auto [it, added] =
        crossing.try_emplace(Key{a, b, k}, static_cast<std::uint32_t>(iso.points.size()));
    if (added) {
      const double level = static_cast<double>(k) * spacing;
      const double t = (level - d[a]) / (d[b] - d[a]);
      iso.points.push_back(
          placement.apply_point(Vec3d(mesh.positions[a]) * (1 - t) + Vec3d(mesh.positions[b]) * t));
      iso.level.push_back(level);
    }
    return it->second;
  };
  for (const auto& t : mesh.triangles) {
    const double v[3] = {d[t[0]], d[t[1]], d[t[2]]};
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) continue;
    const double lo = std::min({v[0], v[1], v[2]}), hi = std::max({v[0], v[1], v[2]});
    // Levels k S with lo < k S <= hi; a corner at exactly k S counts as above.
    for (long long k = std::max(1LL, static_cast<long long>(std::floor(lo / spacing)) + 1);
         static_cast<double>(k) * spacing <= hi; ++k) {
      const double level = static_cast<double>(k) * spacing;
      std::uint32_t ends[2];
      int n = 0;
      for (int e = 0; e < 3 && n < 2; ++e) {
        const int i = e, j = (e + 1) % 3;
        if ((v[i] >= level) != (v[j] >= level)) ends[n++] = point_on(t[i], t[j], k);
      }
      if (n == 2 && ends[0] != ends[1]) iso.segments.push_back({ends[0], ends[1]});
    }
  }
  return iso;
}

std::string iso_vtp(const IsoLines& iso) {
  std::string out;
  append_format(out,
                "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
                "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PolyData>\n    <Piece "
                "NumberOfPoints=\"%zu\" NumberOfVerts=\"0\" NumberOfLines=\"%zu\" "
                "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                iso.points.size(), iso.segments.size());
  out +=
      "      <PointData Scalars=\"geodesic_distance\">\n        <DataArray type=\"Float64\" "
      "Name=\"geodesic_distance\" format=\"ascii\">\n";
  for (double l : iso.level)
    append_format(out, "          %.17g\n", l);
  out +=
      "        </DataArray>\n      </PointData>\n      <Points>\n        <DataArray "
      "type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3d& p : iso.points)
    append_format(out, "          %.17g %.17g %.17g\n", p.x, p.y, p.z);
  out +=
      "        </DataArray>\n      </Points>\n      <Lines>\n        <DataArray "
      "type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& s : iso.segments)
    append_format(out, "          %u %u\n", s[0], s[1]);
  out +=
      "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
      "format=\"ascii\">\n";
  for (std::size_t k = 0; k < iso.segments.size(); ++k)
    append_format(out, "          %zu\n", 2 * (k + 1));
  out += "        </DataArray>\n      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

/// "1, 2, 5-9, 12 and 40 more": vertex indices, ascending.
std::string list_vertices(const std::vector<std::uint32_t>& v, std::size_t show) {
  std::string out;
  std::size_t i = 0, shown = 0;
  while (i < v.size() && shown < show) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1)
      ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(v[i]);
    if (j > i) out += "-" + std::to_string(v[j]);
    shown += j - i + 1;
    i = j + 1;
  }
  if (i < v.size()) out += " and " + std::to_string(v.size() - i) + " more";
  return out;
}

}  // namespace

int run_distance(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "from", "out", "spacing"}, {});
  if (!args.positional().empty())
    throw UsageError("distance takes no positional arguments, got '" + args.positional()[0] + "'");
  const std::vector<std::string> meshes = args.values("mesh");
  if (meshes.size() != 1) throw UsageError("distance needs one --mesh M");
  const std::vector<std::string> froms = args.values("from");
  if (froms.empty()) throw UsageError("distance needs at least one --from \"x y z\"");
  std::vector<Vec3d> sources;
  for (const std::string& f : froms)
    sources.push_back(parse_point("from", f));
  const std::string out_path = args.required("out");
  if (!ends_with(out_path, ".vtp")) throw UsageError("--out must end in .vtp: " + out_path);
  std::optional<double> spacing;
  if (const auto s = args.value("spacing")) spacing = parse_positive("spacing", *s);

  auto mesh = std::make_shared<const TriangleMesh>(load_mesh_reporting(meshes[0]).mesh);
  Scene scene;
  const int surface = scene.add_mesh(mesh);
  const AffineTransform& placement = scene.placement(surface);
  std::vector<geodesic::MeshPoint> points;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::optional<SnappedPoint> s = scene.snap(sources[i]);
    if (!s)
      throw UsageError("--from " + std::to_string(i + 1) + ": the mesh " + meshes[0] +
                       " has no triangle to snap to");
    std::fprintf(stderr, "distance: --from %zu snapped to triangle %lld at distance %.17g\n", i + 1,
                 static_cast<long long>(s->hit.triangle), s->residual);
    points.push_back({s->hit.triangle, s->hit.b1, s->hit.b2});
  }

  auto start = std::chrono::steady_clock::now();
  geodesic::DistanceField field(*mesh);
  const double precompute_ms = ms_since(start);
  const geodesic::GeodesicMeshReport& left_out = field.report();
  if (left_out.faces_left_out() > 0)
    std::fprintf(stderr,
                 "sketch3d-cli distance: %s: warning: %zu faces left out (%zu degenerate, %zu "
                 "non-manifold); the field does not cross them\n",
                 meshes[0].c_str(), left_out.faces_left_out(), left_out.degenerate_faces,
                 left_out.non_manifold_faces);

  std::vector<geodesic::SourceVertex> moved;
  start = std::chrono::steady_clock::now();
  std::vector<double> distance;
  try {
    distance = field.distances_from(points, &moved);
  } catch (const geodesic::GeodesicError& e) {
    std::fprintf(stderr, "sketch3d-cli distance: %s\n", e.what());
    return 1;
  }
  const double solve_ms = ms_since(start);
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const Vec3d snapped = world_hit(*mesh, points[i], placement, surface).point;
    const Vec3d corner = placement.apply_point(Vec3d(mesh->positions[moved[i].vertex]));
    std::fprintf(stderr,
                 "distance: source %zu moved %.9g to vertex %u (the nearest corner of triangle "
                 "%lld: the heat method starts at vertices)\n",
                 i + 1, length(corner - snapped), moved[i].vertex,
                 static_cast<long long>(points[i].triangle));
  }
  std::fprintf(stderr,
               "distance: heat method (%s), %zu vertices in %zu parts; precomputation %.1f ms "
               "(once a mesh), solve %.1f ms\n",
               geodesic::DistanceField::variant(), field.vertices_held(), field.part_count(),
               precompute_ms, solve_ms);

  // Vertices without a distance: on no face the field holds, or on a part with no source.
  std::vector<std::uint32_t> not_held, no_source;
  double max_distance = 0;
  for (std::uint32_t v = 0; v < distance.size(); ++v) {
    if (std::isfinite(distance[v]))
      max_distance = std::max(max_distance, distance[v]);
    else if (!field.holds_vertex(v))
      not_held.push_back(v);
    else
      no_source.push_back(v);
  }
  if (!no_source.empty())
    std::fprintf(stderr,
                 "sketch3d-cli distance: %s: warning: %zu vertices have no distance (NaN): they "
                 "are on parts of the mesh with no --from point: vertices %s\n",
                 meshes[0].c_str(), no_source.size(), list_vertices(no_source, 20).c_str());
  if (!not_held.empty())
    std::fprintf(stderr,
                 "distance: %zu vertices have no distance (NaN): on no face the field holds "
                 "(unused, or only on faces left out): vertices %s\n",
                 not_held.size(), list_vertices(not_held, 20).c_str());

  save_text_atomically(out_path, field_vtp(*mesh, placement, distance));
  if (spacing) {
    const std::string iso_path = out_path.substr(0, out_path.size() - 4) + ".isolines.vtp";
    const IsoLines iso = iso_lines(*mesh, placement, distance, *spacing, max_distance);
    save_text_atomically(iso_path, iso_vtp(iso));
    std::fprintf(stderr, "distance: %zu iso-lines every %.9g: %zu segments in %s\n", iso.levels,
                 *spacing, iso.segments.size(), iso_path.c_str());
  }
  std::printf("distance max %.17g\n", max_distance);
  return 0;
}

}  // namespace sketch::cli
