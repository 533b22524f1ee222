// SPDX-License-Identifier: GPL-3.0-or-later
// GeodesicMesh and shortest_path: the only translation unit that includes CGAL's
// Surface_mesh_shortest_path (it compiles slowly).
#include "geodesic/geodesic_path.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace sketch::geodesic {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = CgalMesh::Vertex_index;
using FaceIndex = CgalMesh::Face_index;
using HalfedgeIndex = CgalMesh::Halfedge_index;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, CgalMesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;
using Barycentric = Traits::Barycentric_coordinates;

constexpr std::uint32_t kNone = 0xffffffffu;

/// A point of the path as a weighted sum of at most three CGAL vertices (weights > 0).
struct Support {
  std::array<VertexIndex, 3> v{};
  std::array<double, 3> w{};
  int n = 0;

  void add(VertexIndex vertex, double weight) {
    if (!(weight > 0)) return;
    for (int i = 0; i < n; ++i)
      if (v[i] == vertex) {
        w[i] += weight;
        return;
      }
    v[n] = vertex;
    w[n] = weight;
    ++n;
  }
  /// The same point without weights below `eps` (a point a rounding error off an edge).
  Support pruned(double eps) const {
    Support s;
    for (int i = 0; i < n; ++i)
      if (w[i] >= eps) s.add(v[i], w[i]);
    return s.n > 0 ? s : *this;
  }
};

}  // namespace

struct GeodesicMesh::Impl {
  CgalMesh cgal;
  std::vector<std::uint32_t> vertex_of;  ///< CGAL vertex -> our vertex index
  std::vector<std::uint32_t> our_vertex_to_cgal;
  std::vector<std::uint32_t> triangle_of;  ///< CGAL face -> our triangle index
  std::vector<std::uint32_t> face_of;      ///< our triangle -> CGAL face (kNone: left out)

  /// The three CGAL vertices of a face in the order of its barycentric coordinates
  /// (source, target of halfedge(f), then target of next).
  std::array<VertexIndex, 3> face_vertices(FaceIndex f) const {
    const HalfedgeIndex h = cgal.halfedge(f);
    return {cgal.source(h), cgal.target(h), cgal.target(cgal.next(h))};
  }
};

GeodesicMesh::GeodesicMesh(const TriangleMesh& mesh)
    : mesh_(&mesh), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.our_vertex_to_cgal.assign(mesh.positions.size(), kNone);
  m.face_of.assign(mesh.triangles.size(), kNone);
  // Vertices are added when a face first uses them: CGAL's shortest path has no use for
  // isolated vertices.
  const auto vertex = [&](std::uint32_t i) {
    if (m.our_vertex_to_cgal[i] == kNone) {
      const Vec3f& p = mesh.positions[i];
      const VertexIndex v = m.cgal.add_vertex(Kernel::Point_3(p.x, p.y, p.z));
      m.our_vertex_to_cgal[i] = static_cast<std::uint32_t>(v);
      m.vertex_of.push_back(i);
    }
    return VertexIndex(m.our_vertex_to_cgal[i]);
  };
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    if (!triangle_usable(mesh, k)) {
      ++report_.degenerate_faces;
      continue;
    }
    const auto& t = mesh.triangles[k];
    const VertexIndex a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    FaceIndex f = m.cgal.add_face(a, b, c);
    if (f == CgalMesh::null_face()) f = m.cgal.add_face(a, c, b);  // flipped against its neighbours
    if (f == CgalMesh::null_face()) {
      ++report_.non_manifold_faces;
      continue;
    }
    m.face_of[k] = static_cast<std::uint32_t>(f);
    m.triangle_of.push_back(static_cast<std::uint32_t>(k));
  }
  // Vertices added for faces that were then refused stay isolated: such a vertex has no
  // halfedge, which the shortest path's saddle-vertex pass does not expect. Remove them.
  bool isolated = false;
  for (VertexIndex v : m.cgal.vertices())
    if (m.cgal.is_isolated(v)) {
      isolated = true;
      m.our_vertex_to_cgal[m.vertex_of[v]] = kNone;
      m.cgal.remove_vertex(v);
    }
  if (isolated) {
    // Compacting renumbers the vertices: rebuild both vertex maps from the old numbering.
    CgalMesh::Property_map<VertexIndex, std::uint32_t> ours =
        m.cgal.add_property_map<VertexIndex, std::uint32_t>("v:ours", kNone).first;
    for (VertexIndex v : m.cgal.vertices())
      ours[v] = m.vertex_of[v];
    m.cgal.collect_garbage();
    m.vertex_of.assign(m.cgal.number_of_vertices(), kNone);
    for (VertexIndex v : m.cgal.vertices()) {
      m.vertex_of[v] = ours[v];
      m.our_vertex_to_cgal[ours[v]] = static_cast<std::uint32_t>(v);
    }
    m.cgal.remove_property_map(ours);
  }
}

GeodesicMesh::~GeodesicMesh() = default;

bool GeodesicMesh::holds(std::int64_t triangle) const {
  return triangle >= 0 && static_cast<std::size_t>(triangle) < impl_->face_of.size() &&
         impl_->face_of[static_cast<std::size_t>(triangle)] != kNone;
}

namespace {

/// Collects the simplices CGAL's visitor reports, from the query back to the source.
struct SupportVisitor {
  const CgalMesh& cgal;
  const GeodesicMesh::Impl& impl;
  std::vector<Support> points;

  void operator()(HalfedgeIndex h, double t) {
    // CGAL's point(h, t) is t * target + (1 - t) * source.
    t = std::clamp(t, 0.0, 1.0);
    Support s;
    s.add(cgal.target(h), t);
    s.add(cgal.source(h), 1 - t);
    points.push_back(s);
  }
  void operator()(VertexIndex v) {
    Support s;
    s.add(v, 1);
    points.push_back(s);
  }
  void operator()(FaceIndex f, const Barycentric& b) {
    const auto fv = impl.face_vertices(f);
    Support s;
    for (int i = 0; i < 3; ++i)
      s.add(fv[i], std::max(0.0, static_cast<double>(b[i])));
    points.push_back(s);
  }
};

bool face_holds(const GeodesicMesh::Impl& m, FaceIndex f, const Support& s) {
  const auto fv = m.face_vertices(f);
  for (int i = 0; i < s.n; ++i)
    if (std::find(fv.begin(), fv.end(), s.v[i]) == fv.end()) return false;
  return true;
}

/// A face holding both points (the segment between them lies in it), or null_face().
FaceIndex common_face(const GeodesicMesh::Impl& m, const Support& a, const Support& b) {
  for (HalfedgeIndex h : CGAL::halfedges_around_target(m.cgal.halfedge(b.v[0]), m.cgal)) {
    const FaceIndex f = m.cgal.face(h);
    if (f != CgalMesh::null_face() && face_holds(m, f, a) && face_holds(m, f, b)) return f;
  }
  return CgalMesh::null_face();
}

SurfaceHit bind(const GeodesicMesh& g, const Support& s, FaceIndex f, const PathFrame& frame) {
  const GeodesicMesh::Impl& m = g.impl();
  const TriangleMesh& mesh = g.mesh();
  const std::uint32_t k = m.triangle_of[f];
  const auto& tri = mesh.triangles[k];
  double w[3] = {0, 0, 0};
  for (int i = 0; i < s.n; ++i)
    for (int j = 0; j < 3; ++j)
      if (m.vertex_of[s.v[i]] == tri[j]) w[j] += s.w[i];
  const double sum = w[0] + w[1] + w[2];
  return world_hit(mesh, {k, w[1] / sum, w[2] / sum}, frame.placement, frame.surface);
}

Support support_of(const GeodesicMesh& g, const MeshPoint& p, FaceIndex* face,
                   Barycentric* location, const char* what) {
  if (!g.holds(p.triangle))
    throw GeodesicError(
        std::string(what) + " is on triangle " + std::to_string(p.triangle) +
        (p.triangle >= 0 && static_cast<std::size_t>(p.triangle) < g.mesh().triangle_count()
             ? ", which the geodesic mesh left out (degenerate or non-manifold)"
             : ", which the mesh does not have"));
  const GeodesicMesh::Impl& m = g.impl();
  *face = FaceIndex(m.face_of[static_cast<std::size_t>(p.triangle)]);
  const auto& tri = g.mesh().triangles[static_cast<std::size_t>(p.triangle)];
  const double ours[3] = {1 - p.b1 - p.b2, p.b1, p.b2};
  const auto fv = m.face_vertices(*face);
  Support s;
  for (int i = 0; i < 3; ++i) {
    double w = 0;
    for (int j = 0; j < 3; ++j)
      if (m.vertex_of[fv[i]] == tri[j]) w = ours[j];
    (*location)[i] = w;
    s.add(fv[i], w);
  }
  return s;
}

/// One leg: the path's supports from `from` to `to`, and CGAL's length in the mesh's frame.
std::vector<Support> leg(const GeodesicMesh& g, const MeshPoint& from, const MeshPoint& to,
                         std::size_t leg_index) {
  const std::string where = leg_index == 0 ? "" : " (leg " + std::to_string(leg_index + 1) + ")";
  FaceIndex f_from, f_to;
  Barycentric b_from, b_to;
  support_of(g, from, &f_from, &b_from, ("the start point" + where).c_str());
  support_of(g, to, &f_to, &b_to, ("the end point" + where).c_str());
  // CGAL 5.5.1 roots a source lying on an edge of its face wrongly (distances come out too
  // short and the path bends at the source; a query there is fine), so the wavefront starts
  // at whichever end is inside its face; when neither is, at `from` moved 1e-10
  // (barycentric) into its face. The path still starts and ends at the exact points.
  const auto inside = [](const Barycentric& b) { return b[0] > 0 && b[1] > 0 && b[2] > 0; };
  const bool swap = !inside(b_from) && inside(b_to);
  if (swap) {
    std::swap(f_from, f_to);
    std::swap(b_from, b_to);
  } else if (!inside(b_from)) {
    constexpr double eps = 1e-10;
    for (auto& x : b_from)
      x = (1 - eps) * x + eps / 3;
  }
  ShortestPath sp(g.impl().cgal);
  sp.add_source_point(f_from, b_from);
  SupportVisitor visitor{g.impl().cgal, g.impl(), {}};
  const auto result = sp.shortest_path_sequence_to_source_points(f_to, b_to, visitor);
  if (result.first < 0 || visitor.points.empty())
    throw GeodesicError("no path" + where + ": triangles " + std::to_string(from.triangle) +
                        " and " + std::to_string(to.triangle) +
                        " are on different connected parts of the mesh (faces left out are "
                        "cuts too)");
  // The visitor walks from the query back to the source.
  if (!swap) std::reverse(visitor.points.begin(), visitor.points.end());
  return visitor.points;
}

}  // namespace

namespace {

/// The bound path through `stops`, leg i's supports (from stops[i] to stops[i + 1]) given by
/// `leg_supports(i)`.
template <class LegSupports>
GeodesicPath assemble(const GeodesicMesh& mesh, std::span<const MeshPoint> stops,
                      const PathFrame& frame, LegSupports&& leg_supports) {
  if (stops.size() < 2) throw GeodesicError("a path needs at least two points");
  const GeodesicMesh::Impl& m = mesh.impl();
  GeodesicPath out;
  FaceIndex f0;
  Barycentric b0;
  const Support first = support_of(mesh, stops[0], &f0, &b0, "the start point");
  out.path.points.push_back(bind(mesh, first, f0, frame));
  Support previous = first;
  for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
    const std::vector<Support> points = leg_supports(i);
    // points[0] is stops[i], already recorded (as the previous leg's end).
    for (std::size_t j = 1; j < points.size(); ++j) {
      Support here = points[j];
      FaceIndex f = common_face(m, previous, here);
      if (f == CgalMesh::null_face()) {  // a point a rounding error off an edge or vertex
        here = here.pruned(1e-9);
        f = common_face(m, previous.pruned(1e-9), here);
      }
      if (f == CgalMesh::null_face())
        throw GeodesicError("internal error: consecutive path points share no triangle");
      out.path.points.push_back(bind(mesh, points[j], f, frame));
      previous = points[j];
    }
    // The stop itself, bound to its own triangle when the walk arrived through another one.
    const MeshPoint& stop = stops[i + 1];
    SurfaceHit& last = out.path.points.back();
    if (last.triangle != stop.triangle) {
      FaceIndex fs;
      Barycentric bs;
      const Support s = support_of(mesh, stop, &fs, &bs, "a stop");
      out.path.points.push_back(bind(mesh, s, fs, frame));
      previous = s;
    }
  }
  out.length = out.path.length();
  return out;
}

}  // namespace

GeodesicPath shortest_path(const GeodesicMesh& mesh, std::span<const MeshPoint> stops,
                           const PathFrame& frame) {
  return assemble(mesh, stops, frame,
                  [&](std::size_t i) { return leg(mesh, stops[i], stops[i + 1], i); });
}

struct SourceTree::Impl {
  const GeodesicMesh* mesh;
  MeshPoint source;
  std::unique_ptr<ShortestPath> tree;
};

SourceTree::SourceTree(const GeodesicMesh& mesh, const MeshPoint& source)
    : impl_(std::make_unique<Impl>()) {
  impl_->mesh = &mesh;
  impl_->source = source;
  FaceIndex f;
  Barycentric b;
  support_of(mesh, source, &f, &b, "the fixed point");
  // As in leg(): a source on an edge of its face is rooted 1e-10 (barycentric) inside it.
  if (!(b[0] > 0 && b[1] > 0 && b[2] > 0)) {
    constexpr double eps = 1e-10;
    for (auto& x : b)
      x = (1 - eps) * x + eps / 3;
  }
  impl_->tree = std::make_unique<ShortestPath>(mesh.impl().cgal);
  impl_->tree->add_source_point(f, b);
  impl_->tree->build_sequence_tree();
}

SourceTree::~SourceTree() = default;

GeodesicPath SourceTree::path(const MeshPoint& other, bool other_first,
                              const PathFrame& frame) const {
  const GeodesicMesh& mesh = *impl_->mesh;
  FaceIndex f;
  Barycentric b;
  support_of(mesh, other, &f, &b, "the moving point");
  SupportVisitor visitor{mesh.impl().cgal, mesh.impl(), {}};
  const auto result = impl_->tree->shortest_path_sequence_to_source_points(f, b, visitor);
  if (result.first < 0 || visitor.points.empty())
    throw GeodesicError("no path: the two points are on different connected parts of the mesh");
  // The walk goes from `other` back to the source.
  if (!other_first) std::reverse(visitor.points.begin(), visitor.points.end());
  const MeshPoint stops[2] = {other_first ? other : impl_->source,
                              other_first ? impl_->source : other};
  return assemble(mesh, std::span<const MeshPoint>(stops, 2), frame,
                  [&](std::size_t) { return visitor.points; });
}

GeodesicPath shortest_path(const GeodesicMesh& mesh, const MeshPoint& from, const MeshPoint& to,
                           const PathFrame& frame) {
  const MeshPoint stops[2] = {from, to};
  return shortest_path(mesh, std::span<const MeshPoint>(stops, 2), frame);
}

}  // namespace sketch::geodesic
