// SPDX-License-Identifier: BSD-3-Clause
#include "annotations/region_split.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sketch/annotations/region.h"

namespace sketch::region_detail {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

/// The turn a -> b -> c: 1 left, -1 right, 0 straight: exactly for three points on one edge
/// of the triangle, and within rounding otherwise (points the curve has on one straight line
/// come with rounded barycentrics).
int turn(const SplitPoint& a, const SplitPoint& b, const SplitPoint& c) {
  if ((a.mask & b.mask & c.mask) != 0) return 0;
  const double l = (b.x - a.x) * (c.y - a.y), r = (b.y - a.y) * (c.x - a.x);
  const double tolerance = 1e-12 * (std::abs(l) + std::abs(r));
  return l - r > tolerance ? 1 : (r - l > tolerance ? -1 : 0);
}

bool in_box(const SplitPoint& a, const SplitPoint& b, const SplitPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// The closed segments ab and cd meet.
bool segments_meet(const SplitPoint& a, const SplitPoint& b, const SplitPoint& c,
                   const SplitPoint& d) {
  const int d1 = turn(c, d, a), d2 = turn(c, d, b);
  const int d3 = turn(a, b, c), d4 = turn(a, b, d);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && in_box(c, d, a)) || (d2 == 0 && in_box(c, d, b)) ||
         (d3 == 0 && in_box(a, b, c)) || (d4 == 0 && in_box(a, b, d));
}

[[noreturn]] void crosses_itself() {
  throw RegionError("The curve crosses or touches itself.");
}

/// Segments inside one triangle may share end points (consecutive segments) but must not
/// cross, overlap or touch elsewhere.
void check_segments(const TriangleSplit& s) {
  const auto& p = s.points;
  const std::size_t n = s.segments.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto [a, b] = s.segments[i];
      const auto [c, d] = s.segments[j];
      const int shared = (a == c) + (a == d) + (b == c) + (b == d);
      if (shared >= 2) throw RegionError("The curve runs back over itself.");
      if (shared == 1) {
        const std::uint32_t o = (a == c || a == d) ? a : b;
        const std::uint32_t q1 = o == a ? b : a, q2 = o == c ? d : c;
        const double dx1 = p[q1].x - p[o].x, dy1 = p[q1].y - p[o].y;
        const double dx2 = p[q2].x - p[o].x, dy2 = p[q2].y - p[o].y;
        if (turn(p[o], p[q1], p[q2]) == 0 && dx1 * dx2 + dy1 * dy2 > 0)
          throw RegionError("The curve runs back over itself.");
        continue;
      }
      if (segments_meet(p[a], p[b], p[c], p[d])) crosses_itself();
    }
}

/// The ring of `face` and its hole joined by a bridge from a corner of the ring to a point of
/// the hole that sees it: one weakly simple polygon (the bridge is walked both ways).
std::vector<std::uint32_t> bridged(const TriangleSplit& s, const SplitFace& f) {
  const auto& p = s.points;
  const std::size_t nr = f.ring.size(), nh = f.hole.size();
  std::size_t best_r = 0, best_h = 0;
  bool found = false;
  for (std::size_t r = 0; r < nr && !found; ++r)
    for (std::size_t h = 0; h < nh && !found; ++h) {
      const SplitPoint& a = p[f.ring[r]];
      const SplitPoint& b = p[f.hole[h]];
      bool clear = true;
      for (std::size_t k = 0; k < nh && clear; ++k) {
        const std::uint32_t c = f.hole[k], d = f.hole[(k + 1) % nh];
        if (c == f.hole[h] || d == f.hole[h]) continue;
        clear = !segments_meet(a, b, p[c], p[d]);
      }
      for (std::size_t k = 0; k < nr && clear; ++k) {
        const std::uint32_t c = f.ring[k], d = f.ring[(k + 1) % nr];
        if (c == f.ring[r] || d == f.ring[r]) continue;
        clear = !segments_meet(a, b, p[c], p[d]);
      }
      if (clear) best_r = r, best_h = h, found = true;
    }
  std::vector<std::uint32_t> poly;
  poly.reserve(nr + nh + 2);
  for (std::size_t k = 0; k <= nr; ++k)
    poly.push_back(f.ring[(best_r + k) % nr]);
  for (std::size_t k = 0; k <= nh; ++k)
    poly.push_back(f.hole[(best_h + k) % nh]);
  return poly;
}

void ear_clip(const TriangleSplit& s, const std::vector<std::uint32_t>& poly,
              std::vector<std::array<std::uint32_t, 3>>& out) {
  const auto& p = s.points;
  const std::size_t n = poly.size();
  if (n < 3) return;
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t k = 0; k < n; ++k) {
    prev[k] = (k + n - 1) % n;
    next[k] = (k + 1) % n;
  }
  const auto is_ear = [&](std::size_t a, std::size_t b, std::size_t c) {
    const std::uint32_t ia = poly[a], ib = poly[b], ic = poly[c];
    if (turn(p[ia], p[ib], p[ic]) <= 0) return false;
    for (std::size_t k = next[c]; k != a; k = next[k]) {
      const std::uint32_t id = poly[k];
      if (id == ia || id == ib || id == ic) continue;
      if (turn(p[ia], p[ib], p[id]) >= 0 && turn(p[ib], p[ic], p[id]) >= 0 &&
          turn(p[ic], p[ia], p[id]) >= 0)
        return false;
    }
    return true;
  };
  const auto clip = [&](std::size_t b, bool emit) {
    const std::size_t a = prev[b], c = next[b];
    if (emit) out.push_back({poly[a], poly[b], poly[c]});
    next[a] = c;
    prev[c] = a;
  };
  std::size_t left = n, i = 0, stall = 0;
  while (left > 3) {
    if (is_ear(prev[i], i, next[i])) {
      const std::size_t c = next[i];
      clip(i, true);
      --left;
      i = c;
      stall = 0;
      continue;
    }
    i = next[i];
    if (++stall < left) continue;
    // No ear in a whole round (rounding in a nearly degenerate polygon): clip a convex corner,
    // else drop a flat one, so the loop always ends.
    std::size_t k = i;
    bool convex = false;
    for (std::size_t m = 0; m < left && !convex; ++m, k = next[k])
      convex = turn(p[poly[prev[k]]], p[poly[k]], p[poly[next[k]]]) > 0;
    if (convex) k = prev[k];
    i = next[k];
    clip(k, convex);
    --left;
    stall = 0;
  }
  const std::size_t a = prev[i], c = next[i];
  if (turn(p[poly[a]], p[poly[i]], p[poly[c]]) > 0) out.push_back({poly[a], poly[i], poly[c]});
}

}  // namespace

void split_triangle(TriangleSplit& s) {
  check_segments(s);
  const auto& p = s.points;
  const std::size_t m = s.cycle.size(), edges = m + s.segments.size(), np = p.size();
  const std::size_t nh = 2 * edges;
  // Half-edge 2k runs along edge k (the boundary counter-clockwise), 2k + 1 against it.
  std::vector<std::uint32_t> from(nh), to(nh);
  for (std::size_t k = 0; k < edges; ++k) {
    const std::uint32_t u = k < m ? s.cycle[k] : s.segments[k - m][0];
    const std::uint32_t v = k < m ? s.cycle[(k + 1) % m] : s.segments[k - m][1];
    from[2 * k] = to[2 * k + 1] = u;
    to[2 * k] = from[2 * k + 1] = v;
  }
  // The half-edges leaving each point, counter-clockwise.
  std::vector<std::uint32_t> first(np + 1, 0), order(nh), slot(nh);
  for (std::size_t h = 0; h < nh; ++h)
    ++first[from[h] + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t h = 0; h < nh; ++h)
      order[fill[from[h]]++] = static_cast<std::uint32_t>(h);
  }
  std::vector<double> angle(nh);
  for (std::size_t h = 0; h < nh; ++h)
    angle[h] = std::atan2(p[to[h]].y - p[from[h]].y, p[to[h]].x - p[from[h]].x);
  for (std::size_t v = 0; v < np; ++v) {
    const auto b = order.begin() + first[v], e = order.begin() + first[v + 1];
    std::sort(b, e, [&](std::uint32_t x, std::uint32_t y) { return angle[x] < angle[y]; });
    for (std::uint32_t k = first[v]; k < first[v + 1]; ++k)
      slot[order[k]] = k - first[v];
  }
  // The face left of h continues with the half-edge leaving to[h] just clockwise of h's twin.
  const auto next = [&](std::uint32_t h) {
    const std::uint32_t v = to[h], deg = first[v + 1] - first[v];
    return order[first[v] + (slot[h ^ 1u] + deg - 1) % deg];
  };
  std::vector<std::uint32_t> face_of(nh, kNone);
  std::vector<std::vector<std::uint32_t>> rings;
  std::vector<double> areas;
  for (std::uint32_t h0 = 0; h0 < nh; ++h0) {
    if (face_of[h0] != kNone) continue;
    const auto f = static_cast<std::uint32_t>(rings.size());
    std::vector<std::uint32_t> ring;
    double area = 0;
    std::uint32_t h = h0;
    do {
      face_of[h] = f;
      ring.push_back(from[h]);
      const SplitPoint &a = p[from[h]], &b = p[to[h]];
      area += a.x * b.y - a.y * b.x;
      h = next(h);
    } while (h != h0);
    rings.push_back(std::move(ring));
    areas.push_back(area / 2);
  }
  // The outside of the triangle is the face of the boundary walked clockwise, and only that.
  const std::uint32_t outside = face_of[1];
  for (std::size_t h = 0; h < nh; ++h)
    if ((face_of[h] == outside) != (h < 2 * m && h % 2 == 1)) crosses_itself();
  // Other clockwise faces are holes: the inner side of a curve lying wholly inside the
  // triangle, which belongs to the face along the triangle's boundary.
  std::vector<std::uint32_t> index(rings.size(), kNone);
  std::uint32_t hole = kNone;
  s.faces.clear();
  for (std::uint32_t f = 0; f < rings.size(); ++f) {
    if (f == outside) continue;
    if (areas[f] <= 0) {
      if (hole != kNone || m != 3) crosses_itself();
      hole = f;
      continue;
    }
    index[f] = static_cast<std::uint32_t>(s.faces.size());
    s.faces.push_back({std::move(rings[f]), {}, areas[f]});
  }
  if (hole != kNone) {
    SplitFace& host = s.faces[index[face_of[0]]];
    host.hole = std::move(rings[hole]);
    host.area += areas[hole];
    index[hole] = index[face_of[0]];
  }
  s.cycle_face.resize(m);
  for (std::size_t k = 0; k < m; ++k)
    s.cycle_face[k] = index[face_of[2 * k]];
  s.segment_faces.resize(s.segments.size());
  for (std::size_t k = 0; k < s.segments.size(); ++k)
    s.segment_faces[k] = {index[face_of[2 * (m + k)]], index[face_of[2 * (m + k) + 1]]};
}

void triangulate_face(const TriangleSplit& split, const SplitFace& face,
                      std::vector<std::array<std::uint32_t, 3>>& out) {
  if (face.hole.empty())
    ear_clip(split, face.ring, out);
  else
    ear_clip(split, bridged(split, face), out);
}

}  // namespace sketch::region_detail
