// SPDX-License-Identifier: BSD-3-Clause
// Large meshes written as files for the cancellation tests: an n x n grid of quads, each split
// into two triangles (2 n^2 triangles, (n + 1)^2 vertices), as binary or ASCII PLY, OBJ or OFF.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace sketch::testing {

enum class GridFormat { kBinaryPly, kAsciiPly, kObj, kOff };

/// The grid over [0, 1]^2 with a gentle bump in z (so no node of a BVH is flat), as one file.
inline std::string grid_mesh_text(int n, GridFormat format) {
  const long vertices = long(n + 1) * (n + 1), faces = 2L * n * n;
  std::string out;
  out.reserve(static_cast<std::size_t>(
      format == GridFormat::kBinaryPly ? 12 * vertices + 13 * faces : 40 * vertices + 20 * faces));
  char line[128];
  if (format == GridFormat::kBinaryPly || format == GridFormat::kAsciiPly) {
    std::snprintf(line, sizeof line, "ply\nformat %s 1.0\nelement vertex %ld\n",
                  format == GridFormat::kBinaryPly ? "binary_little_endian" : "ascii", vertices);
    out += line;
    out += "property float x\nproperty float y\nproperty float z\n";
    std::snprintf(line, sizeof line, "element face %ld\n", faces);
    out += line;
    out += "property list uchar int vertex_indices\nend_header\n";
  } else if (format == GridFormat::kOff) {
    std::snprintf(line, sizeof line, "OFF\n%ld %ld 0\n", vertices, faces);
    out += line;
  }
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float p[3] = {float(i) / n, float(j) / n,
                          0.05f * std::sin(0.1f * i) * std::cos(0.1f * j)};
      if (format == GridFormat::kBinaryPly) {
        out.append(reinterpret_cast<const char*>(p), sizeof p);  // little-endian machines only
        continue;
      }
      std::snprintf(line, sizeof line, "%s%.7g %.7g %.7g\n", format == GridFormat::kObj ? "v " : "",
                    p[0], p[1], p[2]);
      out += line;
    }
  auto face = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    if (format == GridFormat::kBinaryPly) {
      out += char(3);
      for (std::int32_t v : {a, b, c})
        out.append(reinterpret_cast<const char*>(&v), sizeof v);
    } else if (format == GridFormat::kObj) {
      std::snprintf(line, sizeof line, "f %d %d %d\n", a + 1, b + 1, c + 1);
      out += line;
    } else {
      std::snprintf(line, sizeof line, "3 %d %d %d\n", a, b, c);
      out += line;
    }
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::int32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      face(a, b, d);
      face(a, d, c);
    }
  return out;
}

/// Writes `text` to `path`; returns `path`.
inline std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f.write(text.data(), static_cast<std::streamsize>(text.size()));
  return path;
}

}  // namespace sketch::testing
