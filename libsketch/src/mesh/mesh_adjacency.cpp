// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/mesh_adjacency.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sketch {
namespace {

/// An edge seen from its lower vertex: the higher vertex in the top half, the edge id
/// (3 k + e) in the bottom half, so sorting groups the copies of one mesh edge.
using EdgeKey = std::uint64_t;

bool indices_in_range(const std::array<std::uint32_t, 3>& t, std::size_t vertices) {
  return t[0] < vertices && t[1] < vertices && t[2] < vertices;
}

void sort_bucket(EdgeKey* first, EdgeKey* last) {
  if (last - first > 32) {
    std::sort(first, last);
    return;
  }
  for (EdgeKey* i = first + 1; i < last; ++i) {  // insertion sort: buckets hold a few edges
    const EdgeKey key = *i;
    EdgeKey* j = i;
    for (; j > first && *(j - 1) > key; --j)
      *j = *(j - 1);
    *j = key;
  }
}

}  // namespace

MeshAdjacency::MeshAdjacency(const TriangleMesh& mesh, const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  CancelPoll poll(cancel);
  const std::size_t nt = mesh.triangles.size();
  const std::size_t nv = mesh.positions.size();
  if (nt > kMaxTriangles)
    throw std::length_error("MeshAdjacency: more than " + std::to_string(kMaxTriangles) +
                            " triangles");
  // A bucket sort of the edges by their lower vertex, then a small sort of each bucket by the
  // higher vertex: O(triangles + vertices). The large arrays are huge-page backed, because on a
  // big mesh faulting in fresh pages costs more than the passes themselves.
  across_.assign(nt, {kNoTriangle, kNoTriangle, kNoTriangle});

  // Pass 1: which triangles take part, and how many edges each lower vertex starts.
  std::vector<std::uint8_t> usable(nt, 0);
  std::vector<std::uint32_t> offset(nv + 1, 0);
  for (std::size_t k = 0; k < nt; ++k) {
    poll.tick();
    const auto& t = mesh.triangles[k];
    if (!indices_in_range(t, nv) || !triangle_usable(mesh, k)) continue;
    usable[k] = 1;
    for (int e = 0; e < 3; ++e)
      ++offset[std::min(t[e], t[(e + 1) % 3]) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v)
    offset[v + 1] += offset[v];

  // Pass 2: bucket the edges by lower vertex. Filling advances offset[v] to the start of the
  // next bucket, so afterwards bucket v is [offset[v - 1], offset[v]) (offset[-1] = 0).
  std::vector<EdgeKey, UninitializedHugePageAllocator<EdgeKey>> keys(offset[nv]);
  for (std::size_t k = 0; k < nt; ++k) {
    poll.tick();
    if (!usable[k]) continue;
    const auto& t = mesh.triangles[k];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      keys[offset[lo]++] = (EdgeKey{hi} << 32) | (3 * k + static_cast<std::size_t>(e));
    }
  }

  // Pass 3: in each bucket, a higher vertex seen exactly twice is an edge of two triangles.
  std::uint32_t begin = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    poll.tick();
    const std::uint32_t end = offset[v];
    EdgeKey* first = keys.data() + begin;
    EdgeKey* last = keys.data() + end;
    begin = end;
    if (last - first < 2) continue;
    sort_bucket(first, last);
    for (EdgeKey* i = first; i < last;) {
      EdgeKey* j = i + 1;
      while (j < last && (*j >> 32) == (*i >> 32))
        ++j;
      if (j - i == 2) {  // one copy: a boundary; three or more: non-manifold
        const auto h1 = static_cast<std::uint32_t>(*i), h2 = static_cast<std::uint32_t>(*(i + 1));
        across_[h1 / 3][h1 % 3] = h2;
        across_[h2 / 3][h2 % 3] = h1;
      } else if (j - i > 2) {
        for (EdgeKey* h = i; h < j; ++h)
          nonmanifold_.emplace_back((static_cast<std::uint64_t>(v) << 32) | (*h >> 32),
                                    static_cast<std::uint32_t>(*h));
      }
      i = j;
    }
  }
}

void MeshAdjacency::others_on_edge(const TriangleMesh& mesh, std::size_t triangle, int edge,
                                   std::vector<std::uint32_t>& out) const {
  if (nonmanifold_.empty() || triangle >= mesh.triangle_count()) return;
  const auto& t = mesh.triangles[triangle];
  const std::uint64_t a = t[static_cast<std::size_t>(edge)], b = t[(edge + 1) % 3];
  const std::uint64_t key = std::min(a, b) << 32 | std::max(a, b);
  for (auto it = std::lower_bound(nonmanifold_.begin(), nonmanifold_.end(),
                                  std::pair<std::uint64_t, std::uint32_t>{key, 0});
       it != nonmanifold_.end() && it->first == key; ++it)
    if (it->second / 3 != triangle) out.push_back(it->second);
}

}  // namespace sketch
