// SPDX-License-Identifier: BSD-3-Clause
// Casts a camera ray at a two-triangle square through the installed library; exits 0 when the
// hit is where geometry says.
#include <sketch/bvh/mesh_bvh.h>
#include <sketch/camera/camera.h>

#include <cmath>
#include <cstdio>

int main() {
  sketch::TriangleMesh square;
  square.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const sketch::MeshBvh bvh(square);
  sketch::Camera camera;  // at (0, 0, 1) looking at the origin
  camera.position = {0, 0, 4};
  const auto hit = bvh.closest_hit(camera.ray(150, 150).to_float());
  if (!hit || std::abs(hit->t - 4.0f) > 1e-5f) {
    std::puts("installed libsketch: wrong hit");
    return 1;
  }
  std::printf("installed libsketch: hit triangle %u at t = %g\n", hit->triangle, hit->t);
  return 0;
}
