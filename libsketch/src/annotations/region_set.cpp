// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/annotations/region_set.h"

#include <algorithm>
#include <limits>
#include <string>
#include <unordered_map>

namespace sketch {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Per mesh triangle: the first face of it in `cut` and how many there are, or kNone when the
/// cut leaves it out.
struct FacesOf {
  std::vector<std::uint32_t> first, count;
};

FacesOf faces_of(const CutMesh& cut, std::size_t triangles) {
  FacesOf f{std::vector<std::uint32_t>(triangles, kNone), std::vector<std::uint32_t>(triangles, 0)};
  for (std::size_t k = 0; k < cut.triangles.size(); ++k) {
    const std::uint32_t t = cut.source_triangle[k];
    if (f.first[t] == kNone) f.first[t] = static_cast<std::uint32_t>(k);
    ++f.count[t];
  }
  return f;
}

}  // namespace

RegionSetCut combine_regions(const Scene& scene, std::span<const LabelledRegion> regions) {
  RegionSetCut out;
  if (regions.empty()) return out;
  const int surface = regions.front().region->surface;
  for (const LabelledRegion& r : regions)
    if (r.region->surface != surface)
      throw RegionError("annotations " + std::to_string(regions.front().id) + " and " +
                        std::to_string(r.id) +
                        " bound regions on different meshes: export one mesh's regions at a time");
  const TriangleMesh& mesh = scene.mesh(surface);
  const std::size_t vertices = mesh.positions.size(), triangles = mesh.triangle_count();

  // Which region changed each triangle (kNone: none), and where each region's own points go.
  std::vector<FacesOf> faces;
  std::vector<std::uint32_t> changed_by(triangles, kNone);
  std::vector<std::uint32_t> point_offset;
  out.cut.points.assign(
      regions.front().region->cut.points.begin(),
      regions.front().region->cut.points.begin() + static_cast<std::ptrdiff_t>(vertices));
  for (std::uint32_t k = 0; k < regions.size(); ++k) {
    const CutMesh& cut = regions[k].region->cut;
    faces.push_back(faces_of(cut, triangles));
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::uint32_t first = faces[k].first[t];
      if (first == kNone) continue;
      const bool as_is = faces[k].count[t] == 1 && cut.triangles[first] == mesh.triangles[t];
      if (as_is) continue;
      if (changed_by[t] != kNone)
        throw RegionError("the curves of annotations " + std::to_string(regions[changed_by[t]].id) +
                          " and " + std::to_string(regions[k].id) + " both cut triangle " +
                          std::to_string(t) + ": export their regions one at a time (--id)");
      changed_by[t] = k;
    }
    point_offset.push_back(static_cast<std::uint32_t>(out.cut.points.size()));
    out.cut.points.insert(out.cut.points.end(),
                          cut.points.begin() + static_cast<std::ptrdiff_t>(vertices),
                          cut.points.end());
  }

  // Per triangle, the regions holding it whole; the innermost of those (and the one that split
  // it, for its inside pieces) labels each face.
  const auto holds_whole = [&](std::uint32_t k, std::uint32_t t) {
    const std::vector<std::uint32_t>& in = regions[k].region->inside_triangles;
    return std::binary_search(in.begin(), in.end(), t);
  };
  const auto label = [&](std::uint32_t t, std::uint32_t splitter, bool inside_splitter) {
    std::int32_t id = 0;
    double smallest = std::numeric_limits<double>::infinity();
    for (std::uint32_t k = 0; k < regions.size(); ++k) {
      const bool holds = k == splitter ? inside_splitter : holds_whole(k, t);
      if (holds && regions[k].region->area < smallest) {
        smallest = regions[k].region->area;
        id = regions[k].id;
      }
    }
    return id;
  };
  const auto add = [&](const std::array<std::uint32_t, 3>& tri, std::uint32_t source,
                       std::int32_t id) {
    out.cut.triangles.push_back(tri);
    out.cut.source_triangle.push_back(source);
    out.cut.inside.push_back(id != 0 ? 1 : 0);
    out.region.push_back(id);
  };
  for (std::uint32_t t = 0; t < triangles; ++t) {
    const std::uint32_t k = changed_by[t];
    if (k == kNone) {
      if (faces.front().first[t] == kNone) continue;  // left out (not usable)
      add(mesh.triangles[t], t, label(t, kNone, false));
      continue;
    }
    const CutMesh& cut = regions[k].region->cut;
    for (std::uint32_t f = faces[k].first[t], n = 0; n < faces[k].count[t]; ++f, ++n) {
      std::array<std::uint32_t, 3> tri = cut.triangles[f];
      for (std::uint32_t& v : tri)
        if (v >= vertices) v = point_offset[k] + (v - static_cast<std::uint32_t>(vertices));
      add(tri, t, label(t, k, cut.inside[f] != 0));
    }
  }
  return out;
}

}  // namespace sketch
