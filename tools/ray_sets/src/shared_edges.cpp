// SPDX-License-Identifier: GPL-3.0-or-later
#include "ray_sets/shared_edges.h"

#include <algorithm>

namespace sketch::rays {

std::vector<SharedEdge> shared_edges(const TriangleMesh& mesh) {
  struct HalfEdge {
    std::uint32_t a, b, tri;
  };
  std::vector<HalfEdge> all;
  all.reserve(mesh.triangle_count() * 3);
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    const auto& t = mesh.triangles[k];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      all.push_back({std::min(a, b), std::max(a, b), k});
    }
  }
  std::sort(all.begin(), all.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.tri < y.tri);
  });
  std::vector<SharedEdge> edges;
  for (std::size_t i = 0; i + 1 < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].a == all[i].a && all[j].b == all[i].b)
      ++j;
    if (j - i >= 2)
      edges.push_back(
          {all[i].a, all[i].b, {all[i].tri, all[i + 1].tri}, static_cast<std::uint32_t>(j - i)});
    i = j;
  }
  return edges;
}

}  // namespace sketch::rays
