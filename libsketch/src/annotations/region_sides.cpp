// SPDX-License-Identifier: BSD-3-Clause
// cut_region()'s second half: which face lies across an edge on a scan that is not a clean
// manifold; which side the seed (or the smaller area) picks, the region's measures, and the
// cut mesh with its inside flags and source triangles.
//
// A doubled face (the same three vertices as another triangle, either winding) counts as its
// lowest-numbered copy: on the same side, split the same way, its area counted once. At an
// edge of three or more distinct faces that the curve crosses, the two faces it goes through
// are joined there and the others (a fin, another sheet) are left apart from them, so the
// sides cannot leak round the cut; at one it does not cross, all its faces are left apart.
#include <cstdio>

#include "annotations/region_cutter.h"

namespace sketch::region_detail {

void Cutter::note_copy(std::uint32_t a, std::uint32_t b) const {
  if (a == b) return;
  if (a < b) std::swap(a, b);
  const auto [it, fresh] = copy_of_.try_emplace(a, b);
  if (fresh || it->second == b) return;
  // Both are lower copies of `a`: keep the lower, and link the other below it (every chain
  // ends at the lowest copy).
  const std::uint32_t before = it->second;
  if (b < before) it->second = b;
  note_copy(before, b);
}

std::uint32_t Cutter::canonical_of_copy(std::uint32_t tri) const {
  for (auto it = copy_of_.find(tri); it != copy_of_.end(); it = copy_of_.find(tri))
    tri = it->second;
  return tri;
}

std::uint32_t Cutter::canonical(std::uint32_t tri) const {
  if (!triangle_usable(mesh(), tri) || tri >= adjacency_->triangle_count()) return tri;
  // Every copy holds edge 0: it is the neighbour there (only two triangles on that edge) or one
  // of the others on it.
  std::uint32_t best = tri;
  if (const std::uint32_t n = adjacency_->neighbour(tri, 0); n != kNone) {
    if (apex(n, adjacency_->neighbour_edge(tri, 0)) == apex(tri, 0)) {
      note_copy(n, tri);
      best = std::min(best, n);
    }
    return best;
  }
  for (const auto& side : open_edges_.others(mesh(), *adjacency_, tri, 0))
    if (apex(side.triangle, side.edge) == apex(tri, 0)) {
      note_copy(side.triangle, tri);
      best = std::min(best, side.triangle);
    }
  return best;
}

void Cutter::pages(std::uint32_t tri, int edge, std::vector<Across>& out) const {
  out.clear();
  const std::uint32_t own = apex(tri, edge);
  if (const std::uint32_t n = adjacency_->neighbour(tri, edge); n != kNone) {
    const int ne = adjacency_->neighbour_edge(tri, edge);
    if (apex(n, ne) == own)
      note_copy(n, tri);  // the edge holds `tri` and its copy only: a border
    else
      out.push_back({n, ne});
    return;
  }
  for (const auto& side : open_edges_.others(mesh(), *adjacency_, tri, edge)) {
    const std::uint32_t x = apex(side.triangle, side.edge);
    if (x == own) {
      note_copy(side.triangle, tri);
      continue;
    }
    const auto same = std::find_if(out.begin(), out.end(),
                                   [&](const Across& o) { return apex(o.tri, o.edge) == x; });
    if (same == out.end()) {
      out.push_back({side.triangle, side.edge});
    } else {
      note_copy(side.triangle, same->tri);
      if (side.triangle < same->tri) *same = {side.triangle, side.edge};
    }
  }
}

Across Cutter::across(std::uint32_t tri, int edge) const {
  if (const std::uint32_t n = adjacency_->neighbour(tri, edge); n != kNone) {
    const int ne = adjacency_->neighbour_edge(tri, edge);
    // A copy of `tri` is on its other edges too: each of them then has the copy as its
    // neighbour or has none. Only then are the corners compared (the usual case reads no
    // more than the adjacency).
    for (int e = 1; e < 3; ++e)
      if (const std::uint32_t m = adjacency_->neighbour(tri, (edge + e) % 3); m != kNone && m != n)
        return {n, ne};
    if (apex(n, ne) != apex(tri, edge)) return {n, ne};
    note_copy(n, tri);  // the edge holds `tri` and its copy only: a border
    return {};
  }
  pages(tri, edge, scratch_);
  if (scratch_.size() <= 1) return scratch_.empty() ? Across{} : scratch_[0];
  const auto& v = mesh().triangles[tri];
  const std::uint32_t a = v[static_cast<std::size_t>(edge)], b = v[(edge + 1) % 3];
  if (const auto it = pairs_.find(edge_key(a, b)); it != pairs_.end()) {
    const auto& [p, q] = it->second;
    if (p == tri || q == tri) {
      const std::uint32_t other = p == tri ? q : p;
      return {other, edge_with(other, a, b)};
    }
  }
  if (apart_faces_ == 0) {
    apart_faces_ = static_cast<std::uint32_t>(scratch_.size() + 1);
    apart_at_ = (world_vertex(a) + world_vertex(b)) * 0.5;
  }
  return {};
}

void Cutter::fan_all(std::uint32_t vertex, std::uint32_t start,
                     std::vector<std::uint32_t>& out) const {
  out.assign(1, start);
  std::vector<Across> p;
  for (std::size_t next = 0; next < out.size() && out.size() < 4096; ++next) {
    const std::uint32_t t = out[next];
    const int c = corner(t, vertex);
    if (c < 0) continue;
    for (int e : {c, (c + 2) % 3}) {
      pages(t, e, p);
      for (const Across& o : p)
        if (std::find(out.begin(), out.end(), o.tri) == out.end()) out.push_back(o.tri);
    }
  }
}

std::string Cutter::where_node(std::uint32_t node) const {
  return point_name(node_index_[node]);
}

void Cutter::pair_pages(const std::unordered_map<std::uint64_t, std::vector<std::uint32_t>>& used) {
  for (const auto& [key, tris] : used) {
    EdgeEntry& e = edges_.at(key);
    if (tris.size() == 2) {
      pairs_[key] = {tris[0], tris[1]};
      e.tris = {tris[0], tris[1]};
      continue;
    }
    if (tris.size() < 2) continue;  // touched from one face only: the others stay apart
    std::vector<std::uint32_t> on(e.nodes);
    std::sort(on.begin(), on.end(),
              [&](std::uint32_t x, std::uint32_t y) { return node_index_[x] < node_index_[y]; });
    std::string where = where_node(on[0]);
    if (on.size() > 1)
      where = "points " + std::to_string(node_index_[on[0]] + 1) + " and " +
              std::to_string(node_index_[on[1]] + 1);
    throw RegionError("The curve crosses an edge shared by " + std::to_string(e.faces) +
                      " triangles (a non-manifold edge of the mesh) at its " + where + " through " +
                      std::to_string(tris.size()) +
                      " of those triangles: which side of the curve each lies on is not defined.");
  }
}

std::string Cutter::nonmanifold_note() const {
  if (apart_faces_ == 0) return "";
  char at[96];
  std::snprintf(at, sizeof at, "(%.6g, %.6g, %.6g)", apart_at_.x, apart_at_.y, apart_at_.z);
  return " The mesh has edges shared by three or more triangles (" + std::to_string(apart_faces_) +
         " at " + at + ") where the region is not continued, which may also cut the surface apart.";
}

std::uint32_t Cutter::seed_root(const SurfaceHit& seed) {
  if (seed.surface != surface_ || seed.triangle < 0 ||
      static_cast<std::size_t>(seed.triangle) >= mesh().triangle_count())
    throw RegionError("The region's seed is not on the curve's mesh.");
  // On a doubled face: the same point on the copy the cutter works on.
  const auto own = static_cast<std::uint32_t>(seed.triangle);
  const std::uint32_t tri = canonical(own);
  std::array<double, 3> w{1 - seed.b1 - seed.b2, seed.b1, seed.b2};
  if (tri != own) {
    const auto& v = mesh().triangles[tri];
    const auto& o = mesh().triangles[own];
    const std::array<double, 3> in_own = w;
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t d = 0; d < 3; ++d)
        if (v[c] == o[d]) w[c] = in_own[d];
  }
  const double b1 = w[1], b2 = w[2];
  const std::uint32_t l = label_[tri];
  std::uint32_t element = kNone;
  if (l & kTouched) {
    const Touched& T = touched_[l & ~kTouched];
    const auto& p = T.split.points;
    const auto inside = [&](const std::vector<std::uint32_t>& ring) {
      bool in = false;
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const SplitPoint &a = p[ring[i]], &b = p[ring[j]];
        if ((a.y > b2) != (b.y > b2) && b1 < (b.x - a.x) * (b2 - a.y) / (b.y - a.y) + a.x) in = !in;
      }
      return in;
    };
    for (std::uint32_t f = 0; f < T.split.faces.size() && element == kNone; ++f) {
      const SplitFace& face = T.split.faces[f];
      if (inside(face.ring) && (face.hole.empty() || !inside(face.hole)))
        element = T.first_face + f;
    }
  } else if (l != 0) {
    element = static_cast<std::uint32_t>(split_faces_ + l - 1);
  }
  const std::uint32_t root = element == kNone ? kNone : sets_->find(element);
  if (root == kNone || (root != inside_ && root != other_))
    throw RegionError("The region's seed is on neither side of the curve.");
  return root;
}

Region Cutter::measure(const RegionSide& side) {
  UnionFind& sets = *sets_;
  // The curve's two sides: every segment has one face on each (or one only, along the border).
  std::vector<std::uint32_t> roots;
  bool separates = true;
  for (const Segment& s : segments_) {
    std::array<std::uint32_t, 2> faces{kNone, kNone};
    if (s.along) {
      for (std::size_t j = 0; j < 2; ++j) {
        const std::uint32_t t = s.entry->tris[j];
        if (t == kNone) continue;
        const int e = edge_with(t, s.entry->a, s.entry->b);
        const auto& ef = touched_[label_[t] & ~kTouched].edge_faces[static_cast<std::size_t>(e)];
        faces[j] = ef[s.piece];
      }
    } else {
      faces = touched_[s.touched].split.segment_faces[s.index];
      faces[0] += touched_[s.touched].first_face;
      faces[1] += touched_[s.touched].first_face;
    }
    std::array<std::uint32_t, 2> r{kNone, kNone};
    for (std::size_t j = 0; j < 2; ++j)
      if (faces[j] != kNone) {
        r[j] = sets.find(faces[j]);
        if (std::find(roots.begin(), roots.end(), r[j]) == roots.end()) roots.push_back(r[j]);
      }
    if (r[0] != kNone && r[0] == r[1]) separates = false;
  }
  if (!separates || roots.size() != 2)
    throw RegionError(
        "The curve does not separate the surface: it crosses itself or runs around a handle." +
        nonmanifold_note());
  std::vector<double> area(sets.size(), 0);
  for (std::uint32_t e = 0; e < sets.size(); ++e)
    area[sets.find(e)] += element_area_[e];
  inside_ = roots[0];
  other_ = roots[1];
  if (side.seed) {
    if (seed_root(*side.seed) != inside_) std::swap(inside_, other_);
  } else if (area[other_] < area[inside_]) {
    std::swap(inside_, other_);
  }
  Region region;
  region.surface = surface_;
  region.area = area[inside_];
  region.complement_area = area[other_];
  for (std::size_t i = 0; i < curve_.size(); ++i)
    region.perimeter +=
        length(nodes_[curve_[(i + 1) % curve_.size()]].world - nodes_[curve_[i]].world);
  // Triangles wholly inside, and the split ones.
  const std::size_t regions = sets.size() - split_faces_;
  std::vector<std::uint8_t> region_inside(regions);
  for (std::size_t r = 0; r < regions; ++r)
    region_inside[r] = sets.find(static_cast<std::uint32_t>(split_faces_ + r)) == inside_;
  for (std::uint32_t t = 0; t < label_.size(); ++t) {
    const std::uint32_t l = label_[t];
    if (l == 0) continue;
    if (!(l & kTouched)) {
      if (region_inside[l - 1]) region.inside_triangles.push_back(t);
      continue;
    }
    const Touched& T = touched_[l & ~kTouched];
    bool in = false, out = false;
    for (std::uint32_t f = 0; f < T.split.faces.size(); ++f)
      (sets.find(T.first_face + f) == inside_ ? in : out) = true;
    if (in && !out) region.inside_triangles.push_back(t);
    if (in && out) region.split_triangles.push_back(t);
  }
  // Doubled faces go with the copy they stand for.
  const std::size_t inside_count = region.inside_triangles.size();
  const std::size_t split_count = region.split_triangles.size();
  const auto in = [](const std::vector<std::uint32_t>& list, std::size_t count, std::uint32_t t) {
    return std::binary_search(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(count), t);
  };
  for (const auto& [copy, lower] : copy_of_) {
    const std::uint32_t c = canonical_of_copy(copy);
    if (in(region.inside_triangles, inside_count, c))
      region.inside_triangles.push_back(copy);
    else if (in(region.split_triangles, split_count, c))
      region.split_triangles.push_back(copy);
  }
  std::sort(region.inside_triangles.begin(), region.inside_triangles.end());
  std::sort(region.split_triangles.begin(), region.split_triangles.end());
  return region;
}

void Cutter::build_cut(CutMesh& cut) {
  UnionFind& sets = *sets_;
  const std::size_t nv = mesh().positions.size();
  cut.points.resize(nv + nodes_.size() - vertex_nodes_.size());
  for (std::uint32_t i = 0; i < nv; ++i)
    cut.points[i] = world_vertex(i);
  for (const Node& n : nodes_)
    if (n.kind != Kind::vertex) cut.points[n.point] = n.world;
  const std::size_t regions = sets.size() - split_faces_;
  std::vector<std::uint8_t> region_inside(regions);
  for (std::size_t r = 0; r < regions; ++r)
    region_inside[r] = sets.find(static_cast<std::uint32_t>(split_faces_ + r)) == inside_;
  const std::size_t nt = mesh().triangle_count();
  cut.triangles.reserve(nt + 2 * split_faces_);
  cut.inside.reserve(nt + 2 * split_faces_);
  cut.source_triangle.reserve(nt + 2 * split_faces_);
  std::vector<std::array<std::uint32_t, 3>> pieces;
  for (std::uint32_t t = 0; t < nt; ++t) {
    // A doubled face is cut as the copy it stands for, in its own winding.
    std::uint32_t from = t;
    bool flip = false;
    if (label_[t] == 0 && !copy_of_.empty() && copy_of_.count(t)) {
      from = canonical_of_copy(t);
      const auto &own = mesh().triangles[t], &as = mesh().triangles[from];
      const int c = corner(from, own[0]);
      flip = as[static_cast<std::size_t>(c + 1) % 3] != own[1];
    }
    const std::uint32_t l = label_[from];
    if (!(l & kTouched)) {
      // Flooded triangles were reached across edges, so they are usable.
      if (l == 0 && !triangle_usable(mesh(), t)) continue;
      cut.triangles.push_back(mesh().triangles[t]);
      cut.inside.push_back(l != 0 && region_inside[l - 1]);
      cut.source_triangle.push_back(t);
      continue;
    }
    const Touched& T = touched_[l & ~kTouched];
    for (std::uint32_t f = 0; f < T.split.faces.size(); ++f) {
      pieces.clear();
      region_detail::triangulate_face(T.split, T.split.faces[f], pieces);
      const bool in = sets.find(T.first_face + f) == inside_;
      for (const auto& piece : pieces) {
        const std::uint32_t p0 = T.split.points[piece[0]].point,
                            p1 = T.split.points[piece[1]].point,
                            p2 = T.split.points[piece[2]].point;
        cut.triangles.push_back(flip ? std::array{p0, p2, p1} : std::array{p0, p1, p2});
        cut.inside.push_back(in);
        cut.source_triangle.push_back(t);
      }
    }
  }
}

}  // namespace sketch::region_detail
