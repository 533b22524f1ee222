// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/path_shortening.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

namespace sketch {
namespace {

constexpr std::uint32_t kNone = MeshAdjacency::kNoTriangle;
/// The most triangles a walk round one vertex may step through (a guard against a broken
/// adjacency looping; real vertices have a few dozen at most).
constexpr int kMaxFan = 4096;

struct Vec2 {
  double x = 0, y = 0;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  bool operator==(const Vec2&) const = default;
};
double cross2(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

Vec3d vertex(const TriangleMesh& mesh, std::uint32_t v) {
  return Vec3d(mesh.positions[v]);
}
const std::array<std::uint32_t, 3>& corners(const TriangleMesh& mesh, std::uint32_t t) {
  return mesh.triangles[t];
}
int corner_of(const TriangleMesh& mesh, std::uint32_t t, std::uint32_t v) {
  const auto& c = corners(mesh, t);
  return c[0] == v ? 0 : (c[1] == v ? 1 : (c[2] == v ? 2 : -1));
}
double weight(const MeshPoint& p, int c) {
  return c == 0 ? 1 - p.b1 - p.b2 : (c == 1 ? p.b1 : p.b2);
}
Vec3d centroid(const TriangleMesh& mesh, std::uint32_t t) {
  const auto& c = corners(mesh, t);
  return (vertex(mesh, c[0]) + vertex(mesh, c[1]) + vertex(mesh, c[2])) / 3.0;
}
double angle_between(const Vec3d& a, const Vec3d& b) {
  return std::atan2(length(cross(a, b)), dot(a, b));
}

/// The same point bound to triangle `t`, when every corner it has weight on is a vertex of t.
std::optional<MeshPoint> rebind(const TriangleMesh& mesh, const MeshPoint& p, std::uint32_t t) {
  if (p.triangle == static_cast<std::int64_t>(t)) return p;
  std::array<double, 3> w{};
  const auto& c = corners(mesh, static_cast<std::uint32_t>(p.triangle));
  for (int k = 0; k < 3; ++k) {
    if (weight(p, k) == 0) continue;
    const int j = corner_of(mesh, t, c[k]);
    if (j < 0) return std::nullopt;
    w[j] = weight(p, k);
  }
  return MeshPoint{t, w[1], w[2]};
}

/// The point of triangle `t` nearest to `x` (for a fixed point whose next triangle does not
/// share its vertices: a seam of duplicated vertices).
MeshPoint project_onto(const TriangleMesh& mesh, const Vec3d& x, std::uint32_t t) {
  const auto& c = corners(mesh, t);
  const Vec3d p0 = vertex(mesh, c[0]), e1 = vertex(mesh, c[1]) - p0, e2 = vertex(mesh, c[2]) - p0,
              d = x - p0;
  const double a = dot(e1, e1), b = dot(e1, e2), cc = dot(e2, e2), det = a * cc - b * b;
  double b1 = det != 0 ? (cc * dot(d, e1) - b * dot(d, e2)) / det : 1.0 / 3;
  double b2 = det != 0 ? (a * dot(d, e2) - b * dot(d, e1)) / det : 1.0 / 3;
  b1 = std::clamp(std::isfinite(b1) ? b1 : 0.0, 0.0, 1.0);
  b2 = std::clamp(std::isfinite(b2) ? b2 : 0.0, 0.0, 1.0);
  if (b1 + b2 > 1) {
    const double s = b1 + b2;
    b1 /= s;
    b2 /= s;
  }
  return {t, b1, b2};
}

/// The triangles round vertex `v` from `from` (which holds the direction `d_in` at v), leaving
/// it through its edge (v, exit) and on round until `to` (which holds `d_out`), with the angle
/// swept at v from d_in to d_out. Nothing when a wall (border, non-manifold edge) or a return
/// to `from` comes first.
struct Fan {
  std::vector<std::uint32_t> triangles;
  double angle = 0;
};
std::optional<Fan> side_fan(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                            std::uint32_t v, std::uint32_t from, const Vec3d& d_in,
                            std::uint32_t exit, std::uint32_t to, const Vec3d& d_out) {
  const Vec3d pv = vertex(mesh, v);
  Fan fan{{from}, angle_between(d_in, vertex(mesh, exit) - pv)};
  std::uint32_t t = from, w = exit;
  for (int step = 0; step < kMaxFan; ++step) {
    const int cv = corner_of(mesh, t, v), cw = corner_of(mesh, t, w);
    if (cv < 0 || cw < 0) return std::nullopt;
    const int edge = (cv + 1) % 3 == cw ? cv : cw;  // edge e runs from corner e to e + 1
    const std::uint32_t n = adjacency.neighbour(t, edge);
    if (n == kNone || n == from) return std::nullopt;
    fan.triangles.push_back(n);
    if (n == to) {
      fan.angle += angle_between(vertex(mesh, w) - pv, d_out);
      return fan;
    }
    const auto& nc = corners(mesh, n);
    std::uint32_t next = kNone;
    for (std::uint32_t x : nc)
      if (x != v && x != w) next = x;
    if (next == kNone) return std::nullopt;
    fan.angle += angle_between(vertex(mesh, w) - pv, vertex(mesh, next) - pv);
    t = n;
    w = next;
  }
  return std::nullopt;
}

/// Of the two ways round v from `from` to `to`, the one with the smaller angle.
std::optional<Fan> narrow_fan(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                              std::uint32_t v, std::uint32_t from, const Vec3d& d_in,
                              std::uint32_t to, const Vec3d& d_out) {
  std::optional<Fan> best;
  for (std::uint32_t exit : corners(mesh, from)) {
    if (exit == v) continue;
    auto fan = side_fan(mesh, adjacency, v, from, d_in, exit, to, d_out);
    if (fan && (!best || fan->angle < best->angle)) best = std::move(fan);
  }
  return best;
}

/// A stretch of the path between two fixed points, and the triangles it may use.
struct Piece {
  MeshPoint start;
  std::vector<std::uint32_t> strip;
  MeshPoint end;
};

/// Drops what a path can skip for free: a triangle entered and left again through the same
/// edge (X Y X is X), and at each end the triangles the end point also lies on the next one of.
void tidy(const TriangleMesh& mesh, Piece& piece) {
  std::vector<std::uint32_t> kept;
  for (std::uint32_t t : piece.strip) {
    if (!kept.empty() && kept.back() == t) continue;
    if (kept.size() >= 2 && kept[kept.size() - 2] == t) {
      kept.pop_back();
      continue;
    }
    kept.push_back(t);
  }
  std::size_t first = 0, last = kept.size() - 1;
  while (first < last && rebind(mesh, piece.start, kept[first + 1]))
    ++first;
  while (last > first && rebind(mesh, piece.end, kept[last - 1]))
    --last;
  piece.strip.assign(kept.begin() + static_cast<std::ptrdiff_t>(first),
                     kept.begin() + static_cast<std::ptrdiff_t>(last) + 1);
}

/// Cuts the input into pieces with strips: consecutive triangles joined across the edge or
/// round the vertex that the point between them lies on.
std::vector<Piece> pieces_of(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                             const std::vector<MeshPoint>& input) {
  std::vector<MeshPoint> pts{input.front()};
  for (std::size_t i = 1; i < input.size(); ++i)
    if (i + 1 == input.size() ||
        !(local_position(mesh, input[i]) == local_position(mesh, pts.back())))
      pts.push_back(input[i]);
  const auto tri = [&](std::size_t i) { return static_cast<std::uint32_t>(pts[i].triangle); };

  std::vector<Piece> pieces;
  Piece cur{pts.front(), {tri(0)}, {}};
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const std::uint32_t a = tri(k), b = tri(k + 1);
    if (a == b) continue;
    // pts[k] is bound to a; b holds the segment leaving it.
    std::array<int, 3> on{};
    int count = 0;
    for (int c = 0; c < 3; ++c)
      if (weight(pts[k], c) > 1e-12) on[count++] = c;
    bool joined = false;
    if (count == 2) {
      const int edge = (on[0] + 1) % 3 == on[1] ? on[0] : on[1];
      if (adjacency.neighbour(a, edge) == b) {
        cur.strip.push_back(b);
        joined = true;
      }
    } else if (count == 1) {
      const std::uint32_t v = corners(mesh, a)[on[0]];
      const Vec3d pv = vertex(mesh, v);
      Vec3d d_in = (k > 0 ? local_position(mesh, pts[k - 1]) : centroid(mesh, a)) - pv;
      if (dot(d_in, d_in) == 0) d_in = centroid(mesh, a) - pv;
      Vec3d d_out = local_position(mesh, pts[k + 1]) - pv;
      if (dot(d_out, d_out) == 0) d_out = centroid(mesh, b) - pv;
      if (corner_of(mesh, b, v) >= 0)
        if (auto fan = narrow_fan(mesh, adjacency, v, a, d_in, b, d_out)) {
          cur.strip.insert(cur.strip.end(), fan->triangles.begin() + 1, fan->triangles.end());
          joined = true;
        }
    }
    if (joined) continue;
    // Not joined through this point: it stays where it is.
    cur.end = pts[k];
    pieces.push_back(std::move(cur));
    cur =
        Piece{rebind(mesh, pts[k], b).value_or(project_onto(mesh, local_position(mesh, pts[k]), b)),
              {b},
              {}};
  }
  cur.end = pts.back();
  pieces.push_back(std::move(cur));
  return pieces;
}

/// An edge the path crosses between two strip triangles, as the path sees it going through.
struct Gate {
  Vec2 left, right;
  std::uint32_t left_id = kNone, right_id = kNone;
};
/// A corner of the shortest path through the gates: a gate's left or right end.
struct Apex {
  int gate;
  bool left;
};

/// The shortest path through the gates from gates.front() (a point) to gates.back(): string
/// pulling, narrowing a funnel from the last corner and starting a new one where a side of
/// the funnel crosses over the other.
std::vector<Apex> pull_string(const std::vector<Gate>& g) {
  std::vector<Apex> out{{0, true}};
  Vec2 apex = g[0].left, left = apex, right = apex;
  int left_i = 0, right_i = 0;
  const int n = static_cast<int>(g.size());
  for (int i = 1; i < n; ++i) {
    const Vec2 l = g[i].left, r = g[i].right;
    if (cross2(right - apex, r - apex) >= 0) {  // r narrows the funnel from the right
      if (apex == right || cross2(left - apex, r - apex) < 0) {
        right = r;
        right_i = i;
      } else {  // crosses over the left side: the path turns round the left end
        if (!(left == apex)) out.push_back({left_i, true});
        apex = right = left;
        i = right_i = left_i;
        continue;
      }
    }
    if (cross2(left - apex, l - apex) <= 0) {
      if (apex == left || cross2(right - apex, l - apex) > 0) {
        left = l;
        left_i = i;
      } else {
        if (!(right == apex)) out.push_back({right_i, false});
        apex = left = right;
        i = left_i = right_i;
        continue;
      }
    }
  }
  if (out.back().gate != n - 1) out.push_back({n - 1, true});
  return out;
}

/// One funnel run over a piece: the points it gives and, for each vertex the path bends at,
/// what re-routing round it needs.
struct Bend {
  std::uint32_t vertex;
  std::size_t first, last;  ///< strip[first..last] hold the vertex and the path's turn there
  Vec3d d_in, d_out;        ///< directions at the vertex to the previous and next corners
};
struct Solution {
  std::vector<MeshPoint> points;
  std::vector<Bend> bends;
};

std::optional<Solution> solve(const TriangleMesh& mesh, const Piece& piece) {
  const std::vector<std::uint32_t>& strip = piece.strip;
  const std::size_t n = strip.size();
  // Unfold: each triangle's corners in the plane, sharing its edge with the one before.
  std::vector<std::array<Vec2, 3>> flat(n);
  {
    const auto& c = corners(mesh, strip[0]);
    const Vec3d p0 = vertex(mesh, c[0]), e1 = vertex(mesh, c[1]) - p0, e2 = vertex(mesh, c[2]) - p0;
    const double l1 = length(e1);
    const Vec3d u = e1 / l1;
    flat[0] = {Vec2{0, 0}, Vec2{l1, 0}, Vec2{dot(e2, u), length(cross(u, e2))}};
  }
  std::vector<Gate> gates(n + 1);
  for (std::size_t i = 1; i < n; ++i) {
    const auto& cur = corners(mesh, strip[i]);
    int shared = 0, third = -1;
    std::array<int, 2> at{}, prev_at{};
    for (int k = 0; k < 3; ++k) {
      const int j = corner_of(mesh, strip[i - 1], cur[k]);
      if (j < 0) {
        third = k;
        continue;
      }
      if (shared == 2) return std::nullopt;
      at[shared] = k;
      prev_at[shared++] = j;
      flat[i][k] = flat[i - 1][j];
    }
    if (shared != 2 || third < 0) return std::nullopt;
    const int prev_third = 3 - prev_at[0] - prev_at[1];
    const Vec2 a = flat[i][at[0]], e = flat[i][at[1]] - a, o = flat[i - 1][prev_third];
    const Vec3d A = vertex(mesh, cur[at[0]]), E = vertex(mesh, cur[at[1]]) - A,
                C = vertex(mesh, cur[third]) - A;
    const double ee = dot(E, E), s = dot(C, E) / ee, h = length(cross(E, C)) / ee;
    const double side = cross2(e, o - a) > 0 ? -1.0 : 1.0;
    flat[i][third] = a + e * s + Vec2{-e.y, e.x} * (side * h);
    // The gate between strip[i-1] and strip[i], its ends named as seen from strip[i-1].
    Gate& g = gates[i];
    const bool first_right = cross2(flat[i][at[0]] - o, flat[i][at[1]] - o) > 0;
    const int r = first_right ? at[0] : at[1], l = first_right ? at[1] : at[0];
    g = {flat[i][l], flat[i][r], cur[l], cur[r]};
  }
  const auto flat_point = [&](std::size_t i, const MeshPoint& p) {
    const MeshPoint q = rebind(mesh, p, strip[i]).value_or(p);
    return flat[i][0] * weight(q, 0) + flat[i][1] * weight(q, 1) + flat[i][2] * weight(q, 2);
  };
  gates[0].left = gates[0].right = flat_point(0, piece.start);
  gates[n].left = gates[n].right = flat_point(n - 1, piece.end);

  const std::vector<Apex> apexes = pull_string(gates);
  const auto at = [&](const Apex& a) { return a.left ? gates[a.gate].left : gates[a.gate].right; };
  const auto id = [&](const Apex& a) {
    return a.left ? gates[a.gate].left_id : gates[a.gate].right_id;
  };
  const auto has = [&](std::size_t i, std::uint32_t v, Vec2 p) {
    return (gates[i].left_id == v && gates[i].left == p) ||
           (gates[i].right_id == v && gates[i].right == p);
  };
  // Convert a plane direction in strip[i] to the mesh: the same combination of its edges.
  const auto lift = [&](std::size_t i, int c, Vec2 d) {
    const auto& tc = corners(mesh, strip[i]);
    const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
    const Vec2 f1 = flat[i][c1] - flat[i][c], f2 = flat[i][c2] - flat[i][c];
    const double det = cross2(f1, f2);
    const Vec3d o = vertex(mesh, tc[c]);
    return (vertex(mesh, tc[c1]) - o) * (cross2(d, f2) / det) +
           (vertex(mesh, tc[c2]) - o) * (cross2(f1, d) / det);
  };

  Solution sol;
  sol.points.push_back(piece.start);
  std::vector<MeshPoint> crossing(n + 1);
  std::size_t next = 1;  // the first gate without a crossing yet
  const auto cross_segment = [&](std::size_t upto, Vec2 p, Vec2 q) {
    for (; next < upto; ++next) {
      const Gate& g = gates[next];
      const double den = cross2(q - p, g.left - g.right);
      double t = den != 0 ? cross2(q - p, g.left - p) / den : 0.5;
      t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.5;
      std::array<double, 3> w{};
      w[corner_of(mesh, strip[next - 1], g.left_id)] = 1 - t;
      w[corner_of(mesh, strip[next - 1], g.right_id)] = t;
      crossing[next] = {strip[next - 1], w[1], w[2]};
    }
  };
  for (std::size_t k = 1; k < apexes.size(); ++k) {
    const Vec2 p = at(apexes[k - 1]), q = at(apexes[k]);
    if (k + 1 == apexes.size()) {
      cross_segment(n, p, q);
      break;
    }
    const std::uint32_t v = id(apexes[k]);
    std::size_t r0 = static_cast<std::size_t>(apexes[k].gate), r1 = r0;
    while (r0 > 1 && has(r0 - 1, v, q))
      --r0;
    while (r1 + 1 < n && has(r1 + 1, v, q))
      ++r1;
    cross_segment(r0, p, q);
    for (; next <= r1; ++next) {
      std::array<double, 3> w{};
      w[corner_of(mesh, strip[next - 1], v)] = 1;
      crossing[next] = {strip[next - 1], w[1], w[2]};
    }
    const std::size_t first = r0 - 1, last = r1;
    const Vec2 nq = at(apexes[k + 1]);
    sol.bends.push_back({v, first, last, lift(first, corner_of(mesh, strip[first], v), p - q),
                         lift(last, corner_of(mesh, strip[last], v), nq - q)});
  }
  for (std::size_t i = 1; i < n; ++i)
    if (!(local_position(mesh, crossing[i]) == local_position(mesh, sol.points.back())))
      sol.points.push_back(crossing[i]);
  if (strip.back() != piece.end.triangle)
    if (auto e = rebind(mesh, piece.end, strip.back())) sol.points.push_back(*e);
  sol.points.push_back(piece.end);
  return sol;
}

/// The strip with each bend whose other side is narrower than pi routed round that side
/// (bends whose triangles overlap one already re-routed wait for the next round). Nothing
/// when no bend can be undone.
std::optional<std::vector<std::uint32_t>> reroute(const TriangleMesh& mesh,
                                                  const MeshAdjacency& adjacency,
                                                  const Piece& piece, const Solution& sol) {
  const std::vector<std::uint32_t>& strip = piece.strip;
  std::vector<std::uint32_t> out;
  std::size_t next = 0;
  for (const Bend& b : sol.bends) {
    // A bend may share its first triangle with the last of the one re-routed before it (the
    // path ran along the edge between the two vertices): both new ways hold that triangle.
    const bool shares = next > 0 && b.first + 1 == next;
    if ((b.first < next && !shares) || b.first >= b.last) continue;
    const std::uint32_t from = strip[b.first], to = strip[b.last];
    // The current way round leaves `from` towards strip[first + 1]; the other way, not.
    std::uint32_t current_exit = kNone, other_exit = kNone;
    for (std::uint32_t x : corners(mesh, from)) {
      if (x == b.vertex) continue;
      if (corner_of(mesh, strip[b.first + 1], x) >= 0)
        current_exit = x;
      else
        other_exit = x;
    }
    if (current_exit == kNone || other_exit == kNone) continue;
    const auto current =
        side_fan(mesh, adjacency, b.vertex, from, b.d_in, current_exit, to, b.d_out);
    const auto other = side_fan(mesh, adjacency, b.vertex, from, b.d_in, other_exit, to, b.d_out);
    if (!other || !(other->angle < std::numbers::pi - 1e-9)) continue;
    if (current && !(other->angle < current->angle)) continue;
    if (!shares)
      out.insert(out.end(), strip.begin() + static_cast<std::ptrdiff_t>(next),
                 strip.begin() + static_cast<std::ptrdiff_t>(b.first));
    out.insert(out.end(), other->triangles.begin() + (shares ? 1 : 0), other->triangles.end());
    next = b.last + 1;
  }
  if (next == 0) return std::nullopt;
  out.insert(out.end(), strip.begin() + static_cast<std::ptrdiff_t>(next), strip.end());
  return out;
}

}  // namespace

double polyline_length(const TriangleMesh& mesh, const MeshPath& path) {
  double total = 0;
  for (std::size_t i = 1; i < path.points.size(); ++i)
    total +=
        length(local_position(mesh, path.points[i]) - local_position(mesh, path.points[i - 1]));
  return total;
}

MeshPath shorten_path(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                      const MeshPath& path, int max_rounds) {
  MeshPath input{path.points, 0};
  input.length = polyline_length(mesh, input);
  if (path.points.size() < 2 || adjacency.triangle_count() != mesh.triangle_count()) return input;
  for (const MeshPoint& p : path.points)
    if (p.triangle < 0 || static_cast<std::size_t>(p.triangle) >= mesh.triangle_count() ||
        !std::isfinite(p.b1) || !std::isfinite(p.b2))
      return input;

  MeshPath out;
  for (Piece& piece : pieces_of(mesh, adjacency, path.points)) {
    tidy(mesh, piece);
    std::optional<Solution> best;
    double best_length = 0;
    for (int round = 0;; ++round) {
      std::optional<Solution> sol = solve(mesh, piece);
      if (!sol) break;
      const double len = polyline_length(mesh, MeshPath{sol->points, 0});
      if (!best || len < best_length) {
        best_length = len;
        best = sol;
      }
      if (round >= max_rounds) break;
      auto strip = reroute(mesh, adjacency, piece, *sol);
      if (!strip) break;
      piece.strip = std::move(*strip);
      tidy(mesh, piece);
    }
    if (!best) return input;
    out.points.insert(out.points.end(), best->points.begin() + (out.points.empty() ? 0 : 1),
                      best->points.end());
  }
  out.length = polyline_length(mesh, out);
  if (!std::isfinite(out.length) || !(out.length < input.length)) return input;
  for (const MeshPoint& p : out.points)
    if (!std::isfinite(p.b1) || !std::isfinite(p.b2)) return input;
  return out;
}

}  // namespace sketch
