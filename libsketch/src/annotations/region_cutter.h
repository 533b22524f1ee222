// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: the Cutter behind cut_region(). Reading the curve, placing its
// segments, splitting and connecting are in region.cpp; which face lies across an edge
// (doubled faces and edges shared by three or more triangles), choosing and measuring the
// side and building the cut mesh in region_sides.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "annotations/region_split.h"
#include "annotations/surface_path_walk.h"
#include "sketch/annotations/region.h"

namespace sketch::region_detail {

constexpr std::uint32_t kNone = 0xffffffffu;
static_assert(kNone == MeshAdjacency::kNoTriangle);
/// In a triangle's label: the triangle is touched by the curve (low bits: which one).
constexpr std::uint32_t kTouched = 0x80000000u;
/// A barycentric this close to 0 puts a point on the edge (or vertex): the walk's tolerance
/// (surface_path.cpp), which may leave such a point from a triangle across that edge.
constexpr double kOnEdge = 1e-9;
/// Below -kOutside: not on its triangle. Ray hits carry float barycentrics (b1 + b2 = 1 + 2e-8).
constexpr double kOutside = 1e-6;
/// Two curve points this close (edge parameter or barycentrics) are one point.
constexpr double kSamePoint = 1e-12;

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

inline std::string point_name(std::size_t i) {
  return "point " + std::to_string(i + 1);
}

enum class Kind : std::uint8_t { vertex, edge, face };

/// A point of the curve, by where it lies on the mesh.
struct Node {
  Kind kind = Kind::face;
  std::uint32_t tri = 0;       ///< a triangle holding it (its binding)
  int edge = -1;               ///< Kind::edge: the edge of `tri` it lies on
  std::uint32_t a = 0, b = 0;  ///< vertex: a; edge: its end vertices, a < b
  double t = 0;                ///< edge: from a (0) to b (1)
  double b1 = 0, b2 = 0;       ///< face: barycentrics in tri
  std::uint32_t point = 0;     ///< id in the cut mesh's points
  Vec3d world;
};

/// A mesh edge the curve meets: its points on it, and the pieces between them it runs along.
struct EdgeEntry {
  std::uint32_t a = 0, b = 0;
  std::vector<std::uint32_t> nodes;   ///< by t
  std::vector<std::uint8_t> barrier;  ///< per piece (nodes.size() + 1)
  std::array<std::uint32_t, 2> tris{kNone, kNone};
  /// Distinct faces holding the edge (a doubled face counted once): more than 2 on a
  /// non-manifold edge, whose tris are then the two the curve goes through.
  std::uint32_t faces = 2;
};

/// A triangle across an edge, and the edge of it that is the same mesh edge.
struct Across {
  std::uint32_t tri = kNone;
  int edge = -1;
};

struct Touched {
  std::uint32_t tri = 0;
  std::vector<std::array<std::uint32_t, 2>> segments;  ///< curve nodes
  TriangleSplit split;
  std::uint32_t first_face = 0;
  std::array<std::vector<std::uint32_t>, 3> edge_faces;  ///< per edge, per piece from a to b
  std::array<const EdgeEntry*, 3> entries{};
};

/// Where a curve segment lies, to find its two sides.
struct Segment {
  bool along = false;
  std::uint32_t touched = 0, index = 0;  ///< inside a triangle: which one, which segment
  const EdgeEntry* entry = nullptr;      ///< along an edge: which one, which piece
  std::uint32_t piece = 0;
};

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i)
      parent_[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t add() {
    parent_.push_back(static_cast<std::uint32_t>(parent_.size()));
    return parent_.back();
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  std::size_t size() const { return parent_.size(); }

 private:
  std::vector<std::uint32_t> parent_;
};

class Cutter {
 public:
  Cutter(const Scene& scene, const SurfacePath& path) : scene_(scene) { read_path(path); }

  Region run(const RegionSide& side, RegionDetail detail) {
    place_segments();
    split_touched();
    connect();
    Region region = measure(side);
    if (detail == RegionDetail::cut_mesh) build_cut(region.cut);
    return region;
  }

 private:
  const TriangleMesh& mesh() const { return *mesh_; }
  /// The corner of `tri` off its edge `edge`.
  std::uint32_t apex(std::uint32_t tri, int edge) const {
    return mesh().triangles[tri][static_cast<std::size_t>(edge + 2) % 3];
  }
  Vec3d world_vertex(std::uint32_t v) const {
    return placement_.apply_point(Vec3d(mesh().positions[v]));
  }
  int corner(std::uint32_t tri, std::uint32_t v) const {
    const auto& t = mesh().triangles[tri];
    return t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1;
  }
  /// The edge of `tri` from u to w or from w to u, or -1.
  int edge_with(std::uint32_t tri, std::uint32_t u, std::uint32_t w) const {
    const auto& t = mesh().triangles[tri];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t p = t[static_cast<std::size_t>(e)], q = t[(e + 1) % 3];
      if ((p == u && q == w) || (p == w && q == u)) return e;
    }
    return -1;
  }

  void read_path(const SurfacePath& path);
  // region_sides.cpp: a doubled face (the same three vertices as another triangle, either
  // winding) stands for the lowest-numbered of its copies, its canonical triangle; the cutter
  // works on canonical triangles only.
  std::uint32_t canonical(std::uint32_t tri) const;
  /// The canonical triangle a copy stands for (itself when it is no known copy).
  std::uint32_t canonical_of_copy(std::uint32_t tri) const;
  void note_copy(std::uint32_t a, std::uint32_t b) const;
  /// The distinct faces across edge `edge` of canonical `tri` (canonical, copies of `tri`
  /// left out): none on a border, one on a manifold edge, more on a non-manifold one.
  void pages(std::uint32_t tri, int edge, std::vector<Across>& out) const;
  /// The face across, as the cutter joins them: the one face across, or at a non-manifold
  /// edge the other of the two the curve goes through there (none if it does not).
  Across across(std::uint32_t tri, int edge) const;
  /// The triangles around a vertex reachable across every edge at it, non-manifold ones too.
  void fan_all(std::uint32_t vertex, std::uint32_t start, std::vector<std::uint32_t>& out) const;
  /// Pairs the two faces the curve goes through at each non-manifold edge it crosses.
  /// `used`: per non-manifold edge the curve meets, the triangles of its segments there.
  void pair_pages(const std::unordered_map<std::uint64_t, std::vector<std::uint32_t>>& used);
  std::string where_node(std::uint32_t node) const;
  std::string nonmanifold_note() const;
  Node classify(const SurfaceHit& hit, std::size_t index) const;
  std::uint32_t intern(Node node);
  void fan(std::uint32_t vertex, std::uint32_t start, std::vector<std::uint32_t>& out) const;
  void holders(const Node& node, std::vector<std::uint32_t>& out) const;
  bool shared_edge(const Node& a, const Node& b, std::uint32_t& tri, int& edge) const;
  std::uint32_t touch(std::uint32_t tri);
  void place_segments();
  void split_touched();
  void connect();
  std::uint32_t face_at(std::uint32_t tri, int edge, std::uint32_t piece) const;
  double whole_area(std::uint32_t tri) const;
  std::uint32_t seed_root(const SurfaceHit& seed);
  Region measure(const RegionSide& side);
  void build_cut(CutMesh& cut);

  const Scene& scene_;
  int surface_ = -1;
  const TriangleMesh* mesh_ = nullptr;
  AffineTransform placement_;
  std::array<Vec3d, 3> area_map_;  ///< local edge cross product -> world (cofactor matrix)
  const MeshAdjacency* adjacency_ = nullptr;
  mutable path_walk::OpenEdges open_edges_;
  mutable std::unordered_map<std::uint32_t, std::uint32_t> copy_of_;  ///< copy -> lower copy
  mutable std::vector<Across> scratch_;
  /// Per non-manifold edge the curve crosses: the two faces it goes through.
  std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>> pairs_;
  /// The first non-manifold edge met whose faces were left apart: its faces and a point on it.
  mutable std::uint32_t apart_faces_ = 0;
  mutable Vec3d apart_at_;
  std::vector<std::size_t> node_index_;  ///< per node: the first path point that is it
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> curve_;      ///< node ids, the closing segment implied
  std::vector<std::size_t> curve_index_;  ///< the path point of each
  std::unordered_map<std::uint32_t, std::uint32_t> vertex_nodes_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edge_nodes_, face_nodes_;
  std::unordered_map<std::uint64_t, EdgeEntry> edges_;
  std::vector<Touched> touched_;
  std::unordered_map<std::uint32_t, std::uint32_t> touched_of_;
  std::vector<Segment> segments_;
  // Faces: the split faces (touched triangles' pieces), then the regions of untouched
  // triangles flooded between them, as union-find elements.
  std::vector<std::uint32_t> face_touched_;
  std::vector<double> element_area_;
  std::vector<std::uint32_t> label_;  ///< per triangle: 0, region + 1, or kTouched | touched
  std::optional<UnionFind> sets_;
  std::size_t split_faces_ = 0;
  std::uint32_t inside_ = kNone, other_ = kNone;
};

}  // namespace sketch::region_detail
