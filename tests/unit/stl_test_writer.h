// SPDX-License-Identifier: BSD-3-Clause
// STL files written in memory for the tests: binary (with any header) and ASCII (with any line
// ending), from triangle soups or meshes.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sketch/mesh/mesh.h"

namespace sketch::testing {

/// A triangle as STL stores it: three corners in float.
using StlTriangle = std::array<Vec3f, 3>;

/// Each triangle of `mesh` as its three corners (its world positions rounded to float).
inline std::vector<StlTriangle> stl_soup(const TriangleMesh& mesh) {
  std::vector<StlTriangle> soup;
  soup.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    soup.push_back({Vec3f(mesh.world_position(t[0])), Vec3f(mesh.world_position(t[1])),
                    Vec3f(mesh.world_position(t[2]))});
  return soup;
}

/// Binary STL (little-endian machines only): `header` padded to 80 bytes, the count, 50-byte
/// records with a zero normal and attribute. `count` overrides the count written.
inline std::string binary_stl(const std::vector<StlTriangle>& soup,
                              const std::string& header = "binary STL written by a test",
                              long count = -1) {
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  const auto n = static_cast<std::uint32_t>(count < 0 ? static_cast<long>(soup.size()) : count);
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const StlTriangle& t : soup) {
    const float normal[3] = {0, 0, 0};
    out.append(reinterpret_cast<const char*>(normal), sizeof normal);
    for (const Vec3f& p : t) {
      const float xyz[3] = {p.x, p.y, p.z};
      out.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    }
    out.append(2, '\0');
  }
  return out;
}

/// ASCII STL of one solid, coordinates with 9 significant digits (floats round-trip).
inline std::string ascii_stl(const std::vector<StlTriangle>& soup, const std::string& eol = "\n",
                             const std::string& name = "test") {
  std::string out = "solid " + name + eol;
  char line[160];
  for (const StlTriangle& t : soup) {
    out += "  facet normal 0 0 1" + eol + "    outer loop" + eol;
    for (const Vec3f& p : t) {
      std::snprintf(line, sizeof line, "      vertex %.9g %.9g %.9g", p.x, p.y, p.z);
      out += line + eol;
    }
    out += "    endloop" + eol + "  endfacet" + eol;
  }
  return out + "endsolid " + name + eol;
}

}  // namespace sketch::testing
