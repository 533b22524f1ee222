// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli geodesic --mesh M --from "x y z" --to "x y z" [--via "x y z"]... [--out F]:
// the exact shortest path over a mesh between points snapped onto it (app/geodesic, CGAL).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "geodesic/windowed_path.h"
#include "sketch/document/exports.h"

namespace sketch::cli {
namespace {

std::string path_csv(const SurfacePath& path) {
  std::string out = "index,x,y,z,triangle,b1,b2\n";
  char line[256];
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const SurfaceHit& h = path.points[i];
    std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g,%lld,%.17g,%.17g\n", i, h.point.x,
                  h.point.y, h.point.z, static_cast<long long>(h.triangle), h.b1, h.b2);
    out += line;
  }
  return out;
}

/// VTK XML PolyData (ASCII): one polyline, point data triangle_id, b1, b2 and arc_length.
std::string path_vtp(const SurfacePath& path) {
  std::ostringstream out;
  out.precision(17);
  const std::size_t n = path.points.size();
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <PolyData>\n    <Piece NumberOfPoints=\""
      << n
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"1\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "      <PointData>\n        <DataArray type=\"Int64\" Name=\"triangle_id\" "
         "format=\"ascii\">\n";
  for (const SurfaceHit& h : path.points)
    out << "          " << h.triangle << "\n";
  out << "        </DataArray>\n";
  const auto doubles = [&](const char* name, auto&& value) {
    out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    double arc = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) arc += length(path.points[i].point - path.points[i - 1].point);
      out << "          " << value(path.points[i], arc) << "\n";
    }
    out << "        </DataArray>\n";
  };
  doubles("b1", [](const SurfaceHit& h, double) { return h.b1; });
  doubles("b2", [](const SurfaceHit& h, double) { return h.b2; });
  doubles("arc_length", [](const SurfaceHit&, double arc) { return arc; });
  out << "      </PointData>\n      <Points>\n        <DataArray type=\"Float64\" "
         "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const SurfaceHit& h : path.points)
    out << "          " << h.point.x << " " << h.point.y << " " << h.point.z << "\n";
  out << "        </DataArray>\n      </Points>\n      <Lines>\n        <DataArray "
         "type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n          ";
  for (std::size_t i = 0; i < n; ++i)
    out << i << (i + 1 < n ? " " : "\n");
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n          "
      << n << "\n        </DataArray>\n      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out.str();
}

}  // namespace

int run_geodesic(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "from", "to", "via", "out"}, {});
  if (!args.positional().empty())
    throw UsageError("geodesic takes no positional arguments, got '" + args.positional()[0] + "'");
  const std::vector<std::string> meshes = args.values("mesh");
  if (meshes.size() != 1) throw UsageError("geodesic needs one --mesh M");
  std::vector<Vec3d> stops{parse_point("from", args.required("from"))};
  for (const std::string& v : args.values("via"))
    stops.push_back(parse_point("via", v));
  stops.push_back(parse_point("to", args.required("to")));
  const std::optional<std::string> out_path = args.value("out");
  if (out_path && !ends_with(*out_path, ".csv") && !ends_with(*out_path, ".vtp"))
    throw UsageError("--out must end in .csv or .vtp: " + *out_path);

  auto mesh = std::make_shared<const TriangleMesh>(load_mesh_reporting(meshes[0]).mesh);
  Scene scene;
  const int surface = scene.add_mesh(mesh);
  std::vector<geodesic::MeshPoint> points;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const char* what = i == 0 ? "--from" : (i + 1 == stops.size() ? "--to" : "--via");
    const std::optional<SnappedPoint> s = scene.snap(stops[i]);
    if (!s) throw UsageError(std::string(what) + ": the mesh has no triangle to snap to");
    std::fprintf(stderr, "geodesic: %s snapped to triangle %lld at distance %.17g\n", what,
                 static_cast<long long>(s->hit.triangle), s->residual);
    points.push_back({s->hit.triangle, s->hit.b1, s->hit.b2});
  }

  auto start = std::chrono::steady_clock::now();
  const EdgeGraph graph(*mesh);
  const MeshAdjacency& adjacency = scene.adjacency(surface);
  const double graph_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  start = std::chrono::steady_clock::now();
  geodesic::GeodesicPath path;
  std::vector<geodesic::LegReport> legs;
  try {
    path = geodesic::windowed_shortest_path(graph, adjacency, points,
                                            {scene.placement(surface), surface}, &legs);
  } catch (const geodesic::GeodesicError& e) {
    std::fprintf(stderr, "sketch3d-cli geodesic: %s\n", e.what());
    return 1;
  }
  const double path_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const geodesic::LegReport& leg = legs[i];
    std::fprintf(stderr,
                 "geodesic: leg %zu: edge path %.9g, pulled straight %.9g, exact %.9g, window of "
                 "%zu triangles "
                 "(bound %.9g, %d tried); %.1f ms edge path, %.1f ms window, %.1f ms exact\n",
                 i + 1, leg.edge_length, leg.shortened_length, leg.length, leg.window_triangles,
                 leg.bound, leg.windows, leg.edge_ms, leg.window_ms, leg.exact_ms);
    if (leg.left_out.faces_left_out() > 0)
      std::fprintf(stderr,
                   "sketch3d-cli geodesic: %s: warning: leg %zu: %zu faces left out (%zu "
                   "degenerate, %zu non-manifold); paths do not cross them\n",
                   meshes[0].c_str(), i + 1, leg.left_out.faces_left_out(),
                   leg.left_out.degenerate_faces, leg.left_out.non_manifold_faces);
  }
  std::fprintf(
      stderr,
      "geodesic: %zu points; edge graph and adjacency %.1f ms (once a mesh), path %.1f ms\n",
      path.path.points.size(), graph_ms, path_ms);

  if (out_path) {
    save_text_atomically(*out_path,
                         ends_with(*out_path, ".vtp") ? path_vtp(path.path) : path_csv(path.path));
  } else {
    std::fputs(path_csv(path.path).c_str(), stdout);
  }
  std::printf("length %.17g\n", path.length);
  return 0;
}

}  // namespace sketch::cli
