// SPDX-License-Identifier: GPL-3.0-or-later
// DistanceField: the only translation unit that includes CGAL's Heat_method_3 (and Eigen,
// its sparse Cholesky solver).
#include "geodesic/distance_field.h"

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

namespace sketch::geodesic {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = CgalMesh::Vertex_index;
using FaceIndex = CgalMesh::Face_index;
using HeatMethod =
    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<CgalMesh,
                                                           CGAL::Heat_method_3::Intrinsic_Delaunay>;

constexpr std::uint32_t kNone = 0xffffffffu;

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

struct DistanceField::Impl {
  CgalMesh cgal;
  std::vector<std::uint32_t> vertex_of;  ///< CGAL vertex -> our vertex
  std::vector<std::uint32_t> cgal_of;    ///< our vertex -> CGAL vertex (kNone: not held)
  std::vector<bool> face_held;           ///< per our triangle
  std::vector<std::int32_t> part;        ///< per our vertex, -1: not held
  std::size_t parts = 0;
  CgalMesh::Property_map<VertexIndex, double> distance;
  std::optional<HeatMethod> heat;  ///< empty for a mesh without faces
};

const char* DistanceField::variant() {
  return "Intrinsic_Delaunay";
}

DistanceField::DistanceField(const TriangleMesh& mesh)
    : mesh_(&mesh), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  // Which faces the CGAL mesh can hold, and in which order, exactly as GeodesicMesh decides.
  std::vector<bool> held(mesh.triangles.size(), false);
  {
    const GeodesicMesh probe(mesh);
    report_ = probe.report();
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
      held[k] = probe.holds(static_cast<std::int64_t>(k));
  }
  // Adding the same faces in the same order repeats the same successes; vertices are added
  // only for faces kept, so none is isolated (the heat method's mass matrix needs every
  // vertex on a face).
  m.cgal_of.assign(mesh.positions.size(), kNone);
  const auto vertex = [&](std::uint32_t i) {
    if (m.cgal_of[i] == kNone) {
      const Vec3f& p = mesh.positions[i];
      m.cgal_of[i] = static_cast<std::uint32_t>(m.cgal.add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
      m.vertex_of.push_back(i);
    }
    return VertexIndex(m.cgal_of[i]);
  };
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    if (!held[k]) continue;
    const auto& t = mesh.triangles[k];
    const VertexIndex a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    FaceIndex f = m.cgal.add_face(a, b, c);
    if (f == CgalMesh::null_face()) f = m.cgal.add_face(a, c, b);
    if (f == CgalMesh::null_face()) {  // not expected: the probe kept it
      held[k] = false;
      ++report_.non_manifold_faces;
    }
  }
  // A vertex of a face refused above (never in practice) would be isolated: drop such faces'
  // vertices from the maps. They stay in the CGAL mesh, so refuse to go on with them.
  for (VertexIndex v : m.cgal.vertices())
    if (m.cgal.is_isolated(v))
      throw GeodesicError("internal error: the distance field's mesh has an isolated vertex");
  m.face_held = std::move(held);

  // Connected parts over the faces held.
  std::vector<std::uint32_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    if (!m.face_held[k]) continue;
    const auto& t = mesh.triangles[k];
    const std::uint32_t r0 = find_root(parent, t[0]);
    for (int j = 1; j < 3; ++j) {
      const std::uint32_t r = find_root(parent, t[j]);
      if (r != r0) parent[r] = r0;
    }
  }
  m.part.assign(mesh.positions.size(), -1);
  std::vector<std::int32_t> part_of_root(mesh.positions.size(), -1);
  for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
    if (m.cgal_of[v] == kNone) continue;
    const std::uint32_t r = find_root(parent, v);
    if (part_of_root[r] < 0) part_of_root[r] = static_cast<std::int32_t>(m.parts++);
    m.part[v] = part_of_root[r];
  }

  m.distance = m.cgal.add_property_map<VertexIndex, double>("v:geodesic_distance", 0).first;
  if (m.cgal.number_of_faces() > 0) m.heat.emplace(m.cgal);
}

DistanceField::~DistanceField() = default;

bool DistanceField::holds(std::int64_t triangle) const {
  return triangle >= 0 && static_cast<std::size_t>(triangle) < impl_->face_held.size() &&
         impl_->face_held[static_cast<std::size_t>(triangle)];
}

bool DistanceField::holds_vertex(std::uint32_t v) const {
  return v < impl_->cgal_of.size() && impl_->cgal_of[v] != kNone;
}

std::size_t DistanceField::vertices_held() const {
  return impl_->vertex_of.size();
}
std::size_t DistanceField::part_count() const {
  return impl_->parts;
}
std::int32_t DistanceField::part_of(std::uint32_t v) const {
  return v < impl_->part.size() ? impl_->part[v] : -1;
}

SourceVertex DistanceField::source_vertex(const MeshPoint& p) const {
  if (!holds(p.triangle))
    throw GeodesicError(
        "a source is on triangle " + std::to_string(p.triangle) +
        (p.triangle >= 0 && static_cast<std::size_t>(p.triangle) < mesh_->triangle_count()
             ? ", which the distance field's mesh left out (degenerate or non-manifold)"
             : ", which the mesh does not have"));
  const auto& t = mesh_->triangles[static_cast<std::size_t>(p.triangle)];
  const Vec3d a(mesh_->positions[t[0]]), b(mesh_->positions[t[1]]), c(mesh_->positions[t[2]]);
  const Vec3d q = a * (1 - p.b1 - p.b2) + b * p.b1 + c * p.b2;
  SourceVertex best{t[0], length(q - a)};
  const double db = length(q - b), dc = length(q - c);
  if (db < best.moved) best = {t[1], db};
  if (dc < best.moved) best = {t[2], dc};
  return best;
}

std::vector<double> DistanceField::distances_from(std::span<const MeshPoint> sources,
                                                  std::vector<SourceVertex>* snapped) {
  std::vector<SourceVertex> moved;
  std::vector<std::uint32_t> vertices;
  for (const MeshPoint& p : sources) {
    moved.push_back(source_vertex(p));
    vertices.push_back(moved.back().vertex);
  }
  if (snapped) *snapped = moved;
  return distances_from_vertices(vertices);
}

std::vector<double> DistanceField::distances_from_vertices(
    std::span<const std::uint32_t> vertices) {
  Impl& m = *impl_;
  if (vertices.empty()) throw GeodesicError("a distance field needs at least one source");
  std::vector<bool> part_has_source(m.parts, false);
  for (std::uint32_t v : vertices) {
    if (!holds_vertex(v))
      throw GeodesicError("source vertex " + std::to_string(v) +
                          " is on no face the distance field's mesh holds");
    part_has_source[static_cast<std::size_t>(m.part[v])] = true;
  }
  m.heat->clear_sources();
  for (std::uint32_t v : vertices)
    m.heat->add_source(VertexIndex(m.cgal_of[v]));
  m.heat->estimate_geodesic_distances(m.distance);
  // A part without a source gets no heat: CGAL leaves NaN or DBL_MAX there.
  std::vector<double> out(mesh_->positions.size(), std::numeric_limits<double>::quiet_NaN());
  for (VertexIndex v : m.cgal.vertices()) {
    const std::uint32_t ours = m.vertex_of[static_cast<std::size_t>(v)];
    const double d = m.distance[v];
    if (part_has_source[static_cast<std::size_t>(m.part[ours])] && std::isfinite(d) &&
        d < std::numeric_limits<double>::max())
      out[ours] = d;
  }
  return out;
}

}  // namespace sketch::geodesic
