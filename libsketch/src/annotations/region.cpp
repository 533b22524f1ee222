// SPDX-License-Identifier: BSD-3-Clause
// cut_region(): the curve's points are read as mesh vertices, edge points and face points;
// each segment is placed in the triangle that holds both its ends (or along the mesh edge
// that does); every triangle the curve touches is split along its segments
// (region_split.cpp); the split faces are joined across the mesh edges' pieces the curve does
// not run along, and the untouched triangles are flooded between them; the curve must then
// have exactly two sides.
#include "sketch/annotations/region.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>

#include "annotations/region_cutter.h"

namespace sketch::region_detail {

void Cutter::read_path(const SurfacePath& path) {
  if (!path.closed) throw RegionError("The curve is not closed: a region needs a closed curve.");
  if (path.points.empty()) throw RegionError("The curve has no points.");
  surface_ = path.points[0].surface;
  if (surface_ < 0 || surface_ >= scene_.surface_count())
    throw RegionError("The curve is not on a surface of the scene.");
  if (scene_.kind(surface_) != SurfaceKind::mesh)
    throw RegionError("The curve lies on a drawing plane: regions are cut out of meshes only.");
  mesh_ = &scene_.mesh(surface_);
  adjacency_ = &scene_.adjacency(surface_);
  placement_ = scene_.placement(surface_);
  // The placement's linear part A maps a local cross product n of two edges to the world's
  // as cof(A) n: columns c1 x c2, c2 x c0, c0 x c1 of A's columns.
  const auto& a = placement_.m;
  const Vec3d c0{a[0], a[4], a[8]}, c1{a[1], a[5], a[9]}, c2{a[2], a[6], a[10]};
  area_map_ = {cross(c1, c2), cross(c2, c0), cross(c0, c1)};
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const SurfaceHit& hit = path.points[i];
    if (hit.surface != surface_)
      throw RegionError("The curve leaves its mesh at " + point_name(i) +
                        ": a region lies on one mesh.");
    const std::uint32_t id = intern(classify(hit, i));
    if (id >= node_index_.size()) node_index_.push_back(i);
    if (curve_.empty() || curve_.back() != id) {
      curve_.push_back(id);
      curve_index_.push_back(i);
    }
  }
  while (curve_.size() > 1 && curve_.back() == curve_.front()) {
    curve_.pop_back();
    curve_index_.pop_back();
  }
  if (curve_.size() < 3)
    throw RegionError("The curve has fewer than three distinct points: it encloses nothing.");
}

Node Cutter::classify(const SurfaceHit& hit, std::size_t index) const {
  if (hit.triangle < 0 || static_cast<std::size_t>(hit.triangle) >= mesh().triangle_count())
    throw RegionError("The curve's " + point_name(index) + " names no triangle of its mesh.");
  Node n;
  const auto own = static_cast<std::uint32_t>(hit.triangle);
  std::array<double, 3> w{1 - hit.b1 - hit.b2, hit.b1, hit.b2};
  for (double x : w)
    if (!std::isfinite(x) || x < -kOutside || x > 1 + kOutside)
      throw RegionError("The curve's " + point_name(index) + " is not on its triangle.");
  // On a doubled face: the same point on the copy the cutter works on.
  n.tri = canonical(own);
  const auto& v = mesh().triangles[n.tri];
  if (n.tri != own) {
    const auto& o = mesh().triangles[own];
    const std::array<double, 3> in_own = w;
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        if (v[static_cast<std::size_t>(c)] == o[static_cast<std::size_t>(d)])
          w[static_cast<std::size_t>(c)] = in_own[static_cast<std::size_t>(d)];
  }
  const int zeros = (w[0] <= kOnEdge) + (w[1] <= kOnEdge) + (w[2] <= kOnEdge);
  if (zeros >= 2) {
    const int c = w[0] >= w[1] && w[0] >= w[2] ? 0 : (w[1] >= w[2] ? 1 : 2);
    n.kind = Kind::vertex;
    n.a = v[static_cast<std::size_t>(c)];
    n.point = n.a;
    n.world = world_vertex(n.a);
  } else if (zeros == 1) {
    const int z = w[0] <= kOnEdge ? 0 : (w[1] <= kOnEdge ? 1 : 2);
    const int e = (z + 1) % 3;
    const std::size_t p = static_cast<std::size_t>(e), q = (p + 1) % 3;
    const double s = w[q] / (w[p] + w[q]);  // from corner p to corner q
    n.kind = Kind::edge;
    n.edge = e;
    n.a = std::min(v[p], v[q]);
    n.b = std::max(v[p], v[q]);
    n.t = v[p] < v[q] ? s : w[p] / (w[p] + w[q]);
    n.world = world_vertex(n.a) * (1 - n.t) + world_vertex(n.b) * n.t;
  } else {
    n.kind = Kind::face;
    n.b1 = w[1];
    n.b2 = w[2];
    n.world = world_vertex(v[0]) * w[0] + world_vertex(v[1]) * w[1] + world_vertex(v[2]) * w[2];
  }
  return n;
}

std::uint32_t Cutter::intern(Node node) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  std::vector<std::uint32_t>* same = nullptr;
  if (node.kind == Kind::vertex) {
    const auto [it, fresh] = vertex_nodes_.try_emplace(node.a, id);
    if (!fresh) return it->second;
  } else {
    same =
        node.kind == Kind::edge ? &edge_nodes_[edge_key(node.a, node.b)] : &face_nodes_[node.tri];
    for (std::uint32_t k : *same) {
      const Node& o = nodes_[k];
      if (node.kind == Kind::edge
              ? std::abs(o.t - node.t) <= kSamePoint
              : std::abs(o.b1 - node.b1) <= kSamePoint && std::abs(o.b2 - node.b2) <= kSamePoint)
        return k;
    }
    same->push_back(id);
    node.point = static_cast<std::uint32_t>(mesh().positions.size() +
                                            (nodes_.size() - vertex_nodes_.size()));
  }
  nodes_.push_back(node);
  return id;
}

/// The triangles around a mesh vertex, from one of them, across the edges at the vertex.
void Cutter::fan(std::uint32_t vertex, std::uint32_t start, std::vector<std::uint32_t>& out) const {
  out.assign(1, start);
  const int c0 = corner(start, vertex);
  for (int exit0 : {c0, (c0 + 2) % 3}) {
    std::uint32_t t = start;
    int exit = exit0;
    for (int step = 0; step < 4096; ++step) {
      const auto [n, entered] = across(t, exit);
      if (n == kNone) break;
      if (n == start) return;  // round the whole fan
      const int c = corner(n, vertex);
      if (entered < 0 || c < 0) break;
      out.push_back(n);
      t = n;
      exit = entered == c ? (c + 2) % 3 : c;
    }
  }
}

void Cutter::holders(const Node& node, std::vector<std::uint32_t>& out) const {
  if (node.kind == Kind::vertex) return fan(node.a, node.tri, out);
  out.assign(1, node.tri);
  if (node.kind == Kind::edge) {
    // Every face on the edge, at a non-manifold one too (which two the curve joins there is
    // what it goes through).
    std::vector<Across> p;
    pages(node.tri, node.edge, p);
    for (const Across& o : p)
      out.push_back(o.tri);
  }
}

/// Whether a and b lie on one mesh edge (then the segment between them runs along it).
bool Cutter::shared_edge(const Node& a, const Node& b, std::uint32_t& tri, int& edge) const {
  if (a.kind == Kind::face || b.kind == Kind::face) return false;
  if (a.kind == Kind::edge || b.kind == Kind::edge) {
    const Node& e = a.kind == Kind::edge ? a : b;
    const Node& o = a.kind == Kind::edge ? b : a;
    const bool on = o.kind == Kind::edge ? (o.a == e.a && o.b == e.b) : (o.a == e.a || o.a == e.b);
    if (!on) return false;
    tri = e.tri;
    edge = e.edge;
    return true;
  }
  std::vector<std::uint32_t> around;
  fan(a.a, a.tri, around);
  for (std::uint32_t t : around)
    if (const int e = edge_with(t, a.a, b.a); e >= 0) {
      tri = t;
      edge = e;
      return true;
    }
  return false;
}

std::uint32_t Cutter::touch(std::uint32_t tri) {
  const auto [it, fresh] =
      touched_of_.try_emplace(tri, static_cast<std::uint32_t>(touched_.size()));
  if (fresh) touched_.push_back(Touched{tri, {}, {}, 0, {}, {}});
  return it->second;
}

void Cutter::place_segments() {
  for (std::uint32_t id = 0; id < nodes_.size(); ++id) {
    const Node& n = nodes_[id];
    if (n.kind != Kind::edge) continue;
    EdgeEntry& e = edges_[edge_key(n.a, n.b)];
    if (e.nodes.empty()) {
      e.a = n.a;
      e.b = n.b;
      std::vector<Across> p;
      pages(n.tri, n.edge, p);
      e.faces = static_cast<std::uint32_t>(p.size() + 1);
      e.tris = {n.tri, p.size() == 1 ? p[0].tri : kNone};
    }
    e.nodes.push_back(id);
  }
  for (auto& [key, e] : edges_) {
    std::sort(e.nodes.begin(), e.nodes.end(),
              [&](std::uint32_t x, std::uint32_t y) { return nodes_[x].t < nodes_[y].t; });
    e.barrier.assign(e.nodes.size() + 1, 0);
  }
  std::vector<std::uint32_t> ha, hb;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> used;  // non-manifold edges
  const std::size_t count = curve_.size();
  segments_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t ia = curve_[i], ib = curve_[(i + 1) % count];
    const Node &a = nodes_[ia], &b = nodes_[ib];
    const std::string where =
        point_name(curve_index_[i]) + " and " + point_name(curve_index_[(i + 1) % count]);
    std::uint32_t tri = 0;
    int edge = 0;
    if (shared_edge(a, b, tri, edge)) {
      const auto& v = mesh().triangles[tri];
      EdgeEntry& e = edges_[edge_key(v[static_cast<std::size_t>(edge)], v[(edge + 1) % 3])];
      if (e.barrier.empty()) {
        e.a = std::min(v[static_cast<std::size_t>(edge)], v[(edge + 1) % 3]);
        e.b = std::max(v[static_cast<std::size_t>(edge)], v[(edge + 1) % 3]);
        std::vector<Across> p;
        pages(tri, edge, p);
        e.faces = static_cast<std::uint32_t>(p.size() + 1);
        e.tris = {tri, p.size() == 1 ? p[0].tri : kNone};
        e.barrier.assign(1, 0);
      }
      if (e.faces > 2)
        throw RegionError("The curve runs along an edge shared by " + std::to_string(e.faces) +
                          " triangles (a non-manifold edge of the mesh) between its " + where +
                          ": which side of the curve each of them lies on is not defined.");
      const auto place = [&](std::uint32_t id) -> std::size_t {
        const Node& n = nodes_[id];
        if (n.kind == Kind::vertex) return n.a == e.a ? 0 : e.nodes.size() + 1;
        return static_cast<std::size_t>(std::find(e.nodes.begin(), e.nodes.end(), id) -
                                        e.nodes.begin()) +
               1;
      };
      const std::size_t pa = place(ia), pb = place(ib);
      const std::size_t lo = std::min(pa, pb);
      if (std::max(pa, pb) - lo != 1 || e.barrier[lo])
        throw RegionError("The curve runs back over itself along a mesh edge between its " + where +
                          ".");
      e.barrier[lo] = 1;
      segments_[i] = Segment{true, 0, 0, &e, static_cast<std::uint32_t>(lo)};
      continue;
    }
    holders(a, ha);
    holders(b, hb);
    const auto it = std::find_first_of(ha.begin(), ha.end(), hb.begin(), hb.end());
    if (it == ha.end()) {
      // Joined through a vertex where sheets of the surface meet only at edges of three or
      // more triangles?
      for (const Node* n : {&a, &b}) {
        if (n->kind != Kind::vertex) continue;
        fan_all(n->a, n->tri, ha);
        holders(n == &a ? b : a, hb);
        if (std::find_first_of(ha.begin(), ha.end(), hb.begin(), hb.end()) != ha.end())
          throw RegionError("The curve's " + where_node(n == &a ? ia : ib) +
                            " lies on a mesh vertex where sheets of the surface meet at edges "
                            "shared by three or more triangles, and the curve goes from one "
                            "sheet to another there: which side of the curve each lies on is "
                            "not defined.");
      }
      throw RegionError("The curve's " + where +
                        " share no triangle: the curve is broken there (it crosses a hole or "
                        "leaves the mesh).");
    }
    for (const std::uint32_t id : {ia, ib})
      if (const Node& n = nodes_[id]; n.kind == Kind::edge) {
        const std::uint64_t key = edge_key(n.a, n.b);
        if (edges_.at(key).faces <= 2) continue;
        auto& tris = used[key];
        if (std::find(tris.begin(), tris.end(), *it) == tris.end()) tris.push_back(*it);
      }
    const std::uint32_t k = touch(*it);
    touched_[k].segments.push_back({ia, ib});
    segments_[i] =
        Segment{false, k, static_cast<std::uint32_t>(touched_[k].segments.size() - 1), nullptr, 0};
  }
  pair_pages(used);
  for (auto& [key, e] : edges_)
    for (std::uint32_t t : e.tris)
      if (t != kNone) touch(t);
}

void Cutter::split_touched() {
  std::vector<std::uint32_t> local(nodes_.size(), kNone);
  for (std::uint32_t k = 0; k < touched_.size(); ++k) {
    Touched& T = touched_[k];
    const auto& v = mesh().triangles[T.tri];
    TriangleSplit& s = T.split;
    s.points = {{0, 0, 0b101, v[0]}, {1, 0, 0b011, v[1]}, {0, 1, 0b110, v[2]}};
    std::vector<std::uint32_t> seen;  // nodes with a local index, to reset
    for (int c = 0; c < 3; ++c)
      if (const auto it = vertex_nodes_.find(v[static_cast<std::size_t>(c)]);
          it != vertex_nodes_.end()) {
        local[it->second] = static_cast<std::uint32_t>(c);
        seen.push_back(it->second);
      }
    // The boundary, and which piece of which mesh edge each of its steps is.
    std::vector<std::pair<int, std::uint32_t>> steps;
    for (int e = 0; e < 3; ++e) {
      const std::size_t p = static_cast<std::size_t>(e), q = (p + 1) % 3;
      s.cycle.push_back(static_cast<std::uint32_t>(p));
      const auto it = edges_.find(edge_key(v[p], v[q]));
      const EdgeEntry* entry = it == edges_.end() ? nullptr : &it->second;
      T.entries[p] = entry;
      const bool forward = v[p] < v[q];
      const std::size_t count = entry ? entry->nodes.size() : 0;
      for (std::size_t j = 0; j < count; ++j) {
        const std::uint32_t id = entry->nodes[forward ? j : count - 1 - j];
        const Node& n = nodes_[id];
        std::array<double, 3> w{0, 0, 0};
        w[forward ? p : q] = 1 - n.t;
        w[forward ? q : p] = n.t;
        local[id] = static_cast<std::uint32_t>(s.points.size());
        seen.push_back(id);
        s.cycle.push_back(local[id]);
        s.points.push_back({w[1], w[2], static_cast<std::uint8_t>(1u << e), n.point});
      }
      for (std::size_t j = 0; j <= count; ++j)
        steps.push_back({e, static_cast<std::uint32_t>(forward ? j : count - j)});
      T.edge_faces[p].assign(count + 1, kNone);
    }
    for (const auto& seg : T.segments) {
      std::array<std::uint32_t, 2> ends{};
      for (int j = 0; j < 2; ++j) {
        const std::uint32_t id = seg[static_cast<std::size_t>(j)];
        if (local[id] == kNone) {
          const Node& n = nodes_[id];
          if (n.kind != Kind::face || n.tri != T.tri)
            throw RegionError("The curve is inconsistent: a segment does not lie in its triangle.");
          local[id] = static_cast<std::uint32_t>(s.points.size());
          seen.push_back(id);
          s.points.push_back({n.b1, n.b2, 0, n.point});
        }
        ends[static_cast<std::size_t>(j)] = local[id];
      }
      s.segments.push_back(ends);
    }
    for (std::uint32_t id : seen)
      local[id] = kNone;
    region_detail::split_triangle(s);
    T.first_face = static_cast<std::uint32_t>(face_touched_.size());
    const Vec3d p0 = world_vertex(v[0]), p1 = world_vertex(v[1]), p2 = world_vertex(v[2]);
    const double area = length(cross(p1 - p0, p2 - p0));  // twice the triangle's
    for (const SplitFace& f : s.faces) {
      face_touched_.push_back(k);
      element_area_.push_back(f.area * area);
    }
    for (std::size_t i = 0; i < steps.size(); ++i)
      T.edge_faces[static_cast<std::size_t>(steps[i].first)][steps[i].second] =
          T.first_face + s.cycle_face[i];
  }
  split_faces_ = face_touched_.size();
}

/// The face of touched triangle `tri` along its edge `edge`, at piece `piece` (in the mesh
/// edge's a -> b order).
std::uint32_t Cutter::face_at(std::uint32_t tri, int edge, std::uint32_t piece) const {
  if (edge < 0) return kNone;
  const auto& faces = touched_[label_[tri] & ~kTouched].edge_faces[static_cast<std::size_t>(edge)];
  return piece < faces.size() ? faces[piece] : kNone;
}

double Cutter::whole_area(std::uint32_t tri) const {
  const auto& v = mesh().triangles[tri];
  const Vec3d p0(mesh().positions[v[0]]);
  const Vec3d n = cross(Vec3d(mesh().positions[v[1]]) - p0, Vec3d(mesh().positions[v[2]]) - p0);
  return 0.5 * length(area_map_[0] * n.x + area_map_[1] * n.y + area_map_[2] * n.z);
}

void Cutter::connect() {
  label_.assign(mesh().triangle_count(), 0);
  for (std::uint32_t k = 0; k < touched_.size(); ++k)
    label_[touched_[k].tri] = kTouched | k;
  sets_.emplace(split_faces_);
  UnionFind& sets = *sets_;
  // Split faces across the edges' pieces the curve does not run along.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> to_whole;  // face, untouched triangle
  for (const Touched& T : touched_)
    for (int e = 0; e < 3; ++e) {
      const auto [n, ne] = across(T.tri, e);
      if (n == kNone) continue;
      const auto& faces = T.edge_faces[static_cast<std::size_t>(e)];
      const EdgeEntry* entry = T.entries[static_cast<std::size_t>(e)];
      for (std::uint32_t piece = 0; piece < faces.size(); ++piece) {
        if (entry && entry->barrier[piece]) continue;
        if (!(label_[n] & kTouched)) {
          to_whole.push_back({faces[piece], n});
        } else if (const std::uint32_t g = face_at(n, ne, piece); g != kNone) {
          sets.unite(faces[piece], g);
        }
      }
    }
  // Flood the untouched triangles: each flood is one element, joined to the faces it meets.
  std::vector<std::uint32_t> stack;
  for (const auto& [face, start] : to_whole) {
    if (label_[start] == 0) {
      const std::uint32_t region = static_cast<std::uint32_t>(sets.size() - split_faces_);
      const std::uint32_t element = sets.add();
      label_[start] = region + 1;
      stack.assign(1, start);
      while (!stack.empty()) {
        const std::uint32_t w = stack.back();
        stack.pop_back();
        for (int e = 0; e < 3; ++e) {
          const auto [n, ne] = across(w, e);
          if (n == kNone) continue;
          if (label_[n] == 0) {
            label_[n] = region + 1;
            stack.push_back(n);
          } else if (label_[n] & kTouched) {
            const std::uint32_t g = face_at(n, ne, 0);
            if (g != kNone) sets.unite(g, element);
          }
        }
      }
      element_area_.push_back(0);
    }
    sets.unite(face, static_cast<std::uint32_t>(split_faces_ + label_[start] - 1));
  }
  // The floods' areas, in one pass in mesh order (cache friendly, unlike the flood's order).
  for (std::uint32_t t = 0; t < label_.size(); ++t)
    if (const std::uint32_t l = label_[t]; l != 0 && !(l & kTouched))
      element_area_[split_faces_ + l - 1] += whole_area(t);
}

}  // namespace sketch::region_detail

namespace sketch {

Region cut_region(const Scene& scene, const SurfacePath& path, const RegionSide& side,
                  RegionDetail detail) {
  region_detail::Cutter cutter(scene, path);
  return cutter.run(side, detail);
}

}  // namespace sketch
