// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sketch {

BBox TriangleMesh::bounds() const {
  BBox b;
  for (const Vec3f& p : positions)
    if (is_finite(p)) b.grow(p);
  return b;
}

WorldBounds TriangleMesh::world_bounds() const {
  const BBox b = bounds();
  WorldBounds w;
  if (b.empty()) return w;
  w.grow(origin + Vec3d(b.lower));
  w.grow(origin + Vec3d(b.upper));
  return w;
}

Vec3d choose_origin(const WorldBounds& bounds) {
  const Vec3d c = bounds.center();
  const Vec3d d = bounds.diagonal();
  if (!is_finite(c) || !is_finite(d)) return {};
  const double extent = std::max({d.x, d.y, d.z, 0.0});
  const double far = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  if (far <= extent) return {};
  const double step = extent >= 10 ? std::pow(10.0, std::floor(std::log10(extent))) : 1.0;
  auto round_to = [step](double v) { return std::round(v / step) * step; };
  return {round_to(c.x), round_to(c.y), round_to(c.z)};
}

void set_world_positions(TriangleMesh& mesh, std::span<const Vec3d> world,
                         const CancelToken* cancel) {
  CancelPoll poll(cancel);
  WorldBounds b;
  for (std::size_t i = 0; i < world.size(); ++i) {
    poll.tick();
    const Vec3d& p = world[i];
    if (!is_finite(p)) continue;
    if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > kMaxCoordinate) {
      std::ostringstream msg;
      msg << "vertex " << i << " (" << p.x << " " << p.y << " " << p.z
          << ") is too far from the origin (coordinates must be within +-" << kMaxCoordinate << ")";
      throw std::range_error(msg.str());
    }
    b.grow(p);
  }
  mesh.origin = b.empty() ? Vec3d{} : choose_origin(b);
  // Appended rather than resized and overwritten: the fresh pages are then touched between
  // polls, not all at once (tens of milliseconds for millions of vertices).
  mesh.positions.clear();
  mesh.positions.reserve(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    poll.tick();
    mesh.positions.push_back(Vec3f(world[i] - mesh.origin));
  }
}

BBox TriangleMesh::triangle_bounds(std::size_t k) const {
  BBox b;
  for (std::uint32_t i : triangles[k])
    b.grow(positions[i]);
  return b;
}

void TriangleMesh::add_polygon(const std::uint32_t* indices, std::size_t count) {
  for (std::size_t i = 2; i < count; ++i)
    triangles.push_back({indices[0], indices[i - 1], indices[i]});
}

bool triangle_usable(const TriangleMesh& mesh, std::size_t k) {
  const auto& t = mesh.triangles[k];
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
  const Vec3f& a = mesh.positions[t[0]];
  const Vec3f& b = mesh.positions[t[1]];
  const Vec3f& c = mesh.positions[t[2]];
  if (!is_finite(a) || !is_finite(b) || !is_finite(c)) return false;
  // Exactly zero area in double: such a triangle can never be hit by the watertight test.
  const Vec3d n = cross(Vec3d(b) - Vec3d(a), Vec3d(c) - Vec3d(a));
  return dot(n, n) > 0;
}

MeshReport validate_mesh(const TriangleMesh& mesh, const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  CancelPoll poll(cancel);
  MeshReport r;
  const std::size_t nv = mesh.positions.size();
  std::vector<bool> used(nv, false);
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    poll.tick();
    for (std::uint32_t i : mesh.triangles[k]) {
      if (i >= nv) {
        std::ostringstream msg;
        msg << "triangle " << k << " uses vertex " << i << " but the mesh has only " << nv
            << " vertices";
        throw std::runtime_error(msg.str());
      }
      used[i] = true;
    }
  }
  for (std::size_t i = 0; i < nv; ++i) {
    poll.tick();
    if (!is_finite(mesh.positions[i])) ++r.non_finite_vertices;
    if (!used[i]) ++r.unused_vertices;
  }
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    poll.tick();
    bool finite = true;
    for (std::uint32_t i : mesh.triangles[k])
      finite = finite && is_finite(mesh.positions[i]);
    if (!finite)
      ++r.unusable_triangles;
    else if (!triangle_usable(mesh, k))
      ++r.degenerate_triangles;
  }
  return r;
}

std::string MeshReport::warning() const {
  std::ostringstream msg;
  if (non_finite_vertices > 0)
    msg << non_finite_vertices << " vertices with NaN or infinite coordinates rejected ("
        << unusable_triangles << " triangles using them will never be hit)";
  if (degenerate_triangles > 0) {
    if (msg.tellp() > 0) msg << "; ";
    msg << degenerate_triangles << " degenerate triangles (zero area or repeated vertex) skipped";
  }
  return msg.str();
}

}  // namespace sketch
