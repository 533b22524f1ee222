// SPDX-License-Identifier: BSD-3-Clause
// cut_region()'s second half: which side the seed (or the smaller area) picks, the region's
// measures, and the cut mesh with its inside flags and source triangles.
#include "annotations/region_cutter.h"

namespace sketch::region_detail {

std::uint32_t Cutter::seed_root(const SurfaceHit& seed) {
  if (seed.surface != surface_ || seed.triangle < 0 ||
      static_cast<std::size_t>(seed.triangle) >= mesh().triangle_count())
    throw RegionError("The region's seed is not on the curve's mesh.");
  const auto tri = static_cast<std::uint32_t>(seed.triangle);
  const std::uint32_t l = label_[tri];
  std::uint32_t element = kNone;
  if (l & kTouched) {
    const Touched& T = touched_[l & ~kTouched];
    const auto& p = T.split.points;
    const auto inside = [&](const std::vector<std::uint32_t>& ring) {
      bool in = false;
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const SplitPoint &a = p[ring[i]], &b = p[ring[j]];
        if ((a.y > seed.b2) != (b.y > seed.b2) &&
            seed.b1 < (b.x - a.x) * (seed.b2 - a.y) / (b.y - a.y) + a.x)
          in = !in;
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
        "The curve does not separate the surface: it crosses itself or runs around a handle.");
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
    const std::uint32_t l = label_[t];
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
        cut.triangles.push_back({T.split.points[piece[0]].point, T.split.points[piece[1]].point,
                                 T.split.points[piece[2]].point});
        cut.inside.push_back(in);
        cut.source_triangle.push_back(t);
      }
    }
  }
}

}  // namespace sketch::region_detail
