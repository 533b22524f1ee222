// SPDX-License-Identifier: GPL-3.0-or-later
#include "geodesic/windowed_path.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "sketch/geodesics/geodesic_window.h"
#include "sketch/geodesics/path_shortening.h"

namespace sketch::geodesic {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

/// One leg in the mesh's own frame, as whole-mesh points.
std::vector<MeshPoint> windowed_leg(const EdgeGraph& graph, const MeshAdjacency& adjacency,
                                    const MeshPoint& from, const MeshPoint& to, std::size_t index,
                                    LegReport& report) {
  const TriangleMesh& mesh = graph.mesh();
  const std::string where = index == 0 ? "" : " (leg " + std::to_string(index + 1) + ")";
  for (const MeshPoint* p : {&from, &to})
    if (p->triangle < 0 || static_cast<std::size_t>(p->triangle) >= mesh.triangle_count() ||
        !triangle_usable(mesh, static_cast<std::size_t>(p->triangle)))
      throw GeodesicError(std::string(p == &from ? "the start point" : "the end point") + where +
                          " is on triangle " + std::to_string(p->triangle) +
                          ", which is not a usable triangle of the mesh");
  auto start = std::chrono::steady_clock::now();
  const std::optional<MeshPath> edges = edge_graph_path(graph, from, to);
  report.edge_ms = ms_since(start);
  if (!edges)
    throw GeodesicError("no path" + where + ": triangles " + std::to_string(from.triangle) +
                        " and " + std::to_string(to.triangle) +
                        " are on different connected parts of the mesh");
  report.edge_length = edges->length;
  // Pulled straight, it is a real path a few percent shorter: a tighter bound, a smaller
  // window, and the exact solve's time falls faster than the window's size.
  const MeshPath pulled = shorten_path(mesh, adjacency, *edges);
  report.shortened_length = pulled.length;
  report.edge_ms = ms_since(start);
  const Vec3d a = local_position(mesh, from), b = local_position(mesh, to);
  // A little over the edge path's length: rounding must not drop a triangle it runs through.
  double bound = std::min(edges->length, pulled.length) * (1 + 1e-9) + 1e-12;
  const double reach = whole_mesh_bound(mesh, a, b);  // a window this wide is the whole mesh
  for (;;) {
    ++report.windows;
    start = std::chrono::steady_clock::now();
    const std::vector<std::uint32_t> window = ellipsoid_window(mesh, a, b, bound);
    const SubMesh sub = sub_mesh(mesh, window);
    const GeodesicMesh solver(sub.mesh);
    report.window_ms += ms_since(start);
    report.bound = bound;
    report.window_triangles = window.size();
    report.left_out = solver.report();
    const MeshPoint local_from{sub.local_triangle(from.triangle), from.b1, from.b2};
    const MeshPoint local_to{sub.local_triangle(to.triangle), to.b1, to.b2};
    const bool whole = bound >= reach;
    if (solver.holds(local_from.triangle) && solver.holds(local_to.triangle)) {
      try {
        start = std::chrono::steady_clock::now();
        const GeodesicPath path = shortest_path(solver, local_from, local_to);
        report.exact_ms += ms_since(start);
        if (path.length <= bound || whole) {
          report.length = path.length;
          std::vector<MeshPoint> out;
          out.reserve(path.path.points.size());
          for (const SurfaceHit& h : path.path.points)
            out.push_back({sub.triangle_of[static_cast<std::size_t>(h.triangle)], h.b1, h.b2});
          return out;
        }
        bound = 2 * path.length;
        continue;
      } catch (const GeodesicError&) {
        if (whole) throw;
      }
    } else {
      // The faces before it in file order that refused it are in the whole mesh too.
      const bool start = !solver.holds(local_from.triangle);
      throw GeodesicError(std::string(start ? "the start point" : "the end point") + where +
                          " is on triangle " + std::to_string((start ? from : to).triangle) +
                          ", which the geodesic mesh left out (non-manifold)");
    }
    bound *= 2;
  }
}

}  // namespace

GeodesicPath windowed_shortest_path(const EdgeGraph& graph, const MeshAdjacency& adjacency,
                                    std::span<const MeshPoint> stops, const PathFrame& frame,
                                    std::vector<LegReport>* legs) {
  if (stops.size() < 2) throw GeodesicError("a path needs at least two points");
  const TriangleMesh& mesh = graph.mesh();
  GeodesicPath out;
  for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
    LegReport report;
    const std::vector<MeshPoint> points =
        windowed_leg(graph, adjacency, stops[i], stops[i + 1], i, report);
    // Each leg starts at the stop the previous one ended at.
    for (std::size_t j = i == 0 ? 0 : 1; j < points.size(); ++j)
      out.path.points.push_back(world_hit(mesh, points[j], frame.placement, frame.surface));
    if (legs) legs->push_back(report);
  }
  out.length = out.path.length();
  return out;
}

struct MovingStop::Tree {
  Vec3d focus;  ///< where the moving point was when the tree was built (mesh frame)
  double bound = 0;
  SubMesh window;
  std::unique_ptr<GeodesicMesh> solver;
  std::unique_ptr<SourceTree> tree;
};

MovingStop::MovingStop(const EdgeGraph& graph, const MeshAdjacency& adjacency,
                       std::vector<MeshPoint> stops, std::size_t moving)
    : graph_(graph), adjacency_(adjacency), stops_(std::move(stops)), moving_(moving) {
  if (stops_.size() < 2 || moving_ >= stops_.size())
    throw GeodesicError("a path needs at least two points");
  fixed_legs_.resize(stops_.size() - 1);
  trees_.resize(stops_.size());
  for (std::size_t i = 0; i + 1 < stops_.size(); ++i)
    if (i != moving_ && i + 1 != moving_) {
      LegReport report;
      fixed_legs_[i] = windowed_leg(graph_, adjacency_, stops_[i], stops_[i + 1], i, report);
    }
}

MovingStop::~MovingStop() = default;

void MovingStop::build(std::size_t neighbour, const MeshPoint& where) {
  const TriangleMesh& mesh = graph_.mesh();
  auto t = std::make_unique<Tree>();
  const MeshPoint& fixed = stops_[neighbour];
  const Vec3d a = local_position(mesh, fixed);
  t->focus = local_position(mesh, where);
  const std::optional<MeshPath> edges = edge_graph_path(graph_, fixed, where);
  if (!edges)
    throw GeodesicError("no path: the moving point and point " + std::to_string(neighbour + 1) +
                        " are on different connected parts of the mesh");
  const MeshPath pulled = shorten_path(mesh, adjacency_, *edges);
  // Room to move: twice the path's length, and at least the window a still point would need.
  t->bound = 2 * std::min(edges->length, pulled.length) + 1e-12;
  t->bound = std::min(t->bound, whole_mesh_bound(mesh, a, t->focus));
  t->window = sub_mesh(mesh, ellipsoid_window(mesh, a, t->focus, t->bound));
  t->solver = std::make_unique<GeodesicMesh>(t->window.mesh);
  const MeshPoint local{t->window.local_triangle(fixed.triangle), fixed.b1, fixed.b2};
  if (!t->solver->holds(local.triangle))
    throw GeodesicError("point " + std::to_string(neighbour + 1) +
                        " is on a triangle the geodesic mesh left out (non-manifold)");
  t->tree = std::make_unique<SourceTree>(*t->solver, local);
  trees_[neighbour] = std::move(t);
  ++trees_built_;
}

std::optional<std::vector<MeshPoint>> MovingStop::leg_to(std::size_t neighbour,
                                                         const MeshPoint& where, bool may_build) {
  const TriangleMesh& mesh = graph_.mesh();
  const Vec3d x = local_position(mesh, where);
  const bool other_first = neighbour > moving_;  // the leg runs from the moving point
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (!trees_[neighbour] || attempt > 0) {
      if (!may_build) return std::nullopt;
      build(neighbour, where);
    }
    Tree& t = *trees_[neighbour];
    const MeshPoint local{t.window.local_triangle(where.triangle), where.b1, where.b2};
    if (local.triangle < 0 || !t.solver->holds(local.triangle)) continue;  // left the window
    GeodesicPath path;
    try {
      path = t.tree->path(local, other_first);
    } catch (const GeodesicError&) {
      if (attempt > 0) throw;
      continue;
    }
    const bool whole = t.window.mesh.triangle_count() == mesh.triangle_count();
    if (!(path.length + length(x - t.focus) <= t.bound) && !whole && attempt == 0) continue;
    std::vector<MeshPoint> out;
    out.reserve(path.path.points.size());
    for (const SurfaceHit& h : path.path.points)
      out.push_back({t.window.triangle_of[static_cast<std::size_t>(h.triangle)], h.b1, h.b2});
    return out;
  }
  if (!may_build) return std::nullopt;
  throw GeodesicError("the moving point is on a triangle the geodesic mesh left out");
}

std::optional<GeodesicPath> MovingStop::assemble(const MeshPoint& where, const PathFrame& frame,
                                                 bool may_build) {
  const TriangleMesh& mesh = graph_.mesh();
  if (where.triangle < 0 || static_cast<std::size_t>(where.triangle) >= mesh.triangle_count() ||
      !triangle_usable(mesh, static_cast<std::size_t>(where.triangle)))
    throw GeodesicError("the moving point is on triangle " + std::to_string(where.triangle) +
                        ", which is not a usable triangle of the mesh");
  std::vector<std::vector<MeshPoint>> legs(stops_.size() - 1);
  for (std::size_t i = 0; i + 1 < stops_.size(); ++i) {
    std::optional<std::vector<MeshPoint>> leg =
        i + 1 == moving_ ? leg_to(i, where, may_build)
                         : (i == moving_ ? leg_to(i + 1, where, may_build) : fixed_legs_[i]);
    if (!leg) return std::nullopt;
    legs[i] = std::move(*leg);
  }
  stops_[moving_] = where;
  GeodesicPath out;
  for (std::size_t i = 0; i < legs.size(); ++i)
    for (std::size_t j = i == 0 ? 0 : 1; j < legs[i].size(); ++j)
      out.path.points.push_back(world_hit(mesh, legs[i][j], frame.placement, frame.surface));
  out.length = out.path.length();
  return out;
}

GeodesicPath MovingStop::path_with(const MeshPoint& where, const PathFrame& frame) {
  return *assemble(where, frame, true);
}

std::optional<GeodesicPath> MovingStop::path_from_trees(const MeshPoint& where,
                                                        const PathFrame& frame) {
  return assemble(where, frame, false);
}

void MovingStop::prepare(const MeshPoint& where) {
  for (std::size_t n : {moving_ - 1, moving_ + 1})  // moving_ - 1 wraps round for stop 0
    if (n < stops_.size()) build(n, where);
}

}  // namespace sketch::geodesic
